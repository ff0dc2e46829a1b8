//! Reinforcing bar with a Mohle-Kunnath backbone, Menegotto-Pinto cyclic branches with loop
//! memory, optional buckling and low-cycle fatigue (OpenSees `ReinforcingSteel`, J. Mohle and
//! S. Kunnath, UC Davis).

mod backbone;
mod curve;
mod rules;

use super::committed::Committed;
use crate::validate::{finite, invalid, positive, require};
use backbone::{Backbone, Bar};
use curve::Curve;
use rules::{slot, Trial};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "ReinforcingSteel";

/// OpenSees's `LastRule_RS`: the highest branch number (loop memory depth).
const LAST_RULE: i32 = 20;

/// Memory slots (`LastRule_RS / 2 + 1`).
const SLOTS: usize = (LAST_RULE / 2 + 1) as usize;

/// Half width of OpenSees's central difference for the buckled tangent.
const BUCKLE_H: f64 = 0.00005;

/// The buckling model of the bar in compression.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Buckling {
    /// No buckling (OpenSees's default).
    None,
    /// `-GABuck lsr beta r gamma`: Gomes and Appleton, with the slenderness `lsr`, the
    /// reduction factor `r` (clamped to [0, 1]) and the buckling stress fraction `gamma` of the
    /// ultimate stress (OpenSees passes `beta` on but does not use it in this model).
    Gomes {
        /// Slenderness `L / D`.
        slenderness: f64,
        /// Buckling reduction factor `r`.
        reduction: f64,
        /// `gamma`, the fraction of the ultimate stress at which the buckled curve pivots.
        gamma: f64,
    },
    /// `-DMBuck lsr alpha`: Dhakal and Maekawa, with the slenderness and the factor `alpha`
    /// in [0.75, 1].
    Dhakal {
        /// Slenderness `L / D`.
        slenderness: f64,
        /// `alpha`, the post-buckling stress factor.
        alpha: f64,
    },
}

/// The optional behaviour of [`ReinforcingSteel`] (OpenSees's flags and their defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReinforcingSteelOptions {
    /// `-GABuck` / `-DMBuck`.
    pub buckling: Buckling,
    /// `-CMFatigue Cf alpha Cd` (Coffin-Manson constant, exponent, strength-degradation
    /// constant); OpenSees's default `0 -4.46 0` turns fatigue off.
    pub fatigue: [f64; 3],
    /// `-MPCurveParams R1 R2 R3` (default `1/3 18 4`).
    pub mp_curve: [f64; 3],
    /// `-IsoHard a1 limit` (default `0 0.01`: no isotropic hardening).
    pub iso_hard: [f64; 2],
}

impl Default for ReinforcingSteelOptions {
    fn default() -> Self {
        Self {
            buckling: Buckling::None,
            fatigue: [0.0, -4.46, 0.0],
            mp_curve: [1.0 / 3.0, 18.0, 4.0],
            iso_hard: [0.0, 0.01],
        }
    }
}

/// History of one state (OpenSees's trial and committed members), natural strain and stress.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    /// `TBranchNum`: 0 virgin, 1 tension and 2 compression envelope, 3 .. 20 cyclic branches,
    /// -1 failed.
    branch: i32,
    eo_p: f64,
    eo_n: f64,
    emax: f64,
    emin: f64,
    abs_max: f64,
    abs_min: f64,
    cum_plastic: f64,
    backbone: Backbone,
    /// Plastic strain of each half cycle (`T_ePlastic`).
    plastic: [f64; SLOTS],
    /// Accumulated fatigue damage.
    fatigue: f64,
    /// The current branch (`TR, Tfch, ...`).
    curve: Curve,
    /// The remembered branches (`CR[], Cfch[], ...`).
    memory: [Curve; SLOTS],
    /// The reversal strain of the inner loops (`re`).
    re: f64,
    /// Dhakal-Maekawa's back stress (`BackStress`).
    back_stress: f64,
    failed: bool,
    /// Engineering strain (the input), stress and tangent, with buckling and fatigue.
    strain: f64,
    stress: f64,
    tangent: f64,
    /// Natural strain, stress and tangent of the unbuckled bar.
    nat_strain: f64,
    nat_stress: f64,
    nat_tangent: f64,
}

/// The OpenSees `ReinforcingSteel` material: `uniaxialMaterial ReinforcingSteel fy fu Es Esh
/// esh eult <-GABuck lsr beta r gamma> <-DMBuck lsr alpha> <-CMFatigue Cf alpha Cd>
/// <-MPCurveParams R1 R2 R3> <-IsoHard a1 limit>`.
///
/// Works in natural (true) stress and strain: the backbone of yield `fy`, hardening from
/// `esh` with slope `Esh` to the ultimate `(eult, fu)`; cyclic branches are Menegotto-Pinto
/// curves with Dodd-Cooke unloading moduli, remembering up to 20 branches of nested loops.
/// Buckling scales the compressive stress, Coffin-Manson fatigue (accumulated over the plastic
/// half cycles) degrades the strength and fails the bar (zero stress thereafter). The rules
/// follow OpenSees's `ReinforcingSteel.cpp` step for step.
///
/// Each trial starts from the committed state; OpenSees keeps a few members (the loop
/// reversal strain, the Dhakal back stress, bar failure) through a revert, which only differs
/// after a trial that is discarded. `tangent()` with buckling is OpenSees's: the unbuckled
/// tangent plus the buckled stress's strain derivative at the fixed unbuckled stress.
#[derive(Clone, Debug, PartialEq)]
pub struct ReinforcingSteel {
    bar: Bar,
    buckling: Buckling,
    /// Coffin-Manson `Cf`, `1 / alpha` and the degradation factor (`Fat1, Fat2, Deg1`).
    fat1: f64,
    fat2: f64,
    deg1: f64,
    rc: [f64; 3],
    a1: f64,
    hard_limit: f64,
    state: Committed<State>,
}

impl ReinforcingSteel {
    /// The bar without buckling, fatigue or isotropic hardening: yield `fy > 0`, ultimate
    /// `fu > fy`, moduli `es > 0` and `esh > 0`, hardening strain `eps_sh > fy / es`, ultimate
    /// strain `eps_ult > eps_sh`.
    pub fn new(
        fy: f64,
        fu: f64,
        es: f64,
        esh: f64,
        eps_sh: f64,
        eps_ult: f64,
    ) -> Result<Self, MaterialError> {
        Self::with_options(
            fy,
            fu,
            es,
            esh,
            eps_sh,
            eps_ult,
            ReinforcingSteelOptions::default(),
        )
    }

    /// The bar with OpenSees's optional behaviour.
    pub fn with_options(
        fy: f64,
        fu: f64,
        es: f64,
        esh: f64,
        eps_sh: f64,
        eps_ult: f64,
        o: ReinforcingSteelOptions,
    ) -> Result<Self, MaterialError> {
        let fy = positive(NAME, "fy", fy)?;
        let fu = require(NAME, "fu", fu, fu > fy, "must exceed fy")?;
        let es = positive(NAME, "Es", es)?;
        let esh = positive(NAME, "Esh", esh)?;
        let eps_sh = require(
            NAME,
            "esh",
            eps_sh,
            eps_sh > fy / es,
            "must exceed the yield strain fy / Es",
        )?;
        let eps_ult = require(NAME, "eult", eps_ult, eps_ult > eps_sh, "must exceed esh")?;
        let buckling = match o.buckling {
            Buckling::None => Buckling::None,
            Buckling::Gomes {
                slenderness,
                reduction,
                gamma,
            } => Buckling::Gomes {
                slenderness: finite(NAME, "lsr", slenderness)?,
                reduction: finite(NAME, "r", reduction)?.clamp(0.0, 1.0),
                gamma: require(NAME, "gamma", gamma, gamma > -1.0, "must be > -1")?,
            },
            Buckling::Dhakal { slenderness, alpha } => Buckling::Dhakal {
                slenderness: finite(NAME, "lsr", slenderness)?,
                alpha: require(
                    NAME,
                    "alpha",
                    alpha,
                    (0.75..=1.0).contains(&alpha),
                    "must lie in [0.75, 1] (OpenSees)",
                )?,
            },
        };
        let [cf, alpha, cd] = o.fatigue;
        for (v, n) in [(cf, "Cf"), (alpha, "alpha"), (cd, "Cd")] {
            finite(NAME, n, v)?;
        }
        let (fat1, fat2, deg1) = if cf == 0.0 || alpha == 0.0 {
            (9.9e30, 1.0, 0.0)
        } else {
            if cf < 0.0 {
                return Err(invalid(NAME, "Cf", cf, "must be > 0 (or 0: no fatigue)"));
            }
            let deg1 = if cd != 0.0 {
                (cf / cd).powf(1.0 / alpha)
            } else {
                0.0
            };
            (cf, 1.0 / alpha, deg1)
        };
        for (v, n) in o.mp_curve.iter().zip(["R1", "R2", "R3"]) {
            finite(NAME, n, *v)?;
        }
        let a1 = require(
            NAME,
            "a1",
            o.iso_hard[0],
            o.iso_hard[0] >= 0.0,
            "must be >= 0",
        )?;
        let hard_limit = require(
            NAME,
            "limit",
            o.iso_hard[1],
            o.iso_hard[1] > 0.0 && o.iso_hard[1] <= 1.0,
            "must lie in (0, 1]",
        )?;
        let eyp = (1.0 + fy / es).ln();
        let fyp = fy * (1.0 + fy / es);
        let bar = Bar {
            eyp,
            fyp,
            esp: fyp / eyp,
            esup: (1.0 + eps_ult).ln(),
            big_esup: fu * (1.0 + eps_ult),
            esh_modulus: esh,
            esh: eps_sh,
        };
        let mut m = Self {
            bar,
            buckling,
            fat1,
            fat2,
            deg1,
            rc: o.mp_curve,
            a1,
            hard_limit,
            state: Committed::new(virgin(&bar)),
        };
        m.state = Committed::new(m.virgin());
        Ok(m)
    }

    fn virgin(&self) -> State {
        virgin(&self.bar)
    }

    /// `getPlasticStrain`: the plastic part of a half-cycle strain excursion.
    fn plastic_strain(&self, ehalf: f64, amplitude: f64) -> f64 {
        let p = ehalf.abs() - (amplitude / self.bar.esp).abs();
        if p > 0.0 {
            p
        } else {
            0.0
        }
    }

    /// Coffin-Manson damage of one half cycle.
    fn damage(&self, plastic: f64) -> f64 {
        (plastic / self.fat1).powf(self.fat2)
    }

    /// The buckled natural stress at `e` for the unbuckled `fs` (`Buckled_stress_Gomes`,
    /// `Buckled_stress_Dhakal`).
    fn buckled(&self, t: &State, e: f64, fs: f64) -> f64 {
        let bar = &self.bar;
        let e_cross = t.emax - t.backbone.fsup() / bar.esp;
        match self.buckling {
            Buckling::None => fs,
            Buckling::Gomes { slenderness, .. } | Buckling::Dhakal { slenderness, .. }
                if slenderness <= 0.0 =>
            {
                fs
            }
            Buckling::Gomes {
                slenderness,
                reduction,
                gamma,
            } => {
                if e >= e_cross {
                    return fs;
                }
                let dft = 0.25;
                let fs_buck = (32.0 / (e_cross - e)).sqrt() / (9.42477796076938 * slenderness);
                let diff = (fs_buck - 1.0).abs();
                let beta = if diff <= dft {
                    1.0 - 0.1 * (dft - diff) / dft
                } else {
                    1.0
                };
                let factor = fs_buck.min(1.0) * beta * (1.0 - reduction) + reduction;
                let fsup = t.backbone.fsup();
                fsup * gamma - (factor + gamma) * (fsup * gamma - fs) / (1.0 + gamma)
            }
            Buckling::Dhakal { slenderness, alpha } => {
                let x = e - e_cross;
                if x >= -bar.eyp {
                    return fs;
                }
                let root = (bar.fyp / bar.esp * 2000.0).sqrt();
                let e_star = -(55.0 - 2.3 * root * slenderness).max(7.0) * bar.eyp;
                let f_star_l = t.backbone.stress(bar, e_star);
                let f_star =
                    (f_star_l * alpha * (1.1 - 0.016 * root * slenderness)).min(-0.2 * bar.fyp);
                let average = |f: f64| {
                    if x >= e_star {
                        f * (1.0 - (1.0 - f_star / f_star_l) * (x + bar.eyp) / (e_star + bar.eyp))
                    } else {
                        (f * (f_star - 0.02 * bar.esp * (x - e_star)) / f_star_l)
                            .min(-0.2 * bar.fyp)
                    }
                };
                if t.branch % 4 > 1 {
                    average(fs)
                } else {
                    let fa = t.curve.fa;
                    let back = t.back_stress;
                    back - (back - fs) * (back - average(fa)) / (back - fa)
                }
            }
        }
    }

    /// The engineering stress and tangent of the natural state, with buckling and fatigue
    /// (`getStress`, `getTangent`, `scalefactor`); marks the bar failed when the fatigue
    /// strength is spent.
    fn finish(&self, t: &mut State) {
        if t.failed {
            (t.stress, t.tangent) = (0.0, 0.0);
            return;
        }
        let bar = &self.bar;
        let s = t.nat_strain;
        if let Buckling::Dhakal { slenderness, .. } = self.buckling {
            let e_cross = t.emax - t.backbone.fsup() / bar.esp;
            let probes = [s, s + BUCKLE_H, s - BUCKLE_H];
            if slenderness > 0.0
                && (t.branch == 4 || t.branch == 5)
                && probes.iter().any(|&e| e - e_cross < -bar.eyp)
            {
                t.back_stress = t.curve.stress(e_cross - bar.eyp);
            }
        }
        let mut sf = 1.0 - self.deg1 * t.fatigue;
        if t.fatigue > 1.0 {
            sf -= (t.fatigue - 1.0) / 0.04;
        }
        if sf < 0.0 {
            t.failed = true;
            t.branch = -1;
            (t.stress, t.tangent) = (0.0, 0.0);
            return;
        }
        let stress = self.buckled(t, s, t.nat_stress);
        let tangent = match self.buckling {
            Buckling::None => t.nat_tangent,
            _ => {
                t.nat_tangent
                    + (self.buckled(t, s + BUCKLE_H, t.nat_stress)
                        - self.buckled(t, s - BUCKLE_H, t.nat_stress))
                        / 0.0001
            }
        };
        let x = s.exp();
        t.stress = stress * sf / x;
        t.tangent = (tangent - t.nat_stress) * sf / (x * x);
    }
}

/// The virgin history of `bar`.
fn virgin(bar: &Bar) -> State {
    State {
        branch: 0,
        eo_p: 0.0,
        eo_n: 0.0,
        emax: 0.0,
        emin: 0.0,
        abs_max: 0.0,
        abs_min: 0.0,
        cum_plastic: 0.0,
        backbone: Backbone::default().with_factor(bar, 1.0),
        plastic: [0.0; SLOTS],
        fatigue: 0.0,
        curve: Curve::default(),
        memory: [Curve::default(); SLOTS],
        re: 0.0,
        back_stress: 0.0,
        failed: false,
        strain: 0.0,
        stress: 0.0,
        tangent: bar.esp,
        nat_strain: 0.0,
        nat_stress: 0.0,
        nat_tangent: bar.esp,
    }
}

impl UniaxialMaterial for ReinforcingSteel {
    seisfe_kernel::serde_state!(state);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        if strain < -0.95 {
            return Err(MaterialError::Other {
                material: NAME,
                message: format!("trial strain {strain} below -0.95 (OpenSees's limit)"),
            });
        }
        let c = *self.state.committed();
        let mut t = c;
        t.backbone = c.backbone.with_factor(&self.bar, c.backbone.factor);
        if t.branch > 2 {
            t.curve = t.memory[slot(t.branch)];
        }
        t.strain = strain;
        t.nat_strain = (1.0 + strain).ln();
        let mut status = 0;
        if t.nat_strain != c.nat_strain {
            if t.branch == 0 {
                if t.nat_strain > 0.0 {
                    t.branch = 1;
                }
                if t.nat_strain < 0.0 {
                    t.branch = 2;
                }
            }
            status = Trial {
                m: self,
                t: &mut t,
                c_strain: c.nat_strain,
                c_stress: c.nat_stress,
            }
            .drive();
        }
        self.finish(&mut t);
        self.state.set(t);
        if status != 0 {
            return Err(MaterialError::NotConverged {
                material: NAME,
                iterations: 50,
                residual: f64::from(-status),
            });
        }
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
    /// OpenSees's `getInitialTangent`: the natural elastic modulus `fyp / eyp`.
    fn initial_tangent(&self) -> f64 {
        self.bar.esp
    }
    fn commit(&mut self) {
        let t = self.state.trial_mut();
        if t.branch > 2 {
            t.memory[slot(t.branch)] = t.curve;
        }
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
    }
    fn revert_to_start(&mut self) {
        self.state.revert_to_start(self.virgin());
    }
}
