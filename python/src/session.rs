//! The OpenSees session of the Tcl front end, driven one command at a time from Python.

use crate::SeisfeError;
use pyo3::prelude::*;
use seisfe::kernel::UniaxialMaterial;
use seisfe_cli::args::Args;
use seisfe_cli::commands::table::COMMANDS;
use seisfe_cli::{CliError, Registry, Reply, RunMode};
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
    /// The copy of a `uniaxialMaterial` that `testUniaxialMaterial` made.
    test_material: Option<Box<dyn UniaxialMaterial>>,
}

/// OpenSees's material-testing commands, run here on a copy of a material of the session:
/// `testUniaxialMaterial matTag`, `setStrain strain <strainRate>` (sets the trial strain and
/// commits it), `getStrain`, `getStress`, `getTangent`.
pub const MATERIAL_TEST: [&str; 5] = [
    "testUniaxialMaterial",
    "setStrain",
    "getStrain",
    "getStress",
    "getTangent",
];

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
            test_material: None,
        }
    }

    /// Runs the OpenSees command `name` with its argument words, exactly as the Tcl front
    /// end does: returns `(opens_block, value)`, where `opens_block` says that the command
    /// opened a block (`section Fiber`, `pattern MultipleSupport`) that the command
    /// `__endbody` closes. A failure raises `SeisfeError` with the front end's message
    /// (command and argument).
    fn run(&mut self, name: &str, words: Vec<String>) -> PyResult<(bool, String)> {
        if MATERIAL_TEST.contains(&name) {
            return self
                .material_test(&mut Args::new(name.to_owned(), words))
                .map(|v| (false, v))
                .map_err(|e| SeisfeError::new_err(e.to_string()));
        }
        match self.inner.dispatch(name, words) {
            Ok(Reply::Value(v)) => Ok((false, v)),
            Ok(Reply::Body(b)) => Ok((true, b)),
            Err(e) => Err(SeisfeError::new_err(e.to_string())),
        }
    }
}

impl Session {
    fn material_test(&mut self, a: &mut Args) -> Result<String, CliError> {
        if a.command() == "testUniaxialMaterial" {
            let tag = a.tag("matTag")?;
            a.finish()?;
            let m = self
                .inner
                .materials
                .get(&tag)
                .ok_or_else(|| a.error(format!("no uniaxialMaterial with tag {tag}")))?;
            self.test_material = Some(dyn_clone::clone_box(&**m));
            return Ok(String::new());
        }
        let command = a.command().to_string();
        let m = self
            .test_material
            .as_mut()
            .ok_or_else(|| a.error("no material under test (call testUniaxialMaterial first)"))?;
        let value = match command.as_str() {
            "setStrain" => {
                let strain = a.f64("strain")?;
                let rate = if a.is_empty() {
                    0.0
                } else {
                    a.f64("strainRate")?
                };
                a.finish()?;
                m.set_trial(strain, rate)
                    .map_err(|source| CliError::Material { command, source })?;
                m.commit();
                return Ok(String::new());
            }
            "getStrain" => m.strain(),
            "getStress" => m.stress(),
            _ => m.tangent(),
        };
        a.finish()?;
        Ok(format!("{value}"))
    }
}

/// Every command of the front end's table as `(name, takes_block)`, in the table's order,
/// then the material-testing commands.
#[pyfunction]
pub fn commands() -> Vec<(&'static str, bool)> {
    COMMANDS
        .commands()
        .iter()
        .map(|c| (c.name, c.block))
        .chain(MATERIAL_TEST.iter().map(|&n| (n, false)))
        .collect()
}
