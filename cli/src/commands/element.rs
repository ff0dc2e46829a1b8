//! `geomTransf`, `beamIntegration` and `element` (truss, corotTruss, elasticBeamColumn,
//! forceBeamColumn / nonlinearBeamColumn, dispBeamColumn, zeroLength, zeroLengthSection,
//! twoNodeLink) with OpenSees's argument orders.

use crate::args::Args;
use crate::commands::material::{material_by_tag, section_by_tag};
use crate::error::CliError;
use crate::session::{Reply, Session};
use seisfe::elements::{
    BeamIntegration, DispBeamColumn, ElasticBeamColumn, ElasticSection2d, ElasticSection3d,
    ForceBeamColumn, GeomTransf, LineMass, LinkOptions, Orientation, Truss, TrussGeometry,
    TwoNodeLink, ZeroLength, ZeroLengthSection,
};
use seisfe::kernel::{EleTag, Element, ElementError, ModelError, NodeIdx, NodeTag};

/// A `geomTransf` definition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transf {
    /// Linear, PDelta or Corotational.
    pub kind: GeomTransf,
    /// `vecxz` (3D models).
    pub vecxz: [f64; 3],
}

/// A `beamIntegration` definition: the rule and the section at every point.
#[derive(Clone, Debug)]
pub struct Integration {
    /// The rule.
    pub rule: BeamIntegration,
    /// Section tag used at every point.
    pub section: u32,
}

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

fn rule(name: &str, n: usize, a: &Args) -> Result<BeamIntegration, CliError> {
    let r = match name {
        "Lobatto" => BeamIntegration::lobatto(n),
        "Legendre" => BeamIntegration::legendre(n),
        other => return Err(a.error(format!("unknown or unsupported integration '{other}'"))),
    };
    r.map_err(|e| a.error(e.to_string()))
}

/// `beamIntegration Lobatto|Legendre tag secTag N`.
pub fn beam_integration(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let name = a.word("type")?;
    let tag = a.tag("tag")?;
    let section = a.tag("secTag")?;
    let n = a.usize("N")?;
    a.finish()?;
    let rule = rule(&name, n, a)?;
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

fn transf(s: &Session, tag: u32, a: &Args) -> Result<Transf, CliError> {
    s.transfs
        .get(&tag)
        .copied()
        .ok_or_else(|| a.error(format!("geomTransf {tag} is not defined")))
}

/// The element's node indices, their coordinates, the model's ndm and the nodes' ndf.
type ElementNodes = (Vec<NodeIdx>, Vec<Vec<f64>>, usize, usize);

/// Node indices and coordinates of the element's nodes (errors name the missing node).
fn nodes(s: &mut Session, tag: u32, tags: &[u32], a: &Args) -> Result<ElementNodes, CliError> {
    let d = s.domain(a.command())?;
    let tags: Vec<NodeTag> = tags.iter().map(|&t| NodeTag(t)).collect();
    let (idx, coords) = d
        .element_nodes(EleTag(tag), &tags)
        .map_err(|source| CliError::Model {
            command: a.command().to_string(),
            source,
        })?;
    let ndf = idx.first().map(|&i| d.node(i).ndf).unwrap_or(d.ndf());
    Ok((idx, coords, d.ndm(), ndf))
}

fn orientation(a: &mut Args, ndm: usize) -> Result<Orientation, CliError> {
    let v = a.numbers("orientation vector")?;
    match v.as_slice() {
        [x1, x2, x3, y1, y2, y3] => Ok(Orientation {
            x: [*x1, *x2, *x3],
            yp: [*y1, *y2, *y3],
        }),
        [y1, y2, y3] if ndm == 3 => Ok(Orientation {
            yp: [*y1, *y2, *y3],
            ..Orientation::default()
        }),
        _ => Err(a.error(format!(
            "-orient takes 6 numbers (x and yp), got {}",
            v.len()
        ))),
    }
}

fn element_error(tag: u32, source: ElementError, a: &Args) -> CliError {
    CliError::Model {
        command: a.command().to_string(),
        source: ModelError::Element {
            element: EleTag(tag),
            source,
        },
    }
}

/// `element type tag nodes... args...`.
pub fn element(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let kind = a.word("eleType")?;
    let tag = a.tag("eleTag")?;
    a.rename(format!("element {kind} {tag}"));
    let built: Result<Box<dyn Element>, ElementError> = match kind.as_str() {
        "truss" | "Truss" | "corotTruss" => truss(s, a, tag, &kind)?,
        "elasticBeamColumn" => elastic_beam(s, a, tag)?,
        "forceBeamColumn" | "nonlinearBeamColumn" | "dispBeamColumn" => {
            beam_column(s, a, tag, &kind)?
        }
        "zeroLength" => zero_length(s, a, tag)?,
        "zeroLengthSection" => zero_length_section(s, a, tag)?,
        "twoNodeLink" => two_node_link(s, a, tag)?,
        other => {
            return Err(CliError::input(
                "element",
                format!("unknown or unsupported element type '{other}'"),
            ))
        }
    };
    let e = built.map_err(|source| element_error(tag, source, a))?;
    let cmd = a.command().to_string();
    s.domain(&cmd)?
        .add_element(EleTag(tag), e)
        .map_err(|source| CliError::Model {
            command: cmd,
            source,
        })?;
    Ok(Reply::empty())
}

type Built = Result<Box<dyn Element>, ElementError>;

fn refs(coords: &[Vec<f64>]) -> Vec<&[f64]> {
    coords.iter().map(Vec::as_slice).collect()
}

fn truss(s: &mut Session, a: &mut Args, tag: u32, kind: &str) -> Result<Built, CliError> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let area = a.f64("A")?;
    let mtag = a.tag("matTag")?;
    let (mut rho, mut consistent) = (0.0, false);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-rho" => rho = a.f64("rho")?,
            "-cMass" => consistent = a.usize("cFlag")? != 0,
            "-doRayleigh" => {
                a.usize("rFlag")?;
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    let (idx, coords, ndm, _) = nodes(s, tag, &[i, j], a)?;
    let m = material_by_tag(s, mtag, a.command())?;
    let geometry = if kind != "corotTruss" {
        TrussGeometry::Linear
    } else {
        TrussGeometry::Corotational
    };
    let mass = mass_of(rho, consistent);
    Ok(
        Truss::new(&idx, &refs(&coords), ndm, area, m, geometry, mass)
            .map(|e| Box::new(e) as Box<dyn Element>),
    )
}

fn line_mass(a: &mut Args) -> Result<LineMass, CliError> {
    let (mut rho, mut consistent) = (0.0, false);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-mass" => rho = a.f64("massDens")?,
            "-cMass" => consistent = true,
            "-lMass" => consistent = false,
            other => return Err(a.unknown_option(other)),
        }
    }
    Ok(mass_of(rho, consistent))
}

/// OpenSees's `-rho` / `-mass` with `-cMass`: lumped unless consistent is asked for.
fn mass_of(rho: f64, consistent: bool) -> LineMass {
    if rho == 0.0 {
        LineMass::None
    } else if consistent {
        LineMass::Consistent(rho)
    } else {
        LineMass::Lumped(rho)
    }
}

fn elastic_beam(s: &mut Session, a: &mut Args, tag: u32) -> Result<Built, CliError> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let (idx, coords, ndm, _) = nodes(s, tag, &[i, j], a)?;
    if ndm == 3 {
        let v = a.f64s("A E G J Iy Iz", 6)?;
        let t = transf(s, a.tag("transfTag")?, a)?;
        let mass = line_mass(a)?;
        let sec = ElasticSection3d {
            a: v[0],
            e: v[1],
            g: v[2],
            j: v[3],
            iy: v[4],
            iz: v[5],
        };
        Ok(
            ElasticBeamColumn::new_3d(&idx, &refs(&coords), ndm, sec, t.kind, t.vecxz, mass)
                .map(|e| Box::new(e) as Box<dyn Element>),
        )
    } else {
        let v = a.f64s("A E Iz", 3)?;
        let t = transf(s, a.tag("transfTag")?, a)?;
        let mass = line_mass(a)?;
        let sec = ElasticSection2d {
            a: v[0],
            e: v[1],
            iz: v[2],
        };
        Ok(
            ElasticBeamColumn::new_2d(&idx, &refs(&coords), ndm, sec, t.kind, mass)
                .map(|e| Box::new(e) as Box<dyn Element>),
        )
    }
}

fn beam_column(s: &mut Session, a: &mut Args, tag: u32, kind: &str) -> Result<Built, CliError> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    // new syntax: transfTag integrationTag; old: numIntgrPts secTag transfTag <-integration>
    let first = a.tag("transfTag or numIntgrPts")?;
    let second = a.tag("integrationTag or secTag")?;
    let (t, integration) = if a.next_is_number() {
        let t = transf(s, a.tag("transfTag")?, a)?;
        let mut name = if kind == "dispBeamColumn" {
            "Legendre".to_string()
        } else {
            "Lobatto".to_string()
        };
        while let Some(opt) = a.opt_word() {
            match opt.as_str() {
                "-integration" => name = a.word("integration")?,
                "-iter" => {
                    a.f64s("maxIters tol", 2)?;
                }
                other => return Err(a.unknown_option(other)),
            }
        }
        let rule = rule(&name, first as usize, a)?;
        (
            t,
            Integration {
                rule,
                section: second,
            },
        )
    } else {
        let t = transf(s, first, a)?;
        let integration = s
            .integrations
            .get(&second)
            .cloned()
            .ok_or_else(|| a.error(format!("beamIntegration {second} is not defined")))?;
        while let Some(opt) = a.opt_word() {
            match opt.as_str() {
                "-iter" => {
                    a.f64s("maxIters tol", 2)?;
                }
                other => return Err(a.unknown_option(other)),
            }
        }
        (t, integration)
    };
    let (idx, coords, ndm, _) = nodes(s, tag, &[i, j], a)?;
    let section = section_by_tag(s, integration.section, a.command())?;
    let sections = vec![section; integration.rule.len()];
    let c = refs(&coords);
    let rule = &integration.rule;
    Ok(match (kind, ndm) {
        ("dispBeamColumn", 3) => {
            DispBeamColumn::new_3d(&idx, &c, ndm, sections, rule, t.kind, t.vecxz)
                .map(|e| Box::new(e) as Box<dyn Element>)
        }
        ("dispBeamColumn", _) => DispBeamColumn::new_2d(&idx, &c, ndm, sections, rule, t.kind)
            .map(|e| Box::new(e) as Box<dyn Element>),
        (_, 3) => ForceBeamColumn::new_3d(&idx, &c, ndm, sections, rule, t.kind, t.vecxz)
            .map(|e| Box::new(e) as Box<dyn Element>),
        _ => ForceBeamColumn::new_2d(&idx, &c, ndm, sections, rule, t.kind)
            .map(|e| Box::new(e) as Box<dyn Element>),
    })
}

/// Materials, their 1-based directions and the orientation of a spring element.
type Springs = (
    Vec<Box<dyn seisfe::kernel::UniaxialMaterial>>,
    Vec<usize>,
    Orientation,
);

/// `-mat m1 m2 ... -dir d1 d2 ...` plus `-orient` / `-doRayleigh`.
fn mats_and_dirs(
    s: &mut Session,
    a: &mut Args,
    ndm: usize,
    link: &mut Option<&mut LinkOptions>,
) -> Result<Springs, CliError> {
    let (mut mats, mut dirs, mut orient) = (Vec::new(), Vec::new(), Orientation::default());
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-mat" => {
                for t in a.tags("matTag")? {
                    mats.push(material_by_tag(s, t, a.command())?);
                }
            }
            "-dir" => dirs = a.tags("dir")?.into_iter().map(|d| d as usize).collect(),
            "-orient" => orient = orientation(a, ndm)?,
            "-doRayleigh" => {
                a.usize("rFlag")?;
            }
            "-shearDist" if link.is_some() => {
                let v = a.numbers("shearDist")?;
                if let (Some(l), Some(&d)) = (link.as_mut(), v.first()) {
                    l.shear_dist = d;
                }
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    if mats.len() != dirs.len() {
        return Err(a.error(format!(
            "{} materials but {} directions",
            mats.len(),
            dirs.len()
        )));
    }
    Ok((mats, dirs, orient))
}

fn zero_length(s: &mut Session, a: &mut Args, tag: u32) -> Result<Built, CliError> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let (idx, coords, ndm, ndf) = nodes(s, tag, &[i, j], a)?;
    let (mats, dirs, orient) = mats_and_dirs(s, a, ndm, &mut None)?;
    Ok(
        ZeroLength::new(&idx, &refs(&coords), ndm, ndf, mats, &dirs, orient)
            .map(|e| Box::new(e) as Box<dyn Element>),
    )
}

fn zero_length_section(s: &mut Session, a: &mut Args, tag: u32) -> Result<Built, CliError> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let sec_tag = a.tag("secTag")?;
    let (idx, coords, ndm, ndf) = nodes(s, tag, &[i, j], a)?;
    let mut orient = Orientation::default();
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-orient" => orient = orientation(a, ndm)?,
            "-doRayleigh" => {
                a.usize("rFlag")?;
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    let sec = section_by_tag(s, sec_tag, a.command())?;
    Ok(
        ZeroLengthSection::new(&idx, &refs(&coords), ndm, ndf, sec, orient)
            .map(|e| Box::new(e) as Box<dyn Element>),
    )
}

fn two_node_link(s: &mut Session, a: &mut Args, tag: u32) -> Result<Built, CliError> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let (idx, coords, ndm, ndf) = nodes(s, tag, &[i, j], a)?;
    let mut options = LinkOptions::default();
    let (mats, dirs, orient) = mats_and_dirs(s, a, ndm, &mut Some(&mut options))?;
    if orient != Orientation::default() {
        options.x = Some(orient.x);
        options.yp = Some(orient.yp);
    }
    Ok(
        TwoNodeLink::new(&idx, &refs(&coords), ndm, ndf, mats, &dirs, options)
            .map(|e| Box::new(e) as Box<dyn Element>),
    )
}
