//! `reference/frame_modal_pdelta`, fiber variants: the 9-story 3-bay steel moment frame of
//! [`frame9`](super::frame9) with every member a `forceBeamColumn` (Lobatto 5) of a W-shape
//! fiber section of Steel02 (`model.py`: each flange 4 fibers through `tf`, the web 16 fibers
//! along `d - 2 tf`, one fiber across the width; Steel02(345e3 kPa, 2e8 kPa, 0.01, 18, 0.925,
//! 0.15)); columns P-Delta, beams linear. Gravity by load control, then El Centro x `scale`
//! with 2 % Rayleigh damping in modes 1 and 3 of the model before gravity (mass and initial
//! stiffness), Newmark average acceleration, dt = 0.01 s, 20 s.

use super::frame9::{self, Prepared, SUMMARY};
use crate::reference;
use crate::registry::ValidationError;
use seisfe::elements::{BeamIntegration, ForceBeamColumn, GeomTransf};
use seisfe::kernel::{ModelError, Section};
use seisfe::models::PlaneFrame;
use seisfe::prelude::*;

/// Yield stress of the Steel02 fibers (kPa).
pub const FY: f64 = 345e3;

fn err(e: impl std::fmt::Display) -> ValidationError {
    ValidationError::Other(format!("frame_modal_pdelta fiber model: {e}"))
}

/// The W-shape fiber section `name` of the reference summary (plate dimensions d, bf, tw, tf).
pub fn w_section(
    summary: &serde_json::Value,
    name: &str,
) -> Result<FiberSection2d, ValidationError> {
    let get = |k: &str| reference::number(summary, &format!("/sections/{name}/{k}"), SUMMARY);
    let (d, bf, tw, tf) = (get("d")?, get("bf")?, get("tw")?, get("tf")?);
    let steel = Steel02::with_transition(FY, 2.0e8, 0.01, 18.0, 0.925, 0.15).map_err(err)?;
    let patches = [
        Patch::rect(4, 1, (d / 2.0 - tf, -bf / 2.0), (d / 2.0, bf / 2.0)),
        Patch::rect(4, 1, (-d / 2.0, -bf / 2.0), (-d / 2.0 + tf, bf / 2.0)),
        Patch::rect(16, 1, (-d / 2.0 + tf, -tw / 2.0), (d / 2.0 - tf, tw / 2.0)),
    ];
    let mut fibers = Vec::new();
    for p in patches {
        fibers.extend(p.map_err(err)?.fibers(steel.clone()));
    }
    FiberSection2d::new(fibers).map_err(err)
}

/// The fiber frame (before gravity).
pub fn build() -> Result<Domain, ValidationError> {
    let f = frame9::frame()?;
    let s = reference::json(SUMMARY)?;
    let names = |key: &str| frame9::section_names(&s, key);
    let (columns, beams) = (names("columns_by_story")?, names("beams_by_floor")?);
    let stories = f.story_heights.len();
    let mut d = Domain::new(2, 3)?;
    let mut y = 0.0;
    for level in 0..=stories {
        if level > 0 {
            y += f.story_heights[level - 1];
        }
        for line in 0..=f.bays {
            let n = PlaneFrame::node(line, level);
            d.add_node(n, &[line as f64 * f.bay_width, y])?;
            if level == 0 {
                d.fix(n, &[true, true, true])?;
            } else {
                d.set_mass(n, &[f.floor_mass / (f.bays + 1) as f64, 0.0, 0.0])?;
            }
        }
    }
    let integ = BeamIntegration::lobatto(5).map_err(err)?;
    let mut tag = 0;
    let mut member = |d: &mut Domain, a, b, name: &str, transf| -> Result<(), ValidationError> {
        tag += 1;
        let etag = EleTag(tag);
        let (nodes, coords) = d.element_nodes(etag, &[a, b])?;
        let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
        let sec = vec![Box::new(w_section(&s, name)?) as Box<dyn Section>];
        let el =
            ForceBeamColumn::new_2d(&nodes, &coords, 2, sec, &integ, transf).map_err(|source| {
                ModelError::Element {
                    element: etag,
                    source,
                }
            })?;
        d.add_element(etag, Box::new(el))?;
        Ok(())
    };
    for (level, column) in columns.iter().enumerate().take(stories) {
        for line in 0..=f.bays {
            let (a, b) = (
                PlaneFrame::node(line, level),
                PlaneFrame::node(line, level + 1),
            );
            member(&mut d, a, b, column, GeomTransf::PDelta)?;
        }
    }
    for level in 1..=stories {
        for line in 0..f.bays {
            let (a, b) = (
                PlaneFrame::node(line, level),
                PlaneFrame::node(line + 1, level),
            );
            member(&mut d, a, b, &beams[level - 1], GeomTransf::Linear)?;
        }
    }
    Ok(d)
}

/// Builds the fiber frame and prepares it as the elastic one: periods, gravity, damping and
/// El Centro x `scale` ([`frame9::prepare_domain`]).
pub fn prepare(scale: f64) -> Result<Prepared, ValidationError> {
    frame9::prepare_domain(build()?, &frame9::frame()?, scale)
}
