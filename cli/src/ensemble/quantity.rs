//! The response quantities of a plan (`[[quantities]]`): columns of a recorder file the
//! case script writes, reduced over time to one number each (max, min, abs-max, final,
//! abs-final), optionally turned into story drifts first.

use serde::Deserialize;
use std::path::Path;

/// How a time history becomes one number.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Reduce {
    /// The largest value.
    Max,
    /// The smallest value.
    Min,
    /// The largest magnitude.
    Absmax,
    /// The last value.
    Final,
    /// The magnitude of the last value (a residual).
    Absfinal,
}

/// One quantity: `reduce` of `columns` of `file`.
///
/// With several columns the quantity is the maximum over the columns of their reductions
/// (the minimum for `min`; for `final`, the last value of largest magnitude, with its sign).
/// With `drift = h` the columns are the floor displacements bottom to top and the histories
/// reduced are the story drift ratios `(u_i - u_{i-1}) / h`, `u_0 = 0` (the ground).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Quantity {
    /// The column name in `results.csv`.
    pub name: String,
    /// The recorder file, relative to the case's folder (the recorders' `--out`).
    pub file: String,
    /// 1-based columns of the file (a `-time` recorder has the time in column 1).
    pub columns: Vec<usize>,
    /// The reduction over time.
    pub reduce: Reduce,
    /// Story height: reduce story drift ratios of the columns instead of the columns.
    pub drift: Option<f64>,
}

impl Quantity {
    /// Checks the definition.
    pub fn check(&self) -> Result<(), String> {
        if self.columns.is_empty() || self.columns.contains(&0) {
            return Err(format!(
                "quantity '{}': columns must be 1-based column numbers (at least one)",
                self.name
            ));
        }
        if self.drift.is_some_and(|h| !(h.is_finite() && h > 0.0)) {
            return Err(format!(
                "quantity '{}': drift (the story height) must be positive",
                self.name
            ));
        }
        Ok(())
    }

    /// The histories to reduce: the chosen columns of `rows`, or their story drift ratios.
    fn histories(&self, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let column = |c: usize| -> Vec<f64> { rows.iter().map(|r| r[c - 1]).collect() };
        let raw: Vec<Vec<f64>> = self.columns.iter().map(|&c| column(c)).collect();
        let Some(h) = self.drift else {
            return raw;
        };
        let ground = vec![0.0; rows.len()];
        std::iter::once(&ground)
            .chain(&raw)
            .zip(&raw)
            .map(|(below, above)| above.iter().zip(below).map(|(a, b)| (a - b) / h).collect())
            .collect()
    }

    /// The quantity from the recorder rows (`rows` non-empty, every row long enough).
    pub fn reduce_rows(&self, rows: &[Vec<f64>]) -> f64 {
        let reduced = self.histories(rows).into_iter().map(|h| {
            let last = h.last().copied().unwrap_or(0.0);
            match self.reduce {
                Reduce::Max => h.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                Reduce::Min => h.iter().copied().fold(f64::INFINITY, f64::min),
                Reduce::Absmax => h.iter().fold(0.0, |m, v| v.abs().max(m)),
                Reduce::Final => last,
                Reduce::Absfinal => last.abs(),
            }
        });
        match self.reduce {
            Reduce::Min => reduced.fold(f64::INFINITY, f64::min),
            Reduce::Final => reduced.fold(0.0, |m, v| if v.abs() > m.abs() { v } else { m }),
            _ => reduced.fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// The quantity from the recorder file in `dir`.
    pub fn evaluate(&self, dir: &Path) -> Result<f64, String> {
        let path = dir.join(&self.file);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            format!(
                "quantity '{}': cannot read recorder file '{}': {e}",
                self.name, self.file
            )
        })?;
        let need = self.columns.iter().copied().max().unwrap_or(1);
        let mut rows = Vec::new();
        for (n, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let row: Vec<f64> = line
                .split_whitespace()
                .map(str::parse)
                .collect::<Result<_, _>>()
                .map_err(|_| {
                    format!(
                        "quantity '{}': {} line {}: not a row of numbers",
                        self.name,
                        self.file,
                        n + 1
                    )
                })?;
            if row.len() < need {
                return Err(format!(
                    "quantity '{}': {} line {} has {} columns, column {need} asked",
                    self.name,
                    self.file,
                    n + 1,
                    row.len()
                ));
            }
            rows.push(row);
        }
        if rows.is_empty() {
            return Err(format!("quantity '{}': {} is empty", self.name, self.file));
        }
        let value = self.reduce_rows(&rows);
        if value.is_finite() {
            Ok(value)
        } else {
            Err(format!(
                "quantity '{}': {} holds a non-finite value",
                self.name, self.file
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(columns: Vec<usize>, reduce: Reduce, drift: Option<f64>) -> Quantity {
        Quantity {
            name: "q".into(),
            file: "f.out".into(),
            columns,
            reduce,
            drift,
        }
    }

    // rows: time, u1, u2 (two floors)
    fn rows() -> Vec<Vec<f64>> {
        vec![
            vec![0.0, 0.0, 0.0],
            vec![0.1, 0.3, 0.5],
            vec![0.2, -0.6, -0.7],
            vec![0.3, 0.1, 0.4],
        ]
    }

    #[test]
    fn column_reductions_by_hand() {
        let r = rows();
        assert_eq!(q(vec![2], Reduce::Max, None).reduce_rows(&r), 0.3);
        assert_eq!(q(vec![2], Reduce::Min, None).reduce_rows(&r), -0.6);
        assert_eq!(q(vec![2], Reduce::Absmax, None).reduce_rows(&r), 0.6);
        assert_eq!(q(vec![2], Reduce::Final, None).reduce_rows(&r), 0.1);
        assert_eq!(q(vec![2, 3], Reduce::Absmax, None).reduce_rows(&r), 0.7);
        assert_eq!(q(vec![2, 3], Reduce::Min, None).reduce_rows(&r), -0.7);
        assert_eq!(q(vec![2, 3], Reduce::Final, None).reduce_rows(&r), 0.4);
    }

    #[test]
    fn story_drifts_by_hand() {
        // story 1 drift = u1, story 2 = u2 - u1: (0, 0.2, -0.1, 0.3) / h
        let r = rows();
        let h = 2.0;
        let peak = q(vec![2, 3], Reduce::Absmax, Some(h)).reduce_rows(&r);
        assert!((peak - 0.6 / h).abs() < 1e-15);
        let residual = q(vec![2, 3], Reduce::Absfinal, Some(h)).reduce_rows(&r);
        assert!((residual - 0.3 / h).abs() < 1e-15);
        let story2 = q(vec![3], Reduce::Max, Some(h)).reduce_rows(&r);
        assert!(
            (story2 - 0.5 / h).abs() < 1e-15,
            "one column: drift from the ground"
        );
    }
}
