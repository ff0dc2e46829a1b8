//! The compatibility table (Markdown) of a command table and a registry: what the README
//! shows, generated from the same entries the front ends dispatch through.

use crate::commands::CommandTable;
use crate::table::{Entry, Registry};
use std::fmt::Write;

fn row(out: &mut String, name: &str, usage: &str, not_yet: &str) {
    let _ = writeln!(out, "| `{name}` | {usage} | {not_yet} |");
}

fn component_table<F>(out: &mut String, command: &str, entries: &[Entry<F>]) {
    let _ = writeln!(
        out,
        "\n| `{command}` type | Arguments after `{command} TYPE tag` | Not yet |"
    );
    out.push_str("|---|---|---|\n");
    for e in entries {
        row(out, e.name, e.usage, e.not_yet);
    }
}

/// One table of the commands, then one each of the elements, uniaxial materials and
/// sections (one row per entry, in registration order).
pub fn compatibility_markdown<S, R>(commands: &CommandTable<S, R>, registry: &Registry) -> String {
    let mut out = String::from("| Command | Supported | Not yet |\n|---|---|---|\n");
    for c in commands.commands() {
        row(&mut out, c.name, c.usage, c.not_yet);
    }
    component_table(&mut out, "element", registry.elements());
    component_table(&mut out, "uniaxialMaterial", registry.materials());
    component_table(&mut out, "section", registry.sections());
    out
}
