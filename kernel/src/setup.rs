//! Building an [`AnalysisSetup`]: the four parts every analysis names, defaults for the rest,
//! and `with_*` to change any part. The kernel knows no concrete integrator, algorithm, test
//! or solver; OpenSees's defaults for them come from `seisfe_solvers::setup`.

use crate::algorithm::{Algorithm, ConvergenceTest};
use crate::analysis::{AnalysisSetup, FallbackPolicy};
use crate::integrator::Integrator;
use crate::linear::LinearSolver;
use crate::numbering::Numberer;

impl AnalysisSetup {
    /// A setup from its integrator, algorithm, test and solver, with RCM numbering (the
    /// OpenSees default numberer), no fallback algorithms and the default
    /// [`FallbackPolicy`] (halve a failed step up to 4 times).
    pub fn new(
        integrator: Box<dyn Integrator>,
        algorithm: Box<dyn Algorithm>,
        test: Box<dyn ConvergenceTest>,
        solver: Box<dyn LinearSolver>,
    ) -> Self {
        Self {
            integrator,
            algorithm,
            fallback_algorithms: Vec::new(),
            test,
            solver,
            numberer: Numberer::default(),
            policy: FallbackPolicy::default(),
        }
    }

    /// With another integrator.
    pub fn with_integrator(mut self, integrator: Box<dyn Integrator>) -> Self {
        self.integrator = integrator;
        self
    }

    /// With another primary algorithm.
    pub fn with_algorithm(mut self, algorithm: Box<dyn Algorithm>) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// With the algorithms tried, in order, when the primary one fails.
    pub fn with_fallbacks(mut self, algorithms: Vec<Box<dyn Algorithm>>) -> Self {
        self.fallback_algorithms = algorithms;
        self
    }

    /// With another convergence test.
    pub fn with_test(mut self, test: Box<dyn ConvergenceTest>) -> Self {
        self.test = test;
        self
    }

    /// With another linear solver.
    pub fn with_solver(mut self, solver: Box<dyn LinearSolver>) -> Self {
        self.solver = solver;
        self
    }

    /// With another DOF numbering.
    pub fn with_numberer(mut self, numberer: Numberer) -> Self {
        self.numberer = numberer;
        self
    }

    /// With another fallback policy.
    pub fn with_policy(mut self, policy: FallbackPolicy) -> Self {
        self.policy = policy;
        self
    }
}
