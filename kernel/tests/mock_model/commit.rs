//! Commit and revert through the analysis: a failed step leaves the committed element state,
//! the nodal response and the step state as they were, and the next step starts from them.

use crate::mocks::Bilinear;
use seisfe_kernel::{
    Analysis, AnalysisError, AnalysisSetup, Domain, EleTag, FallbackPolicy, LinearSeries,
    LoadPattern, NodeTag, Numberer,
};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{LoadControl, Newton, NormTest};

const K: f64 = 100.0;
const FY: f64 = 50.0;
const B: f64 = 0.1;

/// Tip displacement of the bilinear spring loaded monotonically to `p > FY`.
fn loaded(p: f64) -> f64 {
    FY / K + (p - FY) / (B * K)
}

fn set_increment(analysis: &mut Analysis, d_lambda: f64) {
    analysis.setup_mut().integrator = Box::new(LoadControl::new(d_lambda).unwrap());
}

#[test]
fn a_failed_step_is_reverted_and_the_analysis_goes_on_from_the_committed_state() {
    let mut d = Domain::new(1, 1).unwrap();
    let a = d.add_node(NodeTag(1), &[0.0]).unwrap();
    let b = d.add_node(NodeTag(2), &[1.0]).unwrap();
    d.fix(NodeTag(1), &[true]).unwrap();
    // a trial may move the spring by at most 10
    let spring = Bilinear::new([a, b], K, FY, B).with_max_step(10.0);
    d.add_element(EleTag(1), Box::new(spring)).unwrap();
    let load = d.nodal_load(NodeTag(2), &[1.0]).unwrap();
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![load],
        constant: None,
    })
    .unwrap();
    let setup = AnalysisSetup::new(
        Box::new(LoadControl::new(75.0).unwrap()),
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-12, 10).unwrap()),
        Box::new(DenseLu::new()),
    )
    .with_numberer(Numberer::Plain)
    .with_policy(FallbackPolicy {
        try_algorithms: true,
        max_halvings: 0,
    });
    let mut analysis = Analysis::new(setup);

    // load to 75 > FY: u = 0.5 + 25 / 10 = 3, plastic deformation u - P / K = 2.25
    analysis.step(&mut d, 1.0).unwrap();
    let u1 = loaded(75.0);
    assert!((u1 - 3.0).abs() < 1e-15);
    let check_committed = |d: &Domain| {
        assert_eq!(d.time(), 75.0);
        assert!((d.node_disp(NodeTag(2), 0).unwrap() - u1).abs() < 1e-12);
        assert!((d.node_reaction(NodeTag(1), 0).unwrap() + 75.0).abs() < 1e-9);
        let s = Bilinear::state(d.element(EleTag(1)).unwrap());
        assert!((s.deformation - u1).abs() < 1e-12);
        assert!((s.plastic - (u1 - 75.0 / K)).abs() < 1e-12);
        s
    };
    let after_first = check_committed(&d);
    assert_eq!(after_first.commits, 1);

    // 2000 more: the first Newton iteration (elastic tangent: the committed state lies on
    // the yield surface, unloading is elastic) moves the spring by 2000 / K = 20 > 10 and
    // the element fails; no fallback can help
    set_increment(&mut analysis, 2000.0);
    let e = analysis.step(&mut d, 1.0).unwrap_err();
    assert!(matches!(e, AnalysisError::NotConverged { .. }), "{e}");
    let after_failure = check_committed(&d);
    assert_eq!(after_failure.commits, 1);
    assert!(after_failure.reverts > after_first.reverts);

    // unload to 0 from the committed state: elastic, back by 75 / K to the plastic
    // deformation; a leaked trial state of the failed step would end elsewhere
    set_increment(&mut analysis, -75.0);
    analysis.step(&mut d, 1.0).unwrap();
    assert_eq!(d.time(), 0.0);
    let residual = u1 - 75.0 / K;
    assert!((d.node_disp(NodeTag(2), 0).unwrap() - residual).abs() < 1e-12);
    assert!(d.node_reaction(NodeTag(1), 0).unwrap().abs() < 1e-9);
    let s = Bilinear::state(d.element(EleTag(1)).unwrap());
    assert_eq!(s.commits, 2);
    assert!((s.plastic - residual).abs() < 1e-12);
}
