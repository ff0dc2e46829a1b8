//! The command table: every OpenSees command a front end provides, by name, with its
//! handler and documentation. The one list: a front end registers its Tcl procedures from
//! it and dispatches through it.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::OnceLock;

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
    /// Position of each name in `commands`, built on the first look-up (a script's
    /// `analyze 1` loop looks its command up at every step).
    index: OnceLock<HashMap<&'static str, usize, BuildHasherDefault<NameHasher>>>,
}

/// FNV-1a over the bytes of a command name: names are short, trusted (the table's own) and
/// looked up once per script command, where SipHash's set-up would cost more than the search.
#[derive(Default)]
struct NameHasher(u64);

impl Hasher for NameHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

impl<S, R> CommandTable<S, R> {
    /// The table of `commands`.
    pub const fn new(commands: &'static [Command<S, R>]) -> Self {
        Self {
            commands,
            index: OnceLock::new(),
        }
    }

    /// The command named `name` (the first, should the table name one twice).
    pub fn get(&self, name: &str) -> Option<&'static Command<S, R>> {
        let index = self.index.get_or_init(|| {
            let mut index =
                HashMap::with_capacity_and_hasher(self.commands.len(), Default::default());
            for (k, c) in self.commands.iter().enumerate() {
                index.entry(c.name).or_insert(k);
            }
            index
        });
        index.get(name).map(|&k| &self.commands[k])
    }

    /// Every command, in the table's order.
    pub fn commands(&self) -> &'static [Command<S, R>] {
        self.commands
    }
}
