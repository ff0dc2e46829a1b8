//! # seisfe-python
//!
//! The extension module `seisfe._seisfe` behind the Python package `seisfe` (`python/seisfe`,
//! built by maturin from `python/pyproject.toml`):
//!
//! * `session::Session`: the OpenSees session of the Tcl front end (`seisfe_cli::Session`,
//!   its command table and registry), one command at a time as words; `seisfe.opensees`
//!   turns OpenSeesPy's calls into those words and the replies into numbers;
//! * `ensembles`: the rigid-block, column-foundation and podium ensembles of `seisfe-gpu`
//!   (Cpu and Wgpu backends), run without the GIL, with progress and cancel;
//! * `analytical`: the rocking crate's single-system solvers, time histories as arrays;
//! * `reference`: the same ensemble runs built in Rust alone, for the test suite.

mod analytical;
mod ensembles;
mod reference;
mod session;

use pyo3::prelude::*;

pyo3::create_exception!(
    _seisfe,
    SeisfeError,
    pyo3::exceptions::PyRuntimeError,
    "A seisfe command or run failed; the message names the command (or system) and the argument."
);

/// The module `seisfe._seisfe`.
#[pymodule]
fn _seisfe(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("SeisfeError", m.py().get_type::<SeisfeError>())?;
    m.add_class::<session::Session>()?;
    m.add_function(wrap_pyfunction!(session::commands, m)?)?;
    ensembles::register(m)?;
    analytical::register(m)?;
    reference::register(m)?;
    Ok(())
}
