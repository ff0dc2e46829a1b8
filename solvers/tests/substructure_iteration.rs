//! The alpha-OS coordinator with a nonlinear viscous damper `c |v|^0.5 sgn v` (Eq. 2.20):
//! the Newton (Eq. 2.19-2.24) and Broyden (Eq. 3.3-3.5) iterations on the acceleration
//! against a converged reference (classic RK4 at a 100x finer step, itself checked by step
//! halving), against each other, and the explicit scheme's larger error (the damper force at
//! the predictor velocity) that the iterations remove.

mod common;

use common::add_pair;
use faer::MatMut;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx};
use seisfe_solvers::substructure::{
    AccelIteration, AlphaOsCoordinator, DeviceSubstructure, Interface, SubstructureError,
};

/// Ground-to-DOF element `f = k d + c |d'|^alpha sgn d'`, damping tangent
/// `alpha c max(|d'|, 1e-11)^(alpha - 1)` (the OpenSees `Viscous` floor).
#[derive(Clone, Debug)]
struct Device {
    nodes: [NodeIdx; 2],
    k: f64,
    c: f64,
    alpha: f64,
    f: [f64; 2],
    ct: f64,
}

impl Device {
    fn new(k: f64, c: f64, alpha: f64) -> Self {
        Self {
            nodes: [NodeIdx(0), NodeIdx(1)],
            k,
            c,
            alpha,
            f: [0.0; 2],
            ct: 0.0,
        }
    }
}

impl Element for Device {
    fn type_name(&self) -> &'static str {
        "testDevice"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, t: &ElementTrial<'_>) -> Result<(), ElementError> {
        let d = t.u[1] - t.u[0];
        let v = t.v[1] - t.v[0];
        let f = self.k * d + self.c * v.abs().powf(self.alpha) * v.signum();
        self.f = [-f, f];
        self.ct = self.alpha * self.c * v.abs().max(1e-11).powf(self.alpha - 1.0);
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.f
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        add_pair(k, self.k);
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        add_pair(k, self.k);
    }
    fn has_damping(&self) -> bool {
        self.c != 0.0
    }
    fn damping(&self, c: MatMut<'_, f64>) {
        add_pair(c, self.ct);
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
}

const M: f64 = 1.0;
const K: f64 = 40.0;
const C: f64 = 3.0;
const T_END: f64 = 3.0;

fn force(t: f64) -> f64 {
    10.0 * (4.0 * t).sin()
}

/// Accelerations of `m x'' + k x + c |x'|^0.5 sgn x' = f(t)` from rest by RK4, step `h`,
/// sampled every `every` steps.
fn rk4(h: f64, every: usize) -> Vec<f64> {
    let acc = |t: f64, x: f64, v: f64| (force(t) - K * x - C * v.abs().sqrt() * v.signum()) / M;
    let (mut x, mut v, mut t) = (0.0, 0.0, 0.0);
    let steps = (T_END / h).round() as usize;
    let mut out = Vec::new();
    for s in 1..=steps {
        let (k1x, k1v) = (v, acc(t, x, v));
        let (k2x, k2v) = (
            v + h / 2.0 * k1v,
            acc(t + h / 2.0, x + h / 2.0 * k1x, v + h / 2.0 * k1v),
        );
        let (k3x, k3v) = (
            v + h / 2.0 * k2v,
            acc(t + h / 2.0, x + h / 2.0 * k2x, v + h / 2.0 * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, acc(t + h, x + h * k3x, v + h * k3v));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t = s as f64 * h;
        if s % every == 0 {
            out.push(acc(t, x, v));
        }
    }
    out
}

/// The SDOF split into a spring part (predictor, Eq. 2.5) and a damper part (iterated):
/// accelerations per step and the iterations of every step.
fn coordinator(iteration: AccelIteration, dt: f64) -> (Vec<f64>, Vec<usize>) {
    sdof(iteration, dt, (K, C, 0.5), 0.0, T_END)
}

/// `m = 1`, spring `k`, damper `c |v|^alpha_d` as an iterated part, inherent damping
/// `c_m` in the coordinator's `C`, under [`force`] for `t_end`.
fn sdof(
    iteration: AccelIteration,
    dt: f64,
    (k, c, alpha_d): (f64, f64, f64),
    c_m: f64,
    t_end: f64,
) -> (Vec<f64>, Vec<usize>) {
    let part = |name: &str, k: f64, c: f64| Interface {
        substructure: Box::new(
            DeviceSubstructure::new(
                name,
                1,
                vec![(Box::new(Device::new(k, c, alpha_d)), vec![None, Some(0)])],
            )
            .unwrap(),
        ),
        dofs: vec![0],
    };
    let mut co = AlphaOsCoordinator::new(
        -0.05,
        1,
        vec![M],
        vec![c_m],
        vec![part("spring", k, 0.0), part("damper", 0.0, c)],
    )
    .unwrap();
    co.set_iteration(iteration, &[1]).unwrap();
    let steps = (t_end / dt).round() as usize;
    let (mut a, mut its) = (Vec::new(), Vec::new());
    for s in 1..=steps {
        co.step(dt, &[force(s as f64 * dt)]).unwrap();
        a.push(co.acceleration()[0]);
        its.push(co.last_iterations());
    }
    (a, its)
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(16))]

    /// A linear damper (`alpha_d = 1`) iterated by Newton or Broyden is the same scheme as
    /// the damping put into the coordinator's `C` (Eq. 2.6: `gamma dt (1+alpha) C` in `M^`),
    /// an independent path; for `alpha_d < 1`, Newton and Broyden solve the same Eq. 2.19.
    #[test]
    fn iterated_damper_matches_implicit_damping_and_methods_agree(
        k in 10.0f64..100.0,
        c in 0.1f64..10.0,
        alpha_d in 0.35f64..1.0,
        dt in 1e-3f64..1e-2,
    ) {
        let implicit = sdof(AccelIteration::Explicit, dt, (k, 0.0, 1.0), c, 1.0).0;
        let peak = implicit.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for it in [AccelIteration::newton(), AccelIteration::broyden()] {
            let linear = sdof(it, dt, (k, c, 1.0), 0.0, 1.0).0;
            proptest::prop_assert!(max_diff(&linear, &implicit) <= 1e-8 * peak);
        }
        let newton = sdof(AccelIteration::newton(), dt, (k, c, alpha_d), 0.0, 1.0).0;
        let broyden = sdof(AccelIteration::broyden(), dt, (k, c, alpha_d), 0.0, 1.0).0;
        let peak = newton.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        proptest::prop_assert!(max_diff(&newton, &broyden) <= 1e-7 * peak);
    }
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn newton_and_broyden_remove_the_predictor_damper_error() {
    let dt = 1e-3;
    // reference: RK4 at dt / 100, checked against dt / 200
    let reference = rk4(dt / 100.0, 100);
    let finer = rk4(dt / 200.0, 200);
    let peak = reference.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(peak > 5.0, "the SDOF moves ({peak})");
    assert!(
        max_diff(&reference, &finer) < 1e-4 * peak,
        "reference converged: {}",
        max_diff(&reference, &finer) / peak
    );
    let (newton, n_its) = coordinator(AccelIteration::newton(), dt);
    let (broyden, b_its) = coordinator(AccelIteration::broyden(), dt);
    let (explicit, e_its) = coordinator(AccelIteration::Explicit, dt);
    let err = |x: &[f64]| max_diff(x, &reference) / peak;
    let (en, eb, ee) = (err(&newton), err(&broyden), err(&explicit));
    // the two iterations solve the same equation (Eq. 2.19) to 1e-10 of the force scale
    assert!(max_diff(&newton, &broyden) < 1e-8 * peak, "{en} {eb}");
    // alpha-OS with the damper iterated: second order away from the reversals, sqrt(v)
    // cusps at reversals; measured 2.1e-3 (explicit 2.0e-2)
    assert!(en < 1e-2, "Newton error {en}");
    assert!(ee > 5.0 * en, "explicit {ee} vs Newton {en}");
    assert!(e_its.iter().all(|&k| k == 1));
    let mean = |v: &[usize]| v.iter().sum::<usize>() as f64 / v.len() as f64;
    let most = |v: &[usize]| *v.iter().max().unwrap();
    println!(
        "error / peak: Newton {en:.3e}, Broyden {eb:.3e}, explicit {ee:.3e}; iterations per step: Newton mean {:.2} max {}, Broyden mean {:.2} max {}",
        mean(&n_its),
        most(&n_its),
        mean(&b_its),
        most(&b_its)
    );
    assert!(mean(&n_its) > 1.0 && most(&n_its) < 100);
    assert!(mean(&b_its) > 1.0 && most(&b_its) < 100);
}

#[test]
fn iteration_input_errors_are_typed() {
    let mut co = AlphaOsCoordinator::new(
        0.0,
        1,
        vec![1.0],
        vec![0.0],
        vec![Interface {
            substructure: Box::new(
                DeviceSubstructure::new(
                    "damper",
                    1,
                    vec![(Box::new(Device::new(1.0, 1.0, 0.5)), vec![None, Some(0)])],
                )
                .unwrap(),
            ),
            dofs: vec![0],
        }],
    )
    .unwrap();
    let bad = [
        co.set_iteration(AccelIteration::newton(), &[3]),
        co.set_iteration(
            AccelIteration::Newton {
                tol: 0.0,
                max_iter: 10,
            },
            &[0],
        ),
        co.set_iteration(
            AccelIteration::Broyden {
                tol: 1e-8,
                max_iter: 0,
            },
            &[0],
        ),
    ];
    for r in bad {
        assert!(matches!(r, Err(SubstructureError::Invalid { .. })), "{r:?}");
    }
    // one iteration cannot converge on the nonlinear damper: a typed error naming the step
    co.set_iteration(
        AccelIteration::Broyden {
            tol: 1e-14,
            max_iter: 1,
        },
        &[0],
    )
    .unwrap();
    match co.step(0.01, &[1.0]) {
        Err(SubstructureError::NotConverged {
            method: "Broyden",
            iterations: 1,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
}
