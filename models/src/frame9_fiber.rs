//! `reference/frame_modal_pdelta`, fiber variants: the 9-story 3-bay steel moment frame of
//! [`frame9`] with every member a `forceBeamColumn` (Lobatto 5) of a W-shape
//! fiber section of Steel02 (`model.py`: each flange 4 fibers through `tf`, the web 16 fibers
//! along `d - 2 tf`, one fiber across the width; Steel02(345e3 kPa, 2e8 kPa, 0.01, 18, 0.925,
//! 0.15)); columns P-Delta, beams linear. Gravity by load control, then El Centro x `scale`
//! with 2 % Rayleigh damping in modes 1 and 3 of the model before gravity (mass and initial
//! stiffness), Newmark average acceleration, dt = 0.01 s, 20 s.

use crate::frame::PlaneFrame;
use crate::frame9::{self, Frame9, Prepared, WShape, BAYS};
use crate::Error;
use seisfe_elements::{BeamIntegration, ForceBeamColumn, GeomTransf};
use seisfe_kernel::{Domain, EleTag, NodeTag, Section};
use seisfe_materials::{FiberSection2d, Patch, Steel02};

/// Yield stress of the Steel02 fibers (kPa).
pub const FY: f64 = 345e3;

/// The fiber section of a W shape (plate dimensions d, bf, tw, tf).
pub fn w_section(shape: &WShape) -> Result<FiberSection2d, Error> {
    let WShape { d, bf, tw, tf, .. } = *shape;
    let steel = Steel02::with_transition(FY, 2.0e8, 0.01, 18.0, 0.925, 0.15)?;
    let patches = [
        Patch::rect(4, 1, (d / 2.0 - tf, -bf / 2.0), (d / 2.0, bf / 2.0)),
        Patch::rect(4, 1, (-d / 2.0, -bf / 2.0), (-d / 2.0 + tf, bf / 2.0)),
        Patch::rect(16, 1, (-d / 2.0 + tf, -tw / 2.0), (d / 2.0 - tf, tw / 2.0)),
    ];
    let mut fibers = Vec::new();
    for p in patches {
        fibers.extend(p?.fibers(steel.clone()));
    }
    Ok(FiberSection2d::new(fibers)?)
}

/// The fiber frame (before gravity).
pub fn build(f: &Frame9) -> Result<Domain, Error> {
    let stories = f.story_heights.len();
    let mut d = Domain::new(2, 3)?;
    let mut y = 0.0;
    for level in 0..=stories {
        if level > 0 {
            y += f.story_heights[level - 1];
        }
        for line in 0..=BAYS {
            let n = PlaneFrame::node(line, level);
            d.add_node(n, &[line as f64 * f.bay_width, y])?;
            if level == 0 {
                d.fix(n, &[true, true, true])?;
            } else {
                d.set_mass(n, &[f.floor_mass / (BAYS + 1) as f64, 0.0, 0.0])?;
            }
        }
    }
    let integ = BeamIntegration::lobatto(5)?;
    let mut tag = 0;
    let mut member = |d: &mut Domain, a: NodeTag, b: NodeTag, shape: &WShape, transf| {
        tag += 1;
        let sec = vec![Box::new(w_section(shape)?) as Box<dyn Section>];
        d.add_element_with(EleTag(tag), &[a, b], |nodes, coords| {
            ForceBeamColumn::new_2d(nodes, coords, 2, sec, &integ, transf)
        })?;
        Ok::<(), Error>(())
    };
    for (level, column) in f.columns.iter().enumerate().take(stories) {
        for line in 0..=BAYS {
            let (a, b) = (
                PlaneFrame::node(line, level),
                PlaneFrame::node(line, level + 1),
            );
            member(&mut d, a, b, column, GeomTransf::PDelta)?;
        }
    }
    for level in 1..=stories {
        for line in 0..BAYS {
            let (a, b) = (
                PlaneFrame::node(line, level),
                PlaneFrame::node(line + 1, level),
            );
            member(&mut d, a, b, &f.beams[level - 1], GeomTransf::Linear)?;
        }
    }
    Ok(d)
}

/// Builds the fiber frame and prepares it as the elastic one: periods, gravity, damping and
/// El Centro x `scale` ([`frame9::prepare_domain`]).
pub fn prepare(f: &Frame9, scale: f64) -> Result<Prepared, Error> {
    frame9::prepare_domain(build(f)?, f, scale)
}
