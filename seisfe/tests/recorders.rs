//! Recorders flush every committed step: a run that stops halfway leaves a CSV with every
//! committed step, readable while the recorder is still alive.

use seisfe::models::shear_building;
use seisfe::prelude::*;

#[test]
fn csv_keeps_every_committed_step_when_the_run_stops() {
    let mut d = shear_building(&[100.0, 100.0], &[2.0e5, 1.5e5], 0.02, 0.1, None).unwrap();
    // ground acceleration that turns NaN after t = 0.1: the 11th step fails
    let ag = |t: f64| {
        if t > 0.1 + 1e-12 {
            f64::NAN
        } else {
            2.0 * (10.0 * t).sin()
        }
    };
    d.add_pattern(LoadPattern::UniformExcitation {
        tag: 1,
        dir: 0,
        accel: Box::new(FnSeries::new("ag", ag)),
    })
    .unwrap();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("seisfe-rec-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("roof.csv");
    let header = NodeRecorder::header(&[NodeTag(1), NodeTag(2)], &[0], NodeQuantity::Disp);
    let mut disp = NodeRecorder::new(
        &d,
        vec![NodeTag(1), NodeTag(2)],
        vec![0],
        NodeQuantity::Disp,
        Sink::csv(&path, &header).unwrap(),
    )
    .unwrap();
    let mut drift =
        DriftRecorder::new(&d, &[(NodeTag(1), NodeTag(2))], 0, 0, false, Sink::memory()).unwrap();
    let mut an = Analysis::new(
        AnalysisSetup::new(
            Box::new(Newmark::average_acceleration()),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-12, 10).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain)
        .with_policy(FallbackPolicy {
            try_algorithms: false,
            max_halvings: 0,
        }),
    );
    let err = an
        .analyze(&mut d, 100, 0.01, &mut [&mut disp, &mut drift])
        .unwrap_err();
    assert!(
        matches!(err, AnalysisError::NotConverged { .. }) && err.to_string().contains("non-finite"),
        "{err}"
    );
    // the file is complete while `disp` is still alive (no drop, no explicit flush)
    let text = std::fs::read_to_string(&path).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(text.lines().next().unwrap(), "time,node1_disp1,node2_disp1");
    assert_eq!(rows.len(), 10, "every committed step, and only those");
    assert!((rows[9][0] - 0.1).abs() < 1e-12);
    let u2 = d.node_disp(NodeTag(2), 0).unwrap();
    assert!(
        (rows[9][2] - u2).abs() <= 1e-11 * u2.abs(),
        "last row is the committed state"
    );
    // the drift recorder saw the same states: drift = u2 - u1 at every step
    for (r, dr) in rows.iter().zip(drift.sink.rows()) {
        assert!((dr[1] - (r[2] - r[1])).abs() <= 1e-12 * r[2].abs().max(1e-30));
    }
    assert!(rows[9][2].abs() > 0.0);
}
