//! Multilinear kinematic hardening (OpenSees `MultiLinear`).

use crate::validate::{invalid, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "MultiLinear";

/// One segment of the current (shifted) curve: its end points on the negative and positive
/// sides, its slope and its strain width (OpenSees's row of `data`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Segment {
    neg_strain: f64,
    pos_strain: f64,
    neg_stress: f64,
    pos_stress: f64,
    slope: f64,
    width: f64,
}

/// Trial or committed response; `segment` 0 is the elastic one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    strain: f64,
    stress: f64,
    tangent: f64,
    segment: usize,
}

/// Multilinear hysteretic law with kinematic hardening of every segment, OpenSees
/// `uniaxialMaterial MultiLinear tag e1 s1 e2 s2 ...` (points of the positive backbone,
/// mirrored for the negative side).
///
/// Each segment `i` spans a strain width `e_i - e_{i-1}` on both sides of the current elastic
/// range; when a committed state has yielded into segment `k`, the elastic range and all
/// segments before `k` are dragged along with it (their far ends moved to keep their widths
/// doubled), Iwan's / Mróz's multi-surface rule as OpenSees's `MultiLinear::commitState` does
/// it. Beyond the last point the last slope continues. The curve is updated only on commit.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiLinear {
    points: Vec<(f64, f64)>,
    segments: Vec<Segment>,
    trial: State,
    committed: State,
}

impl MultiLinear {
    /// Backbone points `(strain, stress)` with `0 < e1 < e2 < ...` and `s1 > 0`; at least two.
    pub fn new(points: &[(f64, f64)]) -> Result<Self, MaterialError> {
        if points.len() < 2 {
            return Err(invalid(
                NAME,
                "points",
                points.len() as f64,
                "at least two (strain, stress) points are needed",
            ));
        }
        let mut previous = 0.0;
        for &(e, s) in points {
            require(
                NAME,
                "strain",
                e,
                e > previous,
                "strains must increase from 0",
            )?;
            require(NAME, "stress", s, true, "")?;
            previous = e;
        }
        positive(NAME, "s1", points[0].1)?;
        let segments = Self::virgin_segments(points);
        let virgin = State {
            strain: 0.0,
            stress: 0.0,
            tangent: segments[0].slope,
            segment: 0,
        };
        Ok(Self {
            points: points.to_vec(),
            segments,
            trial: virgin,
            committed: virgin,
        })
    }

    fn virgin_segments(points: &[(f64, f64)]) -> Vec<Segment> {
        let (e0, s0) = points[0];
        let mut segments = vec![Segment {
            neg_strain: -e0,
            pos_strain: e0,
            neg_stress: -s0,
            pos_stress: s0,
            slope: s0 / e0,
            width: e0,
        }];
        for w in points.windows(2) {
            let ((ea, sa), (eb, sb)) = (w[0], w[1]);
            segments.push(Segment {
                neg_strain: -eb,
                pos_strain: eb,
                neg_stress: -sb,
                pos_stress: sb,
                slope: (sb - sa) / (eb - ea),
                width: eb - ea,
            });
        }
        segments
    }

    /// Drags the curve along a committed yielding state (OpenSees's `commitState`).
    fn shift(&mut self) {
        let (strain, stress, k) = (self.trial.strain, self.trial.stress, self.trial.segment);
        let d = &mut self.segments;
        let n = d.len();
        if strain > d[0].pos_strain {
            d[0].pos_strain = strain;
            d[0].pos_stress = stress;
            d[0].neg_strain = strain - 2.0 * d[0].width;
            d[0].neg_stress = stress - 2.0 * d[0].width * d[0].slope;
            for i in 1..k {
                d[i].pos_strain = strain;
                d[i].pos_stress = stress;
                d[i].neg_strain = d[i - 1].neg_strain - 2.0 * d[i].width;
                d[i].neg_stress = d[i - 1].neg_stress - 2.0 * d[i].width * d[i].slope;
            }
            for i in k..n {
                d[i].neg_strain =
                    d[i - 1].neg_strain - 2.0 * d[i].width + d[i].pos_strain - d[i - 1].pos_strain;
                d[i].neg_stress =
                    d[i - 1].neg_stress + (d[i].neg_strain - d[i - 1].neg_strain) * d[i].slope;
            }
        } else {
            d[0].neg_strain = strain;
            d[0].neg_stress = stress;
            d[0].pos_strain = strain + 2.0 * d[0].width;
            d[0].pos_stress = stress + 2.0 * d[0].width * d[0].slope;
            for i in 1..k {
                d[i].neg_strain = strain;
                d[i].neg_stress = stress;
                d[i].pos_strain = d[i - 1].pos_strain + 2.0 * d[i].width;
                d[i].pos_stress = d[i - 1].pos_stress + 2.0 * d[i].width * d[i].slope;
            }
            for i in k..n {
                d[i].pos_strain =
                    d[i - 1].pos_strain + 2.0 * d[i].width + d[i].neg_strain - d[i - 1].neg_strain;
                d[i].pos_stress =
                    d[i - 1].pos_stress + (d[i].pos_strain - d[i - 1].pos_strain) * d[i].slope;
            }
        }
    }
}

impl UniaxialMaterial for MultiLinear {
    seisfe_kernel::serde_state!(segments, trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        if (self.trial.strain - strain).abs() < f64::EPSILON {
            return Ok(());
        }
        let d = &self.segments;
        let n = d.len();
        let e = &d[0];
        self.trial = if strain >= e.neg_strain && strain <= e.pos_strain {
            State {
                strain,
                stress: e.neg_stress + (strain - e.neg_strain) * e.slope,
                tangent: e.slope,
                segment: 0,
            }
        } else if strain < e.neg_strain {
            let k = (1..n).find(|&k| strain >= d[k].neg_strain).unwrap_or(n - 1);
            State {
                strain,
                stress: d[k].neg_stress + (strain - d[k].neg_strain) * d[k].slope,
                tangent: d[k].slope,
                segment: k,
            }
        } else {
            let k = (1..n).find(|&k| strain <= d[k].pos_strain).unwrap_or(n - 1);
            State {
                strain,
                stress: d[k].pos_stress + (strain - d[k].pos_strain) * d[k].slope,
                tangent: d[k].slope,
                segment: k,
            }
        };
        Ok(())
    }

    fn strain(&self) -> f64 {
        self.trial.strain
    }
    fn stress(&self) -> f64 {
        self.trial.stress
    }
    fn tangent(&self) -> f64 {
        self.trial.tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.points[0].1 / self.points[0].0
    }
    fn commit(&mut self) {
        if self.trial.segment != 0 {
            self.shift();
        }
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.segments = Self::virgin_segments(&self.points);
        self.trial = State {
            strain: 0.0,
            stress: 0.0,
            tangent: self.segments[0].slope,
            segment: 0,
        };
        self.committed = self.trial;
    }
}
