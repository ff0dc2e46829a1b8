//! `seisfe ensemble`: the example IDA plan in one process and under `mpirun -n 3` (rows
//! identical apart from wall time and rank), faults as rows, `--resume` after SIGKILL.
//! The mpirun tests are skipped, with a message, only where `mpirun` is not on PATH.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_seisfe");

fn mpirun() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("mpirun"))
        .find(|p| p.is_file())
}

fn ensemble(args: &[&str], dir: &Path) -> Output {
    Command::new(BIN)
        .arg("ensemble")
        .args(args)
        .arg("--out")
        .arg(dir)
        .output()
        .expect("run seisfe ensemble")
}

/// The rows of a CSV file (no quoted line breaks: the writer never makes them).
fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .expect("csv file")
        .lines()
        .map(split)
        .collect()
}

/// One CSV line into fields (RFC 4180 quotes), independent of the crate's own reader.
fn split(line: &str) -> Vec<String> {
    let (mut fields, mut cur, mut quoted, mut prev_quote) =
        (Vec::new(), String::new(), false, false);
    for c in line.chars() {
        match c {
            '"' if quoted => {
                quoted = false;
                prev_quote = true;
                continue;
            }
            '"' if prev_quote => {
                cur.push('"');
                quoted = true;
            }
            '"' => quoted = true,
            ',' if !quoted => fields.push(std::mem::take(&mut cur)),
            c => cur.push(c),
        }
        prev_quote = false;
    }
    fields.push(cur);
    fields
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

/// A PEER AT2 file of `values` (g) at `dt`.
fn write_at2(path: &Path, values: &[f64], dt: f64) {
    let mut text =
        String::from("PEER test record\ngenerated\nACCELERATION TIME SERIES IN UNITS OF G\n");
    text.push_str(&format!("NPTS=  {}, DT=   {dt:.4} SEC\n", values.len()));
    for chunk in values.chunks(5) {
        let words: Vec<String> = chunk.iter().map(|v| format!("{v:.7E}")).collect();
        text.push_str(&words.join("  "));
        text.push('\n');
    }
    std::fs::write(path, text).unwrap();
}

/// An elastic SDOF (m = 1 t, T = 1 s, no damping) under the record; `tight` = 1 sets a
/// convergence tolerance no step can meet, so that case ends in nonconvergence.
const SDOF: &str = r#"
wipe
model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0 -mass 1.0
fix 0 1
set pi [expr {acos(-1.0)}]
uniaxialMaterial Elastic 1 [expr {4.0 * $pi * $pi}]
element zeroLength 1 0 1 -mat 1 -dir 1
set f [open $record r]
set lines [split [read $f] "\n"]
close $f
set values {}
foreach line [lrange $lines 4 end] { foreach v $line { lappend values $v } }
timeSeries Path 1 -dt $dt -values $values -factor [expr {9.81 * $scale}]
pattern UniformExcitation 1 1 -accel 1
recorder Node -file disp.out -time -precision 15 -node 1 -dof 1 disp
constraints Plain
numberer Plain
system FullGeneral
if {$tight} { test NormDispIncr 1.0e-40 3 0 } else { test NormDispIncr 1.0e-12 20 0 }
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
if {[analyze $npts $dt] != 0} { exit 1 }
"#;

/// A plan of the SDOF over `records` (absolute paths), `levels` scale factors and the
/// parameter `tight` with `tight` values.
fn sdof_plan(dir: &Path, records: &[PathBuf], levels: &[f64], tight: &[u8]) -> PathBuf {
    std::fs::write(dir.join("sdof.tcl"), SDOF).unwrap();
    let files: Vec<String> = records
        .iter()
        .map(|r| format!("{:?}", r.display().to_string()))
        .collect();
    let levels: Vec<String> = levels.iter().map(|l| format!("{l:?}")).collect();
    let tight: Vec<String> = tight.iter().map(u8::to_string).collect();
    let plan = format!(
        r#"[model]
script = "sdof.tcl"
[records]
files = [{}]
[levels]
factors = [{}]
[params]
tight = [{}]
[[quantities]]
name = "peak_disp"
file = "disp.out"
columns = [2]
reduce = "absmax"
"#,
        files.join(", "),
        levels.join(", "),
        tight.join(", ")
    );
    let path = dir.join("plan.toml");
    std::fs::write(&path, plan).unwrap();
    path
}

/// Peak relative displacement of the undamped SDOF (k = 4 pi^2, m = 1) under a constant
/// ground acceleration a from rest: u = (a / w^2)(1 - cos wt), peak 2 a / w^2.
fn step_peak(a: f64) -> f64 {
    2.0 * a / (4.0 * std::f64::consts::PI.powi(2))
}

#[test]
fn faults_are_rows_and_the_others_complete() {
    let dir = common::scratch("ensemble-faults");
    let good = dir.join("step.AT2");
    write_at2(&good, &[0.1; 300], 0.01);
    let corrupt = dir.join("corrupt.AT2");
    std::fs::write(
        &corrupt,
        "PEER\nnot\na record\nNPTS= abc, DT= x\n1 2 three\n",
    )
    .unwrap();
    let plan = sdof_plan(&dir, &[good.clone(), corrupt], &[1.0, 2.0], &[0, 1]);
    let out = dir.join("study");
    let o = ensemble(&[plan.to_str().unwrap(), "--quiet"], &out);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let rows = csv_rows(&out.join("results.csv"));
    let h = &rows[0];
    let (status, error, peak, record, tight, scale) = (
        column(h, "status"),
        column(h, "error"),
        column(h, "peak_disp"),
        column(h, "record"),
        column(h, "tight"),
        column(h, "scale"),
    );
    assert_eq!(rows.len(), 1 + 8, "a row for every case");
    for r in &rows[1..] {
        if r[record].ends_with("corrupt.AT2") {
            assert_eq!(r[status], "error", "{r:?}");
            assert!(
                r[error].contains("corrupt.AT2"),
                "the error names the record: {r:?}"
            );
        } else if r[tight] == "1" {
            assert_eq!(r[status], "nonconvergence", "{r:?}");
            assert!(r[error].contains("failed"), "{r:?}");
        } else {
            assert_eq!(r[status], "ok", "{r:?}");
            let s: f64 = r[scale].parse().unwrap();
            let expected = step_peak(0.1 * 9.81 * s);
            let got: f64 = r[peak].parse().unwrap();
            assert!(
                (got - expected).abs() < 2e-3 * expected,
                "{got} vs {expected}"
            );
        }
    }
}

#[test]
fn resume_after_sigkill_completes_the_table_once() {
    let dir = common::scratch("ensemble-resume");
    let good = dir.join("step.AT2");
    write_at2(&good, &[0.1; 1500], 0.01);
    let levels: Vec<f64> = (1..=40).map(|k| 0.05 * k as f64).collect();
    let plan = sdof_plan(&dir, &[good], &levels, &[0]);
    let out = dir.join("study");
    let mut child = Command::new(BIN)
        .args([
            "ensemble",
            plan.to_str().unwrap(),
            "--quiet",
            "--jobs",
            "1",
            "--out",
        ])
        .arg(&out)
        .spawn()
        .unwrap();
    let results = out.join("results.csv");
    let start = Instant::now();
    let rows_now = || std::fs::read_to_string(&results).map_or(0, |t| t.lines().count());
    while rows_now() < 1 + 5 && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let before = rows_now() - 1;
    assert!(before < 40, "the run ended before the kill ({before} rows)");
    let o = ensemble(&[plan.to_str().unwrap(), "--quiet", "--resume"], &out);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let rows = csv_rows(&results);
    let h = &rows[0];
    let (case, peak, scale) = (
        column(h, "case"),
        column(h, "peak_disp"),
        column(h, "scale"),
    );
    let ids: BTreeSet<&String> = rows[1..].iter().map(|r| &r[case]).collect();
    assert_eq!(rows.len() - 1, 40, "one row per case");
    assert_eq!(ids.len(), 40, "no duplicate row");
    for r in &rows[1..] {
        let s: f64 = r[scale].parse().unwrap();
        let expected = step_peak(0.1 * 9.81 * s);
        let got: f64 = r[peak].parse().unwrap();
        assert!(
            (got - expected).abs() < 2e-3 * expected,
            "{got} vs {expected}"
        );
    }
    // a second resume has nothing to run and leaves the table as it is
    let again = ensemble(&[plan.to_str().unwrap(), "--quiet", "--resume"], &out);
    assert_eq!(again.status.code(), Some(0));
    assert_eq!(csv_rows(&results), rows);
    // without --resume an existing table is never overwritten
    let refused = ensemble(&[plan.to_str().unwrap(), "--quiet"], &out);
    assert_eq!(refused.status.code(), Some(2));
    assert!(common::stderr(&refused).contains("--resume"));
}

/// `results.csv` rows without the wall time and rank columns.
fn comparable(path: &Path) -> Vec<Vec<String>> {
    let rows = csv_rows(path);
    let h = rows[0].clone();
    let (w, r) = (column(&h, "wall_s"), column(&h, "rank"));
    rows.into_iter()
        .map(|row| {
            row.into_iter()
                .enumerate()
                .filter(|(i, _)| *i != w && *i != r)
                .map(|(_, f)| f)
                .collect()
        })
        .collect()
}

#[test]
fn example_ida_one_process_and_mpirun_3_give_the_same_rows() {
    let Ok(manifest) = seisfe::motions::data::data_path("ground_motions/MANIFEST.csv") else {
        eprintln!("skipped: shared/ground_motions not found");
        return;
    };
    let plan = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/ensemble/plan.toml"
    );
    let dir = common::scratch("ensemble-ida");
    // the study with each record cut to its first second (the plan variable `duration`)
    let one = dir.join("one");
    let o = ensemble(&[plan, "--quiet", "--set", "duration=1"], &one);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let rows = csv_rows(&one.join("results.csv"));
    assert_eq!(
        rows.len(),
        1 + 12 * 8 * 2,
        "12 records x 8 levels x 2 damper settings"
    );
    // the scale factors bring each record's PGA (MANIFEST.csv, 4 digits) to the target
    let pga: std::collections::HashMap<String, f64> = csv_rows(&manifest)[1..]
        .iter()
        .map(|r| (r[0].clone(), r[10].parse().unwrap()))
        .collect();
    let h = &rows[0];
    let (rec, scale, im, status) = (
        column(h, "record"),
        column(h, "scale"),
        column(h, "im"),
        column(h, "status"),
    );
    for r in &rows[1..] {
        assert_eq!(r[status], "ok", "{r:?}");
        let s: f64 = r[scale].parse().unwrap();
        let target: f64 = r[im].parse().unwrap();
        let p = pga[&r[rec]];
        assert!((s * p - target).abs() < 6e-5 * target / p, "{r:?}: PGA {p}");
    }
    assert!(one.join("ida.csv").is_file() && one.join("fragility.csv").is_file());
    let Some(mpirun) = mpirun() else {
        eprintln!("skipped: mpirun not on PATH (the one-process run passed)");
        return;
    };
    if !cfg!(feature = "mpi") {
        eprintln!("skipped: built without the feature mpi (the one-process run passed)");
        return;
    }
    let three = dir.join("three");
    let o = Command::new(mpirun)
        .args([
            "--allow-run-as-root",
            "--oversubscribe",
            "-n",
            "3",
            BIN,
            "ensemble",
            plan,
        ])
        .args(["--quiet", "--set", "duration=1", "--out"])
        .arg(&three)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert_eq!(
        comparable(&one.join("results.csv")),
        comparable(&three.join("results.csv"))
    );
    let ranks: BTreeSet<String> = csv_rows(&three.join("results.csv"))[1..]
        .iter()
        .map(|r| r.last().unwrap().clone())
        .collect();
    assert_eq!(
        ranks,
        BTreeSet::from(["1".to_string(), "2".to_string()]),
        "both workers ran cases"
    );
    for f in ["ida.csv", "fragility.csv"] {
        assert_eq!(
            std::fs::read_to_string(one.join(f)).unwrap(),
            std::fs::read_to_string(three.join(f)).unwrap(),
            "{f}"
        );
    }
}

/// Wall time of a study of `n` trivial cases (a Tcl script writing one number) on
/// `ranks` MPI ranks (0: one process, one thread) and the mean wall time of its cases.
fn trivial_study(dir: &Path, n: usize, ranks: usize) -> (f64, f64) {
    let record = dir.join("tiny.AT2");
    write_at2(&record, &[0.0, 0.1, 0.0, -0.1, 0.0], 0.01);
    std::fs::write(
        dir.join("one.tcl"),
        "set f [open [file join $caseDir out.txt] w]\nputs $f \"1 $scale\"\nclose $f\n",
    )
    .unwrap();
    let levels: Vec<String> = (0..n)
        .map(|k| format!("{:?}", 1.0 + k as f64 * 1e-3))
        .collect();
    let plan = dir.join(format!("trivial{n}.toml"));
    std::fs::write(
        &plan,
        format!(
            "[model]\nscript = \"one.tcl\"\n[records]\nfiles = [{:?}]\n[levels]\nfactors = [{}]\n\
             [[quantities]]\nname = \"s\"\nfile = \"out.txt\"\ncolumns = [2]\nreduce = \"final\"\n",
            record.display().to_string(),
            levels.join(", ")
        ),
    )
    .unwrap();
    let out = dir.join(format!("trivial{n}-{ranks}"));
    let _ = std::fs::remove_dir_all(&out);
    let mut cmd = if ranks == 0 {
        let mut c = Command::new(BIN);
        c.args(["ensemble", "--jobs", "1"]);
        c
    } else {
        let mut c = Command::new(mpirun().expect("mpirun"));
        c.args(["--allow-run-as-root", "--oversubscribe", "-n"])
            .arg((ranks + 1).to_string())
            .args([BIN, "ensemble"]);
        c
    };
    let start = Instant::now();
    let o = cmd
        .arg(&plan)
        .arg("--quiet")
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let wall = start.elapsed().as_secs_f64();
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let rows = csv_rows(&out.join("results.csv"));
    let w = column(&rows[0], "wall_s");
    let mean = rows[1..]
        .iter()
        .map(|r| r[w].parse::<f64>().unwrap())
        .sum::<f64>()
        / n as f64;
    (wall, mean)
}

/// The overhead per case outside the cases: one process, and rank 0 with one worker
/// (message round trip, row write). Run explicitly (see the README's Ensembles section):
/// `cargo test -p seisfe-cli --profile test --test ensemble -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement (a minute), not a check"]
fn overhead_per_case() {
    let dir = common::scratch("ensemble-overhead");
    let (small, large) = (50, 1000);
    let mut setups = vec![(0, "one process, one thread")];
    if mpirun().is_some() && cfg!(feature = "mpi") {
        setups.push((1, "mpirun -n 2 (one worker)"));
    }
    // rank 0's own work per row: parse the worker's line, append it (with and without its
    // fsync: group commit syncs once per batch of rows that arrived together)
    trivial_study(&dir, small, 0);
    let plan =
        seisfe_cli::ensemble::plan::Plan::load(&dir.join(format!("trivial{small}.toml")), &[])
            .unwrap();
    let template = std::fs::read_to_string(dir.join(format!("trivial{small}-0/results.csv")))
        .unwrap()
        .lines()
        .nth(1)
        .unwrap()
        .to_string();
    for sync in [false, true] {
        let rows_dir = dir.join(format!("rows-{sync}"));
        let _ = std::fs::remove_dir_all(&rows_dir);
        std::fs::create_dir_all(&rows_dir).unwrap();
        let mut results =
            seisfe_cli::ensemble::results::Results::open(&rows_dir, &plan, false).unwrap();
        let n = 2000;
        let start = Instant::now();
        for k in 0..n {
            let mut row = seisfe_cli::ensemble::results::Row::parse(&template, &plan).unwrap();
            row.case = format!("c{k}");
            results.append(row, sync).unwrap();
        }
        println!(
            "rank 0 per row: parse + append {} fsync: {:.3} ms",
            if sync { "with" } else { "without" },
            start.elapsed().as_secs_f64() / n as f64 * 1e3
        );
    }
    for (ranks, label) in setups {
        let (t_small, _) = trivial_study(&dir, small, ranks);
        let (t_large, case) = trivial_study(&dir, large, ranks);
        let per_case = (t_large - t_small) / (large - small) as f64;
        println!(
            "{label}: {:.2} ms per case, of which {:.2} ms in the case and {:.2} ms outside it \
             (start-up {:.2} s cancelled)",
            per_case * 1e3,
            case * 1e3,
            (per_case - case) * 1e3,
            t_small - small as f64 * per_case
        );
    }
}

/// The process ids of the running ranks whose command line names `out` and whose
/// environment says they are MPI rank `rank` (Linux /proc).
fn rank_pids(out: &Path, rank: usize) -> Vec<u32> {
    let want = format!("OMPI_COMM_WORLD_RANK={rank}");
    let out = out.display().to_string();
    std::fs::read_dir("/proc")
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.parse::<u32>().ok())
        .filter(|pid| {
            let read = |f: &str| std::fs::read(format!("/proc/{pid}/{f}")).unwrap_or_default();
            let cmdline = String::from_utf8_lossy(&read("cmdline")).into_owned();
            let environ = read("environ");
            cmdline.contains(&out)
                && !cmdline.contains("mpirun")
                && environ.split(|b| *b == 0).any(|v| v == want.as_bytes())
        })
        .collect()
}

#[test]
fn a_killed_rank_is_reported_and_its_cases_resumed() {
    let Some(mpirun) = mpirun() else {
        eprintln!("skipped: mpirun not on PATH");
        return;
    };
    if !cfg!(feature = "mpi") || !Path::new("/proc/self/environ").exists() {
        eprintln!("skipped: built without the feature mpi, or no /proc");
        return;
    }
    let dir = common::scratch("ensemble-rank-death");
    let good = dir.join("step.AT2");
    write_at2(&good, &[0.1; 1500], 0.01);
    let levels: Vec<f64> = (1..=40).map(|k| 0.05 * k as f64).collect();
    let plan = sdof_plan(&dir, &[good], &levels, &[0]);
    let out = dir.join("study");
    let job = Command::new(&mpirun)
        .args([
            "--allow-run-as-root",
            "--oversubscribe",
            "-n",
            "3",
            BIN,
            "ensemble",
        ])
        .arg(&plan)
        .arg("--quiet")
        .arg("--out")
        .arg(&out)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let results = out.join("results.csv");
    let rows_now = || std::fs::read_to_string(&results).map_or(0, |t| t.lines().count());
    let start = Instant::now();
    while rows_now() < 1 + 5 && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    let victims = rank_pids(&out, 2);
    assert_eq!(victims.len(), 1, "rank 2's process");
    Command::new("kill")
        .args(["-9", &victims[0].to_string()])
        .status()
        .unwrap();
    let o = job.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_ne!(o.status.code(), Some(0));
    assert!(stderr.contains("rank 2"), "mpirun names the rank: {stderr}");
    assert!(rows_now() - 1 < 40, "the job ended before the kill");
    let o = ensemble(&[plan.to_str().unwrap(), "--quiet", "--resume"], &out);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let rows = csv_rows(&results);
    let case = column(&rows[0], "case");
    let ids: BTreeSet<&String> = rows[1..].iter().map(|r| &r[case]).collect();
    assert_eq!((rows.len() - 1, ids.len()), (40, 40), "every case once");
}
