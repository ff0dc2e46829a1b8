//! What the force- and displacement-based beam-columns share: the two nodes with their
//! coordinate transformation and lumped mass ([`Frame`]), the sections at the integration
//! points with their interpolation matrices ([`Stations`]), and the recorder queries.

use super::dense::Mat6;
use super::integration::BeamIntegration;
use crate::transform::{CoordTransform, GeomTransf};
use crate::validate::{invalid, non_negative, two_nodes};
use faer::MatMut;
use seisfe_kernel::{ElementError, NodeIdx, Response, Section, SectionCode};

/// Interpolation of one section: `(element name, codes, xi, L, nb) -> row-major matrix`.
pub(crate) type Interpolation =
    fn(&str, &[SectionCode], f64, f64, usize) -> Result<Mat6, ElementError>;

/// Nodes, transformation, lumped mass and the global force buffer of a two-node frame element.
#[derive(Clone, Debug)]
pub(crate) struct Frame {
    pub(crate) nodes: [NodeIdx; 2],
    pub(crate) transf: Box<dyn CoordTransform>,
    /// Basic components (3 or 6).
    pub(crate) nb: usize,
    /// Element DOFs (6 or 12).
    pub(crate) ndof: usize,
    /// Lumped mass per unit length.
    pub(crate) rho: f64,
    pub(crate) force: [f64; 12],
}

impl Frame {
    /// Writes the transformation's state and the global force (checkpoints).
    pub(crate) fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.transf.save_state(w)?;
        w.put(&self.force[..])
    }
    /// Reads back what [`Frame::save_state`] wrote.
    pub(crate) fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.transf.restore_state(r)?;
        r.get_into(&mut self.force)
    }

    pub(crate) fn new(
        element: &str,
        nodes: &[NodeIdx],
        transf: Box<dyn CoordTransform>,
    ) -> Result<Self, ElementError> {
        let nodes: [NodeIdx; 2] = nodes
            .try_into()
            .map_err(|_| invalid(element, format!("needs 2 nodes, got {}", nodes.len())))?;
        let nb = transf.num_basic();
        let ndf = transf.ndf();
        if !matches!((nb, ndf), (3, 3) | (6, 6)) {
            return Err(invalid(
                element,
                format!("transformation with {nb} basic components and ndf {ndf} is not 2D or 3D"),
            ));
        }
        Ok(Self {
            nodes,
            transf,
            nb,
            ndof: 2 * ndf,
            rho: 0.0,
            force: [0.0; 12],
        })
    }

    /// Sets the lumped mass per unit length `rho >= 0`: `rho L / 2` on every translational
    /// DOF of each node (OpenSees `-mass`).
    pub(crate) fn set_mass(&mut self, element: &str, rho: f64) -> Result<(), ElementError> {
        self.rho = non_negative(element, "mass", rho)?;
        Ok(())
    }

    /// Global force from basic forces `q`.
    pub(crate) fn set_force(&mut self, q: &[f64]) {
        self.transf
            .global_force(&q[..self.nb], &mut self.force[..self.ndof]);
    }

    /// Adds the lumped mass matrix into `m`.
    pub(crate) fn add_mass(&self, mut m: MatMut<'_, f64>) {
        let ndf = self.ndof / 2;
        let ntr = if ndf == 3 { 2 } else { 3 };
        let half = 0.5 * self.rho * self.transf.initial_length();
        for node in 0..2 {
            for d in 0..ntr {
                m[(node * ndf + d, node * ndf + d)] += half;
            }
        }
    }

    /// Trial displacements of the element's DOFs, checked.
    pub(crate) fn check_trial<'a>(&self, u: &'a [f64]) -> Result<&'a [f64], ElementError> {
        crate::validate::trial_slice("beam-column trial displacement", u, self.ndof)?;
        Ok(&u[..self.ndof])
    }

    /// `GlobalForce`, `LocalForce` (end forces from the basic forces, as OpenSees's
    /// `localForce`: no P-Delta shear), `Deformation` (basic deformations) and
    /// `Named("basicForce")` (basic forces `q`).
    pub(crate) fn response(&self, q: &[f64], query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::GlobalForce => Some(self.force[..self.ndof].to_vec()),
            Response::LocalForce => Some(crate::transform::local_force_from_basic(
                &q[..self.nb],
                self.transf.initial_length(),
            )),
            Response::Deformation => Some(self.transf.basic_deformation().to_vec()),
            Response::Named(n) if n == "basicForce" => Some(q[..self.nb].to_vec()),
            _ => None,
        }
    }
}

/// Builds the transformation of a 2D element from node coordinates.
pub(crate) fn transf_2d(
    element: &str,
    nodes: &[NodeIdx],
    coords: &[&[f64]],
    ndm: usize,
    transf: GeomTransf,
) -> Result<Box<dyn CoordTransform>, ElementError> {
    if ndm != 2 {
        return Err(invalid(element, format!("new_2d needs ndm = 2, got {ndm}")));
    }
    two_nodes(element, nodes, coords, ndm)?;
    transf.build_2d(coords[0], coords[1])
}

/// Builds the transformation of a 3D element from node coordinates and `vecxz`.
pub(crate) fn transf_3d(
    element: &str,
    nodes: &[NodeIdx],
    coords: &[&[f64]],
    ndm: usize,
    transf: GeomTransf,
    vecxz: [f64; 3],
) -> Result<Box<dyn CoordTransform>, ElementError> {
    if ndm != 3 {
        return Err(invalid(element, format!("new_3d needs ndm = 3, got {ndm}")));
    }
    two_nodes(element, nodes, coords, ndm)?;
    transf.build_3d(coords[0], coords[1], vecxz)
}

/// The sections at the integration points, with their locations, weights times length and
/// interpolation matrices (row-major `order x nb`).
#[derive(Clone, Debug)]
pub(crate) struct Stations {
    pub(crate) sections: Vec<Box<dyn Section>>,
    pub(crate) xi: Vec<f64>,
    /// `w_i L`.
    pub(crate) wl: Vec<f64>,
    pub(crate) interp: Vec<Mat6>,
    pub(crate) order: Vec<usize>,
}

impl Stations {
    /// The sections' [`Section::state_cost`], added up: the element's
    /// [`seisfe_kernel::Element::state_cost`].
    pub(crate) fn state_cost(&self) -> usize {
        self.sections.iter().map(|s| s.state_cost()).sum()
    }

    /// Writes every section's state (checkpoints).
    pub(crate) fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.sections.iter().try_for_each(|s| s.save_state(w))
    }
    /// Reads back what [`Stations::save_state`] wrote.
    pub(crate) fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.sections
            .iter_mut()
            .try_for_each(|s| s.restore_state(r))
    }

    /// One section per point, or a single section copied to every point (OpenSees
    /// `beamIntegration Lobatto tag secTag N`).
    pub(crate) fn new(
        element: &str,
        mut sections: Vec<Box<dyn Section>>,
        integration: &BeamIntegration,
        length: f64,
        nb: usize,
        interpolation: Interpolation,
    ) -> Result<Self, ElementError> {
        let n = integration.len();
        if sections.len() == 1 && n > 1 {
            sections = (0..n).map(|_| sections[0].clone()).collect();
        }
        if sections.len() != n {
            return Err(invalid(
                element,
                format!(
                    "{} sections for {n} integration points (give 1 or {n})",
                    sections.len()
                ),
            ));
        }
        let (points, weights) = integration.at_length(length)?;
        let mut interp = Vec::with_capacity(n);
        let mut order = Vec::with_capacity(n);
        for (s, &xi) in sections.iter().zip(&points) {
            if s.order() == 0 || s.order() > 6 {
                return Err(invalid(
                    element,
                    format!("section {} has order {}", s.type_name(), s.order()),
                ));
            }
            interp.push(interpolation(element, s.codes(), xi, length, nb)?);
            order.push(s.order());
        }
        Ok(Self {
            sections,
            xi: points,
            wl: weights.iter().map(|w| w * length).collect(),
            interp,
            order,
        })
    }

    /// Trial tangent (or, with `initial`, the initial tangent) of section `i`, row-major.
    pub(crate) fn section_tangent(&self, i: usize, initial: bool) -> Mat6 {
        let n = self.order[i];
        let mut k = [0.0; 36];
        let view = MatMut::from_row_major_slice_mut(&mut k[..n * n], n, n);
        if initial {
            self.sections[i].initial_tangent(view);
        } else {
            self.sections[i].tangent(view);
        }
        k
    }

    /// `SectionForce`, `SectionDeformation` and `Fiber` of point `point`, delegated to the
    /// section; `Named("integrationPoints")` (locations `x`) and `Named("integrationWeights")`
    /// (`w L`), as OpenSees's `integrationPoints` / `integrationWeights`.
    pub(crate) fn response(&self, length: f64, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::SectionForce { point } => {
                Some(self.sections.get(*point)?.resultant().to_vec())
            }
            Response::SectionDeformation { point } => {
                Some(self.sections.get(*point)?.deformation().to_vec())
            }
            Response::Fiber { point, .. } => self.sections.get(*point)?.response(query),
            Response::Named(n) if n == "integrationPoints" => {
                Some(self.xi.iter().map(|x| x * length).collect())
            }
            Response::Named(n) if n == "integrationWeights" => Some(self.wl.clone()),
            _ => None,
        }
    }
}
