//! The adaptive increment shared by OpenSees's static integrators (`LoadControl dLambda
//! numIter min max`, `DisplacementControl node dof dU numIter min max`).

use super::invalid;
use seisfe_kernel::AnalysisError;
use serde::{Deserialize, Serialize};

/// An increment that OpenSees rescales before each step (`LoadControl::newStep`,
/// `DisplacementControl::newStep`): by `numIter / n_last`, `n_last` the corrections of the
/// previous step as OpenSees counts them, then clamped to `[min, max]`. Without the optional
/// triple, `min = max = incr` and the increment is constant.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) struct AdaptiveIncrement {
    incr: f64,
    num_iter: f64,
    min: f64,
    max: f64,
    /// Corrections of the current (or last) step.
    corrections: usize,
    /// Corrections that OpenSees does not count (1 where its predictor is folded into the
    /// first correction here).
    uncounted: usize,
    first_step: bool,
}

impl AdaptiveIncrement {
    /// Checks the parameters for `object` (`num_iter = 0` is taken as 1, as OpenSees does).
    pub(crate) fn new(
        object: &str,
        [incr, min, max]: [f64; 3],
        num_iter: usize,
        uncounted: usize,
    ) -> Result<Self, AnalysisError> {
        if ![incr, min, max].iter().all(|x| x.is_finite()) {
            return Err(invalid(
                object,
                format!("the increment and its bounds must be finite, got {incr}, {min}, {max}"),
            ));
        }
        if min > max {
            return Err(invalid(
                object,
                format!("the lower bound {min} exceeds the upper bound {max}"),
            ));
        }
        Ok(Self {
            incr,
            num_iter: num_iter.max(1) as f64,
            min,
            max,
            corrections: 0,
            uncounted,
            first_step: true,
        })
    }

    /// The increment of the current step.
    pub(crate) fn current(&self) -> f64 {
        self.incr
    }

    /// OpenSees's scaling for the next step; no correction at all gives the largest step
    /// (OpenSees divides by zero there).
    fn scaled(&self) -> f64 {
        if self.first_step {
            return self.incr;
        }
        let counted = match self.corrections {
            0 => return self.max,
            n => n.saturating_sub(self.uncounted).max(1) as f64,
        };
        (self.incr * (self.num_iter / counted)).clamp(self.min, self.max)
    }

    /// Starts a step: rescales the increment and resets the count.
    pub(crate) fn start_step(&mut self) -> f64 {
        self.incr = self.scaled();
        self.first_step = false;
        self.corrections = 0;
        self.incr
    }

    /// Counts one correction of the current step.
    pub(crate) fn count_correction(&mut self) {
        self.corrections += 1;
    }

    /// Sets the increment; the next step takes it as given (OpenSees `setDeltaLambda`).
    pub(crate) fn set(&mut self, incr: f64) {
        self.incr = incr;
        self.first_step = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn after(a: &mut AdaptiveIncrement, corrections: usize) -> f64 {
        a.start_step();
        for _ in 0..corrections {
            a.count_correction();
        }
        a.scaled()
    }

    #[test]
    fn constant_and_zero_increments_are_accepted_and_non_finite_refused() {
        let lc = |d| AdaptiveIncrement::new("LoadControl", [d, d, d], 1, 0);
        assert_eq!(lc(0.1).unwrap().current(), 0.1);
        assert_eq!(lc(0.0).unwrap().scaled(), 0.0);
        assert!(lc(f64::NAN).is_err());
        assert!(AdaptiveIncrement::new("LoadControl", [0.1, 0.2, 0.1], 4, 0).is_err());
    }

    #[test]
    fn adaptive_increment_follows_opensees_rule() {
        // numIter 4, bounds [0.05, 1]: after a step of 2 corrections the increment doubles,
        // after 8 it halves, and it never leaves the bounds (LoadControl::newStep).
        let mut a = AdaptiveIncrement::new("LoadControl", [0.1, 0.05, 1.0], 4, 0).unwrap();
        assert_eq!(a.scaled(), 0.1);
        assert!((after(&mut a, 2) - 0.2).abs() < 1e-15);
        let mut a = AdaptiveIncrement::new("LoadControl", [0.1, 0.05, 1.0], 4, 0).unwrap();
        assert!((after(&mut a, 8) - 0.05).abs() < 1e-15);
        assert_eq!(after(&mut a, 100), 0.05);
        a.set(0.9);
        assert_eq!(after(&mut a, 1), 1.0);
    }

    #[test]
    fn displacement_control_does_not_count_its_folded_predictor() {
        // 3 corrections here are OpenSees's predictor + 2 updates: numIter 4 doubles the step
        let mut a = AdaptiveIncrement::new("DisplacementControl", [0.1, 0.0, 1.0], 4, 1).unwrap();
        assert!((after(&mut a, 3) - 0.2).abs() < 1e-15);
    }
}
