//! [`GroundMotion`]: a uniformly sampled ground-acceleration record.

use crate::error::{finite, finite_samples, positive, MotionError};
use crate::excitation::Excitation;
use crate::read::RecordFormat;
use crate::units::Units;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// What is known about where a record comes from (all optional: generated motions have none).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Metadata {
    /// Earthquake (e.g. `"Imperial Valley-06"`).
    pub event: Option<String>,
    /// Date (and time) as written in the file (e.g. `"10/15/1979"`).
    pub date: Option<String>,
    /// Recording station (e.g. `"El Centro Array #5"`).
    pub station: Option<String>,
    /// Component / azimuth as written in the file (e.g. `"140"`, `"N"`).
    pub component: Option<String>,
    /// File the record was read from.
    pub source: Option<PathBuf>,
    /// Format the file was read as.
    pub format: Option<RecordFormat>,
    /// The header lines verbatim (without line terminators).
    pub header: Vec<String>,
}

/// A ground-acceleration record sampled at a constant time step.
///
/// Sample `i` is at time `i * dt` (the first sample at t = 0, as OpenSees `timeSeries Path -dt`
/// places it). Between samples the acceleration is linear ([`GroundMotion::accel_at`]).
///
/// ```
/// use seisfe_motions::{GroundMotion, Units, G};
/// let gm = GroundMotion::new(0.01, vec![0.0, 0.1, -0.2, 0.0], Units::G)?;
/// assert_eq!(gm.npts(), 4);
/// assert!((gm.accel_at(0.015) - (-0.05)).abs() < 1e-12);
/// assert!((gm.to_si().accelerations()[1] - 0.1 * G).abs() < 1e-12);
/// # Ok::<(), seisfe_motions::MotionError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawGroundMotion")]
pub struct GroundMotion {
    dt: f64,
    accel: Vec<f64>,
    units: Units,
    metadata: Metadata,
}

/// Deserialized form, validated by [`GroundMotion::new`] before it becomes a record.
#[derive(Deserialize)]
struct RawGroundMotion {
    dt: f64,
    accel: Vec<f64>,
    units: Units,
    metadata: Metadata,
}

impl TryFrom<RawGroundMotion> for GroundMotion {
    type Error = MotionError;
    fn try_from(raw: RawGroundMotion) -> Result<Self, MotionError> {
        Ok(GroundMotion::new(raw.dt, raw.accel, raw.units)?.with_metadata(raw.metadata))
    }
}

impl GroundMotion {
    /// A record with time step `dt` (> 0) and samples `accel` (non-empty, all finite, also
    /// once converted to m/s²) in `units`.
    pub fn new(dt: f64, accel: Vec<f64>, units: Units) -> Result<Self, MotionError> {
        positive("GroundMotion", "dt", dt)?;
        if accel.is_empty() {
            return Err(MotionError::invalid(
                "GroundMotion",
                "number of samples",
                0.0,
                "must be at least 1",
            ));
        }
        finite_samples("GroundMotion", &accel)?;
        let factor = units.to_si_factor();
        if let Some(i) = accel.iter().position(|a| !(a * factor).is_finite()) {
            return Err(MotionError::invalid(
                "GroundMotion",
                format!("acceleration sample {i}"),
                accel[i],
                "is not finite in m/s^2",
            ));
        }
        Ok(GroundMotion {
            dt,
            accel,
            units,
            metadata: Metadata::default(),
        })
    }

    /// Samples an excitation (in m/s², the [`Excitation`] convention) at `t = i dt`,
    /// `i = 0 .. npts`.
    ///
    /// ```
    /// use seisfe_motions::{GroundMotion, pulses::TypeA};
    /// let pulse = TypeA::new(4.0, 1.0)?;
    /// let gm = GroundMotion::from_excitation(&pulse, 0.01, 201)?;
    /// assert!((gm.pga() - 4.0).abs() < 1e-3);
    /// # Ok::<(), seisfe_motions::MotionError>(())
    /// ```
    pub fn from_excitation(
        excitation: &dyn Excitation,
        dt: f64,
        npts: usize,
    ) -> Result<Self, MotionError> {
        positive("GroundMotion", "dt", dt)?;
        let accel = (0..npts).map(|i| excitation.accel(i as f64 * dt)).collect();
        GroundMotion::new(dt, accel, Units::MetersPerSecondSquared)
    }

    /// The same record with `metadata` attached.
    pub fn with_metadata(mut self, metadata: Metadata) -> Self {
        self.metadata = metadata;
        self
    }

    /// Time step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The samples, in [`GroundMotion::units`].
    pub fn accelerations(&self) -> &[f64] {
        &self.accel
    }

    /// Unit of the samples.
    pub fn units(&self) -> Units {
        self.units
    }

    /// Where the record comes from.
    pub fn metadata(&self) -> &Metadata {
        &self.metadata
    }

    /// Number of samples.
    pub fn npts(&self) -> usize {
        self.accel.len()
    }

    /// Time of sample `i`, `i * dt` (s).
    pub fn time(&self, i: usize) -> f64 {
        i as f64 * self.dt
    }

    /// Duration `npts * dt` (s), as PEER and OpenSees `PathSeries::getDuration` define it.
    ///
    /// Note that [`GroundMotion::accel_at`] is already zero from `(npts - 1) dt` on.
    pub fn duration(&self) -> f64 {
        self.accel.len() as f64 * self.dt
    }

    /// Peak ground acceleration max |a_i|, in [`GroundMotion::units`].
    pub fn pga(&self) -> f64 {
        self.accel.iter().fold(0.0, |m, a| a.abs().max(m))
    }

    /// Acceleration at time `t` with the semantics of OpenSees `PathSeries::getFactor`
    /// (`-dt`, no `-useLast`), in [`GroundMotion::units`]: zero for `t < 0`, linear
    /// interpolation between samples `i = floor(t/dt)` and `i + 1`, and **zero once
    /// `i + 1 >= npts`**, i.e. for `t >= (npts - 1) dt` (no extrapolation).
    pub fn accel_at(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let x = t / self.dt;
        let i = x.floor();
        if i + 1.0 >= self.accel.len() as f64 {
            return 0.0;
        }
        let i = i as usize;
        let (a0, a1) = (self.accel[i], self.accel[i + 1]);
        a0 + (a1 - a0) * (x - i as f64)
    }

    /// The record multiplied by `factor` (finite), same units.
    pub fn scaled(&self, factor: f64) -> Result<Self, MotionError> {
        finite("GroundMotion::scaled", "factor", factor)?;
        let mut out = self.clone();
        out.accel.iter_mut().for_each(|a| *a *= factor);
        Ok(out)
    }

    /// The record converted to `units`.
    pub fn in_units(&self, units: Units) -> Self {
        let f = self.units.factor_to(units);
        let mut out = self.clone();
        if f != 1.0 {
            out.accel.iter_mut().for_each(|a| *a *= f);
        }
        out.units = units;
        out
    }

    /// The record in m/s² (records in g use [`crate::G`] = 9.81).
    pub fn to_si(&self) -> Self {
        self.in_units(Units::MetersPerSecondSquared)
    }

    /// The samples converted to m/s² (a copy).
    pub fn accelerations_si(&self) -> Vec<f64> {
        let f = self.units.to_si_factor();
        self.accel.iter().map(|a| a * f).collect()
    }

    /// The record resampled at a new time step by linear interpolation of the samples.
    ///
    /// The new samples are at `k dt_new` for all `k` with `k dt_new <= (npts - 1) dt` (to
    /// 1e-9 dt), so the record keeps its first and (when on the grid) last sample; the
    /// interpolant is the same piecewise-linear function [`GroundMotion::accel_at`] uses.
    ///
    /// ```
    /// use seisfe_motions::{GroundMotion, Units};
    /// let gm = GroundMotion::new(0.02, vec![0.0, 1.0, 0.0], Units::G)?;
    /// let fine = gm.resample(0.01)?;
    /// assert_eq!(fine.accelerations(), &[0.0, 0.5, 1.0, 0.5, 0.0]);
    /// # Ok::<(), seisfe_motions::MotionError>(())
    /// ```
    pub fn resample(&self, dt_new: f64) -> Result<Self, MotionError> {
        positive("GroundMotion::resample", "dt_new", dt_new)?;
        let n = self.accel.len();
        let last = (n - 1) as f64;
        let ratio = self.dt / dt_new;
        let n_new = (last * ratio * (1.0 + 1e-9)).floor() as usize + 1;
        let accel = (0..n_new)
            .map(|k| {
                let x = (k as f64 / ratio).min(last);
                let i = (x.floor() as usize).min(n.saturating_sub(2));
                match self.accel.get(i + 1) {
                    Some(&a1) => self.accel[i] + (a1 - self.accel[i]) * (x - i as f64),
                    None => self.accel[i],
                }
            })
            .collect();
        Ok(GroundMotion {
            dt: dt_new,
            accel,
            units: self.units,
            metadata: self.metadata.clone(),
        })
    }
}

/// A record is an [`Excitation`] in **m/s²**: [`GroundMotion::accel_at`] times the unit factor.
impl Excitation for GroundMotion {
    fn accel(&self, t: f64) -> f64 {
        self.accel_at(t) * self.units.to_si_factor()
    }
}
