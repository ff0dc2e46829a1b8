//! `AnalysisSetup::transient` and `load_control` carry OpenSees's defaults for an analysis
//! whose script names no strategy (OpenSees's "... default will be used" warnings: Newmark
//! 0.5 0.25 or LoadControl, Newton, NormUnbalance 1e-6 25, RCM), and `with_*` replaces one
//! part only.

use seisfe_kernel::{AnalysisSetup, FallbackPolicy, Numberer, SparsityPattern};
use seisfe_solvers::linear::DENSE_LIMIT;
use seisfe_solvers::setup::OpenSeesDefaults;
use seisfe_solvers::{Hht, KrylovNewton};

#[test]
fn transient_defaults_are_opensees_defaults() {
    let s = AnalysisSetup::transient(10);
    assert_eq!(s.integrator.name(), "Newmark");
    assert!(!s.integrator.is_static());
    assert_eq!(s.algorithm.name(), "Newton");
    assert_eq!(s.test.name(), "NormUnbalance");
    assert_eq!(s.numberer, Numberer::Rcm);
    assert!(s.fallback_algorithms.is_empty());
    assert_eq!(s.policy, FallbackPolicy::default());
    // the default system: dense below DENSE_LIMIT equations, sparse from it on, chosen
    // when the solver sees the pattern; LU unless the model is symmetric
    for (n, symmetric, name) in [
        (10, false, "DenseLu"),
        (DENSE_LIMIT, false, "SparseLu"),
        (10, true, "DenseLu (L D L^T: symmetric model)"),
        (DENSE_LIMIT, true, "SparseLu (L D L^T: symmetric model)"),
    ] {
        let mut solver = AnalysisSetup::transient(n).solver;
        solver.set_symmetric(symmetric);
        solver.analyze(&diagonal(n)).unwrap();
        assert_eq!(solver.name(), name);
    }
}

/// The pattern of an `n x n` diagonal matrix.
fn diagonal(n: usize) -> SparsityPattern {
    SparsityPattern::from_entries(n, (0..n).map(|i| (i, i)))
}

#[test]
fn load_control_is_static_and_with_replaces_one_part() {
    let s = AnalysisSetup::load_control(10, 0.1).unwrap();
    assert_eq!(s.integrator.name(), "LoadControl");
    assert!(s.integrator.is_static());
    assert!(AnalysisSetup::load_control(10, f64::NAN).is_err());
    let s = AnalysisSetup::transient(10)
        .with_integrator(Box::new(Hht::new(0.9).unwrap()))
        .with_fallbacks(vec![Box::new(KrylovNewton::default())])
        .with_numberer(Numberer::Plain);
    assert_eq!(s.integrator.name(), "HHT");
    assert_eq!(s.fallback_algorithms.len(), 1);
    assert_eq!(s.numberer, Numberer::Plain);
    assert_eq!(s.algorithm.name(), "Newton");
    assert_eq!(s.test.name(), "NormUnbalance");
}
