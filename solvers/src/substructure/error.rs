//! Errors of substructured integration.

use seisfe_kernel::{AnalysisError, ElementError, ModelError};
use thiserror::Error;

/// Error of a substructure or of the coordinator; names the substructure and the time.
#[derive(Debug, Error)]
pub enum SubstructureError {
    /// A substructure returned a NaN or infinite restoring force.
    #[error("substructure `{name}` returned a non-finite restoring force {value} at DOF {dof} (time {time})")]
    NonFinite {
        /// The substructure.
        name: String,
        /// Interface DOF (0-based).
        dof: usize,
        /// The value.
        value: f64,
        /// Time of the trial.
        time: f64,
    },
    /// Wrong sizes or maps (construction input).
    #[error("{object}: {reason}")]
    Invalid {
        /// What was being built.
        object: String,
        /// What is wrong.
        reason: String,
    },
    /// The effective matrix of Eq. 2.6 could not be factored.
    #[error("alpha-OS coordinator: effective matrix is singular ({0})")]
    Singular(String),
    /// The iteration on the acceleration (Eq. 2.24 or Eq. 3.3) did not converge.
    #[error("alpha-OS coordinator: {method} iteration on the acceleration did not converge at time {time} after {iterations} iterations (residual {residual:e} of scale {scale:e})")]
    NotConverged {
        /// `Newton` or `Broyden`.
        method: &'static str,
        /// Time of the step.
        time: f64,
        /// Iterations done.
        iterations: usize,
        /// Largest residual entry `|F(a)|` at the end (force units).
        residual: f64,
        /// The force scale the tolerance is relative to.
        scale: f64,
    },
    /// An element of a device substructure failed.
    #[error("substructure `{name}`, element {index} at time {time}: {source}")]
    Element {
        /// The substructure.
        name: String,
        /// Element index within it.
        index: usize,
        /// Time.
        time: f64,
        /// The element's error.
        source: ElementError,
    },
    /// The kernel failed inside an FE substructure.
    #[error("substructure `{name}`: {source}")]
    Kernel {
        /// The substructure.
        name: String,
        /// The kernel's error.
        source: AnalysisError,
    },
}

impl SubstructureError {
    /// A kernel model error inside substructure `name`.
    pub(crate) fn model(name: &str, e: ModelError) -> Self {
        Self::Kernel {
            name: name.to_string(),
            source: AnalysisError::Model(e),
        }
    }
}
