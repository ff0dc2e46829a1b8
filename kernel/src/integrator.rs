//! The integrator trait: how trial (u, v, a) follow from the unknowns, which effective
//! matrix the step solves with, and where elements are evaluated.

use crate::assembler::TangentCoefficients;
use crate::error::AnalysisError;

/// State of the unknowns (equation space) during a step.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct StepState {
    /// Trial displacement at the end of the step.
    pub u: Vec<f64>,
    /// Trial velocity at the end of the step.
    pub v: Vec<f64>,
    /// Trial acceleration at the end of the step.
    pub a: Vec<f64>,
    /// Committed displacement (start of the step).
    pub u_c: Vec<f64>,
    /// Committed velocity.
    pub v_c: Vec<f64>,
    /// Committed acceleration.
    pub a_c: Vec<f64>,
    /// Displacement at which elements are evaluated (u for Newmark, u_{n+alpha} for HHT).
    pub u_eval: Vec<f64>,
    /// Velocity at which elements are evaluated.
    pub v_eval: Vec<f64>,
    /// Acceleration at which inertia is evaluated.
    pub a_eval: Vec<f64>,
    /// Committed time (start of the step). In static analysis: the load factor.
    pub time_c: f64,
    /// Trial time (end of the step).
    pub time: f64,
    /// Time at which loads are evaluated.
    pub time_eval: f64,
    /// Time step.
    pub dt: f64,
}

impl StepState {
    /// Zero state with `neq` unknowns.
    pub fn new(neq: usize) -> Self {
        let z = || vec![0.0; neq];
        Self {
            u: z(),
            v: z(),
            a: z(),
            u_c: z(),
            v_c: z(),
            a_c: z(),
            u_eval: z(),
            v_eval: z(),
            a_eval: z(),
            ..Default::default()
        }
    }

    /// Evaluation state equal to the trial state.
    pub fn eval_at_trial(&mut self) {
        self.u_eval.copy_from_slice(&self.u);
        self.v_eval.copy_from_slice(&self.v);
        self.a_eval.copy_from_slice(&self.a);
        self.time_eval = self.time;
    }

    /// Whether the evaluation state is the trial state (Newmark; not HHT or
    /// generalized-alpha, which evaluate at `t_{n+alpha}`).
    pub fn evaluates_at_trial(&self) -> bool {
        self.time_eval == self.time
            && self.u_eval == self.u
            && self.v_eval == self.v
            && self.a_eval == self.a
    }

    /// Trial state back to the committed state.
    pub fn revert(&mut self) {
        self.u.copy_from_slice(&self.u_c);
        self.v.copy_from_slice(&self.v_c);
        self.a.copy_from_slice(&self.a_c);
        self.time = self.time_c;
        self.eval_at_trial();
    }

    /// Accepts the trial state.
    pub fn commit(&mut self) {
        self.u_c.copy_from_slice(&self.u);
        self.v_c.copy_from_slice(&self.v);
        self.a_c.copy_from_slice(&self.a);
        self.time_c = self.time;
    }
}

/// Services of the system an integrator may call (solve with the factored effective matrix,
/// the reference load, mass products, equation lookup).
pub trait SystemOps {
    /// Solves with the current factorization, in place.
    fn solve(&mut self, b: &mut [f64]) -> Result<(), AnalysisError>;
    /// Reference load vector (equation space).
    fn reference_load(&mut self, out: &mut [f64]);
    /// `out = M x`.
    fn mass_product(&mut self, x: &[f64], out: &mut [f64]);
    /// Equation of a node DOF given by user tag and 0-based DOF, if it is a plain unknown.
    fn equation(&self, node: crate::NodeTag, dof: usize) -> Option<usize>;
}

/// A time (or load) stepping scheme. Static integrators set `time` to the load factor.
pub trait Integrator: Send {
    /// Name as in OpenSees.
    fn name(&self) -> &'static str;
    /// Static (no inertia, no damping) or transient.
    fn is_static(&self) -> bool {
        false
    }
    /// One linear solve per step, no iteration (alpha-OS, central difference).
    fn is_explicit(&self) -> bool {
        false
    }
    /// Checks parameters against the step about to be taken.
    fn validate(&self, _dt: f64) -> Result<(), AnalysisError> {
        Ok(())
    }
    /// Predictor: sets the trial and evaluation state for a step of size `dt` from the
    /// committed state.
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError>;
    /// Coefficients of the effective matrix for the unknown this integrator solves for.
    fn coefficients(&self, st: &StepState) -> TangentCoefficients;
    /// Turns the kernel's residual at the evaluation state into the right-hand side
    /// (default: unchanged).
    fn right_hand_side(&mut self, _st: &StepState, _residual: &mut [f64]) {}
    /// Whether the next [`Integrator::correct`] also applies the step's predictor
    /// (displacement control folds OpenSees's `newStep` predictor into its first
    /// correction), so that an algorithm that builds on its corrections (Krylov, Broyden)
    /// can start after it, as OpenSees's do.
    fn predictor_in_next_correction(&self) -> bool {
        false
    }
    /// Corrector: applies the solved increment `delta` of the unknown; may overwrite `delta`
    /// with the increment actually applied.
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError>;
    /// Called once the step has converged, before the state is committed.
    fn commit(&mut self, _st: &StepState, _ops: &mut dyn SystemOps) {}
    /// Writes the history this component needs to go on (its trial and committed state)
    /// for a checkpoint ([`crate::snapshot`]). The default refuses, naming the component.
    fn save_state(
        &self,
        _w: &mut crate::snapshot::StateWriter,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.name()))
    }
    /// Reads back what [`Integrator::save_state`] wrote into a component built with the same
    /// parameters; it then responds bit for bit as the saved one. The default refuses.
    fn restore_state(
        &mut self,
        _r: &mut crate::snapshot::StateReader<'_>,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.name()))
    }
}
