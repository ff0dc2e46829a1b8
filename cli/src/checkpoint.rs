//! `seisfe run SCRIPT --checkpoint FILE --checkpoint-every N` and `--resume FILE`.
//!
//! A run with `--checkpoint` writes, every `N` committed steps, a snapshot
//! ([`seisfe::kernel::snapshot`]) of the model's and the analysis's state, the recorders'
//! file lengths and envelopes, and the replies of every command whose reply depends on
//! the analysis (`analyze`, `eigen`, `getTime`, `nodeDisp`, ...: [`REPLAYED`]) so far.
//!
//! A run with `--resume` runs the script again. Until the snapshot's step it
//! *fast-forwards*: the model is built as usual, but each replayed command gives the
//! reply logged in the snapshot without doing its work (a Tcl loop of `analyze 1` with
//! fallback logic takes the same path), recorder files are opened without truncating them,
//! and nothing is recorded. At the `analyze` call that was in progress when the snapshot was
//! written, the state is restored, the recorder files are cut to their length at the
//! snapshot, and the call goes on with its remaining steps: the final files equal those of
//! a run that never stopped, byte for byte. A script that takes another path than the
//! logged one, a model whose fingerprint differs, or a script that ends before the
//! snapshot's step is refused with an error that says so.

use crate::commands::recorder::RecorderState;
use crate::error::CliError;
use crate::session::{Reply, RunStats, Session};
use seisfe::kernel::analysis::AnalysisState;
use seisfe::kernel::snapshot::{self, Fingerprint, Header};
use seisfe::kernel::DomainState;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::time::Instant;

/// Commands whose reply depends on the analysis: logged in every snapshot, answered from
/// the log while fast-forwarding (`record` and `print` write the current state: skipped;
/// `modalDamping` needs the modes of `eigen`: the modal damping is restored with the
/// domain).
pub const REPLAYED: &[&str] = &[
    "analyze",
    "eigen",
    "modalDamping",
    "getTime",
    "testIter",
    "testNorm",
    "nodeDisp",
    "nodeVel",
    "nodeAccel",
    "nodeReaction",
    "nodeEigenvector",
    "eleResponse",
    "reactions",
    "record",
    "print",
];

/// One replayed command and its reply (`Err` with the message of a failed command).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Logged {
    /// Command name.
    pub name: String,
    /// Its words.
    pub words: Vec<String>,
    /// Its reply.
    pub reply: Result<String, String>,
}

/// What the front end adds to the kernel's state in a snapshot.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CliSnapshot {
    /// The model.
    pub domain: DomainState,
    /// The analysis.
    pub analysis: AnalysisState,
    /// Replies of the replayed commands before the `analyze` call in progress.
    pub log: Vec<Logged>,
    /// Words of the `analyze` call in progress.
    pub call: Vec<String>,
    /// Steps of that call already committed.
    pub call_steps: usize,
    /// The run's counters.
    pub stats: RunStats,
    /// Iterations and norm of the last step (`testIter`, `testNorm`).
    pub last_step: (usize, f64),
    /// Eigenvalues and mode shapes of the last `eigen`.
    pub modes: (Vec<f64>, Vec<Vec<f64>>),
    /// Every recorder's file and state.
    pub recorders: Vec<RecorderState>,
}

/// Size and write time of the snapshots a run wrote.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WriteStats {
    /// Snapshots written.
    pub count: usize,
    /// Size of the last one, bytes.
    pub bytes: usize,
    /// Total time spent encoding and writing them, seconds.
    pub seconds: f64,
}

/// Fast-forwarding to a snapshot.
#[derive(Debug)]
struct Resume {
    header: Header,
    snapshot: Box<CliSnapshot>,
    /// Log entries replayed so far.
    cursor: usize,
}

/// The checkpoint state of a session.
#[derive(Debug, Default)]
pub struct Checkpointing {
    /// `--checkpoint FILE --checkpoint-every N`.
    write: Option<(PathBuf, usize)>,
    /// `--resume FILE`, until the snapshot is restored.
    resume: Option<Resume>,
    /// The replayed commands run so far.
    log: Vec<Logged>,
    /// Words of the `analyze` call in progress.
    call: Vec<String>,
    /// Snapshots written.
    pub written: WriteStats,
}

fn error(message: impl Into<String>) -> CliError {
    CliError::input("checkpoint", message)
}

impl Checkpointing {
    /// Writes a snapshot to `path` every `every` committed steps.
    pub fn writing(path: PathBuf, every: usize) -> Result<Self, CliError> {
        if every == 0 {
            return Err(error("--checkpoint-every must be at least 1"));
        }
        Ok(Self {
            write: Some((path, every)),
            ..Self::default()
        })
    }

    /// Resumes from the snapshot at `path` (and writes new ones as `self` says).
    pub fn resume_from(mut self, path: &std::path::Path) -> Result<Self, CliError> {
        let bytes = snapshot::read(path).map_err(|e| error(e.to_string()))?;
        let (header, snapshot): (Header, CliSnapshot) =
            snapshot::decode_any(&bytes).map_err(|e| error(format!("{}: {e}", path.display())))?;
        self.resume = Some(Resume {
            header,
            snapshot: Box::new(snapshot),
            cursor: 0,
        });
        Ok(self)
    }

    /// Whether the run is still fast-forwarding to its snapshot.
    pub fn fast_forwarding(&self) -> bool {
        self.resume.is_some()
    }

    /// The error for a run that ended before reaching its snapshot.
    pub fn unfinished(&self) -> Option<String> {
        self.resume.as_ref().map(|r| {
            format!(
                "the script ended after {} of the {} logged commands, before the checkpoint's \
                 step {}: it does not follow the run that wrote the checkpoint",
                r.cursor,
                r.snapshot.log.len(),
                r.snapshot.stats.steps
            )
        })
    }
}

/// The fingerprint of the session's model: the domain's and every material and section
/// prototype's tag and type.
fn fingerprint(s: &mut Session) -> Result<u64, CliError> {
    let mut h = Fingerprint::default();
    h.u64(s.domain("checkpoint")?.fingerprint());
    for (tag, m) in &s.materials {
        h.u64(u64::from(*tag)).str(m.type_name());
    }
    for (tag, sec) in &s.sections {
        h.u64(u64::from(*tag)).str(sec.type_name());
    }
    Ok(h.finish())
}

fn quoted(name: &str, words: &[String]) -> String {
    std::iter::once(name.to_string())
        .chain(words.iter().cloned())
        .collect::<Vec<_>>()
        .join(" ")
}

/// [`Session::dispatch`] when checkpointing or resuming: logs the replayed commands, and
/// answers them from the snapshot while fast-forwarding.
pub fn dispatch(s: &mut Session, name: &str, words: Vec<String>) -> Result<Reply, CliError> {
    if !REPLAYED.contains(&name) {
        return s.dispatch_plain(name, words);
    }
    let ck = s.checkpoint.as_mut().expect("checkpointing");
    if let Some(r) = ck.resume.as_mut() {
        match r.snapshot.log.get(r.cursor) {
            Some(entry) => {
                if entry.name != name || entry.words != words {
                    return Err(error(format!(
                        "the script does not follow the run that wrote the checkpoint (another \
                         script or model?): its replayed command {} is `{}`, the checkpoint \
                         logged `{}`",
                        r.cursor + 1,
                        quoted(name, &words),
                        quoted(&entry.name, &entry.words)
                    )));
                }
                r.cursor += 1;
                let entry = entry.clone();
                ck.log.push(entry.clone());
                return entry
                    .reply
                    .map(Reply::Value)
                    .map_err(|m| CliError::input(name, m));
            }
            None if name != "analyze" || words != r.snapshot.call => {
                return Err(error(format!(
                    "the script does not follow the run that wrote the checkpoint (another \
                     script or model?): after the {} logged commands it runs `{}`, the \
                     checkpoint was written during `{}`",
                    r.snapshot.log.len(),
                    quoted(name, &words),
                    quoted("analyze", &r.snapshot.call)
                )));
            }
            // the call in progress: it restores the snapshot (see `resume_call`)
            None => {}
        }
    }
    let ck = s.checkpoint.as_mut().expect("checkpointing");
    if name == "analyze" {
        ck.call.clone_from(&words);
    }
    let reply = s.dispatch_plain(name, words.clone());
    let ck = s.checkpoint.as_mut().expect("checkpointing");
    ck.log.push(Logged {
        name: name.into(),
        words,
        reply: match &reply {
            Ok(Reply::Value(v)) => Ok(v.clone()),
            Ok(Reply::Body(_)) => Ok(String::new()),
            Err(e) => Err(e.to_string()),
        },
    });
    reply
}

/// At the start of the `analyze` call in progress when the snapshot was written: restores
/// the snapshot and returns the steps of the call already done (0 otherwise).
pub fn resume_call(s: &mut Session) -> Result<usize, CliError> {
    let Some(r) = s.checkpoint.as_mut().and_then(|c| c.resume.take()) else {
        return Ok(0);
    };
    let model = fingerprint(s)?;
    snapshot::check_model(&r.header, model).map_err(|e| error(e.to_string()))?;
    let snap = *r.snapshot;
    let restore = |e: snapshot::StateError| error(format!("cannot restore: {e}"));
    let d = s.domain.as_mut().expect("fingerprinted");
    d.restore_state(&snap.domain).map_err(restore)?;
    let (Some(an), Some(d)) = (s.strategy.analysis_mut(), s.domain.as_ref()) else {
        return Err(error("no analysis to restore"));
    };
    an.restore_state(d, &snap.analysis).map_err(restore)?;
    if s.recorders.len() != snap.recorders.len() {
        return Err(error(format!(
            "the script defines {} recorders before the checkpoint's step, the checkpoint {}",
            s.recorders.len(),
            snap.recorders.len()
        )));
    }
    for (rec, st) in s.recorders.iter_mut().zip(&snap.recorders) {
        rec.restore_checkpoint(st)?;
    }
    s.stats = snap.stats;
    s.strategy.set_last_step(snap.last_step);
    (s.strategy.eigenvalues, s.strategy.eigenvectors) = snap.modes;
    Ok(snap.call_steps)
}

/// After a committed step of the `analyze` call (`call_steps` of its steps done): writes a
/// snapshot when the run's step count is a multiple of `--checkpoint-every`.
pub fn after_step(s: &mut Session, call_steps: usize) -> Result<(), CliError> {
    let Some((path, every)) = s.checkpoint.as_ref().and_then(|c| c.write.clone()) else {
        return Ok(());
    };
    if !s.stats.steps.is_multiple_of(every) {
        return Ok(());
    }
    let start = Instant::now();
    let model = fingerprint(s)?;
    let state = |e: snapshot::StateError| error(e.to_string());
    let domain = s
        .domain
        .as_ref()
        .expect("analysed")
        .save_state()
        .map_err(state)?;
    let analysis = s
        .strategy
        .analysis_mut()
        .ok_or_else(|| error("no analysis"))?
        .save_state()
        .map_err(state)?;
    let recorders = s
        .recorders
        .iter_mut()
        .map(|r| r.checkpoint_state())
        .collect::<Result<_, _>>()?;
    let ck = s.checkpoint.as_ref().expect("checkpointing");
    let body = CliSnapshot {
        domain,
        analysis,
        log: ck.log.clone(),
        call: ck.call.clone(),
        call_steps,
        stats: s.stats.clone(),
        last_step: s.strategy.last_step(),
        modes: (
            s.strategy.eigenvalues.clone(),
            s.strategy.eigenvectors.clone(),
        ),
        recorders,
    };
    let bytes = snapshot::encode(model, &body).map_err(|e| error(e.to_string()))?;
    snapshot::write_atomic(&path, &bytes).map_err(|e| error(e.to_string()))?;
    let w = &mut s.checkpoint.as_mut().expect("checkpointing").written;
    w.count += 1;
    w.bytes = bytes.len();
    w.seconds += start.elapsed().as_secs_f64();
    Ok(())
}
