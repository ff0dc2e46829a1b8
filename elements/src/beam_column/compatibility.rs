//! State determination of the force-based element with element-level iterations
//! (Spacone, Filippou & Taucer 1996; Neuenhofer & Filippou 1997; OpenSees
//! `ForceBeamColumn2d/3d::update`).
//!
//! Given target basic deformations `v`, find basic forces `q` and section deformations `e_i`
//! such that every section is in equilibrium with `b(xi_i) q` (`s_i(e_i) = b_i q`) and the
//! section deformations are compatible with `v`:
//! `v = sum_i w_i L b_i^T e_i` (exact in the flexibility formulation). Each iteration
//!
//! 1. corrects the section deformations `e_i += f_i (b_i q - s_i)` (section flexibility
//!    `f_i = k_i^-1`) and sets them on the sections;
//! 2. integrates the element flexibility `F = sum w_i L b_i^T f_i b_i` and the compatible
//!    deformations `v_r = sum w_i L b_i^T (e_i + f_i (b_i q - s_i))`;
//! 3. corrects the basic forces `q += F^-1 (v - v_r)`.
//!
//! It stops when the energy of the correction `|(v - v_r) . dq|` and the energy of the
//! sections' remaining unbalance `sum_i w_i L |r_i . f_i r_i|` (`r_i = b_i q - s_i`) both fall
//! below `tol` times the energy scale `sum |v_k q_k| + sum |dv_k (K dv)_k|`, the scale taken
//! as at least [`MIN_ENERGY_SCALE`] (an element that carries almost nothing, whose scale is
//! at round-off, converges where a purely relative test never would). OpenSees tests only
//! the first, absolutely (`|dW| < tol`); with piecewise-linear fibers the linearized
//! compatibility can be met while a section still sits on the wrong branch, so seisfe also
//! requires section equilibrium. As OpenSees, each call starts from the last trial state (the previous
//! call's converged `q`, `e_i`, `f_i`) and solves for the increment `dv` since then, trying
//! in turn (i) tangent flexibilities, (ii) the sections' initial flexibilities in every
//! iteration (10 x the iterations), (iii) initial flexibilities in the first iteration only;
//! if all three fail, the remaining increment is cut into 10, 100, ... equal parts
//! (`max_subdivisions` levels, OpenSees's factor 10) and the parts are solved one after the
//! other. Sections always set their trial state from their committed state, so the state
//! found depends only on the committed state and `v` (to the tolerance), not on the path
//! of the Newton iterations that led there.

use super::dense::{add_congruent, dot, invert, mul_transpose_vec, mul_vec, Mat6};
use super::stations::Stations;
use crate::validate::invalid;
use seisfe_kernel::ElementError;

/// The least energy scale of the element's convergence test (in the model's units of work):
/// far below any loaded element's `|v . q|`, far above the round-off of an unloaded one.
pub const MIN_ENERGY_SCALE: f64 = 1e-6;

/// Controls of the element-level iteration (OpenSees `forceBeamColumn ... -iter maxIter tol`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceIteration {
    /// Iterations per attempt (OpenSees default 10).
    pub max_iters: usize,
    /// Relative energy tolerance (default 1e-12; see the module documentation).
    pub tol: f64,
    /// Levels of subdivision of the increment, each cutting it by 10 (OpenSees 4).
    pub max_subdivisions: usize,
}

impl Default for ForceIteration {
    fn default() -> Self {
        Self {
            max_iters: 10,
            tol: 1e-12,
            max_subdivisions: 4,
        }
    }
}

impl ForceIteration {
    /// Checks the controls (`max_iters >= 1`, `0 < tol < 1`, `max_subdivisions >= 1`).
    pub(crate) fn checked(self, element: &str) -> Result<Self, ElementError> {
        if self.max_iters == 0 || self.max_subdivisions == 0 {
            return Err(invalid(
                element,
                format!(
                    "-iter: maxIter = {} and max_subdivisions = {} must be >= 1",
                    self.max_iters, self.max_subdivisions
                ),
            ));
        }
        if !(self.tol.is_finite() && self.tol > 0.0 && self.tol < 1.0) {
            return Err(invalid(
                element,
                format!("-iter: tol = {} must lie in (0, 1)", self.tol),
            ));
        }
        Ok(self)
    }
}

/// State of one integration point: deformation, flexibility and resisting resultant.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PointState {
    pub(crate) vs: [f64; 6],
    pub(crate) fs: Mat6,
    pub(crate) sr: [f64; 6],
}

/// A compatible element state: basic deformations `v`, forces `q`, stiffness `kv = F^-1`.
#[derive(Clone, Debug)]
pub(crate) struct ForceState {
    pub(crate) v: [f64; 6],
    pub(crate) q: [f64; 6],
    pub(crate) kv: Mat6,
    pub(crate) points: Vec<PointState>,
}

impl ForceState {
    /// Writes the state for a checkpoint.
    pub(crate) fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(&(self.v, self.q))?;
        w.put(&self.kv[..])?;
        for p in &self.points {
            w.put(&(p.vs, p.sr))?;
            w.put(&p.fs[..])?;
        }
        Ok(())
    }
    /// Reads back what [`ForceState::save_state`] wrote.
    pub(crate) fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        (self.v, self.q) = r.get()?;
        r.get_into(&mut self.kv)?;
        for p in &mut self.points {
            (p.vs, p.sr) = r.get()?;
            r.get_into(&mut p.fs)?;
        }
        Ok(())
    }

    /// Copies `other` into `self` without allocating.
    pub(crate) fn assign(&mut self, other: &ForceState) {
        self.v = other.v;
        self.q = other.q;
        self.kv = other.kv;
        self.points.copy_from_slice(&other.points);
    }
}

/// Which section flexibility the deformation correction uses.
#[derive(Clone, Copy, PartialEq)]
enum Strategy {
    Tangent,
    InitialAlways,
    InitialFirst,
}

/// Why an attempt failed: last energy norm and iterations used.
struct Failure {
    norm: f64,
    iterations: usize,
}

/// The element-level solver: borrows the sections and the initial section flexibilities.
pub(crate) struct Compatibility<'a> {
    pub(crate) nb: usize,
    pub(crate) stations: &'a mut Stations,
    pub(crate) fs0: &'a [Mat6],
    pub(crate) opts: ForceIteration,
}

impl Compatibility<'_> {
    /// Advances `cur` to basic deformations `v` (using `work` as scratch). On failure the
    /// sections are returned to `cur` and `NotConverged` is returned.
    pub(crate) fn solve(
        &mut self,
        cur: &mut ForceState,
        work: &mut ForceState,
        v: &[f64],
    ) -> Result<(), ElementError> {
        let nb = self.nb;
        let mut total_iters = 0;
        let mut last_norm = f64::NAN;
        let mut parts = 1usize;
        for _level in 0..self.opts.max_subdivisions {
            // Cut what remains from the current state into `parts` equal pieces.
            let from = cur.v;
            let mut ok = true;
            for k in 1..=parts {
                let mut target = [0.0; 6];
                for c in 0..nb {
                    target[c] = if k == parts {
                        v[c]
                    } else {
                        from[c] + (v[c] - from[c]) * k as f64 / parts as f64
                    };
                }
                match self.strategies(cur, work, &target) {
                    Ok(it) => {
                        total_iters += it;
                        std::mem::swap(cur, work);
                    }
                    Err(f) => {
                        total_iters += f.iterations;
                        last_norm = f.norm;
                        ok = false;
                        break;
                    }
                }
            }
            if ok {
                return Ok(());
            }
            parts *= 10;
        }
        self.restore(cur)?;
        Err(ElementError::NotConverged {
            iterations: total_iters,
            norm: last_norm,
        })
    }

    /// Sets every section back to the deformations of `state`.
    pub(crate) fn restore(&mut self, state: &ForceState) -> Result<(), ElementError> {
        for (s, p) in self.stations.sections.iter_mut().zip(&state.points) {
            let n = s.order();
            s.set_trial(&p.vs[..n])?;
        }
        Ok(())
    }

    /// Tries the three strategies in turn from `cur` to `target`, writing into `work`.
    fn strategies(
        &mut self,
        cur: &ForceState,
        work: &mut ForceState,
        target: &[f64; 6],
    ) -> Result<usize, Failure> {
        let mut used = 0;
        let mut norm = f64::NAN;
        for (strategy, iters) in [
            (Strategy::Tangent, self.opts.max_iters),
            (Strategy::InitialAlways, 10 * self.opts.max_iters),
            (Strategy::InitialFirst, self.opts.max_iters),
        ] {
            match self.attempt(cur, work, target, strategy, iters) {
                Ok(it) => return Ok(used + it),
                Err(f) => {
                    used += f.iterations;
                    norm = f.norm;
                }
            }
        }
        Err(Failure {
            norm,
            iterations: used,
        })
    }

    /// One Newton-type element iteration from `cur` to `target`.
    fn attempt(
        &mut self,
        cur: &ForceState,
        work: &mut ForceState,
        target: &[f64; 6],
        strategy: Strategy,
        max_iters: usize,
    ) -> Result<usize, Failure> {
        let nb = self.nb;
        work.assign(cur);
        work.v = *target;
        let mut dv = [0.0; 6];
        for c in 0..nb {
            dv[c] = target[c] - cur.v[c];
        }
        let mut dq = [0.0; 6];
        mul_vec(&cur.kv, nb, nb, &dv, &mut dq);
        for c in 0..nb {
            work.q[c] += dq[c];
        }
        let increment_energy: f64 = (0..nb).map(|c| (dv[c] * dq[c]).abs()).sum();
        for it in 0..max_iters {
            let initial = match strategy {
                Strategy::Tangent => false,
                Strategy::InitialAlways => true,
                Strategy::InitialFirst => it == 0,
            };
            let fail = |norm| Failure {
                norm,
                iterations: it + 1,
            };
            let mut f: Mat6 = [0.0; 36];
            let mut vr = [0.0; 6];
            let mut unbalance = 0.0;
            for i in 0..self.stations.sections.len() {
                unbalance += self
                    .point(i, work, initial, &mut f, &mut vr)
                    .map_err(|_| fail(f64::NAN))?;
            }
            work.kv = invert(&f, nb).ok_or_else(|| fail(f64::NAN))?;
            let mut res = [0.0; 6];
            for c in 0..nb {
                res[c] = target[c] - vr[c];
            }
            mul_vec(&work.kv, nb, nb, &res, &mut dq);
            let dw = dot(&res, &dq, nb);
            for c in 0..nb {
                work.q[c] += dq[c];
            }
            if !dw.is_finite() {
                return Err(fail(dw));
            }
            let scale =
                increment_energy + (0..nb).map(|c| (target[c] * work.q[c]).abs()).sum::<f64>();
            // relative to the element's energy, with a floor: an element that carries
            // almost nothing (its scale at round-off) must still converge
            let tol = self.opts.tol * scale.max(MIN_ENERGY_SCALE);
            if dw.abs() <= tol && unbalance <= tol {
                return Ok(it + 1);
            }
            if it + 1 == max_iters {
                return Err(fail(dw.abs()));
            }
        }
        Err(Failure {
            norm: f64::NAN,
            iterations: max_iters,
        })
    }

    /// Section `i`: correct its deformation toward equilibrium with `q`, set it, and add its
    /// flexibility and compatible deformation into `f` and `vr`. Returns the energy of the
    /// section's remaining unbalance, `w L |(b q - s_r) . f_s (b q - s_r)|`.
    fn point(
        &mut self,
        i: usize,
        work: &mut ForceState,
        initial: bool,
        f: &mut Mat6,
        vr: &mut [f64; 6],
    ) -> Result<f64, ElementError> {
        let nb = self.nb;
        let n = self.stations.order[i];
        let b = &self.stations.interp[i];
        let mut s = [0.0; 6];
        mul_vec(b, n, nb, &work.q, &mut s);
        let p = &mut work.points[i];
        let mut ds = [0.0; 6];
        for r in 0..n {
            ds[r] = s[r] - p.sr[r];
        }
        let flex = if initial { &self.fs0[i] } else { &p.fs };
        let mut de = [0.0; 6];
        mul_vec(flex, n, n, &ds, &mut de);
        for r in 0..n {
            p.vs[r] += de[r];
        }
        let section = &mut self.stations.sections[i];
        section.set_trial(&p.vs[..n])?;
        p.sr[..n].copy_from_slice(&section.resultant()[..n]);
        let k = self.stations.section_tangent(i, false);
        let p = &mut work.points[i];
        p.fs =
            invert(&k, n).ok_or_else(|| invalid("forceBeamColumn", "singular section tangent"))?;
        // Residual deformation f_s (s - s_r), added to the section deformation.
        for r in 0..n {
            ds[r] = s[r] - p.sr[r];
        }
        mul_vec(&p.fs, n, n, &ds, &mut de);
        let wl = self.stations.wl[i];
        let unbalance = wl * dot(&ds, &de, n).abs();
        for r in 0..n {
            de[r] += p.vs[r];
        }
        let mut contrib = [0.0; 6];
        mul_transpose_vec(b, n, nb, &de, &mut contrib);
        for c in 0..nb {
            vr[c] += wl * contrib[c];
        }
        add_congruent(f, b, &p.fs, n, nb, wl);
        Ok(unbalance)
    }
}
