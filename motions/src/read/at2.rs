//! PEER `.AT2` files: NGA-West2, PEER-2000 / NGA-West1 and the fixed-width Peknold file.

use super::header::{parse_header, At2Header};
use super::text::Text;
use super::RecordFormat;
use crate::error::MotionError;
use crate::motion::GroundMotion;
use std::path::Path;

/// Reads a PEER `.AT2` acceleration file.
///
/// The header is the lines up to and including the first that mentions `NPTS` (searched in
/// the first 10 lines), in any of the forms found in PEER files:
/// - NGA-West2 `NPTS=   7875, DT=   .0050 SEC,`
/// - PEER-2000 `NPTS=  7802, DT= .00500 SEC` or `NPTS=  12000, dt=  .00500`
/// - NGA-West1 `4000    0.0100    NPTS, DT`
///
/// The units come from the header line with `UNITS` (`IN UNITS OF G`, `The units are (g)`).
/// Data are free-format numbers, unless the header names a Fortran `nFw.d` format (the
/// Peknold `elCentro.AT2`, `8F10.5`), in which case they are read in fixed columns of width
/// `w`, so numbers that touch are still separated. LF and CRLF line endings both work.
/// The number of values must equal NPTS; event, station and component come from the
/// station line (line 2).
///
/// ```no_run
/// let gm = seisfe_motions::read::read_peer_at2("RSN180_IMPVALL.H_H-E05140.AT2")?;
/// assert_eq!(gm.npts(), 7875);
/// # Ok::<(), seisfe_motions::MotionError>(())
/// ```
pub fn read_peer_at2(path: impl AsRef<Path>) -> Result<GroundMotion, MotionError> {
    let text = Text::load(path.as_ref())?;
    match parse_header(&text)? {
        Some(header) => read_body(&text, header),
        None => Err(text.error(
            0,
            "a PEER AT2 header with NPTS and DT in its first 10 lines",
            text.lines.first().map_or("", String::as_str),
        )),
    }
}

/// Reads the data lines after the header.
pub(crate) fn read_body(text: &Text, header: At2Header) -> Result<GroundMotion, MotionError> {
    // every value takes at least one character: the file bounds the count, whatever NPTS says
    let body = &text.lines[(header.size_line + 1).min(text.lines.len())..];
    let chars: usize = body.iter().map(String::len).sum();
    let mut values = Vec::with_capacity(header.npts.min(chars));
    let factor = header.units.to_si_factor();
    for index in header.size_line + 1..text.lines.len() {
        let before = values.len();
        match header.format {
            RecordFormat::FixedWidthAt2 { width } => {
                text.fixed_format(index, width, &mut values)?
            }
            _ => text.free_format(index, &mut values)?,
        }
        text.finite_scaled(index, &values[before..], factor)?;
    }
    if values.len() != header.npts {
        return Err(MotionError::CountMismatch {
            path: text.path.clone(),
            line: header.size_line + 1,
            header: header.npts,
            found: values.len(),
        });
    }
    Ok(GroundMotion::new(header.dt, values, header.units)?.with_metadata(header.metadata))
}
