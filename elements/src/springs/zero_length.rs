//! OpenSees `zeroLength`: uniaxial materials between two (usually coincident) nodes.

use super::orientation::{direction_coefficients, Orientation};
use super::set::SpringSet;
use crate::validate::{invalid, two_nodes};
use seisfe_kernel::{ElementError, NodeIdx, UniaxialMaterial};

const NAME: &str = "zeroLength";

/// Zero-length element: material `i` acts on the relative displacement (or rotation) of
/// node J with respect to node I along local direction `dirs[i]` (OpenSees `-dir`, 1-based:
/// 1..3 translations along local x, y, z; 4..6 rotations about them with `ndf = 6`; in 2D with
/// `ndf = 3`, direction 3 is the rotation). The node coordinates are checked but not used:
/// as in OpenSees the geometry does not enter (no moment from the distance of the nodes).
#[derive(Clone, Debug)]
pub struct ZeroLength {
    core: SpringSet,
}

impl ZeroLength {
    /// `zeroLength` between `nodes[0]` and `nodes[1]` in a model of dimension `ndm`, using the
    /// first `ndf` DOFs of each node (1/1, 2/2, 2/3, 3/3 or 3/6), one material per entry of
    /// `dirs` (several materials may share a direction: they act in parallel), local axes
    /// `orient`.
    pub fn new(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        ndf: usize,
        materials: Vec<Box<dyn UniaxialMaterial>>,
        dirs: &[usize],
        orient: Orientation,
    ) -> Result<Self, ElementError> {
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        check_materials(NAME, &materials, dirs)?;
        let axes = orient.axes(NAME)?;
        let rows = dirs
            .iter()
            .map(|&d| {
                let c = direction_coefficients(NAME, ndm, ndf, d, &axes)?;
                let mut row = [0.0; 12];
                for k in 0..ndf {
                    row[k] = -c[k];
                    row[ndf + k] = c[k];
                }
                Ok(row)
            })
            .collect::<Result<Vec<_>, ElementError>>()?;
        Ok(Self {
            core: SpringSet::new(NAME, nodes, ndf, rows, materials)?,
        })
    }

    /// Lets the domain's Rayleigh damping act on the element (OpenSees `-doRayleigh 1`;
    /// without it, as in OpenSees, the element takes none).
    pub fn with_rayleigh(mut self, on: bool) -> Self {
        self.core.rayleigh = on;
        self
    }
}

/// Checks that there is one direction per material and at least one material.
pub(crate) fn check_materials(
    name: &str,
    materials: &[Box<dyn UniaxialMaterial>],
    dirs: &[usize],
) -> Result<(), ElementError> {
    if materials.is_empty() {
        return Err(invalid(name, "needs at least one material"));
    }
    if materials.len() != dirs.len() {
        return Err(invalid(
            name,
            format!(
                "{} materials but {} directions",
                materials.len(),
                dirs.len()
            ),
        ));
    }
    Ok(())
}

super::delegate_element!(ZeroLength);
