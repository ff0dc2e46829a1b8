//! One case of a study: the record read and scaled, the model script run in its own
//! [`crate::Session`] with the case variables set, its quantities read from the recorder
//! files it wrote; whatever goes wrong becomes the row's status and error. A panic is
//! caught here, at the case boundary, and becomes a `panic` row.

use super::plan::{Case, Intensity, Plan};
use super::results::{Row, Status};
use crate::session::RunMode;
use crate::tcl_front::{run_script_with, Ending};
use seisfe::motions::{read_record, G};
use seisfe_registry::Registry;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

/// What a case needs besides its plan: the registry, the study folder and the rank.
#[derive(Clone)]
pub struct Context {
    /// The components scripts may name.
    pub registry: Arc<Registry>,
    /// The study folder (`--out`).
    pub out: std::path::PathBuf,
    /// The rank running the cases (0 in one process).
    pub rank: usize,
}

/// The row of a case that ended before any quantity.
fn failed(plan: &Plan, case: &Case, status: Status, error: String) -> Row {
    Row {
        case: case.id.clone(),
        record: plan.records[case.record].name.clone(),
        scale: None,
        im: None,
        params: case.params.clone(),
        status,
        error,
        quantities: vec![None; plan.quantities.len()],
        collapse: None,
        wall: 0.0,
        rank: 0,
    }
}

/// Stack of a thread that runs a script (a case, or `seisfe run` on its pool): Tcl recursion
/// and the kernel's solvers get the room the main thread has.
pub(crate) const STACK: usize = 32 << 20;

thread_local! {
    /// A one-thread pool per thread that runs cases: a study's parallelism is its cases (one
    /// per core, or one per rank), so a case's elements are updated on its own thread, not on
    /// the process's pool of every core.
    static SERIAL: Option<rayon::ThreadPool> = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .stack_size(STACK)
        .build()
        .ok();
}

/// Runs `case` of `plan` and gives its row; never panics.
pub fn run(plan: &Plan, case: &Case, cx: &Context) -> Row {
    SERIAL.with(|pool| match pool {
        Some(pool) => pool.install(|| run_here(plan, case, cx)),
        None => run_here(plan, case, cx),
    })
}

/// [`run`] on the calling thread.
fn run_here(plan: &Plan, case: &Case, cx: &Context) -> Row {
    let start = Instant::now();
    let mut row = catch_unwind(AssertUnwindSafe(|| analyse(plan, case, cx))).unwrap_or_else(|p| {
        let message = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "unknown payload".into());
        failed(plan, case, Status::Panic, format!("panic: {message}"))
    });
    row.wall = start.elapsed().as_secs_f64();
    row.rank = cx.rank;
    row
}

/// The record's dt, npts and intensity (per unit scale) under `intensity`.
fn read(path: &Path, intensity: Intensity) -> Result<(f64, usize, f64), String> {
    let m = read_record(path).map_err(|e| e.to_string())?;
    let im = match intensity {
        Intensity::Scale => 1.0,
        Intensity::Pga => m.to_si().pga() / G,
    };
    if !(im.is_finite() && im > 0.0) {
        return Err("the record's intensity is zero (all accelerations 0)".into());
    }
    Ok((m.dt(), m.npts(), im))
}

fn analyse(plan: &Plan, case: &Case, cx: &Context) -> Row {
    let record = &plan.records[case.record];
    let (dt, npts, record_im) = match read(&record.path, plan.levels.intensity) {
        Ok(r) => r,
        Err(e) => {
            // the reader's message names the file
            let message = format!("record: {e}");
            return failed(plan, case, Status::Error, message);
        }
    };
    let (scale, im) = if plan.targets() {
        (case.level / record_im, case.level)
    } else {
        (case.level, case.level * record_im)
    };
    let dir = cx.out.join("cases").join(&case.id);
    let _ = std::fs::remove_dir_all(&dir);
    if let Err(e) = std::fs::create_dir_all(&dir) {
        let message = format!("cannot create {}: {e}", dir.display());
        return failed(plan, case, Status::Error, message);
    }
    let mut vars: Vec<(String, String)> = vec![
        ("record".into(), record.path.display().to_string()),
        ("scale".into(), scale.to_string()),
        ("im".into(), im.to_string()),
        ("dt".into(), dt.to_string()),
        ("npts".into(), npts.to_string()),
        ("caseId".into(), case.id.clone()),
        ("caseDir".into(), dir.display().to_string()),
    ];
    vars.extend(plan.vars.iter().cloned());
    vars.extend(
        plan.params
            .iter()
            .zip(&case.params)
            .map(|((n, _), v)| (n.clone(), v.clone())),
    );
    let mode = RunMode {
        out_dir: dir.clone(),
        check_only: false,
        progress: false,
        record: false,
        registry: cx.registry.clone(),
    };
    let (status, error) = match run_script_with(&plan.script, mode, &vars, None) {
        Err(e) => (Status::Error, e),
        Ok(outcome) => {
            let mut session = outcome.session;
            let closed = session.close_recorders();
            let time = session.domain.as_ref().map_or(0.0, |d| d.time());
            match (outcome.ending, closed) {
                (Ending::Error { message, line }, _) => {
                    let at = line.map(|l| format!(":{l}")).unwrap_or_default();
                    (
                        Status::Error,
                        format!("{}{at}: {message}", plan.script.display()),
                    )
                }
                (_, Err(e)) => (Status::Error, e.to_string()),
                _ if session.stats.last_failed => (
                    Status::Nonconvergence,
                    format!("the analysis failed at t = {time}"),
                ),
                (Ending::Exit(n), _) => (Status::Error, format!("the script exited with {n}")),
                (Ending::Completed, _) => (Status::Ok, String::new()),
            }
        }
    };
    let mut row = Row {
        case: case.id.clone(),
        record: record.name.clone(),
        scale: Some(scale),
        im: Some(im),
        params: case.params.clone(),
        status,
        error,
        quantities: Vec::new(),
        collapse: None,
        wall: 0.0,
        rank: 0,
    };
    if status != Status::Error {
        for q in &plan.quantities {
            match q.evaluate(&dir) {
                Ok(v) => row.quantities.push(Some(v)),
                Err(e) => {
                    row.quantities.push(None);
                    if row.status == Status::Ok {
                        row.status = Status::Error;
                        row.error = e;
                    }
                }
            }
        }
    }
    row.quantities.resize(plan.quantities.len(), None);
    row.collapse = collapse(plan, &row);
    if !plan.output.case_files {
        let _ = std::fs::remove_dir_all(&dir);
    }
    row
}

/// Collapse of a row under the plan's IDA options: a failed analysis, or the EDP at the
/// collapse limit or beyond; unknown for a case in error.
fn collapse(plan: &Plan, row: &Row) -> Option<bool> {
    let ida = plan.ida.as_ref()?;
    let limit = ida.collapse_limit?;
    match row.status {
        Status::Nonconvergence => Some(true),
        Status::Ok => {
            let k = plan.quantities.iter().position(|q| q.name == ida.edp)?;
            row.quantities[k].map(|edp| edp >= limit)
        }
        Status::Error | Status::Panic => None,
    }
}
