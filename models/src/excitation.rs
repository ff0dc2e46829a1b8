//! Ground motions as kernel time series and load patterns.

use seisfe_kernel::{LoadPattern, ModelError, PathSeries};
use seisfe_motions::GroundMotion;

/// The record's acceleration in m/s^2 times `scale`, as an OpenSees `Path` series
/// (linear interpolation, zero from the last sample on: OpenSees `PathSeries` semantics).
pub fn ground_acceleration_series(
    motion: &GroundMotion,
    scale: f64,
) -> Result<PathSeries, ModelError> {
    PathSeries::new(motion.dt(), motion.accelerations_si(), scale)
}

/// `pattern UniformExcitation tag dir -accel (record * scale)`; `dir` 0-based.
pub fn uniform_excitation(
    tag: u32,
    dir: usize,
    motion: &GroundMotion,
    scale: f64,
) -> Result<LoadPattern, ModelError> {
    Ok(LoadPattern::UniformExcitation {
        tag,
        dir,
        accel: Box::new(ground_acceleration_series(motion, scale)?),
    })
}
