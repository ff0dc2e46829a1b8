//! The CPU backend's inner loop: [`LANES`] systems at once in structure-of-arrays form.
//!
//! Each RK4 step is first taken for every lane with straight-line code (one RK4 step of
//! Eq. 4.3 with the branch-free [`sin_cos`]), which LLVM vectorises. A lane keeps that
//! step when nothing happens inside it: the block rocks (pivot `s ≠ 0`), `s θ` stays in
//! `[0, overturning angle)` and θ' keeps its sign; then the scheme of
//! [`crate::scheme`] would have done exactly these operations. A lane at rest whose
//! ground acceleration stays at or below `g tan α` over the step (Eq. 4.4) does nothing.
//! Every other lane (uplift, impact Eq. 4.10, overturning, a turning point of θ) redoes
//! the step from its start with the scalar scheme, so events are handled per lane with
//! the same code as before; a lane that was rocking hands it the vectorised step as its
//! first RK4 piece (the same operations), which saves one of the scalar scheme's RK4
//! evaluations per event (one of two at a turning point). A chunk whose lanes are all
//! overturned or quietly at rest skips the step. Each chunk goes through every motion
//! step before the next chunk starts: its state stays in registers and L1, only the
//! shared ground-motion samples stream (tested bit-identical to the plain schedule,
//! one system and one step after the other, in `schedule_tests.rs`).

use crate::ensemble::Ensemble;
use crate::motions::MotionSet;
use crate::scheme::{Block, Globals, SysState, Y};
use crate::trig::{sin_cos, sin_cos_reduced, REDUCED_RANGE};

/// Systems per chunk: 8 f64 lanes fill four SSE2 / two AVX2 / one AVX-512 register.
pub(crate) const LANES: usize = 8;
type V = [f64; LANES];

/// A chunk's systems: constants and state, one array entry per lane.
pub(crate) struct Chunk<'a> {
    first: usize,
    samples: [&'a [f64]; LANES],
    np2: V,
    alpha: V,
    uplift: V,
    overturn: V,
    blocks: [Block; LANES],
    th: V,
    om: V,
    side: V,
    peak: V,
    peak_time: V,
    /// 1 where the lane is overturned or padding, else 0 (f64 like the state, so that
    /// the lane selection vectorises).
    dead: V,
    overturn_time: V,
    impacts: [u32; LANES],
}

/// Eq. 4.3 for all lanes from `-p²`, `α s`, `θ` and `ü_g / g` (as `ü_g · (1/g)`): the
/// operations of [`crate::scheme::block_accel`]. When every lane's argument `α s - θ` lies
/// in [`REDUCED_RANGE`] (blocks with α <= π/4 rocking inside their overturning angle: the
/// common case) the sine and cosine skip the argument reduction, which changes no bit.
#[inline(always)]
fn accel(np2: &V, alpha_s: &V, th: &V, ag_g: &V) -> V {
    let mut x = [0.0; LANES];
    let mut reducible = true;
    for i in 0..LANES {
        x[i] = alpha_s[i] - th[i];
        reducible &= x[i].abs() <= REDUCED_RANGE;
    }
    let mut out = [0.0; LANES];
    if reducible {
        for i in 0..LANES {
            let (s, c) = sin_cos_reduced(x[i]);
            out[i] = np2[i] * (s + ag_g[i] * c);
        }
    } else {
        for i in 0..LANES {
            let (s, c) = sin_cos(x[i]);
            out[i] = np2[i] * (s + ag_g[i] * c);
        }
    }
    out
}

impl<'a> Chunk<'a> {
    /// Systems `first .. first + count` of `e` (`count <= LANES`).
    pub fn new(e: &'a Ensemble, first: usize, count: usize) -> Self {
        let lane = |i: usize| first + i.min(count - 1);
        let blocks = std::array::from_fn(|i| e.block(lane(i)));
        let states: [SysState; LANES] =
            std::array::from_fn(|i| SysState::initial(e.theta0[lane(i)], e.omega0[lane(i)]));
        let v = |f: &dyn Fn(usize) -> f64| -> V { std::array::from_fn(f) };
        Self {
            first,
            samples: std::array::from_fn(|i| e.motions.samples(e.motion[lane(i)]).unwrap_or(&[])),
            np2: v(&|i| -blocks[i].p * blocks[i].p),
            alpha: v(&|i| blocks[i].alpha),
            uplift: v(&|i| blocks[i].uplift),
            overturn: v(&|i| blocks[i].overturn),
            th: v(&|i| states[i].y.th),
            om: v(&|i| states[i].y.om),
            side: v(&|i| states[i].side),
            peak: v(&|i| states[i].peak),
            peak_time: v(&|i| states[i].peak_time),
            dead: v(&|i| if i >= count { 1.0 } else { 0.0 }),
            overturn_time: [0.0; LANES],
            impacts: [0; LANES],
            blocks,
        }
    }

    /// Index in the ensemble of lane `i`.
    pub fn system(&self, i: usize) -> usize {
        self.first + i
    }

    /// Whether every lane has overturned.
    pub fn all_dead(&self) -> bool {
        self.dead.iter().all(|&d| d != 0.0)
    }

    /// The state of lane `i` as the scalar scheme holds it.
    pub fn state(&self, i: usize) -> SysState {
        SysState {
            y: Y {
                th: self.th[i],
                om: self.om[i],
            },
            side: self.side[i],
            peak: self.peak[i],
            peak_time: self.peak_time[i],
            overturn_time: self.overturn_time[i],
            impacts: self.impacts[i],
            overturned: self.dead[i] != 0.0,
        }
    }

    fn set_state(&mut self, i: usize, s: &SysState) {
        self.th[i] = s.y.th;
        self.om[i] = s.y.om;
        self.side[i] = s.side;
        self.peak[i] = s.peak;
        self.peak_time[i] = s.peak_time;
        self.overturn_time[i] = s.overturn_time;
        self.impacts[i] = s.impacts;
        self.dead[i] = if s.overturned { 1.0 } else { 0.0 };
    }

    /// Motion step `k`: all its RK4 steps for every live lane.
    #[inline(always)]
    pub fn motion_step(&mut self, gl: &Globals, k: usize) {
        let mut a0 = [0.0; LANES];
        let mut a1 = [0.0; LANES];
        for i in 0..LANES {
            (a0[i], a1[i]) = MotionSet::step_bounds(self.samples[i], k);
        }
        let n = f64::from(gl.substeps);
        for j in 0..gl.substeps {
            let fl = f64::from(j) / n;
            let fr = f64::from(j + 1) / n;
            let t0 = k as f64 * gl.dt + f64::from(j) * gl.h;
            let mut a_l = [0.0; LANES];
            let mut a_r = [0.0; LANES];
            for i in 0..LANES {
                a_l[i] = a0[i] + (a1[i] - a0[i]) * fl;
                a_r[i] = a0[i] + (a1[i] - a0[i]) * fr;
            }
            self.substep(gl, t0, &a_l, &a_r);
        }
    }

    /// One RK4 step of size `gl.h` from `t0` for every live lane (see the module docs).
    #[inline(always)]
    fn substep(&mut self, gl: &Globals, t0: f64, a_l: &V, a_r: &V) {
        // every lane overturned or at rest below the uplift threshold: nothing to do
        let mut idle = true;
        for i in 0..LANES {
            let quiet = self.side[i] == 0.0
                && a_l[i].abs() <= self.uplift[i]
                && a_r[i].abs() <= self.uplift[i];
            idle &= (self.dead[i] != 0.0) | quiet;
        }
        if idle {
            return;
        }
        let (h, g_inv) = (gl.h, 1.0 / gl.g);
        let half = 0.5 * h;
        let h6 = h / 6.0;
        // the scalar scheme's ag(0), ag(h/2), ag(h), times 1/g
        let mut ag0 = [0.0; LANES];
        let mut gm = [0.0; LANES];
        let mut ge = [0.0; LANES];
        let mut alpha_s = [0.0; LANES];
        for i in 0..LANES {
            ag0[i] = a_l[i] * g_inv;
            gm[i] = (a_l[i] + (a_r[i] - a_l[i]) * (half / h)) * g_inv;
            ge[i] = (a_l[i] + (a_r[i] - a_l[i])) * g_inv; // h / h = 1 exactly
            alpha_s[i] = self.alpha[i] * self.side[i];
        }
        let (th, om) = (self.th, self.om);
        let k1 = accel(&self.np2, &alpha_s, &th, &ag0);
        let mut t2 = [0.0; LANES];
        let mut o2 = [0.0; LANES];
        for i in 0..LANES {
            t2[i] = th[i] + half * om[i];
            o2[i] = om[i] + half * k1[i];
        }
        let k2 = accel(&self.np2, &alpha_s, &t2, &gm);
        let mut t3 = [0.0; LANES];
        let mut o3 = [0.0; LANES];
        for i in 0..LANES {
            t3[i] = th[i] + half * o2[i];
            o3[i] = om[i] + half * k2[i];
        }
        let k3 = accel(&self.np2, &alpha_s, &t3, &gm);
        let mut t4 = [0.0; LANES];
        let mut o4 = [0.0; LANES];
        for i in 0..LANES {
            t4[i] = th[i] + h * o3[i];
            o4[i] = om[i] + h * k3[i];
        }
        let k4 = accel(&self.np2, &alpha_s, &t4, &ge);
        // 1 where the lane needs the scalar scheme
        let mut slow = [0.0; LANES];
        let mut th1 = [0.0; LANES];
        let mut om1 = [0.0; LANES];
        // branch-free (`&`, `|` and selects), so that it vectorises like the stages
        for i in 0..LANES {
            th1[i] = th[i] + h6 * (om[i] + 2.0 * o2[i] + 2.0 * o3[i] + o4[i]);
            om1[i] = om[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            let s = self.side[i];
            let sth = s * th1[i];
            let smooth =
                (s != 0.0) & (sth >= 0.0) & (sth < self.overturn[i]) & (om[i] * om1[i] >= 0.0);
            let quiet =
                (s == 0.0) & (a_l[i].abs() <= self.uplift[i]) & (a_r[i].abs() <= self.uplift[i]);
            let dead = self.dead[i] != 0.0;
            let keep = smooth & !dead;
            let up = keep & (th1[i].abs() > self.peak[i]);
            self.th[i] = if keep { th1[i] } else { th[i] };
            self.om[i] = if keep { om1[i] } else { om[i] };
            self.peak[i] = if up { th1[i].abs() } else { self.peak[i] };
            self.peak_time[i] = if up { t0 + h } else { self.peak_time[i] };
            slow[i] = if smooth | quiet | dead { 0.0 } else { 1.0 };
        }
        if slow.iter().all(|&s| s == 0.0) {
            return;
        }
        for i in 0..LANES {
            if slow[i] != 0.0 {
                // the scalar scheme from the step's start, reusing this step's RK4 (the
                // same operations) where the lane was rocking
                let mut st = self.state(i);
                let first = Y {
                    th: th1[i],
                    om: om1[i],
                };
                st.substep(&self.blocks[i], gl, t0, a_l[i], a_r[i], Some(first));
                self.set_state(i, &st);
            }
        }
    }
}
