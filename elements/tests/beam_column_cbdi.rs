//! The force-based beam-column with curvature-based displacement interpolation
//! (`ForceBeamColumn::with_cbdi`, OpenSees `forceBeamColumnCBDI`): the elastic bending
//! stiffness under axial force equals the closed-form beam-column (stability) functions, with
//! no axial force it equals the plain force-based element, and with an elastic-plastic fiber
//! section at random plastic states the tangent equals the central finite difference of the
//! resisting force and commit/revert restore the state.

mod beam_column_common;

use beam_column_common::{fd_tangent, max_abs, max_diff, set_u, tangent};
use proptest::prelude::*;
use seisfe_elements::{BeamIntegration, ForceBeamColumn, ForceIteration, GeomTransf};
use seisfe_kernel::{Element, NodeIdx, Section};
use seisfe_materials::{ElasticSection2d, Fiber, FiberSection2d, Steel01};

const L: f64 = 3.0;
const EPS_Y: f64 = 250e3 / 200e6;
const H: f64 = 0.4;
const B: f64 = 0.3;

/// Iterations to machine precision (OpenSees's defaults stop at an absolute energy of 1e-12).
fn tight() -> ForceIteration {
    ForceIteration {
        max_iters: 200,
        tol: 1e-40,
        ..ForceIteration::default()
    }
}

fn fiber_section() -> Box<dyn Section> {
    let ny = 10;
    let fibers = (0..ny)
        .map(|i| {
            let y = -H / 2.0 + H * (i as f64 + 0.5) / ny as f64;
            let m = Steel01::new(250e3, 200e6, 0.05).unwrap();
            Fiber::new(y, 0.0, H * B / ny as f64, m).unwrap()
        })
        .collect();
    Box::new(FiberSection2d::new(fibers).unwrap())
}

fn element(
    section: Box<dyn Section>,
    xj: [f64; 2],
    points: usize,
    transf: GeomTransf,
    cbdi: bool,
) -> ForceBeamColumn {
    let nodes = [NodeIdx(0), NodeIdx(1)];
    let integ = BeamIntegration::lobatto(points).unwrap();
    let xi = [0.0, 0.0];
    let c: [&[f64]; 2] = [&xi, &xj];
    let e = ForceBeamColumn::new_2d(&nodes, &c, 2, vec![section], &integ, transf).unwrap();
    if cbdi {
        e.with_cbdi(&integ)
            .unwrap()
            .with_iteration(tight())
            .unwrap()
    } else {
        e
    }
}

/// Basic bending stiffness `[k_ii, k_ij]` of a prismatic elastic beam-column under the axial
/// compression `p` (Timoshenko & Gere): with `u = L sqrt(p / EI)`,
/// `k_ii = (EI/L) u (sin u - u cos u) / d`, `k_ij = (EI/L) u (u - sin u) / d`,
/// `d = 2 - 2 cos u - u sin u`.
fn stability(ei: f64, p: f64) -> [f64; 2] {
    let u = L * (p / ei).sqrt();
    let d = 2.0 - 2.0 * u.cos() - u * u.sin();
    [
        ei / L * u * (u.sin() - u * u.cos()) / d,
        ei / L * u * (u - u.sin()) / d,
    ]
}

#[test]
fn elastic_bending_stiffness_equals_the_stability_functions() {
    let (e, a, iz) = (200e6, 0.01, 1e-4);
    let ei = e * iz;
    let p_euler = std::f64::consts::PI.powi(2) * ei / (L * L);
    for (frac, points, tol) in [(0.3, 7, 1e-6), (0.6, 9, 1e-6), (0.6, 5, 2e-3)] {
        let p = frac * p_euler;
        let sec = Box::new(ElasticSection2d::new(e, a, iz).unwrap());
        let mut el = element(sec, [L, 0.0], points, GeomTransf::Linear, true);
        // Axial shortening for N = -p, then a small rotation at I (the shortening from the
        // bending, O(theta^2), is negligible).
        let (v0, theta) = (-p * L / (e * a), 1e-7);
        approach(&mut el, &[0.0; 6], &[0.0, 0.0, 0.0, v0, 0.0, 0.0], 20);
        set_u(&mut el, &[0.0, 0.0, theta, v0, 0.0, 0.0]).unwrap();
        let q = el.basic_force().to_vec();
        let [kii, kij] = stability(ei, p);
        let (ekii, ekij) = ((q[1] / theta - kii) / kii, (q[2] / theta - kij) / kij);
        assert!(
            (q[0] + p).abs() < 1e-6 * p,
            "axial force {} for {}",
            q[0],
            -p
        );
        assert!(
            ekii.abs() < tol && ekij.abs() < tol,
            "P = {frac} Pe, {points} points: k_ii error {ekii:e}, k_ij error {ekij:e}"
        );
    }
}

#[test]
fn without_axial_force_cbdi_equals_the_force_based_element() {
    let u = [0.0, 0.0, 2e-6, 0.0, 1e-6, -1e-6];
    let mut plain = element(fiber_section(), [L, 0.0], 5, GeomTransf::Linear, false);
    let mut cbdi = element(fiber_section(), [L, 0.0], 5, GeomTransf::Linear, true);
    set_u(&mut plain, &u).unwrap();
    set_u(&mut cbdi, &u).unwrap();
    // Small rotations: the shortening by the deflections (`w kappa / 2`, a tension here)
    // and the moments of the axial force are of second order.
    let (a, b) = (plain.basic_force(), cbdi.basic_force());
    assert!(((a[1] - b[1]) / a[1]).abs() < 1e-9, "{a:?} vs {b:?}");
    assert!(((a[2] - b[2]) / a[2]).abs() < 1e-9, "{a:?} vs {b:?}");
    assert_eq!(cbdi.type_name(), "forceBeamColumnCBDI");
}

#[test]
fn three_dimensional_and_shear_sections_are_refused() {
    let nodes = [NodeIdx(0), NodeIdx(1)];
    let integ = BeamIntegration::lobatto(5).unwrap();
    let (xi, xj) = ([0.0, 0.0, 0.0], [0.0, 0.0, L]);
    let c: [&[f64]; 2] = [&xi, &xj];
    let sec =
        Box::new(seisfe_materials::ElasticSection3d::new(1.0, 1.0, 1.0, 1.0, 1.0, 1.0).unwrap());
    let e = ForceBeamColumn::new_3d(
        &nodes,
        &c,
        3,
        vec![sec],
        &integ,
        GeomTransf::Linear,
        [1.0, 0.0, 0.0],
    )
    .unwrap();
    let err = e.with_cbdi(&integ).unwrap_err().to_string();
    assert!(
        err.contains("forceBeamColumnCBDI") && err.contains("2D"),
        "{err}"
    );
    let hinge = BeamIntegration::hinge(seisfe_elements::HingeKind::Radau, 0.3, 0.3).unwrap();
    let sec = Box::new(ElasticSection2d::new(1.0, 1.0, 1.0).unwrap());
    let (xi, xj) = ([0.0, 0.0], [L, 0.0]);
    let c: [&[f64]; 2] = [&xi, &xj];
    let e = ForceBeamColumn::new_2d(&nodes, &c, 2, vec![sec], &hinge, GeomTransf::Linear);
    let err = e.unwrap().with_cbdi(&hinge).unwrap_err().to_string();
    assert!(err.contains("hinge"), "{err}");
}

/// Moves the trial displacements from `from` to `to` in `n` equal increments: OpenSees's
/// CBDI iteration corrects the forces with the basic stiffness of the previous update, so a
/// jump across the yielding of the fibers diverges (as in OpenSees).
fn approach(el: &mut dyn Element, from: &[f64], to: &[f64], n: usize) {
    for k in 1..=n {
        let t = k as f64 / n as f64;
        let u: Vec<f64> = from.iter().zip(to).map(|(a, b)| a + t * (b - a)).collect();
        set_u(el, &u).unwrap();
    }
}

/// Increments per path in the property tests.
const STEPS: usize = 50;

fn transf(k: u8) -> GeomTransf {
    match k {
        0 => GeomTransf::Linear,
        1 => GeomTransf::PDelta,
        _ => GeomTransf::Corotational,
    }
}

/// DOF scales of the horizontal element: curvatures of a few yield curvatures
/// (transverse `kappa_y L^2`, rotations `kappa_y L`) with axial strains below yield. OpenSees's
/// CBDI iteration corrects the forces with the previous update's stiffness, so it diverges
/// when the whole section yields within one update (as under a plastic axial strain).
fn scales() -> Vec<f64> {
    let kappa = 2.0 * EPS_Y / H;
    let (t, r) = (kappa * L * L, kappa * L);
    let a = 0.2 * EPS_Y * L;
    vec![a, t, r, a, t, r]
}

fn displacements(unit: &[f64]) -> Vec<f64> {
    unit.iter().zip(scales()).map(|(x, s)| x * s).collect()
}

/// The element at a plastic state: `pre` committed, then the trial `u`.
fn at_state(k: u8, pre: &[f64], u: &[f64]) -> ForceBeamColumn {
    let mut el = element(fiber_section(), [L, 0.0], 5, transf(k), true);
    let pre = displacements(pre);
    approach(&mut el, &[0.0; 6], &pre, STEPS);
    el.commit().unwrap();
    approach(&mut el, &pre, &displacements(u), STEPS);
    el
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// Linear and Corotational (PDelta's tangent omits, as OpenSees's, the change of the
    /// axial force times the chord offset, so it is not the exact derivative).
    #[test]
    fn tangent_equals_central_difference(
        k in prop::sample::select(vec![0u8, 2]),
        pre in prop::collection::vec(-1.0..1.0f64, 6),
        u in prop::collection::vec(-1.0..1.0f64, 6),
    ) {
        let mut el = at_state(k, &pre, &u);
        let u = displacements(&u);
        let kt = tangent(&el);
        let kfd = fd_tangent(&mut el, &u, 1e-7, &scales());
        let err = max_diff(&kt, &kfd) / max_abs(&kt);
        // Steel01 fibers are piecewise linear: a difference across a fiber's yield kink
        // is off by the kink, hence 1e-5 rather than rounding.
        prop_assert!(err < 1e-5, "transf {k}: {err:e}");
    }

    #[test]
    fn revert_restores_the_committed_state(
        k in 0u8..3,
        pre in prop::collection::vec(-1.0..1.0f64, 6),
        u in prop::collection::vec(-1.0..1.0f64, 6),
    ) {
        let mut el = at_state(k, &pre, &u);
        let mut reference = element(fiber_section(), [L, 0.0], 5, transf(k), true);
        let pre = displacements(&pre);
        approach(&mut reference, &[0.0; 6], &pre, STEPS);
        reference.commit().unwrap();
        el.revert();
        let scale = reference.resisting_force().iter().fold(1e-300_f64, |m, x| m.max(x.abs()));
        for (a, b) in el.resisting_force().iter().zip(reference.resisting_force()) {
            prop_assert!((a - b).abs() <= 1e-9 * scale, "after revert {a} vs {b}");
        }
        // The same trial from the reverted and from the reference element.
        let target = displacements(&u);
        approach(&mut el, &pre, &target, STEPS);
        approach(&mut reference, &pre, &target, STEPS);
        let scale = reference.resisting_force().iter().fold(1e-300_f64, |m, x| m.max(x.abs()));
        for (a, b) in el.resisting_force().iter().zip(reference.resisting_force()) {
            prop_assert!((a - b).abs() <= 1e-8 * scale, "after revert and retrial {a} vs {b}");
        }
        el.revert_to_start();
        prop_assert!(el.resisting_force().iter().all(|x| x.abs() < 1e-12 * scale));
    }
}
