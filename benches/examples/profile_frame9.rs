//! Runs the elastic P-Delta frame of `reference/frame_modal_pdelta` (2000 Newmark steps
//! after gravity, as the `frame9` benchmark) a few times, for profilers (perf, callgrind).
use seisfe::models::frame9;
use std::time::Instant;

fn main() {
    let frame = seisfe_benches::frame9().expect("reference/frame_modal_pdelta is installed");
    let prepared = frame9::prepare(&frame).expect("frame9");
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs {
        let mut d = prepared.domain.clone();
        let mut an = frame9::transient(108).expect("analysis");
        let t0 = Instant::now();
        an.analyze(&mut d, prepared.steps, prepared.dt, &mut [])
            .expect("transient");
        times.push(t0.elapsed().as_secs_f64());
    }
    println!("{times:.4?} s per run");
}
