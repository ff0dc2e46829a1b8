//! Typed errors of the crate: everything is checked before any backend runs.

use thiserror::Error;

/// Errors of ensemble construction and of the backends.
#[derive(Debug, Error)]
pub enum EnsembleError {
    /// The ensemble has no systems (N = 0).
    #[error("ensemble has no systems (N = 0)")]
    NoSystems,
    /// The motion set has no ground motions (M = 0).
    #[error("motion set has no ground motions (M = 0)")]
    NoMotions,
    /// A system refers to a ground motion that does not exist.
    #[error("system {system}: ground-motion index {motion} out of range (M = {count})")]
    MotionIndex {
        /// System index.
        system: usize,
        /// The index it asked for.
        motion: usize,
        /// Number of motions in the set.
        count: usize,
    },
    /// A parameter of one system is out of range or not finite.
    #[error("system {system}: parameter `{name}` = {value} is invalid: {reason}")]
    BadParameter {
        /// System index.
        system: usize,
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// An option of the ensemble or of the motion set is out of range.
    #[error("option `{name}` = {value} is invalid: {reason}")]
    BadOption {
        /// Option name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// The common time step does not resolve a pulse (dt must be at most Tp / 10).
    #[error(
        "motion {motion}: dt = {dt} s is larger than a tenth of the pulse period Tp = {period} s"
    )]
    TimeStepTooLarge {
        /// Motion index.
        motion: usize,
        /// The common time step.
        dt: f64,
        /// The pulse period.
        period: f64,
    },
    /// A ground motion could not be sampled or resampled.
    #[error("motion {motion}: {source}")]
    Motion {
        /// Motion index.
        motion: usize,
        /// The motions crate's error.
        #[source]
        source: seisfe_motions::MotionError,
    },
    /// A history was asked for a system that does not exist.
    #[error("history requested for system {system}, but the ensemble has {count} systems")]
    HistorySystem {
        /// The system index asked for.
        system: usize,
        /// Number of systems.
        count: usize,
    },
    /// No GPU adapter could be found or opened.
    #[error("no usable GPU adapter: {0}")]
    NoAdapter(String),
    /// An adapter was opened but failed the self-test against the CPU, or lacks a
    /// capability the ensemble needs.
    #[error("adapter `{adapter}` rejected: {reason}")]
    DeviceRejected {
        /// Adapter name.
        adapter: String,
        /// Why.
        reason: String,
    },
    /// The ensemble's buffers exceed a limit of the device.
    #[error("buffer `{buffer}` needs {bytes} bytes, more than the device limit of {limit}")]
    TooLarge {
        /// Buffer name.
        buffer: &'static str,
        /// Bytes needed.
        bytes: u64,
        /// The device limit.
        limit: u64,
    },
    /// The run was cancelled through its [`crate::Control`].
    #[error("run cancelled")]
    Cancelled,
    /// The GPU reported an error while compiling, dispatching or reading back.
    #[error("GPU error: {0}")]
    Gpu(String),
}
