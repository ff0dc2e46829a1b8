//! `recorder Node|EnvelopeNode|Drift|Element|EnvelopeElement` writing OpenSees's text format: one line per
//! committed step, values separated by spaces, the time first with `-time`; flushed after
//! every line so a crashed or stopped run keeps what was committed.

use crate::args::Args;
use crate::commands::envelope::Envelope;
use crate::error::CliError;
use crate::session::{Reply, Session};
use seisfe::kernel::{Domain, EleTag, NodeTag, Response, TimeSeries};
use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// What a node recorder reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeResponse {
    /// `disp`.
    Disp,
    /// `vel`.
    Vel,
    /// `accel` (relative; total with `-timeSeries`).
    Accel,
    /// `reaction`: without inertia and damping forces, as OpenSees.
    Reaction,
    /// `reactionIncInertia`: with the inertia and damping forces.
    ReactionIncInertia,
}

/// Reads one node value.
pub fn node_value(
    d: &Domain,
    what: NodeResponse,
    node: NodeTag,
    dof: usize,
) -> Result<f64, seisfe::kernel::ModelError> {
    match what {
        NodeResponse::Disp => d.node_disp(node, dof),
        NodeResponse::Vel => d.node_vel(node, dof),
        NodeResponse::Accel => d.node_accel(node, dof),
        NodeResponse::Reaction => d.node_reaction(node, dof),
        NodeResponse::ReactionIncInertia => d.node_reaction_dynamic(node, dof),
    }
}

/// Appends `v` to `out` as C's `%.{precision}g` (OpenSees's stream output): the `%e` form
/// rounded to `precision` significant digits decides the style (exponent `X < -4` or
/// `X >= precision`: exponential, else fixed), trailing zeros removed; no allocation.
pub fn write_g(out: &mut String, v: f64, precision: usize) {
    use std::fmt::Write;
    if v == 0.0 {
        out.push('0');
        return;
    }
    if !v.is_finite() {
        let _ = write!(out, "{v}");
        return;
    }
    let p = precision.max(1);
    let start = out.len();
    // the common case formats once: the style from the exponent of `v`, kept when the
    // rounding to `p` digits leaves that exponent unchanged
    let estimate = v.abs().log10().floor() as i32;
    if (-4..p as i32).contains(&estimate) {
        let decimals = (p as i32 - 1 - estimate) as usize;
        let _ = write!(out, "{v:.decimals$}");
        if fixed_exponent(&out[start..]) == Some(estimate) {
            let end = trimmed_end(out, start, out.len());
            out.truncate(end);
            return;
        }
        out.truncate(start);
    }
    let _ = write!(out, "{:.*e}", p - 1, v);
    let e_at = out[start..].rfind('e').map_or(out.len(), |i| start + i);
    let exp: i32 = out[e_at + 1..].parse().unwrap_or(0);
    if exp < -4 || exp >= p as i32 {
        let mantissa_end = trimmed_end(out, start, e_at);
        out.truncate(mantissa_end);
        let _ = write!(out, "e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs());
    } else {
        out.truncate(start);
        let decimals = (p as i32 - 1 - exp).max(0) as usize;
        let _ = write!(out, "{v:.decimals$}");
        let end = trimmed_end(out, start, out.len());
        out.truncate(end);
    }
}

/// The decimal exponent of the first significant digit of a fixed-notation number
/// (`"-123.4"`: 2, `"0.0012"`: -3), `None` for zero.
fn fixed_exponent(s: &str) -> Option<i32> {
    let digits = s.trim_start_matches('-');
    let (int, frac) = digits.split_once('.').unwrap_or((digits, ""));
    let int = int.trim_start_matches('0');
    if !int.is_empty() {
        return Some(int.len() as i32 - 1);
    }
    frac.find(|c: char| c != '0').map(|k| -(k as i32) - 1)
}

/// The end of `out[start..end]` without the trailing zeros of its fraction (and the point
/// when nothing is left after it).
fn trimmed_end(out: &str, start: usize, end: usize) -> usize {
    let s = &out[start..end];
    if !s.contains('.') {
        return end;
    }
    start + s.trim_end_matches('0').trim_end_matches('.').len()
}

/// A text output file.
#[derive(Debug)]
pub struct Output {
    path: PathBuf,
    writer: BufWriter<File>,
    precision: usize,
    /// The line being formatted (reused).
    text: String,
}

impl Output {
    /// Creates (truncates) the file, or with `keep` opens it at its end (fast-forwarding
    /// to a checkpoint, which cuts it to its length at the checkpoint's step).
    fn create(path: PathBuf, precision: usize, keep: bool) -> Result<Self, CliError> {
        let opened = if keep {
            std::fs::OpenOptions::new()
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .and_then(|mut f| f.seek(SeekFrom::End(0)).map(|_| f))
        } else {
            File::create(&path)
        };
        let file = opened.map_err(|e| CliError::File {
            command: "recorder".into(),
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(Self {
            path,
            writer: BufWriter::new(file),
            precision,
            text: String::new(),
        })
    }

    fn line(&mut self, values: &[f64]) -> Result<(), CliError> {
        self.text.clear();
        for (k, &v) in values.iter().enumerate() {
            if k > 0 {
                self.text.push(' ');
            }
            write_g(&mut self.text, v, self.precision);
        }
        self.text.push('\n');
        self.writer
            .write_all(self.text.as_bytes())
            .and_then(|_| self.writer.flush())
            .map_err(|e| CliError::File {
                command: "recorder".into(),
                path: self.path.display().to_string(),
                message: e.to_string(),
            })
    }
}

/// What a recorder samples.
#[derive(Debug)]
pub enum Source {
    /// Node values at `(node, dof)` pairs; `series` added (total acceleration).
    Node {
        /// Quantity.
        what: NodeResponse,
        /// Columns.
        columns: Vec<(NodeTag, usize)>,
        /// `-timeSeries`: added to every value.
        series: Option<Box<dyn TimeSeries>>,
    },
    /// Drift `(u_j - u_i) / L` per pair.
    Drift {
        /// `(i, j, 1/L)`.
        pairs: Vec<(NodeTag, NodeTag, f64)>,
        /// DOF (0-based).
        dof: usize,
    },
    /// Element responses; `pick` selects one entry of each element's vector.
    Element {
        /// Elements.
        elements: Vec<EleTag>,
        /// The query.
        query: Response,
        /// Index into the response vector (e.g. `stress` of `material k`).
        pick: Option<usize>,
    },
}

impl Source {
    fn sample(&self, d: &Domain) -> Result<Vec<f64>, CliError> {
        let model = |source| CliError::Model {
            command: "recorder".into(),
            source,
        };
        let mut out = Vec::new();
        match self {
            Source::Node {
                what,
                columns,
                series,
            } => {
                let add = series.as_ref().map(|s| s.factor(d.time())).unwrap_or(0.0);
                for &(n, dof) in columns {
                    out.push(node_value(d, *what, n, dof).map_err(model)? + add);
                }
            }
            Source::Drift { pairs, dof } => {
                for &(i, j, inv_l) in pairs {
                    let ui = d.node_disp(i, *dof).map_err(model)?;
                    let uj = d.node_disp(j, *dof).map_err(model)?;
                    out.push((uj - ui) * inv_l);
                }
            }
            Source::Element {
                elements,
                query,
                pick,
            } => {
                for &e in elements {
                    let r = d
                        .element(e)
                        .map_err(model)?
                        .response(query)
                        .ok_or_else(|| {
                            CliError::input(
                                "recorder Element",
                                format!("{e} does not answer {query:?}"),
                            )
                        })?;
                    match pick {
                        Some(k) => out.push(r.get(*k).copied().unwrap_or(f64::NAN)),
                        None => out.extend(r),
                    }
                }
            }
        }
        Ok(out)
    }
}

/// A recorder in a checkpoint: its file, the file's length and its envelope.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RecorderState {
    /// The file.
    pub path: PathBuf,
    /// Its length in bytes at the checkpoint's step.
    pub len: u64,
    /// The envelope so far (`EnvelopeNode`, `EnvelopeElement`).
    pub envelope: Option<Envelope>,
}

/// One recorder.
#[derive(Debug)]
pub struct OsRecorder {
    source: Source,
    output: Output,
    time: bool,
    /// `EnvelopeNode`, `EnvelopeElement`: written on close.
    envelope: Option<Envelope>,
}

impl OsRecorder {
    /// Records the committed state.
    pub fn record(&mut self, d: &Domain) -> Result<(), CliError> {
        let values = self.source.sample(d)?;
        match self.envelope.as_mut() {
            Some(env) => {
                env.update(d.time(), &values);
                Ok(())
            }
            None => {
                let mut row = Vec::with_capacity(values.len() + 1);
                if self.time {
                    row.push(d.time());
                }
                row.extend(values);
                self.output.line(&row)
            }
        }
    }

    /// The state to keep in a checkpoint (the file flushed).
    pub fn checkpoint_state(&mut self) -> Result<RecorderState, CliError> {
        let out = &mut self.output;
        let io = |e: std::io::Error| CliError::File {
            command: "recorder".into(),
            path: out.path.display().to_string(),
            message: e.to_string(),
        };
        out.writer.flush().map_err(io)?;
        let len = out.writer.get_ref().metadata().map_err(io)?.len();
        Ok(RecorderState {
            path: out.path.clone(),
            len,
            envelope: self.envelope.clone(),
        })
    }

    /// Restores a checkpoint's state: the file cut to its length then, the envelope.
    pub fn restore_checkpoint(&mut self, st: &RecorderState) -> Result<(), CliError> {
        let out = &mut self.output;
        // the folder may differ (`--out`), the file is the same
        if out.path.file_name() != st.path.file_name() {
            return Err(CliError::input(
                "recorder",
                format!(
                    "the checkpoint's recorder writes '{}', the script's '{}'",
                    st.path.display(),
                    out.path.display()
                ),
            ));
        }
        let io = |e: std::io::Error| CliError::File {
            command: "recorder".into(),
            path: out.path.display().to_string(),
            message: e.to_string(),
        };
        out.writer.flush().map_err(io)?;
        let file = out.writer.get_mut();
        if file.metadata().map_err(io)?.len() < st.len {
            return Err(CliError::input(
                "recorder",
                format!(
                    "'{}' is shorter than at the checkpoint ({} bytes)",
                    out.path.display(),
                    st.len
                ),
            ));
        }
        file.set_len(st.len).map_err(io)?;
        out.writer.seek(SeekFrom::Start(st.len)).map_err(io)?;
        self.envelope.clone_from(&st.envelope);
        Ok(())
    }

    /// Writes what is kept to the end (the three envelope lines).
    pub fn close(mut self) -> Result<(), CliError> {
        if let Some(env) = self.envelope.take() {
            for r in env.rows() {
                self.output.line(&r)?;
            }
        }
        Ok(())
    }
}

fn range(a: &mut Args) -> Result<Vec<u32>, CliError> {
    let (lo, hi) = (a.tag("start")?, a.tag("end")?);
    if hi < lo {
        return Err(a.error(format!("empty range {lo}..{hi}")));
    }
    Ok((lo..=hi).collect())
}

/// The element response that the words of `recorder Element ...` or `eleResponse` ask for,
/// with the component picked out of a material or fiber response (stress, strain, tangent).
pub(crate) fn response_of(
    words: &[String],
    a: &Args,
) -> Result<(Response, Option<usize>), CliError> {
    let w: Vec<&str> = words.iter().map(String::as_str).collect();
    let index = |s: &str| -> Result<usize, CliError> {
        match s.parse::<usize>() {
            Ok(k) if k >= 1 => Ok(k - 1),
            _ => Err(a.error(format!("expected a 1-based number, got '{s}'"))),
        }
    };
    let pick = |s: Option<&&str>| -> Result<Option<usize>, CliError> {
        match s.copied() {
            None => Ok(None),
            Some("stress" | "force" | "forces") => Ok(Some(0)),
            Some("strain" | "deformation" | "deformations") => Ok(Some(1)),
            Some("tangent") => Ok(Some(2)),
            Some(other) => Err(a.error(format!("unknown response '{other}'"))),
        }
    };
    Ok(match w.as_slice() {
        ["force" | "forces" | "globalForce" | "globalForces"] => (Response::GlobalForce, None),
        ["localForce" | "localForces"] => (Response::LocalForce, None),
        // the basic forces (N, Mi, Mj in 2D), not the local end forces, as OpenSees
        ["basicForce" | "basicForces"] => (Response::Named("basicForce".into()), None),
        ["deformation" | "deformations" | "basicDeformation" | "basicDeformations"] => {
            (Response::Deformation, None)
        }
        ["material", k, rest @ ..] => {
            (Response::Material { index: index(k)? }, pick(rest.first())?)
        }
        ["section", k, "force" | "forces"] => (Response::SectionForce { point: index(k)? }, None),
        ["section", k, "deformation" | "deformations"] => {
            (Response::SectionDeformation { point: index(k)? }, None)
        }
        ["section", k, "fiber", y, z, rest @ ..] => {
            let num = |s: &str| {
                s.parse::<f64>()
                    .map_err(|_| a.error(format!("fiber coordinate '{s}' is not a number")))
            };
            let q = Response::Fiber {
                point: index(k)?,
                y: num(y)?,
                z: num(z)?,
            };
            (q, pick(rest.first())?)
        }
        [] => return Err(a.error("missing the response (e.g. 'force')")),
        _ => (Response::Named(words.join(" ")), None),
    })
}

/// Resolves a recorder path against the output folder.
pub fn output_path(out_dir: &Path, file: &str) -> PathBuf {
    let p = Path::new(file);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        out_dir.join(p)
    }
}

/// `recorder Node|EnvelopeNode|Drift|Element -file f <-time> ...`.
pub fn recorder(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("type")?;
    a.rename(format!("recorder {kind}"));
    if kind == "plot" || kind == "display" {
        return Ok(crate::commands::info::window_recorder(s, &kind));
    }
    s.domain(a.command())?;
    s.flush_pattern()?;
    let (mut file, mut time, mut precision) = (None, false, 6);
    let (mut nodes, mut dofs, mut elements) = (Vec::new(), Vec::new(), Vec::new());
    let (mut inodes, mut jnodes, mut perp) = (Vec::new(), Vec::new(), None);
    let mut series = None;
    let mut response = Vec::new();
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-file" => file = Some(a.word("fileName")?),
            // OpenSees reads `-load` as `-time`
            "-time" | "-load" => time = true,
            "-precision" => precision = a.usize("precision")?,
            "-node" => nodes = a.tags("nodeTag")?,
            "-nodeRange" => nodes = range(a)?,
            "-dof" => dofs = a.tags("dof")?,
            "-ele" => elements = a.tags("eleTag")?,
            "-eleRange" => elements = range(a)?,
            "-iNode" => inodes = a.tags("iNode")?,
            "-jNode" => jnodes = a.tags("jNode")?,
            "-perpDirn" => perp = Some(a.usize("perpDirn")?),
            "-timeSeries" => {
                let t = a.tag("tsTag")?;
                series = Some(
                    s.series
                        .get(&t)
                        .cloned()
                        .ok_or_else(|| a.error(format!("timeSeries {t} is not defined")))?,
                );
            }
            "-closeOnWrite" => {}
            "-xml" | "-binary" | "-tcp" | "-dT" | "-region" | "-fileCSV" => {
                return Err(a.error(format!("option '{opt}' is not supported yet")))
            }
            w if w.starts_with('-') => return Err(a.unknown_option(w)),
            _ => {
                response.push(opt.clone());
                while let Some(w) = a.opt_word() {
                    response.push(w);
                }
            }
        }
    }
    let file = file.ok_or_else(|| a.error("missing -file (only file output is supported)"))?;
    let d = s.domain(a.command())?;
    let model = |source| CliError::Model {
        command: a.command().to_string(),
        source,
    };
    let dof0 = |dofs: &[u32]| -> Result<Vec<usize>, CliError> {
        dofs.iter()
            .map(|&x| {
                if x == 0 {
                    Err(a.error("DOFs are 1-based"))
                } else {
                    Ok(x as usize - 1)
                }
            })
            .collect()
    };
    let source = match kind.as_str() {
        "Node" | "EnvelopeNode" => {
            let what = match response.first().map(String::as_str) {
                Some("disp") => NodeResponse::Disp,
                Some("vel") => NodeResponse::Vel,
                Some("accel") => NodeResponse::Accel,
                Some("reaction") => NodeResponse::Reaction,
                Some("reactionIncInertia") => NodeResponse::ReactionIncInertia,
                Some(other) => return Err(a.error(format!("unknown response '{other}'"))),
                None => {
                    return Err(a.error(
                        "missing the response (disp, vel, accel, reaction, reactionIncInertia)",
                    ))
                }
            };
            if response.len() > 1 {
                return Err(a.error(format!("unexpected argument '{}'", response[1])));
            }
            if nodes.is_empty() || dofs.is_empty() {
                return Err(a.error("needs -node and -dof"));
            }
            let mut columns = Vec::new();
            for &n in &nodes {
                for &dof in &dof0(&dofs)? {
                    node_value(d, what, NodeTag(n), dof).map_err(model)?;
                    columns.push((NodeTag(n), dof));
                }
            }
            Source::Node {
                what,
                columns,
                series,
            }
        }
        "Drift" => {
            if inodes.len() != jnodes.len() || inodes.is_empty() {
                return Err(a.error("needs as many -iNode as -jNode tags (at least one)"));
            }
            let dof = *dof0(&dofs)?.first().ok_or_else(|| a.error("needs -dof"))?;
            let perp = perp.ok_or_else(|| a.error("needs -perpDirn"))?;
            let mut pairs = Vec::new();
            for (&i, &j) in inodes.iter().zip(&jnodes) {
                let ci = d.coords(NodeTag(i)).map_err(model)?;
                let cj = d.coords(NodeTag(j)).map_err(model)?;
                let k = perp
                    .checked_sub(1)
                    .filter(|&k| k < ci.len())
                    .ok_or_else(|| {
                        a.error(format!("-perpDirn {perp} is not a coordinate of the model"))
                    })?;
                let l = (cj[k] - ci[k]).abs();
                if l == 0.0 {
                    return Err(a.error(format!(
                        "nodes {i} and {j} have the same coordinate in -perpDirn {perp}"
                    )));
                }
                node_value(d, NodeResponse::Disp, NodeTag(i), dof).map_err(model)?;
                node_value(d, NodeResponse::Disp, NodeTag(j), dof).map_err(model)?;
                pairs.push((NodeTag(i), NodeTag(j), 1.0 / l));
            }
            Source::Drift { pairs, dof }
        }
        "Element" | "EnvelopeElement" => {
            if elements.is_empty() {
                return Err(a.error("needs -ele or -eleRange"));
            }
            let (query, pick) = response_of(&response, a)?;
            let elements: Vec<EleTag> = elements.into_iter().map(EleTag).collect();
            for &e in &elements {
                if d.element(e).map_err(model)?.response(&query).is_none() {
                    return Err(a.error(format!("{e} does not answer '{}'", response.join(" "))));
                }
            }
            Source::Element {
                elements,
                query,
                pick,
            }
        }
        other => {
            return Err(CliError::input(
                "recorder",
                format!("unknown or unsupported recorder type '{other}'"),
            ))
        }
    };
    let envelope = kind.starts_with("Envelope").then(|| Envelope::new(time));
    if s.mode.check_only {
        // `seisfe check`: the recorder is validated, no file is written
        return Ok(Reply::empty());
    }
    let keep = s.checkpoint.as_ref().is_some_and(|c| c.fast_forwarding());
    let output = Output::create(output_path(&s.mode.out_dir, &file), precision, keep)?;
    s.recorders.push(OsRecorder {
        source,
        output,
        time,
        envelope,
    });
    Ok(Reply::empty())
}

/// Records every recorder for the committed state.
pub fn record_all(s: &mut Session) -> Result<(), CliError> {
    let Some(d) = s.domain.as_ref() else {
        return Ok(());
    };
    for r in &mut s.recorders {
        r.record(d)?;
    }
    Ok(())
}

/// `record`: records the current state now.
pub fn record_now(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    record_all(s)?;
    Ok(Reply::empty())
}

#[cfg(test)]
mod format_tests {
    use super::write_g;

    /// Against C's `printf("%.*g")` (the strings Python's `'%.*g' % (p, v)` prints),
    /// including the values whose rounding moves the exponent (`999999.5`, `-9.99999999e-5`,
    /// `99.99999`).
    #[test]
    fn write_g_formats_as_c_printf() {
        let cases: [(f64, usize, &str); 15] = [
            (1234567.0, 6, "1.23457e+06"),
            (0.0001, 6, "0.0001"),
            (0.00001234, 6, "1.234e-05"),
            (999999.5, 6, "1e+06"),
            (100.0, 6, "100"),
            (-2.5, 6, "-2.5"),
            (1e-5, 6, "1e-05"),
            (123.456, 12, "123.456"),
            (0.1 + 0.2, 16, "0.3"),
            (-9.99999999e-5, 3, "-0.0001"),
            (6.02214076e23, 12, "6.02214076e+23"),
            (1.0 / 3.0, 12, "0.333333333333"),
            (2f64.powi(-30), 6, "9.31323e-10"),
            (99.99999, 5, "100"),
            (0.0, 6, "0"),
        ];
        let mut out = String::new();
        for (v, p, expected) in cases {
            out.clear();
            write_g(&mut out, v, p);
            assert_eq!(out, expected, "{v} at precision {p}");
        }
        // appends
        out.clear();
        write_g(&mut out, 1.5, 6);
        out.push(' ');
        write_g(&mut out, -0.25, 6);
        assert_eq!(out, "1.5 -0.25");
    }
}
