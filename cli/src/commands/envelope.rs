//! The envelope of `recorder EnvelopeNode` and `recorder EnvelopeElement`: per column the
//! minimum, the maximum and the largest absolute value over the committed steps, written as
//! three lines when the recorder closes; with `-time`, each value is preceded by the time at
//! which it was reached (OpenSees's `EnvelopeNodeRecorder` / `EnvelopeElementRecorder`).

/// A value and the time it was reached.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct AtTime {
    time: f64,
    value: f64,
}

/// Envelope of every column.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Envelope {
    time: bool,
    /// Per column: (min, max, max |.|).
    columns: Vec<[AtTime; 3]>,
}

impl Envelope {
    /// An empty envelope; `time`: write the times too.
    pub fn new(time: bool) -> Self {
        Self {
            time,
            columns: Vec::new(),
        }
    }

    /// Takes the values of one committed step at `time`. As OpenSees, a value updates the
    /// minimum, or else the maximum, and the largest absolute value only along with one of
    /// them (the first step sets all three).
    pub fn update(&mut self, time: f64, values: &[f64]) {
        let at = |value: f64| AtTime { time, value };
        if self.columns.len() != values.len() {
            self.columns = values
                .iter()
                .map(|&v| [at(v), at(v), at(v.abs())])
                .collect();
            return;
        }
        for (c, &v) in self.columns.iter_mut().zip(values) {
            let grew = if c[0].value > v {
                c[0] = at(v);
                true
            } else if c[1].value < v {
                c[1] = at(v);
                true
            } else {
                false
            };
            if grew && c[2].value < v.abs() {
                c[2] = at(v.abs());
            }
        }
    }

    /// The three lines (min, max, max |.|), each `t v t v ...` with `-time`.
    pub fn rows(&self) -> [Vec<f64>; 3] {
        let row = |k: usize| -> Vec<f64> {
            self.columns
                .iter()
                .flat_map(|c| {
                    let a = c[k];
                    if self.time {
                        vec![a.time, a.value]
                    } else {
                        vec![a.value]
                    }
                })
                .collect()
        };
        [row(0), row(1), row(2)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_max_abs_with_times() {
        let mut e = Envelope::new(true);
        for (t, v) in [(0.1, 1.0), (0.2, -3.0), (0.3, 2.0), (0.4, -1.0)] {
            e.update(t, &[v]);
        }
        let [lo, hi, ab] = e.rows();
        assert_eq!(lo, vec![0.2, -3.0]);
        assert_eq!(hi, vec![0.3, 2.0]);
        assert_eq!(ab, vec![0.2, 3.0]);
        let mut e = Envelope::new(false);
        e.update(0.0, &[-2.0, 5.0]);
        e.update(1.0, &[4.0, 6.0]);
        assert_eq!(e.rows(), [vec![-2.0, 5.0], vec![4.0, 6.0], vec![4.0, 6.0]]);
    }
}
