//! Header-less column files (OpenSees `.g3`/`.txt` path files).

use super::text::Text;
use super::RecordFormat;
use crate::error::{positive, MotionError};
use crate::motion::{GroundMotion, Metadata};
use crate::units::Units;
use std::path::Path;

/// Reads a header-less file of numbers with time step `dt`, in `units`.
///
/// All numbers are read in order, row by row (whitespace or commas separate them; blank lines
/// are skipped), exactly as OpenSees `timeSeries Path -dt dt -filePath file` reads a file.
/// A token that is not a number is an error naming the file and line; so is NaN or inf.
///
/// ```no_run
/// use seisfe_motions::{read::read_columns, Units};
/// let gm = read_columns("RSN1543_CHICHI_TCU118-E.AT2.g3", 0.005, Units::G)?;
/// println!("{} samples", gm.npts());
/// # Ok::<(), seisfe_motions::MotionError>(())
/// ```
pub fn read_columns(
    path: impl AsRef<Path>,
    dt: f64,
    units: Units,
) -> Result<GroundMotion, MotionError> {
    positive("read_columns", "dt", dt)?;
    let text = Text::load(path.as_ref())?;
    let mut values = Vec::new();
    for index in 0..text.lines.len() {
        let before = values.len();
        text.free_format(index, &mut values)?;
        text.finite_scaled(index, &values[before..], units.to_si_factor())?;
    }
    if values.is_empty() {
        return Err(text.error(0, "at least one number", ""));
    }
    let metadata = Metadata {
        source: Some(text.path.clone()),
        format: Some(RecordFormat::Columns),
        ..Metadata::default()
    };
    Ok(GroundMotion::new(dt, values, units)?.with_metadata(metadata))
}
