//! 2D corotational transformation (Crisfield 1991, ch. 7; OpenSees `CorotCrdTransf2d`).
//!
//! The chord from the displaced node I to the displaced node J defines the rigid rotation
//! `alpha` of the element; the basic deformations are the chord elongation `Ln - L` and the
//! nodal rotations relative to the chord, `theta_I = rz_I - alpha`, `theta_J = rz_J - alpha`.
//! Unlike OpenSees, the relative rotations are reduced to `(-pi, pi]`, which makes the
//! kinematics exact for rigid rotations of any size (a turn of `2 pi` gives zero
//! deformation). With `r = dLn/du` and `z = Ln dalpha/du` the consistent tangent is
//! `B^T kb B + (N / Ln) z z^T + ((M_I + M_J) / Ln^2) (r z^T + z r^T)`, symmetric when `kb` is.

use super::axes::axes_2d;
use super::CoordTransform;
use crate::matrix::{add_into, from_row_major};
use faer::MatMut;
use nalgebra::{SMatrix, SVector};
use seisfe_kernel::ElementError;
use std::f64::consts::PI;

type V6 = SVector<f64, 6>;

/// 2D corotational transformation (ndf 3, basic `[Ln - L, theta_I, theta_J]`).
#[derive(Clone, Debug)]
pub struct CorotTransf2d {
    length: f64,
    axes: [[f64; 3]; 3],
    /// Initial chord `xj - xi`.
    d0: [f64; 2],
    u: V6,
    u_commit: V6,
    ln: f64,
    /// Current chord direction (cos, sin).
    cs: [f64; 2],
    v: [f64; 3],
    /// `dv/du`.
    b: SMatrix<f64, 3, 6>,
    b0: SMatrix<f64, 3, 6>,
}

/// `x` reduced to `[-pi, pi]`.
fn wrap(x: f64) -> f64 {
    x - 2.0 * PI * (x / (2.0 * PI)).round()
}

impl CorotTransf2d {
    /// OpenSees `geomTransf Corotational` in 2D, nodes at `xi`, `xj` (2 coordinates each).
    pub fn new(xi: &[f64], xj: &[f64]) -> Result<Self, ElementError> {
        let (length, axes) = axes_2d("geomTransf Corotational", xi, xj)?;
        let mut t = Self {
            length,
            axes,
            d0: [xj[0] - xi[0], xj[1] - xi[1]],
            u: V6::zeros(),
            u_commit: V6::zeros(),
            ln: length,
            cs: [axes[0][0], axes[0][1]],
            v: [0.0; 3],
            b: SMatrix::zeros(),
            b0: SMatrix::zeros(),
        };
        t.set_u(V6::zeros())?;
        t.b0 = t.b;
        Ok(t)
    }

    /// `r = dLn/du` and `z = Ln d(alpha)/du` at the trial state.
    fn rz(&self) -> (V6, V6) {
        let [c, s] = self.cs;
        (
            V6::from([-c, -s, 0.0, c, s, 0.0]),
            V6::from([s, -c, 0.0, -s, c, 0.0]),
        )
    }

    fn set_u(&mut self, u: V6) -> Result<(), ElementError> {
        let dx = self.d0[0] + u[3] - u[0];
        let dy = self.d0[1] + u[4] - u[1];
        let ln = dx.hypot(dy);
        if ln.is_nan() || ln <= 1e-12 * self.length {
            return Err(ElementError::NonFinite(
                "corotational chord length (collapsed element)",
            ));
        }
        self.u = u;
        self.ln = ln;
        self.cs = [dx / ln, dy / ln];
        let [c0, s0] = [self.axes[0][0], self.axes[0][1]];
        let [c, s] = self.cs;
        let alpha = (s * c0 - c * s0).atan2(c * c0 + s * s0);
        let l0 = self.length;
        self.v = [
            (ln * ln - l0 * l0) / (ln + l0),
            wrap(u[2] - alpha),
            wrap(u[5] - alpha),
        ];
        let (r, z) = self.rz();
        let zl = z / ln;
        self.b.set_row(0, &r.transpose());
        let mut b1 = -zl;
        b1[2] += 1.0;
        let mut b2 = -zl;
        b2[5] += 1.0;
        self.b.set_row(1, &b1.transpose());
        self.b.set_row(2, &b2.transpose());
        Ok(())
    }
}

impl CoordTransform for CorotTransf2d {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(self.u.as_slice())?;
        w.put(self.u_commit.as_slice())?;
        w.put(&(self.ln, self.cs, self.v))?;
        w.put(self.b.as_slice())?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        r.get_into(self.u.as_mut_slice())?;
        r.get_into(self.u_commit.as_mut_slice())?;
        (self.ln, self.cs, self.v) = r.get()?;
        r.get_into(self.b.as_mut_slice())?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        "Corotational"
    }

    /// `B^T kb B + sum_i q_i d^2 v_i / du^2`: the second derivatives of the basic
    /// deformations form symmetric Hessians.
    fn symmetric_tangent(&self) -> bool {
        true
    }

    fn ndf(&self) -> usize {
        3
    }

    fn num_basic(&self) -> usize {
        3
    }

    fn initial_length(&self) -> f64 {
        self.length
    }

    fn current_length(&self) -> f64 {
        self.ln
    }

    fn initial_axes(&self) -> [[f64; 3]; 3] {
        self.axes
    }

    fn update(&mut self, u: &[f64]) -> Result<(), ElementError> {
        crate::validate::trial_slice("trial displacements", u, 6)?;
        self.set_u(V6::from_column_slice(&u[..6]))
    }

    fn basic_deformation(&self) -> &[f64] {
        &self.v
    }

    fn global_force(&self, q: &[f64], f: &mut [f64]) {
        let g = self.b.transpose() * SVector::<f64, 3>::from_column_slice(&q[..3]);
        f[..6].copy_from_slice(g.as_slice());
    }

    fn global_stiffness(&self, q: &[f64], kb: &[f64], mut k: MatMut<'_, f64>) {
        let kb = from_row_major::<3>(kb);
        let (r, z) = self.rz();
        let ln = self.ln;
        let kg = self.b.transpose() * kb * self.b
            + z * z.transpose() * (q[0] / ln)
            + (r * z.transpose() + z * r.transpose()) * ((q[1] + q[2]) / (ln * ln));
        add_into(&mut k, &kg);
    }

    fn initial_global_stiffness(&self, kb: &[f64], mut k: MatMut<'_, f64>) {
        let kb = from_row_major::<3>(kb);
        add_into(&mut k, &(self.b0.transpose() * kb * self.b0));
    }

    fn local_force(&self, f: &[f64], local: &mut [f64]) {
        let [c, s] = self.cs;
        for n in 0..2 {
            let (fx, fy) = (f[3 * n], f[3 * n + 1]);
            local[3 * n] = c * fx + s * fy;
            local[3 * n + 1] = -s * fx + c * fy;
            local[3 * n + 2] = f[3 * n + 2];
        }
    }

    fn commit(&mut self) {
        self.u_commit = self.u;
    }

    fn revert(&mut self) {
        // The committed state was valid when it was reached, so this cannot fail.
        let _ = self.set_u(self.u_commit);
    }

    fn revert_to_start(&mut self) {
        self.u_commit = V6::zeros();
        let _ = self.set_u(V6::zeros());
    }
}
