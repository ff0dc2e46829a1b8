//! Ensembles of the 3D wobbling rocking podium of Section 4.4.3 (Eq. 4.38-4.42) under two
//! horizontal ground motions each, integrated with a fixed-step scheme (see [`scheme`] for
//! the modes and events, which are those of the rocking crate's event-driven
//! [`seisfe_rocking::podium::rock_podium`]) on the CPU (rayon across systems) or on a GPU
//! (`shaders/podium.wgsl`, one invocation per podium, the same operations; in f64 the same
//! peaks to rounding outside chattering sequences of micro-impacts).

mod scheme;

use crate::backend::Cpu;
use crate::error::EnsembleError;
use crate::motions::MotionSet;
use crate::options::{EnsembleOptions, Overturn};
use scheme::{Consts, Ground, PodiumState};
use seisfe_rocking::podium::{podium_velocity_ratio, slab_displacement, Podium};

/// A backend that integrates a [`PodiumEnsemble`]: [`Cpu`], [`crate::Wgpu`] and
/// [`crate::Backend`].
pub trait PodiumBackend {
    /// Integrates every podium with the fixed-step scheme of [`PodiumEnsemble`].
    fn run_podiums(&self, ensemble: &PodiumEnsemble) -> Result<Vec<PodiumResult>, EnsembleError>;
}

/// One podium of an ensemble: geometry and mass ratio, the band of Eq. 4.41 as a fraction
/// of α, the indices of its x and y ground motions (`None`: no motion in y) and a factor on
/// both. Starts at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PodiumSpec {
    /// The podium (b, h, γ, g).
    pub podium: Podium,
    /// Band of the asymptotic law Eq. 4.41, as a fraction of α (in (0, 1); e.g. 1e-3).
    pub band_fraction: f64,
    /// Motion in x.
    pub x: usize,
    /// Motion in y, if any.
    pub y: Option<usize>,
    /// Factor on both ground motions (finite), so that scaled copies of a record share
    /// its samples.
    pub scale: f64,
}

/// A validated batch of podiums and their motions.
#[derive(Debug, Clone)]
pub struct PodiumEnsemble {
    specs: Vec<PodiumSpec>,
    motions: MotionSet,
    options: EnsembleOptions,
    n_steps: usize,
}

/// Per-podium outcome of a [`PodiumEnsemble`] run.
#[derive(Debug, Clone, PartialEq)]
pub struct PodiumResult {
    /// Peak tilt θ (rad), up to overturning.
    pub peak_tilt: f64,
    /// Time of the peak tilt (s).
    pub peak_time: f64,
    /// Peak slab displacement relative to the ground (m), `2 [b (1 - cos θ) + h sin θ]`
    /// at the peak tilt ([`slab_displacement`]).
    pub peak_displacement: f64,
    /// Number of impacts.
    pub impacts: u32,
    /// Time of overturning.
    pub overturned: Option<f64>,
}

fn bad(system: usize, name: &'static str, value: f64, reason: &'static str) -> EnsembleError {
    EnsembleError::BadParameter {
        system,
        name,
        value,
        reason,
    }
}

impl PodiumEnsemble {
    /// Checks every podium (b, h, g positive and finite, γ non-negative and finite, band
    /// fraction in (0, 1), motion indices in range) and the options used here (`t_end`,
    /// `substeps`, `rest_velocity`, `max_events_per_step`, `newton_iterations` as the
    /// iterations that locate an event, `overturn`; histories are not supported).
    pub fn new(
        specs: &[PodiumSpec],
        motions: MotionSet,
        options: EnsembleOptions,
    ) -> Result<Self, EnsembleError> {
        crate::ensemble::check_batch(
            specs.len(),
            &motions,
            &options,
            Err("podium ensembles keep no histories"),
        )?;
        for (i, s) in specs.iter().enumerate() {
            let p = &s.podium;
            for (name, v) in [("b", p.b), ("h", p.h), ("g", p.g)] {
                if !(v > 0.0 && v.is_finite()) {
                    return Err(bad(i, name, v, "must be positive and finite"));
                }
            }
            if !(p.gamma >= 0.0 && p.gamma.is_finite()) {
                return Err(bad(i, "gamma", p.gamma, "must be non-negative and finite"));
            }
            if !s.scale.is_finite() {
                return Err(bad(i, "scale", s.scale, "must be finite"));
            }
            if !(s.band_fraction > 0.0 && s.band_fraction < 1.0) {
                return Err(bad(
                    i,
                    "band_fraction",
                    s.band_fraction,
                    "must lie in (0, 1)",
                ));
            }
            for m in std::iter::once(s.x).chain(s.y) {
                crate::ensemble::check_motion(i, m, &motions)?;
            }
        }
        let n_steps = crate::ensemble::step_count(&motions, &options)?;
        Ok(Self {
            specs: specs.to_vec(),
            motions,
            options,
            n_steps,
        })
    }

    /// Number of podiums.
    pub fn len(&self) -> usize {
        self.specs.len()
    }

    /// Always false: an ensemble has at least one podium.
    pub fn is_empty(&self) -> bool {
        self.specs.is_empty()
    }

    pub(crate) fn consts(&self, s: &PodiumSpec) -> Consts {
        let p = s.podium;
        let band = s.band_fraction * p.alpha();
        Consts {
            p,
            band,
            omega_floor: band * p.p_hat_sq().sqrt(),
            ratio: podium_velocity_ratio(p.alpha()),
            threshold: p.g * p.alpha().tan(),
            overturn: match self.options.overturn {
                Overturn::CriticalAngle => p.alpha(),
                Overturn::Angle(a) => a,
            },
            rest_velocity: self.options.rest_velocity,
            max_events: self.options.max_events_per_step,
            iterations: self.options.newton_iterations.max(8),
        }
    }

    fn run_one(&self, s: &PodiumSpec, stop: impl Fn() -> bool) -> PodiumResult {
        let c = self.consts(s);
        let xs = self.motions.samples(s.x).unwrap_or(&[]);
        let ys = s.y.and_then(|m| self.motions.samples(m)).unwrap_or(&[]);
        let dt = self.motions.dt();
        let n = self.options.substeps;
        let h = dt / f64::from(n);
        let mut st = PodiumState::at_rest();
        for k in 0..self.n_steps {
            let scaled = |(a, b): (f64, f64)| (s.scale * a, s.scale * b);
            let (x0, x1) = scaled(MotionSet::step_bounds(xs, k));
            let (y0, y1) = scaled(MotionSet::step_bounds(ys, k));
            for j in 0..n {
                let fl = f64::from(j) / f64::from(n);
                let fr = f64::from(j + 1) / f64::from(n);
                let g = Ground {
                    l: [x0 + (x1 - x0) * fl, y0 + (y1 - y0) * fl],
                    r: [x0 + (x1 - x0) * fr, y0 + (y1 - y0) * fr],
                    h,
                };
                st.substep(&c, &g, k as f64 * dt + f64::from(j) * h);
            }
            if st.overturned.is_some() || stop() {
                break;
            }
        }
        PodiumResult {
            peak_tilt: st.peak,
            peak_time: st.peak_time,
            peak_displacement: slab_displacement(&s.podium, st.peak),
            impacts: st.impacts,
            overturned: st.overturned,
        }
    }

    /// The podiums.
    pub fn specs(&self) -> &[PodiumSpec] {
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

    /// Integrates every podium on `backend` ([`Cpu`]: rayon across podiums; [`crate::Wgpu`]:
    /// `shaders/podium.wgsl`, the same scheme); results in the order of the specs. Honours
    /// the backend's [`crate::Control`] (progress per podium, cancellation:
    /// [`EnsembleError::Cancelled`]).
    pub fn run(&self, backend: &dyn PodiumBackend) -> Result<Vec<PodiumResult>, EnsembleError> {
        backend.run_podiums(self)
    }
}

impl PodiumBackend for Cpu {
    fn run_podiums(&self, e: &PodiumEnsemble) -> Result<Vec<PodiumResult>, EnsembleError> {
        self.par_systems(e.len(), |i, stop| e.run_one(&e.specs[i], stop))
    }
}
