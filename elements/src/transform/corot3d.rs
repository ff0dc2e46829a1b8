//! 3D corotational transformation (Crisfield 1990/1997, de Souza 2000; OpenSees
//! `CorotCrdTransf3d`).
//!
//! Kinematics, exact for rigid-body motions of any size:
//!
//! 1. Nodal triads are unit quaternions updated from the committed ones by the rotation
//!    increment of the step, as spatial spins: `q = exp(theta - theta_n) * q_n`; initially
//!    both equal the element's local axes.
//! 2. The element frame: `e1` along the current chord; the mean triad `R_bar` (half-way
//!    between the nodal triads) gives `e2`, `e3` by the smallest rotation of `r1` onto `e1`
//!    (Crisfield's `e2 = r2 - (r2.e1) (r1 + e1) / (1 + r1.e1)`).
//! 3. Local rotations: the rotation vector (exact logarithm) of `E^T R_node` at each node.
//! 4. Basic deformations `[Ln - L, th_zI, th_zJ, th_yI, th_yJ, th_xJ - th_xI]`.
//!
//! Derivatives: `B_u = dv/du` and the Hessians `d2v_i/du2` are evaluated exactly by
//! forward-mode automatic differentiation of these kinematics (dual numbers). As in OpenSees
//! the resisting moments are conjugate to spatial spins: `f = P^T B_u^T q` with
//! `P = diag(I, T^-1(dtheta_I), I, T^-1(dtheta_J))`, `T` the differential of the exponential
//! map at the step's rotation increment, so the force depends on the configuration alone
//! (committing changes nothing). The tangent is its exact derivative with respect to the
//! element DOFs, `P^T (B_u^T kb B_u + sum_i q_i d2v_i/du2) + sum_l f_u,l dP_l/du`: it is
//! unsymmetric where the end moments are non-zero (at `dtheta = 0` its skew part is the
//! classical `-skew(m)/2` of each node's moment), symmetric only for the assembled structure
//! at equilibrium under conservative loads.

#![allow(clippy::needless_range_loop)] // index-based matrix algebra reads as the equations

use super::axes::axes_3d;
use super::CoordTransform;
use crate::dual::{Dual, Real};
use crate::matrix::{add_into, from_row_major};
use faer::MatMut;
use nalgebra::SMatrix;
use seisfe_kernel::ElementError;

type Quat<S> = [S; 4];
type Vec3<S> = [S; 3];
/// The kinematics depend on 9 variables: the chord `d = d0 + u_J - u_I` and the rotation
/// increments of both nodes.
type D1 = Dual<f64, 9>;
type D2 = Dual<D1, 9>;

/// Variable `(index, sign)` of reduced coordinate for element DOF `k`.
fn reduced_index(k: usize) -> (usize, f64) {
    match k {
        0..=2 => (k, -1.0),
        3..=5 => (k, 1.0),
        6..=8 => (k - 6, 1.0),
        _ => (k - 3, 1.0),
    }
}

/// 3D corotational transformation (ndf 6).
#[derive(Clone, Debug)]
pub struct CorotTransf3d {
    length: f64,
    axes: [[f64; 3]; 3],
    /// Initial chord `xj - xi`.
    d0: [f64; 3],
    /// Quaternion of the initial local axes.
    q0: Quat<f64>,
    /// Committed nodal triads and the rotation DOFs they belong to.
    qn: [Quat<f64>; 2],
    theta_n: [f64; 6],
    u: [f64; 12],
    u_commit: [f64; 12],
    q_trial: [Quat<f64>; 2],
    frame: [[f64; 3]; 3],
    ln: f64,
    v: [f64; 6],
    /// `dv/du` (with respect to the additive DOFs).
    bu: SMatrix<f64, 6, 12>,
    /// `B_u P`: basic deformations per spatial spin.
    b: SMatrix<f64, 6, 12>,
    /// `T^-1` of each node's rotation increment and its derivatives `[m][l][j]` =
    /// `d (T^-1)_{lj} / d dtheta_m`.
    tinv: [[[f64; 3]; 3]; 2],
    dtinv: [[[[f64; 3]; 3]; 3]; 2],
    b0: SMatrix<f64, 6, 12>,
}

/// What the kinematics return.
struct Kinematics<S> {
    v: [S; 6],
    q: [Quat<S>; 2],
    frame: [Vec3<S>; 3],
    ln: S,
}

fn qmul<S: Real>(a: Quat<S>, b: Quat<S>) -> Quat<S> {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

fn dot<S: Real>(a: Vec3<S>, b: Vec3<S>) -> S {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Columns of the rotation matrix of unit quaternion `q`.
fn qcolumns<S: Real>(q: Quat<S>) -> [Vec3<S>; 3] {
    let [w, x, y, z] = q;
    let one = S::cst(1.0);
    let two = |a: S| a.scale(2.0);
    [
        [
            one - two(y * y + z * z),
            two(x * y + w * z),
            two(x * z - w * y),
        ],
        [
            two(x * y - w * z),
            one - two(x * x + z * z),
            two(y * z + w * x),
        ],
        [
            two(x * z + w * y),
            two(y * z - w * x),
            one - two(x * x + y * y),
        ],
    ]
}

/// Quaternion of the rotation vector `d` (exponential map), smooth at `d = 0`.
fn qexp<S: Real>(d: Vec3<S>) -> Quat<S> {
    let s2 = dot(d, d);
    let (c, k) = if s2.val() < 1e-4 {
        // cos(phi/2) and sin(phi/2)/phi as series in phi^2 (error < 1e-17).
        let s4 = s2 * s2;
        (
            S::cst(1.0) - s2.scale(1.0 / 8.0) + s4.scale(1.0 / 384.0)
                - (s4 * s2).scale(1.0 / 46080.0),
            S::cst(0.5) - s2.scale(1.0 / 48.0) + s4.scale(1.0 / 3840.0)
                - (s4 * s2).scale(1.0 / 645120.0),
        )
    } else {
        let phi = s2.sqrt();
        let h = phi.scale(0.5);
        (h.cos(), h.sin() / phi)
    };
    [c, k * d[0], k * d[1], k * d[2]]
}

/// Rotation vector of the rotation with matrix entries `r[a][b] = e_a . n_b` (less than
/// 139 degrees), smooth at the identity.
fn rotation_vector<S: Real>(r: [[S; 3]; 3]) -> Option<Vec3<S>> {
    let t = S::cst(1.0) + r[0][0] + r[1][1] + r[2][2];
    if t.val() < 0.5 {
        return None;
    }
    let w = t.sqrt().scale(0.5);
    let k = S::cst(0.25) / w;
    let v = [
        (r[2][1] - r[1][2]) * k,
        (r[0][2] - r[2][0]) * k,
        (r[1][0] - r[0][1]) * k,
    ];
    let s2 = dot(v, v);
    // |v| = sin(phi/2); phi = 2 asin|v| since w > 0: f = asin(x)/x as a series when small.
    let f = if s2.val() < 1e-4 {
        let s4 = s2 * s2;
        S::cst(1.0) + s2.scale(1.0 / 6.0) + s4.scale(3.0 / 40.0) + (s4 * s2).scale(5.0 / 112.0)
    } else {
        let s = s2.sqrt();
        s.atan2(w) / s
    };
    let f2 = f.scale(2.0);
    Some([f2 * v[0], f2 * v[1], f2 * v[2]])
}

/// Inverse of the (spatial) differential of the exponential map at rotation vector `d`:
/// `T^-1 = I - S/2 + c S^2`, `S = skew(d)`, `c = (1 - (phi/2) cot(phi/2)) / phi^2`.
fn tinv<S: Real>(d: Vec3<S>) -> [[S; 3]; 3] {
    let s2 = dot(d, d);
    let c = if s2.val() < 1e-4 {
        let s4 = s2 * s2;
        S::cst(1.0 / 12.0)
            + s2.scale(1.0 / 720.0)
            + s4.scale(1.0 / 30240.0)
            + (s4 * s2).scale(1.0 / 1209600.0)
    } else {
        let phi = s2.sqrt();
        let h = phi.scale(0.5);
        (S::cst(1.0) - h * h.cos() / h.sin()) / s2
    };
    let z = S::cst(0.0);
    let sk = [[z, -d[2], d[1]], [d[2], z, -d[0]], [-d[1], d[0], z]];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let s2ij = sk[i][0] * sk[0][j] + sk[i][1] * sk[1][j] + sk[i][2] * sk[2][j];
            let id = S::cst(if i == j { 1.0 } else { 0.0 });
            id - sk[i][j].scale(0.5) + c * s2ij
        })
    })
}

/// Quaternion of the rotation whose matrix has columns `c` (Shepperd's method).
fn quat_of(c: [[f64; 3]; 3]) -> Quat<f64> {
    let m = |i: usize, j: usize| c[j][i];
    let tr = m(0, 0) + m(1, 1) + m(2, 2);
    let q = if tr > 0.0 {
        let s = 2.0 * (1.0 + tr).sqrt();
        [
            0.25 * s,
            (m(2, 1) - m(1, 2)) / s,
            (m(0, 2) - m(2, 0)) / s,
            (m(1, 0) - m(0, 1)) / s,
        ]
    } else if m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2) {
        let s = 2.0 * (1.0 + m(0, 0) - m(1, 1) - m(2, 2)).sqrt();
        [
            (m(2, 1) - m(1, 2)) / s,
            0.25 * s,
            (m(0, 1) + m(1, 0)) / s,
            (m(0, 2) + m(2, 0)) / s,
        ]
    } else if m(1, 1) > m(2, 2) {
        let s = 2.0 * (1.0 + m(1, 1) - m(0, 0) - m(2, 2)).sqrt();
        [
            (m(0, 2) - m(2, 0)) / s,
            (m(0, 1) + m(1, 0)) / s,
            0.25 * s,
            (m(1, 2) + m(2, 1)) / s,
        ]
    } else {
        let s = 2.0 * (1.0 + m(2, 2) - m(0, 0) - m(1, 1)).sqrt();
        [
            (m(1, 0) - m(0, 1)) / s,
            (m(0, 2) + m(2, 0)) / s,
            (m(1, 2) + m(2, 1)) / s,
            0.25 * s,
        ]
    };
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    q.map(|x| x / n)
}

impl CorotTransf3d {
    /// OpenSees `geomTransf Corotational` in 3D, nodes at `xi`, `xj` (3 coordinates each),
    /// `vecxz` in the local x-z plane.
    pub fn new(xi: &[f64], xj: &[f64], vecxz: [f64; 3]) -> Result<Self, ElementError> {
        let (length, axes) = axes_3d("geomTransf Corotational", xi, xj, vecxz)?;
        let q0 = quat_of(axes);
        let mut t = Self {
            length,
            axes,
            d0: [xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]],
            q0,
            qn: [q0; 2],
            theta_n: [0.0; 6],
            u: [0.0; 12],
            u_commit: [0.0; 12],
            q_trial: [q0; 2],
            frame: axes,
            ln: length,
            v: [0.0; 6],
            bu: SMatrix::zeros(),
            b: SMatrix::zeros(),
            tinv: [[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]; 2],
            dtinv: [[[[0.0; 3]; 3]; 3]; 2],
            b0: SMatrix::zeros(),
        };
        t.set_u([0.0; 12])?;
        t.b0 = t.bu;
        Ok(t)
    }

    /// The kinematics at displacements `u`, in any scalar type.
    /// The reduced coordinates `[d, dtheta_I, dtheta_J]` of displacements `u`.
    fn reduced(&self, u: &[f64; 12]) -> [f64; 9] {
        std::array::from_fn(|a| match a {
            0..=2 => self.d0[a] + u[6 + a] - u[a],
            3..=5 => u[a] - self.theta_n[a - 3],
            _ => u[a + 3] - self.theta_n[a - 3],
        })
    }

    /// The kinematics at reduced coordinates `x` (see [`Self::reduced`]), in any scalar type.
    fn kinematics<S: Real>(&self, x: &[S; 9]) -> Option<Kinematics<S>> {
        let c = S::cst;
        let mut q = [[c(0.0); 4]; 2];
        for n in 0..2 {
            let d = [0, 1, 2].map(|i| x[3 + 3 * n + i]);
            q[n] = qmul(qexp(d), self.qn[n].map(c));
        }
        let d = [x[0], x[1], x[2]];
        let ln2 = dot(d, d);
        let ln = ln2.sqrt();
        if ln.val().is_nan() || ln.val() <= 1e-12 * self.length {
            return None;
        }
        let e1 = d.map(|x| x / ln);
        // Mean triad: half of the relative rotation J * I^-1, applied to I.
        let qi_conj = [q[0][0], -q[0][1], -q[0][2], -q[0][3]];
        let mut rel = qmul(q[1], qi_conj);
        if rel[0].val() < 0.0 {
            rel = rel.map(|x| -x);
        }
        let h = [rel[0] + c(1.0), rel[1], rel[2], rel[3]];
        let hn = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[3] * h[3]).sqrt();
        let [r1, r2, r3] = qcolumns(qmul(h.map(|x| x / hn), q[0]));
        let den = c(1.0) + dot(r1, e1);
        if den.val() < 1e-6 {
            return None;
        }
        let sum = [r1[0] + e1[0], r1[1] + e1[1], r1[2] + e1[2]];
        let e2k = dot(r2, e1) / den;
        let e3k = dot(r3, e1) / den;
        let e2 = [0, 1, 2].map(|i| r2[i] - e2k * sum[i]);
        let e3 = [0, 1, 2].map(|i| r3[i] - e3k * sum[i]);
        let frame = [e1, e2, e3];
        let mut th = [[c(0.0); 3]; 2];
        for n in 0..2 {
            let cols = qcolumns(q[n]);
            let rel = [0, 1, 2].map(|a| [0, 1, 2].map(|b| dot(frame[a], cols[b])));
            th[n] = rotation_vector(rel)?;
        }
        let l0 = c(self.length);
        let v = [
            (ln2 - l0 * l0) / (ln + l0),
            th[0][2],
            th[1][2],
            th[0][1],
            th[1][1],
            th[1][0] - th[0][0],
        ];
        Some(Kinematics { v, q, frame, ln })
    }

    fn set_u(&mut self, u: [f64; 12]) -> Result<(), ElementError> {
        let x = self.reduced(&u);
        let xd: [D1; 9] = std::array::from_fn(|a| D1::var(x[a], a));
        let k = self.kinematics(&xd).ok_or(ElementError::NonFinite(
            "corotational kinematics (collapsed element or local rotation above 139 degrees)",
        ))?;
        self.u = u;
        for i in 0..6 {
            self.v[i] = k.v[i].re;
            for j in 0..12 {
                let (a, sign) = reduced_index(j);
                self.bu[(i, j)] = sign * k.v[i].eps[a];
            }
        }
        self.b = self.bu;
        for n in 0..2 {
            let d: [Dual<f64, 3>; 3] =
                std::array::from_fn(|m| Dual::var(u[6 * n + 3 + m] - self.theta_n[3 * n + m], m));
            let t = tinv(d);
            for l in 0..3 {
                for j in 0..3 {
                    self.tinv[n][l][j] = t[l][j].re;
                    for m in 0..3 {
                        self.dtinv[n][m][l][j] = t[l][j].eps[m];
                    }
                }
            }
            let o = 6 * n + 3;
            for i in 0..6 {
                for j in 0..3 {
                    self.b[(i, o + j)] = (0..3)
                        .map(|l| self.bu[(i, o + l)] * self.tinv[n][l][j])
                        .sum();
                }
            }
        }
        self.q_trial = k.q.map(|q| q.map(|x| x.re));
        self.frame = k.frame.map(|e| e.map(|x| x.re));
        self.ln = k.ln.re;
        Ok(())
    }
}

impl CoordTransform for CorotTransf3d {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(&(
            self.qn,
            self.theta_n,
            self.u,
            self.u_commit,
            self.q_trial,
            self.frame,
            self.ln,
            self.v,
        ))?;
        w.put(&(self.tinv, self.dtinv))?;
        w.put(self.bu.as_slice())?;
        w.put(self.b.as_slice())?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        (
            self.qn,
            self.theta_n,
            self.u,
            self.u_commit,
            self.q_trial,
            self.frame,
            self.ln,
            self.v,
        ) = r.get()?;
        (self.tinv, self.dtinv) = r.get()?;
        r.get_into(self.bu.as_mut_slice())?;
        r.get_into(self.b.as_mut_slice())?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        "Corotational"
    }

    fn ndf(&self) -> usize {
        6
    }

    fn num_basic(&self) -> usize {
        6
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
        crate::validate::trial_slice("trial displacements", u, 12)?;
        let mut a = [0.0; 12];
        a.copy_from_slice(&u[..12]);
        self.set_u(a)
    }

    fn basic_deformation(&self) -> &[f64] {
        &self.v
    }

    fn global_force(&self, q: &[f64], f: &mut [f64]) {
        let g = self.b.transpose() * nalgebra::SVector::<f64, 6>::from_column_slice(&q[..6]);
        f[..12].copy_from_slice(g.as_slice());
    }

    fn global_stiffness(&self, q: &[f64], kb: &[f64], mut k: MatMut<'_, f64>) {
        let kbm = from_row_major::<6>(kb);
        let mut ku = self.bu.transpose() * kbm * self.bu;
        let x = self.reduced(&self.u);
        let xd: [D2; 9] = std::array::from_fn(|a| {
            let mut eps = [D1::cst(0.0); 9];
            eps[a] = D1::cst(1.0);
            D2 {
                re: D1::var(x[a], a),
                eps,
            }
        });
        // The trial state was reached by `update`, so the kinematics succeed here too.
        if let Some(kin) = self.kinematics(&xd) {
            let mut h = [[0.0; 9]; 9];
            for (vi, qi) in kin.v.iter().zip(q) {
                for (a, ha) in h.iter_mut().enumerate() {
                    for (b, hab) in ha.iter_mut().enumerate() {
                        *hab += qi * vi.eps[a].eps[b];
                    }
                }
            }
            for r in 0..12 {
                let (a, sa) = reduced_index(r);
                for s in 0..12 {
                    let (b, sb) = reduced_index(s);
                    ku[(r, s)] += sa * sb * h[a][b];
                }
            }
        }
        // K = P^T K_u + sum_l f_u,l dP_l/du, P block-diagonal with T^-1 on rotations.
        let fu = self.bu.transpose() * nalgebra::SVector::<f64, 6>::from_column_slice(&q[..6]);
        let mut kt = ku;
        for n in 0..2 {
            let o = 6 * n + 3;
            for j in 0..3 {
                for s in 0..12 {
                    kt[(o + j, s)] = (0..3).map(|l| self.tinv[n][l][j] * ku[(o + l, s)]).sum();
                }
                for m in 0..3 {
                    kt[(o + j, o + m)] += (0..3)
                        .map(|l| fu[o + l] * self.dtinv[n][m][l][j])
                        .sum::<f64>();
                }
            }
        }
        add_into(&mut k, &kt);
    }

    fn initial_global_stiffness(&self, kb: &[f64], mut k: MatMut<'_, f64>) {
        let kb = from_row_major::<6>(kb);
        add_into(&mut k, &(self.b0.transpose() * kb * self.b0));
    }

    fn local_force(&self, f: &[f64], local: &mut [f64]) {
        for blk in 0..4 {
            let o = 3 * blk;
            for a in 0..3 {
                local[o + a] = (0..3).map(|i| self.frame[a][i] * f[o + i]).sum();
            }
        }
    }

    fn commit(&mut self) {
        self.qn = self.q_trial;
        for n in 0..2 {
            for i in 0..3 {
                self.theta_n[3 * n + i] = self.u[6 * n + 3 + i];
            }
        }
        self.u_commit = self.u;
        // Re-express the trial state relative to the new reference (zero increment), exactly
        // as `revert` will rebuild it.
        let _ = self.set_u(self.u);
    }

    fn revert(&mut self) {
        // The committed state was valid when it was reached, so this cannot fail.
        let _ = self.set_u(self.u_commit);
    }

    fn revert_to_start(&mut self) {
        self.qn = [self.q0; 2];
        self.theta_n = [0.0; 6];
        self.u_commit = [0.0; 12];
        let _ = self.set_u([0.0; 12]);
    }
}
