//! The fixed-step scheme of [`crate::Ensemble`] for one system, in Rust: the CPU backend
//! and the reference the WGSL kernel (`shaders/ensemble.wgsl`) mirrors step by step.
//! The physics is the rocking crate's: Eq. 4.3 as
//! [`seisfe_rocking::rigid::physics::rigid_block_accel`] (evaluated with the shader's
//! sin and cos, [`block_accel`]), uplift side through
//! [`seisfe_rocking::rigid::physics::uplift_side`].

use crate::ensemble::Ensemble;
use crate::trig::sin_cos_branching;
use seisfe_rocking::rigid::physics::uplift_side;

/// Eq. 4.3, `θ'' = -p² [sin(α s - θ) + (ü_g / g) cos(α s - θ)]`, term for term as
/// [`seisfe_rocking::rigid::physics::rigid_block_accel`] but with the crate's own sine and
/// cosine ([`sin_cos_branching`], the numbers of [`crate::trig::sin_cos`]) and `ü_g / g`
/// as `ü_g · (1/g)`, so that both backends do the same operations (tested against the
/// rocking crate's function).
#[inline(always)]
pub(crate) fn block_accel(p: f64, alpha: f64, g_inv: f64, side: f64, theta: f64, ag: f64) -> f64 {
    let (s, c) = sin_cos_branching(alpha * side - theta);
    -p * p * (s + ag * g_inv * c)
}

/// Rotation and angular velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Y {
    pub th: f64,
    pub om: f64,
}

/// Initial pivot side of a block: sgn θ0, else sgn θ'0, else 0 (at rest), as
/// `seisfe_rocking::rigid::rock` starts a rocking state.
pub(crate) fn initial_side(theta0: f64, omega0: f64) -> f64 {
    if theta0 != 0.0 {
        theta0.signum()
    } else if omega0 != 0.0 {
        omega0.signum()
    } else {
        0.0
    }
}

/// The state a system carries from step to step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SysState {
    pub y: Y,
    /// Pivot side ±1, or 0 at rest.
    pub side: f64,
    pub peak: f64,
    pub peak_time: f64,
    pub overturn_time: f64,
    pub impacts: u32,
    pub overturned: bool,
}

impl SysState {
    pub fn initial(theta0: f64, omega0: f64) -> Self {
        let side = initial_side(theta0, omega0);
        let y = if side == 0.0 {
            Y { th: 0.0, om: 0.0 }
        } else {
            Y {
                th: theta0,
                om: omega0,
            }
        };
        Self {
            y,
            side,
            peak: y.th.abs(),
            peak_time: 0.0,
            overturn_time: 0.0,
            impacts: 0,
            overturned: false,
        }
    }
}

/// Constants of one system.
pub(crate) struct Block {
    pub p: f64,
    pub alpha: f64,
    pub r: f64,
    pub uplift: f64,
    pub overturn: f64,
}

/// Scheme constants shared by all systems.
pub(crate) struct Globals {
    pub dt: f64,
    pub h: f64,
    pub g: f64,
    pub rest_velocity: f64,
    pub substeps: u32,
    pub max_events: u32,
    pub newton: u32,
}

/// One RK4 step's context: the block, its pivot, the linear ground acceleration.
struct Piece<'a> {
    b: &'a Block,
    /// 1 / g.
    g_inv: f64,
    side: f64,
    a_l: f64,
    a_r: f64,
    h: f64,
}

impl Piece<'_> {
    #[inline(always)]
    fn ag(&self, tau: f64) -> f64 {
        self.a_l + (self.a_r - self.a_l) * (tau / self.h)
    }

    #[inline(always)]
    fn f(&self, y: Y, ag: f64) -> Y {
        Y {
            th: y.om,
            om: block_accel(self.b.p, self.b.alpha, self.g_inv, self.side, y.th, ag),
        }
    }

    /// Classical RK4 from `(tau, y)` over `hh`.
    #[inline(always)]
    fn rk4(&self, y: Y, tau: f64, hh: f64) -> Y {
        let half = 0.5 * hh;
        let a_mid = self.ag(tau + half);
        let k1 = self.f(y, self.ag(tau));
        let k2 = self.f(
            Y {
                th: y.th + half * k1.th,
                om: y.om + half * k1.om,
            },
            a_mid,
        );
        let k3 = self.f(
            Y {
                th: y.th + half * k2.th,
                om: y.om + half * k2.om,
            },
            a_mid,
        );
        let k4 = self.f(
            Y {
                th: y.th + hh * k3.th,
                om: y.om + hh * k3.om,
            },
            self.ag(tau + hh),
        );
        let h6 = hh / 6.0;
        Y {
            th: y.th + h6 * (k1.th + 2.0 * k2.th + 2.0 * k3.th + k4.th),
            om: y.om + h6 * (k1.om + 2.0 * k2.om + 2.0 * k3.om + k4.om),
        }
    }

    /// Offset `s` in the bracket `[sl, sr]` (states `yl`, `yr` there) where θ = `c`, by
    /// Newton on re-integration from `(tau, y0)` from the linear guess, and the state there.
    ///
    /// `newton` iterations at most: an iteration that leaves `s` bit for bit where it was
    /// has reached a fixed point (every later one would integrate the same step and make
    /// the same update), so the loop stops there and returns the state it just integrated.
    /// The result is that of all `newton` iterations and a final integration, exactly, at
    /// two to three of their five RK4 steps for a converged impact.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn locate(
        &self,
        y0: Y,
        tau: f64,
        sl: f64,
        yl: Y,
        sr: f64,
        yr: Y,
        c: f64,
        newton: u32,
    ) -> (f64, Y) {
        let mut s = sl + (sr - sl) * ((c - yl.th) / (yr.th - yl.th));
        for _ in 0..newton {
            let y = self.rk4(y0, tau, s);
            let before = s;
            if y.om != 0.0 {
                s -= (y.th - c) / y.om;
            }
            s = s.clamp(sl, sr);
            if s.to_bits() == before.to_bits() {
                return (s, y);
            }
        }
        (s, self.rk4(y0, tau, s))
    }
}

impl SysState {
    #[inline(always)]
    fn peak_at(&mut self, th: f64, t: f64) {
        if th.abs() > self.peak {
            self.peak = th.abs();
            self.peak_time = t;
        }
    }

    /// Peak over a piece from `(tau_a, ya)` to `(tau_b, yb)`; `t0` is the step's start time.
    #[inline(always)]
    fn extremum(&mut self, pc: &Piece<'_>, t0: f64, tau_a: f64, ya: Y, tau_b: f64, yb: Y) {
        if ya.om * yb.om < 0.0 {
            let s = (tau_b - tau_a) * (ya.om / (ya.om - yb.om));
            let y = pc.rk4(ya, tau_a, s);
            self.peak_at(y.th, t0 + (tau_a + s));
        }
        self.peak_at(yb.th, t0 + tau_b);
    }

    /// One RK4 step of size `gl.h` from `t0` with ground acceleration linear from `a_l`
    /// to `a_r`, with its uplift, impacts, overturning and peak. Inlined into its callers so
    /// that it compiles for the instruction set the CPU backend dispatches to.
    ///
    /// `first`: the caller's RK4 step over the whole of `[t0, t0 + h]` from the current
    /// state on the current pivot, if it has it (the CPU backend's vectorised step, the
    /// same operations), used instead of recomputing it; only for a rocking block
    /// (`side ≠ 0`), else ignored.
    #[inline(always)]
    pub(crate) fn substep(
        &mut self,
        b: &Block,
        gl: &Globals,
        t0: f64,
        a_l: f64,
        a_r: f64,
        first: Option<Y>,
    ) {
        let mut first = first.filter(|_| self.side != 0.0);
        let h = gl.h;
        let mut pc = Piece {
            b,
            g_inv: 1.0 / gl.g,
            side: self.side,
            a_l,
            a_r,
            h,
        };
        let mut tau = 0.0;
        let mut events = 0;
        loop {
            if self.side == 0.0 {
                let a0 = pc.ag(tau);
                if a0.abs() > b.uplift {
                    self.side = uplift_side(a0);
                } else if a_r.abs() > b.uplift {
                    let edge = if a_r > 0.0 { b.uplift } else { -b.uplift };
                    tau += (h - tau) * ((edge - a0) / (a_r - a0));
                    self.side = uplift_side(a_r);
                } else {
                    return;
                }
                self.y = Y { th: 0.0, om: 0.0 };
            }
            pc.side = self.side;
            let hh = h - tau;
            if hh <= 0.0 {
                return;
            }
            let y0 = self.y;
            // only the first piece of a step that starts rocking is `first`'s
            let y1 = first.take().unwrap_or_else(|| pc.rk4(y0, tau, hh));
            let ov = self.side * b.overturn;
            if self.side * y1.th >= b.overturn {
                let (s, yc) = pc.locate(y0, tau, 0.0, y0, hh, y1, ov, gl.newton);
                self.peak_at(yc.th, t0 + (tau + s));
                self.overturned = true;
                self.overturn_time = t0 + (tau + s);
                self.y = yc;
                return;
            }
            // The end of the piece that brackets a crossing of θ = 0: its end, or the
            // instant θ' = 0 where the block turns back (two impacts inside one step).
            let (mut cross, mut yb, mut hb) = (self.side * y1.th < 0.0, y1, hh);
            if !cross && y0.om * y1.om < 0.0 && self.side * y0.om < 0.0 {
                let s = hh * (y0.om / (y0.om - y1.om));
                let ym = pc.rk4(y0, tau, s);
                if self.side * ym.th < 0.0 {
                    (cross, yb, hb) = (true, ym, s);
                }
            }
            if cross {
                // Left end of the bracket: the start, or where the block turned back when
                // the piece starts on θ = 0 (just after an impact, the start is a root too).
                let (mut sl, mut yl) = (0.0, y0);
                if self.side * y0.th <= 0.0 && y0.om * yb.om < 0.0 {
                    let s = hb * (y0.om / (y0.om - yb.om));
                    let ym = pc.rk4(y0, tau, s);
                    if self.side * ym.th > 0.0 {
                        (sl, yl) = (s, ym);
                    }
                }
                let (s, yc) = pc.locate(y0, tau, sl, yl, hb, yb, 0.0, gl.newton);
                self.extremum(&pc, t0, tau, y0, tau + s, yc);
                tau += s;
                self.impacts += 1;
                events += 1;
                let w = b.r * yc.om;
                if events >= gl.max_events {
                    self.side = 0.0;
                    self.y = Y { th: 0.0, om: 0.0 };
                    return;
                }
                if w.abs() < gl.rest_velocity {
                    self.side = 0.0;
                    self.y = Y { th: 0.0, om: 0.0 };
                } else {
                    self.side = -self.side;
                    self.y = Y { th: 0.0, om: w };
                }
                continue;
            }
            self.extremum(&pc, t0, tau, y0, h, y1);
            self.y = y1;
            return;
        }
    }
}

impl Ensemble {
    pub(crate) fn globals(&self) -> Globals {
        Globals {
            dt: self.motions.dt(),
            h: self.step(),
            g: self.options.g,
            rest_velocity: self.options.rest_velocity,
            substeps: self.options.substeps,
            max_events: self.options.max_events_per_step,
            newton: self.options.newton_iterations,
        }
    }

    pub(crate) fn block(&self, i: usize) -> Block {
        Block {
            p: self.p[i],
            alpha: self.alpha[i],
            r: self.restitution[i],
            uplift: self.uplift[i],
            overturn: self.overturn_angle[i],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::block_accel;
    use seisfe_rocking::rigid::physics::rigid_block_accel;

    #[test]
    fn eq_4_3_is_the_rocking_crates() {
        let mut worst: f64 = 0.0;
        for i in 0..2000 {
            let x = i as f64 / 2000.0;
            let (p, alpha, side) = (
                1.0 + 3.0 * x,
                0.05 + 0.3 * x,
                if i % 2 == 0 { 1.0 } else { -1.0 },
            );
            let theta = side * alpha * (1.3 * x - 0.2);
            let ag = 9.81 * (0.7 - 1.4 * ((7.0 * x) % 1.0));
            let want = rigid_block_accel(p, alpha, 9.81, side, theta, ag);
            let got = block_accel(p, alpha, 1.0 / 9.81, side, theta, ag);
            worst = worst.max((got - want).abs() / (p * p));
        }
        assert!(worst < 1e-15, "{worst:e}");
    }
}
