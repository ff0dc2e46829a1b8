//! The pier builders (SM, DRB, augmented DRB of the Chen 2017 pier): gravity-stage closed
//! forms and typed errors.

use crate::fe::{
    FeError, HalfSpace, ImpactRockingColumn, PierModel, RockingPier, TransientOptions,
};
use seisfe_elements::ImpactRockingParams;
use seisfe_motions::G;

/// Settlement of the base node after gravity: the weight `(m + m_b) g` on the fiber
/// contact `E_f · 2b · 2l` (DRB), plus the slab on the Gazetas vertical spring (augmented).
#[test]
fn gravity_settlement_matches_contact_and_footing_springs() {
    let pier = RockingPier::chen2017();
    let w = (pier.m + pier.m_b) * G;
    let contact = pier.e_f * 2.0 * pier.b * 2.0 * pier.l;
    let drb = pier.build(PierModel::Drb).unwrap();
    let v = drb.domain.node_disp(drb.base, 1).unwrap();
    assert!((v / (-w / contact) - 1.0).abs() < 1e-9, "{v}");
    let soil = HalfSpace::new(2.5, 1000.0, 0.3).unwrap();
    let kv = soil.rectangular(pier.b, pier.l).unwrap().k_v;
    let aug = pier.build(PierModel::AugmentedDrb(soil)).unwrap();
    let v = aug.domain.node_disp(aug.base, 1).unwrap();
    let expected = -w / contact - w / kv;
    assert!((v / expected - 1.0).abs() < 1e-9, "{v} vs {expected}");
    // SM: base translations fixed, no rotation under centred gravity
    let sm = pier.build(PierModel::Sm).unwrap();
    assert_eq!(sm.domain.node_disp(sm.base, 1).unwrap(), 0.0);
    assert!(sm.domain.node_disp(sm.base, 2).unwrap().abs() < 1e-14);
}

/// Axial shortening of the column under the deck weight: `m g H / (E_b A)` with
/// `E_b = m (2 π f)² H³ / (3 I)`, `A = π r²`, `I = π r⁴ / 4` (Section 4.3.2(4)).
#[test]
fn column_shortening_matches_the_section_of_fig_4_27() {
    let pier = RockingPier::chen2017();
    let m = pier.build(PierModel::Drb).unwrap();
    let (vb, vt) = (
        m.domain.node_disp(m.base, 1).unwrap(),
        m.domain.node_disp(m.top, 1).unwrap(),
    );
    let pi = std::f64::consts::PI;
    let (r, h) = (pier.r_c, pier.height);
    let k = pier.m * (2.0 * pi * pier.freq).powi(2);
    let eb = k * h.powi(3) / (3.0 * pi * r.powi(4) / 4.0);
    let expected = -pier.m * G * h / (eb * pi * r * r);
    assert!(
        ((vt - vb) / expected - 1.0).abs() < 1e-6,
        "{} vs {expected}",
        vt - vb
    );
}

#[test]
fn bad_pier_and_zero_restitution_are_typed_errors() {
    let bad = RockingPier {
        b: -1.0,
        ..RockingPier::chen2017()
    };
    assert!(matches!(
        bad.build(PierModel::Drb),
        Err(FeError::BadParameter {
            model: "RockingPier",
            name: "b",
            ..
        })
    ));
    let bad = RockingPier {
        n_fibers: 1,
        ..RockingPier::chen2017()
    };
    assert!(bad.build(PierModel::Drb).is_err());
    // restitution outside (0, 1] (issue item 10), on either pivot
    for (r_er, r_el) in [(0.0, 0.75), (0.75, 1.01), (f64::NAN, 0.5)] {
        let col = ImpactRockingColumn::new(ImpactRockingParams {
            m_b: 0.0,
            m_r: 10.0,
            b: 1.7,
            h: 6.8,
            r_er,
            r_el,
            cp: 1300.0,
            thetadot_min: 0.01,
            g: G,
        });
        let e = col.build().unwrap_err();
        assert!(format!("{e}").contains("ZeroLengthImpactRocking"), "{e}");
    }
}

/// Peaks `|θ|` of the successive rocking excursions (between sign changes of θ, ignoring
/// `|θ| < eps`).
fn excursion_peaks(theta: &[f64], eps: f64) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    let mut sign = 0.0;
    for &x in theta.iter().filter(|x| x.abs() >= eps) {
        if x.signum() != sign {
            out.push(0.0);
            sign = x.signum();
        }
        if let Some(p) = out.last_mut() {
            *p = p.max(x.abs());
        }
    }
    out
}

/// Free rocking of the Chen pier after a Type-A pulse (0.7 g, 0.5 s): the DRB (dt 1.25e-4;
/// the same within 0.015 α at 6.25e-5) follows the analytical model with the
/// vertical-energy-lost impact law (Eq. 4.25: 0.296, 0.270, 0.226, 0.193 α) and not the
/// dissertation's full-contact law (Eq. 4.22: 0.252, 0.164, 0.105, 0.063 α): with a flexible
/// column and finite contact forces the deck keeps its horizontal velocity at impact.
#[test]
fn drb_free_rocking_follows_the_vertical_energy_lost_impact_law() {
    use crate::flexible::{rock_flexible_by, ImpactLaw, ImpactMechanism};
    use crate::RockingOptions;
    use seisfe_kernel::PathSeries;
    use seisfe_motions::{pulses::TypeA, GroundMotion};
    let (t_end, tp) = (3.7, 0.5);
    let pulse = TypeA::new(0.7 * G, tp).unwrap();
    let pier = RockingPier::chen2017();
    let alpha = (pier.b / pier.height).atan();
    let col = pier.analytical().unwrap();
    let mut ro = RockingOptions::new(t_end).with_breakpoints(&[tp]);
    ro.output_dt = 1e-3;
    let analytical = |law| {
        let r = rock_flexible_by(&col, law, &pulse, &ro).unwrap();
        let th: Vec<f64> = r.y.iter().map(|y| y[0]).collect();
        excursion_peaks(&th, 1e-4 * alpha)
    };
    let full = analytical(ImpactLaw::Mechanism(ImpactMechanism::FullContact));
    let vel = analytical(ImpactLaw::VerticalEnergyLost);
    let gm = GroundMotion::from_excitation(&pulse, 0.001, 3701).unwrap();
    let mut drb = pier.build(PierModel::Drb).unwrap();
    let h = drb
        .run(
            Box::new(PathSeries::new(gm.dt(), gm.accelerations().to_vec(), 1.0).unwrap()),
            &TransientOptions::new(1.25e-4, t_end),
        )
        .unwrap();
    let fe = excursion_peaks(&h.theta, 1e-4 * alpha);
    let over = |v: &[f64]| v.iter().map(|x| x / alpha).collect::<Vec<_>>();
    eprintln!(
        "excursion peaks / alpha: DRB {:?}\nEq. 4.25 {:?}\nEq. 4.22 {:?}",
        over(&fe),
        over(&vel),
        over(&full)
    );
    assert!(fe.len() >= 5 && vel.len() >= 5 && full.len() >= 5);
    // the first excursion (before any impact) is the same in all three
    assert!((fe[0] / vel[0] - 1.0).abs() < 0.05 && vel[0] == full[0]);
    for k in 2..5 {
        assert!(
            (fe[k] - vel[k]).abs() < 0.05 * alpha,
            "{k}: {fe:?} vs {vel:?}"
        );
        assert!(fe[k] - full[k] > 0.05 * alpha, "{k}: {fe:?} vs {full:?}");
    }
}

/// `ColumnModel::tilt` turns the DRB rigidly about its base and lifts it by `b sin θ`
/// (one edge stays down); released, it falls to its first impact in the time of the rigid
/// body of point masses (energy quadrature, `I_o = m (H² + b²) + m_b b²`), within 2 %.
#[test]
fn a_tilted_drb_falls_to_its_first_impact_in_the_rigid_body_time() {
    let pier = RockingPier {
        freq: 20.5,
        ..RockingPier::chen2017()
    };
    let theta0 = 0.05;
    let mut m = pier.build(PierModel::Drb).unwrap();
    let (v0, u0) = (
        m.domain.node_disp(m.base, 1).unwrap(),
        m.domain.node_disp(m.top, 0).unwrap(),
    );
    m.tilt(theta0, pier.b * theta0.sin()).unwrap();
    let d = &m.domain;
    assert!((d.node_disp(m.base, 1).unwrap() - v0 - pier.b * theta0.sin()).abs() < 1e-15);
    assert!((d.node_disp(m.top, 0).unwrap() - u0 - pier.height * theta0.sin()).abs() < 1e-12);
    assert_eq!(d.node_disp(m.base, 2).unwrap(), -theta0);
    let h = m
        .run(
            Box::new(seisfe_kernel::LinearSeries(0.0)),
            &TransientOptions::new(5e-4, 0.6),
        )
        .unwrap();
    let k = h.theta.iter().position(|&x| x <= 0.0).expect("an impact");
    let io = pier.m * (pier.height.powi(2) + pier.b.powi(2)) + pier.m_b * pier.b.powi(2);
    let v = |th: f64| {
        G * (pier.m * (pier.b * th.sin() + pier.height * th.cos()) + pier.m_b * pier.b * th.sin())
    };
    let n = 4000;
    let t_fall: f64 = (0..n)
        .map(|j| {
            let s = (j as f64 + 0.5) / n as f64;
            2.0 * theta0 * s
                / (2.0 * (v(theta0) - v(theta0 * (1.0 - s * s))) / io).sqrt()
                / n as f64
        })
        .sum();
    assert!(
        (h.t[k] / t_fall - 1.0).abs() < 0.02,
        "{} vs {t_fall}",
        h.t[k]
    );
}
