//! Commands that report on the model or the run rather than change it: `getNodeTags`,
//! `getEleTags`, `initialize`, the window recorders (`recorder plot`, `recorder display`),
//! which have no window here, and OpenSeesMP's process commands (`getPID`, `getNP`,
//! `barrier`, `send`, `recv`, `Bcast`) over [`crate::parallel`].

use crate::args::Args;
use crate::error::CliError;
use crate::parallel::{self, Source};
use crate::session::{Reply, Session};

/// Tcl procedures that must run in the caller's scope: `pset name value` is OpenSees's
/// parameter-aware `set`; without parameters (not supported) it is exactly `set`.
pub const TCL_PROCS: &str = "proc ::pset {name value} { uplevel 1 [list set $name $value] }\n";

/// Tcl wrappers installed after the command procedures: `recv ... varName` sets `varName`
/// in the caller's scope to what the native `recv` (without the variable) returns.
pub const TCL_WRAPPERS: &str = r#"
rename ::recv ::seisfe::recv
proc ::recv args {
    if {[llength $args] < 1} { return -code error -errorcode SEISFE "recv: missing varName (usage: recv <-pid pid/ANY> varName)" }
    set value [::seisfe::recv {*}[lrange $args 0 end-1]]
    uplevel 1 [list set [lindex $args end] $value]
}
"#;

/// `getPID`: the rank of this process (0 without MPI). `getNP`: the number of processes
/// (1 without MPI).
pub fn process(_s: &mut Session, a: &mut Args, name: &str) -> Result<Reply, CliError> {
    a.finish()?;
    let n = if name == "getNP" {
        parallel::size()
    } else {
        parallel::rank()
    };
    Ok(Reply::Value(n.to_string()))
}

/// `barrier`: waits for every process (`MPI_Barrier`).
pub fn barrier(_s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    parallel::barrier();
    Ok(Reply::empty())
}

/// The `-pid pid` of `send`: a rank number.
fn pid(a: &mut Args) -> Result<usize, CliError> {
    let word = a.word("pid")?;
    word.parse()
        .map_err(|_| a.error(format!("pid must be a process number, got '{word}'")))
}

/// `send -pid pid data`: `data` to process `pid`; `send data` (process 0 only): `data` to
/// every other process, each receiving it with `recv varName` (OpenSeesMP's broadcast).
pub fn send(_s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    if a.peek() == Some("-pid") && a.remaining() > 1 {
        a.word("-pid")?;
        let to = pid(a)?;
        let data = a.word("data")?;
        a.finish()?;
        parallel::send(to, &data).map_err(|e| a.error(e))?;
    } else {
        let data = a.word("data")?;
        a.finish()?;
        if parallel::rank() != 0 {
            return Err(a.error(
                "only process 0 can broadcast (send data without -pid); use send -pid pid data",
            ));
        }
        parallel::broadcast(&data);
    }
    Ok(Reply::empty())
}

/// `recv -pid pid/ANY varName`: the next message of `send -pid` from `pid` (or any
/// process); `recv varName` (not on process 0): process 0's broadcast. The Tcl wrapper of
/// [`TCL_WRAPPERS`] sets `varName`; the command itself returns the message.
pub fn recv(_s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    if a.is_empty() {
        if parallel::rank() == 0 {
            return Err(a.error(
                "process 0 cannot receive a broadcast (it sends them); use recv -pid pid varName",
            ));
        }
        return Ok(Reply::Value(parallel::broadcast("")));
    }
    let option = a.word("-pid")?;
    if option != "-pid" {
        return Err(a.unknown_option(&option));
    }
    let from = match a.peek() {
        Some("ANY" | "ANY_SOURCE" | "MPI_ANY_SOURCE") => {
            a.word("pid")?;
            Source::Any
        }
        _ => Source::Rank(pid(a)?),
    };
    a.finish()?;
    let message = parallel::recv(from).map_err(|e| a.error(e))?;
    Ok(Reply::Value(message))
}

/// `Bcast value`: process 0's `value` on every process (a collective: every process calls
/// it; the value given on the others is replaced by process 0's), `value` itself without MPI.
pub fn bcast(_s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let value = a.word("value")?;
    a.finish()?;
    Ok(Reply::Value(parallel::broadcast(&value)))
}

fn tag_list(tags: impl Iterator<Item = u32>) -> Reply {
    let mut t: Vec<u32> = tags.collect();
    t.sort_unstable();
    let words: Vec<String> = t.iter().map(u32::to_string).collect();
    Reply::Value(words.join(" "))
}

/// `getNodeTags`: every node tag, ascending (OpenSees's domain order).
pub fn node_tags(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    let d = s.domain("getNodeTags")?;
    Ok(tag_list(d.nodes().iter().map(|n| n.tag.0)))
}

/// `getEleTags`: every element tag, ascending.
pub fn ele_tags(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    let d = s.domain("getEleTags")?;
    Ok(tag_list(d.element_tags().iter().map(|e| e.0)))
}

/// `initialize`: OpenSees initializes the analysis and the domain, whose commit of the
/// initial state makes every recorder write one line of it (seen on OpenSeesRT: the first
/// line of a `-time` recorder is the state at time 0). seisfe builds the analysis at the
/// first `analyze`, so this closes an open pattern and records the current state.
pub fn initialize(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    s.domain("initialize")?;
    s.flush_pattern()?;
    crate::commands::recorder::record_all(s)?;
    Ok(Reply::empty())
}

/// `recorder plot ...` / `recorder display ...`: OpenSees opens a window; there is none
/// here, so the recorder is accepted with a warning (once) and writes nothing.
pub fn window_recorder(s: &mut Session, kind: &str) -> Reply {
    s.warn_once(format!(
        "recorder {kind}: no window in seisfe, the recorder is accepted and writes nothing"
    ));
    Reply::empty()
}

/// `nodeEigenvector nodeTag mode <dof>`: the node's components of mode `mode` of the last
/// `eigen` (all its DOFs, or one), scaled as OpenSees's solver scales them: mass-normalised
/// (`phi^T M phi = 1`, ARPACK and the band solvers), or with a largest component of
/// magnitude 1 after `eigen -fullGenLapack` (LAPACK's `dggev`). The sign is arbitrary in
/// both programs.
pub fn node_eigenvector(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let node = seisfe::kernel::NodeTag(a.tag("nodeTag")?);
    let mode = a.usize("mode")?;
    let dof = if a.is_empty() {
        None
    } else {
        Some(a.usize("dof")?)
    };
    a.finish()?;
    let shapes = s.strategy.eigenvectors.clone();
    let d = s.domain("nodeEigenvector")?;
    let idx = d
        .node_idx(node, "nodeEigenvector")
        .map_err(|source| CliError::Model {
            command: "nodeEigenvector".into(),
            source,
        })?;
    let shape = mode
        .checked_sub(1)
        .and_then(|m| shapes.get(m))
        .ok_or_else(|| {
            a.error(format!(
                "mode {mode} not computed (the last eigen gave {} modes)",
                shapes.len()
            ))
        })?;
    let (off, ndf) = (d.dof_offset(idx), d.node(idx).ndf);
    let values = &shape[off..off + ndf];
    let words: Vec<String> = match dof {
        Some(k) if k == 0 || k > ndf => {
            return Err(a.error(format!("dof must be in 1..={ndf}, got {k}")))
        }
        Some(k) => vec![format!("{}", values[k - 1])],
        None => values.iter().map(|v| format!("{v}")).collect(),
    };
    Ok(Reply::Value(words.join(" ")))
}
