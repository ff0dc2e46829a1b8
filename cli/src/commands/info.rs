//! Commands that report on the model or the run rather than change it: `getPID`, `getNP`,
//! `getNodeTags`, `getEleTags`, `initialize`, and the window recorders (`recorder plot`,
//! `recorder display`), which have no window here.

use crate::args::Args;
use crate::error::CliError;
use crate::session::{Reply, Session};

/// Tcl procedures that must run in the caller's scope: `pset name value` is OpenSees's
/// parameter-aware `set`; without parameters (not supported) it is exactly `set`.
pub const TCL_PROCS: &str = "proc ::pset {name value} { uplevel 1 [list set $name $value] }\n";

/// `getPID`: the rank of this process, 0 (one process, as OpenSees run sequentially).
/// `getNP`: the number of processes, 1.
pub fn process(_s: &mut Session, a: &mut Args, name: &str) -> Result<Reply, CliError> {
    a.finish()?;
    Ok(Reply::Value(if name == "getNP" { "1" } else { "0" }.into()))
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
