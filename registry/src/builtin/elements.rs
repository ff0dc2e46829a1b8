//! The built-in elements under their OpenSees names and argument orders: truss,
//! corotTruss, elasticBeamColumn, forceBeamColumn / nonlinearBeamColumn,
//! forceBeamColumnCBDI, dispBeamColumn,
//! zeroLength, zeroLengthSection, twoNodeLink.

use crate::args::Args;
use crate::context::{BuildContext, ElementNodes, Integration, Transf};
use crate::error::Error;
use crate::table::{ElementFactory, Entry};
use seisfe_elements::{
    BeamIntegration, DispBeamColumn, ElasticBeamColumn, ElasticSection2d, ElasticSection3d,
    ForceBeamColumn, ForceIteration, LineMass, LinkOptions, MomentRelease, Orientation, Truss,
    TrussGeometry, TwoNodeLink, ZeroLength, ZeroLengthSection,
};
use seisfe_kernel::{Element, ElementError, UniaxialMaterial};

/// The built-in elements.
pub fn entries() -> Vec<Entry<ElementFactory>> {
    vec![
        Entry {
            name: "truss",
            usage: "`iNode jNode A matTag <-rho rho> <-cMass cFlag> <-doRayleigh rFlag>` (Rayleigh damping only with `-doRayleigh 1`, as OpenSees)",
            not_yet: "the section form (`secTag` instead of `A matTag`)",
            build: |cx, a, tag| truss(cx, a, tag, TrussGeometry::Linear),
        },
        Entry {
            name: "Truss",
            usage: "as `truss` (OpenSees's alias)",
            not_yet: "the section form",
            build: |cx, a, tag| truss(cx, a, tag, TrussGeometry::Linear),
        },
        Entry {
            name: "corotTruss",
            usage: "as `truss` (corotational: large displacements)",
            not_yet: "the section form",
            build: |cx, a, tag| truss(cx, a, tag, TrussGeometry::Corotational),
        },
        Entry {
            name: "elasticBeamColumn",
            usage: "2D `iNode jNode A E Iz transfTag`, 3D `iNode jNode A E G J Iy Iz transfTag`, `<-mass m> <-cMass> <-lMass>`, moment releases `<-release/-releasez code>` (2D), `<-releasez code> <-releasey code>` (3D; codes 0 none, 1 I, 2 J, 3 both, as OpenSees 3.7)",
            not_yet: "the section form",
            build: elastic_beam,
        },
        Entry {
            name: "forceBeamColumn",
            usage: "`iNode jNode transfTag integrationTag` or the old `iNode jNode nIP secTag transfTag <-integration Lobatto/Legendre>`, `<-iter maxIter tol>` (maxIter as OpenSees; `tol` relative to the element's energy, with section equilibrium required as well: see `ForceIteration`)",
            not_yet: "",
            build: |cx, a, tag| beam_column(cx, a, tag, Beam::Force),
        },
        Entry {
            name: "forceBeamColumnCBDI",
            usage: "2D, as `forceBeamColumn` (both forms) `<-mass rho> <-iter maxIter tol>`: curvature-based displacement interpolation (element-level P-small-delta, OpenSees `ForceBeamColumnCBDI2d`; `-iter` as its C++ parser, `tol` an absolute energy; OpenSeesRT's Tcl builder ignores `-iter`)",
            not_yet: "3D (`ForceBeamColumnCBDI3d`), `-shear` (CSBDI), plastic-hinge integrations",
            build: |cx, a, tag| beam_column(cx, a, tag, Beam::ForceCbdi),
        },
        Entry {
            name: "nonlinearBeamColumn",
            usage: "as `forceBeamColumn`",
            not_yet: "as `forceBeamColumn`",
            build: |cx, a, tag| beam_column(cx, a, tag, Beam::Force),
        },
        Entry {
            name: "dispBeamColumn",
            usage: "as `forceBeamColumn` (old syntax default: Legendre); `-iter` is read and has nothing to act on (the element does not iterate, as in OpenSees)",
            not_yet: "",
            build: |cx, a, tag| beam_column(cx, a, tag, Beam::Disp),
        },
        Entry {
            name: "zeroLength",
            usage: "`iNode jNode -mat matTags... -dir dirs... <-orient x1 x2 x3 yp1 yp2 yp3> <-doRayleigh <rFlag>>` (Rayleigh damping only with `-doRayleigh`, as OpenSees)",
            not_yet: "",
            build: zero_length,
        },
        Entry {
            name: "zeroLengthSection",
            usage: "`iNode jNode secTag <-orient x1 x2 x3 yp1 yp2 yp3> <-doRayleigh <rFlag>>` (Rayleigh damping only with `-doRayleigh`, as OpenSees)",
            not_yet: "",
            build: zero_length_section,
        },
        Entry {
            name: "twoNodeLink",
            usage: "`iNode jNode -mat matTags... -dir dirs... <-orient ...> <-shearDist sDI>`",
            not_yet: "`-pDelta`, `-mass`",
            build: two_node_link,
        },
    ]
}

/// `rule(n)` of a beam integration by its OpenSees name.
pub fn integration_rule(name: &str, n: usize, a: &Args) -> Result<BeamIntegration, Error> {
    let r = match name {
        "Lobatto" => BeamIntegration::lobatto(n),
        "Legendre" => BeamIntegration::legendre(n),
        other => return Err(a.error(format!("unknown or unsupported integration '{other}'"))),
    };
    r.map_err(|e| a.error(e.to_string()))
}

pub(crate) fn transf(cx: &dyn BuildContext, tag: u32, a: &Args) -> Result<Transf, Error> {
    cx.transf(tag)
        .ok_or_else(|| a.error(format!("geomTransf {tag} is not defined")))
}

pub(crate) fn nodes(
    cx: &mut dyn BuildContext,
    tag: u32,
    tags: &[u32],
    a: &Args,
) -> Result<ElementNodes, Error> {
    cx.element_nodes(tag, tags, a.command())
}

/// The boxed element, or the element's error naming the command and the tag.
pub(crate) fn built<E: Element + 'static>(
    e: Result<E, ElementError>,
    tag: u32,
    a: &Args,
) -> Result<Box<dyn Element>, Error> {
    match e {
        Ok(e) => Ok(Box::new(e)),
        Err(source) => Err(Error::element(a.command(), tag, source)),
    }
}

pub(crate) fn orientation(a: &mut Args, ndm: usize) -> Result<Orientation, Error> {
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

fn truss(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
    geometry: TrussGeometry,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let area = a.f64("A")?;
    let mtag = a.tag("matTag")?;
    let (mut rho, mut consistent, mut rayleigh) = (0.0, false, false);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-rho" => rho = a.f64("rho")?,
            "-cMass" => consistent = a.usize("cFlag")? != 0,
            // OpenSees's truss reads the flag as a required integer
            "-doRayleigh" => rayleigh = a.usize("rFlag")? != 0,
            other => return Err(a.unknown_option(other)),
        }
    }
    let n = nodes(cx, tag, &[i, j], a)?;
    let m = cx.material(mtag, a.command())?;
    let mass = mass_of(rho, consistent);
    built(
        Truss::new(&n.idx, &n.coord_refs(), n.ndm, area, m, geometry, mass)
            .map(|e| e.with_rayleigh(rayleigh)),
        tag,
        a,
    )
}

/// The options of `elasticBeamColumn`: its mass and its moment releases.
struct ElasticOptions {
    mass: LineMass,
    release_z: MomentRelease,
    release_y: MomentRelease,
}

/// `<-mass m> <-cMass> <-lMass> <-release/-releasez code> <-releasey code>` (`-releasey`
/// in 3D only).
fn elastic_options(a: &mut Args, ndm: usize) -> Result<ElasticOptions, Error> {
    let (mut rho, mut consistent) = (0.0, false);
    let (mut release_z, mut release_y) = (MomentRelease::None, MomentRelease::None);
    let release = |a: &mut Args| -> Result<MomentRelease, Error> {
        let code = a.usize("releaseCode")?;
        MomentRelease::from_code(code as i64).map_err(|e| a.error(e.to_string()))
    };
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-mass" => rho = a.f64("massDens")?,
            "-cMass" => consistent = true,
            "-lMass" => consistent = false,
            // OpenSees's 2D element reads both names, the 3D one `-releasez` only
            "-release" if ndm == 2 => release_z = release(a)?,
            "-releasez" => release_z = release(a)?,
            "-releasey" if ndm == 3 => release_y = release(a)?,
            "-releasey" => {
                return Err(a.error("-releasey needs a 3D model (a 2D element bends about z only)"))
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    Ok(ElasticOptions {
        mass: mass_of(rho, consistent),
        release_z,
        release_y,
    })
}

/// OpenSees's `-rho` / `-mass` with `-cMass`: lumped unless consistent is asked for.
pub(crate) fn mass_of(rho: f64, consistent: bool) -> LineMass {
    if rho == 0.0 {
        LineMass::None
    } else if consistent {
        LineMass::Consistent(rho)
    } else {
        LineMass::Lumped(rho)
    }
}

fn elastic_beam(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let n = nodes(cx, tag, &[i, j], a)?;
    if n.ndm == 3 {
        let v = a.f64s("A E G J Iy Iz", 6)?;
        let t = transf(cx, a.tag("transfTag")?, a)?;
        let o = elastic_options(a, 3)?;
        let sec = ElasticSection3d {
            a: v[0],
            e: v[1],
            g: v[2],
            j: v[3],
            iy: v[4],
            iz: v[5],
        };
        built(
            ElasticBeamColumn::new_3d(&n.idx, &n.coord_refs(), n.ndm, sec, t.kind, t.vecxz, o.mass)
                .and_then(|e| e.with_release_z(o.release_z).with_release_y(o.release_y)),
            tag,
            a,
        )
    } else {
        let v = a.f64s("A E Iz", 3)?;
        let t = transf(cx, a.tag("transfTag")?, a)?;
        let o = elastic_options(a, 2)?;
        let sec = ElasticSection2d {
            a: v[0],
            e: v[1],
            iz: v[2],
        };
        built(
            ElasticBeamColumn::new_2d(&n.idx, &n.coord_refs(), n.ndm, sec, t.kind, o.mass)
                .map(|e| e.with_release_z(o.release_z)),
            tag,
            a,
        )
    }
}

/// Force-based (flexibility) or displacement-based beam-column.
#[derive(Clone, Copy, PartialEq)]
enum Beam {
    Force,
    /// `forceBeamColumnCBDI`.
    ForceCbdi,
    Disp,
}

/// Options after the element's arguments: `-integration` (old form only), `-iter`, and for
/// `forceBeamColumnCBDI` also `-mass`.
struct BeamOptions {
    integration: Option<String>,
    mass: f64,
    iter: Option<ForceIteration>,
}

fn beam_options(a: &mut Args, kind: Beam, old: bool) -> Result<BeamOptions, Error> {
    let mut o = BeamOptions {
        integration: None,
        mass: 0.0,
        iter: None,
    };
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-integration" if old => o.integration = Some(a.word("integration")?),
            "-iter" => {
                let v = a.f64s("maxIters tol", 2)?;
                if v[0] < 1.0 || v[0].fract() != 0.0 {
                    return Err(
                        a.error(format!("-iter: maxIters {} must be an integer >= 1", v[0]))
                    );
                }
                o.iter = Some(ForceIteration {
                    max_iters: v[0] as usize,
                    tol: v[1],
                    ..ForceIteration::default()
                });
            }
            "-mass" if matches!(kind, Beam::ForceCbdi) => o.mass = a.f64("mass")?,
            other => return Err(a.unknown_option(other)),
        }
    }
    Ok(o)
}

fn beam_column(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
    kind: Beam,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    // new syntax: transfTag integrationTag; old: numIntgrPts secTag transfTag <-integration>
    let first = a.tag("transfTag or numIntgrPts")?;
    let second = a.tag("integrationTag or secTag")?;
    let (t, integration, opts) = if a.next_is_number() {
        let t = transf(cx, a.tag("transfTag")?, a)?;
        let opts = beam_options(a, kind, true)?;
        let name = opts.integration.clone().unwrap_or_else(|| match kind {
            Beam::Disp => "Legendre".to_string(),
            Beam::Force | Beam::ForceCbdi => "Lobatto".to_string(),
        });
        let rule = integration_rule(&name, first as usize, a)?;
        (
            t,
            Integration {
                sections: vec![second; rule.len()],
                rule,
            },
            opts,
        )
    } else {
        let t = transf(cx, first, a)?;
        let integration = cx
            .integration(second)
            .ok_or_else(|| a.error(format!("beamIntegration {second} is not defined")))?;
        let opts = beam_options(a, kind, false)?;
        (t, integration, opts)
    };
    let n = nodes(cx, tag, &[i, j], a)?;
    let sections = integration
        .sections
        .iter()
        .map(|&s| cx.section(s, a.command()))
        .collect::<Result<Vec<_>, _>>()?;
    let (c, ndm, rule) = (n.coord_refs(), n.ndm, &integration.rule);
    match (kind, ndm) {
        (Beam::Disp, 3) => built(
            DispBeamColumn::new_3d(&n.idx, &c, ndm, sections, rule, t.kind, t.vecxz),
            tag,
            a,
        ),
        (Beam::Disp, _) => built(
            DispBeamColumn::new_2d(&n.idx, &c, ndm, sections, rule, t.kind),
            tag,
            a,
        ),
        (Beam::Force | Beam::ForceCbdi, _) => {
            let e = if ndm == 2 {
                ForceBeamColumn::new_2d(&n.idx, &c, ndm, sections, rule, t.kind)
            } else {
                ForceBeamColumn::new_3d(&n.idx, &c, ndm, sections, rule, t.kind, t.vecxz)
            };
            let e = if kind == Beam::ForceCbdi {
                e.and_then(|e| e.with_cbdi(rule))
                    .and_then(|e| e.with_mass(opts.mass))
            } else {
                e
            };
            let e = match opts.iter {
                Some(it) => e.and_then(|e| e.with_iteration(it)),
                None => e,
            };
            built(e, tag, a)
        }
    }
}

/// Materials, their 1-based directions, the orientation of a spring element and whether
/// the domain's Rayleigh damping acts on it (`-doRayleigh`).
type Springs = (
    Vec<Box<dyn UniaxialMaterial>>,
    Vec<usize>,
    Orientation,
    bool,
);

/// `-doRayleigh <flag>` of the zero-length family: the flag alone means 1 (OpenSees
/// `OPS_ZeroLength`); without the option the element takes no Rayleigh damping.
fn do_rayleigh(a: &mut Args) -> Result<bool, Error> {
    if a.next_is_number() {
        Ok(a.usize("rFlag")? != 0)
    } else {
        Ok(true)
    }
}

/// `-mat m1 m2 ... -dir d1 d2 ...` plus `-orient` / `-doRayleigh` (and `-shearDist` when
/// `link` is given).
fn mats_and_dirs(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    ndm: usize,
    link: &mut Option<&mut LinkOptions>,
) -> Result<Springs, Error> {
    let (mut mats, mut dirs, mut orient) = (Vec::new(), Vec::new(), Orientation::default());
    let mut rayleigh = false;
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-mat" => {
                for t in a.tags("matTag")? {
                    mats.push(cx.material(t, a.command())?);
                }
            }
            "-dir" => dirs = a.tags("dir")?.into_iter().map(|d| d as usize).collect(),
            "-orient" => orient = orientation(a, ndm)?,
            "-doRayleigh" => rayleigh = do_rayleigh(a)?,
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
    Ok((mats, dirs, orient, rayleigh))
}

fn zero_length(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let n = nodes(cx, tag, &[i, j], a)?;
    let (mats, dirs, orient, rayleigh) = mats_and_dirs(cx, a, n.ndm, &mut None)?;
    built(
        ZeroLength::new(&n.idx, &n.coord_refs(), n.ndm, n.ndf, mats, &dirs, orient)
            .map(|e| e.with_rayleigh(rayleigh)),
        tag,
        a,
    )
}

fn zero_length_section(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let sec_tag = a.tag("secTag")?;
    let n = nodes(cx, tag, &[i, j], a)?;
    let (mut orient, mut rayleigh) = (Orientation::default(), false);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-orient" => orient = orientation(a, n.ndm)?,
            "-doRayleigh" => rayleigh = do_rayleigh(a)?,
            other => return Err(a.unknown_option(other)),
        }
    }
    let sec = cx.section(sec_tag, a.command())?;
    built(
        ZeroLengthSection::new(&n.idx, &n.coord_refs(), n.ndm, n.ndf, sec, orient)
            .map(|e| e.with_rayleigh(rayleigh)),
        tag,
        a,
    )
}

fn two_node_link(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let n = nodes(cx, tag, &[i, j], a)?;
    let mut options = LinkOptions::default();
    let (mats, dirs, orient, rayleigh) = mats_and_dirs(cx, a, n.ndm, &mut Some(&mut options))?;
    if orient != Orientation::default() {
        options.x = Some(orient.x);
        options.yp = Some(orient.yp);
    }
    built(
        TwoNodeLink::new(&n.idx, &n.coord_refs(), n.ndm, n.ndf, mats, &dirs, options)
            .map(|e| e.with_rayleigh(rayleigh)),
        tag,
        a,
    )
}
