//! Rotation of two horizontal components (fault-normal / fault-parallel): rotations by 0
//! and 90 degrees give the components back, the Arias intensity summed over both
//! components does not change under rotation, and the headers' azimuths are read.

use seisfe_motions::data::data_path;
use seisfe_motions::rotation::{component_azimuth, strike_of, HorizontalPair, STRIKES};
use seisfe_motions::{read_record, GroundMotion, MotionError, Units};

/// Two deterministic, uncorrelated-looking components.
fn pair(az1: f64, az2: f64) -> HorizontalPair {
    let n = 2001;
    let a: Vec<f64> = (0..n)
        .map(|i| (0.37 * i as f64).sin() * (-(i as f64) / 700.0).exp())
        .collect();
    let b: Vec<f64> = (0..n)
        .map(|i| 0.6 * (0.113 * i as f64 + 1.0).cos() + 0.1 * (1.9 * i as f64).sin())
        .collect();
    let g1 = GroundMotion::new(0.01, a, Units::G).unwrap();
    let g2 = GroundMotion::new(0.01, b, Units::G).unwrap();
    HorizontalPair::new(g1, az1, g2, az2).unwrap()
}

fn max_diff(a: &GroundMotion, b: &GroundMotion) -> f64 {
    a.accelerations()
        .iter()
        .zip(b.accelerations())
        .fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn rotation_by_0_and_90_degrees_returns_the_components() {
    for (az1, az2) in [(0.0, 90.0), (262.0, 352.0), (90.0, 0.0), (60.0, 330.0)] {
        let p = pair(az1, az2);
        let [(g1, _), (g2, _)] = p.components();
        assert!(max_diff(&p.along(az1).unwrap(), g1) < 1e-15);
        assert!(max_diff(&p.along(az2).unwrap(), g2) < 1e-15);
        // the opposite directions flip the sign
        let back = p.along(az1 + 180.0).unwrap().scaled(-1.0).unwrap();
        assert!(max_diff(&back, g1) < 1e-15);
    }
}

#[test]
fn the_issue_formula_holds_for_components_90_degrees_apart() {
    // a_FN = a1 cos(theta) + a2 sin(theta), theta = psi - phi1, phi2 = phi1 + 90
    let p = pair(262.0, 352.0);
    let [(g1, _), (g2, _)] = p.components();
    let theta = (323.0_f64 + 90.0 - 262.0).to_radians();
    let (fn_, _) = p.fault_normal_parallel(323.0).unwrap();
    for ((a, x), y) in fn_
        .accelerations()
        .iter()
        .zip(g1.accelerations())
        .zip(g2.accelerations())
    {
        assert!((a - (x * theta.cos() + y * theta.sin())).abs() < 1e-14);
    }
}

#[test]
fn arias_intensity_summed_over_both_components_is_invariant() {
    let p = pair(0.0, 90.0);
    let [(g1, _), (g2, _)] = p.components();
    let total = g1.arias_intensity() + g2.arias_intensity();
    for strike in [0.0, 17.0, 45.0, 122.0, 233.5, 323.0] {
        let (n, f) = p.fault_normal_parallel(strike).unwrap();
        let rotated = n.arias_intensity() + f.arias_intensity();
        assert!(
            ((rotated - total) / total).abs() < 1e-12,
            "strike {strike}: {rotated} vs {total}"
        );
    }
}

#[test]
fn azimuths_are_read_from_component_names() {
    assert_eq!(component_azimuth("N"), Some(0.0));
    assert_eq!(component_azimuth("e"), Some(90.0));
    assert_eq!(component_azimuth("W"), Some(270.0));
    assert_eq!(component_azimuth("090"), Some(90.0));
    assert_eq!(component_azimuth("-90"), Some(270.0));
    assert_eq!(component_azimuth("UP"), None);
}

#[test]
fn bad_pairs_are_refused() {
    let g = GroundMotion::new(0.01, vec![0.0, 1.0], Units::G).unwrap();
    let other_dt = GroundMotion::new(0.02, vec![0.0, 1.0], Units::G).unwrap();
    let err = HorizontalPair::new(g.clone(), 0.0, g.clone(), 45.0).unwrap_err();
    assert!(matches!(err, MotionError::InvalidParameter { .. }), "{err}");
    assert!(err.to_string().contains("orthogonal"));
    let err = HorizontalPair::new(g.clone(), 0.0, other_dt, 90.0).unwrap_err();
    assert!(err.to_string().contains("dt"));
    assert!(HorizontalPair::new(g.clone(), f64::NAN, g.clone(), 90.0).is_err());
    // no azimuth in the metadata of a generated motion
    assert!(HorizontalPair::from_headers(g.clone(), g).is_err());
}

#[test]
fn strikes_are_found_by_header_names() {
    assert_eq!(strike_of("Chi-Chi, Taiwan").unwrap().strike, 5.0);
    assert_eq!(strike_of("northridge-01").unwrap().strike, 122.0);
    assert!(strike_of("Loma Prieta").is_none());
    assert!(STRIKES.iter().all(|s| (0.0..360.0).contains(&s.strike)));
}

#[test]
fn newhall_components_from_their_headers() {
    let Ok(p360) = data_path("ground_motions/RSN1044_NORTHR_NWH360.AT2") else {
        return;
    };
    let Ok(p090) = data_path("ground_motions/RSN1044_NORTHR_NWH090.AT2") else {
        return;
    };
    let (n, e) = (read_record(p360).unwrap(), read_record(p090).unwrap());
    let p = HorizontalPair::from_headers(n, e).unwrap();
    let [(_, a1), (_, a2)] = p.components();
    assert_eq!((a1, a2), (0.0, 90.0));
    let event = p.components()[0].0.metadata().event.clone().unwrap();
    let strike = strike_of(&event).unwrap().strike;
    let (fn_, fp) = p.fault_normal_parallel(strike).unwrap();
    let [(g1, _), (g2, _)] = p.components();
    let total = g1.arias_intensity() + g2.arias_intensity();
    let rotated = fn_.arias_intensity() + fp.arias_intensity();
    assert!(((rotated - total) / total).abs() < 1e-12);
}
