//! The performance index `J*` of Eq. 3.12, which weighs the two conflicting demands of an
//! isolated bridge, bearing displacement and deck acceleration, against an uncontrolled
//! reference:
//!
//! ```text
//! J* = 1/(2N) sum_i |du_i| / du_0  +  |a_m| / (2 a_0)
//! ```
//!
//! `du_i` is the peak displacement of bearing `i` (`N` bearings), `a_m` the peak total
//! acceleration of the deck at the bridge center, `du_0` the mean of the uncontrolled
//! bearing demands and `a_0` the uncontrolled acceleration demand, so `J* = 1` for the
//! uncontrolled case.

use crate::error::ControlError;

const OBJECT: &str = "performance index J*";

/// Peak demands of one run: one displacement per bearing and the deck acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct Demands {
    /// Peak displacement `|du_i|` of every bearing (length `N`).
    pub bearings: Vec<f64>,
    /// Peak total deck acceleration `|a_m|` at the bridge center.
    pub deck_accel: f64,
}

/// `J*` of Eq. 3.12 with the reference demands of the uncontrolled case.
#[derive(Clone, Debug, PartialEq)]
pub struct PerformanceIndex {
    n: usize,
    bearing_ref: f64,
    accel_ref: f64,
}

fn check(d: &Demands) -> Result<(), ControlError> {
    if d.bearings.is_empty() {
        return Err(ControlError::InvalidParameter {
            object: OBJECT,
            name: "number of bearings N",
            value: 0.0,
            reason: "needs at least one bearing demand",
        });
    }
    for (i, &u) in d.bearings.iter().enumerate() {
        if !(u.is_finite() && u >= 0.0) {
            return Err(ControlError::NonFinite {
                object: OBJECT,
                what: "bearing demand (must be finite and >= 0)",
                row: i,
                col: 0,
            });
        }
    }
    if !(d.deck_accel.is_finite() && d.deck_accel >= 0.0) {
        return Err(ControlError::InvalidParameter {
            object: OBJECT,
            name: "deck acceleration demand",
            value: d.deck_accel,
            reason: "must be finite and >= 0",
        });
    }
    Ok(())
}

impl PerformanceIndex {
    /// With the uncontrolled demands as reference: `du_0` is their mean bearing demand,
    /// `a_0` their deck acceleration (both must be positive).
    pub fn new(uncontrolled: &Demands) -> Result<Self, ControlError> {
        check(uncontrolled)?;
        let n = uncontrolled.bearings.len();
        let bearing_ref = uncontrolled.bearings.iter().sum::<f64>() / n as f64;
        for (name, v) in [
            ("mean uncontrolled bearing demand du_0", bearing_ref),
            (
                "uncontrolled deck acceleration a_0",
                uncontrolled.deck_accel,
            ),
        ] {
            if !(v > 0.0) {
                return Err(ControlError::InvalidParameter {
                    object: OBJECT,
                    name,
                    value: v,
                    reason: "the reference demand must be positive",
                });
            }
        }
        Ok(Self {
            n,
            bearing_ref,
            accel_ref: uncontrolled.deck_accel,
        })
    }

    /// `du_0`, the mean uncontrolled bearing demand.
    pub fn bearing_reference(&self) -> f64 {
        self.bearing_ref
    }

    /// `a_0`, the uncontrolled deck acceleration demand.
    pub fn accel_reference(&self) -> f64 {
        self.accel_ref
    }

    /// `J*` of `demands` (Eq. 3.12); the number of bearings must match the reference.
    pub fn evaluate(&self, demands: &Demands) -> Result<f64, ControlError> {
        check(demands)?;
        if demands.bearings.len() != self.n {
            return Err(ControlError::MeasurementLength {
                object: OBJECT,
                what: "bearing demands",
                expected: self.n,
                found: demands.bearings.len(),
            });
        }
        let sum: f64 = demands.bearings.iter().sum();
        Ok(sum / (2.0 * self.n as f64 * self.bearing_ref)
            + demands.deck_accel / (2.0 * self.accel_ref))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table 3.1 lists location means (west end: 4 bearings, pier top: 2, east end: 4).
    fn table(west: f64, pier: f64, east: f64, acc: f64) -> Demands {
        let mut bearings = vec![west; 4];
        bearings.extend([pier; 2]);
        bearings.extend([east; 4]);
        Demands {
            bearings,
            deck_accel: acc,
        }
    }

    /// The J* row of Table 3.1 recomputed from its demand rows (printed to 0.01).
    #[test]
    fn reproduces_table_3_1() {
        let unc_t = table(0.47, 0.47, 0.49, 4.17);
        let unc_l = table(0.21, 0.20, 0.20, 1.15);
        let jt = PerformanceIndex::new(&unc_t).unwrap();
        let jl = PerformanceIndex::new(&unc_l).unwrap();
        let cases = [
            (&jt, table(0.47, 0.47, 0.49, 4.17), 1.00),
            (&jt, table(0.12, 0.11, 0.20, 7.25), 1.03),
            (&jt, table(0.51, 0.50, 0.49, 1.19), 0.67),
            (&jt, table(0.36, 0.33, 0.35, 1.61), 0.56),
            (&jt, table(0.21, 0.21, 0.24, 3.35), 0.63),
            (&jl, table(0.21, 0.20, 0.20, 1.15), 1.00),
            (&jl, table(0.12, 0.13, 0.09, 4.46), 2.22),
            (&jl, table(0.16, 0.14, 0.14, 0.81), 0.72),
            (&jl, table(0.18, 0.17, 0.16, 0.85), 0.79),
            (&jl, table(0.17, 0.16, 0.14, 0.99), 0.81),
        ];
        for (j, d, printed) in cases {
            let v = j.evaluate(&d).unwrap();
            // the demands are printed to two digits: J* within 0.015 of its printed value
            assert!((v - printed).abs() < 0.015, "{v} vs {printed}");
        }
    }

    /// Halving every demand halves J*; the uncontrolled case is exactly 1.
    #[test]
    fn unity_and_homogeneity() {
        let unc = Demands {
            bearings: vec![0.3, 0.5, 0.1],
            deck_accel: 2.0,
        };
        let j = PerformanceIndex::new(&unc).unwrap();
        assert!((j.evaluate(&unc).unwrap() - 1.0).abs() < 1e-15);
        let half = Demands {
            bearings: vec![0.15, 0.25, 0.05],
            deck_accel: 1.0,
        };
        assert!((j.evaluate(&half).unwrap() - 0.5).abs() < 1e-15);
        // only the acceleration: 1/2 + 0
        let still = Demands {
            bearings: vec![0.0; 3],
            deck_accel: 2.0,
        };
        assert!((j.evaluate(&still).unwrap() - 0.5).abs() < 1e-15);
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        let zero = Demands {
            bearings: vec![0.0; 2],
            deck_accel: 1.0,
        };
        assert!(matches!(
            PerformanceIndex::new(&zero),
            Err(ControlError::InvalidParameter { .. })
        ));
        let unc = Demands {
            bearings: vec![1.0; 2],
            deck_accel: 1.0,
        };
        let j = PerformanceIndex::new(&unc).unwrap();
        let nan = Demands {
            bearings: vec![f64::NAN, 1.0],
            deck_accel: 1.0,
        };
        assert!(matches!(
            j.evaluate(&nan),
            Err(ControlError::NonFinite { .. })
        ));
        let short = Demands {
            bearings: vec![1.0],
            deck_accel: 1.0,
        };
        assert!(matches!(
            j.evaluate(&short),
            Err(ControlError::MeasurementLength { .. })
        ));
    }
}
