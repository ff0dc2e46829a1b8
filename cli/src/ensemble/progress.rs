//! One line on stderr per finished case: how many are done and failed, and the estimated
//! time left (the mean wall-clock time per finished case so far, times the cases left).

use super::results::{Row, Status};
use std::time::{Duration, Instant};

/// The progress of a study run.
pub struct Progress {
    total: usize,
    done: usize,
    failed: usize,
    start: Instant,
    quiet: bool,
}

/// `d` as `1h02m`, `3m05s` or `12s`.
pub fn duration(d: Duration) -> String {
    let s = d.as_secs();
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

impl Progress {
    /// Progress over `total` cases (`quiet`: print nothing).
    pub fn new(total: usize, quiet: bool) -> Self {
        Self {
            total,
            done: 0,
            failed: 0,
            start: Instant::now(),
            quiet,
        }
    }

    /// Counts `row` and prints its line.
    pub fn finished(&mut self, row: &Row) {
        self.done += 1;
        if row.status != Status::Ok {
            self.failed += 1;
        }
        if self.quiet {
            return;
        }
        let elapsed = self.start.elapsed();
        let left = elapsed.mul_f64((self.total - self.done) as f64 / self.done as f64);
        let error = if row.error.is_empty() {
            String::new()
        } else {
            format!(": {}", row.error)
        };
        eprintln!(
            "[{}/{}] {} {} {:.2} s (rank {}){error} | {} failed | {} left",
            self.done,
            self.total,
            row.case,
            row.status.word(),
            row.wall,
            row.rank,
            self.failed,
            duration(left)
        );
    }

    /// Cases done and failed.
    pub fn counts(&self) -> (usize, usize) {
        (self.done, self.failed)
    }

    /// Time since the start.
    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }
}
