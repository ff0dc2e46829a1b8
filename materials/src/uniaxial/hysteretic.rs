//! Trilinear hysteretic law with pinching, damage and degraded unloading (OpenSees
//! `Hysteretic`, class `HystereticMaterial`, M. H. Scott's modification of Filippou's
//! `Hyster2.f90`).

use super::committed::Committed;
use crate::validate::{invalid, non_negative, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Hysteretic";

/// OpenSees's bound on the peak strains (`POS_INF_STRAIN` of `UniaxialMaterial.h`).
const INF_STRAIN: f64 = 1.0e16;

/// OpenSees's tangent factor on the flat parts (stress held at zero or at the residual).
const FLAT: f64 = 1.0e-9;

/// One side of the backbone, stored in its own orientation (the negative side mirrored:
/// strains and stresses of the negative side times -1), so one set of rules serves both.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Backbone {
    strain: [f64; 3],
    stress: [f64; 3],
    slope: [f64; 3],
    /// Unloading stiffness: the largest of the three slopes.
    unload: f64,
}

impl Backbone {
    fn new(stress: [f64; 3], strain: [f64; 3]) -> Self {
        let slope = [
            stress[0] / strain[0],
            (stress[1] - stress[0]) / (strain[1] - strain[0]),
            (stress[2] - stress[1]) / (strain[2] - strain[1]),
        ];
        let unload = slope[0].max(slope[1]).max(slope[2]);
        Self {
            strain,
            stress,
            slope,
            unload,
        }
    }

    /// Backbone stress at `x` (in this side's orientation); the last segment extends while it
    /// hardens, else the stress stays at the third point's.
    fn envelope(&self, x: f64) -> f64 {
        let (e, s, k) = (&self.strain, &self.stress, &self.slope);
        if x <= 0.0 {
            0.0
        } else if x <= e[0] {
            k[0] * x
        } else if x <= e[1] {
            s[0] + k[1] * (x - e[0])
        } else if x <= e[2] || k[2] > 0.0 {
            s[1] + k[2] * (x - e[1])
        } else {
            s[2]
        }
    }

    /// Backbone tangent at `x` (OpenSees: `1e-9 E1` on the flat parts).
    fn envelope_tangent(&self, x: f64) -> f64 {
        let (e, k) = (&self.strain, &self.slope);
        if x < 0.0 {
            k[0] * FLAT
        } else if x <= e[0] {
            k[0]
        } else if x <= e[1] {
            k[1]
        } else if x <= e[2] || k[2] > 0.0 {
            k[2]
        } else {
            k[0] * FLAT
        }
    }

    /// Strain where a softening segment reached from `x` crosses zero stress (the limit below
    /// which reloading toward this side starts from zero), or `INF_STRAIN` when there is none.
    fn zero_crossing(&self, x: f64) -> f64 {
        let (e, s, k) = (&self.strain, &self.stress, &self.slope);
        if x <= e[0] {
            return INF_STRAIN;
        }
        let mut limit = INF_STRAIN;
        if x <= e[1] && k[1] < 0.0 {
            limit = e[0] - s[0] / k[1];
        }
        if x > e[1] && k[2] < 0.0 {
            limit = e[1] - s[1] / k[2];
        }
        if limit == INF_STRAIN || self.envelope(limit) > 0.0 {
            INF_STRAIN
        } else {
            limit
        }
    }

    /// Unloading-stiffness factor `(peak / e1)^-beta`, at most 1.
    fn degradation(&self, peak: f64, beta: f64) -> f64 {
        let k = (peak / self.strain[0]).powf(beta);
        if k < 1.0 {
            1.0
        } else {
            1.0 / k
        }
    }
}

/// Direction of the last loading: `Some(0)` toward the positive side, `Some(1)` negative.
type Load = Option<usize>;

/// History and response of one state; `peak` and `zero` are in global strain.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    /// Largest and smallest strain reached, grown by damage (`rotMax`, `rotMin`).
    peak: [f64; 2],
    /// Zero-stress strain after unloading from the positive and the negative side
    /// (`rotPu`, `rotNu`).
    zero: [f64; 2],
    /// Dissipated energy `∫ σ dε`.
    energy: f64,
    load: Load,
    strain: f64,
    stress: f64,
    tangent: f64,
}

impl State {
    fn virgin(e1: f64) -> Self {
        Self {
            peak: [0.0; 2],
            zero: [0.0; 2],
            energy: 0.0,
            load: None,
            strain: 0.0,
            stress: 0.0,
            tangent: e1,
        }
    }
}

/// The OpenSees `Hysteretic` material:
/// `uniaxialMaterial Hysteretic s1p e1p s2p e2p <s3p e3p> s1n e1n s2n e2n <s3n e3n> pinchX
/// pinchY damage1 damage2 <beta>`.
///
/// A bi- or trilinear backbone on each side (points `(e_i, s_i)`, negative side negative);
/// with two points per side the middle point is their midpoint (OpenSees). Beyond the last
/// point a softening backbone stays at `s3`, a hardening one extends. Unloading follows the
/// largest backbone slope `E_u` times `(μ)^-beta`, `μ` the peak strain over `e1` (beta = 0: no
/// degradation). Reloading aims at the peak point on the other side through the pinching point
/// `(x_ch, pinchY σ_peak)`, `x_ch = x_rel + pinchX (x_peak - (1 - pinchY) σ_peak / E_u - x_rel)`,
/// `x_rel` the zero-stress strain of the unloading branch. On each reversal the peak strain
/// grows by the damage factor `damage1 (μ - 1) + damage2 E / E_mono` (`E` the dissipated
/// energy, `E_mono` the area under both backbones to the third points).
///
/// The algorithm (branch order, OpenSees's `1e-9` flat tangents, the reversal rules) is that of
/// OpenSees's `HystereticMaterial.cpp`; a strain step under `f64::EPSILON` keeps the committed
/// state, as there.
#[derive(Clone, Debug, PartialEq)]
pub struct Hysteretic {
    /// Backbones: `[positive, negative mirrored]`.
    side: [Backbone; 2],
    pinch_x: f64,
    pinch_y: f64,
    damage1: f64,
    damage2: f64,
    beta: f64,
    /// Area under both backbones to the third points (`energyA`).
    energy_mono: f64,
    state: Committed<State>,
}

impl Hysteretic {
    /// The three-point form: `pos` and `neg` are `[(s1, e1), (s2, e2), (s3, e3)]` with
    /// `0 < e1 < e2 < e3` (positive side, `s1 > 0`) and `0 > e1 > e2 > e3` (negative side,
    /// `s1 < 0`); `pinch_x, pinch_y` in [0, 1], damage factors and `beta` >= 0.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        pos: [(f64, f64); 3],
        neg: [(f64, f64); 3],
        pinch_x: f64,
        pinch_y: f64,
        damage1: f64,
        damage2: f64,
        beta: f64,
    ) -> Result<Self, MaterialError> {
        let p = side(&pos, 1.0, &["s1p", "e1p", "s2p", "e2p", "s3p", "e3p"])?;
        let n = side(&neg, -1.0, &["s1n", "e1n", "s2n", "e2n", "s3n", "e3n"])?;
        // energyA: the trapezoids under both backbones (global signs, OpenSees's order).
        let area = |q: [(f64, f64); 3]| {
            q[0].1 * q[0].0
                + (q[1].1 - q[0].1) * (q[1].0 + q[0].0)
                + (q[2].1 - q[1].1) * (q[2].0 + q[1].0)
        };
        let energy_mono = 0.5 * (area(pos) + area(neg));
        Self::build(
            [p, n],
            energy_mono,
            pinch_x,
            pinch_y,
            damage1,
            damage2,
            beta,
        )
    }

    /// The two-point form `[(s1, e1), (s2, e2)]` per side: OpenSees makes the second point the
    /// third and puts the second at the midpoint.
    #[allow(clippy::too_many_arguments)]
    pub fn bilinear(
        pos: [(f64, f64); 2],
        neg: [(f64, f64); 2],
        pinch_x: f64,
        pinch_y: f64,
        damage1: f64,
        damage2: f64,
        beta: f64,
    ) -> Result<Self, MaterialError> {
        let p = side(&pos, 1.0, &["s1p", "e1p", "s2p", "e2p"])?;
        let n = side(&neg, -1.0, &["s1n", "e1n", "s2n", "e2n"])?;
        let area = |q: [(f64, f64); 2]| q[0].1 * q[0].0 + (q[1].1 - q[0].1) * (q[1].0 + q[0].0);
        let energy_mono = 0.5 * (area(pos) + area(neg));
        Self::build(
            [p, n],
            energy_mono,
            pinch_x,
            pinch_y,
            damage1,
            damage2,
            beta,
        )
    }

    fn build(
        side: [Backbone; 2],
        energy_mono: f64,
        pinch_x: f64,
        pinch_y: f64,
        damage1: f64,
        damage2: f64,
        beta: f64,
    ) -> Result<Self, MaterialError> {
        let unit = |p: &'static str, v: f64| {
            require(NAME, p, v, (0.0..=1.0).contains(&v), "must lie in [0, 1]")
        };
        if damage2 != 0.0 && energy_mono <= 0.0 {
            return Err(invalid(
                NAME,
                "damage2",
                damage2,
                "energy damage needs a backbone enclosing a positive area",
            ));
        }
        let virgin = State::virgin(side[0].slope[0]);
        Ok(Self {
            side,
            pinch_x: unit("pinchX", pinch_x)?,
            pinch_y: unit("pinchY", pinch_y)?,
            damage1: non_negative(NAME, "damage1", damage1)?,
            damage2: non_negative(NAME, "damage2", damage2)?,
            beta: non_negative(NAME, "beta", beta)?,
            energy_mono,
            state: Committed::new(virgin),
        })
    }

    /// A strain step inside the current peaks toward side `a` (0: increasing strain, 1:
    /// decreasing), worked in that side's orientation (`x -> sign x`), as OpenSees's
    /// `positiveIncrement` (and, mirrored, `negativeIncrement`).
    fn increment(&self, a: usize, t: &mut State, d: f64) {
        let b = 1 - a;
        let sign = if a == 0 { 1.0 } else { -1.0 };
        let (ahead, behind) = (&self.side[a], &self.side[b]);
        let c = self.state.committed();
        // Local frame: `peak_a >= 0`, `peak_b` is the (mirrored, <= 0) peak on the other side.
        let (c_peak_a, c_peak_b) = (sign * c.peak[a], sign * c.peak[b]);
        let (c_strain, c_stress) = (sign * c.strain, sign * c.stress);
        let (strain, d) = (sign * t.strain, sign * d);
        let mut peak = sign * t.peak[a];
        let mut zero = sign * t.zero[b];

        let k_b = behind.degradation(-c_peak_b, self.beta);
        let k_a = ahead.degradation(c_peak_a, self.beta);
        if t.load == Some(b) && c_stress <= 0.0 {
            // Reversal from side b: its zero-stress strain and the damage of side a's peak.
            zero = c_strain - c_stress / (behind.unload * k_b);
            let energy = c.energy - 0.5 * c_stress / (behind.unload * k_b) * c_stress;
            let mut damage = 0.0;
            if -c_peak_b > behind.strain[0] {
                damage = self.damage2 * energy / self.energy_mono;
                damage += self.damage1 * (-c_peak_b - behind.strain[0]) / behind.strain[0];
            }
            peak = c_peak_a * (1.0 + damage);
        }
        t.load = Some(a);
        peak = peak.min(INF_STRAIN).max(ahead.strain[0]);

        let peak_stress = ahead.envelope(peak);
        let release = (-behind.zero_crossing(-c_peak_b)).max(zero);
        let pinch_target = peak - (1.0 - self.pinch_y) * peak_stress / (ahead.unload * k_a);
        let pinch = release + (pinch_target - release) * self.pinch_x;
        let unload = ahead.unload * k_a;

        let (stress, tangent) = if strain < zero {
            // Still unloading from side b.
            let k = behind.unload * k_b;
            let s = c_stress + k * d;
            if s >= 0.0 {
                (0.0, behind.unload * FLAT)
            } else {
                (s, k)
            }
        } else if strain < pinch {
            if strain <= release {
                (0.0, ahead.unload * FLAT)
            } else {
                let k = peak_stress * self.pinch_y / (pinch - release);
                let elastic = c_stress + unload * d;
                let target = (strain - release) * k;
                if elastic < target {
                    (elastic, unload)
                } else {
                    (target, k)
                }
            }
        } else {
            let k = (1.0 - self.pinch_y) * peak_stress / (peak - pinch);
            let elastic = c_stress + unload * d;
            let target = self.pinch_y * peak_stress + (strain - pinch) * k;
            if elastic < target {
                (elastic, unload)
            } else {
                (target, k)
            }
        };
        t.peak[a] = sign * peak;
        t.zero[b] = sign * zero;
        t.stress = sign * stress;
        t.tangent = tangent;
    }
}

/// Validates one side's two or three points (global signs, `sign` +1 or -1; names in
/// OpenSees's order) and mirrors it; two points get the midpoint as the second (OpenSees).
fn side(
    points: &[(f64, f64)],
    sign: f64,
    names: &[&'static str],
) -> Result<Backbone, MaterialError> {
    for (i, &(s, e)) in points.iter().enumerate() {
        require(NAME, names[2 * i], s, true, "")?;
        require(NAME, names[2 * i + 1], e, true, "")?;
    }
    let order = if sign > 0.0 {
        "strains must increase from 0 (0 < e1p < e2p < e3p)"
    } else {
        "strains must decrease from 0 (0 > e1n > e2n > e3n)"
    };
    let mut previous = 0.0;
    for (i, &(_, e)) in points.iter().enumerate() {
        if sign * e <= previous {
            return Err(invalid(NAME, names[2 * i + 1], e, order));
        }
        previous = sign * e;
    }
    if sign * points[0].0 <= 0.0 {
        let reason = if sign > 0.0 {
            "must be > 0"
        } else {
            "must be < 0"
        };
        return Err(invalid(NAME, names[0], points[0].0, reason));
    }
    let p: [(f64, f64); 3] = match *points {
        [p1, p3] => [p1, (0.5 * (p1.0 + p3.0), 0.5 * (p1.1 + p3.1)), p3],
        [p1, p2, p3] => [p1, p2, p3],
        _ => {
            return Err(invalid(
                NAME,
                names[0],
                points.len() as f64,
                "two or three points per side",
            ))
        }
    };
    Ok(Backbone::new(p.map(|q| sign * q.0), p.map(|q| sign * q.1)))
}

impl UniaxialMaterial for Hysteretic {
    seisfe_kernel::serde_state!(state);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let c = *self.state.committed();
        let d = strain - c.strain;
        if d.abs() < f64::EPSILON {
            self.state.set(c);
            return Ok(());
        }
        let mut t = c;
        t.strain = strain;
        if t.load.is_none() {
            t.load = Some(if d < 0.0 { 1 } else { 0 });
        }
        if strain >= c.peak[0] {
            t.peak[0] = strain;
            t.stress = self.side[0].envelope(strain);
            t.tangent = self.side[0].envelope_tangent(strain);
            t.load = Some(0);
        } else if strain <= c.peak[1] {
            t.peak[1] = strain;
            t.stress = -self.side[1].envelope(-strain);
            t.tangent = self.side[1].envelope_tangent(-strain);
            t.load = Some(1);
        } else if d < 0.0 {
            self.increment(1, &mut t, d);
        } else {
            self.increment(0, &mut t, d);
        }
        t.energy = c.energy + 0.5 * (c.stress + t.stress) * d;
        self.state.set(t);
        Ok(())
    }

    fn strain(&self) -> f64 {
        self.state.trial().strain
    }
    fn stress(&self) -> f64 {
        self.state.trial().stress
    }
    fn tangent(&self) -> f64 {
        self.state.trial().tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.side[0].slope[0]
    }
    fn commit(&mut self) {
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
    }
    fn revert_to_start(&mut self) {
        self.state
            .revert_to_start(State::virgin(self.side[0].slope[0]));
    }
}
