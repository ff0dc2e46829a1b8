//! Displacement-based beam-column (OpenSees `dispBeamColumn`, `DispBeamColumn2d/3d`), 2D and
//! 3D, with any [`CoordTransform`].
//!
//! In the basic system the axial displacement is linear and the transverse displacements are
//! cubic Hermitian, so the section deformations are `e(xi) = B(xi) v` (constant axial strain,
//! linear curvature; see the `interpolation` module). The basic forces and tangent are
//! `q = sum_i w_i L B_i^T s_i` and `kb = sum_i w_i L B_i^T k_i B_i`; the transformation maps
//! them to global forces and the global tangent (with its geometric stiffness). The element
//! holds no state of its own: each `update` sets every section from its committed state.

use super::dense::{add_congruent, invert, mul_transpose_vec, mul_vec, Mat6};
use super::integration::BeamIntegration;
use super::interpolation::strain_displacement;
use super::stations::{transf_2d, transf_3d, Frame, Stations};
use crate::transform::{CoordTransform, GeomTransf};
use crate::validate::invalid;
use faer::MatMut;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response, Section};

const NAME: &str = "dispBeamColumn";

/// Displacement-based (stiffness) beam-column element (2D: ndf 3, 3D: ndf 6).
#[derive(Clone, Debug)]
pub struct DispBeamColumn {
    frame: Frame,
    stations: Stations,
    /// Initial basic stiffness.
    kb0: Mat6,
    q: [f64; 6],
    kb: Mat6,
}

impl DispBeamColumn {
    /// Element between `nodes[0]` and `nodes[1]` with transformation `transf` (2D or 3D),
    /// `sections` (one per integration point, or one copied to every point) and the
    /// integration rule (OpenSees `element dispBeamColumn tag i j transfTag integrationTag`).
    ///
    /// Sections carry P and Mz (2D) or P, Mz, My and T (3D); shear codes are rejected (the
    /// kinematics have no shear strain), and the basic stiffness must be invertible.
    pub fn new(
        nodes: &[NodeIdx],
        transf: Box<dyn CoordTransform>,
        sections: Vec<Box<dyn Section>>,
        integration: &BeamIntegration,
    ) -> Result<Self, ElementError> {
        let frame = Frame::new(NAME, nodes, transf)?;
        let (nb, l) = (frame.nb, frame.transf.initial_length());
        let mut stations = Stations::new(NAME, sections, integration, l, nb, strain_displacement)?;
        stations
            .sections
            .iter_mut()
            .for_each(|s| s.revert_to_start());
        let mut kb0: Mat6 = [0.0; 36];
        for i in 0..stations.sections.len() {
            let k0 = stations.section_tangent(i, true);
            add_congruent(
                &mut kb0,
                &stations.interp[i],
                &k0,
                stations.order[i],
                nb,
                stations.wl[i],
            );
        }
        if invert(&kb0, nb).is_none() {
            return Err(invalid(
                NAME,
                "the basic stiffness is singular: the sections must carry P and Mz (2D) or \
                 P, Mz, My and T (3D)",
            ));
        }
        let mut el = Self {
            frame,
            stations,
            kb0,
            q: [0.0; 6],
            kb: kb0,
        };
        el.integrate();
        Ok(el)
    }

    /// 2D element (`ndm` must be 2) from node coordinates (2 per node).
    pub fn new_2d(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        sections: Vec<Box<dyn Section>>,
        integration: &BeamIntegration,
        transf: GeomTransf,
    ) -> Result<Self, ElementError> {
        let t = transf_2d(NAME, nodes, coords, ndm, transf)?;
        Self::new(nodes, t, sections, integration)
    }

    /// 3D element (`ndm` must be 3) with `vecxz` in the local x-z plane.
    pub fn new_3d(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        sections: Vec<Box<dyn Section>>,
        integration: &BeamIntegration,
        transf: GeomTransf,
        vecxz: [f64; 3],
    ) -> Result<Self, ElementError> {
        let t = transf_3d(NAME, nodes, coords, ndm, transf, vecxz)?;
        Self::new(nodes, t, sections, integration)
    }

    /// Lumped mass per unit length `rho >= 0` (OpenSees `-mass rho`): `rho L / 2` on every
    /// translational DOF of each node.
    pub fn with_mass(mut self, rho: f64) -> Result<Self, ElementError> {
        self.frame.set_mass(NAME, rho)?;
        Ok(self)
    }

    /// The coordinate transformation.
    pub fn transformation(&self) -> &dyn CoordTransform {
        self.frame.transf.as_ref()
    }

    /// Basic forces `q` at the trial state.
    pub fn basic_force(&self) -> &[f64] {
        &self.q[..self.frame.nb]
    }

    /// Basic tangent (row-major `nb x nb`) at the trial state.
    pub fn basic_stiffness(&self) -> &[f64] {
        let nb = self.frame.nb;
        &self.kb[..nb * nb]
    }

    /// The sections at the integration points.
    pub fn sections(&self) -> &[Box<dyn Section>] {
        &self.stations.sections
    }

    /// Sets every section to `B_i v` for the transformation's basic deformations.
    fn set_sections(&mut self) -> Result<(), ElementError> {
        let nb = self.frame.nb;
        let v = self.frame.transf.basic_deformation();
        for i in 0..self.stations.sections.len() {
            let n = self.stations.order[i];
            let mut e = [0.0; 6];
            mul_vec(&self.stations.interp[i], n, nb, v, &mut e);
            self.stations.sections[i].set_trial(&e[..n])?;
        }
        Ok(())
    }

    /// Integrates the basic forces and tangent from the sections' current states and sets
    /// the global force.
    fn integrate(&mut self) {
        let nb = self.frame.nb;
        self.q = [0.0; 6];
        self.kb = [0.0; 36];
        for i in 0..self.stations.sections.len() {
            let (n, wl) = (self.stations.order[i], self.stations.wl[i]);
            let b = &self.stations.interp[i];
            let mut qi = [0.0; 6];
            mul_transpose_vec(b, n, nb, self.stations.sections[i].resultant(), &mut qi);
            for c in 0..nb {
                self.q[c] += wl * qi[c];
            }
            let k = self.stations.section_tangent(i, false);
            add_congruent(&mut self.kb, b, &k, n, nb, wl);
        }
        self.frame.set_force(&self.q);
    }
}

impl Element for DispBeamColumn {
    fn state_cost(&self) -> usize {
        self.stations.state_cost()
    }
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.frame.save_state(w)?;
        self.stations.save_state(w)?;
        w.put(&self.q)?;
        w.put(&self.kb[..])?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.frame.restore_state(r)?;
        self.stations.restore_state(r)?;
        self.q = r.get()?;
        r.get_into(&mut self.kb)?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }

    /// Symmetric when the transformation's is: every built-in section has a symmetric
    /// tangent.
    fn symmetric_tangent(&self) -> bool {
        self.frame.transf.symmetric_tangent()
    }

    fn nodes(&self) -> &[NodeIdx] {
        &self.frame.nodes
    }

    fn ndf(&self) -> usize {
        self.frame.ndof / 2
    }

    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        let u = self.frame.check_trial(trial.u)?;
        self.frame.transf.update(u)?;
        self.set_sections()?;
        self.integrate();
        Ok(())
    }

    fn resisting_force(&self) -> &[f64] {
        &self.frame.force[..self.frame.ndof]
    }

    fn tangent(&self, k: MatMut<'_, f64>) {
        let nb = self.frame.nb;
        self.frame
            .transf
            .global_stiffness(&self.q[..nb], &self.kb[..nb * nb], k);
    }

    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        let nb = self.frame.nb;
        self.frame
            .transf
            .initial_global_stiffness(&self.kb0[..nb * nb], k);
    }

    fn has_mass(&self) -> bool {
        self.frame.rho > 0.0
    }

    fn mass(&self, m: MatMut<'_, f64>) {
        self.frame.add_mass(m);
    }

    fn commit(&mut self) -> Result<(), ElementError> {
        self.stations.sections.iter_mut().for_each(|s| s.commit());
        self.frame.transf.commit();
        self.integrate();
        Ok(())
    }

    fn revert(&mut self) {
        self.stations.sections.iter_mut().for_each(|s| s.revert());
        self.frame.transf.revert();
        self.integrate();
    }

    fn revert_to_start(&mut self) {
        self.stations
            .sections
            .iter_mut()
            .for_each(|s| s.revert_to_start());
        self.frame.transf.revert_to_start();
        self.integrate();
    }

    /// `GlobalForce`; `LocalForce` (end forces in the current local axes); `Deformation`
    /// (basic deformations); `Named("basicForce")`; `SectionForce`, `SectionDeformation`,
    /// `Fiber` of an integration point; `Named("integrationPoints" | "integrationWeights")`.
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        self.frame.response(&self.q, query).or_else(|| {
            self.stations
                .response(self.frame.transf.initial_length(), query)
        })
    }
}
