//! Backends that run an [`Ensemble`]: one trait, the CPU and the wgpu implementations, and
//! the automatic choice between them.

mod auto;
mod cpu;
mod lanes;
#[cfg(test)]
mod schedule_tests;

pub use auto::{Backend, Selection};
pub use cpu::Cpu;

use crate::ensemble::Ensemble;
use crate::error::EnsembleError;
use crate::result::EnsembleResult;

/// Floating-point precision of a backend's arithmetic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
pub enum Precision {
    /// IEEE binary64 throughout.
    F64,
    /// IEEE binary32 (an adapter without `SHADER_F64`); results agree with the f64
    /// backends only to single-precision accuracy.
    F32,
}

/// Anything that integrates an [`Ensemble`] with the scheme documented there.
pub trait EnsembleBackend {
    /// A one-line description: backend, device, precision.
    fn describe(&self) -> String;
    /// The precision of the arithmetic.
    fn precision(&self) -> Precision;
    /// Integrates every system of the ensemble.
    fn run(&self, ensemble: &Ensemble) -> Result<EnsembleResult, EnsembleError>;
}
