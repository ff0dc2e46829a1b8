use super::invalid;
use seisfe_kernel::{AnalysisError, Integrator, StepState, SystemOps, TangentCoefficients};

/// Central difference (OpenSees `integrator CentralDifference`), explicit:
/// `u_{n+1} = u_n + dt v_n + dt^2/2 a_n`, then
/// `(M + dt/2 C) a_{n+1} = f_{n+1} - r(u_{n+1}) - C (v_n + dt/2 a_n)`,
/// `v_{n+1} = v_n + dt/2 (a_n + a_{n+1})`. Stable for `omega_max dt <= 2` (dt <= T_min/pi).
/// Every free DOF needs mass (the analysis checks it and names the DOF otherwise).
#[derive(Clone, Debug, Default)]
pub struct CentralDifference;

impl CentralDifference {
    /// The scheme.
    pub fn new() -> Self {
        Self
    }
}

impl Integrator for CentralDifference {
    seisfe_kernel::no_state!();
    fn name(&self) -> &'static str {
        "CentralDifference"
    }
    fn is_explicit(&self) -> bool {
        true
    }
    fn validate(&self, dt: f64) -> Result<(), AnalysisError> {
        if dt > 0.0 {
            Ok(())
        } else {
            Err(invalid(
                "integrator CentralDifference",
                format!("dt must be positive, got {dt}"),
            ))
        }
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        for i in 0..st.u.len() {
            st.u[i] = st.u_c[i] + dt * st.v_c[i] + 0.5 * dt * dt * st.a_c[i];
            st.v[i] = st.v_c[i] + 0.5 * dt * st.a_c[i];
            st.a[i] = 0.0;
        }
        st.time = st.time_c + dt;
        st.eval_at_trial();
        Ok(())
    }
    fn coefficients(&self, st: &StepState) -> TangentCoefficients {
        TangentCoefficients {
            stiffness: 0.0,
            damping: 0.5 * st.dt,
            mass: 1.0,
            initial_stiffness: false,
        }
    }
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        let h = 0.5 * st.dt;
        for (i, &d) in delta.iter().enumerate() {
            st.a[i] += d;
            st.v[i] += h * d;
        }
        Ok(())
    }
}
