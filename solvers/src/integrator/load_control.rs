use super::invalid;
use seisfe_kernel::{AnalysisError, Integrator, StepState, SystemOps, TangentCoefficients};

/// Load control (OpenSees `integrator LoadControl dLambda <numIter minLambda maxLambda>`):
/// each step raises the load factor (the pseudo time of the load patterns) by `dLambda`.
///
/// With `numIter minLambda maxLambda` the increment adapts as in OpenSees's
/// `LoadControl::newStep`: before each step it is scaled by `numIter / n_last`, where `n_last`
/// is the number of corrections (Newton iterations) the previous step took, and clamped to
/// `[minLambda, maxLambda]`. Without them `minLambda = maxLambda = dLambda` (constant steps).
/// `dLambda = 0` is allowed: it holds the loads where they are (OpenSees scripts use it to keep
/// an axial load while a displacement-controlled analysis follows).
#[derive(Clone, Debug)]
pub struct LoadControl {
    d_lambda: f64,
    num_iter: f64,
    min_lambda: f64,
    max_lambda: f64,
    /// Corrections of the last step (starts at `num_iter`, so the first step is `dLambda`).
    last_iterations: f64,
    iterations: usize,
}

impl LoadControl {
    /// Constant increments `d_lambda` (finite; zero holds the load).
    pub fn new(d_lambda: f64) -> Result<Self, AnalysisError> {
        Self::adaptive(d_lambda, 1, d_lambda, d_lambda)
    }

    /// Adaptive increments (OpenSees `LoadControl dLambda numIter minLambda maxLambda`).
    /// `num_iter = 0` is taken as 1, as OpenSees does.
    pub fn adaptive(
        d_lambda: f64,
        num_iter: usize,
        min_lambda: f64,
        max_lambda: f64,
    ) -> Result<Self, AnalysisError> {
        let all_finite = [d_lambda, min_lambda, max_lambda]
            .iter()
            .all(|x| x.is_finite());
        if !all_finite {
            return Err(invalid(
                "integrator LoadControl",
                format!(
                    "dLambda, minLambda and maxLambda must be finite, got {d_lambda}, {min_lambda}, {max_lambda}"
                ),
            ));
        }
        if min_lambda > max_lambda {
            return Err(invalid(
                "integrator LoadControl",
                format!("minLambda {min_lambda} exceeds maxLambda {max_lambda}"),
            ));
        }
        let num_iter = num_iter.max(1) as f64;
        Ok(Self {
            d_lambda,
            num_iter,
            min_lambda,
            max_lambda,
            last_iterations: num_iter,
            iterations: 0,
        })
    }

    /// The increment the next step will start from (before its adaptive scaling).
    pub fn increment(&self) -> f64 {
        self.d_lambda
    }

    /// OpenSees's `numIter / n_last` scaling and clamping (0 corrections: the largest step).
    fn next_increment(&self) -> f64 {
        let scaled = if self.last_iterations > 0.0 {
            self.d_lambda * (self.num_iter / self.last_iterations)
        } else {
            self.max_lambda
        };
        scaled.clamp(self.min_lambda, self.max_lambda)
    }
}

impl Integrator for LoadControl {
    fn name(&self) -> &'static str {
        "LoadControl"
    }
    fn is_static(&self) -> bool {
        true
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        self.d_lambda = self.next_increment();
        self.last_iterations = 0.0;
        self.iterations = 0;
        st.u.copy_from_slice(&st.u_c);
        st.v.iter_mut().for_each(|x| *x = 0.0);
        st.a.iter_mut().for_each(|x| *x = 0.0);
        // dt is the fraction of the increment (1 unless the step was subdivided)
        st.time = st.time_c + self.d_lambda * dt;
        st.eval_at_trial();
        Ok(())
    }
    fn coefficients(&self, _: &StepState) -> TangentCoefficients {
        TangentCoefficients::STATIC
    }
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        for (u, d) in st.u.iter_mut().zip(delta.iter()) {
            *u += d;
        }
        self.iterations += 1;
        self.last_iterations = self.iterations as f64;
        st.eval_at_trial();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_and_zero_increments_are_accepted_and_non_finite_refused() {
        assert_eq!(LoadControl::new(0.1).unwrap().increment(), 0.1);
        assert_eq!(LoadControl::new(0.0).unwrap().next_increment(), 0.0);
        assert!(LoadControl::new(f64::NAN).is_err());
        assert!(LoadControl::adaptive(0.1, 4, 0.2, 0.1).is_err());
    }

    #[test]
    fn adaptive_increment_follows_opensees_rule() {
        // numIter 4, bounds [0.05, 1]: after a step of 2 corrections the increment doubles,
        // after 8 it halves, and it never leaves the bounds (LoadControl::newStep).
        let mut lc = LoadControl::adaptive(0.1, 4, 0.05, 1.0).unwrap();
        assert_eq!(lc.next_increment(), 0.1);
        lc.last_iterations = 2.0;
        assert!((lc.next_increment() - 0.2).abs() < 1e-15);
        lc.last_iterations = 8.0;
        assert!((lc.next_increment() - 0.05).abs() < 1e-15);
        lc.last_iterations = 100.0;
        assert_eq!(lc.next_increment(), 0.05);
        lc.d_lambda = 0.9;
        lc.last_iterations = 1.0;
        assert_eq!(lc.next_increment(), 1.0);
    }
}
