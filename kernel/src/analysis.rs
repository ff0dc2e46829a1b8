//! Analysis drivers: static and transient stepping with a configurable fallback policy on a
//! failed step (next algorithm, then substeps), and the report of every fallback taken.

use crate::algorithm::{Algorithm, ConvergenceTest, NonlinearSystem, StepStats};
use crate::assembler::{Assembler, EvalContext, TangentCoefficients};
use crate::domain::Domain;
use crate::error::AnalysisError;
use crate::integrator::{Integrator, StepState, SystemOps};
use crate::linear::{LinearSolver, SolveError};
use crate::numbering::Numberer;
use crate::rayleigh::Rayleigh;
use crate::recorder::Recorder;
use crate::tags::NodeTag;

mod checkpoint;
pub use checkpoint::AnalysisState;

/// What to do when a step fails to converge.
#[derive(Clone, Debug, PartialEq)]
pub struct FallbackPolicy {
    /// Try the fallback algorithms (in order) before subdividing.
    pub try_algorithms: bool,
    /// How many times a failed step may be halved (0: never subdivide).
    pub max_halvings: usize,
}

impl Default for FallbackPolicy {
    fn default() -> Self {
        Self {
            try_algorithms: true,
            max_halvings: 4,
        }
    }
}

/// A fallback that was needed to complete a step.
#[derive(Clone, Debug, PartialEq)]
pub struct FallbackEvent {
    /// Target time of the step that failed first.
    pub time: f64,
    /// What failed and what was done, e.g. "Newton failed (...); KrylovNewton converged".
    pub description: String,
}

/// Report of one step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepReport {
    /// Iterations of the attempt that converged (summed over substeps).
    pub iterations: usize,
    /// Final norm of the last attempt.
    pub norm: f64,
    /// Fallbacks needed (empty when the primary algorithm converged).
    pub fallbacks: Vec<FallbackEvent>,
}

/// Report of many steps.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunReport {
    /// Steps completed.
    pub steps: usize,
    /// Total iterations.
    pub iterations: usize,
    /// Largest iteration count of a step.
    pub max_iterations: usize,
    /// Every fallback taken.
    pub fallbacks: Vec<FallbackEvent>,
}

/// The solution strategy of an analysis (OpenSees: integrator, algorithm, test, system).
pub struct AnalysisSetup {
    /// Time or load stepping scheme.
    pub integrator: Box<dyn Integrator>,
    /// Primary algorithm.
    pub algorithm: Box<dyn Algorithm>,
    /// Algorithms tried in order when the primary one fails (see [`FallbackPolicy`]).
    pub fallback_algorithms: Vec<Box<dyn Algorithm>>,
    /// Convergence test.
    pub test: Box<dyn ConvergenceTest>,
    /// Linear solver.
    pub solver: Box<dyn LinearSolver>,
    /// DOF numbering.
    pub numberer: Numberer,
    /// Fallback policy.
    pub policy: FallbackPolicy,
}

/// A static or transient analysis of a [`Domain`]. It holds the solution strategy and its
/// work space, never the domain: every call receives the domain it advances, so many models
/// run side by side.
///
/// A spring of stiffness `k` under a load `P` applied in ten load steps ends at `P / k`:
///
/// ```
/// use seisfe_kernel::faer::MatMut;
/// use seisfe_kernel::{Analysis, AnalysisSetup, Domain, EleTag, Element, ElementError};
/// use seisfe_kernel::{ElementTrial, LinearSeries, LoadPattern, NodeIdx, NodeTag};
/// use seisfe_solvers::setup::OpenSeesDefaults;
///
/// /// A linear 1-DOF spring between two nodes.
/// #[derive(Clone, Debug)]
/// struct Spring { nodes: [NodeIdx; 2], k: f64, force: [f64; 2] }
///
/// impl Element for Spring {
///     fn type_name(&self) -> &'static str { "spring" }
///     fn nodes(&self) -> &[NodeIdx] { &self.nodes }
///     fn ndf(&self) -> usize { 1 }
///     fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
///         let f = self.k * (trial.u[1] - trial.u[0]);
///         self.force = [-f, f];
///         Ok(())
///     }
///     fn resisting_force(&self) -> &[f64] { &self.force }
///     fn tangent(&self, mut m: MatMut<'_, f64>) {
///         let k = self.k;
///         m[(0, 0)] = k; m[(0, 1)] = -k; m[(1, 0)] = -k; m[(1, 1)] = k;
///     }
///     fn initial_stiffness(&self, m: MatMut<'_, f64>) { self.tangent(m) }
///     fn commit(&mut self) -> Result<(), ElementError> { Ok(()) }
///     fn revert(&mut self) {}
///     fn revert_to_start(&mut self) {}
/// }
///
/// let mut d = Domain::new(1, 1)?;
/// let a = d.add_node(NodeTag(1), &[0.0])?;
/// let b = d.add_node(NodeTag(2), &[1.0])?;
/// d.fix(NodeTag(1), &[true])?;
/// let spring = Spring { nodes: [a, b], k: 200.0, force: [0.0; 2] };
/// d.add_element(EleTag(1), Box::new(spring))?;
/// let load = d.nodal_load(NodeTag(2), &[10.0])?;
/// let series = Box::new(LinearSeries(1.0));
/// d.add_pattern(LoadPattern::Plain { tag: 1, series, loads: vec![load], constant: None })?;
/// // integrator LoadControl 0.1; analyze 10
/// let mut analysis = Analysis::new(AnalysisSetup::load_control(1, 0.1)?);
/// let report = analysis.analyze(&mut d, 10, 0.0, &mut [])?;
/// assert_eq!(report.steps, 10);
/// assert!((d.time() - 1.0).abs() < 1e-12);
/// assert!((d.node_disp(NodeTag(2), 0)? - 10.0 / 200.0).abs() < 1e-12);
/// assert!((d.node_reaction(NodeTag(1), 0)? + 10.0).abs() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Analysis {
    setup: AnalysisSetup,
    asm: Option<Assembler>,
    st: StepState,
    values: Vec<f64>,
    residual: Vec<f64>,
    factored: Option<FactorKey>,
    target_time: f64,
    parallel_threshold: Option<usize>,
}

/// A static analysis (LoadControl, DisplacementControl).
pub type StaticAnalysis = Analysis;
/// A transient analysis (Newmark, HHT, generalized-alpha, alpha-OS, central difference).
pub type TransientAnalysis = Analysis;

/// The system services an integrator may call.
struct Ops<'a> {
    asm: &'a mut Assembler,
    domain: &'a mut Domain,
    solver: &'a mut dyn LinearSolver,
    time: f64,
}

struct View<'a> {
    ops: Ops<'a>,
    st: &'a mut StepState,
    integrator: &'a mut dyn Integrator,
    values: &'a mut Vec<f64>,
    factored: &'a mut Option<FactorKey>,
}

/// What a reused factorization of a constant tangent depends on: the step size (through
/// the integrator's coefficients), whether it is the initial stiffness, and the Rayleigh
/// coefficients (the `rayleigh` command may change them between `analyze` calls).
#[derive(Clone, Copy, Debug, PartialEq)]
struct FactorKey {
    dt: f64,
    initial_stiffness: bool,
    rayleigh: Option<Rayleigh>,
    /// [`Domain::set_modal_damping`] calls so far.
    modal: u64,
}

fn solver_error(asm: &Assembler, domain: &Domain, time: f64, e: SolveError) -> AnalysisError {
    match e {
        SolveError::Singular { equation, .. } | SolveError::NotPositiveDefinite { equation }
            if equation < asm.dofs.neq =>
        {
            let (node, dof) = asm.dofs.dof_node[asm.dofs.eq_owner[equation]];
            AnalysisError::Singular {
                node: domain.node(node).tag,
                dof: dof + 1,
                time,
                source: e,
            }
        }
        source => AnalysisError::Solver { time, source },
    }
}

/// `e` with the [`Unbalance`](crate::diagnosis::Unbalance) of the current trial state when
/// it is a [`AnalysisError::NotConverged`] (the residual is evaluated once more for it).
fn with_unbalance(e: AnalysisError, view: &mut View<'_>, residual: &mut [f64]) -> AnalysisError {
    match e {
        AnalysisError::NotConverged {
            time,
            attempts,
            unbalance: None,
        } => {
            let unbalance = view.residual(residual).ok().and_then(|()| {
                crate::diagnosis::locate(view.ops.domain, &view.ops.asm.dofs, residual)
            });
            AnalysisError::NotConverged {
                time,
                attempts,
                unbalance: unbalance.map(Box::new),
            }
        }
        other => other,
    }
}

impl SystemOps for Ops<'_> {
    fn solve(&mut self, b: &mut [f64]) -> Result<(), AnalysisError> {
        let t = self.time;
        self.solver
            .solve(b)
            .map_err(|e| solver_error(self.asm, self.domain, t, e))?;
        if b.iter().any(|x| !x.is_finite()) {
            return Err(AnalysisError::NonFinite {
                what: "linear solution",
                time: t,
            });
        }
        Ok(())
    }
    fn reference_load(&mut self, out: &mut [f64]) {
        self.asm.reference_load(self.domain, self.time, out);
    }
    fn mass_product(&mut self, x: &[f64], out: &mut [f64]) {
        self.asm.mass_product(x, out);
    }
    fn equation(&self, node: NodeTag, dof: usize) -> Option<usize> {
        let idx = self.domain.node_idx(node, "equation").ok()?;
        if dof >= self.domain.node(idx).ndf {
            return None;
        }
        self.asm.dofs.equation_of(self.domain.dof_offset(idx) + dof)
    }
}

impl NonlinearSystem for View<'_> {
    fn neq(&self) -> usize {
        self.ops.asm.dofs.neq
    }
    fn residual(&mut self, r: &mut [f64]) -> Result<(), AnalysisError> {
        let dynamic = !self.integrator.is_static();
        let ctx = EvalContext {
            time: self.st.time_eval,
            dt: if dynamic { self.st.dt } else { 0.0 },
            dynamic,
        };
        let Ops { asm, domain, .. } = &mut self.ops;
        asm.set_trial(
            domain,
            &self.st.u_eval,
            &self.st.v_eval,
            &self.st.a_eval,
            ctx.time,
        );
        asm.evaluate(domain, ctx)?;
        asm.residual(domain, ctx, r);
        self.integrator.right_hand_side(self.st, r);
        if r.iter().any(|x| !x.is_finite()) {
            return Err(AnalysisError::NonFinite {
                what: "residual",
                time: self.st.time,
            });
        }
        Ok(())
    }
    fn form_tangent(&mut self, initial: bool) -> Result<(), AnalysisError> {
        let mut coef: TangentCoefficients = self.integrator.coefficients(self.st);
        coef.initial_stiffness |= initial;
        // the matrix cannot have changed since the last factorization when the integrator
        // asks for the initial stiffness or is explicit, or when every element has a
        // constant tangent (a linear model): the factors are reused, as with OpenSees's
        // `algorithm Linear`
        let constant = self.integrator.is_explicit()
            || coef.initial_stiffness
            || self.ops.asm.constant_tangent();
        let key = FactorKey {
            dt: self.st.dt,
            initial_stiffness: coef.initial_stiffness,
            rayleigh: self.ops.domain.rayleigh,
            modal: self.ops.domain.modal_generation,
        };
        if constant && *self.factored == Some(key) {
            return Ok(());
        }
        let Ops {
            asm,
            domain,
            solver,
            time,
        } = &mut self.ops;
        asm.assemble(domain, coef, self.values);
        solver
            .factor(self.values)
            .map_err(|e| solver_error(asm, domain, *time, e))?;
        *self.factored = constant.then_some(key);
        Ok(())
    }
    fn solve(&mut self, b: &mut [f64]) -> Result<(), AnalysisError> {
        self.ops.solve(b)
    }
    fn increment(&mut self, delta: &mut [f64]) -> Result<(), AnalysisError> {
        if delta.iter().any(|x| !x.is_finite()) {
            return Err(AnalysisError::NonFinite {
                what: "solution increment",
                time: self.st.time,
            });
        }
        self.integrator.correct(self.st, delta, &mut self.ops)
    }
    fn predictor_in_next_increment(&self) -> bool {
        self.integrator.predictor_in_next_correction()
    }
    fn time(&self) -> f64 {
        self.st.time
    }
}

impl Analysis {
    /// A new analysis with the given strategy. The model is numbered and the sparsity
    /// pattern analysed on the first step (and again whenever the domain changes).
    pub fn new(setup: AnalysisSetup) -> Self {
        Self {
            setup,
            asm: None,
            st: StepState::default(),
            values: Vec::new(),
            residual: Vec::new(),
            factored: None,
            target_time: 0.0,
            parallel_threshold: None,
        }
    }

    /// Element state determination runs in parallel (rayon) when the elements' total
    /// [`crate::Element::state_cost`] reaches `threshold` (default 64); `usize::MAX` keeps
    /// it on the calling thread, 0 always parallel. Results do not depend on it.
    pub fn set_parallel_threshold(&mut self, threshold: usize) {
        self.parallel_threshold = Some(threshold);
        if let Some(asm) = &mut self.asm {
            asm.set_parallel_threshold(threshold);
        }
    }

    /// The strategy, e.g. to change the algorithm between stages.
    pub fn setup_mut(&mut self) -> &mut AnalysisSetup {
        self.factored = None;
        &mut self.setup
    }

    /// The assembler of the current model (after the first step or [`Analysis::prepare`]).
    pub fn assembler(&self) -> Option<&Assembler> {
        self.asm.as_ref()
    }

    /// Numbers the model and analyses the pattern if the domain changed since the last call;
    /// the step state starts from the domain's committed response.
    pub fn prepare(&mut self, domain: &Domain) -> Result<(), AnalysisError> {
        if self
            .asm
            .as_ref()
            .is_some_and(|a| a.version() == domain.version())
        {
            return Ok(());
        }
        let mut asm = Assembler::new(domain, self.setup.numberer)?;
        if let Some(threshold) = self.parallel_threshold {
            asm.set_parallel_threshold(threshold);
        }
        self.setup.solver.set_symmetric(asm.symmetric_tangent());
        self.setup
            .solver
            .analyze(&asm.pattern)
            .map_err(|source| AnalysisError::Solver {
                time: domain.time(),
                source,
            })?;
        let neq = asm.dofs.neq;
        let mut st = StepState::new(neq);
        for eq in 0..neq {
            let owner = asm.dofs.eq_owner[eq];
            st.u_c[eq] = domain.disp[owner];
            st.v_c[eq] = domain.vel[owner];
            st.a_c[eq] = domain.accel[owner];
        }
        st.time_c = domain.time();
        st.revert();
        self.values = vec![0.0; asm.pattern.nnz()];
        self.residual = vec![0.0; neq];
        self.st = st;
        self.factored = None;
        if self.setup.integrator.is_explicit() {
            if let Some(&dof) = Self::massless(&asm, &self.setup).first() {
                let (node, d) = asm.dofs.dof_node[dof];
                return Err(AnalysisError::MasslessDof {
                    node: domain.node(node).tag,
                    dof: d + 1,
                    integrator: self.setup.integrator.name(),
                });
            }
        }
        self.asm = Some(asm);
        Ok(())
    }

    fn massless(asm: &Assembler, setup: &AnalysisSetup) -> Vec<usize> {
        // an explicit scheme without a stiffness term needs mass on every free DOF
        let coef = setup.integrator.coefficients(&StepState::default());
        if coef.stiffness != 0.0 {
            return Vec::new();
        }
        asm.massless_equations()
    }

    fn attempt(
        &mut self,
        domain: &mut Domain,
        which: usize,
        dt: f64,
    ) -> Result<StepStats, AnalysisError> {
        let asm = self.asm.as_mut().expect("prepared");
        let AnalysisSetup {
            integrator,
            algorithm,
            fallback_algorithms,
            test,
            solver,
            ..
        } = &mut self.setup;
        let mut residual = std::mem::take(&mut self.residual);
        let mut view = View {
            ops: Ops {
                asm,
                domain,
                solver: solver.as_mut(),
                time: 0.0,
            },
            st: &mut self.st,
            integrator: integrator.as_mut(),
            values: &mut self.values,
            factored: &mut self.factored,
        };
        view.integrator.validate(dt)?;
        view.st.dt = dt;
        view.integrator.predict(view.st, dt, &mut view.ops)?;
        view.ops.time = view.st.time;
        self.target_time = view.st.time;
        let result = if view.integrator.is_explicit() {
            (|| {
                view.residual(&mut residual)?;
                view.form_tangent(false)?;
                view.solve(&mut residual)?;
                view.increment(&mut residual)?;
                Ok(StepStats {
                    iterations: 1,
                    norm: 0.0,
                })
            })()
        } else {
            let alg = if which == 0 {
                algorithm.as_mut()
            } else {
                fallback_algorithms[which - 1].as_mut()
            };
            test.start();
            alg.solve_step(&mut view, test.as_mut())
                .map_err(|e| with_unbalance(e, &mut view, &mut residual))
        };
        let result = result.and_then(|stats| {
            view.integrator.commit(view.st, &mut view.ops);
            if !view.integrator.is_explicit() && !view.st.evaluates_at_trial() {
                // HHT and generalized-alpha iterate at u_{n+alpha}; as OpenSees's
                // `HHT::commit` / `GeneralizedAlpha::commit` do, the elements are updated at
                // the end-of-step response u_{n+1} before they commit, so the committed
                // material state (and the reactions) are those of u_{n+1}
                view.st.eval_at_trial();
                view.residual(&mut residual)?;
            }
            // bring the node state to the end of the step before committing
            let (t, st) = (view.st.time, &*view.st);
            view.ops
                .asm
                .set_trial(view.ops.domain, &st.u, &st.v, &st.a, t);
            Ok(stats)
        });
        self.residual = residual;
        result
    }

    fn algorithm_name(&self, which: usize) -> String {
        if self.setup.integrator.is_explicit() {
            return self.setup.integrator.name().to_string();
        }
        if which == 0 {
            self.setup.algorithm.name()
        } else {
            self.setup.fallback_algorithms[which - 1].name()
        }
    }

    fn commit(&mut self, domain: &mut Domain) -> Result<(), AnalysisError> {
        let asm = self.asm.as_mut().expect("prepared");
        asm.commit(domain, self.st.time)?;
        self.st.commit();
        Ok(())
    }

    fn revert(&mut self, domain: &mut Domain) {
        if let Some(asm) = self.asm.as_mut() {
            asm.revert(domain);
        }
        self.st.revert();
        self.factored = None;
    }

    /// One step with every algorithm of the policy; `Err` lists every attempt.
    fn step_with_algorithms(
        &mut self,
        domain: &mut Domain,
        dt: f64,
        events: &mut Vec<FallbackEvent>,
    ) -> Result<StepStats, AnalysisError> {
        let n_alg = if self.setup.policy.try_algorithms && !self.setup.integrator.is_explicit() {
            1 + self.setup.fallback_algorithms.len()
        } else {
            1
        };
        let mut failures = Vec::new();
        let mut last_unbalance = None;
        for which in 0..n_alg {
            match self.attempt(domain, which, dt) {
                Ok(stats) => {
                    self.commit(domain)?;
                    if !failures.is_empty() {
                        events.push(FallbackEvent {
                            time: self.st.time,
                            description: format!(
                                "{}; {} converged in {} iterations",
                                failures.join("; "),
                                self.algorithm_name(which),
                                stats.iterations
                            ),
                        });
                    }
                    return Ok(stats);
                }
                Err(AnalysisError::NotConverged {
                    attempts,
                    unbalance,
                    ..
                }) => {
                    self.revert(domain);
                    failures.push(attempts);
                    last_unbalance = unbalance;
                }
                Err(e @ (AnalysisError::Element { .. } | AnalysisError::NonFinite { .. })) => {
                    self.revert(domain);
                    failures.push(format!("{}: {e}", self.algorithm_name(which)));
                }
                Err(e) => {
                    self.revert(domain);
                    return Err(e);
                }
            }
        }
        Err(AnalysisError::NotConverged {
            time: self.target_time,
            attempts: failures.join("; "),
            unbalance: last_unbalance,
        })
    }

    fn step_recursive(
        &mut self,
        domain: &mut Domain,
        dt: f64,
        depth: usize,
        events: &mut Vec<FallbackEvent>,
    ) -> Result<StepStats, AnalysisError> {
        match self.step_with_algorithms(domain, dt, events) {
            Ok(s) => Ok(s),
            Err(AnalysisError::NotConverged { time, attempts, .. })
                if depth < self.setup.policy.max_halvings =>
            {
                events.push(FallbackEvent {
                    time,
                    description: format!("{attempts}; step halved to {}", dt / 2.0),
                });
                let a = self.step_recursive(domain, dt / 2.0, depth + 1, events)?;
                let b = self.step_recursive(domain, dt / 2.0, depth + 1, events)?;
                Ok(StepStats {
                    iterations: a.iterations + b.iterations,
                    norm: b.norm,
                })
            }
            Err(e) => Err(e),
        }
    }

    /// Advances the domain by one step of size `dt` (static analysis: `dt` is passed to the
    /// integrator, which may ignore it) with the fallback policy.
    pub fn step(&mut self, domain: &mut Domain, dt: f64) -> Result<StepReport, AnalysisError> {
        if !dt.is_finite() || dt < 0.0 || (dt == 0.0 && !self.setup.integrator.is_static()) {
            return Err(AnalysisError::InvalidParameter {
                object: "analyze".into(),
                reason: format!("time step must be positive and finite, got {dt}"),
            });
        }
        self.prepare(domain)?;
        // static integrators read dt as the fraction of their increment (halved on failure)
        let dt = if self.setup.integrator.is_static() {
            1.0
        } else {
            dt
        };
        let mut fallbacks = Vec::new();
        let stats = self.step_recursive(domain, dt, 0, &mut fallbacks)?;
        Ok(StepReport {
            iterations: stats.iterations,
            norm: stats.norm,
            fallbacks,
        })
    }

    /// `n` steps of size `dt`, recording after every committed step (OpenSees `analyze n dt`).
    /// Stops at the first failure, with everything committed so far recorded.
    pub fn analyze(
        &mut self,
        domain: &mut Domain,
        n: usize,
        dt: f64,
        recorders: &mut [&mut dyn Recorder],
    ) -> Result<RunReport, AnalysisError> {
        let mut report = RunReport::default();
        for _ in 0..n {
            let step = self.step(domain, dt)?;
            for r in recorders.iter_mut() {
                r.record(domain)?;
            }
            report.steps += 1;
            report.iterations += step.iterations;
            report.max_iterations = report.max_iterations.max(step.iterations);
            report.fallbacks.extend(step.fallbacks);
        }
        Ok(report)
    }
}
