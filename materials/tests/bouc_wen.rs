//! Bouc-Wen: closed-form and quadrature solutions of monotonic loading, stability of large
//! steps with n = 20, consistent tangent vs finite difference, commit/revert, bad input.

use proptest::prelude::*;
use seisfe_kernel::{MaterialError, UniaxialMaterial};
use seisfe_materials::BoucWen;

/// Table 2.1 isolator.
fn table_2_1() -> BoucWen {
    BoucWen::new(131.35, 0.1, 0.25, 0.5, 0.5, 20.0, 1.0).unwrap()
}

fn load_to(m: &mut BoucWen, target: f64, steps: usize) {
    let u0 = m.strain();
    for k in 1..=steps {
        m.set_trial(u0 + (target - u0) * k as f64 / steps as f64, 0.0)
            .unwrap();
        m.commit();
    }
}

#[test]
fn monotonic_n1_matches_exponential_solution() {
    // n = 1, loading: Dy z' = A - (beta + gamma) z  =>  z = A/(b+g) (1 - exp(-(b+g) u / Dy))
    let (k, alpha, dy, g, b, a) = (2.0e3, 0.2, 0.01, 0.3, 0.6, 1.5);
    let mut m = BoucWen::new(k, alpha, dy, g, b, 1.0, a).unwrap();
    let u = 0.03;
    load_to(&mut m, u, 4000);
    let z = a / (b + g) * (1.0 - (-(b + g) * u / dy).exp());
    let f = alpha * k * u + (1.0 - alpha) * k * dy * z;
    assert!((m.stress() - f).abs() < 1e-3 * f, "{} vs {f}", m.stress());
}

/// `u / Dy = int_0^z dz / (1 - z^20)` (A = 1, beta + gamma = 1), Simpson's rule.
fn u_of_z_n20(z: f64, dy: f64) -> f64 {
    let m = 20_000;
    let h = z / m as f64;
    let f = |x: f64| 1.0 / (1.0 - x.powi(20));
    let s: f64 = (0..=m)
        .map(|i| {
            let w = if i == 0 || i == m {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(i as f64 * h)
        })
        .sum();
    dy * s * h / 3.0
}

#[test]
fn monotonic_n20_matches_quadrature() {
    let dy = 0.25;
    for z_ref in [0.5, 0.9, 0.99] {
        let u = u_of_z_n20(z_ref, dy);
        let mut m = table_2_1();
        load_to(&mut m, u, 20_000);
        assert!((m.z() - z_ref).abs() < 2e-4, "z {} vs {z_ref}", m.z());
    }
}

#[test]
fn large_steps_with_n20_stay_bounded() {
    let mut m = table_2_1();
    for &u in &[2.5, -2.5, 5.0, -0.3, 0.26] {
        m.set_trial(u, 0.0).unwrap();
        m.commit();
        assert!(m.z().abs() <= 1.0 + 1e-12, "z = {} at u = {u}", m.z());
        assert!(m.tangent().is_finite() && m.tangent() >= 0.1 * 131.35 - 1e-9);
    }
    // the force lies within the envelope alpha K u +- (1 - alpha) K Dy
    let f = 0.1 * 131.35 * 0.26 - 0.9 * 131.35 * 0.25;
    let hi = 0.1 * 131.35 * 0.26 + 0.9 * 131.35 * 0.25;
    assert!(m.stress() >= f - 1e-9 && m.stress() <= hi + 1e-9);
}

#[test]
fn opensees_form_equals_wen_form() {
    // OpenSees z in strain units: beta_os = beta / Dy^n for the same response with Dy = 1
    let dy: f64 = 0.02;
    let n: f64 = 2.0;
    let mut wen = BoucWen::new(500.0, 0.05, dy, 0.4, 0.6, n, 1.0).unwrap();
    let mut os =
        BoucWen::opensees(0.05, 500.0, n, 0.4 / dy.powf(n), 0.6 / dy.powf(n), 1.0).unwrap();
    // the OpenSees z equals Dy z_wen: K Dy z in both, the tangents too
    for k in 1..200 {
        let u = 0.05 * (k as f64 * 0.07).sin();
        wen.set_trial(u, 0.0).unwrap();
        os.set_trial(u, 0.0).unwrap();
        wen.commit();
        os.commit();
        // the two backward-Euler equations are the same equation scaled by Dy
        assert!((wen.stress() - os.stress()).abs() < 1e-9 * 500.0 * dy);
        assert!((wen.tangent() - os.tangent()).abs() < 1e-7 * 500.0);
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let bad = [
        BoucWen::new(-1.0, 0.1, 0.25, 0.5, 0.5, 20.0, 1.0),
        BoucWen::new(1.0, 1.5, 0.25, 0.5, 0.5, 20.0, 1.0),
        BoucWen::new(1.0, 0.1, 0.0, 0.5, 0.5, 20.0, 1.0),
        BoucWen::new(1.0, 0.1, 0.25, -0.5, 0.5, 20.0, 1.0),
        BoucWen::new(1.0, 0.1, 0.25, 0.5, 0.5, 0.5, 1.0),
        BoucWen::new(1.0, 0.1, 0.25, 0.5, 0.5, 20.0, f64::NAN),
    ];
    let params = ["K", "alpha", "Dy", "gamma", "n", "A"];
    for (r, p) in bad.into_iter().zip(params) {
        match r {
            Err(MaterialError::InvalidParameter { parameter, .. }) => assert_eq!(parameter, p),
            other => panic!("{p}: {other:?}"),
        }
    }
    let mut m = table_2_1();
    assert!(matches!(
        m.set_trial(f64::INFINITY, 0.0),
        Err(MaterialError::NonFinite { .. })
    ));
}

proptest! {
    #[test]
    fn tangent_is_consistent_and_revert_restores(
        history in prop::collection::vec(-3.0f64..3.0, 0..8),
        du in prop_oneof![-2.0f64..-1e-3, 1e-3f64..2.0],
        n in prop_oneof![Just(1.0), Just(2.0), Just(20.0)],
        gamma in -0.3f64..0.9,
    ) {
        let dy = 0.25;
        let mut m = BoucWen::new(131.35, 0.1, dy, gamma, 0.5, n, 1.0).unwrap();
        for &h in &history {
            m.set_trial(h * dy, 0.0).unwrap();
            m.commit();
        }
        let u = m.strain() + du * dy;
        m.set_trial(u, 0.0).unwrap();
        let (f0, k0, z0) = (m.stress(), m.tangent(), m.z());
        let h = 1e-7 * dy;
        m.set_trial(u + h, 0.0).unwrap();
        let fp = m.stress();
        m.set_trial(u - h, 0.0).unwrap();
        let fm = m.stress();
        let fd = (fp - fm) / (2.0 * h);
        prop_assert!((fd - k0).abs() <= 1e-5 * 131.35, "tangent {} vs fd {}", k0, fd);
        // revert: the same trial again gives the same state
        m.revert();
        m.set_trial(u, 0.0).unwrap();
        prop_assert_eq!((m.stress(), m.tangent(), m.z()), (f0, k0, z0));
        m.revert_to_start();
        prop_assert_eq!((m.stress(), m.z()), (0.0, 0.0));
    }
}
