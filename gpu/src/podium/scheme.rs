//! The fixed-step scheme of [`super::PodiumEnsemble`] for one podium: RK4 steps of
//! Eq. 4.39-4.40 (the rocking crate's [`theta_accel`], [`phi_accel`]), Eq. 4.41 inside the
//! band near θ = 0 ([`phi_rate_asymptotic`]), with the modes, events and jumps of
//! [`seisfe_rocking::podium::rock_podium`]: uplift where `|ü_g|` passes `g tan α` against
//! the ground acceleration, leaving the band at `2 band` and entering it at `band`, impacts
//! at θ = 0 (Eq. 4.42, φ → φ + π), rest, overturning at the critical angle. Events are
//! located by the Illinois method on re-integration from the piece's start.

use crate::root::illinois;
use seisfe_rocking::podium::{phi_accel, phi_rate_asymptotic, theta_accel, Podium};

/// Most pieces (RK4 steps between events or from step halving) in one step.
const MAX_PIECES: usize = 20_000;
/// Step-doubling tolerance on θ, relative to `band + θ`.
const PIECE_TOL: f64 = 1e-7;

/// `[θ, θ', φ, φ']`.
pub(crate) type S = [f64; 4];

#[derive(Clone, Copy, PartialEq, Debug)]
pub(crate) enum Mode {
    Rest,
    /// θ < band: Eq. 4.41 gives φ'.
    Near,
    /// Eq. 4.39-4.40.
    Rock,
}

/// Constants of one podium.
pub(crate) struct Consts {
    pub p: Podium,
    pub band: f64,
    /// Smallest |θ'| in Eq. 4.41: `band p̂`, as the rocking crate's solver.
    pub omega_floor: f64,
    pub ratio: f64,
    pub threshold: f64,
    pub overturn: f64,
    pub rest_velocity: f64,
    pub max_events: u32,
    pub iterations: u32,
}

/// State carried from step to step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PodiumState {
    pub y: S,
    pub mode: Mode,
    pub peak: f64,
    pub peak_time: f64,
    pub impacts: u32,
    pub overturned: Option<f64>,
}

/// The ground acceleration `[ü_gx, ü_gy]` linear over a piece of length `h`.
pub(crate) struct Ground {
    pub l: [f64; 2],
    pub r: [f64; 2],
    pub h: f64,
}

impl Ground {
    fn at(&self, tau: f64) -> [f64; 2] {
        let f = tau / self.h;
        [
            self.l[0] + (self.r[0] - self.l[0]) * f,
            self.l[1] + (self.r[1] - self.l[1]) * f,
        ]
    }
}

impl Consts {
    fn band_rate(&self, w_th: f64, phi: f64, ag: [f64; 2]) -> f64 {
        if w_th == 0.0 {
            return 0.0;
        }
        let w = w_th.signum() * w_th.abs().max(self.omega_floor);
        phi_rate_asymptotic(&self.p, w, phi, ag)
    }

    fn rhs(&self, mode: Mode, y: &S, ag: [f64; 2]) -> S {
        match mode {
            Mode::Rest => [0.0; 4],
            Mode::Near => {
                let w_phi = self.band_rate(y[1], y[2], ag);
                let yy = [y[0], y[1], y[2], w_phi];
                [y[1], theta_accel(&self.p, &yy, ag), w_phi, 0.0]
            }
            Mode::Rock => [
                y[1],
                theta_accel(&self.p, y, ag),
                y[3],
                phi_accel(&self.p, y, ag),
            ],
        }
    }

    /// Classical RK4 from `(tau, y)` over `hh`.
    fn rk4(&self, mode: Mode, g: &Ground, y: &S, tau: f64, hh: f64) -> S {
        let half = 0.5 * hh;
        let am = g.at(tau + half);
        let add = |a: &S, k: &S, c: f64| -> S { std::array::from_fn(|i| a[i] + c * k[i]) };
        let k1 = self.rhs(mode, y, g.at(tau));
        let k2 = self.rhs(mode, &add(y, &k1, half), am);
        let k3 = self.rhs(mode, &add(y, &k2, half), am);
        let k4 = self.rhs(mode, &add(y, &k3, hh), g.at(tau + hh));
        std::array::from_fn(|i| y[i] + hh / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    /// The piece from `(tau, y)`: the rest of the step `rest`, halved while one RK4 step
    /// and two half steps differ in θ by more than `PIECE_TOL` (near θ = 0 the wobbling
    /// equation Eq. 4.40 is stiff: its φ'' coefficient vanishes like θ²). Returns the
    /// piece's length and its end state (of the single step, which the event location
    /// re-integrates consistently).
    fn piece(&self, mode: Mode, g: &Ground, y: &S, tau: f64, rest: f64) -> (f64, S) {
        let mut hh = rest;
        loop {
            let y1 = self.rk4(mode, g, y, tau, hh);
            if mode == Mode::Rest || hh <= rest / 4096.0 {
                return (hh, y1);
            }
            let ym = self.rk4(mode, g, y, tau, 0.5 * hh);
            let y2 = self.rk4(mode, g, &ym, tau + 0.5 * hh, 0.5 * hh);
            let err = (y1[0] - y2[0]).abs() + hh * (y1[1] - y2[1]).abs();
            if err.is_finite() && err <= PIECE_TOL * (self.band + y[0].abs()) {
                return (hh, y1);
            }
            hh *= 0.5;
        }
    }
}

impl PodiumState {
    pub fn at_rest() -> Self {
        Self {
            y: [0.0; 4],
            mode: Mode::Rest,
            peak: 0.0,
            peak_time: 0.0,
            impacts: 0,
            overturned: None,
        }
    }

    fn uplift(&mut self, ag: [f64; 2]) {
        self.y = [0.0, 0.0, (-ag[1]).atan2(-ag[0]), 0.0];
        self.mode = Mode::Near;
    }

    fn peak_at(&mut self, th: f64, t: f64) {
        if th > self.peak {
            self.peak = th;
            self.peak_time = t;
        }
    }

    /// One RK4 step of the ground piece `g` from time `t0`, with its events.
    pub fn substep(&mut self, c: &Consts, g: &Ground, t0: f64) {
        if self.overturned.is_some() {
            return;
        }
        let h = g.h;
        let mut tau = 0.0;
        let mut events = 0;
        for _ in 0..MAX_PIECES {
            if events >= c.max_events {
                break;
            }
            if self.mode == Mode::Rest {
                let excess = |s: f64| {
                    let a = g.at(tau + s);
                    c.threshold - a[0].hypot(a[1])
                };
                if excess(0.0) < 0.0 {
                    self.uplift(g.at(tau));
                } else if excess(h - tau) < 0.0 {
                    tau += illinois(excess, 0.0, h - tau, c.iterations);
                    self.uplift(g.at(tau));
                } else {
                    return;
                }
            }
            if h - tau <= 0.0 {
                return;
            }
            let (mode, y0) = (self.mode, self.y);
            let (hh, y1) = c.piece(mode, g, &y0, tau, h - tau);
            // the event functions of the mode, positive before their crossing
            let levels: [(f64, bool); 2] = match mode {
                Mode::Near => [(2.0 * c.band, true), (0.0, false)],
                _ => [(c.band, false), (c.overturn, true)],
            };
            let value = |k: usize, th: f64| {
                let (level, rising) = levels[k];
                if rising {
                    level - th
                } else {
                    th - level
                }
            };
            let mut first: Option<(usize, f64)> = None;
            for k in 0..2 {
                if value(k, y1[0]) > 0.0 {
                    continue;
                }
                // left end of the bracket: the start, or where θ turned back when the piece
                // starts on θ = 0 (just after an impact the start is a root too)
                let mut lo = 0.0;
                if value(k, y0[0]) <= 0.0 {
                    if !(mode == Mode::Near && k == 1 && y0[1] > 0.0 && y1[1] < 0.0) {
                        continue;
                    }
                    lo = hh * (y0[1] / (y0[1] - y1[1]));
                    if c.rk4(mode, g, &y0, tau, lo)[0] <= 0.0 {
                        // a bounce too small to resolve: chattering, rest
                        self.y = [0.0, 0.0, y0[2], 0.0];
                        self.mode = Mode::Rest;
                        return;
                    }
                }
                let s = illinois(
                    |s| value(k, c.rk4(mode, g, &y0, tau, s)[0]),
                    lo,
                    hh,
                    c.iterations,
                );
                if first.is_none_or(|(_, f)| s < f) {
                    first = Some((k, s));
                }
            }
            let (s, end) = match first {
                Some((_, s)) => (s, c.rk4(mode, g, &y0, tau, s)),
                None => (hh, y1),
            };
            // the turning point of θ inside the piece carries the peak
            if y0[1] > 0.0 && end[1] < 0.0 {
                let sm = s * (y0[1] / (y0[1] - end[1]));
                let ym = c.rk4(mode, g, &y0, tau, sm);
                self.peak_at(ym[0], t0 + tau + sm);
            }
            self.peak_at(end[0], t0 + tau + s);
            self.y = end;
            tau += s;
            let Some((k, _)) = first else {
                if tau >= h {
                    return;
                }
                continue;
            };
            events += 1;
            let ag = g.at(tau);
            match (mode, k) {
                (Mode::Near, 0) => {
                    self.y[3] = c.band_rate(end[1], end[2], ag);
                    self.mode = Mode::Rock;
                }
                (Mode::Rock, 0) => self.mode = Mode::Near,
                (Mode::Rock, _) => {
                    self.overturned = Some(t0 + tau);
                    return;
                }
                _ => {
                    // impact at θ = 0 (Eq. 4.42): the podium tilts the other way
                    self.impacts += 1;
                    let w2 = -c.ratio * end[1];
                    let phi = end[2] + std::f64::consts::PI;
                    if w2.abs() < c.rest_velocity {
                        self.y = [0.0, 0.0, phi, 0.0];
                        self.mode = Mode::Rest;
                    } else {
                        self.y = [0.0, w2, phi, 0.0];
                    }
                }
            }
        }
        // chattering (too many events in one step) puts the podium to rest
        self.y = [0.0, 0.0, self.y[2], 0.0];
        self.mode = Mode::Rest;
    }
}
