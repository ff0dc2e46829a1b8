//! `seisfe run --checkpoint FILE --checkpoint-every N` and `--resume FILE`: a run resumed
//! from a checkpoint writes recorder files equal, byte for byte, to those of a run that
//! never stopped (17 significant digits: the recorded values bit for bit), for every
//! element and material of the library, for random models and stop points, for an
//! `analyze 1` loop with fallback logic, and for a fiber frame killed with SIGKILL.

use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_seisfe");

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/checkpoint")
}

/// A fresh folder holding `script` (and the components it sources).
fn workspace(name: &str, script: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("seisfe-ck-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(
        fixtures().join("components.tcl"),
        dir.join("components.tcl"),
    )
    .unwrap();
    std::fs::write(dir.join("model.tcl"), script).unwrap();
    dir
}

fn seisfe(dir: &Path, out: &str, extra: &[&str]) -> Output {
    std::fs::create_dir_all(dir.join(out)).unwrap();
    Command::new(BIN)
        .current_dir(dir)
        .args(["run", "model.tcl", "--quiet", "--out", out])
        .args(extra)
        .output()
        .unwrap()
}

fn ok(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "seisfe failed: {err}");
    err
}

/// Every file of `dir/a` equals the file of the same name in `dir/b`; returns how many.
fn same_files(dir: &Path, a: &str, b: &str) -> usize {
    let mut n = 0;
    for entry in std::fs::read_dir(dir.join(a)).unwrap() {
        let p = entry.unwrap().path();
        let name = p.file_name().unwrap();
        let (x, y) = (
            std::fs::read(&p).unwrap(),
            std::fs::read(dir.join(b).join(name)).unwrap(),
        );
        assert!(!x.is_empty(), "{} is empty", p.display());
        assert!(
            x == y,
            "{} differs from the uninterrupted run's",
            name.to_string_lossy()
        );
        n += 1;
    }
    n
}

/// Runs the script uninterrupted (`full`), with checkpoints every `every` steps (`ck`:
/// it ends with the files of the whole run and the checkpoint of the last multiple of
/// `every`), and resumed from that checkpoint in a copy of `ck`'s files (`resumed`: they
/// are cut back to the checkpoint's step and the steps after it run again).
fn check_resume(dir: &Path, every: usize) -> usize {
    let full = ok(&seisfe(dir, "full", &[]));
    let e = every.to_string();
    ok(&seisfe(
        dir,
        "ck",
        &["--checkpoint", "run.ck", "--checkpoint-every", &e],
    ));
    std::fs::create_dir_all(dir.join("resumed")).unwrap();
    for entry in std::fs::read_dir(dir.join("ck")).unwrap() {
        let p = entry.unwrap().path();
        std::fs::copy(&p, dir.join("resumed").join(p.file_name().unwrap())).unwrap();
    }
    let resumed = ok(&seisfe(dir, "resumed", &["--resume", "run.ck"]));
    // the same summary (steps, iterations, failed calls, time)
    let summary = |s: &str| {
        s.lines()
            .find(|l| l.starts_with("summary:"))
            .map(|l| l.rsplit_once(';').unwrap().0.to_string())
    };
    assert_eq!(summary(&full), summary(&resumed), "{resumed}");
    same_files(dir, "full", "resumed")
}

fn all_components_script(integrator: &str, rayleigh: u8) -> String {
    format!(
        "source components.tcl\nmodel basic -ndm 2 -ndf 3\nset i 0\n\
         foreach name $::materials {{ incr i; spring $i $name }}\n\
         incr i; column $i forceBeamColumn Corotational\n\
         incr i; column $i dispBeamColumn PDelta\n\
         incr i; column $i elasticBeamColumn Corotational\n\
         incr i; column $i ElasticTimoshenkoBeam Linear\n\
         incr i; column $i forceBeamColumn Linear\n\
         incr i; trusses $i\nincr i; section_spring $i\nincr i; link $i\nincr i; devices $i\n\
         run_analysis 60 {{{integrator}}} {rayleigh}\n\
         if {{[analyze 60 0.01] != 0}} {{ error \"analysis failed\" }}\n"
    )
}

/// Every material (as a zeroLength spring driven past yield) and every element (fiber
/// force- and displacement-based columns, elastic and Timoshenko beams on linear, P-Delta
/// and corotational transformations, trusses, a zeroLengthSection of an aggregated section,
/// a twoNodeLink, the MR damper and the elastomeric bearing), HHT with Rayleigh damping on
/// the committed tangent, resumed from step 40 of 60.
#[test]
fn every_element_and_material_resumes_bit_for_bit() {
    let dir = workspace("all", &all_components_script("HHT 0.9", 2));
    let files = check_resume(&dir, 40);
    // a displacement and a reaction file per sub-structure
    assert_eq!(files, 2 * (25 + 9));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `analyze 1` in a Tcl loop whose fallbacks (ModifiedNewton, then Newton with more
/// iterations) are taken on most steps: resumed from step 66 of 80, the loop replays the
/// same path and ends with the same files and the same printed result.
#[test]
fn analyze_one_loop_with_fallbacks_resumes_bit_for_bit() {
    let script = std::fs::read_to_string(fixtures().join("fallback_loop.tcl")).unwrap();
    let dir = workspace("loop", &script);
    check_resume(&dir, 33);
    let printed = |out: &str| {
        let o = seisfe(&dir, out, &[]);
        ok(&o);
        String::from_utf8(o.stdout).unwrap()
    };
    let full = printed("again");
    assert!(full.contains("fallbacks"), "{full}");
    let o = seisfe(&dir, "resumed", &["--resume", "run.ck"]);
    ok(&o);
    assert_eq!(String::from_utf8(o.stdout).unwrap(), full);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A 3D frame (fiber section with torsion, corotational and P-Delta transformations,
/// generalized-alpha), resumed from step 35 of 60.
#[test]
fn frame_3d_resumes_bit_for_bit() {
    let script = std::fs::read_to_string(fixtures().join("frame_3d.tcl")).unwrap();
    let dir = workspace("3d", &script);
    assert_eq!(check_resume(&dir, 35), 2);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Two static stages (gravity, held by `loadConst`, then a displacement-controlled
/// pushover with adaptive increments in a Tcl loop), resumed in the pushover.
#[test]
fn static_stages_resume_bit_for_bit() {
    let script = std::fs::read_to_string(fixtures().join("pushover.tcl")).unwrap();
    let dir = workspace("push", &script);
    assert_eq!(check_resume(&dir, 37), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The modal-damping frame of the conformance suite (a static push, `remove loadPattern`,
/// `eigen`, `modalDamping`, free vibration), resumed in the free vibration: `eigen` and
/// `modalDamping` are replayed from the log, the modal damping restored with the domain.
#[test]
fn modal_damping_resumes_bit_for_bit() {
    let conformance = Path::new(env!("CARGO_MANIFEST_DIR")).join("../conformance/scripts");
    let script =
        std::fs::read_to_string(conformance.join("dynamic/modal_damping_frame.tcl")).unwrap();
    let dir = workspace("modal", &script);
    assert_eq!(check_resume(&dir, 70), 2);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A checkpoint of one model is refused for another, and a script that takes another path
/// than the checkpointed run is refused, each with an error that says so.
#[test]
fn other_models_and_other_paths_are_refused() {
    let base = "source components.tcl\nmodel basic -ndm 2 -ndf 3\nspring 1 Steel01\n";
    let dir = workspace(
        "refuse",
        &format!("{base}run_analysis 20 {{Newmark 0.5 0.25}} 0\nanalyze 20 0.01\n"),
    );
    ok(&seisfe(
        &dir,
        "a",
        &["--checkpoint", "run.ck", "--checkpoint-every", "10"],
    ));
    // another material: same commands, another model
    let run = "run_analysis 20 {Newmark 0.5 0.25} 0\nanalyze 20 0.01\n";
    let other = base.replace("Steel01", "Steel02") + run;
    std::fs::write(dir.join("model.tcl"), other).unwrap();
    let o = seisfe(&dir, "b", &["--resume", "run.ck"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("another model"),
        "{err}"
    );
    // another path: the analysis in two calls
    let split =
        format!("{base}run_analysis 20 {{Newmark 0.5 0.25}} 0\nanalyze 5 0.01\nanalyze 15 0.01\n");
    std::fs::write(dir.join("model.tcl"), split).unwrap();
    let o = seisfe(&dir, "c", &["--resume", "run.ck"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("does not follow"),
        "{err}"
    );
    // a script that ends before the checkpoint's step
    let short = format!("{base}run_analysis 20 {{Newmark 0.5 0.25}} 0\n");
    std::fs::write(dir.join("model.tcl"), short).unwrap();
    let o = seisfe(&dir, "d", &["--resume", "run.ck"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("ended"), "{err}");
    // not a checkpoint
    std::fs::write(dir.join("junk.ck"), b"not a checkpoint").unwrap();
    let o = seisfe(&dir, "e", &["--resume", "junk.ck"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("not a seisfe checkpoint"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The fiber frame killed with SIGKILL after its first checkpoint (mid-run), resumed from
/// the checkpoint it left: the recorder files (histories and an envelope) equal those of
/// the uninterrupted run.
#[test]
fn fiber_frame_killed_mid_run_resumes_to_the_same_files() {
    let script = std::fs::read_to_string(fixtures().join("fiber_frame.tcl")).unwrap();
    let dir = workspace("kill", &script);
    ok(&seisfe(&dir, "full", &[]));
    std::fs::create_dir_all(dir.join("killed")).unwrap();
    let mut child = Command::new(BIN)
        .current_dir(&dir)
        .args(["run", "model.tcl", "--quiet", "--out", "killed"])
        .args(["--checkpoint", "run.ck", "--checkpoint-every", "100"])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !dir.join("run.ck").exists() {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no checkpoint written"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    std::thread::sleep(Duration::from_millis(30));
    // still running: this is a kill mid-run (Child::kill sends SIGKILL on Unix)
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run ended before the kill"
    );
    child.kill().unwrap();
    child.wait().unwrap();
    let full_len = std::fs::metadata(dir.join("full/disp.out")).unwrap().len();
    let killed_len = std::fs::metadata(dir.join("killed/disp.out"))
        .unwrap()
        .len();
    assert!(killed_len < full_len, "killed after the end");
    let o = seisfe(&dir, "killed", &["--resume", "run.ck"]);
    ok(&o);
    assert_eq!(same_files(&dir, "full", "killed"), 3);
    std::fs::remove_dir_all(&dir).unwrap();
}

const INTEGRATORS: [&str; 4] = [
    "Newmark 0.5 0.25",
    "HHT 0.8",
    "GeneralizedAlpha 0.9 0.8",
    "Newmark 0.6 0.3025",
];

fn component(k: usize, i: usize, material: &str) -> String {
    match k {
        0 => format!("spring {i} {material}"),
        1 => format!("column {i} forceBeamColumn Corotational"),
        2 => format!("column {i} dispBeamColumn Linear"),
        3 => format!("column {i} elasticBeamColumn PDelta"),
        4 => format!("trusses {i}"),
        5 => format!("section_spring {i}"),
        6 => format!("link {i}"),
        _ => format!("devices {i}"),
    }
}

const MATERIALS: [&str; 25] = [
    "Elastic",
    "ElasticPP",
    "ElasticPPGap",
    "Steel01",
    "Steel02",
    "Concrete01",
    "Concrete02",
    "Concrete04",
    "ENT",
    "Viscous",
    "ElasticBilin",
    "ElasticMultiLinear",
    "Hysteretic",
    "MultiLinear",
    "SteelMPF",
    "ModIMKPeakOriented",
    "IMKBilin",
    "Pinching4",
    "ReinforcingSteel",
    "BoucWen",
    "Parallel",
    "Series",
    "MinMax",
    "InitStrainMaterial",
    "Fatigue",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// Random models (two to five components of every kind, random materials), random
    /// integrator and Rayleigh damping, resumed from a random step.
    #[test]
    fn random_models_resume_bit_for_bit(
        parts in prop::collection::vec((0..8usize, 0..25usize), 2..6),
        integrator in 0..4usize,
        rayleigh in 0..3u8,
        steps in 10..40usize,
        stop in 1..100usize,
    ) {
        let mut script = String::from("source components.tcl\nmodel basic -ndm 2 -ndf 3\n");
        // a free column so that every model has equations
        script += "column 1 elasticBeamColumn Linear\n";
        for (i, &(k, m)) in parts.iter().enumerate() {
            script += &component(k, i + 2, MATERIALS[m]);
            script.push('\n');
        }
        script += &format!(
            "run_analysis {steps} {{{}}} {rayleigh}\nif {{[analyze {steps} 0.01] != 0}} {{ error \"analysis failed\" }}\n",
            INTEGRATORS[integrator]
        );
        let dir = workspace("random", &script);
        // the property is about resuming: a random model whose analysis gives up (a fiber
        // column's Newton cycling between branches, as it does in the uninterrupted run of
        // the code before and after any checkpoint) is outside it
        let probe = seisfe(&dir, "probe", &[]);
        let gave_up = !probe.status.success()
            && String::from_utf8_lossy(&probe.stderr).contains("analysis failed");
        if gave_up {
            std::fs::remove_dir_all(&dir).unwrap();
        }
        prop_assume!(!gave_up, "the uninterrupted analysis gives up");
        std::fs::remove_dir_all(dir.join("probe")).unwrap();
        // a checkpoint strictly inside the run
        let every = 1 + stop % (steps - 1);
        let files = check_resume(&dir, every);
        prop_assert_eq!(files, 2 * (parts.len() + 1));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
