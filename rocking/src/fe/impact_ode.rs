//! The impact rocking column of [`super::ImpactRockingColumn`] solved as an ODE, the check of
//! its FE model (Fig. 4.36: "the modified zero-length impact rocking model is also ...
//! solved by ODE solver as a comparison").

use super::error::FeError;
use super::impact::ImpactRockingColumn;
use crate::ode::{integrate, Direction, EventAction, EventSystem, OdeOptions};
use crate::RockingError;
use seisfe_elements::{ImpactPhase, ImpactRockingParams};
use seisfe_motions::Excitation;

const MODEL: &str = "ImpactRockingOde";

/// The single-DOF equation of the FE model of [`ImpactRockingColumn`] with a rigid column:
/// `I_o θ̈ = -M_s(θ) - M_i(θ) + m_r g h sin θ + m_r h ü_g cos θ` (counter-clockwise `θ`),
/// `I_o = m_r (b² + h²) + m_b b²`, `M_s = My clamp(θ / θ_y, -1, 1)` the rigid-plastic
/// spring, `M_i` the impact moment of Eq. 4.32 with its constants fixed at activation. The
/// activation (Eq. 4.34) and release (Eq. 4.35, or the turn back `θ̇ θ̇_i < 0` of
/// [`ImpactPhase::releases`]) conditions are events located on the dense output (continuous
/// in time, where the FE model checks them once per step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpactRockingOde {
    /// The impact model's parameters.
    pub params: ImpactRockingParams,
    /// Uplift moment `My`.
    pub my: f64,
    /// Rotation at which the spring reaches `My`.
    pub theta_y: f64,
}

/// Response of [`ImpactRockingOde::solve`], sampled at the output interval (reference
/// convention: `θ > 0` when the top moves towards `+x`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ImpactOdeResponse {
    /// Time.
    pub t: Vec<f64>,
    /// Rotation.
    pub theta: Vec<f64>,
    /// Angular velocity.
    pub omega: Vec<f64>,
    /// Times at which an impact force was activated.
    pub activations: Vec<f64>,
}

struct System<'a> {
    ode: &'a ImpactRockingOde,
    ag: &'a dyn Excitation,
    impact: Option<ImpactPhase>,
    activations: Vec<f64>,
}

impl EventSystem<2> for System<'_> {
    fn rhs(&self, t: f64, y: &[f64; 2]) -> [f64; 2] {
        let p = &self.ode.params;
        let th = y[0];
        let ms = self.ode.my * (th / self.ode.theta_y).clamp(-1.0, 1.0);
        let mi = self.impact.map_or(0.0, |i| i.moment(th).0);
        let m = -ms - mi + p.m_r * p.g * p.h * th.sin() + p.m_r * p.h * self.ag.accel(t) * th.cos();
        [y[1], m / p.pivot_inertia()]
    }
    fn n_events(&self) -> usize {
        2
    }
    /// Event 0: activation `|θ| - θ_i` falling, or release `|θ| - 1.1 θ_i` rising; event 1
    /// (active only): the turn back `θ̇ θ̇_i` falling through 0.
    fn event(&self, k: usize, _t: f64, y: &[f64; 2]) -> f64 {
        match (&self.impact, k) {
            (Some(i), 0) => y[0].abs() - 1.1 * i.theta_i,
            (Some(i), _) => y[1] * i.sign,
            (None, 0) => self
                .ode
                .params
                .phase_at(y[0], y[1])
                .map_or(1.0, |i| y[0].abs() - i.theta_i),
            (None, _) => 1.0,
        }
    }
    fn direction(&self, k: usize) -> Direction {
        match (self.impact, k) {
            (Some(_), 0) => Direction::Rising,
            _ => Direction::Falling,
        }
    }
    fn on_event(&mut self, _k: usize, t: f64, y: &mut [f64; 2]) -> EventAction {
        self.impact = match self.impact {
            Some(_) => None,
            None => {
                let phase = self.ode.params.phase_at(y[0], y[1]);
                if phase.is_some() {
                    self.activations.push(t);
                }
                phase
            }
        };
        EventAction::Restart
    }
}

impl ImpactRockingOde {
    /// The ODE of `column` (its parameters, `My` and `θ_y`).
    pub fn from_column(column: &ImpactRockingColumn) -> Self {
        Self {
            params: column.params,
            my: column.yield_moment(),
            theta_y: column.theta_y,
        }
    }

    /// Solves from rest to `t_end` under `ag` (model units), output every `output_dt`, with
    /// the integrator landing on `breakpoints` (e.g. the end of a pulse); `rtol` 1e-9.
    pub fn solve(
        &self,
        ag: &dyn Excitation,
        t_end: f64,
        output_dt: f64,
        breakpoints: &[f64],
    ) -> Result<ImpactOdeResponse, FeError> {
        let opts = OdeOptions {
            rtol: 1e-9,
            atol: 1e-12,
            max_step: 1e-3,
            output_dt: Some(output_dt),
            breakpoints: breakpoints.to_vec(),
            ..OdeOptions::default()
        };
        let mut sys = System {
            ode: self,
            ag,
            impact: None,
            activations: Vec::new(),
        };
        let tr = integrate(&mut sys, 0.0, [0.0, 0.0], t_end, &opts).map_err(|source| {
            RockingError::Ode {
                model: MODEL,
                source,
            }
        })?;
        Ok(ImpactOdeResponse {
            t: tr.t,
            theta: tr.y.iter().map(|y| -y[0]).collect(),
            omega: tr.y.iter().map(|y| -y[1]).collect(),
            activations: sys.activations,
        })
    }
}
