//! Elastomeric bearing: elastic-perfectly-plastic or bilinear shear, elastic axial
//! (the bearings of the benchmark bridge, Section 3.2.3).

use crate::springs::{Orientation, ZeroLength};
use crate::validate::{invalid, positive};
use seisfe_kernel::{ElementError, NodeIdx, UniaxialMaterial};
use seisfe_materials::{Elastic, ElasticPP, Steel01};

const NAME: &str = "ElastomericBearing";

/// Shear law of an elastomeric bearing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BearingShear {
    /// Elastic-perfectly-plastic: stiffness `k`, yield displacement `dy` (OpenSees
    /// `ElasticPP k dy`).
    ElasticPerfectlyPlastic {
        /// Elastic shear stiffness.
        k: f64,
        /// Yield displacement.
        dy: f64,
    },
    /// Bilinear with kinematic hardening: stiffness `k`, yield displacement `dy`, post-yield
    /// stiffness `k2 = b k`, `b` in [0, 1) (OpenSees `Steel01 (k dy) k b`).
    Bilinear {
        /// Elastic shear stiffness.
        k: f64,
        /// Yield displacement.
        dy: f64,
        /// Post-yield stiffness ratio.
        b: f64,
    },
}

/// An elastomeric bearing between two coincident nodes: the shear law in each of the
/// `shear_dirs` (independent, uncoupled directions) and a linear elastic axial spring of
/// stiffness `axial_k` along `axial_dir`, all local directions of a `zeroLength`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElastomericBearing {
    /// Shear law (the same in every shear direction).
    pub shear: BearingShear,
    /// Axial stiffness.
    pub axial_k: f64,
}

impl ElastomericBearing {
    /// The shear material of one direction (typed error for bad parameters).
    pub fn shear_material(&self) -> Result<Box<dyn UniaxialMaterial>, ElementError> {
        Ok(match self.shear {
            BearingShear::ElasticPerfectlyPlastic { k, dy } => {
                positive(NAME, "k", k)?;
                positive(NAME, "dy", dy)?;
                Box::new(ElasticPP::new(k, dy)?)
            }
            BearingShear::Bilinear { k, dy, b } => {
                positive(NAME, "k", k)?;
                positive(NAME, "dy", dy)?;
                Box::new(Steel01::new(k * dy, k, b)?)
            }
        })
    }

    /// The `zeroLength` element of the bearing.
    #[allow(clippy::too_many_arguments)]
    pub fn element(
        &self,
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        ndf: usize,
        shear_dirs: &[usize],
        axial_dir: usize,
        orient: Orientation,
    ) -> Result<ZeroLength, ElementError> {
        positive(NAME, "axial_k", self.axial_k)?;
        if shear_dirs.is_empty() || shear_dirs.contains(&axial_dir) {
            return Err(invalid(
                NAME,
                format!("shear directions {shear_dirs:?} must be given and differ from the axial direction {axial_dir}"),
            ));
        }
        let mut materials: Vec<Box<dyn UniaxialMaterial>> = Vec::new();
        let mut dirs = Vec::new();
        for &d in shear_dirs {
            materials.push(self.shear_material()?);
            dirs.push(d);
        }
        materials.push(Box::new(Elastic::new(self.axial_k)?));
        dirs.push(axial_dir);
        ZeroLength::new(nodes, coords, ndm, ndf, materials, &dirs, orient)
    }
}
