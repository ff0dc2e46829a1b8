//! The command table: every OpenSees command a front end provides, by name, with its
//! handler and documentation. The one list: a front end registers its Tcl procedures from
//! it and dispatches through it.

use crate::args::Args;
use crate::error::Error;

/// Carries out one command on the session `S`, giving the front end's reply `R`.
pub type Handler<S, R> = fn(&mut S, &mut Args) -> Result<R, Error>;

/// One command.
pub struct Command<S, R> {
    /// The OpenSees name (`node`, `element`, `analyze`, ...).
    pub name: &'static str,
    /// The supported forms and options, OpenSees's syntax (Markdown).
    pub usage: &'static str,
    /// Forms and options of the OpenSees command that are refused (empty: none known).
    pub not_yet: &'static str,
    /// Whether the command takes a block (`pattern Plain ... { load ... }`).
    pub block: bool,
    /// The handler.
    pub run: Handler<S, R>,
}

/// The commands of a front end.
pub struct CommandTable<S: 'static, R: 'static> {
    commands: &'static [Command<S, R>],
}

impl<S, R> CommandTable<S, R> {
    /// The table of `commands`.
    pub const fn new(commands: &'static [Command<S, R>]) -> Self {
        Self { commands }
    }

    /// The command named `name`.
    pub fn get(&self, name: &str) -> Option<&'static Command<S, R>> {
        self.commands.iter().find(|c| c.name == name)
    }

    /// Every command, in the table's order.
    pub fn commands(&self) -> &'static [Command<S, R>] {
        self.commands
    }
}
