//! The crate's components registered under OpenSees-style names, so that scripts use them
//! like the built-in ones: `uniaxialMaterial CubicSpring tag k h` and
//! `element GroundSpring tag nodeTag dof matTag`.

use crate::{CubicSpring, GroundSpring};
use seisfe::kernel::{Element, UniaxialMaterial};
use seisfe_registry::{Args, BuildContext, Entry, Error, ErrorContext, Registry};

/// The built-in registry plus [`CubicSpring`] and [`GroundSpring`].
pub fn registry() -> Registry {
    let mut r = Registry::builtin();
    r.add_material(Entry {
        name: "CubicSpring",
        usage: "`k h`: stress = k strain + h strain^3 (k > 0, h >= 0)",
        not_yet: "",
        build: cubic_spring,
    });
    r.add_element(Entry {
        name: "GroundSpring",
        usage: "`nodeTag dof matTag`: the node's DOF `dof` (1-based) tied to the ground by the material",
        not_yet: "",
        build: ground_spring,
    });
    r
}

fn cubic_spring(
    _: &mut dyn BuildContext,
    a: &mut Args,
) -> Result<Box<dyn UniaxialMaterial>, Error> {
    let (k, h) = (a.f64("k")?, a.f64("h")?);
    Ok(Box::new(CubicSpring::new(k, h).ctx(a.command())?))
}

fn ground_spring(
    cx: &mut dyn BuildContext,
    a: &mut Args,
    tag: u32,
) -> Result<Box<dyn Element>, Error> {
    let node = a.tag("nodeTag")?;
    let dof = a.usize("dof")?;
    let mat = a.tag("matTag")?;
    let nodes = cx.element_nodes(tag, &[node], a.command())?;
    if dof == 0 || dof > nodes.ndf {
        return Err(a.error(format!("'dof' must be in 1..={}, got {dof}", nodes.ndf)));
    }
    let material = cx.material(mat, a.command())?;
    GroundSpring::new(nodes.idx[0], nodes.ndf, dof - 1, material)
        .map(|e| Box::new(e) as Box<dyn Element>)
        .map_err(|source| Error::element(a.command(), tag, source))
}
