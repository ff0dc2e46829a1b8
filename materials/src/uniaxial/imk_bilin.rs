//! The modified Ibarra-Medina-Krawinkler model with bilinear hysteresis (OpenSees `IMKBilin`,
//! A. Elkady and D. Lignos's implementation, the "Nov22" code of OpenSees 3.7).

use crate::validate::{non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "IMKBilin";

/// OpenSees's tangent where the secant of a step is zero.
const ZERO_TANGENT: f64 = 1.0e-6;

/// One side of the current backbone in global signs (negative side negative): yield point,
/// capping point, residual strength, post-yield and post-capping slopes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Backbone {
    uy: f64,
    fy: f64,
    ucap: f64,
    fcap: f64,
    fres: f64,
    kp: f64,
    kpc: f64,
}

/// Where the material is (OpenSees's `Failure_State`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
enum Failure {
    /// 0: elastic.
    Elastic,
    /// 1: has yielded.
    Yielded,
    /// 2: has reached a residual branch.
    Residual,
    /// 3: strength lost in the positive direction.
    LostPositive,
    /// 4: strength lost in the negative direction.
    LostNegative,
    /// 5: strength lost in both.
    Lost,
}

/// History and response of one state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    pos: Backbone,
    neg: Backbone,
    u: f64,
    f: f64,
    k_unload: f64,
    /// Accumulated energy and its value at the start of the excursion.
    energy: f64,
    energy_start: f64,
    failure: Failure,
    on_backbone: bool,
    tangent: f64,
}

/// The input of one side (magnitudes): `[dp, dpc, du, Fy, FmaxFy, FresFy]`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Side {
    up: f64,
    upc: f64,
    uu: f64,
    fy: f64,
    fcap_fy: f64,
    fres_fy: f64,
}

impl Side {
    fn fcap(&self) -> f64 {
        self.fcap_fy * self.fy
    }
    /// `Kpc_0 = Fcap / dpc` (magnitude).
    fn kpc(&self) -> f64 {
        self.fcap() / self.upc
    }
    /// The virgin backbone, `sign` +1 or -1.
    fn virgin(&self, ke: f64, sign: f64) -> Backbone {
        let uy = self.fy / ke;
        let fcap = self.fcap();
        Backbone {
            uy: sign * uy,
            fy: sign * self.fy,
            ucap: sign * (uy + self.up),
            fcap: sign * fcap,
            fres: sign * (self.fy * self.fres_fy),
            kp: (fcap - self.fy) / self.up,
            kpc: -self.kpc(),
        }
    }
}

/// `(energy / left)^c` clamped to [0, 1] and whether it exceeded 1 (failure), as OpenSees; a
/// NaN power (a negative ratio to a non-integer `c`) counts as a negative ratio does for an
/// integer `c`: 0.
fn beta(energy: f64, left: f64, c: f64) -> (f64, bool) {
    let b = (energy / left).powf(c);
    if b.is_nan() {
        (0.0, false)
    } else {
        (b.clamp(0.0, 1.0), b > 1.0)
    }
}

/// OpenSees `uniaxialMaterial IMKBilin Ke dp_pos dpc_pos du_pos Fy_pos FmaxFy_pos FresFy_pos
/// dp_neg dpc_neg du_neg Fy_neg FmaxFy_neg FresFy_neg LamdaS LamdaC LamdaK Cs Cc Ck D_pos D_neg`
/// (negative-side values as magnitudes; OpenSees flips a negative sign).
///
/// Bilinear hysteresis bounded by the IMK backbone (elastic `Ke` to `Fy`, post-yield slope to
/// the capping point `Fmax` at `dp` beyond yield, post-capping slope `Fmax / dpc` down to the
/// residual `FresFy Fy`, failure at `du`). At each new excursion the yield strength, post-yield
/// slope and post-capping strength deteriorate by `(1 - β D)` with `β = (E_i / (λ Fy_pos -
/// E_total))^c` (Lignos and Krawinkler 2011, Eq. 1), at each reversal from the backbone the
/// unloading stiffness by `(1 - β_K)`; `β > 1` is a failure. The tangent is the secant of the
/// step (`1e-6` where that is zero), as in OpenSees; a zero step keeps the last tangent (here:
/// the committed one).
#[derive(Clone, Debug, PartialEq)]
pub struct IMKBilin {
    ke: f64,
    pos: Side,
    neg: Side,
    /// Reference energies `λ Fy_pos` for strength, post-capping strength and stiffness.
    reference: [f64; 3],
    c: [f64; 3],
    d: [f64; 2],
    trial: State,
    committed: State,
}

impl IMKBilin {
    /// `pos` and `neg`: `[dp, dpc, du, Fy, FmaxFy, FresFy]` (magnitudes); `lambda`: `[S, C,
    /// K]`; `c`: `[S, C, K]`; `d`: `[D_pos, D_neg]`.
    pub fn new(
        ke: f64,
        pos: [f64; 6],
        neg: [f64; 6],
        lambda: [f64; 3],
        c: [f64; 3],
        d: [f64; 2],
    ) -> Result<Self, MaterialError> {
        let ke = positive(NAME, "Ke", ke)?;
        let side = |v: [f64; 6], names: [&'static str; 6]| -> Result<Side, MaterialError> {
            Ok(Side {
                up: positive(NAME, names[0], v[0])?,
                upc: positive(NAME, names[1], v[1])?,
                uu: positive(NAME, names[2], v[2])?,
                fy: positive(NAME, names[3], v[3])?,
                fcap_fy: require(NAME, names[4], v[4], v[4] >= 1.0, "must be >= 1")?,
                fres_fy: require(
                    NAME,
                    names[5],
                    v[5],
                    (0.0..1.0).contains(&v[5]),
                    "must lie in [0, 1)",
                )?,
            })
        };
        let pos = side(
            pos,
            [
                "dp_pos",
                "dpc_pos",
                "du_pos",
                "Fy_pos",
                "FmaxFy_pos",
                "FresFy_pos",
            ],
        )?;
        let neg = side(
            neg,
            [
                "dp_neg",
                "dpc_neg",
                "du_neg",
                "Fy_neg",
                "FmaxFy_neg",
                "FresFy_neg",
            ],
        )?;
        for (name, v) in ["LamdaS", "LamdaC", "LamdaK"].iter().zip(lambda) {
            positive(NAME, name, v)?;
        }
        for (name, v) in ["Cs", "Cc", "Ck"].iter().zip(c) {
            non_negative(NAME, name, v)?;
        }
        non_negative(NAME, "D_pos", d[0])?;
        non_negative(NAME, "D_neg", d[1])?;
        let virgin = Self::virgin(ke, &pos, &neg);
        Ok(Self {
            ke,
            pos,
            neg,
            reference: lambda.map(|l| l * pos.fy),
            c,
            d,
            trial: virgin,
            committed: virgin,
        })
    }

    fn virgin(ke: f64, pos: &Side, neg: &Side) -> State {
        State {
            pos: pos.virgin(ke, 1.0),
            neg: neg.virgin(ke, -1.0),
            u: 0.0,
            f: 0.0,
            k_unload: ke,
            energy: 0.0,
            energy_start: 0.0,
            failure: Failure::Elastic,
            on_backbone: false,
            tangent: ke,
        }
    }

    /// The backbone of the new excursion (OpenSees's "update backbone curve"); `sign` +1 for
    /// the positive side.
    #[allow(clippy::too_many_arguments)]
    fn deteriorate(
        &self,
        b: &mut Backbone,
        input: &Side,
        sign: f64,
        d: f64,
        beta_s: f64,
        beta_c: f64,
        u_prev: f64,
        f_prev: f64,
        k_unload: f64,
    ) {
        let mut fcap_proj = b.fcap - b.kpc * b.ucap;
        b.fy *= 1.0 - beta_s * d;
        b.kp *= 1.0 - beta_s * d;
        fcap_proj *= 1.0 - beta_c * d;
        b.uy = b.fy / self.ke;
        let below = if sign > 0.0 {
            b.fy < b.fres
        } else {
            b.fy > b.fres
        };
        b.kpc = if below {
            0.0
        } else {
            -input.kpc() * (b.fy - b.fres) / (sign * input.fy - b.fres)
        };
        let fy_proj = b.fy - b.kp * b.uy;
        b.ucap = if b.kp <= b.kpc {
            0.0
        } else {
            (fcap_proj - fy_proj) / (b.kp - b.kpc)
        };
        b.fcap = fy_proj + b.kp * b.ucap;
        let candidate = (b.fcap - b.fres) / (b.ucap - u_prev - (b.fres - f_prev) / k_unload);
        let under = if sign > 0.0 {
            b.fcap < b.fres
        } else {
            b.fcap > b.fres
        };
        if under {
            b.fy = b.fres;
            b.fcap = b.fres;
            b.kp = 0.0;
            b.kpc = 0.0;
            b.uy = b.fy / self.ke;
            b.ucap = 0.0;
        } else if candidate > 0.0 && b.kp > candidate {
            b.kp = candidate;
        }
    }

    /// OpenSees's `setTrialStrain` from the committed state.
    fn determine(&self, strain: f64) -> State {
        let c = &self.committed;
        let mut t = *c;
        let (u_prev, f_prev) = (c.u, c.f);
        t.u = strain;
        let du = t.u - u_prev;
        if t.failure == Failure::Lost {
            t.f = 0.0;
        } else if du == 0.0 {
            t.f = f_prev;
        } else {
            let (mut beta_s, mut beta_c) = (0.0, 0.0);
            let (mut fail_s, mut fail_c, mut fail_k) = (false, false, false);
            if (t.on_backbone && f_prev * du < 0.0)
                || (t.on_backbone && f_prev == 0.0 && u_prev * du <= 0.0)
            {
                // A reversal from the backbone: deteriorate the unloading stiffness.
                t.on_backbone = false;
                let recoverable = 0.5 * (f_prev / t.k_unload) * f_prev;
                let epj = t.energy - recoverable;
                let ei = t.energy - t.energy_start - recoverable;
                let beta_k;
                (beta_k, fail_k) = beta(ei, self.reference[2] - epj, self.c[2]);
                t.k_unload *= 1.0 - beta_k;
                if t.failure > Failure::Yielded {
                    t.k_unload = 0.5 * self.ke;
                }
                t.tangent = t.k_unload;
            }
            t.f = f_prev + t.k_unload * du;
            if !t.on_backbone && f_prev * t.f <= 0.0 && t.failure > Failure::Elastic {
                // A new excursion: deteriorate the backbone toward it.
                let ei = (t.energy - t.energy_start).max(0.0);
                (beta_s, fail_s) = beta(ei, self.reference[0] - t.energy, self.c[0]);
                (beta_c, fail_c) = beta(ei, self.reference[1] - t.energy, self.c[1]);
                t.energy_start = t.energy;
                let k = t.k_unload;
                if du > 0.0 {
                    let mut b = t.pos;
                    self.deteriorate(
                        &mut b, &self.pos, 1.0, self.d[0], beta_s, beta_c, u_prev, f_prev, k,
                    );
                    t.pos = b;
                } else {
                    let mut b = t.neg;
                    self.deteriorate(
                        &mut b, &self.neg, -1.0, self.d[1], beta_s, beta_c, u_prev, f_prev, k,
                    );
                    t.neg = b;
                }
            }
            let _ = (beta_s, beta_c);
            let u = t.u;
            if du > 0.0 {
                let b = &t.pos;
                let k = if u < b.ucap { b.kp } else { b.kpc };
                let mut bound = b.fcap + (u - b.ucap) * k;
                if bound < b.fres || t.failure == Failure::LostNegative {
                    bound = b.fres;
                }
                if t.failure == Failure::LostPositive {
                    bound = 0.0;
                }
                if t.f > bound {
                    t.f = bound;
                    t.on_backbone = true;
                }
            } else {
                let b = &t.neg;
                let k = if b.ucap < u { b.kp } else { b.kpc };
                let mut bound = b.fcap + (u - b.ucap) * k;
                if bound > b.fres || t.failure == Failure::LostPositive {
                    bound = b.fres;
                }
                if t.failure == Failure::LostNegative {
                    bound = 0.0;
                }
                if t.f < bound {
                    t.f = bound;
                    t.on_backbone = true;
                }
            }
            let residual = |b: &Backbone, beyond: bool| {
                if b.kpc == 0.0 {
                    t.f == b.fres
                } else {
                    let ures = (b.fres - b.fcap + b.kpc * b.ucap) / b.kpc;
                    if beyond {
                        u >= ures
                    } else {
                        u <= ures
                    }
                }
            };
            let res_p = residual(&t.pos, true);
            let res_n = residual(&t.neg, false);
            let fail_dp = du > 0.0 && u >= self.pos.uu;
            let fail_dn = du < 0.0 && u <= -self.neg.uu;
            let fail_rp = du > 0.0 && t.on_backbone && t.f <= 0.0;
            let fail_rn = du < 0.0 && t.on_backbone && t.f >= 0.0;
            if fail_s || fail_c || fail_k {
                t.f = 0.0;
                t.failure = Failure::Lost;
            } else if fail_dp || fail_rp {
                t.f = 0.0;
                t.failure = if t.failure == Failure::LostNegative {
                    Failure::Lost
                } else {
                    Failure::LostPositive
                };
            } else if fail_dn || fail_rn {
                t.f = 0.0;
                t.failure = if t.failure == Failure::LostPositive {
                    Failure::Lost
                } else {
                    Failure::LostNegative
                };
            } else if t.failure < Failure::Residual && (res_p || res_n) {
                t.failure = Failure::Residual;
            } else if t.failure == Failure::Elastic && t.on_backbone {
                t.failure = Failure::Yielded;
            }
            t.energy += 0.5 * (t.f + f_prev) * du;
            t.tangent = (t.f - f_prev) / du;
        }
        if t.tangent == 0.0 {
            t.tangent = ZERO_TANGENT;
        }
        t
    }
}

impl UniaxialMaterial for IMKBilin {
    seisfe_kernel::serde_state!(trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let t = self.determine(strain);
        check_finite(NAME, &[t.f, t.tangent])?;
        self.trial = t;
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.trial.u
    }
    fn stress(&self) -> f64 {
        self.trial.f
    }
    fn tangent(&self) -> f64 {
        self.trial.tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.ke
    }
    fn commit(&mut self) {
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = Self::virgin(self.ke, &self.pos, &self.neg);
        self.trial = self.committed;
    }
}
