//! Sections: analytic section properties of fiber layouts, the plastic moment of an
//! elastic-perfectly-plastic rectangle, the fiber-section tangent against finite differences of
//! its resultants, the aggregator (Eq. 5.1 shear spring), recorder queries and bad input.

use faer::Mat;
use proptest::prelude::*;
use seisfe_kernel::{MaterialError, Response, Section, SectionCode, UniaxialMaterial};
use seisfe_materials::*;

fn tangent(s: &dyn Section) -> Mat<f64> {
    let n = s.order();
    let mut k = Mat::zeros(n, n);
    s.tangent(k.as_mut());
    k
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn elastic_fiber_rectangle_gives_analytic_ea_and_ei() {
    let (e, b, h, n) = (30e3, 0.3, 0.5, 20);
    let fibers = Patch::rect(n, 1, (-h / 2.0, -b / 2.0), (h / 2.0, b / 2.0))
        .unwrap()
        .fibers(Elastic::new(e).unwrap());
    let s = FiberSection2d::new(fibers).unwrap();
    let k = tangent(&s);
    assert!(rel(k[(0, 0)], e * b * h) < 1e-14);
    // Midpoint sum of n strips: sum A y^2 = b h^3 / 12 (1 - 1/n^2).
    let ei = e * b * h.powi(3) / 12.0 * (1.0 - 1.0 / (n * n) as f64);
    assert!(rel(k[(1, 1)], ei) < 1e-13, "{} vs {ei}", k[(1, 1)]);
    assert!(k[(0, 1)].abs() < 1e-9 * ei);
    let mut k0 = Mat::zeros(2, 2);
    s.initial_tangent(k0.as_mut());
    assert_eq!(k0, k);
}

#[test]
fn elastic_fiber_section_3d_with_offset_bars_and_torsion() {
    // Concrete-free check: 4 bars of area a at (+-y0, +-z0) plus one off-centre bar; the
    // stiffness is about the area centroid.
    let (e, a, y0, z0) = (200e3, 1e-3, 0.2, 0.1);
    let steel = Elastic::new(e).unwrap();
    let mut fibers = Layer::straight(2, a, (y0, z0), (-y0, z0))
        .unwrap()
        .fibers(steel.clone());
    fibers.extend(
        Layer::straight(2, a, (y0, -z0), (-y0, -z0))
            .unwrap()
            .fibers(steel.clone()),
    );
    fibers.push(Fiber::new(y0, 0.0, a, steel).unwrap());
    let s = FiberSection3d::with_torsion(fibers, 5e3).unwrap();
    let yb = y0 / 5.0;
    assert!(rel(s.centroid().0, yb) < 1e-14 && s.centroid().1.abs() < 1e-15);
    let k = tangent(&s);
    let iz = a * (2.0 * (y0 - yb).powi(2) + 2.0 * (y0 + yb).powi(2) + (y0 - yb).powi(2));
    let iy = a * 4.0 * z0 * z0;
    assert!(rel(k[(0, 0)], 5.0 * e * a) < 1e-14);
    assert!(rel(k[(1, 1)], e * iz) < 1e-13);
    assert!(rel(k[(2, 2)], e * iy) < 1e-13);
    assert_eq!(k[(3, 3)], 5e3);
    assert!(k[(0, 1)].abs() < 1e-9 * e * a && k[(1, 2)].abs() < 1e-9 * e * iy);
    assert_eq!(
        s.codes(),
        &[
            SectionCode::P,
            SectionCode::Mz,
            SectionCode::My,
            SectionCode::T
        ]
    );
}

#[test]
fn patch_geometry_is_exact() {
    // Trapezoid: the bilinear cells tile it, so the area and first moments are exact.
    let v = [(0.0, 0.0), (4.0, 0.0), (3.0, 2.0), (1.0, 2.0)];
    let cells = Patch::quad(5, 3, v).unwrap().cells();
    let a: f64 = cells.iter().map(|c| c.2).sum();
    let zc = cells.iter().map(|c| c.1 * c.2).sum::<f64>() / a;
    assert!(rel(a, 6.0) < 1e-14);
    assert!(rel(zc, 2.0 * (4.0 + 2.0 * 2.0) / (3.0 * (4.0 + 2.0))) < 1e-14);
    // Half annulus: area pi (r2^2 - r1^2) / 2, centroid 4 (r2^3 - r1^3) / (3 pi (r2^2 - r1^2)).
    let (r1, r2) = (0.2, 0.5);
    let cells = Patch::circ_sector(12, 3, (1.0, 0.0), r1, r2, 0.0, 180.0)
        .unwrap()
        .cells();
    let a: f64 = cells.iter().map(|c| c.2).sum();
    let zc = cells.iter().map(|c| c.1 * c.2).sum::<f64>() / a;
    let yc = cells.iter().map(|c| c.0 * c.2).sum::<f64>() / a;
    assert!(rel(a, std::f64::consts::PI * (r2 * r2 - r1 * r1) / 2.0) < 1e-14);
    assert!(
        rel(
            zc,
            4.0 * (r2.powi(3) - r1.powi(3)) / (3.0 * std::f64::consts::PI * (r2 * r2 - r1 * r1))
        ) < 1e-13
    );
    assert!(rel(yc, 1.0) < 1e-14);
    // Circular layer of 8 bars: no two coincide, all on the radius.
    let bars = Layer::circ(8, 1e-4, (0.0, 0.0), 0.3).unwrap().cells();
    assert_eq!(bars.len(), 8);
    assert!(bars.iter().all(|b| rel(b.0.hypot(b.1), 0.3) < 1e-14));
    assert!(rel(bars[2].1, 0.3) < 1e-14 && bars[2].0.abs() < 1e-15);
}

#[test]
fn plastic_rectangle_reaches_z_fy() {
    let (e, fy, b, h) = (200e3, 350.0, 0.2, 0.4);
    let fibers = Patch::rect(100, 1, (-h / 2.0, -b / 2.0), (h / 2.0, b / 2.0))
        .unwrap()
        .fibers(ElasticPP::new(e, fy / e).unwrap());
    let mut s = FiberSection2d::new(fibers).unwrap();
    let kappa_y = 2.0 * fy / (e * h);
    let mp = fy * b * h * h / 4.0;
    for (i, factor) in [0.5, 1.0, 5.0, 50.0].into_iter().enumerate() {
        s.set_trial(&[0.0, factor * kappa_y]).unwrap();
        s.commit();
        let m = s.resultant()[1];
        if i == 0 {
            // Elastic: M = E I kappa with the strip sum of I.
            let ei = e * b * h.powi(3) / 12.0 * (1.0 - 1e-4);
            assert!(rel(m, ei * 0.5 * kappa_y) < 1e-12);
        }
    }
    let m = s.resultant()[1];
    assert!(rel(m, mp) < 5e-3, "M = {m}, Z fy = {mp}");
    assert!(s.resultant()[0].abs() < 1e-9 * fy * b * h);
}

/// An RC-like section: Concrete02 patch, Steel02 layers, one bar through dynamic dispatch.
fn rc_fibers() -> Vec<Fiber> {
    let concrete = Concrete02::with_tension(-5.0, -0.002, -1.0, -0.006, 0.1, 0.5, 300.0).unwrap();
    let steel = Steel02::with_isotropic(
        65.0,
        29000.0,
        0.01,
        15.0,
        0.925,
        0.15,
        [0.04, 1.0, 0.04, 1.0],
        0.0,
    )
    .unwrap();
    let mut f = Patch::rect(12, 4, (-10.0, -6.0), (10.0, 6.0))
        .unwrap()
        .fibers(concrete);
    f.extend(
        Layer::straight(3, 0.6, (8.0, -4.0), (8.0, 4.0))
            .unwrap()
            .fibers(steel.clone()),
    );
    f.extend(
        Layer::straight(3, 0.6, (-8.0, -4.0), (-8.0, 4.0))
            .unwrap()
            .fibers(steel),
    );
    let boxed: Box<dyn UniaxialMaterial> =
        Box::new(Concrete01::new(-4.0, -0.002, -0.8, -0.005).unwrap());
    f.push(Fiber::new(3.0, 5.0, 2.0, boxed).unwrap());
    f
}

/// Central-difference check of each tangent column; a column whose one-sided differences
/// disagree (a fiber crossing a kink within h) may match either side. A one-sided
/// difference is only first-order accurate (error about `h/2` times the curvature of the
/// fibers' stress-strain curves, ~1e-6 relative here), so it is held to 20 times the
/// central tolerance.
fn check_fd(s: &mut dyn Section, d: &[f64], scale: &[f64]) -> Result<(), String> {
    let n = d.len();
    s.set_trial(d).unwrap();
    let k = tangent(s);
    let r0 = s.resultant().to_vec();
    let norm = (0..n).map(|i| k[(i, i)].abs()).fold(0.0, f64::max);
    for j in 0..n {
        let h = 1e-6 * scale[j];
        let mut eval = |sign: f64| {
            let mut dd = d.to_vec();
            dd[j] += sign * h;
            s.set_trial(&dd).unwrap();
            s.resultant().to_vec()
        };
        let (rp, rm) = (eval(1.0), eval(-1.0));
        for i in 0..n {
            let sc = norm * scale[i].max(scale[j]) / scale[i].min(scale[j]);
            let tol = 1e-6 * sc;
            let c = (rp[i] - rm[i]) / (2.0 * h);
            let (l, r) = ((r0[i] - rm[i]) / h, (rp[i] - r0[i]) / h);
            let ok = |x: f64| (x - k[(i, j)]).abs() <= tol;
            let ok_one_sided = |x: f64| (x - k[(i, j)]).abs() <= 20.0 * tol;
            if !(ok(c) || ((l - r).abs() > tol && (ok_one_sided(l) || ok_one_sided(r)))) {
                return Err(format!(
                    "k[{i}][{j}] = {} vs FD {c} (left {l}, right {r}) at {d:?}",
                    k[(i, j)]
                ));
            }
        }
    }
    Ok(())
}

proptest! {
    #[test]
    fn fiber_section_tangents_equal_fd(
        history in prop::collection::vec((-3.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), 0..4),
        trial in (-3.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
    ) {
        let (e_s, k_s) = (0.001, 0.0003);
        let mut s2 = FiberSection2d::new(rc_fibers()).unwrap();
        let mut s3 = FiberSection3d::with_torsion(rc_fibers(), 1e4).unwrap();
        for &(a, b, c) in &history {
            s2.set_trial(&[a * e_s, b * k_s]).unwrap();
            s2.commit();
            s3.set_trial(&[a * e_s, b * k_s, c * k_s, c * 1e-3]).unwrap();
            s3.commit();
        }
        let committed = s3.resultant().to_vec();
        let (a, b, c) = trial;
        check_fd(&mut s2, &[a * e_s, b * k_s], &[e_s, k_s]).map_err(TestCaseError::fail)?;
        check_fd(&mut s3, &[a * e_s, b * k_s, c * k_s, 1e-3], &[e_s, k_s, k_s, 1e-3]).map_err(TestCaseError::fail)?;
        // Revert restores the committed resultants exactly.
        s3.revert();
        s3.set_trial(&[0.5 * e_s, 0.0, k_s, 0.0]).unwrap();
        s3.revert();
        prop_assert_eq!(s3.resultant(), &committed[..]);
    }
}

#[test]
fn fiber_response_is_nearest_fiber_stress_and_strain() {
    let e = 1000.0;
    let fibers = Patch::rect(10, 2, (-1.0, -0.5), (1.0, 0.5))
        .unwrap()
        .fibers(Elastic::new(e).unwrap());
    let mut s = FiberSection2d::new(fibers).unwrap();
    s.set_trial(&[1e-3, 2e-3]).unwrap();
    // Nearest fiber to (0.93, 0.3) is the top strip's centre y = 0.9: eps = 1e-3 - 0.9 * 2e-3.
    let r = s
        .response(&Response::Fiber {
            point: 0,
            y: 0.93,
            z: 0.3,
        })
        .unwrap();
    let eps = 1e-3 - 0.9 * 2e-3;
    assert!(rel(r[1], eps) < 1e-13 && rel(r[0], e * eps) < 1e-13);
    assert_eq!(s.response(&Response::GlobalForce), None);
}

#[test]
fn aggregator_adds_eq_5_1_shear_spring() {
    // Eq. 5.1: V = gamma G_eff kappa_s A_cv with G_eff = 0.04 Ec, kappa_s = 5/6.
    let (ec, a_cv) = (3600.0, 240.0 * 18.0);
    let spring = wall_shear_spring(0.04 * ec, 5.0 / 6.0, a_cv).unwrap();
    let base = FiberSection2d::new(rc_fibers()).unwrap();
    let mut agg = SectionAggregator::new(
        Some(Box::new(base.clone())),
        vec![(Box::new(spring), SectionCode::Vy)],
    )
    .unwrap();
    assert_eq!(
        agg.codes(),
        &[SectionCode::P, SectionCode::Mz, SectionCode::Vy]
    );
    let d = [2e-4, 1e-4, 3e-3];
    agg.set_trial(&d).unwrap();
    let mut b = base;
    b.set_trial(&d[..2]).unwrap();
    assert_eq!(&agg.resultant()[..2], b.resultant());
    let gk = 0.04 * ec * 5.0 / 6.0 * a_cv;
    assert!(rel(agg.resultant()[2], gk * 3e-3) < 1e-14);
    let k = tangent(&agg);
    let kb = tangent(&b);
    assert_eq!(
        (k[(0, 1)], k[(1, 1)], k[(2, 2)], k[(0, 2)], k[(2, 1)]),
        (kb[(0, 1)], kb[(1, 1)], gk, 0.0, 0.0)
    );
    let dup = SectionAggregator::new(
        Some(Box::new(ElasticSection2d::new(1.0, 1.0, 1.0).unwrap())),
        vec![(Box::new(Elastic::new(1.0).unwrap()), SectionCode::Mz)],
    );
    assert!(matches!(
        dup,
        Err(MaterialError::InvalidParameter {
            parameter: "code",
            ..
        })
    ));
}

#[test]
fn elastic_sections_are_diagonal() {
    let mut s = ElasticSection2d::with_shear(200.0, 0.5, 0.01, 80.0, 5.0 / 6.0).unwrap();
    s.set_trial(&[1e-3, 2e-3, 3e-3]).unwrap();
    let expected = [
        200.0 * 0.5 * 1e-3,
        200.0 * 0.01 * 2e-3,
        80.0 * 0.5 * 5.0 / 6.0 * 3e-3,
    ];
    for (r, e) in s.resultant().iter().zip(expected) {
        assert!(rel(*r, e) < 1e-14);
    }
    s.commit();
    s.set_trial(&[0.0, 0.0, 1.0]).unwrap();
    s.revert();
    assert_eq!(s.deformation(), &[1e-3, 2e-3, 3e-3]);
    let s3 = ElasticSection3d::new(200.0, 0.5, 0.01, 0.02, 80.0, 0.03).unwrap();
    let k = tangent(&s3);
    assert_eq!(
        (k[(2, 2)], k[(3, 3)], k[(1, 2)]),
        (200.0 * 0.02, 80.0 * 0.03, 0.0)
    );
    assert!(matches!(
        ElasticSection3d::new(200.0, 0.5, 0.01, 0.02, 80.0, 0.0),
        Err(MaterialError::InvalidParameter { parameter: "J", .. })
    ));
}

#[test]
fn bad_section_input_is_rejected() {
    let param = |r: Result<Patch, MaterialError>| match r {
        Err(MaterialError::InvalidParameter { parameter, .. }) => parameter,
        other => panic!("expected an error, got {other:?}"),
    };
    assert!(matches!(
        FiberSection2d::new(vec![]),
        Err(MaterialError::InvalidParameter {
            parameter: "fibers",
            ..
        })
    ));
    assert!(matches!(
        FiberSection3d::new(vec![]),
        Err(MaterialError::InvalidParameter {
            parameter: "fibers",
            ..
        })
    ));
    assert_eq!(param(Patch::rect(4, 4, (0.0, 0.0), (0.0, 1.0))), "area");
    assert_eq!(
        param(Patch::rect(0, 4, (0.0, 0.0), (1.0, 1.0))),
        "numSubdivY"
    );
    assert_eq!(
        param(Patch::quad(
            2,
            0,
            [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
        )),
        "nJK"
    );
    assert_eq!(
        param(Patch::quad(
            2,
            2,
            [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)]
        )),
        "area"
    );
    assert_eq!(param(Patch::circ(8, 2, (0.0, 0.0), 0.5, 0.5)), "extRad");
    assert_eq!(
        param(Patch::circ(0, 2, (0.0, 0.0), 0.0, 0.5)),
        "numSubdivCirc"
    );
    assert!(matches!(
        Layer::straight(0, 1.0, (0.0, 0.0), (1.0, 0.0)),
        Err(MaterialError::InvalidParameter {
            parameter: "numFiber",
            ..
        })
    ));
    assert!(matches!(
        Fiber::new(0.0, 0.0, 0.0, Elastic::new(1.0).unwrap()),
        Err(MaterialError::InvalidParameter { parameter: "A", .. })
    ));
    let mut s = FiberSection2d::new(rc_fibers()).unwrap();
    assert!(matches!(
        s.set_trial(&[f64::NAN, 0.0]),
        Err(MaterialError::NonFinite { .. })
    ));
    assert!(s.set_trial(&[0.0]).is_err());
}
