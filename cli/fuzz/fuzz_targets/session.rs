//! Fuzzes the session (cli/src/session.rs) through its command table: random sequences of
//! OpenSees commands, drawn from valid model scripts (the preludes) and from every command
//! and registered component name, with words mutated into tags, NaN, infinities, huge and
//! negative numbers, options and missing or extra words. Every command either runs or fails
//! with a typed error naming a command; no panic, abort or hang, and no NaN or infinity in a
//! reply or in the model's response.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use seisfe_cli::session::END_BODY;
use seisfe_cli::{CliError, Registry, Reply, RunMode, Session};
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

/// Valid scripts (words as Tcl hands them to the session; `{}` is one empty word, `{a b}`
/// one word, a line `}` closes the open block).
const PRELUDES: &[&str] = &[
    // a 2D portal frame: fiber columns, elastic beam, gravity, then a ground motion
    "model basic -ndm 2 -ndf 3
node 1 0 0
node 2 0 3
node 3 4 3
node 4 4 0
fix 1 1 1 1
fix 4 1 1 1
mass 2 10 10 0
mass 3 10 10 0
uniaxialMaterial Steel02 1 420 200000 0.01 18 0.925 0.15
uniaxialMaterial Concrete01 2 -30 -0.002 -6 -0.005
uniaxialMaterial Elastic 3 1000
section Fiber 1 {}
patch rect 2 4 4 -0.2 -0.2 0.2 0.2
layer straight 1 3 0.0005 -0.17 -0.17 -0.17 0.17
fiber 0.17 0.17 0.0005 1
}
geomTransf PDelta 1
beamIntegration Lobatto 1 1 5
element forceBeamColumn 1 1 2 1 1
element dispBeamColumn 2 4 3 1 1
element elasticBeamColumn 3 2 3 0.1 30000 0.001 1
timeSeries Linear 1
pattern Plain 1 1 {}
load 2 0 -100 0
load 3 0 -100 0
}
recorder Node -file n.out -time -node 2 3 -dof 1 2 disp
recorder Element -file e.out -ele 1 force
system BandGeneral
numberer RCM
constraints Plain
test NormDispIncr 1e-8 10
algorithm Newton
integrator LoadControl 0.1
analysis Static
analyze 3
loadConst -time 0
timeSeries Path 2 -dt 0.01 -values {0 0.5 1 0.5 0 -0.5 -1 0}
pattern UniformExcitation 2 1 -accel 2
rayleigh 0.1 0 0 0.001
wipeAnalysis
integrator Newmark 0.5 0.25
analysis Transient",
    // an 8-story shear building of zeroLength springs
    "model basic -ndm 1 -ndf 1
node 0 0
node 1 0 -mass 1
node 2 0 -mass 1
node 3 0 -mass 1
fix 0 1
uniaxialMaterial Steel01 1 50 1000 0.05
uniaxialMaterial Hysteretic 2 40 0.04 60 0.1 -40 -0.04 -60 -0.1 0.8 0.2 0 0 0.5
uniaxialMaterial ElasticPP 3 1000 0.05
element zeroLength 1 0 1 -mat 1 -dir 1
element zeroLength 2 1 2 -mat 2 -dir 1
element zeroLength 3 2 3 -mat 3 -dir 1
timeSeries Trig 1 0 1 0.2
pattern UniformExcitation 1 1 -accel 1 -fact 9.81
recorder EnvelopeNode -file env.out -node 3 -dof 1 disp
recorder Drift -file d.out -iNode 0 -jNode 3 -dof 1 -perpDirn 1
rayleigh 0.2 0.002 0 0
test NormUnbalance 1e-6 15
algorithm KrylovNewton
integrator HHT 0.9
analysis Transient",
    // a 3D column and a truss
    "model basic -ndm 3 -ndf 6
node 1 0 0 0
node 2 0 0 3
node 3 2 0 3
fix 1 1 1 1 1 1 1
fix 3 1 1 1 0 0 0
uniaxialMaterial Elastic 1 200000
section Elastic 1 30000 0.1 0.001 0.001 12000 0.002
geomTransf Corotational 1 1 0 0
beamIntegration Legendre 1 1 3
element forceBeamColumn 1 1 2 1 1
element truss 2 2 3 0.01 1
timeSeries Constant 1
pattern Plain 1 1 {}
load 2 10 0 -50 0 0 0
sp 2 2 0.001
}
recorder Node -file r.out -node 1 -dof 1 3 reaction
test EnergyIncr 1e-12 20
algorithm NewtonLineSearch 0.8
integrator DisplacementControl 2 1 0.001
analysis Static",
];

/// Option and keyword words of the command table's usages.
const KEYWORDS: &[&str] = &[
    "-file",
    "-time",
    "-node",
    "-nodeRange",
    "-dof",
    "-ele",
    "-eleRange",
    "-iNode",
    "-jNode",
    "-perpDirn",
    "-timeSeries",
    "-precision",
    "-mat",
    "-dir",
    "-orient",
    "-mass",
    "-ndm",
    "-ndf",
    "-accel",
    "-fact",
    "-factor",
    "-dt",
    "-values",
    "-filePath",
    "-useLast",
    "-prependZero",
    "-startTime",
    "-initial",
    "-GJ",
    "-section",
    "-integration",
    "-rho",
    "-cMass",
    "-doRayleigh",
    "-tol",
    "-maxIter",
    "-release",
    "-const",
    "-disp",
    "-vel",
    "-min",
    "-max",
    "-strain",
    "-stress",
    "-fullGenLapack",
    "-findLargest",
    "-genBandArpack",
    "-dynamic",
    "-rayleigh",
    "-maxDim",
    "-lMass",
    "-shift",
    "-fileTime",
    "basic",
    "disp",
    "vel",
    "accel",
    "reaction",
    "force",
    "globalForce",
    "localForce",
    "basicForce",
    "deformation",
    "material",
    "section",
    "fiber",
    "stress",
    "strain",
    "tangent",
    "Linear",
    "PDelta",
    "Corotational",
    "Lobatto",
    "Legendre",
    "HingeRadau",
    "Plain",
    "UniformExcitation",
    "MultipleSupport",
    "Static",
    "Transient",
    "VariableTransient",
    "Newton",
    "ModifiedNewton",
    "KrylovNewton",
    "Broyden",
    "NewtonLineSearch",
    "LoadControl",
    "DisplacementControl",
    "Newmark",
    "HHT",
    "GeneralizedAlpha",
    "AlphaOS",
    "CentralDifference",
    "NormUnbalance",
    "NormDispIncr",
    "EnergyIncr",
    "BandGeneral",
    "ProfileSPD",
    "FullGeneral",
    "SparseGeneral",
    "FullSPD",
    "RCM",
    "Transformation",
    "Constant",
    "Path",
    "Trig",
    "rect",
    "quad",
    "circ",
    "straight",
    "beam",
    "bar",
    "element",
    "loadPattern",
    "recorders",
    "Node",
    "Element",
    "Drift",
    "EnvelopeNode",
    "rec.txt",
    "rec.AT2",
    "missing.txt",
    "x.out",
    "",
    "{",
    "abc",
    "1 2 3",
    "0 0.1 0.2 -0.1 0",
];

/// Numbers a script may hold, valid or not.
const NUMBERS: &[&str] = &[
    "nan",
    "NaN",
    "-nan",
    "inf",
    "-inf",
    "Infinity",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e-320",
    "0",
    "-0",
    "-1",
    "4294967295",
    "4294967296",
    "18446744073709551616",
    "9223372036854775807",
    "-2147483648",
    "1e20",
    "0x10",
    "1.5",
    "3",
    "0.5",
    "2",
    "0.001",
    "100",
    "-0.5",
    "1e6",
    "+3",
    "007",
    "1.",
    ".5",
    "1e",
    "--1",
    "1e-12",
    "-1e-12",
    "2e9",
    "65",
];

#[derive(Arbitrary, Debug)]
enum Word {
    Tag(u8),
    Int(i16),
    Float(f64),
    Number(u8),
    Keyword(u8),
    Name(u16),
}

#[derive(Arbitrary, Debug)]
enum Edit {
    Replace(u8, Word),
    Delete(u8),
    Insert(u8, Word),
    Truncate(u8),
}

#[derive(Arbitrary, Debug)]
enum Op {
    /// A line of a prelude, edited.
    Line(u16, Vec<Edit>),
    /// A command of the table with random words.
    Command(u8, Vec<Word>),
    /// `uniaxialMaterial`, `section` or `element` of a registered type with random words.
    Component(u8, u16, Vec<Word>),
    /// Closes the open block.
    EndBody,
}

#[derive(Arbitrary, Debug)]
struct Input {
    prelude: u8,
    prelude_edits: Vec<(u8, Edit)>,
    ops: Vec<Op>,
}

struct Env {
    registry: Arc<Registry>,
    dir: PathBuf,
    names: Vec<&'static str>,
    lines: Vec<Vec<String>>,
}

/// Words of a prelude line: whitespace-separated, `{...}` one word.
fn split(line: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut rest = line.trim();
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix('{') {
            let end = r.find('}').unwrap_or(r.len());
            words.push(r[..end].to_string());
            rest = r.get(end + 1..).unwrap_or("").trim_start();
        } else {
            let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
            words.push(rest[..end].to_string());
            rest = rest[end..].trim_start();
        }
    }
    words
}

fn env() -> &'static Env {
    static ENV: OnceLock<Env> = OnceLock::new();
    ENV.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("seisfe-fuzz-session-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("scratch folder");
        std::fs::write(dir.join("rec.txt"), "0 0.1 0.2\n0.1 -0.1 0\n").expect("record");
        std::fs::write(
            dir.join("rec.AT2"),
            "PEER\nx, 1/1/2000, y, 90\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=  4, DT= .01 SEC\n .1 .2 .1 0\n",
        )
        .expect("record");
        std::env::set_current_dir(&dir).expect("cd");
        let registry = Arc::new(Registry::builtin());
        let mut names: Vec<&'static str> =
            seisfe_cli::commands::table::COMMANDS.commands().iter().map(|c| c.name).collect();
        names.extend(registry.materials().iter().map(|e| e.name));
        names.extend(registry.sections().iter().map(|e| e.name));
        names.extend(registry.elements().iter().map(|e| e.name));
        let lines = PRELUDES.iter().flat_map(|p| p.lines()).map(split).collect();
        Env { registry, dir, names, lines }
    })
}

fn word(w: &Word, e: &Env) -> String {
    match *w {
        Word::Tag(t) => (t % 10).to_string(),
        Word::Int(i) => i.to_string(),
        Word::Float(f) => format!("{f:e}"),
        Word::Number(n) => NUMBERS[n as usize % NUMBERS.len()].to_string(),
        Word::Keyword(k) => KEYWORDS[k as usize % KEYWORDS.len()].to_string(),
        Word::Name(n) => e.names[n as usize % e.names.len()].to_string(),
    }
}

fn edit(words: &mut Vec<String>, ed: &Edit, e: &Env) {
    let at = |i: u8, n: usize| i as usize % n.max(1);
    match ed {
        Edit::Replace(i, w) if !words.is_empty() => {
            let k = at(*i, words.len());
            words[k] = word(w, e);
        }
        Edit::Delete(i) if !words.is_empty() => {
            words.remove(at(*i, words.len()));
        }
        Edit::Insert(i, w) => {
            let k = at(*i, words.len() + 1);
            words.insert(k, word(w, e));
        }
        Edit::Truncate(i) => words.truncate(at(*i, words.len() + 1)),
        _ => {}
    }
}

/// The command that an error names (every variant has one).
fn named(err: &CliError) -> &str {
    match err {
        CliError::Input { command, .. }
        | CliError::Model { command, .. }
        | CliError::Material { command, .. }
        | CliError::Setup { command, .. }
        | CliError::File { command, .. }
        | CliError::Motion { command, .. } => command,
    }
}

/// Runs one command with the harness's bounds: `analyze` at most 20 steps, `eigen` at most
/// 6 modes, `patch` and `layer` counts from 65 to 10^6 cut to 64 (the time a fuzz input may
/// take, not a limit of the library: larger counts reach the library's own limit).
/// `SEISFE_FUZZ_TRACE=1` prints the words of every command.
fn run(s: &mut Session, depth: &mut usize, mut words: Vec<String>) {
    if words.is_empty() {
        return;
    }
    if std::env::var_os("SEISFE_FUZZ_TRACE").is_some() {
        eprintln!("{words:?}");
    }
    let name = words.remove(0);
    if name == "}" {
        if *depth > 0 {
            *depth -= 1;
            let _ = s.dispatch(END_BODY, Vec::new());
        }
        return;
    }
    let bound = match name.as_str() {
        "analyze" => Some(20.0),
        "eigen" => Some(6.0),
        _ => None,
    };
    if let Some(max) = bound {
        for w in words.iter_mut() {
            if w.trim().parse::<f64>().is_ok_and(|v| v.abs() > max) {
                *w = max.to_string();
            }
        }
    }
    if name == "patch" || name == "layer" {
        for w in words.iter_mut() {
            if w.trim().parse::<f64>().is_ok_and(|v| v > 64.0 && v <= 1e6) {
                *w = "64".to_string();
            }
        }
    }
    match s.dispatch(&name, words) {
        Ok(Reply::Value(v)) => {
            for t in v.split_whitespace() {
                let bad = t.parse::<f64>().is_ok_and(|x| !x.is_finite());
                assert!(!bad, "{name}: non-finite value in the reply '{v}'");
            }
        }
        Ok(Reply::Body(_)) => *depth += 1,
        Err(err) => {
            assert!(!named(&err).is_empty(), "an error without a command: {err}");
            assert!(!err.to_string().is_empty());
        }
    }
    if let Some(d) = s.domain.as_ref() {
        assert!(
            d.displacements().iter().all(|u| u.is_finite()),
            "{name}: a non-finite displacement"
        );
        assert!(d.time().is_finite(), "{name}: non-finite time");
    }
}

fuzz_target!(|input: Input| {
    let e = env();
    let mode = RunMode {
        out_dir: e.dir.clone(),
        check_only: false,
        progress: false,
        record: false,
        registry: e.registry.clone(),
    };
    let mut s = Session::new(mode);
    let mut depth = 0;
    let starts: Vec<usize> = std::iter::once(0)
        .chain(PRELUDES.iter().scan(0, |n, p| {
            *n += p.lines().count();
            Some(*n)
        }))
        .collect();
    let which = input.prelude as usize % (PRELUDES.len() + 1);
    if which < PRELUDES.len() {
        for (k, line) in e.lines[starts[which]..starts[which + 1]].iter().enumerate() {
            let mut words = line.clone();
            for (at, ed) in &input.prelude_edits {
                if *at as usize == k {
                    edit(&mut words, ed, e);
                }
            }
            run(&mut s, &mut depth, words);
        }
    }
    for op in input.ops.iter().take(64) {
        let words = match op {
            Op::Line(l, edits) => {
                let mut words = e.lines[*l as usize % e.lines.len()].clone();
                for ed in edits {
                    edit(&mut words, ed, e);
                }
                words
            }
            Op::Command(c, ws) => {
                let table = seisfe_cli::commands::table::COMMANDS.commands();
                let mut words = vec![table[*c as usize % table.len()].name.to_string()];
                words.extend(ws.iter().map(|w| word(w, e)));
                words
            }
            Op::Component(kind, n, ws) => {
                let (cmd, list): (&str, Vec<&str>) = match kind % 3 {
                    0 => (
                        "uniaxialMaterial",
                        e.registry.materials().iter().map(|x| x.name).collect(),
                    ),
                    1 => (
                        "section",
                        e.registry.sections().iter().map(|x| x.name).collect(),
                    ),
                    _ => (
                        "element",
                        e.registry.elements().iter().map(|x| x.name).collect(),
                    ),
                };
                let mut words = vec![cmd.to_string(), list[*n as usize % list.len()].to_string()];
                words.extend(ws.iter().map(|w| word(w, e)));
                words
            }
            Op::EndBody => vec!["}".to_string()],
        };
        run(&mut s, &mut depth, words);
    }
    while depth > 0 {
        depth -= 1;
        let _ = s.dispatch(END_BODY, Vec::new());
    }
    let _ = s.wipe();
});
