//! Checks of the bridge model against closed forms.

use super::*;

/// Moving every support of one direction by the same amount moves the whole model
/// rigidly: `R 1 = 1` on that direction's DOFs, 0 on the others and on the rotations.
#[test]
fn quasi_static_influence_is_a_rigid_body_motion() {
    let (_, _, r) = state_space(&Case::uncontrolled(BEARING.0)).unwrap();
    for dir in 0..2 {
        for i in 0..N_EFF {
            let sum: f64 = (0..3).map(|s| r[(i, 3 * dir + s)]).sum();
            let expect = if i < 10 && i / 5 == dir { 1.0 } else { 0.0 };
            assert!((sum - expect).abs() < 1e-9, "dof {i} dir {dir}: {sum}");
        }
    }
}

/// The SMC surface of every isolation system of Section 3.4.2 makes the reduced motion on
/// the surface stable (Appendix A.1: eigenvalues of `A11 - A12 P1` in the left half
/// plane), with the Eq. a.5 residual at round-off; `P B` is invertible (Eq. 2.39).
#[test]
fn smc_surface_is_stable_for_every_isolation_system() {
    for k in [2500.0, 5000.0, 10000.0, 15000.0] {
        let (_, design, _) = state_space(&design_case(&Case::uncontrolled(k))).unwrap();
        let surface = smc_surface(&design, SMC_WEIGHT_SCALE, &Geometry::default()).unwrap();
        let eig = surface.reduced.eigenvalues().unwrap();
        let max_re = eig.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        assert!(max_re < 0.0, "k = {k}: eigenvalue real part {max_re}");
        assert!(
            surface.residual < 1e-10,
            "k = {k}: residual {}",
            surface.residual
        );
        let params = SmcParameters::uniform(6, SMC_ALPHA, SMC_DELTA, U_MAX);
        assert!(SmcController::with_devices(&design, &surface, params).is_ok());
    }
}

/// The design damping of an EPP bearing dissipates per cycle what the bearing itself
/// dissipates on a harmonic cycle of amplitude `DESIGN_BEARING_DISPLACEMENT`: the loop
/// area of the bearing material integrated numerically against `pi c Omega d^2`.
#[test]
fn equivalent_damping_dissipates_the_bearing_loop() {
    let k0 = BEARING.0;
    let design = design_case(&Case::uncontrolled(k0));
    let Bearings::Epp(k_sec, _) = design.bearings else {
        panic!("design bearings are EPP")
    };
    let c = equivalent_bearing_damping(&design.geometry, &design.bearings)[0] / COUNT[0] as f64;
    let omega = (10.0 * k_sec / (DECK.3 * 2.0 * SPAN)).sqrt();
    let d = DESIGN_BEARING_DISPLACEMENT;
    let b = ElastomericBearing {
        shear: BearingShear::ElasticPerfectlyPlastic {
            k: k0,
            dy: BEARING.1,
        },
        axial_k: 1.0,
    };
    let mut m = b.shear_material().unwrap();
    // one cycle to settle the loop, then integrate F du over the second
    let n = 20000;
    let mut w = 0.0;
    let (mut u0, mut f0) = (0.0, 0.0);
    for i in 1..=2 * n {
        let u = d * (2.0 * std::f64::consts::PI * i as f64 / n as f64).sin();
        m.set_trial(u, 0.0).unwrap();
        m.commit();
        let f = m.stress();
        if i > n {
            w += 0.5 * (f + f0) * (u - u0);
        }
        (u0, f0) = (u, f);
    }
    let viscous = std::f64::consts::PI * c * omega * d * d;
    assert!((w - viscous).abs() < 1e-3 * w, "{w} vs {viscous}");
}

/// The longitudinal isolated mode: the rigid deck (mass `rho 2 L`) on the bearings, the
/// pier bearings in series with the column and the SSI spring, `T = 2 pi sqrt(m / k)`
/// within 2 % (the pier and pile-cap masses shift it slightly); on the default bridge and
/// on one with other spans, deck, bearing counts, column and foundation.
#[test]
fn longitudinal_isolation_period() {
    let other = Geometry {
        span: 45.0,
        deck: (3.0e7, 5.0, 50.0, 11.0),
        count: [2, 4, 2],
        column: (6.0e5, 0.02, 0.05),
        ssi: (2.0e6, 1.0e4),
        pier_mass: (150.0, 250.0),
        ..Geometry::default()
    };
    for g in [Geometry::default(), other] {
        let case = Case::uncontrolled(BEARING.0).with_geometry(g);
        let (ss, _, _) = state_space(&case).unwrap();
        let k = |n: usize| n as f64 * BEARING.0;
        let pier = 1.0 / (1.0 / k(g.count[1]) + 1.0 / g.column.0 + 1.0 / g.ssi.0);
        let k_total = k(g.count[0]) + k(g.count[2]) + pier;
        let m = g.deck.3 * 2.0 * g.span;
        let t_closed = 2.0 * std::f64::consts::PI * (m / k_total).sqrt();
        // the lowest eigenvalue of M^-1 K on the longitudinal DOFs (indices 0..5)
        let mk = Mat::from_fn(5, 5, |i, j| ss.stiffness()[(i, j)] / ss.mass()[(i, i)]);
        let eig = mk.eigenvalues().unwrap();
        let w2 = eig.iter().map(|z| z.re).fold(f64::INFINITY, f64::min);
        let t = 2.0 * std::f64::consts::PI / w2.sqrt();
        assert!((t - t_closed).abs() < 0.02 * t_closed, "{t} vs {t_closed}");
    }
}
