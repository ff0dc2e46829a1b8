//! Rotation of two horizontal components to another pair of axes: fault-normal (FN) and
//! fault-parallel (FP) components from the as-recorded ones, and the fault strikes of the
//! records that Section 5.4 of the dissertation uses ([`STRIKES`]).
//!
//! Azimuths are in degrees clockwise from north, as the PEER headers give a component
//! (`"262"`, `"N"`, `"E"`, `"W"`). A horizontal component of azimuth `φ` measures the ground
//! acceleration along the unit vector `(east, north) = (sin φ, cos φ)`; with two orthogonal
//! components the acceleration along azimuth `ψ` is
//! `a_ψ = a₁ cos(φ₁ - ψ) + a₂ cos(φ₂ - ψ)`, which for `φ₂ = φ₁ + 90°` is the issue's
//! `a₁ cos θ + a₂ sin θ` with `θ = ψ - φ₁`. The fault-normal azimuth is `strike + 90°` and
//! the fault-parallel one the strike (the NGA-West2 convention, Ancheta et al. 2014).

use crate::error::{finite, MotionError};
use crate::motion::{GroundMotion, Metadata};

/// Two horizontal components of one recording and their azimuths (degrees from north).
#[derive(Clone, Debug, PartialEq)]
pub struct HorizontalPair {
    first: GroundMotion,
    first_azimuth: f64,
    second: GroundMotion,
    second_azimuth: f64,
}

/// The azimuth (degrees clockwise from north, in `[0, 360)`) of a component as a PEER
/// header names it: a number (`"262"`, `"0"`, `"090"`) or a compass letter (`N`, `E`, `S`,
/// `W`); `None` for anything else (e.g. `"UP"`).
pub fn component_azimuth(component: &str) -> Option<f64> {
    let c = component.trim();
    let az = match c.to_ascii_uppercase().as_str() {
        "N" => 0.0,
        "E" => 90.0,
        "S" => 180.0,
        "W" => 270.0,
        other => other.parse::<f64>().ok().filter(|a| a.is_finite())?,
    };
    Some(az.rem_euclid(360.0))
}

/// Whether two azimuths are orthogonal (to 1e-6 degrees).
fn orthogonal(a: f64, b: f64) -> bool {
    let d = (a - b).rem_euclid(180.0);
    (d - 90.0).abs() < 1e-6
}

impl HorizontalPair {
    /// Two orthogonal components of the same record: equal time step and units; when their
    /// lengths differ (PEER files of one station may differ by a few samples) both are cut
    /// to the shorter.
    pub fn new(
        first: GroundMotion,
        first_azimuth: f64,
        second: GroundMotion,
        second_azimuth: f64,
    ) -> Result<Self, MotionError> {
        const OBJ: &str = "HorizontalPair";
        finite(OBJ, "first azimuth", first_azimuth)?;
        finite(OBJ, "second azimuth", second_azimuth)?;
        if !orthogonal(first_azimuth, second_azimuth) {
            return Err(MotionError::invalid(
                OBJ,
                "second azimuth",
                second_azimuth,
                "must be orthogonal to the first azimuth",
            ));
        }
        if (first.dt() - second.dt()).abs() > 1e-9 * first.dt() {
            return Err(MotionError::invalid(
                OBJ,
                "second component dt",
                second.dt(),
                "must equal the first component's dt",
            ));
        }
        let second = second.in_units(first.units());
        let n = first.npts().min(second.npts());
        let cut = |g: GroundMotion| -> Result<GroundMotion, MotionError> {
            if g.npts() == n {
                return Ok(g);
            }
            let meta = g.metadata().clone();
            Ok(
                GroundMotion::new(g.dt(), g.accelerations()[..n].to_vec(), g.units())?
                    .with_metadata(meta),
            )
        };
        Ok(Self {
            first: cut(first)?,
            first_azimuth,
            second: cut(second)?,
            second_azimuth,
        })
    }

    /// The pair read from the components' headers: each azimuth from
    /// [`Metadata::component`] through [`component_azimuth`].
    pub fn from_headers(first: GroundMotion, second: GroundMotion) -> Result<Self, MotionError> {
        let az = |g: &GroundMotion, which: &'static str| {
            g.metadata()
                .component
                .as_deref()
                .and_then(component_azimuth)
                .ok_or(MotionError::invalid(
                    "HorizontalPair",
                    which,
                    f64::NAN,
                    "the header names no azimuth (a number or N/E/S/W)",
                ))
        };
        let (a1, a2) = (az(&first, "first azimuth")?, az(&second, "second azimuth")?);
        Self::new(first, a1, second, a2)
    }

    /// The components and their azimuths.
    pub fn components(&self) -> [(&GroundMotion, f64); 2] {
        [
            (&self.first, self.first_azimuth),
            (&self.second, self.second_azimuth),
        ]
    }

    /// The acceleration along azimuth `psi` (degrees): `a₁ cos(φ₁ - ψ) + a₂ cos(φ₂ - ψ)`,
    /// in the first component's units, its metadata with the component renamed to `psi`.
    pub fn along(&self, psi: f64) -> Result<GroundMotion, MotionError> {
        finite("HorizontalPair::along", "azimuth", psi)?;
        let c1 = (self.first_azimuth - psi).to_radians().cos();
        let c2 = (self.second_azimuth - psi).to_radians().cos();
        let accel = self
            .first
            .accelerations()
            .iter()
            .zip(self.second.accelerations())
            .map(|(a1, a2)| c1 * a1 + c2 * a2)
            .collect();
        let meta = Metadata {
            component: Some(format!("{}", psi.rem_euclid(360.0))),
            header: Vec::new(),
            ..self.first.metadata().clone()
        };
        Ok(GroundMotion::new(self.first.dt(), accel, self.first.units())?.with_metadata(meta))
    }

    /// Fault-normal (azimuth `strike + 90°`) and fault-parallel (azimuth `strike`)
    /// components for a fault of strike `strike` (degrees).
    pub fn fault_normal_parallel(
        &self,
        strike: f64,
    ) -> Result<(GroundMotion, GroundMotion), MotionError> {
        Ok((self.along(strike + 90.0)?, self.along(strike)?))
    }
}

/// The strike of an earthquake's fault and where it comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaultStrike {
    /// The earthquake as the PEER NGA-West2 headers name it (e.g. `"Northridge-01"`).
    pub event: &'static str,
    /// Strike (degrees clockwise from north).
    pub strike: f64,
    /// Where the value comes from.
    pub source: &'static str,
}

/// The fault strikes of the earthquakes of the records of Table 5.5 and of the Newhall
/// record (Section 5.4), one per earthquake as the NGA-West2 earthquake source table
/// (Ancheta et al. 2014, PEER report 2013/03) gives it, each with the source model it goes
/// back to. The values are quoted, not read from a copy of the flatfile (none is at hand):
/// Northridge, Chi-Chi and Imperial Valley are those of the cited finite-fault models; the
/// Kocaeli and Spitak values should be checked against the flatfile. The fault-normal PGAs
/// they give are compared with Table 5.5's printed PGAs by the `table5.6` entry.
pub const STRIKES: &[FaultStrike] = &[
    FaultStrike {
        event: "Northridge-01",
        strike: 122.0,
        source: "Wald, Heaton & Hudnut (1996), BSSA 86(1B): fault N122E, dip 40",
    },
    FaultStrike {
        event: "Chi-Chi Taiwan",
        strike: 5.0,
        source: "SRCMOD finite-fault model s1999CHICHIjohn (Johnson et al.): strike 5",
    },
    FaultStrike {
        event: "Imperial Valley-06",
        strike: 323.0,
        source: "Hartzell & Heaton (1983), BSSA 73(6): Imperial fault, strike N37W",
    },
    FaultStrike {
        event: "Kocaeli Turkey",
        strike: 272.0,
        source: "NGA-West2 source table as quoted (E-W right-lateral rupture; cf. Delouis et al. 2002, BSSA 92(1)); unverified",
    },
    FaultStrike {
        event: "Spitak Armenia",
        strike: 290.0,
        source: "NGA-West2 source table as quoted (WNW-striking reverse-oblique fault); unverified",
    },
    FaultStrike {
        event: "Cape Mendocino",
        strike: 350.0,
        source: "Oppenheimer et al. (1993), Science 261: thrust striking N10W",
    },
];

/// The strike of `event` from [`STRIKES`]: the event's name as a PEER header gives it
/// (`"Chi-Chi Taiwan"`, `"Northridge-01"`), compared on letters and digits only, ignoring
/// case (so `"Chi-Chi, Taiwan"` finds it too).
pub fn strike_of(event: &str) -> Option<&'static FaultStrike> {
    let key = |s: &str| -> String {
        s.chars()
            .filter(char::is_ascii_alphanumeric)
            .map(|c| c.to_ascii_lowercase())
            .collect()
    };
    let wanted = key(event);
    STRIKES.iter().find(|s| key(s.event) == wanted)
}
