//! Parsers of the hysteretic and device `uniaxialMaterial` types under their OpenSees names
//! and argument orders (`Pinching4`, `ReinforcingSteel`, `BoucWen`; `ViscousDamper` is
//! refused). Each reads the words after the material tag and returns the material.

use crate::args::Args;
use crate::context::BuildContext;
use crate::error::{Error, ErrorContext};
use crate::table::{Entry, MaterialFactory};
use seisfe_kernel::UniaxialMaterial;
use seisfe_materials::uniaxial::{
    BoucWen, Buckling, DamageLaw, Pinching4, Pinching4Damage, Pinching4Side, ReinforcingSteel,
    ReinforcingSteelOptions,
};

type Material = Result<Box<dyn UniaxialMaterial>, Error>;

/// The hysteretic and device materials of this file.
pub(super) fn entries() -> Vec<Entry<MaterialFactory>> {
    vec![
        Entry {
            name: "Pinching4",
            usage: "`ePf1 ePd1 ePf2 ePd2 ePf3 ePd3 ePf4 ePd4 <eNf1 eNd1 eNf2 eNd2 eNf3 eNd3 eNf4 eNd4> rDispP rForceP uForceP <rDispN rForceN uForceN> gK1 gK2 gK3 gK4 gKLim gD1 gD2 gD3 gD4 gDLim gF1 gF2 gF3 gF4 gFLim gE energy/cycle`",
            not_yet: "",
            build: pinching4,
        },
        Entry {
            name: "ReinforcingSteel",
            usage: "`fy fu Es Esh esh eult <-GABuck lsr beta r gamma> <-DMBuck lsr alpha> <-CMFatigue Cf alpha Cd> <-MPCurveParams R1 R2 R3> <-IsoHard a1 limit>`",
            not_yet: "",
            build: reinforcing_steel,
        },
        Entry {
            name: "BoucWen",
            usage: "`alpha ko n gamma beta Ao deltaA deltaNu deltaEta <tol <maxNumIter>>`",
            not_yet: "",
            build: bouc_wen,
        },
        Entry {
            name: "ViscousDamper",
            usage: "`K Cd alpha <LGap <NM RelTol AbsTol MaxHalf>>` (refused)",
            not_yet: "the whole material: its Maxwell model integrates over the analysis time step, which materials here do not receive (a pure dashpot is `Viscous C alpha`)",
            build: viscous_damper,
        },
    ]
}

/// `Pinching4`: 27 numbers and the damage type (symmetric form) or 38 and the type.
fn pinching4(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.numbers("parameter")?;
    let kind = a.word("damage type (energy or cycle)")?;
    let damage = match kind.as_str() {
        "cycle" | "Cycle" | "DamageCycle" | "damageCycle" => Pinching4Damage::Cycle,
        "energy" | "Energy" | "DamageEnergy" | "damageEnergy" => Pinching4Damage::Energy,
        other => {
            return Err(a.error(format!(
                "invalid damage type '{other}' (energy or cycle, as OpenSees)"
            )))
        }
    };
    a.finish()?;
    let points = |i: usize| {
        [
            (v[i + 1], v[i]),
            (v[i + 3], v[i + 2]),
            (v[i + 5], v[i + 4]),
            (v[i + 7], v[i + 6]),
        ]
    };
    let side = |i: usize, j: usize| Pinching4Side {
        points: points(i),
        r_disp: v[j],
        r_force: v[j + 1],
        u_force: v[j + 2],
    };
    let laws = |i: usize| {
        let law = |k: usize| DamageLaw {
            g: [v[k], v[k + 1], v[k + 2], v[k + 3]],
            limit: v[k + 4],
        };
        [law(i), law(i + 5), law(i + 10)]
    };
    let m = match v.len() {
        27 => Pinching4::symmetric(side(0, 8), laws(11), v[26], damage),
        38 => Pinching4::new(side(0, 16), side(8, 19), laws(22), v[37], damage),
        n => {
            return Err(a.error(format!(
                "expected 27 (symmetric) or 38 numbers before the damage type, got {n}"
            )))
        }
    };
    Ok(Box::new(m.ctx(a.command())?))
}

/// `ReinforcingSteel fy fu Es Esh esh eult` and OpenSees's option flags.
fn reinforcing_steel(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.f64s("parameter", 6)?;
    let mut o = ReinforcingSteelOptions::default();
    while let Some(flag) = a.opt_word() {
        match flag.as_str() {
            "-GABuck" => {
                let b = a.f64s("-GABuck lsr beta r gamma", 4)?;
                o.buckling = Buckling::Gomes {
                    slenderness: b[0],
                    reduction: b[2],
                    gamma: b[3],
                };
            }
            "-DMBuck" => {
                let b = a.f64s("-DMBuck lsr alpha", 2)?;
                o.buckling = Buckling::Dhakal {
                    slenderness: b[0],
                    alpha: b[1],
                };
            }
            "-CMFatigue" => {
                let f = a.f64s("-CMFatigue Cf alpha Cd", 3)?;
                o.fatigue = [f[0], f[1], f[2]];
            }
            "-MPCurveParams" => {
                let r = a.f64s("-MPCurveParams R1 R2 R3", 3)?;
                o.mp_curve = [r[0], r[1], r[2]];
            }
            "-IsoHard" => {
                let h = a.f64s("-IsoHard a1 limit", 2)?;
                o.iso_hard = [h[0], h[1]];
            }
            other => return Err(a.unknown_option(other)),
        }
    }
    let m = ReinforcingSteel::with_options(v[0], v[1], v[2], v[3], v[4], v[5], o);
    Ok(Box::new(m.ctx(a.command())?))
}

/// `BoucWen alpha ko n gamma beta Ao deltaA deltaNu deltaEta <tol <maxNumIter>>` (OpenSees's
/// defaults 1e-8 and 20).
fn bouc_wen(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.f64s("parameter", 9)?;
    let tol = a.opt_f64("tol", seisfe_materials::uniaxial::BOUC_WEN_TOL)?;
    let max_iter = if a.next_is_number() {
        a.usize("maxNumIter")?
    } else {
        seisfe_materials::uniaxial::BOUC_WEN_MAX_ITER
    };
    a.finish()?;
    let m = BoucWen::opensees_degrading(
        v[0],
        v[1],
        v[2],
        v[3],
        v[4],
        v[5],
        [v[6], v[7], v[8]],
        tol,
        max_iter,
    );
    Ok(Box::new(m.ctx(a.command())?))
}

/// `ViscousDamper`: refused with the reason (see its entry).
fn viscous_damper(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    Err(a.error(
        "is not supported: OpenSees's ViscousDamper integrates a Maxwell model over the \
         analysis time step, which seisfe materials do not receive; a pure dashpot is \
         `uniaxialMaterial Viscous tag C alpha`",
    ))
}
