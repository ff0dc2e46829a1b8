//! The README's example: the 8-story shear building of Table 2.2 under El Centro Array #5.

use seisfe::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // 8-story shear building of Table 2.2 (t, kN, m), Steel01 story springs
    let k = [3.4e5, 3.2e5, 2.85e5, 2.69e5, 2.43e5, 2.07e5, 1.69e5, 1.37e5];
    let mut d = seisfe::models::shear_building(&[345.6; 8], &k, 0.02, 0.1, None)?;
    let record = read_record(seisfe::motions::data::data_path(
        "ground_motions/RSN180_IMPVALL.H_H-E05230.AT2",
    )?)?;
    d.add_pattern(uniform_excitation(1, 0, &record, 1.0)?)?;
    // OpenSees's transient defaults (Newmark average acceleration, Newton, RCM), changed
    // where this analysis differs
    let mut analysis = Analysis::new(
        AnalysisSetup::transient(8)
            .with_fallbacks(vec![Box::new(KrylovNewton::default())])
            .with_test(Box::new(NormTest::norm_disp_incr(1e-10, 50)?)),
    );
    let mut roof = NodeRecorder::new(
        &d,
        vec![NodeTag(8)],
        vec![0],
        NodeQuantity::Disp,
        Sink::memory(),
    )?;
    let report = analysis.analyze(&mut d, record.npts(), record.dt(), &mut [&mut roof])?;
    let peak = roof
        .sink
        .rows()
        .iter()
        .map(|r| r[1].abs())
        .fold(0.0, f64::max);
    println!(
        "{} steps, {} fallbacks, peak roof displacement {peak:.4} m",
        report.steps,
        report.fallbacks.len()
    );
    Ok(())
}
