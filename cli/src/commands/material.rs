//! `uniaxialMaterial` (every seisfe material under its OpenSees name and argument order),
//! `section Elastic|Fiber|Aggregator` and the fiber-section parts `patch`, `layer`, `fiber`.

use crate::args::Args;
use crate::error::{CliError, Context};
use crate::session::{Reply, Session};
use seisfe::kernel::{Section, SectionCode, UniaxialMaterial};
use seisfe::materials::{
    Concrete01, Concrete02, Elastic, ElasticBilin, ElasticMultiLinear, ElasticPP, ElasticPPGap,
    Fiber, FiberSection2d, FiberSection3d, Layer, Parallel, Patch, SectionAggregator, Steel01,
    Steel02, Viscous, ENT,
};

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
    Ok(m)
}

fn boxed<M: UniaxialMaterial + 'static>(
    m: Result<M, seisfe::kernel::MaterialError>,
    cmd: &str,
) -> Result<Box<dyn UniaxialMaterial>, CliError> {
    Ok(Box::new(m.ctx(cmd)?))
}

/// `uniaxialMaterial type tag args...`.
pub fn uniaxial(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("matType")?;
    let tag = a.tag("matTag")?;
    let cmd = format!("uniaxialMaterial {kind} {tag}");
    a.rename(cmd.clone());
    let m: Box<dyn UniaxialMaterial> = match kind.as_str() {
        "Elastic" => {
            let e = a.f64("E")?;
            let eta = a.opt_f64("eta", 0.0)?;
            if a.next_is_number() {
                return Err(a.error("a different compression modulus Eneg is not supported"));
            }
            boxed(Elastic::with_damping(e, eta), &cmd)?
        }
        "ElasticPP" => {
            let e = a.f64("E")?;
            let epsy_p = a.f64("epsyP")?;
            if a.next_is_number() {
                let epsy_n = a.f64("epsyN")?;
                let eps0 = a.opt_f64("eps0", 0.0)?;
                boxed(ElasticPP::asymmetric(e, epsy_p, epsy_n, eps0), &cmd)?
            } else {
                boxed(ElasticPP::new(e, epsy_p), &cmd)?
            }
        }
        "ElasticPPGap" => {
            let e = a.f64("E")?;
            let fy = a.f64("Fy")?;
            let gap = a.f64("gap")?;
            let eta = a.opt_f64("eta", 0.0)?;
            let damage = match a.opt_word().as_deref() {
                None => false,
                Some("damage") => true,
                Some("noDamage") => false,
                Some(other) => return Err(a.unknown_option(other)),
            };
            boxed(ElasticPPGap::with_hardening(e, fy, gap, eta, damage), &cmd)?
        }
        "Steel01" => {
            let (fy, e0, b) = (a.f64("Fy")?, a.f64("E0")?, a.f64("b")?);
            if a.next_is_number() {
                let v = a.f64s("a1..a4", 4)?;
                boxed(
                    Steel01::with_isotropic(fy, e0, b, [v[0], v[1], v[2], v[3]]),
                    &cmd,
                )?
            } else {
                boxed(Steel01::new(fy, e0, b), &cmd)?
            }
        }
        "Steel02" => {
            let (fy, e0, b) = (a.f64("Fy")?, a.f64("E0")?, a.f64("b")?);
            let rest = a.numbers("parameter")?;
            match rest.as_slice() {
                [] => boxed(Steel02::new(fy, e0, b), &cmd)?,
                [r0, c1, c2] => boxed(Steel02::with_transition(fy, e0, b, *r0, *c1, *c2), &cmd)?,
                [r0, c1, c2, a1, a2, a3, a4] => boxed(
                    Steel02::with_isotropic(fy, e0, b, *r0, *c1, *c2, [*a1, *a2, *a3, *a4], 0.0),
                    &cmd,
                )?,
                [r0, c1, c2, a1, a2, a3, a4, sig] => boxed(
                    Steel02::with_isotropic(fy, e0, b, *r0, *c1, *c2, [*a1, *a2, *a3, *a4], *sig),
                    &cmd,
                )?,
                _ => {
                    return Err(a.error(format!(
                        "expected 3, 6, 10 or 11 numbers, got {}",
                        3 + rest.len()
                    )))
                }
            }
        }
        "Concrete01" => {
            let v = a.f64s("fpc epsc0 fpcu epsU", 4)?;
            boxed(Concrete01::new(v[0], v[1], v[2], v[3]), &cmd)?
        }
        "Concrete02" => {
            let v = a.f64s("fpc epsc0 fpcu epsU", 4)?;
            if a.next_is_number() {
                let t = a.f64s("lambda ft Ets", 3)?;
                boxed(
                    Concrete02::with_tension(v[0], v[1], v[2], v[3], t[0], t[1], t[2]),
                    &cmd,
                )?
            } else {
                boxed(Concrete02::new(v[0], v[1], v[2], v[3]), &cmd)?
            }
        }
        "ENT" => boxed(ENT::new(a.f64("E")?), &cmd)?,
        "Viscous" => {
            let (c, alpha) = (a.f64("C")?, a.f64("alpha")?);
            if a.next_is_number() {
                boxed(Viscous::with_min_vel(c, alpha, a.f64("minVel")?), &cmd)?
            } else {
                boxed(Viscous::new(c, alpha), &cmd)?
            }
        }
        "ElasticBilin" => {
            let v = a.numbers("parameter")?;
            match v.as_slice() {
                [e1, e2, eps2] => boxed(ElasticBilin::new(*e1, *e2, *eps2), &cmd)?,
                [e1p, e2p, eps2p, e1n, e2n, eps2n] => boxed(
                    ElasticBilin::asymmetric(*e1p, *e2p, *eps2p, *e1n, *e2n, *eps2n),
                    &cmd,
                )?,
                _ => return Err(a.error(format!("expected 3 or 6 numbers, got {}", v.len()))),
            }
        }
        "ElasticMultiLinear" => {
            let eta = a.opt_f64("eta", 0.0)?;
            let (mut strain, mut stress) = (Vec::new(), Vec::new());
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-strain" => strain = a.numbers("strain")?,
                    "-stress" => stress = a.numbers("stress")?,
                    other => return Err(a.unknown_option(other)),
                }
            }
            boxed(
                ElasticMultiLinear::with_damping(&strain, &stress, eta),
                &cmd,
            )?
        }
        "Parallel" => {
            let tags = a.tags("matTag")?;
            if let Some(opt) = a.opt_word() {
                return Err(a.error(format!("option '{opt}' is not supported yet")));
            }
            let mut mats = Vec::with_capacity(tags.len());
            for t in tags {
                mats.push(material_by_tag(s, t, &cmd)?);
            }
            boxed(Parallel::new(mats), &cmd)?
        }
        "Hysteretic" => super::material_more::hysteretic(a, &cmd)?,
        "MinMax" => super::material_more::min_max(s, a, &cmd)?,
        "Series" => super::material_more::series(s, a, &cmd)?,
        "InitStrainMaterial" | "InitStrain" => super::material_more::init_strain(s, a, &cmd)?,
        "MultiLinear" => super::material_more::multi_linear(a, &cmd)?,
        "Fatigue" => super::material_more::fatigue(s, a, &cmd)?,
        "Concrete04" => super::material_more::concrete04(a, &cmd)?,
        "SteelMPF" => super::material_more::steel_mpf(a, &cmd)?,
        "ModIMKPeakOriented" => super::material_more::mod_imk_peak_oriented(a, &cmd)?,
        "IMKBilin" => super::material_more::imk_bilin(a, &cmd)?,
        other => {
            return Err(CliError::input(
                "uniaxialMaterial",
                format!("unknown or unsupported material type '{other}'"),
            ))
        }
    };
    a.finish()?;
    if s.materials.insert(tag, m).is_some() {
        return Err(a.error(format!("uniaxialMaterial {tag} is already defined")));
    }
    Ok(Reply::empty())
}

fn section_code(word: &str, a: &Args) -> Result<SectionCode, CliError> {
    Ok(match word {
        "P" => SectionCode::P,
        "Mz" => SectionCode::Mz,
        "My" => SectionCode::My,
        "Vy" => SectionCode::Vy,
        "Vz" => SectionCode::Vz,
        "T" => SectionCode::T,
        other => return Err(a.error(format!("unknown section code '{other}'"))),
    })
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

/// `section Elastic|Fiber|Aggregator tag ...`.
pub fn section(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("secType")?;
    let tag = a.tag("secTag")?;
    let cmd = format!("section {kind} {tag}");
    a.rename(cmd.clone());
    let ndm = s.domain("section")?.ndm();
    match kind.as_str() {
        "Elastic" => {
            let sec: Box<dyn Section> = if ndm == 3 {
                let v = a.f64s("E A Iz Iy G J", 6)?;
                Box::new(
                    seisfe::materials::ElasticSection3d::new(v[0], v[1], v[2], v[3], v[4], v[5])
                        .ctx(&cmd)?,
                )
            } else {
                let v = a.f64s("E A Iz", 3)?;
                Box::new(seisfe::materials::ElasticSection2d::new(v[0], v[1], v[2]).ctx(&cmd)?)
            };
            a.finish()?;
            insert_section(s, a, tag, sec)?;
            Ok(Reply::empty())
        }
        "Fiber" | "fiberSec" => {
            let mut gj = None;
            let mut body = None;
            while let Some(w) = a.opt_word() {
                match w.as_str() {
                    "-GJ" => gj = Some(a.f64("GJ")?),
                    "-torsion" => {
                        return Err(a.error("option '-torsion' is not supported yet (use -GJ)"))
                    }
                    _ if a.is_empty() => body = Some(w),
                    other => return Err(a.unknown_option(other)),
                }
            }
            s.pending_section = Some(PendingFiberSection {
                tag,
                gj,
                fibers: Vec::new(),
            });
            match body {
                Some(b) => Ok(Reply::Body(b)),
                None => Err(a.error("missing the { patch/layer/fiber ... } body")),
            }
        }
        "Aggregator" => {
            let mut mats = Vec::new();
            let mut base = None;
            while let Some(w) = a.opt_word() {
                if w == "-section" {
                    let t = a.tag("secTag")?;
                    base = Some(section_by_tag(s, t, &cmd)?);
                } else {
                    let mtag = w
                        .parse::<u32>()
                        .map_err(|_| a.error(format!("expected a material tag, got '{w}'")))?;
                    let code = section_code(&a.word("code")?, a)?;
                    mats.push((material_by_tag(s, mtag, &cmd)?, code));
                }
            }
            let sec = SectionAggregator::new(base, mats).ctx(&cmd)?;
            insert_section(s, a, tag, Box::new(sec))?;
            Ok(Reply::empty())
        }
        other => Err(CliError::input(
            "section",
            format!("unknown or unsupported section type '{other}'"),
        )),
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
    Ok(())
}
