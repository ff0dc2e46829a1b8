//! Tests of the podium solver against the planar rigid-block solver (an independent
//! implementation of the same planar equation), conservation of energy, Eq. 4.42 and
//! sensitivity to the band of Eq. 4.41.

use super::*;
use crate::rigid::{rock, BlockState, RigidBlock};
use crate::{RockingError, RockingOptions};
use seisfe_motions::pulses::{TypeA, TypeB};
use seisfe_motions::{Excitation, G};

struct Quiet;
impl Excitation for Quiet {
    fn accel(&self, _t: f64) -> f64 {
        0.0
    }
}

/// A pulse along the direction `beta`.
struct Along<E> {
    e: E,
    c: f64,
}
impl<E: Excitation> Excitation for Along<E> {
    fn accel(&self, t: f64) -> f64 {
        self.c * self.e.accel(t)
    }
}

fn test_podium() -> Podium {
    Podium::new(0.12225, 0.5, 3.214).unwrap()
}

fn band(p: &Podium) -> f64 {
    1e-3 * p.alpha()
}

/// The planar rigid block with the podium's `p̂` and restitution: size `3 g / (4 p̂²)`.
fn planar_block(p: &Podium) -> RigidBlock {
    RigidBlock::from_size_slenderness(3.0 * p.g / (4.0 * p.p_hat_sq()), p.alpha())
        .unwrap()
        .with_restitution(podium_velocity_ratio(p.alpha()))
        .unwrap()
}

#[test]
fn uniaxial_pulse_in_any_direction_is_the_planar_rocking_block() {
    let p = test_podium();
    let pulse = TypeA::new(-0.35 * G, 0.6).unwrap();
    let opts = RockingOptions::new(4.0).with_breakpoints(&[0.6]);
    let blk = planar_block(&p);
    let rigid = rock(&blk, &pulse, &BlockState::at_rest(0.0), &opts).unwrap();
    assert!(rigid.impacts.len() >= 3, "{} impacts", rigid.impacts.len());
    for beta in [0.0, 0.7, 2.0] {
        let (c, s) = (f64::cos(beta), f64::sin(beta));
        let x = Along { e: pulse, c };
        let y = Along { e: pulse, c: s };
        let r = rock_podium(&p, &x, &y, PodiumStart::Rest, &opts, band(&p)).unwrap();
        assert_eq!(r.t.len(), rigid.t.len());
        // the signed tilt along the pulse direction is the block's rotation
        let worst =
            r.y.iter()
                .zip(&rigid.theta)
                .map(|(y, th)| (y[0] * (y[2] - beta).cos() - th).abs())
                .fold(0.0, f64::max);
        assert!(worst < 1e-8, "beta {beta}: max diff {worst}");
        assert_eq!(r.impacts.len(), rigid.impacts.len());
        let roll = r.y.iter().map(|y| y[3].abs()).fold(0.0, f64::max);
        assert!(roll < 1e-6, "beta {beta}: rolling rate {roll}");
    }
}

#[test]
fn free_wobbling_conserves_energy_and_impacts_follow_eq_4_42() {
    let p = test_podium();
    // wobbling: tilted with a rolling rate, no ground motion
    let y0 = [0.5 * p.alpha(), 0.0, 0.0, 1.5];
    let opts = RockingOptions::new(3.0);
    let r = rock_podium(
        &p,
        &Quiet,
        &Quiet,
        PodiumStart::Released(y0),
        &opts,
        band(&p),
    )
    .unwrap();
    let e0 = podium_energy(&p, &y0);
    for (t, y) in r.t.iter().zip(&r.y) {
        if r.impacts.first().is_none_or(|i| *t < i.t) {
            let de = (podium_energy(&p, y) - e0).abs() / e0;
            assert!(de < 1e-8, "energy drift {de} at t = {t}");
        }
    }
    // planar free rocking: every impact multiplies the tilt velocity by Eq. 4.42
    let y0 = [0.6 * p.alpha(), 0.0, 0.3, 0.0];
    let r = rock_podium(
        &p,
        &Quiet,
        &Quiet,
        PodiumStart::Released(y0),
        &opts,
        band(&p),
    )
    .unwrap();
    assert!(r.impacts.len() >= 4);
    let ratio = podium_velocity_ratio(p.alpha());
    for (k, imp) in r.impacts.iter().enumerate() {
        assert!((imp.omega_after + ratio * imp.omega_before).abs() < 1e-14);
        if k > 0 {
            // energy is conserved between impacts: the next impact comes at the same speed
            let prev = r.impacts[k - 1].omega_after;
            assert!((imp.omega_before + prev).abs() < 1e-7 * prev, "{k}");
        }
    }
    // after each impact it tilts the other way
    let phis: Vec<f64> = r.y.iter().map(|y| y[2]).collect();
    assert!(phis
        .iter()
        .any(|&f| (f - 0.3 - std::f64::consts::PI).abs() < 1e-12));
}

#[test]
fn biaxial_response_is_insensitive_to_the_band_of_eq_4_41() {
    let p = test_podium();
    let x = TypeA::new(0.3 * G, 0.4).unwrap();
    let y = TypeB::new(0.25 * G, 0.5).unwrap();
    let opts = RockingOptions::new(3.0).with_breakpoints(&[0.4, 0.5]);
    let run = |band: f64| rock_podium(&p, &x, &y, PodiumStart::Rest, &opts, band).unwrap();
    let coarse = run(1e-3 * p.alpha());
    let fine = run(1e-4 * p.alpha());
    assert!(coarse.overturned.is_none() && coarse.peak_tilt() > 0.1 * p.alpha());
    // it wobbles: φ changes
    let (phi_min, phi_max) = coarse
        .y
        .iter()
        .filter(|y| y[0] > 0.0)
        .fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(y[2]), b.max(y[2])));
    assert!(
        phi_max - phi_min > 0.05,
        "no wobbling: {phi_min} .. {phi_max}"
    );
    let (pc, pf) = (coarse.peak_tilt(), fine.peak_tilt());
    assert!((pc - pf).abs() < 1e-3 * pf, "{pc} vs {pf}");
}

#[test]
fn overturns_under_a_strong_pulse_and_rejects_bad_input() {
    let p = test_podium();
    let x = TypeA::new(1.5 * G, 1.5).unwrap();
    let opts = RockingOptions::new(4.0).with_breakpoints(&[1.5]);
    let r = rock_podium(&p, &x, &Quiet, PodiumStart::Rest, &opts, band(&p)).unwrap();
    let t = r.overturned.expect("overturns");
    assert!(t > 0.0 && t < 4.0);
    assert!(r.peak_tilt() <= p.alpha() && r.peak_tilt() > 0.95 * p.alpha());
    assert!(
        (slab_displacement(&p, p.alpha())
            - 2.0 * (p.b * (1.0 - p.alpha().cos()) + p.h * p.alpha().sin()))
        .abs()
            < 1e-15
    );
    for b in [0.0, -1.0, f64::NAN, 1.0] {
        assert!(matches!(
            rock_podium(&p, &x, &Quiet, PodiumStart::Rest, &opts, b),
            Err(RockingError::BadParameter { name: "band", .. })
        ));
    }
    assert!(rock_podium(
        &p,
        &x,
        &Quiet,
        PodiumStart::Released([0.0, 0.0, 0.0, 0.0]),
        &opts,
        band(&p)
    )
    .is_err());
    // below the uplift threshold nothing moves
    let weak = TypeA::new(0.9 * G * p.alpha().tan(), 0.5).unwrap();
    let r = rock_podium(&p, &weak, &Quiet, PodiumStart::Rest, &opts, band(&p)).unwrap();
    assert!(r.uplifts.is_empty() && r.peak_tilt() == 0.0);
}

#[test]
fn ensemble_matches_single_runs() {
    let p = test_podium();
    let pulses: Vec<TypeA> = [0.3, 0.4, 0.5]
        .iter()
        .map(|a| TypeA::new(a * G, 0.6).unwrap())
        .collect();
    let runs: Vec<PodiumRun<'_>> = pulses
        .iter()
        .map(|e| PodiumRun {
            x: e,
            y: &Quiet,
            opts: RockingOptions::new(3.0).with_breakpoints(&[0.6]),
        })
        .collect();
    let peaks = podium_ensemble(&p, &runs, band(&p));
    for (run, peak) in runs.iter().zip(&peaks) {
        let single = rock_podium(&p, run.x, run.y, PodiumStart::Rest, &run.opts, band(&p)).unwrap();
        let peak = peak.as_ref().unwrap();
        assert_eq!(peak.tilt, single.peak_tilt());
        assert_eq!(peak.displacement, single.peak_displacement(&p));
        assert_eq!(peak.impacts, single.impacts.len());
    }
}
