//! FE models of a flexible rocking column-foundation (the Chen 2017 pier of Section 4.2.3,
//! Fig. 4.27): the SM, the DRB and the augmented DRB with the deck mass on the top node.

use super::column::{add_element, Column, ColumnBeams, ColumnModel, BASE, GROUND, INTERFACE};
use super::error::{count, positive, FeError};
use super::gazetas::{add_support, HalfSpace, SLAB};
use super::spring_model::SpringModel;
use crate::flexible::FlexibleColumn;
use crate::rigid::RigidBlock;
use seisfe_elements::{ElasticSection2d, Orientation, ZeroLength, ZeroLengthSection};
use seisfe_kernel::{Domain, NodeTag, Rayleigh, RayleighStiffness, UniaxialMaterial};
use seisfe_materials::{ElasticBilin, Fiber, FiberSection2d, Viscous, ENT};

const MODEL: &str = "RockingPier";

/// Which FE model of the pier.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PierModel {
    /// Spring model: rigid-plastic rotational spring `My = (m + m_b) g b` and the damper of
    /// Eq. 4.31, base translations fixed, `ΔI_o = m b²` on the top node and `m_b b²` on the
    /// base (Section 4.3.2(4)).
    Sm,
    /// DRB: zero-length fiber section of `n_fibers` `ENT(E_f)` fibers on a fixed ground.
    Drb,
    /// Augmented DRB: the DRB's interface on a massless rigid slab supported by springs and
    /// dashpots (Gazetas 1983) on the fixed ground (Fig. 4.26).
    AugmentedDrb(HalfSpace),
}

/// A deck of mass `m` on a flexible column of height `H` and fixed-base frequency `f`,
/// on a rigid footing of width `2b`, depth `2 l` (normal to the plane) and mass `m_b`,
/// modelled as in Fig. 4.27: `nel` corotational elastic beams of a circular section of
/// radius `r_c` (`A = π r_c²`, `I = π r_c⁴ / 4`) with `E_b = K H³ / (3 I)`,
/// `K = m (2 π f)²`; the deck mass on the top node, the footing mass on the base node;
/// stiffness-proportional Rayleigh damping (committed tangent) of ratio `ξ` at `2 π f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RockingPier {
    /// Deck mass `m`.
    pub m: f64,
    /// Footing mass `m_b`.
    pub m_b: f64,
    /// Column height `H` (base of the column to the deck).
    pub height: f64,
    /// Footing half-width `b`.
    pub b: f64,
    /// Footing half-depth normal to the plane `l` (fiber areas, Gazetas footing).
    pub l: f64,
    /// Fixed-base frequency `f` (Hz).
    pub freq: f64,
    /// Damping ratio `ξ`.
    pub xi: f64,
    /// Column section radius `r_c`.
    pub r_c: f64,
    /// Column elements.
    pub nel: usize,
    /// Contact stiffness per unit area `E_f` of the DRB interface.
    pub e_f: f64,
    /// Interface fibers.
    pub n_fibers: usize,
    /// Gravity.
    pub g: f64,
}

impl RockingPier {
    /// The Chen (2017) pier of Section 4.2.3: `H = 3.32 m`, `2b = 1.6 m`, deck 95 t,
    /// footing 17.6 t, `f = 1.47 Hz`, `ξ = 0.5 %`, 20 elements, `E_f = 30e9`, 101 fibers; a
    /// square footing (`l = b`) and `r_c = 0.2 m` (not stated; they set only the axial
    /// stiffness of the column).
    pub fn chen2017() -> Self {
        Self {
            m: 95.0,
            m_b: 17.6,
            height: 3.32,
            b: 0.8,
            l: 0.8,
            freq: 1.47,
            xi: 0.005,
            r_c: 0.2,
            nel: 20,
            e_f: 30e9,
            n_fibers: 101,
            g: seisfe_motions::G,
        }
    }

    /// The column's circular frequency `w_n = 2 π f`.
    pub fn wn(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.freq
    }

    /// The same pier as the analytical column-foundation of Section 4.2.2 (Eq. 4.11-4.20),
    /// with the footing as a point mass on the base (`I_bc = m_b b²`), as in the FE models.
    pub fn analytical(&self) -> Result<FlexibleColumn, FeError> {
        Ok(FlexibleColumn::new(
            self.m,
            self.m_b,
            self.m_b * self.b * self.b,
            self.height,
            self.b,
            self.wn(),
            self.xi,
        )?)
    }

    fn section(&self) -> Result<ElasticSection2d, FeError> {
        let r = positive(MODEL, "r_c", self.r_c)?;
        let iz = std::f64::consts::PI * r.powi(4) / 4.0;
        let k = positive(MODEL, "m", self.m)? * self.wn().powi(2);
        Ok(ElasticSection2d {
            e: k * positive(MODEL, "height", self.height)?.powi(3) / (3.0 * iz),
            a: std::f64::consts::PI * r * r,
            iz,
        })
    }

    /// Builds `model` and runs its gravity stage.
    pub fn build(&self, model: PierModel) -> Result<ColumnModel, FeError> {
        let nel = count(MODEL, "nel", self.nel)?;
        positive(MODEL, "freq", self.freq)?;
        positive(MODEL, "b", self.b)?;
        positive(MODEL, "l", self.l)?;
        if !(self.m_b >= 0.0 && self.xi >= 0.0 && self.xi.is_finite()) {
            return Err(FeError::BadParameter {
                model: MODEL,
                name: "m_b / xi",
                value: self.m_b.min(self.xi),
                reason: "must be finite and >= 0",
            });
        }
        let mut masses = vec![0.0; nel + 1];
        masses[0] = self.m_b;
        masses[nel] = self.m;
        let column = Column {
            height: self.height,
            nel,
            beams: ColumnBeams::Elastic(self.section()?),
            masses,
            rotational_mass: 0.0,
            base_fixity: match model {
                PierModel::Sm => [true, true, false],
                _ => [true, false, false],
            },
        };
        let mut d = column.domain()?;
        d.set_rayleigh(Rayleigh::new(
            0.0,
            2.0 * self.xi / self.wn(),
            RayleighStiffness::Committed,
        ))?;
        match model {
            PierModel::Sm => self.add_spring(&mut d, &column)?,
            PierModel::Drb => self.add_interface(&mut d, GROUND)?,
            PierModel::AugmentedDrb(soil) => {
                d.add_node(SLAB, &[0.0, 0.0])?;
                self.add_interface(&mut d, SLAB)?;
                add_support(&mut d, &soil, self.b, self.l)?;
            }
        }
        column.gravity(d, self.g, INTERFACE)
    }

    /// SM: the spring and damper of [`SpringModel`] for the system's `R`, `α`, total mass.
    fn add_spring(&self, d: &mut Domain, column: &Column) -> Result<(), FeError> {
        let mt = self.m + self.m_b;
        let block = RigidBlock::new(self.b, self.height)?;
        let my = mt * self.g * self.b;
        let c = SpringModel::damper_coefficient(&block, mt);
        // inertia about the pivot: m (H² + b²) + m_b b²; the model has m H² about the base
        d.set_mass(column.top(), &[self.m, self.m, self.m * self.b * self.b])?;
        d.set_mass(BASE, &[self.m_b, self.m_b, self.m_b * self.b * self.b])?;
        let spring: Box<dyn UniaxialMaterial> = Box::new(ElasticBilin::rigid_plastic(my, 1e-5)?);
        let damper: Box<dyn UniaxialMaterial> = Box::new(Viscous::new(c, 1.0)?);
        add_element(d, INTERFACE, &[GROUND, BASE], |n, x| {
            Ok(Box::new(
                ZeroLength::new(
                    n,
                    x,
                    2,
                    3,
                    vec![spring, damper],
                    &[3, 3],
                    Orientation::default(),
                )?
                // the pier's Rayleigh damping acts on the spring (OpenSees: `-doRayleigh 1`)
                .with_rayleigh(true),
            ))
        })
    }

    /// DRB interface between `below` and the base node: `n_fibers` ENT fibers over `2b`.
    fn add_interface(&self, d: &mut Domain, below: NodeTag) -> Result<(), FeError> {
        let nf = self.n_fibers;
        if nf < 2 {
            return Err(FeError::BadParameter {
                model: MODEL,
                name: "n_fibers",
                value: nf as f64,
                reason: "must be at least 2",
            });
        }
        let dy = 2.0 * self.b / (nf - 1) as f64;
        let fibers = (0..nf)
            .map(|i| {
                let edge = if i == 0 || i == nf - 1 { 0.5 } else { 1.0 };
                Fiber::new(
                    -self.b + i as f64 * dy,
                    0.0,
                    edge * dy * 2.0 * self.l,
                    ENT::new(self.e_f)?,
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let section = Box::new(FiberSection2d::new(fibers)?);
        let vertical = Orientation {
            x: [0.0, 1.0, 0.0],
            yp: [-1.0, 0.0, 0.0],
        };
        // the pier's stiffness-proportional damping acts on the interface too (as the model
        // has always been run; OpenSees would need `-doRayleigh 1` for this)
        add_element(d, INTERFACE, &[below, BASE], |n, x| {
            Ok(Box::new(
                ZeroLengthSection::new(n, x, 2, 3, section, vertical)?.with_rayleigh(true),
            ))
        })
    }
}
