//! # seisfe-validation
//!
//! The registry of the dissertation's figures and tables that seisfe reproduces. Each entry
//! runs a model, compares numbers with an independent reference (OpenSees's own results in
//! `shared/reference/`, the dissertation's tables, closed-form theory) and writes
//! `DIR/ID.json`, `DIR/ID.svg` and `DIR/ID.png` (ARCHITECTURE.md, "Validation contract"); the
//! main job also writes `DIR/index.html`, the report a reader opens ([`html`]).
#![warn(missing_docs)]

pub mod entries;
pub mod html;
pub mod plot;
pub mod reference;
pub mod registry;
pub mod report;

pub use registry::{registry, run_entry, Entry, RunOptions, ValidationError};
pub use report::{Check, EntryReport, Outcome, Plot, Status};
