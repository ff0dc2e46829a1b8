//! The state an OpenSees script builds up (model, materials, series, patterns, recorders,
//! analysis strategy) and the dispatch of every command to its handler.

use crate::args::Args;
use crate::commands::table::COMMANDS;
use crate::commands::{analysis, element, load, material, recorder};
use crate::error::CliError;
use crate::failure::FailureReport;
use crate::provenance::Provenance;
use crate::recording::Recording;
use seisfe::kernel::{Domain, NodalLoad, Section, TimeSeries, UniaxialMaterial};
use seisfe_registry::Registry;
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::sync::Arc;

/// The internal command that closes a block (`pattern ... { }`, `section Fiber ... { }`)
/// after the front end has run its commands.
pub const END_BODY: &str = "__endbody";

/// What a command gives back to Tcl.
#[derive(Clone, Debug, PartialEq)]
pub enum Reply {
    /// The command's result (may be empty).
    Value(String),
    /// The command opened a block (`pattern ... { body }`): Tcl evaluates `body` in the
    /// caller's scope and then calls `__endbody`.
    Body(String),
}

impl Reply {
    /// The empty result.
    pub fn empty() -> Self {
        Reply::Value(String::new())
    }
}

/// A `pattern Plain` being filled by `load` commands.
#[derive(Debug)]
pub struct PendingPattern {
    /// Pattern tag.
    pub tag: u32,
    /// Its load factor series.
    pub series: Box<dyn TimeSeries>,
    /// Loads so far.
    pub loads: Vec<NodalLoad>,
    /// Loads given with `-const` (factor 1 whatever the series).
    pub constant_loads: Vec<NodalLoad>,
}

/// Counters for the end-of-run summary.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunStats {
    /// `analyze` calls.
    pub analyze_calls: usize,
    /// Committed steps.
    pub steps: usize,
    /// Newton iterations over all steps.
    pub iterations: usize,
    /// `analyze` calls that failed.
    pub failed_calls: usize,
    /// Whether the last `analyze` call failed.
    pub last_failed: bool,
    /// The last step that failed, with every attempt at it.
    pub failure: Option<FailureReport>,
}

/// How the script is run.
#[derive(Clone, Debug)]
pub struct RunMode {
    /// Folder that relative recorder paths are resolved against.
    pub out_dir: PathBuf,
    /// Build only: `analyze` does nothing and returns 0.
    pub check_only: bool,
    /// Print progress of `analyze` to stderr.
    pub progress: bool,
    /// Record the commands carried out (`seisfe convert`).
    pub record: bool,
    /// The elements, materials and sections scripts may name.
    pub registry: Arc<Registry>,
}

/// Whether this process has not said `message` yet (notes and warnings of every session).
fn first_in_process(message: &str) -> bool {
    static SAID: std::sync::Mutex<BTreeSet<String>> = std::sync::Mutex::new(BTreeSet::new());
    SAID.lock()
        .map(|mut said| said.insert(message.to_string()))
        .unwrap_or(true)
}

/// Everything an OpenSees script defines.
pub struct Session {
    /// How the script is run.
    pub mode: RunMode,
    /// The model (`model basic ...` creates it).
    pub domain: Option<Domain>,
    /// `uniaxialMaterial` prototypes by tag.
    pub materials: BTreeMap<u32, Box<dyn UniaxialMaterial>>,
    /// Material tags some element or section used.
    pub used_materials: BTreeSet<u32>,
    /// `section` prototypes by tag.
    pub sections: BTreeMap<u32, Box<dyn Section>>,
    /// Section tags some element used.
    pub used_sections: BTreeSet<u32>,
    /// `geomTransf` definitions by tag.
    pub transfs: BTreeMap<u32, element::Transf>,
    /// `beamIntegration` definitions by tag.
    pub integrations: BTreeMap<u32, element::Integration>,
    /// `timeSeries` by tag.
    pub series: BTreeMap<u32, Box<dyn TimeSeries>>,
    /// The open `pattern Plain`.
    pub pending: Option<PendingPattern>,
    /// The tag of the open `pattern MultipleSupport`.
    pub multiple_support: Option<u32>,
    /// `groundMotion` definitions by tag.
    pub ground_motions: BTreeMap<u32, load::GroundMotion>,
    /// The fiber section being filled by `patch`, `layer`, `fiber`.
    pub pending_section: Option<material::PendingFiberSection>,
    /// Recorders.
    pub recorders: Vec<recorder::OsRecorder>,
    /// Analysis strategy and the analysis object.
    pub strategy: analysis::Strategy,
    /// Summary counters.
    pub stats: RunStats,
    /// The commands carried out, when recording (`seisfe convert`).
    pub recording: Option<Recording>,
    /// Checkpoints written or resumed from (`seisfe run --checkpoint` / `--resume`).
    pub checkpoint: Option<crate::checkpoint::Checkpointing>,
    /// The materials and sections each element and section was built from.
    pub provenance: Provenance,
    /// `nodeReaction` returns the reactions with inertia and damping (`reactions -dynamic`).
    pub reactions_dynamic: bool,
    notes: BTreeSet<String>,
}

impl Session {
    /// An empty session.
    pub fn new(mode: RunMode) -> Self {
        Self {
            recording: mode.record.then(Recording::new),
            mode,
            domain: None,
            materials: BTreeMap::new(),
            used_materials: BTreeSet::new(),
            sections: BTreeMap::new(),
            used_sections: BTreeSet::new(),
            transfs: BTreeMap::new(),
            integrations: BTreeMap::new(),
            series: BTreeMap::new(),
            pending: None,
            multiple_support: None,
            ground_motions: BTreeMap::new(),
            pending_section: None,
            recorders: Vec::new(),
            strategy: analysis::Strategy::default(),
            stats: RunStats::default(),
            checkpoint: None,
            provenance: Provenance::default(),
            reactions_dynamic: false,
            notes: BTreeSet::new(),
        }
    }

    /// Says `message` once on stderr (mappings of OpenSees names to seisfe objects): once
    /// per session and once per process (the cases of `seisfe ensemble` share one stderr).
    pub fn note(&mut self, message: String) {
        if self.notes.insert(message.clone()) && first_in_process(&message) {
            eprintln!("note: {message}");
        }
    }

    /// Says `message` once on stderr as a warning (an OpenSees feature accepted without
    /// effect here), once per session and once per process.
    pub fn warn_once(&mut self, message: String) {
        if self.notes.insert(message.clone()) && first_in_process(&message) {
            eprintln!("warning: {message}");
        }
    }

    /// The model, or the error that there is none yet.
    pub fn domain(&mut self, command: &str) -> Result<&mut Domain, CliError> {
        self.domain.as_mut().ok_or_else(|| {
            CliError::input(
                command,
                "no model defined yet (start the script with 'model basic -ndm N -ndf M')",
            )
        })
    }

    /// Clears everything (`wipe`), closing the recorders first.
    pub fn wipe(&mut self) -> Result<(), CliError> {
        self.close_recorders()?;
        let mode = self.mode.clone();
        let notes = std::mem::take(&mut self.notes);
        let recording = self.recording.take();
        let checkpoint = self.checkpoint.take();
        *self = Session::new(mode);
        self.notes = notes;
        self.recording = recording;
        self.checkpoint = checkpoint;
        Ok(())
    }

    /// Writes the recorders that keep their output to the end (envelopes) and drops them.
    pub fn close_recorders(&mut self) -> Result<(), CliError> {
        // fast-forwarding to a checkpoint, the files already hold what the closed
        // recorders wrote
        let keep = self
            .checkpoint
            .as_ref()
            .is_some_and(|c| c.fast_forwarding());
        for r in self.recorders.drain(..) {
            if !keep {
                r.close()?;
            }
        }
        Ok(())
    }

    /// Adds the open `pattern Plain` to the model.
    pub fn flush_pattern(&mut self) -> Result<(), CliError> {
        if let Some(p) = self.pending.take() {
            let domain = self.domain("pattern")?;
            domain
                .add_pattern(seisfe::kernel::LoadPattern::Plain {
                    tag: p.tag,
                    series: p.series,
                    loads: p.loads,
                    constant: None,
                })
                .map_err(|source| CliError::Model {
                    command: format!("pattern Plain {}", p.tag),
                    source,
                })?;
            if !p.constant_loads.is_empty() {
                domain
                    .add_constant_loads(p.tag, p.constant_loads)
                    .map_err(|source| CliError::Model {
                        command: format!("pattern Plain {}", p.tag),
                        source,
                    })?;
            }
        }
        Ok(())
    }

    /// Runs one OpenSees command of [`COMMANDS`] (and records it when recording);
    /// [`END_BODY`] closes the open block.
    pub fn dispatch(&mut self, name: &str, words: Vec<String>) -> Result<Reply, CliError> {
        if self.checkpoint.is_some() {
            return crate::checkpoint::dispatch(self, name, words);
        }
        self.dispatch_plain(name, words)
    }

    /// [`Session::dispatch`] without checkpoints.
    pub(crate) fn dispatch_plain(
        &mut self,
        name: &str,
        words: Vec<String>,
    ) -> Result<Reply, CliError> {
        let Some(_) = self.recording else {
            return self.run_command(name, words);
        };
        let reply = self.run_command(name, words.clone());
        if let (Ok(r), Some(rec)) = (&reply, self.recording.as_mut()) {
            rec.record(name, words, matches!(r, Reply::Body(_)));
        }
        reply
    }

    fn run_command(&mut self, name: &str, words: Vec<String>) -> Result<Reply, CliError> {
        if name == END_BODY {
            return self.end_body();
        }
        let command = COMMANDS
            .get(name)
            .ok_or_else(|| CliError::input(name, "unknown OpenSees command"))?;
        (command.run)(self, &mut Args::new(command.name, words))
    }

    fn end_body(&mut self) -> Result<Reply, CliError> {
        if self.pending_section.is_some() {
            material::finish_fiber_section(self)?;
        } else if self.multiple_support.take().is_none() {
            self.flush_pattern()?;
        }
        Ok(Reply::empty())
    }
}
