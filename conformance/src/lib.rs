//! # seisfe-conformance
//!
//! A differential test of the Tcl front end: every script under `scripts/<category>/` is run
//! by real OpenSees (`python -m opensees script.tcl`, OpenSeesRT from `pip install opensees`)
//! and by seisfe (in process, through [`seisfe_cli::run_script`]), each in its own scratch
//! copy of the script's folder, and every file OpenSees writes is compared with seisfe's
//! file of the same name: same rows, same columns, and each column within a tolerance of
//! its peak. `manifest.toml` says, per script, the tolerance and what is expected
//! ([`manifest::Expect`]).
#![warn(missing_docs)]

pub mod compare;
pub mod manifest;
pub mod opensees;
pub mod suite;

/// The folder of this crate (scripts, manifest, README).
pub fn crate_dir() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}
