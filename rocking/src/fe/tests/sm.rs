//! The spring model against OpenSees's SM (`reference/rock_sm`) and the Housner block.

use super::common::read_csv;
use super::{max_abs_diff, peak};
use crate::fe::{SpringModel, TransientOptions};
use crate::rigid::{rock, BlockState, RigidBlock};
use crate::RockingOptions;
use seisfe_kernel::TrigSeries;
use seisfe_motions::pulses::TypeA;
use seisfe_motions::G;

#[test]
fn sm_matches_opensees_over_the_whole_history_and_housner_peak() {
    let Some((header, cols)) = read_csv("reference/rock_sm/out/opensees_sm.csv") else {
        return;
    };
    assert_eq!(header[1], "theta_base");
    let block = RigidBlock::new(1.0, 4.0).unwrap();
    let sm = SpringModel::new(block, 40.0).unwrap();
    // summary.json: My = 392.40 kNm, c = 125.898 kNms, dI = 53.33 t m^2
    assert!((sm.yield_moment() - 392.4).abs() < 1e-9);
    assert!((sm.c - 125.898).abs() < 1e-3, "c = {}", sm.c);
    assert!((sm.rotational_mass() - 53.333333).abs() < 1e-5);
    let mut model = sm.build().unwrap();
    let h = model
        .run(
            Box::new(TrigSeries::new(0.0, 1.0, 1.0, 0.45 * G).unwrap()),
            &TransientOptions::new(1e-3, 10.0),
        )
        .unwrap();
    assert_eq!(h.t.len(), cols[0].len());
    let ref_peak = peak(&cols[1]);
    let d = max_abs_diff(&h.theta, &cols[1]);
    let d_top = max_abs_diff(&h.u_top, &cols[4]);
    eprintln!(
        "SM: peak {} vs OpenSees {ref_peak}; max |dtheta| {d:e} rad ({:.4} % of peak), max |du_top| {d_top:e}",
        h.peak(),
        100.0 * d / ref_peak
    );
    assert!(d < 0.01 * ref_peak, "history differs by {d} rad");
    // against Housner's block: OpenSees's SM peak is +5.1 % (reference/README.md)
    let pulse = TypeA::new(0.45 * G, 1.0).unwrap();
    let opts = RockingOptions::new(10.0).with_breakpoints(&[1.0]);
    let housner = rock(&block, &pulse, &BlockState::at_rest(0.0), &opts).unwrap();
    let rel = h.peak() / peak(&housner.theta) - 1.0;
    eprintln!("SM peak vs Housner {:+.2} %", 100.0 * rel);
    assert!(rel.abs() < 0.06);
}

/// Mirror symmetry (issue item 9): reversing the ground motion mirrors the SM's response.
#[test]
fn reversed_pulse_mirrors_the_sm_response() {
    let block = RigidBlock::new(1.0, 4.0).unwrap();
    let sm = SpringModel::new(block, 40.0).unwrap();
    let run = |ap: f64| {
        sm.build()
            .unwrap()
            .run(
                Box::new(TrigSeries::new(0.0, 1.0, 1.0, ap).unwrap()),
                &TransientOptions::new(1e-3, 3.0),
            )
            .unwrap()
    };
    let (a, b) = (run(0.45 * G), run(-0.45 * G));
    let p = peak(&a.theta);
    assert!(p > 0.1 * block.slenderness(), "no rocking: {p}");
    let d = a
        .theta
        .iter()
        .zip(&b.theta)
        .map(|(x, y)| (x + y).abs())
        .fold(0.0, f64::max);
    assert!(d < 1e-9 * p, "mirror defect {d} vs peak {p}");
}
