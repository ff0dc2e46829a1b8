//! Nonlinear solution algorithms and convergence tests (implemented in `seisfe-solvers`).

use crate::error::AnalysisError;

/// The nonlinear system of one step, as seen by an algorithm.
pub trait NonlinearSystem {
    /// Number of unknowns.
    fn neq(&self) -> usize;
    /// State determination at the current trial state, then the residual (right-hand side).
    fn residual(&mut self, r: &mut [f64]) -> Result<(), AnalysisError>;
    /// Assembles and factors the effective matrix (with the initial stiffness if `initial`).
    fn form_tangent(&mut self, initial: bool) -> Result<(), AnalysisError>;
    /// Solves with the last factored matrix, in place.
    fn solve(&mut self, b: &mut [f64]) -> Result<(), AnalysisError>;
    /// Applies an increment of the unknowns (through the integrator). The integrator may
    /// replace `delta` by the increment it actually applied (displacement control adds the
    /// load-factor part), so convergence tests see the true increment.
    fn increment(&mut self, delta: &mut [f64]) -> Result<(), AnalysisError>;
    /// Whether the next [`NonlinearSystem::increment`] also applies the integrator's
    /// predictor ([`crate::Integrator::predictor_in_next_correction`]).
    fn predictor_in_next_increment(&self) -> bool {
        false
    }
    /// Target time of the step (for messages).
    fn time(&self) -> f64;
}

/// Outcome of one convergence check.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TestStatus {
    /// Converged.
    Converged,
    /// Not yet; iterate again.
    Continue,
    /// Maximum iterations reached without convergence.
    Failed,
}

/// A convergence test with tolerance, maximum iterations and a record of the norms.
pub trait ConvergenceTest: Send {
    /// Name as in OpenSees.
    fn name(&self) -> &'static str;
    /// Starts a new step (clears the record).
    fn start(&mut self);
    /// Checks after an iteration with the residual it solved for and the increment.
    fn check(&mut self, residual: &[f64], delta: &[f64]) -> TestStatus;
    /// Iterations so far in this step.
    fn iterations(&self) -> usize;
    /// Norms of this step's iterations, in order.
    fn norms(&self) -> &[f64];
    /// Maximum iterations.
    fn max_iterations(&self) -> usize;
    /// A copy of the test for a fallback attempt.
    fn boxed_clone(&self) -> Box<dyn ConvergenceTest>;
}

/// Statistics of a converged step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Iterations used.
    pub iterations: usize,
    /// Final norm.
    pub norm: f64,
}

/// A nonlinear solution algorithm (Newton and its relatives).
pub trait Algorithm: Send {
    /// Name as in OpenSees (with options, e.g. "ModifiedNewton -initial").
    fn name(&self) -> String;
    /// Iterates the step to convergence. On failure returns `AnalysisError::NotConverged`
    /// describing the iterations and the last norm.
    fn solve_step(
        &mut self,
        sys: &mut dyn NonlinearSystem,
        test: &mut dyn ConvergenceTest,
    ) -> Result<StepStats, AnalysisError>;
}

/// The error an algorithm returns when its test fails.
pub fn not_converged(
    sys: &dyn NonlinearSystem,
    algorithm: &str,
    test: &dyn ConvergenceTest,
) -> AnalysisError {
    AnalysisError::NotConverged {
        time: sys.time(),
        attempts: format!(
            "{algorithm}: {} iterations, last {} norm {:e}",
            test.iterations(),
            test.name(),
            test.norms().last().copied().unwrap_or(f64::NAN)
        ),
        unbalance: None,
    }
}
