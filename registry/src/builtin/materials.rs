//! The built-in uniaxial materials under their OpenSees names and argument orders.

use crate::args::Args;
use crate::context::BuildContext;
use crate::error::{Error, ErrorContext};
use crate::table::{Entry, MaterialFactory};
use seisfe_kernel::{MaterialError, UniaxialMaterial};
use seisfe_materials::{
    Concrete01, Concrete02, Elastic, ElasticBilin, ElasticMultiLinear, ElasticPP, ElasticPPGap,
    Parallel, Steel01, Steel02, Viscous, ENT,
};

/// The built-in uniaxial materials.
pub fn entries() -> Vec<Entry<MaterialFactory>> {
    vec![
        Entry {
            name: "Elastic",
            usage: "`E <eta>`",
            not_yet: "a different compression modulus `Eneg`",
            build: elastic,
        },
        Entry {
            name: "ElasticPP",
            usage: "`E epsyP <epsyN <eps0>>`",
            not_yet: "",
            build: elastic_pp,
        },
        Entry {
            name: "ElasticPPGap",
            usage: "`E Fy gap <eta> <damage/noDamage>`",
            not_yet: "",
            build: elastic_pp_gap,
        },
        Entry {
            name: "Steel01",
            usage: "`Fy E0 b <a1 a2 a3 a4>`",
            not_yet: "",
            build: steel01,
        },
        Entry {
            name: "Steel02",
            usage: "`Fy E0 b <R0 cR1 cR2 <a1 a2 a3 a4 <sigInit>>>`",
            not_yet: "",
            build: steel02,
        },
        Entry {
            name: "Concrete01",
            usage: "`fpc epsc0 fpcu epsU`",
            not_yet: "",
            build: concrete01,
        },
        Entry {
            name: "Concrete02",
            usage: "`fpc epsc0 fpcu epsU <lambda ft Ets>`",
            not_yet: "",
            build: concrete02,
        },
        Entry {
            name: "ENT",
            usage: "`E`",
            not_yet: "",
            build: |_, a| boxed(ENT::new(a.f64("E")?), a),
        },
        Entry {
            name: "Viscous",
            usage: "`C alpha <minVel>`",
            not_yet: "",
            build: viscous,
        },
        Entry {
            name: "ElasticBilin",
            usage: "`EP1 EP2 epsP2 <EN1 EN2 epsN2>`",
            not_yet: "",
            build: elastic_bilin,
        },
        Entry {
            name: "ElasticMultiLinear",
            usage: "`<eta> -strain strains... -stress stresses...`",
            not_yet: "",
            build: elastic_multi_linear,
        },
        Entry {
            name: "Parallel",
            usage: "`matTags...`",
            not_yet: "`-factors`",
            build: parallel,
        },
        Entry {
            name: "Hysteretic",
            usage: "`s1p e1p s2p e2p <s3p e3p> s1n e1n s2n e2n <s3n e3n> pinchX pinchY damage1 damage2 <beta>`",
            not_yet: "",
            build: super::materials_more::hysteretic,
        },
        Entry {
            name: "MinMax",
            usage: "`otherTag <-min minStrain> <-max maxStrain>`",
            not_yet: "",
            build: super::materials_more::min_max,
        },
        Entry {
            name: "Series",
            usage: "`tag1 tag2 ...`",
            not_yet: "",
            build: super::materials_more::series,
        },
        Entry {
            name: "InitStrainMaterial",
            usage: "`otherTag eps0`",
            not_yet: "",
            build: super::materials_more::init_strain,
        },
        Entry {
            name: "InitStrain",
            usage: "`otherTag eps0` (alias of `InitStrainMaterial`)",
            not_yet: "",
            build: super::materials_more::init_strain,
        },
        Entry {
            name: "MultiLinear",
            usage: "`e1 s1 e2 s2 ...`",
            not_yet: "",
            build: super::materials_more::multi_linear,
        },
        Entry {
            name: "Fatigue",
            usage: "`otherTag <-Dmax D> <-E0 E0> <-m m> <-min min> <-max max>`",
            not_yet: "",
            build: super::materials_more::fatigue,
        },
        Entry {
            name: "Concrete04",
            usage: "`fpc epsc0 epscu Ec0 <ft etu <beta>>`",
            not_yet: "",
            build: super::materials_more::concrete04,
        },
        Entry {
            name: "SteelMPF",
            usage: "`fyp fyn E0 bp bn R0 cR1 cR2 <a1 a2 a3 a4>`",
            not_yet: "",
            build: super::materials_more::steel_mpf,
        },
        Entry {
            name: "ModIMKPeakOriented",
            usage: "`Ke alphaPos alphaNeg My_pos My_neg Lamda_S Lamda_C Lamda_A Lamda_K c_S c_C c_A c_K theta_p_pos theta_p_neg theta_pc_pos theta_pc_neg Res_pos Res_neg theta_u_pos theta_u_neg D_pos D_neg <nFactor>`",
            not_yet: "",
            build: super::materials_more::mod_imk_peak_oriented,
        },
        Entry {
            name: "IMKBilin",
            usage: "`Ke dp_pos dpc_pos du_pos Fy_pos FmaxFy_pos FresFy_pos dp_neg dpc_neg du_neg Fy_neg FmaxFy_neg FresFy_neg LamdaS LamdaC LamdaK Cs Cc Ck D_pos D_neg`",
            not_yet: "",
            build: super::materials_more::imk_bilin,
        },
    ]
}

/// The boxed material, or its parameter error naming the command.
fn boxed<M: UniaxialMaterial + 'static>(
    m: Result<M, MaterialError>,
    a: &Args,
) -> Result<Box<dyn UniaxialMaterial>, Error> {
    Ok(Box::new(m.ctx(a.command())?))
}

type Built = Result<Box<dyn UniaxialMaterial>, Error>;

fn elastic(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let e = a.f64("E")?;
    let eta = a.opt_f64("eta", 0.0)?;
    if a.next_is_number() {
        return Err(a.error("a different compression modulus Eneg is not supported"));
    }
    boxed(Elastic::with_damping(e, eta), a)
}

fn elastic_pp(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let e = a.f64("E")?;
    let epsy_p = a.f64("epsyP")?;
    if a.next_is_number() {
        let epsy_n = a.f64("epsyN")?;
        let eps0 = a.opt_f64("eps0", 0.0)?;
        boxed(ElasticPP::asymmetric(e, epsy_p, epsy_n, eps0), a)
    } else {
        boxed(ElasticPP::new(e, epsy_p), a)
    }
}

fn elastic_pp_gap(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let e = a.f64("E")?;
    let fy = a.f64("Fy")?;
    let gap = a.f64("gap")?;
    let eta = a.opt_f64("eta", 0.0)?;
    let damage = match a.opt_word().as_deref() {
        None => false,
        Some("damage") => true,
        Some("noDamage") => false,
        Some(other) => return Err(a.unknown_option(other)),
    };
    boxed(ElasticPPGap::with_hardening(e, fy, gap, eta, damage), a)
}

fn steel01(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let (fy, e0, b) = (a.f64("Fy")?, a.f64("E0")?, a.f64("b")?);
    if a.next_is_number() {
        let v = a.f64s("a1..a4", 4)?;
        boxed(
            Steel01::with_isotropic(fy, e0, b, [v[0], v[1], v[2], v[3]]),
            a,
        )
    } else {
        boxed(Steel01::new(fy, e0, b), a)
    }
}

fn steel02(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let (fy, e0, b) = (a.f64("Fy")?, a.f64("E0")?, a.f64("b")?);
    let rest = a.numbers("parameter")?;
    match rest.as_slice() {
        [] => boxed(Steel02::new(fy, e0, b), a),
        [r0, c1, c2] => boxed(Steel02::with_transition(fy, e0, b, *r0, *c1, *c2), a),
        [r0, c1, c2, a1, a2, a3, a4] => boxed(
            Steel02::with_isotropic(fy, e0, b, *r0, *c1, *c2, [*a1, *a2, *a3, *a4], 0.0),
            a,
        ),
        [r0, c1, c2, a1, a2, a3, a4, sig] => boxed(
            Steel02::with_isotropic(fy, e0, b, *r0, *c1, *c2, [*a1, *a2, *a3, *a4], *sig),
            a,
        ),
        _ => Err(a.error(format!(
            "expected 3, 6, 10 or 11 numbers, got {}",
            3 + rest.len()
        ))),
    }
}

fn concrete01(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let v = a.f64s("fpc epsc0 fpcu epsU", 4)?;
    boxed(Concrete01::new(v[0], v[1], v[2], v[3]), a)
}

fn concrete02(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let v = a.f64s("fpc epsc0 fpcu epsU", 4)?;
    if a.next_is_number() {
        let t = a.f64s("lambda ft Ets", 3)?;
        boxed(
            Concrete02::with_tension(v[0], v[1], v[2], v[3], t[0], t[1], t[2]),
            a,
        )
    } else {
        boxed(Concrete02::new(v[0], v[1], v[2], v[3]), a)
    }
}

fn viscous(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let (c, alpha) = (a.f64("C")?, a.f64("alpha")?);
    if a.next_is_number() {
        boxed(Viscous::with_min_vel(c, alpha, a.f64("minVel")?), a)
    } else {
        boxed(Viscous::new(c, alpha), a)
    }
}

fn elastic_bilin(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let v = a.numbers("parameter")?;
    match v.as_slice() {
        [e1, e2, eps2] => boxed(ElasticBilin::new(*e1, *e2, *eps2), a),
        [e1p, e2p, eps2p, e1n, e2n, eps2n] => boxed(
            ElasticBilin::asymmetric(*e1p, *e2p, *eps2p, *e1n, *e2n, *eps2n),
            a,
        ),
        _ => Err(a.error(format!("expected 3 or 6 numbers, got {}", v.len()))),
    }
}

fn elastic_multi_linear(_: &mut dyn BuildContext, a: &mut Args) -> Built {
    let eta = a.opt_f64("eta", 0.0)?;
    let (mut strain, mut stress) = (Vec::new(), Vec::new());
    while let Some(opt) = a.opt_word() {
        match opt.as_str() {
            "-strain" => strain = a.numbers("strain")?,
            "-stress" => stress = a.numbers("stress")?,
            other => return Err(a.unknown_option(other)),
        }
    }
    boxed(ElasticMultiLinear::with_damping(&strain, &stress, eta), a)
}

fn parallel(cx: &mut dyn BuildContext, a: &mut Args) -> Built {
    let tags = a.tags("matTag")?;
    if let Some(opt) = a.opt_word() {
        return Err(a.error(format!("option '{opt}' is not supported yet")));
    }
    let mut mats = Vec::with_capacity(tags.len());
    for t in tags {
        mats.push(cx.material(t, a.command())?);
    }
    boxed(Parallel::new(mats), a)
}
