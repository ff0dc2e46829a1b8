//! The `seisfe` command line (see the crate documentation): [`seisfe_cli::main_with`] the
//! built-in registry.

use std::process::ExitCode;

fn main() -> ExitCode {
    seisfe_cli::main_with(seisfe_registry::Registry::builtin())
}
