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

/// The wall section: boundary elements 36 in long at both ends (confined core
/// 34.5 x 15 in, 1.5 in cover), 10 #11 per boundary element (5 per face, 8 in apart), the web
/// with #5 bars at 12 in on both faces; the fiber section aggregated with the Eq. 5.1 shear
/// spring (`G_eff = 0.04 E_c`, `kappa_s = 5/6`, `A_cv = 240 x 18 in^2`).
pub fn section() -> Result<SectionAggregator, Error> {
    section_with_boundary_steel(BAR_11)
}

/// The [`section`] with `bar_area` (in²) at each of the 10 boundary-bar positions of a
/// boundary element instead of one #11 (e.g. `3 x 1.56` for the 30 #11 per boundary element
/// of Appendix A.3, lumped three to a position).
pub fn section_with_boundary_steel(bar_area: f64) -> Result<SectionAggregator, Error> {
    let mut fibers = Vec::new();
    let mut rect = |tag: u32, ny: usize, i: (f64, f64), j: (f64, f64)| {
        let patch = Patch::rect(ny, 1, i, j)?;
        fibers.extend(patch.fibers(material(tag)?));
        Ok::<(), Error>(())
    };
    let (half, be, cover) = (LW / 2.0, 36.0, 1.5);
    let zc = TW / 2.0 - cover;
    for s in [1.0_f64, -1.0] {
        let span = |a: f64, b: f64| ((a * s).min(b * s), (a * s).max(b * s));
        let (y0, y1) = span(half - be, half - cover);
        rect(1, 12, (y0, -zc), (y1, zc))?;
        rect(2, 12, (y0, zc), (y1, TW / 2.0))?;
        rect(2, 12, (y0, -TW / 2.0), (y1, -zc))?;
        let (e0, e1) = span(half - cover, half);
        rect(2, 1, (e0, -TW / 2.0), (e1, TW / 2.0))?;
    }
    rect(2, 28, (-(half - be), -TW / 2.0), (half - be, TW / 2.0))?;
    let zb = zc - 1.0;
    for s in [1.0, -1.0] {
        for k in 0..5 {
            for z in [-zb, zb] {
                let y = s * (half - 3.0 - 8.0 * k as f64);
                fibers.push(Fiber::new(y, z, bar_area, material(3)?)?);
            }
        }
    }
    for k in -6..=6 {
        for z in [-zb, zb] {
            fibers.push(Fiber::new(12.0 * k as f64, z, 0.31, material(4)?)?);
        }
    }
    let fiber = FiberSection2d::new(fibers)?;
    let ec = 57.0 * (5000.0_f64).sqrt();
    let spring = wall_shear_spring(0.04 * ec, 5.0 / 6.0, LW * TW)?;
    Ok(SectionAggregator::new(
        Some(Box::new(fiber)),
        vec![(
            Box::new(spring) as Box<dyn UniaxialMaterial>,
            SectionCode::Vy,
        )],
    )?)
}

/// The fixed-base wall with `per_story` elements per story (forceBeamColumn, Lobatto 5,
/// P-Delta) of section `sec`, 240 kip per floor lumped at the floor nodes, gravity applied
/// and held, and Rayleigh damping 5 % in modes 1 and 9 (Section 5.4.1); returns the domain
/// and its roof node.
pub fn fixed_base(per_story: usize, sec: &SectionAggregator) -> Result<(Domain, NodeTag), Error> {
    let n = STORIES * per_story;
    let mut d = Domain::new(2, 3)?;
    let dy = HS / per_story as f64;
    for k in 0..=n {
        let node = NodeTag(k as u32 + 1);
        d.add_node(node, &[0.0, dy * k as f64])?;
        if k > 0 && k % per_story == 0 {
            d.set_mass(node, &[W_FLOOR / G_IN, 0.0, 0.0])?;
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
    let t = periods(&mut d, STORIES)?;
    let mut loads = Vec::new();
    for f in 1..=STORIES {
        let node = NodeTag((f * per_story) as u32 + 1);
        loads.push(d.nodal_load(node, &[0.0, -W_FLOOR, 0.0])?);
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
        two_pi / t[STORIES - 1],
        ZETA,
        RayleighStiffness::Initial,
    )?)?;
    Ok((d, NodeTag(n as u32 + 1)))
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
