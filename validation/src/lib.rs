//! # seisfe-validation
//!
//! The registry of the dissertation's figures and tables that seisfe reproduces. Each entry
//! runs a model, compares numbers with an independent reference (OpenSees's own results in
//! `shared/reference/`, the dissertation's tables, closed-form theory) and writes
//! `DIR/ID.json` and `DIR/ID.svg` (ARCHITECTURE.md, "Validation contract").
#![warn(missing_docs)]

pub mod entries;
pub mod plot;
pub mod reference;
pub mod registry;
pub mod report;

pub use registry::{registry, run_entry, Entry, RunOptions, ValidationError};
pub use report::{Check, EntryReport, Outcome, Plot, Status};
