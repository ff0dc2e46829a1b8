//! A validated batch of rigid blocks and their ground motions, in structure-of-arrays form.

use crate::block::BlockSpec;
use crate::error::EnsembleError;
use crate::motions::MotionSet;
use crate::options::{EnsembleOptions, Overturn};
use seisfe_rocking::rigid::physics::uplift_acceleration;
use std::f64::consts::FRAC_PI_2;

/// N rigid rocking blocks (Eq. 4.3) under M ground motions, checked and laid out as
/// structure-of-arrays, ready for any [`crate::EnsembleBackend`].
///
/// # The fixed-step scheme (identical on every backend)
///
/// Per motion step `[k dt, (k+1) dt]` the ground acceleration is linear between the
/// samples; each of the `substeps` RK4 steps of size `h` does, from its start:
///
/// * **at rest**: the block uplifts where `|ü_g|` first exceeds `g tan α` (Eq. 4.4), found
///   exactly on the linear acceleration, on the pivot `s = -sgn ü_g`; RK4 continues from
///   there to the end of the step;
/// * **rocking**: one RK4 step of Eq. 4.3. If `s θ` ends at or beyond the overturning
///   angle, the crossing is located and the block is overturned there (stopped). If θ
///   changed sign, or turned back (θ' = 0 inside the step) beyond 0 (a grazing double
///   impact), the crossing θ = 0 is located by Newton iterations
///   `τ ← τ - θ(τ) / θ'(τ)` on re-integration from the step start (linear first guess);
///   there the impact law `θ' ← r θ'` (Eq. 4.10) applies and the pivot switches, or the
///   block comes to rest if `|r θ'| < rest_velocity`; the rest of the step is integrated
///   the same way. The `max_events_per_step`-th impact within one step (chattering) puts
///   the block to rest until the next step.
/// * **peak**: where θ' changes sign inside a piece, θ is re-integrated to the linear
///   estimate of the θ' = 0 instant, so the peak |θ| carries RK4 accuracy.
#[derive(Debug, Clone)]
pub struct Ensemble {
    pub(crate) motions: MotionSet,
    pub(crate) options: EnsembleOptions,
    pub(crate) n_steps: usize,
    pub(crate) p: Vec<f64>,
    pub(crate) alpha: Vec<f64>,
    pub(crate) restitution: Vec<f64>,
    pub(crate) uplift: Vec<f64>,
    pub(crate) overturn_angle: Vec<f64>,
    pub(crate) theta0: Vec<f64>,
    pub(crate) omega0: Vec<f64>,
    pub(crate) motion: Vec<usize>,
    pub(crate) history_slot: Vec<Option<usize>>,
}

fn bad(system: usize, name: &'static str, value: f64, reason: &'static str) -> EnsembleError {
    EnsembleError::BadParameter {
        system,
        name,
        value,
        reason,
    }
}

/// The checks every ensemble makes before its systems: at least one system and one motion,
/// valid options, and no histories where the model keeps none (`histories` is then the
/// reason given).
pub(crate) fn check_batch(
    systems: usize,
    motions: &MotionSet,
    options: &EnsembleOptions,
    histories: Result<(), &'static str>,
) -> Result<(), EnsembleError> {
    if systems == 0 {
        return Err(EnsembleError::NoSystems);
    }
    if motions.is_empty() {
        return Err(EnsembleError::NoMotions);
    }
    check_options(options)?;
    match (histories, &options.history) {
        (Err(reason), Some(_)) => Err(EnsembleError::BadOption {
            name: "history",
            value: 1.0,
            reason,
        }),
        _ => Ok(()),
    }
}

pub(crate) fn check_options(o: &EnsembleOptions) -> Result<(), EnsembleError> {
    let opt = |name, value: f64, reason| EnsembleError::BadOption {
        name,
        value,
        reason,
    };
    if let Some(t) = o.t_end {
        if !(t > 0.0 && t.is_finite()) {
            return Err(opt("t_end", t, "must be positive and finite"));
        }
    }
    if o.substeps == 0 {
        return Err(opt("substeps", 0.0, "must be at least 1"));
    }
    if !(o.g > 0.0 && o.g.is_finite()) {
        return Err(opt("g", o.g, "must be positive and finite"));
    }
    if !(o.rest_velocity >= 0.0 && o.rest_velocity.is_finite()) {
        return Err(opt(
            "rest_velocity",
            o.rest_velocity,
            "must be non-negative and finite",
        ));
    }
    if o.max_events_per_step == 0 {
        return Err(opt("max_events_per_step", 0.0, "must be at least 1"));
    }
    if let Overturn::Angle(a) = o.overturn {
        if !(a > 0.0 && a.is_finite()) {
            return Err(opt("overturn angle", a, "must be positive and finite"));
        }
    }
    if let Some(h) = &o.history {
        if h.every == 0 {
            return Err(opt("history.every", 0.0, "must be at least 1"));
        }
    }
    Ok(())
}

/// Motion steps of a run, `ceil(t_end / dt)` with `t_end` the option or the duration of
/// the longest motion; an error when that is no step at all.
pub(crate) fn step_count(
    motions: &MotionSet,
    options: &EnsembleOptions,
) -> Result<usize, EnsembleError> {
    let t_end = options.t_end.unwrap_or_else(|| motions.duration());
    let n = (t_end / motions.dt() * (1.0 - 1e-12)).ceil() as usize;
    if n == 0 {
        return Err(EnsembleError::BadOption {
            name: "t_end",
            value: t_end,
            reason: "must span at least one motion step",
        });
    }
    Ok(n)
}

/// An error when system `system` names a `motion` that `motions` does not hold.
pub(crate) fn check_motion(
    system: usize,
    motion: usize,
    motions: &MotionSet,
) -> Result<(), EnsembleError> {
    if motion >= motions.len() {
        return Err(EnsembleError::MotionIndex {
            system,
            motion,
            count: motions.len(),
        });
    }
    Ok(())
}

impl Ensemble {
    /// Checks every block and option and lays the ensemble out.
    ///
    /// Errors: no blocks ([`EnsembleError::NoSystems`]), no motions, a motion index out of
    /// range, a non-finite or out-of-range parameter (`p > 0`, `0 < α < π/2`,
    /// `0 <= r <= 1`, finite initial state, `|θ0|` below the overturning angle), a bad
    /// option, a history for a system that does not exist.
    pub fn new(
        blocks: &[BlockSpec],
        motions: MotionSet,
        options: EnsembleOptions,
    ) -> Result<Self, EnsembleError> {
        check_batch(blocks.len(), &motions, &options, Ok(()))?;
        let n = blocks.len();
        let mut e = Ensemble {
            n_steps: 0,
            p: Vec::with_capacity(n),
            alpha: Vec::with_capacity(n),
            restitution: Vec::with_capacity(n),
            uplift: Vec::with_capacity(n),
            overturn_angle: Vec::with_capacity(n),
            theta0: Vec::with_capacity(n),
            omega0: Vec::with_capacity(n),
            motion: Vec::with_capacity(n),
            history_slot: vec![None; n],
            motions,
            options,
        };
        for (i, b) in blocks.iter().enumerate() {
            if !(b.p > 0.0 && b.p.is_finite()) {
                return Err(bad(i, "p", b.p, "must be positive and finite"));
            }
            if !(b.alpha > 0.0 && b.alpha < FRAC_PI_2) {
                return Err(bad(i, "alpha", b.alpha, "must lie in (0, pi/2)"));
            }
            if !(0.0..=1.0).contains(&b.restitution) {
                return Err(bad(i, "restitution", b.restitution, "must lie in [0, 1]"));
            }
            if !b.theta0.is_finite() {
                return Err(bad(i, "theta0", b.theta0, "must be finite"));
            }
            if !b.omega0.is_finite() {
                return Err(bad(i, "omega0", b.omega0, "must be finite"));
            }
            check_motion(i, b.motion, &e.motions)?;
            let overturn = match e.options.overturn {
                Overturn::CriticalAngle => b.alpha,
                Overturn::Angle(a) => a,
            };
            if b.theta0.abs() >= overturn {
                return Err(bad(
                    i,
                    "theta0",
                    b.theta0,
                    "must be smaller in magnitude than the overturning angle",
                ));
            }
            e.p.push(b.p);
            e.alpha.push(b.alpha);
            e.restitution.push(b.restitution);
            e.uplift.push(uplift_acceleration(b.alpha, e.options.g));
            e.overturn_angle.push(overturn);
            e.theta0.push(b.theta0);
            e.omega0.push(b.omega0);
            e.motion.push(b.motion);
        }
        if let Some(h) = &e.options.history {
            for (slot, &s) in h.systems.iter().enumerate() {
                match e.history_slot.get_mut(s) {
                    Some(entry) => *entry = Some(slot),
                    None => {
                        return Err(EnsembleError::HistorySystem {
                            system: s,
                            count: n,
                        })
                    }
                }
            }
        }
        e.n_steps = step_count(&e.motions, &e.options)?;
        Ok(e)
    }

    /// Number of systems N.
    pub fn len(&self) -> usize {
        self.p.len()
    }

    /// Always false: an ensemble has at least one system.
    pub fn is_empty(&self) -> bool {
        self.p.is_empty()
    }

    /// The motion set.
    pub fn motions(&self) -> &MotionSet {
        &self.motions
    }

    /// The options.
    pub fn options(&self) -> &EnsembleOptions {
        &self.options
    }

    /// Number of motion steps integrated, `ceil(t_end / dt)`.
    pub fn n_steps(&self) -> usize {
        self.n_steps
    }

    /// RK4 step size `h = dt / substeps`.
    pub fn step(&self) -> f64 {
        self.motions.dt() / f64::from(self.options.substeps)
    }

    /// Slenderness α of system `i`.
    pub fn alpha(&self, i: usize) -> f64 {
        self.alpha[i]
    }

    /// Number of history samples per recorded system, `n_steps / every + 1`.
    pub fn history_len(&self) -> usize {
        self.options
            .history
            .as_ref()
            .map_or(0, |h| self.n_steps / h.every + 1)
    }
}
