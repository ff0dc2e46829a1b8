//! Times the `fiber_sf1` frame of `reference/frame_modal_pdelta` (63 forceBeamColumn, 2000
//! Newmark steps) with element state determination on one thread and on a pool of
//! `THREADS` threads, and checks that the roof histories are bit-identical.
//!
//! `THREADS=2 RUNS=3 cargo run --release -p seisfe-benches --example threads_frame9_fiber`
use seisfe::models::{frame9, frame9_fiber};
use std::time::Instant;

fn main() {
    let frame = seisfe_benches::frame9().expect("reference/frame_modal_pdelta is installed");
    let prepared = frame9_fiber::prepare(&frame, 1.0).expect("fiber_sf1 frame");
    let env = |name: &str, default: usize| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    let threads = env("THREADS", 2);
    let runs = env("RUNS", 3);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    let mut reference: Option<Vec<f64>> = None;
    for (label, threshold) in [("1 thread", usize::MAX), ("pool", 0)] {
        let mut best = f64::INFINITY;
        for _ in 0..runs {
            let mut d = prepared.domain.clone();
            let mut an = frame9::transient(108).expect("analysis");
            an.set_parallel_threshold(threshold);
            let t0 = Instant::now();
            pool.install(|| an.analyze(&mut d, prepared.steps, prepared.dt, &mut []))
                .expect("transient");
            best = best.min(t0.elapsed().as_secs_f64());
            let u = d.displacements().to_vec();
            match &reference {
                None => reference = Some(u),
                Some(r) => assert!(
                    r.iter().zip(&u).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "results differ"
                ),
            }
        }
        println!("{label}: best of {runs}: {best:.3} s");
    }
}
