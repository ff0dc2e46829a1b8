use super::adaptive::AdaptiveIncrement;
use super::invalid;
use seisfe_kernel::{
    AnalysisError, Integrator, NodeTag, StepState, SystemOps, TangentCoefficients,
};

/// Displacement control (OpenSees `integrator DisplacementControl node dof dU`): the load
/// factor is an unknown chosen so that one DOF advances by `dU` per step. In each iteration
/// `K du_R = R` and `K du_P = P_ref` are solved and `dlambda` makes the controlled DOF's
/// increment `dU` (first iteration) or zero (later ones). The reference load is the sum of
/// the non-constant plain patterns times the rate of their series (1 for `Linear`).
///
/// With `numIter dUmin dUmax` (OpenSees `DisplacementControl node dof dU numIter dUmin dUmax`)
/// the increment adapts as in OpenSees's `DisplacementControl::newStep`: scaled by
/// `numIter / n_last` before each step and clamped to `[dUmin, dUmax]`, where `n_last` is the
/// number of Newton corrections of the previous step counted as OpenSees counts them (its
/// predictor, which this formulation folds into the first correction, not included).
#[derive(Clone, Debug)]
pub struct DisplacementControl {
    node: NodeTag,
    dof: usize,
    increment: AdaptiveIncrement,
    first: bool,
    p_ref: Vec<f64>,
    du_p: Vec<f64>,
}

impl DisplacementControl {
    /// Controls `dof` (0-based) of `node` with increment `du` per step.
    pub fn new(node: NodeTag, dof: usize, du: f64) -> Result<Self, AnalysisError> {
        Self::adaptive(node, dof, du, 1, du, du)
    }

    /// Adaptive increments between `du_min` and `du_max` aiming at `num_iter` corrections per
    /// step (`num_iter = 0` is taken as 1, as OpenSees does).
    pub fn adaptive(
        node: NodeTag,
        dof: usize,
        du: f64,
        num_iter: usize,
        du_min: f64,
        du_max: f64,
    ) -> Result<Self, AnalysisError> {
        Ok(Self {
            node,
            dof,
            // OpenSees's predictor is folded into the first correction: not counted
            increment: AdaptiveIncrement::new(
                "integrator DisplacementControl",
                [du, du_min, du_max],
                num_iter,
                1,
            )?,
            first: true,
            p_ref: Vec::new(),
            du_p: Vec::new(),
        })
    }

    /// Changes the increment (e.g. for the next leg of a cyclic protocol).
    pub fn set_increment(&mut self, du: f64) {
        self.increment.set(du);
    }
}

impl Integrator for DisplacementControl {
    seisfe_kernel::serde_state!(increment, first, p_ref, du_p);
    fn name(&self) -> &'static str {
        "DisplacementControl"
    }
    fn is_static(&self) -> bool {
        true
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        _dt: f64,
        _: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        st.u.copy_from_slice(&st.u_c);
        st.v.iter_mut().for_each(|x| *x = 0.0);
        st.a.iter_mut().for_each(|x| *x = 0.0);
        st.time = st.time_c;
        st.eval_at_trial();
        self.increment.start_step();
        self.first = true;
        Ok(())
    }
    fn coefficients(&self, _: &StepState) -> TangentCoefficients {
        TangentCoefficients::STATIC
    }
    fn predictor_in_next_correction(&self) -> bool {
        self.first
    }
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        let eq = ops.equation(self.node, self.dof).ok_or_else(|| {
            invalid(
                "integrator DisplacementControl",
                format!("{} DOF {} is not a free unknown", self.node, self.dof + 1),
            )
        })?;
        let n = delta.len();
        self.p_ref.resize(n, 0.0);
        self.du_p.resize(n, 0.0);
        ops.reference_load(&mut self.p_ref);
        self.du_p.copy_from_slice(&self.p_ref);
        ops.solve(&mut self.du_p)?;
        // st.dt is the fraction of the increment (1 unless the step was subdivided)
        let target = if self.first {
            self.increment.current() * st.dt
        } else {
            0.0
        };
        self.first = false;
        let denom = self.du_p[eq];
        if denom == 0.0 || !denom.is_finite() {
            return Err(invalid(
                "integrator DisplacementControl",
                format!(
                    "the reference load does not move {} DOF {}",
                    self.node,
                    self.dof + 1
                ),
            ));
        }
        let d_lambda = (target - delta[eq]) / denom;
        for i in 0..n {
            delta[i] += d_lambda * self.du_p[i];
            st.u[i] += delta[i];
        }
        st.time += d_lambda;
        st.eval_at_trial();
        self.increment.count_correction();
        Ok(())
    }
}
