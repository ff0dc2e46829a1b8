//! `seisfe ensemble PLAN.toml --out DIR [--resume]`: a study (records x intensity levels x
//! a parameter grid) of one Tcl model, each case in its own session, one row per case in
//! `DIR/results.csv` (see `cli/README.md`, section Ensembles, for the plan format).
//!
//! In one process the cases run on all cores ([`runner`]); under `mpirun -n N` (feature
//! `mpi`) rank 0 hands them out to ranks 1 .. N-1 ([`distributed`]) and writes the same
//! file. Rows are appended atomically as cases end ([`results`]), failures are rows with
//! their status and error, `--resume` runs only the cases without a row, and when every case
//! has one the file is rewritten in plan order, followed by the IDA curves and the fragility
//! fit of an IDA plan ([`ida`]).

pub mod case;
pub mod csv;
#[cfg(feature = "mpi")]
pub mod distributed;
pub mod fragility;
pub mod ida;
pub mod plan;
pub mod progress;
pub mod quantity;
pub mod records;
pub mod results;
pub mod runner;
pub mod schedule;

use case::Context;
use plan::Plan;
use progress::Progress;
use results::{Results, Row, Status};
use seisfe_registry::Registry;
use std::path::PathBuf;
use std::sync::Arc;

/// The command line of `seisfe ensemble`.
#[derive(Clone, Debug)]
pub struct Options {
    /// The plan file.
    pub plan: PathBuf,
    /// The study folder.
    pub out: PathBuf,
    /// Complete an existing `results.csv` instead of starting one.
    pub resume: bool,
    /// `name=value` overrides of `[model.vars]`.
    pub sets: Vec<String>,
    /// Worker threads in one process (default: every core).
    pub jobs: Option<usize>,
    /// A `results.csv` of an earlier run whose wall times order the cases.
    pub times: Option<PathBuf>,
    /// No progress lines.
    pub quiet: bool,
}

/// What a finished study reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// Cases run now.
    pub run: usize,
    /// Of them, not `ok`.
    pub failed: usize,
    /// Cases skipped because `results.csv` had them.
    pub skipped: usize,
    /// Lines about the fragility fits.
    pub fragility: Vec<String>,
}

/// Runs the cases of an order (indices into the plan's cases), calling the sink with each
/// row and whether more rows are already waiting; with an empty order it only releases
/// what it holds (the MPI workers).
type Execute<'a> = dyn FnMut(&[usize], &mut dyn FnMut(Row, bool)) -> Result<(), String> + 'a;

/// Runs the study of `opts` with the components of `registry` (on every rank under
/// mpirun: rank 0 writes the results, the others run cases).
pub fn run(registry: Arc<Registry>, opts: &Options) -> Result<Summary, String> {
    let out = absolute(&opts.out);
    #[cfg(feature = "mpi")]
    {
        use mpi::traits::Communicator;
        let lent = crate::parallel::lend_world();
        if let Some(comm) = lent.comm().filter(|c| c.size() > 1) {
            let plan = Plan::load(&opts.plan, &opts.sets).unwrap_or_else(|e| {
                eprintln!("error: rank {}: {e}", comm.rank());
                comm.abort(2)
            });
            let cx = Context {
                registry,
                out: out.clone(),
                rank: comm.rank() as usize,
            };
            if comm.rank() > 0 {
                distributed::work(comm, &plan, &plan.cases(), &cx);
                return Ok(Summary::default());
            }
            let mut execute = |order: &[usize], sink: &mut dyn FnMut(Row, bool)| {
                distributed::coordinate(comm, &plan, order, sink)
            };
            return study(&plan, opts, &out, &mut execute);
        }
    }
    #[cfg(not(feature = "mpi"))]
    if crate::parallel::launcher_size().is_some_and(|n| n > 1) {
        return Err(
            "started by mpirun with several processes, but this seisfe was built without the \
             feature `mpi`: every process would run the whole study into the same folder; \
             run it without mpirun (it uses every core), or build it with the feature"
                .into(),
        );
    }
    let plan = Plan::load(&opts.plan, &opts.sets)?;
    let cx = Context {
        registry,
        out: out.clone(),
        rank: 0,
    };
    let jobs = opts.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let cases = plan.cases();
    let mut execute = |order: &[usize], sink: &mut dyn FnMut(Row, bool)| {
        runner::run_local(&plan, &cases, order, &cx, jobs, sink)
    };
    study(&plan, opts, &out, &mut execute)
}

fn absolute(p: &std::path::Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

/// Rank 0 (or the only process): the results file, the schedule, the run, the outputs.
fn study(
    plan: &Plan,
    opts: &Options,
    out: &std::path::Path,
    execute: &mut Execute<'_>,
) -> Result<Summary, String> {
    let (mut results, order) = match prepare(plan, opts, out) {
        Ok(p) => p,
        Err(e) => {
            execute(&[], &mut |_, _| {})?;
            return Err(e);
        }
    };
    let cases = plan.cases();
    let skipped = cases.len() - order.len();
    let mut progress = Progress::new(order.len(), opts.quiet);
    let mut write_error = None;
    execute(&order, &mut |row: Row, more: bool| {
        progress.finished(&row);
        if let Err(e) = results.append(row, !more) {
            write_error.get_or_insert(e);
        }
    })?;
    if let Some(e) = write_error {
        return Err(e);
    }
    let (run, failed) = progress.counts();
    let ids: Vec<String> = cases.iter().map(|c| c.id.clone()).collect();
    results.finish(plan, &ids)?;
    let rows: Vec<&Row> = ids.iter().filter_map(|id| results.rows.get(id)).collect();
    let fragility = ida::write(out, plan, &rows)?;
    if !opts.quiet {
        let not_ok = rows.iter().filter(|r| r.status != Status::Ok).count();
        eprintln!(
            "ensemble: {} rows in {} ({run} cases run now in {}, {skipped} from an earlier run), {not_ok} not ok",
            rows.len(),
            out.join("results.csv").display(),
            progress::duration(progress.elapsed()),
        );
    }
    Ok(Summary {
        run,
        failed,
        skipped,
        fragility,
    })
}

/// Opens the results and orders the cases still to run.
fn prepare(
    plan: &Plan,
    opts: &Options,
    out: &std::path::Path,
) -> Result<(Results, Vec<usize>), String> {
    std::fs::create_dir_all(out)
        .map_err(|e| format!("cannot create output folder '{}': {e}", out.display()))?;
    let results = Results::open(out, plan, opts.resume)?;
    let cases = plan.cases();
    let mut times = schedule::Times::default();
    for row in results.rows.values() {
        times.add(&row.case, &row.record, row.wall);
    }
    if let Some(t) = &opts.times {
        times.add_file(t)?;
    }
    let pending: Vec<usize> = cases
        .iter()
        .filter(|c| !results.rows.contains_key(&c.id))
        .map(|c| c.index)
        .collect();
    let names = |c: &plan::Case| plan.records[c.record].name.clone();
    Ok((results, schedule::order(&pending, &cases, names, &times)))
}
