//! Linear and P-Delta transformations (OpenSees `LinearCrdTransf2d/3d`, `PDeltaCrdTransf2d/3d`).
//!
//! Both use the constant compatibility matrix `v = B u` of small displacements. The P-Delta
//! variant adds the shear couple of the axial force on the relative transverse displacement
//! `Delta` of the two ends: local forces `N Delta / L` at the ends, geometric stiffness
//! `(N / L) [1 -1; -1 1]` on each transverse direction. The tangent is OpenSees's
//! (`PDeltaCrdTransf2d/3d::getGlobalStiffMatrix`): `B^T kb B` plus that geometric stiffness,
//! symmetric, without the term `(Delta / L) dN/du` of the exact derivative. Newton then
//! converges as in OpenSees (the omitted term is second order in the small displacements)
//! and the tangent may go to a symmetric solver (`system ProfileSPD`, `UmfPack` on SPD).

use super::axes::{axes_2d, axes_3d, block_rotation};
use super::CoordTransform;
use crate::matrix::{add_into, from_row_major};
use faer::MatMut;
use nalgebra::{SMatrix, SVector};
use seisfe_kernel::ElementError;

/// Linear or P-Delta transformation with `NB` basic deformations and `ND` element DOFs.
/// Use the aliases [`LinearTransf2d`] and [`LinearTransf3d`].
#[derive(Clone, Debug)]
pub struct SmallTransf<const NB: usize, const ND: usize> {
    pdelta: bool,
    length: f64,
    axes: [[f64; 3]; 3],
    /// `v = bg u` (global).
    bg: SMatrix<f64, NB, ND>,
    /// Rows giving the relative transverse local displacements (y, z) from global `u`.
    tr: SMatrix<f64, 2, ND>,
    /// Block rotation global -> local.
    rot: SMatrix<f64, ND, ND>,
    u: SVector<f64, ND>,
    u_commit: SVector<f64, ND>,
    v: [f64; NB],
}

/// 2D (ndf 3) Linear / P-Delta transformation.
pub type LinearTransf2d = SmallTransf<3, 6>;
/// 3D (ndf 6) Linear / P-Delta transformation.
pub type LinearTransf3d = SmallTransf<6, 12>;

impl SmallTransf<3, 6> {
    /// OpenSees `geomTransf Linear` in 2D, nodes at `xi`, `xj` (2 coordinates each).
    pub fn linear(xi: &[f64], xj: &[f64]) -> Result<Self, ElementError> {
        Self::new_2d(xi, xj, false)
    }

    /// OpenSees `geomTransf PDelta` in 2D.
    pub fn pdelta(xi: &[f64], xj: &[f64]) -> Result<Self, ElementError> {
        Self::new_2d(xi, xj, true)
    }

    fn new_2d(xi: &[f64], xj: &[f64], pdelta: bool) -> Result<Self, ElementError> {
        let (l, axes) = axes_2d(name(pdelta), xi, xj)?;
        // Local compatibility: v0 = uxJ - uxI, v1,2 = theta - (uyJ - uyI) / L.
        let mut a = SMatrix::<f64, 3, 6>::zeros();
        a[(0, 0)] = -1.0;
        a[(0, 3)] = 1.0;
        for (r, th) in [(1, 2), (2, 5)] {
            a[(r, 1)] = 1.0 / l;
            a[(r, 4)] = -1.0 / l;
            a[(r, th)] = 1.0;
        }
        let mut tr_local = SMatrix::<f64, 2, 6>::zeros();
        tr_local[(0, 1)] = -1.0;
        tr_local[(0, 4)] = 1.0;
        Ok(Self::assemble(pdelta, l, axes, a, tr_local))
    }
}

impl SmallTransf<6, 12> {
    /// OpenSees `geomTransf Linear` in 3D with `vecxz` in the local x-z plane.
    pub fn linear(xi: &[f64], xj: &[f64], vecxz: [f64; 3]) -> Result<Self, ElementError> {
        Self::new_3d(xi, xj, vecxz, false)
    }

    /// OpenSees `geomTransf PDelta` in 3D.
    pub fn pdelta(xi: &[f64], xj: &[f64], vecxz: [f64; 3]) -> Result<Self, ElementError> {
        Self::new_3d(xi, xj, vecxz, true)
    }

    fn new_3d(xi: &[f64], xj: &[f64], vecxz: [f64; 3], pdelta: bool) -> Result<Self, ElementError> {
        let (l, axes) = axes_3d(name(pdelta), xi, xj, vecxz)?;
        let mut a = SMatrix::<f64, 6, 12>::zeros();
        a[(0, 0)] = -1.0;
        a[(0, 6)] = 1.0;
        // theta_z = rz - (uyJ - uyI) / L
        for (r, th) in [(1, 5), (2, 11)] {
            a[(r, 1)] = 1.0 / l;
            a[(r, 7)] = -1.0 / l;
            a[(r, th)] = 1.0;
        }
        // theta_y = ry + (uzJ - uzI) / L
        for (r, th) in [(3, 4), (4, 10)] {
            a[(r, 2)] = -1.0 / l;
            a[(r, 8)] = 1.0 / l;
            a[(r, th)] = 1.0;
        }
        a[(5, 3)] = -1.0;
        a[(5, 9)] = 1.0;
        let mut tr_local = SMatrix::<f64, 2, 12>::zeros();
        tr_local[(0, 1)] = -1.0;
        tr_local[(0, 7)] = 1.0;
        tr_local[(1, 2)] = -1.0;
        tr_local[(1, 8)] = 1.0;
        Ok(Self::assemble(pdelta, l, axes, a, tr_local))
    }
}

fn name(pdelta: bool) -> &'static str {
    if pdelta {
        "geomTransf PDelta"
    } else {
        "geomTransf Linear"
    }
}

impl<const NB: usize, const ND: usize> SmallTransf<NB, ND> {
    fn assemble(
        pdelta: bool,
        length: f64,
        axes: [[f64; 3]; 3],
        a_local: SMatrix<f64, NB, ND>,
        tr_local: SMatrix<f64, 2, ND>,
    ) -> Self {
        let rot = block_rotation::<ND>(&axes);
        Self {
            pdelta,
            length,
            axes,
            bg: a_local * rot,
            tr: tr_local * rot,
            rot,
            u: SVector::zeros(),
            u_commit: SVector::zeros(),
            v: [0.0; NB],
        }
    }

    fn set_u(&mut self, u: SVector<f64, ND>) {
        self.u = u;
        let v = self.bg * u;
        self.v.copy_from_slice(v.as_slice());
    }
}

impl<const NB: usize, const ND: usize> CoordTransform for SmallTransf<NB, ND> {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(self.u.as_slice())?;
        w.put(self.u_commit.as_slice())?;
        w.put(&self.v[..])?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        r.get_into(self.u.as_mut_slice())?;
        r.get_into(self.u_commit.as_mut_slice())?;
        r.get_into(&mut self.v)?;
        Ok(())
    }
    fn is_linear(&self) -> bool {
        !self.pdelta
    }

    /// `B^T kb B` plus the P-Delta geometric stiffness, which is symmetric as OpenSees's.
    fn symmetric_tangent(&self) -> bool {
        true
    }

    fn type_name(&self) -> &'static str {
        if self.pdelta {
            "PDelta"
        } else {
            "Linear"
        }
    }

    fn ndf(&self) -> usize {
        ND / 2
    }

    fn num_basic(&self) -> usize {
        NB
    }

    fn initial_length(&self) -> f64 {
        self.length
    }

    fn current_length(&self) -> f64 {
        self.length
    }

    fn initial_axes(&self) -> [[f64; 3]; 3] {
        self.axes
    }

    fn update(&mut self, u: &[f64]) -> Result<(), ElementError> {
        crate::validate::trial_slice("trial displacements", u, ND)?;
        self.set_u(SVector::from_column_slice(&u[..ND]));
        Ok(())
    }

    fn basic_deformation(&self) -> &[f64] {
        &self.v
    }

    fn global_force(&self, q: &[f64], f: &mut [f64]) {
        let q = SVector::<f64, NB>::from_column_slice(&q[..NB]);
        let mut g = self.bg.transpose() * q;
        if self.pdelta {
            let delta = self.tr * self.u;
            g += self.tr.transpose() * delta * (q[0] / self.length);
        }
        f[..ND].copy_from_slice(g.as_slice());
    }

    fn global_stiffness(&self, q: &[f64], kb: &[f64], mut k: MatMut<'_, f64>) {
        let kb = from_row_major::<NB>(kb);
        let mut kg = self.bg.transpose() * kb * self.bg;
        if self.pdelta {
            let l = self.length;
            kg += self.tr.transpose() * self.tr * (q[0] / l);
        }
        add_into(&mut k, &kg);
    }

    fn initial_global_stiffness(&self, kb: &[f64], mut k: MatMut<'_, f64>) {
        let kb = from_row_major::<NB>(kb);
        add_into(&mut k, &(self.bg.transpose() * kb * self.bg));
    }

    fn local_force(&self, f: &[f64], local: &mut [f64]) {
        let l = self.rot * SVector::<f64, ND>::from_column_slice(&f[..ND]);
        local[..ND].copy_from_slice(l.as_slice());
    }

    fn commit(&mut self) {
        self.u_commit = self.u;
    }

    fn revert(&mut self) {
        self.set_u(self.u_commit);
    }

    fn revert_to_start(&mut self) {
        self.u_commit = SVector::zeros();
        self.set_u(SVector::zeros());
    }
}
