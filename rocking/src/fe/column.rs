//! The parts every FE rocking model shares: a vertical column of corotational elastic beams
//! with lumped masses above a fixed ground node, and the gravity stage.

use super::error::FeError;
use seisfe_elements::{
    BeamIntegration, ElasticBeamColumn, ElasticSection2d, ForceBeamColumn, GeomTransf, LineMass,
};
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, Element, ElementError, LinearSeries, LoadPattern,
    ModelError, NodeIdx, NodeTag, Section,
};
use seisfe_solvers::linear::default_solver;
use seisfe_solvers::{LoadControl, Newton, NormTest};

/// Tag of the fixed ground node (at the origin).
pub(crate) const GROUND: NodeTag = NodeTag(1);
/// Tag of the column's base node (coincident with the ground node).
pub(crate) const BASE: NodeTag = NodeTag(2);
/// Tag of the interface element between ground and base.
pub(crate) const INTERFACE: EleTag = EleTag(1);

/// An FE rocking model after its gravity stage: the domain and the tags of interest.
#[derive(Debug)]
pub struct ColumnModel {
    /// The model (ndm 2, ndf 3), gravity applied and held constant, time reset to 0.
    pub domain: Domain,
    /// The column's base node (the rocking rotation is minus its rotation).
    pub base: NodeTag,
    /// The column's top node.
    pub top: NodeTag,
    /// The interface element between the ground node and `base` (spring, fiber section or
    /// impact element).
    pub interface: EleTag,
    /// Further elements whose `LocalForce` is recorded at every step (the second pivot's
    /// impact element of [`ImpactRockingColumn::two_pivots`](super::ImpactRockingColumn)).
    pub recorded: Vec<EleTag>,
}

/// The beam-columns of a rocking model's column (its body), from the base node up.
#[derive(Clone, Debug)]
pub enum ColumnBeams {
    /// Corotational elastic beams of this section (the builders' default, a quasi-rigid
    /// block when `E` is large).
    Elastic(ElasticSection2d),
    /// Force-based beam-columns (Spacone et al. 1996, OpenSees `forceBeamColumn`) with
    /// `section` at every point of `integration`: a deformable body such as the fiber shear
    /// wall of Section 5.2.
    Force {
        /// The section (e.g. a fiber section aggregated with a shear spring).
        section: Box<dyn Section>,
        /// The integration rule (e.g. Lobatto 5).
        integration: BeamIntegration,
        /// Geometric transformation.
        transf: GeomTransf,
    },
}

/// The column of a model: `nel` corotational elastic beams from the base node (tag 2, at
/// the origin) to height `height` (nodes 2..=nel+2), above the ground node 1 (fixed).
pub(crate) struct Column {
    pub height: f64,
    pub nel: usize,
    pub beams: ColumnBeams,
    /// Translational mass (x and y) of each column node, base first (length `nel + 1`).
    pub masses: Vec<f64>,
    /// Rotational mass of each column node.
    pub rotational_mass: f64,
    /// Fixity of the base node (x, y, rotation).
    pub base_fixity: [bool; 3],
}

impl Column {
    /// Lumped masses of a uniform column of total mass `m`: `m / nel` inside, half at the
    /// two ends (as the OpenSees scripts).
    pub fn uniform_masses(m: f64, nel: usize) -> Vec<f64> {
        let mut v = vec![m / nel as f64; nel + 1];
        v[0] /= 2.0;
        v[nel] /= 2.0;
        v
    }

    /// The domain with ground, column nodes, masses, fixities and beams (tags 10, 11, ...).
    pub fn domain(&self) -> Result<Domain, FeError> {
        let mut d = Domain::new(2, 3)?;
        d.add_node(GROUND, &[0.0, 0.0])?;
        d.fix(GROUND, &[true, true, true])?;
        for k in 0..=self.nel {
            let tag = node(k);
            d.add_node(tag, &[0.0, self.height * k as f64 / self.nel as f64])?;
            let m = self.masses[k];
            d.set_mass(tag, &[m, m, self.rotational_mass])?;
        }
        d.fix(BASE, &self.base_fixity)?;
        for e in 0..self.nel {
            add_element(
                &mut d,
                EleTag(10 + e as u32),
                &[node(e), node(e + 1)],
                |n, c| self.beams.element(n, c),
            )?;
        }
        Ok(d)
    }

    /// The tag of the top node.
    pub fn top(&self) -> NodeTag {
        node(self.nel)
    }

    /// Applies the weight `-m_i g` of every column node in 10 static LoadControl steps of 0.1
    /// (Newton, NormDispIncr 1e-12), then holds it (`loadConst -time 0`).
    pub fn gravity(
        &self,
        mut d: Domain,
        g: f64,
        interface: EleTag,
    ) -> Result<ColumnModel, FeError> {
        let loads = (0..=self.nel)
            .map(|k| d.nodal_load(node(k), &[0.0, -self.masses[k] * g, 0.0]))
            .collect::<Result<Vec<_>, _>>()?;
        d.add_pattern(LoadPattern::Plain {
            tag: 1,
            series: Box::new(LinearSeries(1.0)),
            loads,
            constant: None,
        })?;
        let mut an = Analysis::new(AnalysisSetup::new(
            Box::new(LoadControl::new(0.1)?),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-12, 50)?),
            default_solver(d.total_dofs(), false),
        ));
        for _ in 0..10 {
            an.step(&mut d, 0.0)?;
        }
        d.load_const();
        d.set_time(0.0);
        Ok(ColumnModel {
            domain: d,
            base: BASE,
            top: self.top(),
            interface,
            recorded: Vec::new(),
        })
    }
}

impl ColumnModel {
    /// Initial condition of free rocking (OpenSees `setNodeDisp`): turns the column (base
    /// to top) rigidly by `theta` about its base node (`θ > 0`: top towards `+x`) and lifts
    /// it by `lift`, on top of the committed (gravity) state; velocities stay zero. A body
    /// lifted on one edge of a base of half-width `b` has `lift = b sin |θ|` (its pivot then
    /// moves inwards by `b (1 - cos θ)`, second order in `θ`).
    pub fn tilt(&mut self, theta: f64, lift: f64) -> Result<(), FeError> {
        let (s, c) = theta.sin_cos();
        for tag in self.base.0..=self.top.0 {
            let node = NodeTag(tag);
            let y = self.domain.coords(node)?[1] - self.domain.coords(self.base)?[1];
            let d = &mut self.domain;
            let (ux, uy, rz) = (
                d.node_disp(node, 0)?,
                d.node_disp(node, 1)?,
                d.node_disp(node, 2)?,
            );
            d.set_node_disp(node, 0, ux + y * s)?;
            d.set_node_disp(node, 1, uy + lift + y * (c - 1.0))?;
            d.set_node_disp(node, 2, rz - theta)?;
        }
        Ok(())
    }
}

impl ColumnBeams {
    /// One beam-column between the nodes `n` at `c`.
    fn element(&self, n: &[NodeIdx], c: &[&[f64]]) -> Result<Box<dyn Element>, ElementError> {
        Ok(match self {
            ColumnBeams::Elastic(section) => Box::new(ElasticBeamColumn::new_2d(
                n,
                c,
                2,
                *section,
                GeomTransf::Corotational,
                LineMass::None,
            )?),
            ColumnBeams::Force {
                section,
                integration,
                transf,
            } => Box::new(ForceBeamColumn::new_2d(
                n,
                c,
                2,
                vec![section.clone()],
                integration,
                *transf,
            )?),
        })
    }
}

/// Tag of column node `k` (0 = base).
fn node(k: usize) -> NodeTag {
    NodeTag(2 + k as u32)
}

/// Adds the element `build` makes from the nodes' indices and coordinates.
pub(crate) fn add_element(
    d: &mut Domain,
    tag: EleTag,
    nodes: &[NodeTag],
    build: impl FnOnce(&[NodeIdx], &[&[f64]]) -> Result<Box<dyn Element>, ElementError>,
) -> Result<(), FeError> {
    let (idx, coords) = d.element_nodes(tag, nodes)?;
    let element = build(&idx, &coords).map_err(|source| ModelError::Element {
        element: tag,
        source,
    })?;
    d.add_element(tag, element)?;
    Ok(())
}
