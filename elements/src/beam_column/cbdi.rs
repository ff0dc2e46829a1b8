//! Curvature-based displacement interpolation (CBDI) of the 2D force-based beam-column:
//! element-level P-small-delta (OpenSees `forceBeamColumnCBDI`, `ForceBeamColumnCBDI2d`;
//! Neuenhofer & Filippou 1998, "Geometrically nonlinear flexibility-based frame finite
//! element", J. Struct. Eng. 124(6)).
//!
//! The transverse displacements `w_i` at the integration points follow from the section
//! curvatures `kappa_j` by integrating twice the polynomial through them with `w = 0` at both
//! ends: `w = L^2 l_s kappa`, `l_s = H G^-1` with the Vandermonde matrix `G_ij = xi_i^j` and
//! `H_ij = (xi_i^(j+2) - xi_i) / ((j+1)(j+2))`. Equilibrium in the deformed basic system adds
//! the axial force times `w` to the moment, `M_i = w_i N + (xi_i - 1) M_I + xi_i M_J`
//! (`b_hat`), and compatibility adds the shortening, `v = sum_i w_i L b*_i^T e_i` with the
//! row `[w_i / 2, xi_i - 1, xi_i]` of `b*` for the curvature.
//!
//! The state determination follows OpenSees's `ForceBeamColumnCBDI2d::update` step by step,
//! so that the converged states agree to rounding: from the last trial state, the basic
//! forces are corrected with the basic stiffness of the *previous* call (`q += k_v dv`), and
//! each iteration (i) predicts the section deformations from the increment of the section
//! forces and (ii) corrects them by one Newton step on section equilibrium, both with the
//! coupled system `(k_s - N L^2 l_s) de = b_hat q - s` over all sections; then it integrates
//! the flexibility `F = dv_r/dq` (with `dw/dq` from `(I - N L^2 l_s diag(f_s,MM)) dw/dq =
//! L^2 l_s f_s,M b_hat`) and the compatible deformations `v_r`. It stops when the energy
//! `|(v - v_r) . k_v (v - v_r)|` falls below the tolerance (absolute, default 1e-12) or after
//! `maxIter` iterations (accepting the state, as OpenSees); the new basic stiffness is
//! `F^-1`. As in OpenSees, the sections keep the trial state of the last corrector's
//! linearization point while the element stores the corrected deformations.

use super::compatibility::{ForceIteration, ForceState, PointState};
use super::dense::{add_triple, invert, mul_vec, solve_in_place, Mat6};
use super::integration::BeamIntegration;
use super::stations::Stations;
use crate::validate::invalid;
use seisfe_kernel::{ElementError, SectionCode};

/// OpenSees's element name.
pub(crate) const NAME: &str = "forceBeamColumnCBDI";

/// The CBDI influence matrix and scratch space of one element.
#[derive(Clone, Debug)]
pub(crate) struct Cbdi {
    /// Integration points.
    n: usize,
    /// Section order (the same for every section).
    order: usize,
    /// Position of the axial force and of the moment in the section's response.
    p: usize,
    m: usize,
    /// Locations `xi_i`.
    xi: Vec<f64>,
    /// `l_s` (row-major `n x n`).
    ls: Vec<f64>,
    /// OpenSees's `initialFlag == 0`: the next update iterates even without a change of `v`.
    pub(crate) fresh: bool,
    /// Section forces `b_hat q` of the last iteration (`stilde`).
    stilde: Vec<f64>,
    kappa: Vec<f64>,
    w: Vec<f64>,
    system: Vec<f64>,
    rhs: Vec<f64>,
    dwdq: Vec<f64>,
    /// `f_s b` of each point (row-major `n x 3`), for `dw/dq`.
    fb: Vec<f64>,
    a: Vec<f64>,
}

impl Cbdi {
    /// Checks the element (2D, no hinge integration, every section with the same codes
    /// `P` and `Mz` only) and builds `l_s`.
    pub(crate) fn new(
        stations: &Stations,
        integration: &BeamIntegration,
        nb: usize,
    ) -> Result<Self, ElementError> {
        if nb != 3 {
            return Err(invalid(
                NAME,
                "only the 2D element is supported (ndm 2, ndf 3); use forceBeamColumn in 3D",
            ));
        }
        if integration.hinge_kind().is_some() {
            return Err(invalid(
                NAME,
                format!(
                    "the plastic-hinge integration {} is not supported with CBDI",
                    integration.kind()
                ),
            ));
        }
        let codes = stations.sections[0].codes().to_vec();
        let pos = |c: SectionCode| codes.iter().position(|&x| x == c);
        let (Some(p), Some(m)) = (pos(SectionCode::P), pos(SectionCode::Mz)) else {
            return Err(invalid(NAME, "the sections must carry P and Mz"));
        };
        if codes.len() != 2 {
            return Err(invalid(
                NAME,
                format!(
                    "sections with codes {codes:?}: only P and Mz are supported (no shear: \
                     OpenSees's -shear / CSBDI variant is not provided)"
                ),
            ));
        }
        if stations.sections.iter().any(|s| s.codes() != codes) {
            return Err(invalid(
                NAME,
                "every section must have the same response codes",
            ));
        }
        let n = stations.xi.len();
        let xi = stations.xi.clone();
        // G X = I, then l_s = H X.
        let mut g = vec![0.0; n * n];
        let mut ginv = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                g[i * n + j] = xi[i].powi(j as i32);
            }
            ginv[i * n + i] = 1.0;
        }
        if !solve_in_place(&mut g, n, &mut ginv, n) {
            return Err(invalid(
                NAME,
                "the integration points do not define the curvature polynomial (repeated points)",
            ));
        }
        let mut ls = vec![0.0; n * n];
        for i in 0..n {
            for k in 0..n {
                let h = (xi[i].powi(k as i32 + 2) - xi[i]) / ((k + 1) * (k + 2)) as f64;
                for j in 0..n {
                    ls[i * n + j] += h * ginv[k * n + j];
                }
            }
        }
        let order = codes.len();
        let dim = n * order;
        Ok(Self {
            n,
            order,
            p,
            m,
            xi,
            ls,
            fresh: true,
            stilde: vec![0.0; dim],
            kappa: vec![0.0; n],
            w: vec![0.0; n],
            system: vec![0.0; dim * dim],
            rhs: vec![0.0; dim],
            dwdq: vec![0.0; n * 3],
            fb: vec![0.0; n * 3],
            a: vec![0.0; n * n],
        })
    }

    /// `w = L^2 l_s kappa` from the deformations in `state`.
    fn displacements(&mut self, state: &ForceState, l: f64) {
        for (k, p) in self.kappa.iter_mut().zip(&state.points) {
            *k = p.vs[self.m];
        }
        let n = self.n;
        mul_vec(&self.ls, n, n, &self.kappa, &mut self.w);
        self.w.iter_mut().for_each(|w| *w *= l * l);
    }

    /// Section forces in equilibrium with `q` in the deformed element: `b_hat(w_i) q`.
    fn equilibrium(&self, i: usize, q: &[f64; 6]) -> [f64; 2] {
        let mut s = [0.0; 2];
        s[self.p] = q[0];
        s[self.m] = self.w[i] * q[0] + (self.xi[i] - 1.0) * q[1] + self.xi[i] * q[2];
        s
    }

    /// Solves `(k_s - N L^2 l_s) de = rhs` over all sections (tangents at their current
    /// trial state) and adds `de` to the deformations of `state`.
    fn correct(
        &mut self,
        stations: &Stations,
        state: &mut ForceState,
        l: f64,
    ) -> Result<(), ElementError> {
        let (n, o) = (self.n, self.order);
        let dim = n * o;
        self.system.iter_mut().for_each(|x| *x = 0.0);
        let nq = state.q[0];
        for i in 0..n {
            for j in 0..n {
                self.system[(i * o + self.m) * dim + j * o + self.m] +=
                    self.ls[i * n + j] * l * l * nq;
            }
            let ks = stations.section_tangent(i, false);
            for r in 0..o {
                for c in 0..o {
                    self.system[(i * o + r) * dim + i * o + c] -= ks[r * o + c];
                }
            }
        }
        if !solve_in_place(&mut self.system, dim, &mut self.rhs, 1) {
            return Err(not_converged());
        }
        for (i, p) in state.points.iter_mut().enumerate() {
            for r in 0..o {
                p.vs[r] -= self.rhs[i * o + r];
            }
        }
        Ok(())
    }

    /// `dw/dq` (row-major `n x 3`) at the sections' current flexibilities (`points[i].fs`).
    fn displacement_sensitivity(&mut self, points: &[PointState], nq: f64, l: f64) -> bool {
        let (n, o, m, p) = (self.n, self.order, self.m, self.p);
        let fb = &mut self.fb;
        self.a.iter_mut().for_each(|x| *x = 0.0);
        for i in 0..n {
            let f = &points[i].fs;
            let (fmm, fmp) = (f[m * o + m], f[m * o + p]);
            fb[i * 3] = fmp + self.w[i] * fmm;
            fb[i * 3 + 1] = (self.xi[i] - 1.0) * fmm;
            fb[i * 3 + 2] = self.xi[i] * fmm;
            self.a[i * n + i] += 1.0;
            for j in 0..n {
                self.a[j * n + i] -= nq * l * l * fmm * self.ls[j * n + i];
            }
        }
        let rhs = &mut self.dwdq;
        rhs.iter_mut().for_each(|x| *x = 0.0);
        for i in 0..n {
            for k in 0..n {
                let s = l * l * self.ls[i * n + k];
                for c in 0..3 {
                    rhs[i * 3 + c] += s * fb[k * 3 + c];
                }
            }
        }
        solve_in_place(&mut self.a, n, rhs, 3)
    }

    /// Advances `cur` to basic deformations `v` (OpenSees `ForceBeamColumnCBDI2d::update`).
    pub(crate) fn solve(
        &mut self,
        stations: &mut Stations,
        opts: ForceIteration,
        cur: &mut ForceState,
        v: &[f64; 6],
        l: f64,
    ) -> Result<(), ElementError> {
        let (n, o, m, p) = (self.n, self.order, self.m, self.p);
        for i in 0..n {
            let s = stations.sections[i].resultant();
            self.stilde[i * o..(i + 1) * o].copy_from_slice(&s[..o]);
        }
        let kv = cur.kv;
        let mut dv = [0.0; 6];
        for c in 0..3 {
            dv[c] = v[c] - cur.v[c];
        }
        let mut dq = [0.0; 6];
        mul_vec(&kv, 3, 3, &dv, &mut dq);
        let mut f: Mat6 = [0.0; 36];
        for _ in 0..opts.max_iters {
            for c in 0..3 {
                cur.q[c] += dq[c];
            }
            // Predictor: from the increment of the section forces.
            self.displacements(cur, l);
            for i in 0..n {
                let s = self.equilibrium(i, &cur.q);
                for r in 0..o {
                    self.rhs[i * o + r] = s[r] - self.stilde[i * o + r];
                }
            }
            self.correct(stations, cur, l)?;
            // Corrector: one Newton step on section equilibrium.
            self.displacements(cur, l);
            for i in 0..n {
                let pt = &mut cur.points[i];
                stations.sections[i].set_trial(&pt.vs[..o])?;
                pt.sr[..o].copy_from_slice(&stations.sections[i].resultant()[..o]);
                let s = self.equilibrium(i, &cur.q);
                for r in 0..o {
                    self.rhs[i * o + r] = s[r] - pt.sr[r];
                }
            }
            self.correct(stations, cur, l)?;
            self.displacements(cur, l);
            for i in 0..n {
                let s = self.equilibrium(i, &cur.q);
                self.stilde[i * o..(i + 1) * o].copy_from_slice(&s[..o]);
                cur.points[i].fs = invert(&stations.section_tangent(i, false), o)
                    .ok_or_else(|| invalid(NAME, format!("section {i} has a singular tangent")))?;
            }
            if !self.displacement_sensitivity(&cur.points, cur.q[0], l) {
                return Err(not_converged());
            }
            // Flexibility dv_r/dq and compatible deformations v_r.
            f = [0.0; 36];
            let mut vr = [0.0; 6];
            for i in 0..n {
                let (xi, w, wl) = (self.xi[i], self.w[i], stations.wl[i]);
                let mut bstar = [0.0; 6];
                let mut bhat = [0.0; 6];
                bstar[p * 3] = 1.0;
                bhat[p * 3] = 1.0;
                bstar[m * 3..m * 3 + 3].copy_from_slice(&[0.5 * w, xi - 1.0, xi]);
                bhat[m * 3..m * 3 + 3].copy_from_slice(&[w, xi - 1.0, xi]);
                // d(b_hat q)/dq = b_hat + N dw/dq in the moment row.
                for c in 0..3 {
                    bhat[m * 3 + c] += cur.q[0] * self.dwdq[i * 3 + c];
                }
                add_triple(&mut f, &bstar, &cur.points[i].fs, &bhat, o, 3, wl);
                let e = cur.points[i].vs;
                for c in 0..3 {
                    f[c] += 0.5 * e[m] * self.dwdq[i * 3 + c] * wl;
                }
                vr[0] += wl * (e[p] + 0.5 * w * e[m]);
                vr[1] += wl * (xi - 1.0) * e[m];
                vr[2] += wl * xi * e[m];
            }
            let mut res = [0.0; 6];
            for c in 0..3 {
                res[c] = v[c] - vr[c];
            }
            mul_vec(&kv, 3, 3, &res, &mut dq);
            let dw: f64 = (0..3).map(|c| res[c] * dq[c]).sum();
            if !dw.is_finite() {
                return Err(not_converged());
            }
            if dw.abs() < opts.tol {
                break;
            }
        }
        cur.kv =
            invert(&f, 3).ok_or_else(|| invalid(NAME, "the element flexibility is singular"))?;
        cur.v = *v;
        self.fresh = false;
        Ok(())
    }
}

/// The element iteration failed: a singular coupled section system or a diverging
/// correction (not finite).
fn not_converged() -> ElementError {
    ElementError::NotConverged {
        iterations: 0,
        norm: f64::NAN,
    }
}
