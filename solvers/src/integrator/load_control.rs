use super::adaptive::AdaptiveIncrement;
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
    increment: AdaptiveIncrement,
}

const NAME: &str = "integrator LoadControl";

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
        Ok(Self {
            increment: AdaptiveIncrement::new(
                NAME,
                [d_lambda, min_lambda, max_lambda],
                num_iter,
                0,
            )?,
        })
    }
}

impl Integrator for LoadControl {
    seisfe_kernel::serde_state!(increment);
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
        let d_lambda = self.increment.start_step();
        st.u.copy_from_slice(&st.u_c);
        st.v.iter_mut().for_each(|x| *x = 0.0);
        st.a.iter_mut().for_each(|x| *x = 0.0);
        // dt is the fraction of the increment (1 unless the step was subdivided)
        st.time = st.time_c + d_lambda * dt;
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
        self.increment.count_correction();
        st.eval_at_trial();
        Ok(())
    }
}
