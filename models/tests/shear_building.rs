//! The Table 2.2 building of `ShearBuildingParams::default()` under a small roof load: the
//! stories are springs in series, so the roof moves `P sum(1 / k_i)` and story `i` drifts
//! `P / k_i` (elastic: the load is far below the first yield force `k_1 d_y`).

use seisfe_kernel::{Analysis, AnalysisSetup, LinearSeries, LoadPattern, NodeTag};
use seisfe_models::ShearBuildingParams;
use seisfe_solvers::setup::OpenSeesDefaults;

#[test]
fn roof_load_displaces_the_springs_in_series() {
    let p = ShearBuildingParams::default();
    let mut d = p.build().unwrap();
    let load = 100.0;
    let roof = NodeTag(p.masses.len() as u32);
    let loads = vec![d.nodal_load(roof, &[load]).unwrap()];
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads,
        constant: None,
    })
    .unwrap();
    let mut an = Analysis::new(AnalysisSetup::load_control(d.total_dofs(), 1.0).unwrap());
    an.analyze(&mut d, 1, 0.0, &mut []).unwrap();
    let expect: f64 = p.stiffness.iter().map(|k| load / k).sum();
    let u = d.node_disp(roof, 0).unwrap();
    assert!((u - expect).abs() < 1e-9 * expect, "{u} vs {expect}");
    for (i, k) in p.stiffness.iter().enumerate() {
        let drift = d.node_disp(NodeTag(i as u32 + 1), 0).unwrap()
            - d.node_disp(NodeTag(i as u32), 0).unwrap();
        assert!(
            (drift - load / k).abs() < 1e-9 * load / k,
            "story {}",
            i + 1
        );
    }
}
