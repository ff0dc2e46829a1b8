//! # seisfe-cli
//!
//! Runs existing OpenSees Tcl models on seisfe: a real Tcl 8.6 interpreter (the system
//! library, through the small hand-written binding of [`tcl`]) executes the script, and
//! every OpenSees command (`model`, `node`, `uniaxialMaterial`, `element`, `pattern`,
//! `recorder`, `analyze`, ...) is forwarded to a [`session::Session`] that builds a seisfe
//! [`seisfe::kernel::Domain`] and analyses it. See `README.md` for the compatibility table.
//!
//! The `seisfe` binary: `seisfe run model.tcl [--out DIR]`, `seisfe check model.tcl`,
//! `seisfe compatibility`, `seisfe motions info FILE`, `seisfe ensemble PLAN.toml --out DIR`
//! (studies, see [`ensemble`]; over MPI ranks under mpirun with the feature `mpi`); a
//! downstream binary runs the same CLI with its own components registered through
//! [`main_with`]. Exit codes: 0 ok, 1 analysis
//! failed, 2 bad input.
#![warn(missing_docs)]

mod app;
mod build_context;
pub mod check;
pub mod checkpoint;
pub mod commands;
pub mod ensemble;
pub mod error;
pub mod failure;
pub mod motion_info;
pub mod native;
pub mod parallel;
pub mod provenance;
pub mod recording;
pub mod session;
pub mod tcl;
pub mod tcl_front;

pub use app::main_with;
pub use error::CliError;
/// The argument parser (from the registry crate).
pub use seisfe_registry::args;
pub use seisfe_registry::Registry;
pub use session::{Reply, RunMode, Session};
pub use tcl_front::{run_script, run_script_with, Ending, Outcome};
