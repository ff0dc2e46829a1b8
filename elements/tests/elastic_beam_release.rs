//! Moment releases of the elastic beam-column (OpenSees `-release`, `-releasez`,
//! `-releasey`): the propped cantilever's `3EI/L`, zero end moments, FD tangent.

mod common;

use common::*;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use seisfe_elements::{
    ElasticBeamColumn, ElasticSection2d, ElasticSection3d, GeomTransf, LineMass, MomentRelease,
};
use seisfe_kernel::{Element, NodeIdx, Response};

const N2: [NodeIdx; 2] = [NodeIdx(0), NodeIdx(1)];
const SEC3: ElasticSection3d = ElasticSection3d {
    e: 2.0e4,
    a: 0.3,
    iz: 4.0e-3,
    iy: 2.5e-3,
    g: 8.0e3,
    j: 1.5e-3,
};

fn released_2d(
    transf: GeomTransf,
    release: MomentRelease,
    (e, a, iz): (f64, f64, f64),
) -> ElasticBeamColumn {
    let c: [&[f64]; 2] = [&[0.0, 0.0], &[3.0, 0.0]];
    ElasticBeamColumn::new_2d(
        &N2,
        &c,
        2,
        ElasticSection2d { e, a, iz },
        transf,
        LineMass::None,
    )
    .unwrap()
    .with_release_z(release)
}

/// Stiffness of the free DOFs `free` of one element.
fn reduced(el: &dyn Element, free: &[usize]) -> DMatrix<f64> {
    let k = tangent(el);
    DMatrix::from_fn(free.len(), free.len(), |i, j| k[(free[i], free[j])])
}

#[test]
fn release_at_i_gives_the_propped_cantilever_stiffness_3ei_over_l() {
    // node I pinned (translations fixed, rotation free and released), node J clamped except
    // its transverse translation: the transverse stiffness of a propped cantilever is 3EI/L^3
    let (e, a, iz, l): (f64, f64, f64, f64) = (2.0e5, 0.01, 8.0e-5, 3.0);
    let el = released_2d(GeomTransf::Linear, MomentRelease::I, (e, a, iz));
    let k = tangent(&el);
    assert!((k[(4, 4)] - 3.0 * e * iz / l.powi(3)).abs() < 1e-12 * k[(4, 4)]);
    // the rotation of J against a moment: 3EI/L
    assert!((k[(5, 5)] - 3.0 * e * iz / l).abs() < 1e-12 * k[(5, 5)]);
    // no stiffness on the released rotation of I
    assert_eq!(k[(2, 2)], 0.0);
    // a propped cantilever with a tip moment at the fixed-then-free J: theta = M L / (3 EI)
    let kr = reduced(&el, &[5]);
    let m = 7.0;
    let theta = kr.lu().solve(&DVector::from_vec(vec![m])).unwrap()[0];
    assert!((theta - m * l / (3.0 * e * iz)).abs() < 1e-12 * theta);
}

#[test]
fn released_end_moments_are_zero_and_codes_map() {
    let sec = (2.0e5, 0.01, 8.0e-5);
    let u = [0.001, 0.002, 0.003, -0.001, 0.004, -0.002];
    for (code, zero_i, zero_j) in [(1, true, false), (2, false, true), (3, true, true)] {
        let r = MomentRelease::from_code(code).unwrap();
        let mut el = released_2d(GeomTransf::Linear, r, sec);
        update(&mut el, &u, &[0.0; 6]);
        let q = el.basic_force().to_vec();
        assert_eq!(q[1] == 0.0, zero_i, "code {code}: {q:?}");
        assert_eq!(q[2] == 0.0, zero_j, "code {code}: {q:?}");
        let local = el.response(&Response::LocalForce).unwrap();
        if zero_i {
            assert!(local[2].abs() < 1e-12, "{local:?}");
        }
        if zero_j {
            assert!(local[5].abs() < 1e-12, "{local:?}");
        }
    }
    assert!(MomentRelease::from_code(4).is_err());
    assert_eq!(MomentRelease::from_code(0).unwrap(), MomentRelease::None);
}

#[test]
fn releasey_in_3d_releases_bending_about_local_y_only() {
    let c: [&[f64]; 2] = [&[0.0, 0.0, 0.0], &[4.0, 0.0, 0.0]];
    let el = ElasticBeamColumn::new_3d(
        &N2,
        &c,
        3,
        SEC3,
        GeomTransf::Linear,
        [0.0, 0.0, 1.0],
        LineMass::None,
    )
    .unwrap()
    .with_release_z(MomentRelease::I)
    .with_release_y(MomentRelease::J)
    .unwrap();
    let k = tangent(&el);
    let l = 4.0;
    // local z = global Z (vecxz = Z), y = global Y: rotation about Z (dof 5, 11) is Iz
    assert_eq!(k[(5, 5)], 0.0);
    assert!((k[(11, 11)] - 3.0 * SEC3.e * SEC3.iz / l).abs() < 1e-12 * k[(11, 11)]);
    assert!((k[(4, 4)] - 3.0 * SEC3.e * SEC3.iy / l).abs() < 1e-12 * k[(4, 4)]);
    assert_eq!(k[(10, 10)], 0.0);
    // 2D elements have no y axis
    let el2 = released_2d(GeomTransf::Linear, MomentRelease::None, (1.0, 1.0, 1.0));
    assert!(el2.with_release_y(MomentRelease::I).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// With the corotational transformation, the tangent of a released element is the derivative of its force.
    #[test]
    fn released_tangent_is_fd_of_force(
        code in 1..4i64,
        u in prop::collection::vec(-0.01..0.01_f64, 6),
    ) {
        let r = MomentRelease::from_code(code).unwrap();
        let mut el = released_2d(GeomTransf::Corotational, r, (2.0e5, 0.01, 8.0e-5));
        update(&mut el, &u, &[0.0; 6]);
        el.commit().unwrap();
        let k = tangent(&el);
        let fd = fd_jacobian(&el, &u, &[0.0; 6], 1e-7, false);
        prop_assert!(rel_diff(&k, &fd) < 1e-6, "{}", rel_diff(&k, &fd));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// `localForce` comes from the basic forces (OpenSees's definition); with the Linear
    /// transformation it equals the global end forces rotated into the local axes.
    #[test]
    fn local_force_is_the_rotated_global_force_for_linear_geometry(
        u in prop::collection::vec(-0.01..0.01_f64, 12),
    ) {
        let c: [&[f64]; 2] = [&[0.0, 0.0, 0.0], &[1.0, 2.0, 2.0]];
        let mut el = ElasticBeamColumn::new_3d(&N2, &c, 3, SEC3, GeomTransf::Linear, [0.0, 0.0, 1.0], LineMass::None).unwrap();
        update(&mut el, &u, &[0.0; 12]);
        let local = el.response(&Response::LocalForce).unwrap();
        let mut rotated = vec![0.0; 12];
        el.transformation().local_force(el.resisting_force(), &mut rotated);
        let peak = rotated.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for (a, b) in local.iter().zip(&rotated) {
            prop_assert!((a - b).abs() < 1e-10 * peak, "{local:?} vs {rotated:?}");
        }
        let c2: [&[f64]; 2] = [&[0.0, 0.0], &[0.6, 0.8]];
        let mut el2 = ElasticBeamColumn::new_2d(&N2, &c2, 2, ElasticSection2d { e: 2.0e4, a: 0.3, iz: 4.0e-3 }, GeomTransf::Linear, LineMass::None).unwrap();
        update(&mut el2, &u[..6], &[0.0; 6]);
        let local = el2.response(&Response::LocalForce).unwrap();
        let mut rotated = vec![0.0; 6];
        el2.transformation().local_force(el2.resisting_force(), &mut rotated);
        let peak = rotated.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for (a, b) in local.iter().zip(&rotated) {
            prop_assert!((a - b).abs() < 1e-10 * peak, "{local:?} vs {rotated:?}");
        }
    }
}
