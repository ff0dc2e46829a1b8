//! Impact laws of the column-foundation against the kinematics of Eq. 4.11: angular
//! momentum about the new pivot (Eq. 4.21-4.22) and the deck's horizontal velocity
//! (Eq. 4.25), with velocities by central differences of the positions.

use super::{impact, impact_by, FlexibleColumn, ImpactLaw, ImpactMechanism};

/// The Chen (2017) pier (Section 4.2.3), footing as a point mass at the base centre.
fn pier() -> FlexibleColumn {
    FlexibleColumn::new(95.0, 17.6, 17.6 * 0.64, 3.32, 0.8, 9.236, 0.005).unwrap()
}

/// Positions (x, y) of the deck and of the footing centre relative to the pivot of side
/// `s` (Eq. 4.11), at rotation θ and column drift u.
fn positions(c: &FlexibleColumn, s: f64, th: f64, u: f64) -> [[f64; 2]; 2] {
    let (sn, cs) = th.sin_cos();
    let (b, h) = (c.b, c.height);
    [
        [-s * b * cs + h * sn + u * cs, s * b * sn + h * cs - u * sn],
        [-s * b * cs, s * b * sn],
    ]
}

/// Pre-impact velocities of deck and footing at θ = 0 by central differences.
fn velocities(c: &FlexibleColumn, s: f64, w: f64, u: f64, v: f64) -> [[f64; 2]; 2] {
    let dt = 1e-6;
    let p1 = positions(c, s, w * dt, u + v * dt);
    let p0 = positions(c, s, -w * dt, u - v * dt);
    let d = |k: usize, i: usize| (p1[k][i] - p0[k][i]) / (2.0 * dt);
    [[d(0, 0), d(0, 1)], [d(1, 0), d(1, 1)]]
}

/// Eq. 4.22 conserves the angular momentum about the new pivot O' (at `-2 s b` from O):
/// `m (r × v)` of the deck plus `m_b (r × v)` of the footing before, `-m H u'2` after.
#[test]
fn full_contact_conserves_angular_momentum_about_the_new_pivot() {
    let c = pier();
    for (s, w, u, v) in [(1.0, -0.12, 0.03, -0.05), (-1.0, 0.08, -0.05, 0.04)] {
        let o = impact(&c, ImpactMechanism::FullContact, s, w, u, v);
        assert!(!o.vvel && o.rocking_side.is_none(), "{o:?}");
        let p = positions(&c, s, 0.0, u);
        let vel = velocities(&c, s, w, u, v);
        let pivot = -2.0 * s * c.b;
        let l = |m: f64, r: [f64; 2], v: [f64; 2]| m * ((r[0] - pivot) * v[1] - r[1] * v[0]);
        let before = l(c.m, p[0], vel[0]) + l(c.m_b, p[1], vel[1]);
        let after = -c.m * c.height * o.u_dot;
        assert!((after / before - 1.0).abs() < 1e-8, "{after} vs {before}");
    }
}

/// The vertical-energy-lost law keeps the deck's horizontal velocity (Eq. 4.25) and the
/// energy ratio from rest is `m H² / (I_bc + m (H² + b²))`, above Eq. 4.22's
/// `(I_bc - 2 m_b b² + m (H² - b²))² / (m H² (I_bc + m (H² + b²)))`.
#[test]
fn vertical_energy_lost_keeps_the_deck_horizontal_velocity() {
    let c = pier();
    let (s, w, u, v) = (1.0, -0.1, 0.02, 0.3);
    let o = impact_by(&c, ImpactLaw::VerticalEnergyLost, s, w, u, v);
    let vel = velocities(&c, s, w, u, v);
    assert!(
        (o.u_dot / vel[0][0] - 1.0).abs() < 1e-8,
        "{} vs {}",
        o.u_dot,
        vel[0][0]
    );
    assert_eq!((o.theta_dot, o.rocking_side, o.vvel), (0.0, None, true));
    // from u = u' = 0
    let (m, h, b, ibc) = (c.m, c.height, c.b, c.i_bc);
    let io = ibc + m * (h * h + b * b);
    let keep = impact_by(&c, ImpactLaw::VerticalEnergyLost, s, w, 0.0, 0.0);
    let ratio = keep.energy_after / keep.energy_before;
    assert!((ratio - m * h * h / io).abs() < 1e-12, "{ratio}");
    let full = impact(&c, ImpactMechanism::FullContact, s, w, 0.0, 0.0);
    let n = ibc - 2.0 * c.m_b * b * b + m * (h * h - b * b);
    let ratio_full = full.energy_after / full.energy_before;
    assert!((ratio_full - n * n / (m * h * h * io)).abs() < 1e-12);
    // the pier: 0.936 against 0.811
    assert!(ratio > ratio_full + 0.1, "{ratio} vs {ratio_full}");
    // the dissertation's mechanisms are unchanged through impact_by
    let by = impact_by(
        &c,
        ImpactLaw::Mechanism(ImpactMechanism::FullContact),
        s,
        w,
        u,
        v,
    );
    assert_eq!(by, impact(&c, ImpactMechanism::FullContact, s, w, u, v));
}
