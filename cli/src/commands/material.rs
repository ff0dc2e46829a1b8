//! `uniaxialMaterial` and `section` (every type of the registry, looked up by its OpenSees
//! name) and the fiber-section parts `patch`, `layer`, `fiber`.

use crate::args::Args;
use crate::error::{CliError, Context};
use crate::provenance::Part;
use crate::session::{Reply, Session};
use seisfe::kernel::{Section, UniaxialMaterial};
use seisfe::materials::{Fiber, FiberSection2d, FiberSection3d, Layer, Patch};
use seisfe_registry::SectionDef;

/// A `section Fiber` whose body is being evaluated.
#[derive(Debug)]
pub struct PendingFiberSection {
    /// Section tag.
    pub tag: u32,
    /// Torsional stiffness `-GJ` (3D).
    pub gj: Option<f64>,
    /// Fibers so far.
    pub fibers: Vec<Fiber>,
}

/// A material prototype by tag, marked as used.
pub fn material_by_tag(
    s: &mut Session,
    tag: u32,
    command: &str,
) -> Result<Box<dyn UniaxialMaterial>, CliError> {
    let m = s.materials.get(&tag).cloned().ok_or_else(|| {
        CliError::input(command, format!("uniaxialMaterial {tag} is not defined"))
    })?;
    s.used_materials.insert(tag);
    s.provenance.used(Part::Material(tag));
    Ok(m)
}

/// A section prototype by tag, marked as used.
pub fn section_by_tag(
    s: &mut Session,
    tag: u32,
    command: &str,
) -> Result<Box<dyn Section>, CliError> {
    let m = s
        .sections
        .get(&tag)
        .cloned()
        .ok_or_else(|| CliError::input(command, format!("section {tag} is not defined")))?;
    s.used_sections.insert(tag);
    s.provenance.used(Part::Section(tag));
    Ok(m)
}

/// `uniaxialMaterial type tag args...`: the factory registered under `type` builds it.
pub fn uniaxial(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("matType")?;
    let tag = a.tag("matTag")?;
    a.rename(format!("uniaxialMaterial {kind} {tag}"));
    let registry = s.mode.registry.clone();
    let entry = registry.material(&kind).ok_or_else(|| {
        CliError::input(
            "uniaxialMaterial",
            format!("unknown or unsupported material type '{kind}'"),
        )
    })?;
    let m = (entry.build)(s, a)?;
    a.finish()?;
    if s.materials.insert(tag, m).is_some() {
        return Err(a.error(format!("uniaxialMaterial {tag} is already defined")));
    }
    Ok(Reply::empty())
}

fn insert_section(
    s: &mut Session,
    a: &Args,
    tag: u32,
    sec: Box<dyn Section>,
) -> Result<(), CliError> {
    if s.sections.insert(tag, sec).is_some() {
        return Err(a.error(format!("section {tag} is already defined")));
    }
    Ok(())
}

/// `section type tag ...`: the factory registered under `type` builds the section, or
/// opens the block of a fiber section.
pub fn section(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("secType")?;
    let tag = a.tag("secTag")?;
    a.rename(format!("section {kind} {tag}"));
    s.domain("section")?;
    let registry = s.mode.registry.clone();
    let entry = registry.section(&kind).ok_or_else(|| {
        CliError::input(
            "section",
            format!("unknown or unsupported section type '{kind}'"),
        )
    })?;
    s.provenance.start();
    match (entry.build)(s, a)? {
        SectionDef::Built(sec) => {
            a.finish()?;
            insert_section(s, a, tag, sec)?;
            s.provenance.finish_section(tag);
            Ok(Reply::empty())
        }
        SectionDef::Fibers { gj, body } => {
            s.pending_section = Some(PendingFiberSection {
                tag,
                gj,
                fibers: Vec::new(),
            });
            Ok(Reply::Body(body))
        }
    }
}

/// `patch rect|quad|circ`, `layer straight|circ`, `fiber y z A matTag` inside `section Fiber`.
pub fn fiber_part(s: &mut Session, a: &mut Args, name: &str) -> Result<Reply, CliError> {
    if s.pending_section.is_none() {
        return Err(a.error("only allowed inside a 'section Fiber' body"));
    }
    let fibers = if name == "fiber" {
        let (y, z, area) = (a.f64("yLoc")?, a.f64("zLoc")?, a.f64("A")?);
        let mtag = a.tag("matTag")?;
        a.finish()?;
        let m = material_by_tag(s, mtag, name)?;
        vec![Fiber::new(y, z, area, m).ctx(name)?]
    } else {
        let kind = a.word("type")?;
        let cmd = format!("{name} {kind}");
        a.rename(cmd.clone());
        let mtag = a.tag("matTag")?;
        let fibers = match (name, kind.as_str()) {
            ("patch", "rect" | "quad" | "quadr") => {
                let (n1, n2) = (a.usize("numSubdivIJ")?, a.usize("numSubdivJK")?);
                let patch = if kind == "rect" {
                    let v = a.f64s("coordinate", 4)?;
                    Patch::rect(n1, n2, (v[0], v[1]), (v[2], v[3])).ctx(&cmd)?
                } else {
                    let v = a.f64s("coordinate", 8)?;
                    let p = [(v[0], v[1]), (v[2], v[3]), (v[4], v[5]), (v[6], v[7])];
                    Patch::quad(n1, n2, p).ctx(&cmd)?
                };
                let m = material_by_tag(s, mtag, &cmd)?;
                patch.fibers(m)
            }
            ("patch", "circ") => {
                let (nc, nr) = (a.usize("numSubdivCirc")?, a.usize("numSubdivRad")?);
                let v = a.f64s("yCenter zCenter intRad extRad", 4)?;
                let ang = a.numbers("angle")?;
                let patch = match ang.as_slice() {
                    [] => Patch::circ(nc, nr, (v[0], v[1]), v[2], v[3]),
                    [a0, a1] => Patch::circ_sector(nc, nr, (v[0], v[1]), v[2], v[3], *a0, *a1),
                    _ => return Err(a.error("give both startAng and endAng or neither")),
                }
                .ctx(&cmd)?;
                let m = material_by_tag(s, mtag, &cmd)?;
                patch.fibers(m)
            }
            ("layer", "straight") => {
                let n = a.usize("numFiber")?;
                let area = a.f64("areaFiber")?;
                let v = a.f64s("coordinate", 4)?;
                let layer = Layer::straight(n, area, (v[0], v[1]), (v[2], v[3])).ctx(&cmd)?;
                let m = material_by_tag(s, mtag, &cmd)?;
                layer.fibers(m)
            }
            ("layer", "circ") => {
                let n = a.usize("numFiber")?;
                let area = a.f64("areaFiber")?;
                let v = a.f64s("yCenter zCenter radius", 3)?;
                let ang = a.numbers("angle")?;
                let layer = match ang.as_slice() {
                    [] => Layer::circ(n, area, (v[0], v[1]), v[2]),
                    [a0, a1] => Layer::circ_arc(n, area, (v[0], v[1]), v[2], *a0, *a1),
                    _ => return Err(a.error("give both startAng and endAng or neither")),
                }
                .ctx(&cmd)?;
                let m = material_by_tag(s, mtag, &cmd)?;
                layer.fibers(m)
            }
            _ => return Err(CliError::input(name, format!("unknown type '{kind}'"))),
        };
        a.finish()?;
        fibers
    };
    if let Some(p) = s.pending_section.as_mut() {
        p.fibers.extend(fibers);
    }
    Ok(Reply::empty())
}

/// Closes the `section Fiber` body: builds the 2D or 3D fiber section.
pub fn finish_fiber_section(s: &mut Session) -> Result<(), CliError> {
    let Some(p) = s.pending_section.take() else {
        return Ok(());
    };
    let cmd = format!("section Fiber {}", p.tag);
    let ndm = s.domain(&cmd)?.ndm();
    let sec: Box<dyn Section> = if ndm == 3 {
        let gj =
            p.gj.ok_or_else(|| CliError::input(&cmd, "a 3D fiber section needs -GJ"))?;
        Box::new(FiberSection3d::with_torsion(p.fibers, gj).ctx(&cmd)?)
    } else {
        Box::new(FiberSection2d::new(p.fibers).ctx(&cmd)?)
    };
    if s.sections.insert(p.tag, sec).is_some() {
        return Err(CliError::input(&cmd, "section is already defined"));
    }
    s.provenance.finish_section(p.tag);
    Ok(())
}
