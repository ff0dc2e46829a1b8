//! The Cpu backend's schedule (chunks of [`super::lanes::LANES`] systems, each advanced
//! through every motion step before the next chunk, the vectorised step with the scalar
//! event path, chunks spread over threads) changes no bit of any system's result: it is
//! compared with the plain schedule, the scalar scheme of [`crate::scheme`] run for one
//! system after the other and one step after the other.

use super::{Cpu, EnsembleBackend};
use crate::block::BlockSpec;
use crate::ensemble::Ensemble;
use crate::motions::MotionSet;
use crate::options::{EnsembleOptions, HistorySpec};
use crate::result::EnsembleResult;
use crate::scheme::{SysState, Y};
use seisfe_motions::{GroundMotion, Units};

/// A 64-bit linear congruential generator (Knuth's MMIX constants): uniform in `[lo, hi)`.
struct Lcg(u64);

impl Lcg {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Three synthetic records (sums of sines, 0.1 to 0.7 g) and `n` random blocks on them:
/// slender and stocky (α up to 1.2 rad, beyond the reduced sine range), some starting
/// tilted or spinning, so that the run has uplifts, impacts, turning points, rest and
/// overturning.
fn random_ensemble(n: usize, seed: u64, substeps: u32) -> Ensemble {
    let mut rng = Lcg(seed);
    let dt = 0.01;
    let mut motions = MotionSet::new(dt).unwrap();
    for m in 0..3 {
        let amp = 9.81 * (0.1 + 0.3 * m as f64);
        let (w1, w2) = (rng.uniform(3.0, 12.0), rng.uniform(12.0, 30.0));
        let samples = (0..600)
            .map(|k| {
                let t = k as f64 * dt;
                amp * ((w1 * t).sin() + 0.5 * (w2 * t + 1.0).sin()) * (-0.3 * t).exp()
            })
            .collect();
        let gm = GroundMotion::new(dt, samples, Units::MetersPerSecondSquared).unwrap();
        motions.add_record(&gm).unwrap();
    }
    let blocks: Vec<BlockSpec> = (0..n)
        .map(|i| {
            let alpha = rng.uniform(0.05, 1.2);
            let mut b = BlockSpec::new(rng.uniform(0.8, 4.0), alpha, i % 3);
            b.restitution = rng.uniform(0.5, 1.0);
            if i % 5 == 0 {
                b.theta0 = rng.uniform(-0.5, 0.5) * alpha;
                b.omega0 = rng.uniform(-0.3, 0.3);
            }
            b
        })
        .collect();
    let options = EnsembleOptions {
        t_end: Some(5.0),
        substeps,
        history: Some(HistorySpec {
            systems: vec![0, 3, n / 2, n - 1],
            every: 7,
        }),
        ..Default::default()
    };
    Ensemble::new(&blocks, motions, options).unwrap()
}

/// The plain schedule: system `i` alone, every motion step and substep in order, through
/// the scalar scheme; the final state and the history samples (every `every` steps).
fn plain(e: &Ensemble, i: usize, every: usize) -> (SysState, Vec<Y>) {
    let gl = e.globals();
    let b = e.block(i);
    let samples = e.motions.samples(e.motion[i]).unwrap();
    let mut st = SysState::initial(e.theta0[i], e.omega0[i]);
    let mut hist = vec![st.y];
    let n = f64::from(gl.substeps);
    for k in 0..e.n_steps {
        let (a0, a1) = MotionSet::step_bounds(samples, k);
        for j in 0..gl.substeps {
            if st.overturned {
                break;
            }
            let a_l = a0 + (a1 - a0) * (f64::from(j) / n);
            let a_r = a0 + (a1 - a0) * (f64::from(j + 1) / n);
            let t0 = k as f64 * gl.dt + f64::from(j) * gl.h;
            st.substep(&b, &gl, t0, a_l, a_r, None);
        }
        if (k + 1) % every == 0 {
            hist.push(st.y);
        }
    }
    (st, hist)
}

fn check_bitwise(e: &Ensemble, r: &EnsembleResult) -> (usize, usize, usize) {
    let every = e.options.history.as_ref().unwrap().every;
    let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
    let (mut impacts, mut overturned, mut rest) = (0, 0, 0);
    for i in 0..e.len() {
        let (st, hist) = plain(e, i, every);
        assert!(same(r.peak[i], st.peak), "system {i}: peak");
        assert!(same(r.peak_time[i], st.peak_time), "system {i}: peak time");
        assert!(same(r.overturn_time[i], st.overturn_time), "system {i}");
        assert!(same(r.final_theta[i], st.y.th), "system {i}: theta");
        assert!(same(r.final_omega[i], st.y.om), "system {i}: omega");
        assert_eq!(r.overturned[i], st.overturned, "system {i}");
        assert_eq!(r.impacts[i], st.impacts, "system {i}");
        assert_eq!(r.final_at_rest[i], st.side == 0.0, "system {i}");
        if let Some(h) = r.histories.iter().find(|h| h.system == i) {
            assert_eq!(h.theta.len(), hist.len(), "system {i}");
            for (s, y) in hist.iter().enumerate() {
                assert!(same(h.theta[s], y.th) && same(h.omega[s], y.om), "{i}: {s}");
            }
        }
        impacts += st.impacts as usize;
        overturned += usize::from(st.overturned);
        rest += usize::from(!st.overturned && st.side == 0.0);
    }
    (impacts, overturned, rest)
}

#[test]
fn chunked_schedule_is_bit_identical_to_the_plain_one() {
    for (seed, substeps) in [(1, 1), (2, 2)] {
        // 301 systems: the last chunk is partly padding
        let e = random_ensemble(301, seed, substeps);
        for threads in [1, 2] {
            let r = Cpu::with_threads(threads).run(&e).unwrap();
            let (impacts, overturned, rest) = check_bitwise(&e, &r);
            eprintln!("{impacts} impacts, {overturned} overturned, {rest} at rest");
            // the sample exercises every event kind
            assert!(impacts > 1000, "{impacts} impacts");
            assert!(
                overturned > 10 && overturned < 280,
                "{overturned} overturned"
            );
            assert!(rest > 5, "{rest} at rest");
        }
    }
}
