//! Devices: MR damper (linear limit vs the closed-form harmonic response, the voltage filter
//! vs its exponential, the implicit step vs a fine RK4 solution, element tangent and damping
//! vs finite differences, commit/revert), elastomeric bearing and SSI element forces, bad
//! input.

use faer::Mat;
use proptest::prelude::*;
use seisfe_elements::devices::BearingShear;
use seisfe_elements::{
    ElastomericBearing, MrDamper, MrDamperParams, MrState, Orientation, SsiFoundation,
    VoltageCommand,
};
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx};

fn damper(p: MrDamperParams, v: &VoltageCommand) -> MrDamper {
    let x0: &[f64] = &[0.0];
    MrDamper::new(
        &[NodeIdx(0), NodeIdx(1)],
        &[x0, x0],
        1,
        1,
        1,
        Orientation::default(),
        p,
        v.clone(),
    )
    .unwrap()
}

/// Drives the element with node 1 at `x(t)` (node 0 fixed) for `steps` of `dt`, returning
/// `(t, force)` of every step.
fn drive(
    e: &mut MrDamper,
    x: impl Fn(f64) -> (f64, f64),
    dt: f64,
    steps: usize,
) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(steps);
    let mut uc = [0.0, 0.0];
    for k in 1..=steps {
        let t = k as f64 * dt;
        let (d, v) = x(t);
        let u = [0.0, d];
        e.update(&ElementTrial {
            u: &u,
            v: &[0.0, v],
            a: &[0.0, 0.0],
            u_committed: &uc,
            dt,
            time: t,
        })
        .unwrap();
        e.commit().unwrap();
        uc = u;
        out.push((t, e.damper_force()));
    }
    out
}

#[test]
fn linear_limit_matches_closed_form_harmonic_response() {
    // alpha = 0: (c0 + c1) y' = c0 x' + k0 (x - y), f = c1 y' + k1 (x - x0): linear
    let p = MrDamperParams {
        alpha_a: 0.0,
        alpha_b: 0.0,
        ..MrDamperParams::spencer_1997()
    };
    let v = VoltageCommand::new(0.0);
    let mut e = damper(p, &v);
    let (amp, w) = (1.0, 2.0 * std::f64::consts::PI * 2.5);
    let dt = 2e-5;
    let steps = (12.0 / dt) as usize; // 30 cycles: the y transient (tau = 6.5 s) has decayed
    let hist = drive(
        &mut e,
        |t| (amp * (w * t).sin(), amp * w * (w * t).cos()),
        dt,
        steps,
    );
    // Y = (c0 i w + k0) / ((c0 + c1) i w + k0) X; F = c1 i w Y + k1 X
    let (c0, c1, k0, k1) = (p.c0a, p.c1a, p.k0, p.k1);
    let (nr, ni) = (k0, c0 * w);
    let (dr, di) = (k0, (c0 + c1) * w);
    let den = dr * dr + di * di;
    let (yr, yi) = ((nr * dr + ni * di) / den, (ni * dr - nr * di) / den);
    let (fr, fi) = (-c1 * w * yi + k1, c1 * w * yr);
    let peak = (fr * fr + fi * fi).sqrt() * amp;
    let mut worst: f64 = 0.0;
    for &(t, f) in hist.iter().rev().take((1.0 / (2.5 * dt)) as usize) {
        // x = Im(X e^{iwt}) => f = Im(F e^{iwt}) - k1 x0
        let exact = fr * (w * t).sin() + fi * (w * t).cos() - k1 * p.x0;
        worst = worst.max((f - exact).abs());
    }
    assert!(worst < 2e-3 * peak, "max error {worst} of peak {peak}");
}

#[test]
fn voltage_filter_follows_its_exponential() {
    let p = MrDamperParams::spencer_1997();
    let v = VoltageCommand::new(0.0);
    let mut e = damper(p, &v);
    v.set(2.25);
    let dt = 1e-5;
    drive(&mut e, |_| (0.0, 0.0), dt, 1000); // 0.01 s
    let exact = 2.25 * (1.0 - (-190.0 * 0.01_f64).exp());
    assert!(
        (e.state().u - exact).abs() < 2e-3 * exact,
        "{} vs {exact}",
        e.state().u
    );
}

/// Classical RK4 on Eq. 2.13-2.14 and the filter with a tiny step.
fn rk4(
    p: &MrDamperParams,
    x: impl Fn(f64) -> (f64, f64),
    volts: f64,
    t_end: f64,
) -> (MrState, f64) {
    let h = 2e-7;
    let n = (t_end / h).round() as usize;
    let mut s = [0.0f64; 3];
    let f = |t: f64, s: &[f64; 3]| {
        let (xt, xd) = x(t);
        p.rates(xt, xd, s[0], s[1], s[2], volts).0
    };
    for k in 0..n {
        let t = k as f64 * h;
        let k1 = f(t, &s);
        let a = |k: &[f64; 3], c: f64| [s[0] + c * k[0], s[1] + c * k[1], s[2] + c * k[2]];
        let k2 = f(t + h / 2.0, &a(&k1, h / 2.0));
        let k3 = f(t + h / 2.0, &a(&k2, h / 2.0));
        let k4 = f(t + h, &a(&k3, h));
        for i in 0..3 {
            s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    let (xt, xd) = x(t_end);
    let force = p.rates(xt, xd, s[0], s[1], s[2], volts).1;
    (
        MrState {
            y: s[0],
            z: s[1],
            u: s[2],
        },
        force,
    )
}

#[test]
fn implicit_steps_converge_to_rk4() {
    let p = MrDamperParams::spencer_1997();
    let w = 2.0 * std::f64::consts::PI * 2.5;
    let x = |t: f64| ((w * t).sin(), w * (w * t).cos());
    for volts in [0.0, 1.5] {
        let (s_ref, f_ref) = rk4(&p, x, volts, 0.3);
        let v = VoltageCommand::new(volts);
        let mut e = damper(p, &v);
        let hist = drive(&mut e, x, 1e-5, 30_000);
        let f = hist.last().unwrap().1;
        // peak force ~ 1500 N at 1.5 V; first-order method with dt = 1e-5
        assert!(
            (f - f_ref).abs() < 2e-3 * f_ref.abs().max(100.0),
            "{volts} V: {f} vs {f_ref}"
        );
        assert!((e.state().z - s_ref.z).abs() < 1e-2 * s_ref.z.abs().max(0.1));
    }
}

fn trial_update(e: &mut MrDamper, x: f64, xd: f64, dt: f64) {
    e.update(&ElementTrial {
        u: &[0.0, x],
        v: &[0.0, xd],
        a: &[0.0, 0.0],
        u_committed: &[0.0, 0.0],
        dt,
        time: 0.0,
    })
    .unwrap();
}

proptest! {
    #[test]
    fn tangent_and_damping_equal_finite_differences(
        history in prop::collection::vec((-1.5f64..1.5, -20.0f64..20.0), 0..6),
        x in -1.5f64..1.5,
        xd in -20.0f64..20.0,
        volts in 0.0f64..2.25,
        dt in prop_oneof![Just(1e-4), Just(1e-3), Just(5e-3)],
    ) {
        let p = MrDamperParams::spencer_1997();
        let v = VoltageCommand::new(volts);
        let mut e = damper(p, &v);
        for &(hx, hv) in &history {
            trial_update(&mut e, hx, hv, dt);
            e.commit().unwrap();
        }
        trial_update(&mut e, x, xd, dt);
        let f0 = e.damper_force();
        let mut k = Mat::<f64>::zeros(2, 2);
        let mut c = Mat::<f64>::zeros(2, 2);
        e.tangent(k.as_mut());
        e.damping(c.as_mut());
        let (kx, cv) = (k[(1, 1)], c[(1, 1)]);
        let h = 1e-7;
        let mut fd = |dx: f64, dv: f64| {
            trial_update(&mut e, x + dx, xd + dv, dt);
            e.damper_force()
        };
        let kfd = (fd(h, 0.0) - fd(-h, 0.0)) / (2.0 * h);
        let cfd = (fd(0.0, h) - fd(0.0, -h)) / (2.0 * h);
        let scale = 1e-5 * (kx.abs() + cv.abs() / dt + 1000.0);
        prop_assert!((kfd - kx).abs() < scale, "df/dx {} vs fd {}", kx, kfd);
        prop_assert!((cfd - cv).abs() < scale * dt.max(1e-2), "df/dv {} vs fd {}", cv, cfd);
        // revert restores the committed state: the same trial gives the same force
        e.revert();
        trial_update(&mut e, x, xd, dt);
        prop_assert_eq!(e.damper_force(), f0);
        e.revert_to_start();
        prop_assert_eq!(e.damper_force(), -p.k1 * p.x0);
        prop_assert_eq!(e.state(), MrState::default());
    }
}

#[test]
fn bad_damper_parameters_are_typed_errors() {
    let x0: &[f64] = &[0.0];
    for p in [
        MrDamperParams {
            c0a: -1.0,
            ..MrDamperParams::spencer_1997()
        },
        MrDamperParams {
            eta: 0.0,
            ..MrDamperParams::spencer_1997()
        },
        MrDamperParams {
            n: 0.5,
            ..MrDamperParams::spencer_1997()
        },
        MrDamperParams {
            k1: f64::NAN,
            ..MrDamperParams::spencer_1997()
        },
    ] {
        let r = MrDamper::new(
            &[NodeIdx(0), NodeIdx(1)],
            &[x0, x0],
            1,
            1,
            1,
            Orientation::default(),
            p,
            VoltageCommand::new(0.0),
        );
        assert!(
            matches!(r, Err(ElementError::InvalidInput(ref m)) if m.contains("MRDamper")),
            "{r:?}"
        );
    }
}

#[test]
fn bearing_and_ssi_forces() {
    let x0: &[f64] = &[0.0, 0.0];
    let nodes = [NodeIdx(0), NodeIdx(1)];
    let b = ElastomericBearing {
        shear: BearingShear::Bilinear {
            k: 1000.0,
            dy: 0.01,
            b: 0.1,
        },
        axial_k: 1.0e6,
    };
    let mut e = b
        .element(&nodes, &[x0, x0], 2, 3, &[1], 2, Orientation::default())
        .unwrap();
    // shear 0.03 (3 dy, monotonic), axial -0.001
    let u = [0.0, 0.0, 0.0, 0.03, -0.001, 0.0];
    e.update(&ElementTrial {
        u: &u,
        v: &[0.0; 6],
        a: &[0.0; 6],
        u_committed: &[0.0; 6],
        dt: 0.0,
        time: 0.0,
    })
    .unwrap();
    let f = e.resisting_force();
    // bilinear: Fy + b k (u - dy) = 10 + 100 * 0.02 = 12
    assert!((f[3] - 12.0).abs() < 1e-9, "{f:?}");
    assert!((f[4] + 1000.0).abs() < 1e-9);
    let bad = ElastomericBearing {
        shear: BearingShear::ElasticPerfectlyPlastic { k: -1.0, dy: 0.01 },
        axial_k: 1.0,
    };
    assert!(bad
        .element(&nodes, &[x0, x0], 2, 3, &[1], 2, Orientation::default())
        .is_err());
    // SSI: translational k, c and rocking k, c
    let ssi = SsiFoundation {
        springs: vec![(1, 5.0e4, 300.0), (3, 2.0e6, 1.0e4)],
    };
    let mut e = ssi
        .element(&nodes, &[x0, x0], 2, 3, Orientation::default())
        .unwrap();
    let u = [0.0, 0.0, 0.0, 0.002, 0.0, 0.001];
    let v = [0.0, 0.0, 0.0, 0.1, 0.0, -0.02];
    e.update(&ElementTrial {
        u: &u,
        v: &v,
        a: &[0.0; 6],
        u_committed: &[0.0; 6],
        dt: 0.01,
        time: 0.0,
    })
    .unwrap();
    let f = e.resisting_force();
    assert!((f[3] - (5.0e4 * 0.002 + 300.0 * 0.1)).abs() < 1e-9);
    assert!((f[5] - (2.0e6 * 0.001 - 1.0e4 * 0.02)).abs() < 1e-9);
    assert!(SsiFoundation {
        springs: vec![(1, -1.0, 0.0)]
    }
    .element(&nodes, &[x0, x0], 2, 3, Orientation::default())
    .is_err());
}
