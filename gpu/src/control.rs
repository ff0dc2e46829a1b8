//! Progress and cancellation of long CPU runs, shared between the run and its caller.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// A handle a caller keeps while [`crate::Cpu`] runs: it counts the systems done and asks the
/// run to stop. Clones share the same state (pass one to [`crate::Cpu::with_control`], keep
/// one to watch, e.g. from a thread that draws a progress bar).
#[derive(Debug, Clone, Default)]
pub struct Control {
    done: Arc<AtomicUsize>,
    total: Arc<AtomicUsize>,
    cancelled: Arc<AtomicBool>,
}

impl Control {
    /// A fresh handle: nothing done, not cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks the run to stop; it returns [`crate::EnsembleError::Cancelled`] soon after
    /// (checked once per motion step of every chunk of systems).
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    /// Whether [`Control::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    /// `(systems finished, systems in the run)` of the current run.
    pub fn progress(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }

    pub(crate) fn start(&self, total: usize) {
        self.done.store(0, Ordering::Relaxed);
        self.total.store(total, Ordering::Relaxed);
    }

    pub(crate) fn finished(&self, systems: usize) {
        self.done.fetch_add(systems, Ordering::Relaxed);
    }
}
