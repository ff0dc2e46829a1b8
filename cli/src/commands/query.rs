//! Queries and edits of the model: `nodeDisp|nodeVel|nodeAccel|nodeReaction`, `nodeCoord`,
//! `eleResponse`, `reactions`, `remove`, `print`.

use crate::args::Args;
use crate::commands::recorder::{node_value, response_of, NodeResponse};
use crate::error::{CliError, Context};
use crate::session::{Reply, Session};
use seisfe::kernel::{EleTag, NodeTag, Response};

fn join(values: &[f64]) -> String {
    let v: Vec<String> = values.iter().map(|x| format!("{x}")).collect();
    v.join(" ")
}

/// `nodeDisp node <dof>` (and `nodeVel`, `nodeAccel`, `nodeReaction`): one value, or every
/// DOF's value without `dof` or with `dof <= 0` (OpenSees reads `dof - 1` and returns the
/// list for any negative index).
pub fn node_value_cmd(s: &mut Session, a: &mut Args, name: &str) -> Result<Reply, CliError> {
    let what = match name {
        "nodeDisp" => NodeResponse::Disp,
        "nodeVel" => NodeResponse::Vel,
        "nodeAccel" => NodeResponse::Accel,
        _ if s.reactions_dynamic => NodeResponse::ReactionIncInertia,
        _ => NodeResponse::Reaction,
    };
    let node = NodeTag(a.tag("nodeTag")?);
    let dof = match a.opt_word() {
        None => None,
        Some(w) => {
            let k: i64 = w
                .parse()
                .map_err(|_| a.error(format!("dof must be an integer, got '{w}'")))?;
            usize::try_from(k).ok().filter(|k| *k > 0)
        }
    };
    a.finish()?;
    let d = s.domain(name)?;
    let idx = d.node_idx(node, name).ctx(name)?;
    let ndf = d.node(idx).ndf;
    let values = match dof {
        Some(k) if k > ndf => return Err(a.error(format!("dof must be in 1..={ndf}, got {k}"))),
        Some(k) => vec![node_value(d, what, node, k - 1).ctx(name)?],
        None => (0..ndf)
            .map(|k| node_value(d, what, node, k))
            .collect::<Result<Vec<_>, _>>()
            .ctx(name)?,
    };
    Ok(Reply::Value(join(&values)))
}

/// `nodeCoord node <dim>`.
pub fn node_coord(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let node = NodeTag(a.tag("nodeTag")?);
    let dim = if a.is_empty() {
        None
    } else {
        Some(a.usize("dim")?)
    };
    a.finish()?;
    let c = s.domain("nodeCoord")?.coords(node).ctx("nodeCoord")?;
    match dim {
        None => Ok(Reply::Value(join(c))),
        Some(k) => c
            .get(k.wrapping_sub(1))
            .map(|v| Reply::Value(format!("{v}")))
            .ok_or_else(|| a.error(format!("dim must be in 1..={}, got {k}", c.len()))),
    }
}

/// `eleResponse eleTag args...` (force, localForce, deformation, material k ..., section k ...).
pub fn ele_response(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let tag = EleTag(a.tag("eleTag")?);
    let mut words = Vec::new();
    while let Some(w) = a.opt_word() {
        words.push(w);
    }
    let (query, pick) = response_of(&words, a)?;
    let d = s.domain("eleResponse")?;
    let r = d
        .element(tag)
        .ctx("eleResponse")?
        .response(&query)
        .ok_or_else(|| a.error(format!("{tag} does not answer '{}'", words.join(" "))))?;
    let values = match pick {
        Some(k) => r.get(k).copied().into_iter().collect(),
        None => r,
    };
    Ok(Reply::Value(join(&values)))
}

/// `reactions <-dynamic>`: seisfe keeps both kinds of reactions current after every
/// committed step ([`seisfe::kernel::Domain::node_reaction`]); this picks the one
/// `nodeReaction` returns until the next `reactions`: without inertia and damping, as
/// OpenSees's `reactions`, or with them (`-dynamic`). `-rayleigh` (the Rayleigh damping
/// forces alone) is refused.
pub fn reactions(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let mut dynamic = false;
    while let Some(w) = a.opt_word() {
        match w.as_str() {
            "-dynamic" => dynamic = true,
            "-rayleigh" => {
                return Err(a.error(
                    "option '-rayleigh' (the Rayleigh damping forces alone) is not supported; \
                     use -dynamic for the reactions with inertia and damping",
                ))
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    s.domain("reactions")?;
    s.reactions_dynamic = dynamic;
    Ok(Reply::empty())
}

/// `getLoadFactor patternTag`: the load factor of a plain pattern at the current time (its
/// series, or the value `loadConst` froze; 0 for `UniformExcitation`), as OpenSees's
/// `LoadPattern::getLoadFactor` after the last step.
pub fn load_factor(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let tag = a.tag("patternTag")?;
    a.finish()?;
    s.flush_pattern()?;
    let d = s.domain("getLoadFactor")?;
    let p = d
        .pattern(tag)
        .ok_or_else(|| a.error(format!("no load pattern with tag {tag}")))?;
    Ok(Reply::Value(format!("{}", p.plain_factor(d.time()))))
}

/// `remove element tag`, `remove loadPattern tag`, `remove recorders`.
pub fn remove(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let what = a.word("type")?;
    match what.as_str() {
        "element" | "ele" => {
            let t = a.tag("eleTag")?;
            a.finish()?;
            s.domain("remove")?
                .remove_element(EleTag(t))
                .ctx("remove element")?;
        }
        "loadPattern" | "pattern" => {
            let t = a.tag("patternTag")?;
            a.finish()?;
            s.flush_pattern()?;
            s.domain("remove")?
                .remove_pattern(t)
                .ctx("remove loadPattern")?;
        }
        "recorders" => {
            a.finish()?;
            s.close_recorders()?;
        }
        other => {
            return Err(a.error(format!(
                "cannot remove '{other}' (element, loadPattern, recorders)"
            )))
        }
    }
    Ok(Reply::empty())
}

/// `print <-node tags...> <-ele tags...>`: node states and element forces on stdout.
pub fn print(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let (mut nodes, mut eles, mut file) = (None, None, None);
    while let Some(w) = a.opt_word() {
        match w.as_str() {
            "-node" => nodes = Some(a.tags("nodeTag")?),
            "-ele" => eles = Some(a.tags("eleTag")?),
            "-file" => file = Some(a.word("fileName")?),
            "-JSON" => return Err(a.error("option '-JSON' is not supported yet")),
            other if file.is_none() && !other.starts_with('-') => file = Some(other.to_string()),
            other => return Err(a.unknown_option(other)),
        }
    }
    let d = s.domain("print")?;
    let mut out = String::new();
    let all_nodes: Vec<u32> = d.nodes().iter().map(|n| n.tag.0).collect();
    let all_eles: Vec<u32> = d.element_tags().iter().map(|e| e.0).collect();
    let show_nodes = nodes.clone().unwrap_or(if eles.is_some() {
        Vec::new()
    } else {
        all_nodes
    });
    let show_eles = eles.unwrap_or(if nodes.is_some() {
        Vec::new()
    } else {
        all_eles
    });
    for t in show_nodes {
        let tag = NodeTag(t);
        let idx = d.node_idx(tag, "print").ctx("print")?;
        let n = d.node(idx);
        let disp: Vec<f64> = (0..n.ndf)
            .map(|k| d.node_disp(tag, k))
            .collect::<Result<_, _>>()
            .ctx("print")?;
        out.push_str(&format!(
            "Node {t}: coords {} disp {} mass {}\n",
            join(&n.coords),
            join(&disp),
            join(&n.mass)
        ));
    }
    for t in show_eles {
        let e = d.element(EleTag(t)).ctx("print")?;
        let f = e.response(&Response::GlobalForce).unwrap_or_default();
        out.push_str(&format!("Element {t}: resisting force {}\n", join(&f)));
    }
    match file {
        Some(f) => {
            let path = crate::commands::recorder::output_path(&s.mode.out_dir, &f);
            std::fs::write(&path, out).map_err(|e| CliError::File {
                command: "print".into(),
                path: path.display().to_string(),
                message: e.to_string(),
            })?;
        }
        None => print!("{out}"),
    }
    Ok(Reply::empty())
}
