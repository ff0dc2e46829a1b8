//! Reading OpenSees reference results (`shared/reference/`) through the data directory.

use crate::registry::ValidationError;
use seisfe::materials::FiberSection2d;
use seisfe::models::fiber_wall::{self, Variant};
use seisfe::models::frame9::{Frame9, SUMMARY};
use seisfe::motions::data::data_path;

/// Parsed JSON of a reference file (relative to the data directory).
pub fn json(relative: &str) -> Result<serde_json::Value, ValidationError> {
    let path = data_path(relative)?;
    let text = std::fs::read_to_string(&path).map_err(|e| ValidationError::Reference {
        file: path.display().to_string(),
        message: e.to_string(),
    })?;
    serde_json::from_str(&text).map_err(|e| ValidationError::Reference {
        file: path.display().to_string(),
        message: e.to_string(),
    })
}

/// A numeric array at a JSON pointer (e.g. `/variants/a_dt1/peak_drift_cm`).
pub fn array(
    value: &serde_json::Value,
    pointer: &str,
    file: &str,
) -> Result<Vec<f64>, ValidationError> {
    value
        .pointer(pointer)
        .and_then(|v| v.as_array())
        .map(|a| a.iter().filter_map(|x| x.as_f64()).collect())
        .ok_or_else(|| ValidationError::Reference {
            file: file.to_string(),
            message: format!("no numeric array at {pointer}"),
        })
}

/// A number at a JSON pointer.
pub fn number(
    value: &serde_json::Value,
    pointer: &str,
    file: &str,
) -> Result<f64, ValidationError> {
    value
        .pointer(pointer)
        .and_then(|v| v.as_f64())
        .ok_or_else(|| ValidationError::Reference {
            file: file.to_string(),
            message: format!("no number at {pointer}"),
        })
}

/// A CSV with a header row: column names and rows of numbers.
pub fn csv(relative: &str) -> Result<(Vec<String>, Vec<Vec<f64>>), ValidationError> {
    let path = data_path(relative)?;
    let file = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| ValidationError::Reference {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let row: Result<Vec<f64>, _> = line
            .split(',')
            .map(|s| match s.trim() {
                "True" => Ok(1.0),
                "False" => Ok(0.0),
                t => t.parse::<f64>(),
            })
            .collect();
        rows.push(row.map_err(|e| ValidationError::Reference {
            file: file.clone(),
            message: format!("line {}: {e}", i + 2),
        })?);
    }
    Ok((header, rows))
}

// --- reference files as model parameters

/// The frame of `reference/frame_modal_pdelta` from its `summary.json`.
pub fn frame9() -> Result<Frame9, ValidationError> {
    Ok(Frame9::from_summary(&json(SUMMARY)?)?)
}

/// The fiber list written by the reference run (`y, z, A, matTag`).
pub const FIBERS: &str = "reference/fiber_cyclic/out/section_fibers.csv";

/// The `fiber_cyclic` wall section from the reference's exact fiber list ([`FIBERS`]).
pub fn fiber_cyclic_section() -> Result<FiberSection2d, ValidationError> {
    let (_, rows) = csv(FIBERS)?;
    let fibers = rows
        .iter()
        .map(|r| match r[..] {
            [y, z, a, tag, ..] => Ok((y, z, a, tag as u32)),
            _ => Err(ValidationError::Reference {
                file: FIBERS.into(),
                message: format!("row {r:?} has fewer than 4 columns"),
            }),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(fiber_wall::section_from_fibers(&fibers)?)
}

/// `(u_top, base_shear)` of the reference run of `variant`
/// (`reference/fiber_cyclic/out/{name}_cyclic.csv`), one row per step.
pub fn fiber_cyclic_reference(variant: Variant) -> Result<Vec<(f64, f64)>, ValidationError> {
    let file = format!("reference/fiber_cyclic/out/{}_cyclic.csv", variant.name());
    let (header, rows) = csv(&file)?;
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| ValidationError::Reference {
                file: file.clone(),
                message: format!("no column {name}"),
            })
    };
    let (cu, cv) = (col("u_top_in")?, col("base_shear_kip")?);
    Ok(rows.iter().map(|r| (r[cu], r[cv])).collect())
}
