//! A linear model is factored once per step size, whatever the algorithm, and gives the
//! exact Newmark solution; a nonlinear one is factored in every iteration; a symmetric
//! model is factored with `L D L^T` by the general solver.

use seisfe::kernel::{LinearSolver, SolveError, SparsityPattern};
use seisfe::prelude::*;
use seisfe::solvers::linear::{Storage, SymmetryAware};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

const M: f64 = 2.5;
const K: f64 = 1000.0;
const DT: f64 = 0.01;
const AG: f64 = 3.0;
const PERIOD: f64 = 0.7;

/// The general solver, counting its factorizations and remembering the symmetry hint.
struct Counting {
    inner: SymmetryAware,
    factors: Arc<AtomicUsize>,
    symmetric: Arc<AtomicUsize>,
}

impl LinearSolver for Counting {
    fn name(&self) -> &'static str {
        "counting"
    }
    fn set_symmetric(&mut self, symmetric: bool) {
        self.symmetric.store(symmetric as usize, Ordering::SeqCst);
        self.inner.set_symmetric(symmetric);
    }
    fn analyze(&mut self, pattern: &SparsityPattern) -> Result<(), SolveError> {
        self.inner.analyze(pattern)
    }
    fn factor(&mut self, values: &[f64]) -> Result<(), SolveError> {
        self.factors.fetch_add(1, Ordering::SeqCst);
        self.inner.factor(values)
    }
    fn solve(&mut self, b: &mut [f64]) -> Result<(), SolveError> {
        self.inner.solve(b)
    }
}

struct Run {
    disp: Vec<f64>,
    factors: usize,
    symmetric: bool,
    iterations: usize,
}

/// An SDOF of mass `M` on a zeroLength spring of `material`, under the ground acceleration
/// `AG sin(2 pi t / PERIOD)`, with Newmark average acceleration and Newton.
fn sdof(material: Box<dyn UniaxialMaterial>, steps: usize) -> Run {
    sdof_with_damping_from(material, steps, None)
}

/// As [`sdof`]; from step `switch.0` on, `rayleigh alphaM = switch.1` (mass-proportional:
/// it acts on the nodal mass whatever the element's `-doRayleigh`).
fn sdof_with_damping_from(
    material: Box<dyn UniaxialMaterial>,
    steps: usize,
    switch: Option<(usize, f64)>,
) -> Run {
    let mut d = Domain::new(1, 1).unwrap();
    d.add_node(NodeTag(1), &[0.0]).unwrap();
    d.add_node(NodeTag(2), &[0.0]).unwrap();
    d.fix(NodeTag(1), &[true]).unwrap();
    d.set_mass(NodeTag(2), &[M]).unwrap();
    let (nodes, coords) = d
        .element_nodes(EleTag(1), &[NodeTag(1), NodeTag(2)])
        .unwrap();
    let e = ZeroLength::new(
        &nodes,
        &coords,
        1,
        1,
        vec![material],
        &[1],
        Orientation::default(),
    )
    .unwrap();
    d.add_element(EleTag(1), Box::new(e)).unwrap();
    let series = TrigSeries::new(0.0, 1e9, PERIOD, AG).unwrap();
    d.add_pattern(LoadPattern::UniformExcitation {
        tag: 1,
        dir: 0,
        accel: Box::new(series),
    })
    .unwrap();
    let factors = Arc::new(AtomicUsize::new(0));
    let symmetric = Arc::new(AtomicUsize::new(0));
    let solver = Counting {
        inner: SymmetryAware::new(Storage::BySize),
        factors: factors.clone(),
        symmetric: symmetric.clone(),
    };
    let setup = AnalysisSetup::transient(1)
        .with_solver(Box::new(solver))
        .with_test(Box::new(NormTest::norm_disp_incr(1e-12, 20).unwrap()));
    let mut an = Analysis::new(setup);
    let mut disp = Vec::with_capacity(steps);
    let mut iterations = 0;
    for i in 0..steps {
        if let Some((at, alpha_m)) = switch {
            if i == at {
                d.set_rayleigh(Rayleigh {
                    alpha_m,
                    ..Default::default()
                })
                .unwrap();
            }
        }
        iterations += an.step(&mut d, DT).unwrap().iterations;
        disp.push(d.node_disp(NodeTag(2), 0).unwrap());
    }
    Run {
        disp,
        factors: factors.load(Ordering::SeqCst),
        symmetric: symmetric.load(Ordering::SeqCst) == 1,
        iterations,
    }
}

/// Newmark's average-acceleration recurrence for `M u'' + K u = -M a_g(t)` (Chopra,
/// Dynamics of Structures, Table 5.4.2), written out independently of the library.
fn newmark_by_hand(steps: usize) -> Vec<f64> {
    newmark_by_hand_damped_from(steps, (steps, 0.0))
}

/// As [`newmark_by_hand`] with the damping `c = alpha_m M` from step `switch.0` on.
fn newmark_by_hand_damped_from(steps: usize, switch: (usize, f64)) -> Vec<f64> {
    let (gamma, beta) = (0.5, 0.25);
    let ag = |t: f64| AG * (2.0 * std::f64::consts::PI * t / PERIOD).sin();
    let (mut u, mut v, mut a) = (0.0, 0.0, 0.0);
    let mut out = Vec::with_capacity(steps);
    for i in 1..=steps {
        let c = if i > switch.0 { switch.1 * M } else { 0.0 };
        let k_hat = K + gamma / (beta * DT) * c + M / (beta * DT * DT);
        let p = -M * ag(i as f64 * DT);
        let p_hat = p
            + M * (u / (beta * DT * DT) + v / (beta * DT) + (0.5 / beta - 1.0) * a)
            + c * (gamma / (beta * DT) * u
                + (gamma / beta - 1.0) * v
                + DT * (gamma / (2.0 * beta) - 1.0) * a);
        let u1 = p_hat / k_hat;
        let a1 = (u1 - u) / (beta * DT * DT) - v / (beta * DT) - (0.5 / beta - 1.0) * a;
        let v1 = v + DT * ((1.0 - gamma) * a + gamma * a1);
        (u, v, a) = (u1, v1, a1);
        out.push(u);
    }
    out
}

#[test]
fn linear_model_is_factored_once_and_matches_the_newmark_recurrence() {
    let steps = 300;
    let run = sdof(Box::new(Elastic::new(K).unwrap()), steps);
    assert_eq!(run.factors, 1, "one factorization for {steps} steps");
    assert!(
        run.iterations >= steps,
        "Newton still iterates to convergence"
    );
    assert!(run.symmetric, "a zeroLength spring is symmetric");
    let exact = newmark_by_hand(steps);
    let peak = exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, (u, e)) in run.disp.iter().zip(&exact).enumerate() {
        assert!(
            (u - e).abs() <= 1e-12 * peak,
            "step {}: {u} vs the recurrence's {e}",
            i + 1
        );
    }
}

#[test]
fn nonlinear_model_is_factored_in_every_iteration() {
    // yields at 30 % of the elastic peak: every Newton iteration forms and factors the
    // tangent
    let steps = 300;
    let peak = newmark_by_hand(steps)
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let steel = Steel01::new(0.3 * peak * K, K, 0.05).unwrap();
    let run = sdof(Box::new(steel), steps);
    assert_eq!(run.factors, run.iterations);
    // it yielded: the response differs from the elastic one
    let elastic = newmark_by_hand(steps);
    let differs = run
        .disp
        .iter()
        .zip(&elastic)
        .any(|(u, e)| (u - e).abs() > 0.01 * peak);
    assert!(differs, "the spring did not yield");
}

#[test]
fn changed_rayleigh_coefficients_are_factored_again() {
    let (steps, at, alpha_m) = (300, 120, 0.8);
    let run = sdof_with_damping_from(
        Box::new(Elastic::new(K).unwrap()),
        steps,
        Some((at, alpha_m)),
    );
    assert_eq!(
        run.factors, 2,
        "one factorization before and one after `rayleigh`"
    );
    let exact = newmark_by_hand_damped_from(steps, (at, alpha_m));
    let peak = exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, (u, e)) in run.disp.iter().zip(&exact).enumerate() {
        assert!(
            (u - e).abs() <= 1e-12 * peak,
            "step {}: {u} vs the recurrence's {e}",
            i + 1
        );
    }
}
