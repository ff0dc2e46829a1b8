//! Force-based beam-column (OpenSees `forceBeamColumn`, `ForceBeamColumn2d/3d`), 2D and 3D,
//! with any [`CoordTransform`].
//!
//! The flexibility formulation of Spacone, Filippou & Taucer (1996): section forces follow
//! from the basic forces by the exact equilibrium interpolation `s(xi) = b(xi) q`, the element
//! flexibility is `F = sum_i w_i L b_i^T f_i b_i` and the basic tangent is `F^-1` (consistent
//! with the converged element state). State determination iterates at the element level
//! until the section deformations are compatible with the basic deformations (see
//! [`ForceIteration`] and the `compatibility` module for the algorithm, the tolerance and the
//! subdivision safeguards). The transformation maps the basic forces and the basic tangent
//! to global forces and the global tangent (including its geometric stiffness).
//!
//! With [`ForceBeamColumn::with_cbdi`] the element is OpenSees's `forceBeamColumnCBDI`: the
//! section forces include the axial force times the transverse displacements interpolated
//! from the curvatures, and the state determination is OpenSees's (the `cbdi` module); the
//! sections, stations, transformation, mass and recorder queries are the same.
//!
//! Trial / commit protocol: as OpenSees, each `update` starts from the last *trial* state
//! (the previous call's converged forces and section deformations) and solves for the
//! increment since; because every section sets its trial state from its committed state,
//! the converged state depends only on the committed state and the trial displacement.
//! `revert` returns to the committed state, `commit` accepts the trial state.

use super::cbdi::{self, Cbdi};
use super::compatibility::{Compatibility, ForceIteration, ForceState, PointState};
use super::dense::{invert, Mat6};
use super::integration::BeamIntegration;
use super::interpolation::force_interpolation;
use super::stations::{transf_2d, transf_3d, Frame, Stations};
use crate::transform::{CoordTransform, GeomTransf};
use crate::validate::invalid;
use faer::MatMut;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response, Section};

const NAME: &str = "forceBeamColumn";

/// Force-based (flexibility) beam-column element (2D: ndf 3, 3D: ndf 6).
#[derive(Clone, Debug)]
pub struct ForceBeamColumn {
    frame: Frame,
    stations: Stations,
    /// Initial flexibility of every section.
    fs0: Vec<Mat6>,
    /// Initial basic stiffness `F0^-1`.
    kv0: Mat6,
    opts: ForceIteration,
    /// Curvature-based displacement interpolation (`forceBeamColumnCBDI`), if chosen.
    cbdi: Option<Box<Cbdi>>,
    trial: ForceState,
    work: ForceState,
    committed: ForceState,
    virgin: ForceState,
}

impl ForceBeamColumn {
    /// Element between `nodes[0]` and `nodes[1]` with transformation `transf` (2D or 3D),
    /// `sections` (one per integration point, or one copied to every point) and the
    /// integration rule (OpenSees `element forceBeamColumn tag i j transfTag integrationTag`).
    ///
    /// Sections carry P and Mz (2D; optionally Vy) or P, Mz, My and T (3D; optionally Vy, Vz):
    /// the element flexibility must be invertible, so a 3D section needs torsion.
    pub fn new(
        nodes: &[NodeIdx],
        transf: Box<dyn CoordTransform>,
        sections: Vec<Box<dyn Section>>,
        integration: &BeamIntegration,
    ) -> Result<Self, ElementError> {
        let frame = Frame::new(NAME, nodes, transf)?;
        let (nb, l) = (frame.nb, frame.transf.initial_length());
        let mut stations = Stations::new(NAME, sections, integration, l, nb, force_interpolation)?;
        let mut fs0 = Vec::with_capacity(stations.sections.len());
        let mut points = Vec::with_capacity(stations.sections.len());
        let mut f0: Mat6 = [0.0; 36];
        for i in 0..stations.sections.len() {
            let n = stations.order[i];
            stations.sections[i].revert_to_start();
            let k0 = stations.section_tangent(i, true);
            let f = invert(&k0, n).ok_or_else(|| {
                invalid(NAME, format!("section {i} has a singular initial tangent"))
            })?;
            super::dense::add_congruent(&mut f0, &stations.interp[i], &f, n, nb, stations.wl[i]);
            fs0.push(f);
            let mut sr = [0.0; 6];
            sr[..n].copy_from_slice(&stations.sections[i].resultant()[..n]);
            points.push(PointState {
                vs: [0.0; 6],
                fs: f,
                sr,
            });
        }
        let kv0 = invert(&f0, nb).ok_or_else(|| {
            invalid(
                NAME,
                "the element flexibility is singular: the sections must carry P and Mz \
                 (2D) or P, Mz, My and T (3D)",
            )
        })?;
        let virgin = ForceState {
            v: [0.0; 6],
            q: [0.0; 6],
            kv: kv0,
            points,
        };
        let mut el = Self {
            frame,
            stations,
            fs0,
            kv0,
            opts: ForceIteration::default(),
            cbdi: None,
            trial: virgin.clone(),
            work: virgin.clone(),
            committed: virgin.clone(),
            virgin,
        };
        el.frame.set_force(&el.trial.q);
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

    /// 3D element (`ndm` must be 3) with `vecxz` in the local x-z plane (OpenSees
    /// `geomTransf ... vecxz`).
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

    /// Sets the element-level iteration controls (OpenSees `-iter maxIter tol`). With
    /// [`ForceBeamColumn::with_cbdi`], `tol` is OpenSees's absolute energy tolerance and
    /// `max_subdivisions` is not used.
    pub fn with_iteration(mut self, opts: ForceIteration) -> Result<Self, ElementError> {
        self.opts = opts.checked(self.type_name())?;
        Ok(self)
    }

    /// Switches to the curvature-based displacement interpolation of OpenSees
    /// `forceBeamColumnCBDI` (element-level P-small-delta; see the `cbdi` module): 2D only,
    /// sections with P and Mz, no plastic-hinge integration. Call on a virgin element.
    pub fn with_cbdi(mut self, integration: &BeamIntegration) -> Result<Self, ElementError> {
        let c = Cbdi::new(&self.stations, integration, self.frame.nb)?;
        self.cbdi = Some(Box::new(c));
        Ok(self)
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
        &self.trial.q[..self.frame.nb]
    }

    /// Basic tangent `F^-1` (row-major `nb x nb`) at the trial state.
    pub fn basic_stiffness(&self) -> &[f64] {
        let nb = self.frame.nb;
        &self.trial.kv[..nb * nb]
    }

    /// The sections at the integration points.
    pub fn sections(&self) -> &[Box<dyn Section>] {
        &self.stations.sections
    }
}

impl Element for ForceBeamColumn {
    fn state_cost(&self) -> usize {
        self.stations.state_cost()
    }
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.frame.save_state(w)?;
        self.stations.save_state(w)?;
        self.trial.save_state(w)?;
        self.work.save_state(w)?;
        self.committed.save_state(w)?;
        if let Some(c) = &self.cbdi {
            w.put(&c.fresh)?;
        }
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.frame.restore_state(r)?;
        self.stations.restore_state(r)?;
        self.trial.restore_state(r)?;
        self.work.restore_state(r)?;
        self.committed.restore_state(r)?;
        if let Some(c) = &mut self.cbdi {
            c.fresh = r.get()?;
        }
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        if self.cbdi.is_some() {
            cbdi::NAME
        } else {
            NAME
        }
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
        let nb = self.frame.nb;
        let mut v = [0.0; 6];
        v[..nb].copy_from_slice(&self.frame.transf.basic_deformation()[..nb]);
        if let Some(c) = &mut self.cbdi {
            if c.fresh || v[..nb] != self.trial.v[..nb] {
                let l = self.frame.transf.initial_length();
                c.solve(&mut self.stations, self.opts, &mut self.trial, &v, l)?;
            }
        } else if v[..nb] != self.trial.v[..nb] {
            let mut solver = Compatibility {
                nb,
                stations: &mut self.stations,
                fs0: &self.fs0,
                opts: self.opts,
            };
            solver.solve(&mut self.trial, &mut self.work, &v)?;
        }
        self.frame.set_force(&self.trial.q);
        Ok(())
    }

    fn resisting_force(&self) -> &[f64] {
        &self.frame.force[..self.frame.ndof]
    }

    fn tangent(&self, k: MatMut<'_, f64>) {
        let nb = self.frame.nb;
        self.frame
            .transf
            .global_stiffness(&self.trial.q[..nb], &self.trial.kv[..nb * nb], k);
    }

    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        let nb = self.frame.nb;
        self.frame
            .transf
            .initial_global_stiffness(&self.kv0[..nb * nb], k);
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
        self.committed.assign(&self.trial);
        self.frame.set_force(&self.trial.q);
        Ok(())
    }

    fn revert(&mut self) {
        self.stations.sections.iter_mut().for_each(|s| s.revert());
        self.frame.transf.revert();
        self.trial.assign(&self.committed);
        if let Some(c) = &mut self.cbdi {
            // As OpenSees's revertToLastCommit: the sections take the element's committed
            // deformations, and the next update iterates.
            for (s, p) in self
                .stations
                .sections
                .iter_mut()
                .zip(&self.committed.points)
            {
                let n = s.order();
                // The committed deformations were accepted by the section before.
                let _ = s.set_trial(&p.vs[..n]);
            }
            c.fresh = true;
        }
        self.frame.set_force(&self.trial.q);
    }

    fn revert_to_start(&mut self) {
        self.stations
            .sections
            .iter_mut()
            .for_each(|s| s.revert_to_start());
        self.frame.transf.revert_to_start();
        self.trial.assign(&self.virgin);
        self.committed.assign(&self.virgin);
        if let Some(c) = &mut self.cbdi {
            c.fresh = true;
        }
        self.frame.set_force(&self.trial.q);
    }

    /// `GlobalForce`; `LocalForce` (end forces in the current local axes); `Deformation`
    /// (basic deformations); `Named("basicForce")`; `SectionForce`, `SectionDeformation`,
    /// `Fiber` of an integration point; `Named("integrationPoints" | "integrationWeights")`.
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        self.frame.response(&self.trial.q, query).or_else(|| {
            self.stations
                .response(self.frame.transf.initial_length(), query)
        })
    }
}
