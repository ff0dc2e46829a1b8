//! Linear and P-Delta transformations: closed-form stiffness, P-Delta geometric stiffness,
//! tangent = finite difference of the resisting force.
//!
//! The P-Delta tangent is OpenSees's symmetric one (`B^T kb B + N/L` on the transverse
//! directions), which omits the term `(Delta / L) dN/du` of the exact derivative: it equals
//! the finite difference of the force where the ends have no relative transverse
//! displacement (`Delta = 0`, any axial force), and it is symmetric everywhere.

mod common;

use common::*;
use proptest::prelude::*;
use seisfe_elements::{ElasticSection3d, GeomTransf};
use seisfe_kernel::Element;

const SEC3: ElasticSection3d = ElasticSection3d {
    e: 2.0e4,
    a: 0.3,
    iz: 4.0e-3,
    iy: 2.5e-3,
    g: 8.0e3,
    j: 1.5e-3,
};

#[test]
fn linear_2d_inclined_matches_closed_form() {
    let (e, a, iz) = (2.0e5, 0.02, 3.0e-4);
    let beta: f64 = 0.6;
    let l = 3.0;
    let el = beam_2d(
        [1.0, 2.0],
        [1.0 + l * beta.cos(), 2.0 + l * beta.sin()],
        GeomTransf::Linear,
        e,
        a,
        iz,
    );
    let k = tangent(&el);
    let (c, s) = (beta.cos(), beta.sin());
    let (ea, b12, b6, b4, b2) = (
        e * a / l,
        12.0 * e * iz / l.powi(3),
        6.0 * e * iz / l.powi(2),
        4.0 * e * iz / l,
        2.0 * e * iz / l,
    );
    let expect = [
        ((0, 0), ea * c * c + b12 * s * s),
        ((0, 1), (ea - b12) * c * s),
        ((1, 1), ea * s * s + b12 * c * c),
        ((0, 2), -b6 * s),
        ((1, 2), b6 * c),
        ((2, 2), b4),
        ((2, 5), b2),
        ((0, 3), -(ea * c * c + b12 * s * s)),
        ((1, 4), -(ea * s * s + b12 * c * c)),
    ];
    for ((i, j), v) in expect {
        assert!(
            (k[(i, j)] - v).abs() <= 1e-12 * v.abs().max(ea),
            "K[{i}][{j}] = {} vs {v}",
            k[(i, j)]
        );
    }
}

#[test]
fn linear_3d_along_x_matches_closed_form() {
    let l = 2.5;
    let s = SEC3;
    let el = beam_3d(
        [0.0; 3],
        [l, 0.0, 0.0],
        GeomTransf::Linear,
        [0.0, 0.0, 1.0],
        s,
    );
    let k = tangent(&el);
    let ei = |i: f64| s.e * i;
    let expect = [
        ((0, 0), s.e * s.a / l),
        ((1, 1), 12.0 * ei(s.iz) / l.powi(3)),
        ((2, 2), 12.0 * ei(s.iy) / l.powi(3)),
        ((1, 5), 6.0 * ei(s.iz) / l.powi(2)),
        ((2, 4), -6.0 * ei(s.iy) / l.powi(2)),
        ((3, 3), s.g * s.j / l),
        ((4, 4), 4.0 * ei(s.iy) / l),
        ((5, 11), 2.0 * ei(s.iz) / l),
        ((4, 10), 2.0 * ei(s.iy) / l),
        ((7, 7), 12.0 * ei(s.iz) / l.powi(3)),
        ((3, 9), -s.g * s.j / l),
    ];
    for ((i, j), v) in expect {
        assert!(
            (k[(i, j)] - v).abs() <= 1e-12 * v.abs(),
            "K[{i}][{j}] = {} vs {v}",
            k[(i, j)]
        );
    }
}

#[test]
fn pdelta_2d_geometric_stiffness_is_n_over_l() {
    // Vertical column, axial shortening gives N < 0; lateral stiffness reduced by N/L.
    let (e, a, iz, l) = (3.0e4, 0.1, 1.0e-3, 4.0);
    let mut lin = beam_2d([0.0, 0.0], [0.0, l], GeomTransf::Linear, e, a, iz);
    let mut pd = beam_2d([0.0, 0.0], [0.0, l], GeomTransf::PDelta, e, a, iz);
    let u = [0.0, 0.0, 0.0, 0.0, -1e-3, 0.0];
    update(&mut lin, &u, &[0.0; 6]);
    update(&mut pd, &u, &[0.0; 6]);
    let n = -e * a / l * 1e-3;
    let (kl, kp) = (tangent(&lin), tangent(&pd));
    // Global x is the transverse direction of the column.
    assert!((kp[(3, 3)] - kl[(3, 3)] - n / l).abs() < 1e-9 * kl[(3, 3)].abs());
    assert!((kp[(0, 3)] - kl[(0, 3)] + n / l).abs() < 1e-9 * kl[(3, 3)].abs());
    // Lateral sway Delta: the shear couple N Delta / L appears in the force.
    let u = [0.0, 0.0, 0.0, 0.01, -1e-3, 0.0];
    update(&mut pd, &u, &[0.0; 6]);
    update(&mut lin, &u, &[0.0; 6]);
    let df = pd.resisting_force()[3] - lin.resisting_force()[3];
    assert!((df - n * 0.01 / l).abs() < 1e-12 * (n * 0.01 / l).abs().max(1e-300) + 1e-15);
}

fn unit_dir() -> impl Strategy<Value = [f64; 3]> {
    (0.0..std::f64::consts::TAU, -1.0..1.0_f64).prop_map(|(p, z)| {
        let r = (1.0 - z * z).sqrt();
        [r * p.cos(), r * p.sin(), z]
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn tangent_is_fd_of_force_2d(
        pdelta in any::<bool>(), ang in 0.0..std::f64::consts::TAU, l in 0.5..5.0_f64,
        u in prop::array::uniform6(-0.05..0.05_f64),
    ) {
        let t = if pdelta { GeomTransf::PDelta } else { GeomTransf::Linear };
        let el = beam_2d([0.3, -0.2], [0.3 + l * ang.cos(), -0.2 + l * ang.sin()], t, 2.0e4, 0.2, 2.0e-3);
        let mut u = u;
        if pdelta {
            without_transverse_delta(&mut u, 3, &[ang.cos(), ang.sin(), 0.0]);
        }
        let mut tr = el.clone();
        update(&mut tr, &u, &[0.0; 6]);
        let k = tangent(&tr);
        let fd = fd_jacobian(&el, &u, &[0.0; 6], 1e-6, false);
        prop_assert!(rel_diff(&k, &fd) < 1e-6, "rel diff {}", rel_diff(&k, &fd));
        prop_assert!(asymmetry(&k) < 1e-12);
    }

    #[test]
    fn tangent_is_fd_of_force_3d(
        pdelta in any::<bool>(), dir in unit_dir(), vz in unit_dir(), l in 0.5..5.0_f64,
        u in prop::collection::vec(-0.05..0.05_f64, 12),
    ) {
        let c = [dir[1] * vz[2] - dir[2] * vz[1], dir[2] * vz[0] - dir[0] * vz[2], dir[0] * vz[1] - dir[1] * vz[0]];
        prop_assume!(c.iter().map(|x| x * x).sum::<f64>() > 0.01);
        let t = if pdelta { GeomTransf::PDelta } else { GeomTransf::Linear };
        let el = beam_3d([1.0, 0.0, -1.0], [1.0 + l * dir[0], l * dir[1], -1.0 + l * dir[2]], t, vz, SEC3);
        let mut u = u;
        if pdelta {
            without_transverse_delta(&mut u, 6, &dir);
        }
        let mut tr = el.clone();
        update(&mut tr, &u, &[0.0; 12]);
        let k = tangent(&tr);
        let fd = fd_jacobian(&el, &u, &[0.0; 12], 1e-6, false);
        prop_assert!(rel_diff(&k, &fd) < 1e-6, "rel diff {}", rel_diff(&k, &fd));
        prop_assert!(asymmetry(&k) < 1e-12);
    }
}

/// Moves node J's translations so that the ends keep only their relative displacement along
/// the chord `dir` (unit; 2D: its first two components): `Delta = 0`.
fn without_transverse_delta(u: &mut [f64], ndf: usize, dir: &[f64; 3]) {
    let ndm = if ndf == 3 { 2 } else { 3 };
    let along: f64 = (0..ndm).map(|i| (u[ndf + i] - u[i]) * dir[i]).sum();
    for i in 0..ndm {
        u[ndf + i] = u[i] + along * dir[i];
    }
}
