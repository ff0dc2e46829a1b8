//! Cpu and Wgpu give the same numbers in f64, and both match the rocking crate's
//! event-driven Dormand-Prince solver (rtol 1e-10), an independent integration of the same
//! equations (Eq. 4.3, 4.4, 4.10).

mod common;

use common::cases::{pulse_cases, pulse_ensemble, T_END};
use seisfe_gpu::{
    BlockSpec, Cpu, Ensemble, EnsembleBackend, EnsembleOptions, EnsembleResult, MotionSet,
    Precision,
};
use seisfe_motions::{data::data_path, read_record, GroundMotion};
use seisfe_rocking::rigid::{rock, BlockState, RigidBlock};
use seisfe_rocking::RockingOptions;

/// Largest relative difference of the peaks, and the number of differing overturn flags.
fn compare(a: &EnsembleResult, b: &EnsembleResult) -> (f64, usize) {
    let worst = (0..a.len())
        .map(|i| (a.peak[i] - b.peak[i]).abs() / a.peak[i].max(1e-300))
        .fold(0.0, f64::max);
    let flags = (0..a.len())
        .filter(|&i| a.overturned[i] != b.overturned[i])
        .count();
    (worst, flags)
}

#[test]
fn cpu_and_wgpu_agree_to_rounding_in_f64() {
    let Some(gpu) = common::device() else { return };
    assert_eq!(gpu.precision(), Precision::F64, "{}", gpu.describe());
    let e = pulse_ensemble(10_000, 7);
    let c = Cpu::new().run(&e).unwrap();
    let g = gpu.run(&e).unwrap();
    let (worst, flags) = compare(&c, &g);
    let overturned = c.overturned.iter().filter(|&&o| o).count();
    eprintln!(
        "{} vs {}: peak rel. diff {worst:e}, {overturned} of {} overturned",
        g.backend,
        c.backend,
        e.len()
    );
    assert!(worst < 1e-9, "peak differs by {worst:e}");
    assert_eq!(flags, 0);
    // the sample mixes overturning and surviving blocks
    assert!(overturned > 1000 && overturned < 9000, "{overturned}");
    for i in 0..e.len() {
        assert!((c.peak_time[i] - g.peak_time[i]).abs() < 1e-9, "system {i}");
        if c.overturned[i] {
            assert!((c.overturn_time[i] - g.overturn_time[i]).abs() < 1e-9);
        }
    }
}

/// Runs the event-driven solver on block `b` under the motion the ensemble saw.
fn reference(b: &BlockSpec, gm: &GroundMotion, t_end: f64) -> (f64, Option<f64>) {
    let size = 3.0 * seisfe_motions::G / (4.0 * b.p * b.p);
    let block = RigidBlock::from_size_slenderness(size, b.alpha)
        .unwrap()
        .with_restitution(b.restitution)
        .unwrap();
    let mut opts = RockingOptions::new(t_end).with_record_breakpoints(gm);
    opts.output_dt = 5e-4;
    let r = rock(&block, gm, &BlockState::at_rest(0.0), &opts).unwrap();
    let peak = if r.overturned.is_some() {
        block.slenderness()
    } else {
        r.peak().0
    };
    (peak, r.overturned)
}

fn check_against_reference(
    blocks: &[BlockSpec],
    motions: &MotionSet,
    result: &EnsembleResult,
    t_end: f64,
    time_tol: f64,
) -> f64 {
    let mut worst: f64 = 0.0;
    for (i, b) in blocks.iter().enumerate() {
        let gm = motions.ground_motion(b.motion).unwrap();
        let (peak, overturned) = reference(b, &gm, t_end);
        assert_eq!(
            overturned.is_some(),
            result.overturned[i],
            "system {i}: overturn flag"
        );
        if let Some(t) = overturned {
            assert!(
                (t - result.overturn_time[i]).abs() < time_tol,
                "system {i}: overturned at {t} (reference) vs {}",
                result.overturn_time[i]
            );
        }
        worst = worst.max((peak - result.peak[i]).abs() / peak);
    }
    worst
}

#[test]
fn both_backends_match_the_event_driven_solver_under_pulses() {
    let n = 300;
    let (blocks, motions) = pulse_cases(n, 11);
    let e = pulse_ensemble(n, 11);
    let mut results = vec![Cpu::new().run(&e).unwrap()];
    if let Some(gpu) = common::device() {
        results.push(gpu.run(&e).unwrap());
    }
    for r in &results {
        let worst = check_against_reference(&blocks, &motions, r, T_END, 1e-6);
        eprintln!(
            "{}: peak vs event-driven solver {worst:e} relative",
            r.backend
        );
        assert!(worst < 1e-4, "{worst:e}");
    }
}

#[test]
fn both_backends_match_the_event_driven_solver_under_kobe_takatori() {
    let Ok(path) = data_path("ground_motions/RSN1120_KOBE_TAK090.AT2") else {
        eprintln!("SKIPPED: RSN1120_KOBE_TAK090.AT2 not in the data directory");
        return;
    };
    let record = read_record(path).unwrap();
    let mut motions = MotionSet::new(record.dt()).unwrap();
    motions.add_record(&record).unwrap();
    let blocks: Vec<BlockSpec> = (0..20)
        .map(|i| BlockSpec::from_dimensions(0.2 + 0.05 * i as f64, 1.0 + 0.2 * i as f64, 0))
        .collect();
    let t_end = 20.0;
    // the record's dt = 0.01 s is split in 4 RK4 steps of 2.5 ms
    let options = EnsembleOptions {
        t_end: Some(t_end),
        substeps: 4,
        ..Default::default()
    };
    let e = Ensemble::new(&blocks, motions.clone(), options).unwrap();
    let c = Cpu::new().run(&e).unwrap();
    // overturning instants to a tenth of the record's dt: the two solvers end chattering
    // sequences (Zeno impacts) by different rules, which shifts later uplifts slightly
    let worst = check_against_reference(&blocks, &motions, &c, t_end, 1e-3);
    eprintln!("Kobe TAK090, cpu: peak vs event-driven solver {worst:e} relative");
    assert!(worst < 1e-4, "{worst:e}");
    assert!(c.overturned.iter().any(|&o| o) && c.overturned.iter().any(|&o| !o));
    if let Some(gpu) = common::device() {
        let g = gpu.run(&e).unwrap();
        let (diff, flags) = compare(&c, &g);
        assert!(diff < 1e-9 && flags == 0, "{diff:e} {flags}");
    }
}

#[test]
fn f32_device_tracks_f64_to_single_precision() {
    let Some(gpu) = common::f32_device() else {
        return;
    };
    let e = pulse_ensemble(500, 3);
    let c = Cpu::new().run(&e).unwrap();
    let g = gpu.run(&e).unwrap();
    let (survivors, worst, flags) =
        common::single_precision_gap((&c.peak, &g.peak), (&c.overturned, &g.overturned), |i| {
            c.peak_over_alpha(i) < 0.9
        });
    eprintln!(
        "f32 vs f64: peak rel. diff {worst:e} over {} clear survivors, {flags} flags differ",
        survivors.len()
    );
    assert!(worst < 1e-3, "{worst:e}");
    assert!(flags <= e.len() / 100, "{flags}");
}
