//! The nonlinear-elastic viscously damped spring model (SM) of a rigid block (Section
//! 4.3.2(1), Vassiliou et al. 2014).

use super::column::{add_element, Column, ColumnBeams, ColumnModel, GROUND, INTERFACE};
use super::error::{count, positive, FeError};
use crate::rigid::RigidBlock;
use seisfe_elements::{ElasticSection2d, Orientation, ZeroLength};
use seisfe_kernel::UniaxialMaterial;
use seisfe_materials::{ElasticBilin, Viscous};

const MODEL: &str = "SpringModel";

/// The spring model of a rectangular rigid block (Fig. 4.11), exactly as
/// `reference/rock_sm/model.py`: a column of `nel` corotational elastic beams of the
/// block's height `2h` (quasi-rigid), on a `zeroLength` rotational spring at the base centre
/// with two materials in parallel: the rigid-plastic nonlinear-elastic spring
/// `ElasticBilin(My/θ_y, 0, θ_y)` with `My = m g R sin α` (Fig. 4.12) and the damper
/// `Viscous(c, 1)` with `c` of Eq. 4.31 by default. Translational masses `m / nel` (half at
/// the ends) in x and y, and the rotational mass `ΔI_o = 4/3 m R² sin² α` (Section 4.3.2(1))
/// split over the `nel + 1` column nodes. The base node's translations are fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringModel {
    /// The block (geometry, gravity).
    pub block: RigidBlock,
    /// Its mass.
    pub mass: f64,
    /// Number of column elements (10 in the reference).
    pub nel: usize,
    /// Column section (default: `E = 3e10`, `A = 2b`, `I = (2b)³/12`: unit thickness).
    pub section: ElasticSection2d,
    /// Rotation at which the spring reaches `My` (1e-5 rad in the reference).
    pub theta_y: f64,
    /// Damper coefficient (default Eq. 4.31).
    pub c: f64,
}

impl SpringModel {
    /// The reference's SM of `block` with mass `mass`: 10 elements, `θ_y = 1e-5`, `c` of
    /// Eq. 4.31, quasi-rigid column of unit thickness.
    pub fn new(block: RigidBlock, mass: f64) -> Result<Self, FeError> {
        let mass = positive(MODEL, "mass", mass)?;
        let width = 2.0 * block.b();
        Ok(Self {
            block,
            mass,
            nel: 10,
            section: ElasticSection2d {
                e: 3e10,
                a: width,
                iz: width.powi(3) / 12.0,
            },
            theta_y: 1e-5,
            c: Self::damper_coefficient(&block, mass),
        })
    }

    /// `c = 0.02 (α / 0.1)² m g^0.5 R^1.5` (Eq. 4.31).
    pub fn damper_coefficient(block: &RigidBlock, mass: f64) -> f64 {
        0.02 * (block.slenderness() / 0.1).powi(2)
            * mass
            * block.g().sqrt()
            * block.size().powf(1.5)
    }

    /// Yield moment of the spring `My = m g R sin α`.
    pub fn yield_moment(&self) -> f64 {
        self.mass * self.block.g() * self.block.size() * self.block.slenderness().sin()
    }

    /// `ΔI_o = 4/3 m R² sin² α` (Section 4.3.2(1)).
    pub fn rotational_mass(&self) -> f64 {
        4.0 / 3.0 * self.mass * (self.block.size() * self.block.slenderness().sin()).powi(2)
    }

    /// Builds the model and runs its gravity stage.
    pub fn build(&self) -> Result<ColumnModel, FeError> {
        self.build_with(&ColumnBeams::Elastic(self.section))
    }

    /// Builds the model with the column's elements made of `beams` instead of the elastic
    /// [`SpringModel::section`] (e.g. the fiber wall of Section 5.3, Figs. 5.6-5.7), and runs
    /// its gravity stage.
    pub fn build_with(&self, beams: &ColumnBeams) -> Result<ColumnModel, FeError> {
        let nel = count(MODEL, "nel", self.nel)?;
        positive(MODEL, "theta_y", self.theta_y)?;
        if !(self.c >= 0.0 && self.c.is_finite()) {
            return Err(FeError::BadParameter {
                model: MODEL,
                name: "c",
                value: self.c,
                reason: "must be finite and >= 0",
            });
        }
        let column = Column {
            height: 2.0 * self.block.h(),
            nel,
            beams: beams.clone(),
            masses: Column::uniform_masses(self.mass, nel),
            rotational_mass: self.rotational_mass() / (nel + 1) as f64,
            base_fixity: [true, true, false],
        };
        let mut d = column.domain()?;
        let spring: Box<dyn UniaxialMaterial> = Box::new(ElasticBilin::rigid_plastic(
            self.yield_moment(),
            self.theta_y,
        )?);
        let damper: Box<dyn UniaxialMaterial> = Box::new(Viscous::new(self.c, 1.0)?);
        add_element(&mut d, INTERFACE, &[GROUND, super::column::BASE], |n, x| {
            Ok(Box::new(ZeroLength::new(
                n,
                x,
                2,
                3,
                vec![spring, damper],
                &[3, 3],
                Orientation::default(),
            )?))
        })?;
        column.gravity(d, self.block.g(), INTERFACE)
    }
}
