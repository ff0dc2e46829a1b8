//! File-by-file comparison of recorder output.
//!
//! Each file is read as lines of whitespace-separated tokens. A token that parses as a
//! number is compared numerically, any other token (the words of `print`) must be equal.
//! The error of a column is `max_rows |a - b| / peak`, `peak` the largest `|value|` of that
//! column in OpenSees's file; a column whose peak is below `1e-8` of the file's peak (a
//! fixed DOF, a zero reaction: rounding noise) is measured against the file's peak instead, so rounding
//! noise on an identically-zero column does not count as a relative error of 1. The error of
//! a file is its worst column.

use std::path::Path;

/// One token of a line.
#[derive(Clone, Debug, PartialEq)]
enum Token {
    Num(f64),
    Word(String),
}

fn tokens(text: &str) -> Vec<Vec<Token>> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|w| match w.parse::<f64>() {
                    Ok(v) => Token::Num(v),
                    Err(_) => Token::Word(w.to_string()),
                })
                .collect()
        })
        .collect()
}

/// How two files compare.
#[derive(Clone, Debug, PartialEq)]
pub struct FileDiff {
    /// Worst column error (see the module doc); infinite when the shapes differ.
    pub error: f64,
    /// Where the worst error is, or what differs in shape.
    pub detail: String,
}

/// Compares seisfe's `ours` with OpenSees's `theirs` (texts of one file).
pub fn compare_text(theirs: &str, ours: &str) -> FileDiff {
    let (t, o) = (tokens(theirs), tokens(ours));
    if t.len() != o.len() {
        return FileDiff {
            error: f64::INFINITY,
            detail: format!(
                "{} rows in OpenSees's file, {} in seisfe's",
                t.len(),
                o.len()
            ),
        };
    }
    let mut peaks: Vec<f64> = Vec::new();
    for (r, (tr, or)) in t.iter().zip(&o).enumerate() {
        if tr.len() != or.len() {
            return FileDiff {
                error: f64::INFINITY,
                detail: format!(
                    "row {}: {} values in OpenSees's file, {} in seisfe's",
                    r + 1,
                    tr.len(),
                    or.len()
                ),
            };
        }
        if peaks.len() < tr.len() {
            peaks.resize(tr.len(), 0.0);
        }
        for (c, (a, b)) in tr.iter().zip(or).enumerate() {
            match (a, b) {
                (Token::Num(x), Token::Num(_)) => peaks[c] = peaks[c].max(x.abs()),
                (x, y) if x == y => {}
                (x, y) => {
                    return FileDiff {
                        error: f64::INFINITY,
                        detail: format!("row {} column {}: {x:?} vs {y:?}", r + 1, c + 1),
                    }
                }
            }
        }
    }
    let file_peak = peaks.iter().copied().fold(0.0, f64::max);
    let scale = |c: usize| {
        let p = peaks[c];
        if p > 1e-8 * file_peak {
            p
        } else if file_peak > 0.0 {
            file_peak
        } else {
            1.0
        }
    };
    let mut worst = FileDiff {
        error: 0.0,
        detail: String::from("identical"),
    };
    for (r, (tr, or)) in t.iter().zip(&o).enumerate() {
        for (c, (a, b)) in tr.iter().zip(or).enumerate() {
            if let (Token::Num(x), Token::Num(y)) = (a, b) {
                let e = if x.is_nan() && y.is_nan() {
                    0.0
                } else {
                    (x - y).abs() / scale(c)
                };
                let e = if e.is_nan() { f64::INFINITY } else { e };
                if e > worst.error {
                    worst = FileDiff {
                        error: e,
                        detail: format!(
                            "row {} column {}: OpenSees {x:e}, seisfe {y:e} (column peak {:e})",
                            r + 1,
                            c + 1,
                            scale(c)
                        ),
                    };
                }
            }
        }
    }
    worst
}

/// Compares two files; a missing or unreadable file of seisfe is an infinite error.
pub fn compare_files(theirs: &Path, ours: &Path) -> FileDiff {
    let read = |p: &Path| std::fs::read_to_string(p);
    match (read(theirs), read(ours)) {
        (Ok(t), Ok(o)) => compare_text(&t, &o),
        (Err(e), _) => FileDiff {
            error: f64::INFINITY,
            detail: format!("cannot read OpenSees's {}: {e}", theirs.display()),
        },
        (_, Err(_)) => FileDiff {
            error: f64::INFINITY,
            detail: "seisfe did not write this file".into(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_to_column_peak() {
        let d = compare_text("1 10\n2 -20\n", "1 10\n2.001 -20.02\n");
        // column 1: 0.001 / 2, column 2: 0.02 / 20
        assert!((d.error - 1e-3).abs() < 1e-12, "{d:?}");
    }

    #[test]
    fn zero_column_against_file_peak() {
        let d = compare_text("0 100\n0 50\n", "1e-9 100\n0 50\n");
        assert!((d.error - 1e-11).abs() < 1e-20, "{d:?}");
    }

    #[test]
    fn shape_and_words() {
        assert!(compare_text("1\n2\n", "1\n").error.is_infinite());
        assert!(compare_text("1 2\n", "1\n").error.is_infinite());
        assert!(compare_text("Node 1\n", "Element 1\n").error.is_infinite());
        assert_eq!(compare_text("Node 1 x\n", "Node 1 x\n").error, 0.0);
    }
}
