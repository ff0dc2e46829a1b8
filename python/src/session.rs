//! The OpenSees session of the Tcl front end, driven one command at a time from Python.

use crate::SeisfeError;
use pyo3::prelude::*;
use seisfe_cli::commands::table::COMMANDS;
use seisfe_cli::{Registry, Reply, RunMode};
use std::path::PathBuf;
use std::sync::Arc;

/// One OpenSees model and analysis: `seisfe_cli::Session` with the built-in registry,
/// recorder paths relative to the working directory (as OpenSeesPy writes them).
///
/// It holds the GIL while a command runs (as OpenSeesPy does): the model is not shared
/// between threads.
#[pyclass(unsendable, module = "seisfe._seisfe")]
pub struct Session {
    inner: seisfe_cli::Session,
}

#[pymethods]
impl Session {
    /// An empty session.
    #[new]
    fn new() -> Self {
        let mode = RunMode {
            out_dir: PathBuf::from("."),
            check_only: false,
            progress: false,
            record: false,
            registry: Arc::new(Registry::builtin()),
        };
        Self {
            inner: seisfe_cli::Session::new(mode),
        }
    }

    /// Runs the OpenSees command `name` with its argument words, exactly as the Tcl front
    /// end does: returns `(opens_block, value)`, where `opens_block` says that the command
    /// opened a block (`section Fiber`, `pattern MultipleSupport`) that the command
    /// `__endbody` closes. A failure raises `SeisfeError` with the front end's message
    /// (command and argument).
    fn run(&mut self, name: &str, words: Vec<String>) -> PyResult<(bool, String)> {
        match self.inner.dispatch(name, words) {
            Ok(Reply::Value(v)) => Ok((false, v)),
            Ok(Reply::Body(b)) => Ok((true, b)),
            Err(e) => Err(SeisfeError::new_err(e.to_string())),
        }
    }
}

/// Every command of the front end's table as `(name, takes_block)`, in the table's order.
#[pyfunction]
pub fn commands() -> Vec<(&'static str, bool)> {
    COMMANDS
        .commands()
        .iter()
        .map(|c| (c.name, c.block))
        .collect()
}
