use super::invalid;
use seisfe_kernel::{AnalysisError, Integrator, StepState, SystemOps, TangentCoefficients};

/// Load control (OpenSees `integrator LoadControl dLambda`): each step raises the load
/// factor (the pseudo time of the load patterns) by `dLambda`.
#[derive(Clone, Debug)]
pub struct LoadControl {
    d_lambda: f64,
}

impl LoadControl {
    /// With a finite increment. A zero increment (OpenSees's `integrator LoadControl 0.0`)
    /// keeps the load factor: each step finds equilibrium under the same loads, as scripts
    /// use it to hold a `Constant` pattern before a displacement-controlled analysis.
    pub fn new(d_lambda: f64) -> Result<Self, AnalysisError> {
        if !d_lambda.is_finite() {
            return Err(invalid(
                "integrator LoadControl",
                format!("dLambda must be finite, got {d_lambda}"),
            ));
        }
        Ok(Self { d_lambda })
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
        st.eval_at_trial();
        Ok(())
    }
}
