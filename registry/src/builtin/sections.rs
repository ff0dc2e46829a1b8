//! The built-in sections under their OpenSees names: `Elastic`, `Fiber` (`fiberSec`) and
//! `Aggregator`.

use crate::args::Args;
use crate::context::BuildContext;
use crate::error::{Error, ErrorContext};
use crate::table::{Entry, SectionDef, SectionFactory};
use seisfe_kernel::{Section, SectionCode};
use seisfe_materials::{ElasticSection2d, ElasticSection3d, SectionAggregator};

/// The built-in sections.
pub fn entries() -> Vec<Entry<SectionFactory>> {
    vec![
        Entry {
            name: "Elastic",
            usage: "2D `E A Iz`, 3D `E A Iz Iy G J`",
            not_yet: "",
            build: elastic,
        },
        Entry {
            name: "Fiber",
            usage: "`<-GJ GJ> { patch/layer/fiber ... }` (3D needs `-GJ`)",
            not_yet: "`-torsion`",
            build: fiber,
        },
        Entry {
            name: "fiberSec",
            usage: "as `Fiber`",
            not_yet: "as `Fiber`",
            build: fiber,
        },
        Entry {
            name: "Aggregator",
            usage: "`matTag code <matTag code ...> <-section secTag>` (codes `P Mz My Vy Vz T`)",
            not_yet: "",
            build: aggregator,
        },
    ]
}

fn elastic(cx: &mut dyn BuildContext, a: &mut Args) -> Result<SectionDef, Error> {
    let sec: Box<dyn Section> = if cx.ndm(a.command())? == 3 {
        let v = a.f64s("E A Iz Iy G J", 6)?;
        Box::new(ElasticSection3d::new(v[0], v[1], v[2], v[3], v[4], v[5]).ctx(a.command())?)
    } else {
        let v = a.f64s("E A Iz", 3)?;
        Box::new(ElasticSection2d::new(v[0], v[1], v[2]).ctx(a.command())?)
    };
    Ok(SectionDef::Built(sec))
}

fn fiber(_: &mut dyn BuildContext, a: &mut Args) -> Result<SectionDef, Error> {
    let mut gj = None;
    let mut body = None;
    while let Some(w) = a.opt_word() {
        match w.as_str() {
            "-GJ" => gj = Some(a.f64("GJ")?),
            "-torsion" => return Err(a.error("option '-torsion' is not supported yet (use -GJ)")),
            _ if a.is_empty() => body = Some(w),
            other => return Err(a.unknown_option(other)),
        }
    }
    match body {
        Some(body) => Ok(SectionDef::Fibers { gj, body }),
        None => Err(a.error("missing the { patch/layer/fiber ... } body")),
    }
}

fn section_code(word: &str, a: &Args) -> Result<SectionCode, Error> {
    Ok(match word {
        "P" => SectionCode::P,
        "Mz" => SectionCode::Mz,
        "My" => SectionCode::My,
        "Vy" => SectionCode::Vy,
        "Vz" => SectionCode::Vz,
        "T" => SectionCode::T,
        other => return Err(a.error(format!("unknown section code '{other}'"))),
    })
}

fn aggregator(cx: &mut dyn BuildContext, a: &mut Args) -> Result<SectionDef, Error> {
    let mut mats = Vec::new();
    let mut base = None;
    while let Some(w) = a.opt_word() {
        if w == "-section" {
            let t = a.tag("secTag")?;
            base = Some(cx.section(t, a.command())?);
        } else {
            let mtag = w
                .parse::<u32>()
                .map_err(|_| a.error(format!("expected a material tag, got '{w}'")))?;
            let code = section_code(&a.word("code")?, a)?;
            mats.push((cx.material(mtag, a.command())?, code));
        }
    }
    let sec = SectionAggregator::new(base, mats).ctx(a.command())?;
    Ok(SectionDef::Built(Box::new(sec)))
}
