//! The Tcl front end: a real Tcl 8.6 interpreter (the system library, through the binding
//! in [`crate::tcl`]) in which every OpenSees command is a Tcl procedure forwarding its words to the
//! [`Session`]. Tcl itself provides `set`, `expr`, `proc`, `foreach`, `source`, `puts`, ...

use crate::commands::table::COMMANDS;
use crate::error::CliError;
use crate::session::{Reply, RunMode, Session};
use crate::tcl::{Interp, TclResult};
use std::cell::RefCell;
use std::path::Path;
use std::rc::Rc;

/// How a script ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Ending {
    /// It ran to the end (or called `exit 0`).
    Completed,
    /// It called `exit code` with a non-zero code.
    Exit(i32),
    /// A command failed: the message and the script line.
    Error {
        /// One-line message.
        message: String,
        /// Line in the script (of the top-level command that failed), when known.
        line: Option<usize>,
    },
}

/// What a run produced.
pub struct Outcome {
    /// How it ended.
    pub ending: Ending,
    /// The session with the model and the counters.
    pub session: Session,
}

/// Tcl glue: `::seisfe::reply` turns the native reply into a result, an error, or the
/// evaluation of a block in the caller's scope; `exit` unwinds instead of killing the
/// process, so recorders are closed and the summary printed.
const GLUE: &str = r#"
namespace eval ::seisfe {}
proc ::seisfe::reply {r} {
    switch -- [lindex $r 0] {
        ok { return [lindex $r 1] }
        body {
            uplevel 2 [lindex $r 1]
            set e [::seisfe::native [list __endbody]]
            if {[lindex $e 0] eq "err"} { return -code error -errorcode SEISFE [lindex $e 1] }
            return ""
        }
        default { return -code error -errorcode SEISFE [lindex $r 1] }
    }
}
rename exit ::seisfe::tcl_exit
proc exit {{code 0}} { return -code error -errorcode [list SEISFE_EXIT $code] "exit $code" }
"#;

/// `cmd words` through the session.
fn dispatch(session: &RefCell<Session>, cmd: &str, words: Vec<String>) -> Result<Reply, CliError> {
    match session.try_borrow_mut() {
        Ok(mut session) => session.dispatch(cmd, words),
        Err(_) => Err(CliError::input(cmd, "re-entrant call")),
    }
}

/// Registers the OpenSees commands. A command without a body is a Tcl object command of
/// its own (its value the result, its error a Tcl error: one call per use, which keeps an
/// `analyze 1` loop as fast as one `analyze N`); a command with a body (`pattern`,
/// `section Fiber`, ...) is a proc that evaluates the body in the caller's scope through
/// `::seisfe::reply`.
fn register(interp: &Interp, session: Rc<RefCell<Session>>) -> Result<(), String> {
    let native = session.clone();
    interp.create_command("::seisfe::native", move |words| {
        let mut words = words.into_iter();
        let cmd = words.next().unwrap_or_default();
        Ok(TclResult::List(
            match dispatch(&native, &cmd, words.collect()) {
                Ok(Reply::Value(v)) => vec!["ok".into(), v],
                Ok(Reply::Body(b)) => vec!["body".into(), b],
                Err(e) => vec!["err".into(), e.to_string()],
            },
        ))
    })?;
    interp.eval(GLUE)?;
    interp.eval(crate::commands::info::TCL_PROCS)?;
    for c in COMMANDS.commands() {
        let name = c.name;
        if c.block {
            interp.eval(&format!(
                "proc ::{name} args {{ ::seisfe::reply [::seisfe::native {name} {{*}}$args] }}"
            ))?;
        } else {
            let session = session.clone();
            interp.create_command(&format!("::{name}"), move |words| {
                match dispatch(&session, name, words) {
                    Ok(Reply::Value(v)) => Ok(TclResult::Value(v)),
                    Ok(Reply::Body(_)) => Err(format!(
                        "{name}: internal error: a body from a command registered without one"
                    )),
                    Err(e) => Err(e.to_string()),
                }
            })?;
        }
    }
    interp.eval(crate::commands::info::TCL_WRAPPERS)?;
    Ok(())
}

/// Runs the script in the script's folder and keeps how it ended in `::seisfe::*`.
const DRIVER: &str = r#"
cd $::seisfe::dir
set ::seisfe::rc [catch {source $::seisfe::script} ::seisfe::msg]
set ::seisfe::info [expr {[info exists ::errorInfo] ? $::errorInfo : {}}]
set ::seisfe::code [expr {[info exists ::errorCode] ? $::errorCode : {}}]
"#;

/// The script line of the failing top-level command, from Tcl's `errorInfo`.
fn error_line(info: &str) -> Option<usize> {
    let at = info.rfind(" line ")?;
    let digits: String = info[at + 6..]
        .chars()
        .take_while(char::is_ascii_digit)
        .collect();
    digits.parse().ok()
}

/// Runs the OpenSees script at `path` (the working directory becomes the script's folder,
/// so data files are found as OpenSees finds them when run there).
pub fn run_script(path: &Path, mode: RunMode) -> Result<Outcome, String> {
    run_script_with(path, mode, &[], None)
}

/// [`run_script`] with the global Tcl variables `vars` (name, value) set before the script
/// runs (the case variables of `seisfe ensemble`: `record`, `scale`, ...), writing
/// checkpoints or resuming from one when `checkpoint` says so ([`crate::checkpoint`]).
pub fn run_script_with(
    path: &Path,
    mode: RunMode,
    vars: &[(String, String)],
    checkpoint: Option<crate::checkpoint::Checkpointing>,
) -> Result<Outcome, String> {
    let script = path
        .canonicalize()
        .map_err(|e| format!("cannot open '{}': {e}", path.display()))?;
    let dir = script.parent().map(Path::to_path_buf).unwrap_or_default();
    let interp = Interp::new().map_err(|e| format!("cannot start Tcl: {e}"))?;
    let mut session = Session::new(mode.clone());
    session.checkpoint = checkpoint;
    let session = Rc::new(RefCell::new(session));
    register(&interp, session.clone())?;
    // the paths travel as variable values, never through Tcl's parser, so any character
    // (spaces, braces, brackets, `$`) is safe
    interp.set_var("::seisfe::dir", &dir.display().to_string())?;
    interp.set_var("::seisfe::script", &script.display().to_string())?;
    for (name, value) in vars {
        interp.set_var(name, value)?;
    }
    interp
        .eval(DRIVER)
        .map_err(|e| format!("Tcl driver failed: {e}"))?;
    let get = |v: &str| -> String { interp.get_var(v).unwrap_or_default() };
    let rc = get("::seisfe::rc");
    let ending = if rc == "0" {
        Ending::Completed
    } else {
        let code = get("::seisfe::code");
        let message = get("::seisfe::msg");
        match code.strip_prefix("SEISFE_EXIT ") {
            Some(c) => match c.trim().parse::<i32>() {
                Ok(0) => Ending::Completed,
                Ok(n) => Ending::Exit(n),
                Err(_) => Ending::Exit(1),
            },
            None => Ending::Error {
                message: message.lines().next().unwrap_or("").to_string(),
                line: error_line(&get("::seisfe::info")),
            },
        }
    };
    let session = std::mem::replace(&mut *session.borrow_mut(), Session::new(mode));
    Ok(Outcome { ending, session })
}
