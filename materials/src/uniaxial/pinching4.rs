//! Quadri-linear pinched hysteresis with stiffness, strength and unloading-stiffness damage
//! (OpenSees `Pinching4`, class `Pinching4Material`, N. Mitra and L. N. Lowes).

use super::committed::Committed;
use crate::validate::{finite, invalid, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Pinching4";

/// OpenSees's threshold under which a strain step counts as zero.
const ZERO_STEP: f64 = 1.0e-12;

/// How the damage indices grow with the loading history (OpenSees's last word).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pinching4Damage {
    /// `energy`: the second term of each index grows with the hysteretic energy over the
    /// energy capacity `gE` times the monotonic energy.
    Energy,
    /// `cycle`: it grows with the number of cycles.
    Cycle,
}

/// One damage index `gamma = g1 (d_max / d_ult)^g3 + g2 (history)^g4`, at most `limit`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DamageLaw {
    /// `gamma1`..`gamma4` of OpenSees (`gK1`..`gK4`, `gD1`..`gD4`, `gF1`..`gF4`).
    pub g: [f64; 4],
    /// `gammaLimit` (`gKLim`, `gDLim`, `gFLim`).
    pub limit: f64,
}

impl DamageLaw {
    /// No damage.
    pub const NONE: Self = Self {
        g: [0.0; 4],
        limit: 0.0,
    };

    /// `g1 mu^g3 + g2 h^g4` for the ductility ratio `mu` and the history measure `h` (`None`:
    /// no history term).
    fn value(&self, mu: f64, history: Option<f64>) -> f64 {
        let mut v = self.g[0] * mu.powf(self.g[2]);
        if let Some(h) = history {
            v += self.g[1] * h.powf(self.g[3]);
        }
        v
    }
}

/// One side of the response: the backbone points `(strain, stress)` in global signs and the
/// reloading parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pinching4Side {
    /// The four backbone points `(d_i, f_i)`: strains increasing from 0 on the positive side
    /// (decreasing on the negative side), the first stress of the side's sign.
    pub points: [(f64, f64); 4],
    /// `rDisp`: the reloading point's strain over the peak strain demand.
    pub r_disp: f64,
    /// `rForce`: the reloading point's stress over the stress at the peak demand.
    pub r_force: f64,
    /// `uForce`: the stress on unloading over the envelope's strength.
    pub u_force: f64,
}

/// A piecewise-linear path through four points (states 3 and 4 of OpenSees).
type Path = ([f64; 4], [f64; 4]);

/// History of one state (OpenSees's trial and committed variables, and those its setTrial
/// leaves changed: the damaged stiffnesses, demands and envelopes).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct State {
    /// 0 elastic start, 1 positive envelope, 2 negative envelope, 3 unloading or reloading
    /// toward the negative side, 4 toward the positive side.
    branch: u8,
    strain: f64,
    stress: f64,
    tangent: f64,
    /// The last nonzero strain step (OpenSees's `CstrainRate`).
    step: f64,
    low: (f64, f64),
    high: (f64, f64),
    min_demand: f64,
    max_demand: f64,
    energy: f64,
    /// Damage indices `[K, D, F]`.
    gamma: [f64; 3],
    cycles: f64,
    gamma_k_used: f64,
    gamma_f_used: f64,
    k_pos: f64,
    k_neg: f64,
    u_max: f64,
    u_min: f64,
    pos_stress: [f64; 6],
    neg_stress: [f64; 6],
}

/// The OpenSees `Pinching4` material: `uniaxialMaterial Pinching4 ePf1 ePd1 ePf2 ePd2 ePf3 ePd3
/// ePf4 ePd4 <eNf1 eNd1 ... eNf4 eNd4> rDispP rForceP uForceP <rDispN rForceN uForceN> gK1 gK2
/// gK3 gK4 gKLim gD1 gD2 gD3 gD4 gDLim gF1 gF2 gF3 gF4 gFLim gE dmgType`.
///
/// A four-point backbone on each side (extended beyond the fourth point, and before the
/// first through a stiff start at `1e-4 d1`); unloading and reloading follow three-segment
/// paths through the points set by `rDisp, rForce, uForce`, which pinch the loops. Three
/// damage indices grow with the peak demand and the energy (`energy`) or the cycle count
/// (`cycle`): `gK` reduces the unloading stiffness, `gD` moves the reloading target beyond the
/// peak demand, `gF` scales the backbone strength (OpenSees's rules, `Pinching4Material.cpp`).
///
/// Each trial starts from the committed state; OpenSees instead keeps, within a step, the
/// damaged stiffness and strength a discarded trial set (equal results whenever the trials of
/// one step take the same branch, as in every single-trial step).
#[derive(Clone, Debug, PartialEq)]
pub struct Pinching4 {
    pos_strain: [f64; 6],
    pos_stress: [f64; 6],
    neg_strain: [f64; 6],
    neg_stress: [f64; 6],
    k_elastic_pos: f64,
    k_elastic_neg: f64,
    pos: Pinching4Side,
    neg: Pinching4Side,
    /// Damage laws `[K, D, F]`.
    laws: [DamageLaw; 3],
    energy_capacity: f64,
    damage: Pinching4Damage,
    state: Committed<State>,
    /// OpenSees's `TstrainRate`: the step a zero-step commit keeps (0, or the committed one
    /// after a revert).
    revert_step: f64,
}

impl Pinching4 {
    /// The general form: `pos` and `neg` sides, the damage laws of the unloading stiffness
    /// (`gk`), the reloading displacement (`gd`) and the strength (`gf`), the energy factor
    /// `g_e` and the damage type.
    pub fn new(
        pos: Pinching4Side,
        neg: Pinching4Side,
        laws: [DamageLaw; 3],
        g_e: f64,
        damage: Pinching4Damage,
    ) -> Result<Self, MaterialError> {
        side_ok(
            &pos,
            1.0,
            ["d1p", "d2p", "d3p", "d4p"],
            ["f1p", "f2p", "f3p", "f4p"],
        )?;
        side_ok(
            &neg,
            -1.0,
            ["d1n", "d2n", "d3n", "d4n"],
            ["f1n", "f2n", "f3n", "f4n"],
        )?;
        const LAW: [[&str; 5]; 3] = [
            ["gK1", "gK2", "gK3", "gK4", "gKLim"],
            ["gD1", "gD2", "gD3", "gD4", "gDLim"],
            ["gF1", "gF2", "gF3", "gF4", "gFLim"],
        ];
        for (law, names) in laws.iter().zip(LAW) {
            for (v, n) in law.g.iter().zip(names) {
                finite(NAME, n, *v)?;
            }
            finite(NAME, names[4], law.limit)?;
        }
        finite(NAME, "gE", g_e)?;
        let (p, n) = (pos.points, neg.points);
        let (kp, kn) = (p[0].1 / p[0].0, n[0].1 / n[0].0);
        let k = kp.max(kn);
        let u = if p[0].0 > -n[0].0 {
            1e-4 * p[0].0
        } else {
            -1e-4 * n[0].0
        };
        let envelope = |q: [(f64, f64); 4], s: f64| {
            let (e, f) = (q.map(|x| x.0), q.map(|x| x.1));
            let k4 = (f[3] - f[2]) / (e[3] - e[2]);
            let e5 = 1e6 * e[3];
            let f5 = if k4 > 0.0 {
                f[3] + k4 * (e5 - e[3])
            } else {
                f[3] * 1.1
            };
            (
                [s * u, e[0], e[1], e[2], e[3], e5],
                [s * u * k, f[0], f[1], f[2], f[3], f5],
            )
        };
        let (pos_strain, pos_stress) = envelope(p, 1.0);
        let (neg_strain, neg_stress) = envelope(n, -1.0);
        let area = |e: &[f64; 6], f: &[f64; 6]| {
            let mut a = 0.5 * e[0] * f[0];
            for j in 0..4 {
                a += 0.5 * (f[j] + f[j + 1]) * (e[j + 1] - e[j]);
            }
            a
        };
        let energy_capacity =
            g_e * area(&pos_strain, &pos_stress).max(area(&neg_strain, &neg_stress));
        let mut m = Self {
            pos_strain,
            pos_stress,
            neg_strain,
            neg_stress,
            k_elastic_pos: pos_stress[1] / pos_strain[1],
            k_elastic_neg: neg_stress[1] / neg_strain[1],
            pos,
            neg,
            laws,
            energy_capacity,
            damage,
            state: Committed::new(State::default()),
            revert_step: 0.0,
        };
        m.state = Committed::new(m.virgin());
        Ok(m)
    }

    /// The symmetric form: the negative side mirrors `pos`.
    pub fn symmetric(
        pos: Pinching4Side,
        laws: [DamageLaw; 3],
        g_e: f64,
        damage: Pinching4Damage,
    ) -> Result<Self, MaterialError> {
        let neg = Pinching4Side {
            points: pos.points.map(|(d, f)| (-d, -f)),
            ..pos
        };
        Self::new(pos, neg, laws, g_e, damage)
    }

    fn virgin(&self) -> State {
        State {
            branch: 0,
            strain: 0.0,
            stress: 0.0,
            tangent: self.pos_stress[0] / self.pos_strain[0],
            step: 0.0,
            low: (self.neg_strain[0], self.neg_stress[0]),
            high: (self.pos_strain[0], self.pos_stress[0]),
            min_demand: self.neg_strain[1],
            max_demand: self.pos_strain[1],
            energy: 0.0,
            gamma: [0.0; 3],
            cycles: 0.0,
            gamma_k_used: 0.0,
            gamma_f_used: 0.0,
            k_pos: self.k_elastic_pos,
            k_neg: self.k_elastic_neg,
            u_max: self.pos_strain[1],
            u_min: self.neg_strain[1],
            pos_stress: self.pos_stress,
            neg_stress: self.neg_stress,
        }
    }

    /// Damaged positive envelope at `u` (stress, tangent): the first segment ending at or
    /// beyond `u` whose slope is nonzero (OpenSees's search), else the last one.
    fn pos_envelope(&self, t: &State, u: f64) -> (f64, f64) {
        let (e, f) = (&self.pos_strain, &t.pos_stress);
        for i in 0..5 {
            if u <= e[i + 1] {
                let k = (f[i + 1] - f[i]) / (e[i + 1] - e[i]);
                if k != 0.0 {
                    return (f[i] + (u - e[i]) * k, k);
                }
            }
        }
        let k = (f[5] - f[4]) / (e[5] - e[4]);
        (f[5] + k * (u - e[5]), k)
    }

    /// Damaged negative envelope at `u` (stress, tangent), mirrored search of
    /// [`Self::pos_envelope`].
    fn neg_envelope(&self, t: &State, u: f64) -> (f64, f64) {
        let (e, f) = (&self.neg_strain, &t.neg_stress);
        for i in 0..5 {
            if u >= e[i + 1] {
                let k = (f[i] - f[i + 1]) / (e[i] - e[i + 1]);
                if k != 0.0 {
                    return (f[i + 1] + (u - e[i + 1]) * k, k);
                }
            }
        }
        let k = (f[4] - f[5]) / (e[4] - e[5]);
        (f[5] + k * (u - e[5]), k)
    }

    /// Sets the damaged negative (`neg`) or positive envelope from the committed strength
    /// damage, as OpenSees does on each reversal.
    fn damage_envelope(&self, t: &mut State, c: &State, neg: bool) {
        t.gamma_f_used = c.gamma[2];
        let s = 1.0 - t.gamma_f_used;
        if neg {
            t.neg_stress = self.neg_stress.map(|x| x * s);
        } else {
            t.pos_stress = self.pos_stress.map(|x| x * s);
        }
    }

    fn to_pos_envelope(&self, t: &mut State, damaged: bool) {
        let f = if damaged {
            &t.pos_stress
        } else {
            &self.pos_stress
        };
        t.low = (self.pos_strain[0], f[0]);
        t.high = (self.pos_strain[5], f[5]);
        t.branch = 1;
    }

    fn to_neg_envelope(&self, t: &mut State, damaged: bool) {
        let f = if damaged {
            &t.neg_stress
        } else {
            &self.neg_stress
        };
        t.low = (self.neg_strain[5], f[5]);
        t.high = (self.neg_strain[0], f[0]);
        t.branch = 2;
    }

    /// Toward the negative side from the committed point (state 3).
    fn to_state3(&self, t: &mut State, c: &State) {
        self.damage_envelope(t, c, true);
        t.low = (t.u_min, self.neg_envelope(t, t.u_min).0);
        t.high = (c.strain, c.stress);
        t.branch = 3;
    }

    /// Toward the positive side from the committed point (state 4).
    fn to_state4(&self, t: &mut State, c: &State) {
        self.damage_envelope(t, c, false);
        t.low = (c.strain, c.stress);
        t.high = (t.u_max, self.pos_envelope(t, t.u_max).0);
        t.branch = 4;
    }

    /// OpenSees's `getstate`: the branch change of a step `du` to `u`.
    fn change_branch(&self, t: &mut State, c: &State, u: f64, du: f64) {
        let reversal = du * c.step <= 0.0;
        if !(u < t.low.0 || u > t.high.0 || reversal) {
            return;
        }
        match t.branch {
            0 => {
                if u > t.high.0 {
                    self.to_pos_envelope(t, false);
                } else if u < t.low.0 {
                    self.to_neg_envelope(t, false);
                }
            }
            1 if du < 0.0 => {
                if c.strain > t.max_demand {
                    t.max_demand = u - du;
                }
                if t.max_demand < t.u_max {
                    t.max_demand = t.u_max;
                }
                if u < t.u_min {
                    self.damage_envelope(t, c, true);
                    self.to_neg_envelope(t, false);
                } else {
                    self.to_state3(t, c);
                }
                t.gamma_k_used = c.gamma[0];
                t.k_pos = self.k_elastic_pos * (1.0 - t.gamma_k_used);
            }
            2 if du > 0.0 => {
                if c.strain < t.min_demand {
                    t.min_demand = c.strain;
                }
                if t.min_demand > t.u_min {
                    t.min_demand = t.u_min;
                }
                if u > t.u_max {
                    self.damage_envelope(t, c, false);
                    self.to_pos_envelope(t, false);
                } else {
                    self.to_state4(t, c);
                }
                t.gamma_k_used = c.gamma[0];
                t.k_neg = self.k_elastic_neg * (1.0 - t.gamma_k_used);
            }
            3 => {
                if u < t.low.0 {
                    self.to_neg_envelope(t, true);
                } else if u > t.u_max && du > 0.0 {
                    self.to_pos_envelope(t, false);
                } else if du > 0.0 {
                    self.to_state4(t, c);
                    t.gamma_k_used = c.gamma[0];
                    t.k_neg = self.k_elastic_neg * (1.0 - t.gamma_k_used);
                }
            }
            4 => {
                if u > t.high.0 {
                    self.to_pos_envelope(t, true);
                } else if u < t.u_min && du < 0.0 {
                    self.to_neg_envelope(t, true);
                } else if du < 0.0 {
                    self.to_state3(t, c);
                    t.gamma_k_used = c.gamma[0];
                    t.k_pos = self.k_elastic_pos * (1.0 - t.gamma_k_used);
                }
            }
            _ => {}
        }
    }

    /// The unloading/reloading path toward the negative side (OpenSees's `getState3`).
    fn path3(&self, t: &State, k_unload: f64) -> Path {
        let n = &self.neg;
        let (mut e, mut f) = ([t.low.0, 0.0, 0.0, t.high.0], [t.low.1, 0.0, 0.0, t.high.1]);
        let k_max = k_unload.max(t.k_neg);
        if e[0] * e[3] < 0.0 {
            e[1] = t.low.0 * n.r_disp;
            f[1] = if n.r_force - n.u_force > 1e-8 {
                t.low.1 * n.r_force
            } else {
                let base = if t.min_demand < self.neg_strain[3] {
                    t.low.1
                } else {
                    t.neg_stress[3]
                };
                (base * n.u_force * (1.0 + 1e-6)).min(t.neg_stress[4] * (1.0 + 1e-6))
            };
            if (f[1] - f[0]) / (e[1] - e[0]) > t.k_neg {
                e[1] = t.low.0 + (f[1] - f[0]) / t.k_neg;
            }
            if e[1] > e[3] {
                straight(&mut e, &mut f);
            } else {
                f[2] = n.u_force
                    * if t.min_demand < self.neg_strain[3] {
                        t.neg_stress[4]
                    } else {
                        t.neg_stress[3]
                    };
                e[2] = t.high.0 - (t.high.1 - f[2]) / k_unload;
                if e[2] > e[3] {
                    midpoint(&mut e, &mut f, 2, 1, 3);
                } else if (f[2] - f[1]) / (e[2] - e[1]) > k_max {
                    straight(&mut e, &mut f);
                } else if e[2] < e[1] || (f[2] - f[1]) / (e[2] - e[1]) < 0.0 {
                    if e[2] < 0.0 {
                        midpoint(&mut e, &mut f, 2, 1, 3);
                    } else if e[1] > 0.0 {
                        midpoint(&mut e, &mut f, 1, 0, 2);
                    } else {
                        split(&mut e, &mut f);
                    }
                }
            }
        } else {
            straight(&mut e, &mut f);
        }
        final_check(&mut e, &mut f);
        (e, f)
    }

    /// The unloading/reloading path toward the positive side (OpenSees's `getState4`). Not
    /// the exact mirror of [`Self::path3`]: OpenSees adds the `uForceP == 0` case, orders the
    /// fallbacks differently and places the straight path's points from point 0 on both sides.
    fn path4(&self, t: &State, k_unload: f64) -> Path {
        let p = &self.pos;
        let (mut e, mut f) = ([t.low.0, 0.0, 0.0, t.high.0], [t.low.1, 0.0, 0.0, t.high.1]);
        let k_max = k_unload.max(t.k_pos);
        if e[0] * e[3] < 0.0 {
            e[2] = t.high.0 * p.r_disp;
            f[2] = if p.u_force == 0.0 || p.r_force - p.u_force > 1e-8 {
                t.high.1 * p.r_force
            } else {
                let base = if t.max_demand > self.pos_strain[3] {
                    t.high.1
                } else {
                    t.pos_stress[3]
                };
                (base * p.u_force * (1.0 + 1e-6)).max(t.pos_stress[4] * (1.0 + 1e-6))
            };
            if (f[3] - f[2]) / (e[3] - e[2]) > t.k_pos {
                e[2] = t.high.0 - (f[3] - f[2]) / t.k_pos;
            }
            if e[2] < e[0] {
                straight(&mut e, &mut f);
            } else {
                f[1] = p.u_force
                    * if t.max_demand > self.pos_strain[3] {
                        t.pos_stress[4]
                    } else {
                        t.pos_stress[3]
                    };
                e[1] = t.low.0 + (f[1] - t.low.1) / k_unload;
                if e[1] < e[0] {
                    midpoint(&mut e, &mut f, 1, 0, 2);
                } else if (f[2] - f[1]) / (e[2] - e[1]) > k_max {
                    straight(&mut e, &mut f);
                } else if e[2] < e[1] || (f[2] - f[1]) / (e[2] - e[1]) < 0.0 {
                    if e[1] > 0.0 {
                        midpoint(&mut e, &mut f, 1, 0, 2);
                    } else if e[2] < 0.0 {
                        midpoint(&mut e, &mut f, 2, 1, 3);
                    } else {
                        split(&mut e, &mut f);
                    }
                }
            }
        } else {
            straight(&mut e, &mut f);
        }
        final_check(&mut e, &mut f);
        (e, f)
    }

    /// OpenSees's `updateDmg`: the damage indices after the trial step `du` to `u`.
    fn update_damage(&self, t: &mut State, c: &State, u: f64, du: f64, elastic_energy: f64) {
        let u_max_abs = t.max_demand.max(-t.min_demand);
        let u_ult = self.pos_strain[4].max(-self.neg_strain[4]);
        t.cycles = c.cycles + du.abs() / (4.0 * u_max_abs);
        if !(u < u_ult && u > -u_ult) {
            return;
        }
        let k_min_p = self.pos_envelope(t, t.max_demand).0 / t.max_demand;
        let k_min_n = self.neg_envelope(t, t.min_demand).0 / t.min_demand;
        let k_min = (k_min_p / self.k_elastic_pos).max(k_min_n / self.k_elastic_neg);
        let k_limit_envelope = (1.0 - k_min).max(0.0);
        let [lk, ld, lf] = &self.laws;
        if t.energy < self.energy_capacity {
            let mu = u_max_abs / u_ult;
            let history = match self.damage {
                Pinching4Damage::Energy if t.energy > elastic_energy => {
                    Some((t.energy - elastic_energy) / self.energy_capacity)
                }
                Pinching4Damage::Energy => None,
                Pinching4Damage::Cycle => Some(t.cycles),
            };
            t.gamma = [
                lk.value(mu, history).min(lk.limit).min(k_limit_envelope),
                ld.value(mu, history).min(ld.limit),
                lf.value(mu, history).min(lf.limit),
            ];
        } else {
            t.gamma = [lk.limit.min(k_limit_envelope), ld.limit, lf.limit];
        }
    }
}

/// Validates one side: strains of the side's sign and increasing in magnitude, the first
/// stress of that sign, finite reloading parameters.
fn side_ok(
    s: &Pinching4Side,
    sign: f64,
    strains: [&'static str; 4],
    stresses: [&'static str; 4],
) -> Result<(), MaterialError> {
    let mut previous = 0.0;
    for ((&(d, f), name), f_name) in s.points.iter().zip(strains).zip(stresses) {
        finite(NAME, name, d)?;
        finite(NAME, f_name, f)?;
        if sign * d <= previous {
            let reason = if sign > 0.0 {
                "strains must increase from 0 (0 < d1p < d2p < d3p < d4p)"
            } else {
                "strains must decrease from 0 (0 > d1n > d2n > d3n > d4n)"
            };
            return Err(invalid(NAME, name, d, reason));
        }
        previous = sign * d;
    }
    let reason = if sign > 0.0 {
        "must be > 0"
    } else {
        "must be < 0"
    };
    require(
        NAME,
        stresses[0],
        s.points[0].1,
        sign * s.points[0].1 > 0.0,
        reason,
    )?;
    let names = if sign > 0.0 {
        ["rDispP", "rForceP", "uForceP"]
    } else {
        ["rDispN", "rForceN", "uForceN"]
    };
    for (v, n) in [s.r_disp, s.r_force, s.u_force].into_iter().zip(names) {
        finite(NAME, n, v)?;
    }
    Ok(())
}

/// The straight path from point 0 to point 3 (interior points at 0.33 and 0.67).
fn straight(e: &mut [f64; 4], f: &mut [f64; 4]) {
    let (du, df) = (e[3] - e[0], f[3] - f[0]);
    e[1] = e[0] + 0.33 * du;
    e[2] = e[0] + 0.67 * du;
    f[1] = f[0] + 0.33 * df;
    f[2] = f[0] + 0.67 * df;
}

/// Point `i` halfway between points `a` and `b`.
fn midpoint(e: &mut [f64; 4], f: &mut [f64; 4], i: usize, a: usize, b: usize) {
    e[i] = e[a] + 0.5 * (e[b] - e[a]);
    f[i] = f[a] + 0.5 * (f[b] - f[a]);
}

/// Points 1 and 2 split 1 % either side of their mean stress, on the outer segments' slopes.
fn split(e: &mut [f64; 4], f: &mut [f64; 4]) {
    let avg = 0.5 * (f[2] + f[1]);
    let dfr = avg.abs() / 100.0;
    let slope12 = (f[1] - f[0]) / (e[1] - e[0]);
    let slope34 = (f[3] - f[2]) / (e[3] - e[2]);
    f[1] = avg - dfr;
    f[2] = avg + dfr;
    e[1] = e[0] + (f[1] - f[0]) / slope12;
    e[2] = e[3] - (f[3] - f[2]) / slope34;
}

/// OpenSees's final check: a decreasing segment makes the path straight; a straight path
/// softer than the secant to point 0 then passes through the origin and half of point 3.
fn final_check(e: &mut [f64; 4], f: &mut [f64; 4]) {
    let check = f[0] / e[0];
    if (0..3).any(|i| e[i + 1] - e[i] < 0.0 || f[i + 1] - f[i] < 0.0) {
        let slope = (f[3] - f[0]) / (e[3] - e[0]);
        straight(e, f);
        if slope > 1e-8 && slope < check {
            e[1] = 0.0;
            f[1] = 0.0;
            e[2] = e[3] / 2.0;
            f[2] = f[3] / 2.0;
        }
    }
}

/// Stress and tangent on a four-point path at `u`: the last segment starting at or before
/// `u` (OpenSees's `Envlp3Stress`), the first or last one when that slope is zero.
fn on_path((e, f): &Path, u: f64) -> (f64, f64) {
    let segment = |i: usize| {
        let k = (f[i + 1] - f[i]) / (e[i + 1] - e[i]);
        (f[i] + (u - e[i]) * k, k)
    };
    let mut found = (0.0, 0.0);
    for (i, &ei) in e.iter().enumerate().take(3) {
        if u >= ei {
            found = segment(i);
        }
    }
    if found.1 == 0.0 {
        found = segment(if u < e[0] { 0 } else { 2 });
    }
    found
}

impl UniaxialMaterial for Pinching4 {
    seisfe_kernel::serde_state!(state, revert_step);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let c = *self.state.committed();
        let mut t = c;
        t.strain = strain;
        let mut du = strain - c.strain;
        if du.abs() < ZERO_STEP {
            du = 0.0;
        }
        self.change_branch(&mut t, &c, strain, du);
        let (stress, tangent) = match t.branch {
            0 => {
                let k = self.pos_stress[0] / self.pos_strain[0];
                (k * strain, k)
            }
            1 => self.pos_envelope(&t, strain),
            2 => self.neg_envelope(&t, strain),
            3 => {
                let k = if t.high.0 < 0.0 { t.k_neg } else { t.k_pos };
                on_path(&self.path3(&t, k), strain)
            }
            _ => {
                let k = if t.low.0 < 0.0 { t.k_neg } else { t.k_pos };
                on_path(&self.path4(&t, k), strain)
            }
        };
        t.stress = stress;
        t.tangent = tangent;
        let k_el = if strain > 0.0 { t.k_pos } else { t.k_neg };
        let elastic_energy = 0.5 * stress / k_el * stress;
        t.energy = c.energy + 0.5 * (stress + c.stress) * du;
        self.update_damage(&mut t, &c, strain, du, elastic_energy);
        t.step = if !(-ZERO_STEP..=ZERO_STEP).contains(&du) {
            du
        } else {
            self.revert_step
        };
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
        self.pos_stress[0] / self.pos_strain[0]
    }
    fn commit(&mut self) {
        // OpenSees's commitState: the damaged stiffness, target demands and strength for the
        // next reversal.
        let t = self.state.trial_mut();
        t.k_pos = self.k_elastic_pos * (1.0 - t.gamma_k_used);
        t.k_neg = self.k_elastic_neg * (1.0 - t.gamma_k_used);
        t.u_max = t.max_demand * (1.0 + t.gamma[1]);
        t.u_min = t.min_demand * (1.0 + t.gamma[1]);
        let s = 1.0 - t.gamma_f_used;
        t.pos_stress = self.pos_stress.map(|x| x * s);
        t.neg_stress = self.neg_stress.map(|x| x * s);
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
        self.revert_step = self.state.committed().step;
    }
    fn revert_to_start(&mut self) {
        self.state.revert_to_start(self.virgin());
        self.revert_step = 0.0;
    }
}
