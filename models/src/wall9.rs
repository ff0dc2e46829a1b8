//! The 9-story RC wall of Section 5.3 (Fig. 5.3: 108 ft tall, 20 ft x 1.5 ft), kip-in-s: its
//! force-based fiber model, fixed at the base (Fig. 5.4), whose section the rocking wall
//! ([`crate::rocking_wall`]) shares.
//!
//! Fig. 5.3's reinforcement drawing is not in the text: the boundary elements, bar layout,
//! floor masses and gravity loads below are our choices; the materials are Tables 5.1-5.2
//! (those of [`crate::fiber_wall::material`]) and the shear spring Eq. 5.1.

use crate::fiber_wall::material;
use crate::frame9::periods;
use crate::Error;
use seisfe_elements::{BeamIntegration, ForceBeamColumn, GeomTransf};
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, FallbackPolicy, Integrator, LinearSeries, LoadPattern,
    NodeTag, Numberer, Rayleigh, RayleighStiffness, Section, SectionCode, UniaxialMaterial,
};
use seisfe_materials::{wall_shear_spring, Fiber, FiberSection2d, Patch, SectionAggregator};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{KrylovNewton, LoadControl, Newton, NewtonLineSearch, NormTest};

/// Story height (in).
pub const HS: f64 = 144.0;
/// Stories.
pub const STORIES: usize = 9;
/// Wall length (in).
pub const LW: f64 = 240.0;
/// Wall thickness (in).
pub const TW: f64 = 18.0;
/// Gravity per floor (kip).
pub const W_FLOOR: f64 = 240.0;
/// g (in/s^2).
const G_IN: f64 = 386.089;
/// Rayleigh damping ratio (Section 5.4.1: 5 % in modes 1 and 9).
const ZETA: f64 = 0.05;

/// Area of one #11 bar (in²).
pub const BAR_11: f64 = 1.56;

/// The wall's parameters, with the defaults of Section 5.3 (the constants of this module).
#[derive(Clone, Debug, PartialEq)]
pub struct Wall9Params {
    /// Stories.
    pub stories: usize,
    /// Story height (in).
    pub story_height: f64,
    /// Wall length (in); the section's boundary elements are 36 in long at both ends.
    pub length: f64,
    /// Wall thickness (in).
    pub thickness: f64,
    /// Gravity per floor (kip), lumped at the floor nodes as mass and load.
    pub floor_weight: f64,
    /// Rayleigh damping ratio in modes 1 and `stories`.
    pub zeta: f64,
    /// Steel area (in²) at each of the 10 boundary-bar positions of a boundary element (one
    /// #11 by default; e.g. `3 x 1.56` for the 30 #11 per boundary element of Appendix A.3,
    /// lumped three to a position).
    pub boundary_bar_area: f64,
}

impl Default for Wall9Params {
    fn default() -> Self {
        Self {
            stories: STORIES,
            story_height: HS,
            length: LW,
            thickness: TW,
            floor_weight: W_FLOOR,
            zeta: ZETA,
            boundary_bar_area: BAR_11,
        }
    }
}

/// Length of each boundary element (in).
const BOUNDARY: f64 = 36.0;
/// Cover (in).
const COVER: f64 = 1.5;
/// Spacing of the web bars (in); the web's concrete fibers are half as long.
const WEB_SPACING: f64 = 12.0;

impl Wall9Params {
    fn check(&self) -> Result<(), Error> {
        let invalid = |reason: String| Error::Invalid {
            model: "wall9",
            reason,
        };
        if self.stories == 0 {
            return Err(invalid("needs at least one story".into()));
        }
        for (name, v) in [
            ("story height", self.story_height),
            ("thickness", self.thickness),
            ("floor weight", self.floor_weight),
            ("zeta", self.zeta),
            ("boundary bar area", self.boundary_bar_area),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(format!(
                    "{name} must be positive and finite, got {v}"
                )));
            }
        }
        if !(self.length.is_finite() && self.length > 2.0 * BOUNDARY + 2.0 * WEB_SPACING) {
            return Err(invalid(format!(
                "length must exceed the two {BOUNDARY} in boundary elements and a web bay, got {}",
                self.length
            )));
        }
        if self.thickness <= 2.0 * COVER + 2.0 {
            return Err(invalid(format!(
                "thickness {} leaves no confined core inside {COVER} in cover",
                self.thickness
            )));
        }
        Ok(())
    }

    /// The wall section: boundary elements 36 in long at both ends (confined core
    /// `36 - 1.5` in long, 1.5 in cover), 10 #11 per boundary element (5 per face, 8 in
    /// apart), the web with #5 bars at 12 in on both faces; the fiber section aggregated
    /// with the Eq. 5.1 shear spring (`G_eff = 0.04 E_c`, `kappa_s = 5/6`,
    /// `A_cv = length x thickness`). With the defaults: a 34.5 x 15 in core, 13 web bars per
    /// face.
    pub fn section(&self) -> Result<SectionAggregator, Error> {
        self.check()?;
        let (lw, tw) = (self.length, self.thickness);
        let mut fibers = Vec::new();
        let mut rect = |tag: u32, ny: usize, i: (f64, f64), j: (f64, f64)| {
            let patch = Patch::rect(ny, 1, i, j)?;
            fibers.extend(patch.fibers(material(tag)?));
            Ok::<(), Error>(())
        };
        let (half, be, cover) = (lw / 2.0, BOUNDARY, COVER);
        let zc = tw / 2.0 - cover;
        for s in [1.0_f64, -1.0] {
            let span = |a: f64, b: f64| ((a * s).min(b * s), (a * s).max(b * s));
            let (y0, y1) = span(half - be, half - cover);
            rect(1, 12, (y0, -zc), (y1, zc))?;
            rect(2, 12, (y0, zc), (y1, tw / 2.0))?;
            rect(2, 12, (y0, -tw / 2.0), (y1, -zc))?;
            let (e0, e1) = span(half - cover, half);
            rect(2, 1, (e0, -tw / 2.0), (e1, tw / 2.0))?;
        }
        // web concrete in fibers of half the bar spacing
        let web = half - be;
        let web_fibers = (4.0 * web / WEB_SPACING).round() as usize;
        rect(2, web_fibers, (-web, -tw / 2.0), (web, tw / 2.0))?;
        let zb = zc - 1.0;
        for s in [1.0, -1.0] {
            for k in 0..5 {
                for z in [-zb, zb] {
                    let y = s * (half - 3.0 - 8.0 * k as f64);
                    fibers.push(Fiber::new(y, z, self.boundary_bar_area, material(3)?)?);
                }
            }
        }
        // web bars at the spacing, at least one spacing away from the boundary elements
        let bays = ((web - WEB_SPACING) / WEB_SPACING).floor() as i32;
        for k in -bays..=bays {
            for z in [-zb, zb] {
                fibers.push(Fiber::new(WEB_SPACING * k as f64, z, 0.31, material(4)?)?);
            }
        }
        let fiber = FiberSection2d::new(fibers)?;
        let ec = 57.0 * (5000.0_f64).sqrt();
        let spring = wall_shear_spring(0.04 * ec, 5.0 / 6.0, lw * tw)?;
        Ok(SectionAggregator::new(
            Some(Box::new(fiber)),
            vec![(
                Box::new(spring) as Box<dyn UniaxialMaterial>,
                SectionCode::Vy,
            )],
        )?)
    }

    /// The fixed-base wall with `per_story` elements per story (forceBeamColumn, Lobatto 5,
    /// P-Delta) of section `sec`, the floor weight lumped at the floor nodes as mass and
    /// load, gravity applied and held, and Rayleigh damping `zeta` in modes 1 and
    /// `stories` (Section 5.4.1); returns the domain and its roof node.
    pub fn fixed_base(
        &self,
        per_story: usize,
        sec: &SectionAggregator,
    ) -> Result<(Domain, NodeTag), Error> {
        self.check()?;
        if per_story == 0 {
            return Err(Error::Invalid {
                model: "wall9",
                reason: "needs at least one element per story".into(),
            });
        }
        let stories = self.stories;
        let n = stories * per_story;
        let mut d = Domain::new(2, 3)?;
        let dy = self.story_height / per_story as f64;
        for k in 0..=n {
            let node = NodeTag(k as u32 + 1);
            d.add_node(node, &[0.0, dy * k as f64])?;
            if k > 0 && k % per_story == 0 {
                d.set_mass(node, &[self.floor_weight / G_IN, 0.0, 0.0])?;
            }
        }
        d.fix(NodeTag(1), &[true, true, true])?;
        let integ = BeamIntegration::lobatto(5)?;
        for k in 0..n {
            let tag = EleTag(k as u32 + 1);
            let ends = [NodeTag(k as u32 + 1), NodeTag(k as u32 + 2)];
            let secs = vec![Box::new(sec.clone()) as Box<dyn Section>];
            d.add_element_with(tag, &ends, |nodes, coords| {
                ForceBeamColumn::new_2d(nodes, coords, 2, secs, &integ, GeomTransf::PDelta)
            })?;
        }
        let t = periods(&mut d, stories)?;
        let mut loads = Vec::new();
        for f in 1..=stories {
            let node = NodeTag((f * per_story) as u32 + 1);
            loads.push(d.nodal_load(node, &[0.0, -self.floor_weight, 0.0])?);
        }
        d.add_pattern(LoadPattern::Plain {
            tag: 1,
            series: Box::new(LinearSeries(1.0)),
            loads,
            constant: None,
        })?;
        let mut gravity = Analysis::new(setup(Box::new(LoadControl::new(0.1)?))?);
        gravity.analyze(&mut d, 10, 0.0, &mut [])?;
        d.load_const();
        d.set_time(0.0);
        let two_pi = 2.0 * std::f64::consts::PI;
        d.set_rayleigh(Rayleigh::from_two_modes(
            two_pi / t[0],
            two_pi / t[stories - 1],
            self.zeta,
            RayleighStiffness::Initial,
        )?)?;
        Ok((d, NodeTag(n as u32 + 1)))
    }
}

/// The section of the wall of Section 5.3 ([`Wall9Params::section`] with the defaults).
pub fn section() -> Result<SectionAggregator, Error> {
    Wall9Params::default().section()
}

/// [`section`] with `bar_area` (in²) at each of the 10 boundary-bar positions of a boundary
/// element ([`Wall9Params::boundary_bar_area`]).
pub fn section_with_boundary_steel(bar_area: f64) -> Result<SectionAggregator, Error> {
    Wall9Params {
        boundary_bar_area: bar_area,
        ..Wall9Params::default()
    }
    .section()
}

/// The fixed-base wall of Section 5.3 ([`Wall9Params::fixed_base`] with the defaults).
pub fn fixed_base(per_story: usize, sec: &SectionAggregator) -> Result<(Domain, NodeTag), Error> {
    Wall9Params::default().fixed_base(per_story, sec)
}

/// The wall's analysis with `integrator`: Newton, NormDispIncr 1e-8 in; on a failed step
/// KrylovNewton, NewtonLineSearch, then up to 4 halvings.
pub fn setup(integrator: Box<dyn Integrator>) -> Result<AnalysisSetup, Error> {
    Ok(AnalysisSetup::new(
        integrator,
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-8, 50)?),
        Box::new(DenseLu::new()),
    )
    .with_fallbacks(vec![
        Box::new(KrylovNewton::new(10)),
        Box::new(NewtonLineSearch::default()),
    ])
    .with_numberer(Numberer::Plain)
    .with_policy(FallbackPolicy {
        try_algorithms: true,
        max_halvings: 4,
    }))
}
