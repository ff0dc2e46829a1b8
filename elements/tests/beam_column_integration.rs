//! Integration rules: closed-form nodes and weights, polynomial exactness, bad input.

use seisfe_elements::BeamIntegration;
use seisfe_kernel::ElementError;

/// `sum w_i xi_i^k` against `1 / (k + 1)`.
fn moment_error(rule: &BeamIntegration, k: i32) -> f64 {
    let q: f64 = rule
        .points()
        .iter()
        .zip(rule.weights())
        .map(|(x, w)| w * x.powi(k))
        .sum();
    (q - 1.0 / (k as f64 + 1.0)).abs()
}

#[test]
fn lobatto_five_points_closed_form() {
    let r = BeamIntegration::lobatto(5).unwrap();
    let s = (3.0_f64 / 7.0).sqrt();
    let x = [0.0, 0.5 * (1.0 - s), 0.5, 0.5 * (1.0 + s), 1.0];
    // Weights on [-1, 1]: 1/10, 49/90, 32/45, 49/90, 1/10; halved on [0, 1].
    let w = [0.05, 49.0 / 180.0, 16.0 / 45.0, 49.0 / 180.0, 0.05];
    for i in 0..5 {
        assert!((r.points()[i] - x[i]).abs() < 1e-15, "{:?}", r.points());
        assert!((r.weights()[i] - w[i]).abs() < 1e-15, "{:?}", r.weights());
    }
}

#[test]
fn legendre_three_points_closed_form() {
    let r = BeamIntegration::legendre(3).unwrap();
    let s = 0.5 * (3.0_f64 / 5.0).sqrt();
    let x = [0.5 - s, 0.5, 0.5 + s];
    let w = [5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0];
    for i in 0..3 {
        assert!((r.points()[i] - x[i]).abs() < 1e-15);
        assert!((r.weights()[i] - w[i]).abs() < 1e-15);
    }
}

#[test]
fn polynomial_exactness_degrees() {
    for n in 1..=20 {
        let g = BeamIntegration::legendre(n).unwrap();
        for k in 0..(2 * n as i32) {
            assert!(moment_error(&g, k) < 1e-13, "Legendre {n}, x^{k}");
        }
        // One degree more is not exact (the error is above rounding for small n).
        if n <= 5 {
            assert!(moment_error(&g, 2 * n as i32) > 1e-8, "Legendre {n}");
        }
    }
    for n in 2..=20 {
        let g = BeamIntegration::lobatto(n).unwrap();
        assert_eq!(g.points()[0], 0.0);
        assert_eq!(g.points()[n - 1], 1.0);
        for k in 0..(2 * n as i32 - 2) {
            assert!(moment_error(&g, k) < 1e-13, "Lobatto {n}, x^{k}");
        }
        if n <= 5 {
            assert!(moment_error(&g, 2 * n as i32 - 2) > 1e-8, "Lobatto {n}");
        }
    }
}

#[test]
fn bad_rules_are_typed_errors() {
    for r in [
        BeamIntegration::lobatto(1),
        BeamIntegration::lobatto(0),
        BeamIntegration::legendre(0),
        BeamIntegration::legendre(31),
        BeamIntegration::user_defined(&[0.5], &[0.9]),
        BeamIntegration::user_defined(&[0.5, 1.2], &[0.5, 0.5]),
        BeamIntegration::user_defined(&[0.2, 0.8], &[0.5]),
        BeamIntegration::user_defined(&[0.2, 0.8], &[1.5, -0.5]),
        BeamIntegration::user_defined(&[f64::NAN], &[1.0]),
        BeamIntegration::user_defined(&[], &[]),
    ] {
        match r {
            Err(ElementError::InvalidInput(msg)) => {
                assert!(msg.contains("beamIntegration"), "{msg}")
            }
            other => panic!("expected InvalidInput, got {other:?}"),
        }
    }
    let u = BeamIntegration::user_defined(&[0.1, 0.9], &[0.5, 0.5]).unwrap();
    assert_eq!(u.kind(), "UserDefined");
    assert_eq!(u.len(), 2);
}

/// Points `x` and weights `w L` of the hinge rules on `L = 4`, `lpI = 0.5`, `lpJ = 0.3`, as
/// OpenSeesRT 0.1.32 reports them (`eleResponse integrationPoints / integrationWeights`).
#[test]
fn hinge_rules_match_opensees_points_and_weights() {
    use seisfe_elements::{HingeKind, SectionRole};
    let cases: [(HingeKind, &[f64], &[f64]); 4] = [
        (
            HingeKind::Radau,
            &[
                0.0,
                1.3333333333333333,
                2.1690598923241495,
                2.6309401076758503,
                3.2,
                4.0,
            ],
            &[0.5, 1.5, 0.4, 0.4, 0.9, 0.3],
        ),
        (
            HingeKind::RadauTwo,
            &[
                0.0,
                0.3333333333333333,
                1.1762395692965988,
                3.023760430703401,
                3.8,
                4.0,
            ],
            &[0.125, 0.375, 1.6, 1.6, 0.225, 0.075],
        ),
        (
            HingeKind::Midpoint,
            &[0.25, 1.1762395692965988, 3.0237604307034016, 3.85],
            &[0.5, 1.6, 1.6, 0.3],
        ),
        (
            HingeKind::Endpoint,
            &[0.0, 1.1762395692965988, 3.0237604307034016, 4.0],
            &[0.5, 1.6, 1.6, 0.3],
        ),
    ];
    let l = 4.0;
    for (kind, x, w) in cases {
        let r = BeamIntegration::hinge(kind, 0.5, 0.3).unwrap();
        assert_eq!(r.len(), x.len());
        assert_eq!(kind.roles().len(), x.len());
        let (p, q) = r.at_length(l).unwrap();
        for i in 0..x.len() {
            assert!((p[i] * l - x[i]).abs() < 1e-14, "{kind:?} {p:?}");
            assert!((q[i] * l - w[i]).abs() < 1e-14, "{kind:?} {q:?}");
        }
        assert!((q.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }
    // HingeRadau: only the end points take the hinge sections
    assert_eq!(HingeKind::Radau.roles()[1], SectionRole::Interior);
    assert_eq!(HingeKind::RadauTwo.roles()[1], SectionRole::HingeI);
}

#[test]
fn hinge_rules_refuse_hinges_that_leave_no_interior() {
    use seisfe_elements::HingeKind;
    let r = BeamIntegration::hinge(HingeKind::Radau, 0.6, 0.5).unwrap();
    let e = r.at_length(4.0).unwrap_err().to_string();
    assert!(e.contains("HingeRadau") && e.contains("no interior"), "{e}");
    assert!(BeamIntegration::hinge(HingeKind::Midpoint, 0.6, 0.5)
        .unwrap()
        .at_length(4.0)
        .is_ok());
    assert!(BeamIntegration::hinge(HingeKind::Endpoint, -0.1, 0.5).is_err());
}
