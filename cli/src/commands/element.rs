//! `geomTransf`, `beamIntegration` and `element` (every type of the registry, looked up by
//! its OpenSees name).

use crate::args::Args;
use crate::error::CliError;
use crate::session::{Reply, Session};
use seisfe::elements::{BeamIntegration, GeomTransf, HingeKind, SectionRole};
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

/// `beamIntegration Lobatto|Legendre tag secTag N`, or a plastic-hinge rule
/// `HingeRadau|HingeRadauTwo|HingeMidpoint|HingeEndpoint tag secI lpI secJ lpJ secE`.
pub fn beam_integration(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let name = a.word("type")?;
    let tag = a.tag("tag")?;
    let hinge = match name.as_str() {
        "HingeRadau" => Some(HingeKind::Radau),
        "HingeRadauTwo" => Some(HingeKind::RadauTwo),
        "HingeMidpoint" => Some(HingeKind::Midpoint),
        "HingeEndpoint" => Some(HingeKind::Endpoint),
        _ => None,
    };
    let (rule, sections) = if let Some(kind) = hinge {
        let (sec_i, lp_i) = (a.tag("secTagI")?, a.f64("lpI")?);
        let (sec_j, lp_j) = (a.tag("secTagJ")?, a.f64("lpJ")?);
        let sec_e = a.tag("secTagInterior")?;
        a.finish()?;
        let rule = BeamIntegration::hinge(kind, lp_i, lp_j).map_err(|e| a.error(e.to_string()))?;
        let sections = kind
            .roles()
            .iter()
            .map(|r| match r {
                SectionRole::HingeI => sec_i,
                SectionRole::HingeJ => sec_j,
                SectionRole::Interior => sec_e,
            })
            .collect();
        (rule, sections)
    } else {
        let section = a.tag("secTag")?;
        let n = a.usize("N")?;
        a.finish()?;
        let rule = integration_rule(&name, n, a)?;
        (rule, vec![section; n])
    };
    if let Some(missing) = sections.iter().find(|t| !s.sections.contains_key(t)) {
        return Err(a.error(format!("section {missing} is not defined")));
    }
    if s.integrations
        .insert(tag, Integration { rule, sections })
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
    s.provenance.start();
    let e = (entry.build)(s, a, tag)?;
    a.finish()?;
    let cmd = a.command().to_string();
    s.domain(&cmd)?
        .add_element(EleTag(tag), e)
        .map_err(|source| CliError::Model {
            command: cmd,
            source,
        })?;
    s.provenance.finish_element(tag);
    Ok(Reply::empty())
}
