//! The modified Ibarra-Medina-Krawinkler deterioration model with peak-oriented hysteresis
//! (OpenSees `ModIMKPeakOriented`, Lignos and Krawinkler 2011, with Ribeiro and Barbosa's
//! `nFactor` of 2013).

use super::committed::Committed;
use crate::validate::{invalid, negative, non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "ModIMKPeakOriented";

/// OpenSees's tangent on the residual and failed branches.
const FLAT: f64 = 1.0e-7;

/// A force OpenSees leaves undefined (an envelope of NaN parameters): refused by `set_trial`.
const UNDEFINED: (f64, f64) = (f64::NAN, f64::NAN);

/// The parameters of `uniaxialMaterial ModIMKPeakOriented`, in OpenSees's order and with its
/// meaning (`_pos`/`_neg` the two loading directions; negative-direction values as OpenSees
/// takes them: `my_neg < 0`, all rotations positive).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImkParameters {
    /// Elastic stiffness `Ke`.
    pub ke: f64,
    /// Strain-hardening ratios `alphaPos`, `alphaNeg` (of `Ke`).
    pub alpha_pos: f64,
    /// See `alpha_pos`.
    pub alpha_neg: f64,
    /// Yield strengths `My_pos > 0`, `My_neg < 0`.
    pub my_pos: f64,
    /// See `my_pos`.
    pub my_neg: f64,
    /// Cyclic deterioration parameters `Lamda_S, Lamda_C, Lamda_A, Lamda_K` (0: none) for
    /// strength, post-capping strength, accelerated reloading and unloading stiffness.
    pub lambda: [f64; 4],
    /// Their exponents `c_S, c_C, c_A, c_K`.
    pub c: [f64; 4],
    /// Pre-capping plastic deformations `theta_p_pos`, `theta_p_neg` (both >= 0).
    pub theta_p_pos: f64,
    /// See `theta_p_pos`.
    pub theta_p_neg: f64,
    /// Post-capping deformations `theta_pc_pos`, `theta_pc_neg` (> 0).
    pub theta_pc_pos: f64,
    /// See `theta_pc_pos`.
    pub theta_pc_neg: f64,
    /// Residual strength ratios `Res_pos`, `Res_neg` (of `My`).
    pub res_pos: f64,
    /// See `res_pos`.
    pub res_neg: f64,
    /// Ultimate deformations `theta_u_pos`, `theta_u_neg` (> 0; the material fails beyond).
    pub theta_u_pos: f64,
    /// See `theta_u_pos`.
    pub theta_u_neg: f64,
    /// Rates of cyclic deterioration `D_pos`, `D_neg`.
    pub d_pos: f64,
    /// See `d_pos`.
    pub d_neg: f64,
    /// Elastic stiffness amplification `nFactor` (0 in OpenSees when omitted).
    pub n_factor: f64,
}

/// All history variables of OpenSees's implementation (its names in comments).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    d: f64,
    f: f64,
    ek: f64,
    tangent: f64,
    /// `Unl`, `kon` (0: virgin, 1: loading, 2: unloading), `flagStop`, `flagdeg`.
    unl: bool,
    kon: u8,
    stop: bool,
    deg: bool,
    dmax: f64,
    dmin: f64,
    fmax: f64,
    fmin: f64,
    fy_pos: f64,
    fy_neg: f64,
    dlst_pos: f64,
    dlst_neg: f64,
    flst_pos: f64,
    flst_neg: f64,
    sn: f64,
    sp: f64,
    /// `Enrgc`, `Enrgtot` and the reference energies `Enrgts, Enrgtd, Enrgtk, Enrgta`.
    e_cycle: f64,
    e_total: f64,
    e_s: f64,
    e_d: f64,
    e_k: f64,
    e_a: f64,
    cap_slope_pos: f64,
    cap_slope_neg: f64,
    f_cap_ref_pos: f64,
    f_cap_ref_neg: f64,
    ek_unload: f64,
    cp_pos: f64,
    cp_neg: f64,
    ek_hard_pos: f64,
    ek_hard_neg: f64,
    ek_prev: f64,
    ke: f64,
    alpha_neg: f64,
    alpha_pos: f64,
    prod_beta: f64,
}

/// One side of the backbone as OpenSees's `envelPosCap2` / `envelNegCap2` take it.
struct Envelope {
    fy: f64,
    alpha: f64,
    alpha_cap: f64,
    cap: f64,
    stiffness: f64,
    my: f64,
    res: f64,
    fracture: f64,
}

impl Envelope {
    /// The positive backbone at `d` (may clip `d` to the fracture deformation and stop).
    fn positive(&self, d: &mut f64, stop: &mut bool) -> Option<(f64, f64)> {
        let (k, cap) = (self.stiffness, self.cap);
        let dy = self.fy / k;
        let (f, ek);
        if dy <= cap {
            let res = self.res * self.my;
            let rcap = self.fy + self.alpha * k * (cap - dy);
            let dres = cap + (res - rcap) / (self.alpha_cap * k);
            if *d < 0.0 {
                (f, ek) = (0.0, FLAT);
            } else if *d <= dy {
                (f, ek) = (k * *d, k);
            } else if *d <= cap {
                ek = k * self.alpha;
                f = self.fy + ek * (*d - dy);
            } else if *d <= dres {
                ek = self.alpha_cap * k;
                f = rcap + ek * (*d - cap);
            } else {
                (f, ek) = (res + *d * FLAT, FLAT);
            }
        } else if dy > cap {
            let rcap = k * cap;
            let res = self.res * rcap;
            let dres = cap + (res - rcap) / (self.alpha_cap * k);
            if *d < 0.0 {
                (f, ek) = (0.0, FLAT);
            } else if *d <= cap {
                (f, ek) = (k * *d, k);
            } else if *d <= dres {
                ek = self.alpha_cap * k;
                f = rcap + ek * (*d - cap);
            } else {
                (f, ek) = (res + *d * FLAT, FLAT);
            }
        } else {
            return None;
        }
        if *d >= self.fracture {
            *d = self.fracture;
            *stop = true;
            return Some((1.0e-10, FLAT));
        }
        Some((f, ek))
    }

    /// The negative backbone at `d` (`fy`, `cap`, `fracture` negative).
    fn negative(&self, d: &mut f64, stop: &mut bool) -> Option<(f64, f64)> {
        let (k, cap) = (self.stiffness, self.cap);
        let dy = self.fy / k;
        let (f, ek);
        if dy >= cap {
            let res = self.res * self.my;
            let rcap = self.fy + self.alpha * k * (cap - dy);
            let dres = cap + (res - rcap) / (self.alpha_cap * k);
            if *d > 0.0 {
                (f, ek) = (0.0, FLAT);
            } else if *d >= dy {
                (f, ek) = (k * *d, k);
            } else if *d >= cap {
                ek = k * self.alpha;
                f = self.fy + ek * (*d - dy);
            } else if *d >= dres {
                ek = k * self.alpha_cap;
                f = rcap + ek * (*d - cap);
            } else {
                (f, ek) = (res + FLAT * *d, FLAT);
            }
        } else if dy < cap {
            let rcap = k * cap;
            let res = self.res * rcap;
            let dres = cap + (res - rcap) / (self.alpha_cap * k);
            if *d > 0.0 {
                (f, ek) = (0.0, FLAT);
            } else if *d >= cap {
                (f, ek) = (k * *d, k);
            } else if *d >= dres {
                ek = k * self.alpha_cap;
                f = rcap + ek * (*d - cap);
            } else {
                (f, ek) = (res + FLAT * *d, FLAT);
            }
        } else {
            return None;
        }
        if *d <= self.fracture {
            *d = self.fracture;
            *stop = true;
            return Some((1.0e-10, FLAT));
        }
        Some((f, ek))
    }
}

/// OpenSees `uniaxialMaterial ModIMKPeakOriented Ke alphaPos alphaNeg My_pos My_neg Lamda_S
/// Lamda_C Lamda_A Lamda_K c_S c_C c_A c_K theta_p_pos theta_p_neg theta_pc_pos theta_pc_neg
/// Res_pos Res_neg theta_u_pos theta_u_neg D_pos D_neg <nFactor>`.
///
/// Trilinear backbone (elastic, hardening `alpha Ke` to the capping point at `theta_p`,
/// post-capping slope to the residual `Res My`, failure at `theta_u`); peak-oriented reloading
/// toward the last excursion peak; Rahnama-Krawinkler energy-based cyclic deterioration of the
/// yield strength, the post-capping strength, the reloading target and the unloading stiffness:
/// `β_i = (E_i / (E_t - Σ E_j))^c`, `E_t = λ My` (Lignos and Krawinkler 2011, Eq. 1; `2 λ_K
/// My` for the unloading stiffness). With `nFactor > 0` the elastic stiffness is `(1 + n) Ke`
/// and the slopes are modified as in Ibarra and Krawinkler (2005) for a spring in series with
/// an elastic member. OpenSees's algorithm in every branch, including its small offsets
/// (`1e-10`), the `1e-7` tangent on the residual and failed branches and its test
/// `E_total >= E_C && λ_C == 0` for a full post-capping deterioration. A NaN deterioration
/// factor (a negative energy ratio to a non-integer power) propagates as in OpenSees (the
/// material then follows its backbone); where OpenSees's force would be undefined (an
/// envelope of NaN parameters), `set_trial` returns `MaterialError::NonFinite`.
#[derive(Clone, Debug, PartialEq)]
pub struct ModIMKPeakOriented {
    p: ImkParameters,
    state: Committed<State>,
    /// OpenSees's `commitCalledOnce`: a zero strain step is skipped only after a commit.
    committed_once: bool,
}

impl ModIMKPeakOriented {
    /// Validates the parameters (`ke > 0`, `my_pos > 0 > my_neg`, `theta_pc, theta_u > 0`,
    /// `theta_p, lambda, c, res, D, nFactor >= 0`).
    pub fn new(p: ImkParameters) -> Result<Self, MaterialError> {
        positive(NAME, "Ke", p.ke)?;
        for (name, v) in [("alphaPos", p.alpha_pos), ("alphaNeg", p.alpha_neg)] {
            require(NAME, name, v, (0.0..1.0).contains(&v), "must lie in [0, 1)")?;
        }
        positive(NAME, "My_pos", p.my_pos)?;
        negative(NAME, "My_neg", p.my_neg)?;
        for (name, v) in ["Lamda_S", "Lamda_C", "Lamda_A", "Lamda_K"]
            .iter()
            .zip(p.lambda)
        {
            non_negative(NAME, name, v)?;
        }
        for (name, v) in ["c_S", "c_C", "c_A", "c_K"].iter().zip(p.c) {
            non_negative(NAME, name, v)?;
        }
        non_negative(NAME, "theta_p_pos", p.theta_p_pos)?;
        non_negative(NAME, "theta_p_neg", p.theta_p_neg)?;
        positive(NAME, "theta_pc_pos", p.theta_pc_pos)?;
        positive(NAME, "theta_pc_neg", p.theta_pc_neg)?;
        non_negative(NAME, "Res_pos", p.res_pos)?;
        non_negative(NAME, "Res_neg", p.res_neg)?;
        positive(NAME, "theta_u_pos", p.theta_u_pos)?;
        positive(NAME, "theta_u_neg", p.theta_u_neg)?;
        non_negative(NAME, "D_pos", p.d_pos)?;
        non_negative(NAME, "D_neg", p.d_neg)?;
        non_negative(NAME, "nFactor", p.n_factor)?;
        if p.my_pos / p.ke >= p.theta_u_pos {
            return Err(invalid(
                NAME,
                "theta_u_pos",
                p.theta_u_pos,
                "must exceed the yield deformation My_pos / Ke",
            ));
        }
        let virgin = Self::virgin(&p);
        Ok(Self {
            p,
            state: Committed::new(virgin),
            committed_once: false,
        })
    }

    /// The state before the first trial (OpenSees's `revertToStart`; the first trial
    /// initializes the rest, as OpenSees's `kon == 0` branch).
    fn virgin(p: &ImkParameters) -> State {
        let ke = p.ke * (1.0 + p.n_factor);
        State {
            d: 0.0,
            f: 0.0,
            ek: 0.0,
            tangent: ke,
            unl: true,
            kon: 0,
            stop: false,
            deg: false,
            dmax: p.my_pos / ke,
            dmin: p.my_neg / ke,
            fmax: p.my_pos,
            fmin: p.my_neg,
            fy_pos: p.my_pos,
            fy_neg: p.my_neg,
            dlst_pos: p.my_pos / ke,
            dlst_neg: p.my_neg / ke,
            flst_pos: p.my_pos,
            flst_neg: p.my_neg,
            sn: 0.0,
            sp: 0.0,
            e_cycle: 0.0,
            e_total: 0.0,
            e_s: 0.0,
            e_d: 0.0,
            e_k: 0.0,
            e_a: 0.0,
            cap_slope_pos: 0.0,
            cap_slope_neg: 0.0,
            f_cap_ref_pos: 0.0,
            f_cap_ref_neg: 0.0,
            ek_unload: ke,
            cp_pos: 0.0,
            cp_neg: 0.0,
            ek_hard_pos: 0.0,
            ek_hard_neg: 0.0,
            ek_prev: 0.0,
            ke,
            alpha_neg: 0.0,
            alpha_pos: 0.0,
            prod_beta: 1.0,
        }
    }

    /// OpenSees's initialization on the first trial (`kon == 0`).
    fn initialize(&self, t: &mut State, delta: f64) {
        let p = &self.p;
        let n = p.n_factor;
        t.ke = p.ke * (1.0 + n);
        let ke = t.ke;
        t.alpha_neg = p.alpha_neg / (1.0 + n * (1.0 - p.alpha_neg));
        t.alpha_pos = p.alpha_pos / (1.0 + n * (1.0 - p.alpha_pos));
        t.ek_hard_pos = ke * t.alpha_pos;
        t.ek_hard_neg = ke * t.alpha_neg;
        t.e_s = p.lambda[0] * p.my_pos;
        t.e_k = 2.0 * p.lambda[3] * p.my_pos;
        t.e_a = p.lambda[2] * p.my_pos;
        t.e_d = p.lambda[1] * p.my_pos;
        t.e_total = 0.0;
        t.e_cycle = 0.0;
        t.dmax = p.my_pos / ke;
        t.dmin = p.my_neg / ke;
        t.ek_prev = ke;
        t.ek_unload = ke;
        t.fy_pos = p.my_pos;
        t.fy_neg = p.my_neg;
        t.cp_pos = p.my_pos / ke + p.theta_p_pos;
        t.cp_neg = p.my_neg / ke + (-p.theta_p_neg);
        let f_peak_pos = p.my_pos + t.ek_hard_pos * p.theta_p_pos;
        let f_peak_neg = p.my_neg + t.ek_hard_neg * (-p.theta_p_neg);
        let slope = -f_peak_pos / (p.theta_pc_pos * p.ke);
        t.cap_slope_pos = slope / (1.0 + n * (1.0 - slope));
        let slope = f_peak_neg / (p.theta_pc_neg * p.ke);
        t.cap_slope_neg = slope / (1.0 + n * (1.0 - slope));
        t.f_cap_ref_pos = -t.cap_slope_pos * ke * (p.theta_p_pos + p.my_pos / ke) + f_peak_pos;
        t.f_cap_ref_neg = -t.cap_slope_neg * ke * (-p.theta_p_neg + p.my_neg / ke) + f_peak_neg;
        t.fmin = p.my_neg;
        t.fmax = p.my_pos;
        t.deg = false;
        t.stop = false;
        t.dlst_neg = p.my_neg / ke;
        t.dlst_pos = p.my_pos / ke;
        t.flst_neg = p.my_neg;
        t.flst_pos = p.my_pos;
        t.tangent = ke;
        t.ek = 0.0;
        t.sp = 0.0;
        t.f = 0.0;
        t.sn = 0.0;
        t.unl = true;
        t.prod_beta = 1.0;
        t.kon = if delta >= 0.0 { 1 } else { 2 };
    }

    fn pos_envelope(&self, t: &State) -> Envelope {
        Envelope {
            fy: t.fy_pos,
            alpha: t.alpha_pos,
            alpha_cap: t.cap_slope_pos,
            cap: t.cp_pos,
            stiffness: t.ke,
            my: self.p.my_pos,
            res: self.p.res_pos,
            fracture: self.p.theta_u_pos,
        }
    }

    fn neg_envelope(&self, t: &State) -> Envelope {
        Envelope {
            fy: t.fy_neg,
            alpha: t.alpha_neg,
            alpha_cap: t.cap_slope_neg,
            cap: t.cp_neg,
            stiffness: t.ke,
            my: self.p.my_neg,
            res: self.p.res_neg,
            fracture: -self.p.theta_u_neg,
        }
    }

    /// The unloading stiffness after a reversal (Eq. 1 with `λ_K`; OpenSees's `betak`).
    fn degrade_unloading(&self, t: &mut State) {
        let p = &self.p;
        if p.lambda[3] != 0.0 {
            let mut beta = ((t.e_cycle - t.rse()) / (t.e_k - (t.e_total - t.rse()))).powf(p.c[3]);
            if t.e_total - t.rse() >= t.e_k {
                beta = 1.0;
            }
            let n = p.n_factor;
            let kept = t.prod_beta * (1.0 - beta);
            t.ek_unload = t.ke * (kept / (1.0 + n * (1.0 - kept)));
            t.prod_beta *= 1.0 - beta;
        }
    }

    /// One trial from the committed state (OpenSees's `setTrialStrain`).
    fn determine(&self, strain: f64) -> State {
        let mut t = *self.state.committed();
        let mut d = strain;
        let delta = d - t.d;
        t.deg = false;
        if t.kon == 0 {
            self.initialize(&mut t, delta);
        }
        let (f, ek);
        if !t.stop {
            let f_prev = t.f;
            (f, ek) = if delta >= 0.0 {
                self.load_positive(&mut t, &mut d, delta)
            } else {
                self.load_negative(&mut t, &mut d, delta)
            };
            let energy = 0.5 * (f + f_prev) * delta;
            t.e_cycle += energy;
            t.e_total += energy;
            if f * f_prev < 0.0
                && ((f_prev > 0.0 && t.dmax > t.fy_pos / t.ke)
                    || (f_prev < 0.0 && t.dmin < t.fy_neg / t.ke))
            {
                t.deg = true;
            }
            if t.deg {
                self.deteriorate(&mut t, delta);
            }
        } else {
            (f, ek) = (0.0, 0.0);
        }
        t.d = d;
        t.f = f;
        t.ek_prev = ek;
        t.ek = ek;
        t.tangent = ek;
        t
    }

    /// `deltaD >= 0`: reloading / loading toward the positive side.
    fn load_positive(&self, t: &mut State, d: &mut f64, delta: f64) -> (f64, f64) {
        let p = &self.p;
        let (d_prev, f_prev) = (t.d, t.f);
        if t.kon == 2 {
            t.kon = 1;
            t.unl = false;
            let a2 = t.e_k - (t.e_total - t.rse());
            if a2 < 0.0 && t.e_k != 0.0 {
                t.stop = true;
            }
            if p.lambda[3] != 0.0 {
                self.degrade_unloading(t);
                if t.ek_unload <= t.ek_hard_neg {
                    t.stop = true;
                }
            }
            if f_prev < 0.0 {
                let tst = d_prev - f_prev / t.ek_unload;
                if (t.dmax - p.my_pos / t.ke).abs() >= 1.0e-10 && tst.abs() <= 1.0e-10 {
                    t.sn = 1.0e-9;
                } else {
                    t.sn = d_prev - f_prev / t.ek_unload;
                }
            }
            if (t.dmin - d_prev).abs() <= 1.0e-10 {
                t.sp = t.sn + 1.0e-10;
            }
        }
        let (f, mut ek);
        if *d >= t.dmax {
            (f, ek) = self
                .pos_envelope(t)
                .positive(d, &mut t.stop)
                .unwrap_or(UNDEFINED);
            t.dmax = *d;
            t.fmax = f;
            t.dlst_pos = t.dmax + 1.0e-10;
            t.flst_pos = f;
        } else if t.sn.abs() > 1.0e-10 {
            let env = self.pos_envelope(t);
            let mut dmax = t.dmax;
            // The tangent of this call is overwritten below, as in OpenSees.
            if let Some((f, _)) = env.positive(&mut dmax, &mut t.stop) {
                t.fmax = f;
            }
            t.dmax = dmax;
            if *d <= t.sn {
                ek = t.ek_unload;
                f = f_prev + ek * delta;
                if !t.unl && (ek - t.ek_prev).abs() > 1.0e-10 && d_prev != t.dmin {
                    t.dlst_neg = d_prev;
                    t.flst_neg = f_prev;
                }
            } else {
                ek = t.fmax / (t.dmax - t.sn);
                let mut f2 = ek * (*d - t.sn);
                if t.dlst_pos > t.sn && t.dlst_pos < t.dmax {
                    let ekc = t.flst_pos / (t.dlst_pos - t.sn);
                    if ekc > ek && t.flst_pos < t.fmax {
                        if *d < t.dlst_pos {
                            ek = t.flst_pos / (t.dlst_pos - t.sn);
                            f2 = ek * (*d - t.sn);
                        } else {
                            ek = (t.fmax - t.flst_pos) / (t.dmax - t.dlst_pos);
                            f2 = t.flst_pos + ek * (*d - t.dlst_pos);
                        }
                    }
                }
                let f1 = f_prev + t.ek_unload * delta;
                f = if f1 < f2 { f1 } else { f2 };
                if (f - f1).abs() < 1.0e-10 {
                    ek = t.ek_unload;
                }
            }
        } else if *d > 0.0 {
            (f, ek) = self
                .pos_envelope(t)
                .positive(d, &mut t.stop)
                .unwrap_or(UNDEFINED);
        } else {
            (f, ek) = self
                .neg_envelope(t)
                .negative(d, &mut t.stop)
                .unwrap_or(UNDEFINED);
        }
        (f, ek)
    }

    /// `deltaD < 0`: unloading / loading toward the negative side.
    fn load_negative(&self, t: &mut State, d: &mut f64, delta: f64) -> (f64, f64) {
        let p = &self.p;
        let (d_prev, f_prev) = (t.d, t.f);
        if t.kon == 1 {
            t.kon = 2;
            t.unl = false;
            if p.lambda[3] != 0.0 {
                self.degrade_unloading(t);
                if t.ek_unload <= t.ek_hard_pos {
                    t.stop = true;
                }
            }
            if f_prev > 0.0 {
                let tst = d_prev - f_prev / t.ek_unload;
                if (t.dmin - p.my_neg / t.ke).abs() >= 1.0e-10 && tst.abs() <= 1.0e-10 {
                    t.sp = 1.0e-9;
                } else {
                    t.sp = d_prev - f_prev / t.ek_unload;
                }
            }
            if (t.dmax - d_prev).abs() <= 1.0e-10 {
                t.sn = t.sp - 1.0e-10;
            }
        }
        let (f, mut ek);
        if *d <= t.dmin {
            (f, ek) = self
                .neg_envelope(t)
                .negative(d, &mut t.stop)
                .unwrap_or(UNDEFINED);
            t.dmin = *d;
            t.fmin = f;
            t.dlst_neg = t.dmin - 1.0e-10;
            t.flst_neg = f;
        } else if t.sp.abs() > 1.0e-10 {
            let env = self.neg_envelope(t);
            let mut dmin = t.dmin;
            if let Some((f, _)) = env.negative(&mut dmin, &mut t.stop) {
                t.fmin = f;
            }
            t.dmin = dmin;
            if *d >= t.sp {
                ek = t.ek_unload;
                f = f_prev + ek * delta;
                if !t.unl && (ek - t.ek_prev).abs() > 1.0e-10 && d_prev != t.dmax {
                    t.dlst_pos = d_prev;
                    t.flst_pos = f_prev;
                }
            } else {
                ek = t.fmin / (t.dmin - t.sp);
                let mut f2 = ek * (*d - t.sp);
                if t.dlst_neg < t.sp && t.dlst_neg > t.dmin {
                    let ekc = t.flst_neg / (t.dlst_neg - t.sp);
                    if ekc > ek && t.flst_neg > t.fmin {
                        if *d > t.dlst_neg {
                            ek = t.flst_neg / (t.dlst_neg - t.sp);
                            f2 = ek * (*d - t.sp);
                        } else {
                            ek = (t.fmin - t.flst_neg) / (t.dmin - t.dlst_neg);
                            f2 = t.flst_neg + ek * (*d - t.dlst_neg);
                        }
                    }
                }
                let f1 = f_prev + t.ek_unload * delta;
                f = if f1 > f2 { f1 } else { f2 };
                if (f - f1).abs() < 1.0e-10 {
                    ek = t.ek_unload;
                }
            }
        } else if *d > 0.0 {
            (f, ek) = self
                .pos_envelope(t)
                .positive(d, &mut t.stop)
                .unwrap_or(UNDEFINED);
        } else {
            (f, ek) = self
                .neg_envelope(t)
                .negative(d, &mut t.stop)
                .unwrap_or(UNDEFINED);
        }
        (f, ek)
    }

    /// The cyclic deterioration at the end of an excursion (OpenSees's `flagdeg == 1` block).
    fn deteriorate(&self, t: &mut State, delta: f64) {
        let p = &self.p;
        let n = p.n_factor;
        let (mut beta_s, mut beta_a, mut beta_c) = (0.0, 0.0, 0.0);
        if t.e_total >= t.e_s && t.e_s != 0.0 {
            beta_s = 1.0;
        } else if t.e_total >= t.e_a && t.e_a != 0.0 {
            beta_a = 1.0;
        } else if t.e_total >= t.e_d && t.e_d == 0.0 {
            beta_c = 1.0;
        } else {
            let beta = |lambda: f64, reference: f64, c: f64| {
                let b: f64 = if lambda != 0.0 {
                    (t.e_cycle / (reference - t.e_total)).powf(c)
                } else {
                    0.0
                };
                if b.abs() >= 1.0 {
                    1.0
                } else {
                    b
                }
            };
            beta_s = beta(p.lambda[0], t.e_s, p.c[0]);
            beta_a = beta(p.lambda[2], t.e_a, p.c[2]);
            beta_c = beta(p.lambda[1], t.e_d, p.c[1]);
        }
        t.e_cycle = 0.0;
        // The member's values of a slope modified for nFactor (Ibarra-Krawinkler 2005).
        let member = |a: f64| a * (1.0 + n) / (1.0 + n * a);
        if delta < 0.0 {
            let dn = p.d_neg;
            t.fy_neg *= 1.0 - beta_s * dn;
            t.alpha_neg = t.alpha_neg * (1.0 + n) / (1.0 + n * t.alpha_neg);
            t.alpha_neg *= 1.0 - beta_s * dn;
            t.alpha_neg /= 1.0 + n * (1.0 - t.alpha_neg);
            t.f_cap_ref_neg *= 1.0 - beta_c * dn;
            let cap_m = member(t.cap_slope_neg) * p.ke;
            let alpha_m = member(t.alpha_neg) * p.ke;
            let c1 = t.f_cap_ref_neg / (p.ke - cap_m);
            let c2 = (t.f_cap_ref_neg + alpha_m * t.fy_neg / p.ke - t.fy_neg) / (alpha_m - cap_m);
            let cp_member = if c1 < c2 { c1 } else { c2 };
            if t.ke > p.ke {
                t.dmin += t.fmin / p.ke;
                t.dmin *= 1.0 + beta_a;
                let env = Envelope {
                    fy: t.fy_neg,
                    alpha: member(t.alpha_neg),
                    alpha_cap: member(t.cap_slope_neg),
                    cap: cp_member,
                    stiffness: p.ke,
                    my: p.my_neg,
                    res: p.res_neg,
                    fracture: -p.theta_u_neg,
                };
                let mut dmin = t.dmin;
                let (f_member, _) = env.negative(&mut dmin, &mut t.stop).unwrap_or(UNDEFINED);
                t.dmin = dmin - f_member / p.ke;
            } else {
                t.dmin *= 1.0 + beta_a;
            }
            let dy = t.fy_neg / t.ke;
            t.ek_hard_neg = t.alpha_neg * t.ke;
            let c1 = t.f_cap_ref_neg / (t.ke - t.cap_slope_neg * t.ke);
            let c2 = (t.f_cap_ref_neg + t.ek_hard_neg * dy - t.fy_neg)
                / (t.ek_hard_neg - t.cap_slope_neg * t.ke);
            t.cp_neg = if c1 < c2 { c1 } else { c2 };
        } else {
            let dp = p.d_pos;
            t.fy_pos *= 1.0 - beta_s * dp;
            t.alpha_pos = t.alpha_pos * (1.0 + n) / (1.0 + n * t.alpha_pos);
            t.alpha_pos *= 1.0 - beta_s * dp;
            t.alpha_pos /= 1.0 + n * (1.0 - t.alpha_pos);
            t.f_cap_ref_pos *= 1.0 - beta_c * dp;
            let cap_m = member(t.cap_slope_pos) * p.ke;
            let alpha_m = member(t.alpha_pos) * p.ke;
            let c1 = t.f_cap_ref_pos / (p.ke - cap_m);
            let c2 = (t.f_cap_ref_pos + alpha_m * t.fy_pos / p.ke - t.fy_pos) / (alpha_m - cap_m);
            let cp_member = if c1 > c2 { c1 } else { c2 };
            if t.ke > p.ke {
                t.dmax += t.fmax / p.ke;
                t.dmax *= 1.0 + beta_a;
                let env = Envelope {
                    fy: t.fy_pos,
                    alpha: member(t.alpha_pos),
                    alpha_cap: member(t.cap_slope_pos),
                    cap: cp_member,
                    stiffness: p.ke,
                    my: p.my_pos,
                    res: p.res_pos,
                    fracture: p.theta_u_pos,
                };
                let mut dmax = t.dmax;
                let (f_member, _) = env.positive(&mut dmax, &mut t.stop).unwrap_or(UNDEFINED);
                t.dmax = dmax - f_member / p.ke;
            } else {
                t.dmax *= 1.0 + beta_a;
            }
            let dy = t.fy_pos / t.ke;
            t.ek_hard_pos = t.alpha_pos * t.ke;
            let c1 = t.f_cap_ref_pos / (t.ke - t.cap_slope_pos * t.ke);
            let c2 = (t.f_cap_ref_pos + t.ek_hard_pos * dy - t.fy_pos)
                / (t.ek_hard_pos - t.cap_slope_pos * t.ke);
            t.cp_pos = if c1 > c2 { c1 } else { c2 };
        }
    }
}

impl State {
    /// Recoverable strain energy `RSE = f² / (2 k_unload)` at the committed force.
    fn rse(&self) -> f64 {
        0.5 * self.f * self.f / self.ek_unload
    }
}

impl UniaxialMaterial for ModIMKPeakOriented {
    seisfe_kernel::serde_state!(state, committed_once);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let c = self.state.committed();
        if (strain - c.d).abs() < 1.0e-18 && strain != 0.0 && self.committed_once {
            self.state.revert();
            return Ok(());
        }
        let t = self.determine(strain);
        check_finite(NAME, &[t.f, t.tangent])?;
        self.state.set(t);
        Ok(())
    }

    fn strain(&self) -> f64 {
        self.state.trial().d
    }
    fn stress(&self) -> f64 {
        self.state.trial().f
    }
    fn tangent(&self) -> f64 {
        self.state.trial().tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.state.trial().ke
    }
    fn commit(&mut self) {
        self.committed_once = true;
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
    }
    fn revert_to_start(&mut self) {
        self.committed_once = false;
        self.state.revert_to_start(Self::virgin(&self.p));
    }
}
