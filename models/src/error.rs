//! The error of building or running a model: the error of the crate that failed, or a
//! model's own parameter check, naming the model.

use seisfe_control::ControlError;
use seisfe_kernel::{AnalysisError, ElementError, MaterialError, ModelError};
use seisfe_motions::data::MissingData;
use seisfe_motions::MotionError;
use seisfe_rocking::fe::FeError;
use seisfe_rocking::RockingError;
use seisfe_solvers::substructure::SubstructureError;
use thiserror::Error;

/// Why a model could not be built or run.
#[derive(Debug, Error)]
pub enum Error {
    /// A record or data file is missing (names the file and where to obtain it).
    #[error(transparent)]
    MissingData(#[from] MissingData),
    /// A record could not be read or processed.
    #[error(transparent)]
    Motion(#[from] MotionError),
    /// The domain rejected the model (node, element, constraint, load).
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The analysis failed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A material or section rejected its parameters.
    #[error(transparent)]
    Material(#[from] MaterialError),
    /// An element or beam integration rejected its input.
    #[error(transparent)]
    Element(#[from] ElementError),
    /// State-space extraction, controller design or simulation failed.
    #[error(transparent)]
    Control(#[from] ControlError),
    /// An analytical rocking model failed.
    #[error(transparent)]
    Rocking(#[from] RockingError),
    /// An FE rocking model failed.
    #[error(transparent)]
    RockingFe(#[from] FeError),
    /// A substructured (partitioned) analysis failed.
    #[error(transparent)]
    Substructure(#[from] SubstructureError),
    /// A parameter of the model itself is invalid.
    #[error("{model}: {reason}")]
    Invalid {
        /// The model, e.g. "bridge2 input".
        model: &'static str,
        /// What is wrong.
        reason: String,
    },
}
