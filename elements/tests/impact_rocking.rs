//! ZeroLengthImpactRocking (Section 4.3.3): tangent = FD derivative of the force (proptest),
//! the impact dissipates E_ini (1 - r²) (Eq. 4.32), its peak equals m_t g / 2 + Cp |θ̇_i|
//! (Eq. 4.33), activation (Eq. 4.34) and release (Eq. 4.35, and on turning back), pivot-dependent restitution,
//! commit/revert and bad input.

mod common;

use common::*;
use proptest::prelude::*;
use seisfe_elements::{ImpactRockingParams, ZeroLengthImpactRocking};
use seisfe_kernel::{Element, NodeIdx, Response};

const N2: [NodeIdx; 2] = [NodeIdx(0), NodeIdx(1)];

/// The column-foundation of Fig. 4.36 (N, kg, m).
fn fig436() -> ImpactRockingParams {
    ImpactRockingParams {
        m_b: 0.0,
        m_r: 10.0,
        b: 1.7,
        h: 6.8,
        r_er: 0.75,
        r_el: 0.75,
        cp: 1300.0,
        thetadot_min: 0.01,
        g: 9.81,
    }
}

fn element(p: ImpactRockingParams) -> ZeroLengthImpactRocking {
    let x = [0.0, 0.0];
    ZeroLengthImpactRocking::new(&N2, &[&x, &x], 2, p).unwrap()
}

/// Sets the relative rotation and velocity (constrained node 0 moves, retained node 1 fixed).
fn set(e: &mut ZeroLengthImpactRocking, theta: f64, omega: f64) {
    update(
        e,
        &[0.0, 0.0, theta, 0.0, 0.0, 0.0],
        &[0.0, 0.0, omega, 0.0, 0.0, 0.0],
    );
}

fn impact(e: &ZeroLengthImpactRocking) -> Vec<f64> {
    e.response(&Response::Named("impact".into())).unwrap()
}

fn moment(e: &mut ZeroLengthImpactRocking, theta: f64) -> f64 {
    set(e, theta, 0.0);
    e.resisting_force()[2]
}

/// An element with an impact activated at `(theta, omega)`, approached at `omega` over the
/// previous step.
fn activated(p: ImpactRockingParams, theta: f64, omega: f64) -> ZeroLengthImpactRocking {
    let mut e = element(p);
    for _ in 0..2 {
        set(&mut e, theta, omega);
        e.commit().unwrap();
    }
    assert!(e.is_active(), "not activated at ({theta}, {omega})");
    e
}

#[test]
fn peak_force_is_the_static_support_force_plus_cp_thetadot() {
    // Eq. 4.32 at theta = 0 with n of Eq. 4.33: F = m_t g / 2 + Cp |thetadot_i|
    for (omega, mb) in [(-0.3, 0.0), (-1.2, 4.0)] {
        let p = ImpactRockingParams {
            m_b: mb,
            ..fig436()
        };
        let mut e = activated(p, 1e-7, omega);
        let f0 = moment(&mut e, 0.0) / (2.0 * p.b);
        let expect = (p.m_r + mb) * p.g / 2.0 + p.cp * omega.abs();
        assert!(
            (f0.abs() - expect).abs() < 1e-9 * expect,
            "{f0} vs {expect}"
        );
        // the moment opposes the motion at activation (omega < 0: resisting moment < 0)
        assert!(f0 < 0.0);
        let r = impact(&e);
        assert!((r[1] - expect).abs() < 1e-9 * expect);
    }
}

#[test]
fn a_complete_impact_dissipates_e_ini_times_one_minus_r_squared() {
    let p = fig436();
    let (theta0, omega0) = (1e-6, -0.5);
    let mut e = activated(p, theta0, omega0);
    let r = impact(&e);
    let (n, e_ini) = (r[2], r[4]);
    // E_ini = 1/2 I_o omega^2 + m g (R cos(alpha - theta) - h), I_o = m (b^2 + h^2)
    let io = p.m_r * (p.b * p.b + p.h * p.h);
    let (rr, alpha) = (p.b.hypot(p.h), (p.b / p.h).atan());
    let pe = p.m_r * p.g * (rr * (alpha - theta0).cos() - p.h);
    assert!((e_ini - (0.5 * io * omega0 * omega0 + pe)).abs() < 1e-12 * e_ini);
    // work of the moment over the whole Gaussian (Simpson, 4001 points over +-8 n)
    let k = 4000;
    let (a, w) = (-8.0 * n, 16.0 * n / k as f64);
    let mut work = 0.0;
    for i in 0..=k {
        let c = if i == 0 || i == k {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        work += c * moment(&mut e, a + i as f64 * w);
    }
    work *= w / 3.0;
    let loss = e_ini * (1.0 - 0.75f64.powi(2));
    assert!((work.abs() - loss).abs() < 1e-9 * loss, "{work} vs {loss}");
    // theta_i = 2.576 n / sqrt 2 covers 99.5 % of it
    let theta_i = r[3];
    assert!((theta_i - 2.576 * n / 2f64.sqrt()).abs() < 1e-15);
}

#[test]
fn activation_needs_approach_small_angle_and_speed() {
    let p = fig436();
    // moving away from theta = 0 (twice, so the previous step is no excuse)
    let mut e = element(p);
    set(&mut e, 1e-7, 0.5);
    e.commit().unwrap();
    set(&mut e, 1e-7, 0.5);
    e.commit().unwrap();
    assert!(!e.is_active());
    // approaching over two steps, but slower than thetadot_min
    for _ in 0..2 {
        set(&mut e, 1e-7, -0.009);
        e.commit().unwrap();
        assert!(!e.is_active());
    }
    // approaching fast over two steps but far from theta = 0 (theta_i ~ 1e-3 rad here)
    for _ in 0..2 {
        set(&mut e, 0.05, -0.5);
        e.commit().unwrap();
        assert!(!e.is_active());
    }
    assert!(e.resisting_force().iter().all(|&f| f == 0.0));
    // approaching at the present step only (the previous one moved away): not yet
    set(&mut e, -1e-7, 0.5);
    e.commit().unwrap();
    assert!(!e.is_active());
    // from the left side, approaching over two steps
    set(&mut e, -0.5e-7, 0.5);
    e.commit().unwrap();
    assert!(e.is_active());
}

/// A single step of base rotation rate towards `θ = 0` (the vibration of a flexible body)
/// does not activate: the previous converged rate must also exceed `θ̇_min` that way.
#[test]
fn a_one_step_velocity_spike_does_not_activate() {
    let p = fig436();
    let mut e = element(p);
    // slower than thetadot_min at the previous step, then a spike
    set(&mut e, 2e-7, -0.005);
    e.commit().unwrap();
    set(&mut e, 1e-7, -0.5);
    e.commit().unwrap();
    assert!(!e.is_active());
    // the next step keeps approaching: activates
    set(&mut e, 0.5e-7, -0.5);
    e.commit().unwrap();
    assert!(e.is_active());
}

#[test]
fn release_beyond_1_1_theta_i_and_restitution_by_pivot() {
    let p = ImpactRockingParams {
        r_er: 0.9,
        r_el: 0.6,
        ..fig436()
    };
    // theta > 0 closing: the right corner lands (r_er); theta < 0: the left one (r_el)
    let right = activated(p, 1e-7, -0.4);
    let left = activated(p, -1e-7, 0.4);
    let (nr, nl) = (impact(&right)[2], impact(&left)[2]);
    let ratio = (1.0 - 0.81) / (1.0 - 0.36);
    assert!((nr / nl - ratio).abs() < 1e-6, "{nr} / {nl}");
    // still active inside 1.1 theta_i, released beyond it
    let mut e = right;
    let ti = impact(&e)[3];
    set(&mut e, -1.05 * ti, -0.4);
    e.commit().unwrap();
    assert!(e.is_active());
    set(&mut e, -1.15 * ti, -0.4);
    e.commit().unwrap();
    assert!(!e.is_active());
    assert_eq!(impact(&e), vec![0.0; 5]);
}

/// The first phenomenon of Eq. 4.35 ("moves away from impact shortly after the initiation
/// of forces") inside `θ_i`: a body whose `θ̇` turns against `θ̇_i` is released at once, so
/// the moment of fixed sign never pushes it along its motion; a rigid body passing through
/// `θ = 0` with `θ̇` of the sign of `θ̇_i` keeps it.
#[test]
fn turning_back_inside_theta_i_releases() {
    let p = fig436();
    let mut e = activated(p, 1e-7, -0.4);
    let ti = impact(&e)[3];
    // through theta = 0, slower but in the same direction: still active, moment opposes
    set(&mut e, -0.5 * ti, -0.1);
    e.commit().unwrap();
    assert!(e.is_active());
    let m = e.resisting_force()[2];
    assert!(m < 0.0 && m * -0.1 > 0.0, "{m}");
    // turned back (thetadot > 0) well inside 1.1 theta_i: released, no force
    set(&mut e, -0.4 * ti, 1e-3);
    e.commit().unwrap();
    assert!(!e.is_active());
    assert!(e.resisting_force().iter().all(|&f| f == 0.0));
    // the same from the left side
    let mut e = activated(p, -1e-7, 0.4);
    set(&mut e, -2e-7, -1e-3);
    e.commit().unwrap();
    assert!(!e.is_active());
}

#[test]
fn revert_restores_the_committed_impact() {
    let mut e = activated(fig436(), 1e-7, -0.4);
    let f = e.resisting_force().to_vec();
    set(&mut e, 1e-4, -0.4);
    e.revert();
    assert_eq!(e.resisting_force(), &f[..]);
    e.revert_to_start();
    assert!(!e.is_active());
    assert_eq!(e.response(&Response::Deformation).unwrap(), vec![0.0]);
}

#[test]
fn bad_input_is_a_typed_error() {
    let x = [0.0, 0.0];
    let bad = [
        ImpactRockingParams { b: 0.0, ..fig436() },
        ImpactRockingParams {
            m_r: -1.0,
            ..fig436()
        },
        ImpactRockingParams {
            r_el: 1.5,
            ..fig436()
        },
        ImpactRockingParams {
            cp: f64::NAN,
            ..fig436()
        },
        ImpactRockingParams {
            m_b: -2.0,
            ..fig436()
        },
    ];
    for p in bad {
        let err = ZeroLengthImpactRocking::new(&N2, &[&x, &x], 2, p).unwrap_err();
        assert!(
            format!("{err}").contains("ZeroLengthImpactRocking"),
            "{err}"
        );
    }
    let x3 = [0.0; 3];
    assert!(ZeroLengthImpactRocking::new(&N2, &[&x3, &x3], 3, fig436()).is_err());
    let mut e = element(fig436());
    let nan = [0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0];
    assert!(e
        .update(&seisfe_kernel::ElementTrial {
            u: &nan,
            v: &[0.0; 6],
            a: &[0.0; 6],
            u_committed: &[0.0; 6],
            dt: 0.01,
            time: 0.0,
        })
        .is_err());
}

proptest! {
    #[test]
    fn tangent_is_the_fd_derivative_of_the_force(
        omega in 0.02..2.0f64,
        side in prop::bool::ANY,
        frac in -1.5..1.5f64,
        rot_r in -0.01..0.01f64,
        r in 0.3..0.99f64,
        cp in 0.0..3000.0f64,
    ) {
        let p = ImpactRockingParams { r_er: r, r_el: r, cp, ..fig436() };
        let s = if side { 1.0 } else { -1.0 };
        let e0 = activated(p, s * 1e-8, -s * omega);
        let ti = impact(&e0)[3];
        // both nodes rotate: theta = rot_c - rot_r
        let u = [0.0, 0.0, rot_r + frac * ti, 0.0, 0.0, rot_r];
        let v = [0.0, 0.0, -s * omega, 0.0, 0.0, 0.0];
        let mut e = e0;
        update(&mut e, &u, &v);
        let k = tangent(&e);
        let fd = fd_jacobian(&e, &u, &v, 1e-4 * ti, false);
        let scale = k.norm_max().max(1e-300);
        prop_assert!((&k - &fd).norm_max() < 1e-5 * scale.max(fd.norm_max()), "k {:?} fd {:?}", k, fd);
        // equilibrium of the pair
        let f = e.resisting_force();
        prop_assert!((f[2] + f[5]).abs() < 1e-12 * f[2].abs().max(1.0));
    }
}
