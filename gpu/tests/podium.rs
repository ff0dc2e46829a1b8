//! The podium ensemble (fixed-step RK4) against the rocking crate's event-driven
//! Dormand-Prince solver of the same equations (Eq. 4.39-4.42), rtol 1e-10, under
//! two-component Type-A pulses in several directions and under a recorded pair.

use seisfe_gpu::{Cpu, EnsembleError, EnsembleOptions, MotionSet, PodiumEnsemble, PodiumSpec};
use seisfe_motions::pulses::TypeA;
use seisfe_motions::{data::data_path, read_record, GroundMotion, G};
use seisfe_rocking::podium::{rock_podium, Podium, PodiumStart};
use seisfe_rocking::RockingOptions;

fn podium() -> Podium {
    Podium::new(0.12225, 0.5, 3.214).unwrap()
}

/// Peak tilt and overturning of the event-driven solver under the set's motions; `None`
/// where it stalls in a chattering (Zeno) sequence of impacts.
fn try_reference(
    p: &Podium,
    x: &GroundMotion,
    y: &GroundMotion,
    t_end: f64,
) -> Option<(f64, Option<f64>)> {
    let mut opts = RockingOptions::new(t_end)
        .with_record_breakpoints(x)
        .with_record_breakpoints(y);
    opts.output_dt = 2e-4;
    opts.max_steps = 400_000;
    let r = rock_podium(p, x, y, PodiumStart::Rest, &opts, 1e-3 * p.alpha()).ok()?;
    Some((r.peak_tilt(), r.overturned))
}

fn reference(p: &Podium, x: &GroundMotion, y: &GroundMotion, t_end: f64) -> (f64, Option<f64>) {
    try_reference(p, x, y, t_end).expect("reference solver")
}

#[test]
fn podium_ensemble_matches_the_event_driven_solver_under_pulses() {
    let p = podium();
    let dt = 0.002;
    let t_end = 4.0;
    let mut motions = MotionSet::new(dt).unwrap();
    let mut specs = Vec::new();
    // amplitudes 1.1-1.8 g tan(alpha) along directions beta, periods 0.4-0.8 s
    for (i, (k, tp, beta)) in [
        (1.2, 0.5, 0.0),
        (1.5, 0.4, 0.6),
        (1.8, 0.6, 1.9),
        (1.3, 0.8, 2.8),
        (1.6, 0.5, -1.0),
        (2.5, 0.4, 0.3),
    ]
    .into_iter()
    .enumerate()
    {
        let ap = k * G * p.alpha().tan();
        let (c, s) = (f64::cos(beta), f64::sin(beta));
        motions
            .add_pulse(&TypeA::new(ap * c, tp).unwrap(), tp, t_end)
            .unwrap();
        motions
            .add_pulse(&TypeA::new(ap * s, tp).unwrap(), tp, t_end)
            .unwrap();
        specs.push(PodiumSpec {
            podium: p,
            band_fraction: 1e-3,
            x: 2 * i,
            y: Some(2 * i + 1),
            scale: 1.0,
        });
    }
    let options = EnsembleOptions {
        t_end: Some(t_end),
        substeps: 2,
        ..Default::default()
    };
    let e = PodiumEnsemble::new(&specs, motions.clone(), options).unwrap();
    let got = e.run(&Cpu::new()).unwrap();
    let mut worst: f64 = 0.0;
    for (i, (s, g)) in specs.iter().zip(&got).enumerate() {
        let x = motions.ground_motion(s.x).unwrap();
        let y = motions.ground_motion(s.y.unwrap()).unwrap();
        let (peak, over) = reference(&p, &x, &y, t_end);
        eprintln!(
            "case {i}: peak {} vs {peak} (reference), overturned {:?} vs {over:?}, {} impacts",
            g.peak_tilt, g.overturned, g.impacts
        );
        assert_eq!(g.overturned.is_some(), over.is_some(), "case {i}");
        if over.is_none() {
            worst = worst.max((g.peak_tilt - peak).abs() / peak);
        }
    }
    eprintln!("podium pulses: peak tilt vs event-driven solver {worst:e} relative");
    assert!(worst < 1e-4, "{worst:e}");
}

#[test]
fn bad_podium_input_is_a_typed_error() {
    let mut motions = MotionSet::new(0.01).unwrap();
    motions
        .add_pulse(&TypeA::new(1.0, 0.5).unwrap(), 0.5, 1.0)
        .unwrap();
    let good = PodiumSpec {
        podium: podium(),
        band_fraction: 1e-3,
        x: 0,
        y: None,
        scale: 1.0,
    };
    let opts = EnsembleOptions::default;
    assert!(matches!(
        PodiumEnsemble::new(&[], motions.clone(), opts()),
        Err(EnsembleError::NoSystems)
    ));
    let far = PodiumSpec { y: Some(3), ..good };
    assert!(matches!(
        PodiumEnsemble::new(&[good, far], motions.clone(), opts()),
        Err(EnsembleError::MotionIndex {
            system: 1,
            motion: 3,
            count: 1
        })
    ));
    let mut nan = good;
    nan.podium.h = f64::NAN;
    assert!(matches!(
        PodiumEnsemble::new(&[nan], motions.clone(), opts()),
        Err(EnsembleError::BadParameter {
            system: 0,
            name: "h",
            ..
        })
    ));
    let wide = PodiumSpec {
        band_fraction: 1.5,
        ..good
    };
    assert!(matches!(
        PodiumEnsemble::new(&[wide], motions, opts()),
        Err(EnsembleError::BadParameter {
            name: "band_fraction",
            ..
        })
    ));
}

#[test]
fn podium_ensemble_matches_the_event_driven_solver_under_a_recorded_pair() {
    let (Ok(px), Ok(py)) = (
        data_path("ground_motions/RSN1063_NORTHR_RRS228.AT2"),
        data_path("ground_motions/RSN1063_NORTHR_RRS318.AT2"),
    ) else {
        eprintln!("SKIPPED: RSN1063 Northridge Rinaldi pair not in the data directory");
        return;
    };
    let p = podium();
    let (x, y) = (read_record(px).unwrap(), read_record(py).unwrap());
    let t_end = 12.0;
    let mut specs = Vec::new();
    let mut motions = MotionSet::new(x.dt()).unwrap();
    // scaled so that the larger PGA is 1.02-1.15 times the uplift acceleration
    for (i, k) in [1.02, 1.05, 1.1, 1.15].into_iter().enumerate() {
        let s = k * G * p.alpha().tan() / x.to_si().pga().max(y.to_si().pga());
        motions.add_record(&x.scaled(s).unwrap()).unwrap();
        motions.add_record(&y.scaled(s).unwrap()).unwrap();
        specs.push(PodiumSpec {
            podium: p,
            band_fraction: 1e-3,
            x: 2 * i,
            y: Some(2 * i + 1),
            scale: 1.0,
        });
    }
    let options = EnsembleOptions {
        t_end: Some(t_end),
        substeps: 4,
        ..Default::default()
    };
    let got = PodiumEnsemble::new(&specs, motions.clone(), options)
        .unwrap()
        .run(&Cpu::new())
        .unwrap();
    let (mut worst, mut compared): (f64, usize) = (0.0, 0);
    for (i, (s, g)) in specs.iter().zip(&got).enumerate() {
        let gx = motions.ground_motion(s.x).unwrap();
        let gy = motions.ground_motion(s.y.unwrap()).unwrap();
        let Some((peak, over)) = try_reference(&p, &gx, &gy, t_end) else {
            eprintln!("Rinaldi x {i}: reference solver stalled (chattering), left out");
            continue;
        };
        compared += 1;
        eprintln!(
            "Rinaldi x {i}: peak {} vs {peak}, overturned {:?} vs {over:?}, {} impacts",
            g.peak_tilt, g.overturned, g.impacts
        );
        assert_eq!(g.overturned.is_some(), over.is_some(), "case {i}");
        if over.is_none() {
            worst = worst.max((g.peak_tilt - peak).abs() / peak);
        }
    }
    assert!(compared >= 2, "{compared} cases compared");
    eprintln!("podium Rinaldi pair: peak tilt vs event-driven solver {worst:e} relative");
    // many impacts and chattering near theta = 0 under the record: RK4 with step doubling
    // near the stiff band vs Dormand-Prince rtol 1e-10
    assert!(worst < 5e-3, "{worst:e}");
}
