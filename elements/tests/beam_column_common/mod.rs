//! Shared by the beam-column tests: assembly of a straight cantilever and finite-difference
//! tangents (the RC wall of `fiber_cyclic` is tested in validation/tests/fiber_cyclic.rs).
#![allow(dead_code)]

use faer::linalg::solvers::DenseSolveCore;
use faer::Mat;
use seisfe_kernel::{Element, ElementTrial};

/// Trial with displacements `u` (and zero rates).
pub fn trial<'a>(u: &'a [f64], zeros: &'a [f64]) -> ElementTrial<'a> {
    ElementTrial {
        u,
        v: zeros,
        a: zeros,
        u_committed: zeros,
        dt: 0.0,
        time: 0.0,
    }
}

/// Updates `el` to `u`.
pub fn set_u(el: &mut dyn Element, u: &[f64]) -> Result<(), seisfe_kernel::ElementError> {
    let zeros = vec![0.0; u.len()];
    el.update(&trial(u, &zeros))
}

/// Tangent of `el` at its trial state.
pub fn tangent(el: &dyn Element) -> Mat<f64> {
    let n = el.num_dof();
    let mut k = Mat::<f64>::zeros(n, n);
    el.tangent(k.as_mut());
    k
}

/// Central finite-difference tangent of the resisting force at `u` (step `h` per DOF scaled
/// by `scale[j]`); the element is left updated to `u`.
pub fn fd_tangent(el: &mut dyn Element, u: &[f64], h: f64, scale: &[f64]) -> Mat<f64> {
    let n = u.len();
    let mut k = Mat::<f64>::zeros(n, n);
    let mut up = u.to_vec();
    for j in 0..n {
        let hj = h * scale[j];
        up[j] = u[j] + hj;
        set_u(el, &up).unwrap();
        let fp = el.resisting_force().to_vec();
        up[j] = u[j] - hj;
        set_u(el, &up).unwrap();
        let fm = el.resisting_force().to_vec();
        up[j] = u[j];
        for i in 0..n {
            k[(i, j)] = (fp[i] - fm[i]) / (2.0 * hj);
        }
    }
    set_u(el, u).unwrap();
    k
}

/// Max-abs entry.
pub fn max_abs(m: &Mat<f64>) -> f64 {
    let mut x = 0.0_f64;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            x = x.max(m[(i, j)].abs());
        }
    }
    x
}

/// Max-abs entry of `a - b`.
pub fn max_diff(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    let mut x = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            x = x.max((a[(i, j)] - b[(i, j)]).abs());
        }
    }
    x
}

/// Flexibility of the free end of a straight chain of two-node elements with `ndf` DOFs per
/// node, node 0 fixed: assembles the tangents and inverts the free block; returns the
/// `ndf x ndf` block of the last node.
pub fn tip_flexibility(elements: &[&dyn Element], ndf: usize) -> Mat<f64> {
    let nn = elements.len() + 1;
    let n = nn * ndf;
    let mut k = Mat::<f64>::zeros(n, n);
    for (e, el) in elements.iter().enumerate() {
        let ke = tangent(*el);
        let off = e * ndf;
        for i in 0..2 * ndf {
            for j in 0..2 * ndf {
                k[(off + i, off + j)] += ke[(i, j)];
            }
        }
    }
    let nf = n - ndf;
    let kff = Mat::<f64>::from_fn(nf, nf, |i, j| k[(ndf + i, ndf + j)]);
    let inv = kff.partial_piv_lu().inverse();
    Mat::<f64>::from_fn(ndf, ndf, |i, j| inv[(nf - ndf + i, nf - ndf + j)])
}
