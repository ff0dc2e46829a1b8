//! Random deformable column-foundations under Type-A pulses in the non-chaotic range.

use super::Rng;
use seisfe_gpu::{ColumnEnsemble, ColumnSpec, EnsembleOptions, MotionSet};
use seisfe_motions::{pulses::TypeA, G};
use seisfe_rocking::flexible::FlexibleColumn;

/// Pulse periods of the motion set (s).
pub const PERIODS: [f64; 4] = [0.4, 0.6, 0.9, 1.2];
/// Common time step (s).
pub const DT: f64 = 0.005;
/// Run length (s): the pulse, then free rocking.
pub const T_END: f64 = 3.0;
/// RK4 steps per motion step.
pub const SUBSTEPS: u32 = 4;

/// `n` columns (H in [2, 6] m, w_n in [8, 30] rad/s, ξ in [0, 0.05], m in [1, 10],
/// m_b / m in [0.2, 0.6], a foundation block of depth 0.6 b) at rest under Type-A pulses
/// (6 amplitudes per period, M = 24), each with the half-width b that puts the pulse
/// amplitude at 1.1 to 2.5 times its quasi-static uplift acceleration
/// `g b (m + m_b) / m / (H + g / w_n²)` (Eq. 4.19 with `u = -ü_g / w_n²`), with b/H kept
/// in [0.06, 0.3] (slenderer systems with light foundations are stiff in θ: the fixed
/// step then needs more substeps for 1e-4).
pub fn column_cases(n: usize, seed: u64) -> (Vec<ColumnSpec>, MotionSet) {
    column_cases_in(n, seed, (8.0, 30.0))
}

/// [`column_cases`] with w_n in `wn` (rad/s).
pub fn column_cases_in(n: usize, seed: u64, wn: (f64, f64)) -> (Vec<ColumnSpec>, MotionSet) {
    let mut rng = Rng(seed);
    let mut motions = MotionSet::new(DT).unwrap();
    let levels: Vec<f64> = (0..6).map(|l| 0.1 * G + 0.05 * G * l as f64).collect();
    for &tp in &PERIODS {
        for &ap in &levels {
            motions
                .add_pulse(&TypeA::new(ap, tp).unwrap(), tp, T_END)
                .unwrap();
        }
    }
    let specs = (0..n)
        .map(|_| {
            let motion = (rng.next_u64() % motions.len() as u64) as usize;
            let ap = levels[motion % levels.len()];
            let h = rng.uniform(2.0, 6.0);
            let wn = rng.uniform(wn.0, wn.1);
            let xi = rng.uniform(0.0, 0.05);
            let m = rng.uniform(1.0, 10.0);
            let mb = m * rng.uniform(0.2, 0.6);
            let ratio = rng.uniform(1.1, 2.5);
            let b =
                (ap * (h + G / (wn * wn)) * m / (m + mb) / (G * ratio)).clamp(0.06 * h, 0.3 * h);
            let d = 0.6 * b;
            let ibc = mb * (4.0 * b * b + d * d) / 3.0;
            let col = FlexibleColumn::new(m, mb, ibc, h, b, wn, xi).unwrap();
            ColumnSpec::new(col, motion)
        })
        .collect();
    (specs, motions)
}

/// The ensemble of [`column_cases`] run to [`T_END`] with [`SUBSTEPS`].
pub fn column_ensemble(n: usize, seed: u64) -> ColumnEnsemble {
    let (specs, motions) = column_cases(n, seed);
    ColumnEnsemble::new(&specs, motions, options()).unwrap()
}

/// Options of the column tests.
pub fn options() -> EnsembleOptions {
    EnsembleOptions {
        t_end: Some(T_END),
        substeps: SUBSTEPS,
        ..Default::default()
    }
}
