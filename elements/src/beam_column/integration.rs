//! Integration rules along a beam-column (OpenSees `beamIntegration Lobatto | Legendre |
//! UserDefined | HingeRadau | HingeRadauTwo | HingeMidpoint | HingeEndpoint`).
//!
//! Points are given in natural coordinates `xi = x / L` in `[0, 1]` and weights sum to 1, as
//! OpenSees's `getSectionLocations` / `getSectionWeights`. The Gauss rules are computed for any
//! number of points by Newton iteration on the Legendre polynomials:
//!
//! * Gauss-Legendre with `n` points integrates polynomials of degree `2n - 1` exactly;
//! * Gauss-Lobatto with `n >= 2` points (both ends included: the sections where the moment of
//!   a frame member peaks) integrates polynomials of degree `2n - 3` exactly.
//!
//! The plastic-hinge rules of Scott & Fenves (2006, "Plastic hinge integration methods for
//! force-based beam-column elements", J. Struct. Eng. 132(2)), with hinge lengths `lp_I`,
//! `lp_J` and the interior `[lp_I', L - lp_J']` integrated by two-point Gauss-Legendre
//! (OpenSees `HingeRadauBeamIntegration` etc.), depend on the element length, so their
//! points come from [`BeamIntegration::at_length`]; [`HingeKind`] lists them with the
//! section each point takes.

use crate::validate::invalid;
use seisfe_kernel::ElementError;

/// Most points a rule may have (the Newton iteration for the nodes is robust far beyond).
pub const MAX_POINTS: usize = 30;

const NAME: &str = "beamIntegration";

/// A plastic-hinge integration rule (Scott & Fenves 2006; OpenSees `beamIntegration
/// HingeRadau | HingeRadauTwo | HingeMidpoint | HingeEndpoint tag secI lpI secJ lpJ secE`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HingeKind {
    /// Modified two-point Gauss-Radau over `4 lp` at each end: points `0, 8/3 lp` with
    /// weights `lp, 3 lp`; only the end point takes the hinge section, the other the
    /// interior one, so the hinge integrates over exactly `lp`. 6 points.
    Radau,
    /// Two-point Gauss-Radau over `lp` at each end: points `0, 2/3 lp`, weights
    /// `lp/4, 3 lp/4`, both with the hinge section. 6 points.
    RadauTwo,
    /// Midpoint rule in each hinge: one point at `lp/2`, weight `lp`. 4 points.
    Midpoint,
    /// One point at each end with weight `lp`. 4 points.
    Endpoint,
}

/// Which section a point of a rule takes: the hinge section of end I, of end J, or the
/// interior one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SectionRole {
    /// The hinge at end I.
    HingeI,
    /// The hinge at end J.
    HingeJ,
    /// The interior (usually elastic) section.
    Interior,
}

impl HingeKind {
    /// The OpenSees name of the rule.
    pub fn name(self) -> &'static str {
        match self {
            Self::Radau => "HingeRadau",
            Self::RadauTwo => "HingeRadauTwo",
            Self::Midpoint => "HingeMidpoint",
            Self::Endpoint => "HingeEndpoint",
        }
    }

    /// The section of every point, from end I to end J (OpenSees's `secTags`).
    pub fn roles(self) -> &'static [SectionRole] {
        use SectionRole::{HingeI as I, HingeJ as J, Interior as E};
        match self {
            Self::Radau => &[I, E, E, E, E, J],
            Self::RadauTwo => &[I, I, E, E, J, J],
            Self::Midpoint | Self::Endpoint => &[I, E, E, J],
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Rule {
    /// Points and weights in natural coordinates, independent of the length.
    Fixed { points: Vec<f64>, weights: Vec<f64> },
    /// A plastic-hinge rule with hinge lengths `lp_i`, `lp_j`.
    Hinge {
        kind: HingeKind,
        lp_i: f64,
        lp_j: f64,
    },
}

/// An integration rule along the element, in natural coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct BeamIntegration {
    kind: &'static str,
    rule: Rule,
}

impl BeamIntegration {
    /// Gauss-Lobatto rule with `n` points (OpenSees `beamIntegration Lobatto tag secTag n`,
    /// the default of `forceBeamColumn`); `n >= 2`.
    pub fn lobatto(n: usize) -> Result<Self, ElementError> {
        if !(2..=MAX_POINTS).contains(&n) {
            return Err(invalid(
                NAME,
                format!("Lobatto needs 2 to {MAX_POINTS} points, got {n}"),
            ));
        }
        let (x, w) = gauss_lobatto(n);
        Ok(Self::from_symmetric("Lobatto", &x, &w))
    }

    /// Gauss-Legendre rule with `n >= 1` points (OpenSees `beamIntegration Legendre`).
    pub fn legendre(n: usize) -> Result<Self, ElementError> {
        if !(1..=MAX_POINTS).contains(&n) {
            return Err(invalid(
                NAME,
                format!("Legendre needs 1 to {MAX_POINTS} points, got {n}"),
            ));
        }
        let (x, w) = gauss_legendre(n);
        Ok(Self::from_symmetric("Legendre", &x, &w))
    }

    /// User points `xi` in `[0, 1]` and positive weights summing to 1 (OpenSees
    /// `beamIntegration UserDefined tag N secTags... locs... wts...`, which takes the same
    /// relative locations and weights).
    pub fn user_defined(points: &[f64], weights: &[f64]) -> Result<Self, ElementError> {
        if points.is_empty() || points.len() > MAX_POINTS {
            return Err(invalid(
                NAME,
                format!(
                    "UserDefined needs 1 to {MAX_POINTS} points, got {}",
                    points.len()
                ),
            ));
        }
        if points.len() != weights.len() {
            return Err(invalid(
                NAME,
                format!(
                    "UserDefined has {} points but {} weights",
                    points.len(),
                    weights.len()
                ),
            ));
        }
        if let Some(p) = points.iter().find(|p| !(0.0..=1.0).contains(*p)) {
            return Err(invalid(
                NAME,
                format!("UserDefined point {p} lies outside [0, 1]"),
            ));
        }
        if let Some(w) = weights.iter().find(|w| !(w.is_finite() && **w > 0.0)) {
            return Err(invalid(
                NAME,
                format!("UserDefined weight {w} must be finite and > 0"),
            ));
        }
        let sum: f64 = weights.iter().sum();
        if (sum - 1.0).abs() > 1e-8 {
            return Err(invalid(
                NAME,
                format!("UserDefined weights sum to {sum}, not 1"),
            ));
        }
        Ok(Self {
            kind: "UserDefined",
            rule: Rule::Fixed {
                points: points.to_vec(),
                weights: weights.to_vec(),
            },
        })
    }

    /// A plastic-hinge rule with hinge lengths `lp_i`, `lp_j` (finite, >= 0; whether they
    /// fit the element is checked by [`at_length`](Self::at_length)).
    pub fn hinge(kind: HingeKind, lp_i: f64, lp_j: f64) -> Result<Self, ElementError> {
        for (name, lp) in [("lpI", lp_i), ("lpJ", lp_j)] {
            if !(lp.is_finite() && lp >= 0.0) {
                return Err(invalid(
                    NAME,
                    format!("{}: {name} = {lp} must be finite and >= 0", kind.name()),
                ));
            }
        }
        Ok(Self {
            kind: kind.name(),
            rule: Rule::Hinge { kind, lp_i, lp_j },
        })
    }

    /// The hinge rule and its lengths `(kind, lp_I, lp_J)`, or `None` for the other rules.
    pub fn hinge_kind(&self) -> Option<(HingeKind, f64, f64)> {
        match self.rule {
            Rule::Hinge { kind, lp_i, lp_j } => Some((kind, lp_i, lp_j)),
            Rule::Fixed { .. } => None,
        }
    }

    /// Points `xi` in `[0, 1]` and weights (fractions of `length`) of the rule on an element
    /// of length `length`. A hinge rule fails when its hinges leave no interior (the
    /// interior weight `1/2 - 2 (lp_I + lp_J) / L` of HingeRadau, `1/2 - (lp_I + lp_J) /
    /// (2 L)` of the others, must be > 0).
    pub fn at_length(&self, length: f64) -> Result<(Vec<f64>, Vec<f64>), ElementError> {
        let (kind, lp_i, lp_j) = match &self.rule {
            Rule::Fixed { points, weights } => return Ok((points.clone(), weights.clone())),
            Rule::Hinge { kind, lp_i, lp_j } => (*kind, *lp_i, *lp_j),
        };
        let (a, b) = (lp_i / length, lp_j / length);
        // the interior [c_I, 1 - c_J] by two-point Gauss-Legendre
        let (c_i, c_j) = match kind {
            HingeKind::Radau => (4.0 * a, 4.0 * b),
            _ => (a, b),
        };
        let half = 0.5 * (1.0 - c_i - c_j);
        if half.is_nan() || half <= 0.0 {
            return Err(invalid(
                NAME,
                format!(
                    "{}: hinge lengths lpI = {lp_i}, lpJ = {lp_j} leave no interior on an                      element of length {length}",
                    kind.name()
                ),
            ));
        }
        let mid = c_i + half;
        let g = half / 3.0_f64.sqrt();
        let interior = ([mid - g, mid + g], [half, half]);
        let (points, weights) = match kind {
            HingeKind::Radau => (
                vec![
                    0.0,
                    8.0 / 3.0 * a,
                    interior.0[0],
                    interior.0[1],
                    1.0 - 8.0 / 3.0 * b,
                    1.0,
                ],
                vec![a, 3.0 * a, half, half, 3.0 * b, b],
            ),
            HingeKind::RadauTwo => (
                vec![
                    0.0,
                    2.0 / 3.0 * a,
                    interior.0[0],
                    interior.0[1],
                    1.0 - 2.0 / 3.0 * b,
                    1.0,
                ],
                vec![0.25 * a, 0.75 * a, half, half, 0.75 * b, 0.25 * b],
            ),
            HingeKind::Midpoint => (
                vec![0.5 * a, interior.0[0], interior.0[1], 1.0 - 0.5 * b],
                vec![a, interior.1[0], interior.1[1], b],
            ),
            HingeKind::Endpoint => (
                vec![0.0, interior.0[0], interior.0[1], 1.0],
                vec![a, interior.1[0], interior.1[1], b],
            ),
        };
        Ok((points, weights))
    }

    /// Maps a rule on `[-1, 1]` (weights summing to 2) to `[0, 1]`.
    fn from_symmetric(kind: &'static str, x: &[f64], w: &[f64]) -> Self {
        Self {
            kind,
            rule: Rule::Fixed {
                points: x.iter().map(|x| 0.5 * (x + 1.0)).collect(),
                weights: w.iter().map(|w| 0.5 * w).collect(),
            },
        }
    }

    /// Rule name as in OpenSees (`Lobatto`, `Legendre`, `UserDefined`, `HingeRadau`, ...).
    pub fn kind(&self) -> &'static str {
        self.kind
    }

    /// Number of points (sections).
    pub fn len(&self) -> usize {
        match &self.rule {
            Rule::Fixed { points, .. } => points.len(),
            Rule::Hinge { kind, .. } => kind.roles().len(),
        }
    }

    /// Always false: a rule has at least one point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Locations `xi = x / L` in `[0, 1]` of a length-independent rule, ascending for the
    /// Gauss rules; empty for a hinge rule, whose points depend on the length
    /// ([`at_length`](Self::at_length)).
    pub fn points(&self) -> &[f64] {
        match &self.rule {
            Rule::Fixed { points, .. } => points,
            Rule::Hinge { .. } => &[],
        }
    }

    /// Weights (fractions of the length, summing to 1) of a length-independent rule; empty
    /// for a hinge rule.
    pub fn weights(&self) -> &[f64] {
        match &self.rule {
            Rule::Fixed { weights, .. } => weights,
            Rule::Hinge { .. } => &[],
        }
    }
}

/// Legendre polynomial `P_n(x)` and `P_{n-1}(x)` by the three-term recurrence (`n >= 1`).
fn legendre_pair(n: usize, x: f64) -> (f64, f64) {
    let (mut p_prev, mut p) = (1.0, x);
    for k in 1..n {
        let kf = k as f64;
        let next = ((2.0 * kf + 1.0) * x * p - kf * p_prev) / (kf + 1.0);
        p_prev = p;
        p = next;
    }
    (p, p_prev)
}

/// `P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1)`, valid for `|x| < 1`.
fn legendre_derivative(n: usize, x: f64, p: f64, p_prev: f64) -> f64 {
    n as f64 * (x * p - p_prev) / (x * x - 1.0)
}

/// Newton iteration from `x0` to a root of `f` given `f / f'`; stops at machine precision.
fn newton_root(mut x: f64, step: impl Fn(f64) -> f64) -> f64 {
    for _ in 0..100 {
        let dx = step(x);
        x -= dx;
        if dx.abs() <= 4.0 * f64::EPSILON * x.abs().max(1e-3) {
            break;
        }
    }
    x
}

/// Gauss-Legendre nodes and weights on `[-1, 1]` (ascending).
fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut x, mut w) = (vec![0.0; n], vec![0.0; n]);
    let nf = n as f64;
    for i in 0..n {
        let guess = -(std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
        let xi = newton_root(guess, |t| {
            let (p, pm) = legendre_pair(n, t);
            p / legendre_derivative(n, t, p, pm)
        });
        let (p, pm) = legendre_pair(n, xi);
        let dp = legendre_derivative(n, xi, p, pm);
        x[i] = xi;
        w[i] = 2.0 / ((1.0 - xi * xi) * dp * dp);
    }
    (x, w)
}

/// Gauss-Lobatto nodes and weights on `[-1, 1]` (ascending, `n >= 2`): the ends and the
/// roots of `P_{n-1}'`; weights `2 / (n (n - 1) P_{n-1}(x)^2)`.
fn gauss_lobatto(n: usize) -> (Vec<f64>, Vec<f64>) {
    let m = n - 1;
    let mf = m as f64;
    let (mut x, mut w) = (vec![0.0; n], vec![0.0; n]);
    x[0] = -1.0;
    x[m] = 1.0;
    for i in 1..m {
        let guess = -(std::f64::consts::PI * i as f64 / mf).cos();
        x[i] = newton_root(guess, |t| {
            let (p, pm) = legendre_pair(m, t);
            let dp = legendre_derivative(m, t, p, pm);
            // (1 - t^2) P'' = 2 t P' - m (m + 1) P
            let d2p = (2.0 * t * dp - mf * (mf + 1.0) * p) / (1.0 - t * t);
            dp / d2p
        });
    }
    for i in 0..n {
        let (p, _) = legendre_pair(m, x[i]);
        w[i] = 2.0 / (n as f64 * mf * p * p);
    }
    (x, w)
}
