//! Rigid-block steps per second of the Cpu backend under Kobe 1995 Takatori 090, for
//! profiling: `cargo run --release -p seisfe-gpu --example throughput -- [N] [threads] [steps]`.
//! With `steps` it runs the window of `benches/benches/ensemble.rs` (from t = 3 s on, that
//! many motion steps); without, the whole record.

use seisfe_gpu::{BlockSpec, Cpu, Ensemble, EnsembleBackend, EnsembleOptions, MotionSet};
use seisfe_motions::{data::data_path, read_record, GroundMotion, Units};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map_or(Ok(10_000), |a| a.parse())?;
    let threads: usize = args.next().map_or(Ok(1), |a| a.parse())?;
    let steps: Option<usize> = args.next().map(|a| a.parse()).transpose()?;
    let full = read_record(data_path("ground_motions/RSN1120_KOBE_TAK090.AT2")?)?;
    let record = match steps {
        None => full,
        Some(_) => GroundMotion::new(
            full.dt(),
            full.accelerations_si()[(3.0 / full.dt()) as usize..].to_vec(),
            Units::MetersPerSecondSquared,
        )?,
    };
    let mut motions = MotionSet::new(record.dt())?;
    motions.add_record(&record)?;
    let t_end = steps.map(|k| k as f64 * record.dt());
    let blocks: Vec<BlockSpec> = (0..n)
        .map(|i| {
            let f = i as f64 / n as f64;
            BlockSpec::from_dimensions(0.4 + 0.4 * f, 1.5 + 2.0 * (1.0 - f), 0)
        })
        .collect();
    let options = EnsembleOptions {
        t_end,
        ..Default::default()
    };
    let e = Ensemble::new(&blocks, motions, options)?;
    let cpu = Cpu::with_threads(threads);
    let start = std::time::Instant::now();
    let r = cpu.run(&e)?;
    let s = start.elapsed().as_secs_f64();
    let over = r.overturned.iter().filter(|&&o| o).count();
    let rest = r.final_at_rest.iter().filter(|&&o| o).count();
    let impacts: u64 = r.impacts.iter().map(|&i| u64::from(i)).sum();
    println!(
        "{rest} at rest at the end, {:.1} impacts per block",
        impacts as f64 / n as f64
    );
    println!(
        "{}: N = {n}, {} steps, {s:.3} s, {:.3e} block-steps/s, {over} overturned",
        r.backend,
        e.n_steps(),
        (n * e.n_steps()) as f64 / s
    );
    Ok(())
}
