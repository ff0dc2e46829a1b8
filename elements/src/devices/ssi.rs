//! Soil-structure interaction macro-element: frequency-independent springs and dashpots at a
//! foundation node.

use crate::springs::{Orientation, ZeroLength};
use crate::validate::{invalid, non_negative};
use seisfe_kernel::{ElementError, NodeIdx, UniaxialMaterial};
use seisfe_materials::Elastic;

const NAME: &str = "SsiFoundation";

/// Frequency-independent spring-dashpot foundation: one (stiffness, dashpot) pair per local
/// direction of a `zeroLength` between a ground node (fixed or with prescribed motion) and
/// the foundation node, e.g. translational `(k_x, c_x)` along direction 1 and rocking
/// `(k_r, c_r)` about direction 3 in 2D (OpenSees `Elastic k c` per direction).
#[derive(Clone, Debug, PartialEq)]
pub struct SsiFoundation {
    /// `(direction, stiffness k >= 0, dashpot c >= 0)`, directions as `zeroLength -dir`.
    pub springs: Vec<(usize, f64, f64)>,
}

impl SsiFoundation {
    /// The `zeroLength` element: node 0 the ground, node 1 the foundation.
    pub fn element(
        &self,
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        ndf: usize,
        orient: Orientation,
    ) -> Result<ZeroLength, ElementError> {
        if self.springs.is_empty() {
            return Err(invalid(NAME, "needs at least one spring-dashpot"));
        }
        let mut materials: Vec<Box<dyn UniaxialMaterial>> = Vec::new();
        let mut dirs = Vec::new();
        for &(d, k, c) in &self.springs {
            non_negative(NAME, "k", k)?;
            non_negative(NAME, "c", c)?;
            if k == 0.0 && c == 0.0 {
                return Err(invalid(NAME, format!("direction {d}: k = c = 0")));
            }
            materials.push(Box::new(Elastic::with_damping(k, c)?));
            dirs.push(d);
        }
        ZeroLength::new(nodes, coords, ndm, ndf, materials, &dirs, orient)
    }
}
