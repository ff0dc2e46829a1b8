//! Ensembles of the deformable rocking column-foundation of Section 4.2.2 (Eq. 4.11-4.27)
//! with either impact mechanism (full contact, Eq. 4.21-4.25, or check uplift, Eq. 4.26-4.27):
//! N systems under M ground motions, each
//! with its own parameters, initial state, motion and scale, integrated with one
//! fixed-step scheme ([`scheme`], events located inside the step) on the CPU (rayon
//! across systems) or on a GPU (`shaders/column.wgsl`, one invocation per system).

mod cpu;
mod result;
pub(crate) mod scheme;
mod spec;

pub use result::ColumnResult;
pub use spec::ColumnSpec;

use crate::error::EnsembleError;
use crate::motions::MotionSet;
use crate::options::{EnsembleOptions, Overturn};
use scheme::{ColumnState, Consts};

/// A backend that integrates a [`ColumnEnsemble`]: [`crate::Cpu`], [`crate::Wgpu`] and
/// [`crate::Backend`].
pub trait ColumnBackend {
    /// Integrates every system of the ensemble with the scheme of [`ColumnEnsemble`].
    fn run_columns(&self, ensemble: &ColumnEnsemble) -> Result<ColumnResult, EnsembleError>;
}

/// A validated batch of deformable column-foundations and their motions.
///
/// # The fixed-step scheme (identical on every backend)
///
/// Per motion step `[k dt, (k+1) dt]` the ground acceleration (times the system's scale)
/// is linear between the samples; each of the `substeps` classical RK4 steps integrates
/// full contact (Eq. 4.17) or rocking (Eq. 4.15-4.16) and locates inside the step, by
/// Illinois iterations (at least 12, `newton_iterations` if more) on re-integration from
/// the piece's start, the uplift (Eq. 4.19 turning positive), the impact (θ = 0; full
/// contact after it with Eq. 4.22, or Eq. 4.25 where Eq. 4.22 would create energy, and
/// immediate uplift where Eq. 4.19 then holds; with the check-uplift mechanism, rocking on
/// the new pivot by Eq. 4.26 / 4.27 where Eq. 4.19 holds there) and overturning (`s θ` at the overturning
/// angle, default `atan(b/H)`; the run of that system stops). The peaks of |θ| and |u|
/// are taken at the ends of every piece and at the re-integrated instants where θ' or u'
/// changes sign. `max_events_per_step` events in one RK4 step suppress further uplift
/// for its rest (chattering guard) and make a check-uplift impact one of full contact, as
/// does a rebound slower than `rest_velocity`. Option `g` is not used (each column carries
/// its own g).
#[derive(Debug, Clone)]
pub struct ColumnEnsemble {
    specs: Vec<ColumnSpec>,
    motions: MotionSet,
    options: EnsembleOptions,
    n_steps: usize,
}

fn bad(system: usize, name: &'static str, value: f64, reason: &'static str) -> EnsembleError {
    EnsembleError::BadParameter {
        system,
        name,
        value,
        reason,
    }
}

fn check_spec(i: usize, s: &ColumnSpec, options: &EnsembleOptions) -> Result<(), EnsembleError> {
    let c = &s.column;
    for (name, v) in [
        ("m", c.m),
        ("H", c.height),
        ("b", c.b),
        ("wn", c.wn),
        ("g", c.g),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(bad(i, name, v, "must be positive and finite"));
        }
    }
    for (name, v) in [("m_b", c.m_b), ("I_bc", c.i_bc), ("xi", c.xi)] {
        if !(v >= 0.0 && v.is_finite()) {
            return Err(bad(i, name, v, "must be non-negative and finite"));
        }
    }
    for (name, v) in ["theta0", "omega0", "u0", "udot0"]
        .into_iter()
        .zip(s.initial)
    {
        if !v.is_finite() {
            return Err(bad(i, name, v, "must be finite"));
        }
    }
    if !s.scale.is_finite() {
        return Err(bad(i, "scale", s.scale, "must be finite"));
    }
    if s.initial[0].abs() >= overturn_angle(c, options.overturn) {
        return Err(bad(
            i,
            "theta0",
            s.initial[0],
            "must be smaller in magnitude than the overturning angle",
        ));
    }
    Ok(())
}

fn overturn_angle(c: &seisfe_rocking::flexible::FlexibleColumn, rule: Overturn) -> f64 {
    match rule {
        Overturn::CriticalAngle => c.alpha(),
        Overturn::Angle(a) => a,
    }
}

impl ColumnEnsemble {
    /// Checks every system and option and lays the ensemble out.
    ///
    /// Errors: no systems ([`EnsembleError::NoSystems`]), no motions, a motion index out
    /// of range, a parameter out of range or not finite (`m, H, b, w_n, g > 0`;
    /// `m_b, I_bc, ξ >= 0`; finite initial state and scale; `|θ0|` below the overturning
    /// angle), a bad option, or histories (not kept for columns).
    pub fn new(
        specs: &[ColumnSpec],
        motions: MotionSet,
        options: EnsembleOptions,
    ) -> Result<Self, EnsembleError> {
        crate::ensemble::check_batch(
            specs.len(),
            &motions,
            &options,
            Err("column-foundation ensembles keep no histories"),
        )?;
        for (i, s) in specs.iter().enumerate() {
            check_spec(i, s, &options)?;
            crate::ensemble::check_motion(i, s.motion, &motions)?;
        }
        let n_steps = crate::ensemble::step_count(&motions, &options)?;
        Ok(Self {
            specs: specs.to_vec(),
            motions,
            options,
            n_steps,
        })
    }

    /// Number of systems N.
    pub fn len(&self) -> usize {
        self.specs.len()
    }

    /// Always false: an ensemble has at least one system.
    pub fn is_empty(&self) -> bool {
        self.specs.is_empty()
    }

    /// The systems.
    pub fn specs(&self) -> &[ColumnSpec] {
        &self.specs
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

    /// Integrates every system on `backend`.
    pub fn run(&self, backend: &dyn ColumnBackend) -> Result<ColumnResult, EnsembleError> {
        backend.run_columns(self)
    }

    /// Illinois iterations per event (at least 12).
    pub(crate) fn iterations(&self) -> u32 {
        self.options.newton_iterations.max(12)
    }

    pub(crate) fn consts(&self, i: usize) -> Consts {
        let s = &self.specs[i];
        Consts {
            col: s.column,
            overturn: overturn_angle(&s.column, self.options.overturn),
            max_events: self.options.max_events_per_step,
            iterations: self.iterations(),
            mechanism: s.mechanism,
            rest_velocity: self.options.rest_velocity,
        }
    }

    /// Runs system `i` through motion steps `0..n_steps`, stopping early when `stop()`
    /// says so (checked once per motion step).
    pub(crate) fn run_one(&self, i: usize, stop: impl Fn() -> bool) -> ColumnState {
        let s = &self.specs[i];
        let k = self.consts(i);
        let samples = self.motions.samples(s.motion).unwrap_or(&[]);
        let dt = self.motions.dt();
        let n = self.options.substeps;
        let h = self.step();
        let mut st = ColumnState::initial(&s.column, s.initial);
        for step in 0..self.n_steps {
            if st.overturned || stop() {
                break;
            }
            let (a0, a1) = MotionSet::step_bounds(samples, step);
            let (a0, a1) = (s.scale * a0, s.scale * a1);
            for j in 0..n {
                let fl = f64::from(j) / f64::from(n);
                let fr = f64::from(j + 1) / f64::from(n);
                let t0 = step as f64 * dt + f64::from(j) * h;
                st.substep(&k, t0, a0 + (a1 - a0) * fl, a0 + (a1 - a0) * fr, h);
                if st.overturned {
                    break;
                }
            }
        }
        st
    }

    /// The result from the final states, in system order.
    pub(crate) fn result(
        &self,
        states: &[ColumnState],
        backend: String,
        precision: crate::Precision,
    ) -> ColumnResult {
        let f = |g: fn(&ColumnState) -> f64| states.iter().map(g).collect();
        ColumnResult {
            peak_theta: f(|s| s.peak_theta),
            peak_theta_time: f(|s| s.peak_theta_time),
            peak_drift: f(|s| s.peak_drift),
            peak_drift_time: f(|s| s.peak_drift_time),
            overturned: states.iter().map(|s| s.overturned).collect(),
            overturn_time: f(|s| s.overturn_time),
            impacts: states.iter().map(|s| s.impacts).collect(),
            final_state: states.iter().map(|s| s.y).collect(),
            final_in_contact: states.iter().map(|s| s.side == 0.0).collect(),
            alpha: self.specs.iter().map(|s| s.column.alpha()).collect(),
            height: self.specs.iter().map(|s| s.column.height).collect(),
            backend,
            precision,
        }
    }
}
