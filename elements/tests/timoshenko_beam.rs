//! Elastic Timoshenko beam: cantilever tip deflection `PL^3/(3EI) + PL/(G Av)`, the
//! Euler-Bernoulli limit, mass totals, FD tangent, commit/revert, input errors.

mod common;

use common::*;
use faer::Mat;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use seisfe_elements::{
    ElasticBeamColumn, ElasticSection2d, ElasticTimoshenkoBeam, GeomTransf, LineMass,
    TimoshenkoSection2d, TimoshenkoSection3d,
};
use seisfe_kernel::{Element, NodeIdx, Response};

const N2: [NodeIdx; 2] = [NodeIdx(0), NodeIdx(1)];
const S2: TimoshenkoSection2d = TimoshenkoSection2d {
    e: 2.0e5,
    g: 8.0e4,
    a: 0.02,
    iz: 1.5e-4,
    avy: 0.015,
};
const S3: TimoshenkoSection3d = TimoshenkoSection3d {
    e: 2.0e5,
    g: 8.0e4,
    a: 0.02,
    jx: 2.0e-4,
    iy: 1.0e-4,
    iz: 1.5e-4,
    avy: 0.015,
    avz: 0.012,
};

fn beam2(
    c: [&[f64]; 2],
    s: TimoshenkoSection2d,
    t: GeomTransf,
    m: LineMass,
) -> ElasticTimoshenkoBeam {
    ElasticTimoshenkoBeam::new_2d(&N2, &c, 2, s, t, m).unwrap()
}

fn tip(el: &dyn Element, p: &[f64]) -> Vec<f64> {
    let k = tangent(el);
    let ndf = el.ndf();
    let kr = DMatrix::from_fn(ndf, ndf, |i, j| k[(ndf + i, ndf + j)]);
    kr.lu()
        .solve(&DVector::from_column_slice(p))
        .unwrap()
        .iter()
        .copied()
        .collect()
}

#[test]
fn cantilever_2d_tip_deflection_has_the_shear_term() {
    let (l, p) = (2.0, 10.0);
    let (c, s) = (0.6, 0.8); // inclined, load perpendicular to the axis
    let el = beam2(
        [&[0.0, 0.0], &[l * c, l * s]],
        S2,
        GeomTransf::Linear,
        LineMass::None,
    );
    let u = tip(&el, &[-p * s, p * c, 0.0]);
    let w = -u[0] * s + u[1] * c;
    let exact = p * l.powi(3) / (3.0 * S2.e * S2.iz) + p * l / (S2.g * S2.avy);
    assert!((w - exact).abs() < 1e-12 * exact, "{w} vs {exact}");
    // the end rotation is the bending one, PL^2/(2EI) (shear adds no rotation)
    let rot = p * l * l / (2.0 * S2.e * S2.iz);
    assert!((u[2] - rot).abs() < 1e-12 * rot);
}

#[test]
fn cantilever_3d_both_planes_and_twist() {
    let l = 2.5;
    // along global X, vecxz = Z: local y = Y, local z = Z
    let c: [&[f64]; 2] = [&[0.0, 0.0, 0.0], &[l, 0.0, 0.0]];
    let el = ElasticTimoshenkoBeam::new_3d(
        &N2,
        &c,
        3,
        S3,
        GeomTransf::Linear,
        [0.0, 0.0, 1.0],
        LineMass::None,
    )
    .unwrap();
    let (py, pz, t) = (3.0, 5.0, 2.0);
    let u = tip(&el, &[0.0, py, pz, t, 0.0, 0.0]);
    let wy = py * l.powi(3) / (3.0 * S3.e * S3.iz) + py * l / (S3.g * S3.avy);
    let wz = pz * l.powi(3) / (3.0 * S3.e * S3.iy) + pz * l / (S3.g * S3.avz);
    assert!((u[1] - wy).abs() < 1e-12 * wy);
    assert!((u[2] - wz).abs() < 1e-12 * wz);
    assert!((u[3] - t * l / (S3.g * S3.jx)).abs() < 1e-12 * u[3]);
    // rotations: about Z positive for +Y load, about Y negative for +Z load
    assert!((u[5] - py * l * l / (2.0 * S3.e * S3.iz)).abs() < 1e-12 * u[5]);
    assert!((u[4] + pz * l * l / (2.0 * S3.e * S3.iy)).abs() < 1e-12 * u[4].abs());
}

#[test]
fn stiff_shear_gives_the_euler_bernoulli_element() {
    let s = TimoshenkoSection2d { avy: 1e12, ..S2 };
    let c: [&[f64]; 2] = [&[0.0, 0.0], &[0.6, 0.8]];
    let t = beam2(c, s, GeomTransf::Linear, LineMass::None);
    let eb = ElasticBeamColumn::new_2d(
        &N2,
        &c,
        2,
        ElasticSection2d {
            e: S2.e,
            a: S2.a,
            iz: S2.iz,
        },
        GeomTransf::Linear,
        LineMass::None,
    )
    .unwrap();
    assert!(rel_diff(&tangent(&t), &tangent(&eb)) < 1e-9);
}

fn mass(el: &dyn Element) -> Mat<f64> {
    let n = el.num_dof();
    let mut m = Mat::<f64>::zeros(n, n);
    el.mass(m.as_mut());
    m
}

#[test]
fn mass_moves_rho_l_rigidly_in_each_direction() {
    let (rho, l) = (3.0, 2.0);
    let c: [&[f64]; 2] = [&[0.0, 0.0], &[0.0, l]];
    for m in [LineMass::Lumped(rho), LineMass::Consistent(rho)] {
        let el = beam2(c, S2, GeomTransf::Linear, m);
        let mm = mass(&el);
        for d in 0..2 {
            let x: Vec<f64> = (0..6).map(|i| if i % 3 == d { 1.0 } else { 0.0 }).collect();
            let total: f64 = (0..6)
                .map(|i| (0..6).map(|j| x[i] * mm[(i, j)] * x[j]).sum::<f64>())
                .sum();
            assert!(
                (total - rho * l).abs() < 1e-12 * rho * l,
                "{m:?} dir {d}: {total}"
            );
        }
    }
    // the consistent Euler-Bernoulli limit (phi -> 0) without rotary inertia is 156/420
    let s = TimoshenkoSection2d {
        avy: 1e12,
        iz: 1e-12,
        ..S2
    };
    let el = beam2(
        [&[0.0, 0.0], &[l, 0.0]],
        s,
        GeomTransf::Linear,
        LineMass::Consistent(rho),
    );
    let mm = mass(&el);
    assert!((mm[(1, 1)] - 156.0 * rho * l / 420.0).abs() < 1e-9);
    assert!((mm[(2, 5)] + 3.0 * rho * l.powi(3) / 420.0).abs() < 1e-9);
}

#[test]
fn bad_input_is_refused_with_the_element_named() {
    let c: [&[f64]; 2] = [&[0.0, 0.0], &[1.0, 0.0]];
    let e = ElasticTimoshenkoBeam::new_2d(
        &N2,
        &c,
        2,
        TimoshenkoSection2d { avy: 0.0, ..S2 },
        GeomTransf::Linear,
        LineMass::None,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("ElasticTimoshenkoBeam") && e.contains("Avy"),
        "{e}"
    );
    let c3: [&[f64]; 2] = [&[0.0, 0.0, 0.0], &[1.0, 0.0, 0.0]];
    let e = ElasticTimoshenkoBeam::new_3d(
        &N2,
        &c3,
        3,
        S3,
        GeomTransf::PDelta,
        [0.0, 0.0, 1.0],
        LineMass::None,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("Linear"), "{e}");
    let zero: [&[f64]; 2] = [&[1.0, 1.0], &[1.0, 1.0]];
    assert!(
        ElasticTimoshenkoBeam::new_2d(&N2, &zero, 2, S2, GeomTransf::Linear, LineMass::None)
            .is_err()
    );
}

#[test]
fn pdelta_softens_under_compression_as_the_geometric_stiffness() {
    // under axial compression N the lateral stiffness of J changes by N times the
    // geometric term (30 phi^2 + 60 phi + 36) / (30 L (1 + phi)^2) (6/(5L) for phi = 0)
    let l = 3.0;
    let c: [&[f64]; 2] = [&[0.0, 0.0], &[0.0, l]];
    let mut el = beam2(c, S2, GeomTransf::PDelta, LineMass::None);
    let k0 = tangent(&el)[(3, 3)];
    // shorten the element: N_J = EA/L * (-du) < 0
    let du = -1e-4;
    update(&mut el, &[0.0, 0.0, 0.0, 0.0, du, 0.0], &[0.0; 6]);
    let n = S2.e * S2.a / l * du;
    let phi = 12.0 * S2.e * S2.iz / (l * l * S2.g * S2.avy);
    let kg = n * (30.0 * phi * phi + 60.0 * phi + 36.0) / (30.0 * l * (1.0 + phi).powi(2));
    let k1 = tangent(&el)[(3, 3)];
    assert!((k1 - (k0 + kg)).abs() < 1e-10 * k0, "{k1} vs {}", k0 + kg);
    // the local force carries the axial force at J
    let local = el.response(&Response::LocalForce).unwrap();
    assert!((local[3] - n).abs() < 1e-12 * n.abs(), "{local:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Linear geometry: the tangent is the derivative of the force (2D and 3D), and
    /// revert restores the committed state exactly.
    #[test]
    fn tangent_is_fd_of_force_and_revert_restores(
        three in any::<bool>(),
        u1 in prop::collection::vec(-0.01..0.01_f64, 12),
        u2 in prop::collection::vec(-0.01..0.01_f64, 12),
    ) {
        let mut el: Box<dyn Element> = if three {
            let c: [&[f64]; 2] = [&[0.0, 0.0, 0.0], &[0.6, 0.8, 1.0]];
            Box::new(ElasticTimoshenkoBeam::new_3d(&N2, &c, 3, S3, GeomTransf::Linear, [0.0, 0.0, 1.0], LineMass::Consistent(2.0)).unwrap())
        } else {
            Box::new(beam2([&[0.0, 0.0], &[0.6, 0.8]], S2, GeomTransf::Linear, LineMass::Lumped(2.0)))
        };
        let n = el.num_dof();
        update(el.as_mut(), &u1[..n], &vec![0.0; n]);
        el.commit().unwrap();
        let k = tangent(el.as_ref());
        let fd = fd_jacobian(el.as_ref(), &u1[..n], &vec![0.0; n], 1e-7, false);
        prop_assert!(rel_diff(&k, &fd) < 1e-7, "{}", rel_diff(&k, &fd));
        let f1 = el.resisting_force().to_vec();
        update(el.as_mut(), &u2[..n], &vec![0.0; n]);
        el.revert();
        prop_assert_eq!(el.resisting_force().to_vec(), f1);
        el.revert_to_start();
        prop_assert!(el.resisting_force().iter().all(|f| *f == 0.0));
    }
}
