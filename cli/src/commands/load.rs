//! `timeSeries Constant|Linear|Path|Trig`, `pattern Plain|UniformExcitation|MultipleSupport`,
//! `load`, `sp`, `groundMotion`, `imposedMotion`, `rayleigh`.

use crate::args::Args;
use crate::commands::path_time::PathTimeSeries;
use crate::error::{CliError, Context};
use crate::session::{PendingPattern, Reply, Session};
use seisfe::kernel::{
    ConstantSeries, FnSeries, LinearSeries, LoadPattern, ModalDamping, Modes, NodeTag, PathSeries,
    Rayleigh, TimeSeries, TrigSeries,
};

/// Whitespace-separated numbers of a file (OpenSees `-filePath`).
pub fn read_numbers(path: &str, command: &str) -> Result<Vec<f64>, CliError> {
    let file_err = |message: String| CliError::File {
        command: command.to_string(),
        path: path.to_string(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| file_err(e.to_string()))?;
    text.split_whitespace()
        .map(|w| {
            w.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| file_err(format!("'{w}' is not a finite number")))
        })
        .collect()
}

/// A Tcl list of numbers given as one word (`-values {...}`, `-time {...}`).
fn number_list(a: &mut Args, what: &str) -> Result<Vec<f64>, CliError> {
    let list = a.word(what)?;
    list.split_whitespace()
        .map(|w| {
            w.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| a.error(format!("-{what}: '{w}' is not a finite number")))
        })
        .collect()
}

/// Parses a series after its type word: `Constant|Linear <-factor f>`,
/// `Path (-dt dt | -time {...} | -fileTime f) (-values {...} | -filePath f) <-factor f>
/// <-startTime t0> <-useLast> <-prependZero>`,
/// `Trig tStart tEnd period <-factor f> <-shift phi>`.
fn series(kind: &str, a: &mut Args) -> Result<Box<dyn TimeSeries>, CliError> {
    let cmd = a.command().to_string();
    match kind {
        "Constant" | "ConstantSeries" | "Linear" | "LinearSeries" => {
            let mut factor = 1.0;
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-factor" => factor = a.f64("factor")?,
                    other => return Err(a.unknown_option(other)),
                }
            }
            Ok(if kind.starts_with("Constant") {
                Box::new(ConstantSeries(factor))
            } else {
                Box::new(LinearSeries(factor))
            })
        }
        "Path" | "Series" => {
            let (mut dt, mut times, mut values) = (None, None, None);
            let (mut factor, mut start, mut use_last, mut prepend_zero) = (1.0, 0.0, false, false);
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-dt" => dt = Some(a.f64("dt")?),
                    "-values" => values = Some(number_list(a, "values")?),
                    "-time" => times = Some(number_list(a, "time")?),
                    "-filePath" => values = Some(read_numbers(&a.word("filePath")?, &cmd)?),
                    "-fileTime" => times = Some(read_numbers(&a.word("fileTime")?, &cmd)?),
                    "-factor" => factor = a.f64("factor")?,
                    "-startTime" | "-tStart" => start = a.f64("startTime")?,
                    "-useLast" => use_last = true,
                    "-prependZero" => prepend_zero = true,
                    other => return Err(a.unknown_option(other)),
                }
            }
            let mut values = values.ok_or_else(|| a.error("missing -values or -filePath"))?;
            match (dt, times) {
                (Some(_), Some(_)) => Err(a.error("give -dt or -time/-fileTime, not both")),
                (None, None) => Err(a.error("missing -dt or -time/-fileTime")),
                (None, Some(times)) => {
                    if prepend_zero {
                        return Err(a.error("-prependZero with -time is not supported yet"));
                    }
                    let p = PathTimeSeries::new(times, values, factor, start, use_last);
                    Ok(Box::new(p.ctx(&cmd)?))
                }
                (Some(dt), None) => {
                    if use_last {
                        return Err(a.error("-useLast with -dt is not supported yet"));
                    }
                    if prepend_zero {
                        values.insert(0, 0.0);
                    }
                    let p = PathSeries::new(dt, values, factor).ctx(&cmd)?;
                    Ok(Box::new(p.with_start_time(start)))
                }
            }
        }
        "Trig" | "Sine" => {
            let (t0, t1, period) = (a.f64("tStart")?, a.f64("tEnd")?, a.f64("period")?);
            let (mut factor, mut shift) = (1.0, 0.0);
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-factor" => factor = a.f64("factor")?,
                    "-shift" => shift = a.f64("shift")?,
                    "-zeroShift" => return Err(a.error("option '-zeroShift' is not supported yet")),
                    other => return Err(a.unknown_option(other)),
                }
            }
            let mut t = TrigSeries::new(t0, t1, period, factor).ctx(&cmd)?;
            t.phase = shift;
            Ok(Box::new(t))
        }
        other => Err(a.error(format!("unknown or unsupported time series type '{other}'"))),
    }
}

/// `timeSeries type tag args...`.
pub fn time_series(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("seriesType")?;
    let tag = a.tag("tag")?;
    a.rename(format!("timeSeries {kind} {tag}"));
    let ts = series(&kind, a)?;
    if s.series.insert(tag, ts).is_some() {
        return Err(a.error(format!("timeSeries {tag} is already defined")));
    }
    Ok(Reply::empty())
}

/// A series given by tag, or inline (the old `"Series -dt .. -filePath .."` string, `Linear`).
fn series_ref(s: &Session, word: &str, a: &Args) -> Result<Box<dyn TimeSeries>, CliError> {
    if let Ok(tag) = word.parse::<u32>() {
        return s
            .series
            .get(&tag)
            .cloned()
            .ok_or_else(|| a.error(format!("timeSeries {tag} is not defined")));
    }
    let words: Vec<String> = word.split_whitespace().map(str::to_string).collect();
    let Some((kind, rest)) = words.split_first() else {
        return Err(a.error("empty time series"));
    };
    let mut inner = Args::new(a.command().to_string(), rest.to_vec());
    let ts = series(kind, &mut inner)?;
    Ok(ts)
}

fn scaled(series: Box<dyn TimeSeries>, factor: f64) -> Box<dyn TimeSeries> {
    if factor == 1.0 {
        return series;
    }
    Box::new(FnSeries::new("scaled series", move |t| {
        factor * series.factor(t)
    }))
}

/// `pattern Plain tag tsTag { loads }` / `pattern UniformExcitation tag dir -accel tsTag <-fact f>`.
pub fn pattern(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("patternType")?;
    let tag = a.tag("patternTag")?;
    a.rename(format!("pattern {kind} {tag}"));
    s.domain(a.command())?;
    s.flush_pattern()?;
    match kind.as_str() {
        "Plain" => {
            let series = series_ref(s, &a.word("tsTag")?, a)?;
            let mut body = None;
            while let Some(w) = a.opt_word() {
                match w.as_str() {
                    "-fact" | "-factor" => {
                        return Err(a.error(format!("option '{w}' is not supported yet")))
                    }
                    _ if a.is_empty() => body = Some(w),
                    other => return Err(a.unknown_option(other)),
                }
            }
            s.pending = Some(PendingPattern {
                tag,
                series,
                loads: Vec::new(),
                constant_loads: Vec::new(),
            });
            Ok(body.map(Reply::Body).unwrap_or_else(Reply::empty))
        }
        "UniformExcitation" => {
            let ndf = s.domain(a.command())?.ndf();
            let dir = a.dof("dir", ndf)?;
            let (mut accel, mut fact) = (None, 1.0);
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-accel" => accel = Some(series_ref(s, &a.word("tsTag")?, a)?),
                    "-fact" => fact = a.f64("fact")?,
                    "-vel0" | "-disp" | "-vel" => {
                        return Err(a.error(format!("option '{opt}' is not supported yet")))
                    }
                    other => return Err(a.unknown_option(other)),
                }
            }
            let accel = accel.ok_or_else(|| a.error("missing -accel"))?;
            let p = LoadPattern::UniformExcitation {
                tag,
                dir,
                accel: scaled(accel, fact),
            };
            let cmd = a.command().to_string();
            s.domain(&cmd)?.add_pattern(p).ctx(&cmd)?;
            Ok(Reply::empty())
        }
        "MultipleSupport" => {
            let body = a.word("{ groundMotion ... imposedMotion ... }")?;
            a.finish()?;
            s.multiple_support = Some(tag);
            Ok(Reply::Body(body))
        }
        other => Err(CliError::input(
            "pattern",
            format!("unknown or unsupported pattern type '{other}'"),
        )),
    }
}

/// A support motion of `pattern MultipleSupport` (OpenSees `groundMotion tag Plain`): the
/// displacement series, with optional velocity and acceleration series (otherwise
/// differentiated from the displacement), all scaled by `-fact`.
#[derive(Clone, Debug)]
pub struct GroundMotion {
    disp: Box<dyn TimeSeries>,
    vel: Option<Box<dyn TimeSeries>>,
    accel: Option<Box<dyn TimeSeries>>,
    factor: f64,
}

/// `groundMotion gmTag Plain -disp tsTag <-vel tsTag> <-accel tsTag> <-fact f>` inside
/// `pattern MultipleSupport`.
pub fn ground_motion(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let tag = a.tag("gmTag")?;
    a.rename(format!("groundMotion {tag}"));
    if s.multiple_support.is_none() {
        return Err(a.error("no open 'pattern MultipleSupport' for the ground motion"));
    }
    let kind = a.word("gmType")?;
    if kind != "Plain" {
        return Err(a.error(format!(
            "ground motion type '{kind}' is not supported yet (Plain is)"
        )));
    }
    let (mut disp, mut vel, mut accel, mut factor) = (None, None, None, 1.0);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-disp" => disp = Some(series_ref(s, &a.word("tsTag")?, a)?),
            "-vel" => vel = Some(series_ref(s, &a.word("tsTag")?, a)?),
            "-accel" => accel = Some(series_ref(s, &a.word("tsTag")?, a)?),
            "-fact" | "-factor" => factor = a.f64("fact")?,
            "-int" => {
                return Err(
                    a.error("option '-int' is not supported yet: give the displacement with -disp")
                )
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    let disp = disp
        .ok_or_else(|| a.error("missing -disp (integrating -accel alone is not supported yet)"))?;
    s.ground_motions.insert(
        tag,
        GroundMotion {
            disp,
            vel,
            accel,
            factor,
        },
    );
    Ok(Reply::empty())
}

/// `imposedMotion nodeTag dof gmTag` inside `pattern MultipleSupport`: the DOF follows the
/// ground motion's displacement (a prescribed-motion single-point constraint).
pub fn imposed_motion(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let node = a.tag("nodeTag")?;
    let ndf = s.domain(a.command())?.ndf();
    let dof = a.dof("dof", ndf)?;
    let gm = a.tag("gmTag")?;
    a.finish()?;
    let cmd = format!("imposedMotion {node} {} {gm}", dof + 1);
    if s.multiple_support.is_none() {
        return Err(CliError::input(
            &cmd,
            "no open 'pattern MultipleSupport' for the imposed motion",
        ));
    }
    let m = s
        .ground_motions
        .get(&gm)
        .cloned()
        .ok_or_else(|| CliError::input(&cmd, format!("groundMotion {gm} is not defined")))?;
    s.domain(&cmd)?
        .prescribe(NodeTag(node), dof, m.factor, m.disp, m.vel, m.accel)
        .ctx(&cmd)?;
    Ok(Reply::empty())
}

/// `load nodeTag v1 ... v_ndf <-const> <-pattern tag>` inside (or after) `pattern Plain`.
pub fn load(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let node = a.tag("nodeTag")?;
    let values = a.numbers("load value")?;
    let mut constant = false;
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-const" => constant = true,
            _ => return Err(a.error(format!("option '{opt}' is not supported yet"))),
        }
    }
    let d = s.domain("load")?;
    let l = d
        .nodal_load(NodeTag(node), &values)
        .ctx(&format!("load {node}"))?;
    match s.pending.as_mut() {
        Some(p) if constant => {
            p.constant_loads.push(l);
            Ok(Reply::empty())
        }
        Some(p) => {
            p.loads.push(l);
            Ok(Reply::empty())
        }
        None => Err(a.error("no open 'pattern Plain' to add the load to")),
    }
}

/// `sp nodeTag dof value` inside `pattern Plain`: the DOF follows `value` times the
/// pattern's series.
pub fn sp(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let node = a.tag("nodeTag")?;
    let dof_1 = a.usize("dof")?;
    let value = a.f64("value")?;
    if let Some(opt) = a.opt_word() {
        return Err(a.error(format!("option '{opt}' is not supported yet")));
    }
    let series = match s.pending.as_ref() {
        Some(p) => p.series.clone(),
        None => return Err(a.error("no open 'pattern Plain' for the sp constraint")),
    };
    if dof_1 == 0 {
        return Err(a.error("dof is 1-based"));
    }
    s.domain("sp")?
        .prescribe(NodeTag(node), dof_1 - 1, value, series, None, None)
        .ctx(&format!("sp {node}"))?;
    Ok(Reply::empty())
}

/// `modalDamping factor <factor ...>`: damping ratios in the modes of the last `eigen`
/// (one for every mode, or one per mode), OpenSees's modal damping (see
/// [`seisfe::kernel::ModalDamping`]).
pub fn modal_damping(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let mut zetas = vec![a.f64("factor")?];
    while a.next_is_number() {
        zetas.push(a.f64("factor")?);
    }
    a.finish()?;
    if s.strategy.eigenvalues.is_empty() {
        return Err(a.error("no modes: run eigen first"));
    }
    // the shapes as `eigen` scaled them (nodeEigenvector), as OpenSees uses them: mass-
    // normalized, except the unit-largest-component shapes of `-fullGenLapack`
    let modes = Modes {
        eigenvalues: s.strategy.eigenvalues.clone(),
        shapes: s.strategy.eigenvectors.clone(),
    };
    let d = s.domain("modalDamping")?;
    let md = ModalDamping::from_modes(d, &modes, &zetas).ctx("modalDamping")?;
    d.set_modal_damping(Some(md)).ctx("modalDamping")?;
    Ok(Reply::empty())
}

/// `rayleigh alphaM betaK betaKinit betaKcomm`.
pub fn rayleigh(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let v = a.f64s("alphaM betaK betaKinit betaKcomm", 4)?;
    a.finish()?;
    let r = Rayleigh {
        alpha_m: v[0],
        beta_k: v[1],
        beta_k_init: v[2],
        beta_k_comm: v[3],
    };
    s.domain("rayleigh")?.set_rayleigh(r).ctx("rayleigh")?;
    Ok(Reply::empty())
}
