//! The custom element and material in a dynamic analysis: a Duffing oscillator
//! `m u'' + k u + h u^3 = 0` in free vibration.

use seisfe::prelude::*;
use seisfe_example_custom_element::{CubicSpring, GroundSpring};
use std::f64::consts::PI;

/// Period of free vibration from amplitude `a`, by the zero crossings of the velocity.
fn period(k: f64, h: f64, m: f64, a: f64) -> f64 {
    let mut d = Domain::new(1, 1).unwrap();
    let n = d.add_node(NodeTag(1), &[0.0]).unwrap();
    d.set_mass(NodeTag(1), &[m]).unwrap();
    let spring = GroundSpring::new(n, 1, 0, Box::new(CubicSpring::new(k, h).unwrap())).unwrap();
    d.add_element(EleTag(1), Box::new(spring)).unwrap();
    d.set_node_disp(NodeTag(1), 0, a).unwrap();
    d.set_node_accel(NodeTag(1), 0, -(k * a + h * a.powi(3)) / m)
        .unwrap();
    let mut an = Analysis::new(
        AnalysisSetup::new(
            Box::new(Newmark::average_acceleration()),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-13, 20).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain),
    );
    let t0 = 2.0 * PI * (m / k).sqrt();
    let dt = t0 / 2000.0;
    let mut crossings = Vec::new();
    let mut v_prev = 0.0;
    for step in 0..20_000 {
        an.step(&mut d, dt).unwrap();
        let v = d.node_vel(NodeTag(1), 0).unwrap();
        if step > 0 && v_prev < 0.0 && v >= 0.0 {
            // linear interpolation of the crossing time
            crossings.push(d.time() - dt * v / (v - v_prev));
        }
        v_prev = v;
    }
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

#[test]
fn linear_spring_has_the_natural_period() {
    let (k, m) = (400.0, 4.0);
    let t = period(k, 0.0, m, 0.01);
    let exact = 2.0 * PI * (m / k).sqrt();
    // Newmark's period elongation at dt = T/2000 is (pi^2/12)(dt/T)^2 ~ 2e-7
    assert!((t - exact).abs() / exact < 1e-6, "{t} vs {exact}");
}

#[test]
fn hardening_spring_shortens_the_period_as_lindstedt_poincare_predicts() {
    let (k, m, h, a) = (400.0, 4.0, 4.0e5, 0.01); // eps = h a^2 / k = 0.1
    let t = period(k, h, m, a);
    let w0 = (k / m).sqrt();
    // omega = w0 (1 + 3/8 eps - 21/256 eps^2 + O(eps^3))
    let eps = h * a * a / k;
    let w = w0 * (1.0 + 3.0 / 8.0 * eps - 21.0 / 256.0 * eps * eps);
    let predicted = 2.0 * PI / w;
    assert!(
        (t - predicted).abs() / predicted < 2e-4,
        "{t} vs {predicted}"
    );
    assert!(t < 2.0 * PI / w0);
}

#[test]
fn cubic_spring_tangent_equals_the_finite_difference() {
    let mut s = CubicSpring::new(300.0, 5.0e4).unwrap();
    for &e in &[-0.03, -0.001, 0.0, 0.02, 0.05] {
        let h = 1e-6;
        s.set_trial(e + h, 0.0).unwrap();
        let up = s.stress();
        s.set_trial(e - h, 0.0).unwrap();
        let dn = s.stress();
        s.set_trial(e, 0.0).unwrap();
        let fd = (up - dn) / (2.0 * h);
        assert!(
            (s.tangent() - fd).abs() < 1e-6 * s.tangent(),
            "at {e}: {} vs {fd}",
            s.tangent()
        );
    }
    assert!(CubicSpring::new(-1.0, 0.0).is_err());
    assert!(s.set_trial(f64::NAN, 0.0).is_err());
}
