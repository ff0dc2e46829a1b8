//! Fiber-model benchmarks against OpenSees on the same models (ratios in benches/README.md,
//! "Fiber models"): the `fiber_cyclic` RC wall (3 forceBeamColumn, Concrete02 + Steel02,
//! the full 6048-step cyclic protocol) and the `frame_modal_pdelta` `fiber_sf1` frame
//! (63 forceBeamColumn with W-shape Steel02 fiber sections, 2000 Newmark steps), plus the
//! state determination of one fiber section.

use criterion::{criterion_group, criterion_main, Criterion};
use seisfe::models::fiber_wall::{self, Variant};
use seisfe::models::{frame9, frame9_fiber};
use seisfe::prelude::*;
use std::hint::black_box;
use std::time::Duration;

/// Element state determination on the calling thread only, and in parallel (rayon, all
/// cores: `Analysis::set_parallel_threshold`), the analysis running inside the pool as
/// `seisfe run --threads N` runs it (the calling thread one of the workers).
const THREADING: [(&str, usize); 2] = [("1_thread", usize::MAX), ("parallel", 0)];

/// The pool of every core the benchmarks run in.
fn pool() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .build()
        .expect("thread pool")
}

fn wall_cyclic(c: &mut Criterion) {
    // model.py's section (fig5.2 checks it against the reference's fiber list)
    let sec = fiber_wall::section_from_patches().expect("section");
    let (domain, top) = fiber_wall::build(Variant::Force, &sec).expect("wall");
    let mut g = c.benchmark_group("fiber_cyclic");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for (name, threshold) in THREADING {
        let pool = pool();
        g.bench_function(format!("force_6048_steps_{name}"), |b| {
            b.iter(|| {
                let mut d = domain.clone();
                pool.install(|| {
                    fiber_wall::run_cyclic(&mut d, top, usize::MAX, false, Some(threshold))
                })
                .unwrap()
            })
        });
    }
    g.finish();
}

fn frame_fiber(c: &mut Criterion) {
    let Some(Ok(prepared)) = seisfe_benches::frame9().map(|f| frame9_fiber::prepare(&f, 1.0))
    else {
        eprintln!("frame_modal_pdelta reference missing: benchmark skipped");
        return;
    };
    let mut g = c.benchmark_group("frame9_fiber");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for (name, threshold) in THREADING {
        let pool = pool();
        g.bench_function(format!("fiber_sf1_2000_steps_{name}"), |b| {
            b.iter(|| {
                let mut d = prepared.domain.clone();
                let mut an = frame9::transient(108).unwrap();
                an.set_parallel_threshold(threshold);
                pool.install(|| an.analyze(&mut d, prepared.steps, prepared.dt, &mut []))
                    .unwrap()
            })
        });
    }
    g.finish();
}

fn section(c: &mut Criterion) {
    let wall = fiber_wall::section_from_patches().expect("section");
    let Some(f) = seisfe_benches::frame9() else {
        eprintln!("frame_modal_pdelta reference missing: benchmark skipped");
        return;
    };
    let shape = f
        .columns
        .iter()
        .chain(&f.beams)
        .find(|s| s.name == "W14x257");
    let w = frame9_fiber::w_section(shape.expect("W14x257")).expect("W14x257");
    let mut g = c.benchmark_group("fiber_section");
    for (name, mut sec, strain) in [
        ("wall_218_fibers", wall, 1e-6),
        ("w14x257_24_fibers", w, 1e-5),
    ] {
        let k0 = sec.fibers().len();
        g.bench_function(format!("{name}_set_trial"), |b| {
            let mut i = 0u32;
            b.iter(|| {
                i = i.wrapping_add(1);
                let kappa = strain * f64::from(i % 200);
                sec.set_trial(black_box(&[-2e-4, kappa])).unwrap();
                black_box(sec.resultant()[1])
            })
        });
        black_box(k0);
    }
    g.finish();
}

criterion_group!(benches, section, wall_cyclic, frame_fiber);
criterion_main!(benches);
