//! The fixed-step scheme of [`super::ColumnEnsemble`] for one system, in Rust: the CPU
//! backend and the reference that `shaders/column.wgsl` mirrors statement by statement.
//! The physics is the rocking crate's [`seisfe_rocking::flexible`]: rocking Eq. 4.15-4.16
//! ([`rocking_accel`]), full contact Eq. 4.17 ([`contact_accel`]), uplift Eq. 4.19
//! ([`uplift_margin`]), the impact laws Eq. 4.21-4.27 ([`impact`]).

use crate::root::illinois;
use crate::scheme::initial_side;
use seisfe_rocking::flexible::physics::{contact_accel, rocking_accel, uplift_margin};
use seisfe_rocking::flexible::{impact, FlexibleColumn, ImpactMechanism};

/// `[θ, θ', u, u']`.
pub(crate) type S = [f64; 4];

/// Constants of one system.
pub(crate) struct Consts {
    pub col: FlexibleColumn,
    /// Overturning angle (rad).
    pub overturn: f64,
    /// Events (uplifts, impacts) allowed in one RK4 step before uplift is suppressed for
    /// the rest of it.
    pub max_events: u32,
    /// Illinois iterations that locate an event.
    pub iterations: u32,
    /// The impact law.
    pub mechanism: ImpactMechanism,
    /// Below this post-impact |θ'| (rad/s), rocking on the new pivot becomes full contact.
    pub rest_velocity: f64,
}

/// The state a system carries from step to step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ColumnState {
    pub y: S,
    /// Pivot side ±1 while rocking, 0 in full contact.
    pub side: f64,
    pub peak_theta: f64,
    pub peak_theta_time: f64,
    pub peak_drift: f64,
    pub peak_drift_time: f64,
    pub overturn_time: f64,
    pub impacts: u32,
    pub overturned: bool,
}

/// One RK4 step's context: the column, its mode, the linear ground acceleration.
struct Piece<'a> {
    c: &'a FlexibleColumn,
    side: f64,
    a_l: f64,
    a_r: f64,
    h: f64,
}

impl Piece<'_> {
    fn ag(&self, tau: f64) -> f64 {
        self.a_l + (self.a_r - self.a_l) * (tau / self.h)
    }

    fn f(&self, y: &S, ag: f64) -> S {
        if self.side == 0.0 {
            [0.0, 0.0, y[3], contact_accel(self.c, y[2], y[3], ag)]
        } else {
            let [a_th, a_u] = rocking_accel(self.c, self.side, y, ag);
            [y[1], a_th, y[3], a_u]
        }
    }

    /// Classical RK4 from `(tau, y)` over `hh`.
    fn rk4(&self, y: &S, tau: f64, hh: f64) -> S {
        let half = 0.5 * hh;
        let a_mid = self.ag(tau + half);
        let add = |k: &S, c: f64| -> S { std::array::from_fn(|i| y[i] + c * k[i]) };
        let k1 = self.f(y, self.ag(tau));
        let k2 = self.f(&add(&k1, half), a_mid);
        let k3 = self.f(&add(&k2, half), a_mid);
        let k4 = self.f(&add(&k3, hh), self.ag(tau + hh));
        let h6 = hh / 6.0;
        std::array::from_fn(|i| y[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }
}

impl ColumnState {
    /// The state at `t = 0` from `[θ, θ', u, u']`: rocking on the side of θ (else θ') if
    /// either is non-zero, else full contact (uplifting at once where Eq. 4.19 holds).
    pub fn initial(c: &FlexibleColumn, y0: S) -> Self {
        let side = initial_side(y0[0], y0[1]);
        let mut st = Self {
            y: y0,
            side,
            peak_theta: y0[0].abs(),
            peak_theta_time: 0.0,
            peak_drift: y0[2].abs(),
            peak_drift_time: 0.0,
            overturn_time: 0.0,
            impacts: 0,
            overturned: false,
        };
        if side == 0.0 {
            st.y = [0.0, 0.0, y0[2], y0[3]];
            st.enter_contact(c);
        }
        st
    }

    /// Full contact with θ = θ' = 0 (set by the caller); uplift at once on the side whose
    /// margin (Eq. 4.19) is positive, as the rocking crate's solver does after an impact.
    fn enter_contact(&mut self, c: &FlexibleColumn) {
        let up = uplift_margin(c, 1.0, self.y[2], self.y[3]);
        let down = uplift_margin(c, -1.0, self.y[2], self.y[3]);
        if up > 0.0 && up >= down {
            self.side = 1.0;
        } else if down > 0.0 {
            self.side = -1.0;
        } else {
            self.side = 0.0;
        }
    }

    fn peak_theta_at(&mut self, th: f64, t: f64) {
        if th.abs() > self.peak_theta {
            self.peak_theta = th.abs();
            self.peak_theta_time = t;
        }
    }

    fn peak_drift_at(&mut self, u: f64, t: f64) {
        if u.abs() > self.peak_drift {
            self.peak_drift = u.abs();
            self.peak_drift_time = t;
        }
    }

    /// Peaks of |θ| and |u| over the piece from `(tau_a, ya)` to `(tau_b, yb)`: at its end,
    /// and where θ' (u') changes sign inside, re-integrated to the linear estimate of that
    /// instant; `t0` is the step's start time.
    fn extrema(&mut self, pc: &Piece<'_>, t0: f64, tau_a: f64, ya: &S, tau_b: f64, yb: &S) {
        if ya[1] * yb[1] < 0.0 {
            let s = (tau_b - tau_a) * (ya[1] / (ya[1] - yb[1]));
            let ym = pc.rk4(ya, tau_a, s);
            self.peak_theta_at(ym[0], t0 + (tau_a + s));
        }
        self.peak_theta_at(yb[0], t0 + tau_b);
        if ya[3] * yb[3] < 0.0 {
            let s = (tau_b - tau_a) * (ya[3] / (ya[3] - yb[3]));
            let ym = pc.rk4(ya, tau_a, s);
            self.peak_drift_at(ym[2], t0 + (tau_a + s));
        }
        self.peak_drift_at(yb[2], t0 + tau_b);
    }

    /// One RK4 step of size `h` from `t0` with ground acceleration linear from `a_l` to
    /// `a_r`, with its uplifts, impacts, overturning and peaks:
    ///
    /// * **full contact**: Eq. 4.17; where the uplift margin of a side (Eq. 4.19) turns
    ///   positive, the crossing is located by Illinois iterations on re-integration from the
    ///   piece's start and the system uplifts there on that side (θ = θ' = 0);
    /// * **rocking** on side `s`: Eq. 4.15-4.16; overturning where `s θ` reaches the
    ///   overturning angle; an impact where θ crosses 0 (or turns back beyond 0 inside the
    ///   step), located the same way. There the impact law applies: full contact (θ = θ' =
    ///   0, `u'` from Eq. 4.22, or Eq. 4.25 where Eq. 4.22 would create kinetic energy) and
    ///   uplift at once if Eq. 4.19 holds with the new `u'`; or, with
    ///   [`ImpactMechanism::CheckUplift`] where Eq. 4.19 holds on the new pivot, rocking
    ///   on it with θ' of Eq. 4.26 (full contact instead at the step's `max_events`-th event
    ///   or below `rest_velocity`). A piece that starts on
    ///   θ = 0 and ends beyond it with no probe at `h/2, h/4, h/8` on the rocking side (a
    ///   bounce too short to resolve) returns to full contact without an impact.
    /// * after `max_events` events in the step, uplift is suppressed for its rest.
    pub fn substep(&mut self, k: &Consts, t0: f64, a_l: f64, a_r: f64, h: f64) {
        let c = &k.col;
        let mut pc = Piece {
            c,
            side: self.side,
            a_l,
            a_r,
            h,
        };
        let mut tau = 0.0;
        let mut events = 0;
        loop {
            pc.side = self.side;
            let hh = h - tau;
            if hh <= 0.0 {
                return;
            }
            let y0 = self.y;
            let y1 = pc.rk4(&y0, tau, hh);
            if self.side == 0.0 {
                // at most one margin is positive: their sum is -2 g b (m + m_b) / m
                let mut up = 0.0;
                if events < k.max_events {
                    if uplift_margin(c, 1.0, y1[2], y1[3]) > 0.0 {
                        up = 1.0;
                    } else if uplift_margin(c, -1.0, y1[2], y1[3]) > 0.0 {
                        up = -1.0;
                    }
                }
                if up == 0.0 {
                    self.extrema(&pc, t0, tau, &y0, h, &y1);
                    self.y = y1;
                    return;
                }
                let margin = |x: f64| {
                    let y = pc.rk4(&y0, tau, x);
                    -uplift_margin(c, up, y[2], y[3])
                };
                let s = illinois(margin, 0.0, hh, k.iterations);
                let yc = pc.rk4(&y0, tau, s);
                self.extrema(&pc, t0, tau, &y0, tau + s, &yc);
                tau += s;
                events += 1;
                self.y = [0.0, 0.0, yc[2], yc[3]];
                self.side = up;
                continue;
            }
            let side = self.side;
            if side * y1[0] >= k.overturn {
                let rest = |x: f64| k.overturn - side * pc.rk4(&y0, tau, x)[0];
                let s = illinois(rest, 0.0, hh, k.iterations);
                let yc = pc.rk4(&y0, tau, s);
                self.extrema(&pc, t0, tau, &y0, tau + s, &yc);
                self.overturned = true;
                self.overturn_time = t0 + (tau + s);
                self.y = yc;
                return;
            }
            // the end of the piece that brackets a crossing of θ = 0: its end, or the
            // instant θ' = 0 where the system turns back beyond θ = 0
            let (mut cross, mut hb) = (side * y1[0] < 0.0, hh);
            if !cross && y0[1] * y1[1] < 0.0 && side * y0[1] < 0.0 {
                let s = hh * (y0[1] / (y0[1] - y1[1]));
                let ym = pc.rk4(&y0, tau, s);
                if side * ym[0] < 0.0 {
                    (cross, hb) = (true, s);
                }
            }
            if !cross {
                self.extrema(&pc, t0, tau, &y0, h, &y1);
                self.y = y1;
                return;
            }
            // left end of the bracket: the start, or (a piece that starts on θ = 0 just
            // after an uplift) the first probe on the rocking side
            let mut lo = 0.0;
            let mut found = side * y0[0] > 0.0;
            let mut probe = hb;
            for _ in 0..3 {
                if found {
                    break;
                }
                probe *= 0.5;
                if side * pc.rk4(&y0, tau, probe)[0] > 0.0 {
                    lo = probe;
                    found = true;
                }
            }
            events += 1;
            if !found {
                self.y = [0.0, 0.0, y0[2], y0[3]];
                self.side = 0.0;
                continue;
            }
            let theta = |x: f64| side * pc.rk4(&y0, tau, x)[0];
            let s = illinois(theta, lo, hb, k.iterations);
            let yc = pc.rk4(&y0, tau, s);
            self.extrema(&pc, t0, tau, &y0, tau + s, &yc);
            tau += s;
            self.impacts += 1;
            let mut out = impact(c, k.mechanism, side, yc[1], yc[2], yc[3]);
            // chattering or a negligible rebound: full contact, as the rocking crate's solver
            if out.rocking_side.is_some()
                && (events >= k.max_events || out.theta_dot.abs() < k.rest_velocity)
            {
                out = impact(c, ImpactMechanism::FullContact, side, yc[1], yc[2], yc[3]);
            }
            self.y = [0.0, out.theta_dot, yc[2], out.u_dot];
            match out.rocking_side {
                Some(s2) => self.side = s2,
                None => {
                    self.side = 0.0;
                    if events < k.max_events {
                        self.enter_contact(c);
                    }
                }
            }
        }
    }
}
