//! A cantilever of corotational elastic beams under a tip moment M = 2 pi EI / L rolls up
//! into a full circle (Euler's elastica): the tip returns to the support.

use seisfe::elements::{ElasticBeamColumn, ElasticSection2d, GeomTransf, LineMass};
use seisfe::prelude::*;
use std::f64::consts::PI;

#[test]
fn tip_moment_rolls_the_cantilever_into_a_circle() {
    let (l, ei, ea, n) = (1.0, 2.0, 2.0e5, 20);
    let mut d = Domain::new(2, 3).unwrap();
    for i in 0..=n {
        d.add_node(NodeTag(i), &[l * i as f64 / n as f64, 0.0])
            .unwrap();
    }
    d.fix(NodeTag(0), &[true, true, true]).unwrap();
    for i in 0..n {
        let tag = EleTag(i + 1);
        let (nodes, coords) = d.element_nodes(tag, &[NodeTag(i), NodeTag(i + 1)]).unwrap();
        let section = ElasticSection2d {
            e: 1.0,
            a: ea,
            iz: ei,
        };
        let beam = ElasticBeamColumn::new_2d(
            &nodes,
            &coords,
            2,
            section,
            GeomTransf::Corotational,
            LineMass::None,
        )
        .unwrap();
        d.add_element(tag, Box::new(beam)).unwrap();
    }
    let m = 2.0 * PI * ei / l;
    let load = d.nodal_load(NodeTag(n), &[0.0, 0.0, m]).unwrap();
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![load],
        constant: None,
    })
    .unwrap();
    let steps = 40;
    let mut an = Analysis::new(AnalysisSetup::new(
        Box::new(LoadControl::new(1.0 / steps as f64).unwrap()),
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-10, 50).unwrap()),
        default_solver(3 * n as usize, false),
    ));
    for _ in 0..steps {
        an.step(&mut d, 0.0).unwrap();
    }
    let tip = NodeTag(n);
    let x = l + d.node_disp(tip, 0).unwrap();
    let y = d.node_disp(tip, 1).unwrap();
    let rot = d.node_disp(tip, 2).unwrap();
    assert!(
        (x * x + y * y).sqrt() < 1e-3 * l,
        "tip at ({x}, {y}), not back at the support"
    );
    assert!((rot - 2.0 * PI).abs() < 1e-6, "tip rotation {rot}");
    // half-way, the tip is at the top of the circle of radius L / (2 pi)
    let mid = NodeTag(n / 2);
    let ymid = d.node_disp(mid, 1).unwrap();
    assert!(
        (ymid - l / PI).abs() < 2e-3 * l,
        "mid node height {ymid} vs diameter {}",
        l / PI
    );
}
