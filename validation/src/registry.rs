//! The registry: every entry with its id, title, status and run function.

use crate::report::{EntryReport, Outcome, Status};
use std::path::Path;
use std::time::Instant;
use thiserror::Error;

/// How an entry is run.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunOptions {
    /// Shorter runs (coarser grids, fewer variants) so `cargo test` finishes in seconds.
    pub quick: bool,
}

/// An entry that could not run at all (as opposed to a failed check).
#[derive(Debug, Error)]
pub enum ValidationError {
    /// A data file is missing.
    #[error(transparent)]
    MissingData(#[from] seisfe::motions::data::MissingData),
    /// A record could not be read.
    #[error(transparent)]
    Motion(#[from] seisfe::motions::MotionError),
    /// Model building failed.
    #[error(transparent)]
    Model(#[from] seisfe::kernel::ModelError),
    /// Analysis failed.
    #[error(transparent)]
    Analysis(#[from] seisfe::kernel::AnalysisError),
    /// A model could not be built or run (a missing data file is [`ValidationError::MissingData`]).
    #[error(transparent)]
    Models(seisfe::models::Error),
    /// A material or section rejected its parameters.
    #[error(transparent)]
    Material(#[from] seisfe::kernel::MaterialError),
    /// An element or beam integration rejected its input.
    #[error(transparent)]
    Element(#[from] seisfe::kernel::ElementError),
    /// An analytical rocking model failed.
    #[error(transparent)]
    Rocking(#[from] seisfe::rocking::RockingError),
    /// An ODE integration failed.
    #[error(transparent)]
    Ode(#[from] seisfe::rocking::OdeError),
    /// An FE rocking model failed.
    #[error(transparent)]
    RockingFe(#[from] seisfe::rocking::fe::FeError),
    /// Controller design or simulation failed.
    #[error(transparent)]
    Control(#[from] seisfe::control::ControlError),
    /// A partitioned analysis failed.
    #[error(transparent)]
    Substructure(#[from] seisfe::solvers::substructure::SubstructureError),
    /// An ensemble run failed.
    #[error(transparent)]
    Ensemble(#[from] seisfe_gpu::EnsembleError),
    /// A reference file is malformed.
    #[error("reference {file}: {message}")]
    Reference {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// Anything else.
    #[error("{0}")]
    Other(String),
}

impl From<seisfe::models::Error> for ValidationError {
    fn from(e: seisfe::models::Error) -> Self {
        match e {
            seisfe::models::Error::MissingData(m) => Self::MissingData(m),
            e => Self::Models(e),
        }
    }
}

/// A registry entry.
pub struct Entry {
    /// Id after the dissertation (`table2.3`, `fig4.15`, `eq4.10`).
    pub id: &'static str,
    /// Title.
    pub title: &'static str,
    /// exact / substitute / missing.
    pub status: Status,
    /// Whether its quick form finishes in seconds (run by `cargo test`).
    pub quick_in_tests: bool,
    /// Runs it.
    pub run: fn(&RunOptions) -> Result<Outcome, ValidationError>,
}

/// Every entry, in dissertation order.
pub fn registry() -> Vec<Entry> {
    crate::entries::all()
}

/// Runs one entry and writes `out/ID.json`, and its figure as `out/ID.svg` and `out/ID.png`.
pub fn run_entry(
    entry: &Entry,
    opts: &RunOptions,
    out: &Path,
) -> Result<EntryReport, ValidationError> {
    let start = Instant::now();
    let outcome = (entry.run)(opts)?;
    let report = EntryReport {
        id: entry.id.to_string(),
        title: entry.title.to_string(),
        status: entry.status,
        inputs: outcome.inputs,
        checks: outcome.checks,
        tables: outcome.tables,
        seconds: start.elapsed().as_secs_f64(),
    };
    let io =
        |e: std::io::Error| ValidationError::Other(format!("writing into {}: {e}", out.display()));
    std::fs::create_dir_all(out).map_err(io)?;
    let json =
        serde_json::to_string_pretty(&report).map_err(|e| ValidationError::Other(e.to_string()))?;
    std::fs::write(out.join(format!("{}.json", entry.id)), json).map_err(io)?;
    if let Some(plot) = &outcome.plot {
        let svg = crate::plot::to_svg(plot)
            .map_err(|e| ValidationError::Other(format!("{}: {e}", entry.id)))?;
        let png = crate::plot::png(&svg)
            .map_err(|e| ValidationError::Other(format!("{}: {e}", entry.id)))?;
        std::fs::write(out.join(format!("{}.svg", entry.id)), svg).map_err(io)?;
        std::fs::write(out.join(format!("{}.png", entry.id)), png).map_err(io)?;
    }
    Ok(report)
}
