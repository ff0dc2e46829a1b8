//! The native model file (TOML): [`schema`] parses and writes it; [`run_native`] carries
//! its commands out on the same [`Session`] the Tcl front end drives, so both build the
//! same model; [`convert`] runs a Tcl script and writes the commands it carried out.

pub mod schema;

use crate::commands::table::COMMANDS;
use crate::recording::{Recorded, Recording};
use crate::session::{Reply, RunMode, Session, END_BODY};
use crate::tcl_front::{run_script, Ending, Outcome};
use schema::{CommandWords, NativeCommand};
use seisfe_registry::Registry;
use std::path::Path;
use std::sync::Arc;

/// Whether `path` names a native model file (`.toml`).
pub fn is_native(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
}

fn error_at(message: String, line: usize) -> Ending {
    Ending::Error {
        message,
        line: Some(line),
    }
}

fn replay(session: &mut Session, commands: &[NativeCommand]) -> Ending {
    for c in commands {
        let mut words = c.words.clone();
        let block = COMMANDS.get(&c.name).is_some_and(|e| e.block);
        if c.body.is_some() && !block {
            return error_at(format!("{}: takes no body", c.name), c.line);
        }
        if c.body.is_some() {
            // the block's place: its commands follow
            words.push(String::new());
        }
        let reply = match session.dispatch(&c.name, words) {
            Ok(r) => r,
            Err(e) => return error_at(e.to_string(), c.line),
        };
        match (&c.body, reply) {
            (Some(body), Reply::Body(_)) => {
                let end = replay(session, body);
                if end != Ending::Completed {
                    return end;
                }
                if let Err(e) = session.dispatch(END_BODY, Vec::new()) {
                    return error_at(e.to_string(), c.line);
                }
            }
            (Some(_), _) => return error_at(format!("{}: takes no body", c.name), c.line),
            (None, _) => {}
        }
    }
    Ending::Completed
}

/// Runs the native model file at `path` (relative input files are found from its folder,
/// as for a Tcl script).
pub fn run_native(path: &Path, mode: RunMode) -> Result<Outcome, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot open '{}': {e}", path.display()))?;
    let mut session = Session::new(mode);
    let ending = match schema::parse(&text) {
        Err(e) => error_at(e.to_string(), e.line()),
        Ok(model) => {
            if let Some(dir) = path
                .canonicalize()
                .ok()
                .and_then(|p| p.parent().map(Path::to_path_buf))
            {
                std::env::set_current_dir(&dir)
                    .map_err(|e| format!("cannot enter '{}': {e}", dir.display()))?;
            }
            replay(&mut session, &model.commands)
        }
    };
    Ok(Outcome { ending, session })
}

fn words_of(r: &Recorded) -> CommandWords<'_> {
    CommandWords {
        name: r.name.as_str(),
        words: r.words.as_slice(),
        body: r.body.as_ref().map(|b| b.iter().map(words_of).collect()),
    }
}

/// Makes relative `-filePath`/`-fileTime` words absolute against `dir` (the script's
/// folder), so the converted file finds them from anywhere.
fn absolute_inputs(commands: &mut [Recorded], dir: &Path) {
    for c in commands {
        for i in 1..c.words.len() {
            if matches!(c.words[i - 1].as_str(), "-filePath" | "-fileTime")
                && Path::new(&c.words[i]).is_relative()
            {
                c.words[i] = dir.join(&c.words[i]).display().to_string();
            }
        }
        if let Some(b) = c.body.as_mut() {
            absolute_inputs(b, dir);
        }
    }
}

/// Runs the Tcl script at `script` with the components of `registry` (analyses included, recorder files into a scratch
/// folder that is removed) and returns the native model file of the commands it carried
/// out. Fails with the script's one-line error when the script fails.
pub fn convert(script: &Path, registry: Arc<Registry>) -> Result<String, String> {
    let scratch = std::env::temp_dir().join(format!("seisfe-convert-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).map_err(|e| format!("scratch folder: {e}"))?;
    let mode = RunMode {
        out_dir: scratch.clone(),
        check_only: false,
        progress: false,
        record: true,
        registry,
    };
    let outcome = run_script(script, mode);
    let _ = std::fs::remove_dir_all(&scratch);
    let Outcome {
        ending,
        mut session,
    } = outcome?;
    if let Ending::Error { message, line } = ending {
        return Err(match line {
            Some(l) => format!("{}:{l}: {message}", script.display()),
            None => format!("{}: {message}", script.display()),
        });
    }
    let _ = session.close_recorders();
    let mut commands = session
        .recording
        .take()
        .unwrap_or_else(Recording::new)
        .commands;
    if let Some(dir) = script
        .canonicalize()
        .ok()
        .and_then(|p| p.parent().map(Path::to_path_buf))
    {
        absolute_inputs(&mut commands, &dir);
    }
    let header = vec![
        format!("seisfe native model, converted from {}", script.display()),
        "the OpenSees commands the script carried out, in order (schema: cli/README.md)".into(),
    ];
    let words: Vec<CommandWords<'_>> = commands.iter().map(words_of).collect();
    schema::write(&header, &words)
}
