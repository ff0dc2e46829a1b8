use super::{invalid, newmark_correct, newmark_predict};
use seisfe_kernel::{AnalysisError, Integrator, StepState, SystemOps, TangentCoefficients};

/// Newmark's method (OpenSees `integrator Newmark gamma beta`), displacement form, implicit.
/// `gamma = 1/2, beta = 1/4` is the average acceleration method (unconditionally stable,
/// no numerical damping, conserves energy of linear systems).
#[derive(Clone, Debug)]
pub struct Newmark {
    gamma: f64,
    beta: f64,
}

impl Newmark {
    /// With `gamma > 0`, `beta > 0` (explicit `beta = 0` is [`super::CentralDifference`]).
    pub fn new(gamma: f64, beta: f64) -> Result<Self, AnalysisError> {
        if !(gamma > 0.0 && beta > 0.0 && gamma.is_finite() && beta.is_finite()) {
            return Err(invalid(
                "integrator Newmark",
                format!("need gamma > 0 and beta > 0, got gamma {gamma}, beta {beta}"),
            ));
        }
        Ok(Self { gamma, beta })
    }

    /// The average acceleration method `Newmark(1/2, 1/4)`.
    pub fn average_acceleration() -> Self {
        Self {
            gamma: 0.5,
            beta: 0.25,
        }
    }
}

impl Integrator for Newmark {
    seisfe_kernel::no_state!();
    fn name(&self) -> &'static str {
        "Newmark"
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        newmark_predict(st, self.gamma, self.beta, dt);
        st.eval_at_trial();
        Ok(())
    }
    fn coefficients(&self, st: &StepState) -> TangentCoefficients {
        let dt = st.dt;
        TangentCoefficients {
            stiffness: 1.0,
            damping: self.gamma / (self.beta * dt),
            mass: 1.0 / (self.beta * dt * dt),
            initial_stiffness: false,
        }
    }
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        newmark_correct(st, self.gamma, self.beta, delta);
        st.eval_at_trial();
        Ok(())
    }
}
