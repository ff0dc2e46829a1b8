//! More elements: `ElasticTimoshenkoBeam` (alias `elasticTimoshenkoBeam`) under its OpenSees
//! name, and the library's devices without an OpenSees equivalent under seisfe names:
//! `seisfeMRDamper` (Spencer et al. 1997) and `seisfeElastomericBearing` (the uncoupled
//! bearing of the benchmark bridge, Section 3.2.3; OpenSees's `elastomericBearingPlasticity`
//! couples the shear directions and is another model).

use super::elements::{built, mass_of, nodes, orientation, transf};
use crate::args::Args;
use crate::context::BuildContext;
use crate::error::Error;
use crate::table::{ElementFactory, Entry};
use seisfe_elements::devices::BearingShear;
use seisfe_elements::{
    ElasticTimoshenkoBeam, ElastomericBearing, GeomTransf, LineMass, MrDamper, MrDamperParams,
    Orientation, TimoshenkoSection2d, TimoshenkoSection3d, VoltageCommand,
};
use seisfe_kernel::Element;

const TIMOSHENKO_USAGE: &str = "2D `iNode jNode E G A Iz Avy transfTag`, 3D `iNode jNode E G A Jx Iy Iz Avy Avz transfTag`, `<-mass m> <-cMass> <-lMass>`; PDelta adds the Timoshenko geometric stiffness (Corotational is taken as PDelta, as OpenSees)";

/// The elements of this file.
pub fn entries() -> Vec<Entry<ElementFactory>> {
    vec![
        Entry {
            name: "ElasticTimoshenkoBeam",
            usage: TIMOSHENKO_USAGE,
            not_yet: "element loads; PDelta/Corotational in 3D (OpenSees's 3D element ignores them: refused)",
            build: timoshenko,
        },
        Entry {
            name: "elasticTimoshenkoBeam",
            usage: "as `ElasticTimoshenkoBeam`",
            not_yet: "as `ElasticTimoshenkoBeam`",
            build: timoshenko,
        },
        Entry {
            name: "seisfeMRDamper",
            usage: "`iNode jNode -dir d <-orient x1 x2 x3 yp1 yp2 yp3>` (`-spencer1997 <-lengthUnit f>` or `-params c0a c0b k0 c1a c1b k1 x0 alphaA alphaB gamma beta A n eta`) `<-voltage v>`: the modified Bouc-Wen MR damper (Spencer et al. 1997, Eq. 2.12-2.14) at a constant commanded voltage (seisfe; OpenSees has none)",
            not_yet: "a voltage commanded by a controller from Tcl (the library's controllers drive it)",
            build: mr_damper,
        },
        Entry {
            name: "seisfeElastomericBearing",
            usage: "`iNode jNode` (`-epp k dy` or `-bilinear k dy b`) `-axial kAxial -shearDir d... -axialDir d <-orient ...>`: uncoupled elastic-perfectly-plastic (ElasticPP) or bilinear (Steel01) shear in each shear direction and an elastic axial spring, as a zeroLength (seisfe; Section 3.2.3)",
            not_yet: "",
            build: elastomeric_bearing,
        },
    ]
}

/// `<-mass m> <-rho m> <-cMass> <-lMass>` of `ElasticTimoshenkoBeam`.
fn timoshenko_mass(a: &mut Args) -> Result<LineMass, Error> {
    let (mut rho, mut consistent) = (0.0, false);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-mass" | "-rho" => rho = a.f64("massDens")?,
            "-cMass" => consistent = true,
            "-lMass" => consistent = false,
            other => return Err(a.unknown_option(other)),
        }
    }
    Ok(mass_of(rho, consistent))
}

fn timoshenko(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let n = nodes(cx, tag, &[i, j], a)?;
    if n.ndm == 3 {
        let v = a.f64s("E G A Jx Iy Iz Avy Avz", 8)?;
        let t = transf(cx, a.tag("transfTag")?, a)?;
        let mass = timoshenko_mass(a)?;
        let s = TimoshenkoSection3d {
            e: v[0],
            g: v[1],
            a: v[2],
            jx: v[3],
            iy: v[4],
            iz: v[5],
            avy: v[6],
            avz: v[7],
        };
        built(
            ElasticTimoshenkoBeam::new_3d(&n.idx, &n.coord_refs(), 3, s, t.kind, t.vecxz, mass),
            tag,
            a,
        )
    } else {
        let v = a.f64s("E G A Iz Avy", 5)?;
        let t = transf(cx, a.tag("transfTag")?, a)?;
        let mass = timoshenko_mass(a)?;
        if t.kind == GeomTransf::Corotational {
            cx.note(format!(
                "{}: a Corotational transformation is taken as PDelta (as OpenSees's \
                 ElasticTimoshenkoBeam2d)",
                a.command()
            ));
        }
        let s = TimoshenkoSection2d {
            e: v[0],
            g: v[1],
            a: v[2],
            iz: v[3],
            avy: v[4],
        };
        built(
            ElasticTimoshenkoBeam::new_2d(&n.idx, &n.coord_refs(), n.ndm, s, t.kind, mass),
            tag,
            a,
        )
    }
}

/// `-params` of `seisfeMRDamper`, in the order of [`MrDamperParams`].
fn mr_params(a: &mut Args) -> Result<MrDamperParams, Error> {
    let v = a.f64s(
        "c0a c0b k0 c1a c1b k1 x0 alphaA alphaB gamma beta A n eta",
        14,
    )?;
    Ok(MrDamperParams {
        c0a: v[0],
        c0b: v[1],
        k0: v[2],
        c1a: v[3],
        c1b: v[4],
        k1: v[5],
        x0: v[6],
        alpha_a: v[7],
        alpha_b: v[8],
        gamma: v[9],
        beta: v[10],
        a: v[11],
        n: v[12],
        eta: v[13],
    })
}

fn mr_damper(cx: &mut dyn BuildContext, a: &mut Args, tag: u32) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let n = nodes(cx, tag, &[i, j], a)?;
    let (mut dir, mut orient, mut params, mut unit, mut volts) =
        (None, Orientation::default(), None, None, 0.0);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-dir" => dir = Some(a.usize("dir")?),
            "-orient" => orient = orientation(a, n.ndm)?,
            "-spencer1997" => params = Some(MrDamperParams::spencer_1997()),
            "-lengthUnit" => unit = Some(a.f64("lengthUnit")?),
            "-params" => params = Some(mr_params(a)?),
            "-voltage" => volts = a.f64("voltage")?,
            other => return Err(a.unknown_option(other)),
        }
    }
    let dir = dir.ok_or_else(|| a.error("missing -dir"))?;
    let mut params = params.ok_or_else(|| a.error("missing -spencer1997 or -params"))?;
    if let Some(f) = unit {
        if !(f.is_finite() && f > 0.0) {
            return Err(a.error(format!("-lengthUnit {f} must be > 0")));
        }
        params = params.with_length_unit(f);
    }
    if !(volts.is_finite() && volts >= 0.0) {
        return Err(a.error(format!("-voltage {volts} must be >= 0")));
    }
    let voltage = VoltageCommand::new(volts);
    built(
        MrDamper::new(
            &n.idx,
            &n.coord_refs(),
            n.ndm,
            n.ndf,
            dir,
            orient,
            params,
            voltage,
        ),
        tag,
        a,
    )
}

fn elastomeric_bearing(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let (i, j) = (a.tag("iNode")?, a.tag("jNode")?);
    let n = nodes(cx, tag, &[i, j], a)?;
    let (mut shear, mut axial_k, mut shear_dirs, mut axial_dir) = (None, None, Vec::new(), None);
    let mut orient = Orientation::default();
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-epp" => {
                let v = a.f64s("k dy", 2)?;
                shear = Some(BearingShear::ElasticPerfectlyPlastic { k: v[0], dy: v[1] });
            }
            "-bilinear" => {
                let v = a.f64s("k dy b", 3)?;
                shear = Some(BearingShear::Bilinear {
                    k: v[0],
                    dy: v[1],
                    b: v[2],
                });
            }
            "-axial" => axial_k = Some(a.f64("kAxial")?),
            "-shearDir" => {
                shear_dirs = a
                    .tags("shearDir")?
                    .into_iter()
                    .map(|d| d as usize)
                    .collect()
            }
            "-axialDir" => axial_dir = Some(a.usize("axialDir")?),
            "-orient" => orient = orientation(a, n.ndm)?,
            other => return Err(a.unknown_option(other)),
        }
    }
    let shear = shear.ok_or_else(|| a.error("missing -epp or -bilinear"))?;
    let axial_k = axial_k.ok_or_else(|| a.error("missing -axial kAxial"))?;
    let axial_dir = axial_dir.ok_or_else(|| a.error("missing -axialDir"))?;
    let bearing = ElastomericBearing { shear, axial_k };
    built(
        bearing.element(
            &n.idx,
            &n.coord_refs(),
            n.ndm,
            n.ndf,
            &shear_dirs,
            axial_dir,
            orient,
        ),
        tag,
        a,
    )
}
