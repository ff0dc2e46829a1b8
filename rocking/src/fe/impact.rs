//! A rocking column on a rotational spring with the zero-length impact rocking element
//! (Section 4.3.3, Fig. 4.35).

use super::column::{add_element, Column, ColumnBeams, ColumnModel, BASE, GROUND, INTERFACE};
use super::error::{count, positive, FeError};
use seisfe_elements::{
    ElasticSection2d, ImpactRockingParams, Orientation, ZeroLength, ZeroLengthImpactRocking,
};
use seisfe_kernel::{EleTag, UniaxialMaterial};
use seisfe_materials::ElasticBilin;

const MODEL: &str = "ImpactRockingColumn";

/// Tag of the left pivot's impact element when [`ImpactRockingColumn::two_pivots`].
const LEFT_PIVOT: EleTag = EleTag(3);

/// A column-foundation rocking system modelled as in Fig. 4.35: a quasi-rigid column of `nel`
/// corotational elastic beams of height `h` with the superstructure mass `m_r` at the top and
/// the foundation mass `m_b` at the base; at the base centre a `zeroLength` rotational spring
/// `ElasticBilin(My/θ_y, 0, θ_y)` with the uplift moment `My = (m_r + m_b) g b` (rocking
/// initiation as the SM) in parallel with the [`ZeroLengthImpactRocking`] element (tag 1,
/// the model's interface) that dissipates the impacts; the rotational mass
/// `ΔI_o = (m_r + m_b) b²` (Section 4.3.3, column-foundation) split over the column nodes, so
/// the inertia about the base centre equals the one about a pivot. The base node's
/// translations are fixed. With [`ImpactBody::Uniform`] the body is instead a uniform
/// rectangle `2b x 2h` (the rocking shear wall of Section 5.3); with
/// [`ImpactRockingColumn::two_pivots`] one impact element sits at each pivot (Fig. 5.13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpactRockingColumn {
    /// The impact element's parameters (masses, geometry, restitution, `C_p`, `θ̇_min`, g).
    pub params: ImpactRockingParams,
    /// Number of column elements (default 1).
    pub nel: usize,
    /// Column section (default `E = 1e10`, `A = 1`, `I = 1`: quasi-rigid for the N-kg-m
    /// example of Fig. 4.36).
    pub section: ElasticSection2d,
    /// Rotation at which the spring reaches `My` (default 1e-5 rad).
    pub theta_y: f64,
    /// How the masses are laid out (default [`ImpactBody::Lumped`]).
    pub body: ImpactBody,
    /// Two impact elements, one per pivot (Fig. 5.13): the interface (tag 1) takes the
    /// right pivot's impacts (`r_er`, `r_el = 1`) and tag 3 the left pivot's (`r_er = 1`,
    /// `r_el`), recorded in [`ColumnModel::recorded`]; default `false`: one element with
    /// both factors.
    pub two_pivots: bool,
}

/// The mass layout of an [`ImpactRockingColumn`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImpactBody {
    /// Fig. 4.35: `m_r` on the top node at height `h`, `m_b` on the base node,
    /// `ΔI_o = (m_r + m_b) b²`.
    Lumped,
    /// A uniform rectangular body `2b x 2h` of mass `m_r` (`h` the half height, as the
    /// element's convention for a block): a column of height `2h` with the masses of a
    /// uniform column (`m_r / nel`, half at the ends), `m_b` added on the base node, and
    /// `ΔI_o = 4/3 m_r b² + m_b b²` (the block's inertia about a pivot `4/3 m_r R²` minus the
    /// column's `4/3 m_r h²`, as the SM's `ΔI_o`).
    Uniform,
}

impl ImpactRockingColumn {
    /// The model with the defaults above.
    pub fn new(params: ImpactRockingParams) -> Self {
        Self {
            params,
            nel: 1,
            section: ElasticSection2d {
                e: 1e10,
                a: 1.0,
                iz: 1.0,
            },
            theta_y: 1e-5,
            body: ImpactBody::Lumped,
            two_pivots: false,
        }
    }

    /// Uplift moment of the spring `My = (m_r + m_b) g b`.
    pub fn yield_moment(&self) -> f64 {
        let p = &self.params;
        (p.m_r + p.m_b) * p.g * p.b
    }

    /// Builds the model and runs its gravity stage.
    pub fn build(&self) -> Result<ColumnModel, FeError> {
        self.build_with(&ColumnBeams::Elastic(self.section))
    }

    /// Builds the model with the column's elements made of `beams` instead of the elastic
    /// [`ImpactRockingColumn::section`] (e.g. the fiber wall of Section 5.3, Fig. 5.15), and
    /// runs its gravity stage.
    pub fn build_with(&self, beams: &ColumnBeams) -> Result<ColumnModel, FeError> {
        let p = self.params;
        let nel = count(MODEL, "nel", self.nel)?;
        positive(MODEL, "theta_y", self.theta_y)?;
        let h = positive(MODEL, "h", p.h)?;
        let (height, mut masses, rotational) = match self.body {
            ImpactBody::Lumped => {
                let mut masses = vec![0.0; nel + 1];
                masses[nel] = p.m_r;
                (h, masses, (p.m_r + p.m_b) * p.b * p.b)
            }
            ImpactBody::Uniform => (
                2.0 * h,
                Column::uniform_masses(p.m_r, nel),
                (4.0 / 3.0 * p.m_r + p.m_b) * p.b * p.b,
            ),
        };
        masses[0] += p.m_b;
        let column = Column {
            height,
            nel,
            beams: beams.clone(),
            masses,
            rotational_mass: rotational / (nel + 1) as f64,
            base_fixity: [true, true, false],
        };
        let mut d = column.domain()?;
        let (right, left) = if self.two_pivots {
            (
                ImpactRockingParams { r_el: 1.0, ..p },
                Some(ImpactRockingParams { r_er: 1.0, ..p }),
            )
        } else {
            (p, None)
        };
        add_element(&mut d, INTERFACE, &[BASE, GROUND], |n, x| {
            Ok(Box::new(ZeroLengthImpactRocking::new(n, x, 2, right)?))
        })?;
        if let Some(left) = left {
            add_element(&mut d, LEFT_PIVOT, &[BASE, GROUND], |n, x| {
                Ok(Box::new(ZeroLengthImpactRocking::new(n, x, 2, left)?))
            })?;
        }
        let spring: Box<dyn UniaxialMaterial> = Box::new(ElasticBilin::rigid_plastic(
            self.yield_moment(),
            self.theta_y,
        )?);
        add_element(&mut d, EleTag(2), &[GROUND, BASE], |n, x| {
            Ok(Box::new(ZeroLength::new(
                n,
                x,
                2,
                3,
                vec![spring],
                &[3],
                Orientation::default(),
            )?))
        })?;
        let mut model = column.gravity(d, p.g, INTERFACE)?;
        if self.two_pivots {
            model.recorded.push(LEFT_PIVOT);
        }
        Ok(model)
    }
}
