//! Event-driven solution of the deformable rocking column-foundation: full contact
//! (Eq. 4.17), uplift (Eq. 4.19), rocking (Eq. 4.15-4.16), impacts (Eq. 4.21-4.27).

use super::column::FlexibleColumn;
use super::impact::{impact, impact_by, ImpactLaw, ImpactMechanism, ImpactOutcome};
use super::physics::{contact_accel, rocking_accel, uplift_margin};
use crate::error::RockingError;
use crate::ode::{integrate, Direction, EventAction, EventSystem};
use crate::options::{Overturn, RockingOptions};
use crate::rigid::Uplift;
use seisfe_motions::Excitation;
use std::collections::VecDeque;

const MODEL: &str = "FlexibleColumn";

/// One impact of the column-foundation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FlexibleImpact {
    /// Time (s).
    pub t: f64,
    /// Pivot side before.
    pub side_before: f64,
    /// What the impact law gave.
    pub outcome: ImpactOutcome,
}

/// History and events of a column-foundation run. States are `[θ, θ', u, u']`.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct FlexibleResponse {
    /// Sample times.
    pub t: Vec<f64>,
    /// States at the sample times.
    pub y: Vec<[f64; 4]>,
    /// Impacts.
    pub impacts: Vec<FlexibleImpact>,
    /// Uplifts from full contact.
    pub uplifts: Vec<Uplift>,
    /// Time of overturning.
    pub overturned: Option<f64>,
    /// Slenderness atan(b/H), normalising θ.
    pub alpha: f64,
}

impl FlexibleResponse {
    /// `max |θ| / α` over the samples.
    pub fn peak_over_alpha(&self) -> f64 {
        self.y.iter().map(|y| y[0].abs()).fold(0.0, f64::max) / self.alpha
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Contact,
    Rock(f64),
}

struct System<'a> {
    col: &'a FlexibleColumn,
    law: ImpactLaw,
    ag: &'a dyn Excitation,
    opts: &'a RockingOptions,
    mode: Mode,
    impacts: Vec<FlexibleImpact>,
    uplifts: Vec<Uplift>,
    recent: VecDeque<f64>,
    overturned: Option<f64>,
}

impl System<'_> {
    fn uplift(&mut self, t: f64, s: f64, y: &mut [f64; 4]) {
        self.uplifts.push(Uplift { t, side: s });
        self.mode = Mode::Rock(s);
        y[0] = 0.0;
        y[1] = 0.0;
    }

    /// Full contact from `t`; uplift at once where the condition already holds (the
    /// column's post-impact velocity can satisfy Eq. 4.19 immediately).
    fn enter_contact(&mut self, t: f64, y: &mut [f64; 4]) {
        self.mode = Mode::Contact;
        y[0] = 0.0;
        y[1] = 0.0;
        let up = uplift_margin(self.col, 1.0, y[2], y[3]);
        let down = uplift_margin(self.col, -1.0, y[2], y[3]);
        if up > 0.0 && up >= down {
            self.uplift(t, 1.0, y);
        } else if down > 0.0 {
            self.uplift(t, -1.0, y);
        }
    }
}

impl EventSystem<4> for System<'_> {
    fn rhs(&self, t: f64, y: &[f64; 4]) -> [f64; 4] {
        let ag = self.ag.accel(t);
        match self.mode {
            Mode::Contact => [0.0, 0.0, y[3], contact_accel(self.col, y[2], y[3], ag)],
            Mode::Rock(s) => {
                let [a_th, a_u] = rocking_accel(self.col, s, y, ag);
                [y[1], a_th, y[3], a_u]
            }
        }
    }

    fn n_events(&self) -> usize {
        2
    }

    fn event(&self, k: usize, _t: f64, y: &[f64; 4]) -> f64 {
        match self.mode {
            Mode::Contact => {
                let s = if k == 0 { 1.0 } else { -1.0 };
                uplift_margin(self.col, s, y[2], y[3])
            }
            Mode::Rock(_) if k == 0 => y[0],
            Mode::Rock(s) => {
                let lim = match self.opts.overturn {
                    Overturn::CriticalAngle => self.col.alpha(),
                    Overturn::Angle(a) => a,
                };
                s * y[0] - lim
            }
        }
    }

    fn direction(&self, k: usize) -> Direction {
        match self.mode {
            Mode::Rock(s) if k == 0 && s > 0.0 => Direction::Falling,
            _ => Direction::Rising,
        }
    }

    fn on_event(&mut self, k: usize, t: f64, y: &mut [f64; 4]) -> EventAction {
        match self.mode {
            Mode::Contact => self.uplift(t, if k == 0 { 1.0 } else { -1.0 }, y),
            Mode::Rock(_) if k == 1 => {
                self.overturned = Some(t);
                return EventAction::Stop;
            }
            Mode::Rock(s) => {
                self.recent.push_back(t);
                while self
                    .recent
                    .front()
                    .is_some_and(|&t0| t - t0 > self.opts.chatter_window)
                {
                    self.recent.pop_front();
                }
                let chatter = self.recent.len() >= self.opts.chatter_count.max(1);
                let mut out = impact_by(self.col, self.law, s, y[1], y[2], y[3]);
                if out.rocking_side.is_some()
                    && (chatter || out.theta_dot.abs() < self.opts.rest_velocity)
                {
                    out = impact(self.col, ImpactMechanism::FullContact, s, y[1], y[2], y[3]);
                }
                self.impacts.push(FlexibleImpact {
                    t,
                    side_before: s,
                    outcome: out,
                });
                y[0] = 0.0;
                y[1] = out.theta_dot;
                y[3] = out.u_dot;
                match out.rocking_side {
                    Some(s2) => self.mode = Mode::Rock(s2),
                    None => {
                        self.recent.clear();
                        self.enter_contact(t, y);
                    }
                }
            }
        }
        EventAction::Restart
    }
}

/// Solve the column-foundation from rest (θ = u = 0) under `ag` (m/s²) to `opts.t_end`
/// with the given impact mechanism. `opts.rest_velocity` and the chattering guard turn an
/// impact that would continue rocking into full contact.
pub fn rock_flexible(
    col: &FlexibleColumn,
    mechanism: ImpactMechanism,
    ag: &dyn Excitation,
    opts: &RockingOptions,
) -> Result<FlexibleResponse, RockingError> {
    rock_flexible_by(col, ImpactLaw::Mechanism(mechanism), ag, opts)
}

/// [`rock_flexible`] with any [`ImpactLaw`], e.g. [`ImpactLaw::VerticalEnergyLost`].
pub fn rock_flexible_by(
    col: &FlexibleColumn,
    law: ImpactLaw,
    ag: &dyn Excitation,
    opts: &RockingOptions,
) -> Result<FlexibleResponse, RockingError> {
    solve(col, law, ag, opts, Mode::Contact, [0.0; 4])
}

/// Free rocking released from rest at the rotation `theta0` (`!= 0`, `|theta0| < α`; the
/// footing lifted on one side, the column undeformed: `θ = θ0`, `θ' = u = u' = 0`), under
/// `ag` (zero for free vibration), with the given impact law.
pub fn rock_flexible_from(
    col: &FlexibleColumn,
    law: ImpactLaw,
    ag: &dyn Excitation,
    theta0: f64,
    opts: &RockingOptions,
) -> Result<FlexibleResponse, RockingError> {
    if !(theta0 != 0.0 && theta0.abs() < col.alpha()) {
        return Err(RockingError::BadParameter {
            model: MODEL,
            name: "theta0",
            value: theta0,
            reason: "must be nonzero and below the slenderness alpha",
        });
    }
    solve(
        col,
        law,
        ag,
        opts,
        Mode::Rock(theta0.signum()),
        [theta0, 0.0, 0.0, 0.0],
    )
}

fn solve(
    col: &FlexibleColumn,
    law: ImpactLaw,
    ag: &dyn Excitation,
    opts: &RockingOptions,
    mode: Mode,
    y0: [f64; 4],
) -> Result<FlexibleResponse, RockingError> {
    let ode = opts.ode(MODEL)?;
    let mut sys = System {
        col,
        law,
        ag,
        opts,
        mode,
        impacts: Vec::new(),
        uplifts: Vec::new(),
        recent: VecDeque::new(),
        overturned: None,
    };
    let tr = integrate(&mut sys, 0.0, y0, opts.t_end.max(0.0), &ode).map_err(|source| {
        RockingError::Ode {
            model: MODEL,
            source,
        }
    })?;
    Ok(FlexibleResponse {
        t: tr.t,
        y: tr.y,
        impacts: sys.impacts,
        uplifts: sys.uplifts,
        overturned: sys.overturned,
        alpha: col.alpha(),
    })
}
