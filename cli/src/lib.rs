//! # seisfe-cli
//!
//! Runs existing OpenSees Tcl models on seisfe: a real Tcl 8.6 interpreter (the system
//! library, through the small hand-written binding of [`tcl`]) executes the script, and
//! every OpenSees command (`model`, `node`, `uniaxialMaterial`, `element`, `pattern`,
//! `recorder`, `analyze`, ...) is forwarded to a [`session::Session`] that builds a seisfe
//! [`seisfe::kernel::Domain`] and analyses it. See `README.md` for the compatibility table.
//!
//! The `seisfe` binary: `seisfe run model.tcl [--out DIR]`, `seisfe check model.tcl`,
//! `seisfe motions info FILE`, `seisfe validate list|run ...`. Exit codes: 0 ok, 1 analysis
//! failed, 2 bad input.
#![warn(missing_docs)]

pub mod args;
pub mod check;
pub mod commands;
pub mod error;
pub mod motion_info;
pub mod native;
pub mod recording;
pub mod session;
pub mod tcl;
pub mod tcl_front;

pub use error::CliError;
pub use session::{Reply, RunMode, Session};
pub use tcl_front::{run_script, Ending, Outcome};
