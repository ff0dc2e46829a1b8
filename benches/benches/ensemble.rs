//! Rigid-block ensembles (seisfe-gpu): systems x steps per second under a recorded motion
//! (Kobe 1995, Takatori 090, dt = 0.01 s, from t = 3 s on; two windows, the same for every
//! N: 10 s and the strongest 2 s) at N = 1e3 .. 1e6, on the Cpu
//! backend with 1 and 2 threads, on wgpu (whatever adapter `Wgpu::new` opens: llvmpipe
//! where there is no GPU; skipped without one), and, in the same run, the serial adaptive
//! event-driven solver of the rocking crate on the first systems of the same ensemble
//! (its throughput in block-steps per second scales to any N). The timed run is
//! `EnsembleBackend::run` on an ensemble built beforehand: the integration plus the run's
//! fixed cost (thread pool, chunk set-up, result arrays), which `cpu-2t-one-step` measures
//! alone (one motion step). Figures: benches/README.md, "GPU ensembles".
//!
//! `cargo bench -p seisfe-benches --bench ensemble`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use seisfe::motions::{data::data_path, read_record, GroundMotion, Units};
use seisfe::rocking::rigid::{rock, BlockState, RigidBlock};
use seisfe::rocking::RockingOptions;
use seisfe_gpu::{BlockSpec, Cpu, Ensemble, EnsembleBackend, EnsembleOptions, MotionSet, Wgpu};
use std::time::Duration;

/// The two windows every N integrates, so that N is the only variable of a group: the
/// record's first 10 s from t = 3 s (strong shaking, then the coda, in which about half of
/// the blocks overturn and stop costing anything), and its strongest 2 s alone (no block
/// has overturned yet and about 9 impacts per block happen: the event-heavy case).
const WINDOWS: [(&str, usize); 2] = [
    ("rigid_block_kobe_tak090", 1000),
    ("rigid_block_kobe_tak090_strong", 200),
];

/// Block counts of the groups.
const SIZES: [usize; 4] = [1_000, 10_000, 100_000, 1_000_000];

/// wgpu on a software adapter runs at a few million block-steps per second: it is timed
/// only up to this many block-steps per run.
const WGPU_MAX_BLOCK_STEPS: usize = 20_000_000;

/// Systems of the serial adaptive reference (its time scales linearly with N).
const SERIAL: usize = 20;

/// N blocks, b = 0.4..0.8 m, h = 3.5..1.5 m (alpha 0.11-0.49), Housner restitution.
fn blocks(n: usize) -> Vec<BlockSpec> {
    (0..n)
        .map(|i| {
            let f = i as f64 / n as f64;
            BlockSpec::from_dimensions(0.4 + 0.4 * f, 1.5 + 2.0 * (1.0 - f), 0)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let Ok(path) = data_path("ground_motions/RSN1120_KOBE_TAK090.AT2") else {
        eprintln!("SKIPPED: RSN1120_KOBE_TAK090.AT2 not in the data directory");
        return;
    };
    let full = read_record(path).expect("readable record");
    let skip = (3.0 / full.dt()) as usize;
    let record = GroundMotion::new(
        full.dt(),
        full.accelerations_si()[skip..].to_vec(),
        Units::MetersPerSecondSquared,
    )
    .expect("record");
    let mut motions = MotionSet::new(record.dt()).expect("dt");
    motions.add_record(&record).expect("record");
    let mut backends: Vec<(String, Box<dyn EnsembleBackend>)> = vec![
        ("cpu-1t".into(), Box::new(Cpu::with_threads(1))),
        ("cpu-2t".into(), Box::new(Cpu::with_threads(2))),
    ];
    match Wgpu::new() {
        Ok(w) => {
            eprintln!("wgpu backend: {}", w.describe());
            backends.push(("wgpu".into(), Box::new(w)));
        }
        Err(e) => eprintln!("no GPU adapter, wgpu skipped: {e}"),
    }
    for (group_name, steps) in WINDOWS {
        let mut group = c.benchmark_group(group_name);
        group
            .sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        for n in SIZES {
            let options = EnsembleOptions {
                t_end: Some(steps as f64 * motions.dt()),
                ..Default::default()
            };
            let e = Ensemble::new(&blocks(n), motions.clone(), options).expect("valid ensemble");
            let r = Cpu::new().run(&e).expect("run");
            let over = r.overturned.iter().filter(|&&o| o).count();
            let rest = r.final_at_rest.iter().filter(|&&o| o).count();
            let impacts: u64 = r.impacts.iter().map(|&i| u64::from(i)).sum();
            eprintln!(
                "{group_name}, N = {n}: {} steps, {over} overturned, {rest} at rest at the end, {:.2} impacts per block",
                e.n_steps(),
                impacts as f64 / n as f64
            );
            group.throughput(Throughput::Elements((n * e.n_steps()) as u64));
            for (name, backend) in &backends {
                if name == "wgpu" && n * e.n_steps() > WGPU_MAX_BLOCK_STEPS {
                    continue;
                }
                group.bench_with_input(BenchmarkId::new(name.as_str(), n), &e, |b, e| {
                    b.iter(|| backend.run(e).expect("run"))
                });
            }
            if steps == WINDOWS[0].1 {
                fixed_cost_and_serial(&mut group, &motions, n, e.n_steps(), backends[1].1.as_ref());
            }
        }
        group.finish();
    }
}

/// The fixed cost of a run (chunk set-up, result arrays, thread pool), which the figures
/// of the groups include: the same ensemble over one motion step, in blocks per second;
/// and the serial adaptive solver on `SERIAL` systems of the same ensemble over `steps`.
fn fixed_cost_and_serial(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    motions: &MotionSet,
    n: usize,
    steps: usize,
    cpu_2t: &dyn EnsembleBackend,
) {
    let one_step = EnsembleOptions {
        t_end: Some(motions.dt()),
        ..Default::default()
    };
    let e1 = Ensemble::new(&blocks(n), motions.clone(), one_step).expect("valid ensemble");
    group.throughput(Throughput::Elements(n as u64));
    group.bench_with_input(BenchmarkId::new("cpu-2t-one-step", n), &e1, |b, e| {
        b.iter(|| cpu_2t.run(e).expect("run"))
    });
    let t_end = steps as f64 * motions.dt();
    let gm = motions.ground_motion(0).expect("motion");
    let opts = {
        let mut o = RockingOptions::new(t_end).with_record_breakpoints(&gm);
        o.output_dt = motions.dt();
        o
    };
    let serial: Vec<RigidBlock> = blocks(n)
        .iter()
        .step_by(n / SERIAL)
        .map(|b| {
            let size = 3.0 * seisfe::motions::G / (4.0 * b.p * b.p);
            RigidBlock::from_size_slenderness(size, b.alpha)
                .and_then(|k| k.with_restitution(b.restitution))
                .expect("block")
        })
        .collect();
    group.throughput(Throughput::Elements((serial.len() * steps) as u64));
    group.bench_with_input(BenchmarkId::new("adaptive-serial", n), &serial, |b, s| {
        b.iter(|| {
            for block in s {
                rock(block, &gm, &BlockState::at_rest(0.0), &opts).expect("rock");
            }
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
