//! The native model file: `seisfe convert` of examples/opensees/shear8.tcl, run both ways,
//! gives byte-identical recorder files; broken model files give one typed error line with
//! the file's line number and exit code 2.

mod common;

use seisfe::motions::data::data_path;
use std::path::Path;
use std::process::{Command, Output};

fn seisfe(args: &[&str], dir: &Path) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_seisfe"));
    cmd.args(args).current_dir(dir);
    if let Ok(data) = data_path("ground_motions") {
        cmd.env("SEISFE_DATA", data.parent().unwrap());
    }
    cmd.output().expect("run seisfe")
}

#[test]
fn shear8_converted_to_native_gives_identical_recorder_files() {
    if data_path("ground_motions/RSN180_IMPVALL.H_H-E05140.AT2").is_err() {
        eprintln!("skipped: the shear8 record is not found");
        return;
    }
    let dir = common::scratch("native-shear8");
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/opensees/shear8.tcl"
    );
    let model = dir.join("shear8.toml");
    let model = model.to_str().unwrap();
    let o = seisfe(&["convert", script, "-o", model], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let text = std::fs::read_to_string(model).unwrap();
    assert!(text.contains("format = \"seisfe-model\""));
    // Tcl's loops are resolved: 9 nodes, 8 springs
    assert_eq!(text.matches("cmd = \"node\"").count(), 9);
    assert_eq!(text.matches("cmd = \"element\"").count(), 8);
    for (input, out) in [(script, "tcl"), (model, "native")] {
        let o = seisfe(&["run", input, "--quiet", "--out", out], &dir);
        assert_eq!(o.status.code(), Some(0), "{out}: {}", common::stderr(&o));
    }
    for f in ["floor_disp.out", "floor_disp_env.out", "story_force.out"] {
        let a = std::fs::read(dir.join("tcl").join(f)).unwrap();
        let b = std::fs::read(dir.join("native").join(f)).unwrap();
        assert_eq!(a.len(), b.len(), "{f}");
        assert!(a == b, "{f} differs between the Tcl and the native run");
    }
    let rows = common::rows(&dir.join("native").join("floor_disp.out"));
    assert_eq!(rows.len(), 7875, "every step of the record");
}

/// A native spring model with a block (`pattern Plain` with `load` in `body`): u = P / k.
#[test]
fn native_model_with_a_block_runs() {
    let dir = common::scratch("native-spring");
    let model = r#"
format = "seisfe-model"
version = 1

[[command]]
cmd = "model"
args = ["basic", "-ndm", 1, "-ndf", 1]
[[command]]
cmd = "node"
args = [0, 0.0]
[[command]]
cmd = "node"
args = [1, 0.0]
[[command]]
cmd = "fix"
args = [0, 1]
[[command]]
cmd = "uniaxialMaterial"
args = ["Elastic", 1, 250.0]
[[command]]
cmd = "element"
args = ["zeroLength", 1, 0, 1, "-mat", 1, "-dir", 1]
[[command]]
cmd = "timeSeries"
args = ["Path", 1, "-time", [0.0, 1.0], "-values", [0, 1]]
[[command]]
cmd = "pattern"
args = ["Plain", 1, 1]
[[command.body]]
cmd = "load"
args = [1, 10.0]
[[command]]
cmd = "recorder"
args = ["Node", "-file", "u.out", "-precision", 15, "-node", 1, "-dof", 1, "disp"]
[[command]]
cmd = "integrator"
args = ["LoadControl", 0.25]
[[command]]
cmd = "analysis"
args = ["Static"]
[[command]]
cmd = "analyze"
args = [4]
"#;
    std::fs::write(dir.join("spring.toml"), model).unwrap();
    let o = seisfe(&["run", "spring.toml", "--quiet", "--out", "."], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let u = common::rows(&dir.join("u.out"));
    assert_eq!(u.len(), 4);
    for (k, r) in u.iter().enumerate() {
        let expect = 0.25 * (k + 1) as f64 * 10.0 / 250.0;
        assert!(
            (r[0] - expect).abs() < 1e-14,
            "step {k}: {} vs {expect}",
            r[0]
        );
    }
}

const HEAD: &str = "format = \"seisfe-model\"\nversion = 1\n";

/// `(name, file, line the error names, text the error must contain)`; files not starting
/// with `format` get the two header lines first, so their first `[[command]]` is line 3 (a
/// command's errors name the line of its table).
const BROKEN: &[(&str, &str, usize, &str)] = &[
    (
        "toml",
        "format = \"seisfe-model\"\nversion = 1\n[[command]\n",
        3,
        "TOML",
    ),
    (
        "format",
        "format = \"opensees\"\nversion = 1\n",
        1,
        "'format' must be",
    ),
    (
        "version",
        "format = \"seisfe-model\"\nversion = 7\n",
        2,
        "'version' 7",
    ),
    ("no-version", "format = \"seisfe-model\"\n", 1, "version"),
    (
        "key",
        "format = \"seisfe-model\"\nversion = 1\n[[command]]\ncmd = \"node\"\nargz = [1]\n",
        5,
        "argz",
    ),
    (
        "bool",
        "[[command]]\ncmd = \"node\"\nargs = [1, true]\n",
        3,
        "argument 2: a boolean",
    ),
    (
        "nested-list",
        "[[command]]\ncmd = \"node\"\nargs = [1, [[1.0]]]\n",
        3,
        "lists do not nest",
    ),
    (
        "inf",
        "[[command]]\ncmd = \"node\"\nargs = [1, inf]\n",
        3,
        "not a finite number",
    ),
    (
        "name",
        "[[command]]\ncmd = \"no de\"\n",
        3,
        "'no de' is not a command name",
    ),
    (
        "unknown",
        "[[command]]\ncmd = \"nodes\"\nargs = [1]\n",
        3,
        "unknown OpenSees command",
    ),
    (
        "before-model",
        "[[command]]\ncmd = \"node\"\nargs = [1, 0.0]\n",
        3,
        "no model defined yet",
    ),
    (
        "block",
        "[[command]]\ncmd = \"model\"\nargs = [\"basic\", \"-ndm\", 1]\nbody = []\n",
        3,
        "takes no body",
    ),
];

#[test]
fn broken_model_files_give_one_typed_line_and_exit_2() {
    let dir = common::scratch("native-broken");
    for (name, text, line, needle) in BROKEN {
        let text = if text.starts_with("format") {
            text.to_string()
        } else {
            // the header takes two lines
            format!("{HEAD}{text}")
        };
        let file = format!("{name}.toml");
        std::fs::write(dir.join(&file), &text).unwrap();
        for mode in ["run", "check"] {
            let o = seisfe(&[mode, &file], &dir);
            let err = common::stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{name} ({mode}): {err}");
            assert!(!err.contains("panicked"), "{name}: {err}");
            let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("error")).collect();
            assert_eq!(errors.len(), 1, "{name}: {err}");
            let at = format!("{file}:{line}: ");
            assert!(
                errors[0].contains(&at),
                "{name}: '{}' lacks '{at}'",
                errors[0]
            );
            assert!(
                errors[0].contains(needle),
                "{name}: '{}' lacks '{needle}'",
                errors[0]
            );
        }
    }
}
