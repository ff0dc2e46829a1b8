//! Kernel benchmarks against OpenSees on the same models (ratios in benches/README.md):
//! the shear8 time history (reference/shear8), the 9-story frame (reference/frame_modal_pdelta)
//! and one step of a ~20,000-DOF 3D frame (assembly, factorization, solve).

use criterion::{criterion_group, criterion_main, Criterion};
use seisfe::kernel::assembler::EvalContext;
use seisfe::kernel::{Assembler, LinearSolver, TangentCoefficients};
use seisfe::models::frame9;
use seisfe::models::{grid_frame_3d, shear_building, StoryDampers};
use seisfe::motions::{data::data_path, read_record};
use seisfe::prelude::*;
use seisfe_benches::newmark;
use std::time::Duration;

const K: [f64; 8] = [3.4e5, 3.2e5, 2.85e5, 2.69e5, 2.43e5, 2.07e5, 1.69e5, 1.37e5];

fn shear8(c: &mut Criterion) {
    let Ok(path) = data_path("ground_motions/RSN180_IMPVALL.H_H-E05140.AT2") else {
        eprintln!("record missing: shear8 benchmark skipped");
        return;
    };
    let record = read_record(path).expect("record");
    let mut g = c.benchmark_group("shear8");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for (name, dampers) in [
        ("a_dt1_newton", None),
        (
            "b_dt1_krylov",
            Some(StoryDampers {
                c: 20000.0,
                alpha: 0.5,
            }),
        ),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut d = shear_building(&[345.6; 8], &K, 0.02, 0.1, dampers).unwrap();
                d.add_pattern(uniform_excitation(1, 0, &record, 1.0).unwrap())
                    .unwrap();
                let alg: Box<dyn seisfe::kernel::Algorithm> = if dampers.is_some() {
                    Box::new(KrylovNewton::default())
                } else {
                    Box::new(Newton::default())
                };
                let mut an = newmark(alg, Box::new(DenseLu::new()), 1e-10);
                an.analyze(&mut d, record.npts(), record.dt(), &mut [])
                    .unwrap()
            })
        });
    }
    g.finish();
}

fn frame9_elastic(c: &mut Criterion) {
    let Some(Ok(prepared)) = seisfe_benches::frame9().map(|f| frame9::prepare(&f)) else {
        eprintln!("frame_modal_pdelta reference missing: benchmark skipped");
        return;
    };
    let mut g = c.benchmark_group("frame9");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("elastic_pdelta_2000_steps", |b| {
        b.iter(|| {
            let mut d = prepared.domain.clone();
            let mut an = frame9::transient(108).unwrap();
            an.analyze(&mut d, prepared.steps, prepared.dt, &mut [])
                .unwrap()
        })
    });
    g.finish();
}

fn frame3d_20k(c: &mut Criterion) {
    let mut d = grid_frame_3d(10, 10, 27, 6.0, 3.5, 20.0).unwrap();
    let mut asm = Assembler::new(&d, Numberer::Rcm).unwrap();
    let n = asm.dofs.neq;
    eprintln!(
        "3D frame: {n} equations, {} elements, {} nonzeros",
        d.element_tags().len(),
        asm.pattern.nnz()
    );
    let z = vec![0.0; n];
    asm.set_trial(&d, &z, &z, &z, 0.0);
    let ctx = EvalContext {
        time: 0.0,
        dt: 0.01,
        dynamic: true,
    };
    asm.evaluate(&mut d, ctx).unwrap();
    let coef = TangentCoefficients {
        stiffness: 1.0,
        damping: 0.0,
        mass: 4.0 / (0.01 * 0.01),
        initial_stiffness: false,
    };
    let mut values = vec![0.0; asm.pattern.nnz()];
    let mut solver = SparseCholesky::new();
    solver.analyze(&asm.pattern).unwrap();
    let mut g = c.benchmark_group("frame3d_20k");
    g.sample_size(10).measurement_time(Duration::from_secs(6));
    g.bench_function("state_determination", |b| {
        b.iter(|| asm.evaluate(&mut d, ctx).unwrap())
    });
    g.bench_function("assembly", |b| {
        b.iter(|| asm.assemble(&d, coef, &mut values))
    });
    asm.assemble(&d, coef, &mut values);
    g.bench_function("factorization", |b| {
        b.iter(|| solver.factor(&values).unwrap())
    });
    solver.factor(&values).unwrap();
    let rhs: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
    g.bench_function("solve", |b| {
        b.iter(|| {
            let mut x = rhs.clone();
            solver.solve(&mut x).unwrap();
            x
        })
    });
    g.finish();
}

criterion_group!(benches, shear8, frame9_elastic, frame3d_20k);
criterion_main!(benches);
