//! Shared set-up of the criterion benchmarks in `benches/` (see `benches/README.md`).

use seisfe::models::frame9::{Frame9, SUMMARY};
use seisfe::motions::data::data_path;
use seisfe::prelude::*;

/// A transient analysis with Newmark average acceleration and the given algorithm.
pub fn newmark(
    algorithm: Box<dyn seisfe::kernel::Algorithm>,
    solver: Box<dyn seisfe::kernel::LinearSolver>,
    tol: f64,
) -> Analysis {
    Analysis::new(
        AnalysisSetup::new(
            Box::new(Newmark::average_acceleration()),
            algorithm,
            Box::new(NormTest::norm_disp_incr(tol, 50).expect("valid test")),
            solver,
        )
        .with_fallbacks(vec![Box::new(KrylovNewton::new(6))]),
    )
}

/// The 9-story frame of `reference/frame_modal_pdelta` from its `summary.json` (`None` when
/// the reference data are not installed: the benchmark is skipped).
pub fn frame9() -> Option<Frame9> {
    let text = std::fs::read_to_string(data_path(SUMMARY).ok()?).ok()?;
    Frame9::from_summary(&serde_json::from_str(&text).ok()?).ok()
}
