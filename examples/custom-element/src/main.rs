//! The seisfe command line with this crate's `GroundSpring` element and `CubicSpring`
//! material registered: `cargo run -p seisfe-example-custom-element -- run
//! examples/custom-element/model.tcl`.

use std::process::ExitCode;

fn main() -> ExitCode {
    seisfe_cli::main_with(seisfe_example_custom_element::registry())
}
