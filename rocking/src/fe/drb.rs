//! The deformable rocking body (DRB) of a rigid block (Section 4.3.2(2), Vassiliou et al.
//! 2017).

use super::column::{add_element, Column, ColumnBeams, ColumnModel, BASE, GROUND, INTERFACE};
use super::error::{count, positive, FeError};
use super::gazetas::{add_support, HalfSpace, SLAB};
use crate::rigid::RigidBlock;
use seisfe_elements::{ElasticSection2d, Orientation, ZeroLengthSection};
use seisfe_materials::{Fiber, FiberSection2d, ENT};

const MODEL: &str = "DeformableRockingBody";

/// The DRB of a rectangular block, exactly as `reference/rock_drb/model.py`: the contact
/// interface is a `zeroLengthSection` (`-orient 0 1 0 -1 0 0`, local x vertical) with a fiber
/// section of `n_fibers` `ENT(E_f)` fibers evenly spaced over the base width `2b`, each of its
/// tributary area (half at the two corner fibers), so the fiber stress is the contact
/// pressure; the block is a column of `nel` corotational elastic beams of height `2h`;
/// translational masses `m / nel` (half at the ends), rotational mass
/// `ΔI_o = 1/3 m R² sin² α` split over the `nel + 1` nodes. The base node may uplift and
/// rotate but not slide. No damping: the integrator's numerical damping dissipates the
/// impacts. With a [`DeformableRockingBody::support`] it is the augmented DRB (Section
/// 4.3.2(3), Fig. 4.26): the interface rests on a massless slab on the springs and dashpots
/// of a half-space (Gazetas 1983) under the base `2b x thickness`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeformableRockingBody {
    /// The block (geometry, gravity).
    pub block: RigidBlock,
    /// Its mass.
    pub mass: f64,
    /// Out-of-plane thickness (fiber areas and column section).
    pub thickness: f64,
    /// Number of column elements (5 or 10 in the reference).
    pub nel: usize,
    /// Young's modulus of the block `E_b` (default 30e9).
    pub e_b: f64,
    /// Contact stiffness per unit area `E_f` (default 30e9).
    pub e_f: f64,
    /// Number of interface fibers (default 101).
    pub n_fibers: usize,
    /// The half-space under the augmented DRB (default `None`: a fixed rigid ground).
    pub support: Option<HalfSpace>,
}

impl DeformableRockingBody {
    /// The reference's DRB: unit thickness, 5 elements, `E_b = E_f = 30e9`, 101 fibers.
    pub fn new(block: RigidBlock, mass: f64) -> Result<Self, FeError> {
        Ok(Self {
            block,
            mass: positive(MODEL, "mass", mass)?,
            thickness: 1.0,
            nel: 5,
            e_b: 30e9,
            e_f: 30e9,
            n_fibers: 101,
            support: None,
        })
    }

    /// `ΔI_o = 1/3 m R² sin² α`.
    pub fn rotational_mass(&self) -> f64 {
        self.mass * (self.block.size() * self.block.slenderness().sin()).powi(2) / 3.0
    }

    /// The interface fiber section.
    fn interface(&self) -> Result<FiberSection2d, FeError> {
        let nf = self.n_fibers;
        if nf < 2 {
            return Err(FeError::BadParameter {
                model: MODEL,
                name: "n_fibers",
                value: nf as f64,
                reason: "must be at least 2",
            });
        }
        let b = self.block.b();
        let d = 2.0 * b / (nf - 1) as f64;
        let fibers = (0..nf)
            .map(|i| {
                let edge = if i == 0 || i == nf - 1 { 0.5 } else { 1.0 };
                Fiber::new(
                    -b + i as f64 * d,
                    0.0,
                    edge * d * self.thickness,
                    ENT::new(self.e_f)?,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(FiberSection2d::new(fibers)?)
    }

    /// Builds the model and runs its gravity stage.
    pub fn build(&self) -> Result<ColumnModel, FeError> {
        let t = positive(MODEL, "thickness", self.thickness)?;
        let width = 2.0 * self.block.b();
        self.build_with(&ColumnBeams::Elastic(ElasticSection2d {
            e: positive(MODEL, "E_b", self.e_b)?,
            a: width * t,
            iz: t * width.powi(3) / 12.0,
        }))
    }

    /// Builds the model with the column's elements made of `beams` instead of elastic beams
    /// of `E_b` (e.g. the fiber wall of Section 5.3, Figs. 5.8-5.12), and runs its gravity
    /// stage.
    pub fn build_with(&self, beams: &ColumnBeams) -> Result<ColumnModel, FeError> {
        let nel = count(MODEL, "nel", self.nel)?;
        let t = positive(MODEL, "thickness", self.thickness)?;
        let column = Column {
            height: 2.0 * self.block.h(),
            nel,
            beams: beams.clone(),
            masses: Column::uniform_masses(self.mass, nel),
            rotational_mass: self.rotational_mass() / (nel + 1) as f64,
            base_fixity: [true, false, false],
        };
        let mut d = column.domain()?;
        let section = Box::new(self.interface()?);
        let vertical = Orientation {
            x: [0.0, 1.0, 0.0],
            yp: [-1.0, 0.0, 0.0],
        };
        let below = match &self.support {
            Some(_) => {
                d.add_node(SLAB, &[0.0, 0.0])?;
                SLAB
            }
            None => GROUND,
        };
        add_element(&mut d, INTERFACE, &[below, BASE], |n, x| {
            Ok(Box::new(ZeroLengthSection::new(
                n, x, 2, 3, section, vertical,
            )?))
        })?;
        if let Some(soil) = &self.support {
            add_support(&mut d, soil, self.block.b(), 0.5 * t)?;
        }
        column.gravity(d, self.block.g(), INTERFACE)
    }
}
