//! The records of Section 5.4: the fault-normal Newhall record (Northridge 1994) and the 14
//! broad-band soil motions of Table 5.5 (Baker et al. 2011, set #2), as they are in the data
//! directory, with the printed rows of Table 5.6.
//!
//! Fault-normal components are rotated from the two as-recorded components
//! ([`seisfe_motions::rotation`]) with the strike of [`seisfe_motions::rotation::STRIKES`]
//! and the azimuths of the AT2 headers. Where the data directory holds one component only,
//! that component is used as it is (its angle to the fault normal is reported); where it holds
//! none of the record (or another earthquake's), the record is listed without files.

use crate::Error;
use seisfe_motions::data::data_path;
use seisfe_motions::rotation::{component_azimuth, strike_of, HorizontalPair};
use seisfe_motions::{read_record, read_record_with, ColumnSpec, GroundMotion, Units};

/// One row of Table 5.5 and what the data directory holds of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Table55Record {
    /// Row number.
    pub no: usize,
    /// Earthquake and year as printed.
    pub earthquake: &'static str,
    /// Station as printed.
    pub station: &'static str,
    /// Printed peak acceleration (g).
    pub pga: f64,
    /// Files under `ground_motions/`: two orthogonal components, one, or none.
    pub files: &'static [&'static str],
    /// Event name for the strike ([`strike_of`]).
    pub event: &'static str,
    /// Why the record is missing or what stands in for it.
    pub note: &'static str,
}

/// Table 5.5 against the data directory (MANIFEST.csv of `ground_motions/`).
pub fn table_5_5() -> [Table55Record; 14] {
    const fn row(
        no: usize,
        earthquake: &'static str,
        station: &'static str,
        pga: f64,
        files: &'static [&'static str],
        event: &'static str,
        note: &'static str,
    ) -> Table55Record {
        Table55Record {
            no,
            earthquake,
            station,
            pga,
            files,
            event,
            note,
        }
    }
    [
        row(1, "Mammoth Lakes, 1980", "Long Valley Dam", 0.24, &[], "Mammoth Lakes-01",
            "missing: the data directory holds RSN250, Long Valley Dam under Mammoth Lakes-06 (M 5.94, PGA 0.95 g), not the M 6.06 Mammoth Lakes-01 record of the table"),
        row(2, "Chi-Chi, Taiwan, 1999", "CHY036", 0.32,
            &["RSN1203_CHICHI_CHY036-N.AT2", "RSN1203_CHICHI_CHY036-E.AT2"], "Chi-Chi Taiwan", ""),
        row(3, "Cape Mendocino, 1992", "Rio Dell Overpass - FF", 0.42, &["RIO270.AT2"], "Cape Mendocino",
            "one component (270, PEER-2000 processing) only: used as it is, its axis 10 degrees from the fault normal's (80-260)"),
        row(4, "Imperial Valley-06, 1979", "Delta", 0.24,
            &["RSN169_IMPVALL.H_H-DLT262.AT2", "RSN169_IMPVALL.H_H-DLT352.AT2"], "Imperial Valley-06", ""),
        row(5, "Kocaeli, Turkey, 1999", "Yarimca", 0.28,
            &["RSN1176_KOCAELI_YPT060.AT2", "RSN1176_KOCAELI_YPT150.AT2"], "Kocaeli Turkey", ""),
        row(6, "Imperial Valley-06, 1979", "Calipatria Fire Station", 0.13,
            &["RSN163_IMPVALL.H_H-CAL225.AT2", "RSN163_IMPVALL.H_H-CAL315.AT2"], "Imperial Valley-06", ""),
        row(7, "Chi-Chi, Taiwan, 1999", "CHY034", 0.29,
            &["RSN1201_CHICHI_CHY034-N.AT2", "RSN1201_CHICHI_CHY034-W.AT2"], "Chi-Chi Taiwan", ""),
        row(8, "Chi-Chi, Taiwan, 1999", "NST", 0.37, &["NST-N.AT2"], "Chi-Chi Taiwan",
            "one component (N, PEER-2000 processing) only: used as it is, its axis 85 degrees from the fault normal's (nearly the fault-parallel component)"),
        row(9, "Kocaeli, Turkey, 1999", "Duzce", 0.28,
            &["RSN1158_KOCAELI_DZC180.AT2", "RSN1158_KOCAELI_DZC270.AT2"], "Kocaeli Turkey", ""),
        row(10, "Spitak, Armenia, 1988", "Gukasian", 0.22,
            &["RSN730_SPITAK_GUK000.AT2", "RSN730_SPITAK_GUK090.AT2"], "Spitak Armenia", ""),
        row(11, "Loma Prieta, 1989", "Gilroy Array #4", 0.36, &[], "Loma Prieta",
            "missing: no component of the record in the data directory (PEER NGA-West2 RSN767)"),
        row(12, "Chi-Chi, Taiwan, 1999", "TCU060", 0.21,
            &["RSN1499_CHICHI_TCU060-N.AT2", "RSN1499_CHICHI_TCU060-E.AT2"], "Chi-Chi Taiwan", ""),
        row(13, "Victoria, Mexico, 1980", "Chihuahua", 0.11, &[], "Victoria Mexico",
            "missing: no component of the record in the data directory (PEER NGA-West2 RSN265)"),
        row(14, "Chi-Chi, Taiwan, 1999", "TCU118", 0.11, &["RSN1543_CHICHI_TCU118-E.AT2.g3"], "Chi-Chi Taiwan",
            "one component (E, an OpenSees .g3 conversion, dt 0.005 s from MANIFEST.csv) only: used as it is, its axis 5 degrees from the fault normal's (95)"),
    ]
}

/// Table 5.6 as printed: `(θ/α %, drift, wall base moment, column base shear, top floor
/// acceleration)` ratios rocking / fixed base, rows 1-14.
pub const TABLE_5_6: [[f64; 5]; 14] = [
    [0.5, 1.02, 0.65, 0.92, 0.71],
    [11.6, 0.49, 0.31, 0.84, 0.78],
    [3.0, 0.47, 0.23, 0.81, 0.70],
    [4.5, 0.78, 0.39, 0.87, 0.76],
    [18.1, 0.38, 0.26, 0.85, 0.62],
    [0.9, 0.89, 0.84, 0.98, 0.51],
    [2.6, 0.43, 0.28, 0.82, 0.67],
    [2.0, 0.79, 0.42, 0.88, 0.83],
    [12.9, 0.58, 0.28, 0.83, 0.76],
    [1.5, 0.54, 0.31, 0.85, 0.81],
    [6.8, 0.59, 0.31, 0.83, 0.72],
    [6.9, 0.54, 0.35, 0.85, 0.67],
    [7.7, 0.86, 0.76, 0.94, 0.71],
    [9.9, 0.65, 0.62, 0.92, 0.88],
];

/// A record read from `ground_motions/` (a header-less `.g3` file with the MANIFEST's
/// `dt = 0.005` s, in g).
fn read(file: &str) -> Result<GroundMotion, Error> {
    let path = data_path(&format!("ground_motions/{file}"))?;
    Ok(if file.ends_with(".g3") {
        read_record_with(
            path,
            ColumnSpec {
                dt: 0.005,
                units: Units::G,
            },
        )?
    } else {
        read_record(path)?
    })
}

/// The input motion of a row: the fault-normal component rotated from two components, or
/// the one component there is; with the angle (degrees, 0-90) between the motion's axis and
/// the fault-normal axis. `None` for a missing record.
pub fn table_5_5_motion(rec: &Table55Record) -> Result<Option<(GroundMotion, f64)>, Error> {
    let strike = strike_of(rec.event).map(|s| s.strike);
    let missing_strike = || Error::Invalid {
        model: "Table 5.5 records",
        reason: format!("no fault strike for {}", rec.event),
    };
    match rec.files {
        [] => Ok(None),
        [one] => {
            let gm = read(one)?;
            // the header's azimuth; the header-less .g3 file is the E component (MANIFEST)
            let az = gm
                .metadata()
                .component
                .as_deref()
                .and_then(component_azimuth)
                .or_else(|| one.contains("-E.").then_some(90.0))
                .ok_or(Error::Invalid {
                    model: "Table 5.5 records",
                    reason: format!("no azimuth for {one}"),
                })?;
            let fn_az = strike.ok_or_else(missing_strike)? + 90.0;
            // the angle between the component's axis and the fault-normal axis
            let diff = (az - fn_az).rem_euclid(180.0);
            Ok(Some((gm, diff.min(180.0 - diff))))
        }
        [a, b] => {
            let pair = HorizontalPair::from_headers(read(a)?, read(b)?)?;
            let (fault_normal, _) =
                pair.fault_normal_parallel(strike.ok_or_else(missing_strike)?)?;
            Ok(Some((fault_normal, 0.0)))
        }
        _ => Err(Error::Invalid {
            model: "Table 5.5 records",
            reason: format!("row {} lists more than two files", rec.no),
        }),
    }
}

/// The fault-normal Newhall record (RSN1044, Newhall - Fire Station, Northridge-01 1994),
/// rotated from its 360 and 090 components with the Northridge strike (122 degrees).
pub fn newhall_fn() -> Result<GroundMotion, Error> {
    let pair = HorizontalPair::from_headers(
        read("RSN1044_NORTHR_NWH360.AT2")?,
        read("RSN1044_NORTHR_NWH090.AT2")?,
    )?;
    let strike = strike_of("Northridge-01").ok_or(Error::Invalid {
        model: "Newhall record",
        reason: "no strike for Northridge-01".into(),
    })?;
    Ok(pair.fault_normal_parallel(strike.strike)?.0)
}
