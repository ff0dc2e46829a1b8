//! The deformable rocking column-foundation: conservation, impact energy, rigid limit.

use proptest::prelude::*;
use seisfe_motions::pulses::TypeA;
use seisfe_motions::G;
use seisfe_rocking::flexible::physics::{potential_energy, rocking_accel, rocking_kinetic_energy};
use seisfe_rocking::flexible::{
    impact, rock_flexible, rock_flexible_from, FlexibleColumn, ImpactLaw, ImpactMechanism,
};
use seisfe_rocking::ode::{integrate, EventSystem, OdeOptions};
use seisfe_rocking::rigid::{rock, BlockState, RigidBlock};
use seisfe_rocking::{RockingError, RockingOptions};

fn column(wn: f64, xi: f64) -> FlexibleColumn {
    // deck 10 t at H = 4 m on a 2 x 0.5 m footing of 2 t
    FlexibleColumn::new(10.0, 2.0, 2.0 * (1.0 + 0.25) / 3.0, 4.0, 1.0, wn, xi).unwrap()
}

struct Free<'a>(&'a FlexibleColumn);
impl EventSystem<4> for Free<'_> {
    fn rhs(&self, _t: f64, y: &[f64; 4]) -> [f64; 4] {
        let [a, b] = rocking_accel(self.0, 1.0, y, 0.0);
        [y[1], a, y[3], b]
    }
}

#[test]
fn undamped_free_rocking_conserves_lagrangian_energy() {
    let c = column(12.0, 0.0);
    let y0 = [0.05, 0.0, 0.01, 0.0];
    let opts = OdeOptions {
        output_dt: Some(0.01),
        ..OdeOptions::default()
    };
    // stays on side s = +1 for this short time (θ decreases from 0.05)
    let tr = integrate(&mut Free(&c), 0.0, y0, 0.3, &opts).unwrap();
    let e = |y: &[f64; 4]| {
        rocking_kinetic_energy(&c, 1.0, y[1], y[2], y[3]) + potential_energy(&c, 1.0, y[0], y[2])
    };
    let e0 = e(&y0);
    for y in &tr.y {
        assert!(y[0] > 0.0);
        assert!((e(y) - e0).abs() < 1e-8 * e0.abs(), "{} vs {e0}", e(y));
    }
}

#[test]
fn bad_parameters_are_typed_errors() {
    assert!(matches!(
        FlexibleColumn::new(0.0, 1.0, 1.0, 4.0, 1.0, 10.0, 0.0),
        Err(RockingError::BadParameter { name: "m", .. })
    ));
    assert!(FlexibleColumn::new(1.0, -1.0, 1.0, 4.0, 1.0, 10.0, 0.0).is_err());
    assert!(FlexibleColumn::new(1.0, 1.0, 1.0, 4.0, 1.0, 10.0, f64::NAN).is_err());
    let c = FlexibleColumn::from_stiffness(10.0, 0.0, 0.0, 4.0, 1.0, 3e5, 50.0).unwrap();
    assert!((c.wn - (3.0 * 3e5 / 64.0 / 10.0f64).sqrt()).abs() < 1e-12);
    assert!((c.xi - 25.0 * (64.0 / (9e5 * 10.0f64)).sqrt()).abs() < 1e-12);
}

/// A stiff column with m_b = 0 and I_bc = m R²/3 is the rigid block (I_o = 4/3 m R²).
fn stiff_as_block(wn: f64) -> FlexibleColumn {
    let (b, h, m) = (1.0, 4.0, 1.0);
    FlexibleColumn::new(m, 0.0, m * (b * b + h * h) / 3.0, h, b, wn, 0.05).unwrap()
}

#[test]
fn stiff_column_reduces_to_rigid_block_until_the_first_impact() {
    // rock_sm pulse case: the rigid block uplifts at 0.0937 s and first impacts at 0.7896 s
    let pulse = TypeA::new(0.45 * G, 1.0).unwrap();
    let opts = RockingOptions::new(2.0).with_breakpoints(&[1.0]);
    let blk = RigidBlock::new(1.0, 4.0).unwrap();
    let rigid = rock(&blk, &pulse, &BlockState::at_rest(0.0), &opts).unwrap();
    let t_imp = rigid.impacts[0].t;
    let first = |t: &[f64], th: &mut dyn Iterator<Item = f64>| {
        t.iter()
            .zip(th)
            .filter(|(&t, _)| t < t_imp)
            .map(|(_, th)| th.abs())
            .fold(0.0, f64::max)
    };
    let peak_rigid = first(&rigid.t, &mut rigid.theta.iter().copied()) / blk.slenderness();
    for mech in [ImpactMechanism::FullContact, ImpactMechanism::CheckUplift] {
        let r = rock_flexible(&stiff_as_block(400.0), mech, &pulse, &opts).unwrap();
        let peak = first(&r.t, &mut r.y.iter().map(|y| y[0])) / r.alpha;
        eprintln!(
            "{mech:?}: first-excursion peak {peak} vs rigid {peak_rigid}; first impact {} vs {t_imp}",
            r.impacts[0].t
        );
        assert!(
            (peak - peak_rigid).abs() < 1e-3 * peak_rigid,
            "{mech:?}: {peak} vs {peak_rigid}"
        );
        assert!((r.impacts[0].t - t_imp).abs() < 1e-3);
        assert!((r.uplifts[0].t - rigid.uplifts[0].t).abs() < 1e-3);
        assert_eq!(r.uplifts[0].side, rigid.uplifts[0].side);
    }
}

/// With u = 0, m_b = 0 and I_bc = m R²/3 the check-uplift rocking branch (Eq. 4.26) is
/// Housner's ratio 1 - 1.5 sin² α (Eq. 4.10).
#[test]
fn check_uplift_rocking_branch_is_housner_for_a_rigid_column() {
    let c = stiff_as_block(400.0);
    // a column velocity that satisfies the uplift condition on the new side s2 = -1
    let o = impact(&c, ImpactMechanism::CheckUplift, 1.0, -0.2, 0.0, -1.0);
    assert_eq!(o.rocking_side, Some(-1.0));
    let alpha = (1.0f64 / 4.0).atan();
    assert!((o.theta_dot / -0.2 - (1.0 - 1.5 * alpha.sin().powi(2))).abs() < 1e-14);
}

#[test]
fn impacts_never_create_energy_under_a_pulse() {
    let pulse = TypeA::new(0.6 * G, 0.8).unwrap();
    let opts = RockingOptions::new(6.0).with_breakpoints(&[0.8]);
    for mech in [ImpactMechanism::FullContact, ImpactMechanism::CheckUplift] {
        let r = rock_flexible(&column(15.0, 0.05), mech, &pulse, &opts).unwrap();
        assert!(!r.impacts.is_empty());
        for imp in &r.impacts {
            let o = imp.outcome;
            assert!(o.energy_after <= o.energy_before * (1.0 + 1e-12), "{o:?}");
        }
    }
}

proptest! {
    #[test]
    fn impact_laws_dissipate(w1 in -1.0f64..1.0, u in -0.05f64..0.05, v1 in -2.0f64..2.0,
                             s1 in prop::sample::select(vec![-1.0, 1.0]), wn in 2.0f64..50.0) {
        let c = column(wn, 0.02);
        for mech in [ImpactMechanism::FullContact, ImpactMechanism::CheckUplift] {
            let o = impact(&c, mech, s1, w1, u, v1);
            let e1 = rocking_kinetic_energy(&c, s1, w1, u, v1);
            prop_assert!((o.energy_before - e1).abs() <= 1e-12 * e1.max(1e-30));
            prop_assert!(o.energy_after <= e1 * (1.0 + 1e-12) + 1e-300);
            if o.rocking_side.is_none() {
                prop_assert_eq!(o.theta_dot, 0.0);
            }
        }
    }
}

/// Time for a rigid body of point masses (deck `m` at `H`, footing inertia `I_bc` about the
/// corner, footing centre at the base) to fall from rest at `θ0` to `θ = 0`: energy
/// `I_o θ'² / 2 = V(θ0) - V(θ)`, midpoint rule in `s` with `θ = θ0 (1 - s²)`.
fn rigid_fall_time(c: &FlexibleColumn, theta0: f64) -> f64 {
    let io = c.m * (c.height * c.height + c.b * c.b) + c.i_bc;
    let v = |th: f64| c.g * (c.m * (c.b * th.sin() + c.height * th.cos()) + c.m_b * c.b * th.sin());
    let n = 4000;
    (0..n)
        .map(|k| {
            let s = (k as f64 + 0.5) / n as f64;
            let w = (2.0 * (v(theta0) - v(theta0 * (1.0 - s * s))) / io).sqrt();
            2.0 * theta0 * s / w / n as f64
        })
        .sum()
}

#[test]
fn free_rocking_from_a_tilt_follows_the_rigid_body_in_the_stiff_limit() {
    let c = column(600.0, 0.0);
    let theta0 = 0.3 * c.alpha();
    let mut opts = RockingOptions::new(1.2);
    opts.output_dt = 1e-3;
    let r = rock_flexible_from(
        &c,
        ImpactLaw::Mechanism(ImpactMechanism::FullContact),
        &TypeA::new(0.0, 1.0).unwrap(),
        theta0,
        &opts,
    )
    .unwrap();
    let first = r.impacts.first().expect("an impact");
    let t_fall = rigid_fall_time(&c, theta0);
    assert!(
        (first.t / t_fall - 1.0).abs() < 1e-3,
        "{} vs {t_fall}",
        first.t
    );
    // released from rest already rocking: the first sample is the tilt, no uplift before
    // the first impact
    assert!(r.uplifts.iter().all(|u| u.t >= first.t));
    assert_eq!(r.y[0], [theta0, 0.0, 0.0, 0.0]);
}

#[test]
fn free_rocking_rejects_a_tilt_past_the_slenderness() {
    let c = column(12.0, 0.0);
    for bad in [0.0, c.alpha(), -1.5 * c.alpha(), f64::NAN] {
        let err = rock_flexible_from(
            &c,
            ImpactLaw::Mechanism(ImpactMechanism::FullContact),
            &TypeA::new(0.0, 1.0).unwrap(),
            bad,
            &RockingOptions::new(1.0),
        );
        assert!(
            matches!(err, Err(RockingError::BadParameter { name: "theta0", .. })),
            "{bad}"
        );
    }
}
