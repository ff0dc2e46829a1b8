//! Parsers of the further `uniaxialMaterial` types, each under its OpenSees name and
//! argument order (`Hysteretic`, `MinMax`, `Series`, `InitStrainMaterial`, `MultiLinear`,
//! `Fatigue`, `Concrete04`, `SteelMPF`, `ModIMKPeakOriented`, `IMKBilin`). Each reads the
//! words after the material tag and returns the material.

use crate::args::Args;
use crate::context::BuildContext;
use crate::error::{Error, ErrorContext};
use seisfe_kernel::UniaxialMaterial;
use seisfe_materials::{
    Concrete04, Fatigue, Hysteretic, IMKBilin, ImkParameters, InitStrainMaterial, MinMax,
    ModIMKPeakOriented, MultiLinear, Series, SteelMPF,
};

type Material = Result<Box<dyn UniaxialMaterial>, Error>;

/// `Hysteretic s1p e1p s2p e2p <s3p e3p> s1n e1n s2n e2n <s3n e3n> pinchX pinchY damage1
/// damage2 <beta>` (12, 13, 16 or 17 numbers, as OpenSees).
pub(crate) fn hysteretic(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.numbers("parameter")?;
    let pair = |i: usize| (v[i], v[i + 1]);
    let m = match v.len() {
        12 | 13 => Hysteretic::bilinear(
            [pair(0), pair(2)],
            [pair(4), pair(6)],
            v[8],
            v[9],
            v[10],
            v[11],
            v.get(12).copied().unwrap_or(0.0),
        ),
        16 | 17 => Hysteretic::new(
            [pair(0), pair(2), pair(4)],
            [pair(6), pair(8), pair(10)],
            v[12],
            v[13],
            v[14],
            v[15],
            v.get(16).copied().unwrap_or(0.0),
        ),
        n => {
            return Err(a.error(format!(
                "expected 12, 13, 16 or 17 numbers after the tag, got {n}"
            )))
        }
    };
    Ok(Box::new(m.ctx(a.command())?))
}

/// `MinMax otherTag <-min minStrain> <-max maxStrain>` (also `-Min -MIN -Max -MAX`).
pub(crate) fn min_max(cx: &mut dyn BuildContext, a: &mut Args) -> Material {
    let other = a.tag("otherTag")?;
    let (mut min, mut max) = (-1.0e16, 1.0e16);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-min" | "-Min" | "-MIN" => min = a.f64("minStrain")?,
            "-max" | "-Max" | "-MAX" => max = a.f64("maxStrain")?,
            other => return Err(a.unknown_option(other)),
        }
    }
    let inner = cx.material(other, a.command())?;
    Ok(Box::new(MinMax::new(inner, min, max).ctx(a.command())?))
}

/// `Series tag1 tag2 ...` (at least two, as OpenSees; one local iteration, tolerance 1e-10).
pub(crate) fn series(cx: &mut dyn BuildContext, a: &mut Args) -> Material {
    let tags = a.tags("matTag")?;
    if tags.len() < 2 {
        return Err(a.error("needs at least two material tags"));
    }
    let mut mats = Vec::with_capacity(tags.len());
    for t in tags {
        mats.push(cx.material(t, a.command())?);
    }
    cx.note(
        "uniaxialMaterial Series: after a revert (a failed step) the next trial starts from the \
         committed iteration state; OpenSees skips the first strain update there"
            .to_string(),
    );
    Ok(Box::new(Series::new(mats).ctx(a.command())?))
}

/// `InitStrainMaterial otherTag eps0` (alias `InitStrain`).
pub(crate) fn init_strain(cx: &mut dyn BuildContext, a: &mut Args) -> Material {
    let other = a.tag("otherTag")?;
    let eps0 = a.f64("initStrain")?;
    let inner = cx.material(other, a.command())?;
    Ok(Box::new(
        InitStrainMaterial::new(inner, eps0).ctx(a.command())?,
    ))
}

/// `MultiLinear e1 s1 e2 s2 ...` (at least two points).
pub(crate) fn multi_linear(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.numbers("strain/stress")?;
    if v.len() % 2 != 0 {
        return Err(a.error(format!(
            "expected (strain, stress) pairs, got {} numbers",
            v.len()
        )));
    }
    let points: Vec<(f64, f64)> = v.chunks(2).map(|p| (p[0], p[1])).collect();
    Ok(Box::new(MultiLinear::new(&points).ctx(a.command())?))
}

/// `Fatigue otherTag <-Dmax D> <-E0 E0> <-m m> <-min min> <-max max>`.
pub(crate) fn fatigue(cx: &mut dyn BuildContext, a: &mut Args) -> Material {
    let other = a.tag("otherTag")?;
    let (mut d_max, mut e0, mut m, mut min, mut max) = (1.0, 0.191, -0.458, -1.0e16, 1.0e16);
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-Dmax" => d_max = a.f64("Dmax")?,
            "-E0" => e0 = a.f64("E0")?,
            "-m" => m = a.f64("m")?,
            "-min" => min = a.f64("min")?,
            "-max" => max = a.f64("max")?,
            other => return Err(a.unknown_option(other)),
        }
    }
    let inner = cx.material(other, a.command())?;
    Ok(Box::new(
        Fatigue::with_parameters(inner, d_max, e0, m, min, max).ctx(a.command())?,
    ))
}

/// `Concrete04 fpc epsc0 epscu Ec0 <ft etu <beta>>` (4, 6 or 7 numbers; beta 0.1 when omitted).
pub(crate) fn concrete04(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.numbers("parameter")?;
    let m = match *v.as_slice() {
        [fpc, epsc0, epscu, ec0] => Concrete04::new(fpc, epsc0, epscu, ec0),
        [fpc, epsc0, epscu, ec0, ft, etu] => {
            Concrete04::with_tension(fpc, epsc0, epscu, ec0, ft, etu, 0.1)
        }
        [fpc, epsc0, epscu, ec0, ft, etu, beta] => {
            Concrete04::with_tension(fpc, epsc0, epscu, ec0, ft, etu, beta)
        }
        _ => {
            return Err(a.error(format!(
                "expected 4, 6 or 7 numbers after the tag, got {}",
                v.len()
            )))
        }
    };
    Ok(Box::new(m.ctx(a.command())?))
}

/// `SteelMPF fyp fyn E0 bp bn R0 cR1 cR2 <a1 a2 a3 a4>` (8 or 12 numbers).
pub(crate) fn steel_mpf(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.numbers("parameter")?;
    let m = match v.len() {
        8 => SteelMPF::new(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]),
        12 => SteelMPF::with_isotropic(
            v[0],
            v[1],
            v[2],
            v[3],
            v[4],
            v[5],
            v[6],
            v[7],
            [v[8], v[9], v[10], v[11]],
        ),
        n => return Err(a.error(format!("expected 8 or 12 numbers after the tag, got {n}"))),
    };
    Ok(Box::new(m.ctx(a.command())?))
}

/// `ModIMKPeakOriented Ke alphaPos alphaNeg My_pos My_neg Lamda_S Lamda_C Lamda_A Lamda_K c_S
/// c_C c_A c_K theta_p_pos theta_p_neg theta_pc_pos theta_pc_neg Res_pos Res_neg theta_u_pos
/// theta_u_neg D_pos D_neg <nFactor>` (23 or 24 numbers).
pub(crate) fn mod_imk_peak_oriented(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.numbers("parameter")?;
    if v.len() != 23 && v.len() != 24 {
        return Err(a.error(format!(
            "expected 23 or 24 numbers after the tag, got {}",
            v.len()
        )));
    }
    let p = ImkParameters {
        ke: v[0],
        alpha_pos: v[1],
        alpha_neg: v[2],
        my_pos: v[3],
        my_neg: v[4],
        lambda: [v[5], v[6], v[7], v[8]],
        c: [v[9], v[10], v[11], v[12]],
        theta_p_pos: v[13],
        theta_p_neg: v[14],
        theta_pc_pos: v[15],
        theta_pc_neg: v[16],
        res_pos: v[17],
        res_neg: v[18],
        theta_u_pos: v[19],
        theta_u_neg: v[20],
        d_pos: v[21],
        d_neg: v[22],
        n_factor: v.get(23).copied().unwrap_or(0.0),
    };
    Ok(Box::new(ModIMKPeakOriented::new(p).ctx(a.command())?))
}

/// `IMKBilin Ke dp_pos dpc_pos du_pos Fy_pos FmaxFy_pos FresFy_pos dp_neg dpc_neg du_neg Fy_neg
/// FmaxFy_neg FresFy_neg LamdaS LamdaC LamdaK Cs Cc Ck D_pos D_neg` (21 numbers; negative-side
/// values as magnitudes, a negative sign is dropped as OpenSees does).
pub(crate) fn imk_bilin(_: &mut dyn BuildContext, a: &mut Args) -> Material {
    let v = a.f64s("parameter", 21)?;
    let side = |i: usize| [v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4], v[i + 5]];
    let mut neg = side(7);
    for x in &mut neg[..4] {
        *x = x.abs();
    }
    let m = IMKBilin::new(
        v[0],
        side(1),
        neg,
        [v[13], v[14], v[15]],
        [v[16], v[17], v[18]],
        [v[19], v[20]],
    );
    Ok(Box::new(m.ctx(a.command())?))
}
