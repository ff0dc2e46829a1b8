//! `geomTransf`, `beamIntegration` and `element` (every type of the registry, looked up by
//! its OpenSees name).

use crate::args::Args;
use crate::error::CliError;
use crate::session::{Reply, Session};
use seisfe::elements::GeomTransf;
use seisfe::kernel::EleTag;
use seisfe_registry::builtin::elements::integration_rule;
pub use seisfe_registry::{Integration, Transf};

/// `geomTransf Linear|PDelta|Corotational tag <vecxzX vecxzY vecxzZ>`.
pub fn geom_transf(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = match a.word("transfType")?.as_str() {
        "Linear" => GeomTransf::Linear,
        "PDelta" => GeomTransf::PDelta,
        "Corotational" => GeomTransf::Corotational,
        other => return Err(a.error(format!("unknown transformation type '{other}'"))),
    };
    let tag = a.tag("transfTag")?;
    let ndm = s.domain("geomTransf")?.ndm();
    let vecxz = if ndm == 3 {
        let v = a.f64s("vecxz", 3)?;
        [v[0], v[1], v[2]]
    } else {
        [0.0, 0.0, 1.0]
    };
    if let Some(opt) = a.opt_word() {
        return Err(match opt.as_str() {
            "-jntOffset" => a.error("option '-jntOffset' is not supported yet"),
            other => a.unknown_option(other),
        });
    }
    if s.transfs.insert(tag, Transf { kind, vecxz }).is_some() {
        return Err(a.error(format!("geomTransf {tag} is already defined")));
    }
    Ok(Reply::empty())
}

/// `beamIntegration Lobatto|Legendre tag secTag N`.
pub fn beam_integration(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let name = a.word("type")?;
    let tag = a.tag("tag")?;
    let section = a.tag("secTag")?;
    let n = a.usize("N")?;
    a.finish()?;
    let rule = integration_rule(&name, n, a)?;
    if !s.sections.contains_key(&section) {
        return Err(a.error(format!("section {section} is not defined")));
    }
    if s.integrations
        .insert(tag, Integration { rule, section })
        .is_some()
    {
        return Err(a.error(format!("beamIntegration {tag} is already defined")));
    }
    Ok(Reply::empty())
}

/// `element type tag args...`: the factory registered under `type` builds the element.
pub fn element(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("eleType")?;
    let tag = a.tag("eleTag")?;
    a.rename(format!("element {kind} {tag}"));
    let registry = s.mode.registry.clone();
    let entry = registry.element(&kind).ok_or_else(|| {
        CliError::input(
            "element",
            format!("unknown or unsupported element type '{kind}'"),
        )
    })?;
    let e = (entry.build)(s, a, tag)?;
    a.finish()?;
    let cmd = a.command().to_string();
    s.domain(&cmd)?
        .add_element(EleTag(tag), e)
        .map_err(|source| CliError::Model {
            command: cmd,
            source,
        })?;
    Ok(Reply::empty())
}
