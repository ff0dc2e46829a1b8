//! Errors of the front end: the registry's [`seisfe_registry::Error`] (every bad input
//! names the command and the problem), known here as [`CliError`].

pub use seisfe_registry::error::{Error as CliError, ErrorContext as Context};
