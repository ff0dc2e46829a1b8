//! The `seisfe` command line as a library function, [`main_with`], so that a downstream
//! crate runs the same CLI with its own [`Registry`] (its elements and materials usable by
//! name from scripts).

use crate::checkpoint::Checkpointing;
use crate::commands::table::COMMANDS;
use crate::{check, ensemble, motion_info, native, run_script_with, Ending, RunMode};
use clap::{Parser, Subcommand};
use seisfe_registry::{compatibility_markdown, Registry};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "seisfe",
    version,
    about = "Nonlinear seismic analysis: run OpenSees Tcl models on seisfe"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Runs an OpenSees Tcl script or a native model file (`.toml`).
    Run {
        /// The script or model file.
        script: PathBuf,
        /// Folder for recorder files given with relative paths (default: the current one).
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress lines on stderr.
        #[arg(long)]
        quiet: bool,
        /// Writes a checkpoint (the state to resume from) to this file.
        #[arg(long, value_name = "FILE")]
        checkpoint: Option<PathBuf>,
        /// Committed steps between checkpoints.
        #[arg(long, value_name = "N", default_value_t = 100, requires = "checkpoint")]
        checkpoint_every: usize,
        /// Resumes from this checkpoint: runs the script again, skipping the analysis up
        /// to the checkpoint's step, and goes on from there.
        #[arg(long, value_name = "FILE")]
        resume: Option<PathBuf>,
        /// Threads for the element state determination (default: every core). The results
        /// are the same for every number.
        #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
        threads: Option<u16>,
    },
    /// Builds the model of a script or model file without analysing it and reports problems.
    Check {
        /// The script or model file.
        script: PathBuf,
    },
    /// Runs a Tcl script and writes the commands it carried out as a native model file.
    Convert {
        /// The Tcl script.
        script: PathBuf,
        /// The model file to write (`.toml`).
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Prints the compatibility table (Markdown) of the commands and of every element,
    /// uniaxial material and section registered.
    Compatibility,
    /// Runs a study plan (records x intensities x parameters) of a Tcl model, one row per
    /// case in DIR/results.csv; distributed over the ranks under mpirun.
    Ensemble {
        /// The plan (TOML; see the README's Ensembles section).
        plan: PathBuf,
        /// The study folder (results.csv, ida.csv, fragility.csv, cases/).
        #[arg(long)]
        out: PathBuf,
        /// Complete the results.csv in DIR: run only the cases without a row.
        #[arg(long)]
        resume: bool,
        /// Overrides a plan variable of [model.vars] (repeatable).
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
        /// Worker threads in one process (default: every core).
        #[arg(long)]
        jobs: Option<usize>,
        /// A results.csv of an earlier run whose wall times order the cases (longest first).
        #[arg(long)]
        times: Option<PathBuf>,
        /// No progress lines on stderr.
        #[arg(long)]
        quiet: bool,
    },
    /// Ground-motion records.
    Motions {
        #[command(subcommand)]
        command: MotionsCommand,
    },
}

#[derive(Subcommand)]
enum MotionsCommand {
    /// npts, dt, PGA, PGV, PGD and Arias intensity of a record.
    Info {
        /// The record (PEER AT2 or another format seisfe reads).
        file: PathBuf,
    },
}

fn absolute(p: &Path) -> PathBuf {
    std::env::current_dir()
        .map(|c| c.join(p))
        .unwrap_or_else(|_| p.to_path_buf())
}

/// `--checkpoint FILE --checkpoint-every N` and `--resume FILE` of `seisfe run`.
#[derive(Default)]
struct CheckpointArgs {
    write: Option<(PathBuf, usize)>,
    resume: Option<PathBuf>,
}

impl CheckpointArgs {
    fn checkpointing(self) -> Result<Option<Checkpointing>, String> {
        let ck = match (self.write, &self.resume) {
            (None, None) => return Ok(None),
            (Some((path, every)), _) => Checkpointing::writing(path, every),
            (None, Some(_)) => Ok(Checkpointing::default()),
        };
        let ck = match &self.resume {
            Some(path) => ck.and_then(|c| c.resume_from(path)),
            None => ck,
        };
        ck.map(Some).map_err(|e| e.to_string())
    }
}

fn run(
    registry: &Arc<Registry>,
    script: &Path,
    out: Option<PathBuf>,
    check_only: bool,
    quiet: bool,
    checkpoint: CheckpointArgs,
) -> ExitCode {
    let out_dir = absolute(&out.unwrap_or_else(|| PathBuf::from(".")));
    if let Err(e) = std::fs::create_dir_all(&out_dir) {
        eprintln!(
            "error: cannot create output folder '{}': {e}",
            out_dir.display()
        );
        return ExitCode::from(2);
    }
    let mode = RunMode {
        out_dir,
        check_only,
        progress: !quiet && !check_only,
        record: false,
        registry: registry.clone(),
    };
    let start = Instant::now();
    let checkpoint = match checkpoint.checkpointing() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let outcome = match (native::is_native(script), checkpoint) {
        (true, None) => native::run_native(script, mode),
        (true, Some(_)) => Err("--checkpoint and --resume need a Tcl script".into()),
        (false, c) => run_script_with(script, mode, &[], c),
    };
    let outcome = match outcome {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let mut session = outcome.session;
    let unfinished = session.checkpoint.as_ref().and_then(|c| c.unfinished());
    let closed = session.close_recorders();
    let ending = match unfinished {
        Some(message) => Ending::Error {
            message: format!("--resume: {message}"),
            line: None,
        },
        None => outcome.ending,
    };
    let code = match (&ending, closed) {
        (Ending::Error { message, line }, _) => {
            match line {
                Some(l) => eprintln!("error: {}:{l}: {message}", script.display()),
                None => eprintln!("error: {}: {message}", script.display()),
            }
            2
        }
        (_, Err(e)) => {
            eprintln!("error: {e}");
            2
        }
        (Ending::Exit(n), _) => (*n).clamp(0, 255) as u8,
        (Ending::Completed, _) if session.stats.last_failed => 1,
        (Ending::Completed, _) => 0,
    };
    if let Some(w) = session.checkpoint.as_ref().map(|c| c.written) {
        if w.count > 0 {
            eprintln!(
                "checkpoints: {} written, {} bytes each, {:.2} ms per checkpoint",
                w.count,
                w.bytes,
                1e3 * w.seconds / w.count as f64
            );
        }
    }
    let st = &session.stats;
    if check_only {
        for f in check::findings(&session) {
            println!("warning: {f}");
        }
    }
    if let Some(d) = session.domain.as_ref() {
        eprintln!(
            "summary: {} nodes, {} elements, {} DOFs; {} analyze calls, {} steps, {} iterations, {} failed calls; t = {}; {:.2} s",
            d.nodes().len(),
            d.element_tags().len(),
            d.total_dofs(),
            st.analyze_calls,
            st.steps,
            st.iterations,
            st.failed_calls,
            d.time(),
            start.elapsed().as_secs_f64()
        );
    }
    if let Some(f) = st.failure.as_ref().filter(|_| st.last_failed) {
        eprintln!("summary: the analysis gave up at {f}");
    }
    ExitCode::from(code)
}

/// Runs `job` on a pool of `threads` threads (default: every core), the calling thread of
/// the analysis being one of them: the elements of a model whose state determination is
/// worth it ([`seisfe::kernel::Element::state_cost`]) are updated on all of them, the rest of
/// each iteration on the one that runs the script.
fn with_threads(threads: Option<u16>, job: impl FnOnce() -> ExitCode + Send) -> ExitCode {
    let mut pool = rayon::ThreadPoolBuilder::new().stack_size(crate::ensemble::case::STACK);
    if let Some(n) = threads {
        pool = pool.num_threads(usize::from(n));
    }
    match pool.build() {
        Ok(pool) => pool.install(job),
        Err(e) => {
            eprintln!("error: cannot start the thread pool of --threads: {e}");
            ExitCode::from(2)
        }
    }
}

/// Runs the `seisfe` command line (arguments from the process) with `registry`: what
/// `seisfe`'s own `main` does with [`Registry::builtin`], and what a downstream binary does
/// with a registry holding its own components as well.
pub fn main_with(registry: Registry) -> ExitCode {
    let registry = Arc::new(registry);
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    // MPI, when a launcher started the process, on the thread that runs the work (`run`
    // starts it on its pool's thread); finalised when this returns
    let _mpi = (!matches!(cli.command, Command::Run { .. })).then(crate::parallel::Mpi::start);
    match cli.command {
        Command::Ensemble {
            plan,
            out,
            resume,
            sets,
            jobs,
            times,
            quiet,
        } => {
            let opts = ensemble::Options {
                plan,
                out,
                resume,
                sets,
                jobs,
                times,
                quiet,
            };
            match ensemble::run(registry, &opts) {
                Ok(summary) => {
                    for line in &summary.fragility {
                        println!("{line}");
                    }
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Run {
            script,
            out,
            quiet,
            checkpoint,
            checkpoint_every,
            resume,
            threads,
        } => {
            let ck = CheckpointArgs {
                write: checkpoint.map(|p| (absolute(&p), checkpoint_every)),
                resume: resume.map(|p| absolute(&p)),
            };
            with_threads(threads, || {
                let _mpi = crate::parallel::Mpi::start();
                run(&registry, &script, out, false, quiet, ck)
            })
        }
        Command::Check { script } => run(
            &registry,
            &script,
            None,
            true,
            true,
            CheckpointArgs::default(),
        ),
        Command::Compatibility => {
            print!("{}", compatibility_markdown(&COMMANDS, &registry));
            ExitCode::SUCCESS
        }
        Command::Convert { script, output } => {
            let written = native::convert(&script, registry).and_then(|text| {
                std::fs::write(&output, text)
                    .map_err(|e| format!("cannot write '{}': {e}", output.display()))
            });
            match written {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Motions {
            command: MotionsCommand::Info { file },
        } => match motion_info::motion_info(&file) {
            Ok(info) => {
                println!("{info}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {}: {e}", file.display());
                ExitCode::from(2)
            }
        },
    }
}
