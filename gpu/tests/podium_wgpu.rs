//! The podium ensemble on Wgpu (`shaders/podium.wgsl`) gives the Cpu backend's numbers in
//! f64; both honour a Control.

mod common;

use seisfe_gpu::{
    Control, Cpu, EnsembleBackend, EnsembleError, EnsembleOptions, MotionSet, PodiumEnsemble,
    PodiumSpec, Precision,
};
use seisfe_motions::pulses::TypeA;
use seisfe_motions::G;
use seisfe_rocking::podium::Podium;

/// 24 podiums (the Section 4.4.3 podium and a squatter, heavier one) under two-component
/// Type-A pulses along 4 directions, at 3 amplitudes from 1.2 to 2.4 times the uplift
/// acceleration g tan α of the first; some with no motion in y. (Just above the uplift
/// acceleration, at 1.05, the first podium chatters: 70 micro-impacts with peaks of
/// 0.002 α, whose count rounding decides; there the backends differ by a few %.)
fn pulse_ensemble(t_end: f64) -> PodiumEnsemble {
    let podiums = [
        Podium::new(0.12225, 0.5, 3.214).unwrap(),
        Podium::new(0.15, 0.45, 5.0).unwrap(),
    ];
    let mut motions = MotionSet::new(0.004).unwrap();
    let mut specs = Vec::new();
    for (d, beta) in [0.0, 0.6, 1.9, -1.0].into_iter().enumerate() {
        let tp = 0.4 + 0.08 * d as f64;
        let ap = G * podiums[0].alpha().tan();
        let (c, s) = (f64::cos(beta), f64::sin(beta));
        let x = motions
            .add_pulse(&TypeA::new(ap * c, tp).unwrap(), tp, t_end)
            .unwrap();
        let y = motions
            .add_pulse(&TypeA::new(ap * s, tp).unwrap(), tp, t_end)
            .unwrap();
        for (k, scale) in [1.2, 1.8, 2.4].into_iter().enumerate() {
            for podium in podiums {
                specs.push(PodiumSpec {
                    podium,
                    band_fraction: 1e-3,
                    x,
                    y: (k % 2 == 0).then_some(y),
                    scale,
                });
            }
        }
    }
    let options = EnsembleOptions {
        t_end: Some(t_end),
        substeps: 2,
        ..Default::default()
    };
    PodiumEnsemble::new(&specs, motions, options).unwrap()
}

#[test]
fn podium_cpu_and_wgpu_agree_to_rounding_in_f64() {
    let Some(gpu) = common::device() else { return };
    assert_eq!(gpu.precision(), Precision::F64);
    let e = pulse_ensemble(2.0);
    let c = e.run(&Cpu::new()).unwrap();
    let g = e.run(gpu).unwrap();
    let mut worst: f64 = 0.0;
    let (mut rocked, mut overturned) = (0, 0);
    for (i, (a, b)) in c.iter().zip(&g).enumerate() {
        assert_eq!(a.overturned.is_some(), b.overturned.is_some(), "podium {i}");
        if let (Some(x), Some(y)) = (a.overturned, b.overturned) {
            overturned += 1;
            assert!((x - y).abs() < 1e-9, "podium {i}: overturned at {x} vs {y}");
        }
        assert_eq!(a.impacts, b.impacts, "podium {i}");
        if a.peak_tilt > 0.0 {
            rocked += 1;
            worst = worst.max((a.peak_tilt - b.peak_tilt).abs() / a.peak_tilt);
            assert!((a.peak_time - b.peak_time).abs() < 1e-9, "podium {i}");
        } else {
            assert_eq!(b.peak_tilt, 0.0);
        }
    }
    eprintln!(
        "podium {} vs {}: peak tilt rel. diff {worst:e} over {rocked} rocking podiums, \
         {overturned} overturned of {}",
        gpu.describe(),
        Cpu::new().describe(),
        e.len()
    );
    assert!(worst < 1e-9, "{worst:e}");
    assert!(
        rocked > e.len() / 2 && overturned < rocked,
        "{rocked} {overturned}"
    );
}

#[test]
fn podium_runs_honour_their_control() {
    let e = pulse_ensemble(0.5);
    let control = Control::new();
    e.run(&Cpu::new().with_control(control.clone())).unwrap();
    assert_eq!(control.progress(), (e.len(), e.len()));
    control.cancel();
    let r = e.run(&Cpu::with_threads(1).with_control(control.clone()));
    assert!(matches!(r, Err(EnsembleError::Cancelled)), "{r:?}");
    assert_eq!(control.progress().0, 0);
    if let Some(adapter) = seisfe_gpu::Wgpu::adapters().into_iter().next() {
        let control = Control::new();
        let gpu = seisfe_gpu::Wgpu::from_adapter(&adapter, Default::default())
            .unwrap()
            .with_control(control.clone());
        e.run(&gpu).unwrap();
        assert_eq!(control.progress(), (e.len(), e.len()));
        control.cancel();
        assert!(matches!(e.run(&gpu), Err(EnsembleError::Cancelled)));
    }
}

#[test]
fn podium_f32_device_tracks_f64_to_single_precision() {
    let Some(adapter) = seisfe_gpu::Wgpu::adapters().into_iter().next() else {
        eprintln!("SKIPPED: no GPU adapter");
        return;
    };
    let gpu =
        seisfe_gpu::Wgpu::from_adapter(&adapter, seisfe_gpu::wgpu::PrecisionRequest::F32).unwrap();
    let e = pulse_ensemble(1.5);
    let c = e.run(&Cpu::new()).unwrap();
    let g = e.run(&gpu).unwrap();
    let clear: Vec<usize> = (0..e.len())
        .filter(|&i| c[i].overturned.is_none() && g[i].overturned.is_none())
        .filter(|&i| c[i].peak_tilt > 0.05 * e.specs()[i].podium.alpha())
        .collect();
    let worst = clear
        .iter()
        .map(|&i| (c[i].peak_tilt - g[i].peak_tilt).abs() / c[i].peak_tilt)
        .fold(0.0, f64::max);
    let flags = (0..e.len())
        .filter(|&i| c[i].overturned.is_some() != g[i].overturned.is_some())
        .count();
    eprintln!(
        "podiums, f32 vs f64: peak tilt rel. diff {worst:e} over {} clear survivors, {flags} \
         overturn flags differ",
        clear.len()
    );
    assert!(clear.len() >= 4, "{}", clear.len());
    assert!(worst < 1e-3 && flags <= 1, "{worst:e} {flags}");
}
