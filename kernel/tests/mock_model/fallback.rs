//! The fallback policy of [`Analysis::step`]: fallback algorithms in order, then halving of
//! the step, with the report of every fallback taken.

use crate::mocks::{Bilinear, Tanh};
use seisfe_kernel::{
    Analysis, AnalysisError, AnalysisSetup, Domain, EleTag, FallbackPolicy, LinearSeries,
    LoadPattern, NodeTag, Numberer,
};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{LoadControl, ModifiedNewton, Newton, NormTest, TangentChoice};

/// Node 1 fixed at x = 0, node 2 at x = 1 carrying `LinearSeries(1) * load`: in load control
/// the load factor is the force on node 2.
fn bar(element: impl FnOnce(Domain) -> Domain) -> Domain {
    let mut d = Domain::new(1, 1).unwrap();
    d.add_node(NodeTag(1), &[0.0]).unwrap();
    d.add_node(NodeTag(2), &[1.0]).unwrap();
    d.fix(NodeTag(1), &[true]).unwrap();
    let load = d.nodal_load(NodeTag(2), &[1.0]).unwrap();
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![load],
        constant: None,
    })
    .unwrap();
    element(d)
}

fn nodes(d: &Domain) -> [seisfe_kernel::NodeIdx; 2] {
    [
        d.node_idx(NodeTag(1), "test").unwrap(),
        d.node_idx(NodeTag(2), "test").unwrap(),
    ]
}

/// A linear spring (k = 100) that cannot move more than 0.3 in one trial.
fn brittle_bar() -> Domain {
    bar(|mut d| {
        let e = Bilinear::new(nodes(&d), 100.0, f64::INFINITY, 0.0).with_max_step(0.3);
        d.add_element(EleTag(1), Box::new(e)).unwrap();
        d
    })
}

fn load_control(d_lambda: f64, policy: FallbackPolicy) -> AnalysisSetup {
    AnalysisSetup::new(
        Box::new(LoadControl::new(d_lambda).unwrap()),
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-12, 20).unwrap()),
        Box::new(DenseLu::new()),
    )
    .with_numberer(Numberer::Plain)
    .with_policy(policy)
}

fn halvings(max_halvings: usize) -> FallbackPolicy {
    FallbackPolicy {
        try_algorithms: true,
        max_halvings,
    }
}

#[test]
fn a_step_too_large_is_halved_until_it_converges() {
    // a load of 100 moves the tip by 1 = 100 / k: the full step (1.0) and its halves (0.5)
    // exceed the element's 0.3, quarters (0.25) do not; each half is halved in turn
    let mut d = brittle_bar();
    let mut analysis = Analysis::new(load_control(100.0, halvings(4)));
    let report = analysis.step(&mut d, 1.0).unwrap();
    let events: Vec<(f64, bool)> = report
        .fallbacks
        .iter()
        .map(|e| (e.time, e.description.ends_with("step halved to 0.5")))
        .collect();
    assert_eq!(events, vec![(100.0, true), (50.0, false), (100.0, false)]);
    for e in &report.fallbacks[1..] {
        assert!(e.description.ends_with("step halved to 0.25"));
    }
    assert!(report.fallbacks[0].description.contains("element 1"));
    // the four quarter steps are committed; the spring is linear so the tip is at P / k
    assert_eq!(d.time(), 100.0);
    assert!((d.node_disp(NodeTag(2), 0).unwrap() - 1.0).abs() < 1e-12);
    let s = Bilinear::state(d.element(EleTag(1)).unwrap());
    assert_eq!(s.commits, 4);
    assert!((s.deformation - 1.0).abs() < 1e-12);
    // a step of 25 needs no fallback
    analysis.setup_mut().integrator = Box::new(LoadControl::new(25.0).unwrap());
    let report = analysis.step(&mut d, 1.0).unwrap();
    assert!(report.fallbacks.is_empty());
    assert!((d.node_disp(NodeTag(2), 0).unwrap() - 1.25).abs() < 1e-12);
}

#[test]
fn too_few_halvings_fail_and_leave_the_domain_as_committed() {
    for max_halvings in [0, 1] {
        let mut d = brittle_bar();
        let mut analysis = Analysis::new(load_control(100.0, halvings(max_halvings)));
        match analysis.step(&mut d, 1.0) {
            Err(AnalysisError::NotConverged { time, attempts, .. }) => {
                // the last attempt was the smallest step allowed: 100 / 2^max_halvings
                assert_eq!(time, 100.0 / f64::from(1 << max_halvings));
                assert!(attempts.contains("element 1"), "{attempts}");
            }
            other => panic!("expected NotConverged, got {other:?}"),
        }
        assert_eq!(d.time(), 0.0);
        assert_eq!(d.node_disp(NodeTag(2), 0).unwrap(), 0.0);
        let s = Bilinear::state(d.element(EleTag(1)).unwrap());
        assert_eq!(s.commits, 0);
        // every failed attempt was reverted: the full step and its first half, quarter...
        assert_eq!(s.reverts, max_halvings + 1);
    }
}

/// The softening spring `f = tanh(u)` (k = 1, fy = 1) under 0.99: `u = atanh(0.99)`.
fn softening_bar() -> Domain {
    bar(|mut d| {
        let e = Tanh::new(nodes(&d), 1.0, 1.0);
        d.add_element(EleTag(1), Box::new(e)).unwrap();
        d
    })
}

fn initial_stiffness_setup(policy: FallbackPolicy) -> AnalysisSetup {
    // the initial-stiffness iteration contracts by 1 - 1/cosh^2(2.65) = 0.98 per iteration
    // at the solution: 20 iterations are far too few, Newton needs 9
    load_control(0.99, policy)
        .with_algorithm(Box::new(ModifiedNewton::new(TangentChoice::Initial)))
        .with_fallbacks(vec![Box::new(Newton::default())])
        .with_test(Box::new(NormTest::norm_disp_incr(1e-10, 20).unwrap()))
}

#[test]
fn the_fallback_algorithm_converges_where_the_primary_fails() {
    let mut d = softening_bar();
    let mut analysis = Analysis::new(initial_stiffness_setup(halvings(0)));
    let report = analysis.step(&mut d, 1.0).unwrap();
    assert_eq!(report.fallbacks.len(), 1);
    let text = &report.fallbacks[0].description;
    assert!(
        text.starts_with("ModifiedNewton -initial: 20 iterations"),
        "{text}"
    );
    assert!(text.contains("; Newton converged in"), "{text}");
    assert!(report.iterations < 20);
    let u = d.node_disp(NodeTag(2), 0).unwrap();
    assert!((u - 0.99_f64.atanh()).abs() < 1e-10, "{u}");
}

#[test]
fn without_fallback_algorithms_the_primary_alone_fails() {
    let mut d = softening_bar();
    let policy = FallbackPolicy {
        try_algorithms: false,
        max_halvings: 0,
    };
    let mut analysis = Analysis::new(initial_stiffness_setup(policy));
    match analysis.step(&mut d, 1.0) {
        Err(AnalysisError::NotConverged { attempts, .. }) => {
            assert!(
                attempts.starts_with("ModifiedNewton -initial"),
                "{attempts}"
            );
            assert!(!attempts.contains("; Newton"), "{attempts}");
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    assert_eq!(d.node_disp(NodeTag(2), 0).unwrap(), 0.0);
}
