use super::{invalid, newmark_correct, newmark_predict};
use seisfe_kernel::{AnalysisError, Integrator, StepState, SystemOps, TangentCoefficients};

/// Generalized-alpha method in OpenSees's convention (`integrator GeneralizedAlpha alphaM
/// alphaF`): elements are evaluated at `u_{n+alphaF} = (1-alphaF) u_n + alphaF u_{n+1}` and
/// `v_{n+alphaF}`, loads at `t_n + alphaF dt`; the effective matrix is
/// `alphaF K + alphaF gamma/(beta dt) C + alphaM/(beta dt^2) M`. As OpenSees's
/// `GeneralizedAlpha` does, the predictor evaluates inertia at `a_{n+alphaM}` and every
/// correction at `a_{n+1}` (`GeneralizedAlpha::update` sets the nodes' trial acceleration to
/// `a_{n+1}`), and the converged step commits the elements at `u_{n+1}`
/// (`GeneralizedAlpha::commit`; done by the kernel for every integrator whose evaluation
/// state is not the trial state). These are OpenSees's numbers to round-off on a yielding
/// shear building (conformance suite). Defaults `gamma = 1/2 + alphaM - alphaF`,
/// `beta = (1 + alphaM - alphaF)^2 / 4`. `alphaM = alphaF = 1` is Newmark average
/// acceleration; `alphaM = 1` is HHT, for which the inertia rule makes no difference.
#[derive(Clone, Debug)]
pub struct GeneralizedAlpha {
    alpha_m: f64,
    alpha_f: f64,
    gamma: f64,
    beta: f64,
    name: &'static str,
}

/// Hilber-Hughes-Taylor (OpenSees `integrator HHT alpha`, `alpha` in [2/3, 1], 1 = Newmark):
/// the generalized-alpha method with `alphaM = 1`, `alphaF = alpha`,
/// `gamma = 3/2 - alpha`, `beta = (2 - alpha)^2 / 4`.
pub struct Hht;

impl Hht {
    /// HHT with OpenSees's `alpha` in [2/3, 1].
    #[allow(clippy::new_ret_no_self)]
    pub fn new(alpha: f64) -> Result<GeneralizedAlpha, AnalysisError> {
        if !(2.0 / 3.0 - 1e-12..=1.0).contains(&alpha) {
            return Err(invalid(
                "integrator HHT",
                format!(
                    "alpha must lie in [2/3, 1] (OpenSees convention, 1 = Newmark), got {alpha}"
                ),
            ));
        }
        let mut g = GeneralizedAlpha::new(1.0, alpha)?;
        g.name = "HHT";
        Ok(g)
    }
}

impl GeneralizedAlpha {
    /// With OpenSees's defaults for gamma and beta.
    pub fn new(alpha_m: f64, alpha_f: f64) -> Result<Self, AnalysisError> {
        let gamma = 0.5 + alpha_m - alpha_f;
        let beta = 0.25 * (1.0 + alpha_m - alpha_f).powi(2);
        Self::with_newmark(alpha_m, alpha_f, gamma, beta)
    }

    /// With explicit gamma and beta.
    pub fn with_newmark(
        alpha_m: f64,
        alpha_f: f64,
        gamma: f64,
        beta: f64,
    ) -> Result<Self, AnalysisError> {
        let ok = [alpha_m, alpha_f, gamma, beta]
            .iter()
            .all(|v| v.is_finite())
            && alpha_m > 0.0
            && alpha_f > 0.0
            && gamma > 0.0
            && beta > 0.0;
        if !ok {
            return Err(invalid(
                "integrator GeneralizedAlpha",
                format!("need positive alphaM, alphaF, gamma, beta; got {alpha_m}, {alpha_f}, {gamma}, {beta}"),
            ));
        }
        Ok(Self {
            alpha_m,
            alpha_f,
            gamma,
            beta,
            name: "GeneralizedAlpha",
        })
    }

    fn set_eval(&self, st: &mut StepState) {
        let (af, am) = (self.alpha_f, self.alpha_m);
        for i in 0..st.u.len() {
            st.u_eval[i] = (1.0 - af) * st.u_c[i] + af * st.u[i];
            st.v_eval[i] = (1.0 - af) * st.v_c[i] + af * st.v[i];
            st.a_eval[i] = (1.0 - am) * st.a_c[i] + am * st.a[i];
        }
        st.time_eval = st.time_c + af * st.dt;
    }
}

impl Integrator for GeneralizedAlpha {
    seisfe_kernel::no_state!();
    fn name(&self) -> &'static str {
        self.name
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        newmark_predict(st, self.gamma, self.beta, dt);
        self.set_eval(st);
        Ok(())
    }
    fn coefficients(&self, st: &StepState) -> TangentCoefficients {
        let dt = st.dt;
        TangentCoefficients {
            stiffness: self.alpha_f,
            damping: self.alpha_f * self.gamma / (self.beta * dt),
            mass: self.alpha_m / (self.beta * dt * dt),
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
        self.set_eval(st);
        // OpenSees's `GeneralizedAlpha::update` sets the nodes' trial acceleration to
        // a_{n+1}, not a_{n+alphaM} (only its predictor, `newStep`, uses a_{n+alphaM})
        st.a_eval.copy_from_slice(&st.a);
        Ok(())
    }
}
