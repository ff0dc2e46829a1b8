//! The order in which cases are handed out: longest first where earlier results give run
//! times (the case's own wall time from an earlier run, else the mean of its record's), so
//! a slow case (a collapse, a long record) starts early instead of holding the last worker;
//! cases with no estimate go first, in plan order.

use super::csv;
use super::plan::Case;
use std::collections::HashMap;
use std::path::Path;

/// Wall times of earlier cases, by case id and by record.
#[derive(Clone, Debug, Default)]
pub struct Times {
    by_case: HashMap<String, f64>,
    by_record: HashMap<String, (f64, usize)>,
}

impl Times {
    /// Adds the wall time of a case of `record`.
    pub fn add(&mut self, case: &str, record: &str, wall: f64) {
        self.by_case.insert(case.to_string(), wall);
        let e = self.by_record.entry(record.to_string()).or_insert((0.0, 0));
        e.0 += wall;
        e.1 += 1;
    }

    /// Adds the rows of a `results.csv` (of any plan: read by the columns `case`, `record`
    /// and `wall_s`).
    pub fn add_file(&mut self, path: &Path) -> Result<(), String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("--times {}: {e}", path.display()))?;
        let mut lines = text.lines();
        let header = lines.next().and_then(csv::split).unwrap_or_default();
        let col = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .ok_or_else(|| format!("--times {}: no column '{name}'", path.display()))
        };
        let (c, r, w) = (col("case")?, col("record")?, col("wall_s")?);
        for fields in lines.filter_map(csv::split) {
            if let (Some(case), Some(record), Some(Ok(wall))) = (
                fields.get(c),
                fields.get(r),
                fields.get(w).map(|w| w.parse::<f64>()),
            ) {
                self.add(case, record, wall);
            }
        }
        Ok(())
    }

    /// The estimated wall time of `case` of `record`.
    fn estimate(&self, case: &str, record: &str) -> Option<f64> {
        self.by_case
            .get(case)
            .copied()
            .or_else(|| self.by_record.get(record).map(|(sum, n)| sum / *n as f64))
    }
}

/// `pending` (indices into `cases`) in the order to hand them out; `record_name` gives the
/// record of a case.
pub fn order(
    pending: &[usize],
    cases: &[Case],
    record_name: impl Fn(&Case) -> String,
    times: &Times,
) -> Vec<usize> {
    let mut keyed: Vec<(Option<f64>, usize)> = pending
        .iter()
        .map(|&i| {
            let c = &cases[i];
            (times.estimate(&c.id, &record_name(c)), i)
        })
        .collect();
    // unknown first (plan order), then the longest estimate first; the sort is stable
    keyed.sort_by(|a, b| match (a.0, b.0) {
        (None, None) => std::cmp::Ordering::Equal,
        (None, Some(_)) => std::cmp::Ordering::Less,
        (Some(_), None) => std::cmp::Ordering::Greater,
        (Some(x), Some(y)) => y.total_cmp(&x),
    });
    keyed.into_iter().map(|(_, i)| i).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(index: usize, id: &str, record: usize) -> Case {
        Case {
            index,
            id: id.into(),
            record,
            level: 1.0,
            params: Vec::new(),
        }
    }

    #[test]
    fn longest_first_unknown_before() {
        let cases = vec![
            case(0, "a1", 0),
            case(1, "a2", 0),
            case(2, "b1", 1),
            case(3, "c1", 2),
            case(4, "b2", 1),
        ];
        let mut t = Times::default();
        t.add("a1", "A", 1.0);
        t.add("old-a", "A", 3.0); // record A: mean 2.0 for a2
        t.add("b1", "B", 5.0);
        t.add("b0", "B", 0.5); // record B: mean 2.75 for b2
        let names = ["A", "B", "C"];
        let o = order(&[0, 1, 2, 3, 4], &cases, |c| names[c.record].into(), &t);
        // c1 unknown first; then b1 5.0, b2 2.75, a2 2.0, a1 1.0
        assert_eq!(o, vec![3, 2, 4, 1, 0]);
    }
}
