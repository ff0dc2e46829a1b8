//! `timeSeries Path -time {...} -values {...}` (or `-fileTime` / `-filePath`): load factors
//! at given, possibly unequal, times (OpenSees `PathTimeSeries`).

use seisfe::kernel::{ModelError, TimeSeries};

/// Load factors at given times, linearly interpolated; 0 before the first time and after
/// the last (or the last value with `-useLast`), as OpenSees's `PathTimeSeries::getFactor`.
#[derive(Clone, Debug)]
pub struct PathTimeSeries {
    times: Vec<f64>,
    values: Vec<f64>,
    factor: f64,
    start_time: f64,
    use_last: bool,
}

impl PathTimeSeries {
    /// A path through (`times[i]`, `values[i]`) scaled by `factor` (OpenSees `-factor`),
    /// shifted by `start_time` (`-startTime`), holding the last value with `use_last`.
    /// The times must be finite and non-decreasing, and as many as the values.
    pub fn new(
        times: Vec<f64>,
        values: Vec<f64>,
        factor: f64,
        start_time: f64,
        use_last: bool,
    ) -> Result<Self, ModelError> {
        let invalid = |reason: String| ModelError::Invalid {
            object: "timeSeries Path".into(),
            reason,
        };
        if values.is_empty() {
            return Err(invalid("no values".into()));
        }
        if times.len() != values.len() {
            return Err(invalid(format!(
                "{} times for {} values",
                times.len(),
                values.len()
            )));
        }
        if let Some(i) = times.iter().position(|t| !t.is_finite()) {
            return Err(invalid(format!("time {} is not finite", i + 1)));
        }
        if let Some(i) = times.windows(2).position(|w| w[1] < w[0]) {
            return Err(invalid(format!(
                "times must not decrease: time {} is {} after {}",
                i + 2,
                times[i + 1],
                times[i]
            )));
        }
        if !(factor.is_finite() && start_time.is_finite()) {
            return Err(invalid("factor and start time must be finite".into()));
        }
        Ok(Self {
            times,
            values,
            factor,
            start_time,
            use_last,
        })
    }
}

impl TimeSeries for PathTimeSeries {
    fn factor(&self, t: f64) -> f64 {
        let t = t - self.start_time;
        let n = self.times.len();
        if t < self.times[0] {
            return 0.0;
        }
        if t > self.times[n - 1] {
            return if self.use_last {
                self.factor * self.values[n - 1]
            } else {
                0.0
            };
        }
        // first i with times[i + 1] >= t
        let i = self.times.partition_point(|&x| x < t).saturating_sub(1);
        let (t0, t1) = (self.times[i], self.times[(i + 1).min(n - 1)]);
        let (v0, v1) = (self.values[i], self.values[(i + 1).min(n - 1)]);
        let v = if t1 > t0 {
            v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        } else {
            v1
        };
        self.factor * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_unequal_times_and_is_zero_outside() {
        let p = PathTimeSeries::new(vec![0.0, 1.0, 3.0], vec![0.0, 2.0, -2.0], 0.5, 0.0, false)
            .unwrap();
        assert_eq!(p.factor(-0.1), 0.0);
        assert!((p.factor(0.5) - 0.5).abs() < 1e-15);
        // halfway between (1, 2) and (3, -2): 0, a quarter of the way: 1
        assert!(p.factor(2.0).abs() < 1e-15);
        assert!((p.factor(1.5) - 0.5).abs() < 1e-15);
        assert_eq!(p.factor(3.5), 0.0);
        let held = PathTimeSeries::new(vec![0.0, 1.0], vec![1.0, 3.0], 1.0, 2.0, true).unwrap();
        assert_eq!(held.factor(1.0), 0.0, "before the start time");
        assert!((held.factor(2.5) - 2.0).abs() < 1e-15);
        assert_eq!(held.factor(10.0), 3.0);
    }

    #[test]
    fn rejects_mismatched_or_decreasing_times() {
        assert!(PathTimeSeries::new(vec![0.0], vec![1.0, 2.0], 1.0, 0.0, false).is_err());
        assert!(PathTimeSeries::new(vec![1.0, 0.0], vec![1.0, 2.0], 1.0, 0.0, false).is_err());
        assert!(PathTimeSeries::new(vec![], vec![], 1.0, 0.0, false).is_err());
    }
}
