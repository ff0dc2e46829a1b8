use super::invalid;
use seisfe_kernel::{AnalysisError, Integrator, StepState, SystemOps, TangentCoefficients};

/// The explicit alpha operator-splitting scheme (Nakashima 1990), as UI-SIMCOR uses it
/// (Eq. 2.2-2.8): predictor `d~ = d_n + dt v_n + dt^2/2 (1 - 2 beta) a_n`,
/// `v~ = v_n + dt (1 - gamma) a_n` (Eq. 2.3); restoring force `r(d) ~ r~(d~) + K_I (d - d~)`
/// with the initial stiffness (Eq. 2.5); one linear solve `M^ a_{n+1} = f^_{n+1}` per step
/// with `M^ = M + gamma dt (1+alpha) C + beta dt^2 (1+alpha) K_I` (Eq. 2.6-2.8); corrector
/// Eq. 2.4. `alpha` in [-1/3, 0] (Hilber's sign), `beta = (1 - alpha)^2 / 4`,
/// `gamma = (1 - 2 alpha) / 2`. No iteration: elements are evaluated and committed at the
/// predictor displacement.
///
/// The alpha-weighted terms of Eq. 2.2 are carried by `e_n = f_n - C v_n - r_n`, the
/// unbalance without inertia at the end of the last step; Eq. 2.2 gives
/// `M a_{n+1} = (1+alpha) e_{n+1} - alpha e_n`, so the right-hand side of Eq. 2.6 is
/// `(1+alpha) R(d~, v~) - alpha e_n` with `R` the kernel's unbalance at the predictor.
#[derive(Clone, Debug)]
pub struct AlphaOs {
    alpha: f64,
    gamma: f64,
    beta: f64,
    /// `e_n` (equation space).
    e: Vec<f64>,
    /// The unbalance at the predictor of the current step.
    r_pred: Vec<f64>,
    /// `M a_{n+1}` work vector.
    ma: Vec<f64>,
}

impl AlphaOs {
    /// With `alpha` in [-1/3, 0] (0: no numerical damping).
    pub fn new(alpha: f64) -> Result<Self, AnalysisError> {
        if !(-1.0 / 3.0 - 1e-12..=0.0).contains(&alpha) {
            return Err(invalid(
                "integrator AlphaOS",
                format!("alpha must lie in [-1/3, 0], got {alpha}"),
            ));
        }
        Ok(Self {
            alpha,
            gamma: (1.0 - 2.0 * alpha) / 2.0,
            beta: (1.0 - alpha).powi(2) / 4.0,
            e: Vec::new(),
            r_pred: Vec::new(),
            ma: Vec::new(),
        })
    }

    /// `alpha` (Hilber's sign, in [-1/3, 0]).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// `beta = (1 - alpha)^2 / 4` of the corrector, Eq. 2.4.
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// `gamma = (1 - 2 alpha) / 2` of the corrector, Eq. 2.4.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
}

impl AlphaOs {
    /// `(alpha, beta, gamma)`.
    pub(crate) fn parameters(&self) -> (f64, f64, f64) {
        (self.alpha, self.beta, self.gamma)
    }
}

/// The predictor of Eq. 2.3: `u = u_c + dt v_c + dt^2/2 (1 - 2 beta) a_c`,
/// `v = v_c + dt (1 - gamma) a_c`.
pub(crate) fn predictor(
    (beta, gamma): (f64, f64),
    dt: f64,
    (u_c, v_c, a_c): (&[f64], &[f64], &[f64]),
    u: &mut [f64],
    v: &mut [f64],
) {
    let cu = dt * dt / 2.0 * (1.0 - 2.0 * beta);
    let cv = dt * (1.0 - gamma);
    for i in 0..u.len() {
        u[i] = u_c[i] + dt * v_c[i] + cu * a_c[i];
        v[i] = v_c[i] + cv * a_c[i];
    }
}

/// The corrector of Eq. 2.4 for an acceleration increment `delta` (from the predictor's
/// zero acceleration, `delta = a_{n+1}`).
pub(crate) fn corrector(
    (beta, gamma): (f64, f64),
    dt: f64,
    delta: &[f64],
    (u, v, a): (&mut [f64], &mut [f64], &mut [f64]),
) {
    for (i, &d) in delta.iter().enumerate() {
        a[i] += d;
        u[i] += beta * dt * dt * d;
        v[i] += gamma * dt * d;
    }
}

/// The carried unbalance `e_{n+1} = (M a_{n+1} + alpha e_n) / (1 + alpha)`, in place.
pub(crate) fn carry_unbalance(alpha: f64, ma: &[f64], e: &mut [f64]) {
    for (e, &m) in e.iter_mut().zip(ma) {
        *e = (m + alpha * *e) / (1.0 + alpha);
    }
}

/// The right-hand side of Eq. 2.6 from the unbalance `r` at the predictor, in place:
/// `(1 + alpha) r - alpha e_n`.
pub(crate) fn right_hand_side(alpha: f64, e: &[f64], r: &mut [f64]) {
    for (r, &e) in r.iter_mut().zip(e) {
        *r = (1.0 + alpha) * *r - alpha * e;
    }
}

impl Integrator for AlphaOs {
    seisfe_kernel::serde_state!(e, r_pred, ma);
    fn name(&self) -> &'static str {
        "AlphaOS"
    }
    fn is_explicit(&self) -> bool {
        true
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        let n = st.u.len();
        if self.e.len() != n {
            // e_0 = M a_0 (equilibrium at the start)
            self.e = vec![0.0; n];
            ops.mass_product(&st.a_c, &mut self.e);
            self.r_pred = vec![0.0; n];
        }
        predictor(
            (self.beta, self.gamma),
            dt,
            (&st.u_c, &st.v_c, &st.a_c),
            &mut st.u,
            &mut st.v,
        );
        st.a.iter_mut().for_each(|a| *a = 0.0);
        st.time = st.time_c + dt;
        st.eval_at_trial();
        Ok(())
    }
    fn coefficients(&self, st: &StepState) -> TangentCoefficients {
        let dt = st.dt;
        TangentCoefficients {
            stiffness: self.beta * dt * dt * (1.0 + self.alpha),
            damping: self.gamma * dt * (1.0 + self.alpha),
            mass: 1.0,
            initial_stiffness: true,
        }
    }
    fn right_hand_side(&mut self, _st: &StepState, residual: &mut [f64]) {
        self.r_pred.copy_from_slice(residual);
        right_hand_side(self.alpha, &self.e, residual);
    }
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        let StepState { u, v, a, dt, .. } = st;
        corrector((self.beta, self.gamma), *dt, delta, (u, v, a));
        Ok(())
    }
    fn commit(&mut self, st: &StepState, ops: &mut dyn SystemOps) {
        // e_{n+1} = (M a_{n+1} + alpha e_n) / (1 + alpha)
        self.ma.resize(st.a.len(), 0.0);
        ops.mass_product(&st.a, &mut self.ma);
        carry_unbalance(self.alpha, &self.ma, &mut self.e);
    }
}
