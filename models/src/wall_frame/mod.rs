//! The 9-story RC rocking wall-frame building of Section 5.4 (Figs. 5.16-5.19, Appendix
//! A.3), kip-in-s: one interior bay of the building's long side as a 2D dual system, a
//! four-bay special moment frame (25 ft bays, 9 stories of 12 ft) beside the 9-story wall of
//! Section 5.3 (108 ft, 20 ft x 1.5 ft), the wall pinned to the frame at every floor
//! (Fig. 5.19, Qu et al. 2012), on a fixed base or free to rock on two
//! `ZeroLengthImpactRocking` elements and a rotational spring (Fig. 5.13), with Rayleigh
//! damping of 5 % in modes 1 and 9.
//!
//! What the text gives is used as given: the wall of [`crate::wall9`] (force-based fiber
//! elements, Lobatto 5, with the Eq. 5.1 shear spring) with the 30 #11 bars per boundary
//! element of Appendix A.3; the materials of Tables 5.3-5.4; the loads of Appendix A.3; the
//! impact parameters in the ranges of Section 5.4.1 (`r = 0.8-0.9`, `C_p = 850-1500`
//! k-in/(rad s)). What it does not give (Figs. 5.16-5.19 are drawings without dimensions in
//! the text) is chosen and documented on [`WallFrameParams`]: the member sizes and bars of
//! Figs. 5.17-5.18 (designed to the A.3 loads: axial strength, strong column / weak beam and
//! the ASCE 7 drift limit, see the crate's tests), the layout of the wall beside the frame, the
//! link between them, the gravity combination and the mass.

mod members;
mod records;
mod run;

pub use members::{Bar, RcMember, BAR_6, BAR_8};
pub use records::{newhall_fn, table_5_5, table_5_5_motion, Table55Record, TABLE_5_6};
pub use run::{Peaks, Response, TransientSettings};

use crate::frame9::periods;
use crate::wall9::{self, section_with_boundary_steel, BAR_11, LW};
use crate::Error;
use seisfe_elements::{
    BeamIntegration, ForceBeamColumn, GeomTransf, ImpactRockingParams, LineMass, Orientation,
    Truss, TrussGeometry, ZeroLength, ZeroLengthImpactRocking,
};
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, FallbackPolicy, Integrator, LinearSeries, LoadPattern,
    NodeTag, Numberer, Rayleigh, RayleighStiffness, Section, UniaxialMaterial,
};
use seisfe_materials::{Elastic, ElasticBilin, FiberSection2d};
use seisfe_solvers::linear::SparseCholesky;
use seisfe_solvers::{KrylovNewton, LoadControl, Newton, NewtonLineSearch, NormTest};

/// g (in/s²).
pub const G_IN: f64 = 386.089;
/// Square feet to square inches.
const FT: f64 = 12.0;

/// How the wall stands on the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Base {
    /// Fixed at the base.
    Fixed,
    /// Free to rock (Fig. 5.13): the base node's translations fixed, its rotation on a
    /// rotational spring `ElasticBilin(M_y / θ_y, 0, θ_y)` with the uplift moment
    /// `M_y = W b` (`W` the wall's gravity load, `b` its half length) in parallel with two
    /// `ZeroLengthImpactRocking` elements, one per pivot, of the wall as a uniform block
    /// (its mass `m = W_D / g`, half height `h`), and the rotational mass `ΔI_o = 4/3 m b²`
    /// spread over the wall's nodes (the inertia about a pivot), as the rocking wall of
    /// Section 5.3 ([`crate::rocking_wall`]).
    Rocking(RockingBase),
}

/// The rocking interface's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RockingBase {
    /// Restitution factor of both pivots (Section 5.4.1: 0.8-0.9; default 0.9, that of
    /// Section 5.3's Fig. 5.14).
    pub r: f64,
    /// `C_p` (k-in/(rad s); Section 5.4.1: 850-1500; default 850, Fig. 5.14's).
    pub cp: f64,
    /// Smallest approach rate that activates an impact (rad/s; not given: 0.01, fig4.36's).
    pub thetadot_min: f64,
    /// Rotation at which the spring reaches `M_y` (rad; default 1e-5, the spring model's).
    pub theta_y: f64,
}

impl Default for RockingBase {
    fn default() -> Self {
        Self {
            r: 0.9,
            cp: 850.0,
            thetadot_min: 0.01,
            theta_y: 1e-5,
        }
    }
}

/// The building's parameters (kip, in, s), with the defaults of [`WallFrameParams::default`]:
///
/// * geometry (Section 5.4.1, A.3): 9 stories of 144 in, four bays of 300 in (columns at
///   `x = 0 .. 1200`), the wall's centreline at `x = -link_length` (our layout: the wall beside
///   the frame's first column line, as the pin-supported wall of Qu et al. 2012 in Fig. 5.19);
/// * the link (our choice): at every floor an axially stiff elastic truss pinned to the wall's
///   node and to the first column's node (`E = 29000` ksi, `A = 100` in²), so that the wall
///   and the frame share the floor's displacement but no moment or vertical force (the
///   connection that lets the wall uplift, Fig. 5.19);
/// * wall: [`crate::wall9`]'s section with 30 #11 per boundary element (A.3: `A_s = 46.8` in²,
///   lumped three bars to each of its 10 bar positions), one force-based element per story,
///   Lobatto 5 (Section 5.3), P-Delta;
/// * frame members (our design, Figs. 5.17-5.18 not in the text): beams 16 x 24 in (A.3's beam
///   self-weight assumes 16 x 20 in; 24 in deep to meet the ASCE 7 drift limit, which the
///   20-in beams miss by 4 %), 6 #6 top and 4 #6 bottom; exterior columns 24 x 24 in with 12 #8; interior
///   columns 28 x 28 in with 16 #8; 2.5 in cover to the bar centres; force-based elements with
///   Lobatto 3 (beams linear, columns P-Delta); 6 core fiber layers;
/// * gravity (A.3): on the wall, per floor, its tributary dead load `2841 / 9 = 315.7` kip
///   (135 psf on 25 x 50 ft, the beams, the slab and the wall's self-weight) and the reduced
///   live load `29` kip (23.1 psf); on the columns 135 psf and 50 psf reduced by ASCE 7 4.8.1
///   (`K_LL = 4`) on a tributary 25 ft wide and half a bay to each side (our choice of the
///   frame's tributary); the analysis combination `D + 0.5 L` (the live-load factor of A.3's
///   load combinations) as nodal loads at the floors, the mass `D / g` at the floor nodes
///   (horizontal);
/// * damping (Section 5.4.1): Rayleigh 5 % in modes 1 and 9 of the model, mass and initial
///   stiffness (the springs, trusses and impact elements take none, as in OpenSees).
#[derive(Clone, Debug, PartialEq)]
pub struct WallFrameParams {
    /// Number of stories.
    pub stories: usize,
    /// Story height (in).
    pub story_height: f64,
    /// Number of bays of the frame.
    pub bays: usize,
    /// Bay width (in).
    pub bay: f64,
    /// Horizontal distance from the wall's centreline to the first column line (in).
    pub link_length: f64,
    /// Area of the link truss (in², `E = 29000` ksi).
    pub link_area: f64,
    /// Bar area at each of the 10 boundary-bar positions of each boundary element (in²).
    pub wall_boundary_bar_area: f64,
    /// Dead load on the wall per floor (kip).
    pub wall_dead: f64,
    /// Reduced live load on the wall per floor (kip).
    pub wall_live: f64,
    /// Dead load (ksf).
    pub dead_ksf: f64,
    /// Unreduced live load (ksf).
    pub live_ksf: f64,
    /// Width of the floor strip tributary to the frame (ft).
    pub tributary_width_ft: f64,
    /// Factor on the live load in the analysis combination.
    pub live_factor: f64,
    /// Beams.
    pub beam: RcMember,
    /// Exterior columns.
    pub exterior_column: RcMember,
    /// Interior columns.
    pub interior_column: RcMember,
    /// Integration points of the frame members (Lobatto).
    pub frame_points: usize,
    /// Integration points of the wall elements (Lobatto).
    pub wall_points: usize,
    /// Rayleigh damping ratio.
    pub zeta: f64,
    /// Base condition.
    pub base: Base,
}

impl Default for WallFrameParams {
    fn default() -> Self {
        let col = |side: f64, layers: Vec<(usize, f64)>| RcMember {
            b: side,
            h: side,
            cover: 2.5,
            bar: Bar::No8,
            layers,
            core_fibers: 6,
        };
        let y24 = 12.0 - 2.5;
        let y28 = 14.0 - 2.5;
        Self {
            stories: wall9::STORIES,
            story_height: wall9::HS,
            bays: 4,
            bay: 25.0 * FT,
            link_length: LW / 2.0 + 60.0,
            link_area: 100.0,
            wall_boundary_bar_area: 3.0 * BAR_11,
            wall_dead: 2841.0 / 9.0,
            wall_live: 29.0,
            dead_ksf: 0.135,
            live_ksf: 0.050,
            tributary_width_ft: 25.0,
            live_factor: 0.5,
            beam: RcMember {
                b: 16.0,
                h: 24.0,
                cover: 2.5,
                bar: Bar::No6,
                layers: vec![(6, 12.0 - 2.5), (4, -(12.0 - 2.5))],
                core_fibers: 6,
            },
            exterior_column: col(
                24.0,
                vec![(4, y24), (2, y24 / 3.0), (2, -y24 / 3.0), (4, -y24)],
            ),
            interior_column: col(
                28.0,
                vec![
                    (5, y28),
                    (2, y28 / 2.0),
                    (2, 0.0),
                    (2, -y28 / 2.0),
                    (5, -y28),
                ],
            ),
            frame_points: 3,
            wall_points: 5,
            zeta: 0.05,
            base: Base::Fixed,
        }
    }
}

/// Live-load reduction of ASCE 7 4.8.1 for a tributary area `a_t` (ft²) and `K_LL`:
/// `0.25 + 15 / sqrt(K_LL A_T)`, not above 1 (none below `K_LL A_T = 400` ft²).
pub fn live_load_reduction(k_ll: f64, a_t: f64) -> f64 {
    let ka = k_ll * a_t;
    if ka < 400.0 {
        1.0
    } else {
        (0.25 + 15.0 / ka.sqrt()).min(1.0)
    }
}

/// Gravity `(dead, live)` per floor (kip) on the column of line `line`.
pub fn column_loads(p: &WallFrameParams, line: usize) -> (f64, f64) {
    let exterior = line == 0 || line == p.bays;
    let span_ft = p.bay / FT * if exterior { 0.5 } else { 1.0 };
    let a_t = span_ft * p.tributary_width_ft;
    (
        p.dead_ksf * a_t,
        p.live_ksf * live_load_reduction(4.0, a_t) * a_t,
    )
}

/// The built model (gravity applied and held, time reset to 0, Rayleigh damping set).
#[derive(Debug)]
pub struct WallFrame {
    /// The domain.
    pub domain: Domain,
    /// The parameters it was built with.
    pub params: WallFrameParams,
    /// Periods of the first 9 modes before gravity (s).
    pub periods: Vec<f64>,
}

/// The fixed ground node under a rocking wall.
pub const GROUND: NodeTag = NodeTag(1);
/// The rotational spring of a rocking base.
pub const SPRING: EleTag = EleTag(5000);
/// The impact elements of a rocking base: right pivot (`+x`) and left pivot.
pub const IMPACTS: [EleTag; 2] = [EleTag(5001), EleTag(5002)];

impl WallFrame {
    /// Node of column line `line` (0 = next to the wall) at floor `level` (0 = ground).
    pub fn column_node(line: usize, level: usize) -> NodeTag {
        NodeTag(100 * (line as u32 + 1) + level as u32)
    }

    /// Node of the wall at floor `level` (0 = its base).
    pub fn wall_node(level: usize) -> NodeTag {
        NodeTag(10 + level as u32)
    }

    /// Column of line `line` in story `story` (1-based).
    pub fn column_element(line: usize, story: usize) -> EleTag {
        EleTag(1000 + 100 * line as u32 + story as u32)
    }

    /// Wall element of story `story` (1-based).
    pub fn wall_element(story: usize) -> EleTag {
        EleTag(3000 + story as u32)
    }

    /// The wall's mass `Σ W_D / g` (kip s²/in).
    pub fn wall_mass(p: &WallFrameParams) -> f64 {
        p.wall_dead * p.stories as f64 / G_IN
    }

    /// The wall's half length `b` and half height `h` (in), the rocking block's.
    pub fn wall_half_sizes(p: &WallFrameParams) -> (f64, f64) {
        (LW / 2.0, p.story_height * p.stories as f64 / 2.0)
    }

    /// The wall's slenderness angle `α = atan(b / h)` (rad).
    pub fn alpha(p: &WallFrameParams) -> f64 {
        let (b, h) = Self::wall_half_sizes(p);
        (b / h).atan()
    }

    /// Builds the model, applies gravity (LoadControl 0.1 x 10, then held) and sets the
    /// damping.
    pub fn build(p: &WallFrameParams) -> Result<Self, Error> {
        if p.stories == 0 || p.bays == 0 || p.frame_points < 2 || p.wall_points < 2 {
            return Err(Error::Invalid {
                model: "WallFrame",
                reason: format!(
                    "stories {} and bays {} must be >= 1, integration points {} / {} >= 2",
                    p.stories, p.bays, p.frame_points, p.wall_points
                ),
            });
        }
        let mut d = Domain::new(2, 3)?;
        let (n, hs) = (p.stories, p.story_height);
        // columns
        for line in 0..=p.bays {
            let (dead, _) = column_loads(p, line);
            for level in 0..=n {
                let node = Self::column_node(line, level);
                d.add_node(node, &[line as f64 * p.bay, level as f64 * hs])?;
                if level == 0 {
                    d.fix(node, &[true, true, true])?;
                } else {
                    d.set_mass(node, &[dead / G_IN, 0.0, 0.0])?;
                }
            }
        }
        // the wall
        let x_wall = -p.link_length;
        let m_floor = p.wall_dead / G_IN;
        let rotational = match p.base {
            Base::Fixed => 0.0,
            Base::Rocking(_) => {
                let (b, _) = Self::wall_half_sizes(p);
                4.0 / 3.0 * Self::wall_mass(p) * b * b / (n + 1) as f64
            }
        };
        for level in 0..=n {
            let node = Self::wall_node(level);
            d.add_node(node, &[x_wall, level as f64 * hs])?;
            let m = if level == 0 { 0.0 } else { m_floor };
            d.set_mass(node, &[m, 0.0, rotational])?;
        }
        let base = Self::wall_node(0);
        match p.base {
            Base::Fixed => d.fix(base, &[true, true, true])?,
            Base::Rocking(rb) => {
                d.fix(base, &[true, true, false])?;
                d.add_node(GROUND, &[x_wall, 0.0])?;
                d.fix(GROUND, &[true, true, true])?;
                Self::rocking_interface(&mut d, p, &rb)?;
            }
        }
        // members
        let frame_integ = BeamIntegration::lobatto(p.frame_points)?;
        let beam = p.beam.section()?;
        let ext = p.exterior_column.section()?;
        let int = p.interior_column.section()?;
        let member = |d: &mut Domain,
                      tag: EleTag,
                      a: NodeTag,
                      b: NodeTag,
                      sec: &FiberSection2d,
                      transf: GeomTransf|
         -> Result<(), Error> {
            let secs = vec![Box::new(sec.clone()) as Box<dyn Section>];
            d.add_element_with(tag, &[a, b], |nodes, coords| {
                ForceBeamColumn::new_2d(nodes, coords, 2, secs, &frame_integ, transf)
            })?;
            Ok(())
        };
        for line in 0..=p.bays {
            let sec = if line == 0 || line == p.bays {
                &ext
            } else {
                &int
            };
            for story in 1..=n {
                member(
                    &mut d,
                    Self::column_element(line, story),
                    Self::column_node(line, story - 1),
                    Self::column_node(line, story),
                    sec,
                    GeomTransf::PDelta,
                )?;
            }
        }
        for line in 0..p.bays {
            for level in 1..=n {
                member(
                    &mut d,
                    EleTag(2000 + 100 * line as u32 + level as u32),
                    Self::column_node(line, level),
                    Self::column_node(line + 1, level),
                    &beam,
                    GeomTransf::Linear,
                )?;
            }
        }
        let wall_sec = section_with_boundary_steel(p.wall_boundary_bar_area)?;
        let wall_integ = BeamIntegration::lobatto(p.wall_points)?;
        for story in 1..=n {
            let secs = vec![Box::new(wall_sec.clone()) as Box<dyn Section>];
            d.add_element_with(
                Self::wall_element(story),
                &[Self::wall_node(story - 1), Self::wall_node(story)],
                |nodes, coords| {
                    ForceBeamColumn::new_2d(nodes, coords, 2, secs, &wall_integ, GeomTransf::PDelta)
                },
            )?;
        }
        for level in 1..=n {
            let link: Box<dyn UniaxialMaterial> = Box::new(Elastic::new(29000.0)?);
            d.add_element_with(
                EleTag(4000 + level as u32),
                &[Self::wall_node(level), Self::column_node(0, level)],
                |nodes, coords| {
                    Truss::new(
                        nodes,
                        coords,
                        2,
                        p.link_area,
                        link,
                        TrussGeometry::Linear,
                        LineMass::None,
                    )
                },
            )?;
        }
        let periods = periods(&mut d, 9.min(n * (p.bays + 2)))?;
        Self::gravity(&mut d, p)?;
        let two_pi = 2.0 * std::f64::consts::PI;
        let last = periods.len() - 1;
        d.set_rayleigh(Rayleigh::from_two_modes(
            two_pi / periods[0],
            two_pi / periods[last],
            p.zeta,
            RayleighStiffness::Initial,
        )?)?;
        Ok(Self {
            domain: d,
            params: p.clone(),
            periods,
        })
    }

    /// The spring and the two impact elements between [`GROUND`] and the wall's base.
    fn rocking_interface(
        d: &mut Domain,
        p: &WallFrameParams,
        rb: &RockingBase,
    ) -> Result<(), Error> {
        let base = Self::wall_node(0);
        let (b, h) = Self::wall_half_sizes(p);
        let weight = (p.wall_dead + p.live_factor * p.wall_live) * p.stories as f64;
        let spring: Box<dyn UniaxialMaterial> =
            Box::new(ElasticBilin::rigid_plastic(weight * b, rb.theta_y)?);
        d.add_element_with(SPRING, &[GROUND, base], |nodes, coords| {
            ZeroLength::new(
                nodes,
                coords,
                2,
                3,
                vec![spring],
                &[3],
                Orientation::default(),
            )
        })?;
        let params = ImpactRockingParams {
            m_b: 0.0,
            m_r: Self::wall_mass(p),
            b,
            h,
            r_er: rb.r,
            r_el: 1.0,
            cp: rb.cp,
            thetadot_min: rb.thetadot_min,
            g: G_IN,
        };
        let left = ImpactRockingParams {
            r_er: 1.0,
            r_el: rb.r,
            ..params
        };
        for (tag, prm) in IMPACTS.into_iter().zip([params, left]) {
            d.add_element_with(tag, &[base, GROUND], |nodes, coords| {
                ZeroLengthImpactRocking::new(nodes, coords, 2, prm)
            })?;
        }
        Ok(())
    }

    /// `D + live_factor L` at every floor node, LoadControl 0.1 x 10, then held
    /// (`loadConst -time 0`).
    fn gravity(d: &mut Domain, p: &WallFrameParams) -> Result<(), Error> {
        let mut loads = Vec::new();
        for level in 1..=p.stories {
            for line in 0..=p.bays {
                let (dead, live) = column_loads(p, line);
                let w = dead + p.live_factor * live;
                loads.push(d.nodal_load(Self::column_node(line, level), &[0.0, -w, 0.0])?);
            }
            let w = p.wall_dead + p.live_factor * p.wall_live;
            loads.push(d.nodal_load(Self::wall_node(level), &[0.0, -w, 0.0])?);
        }
        d.add_pattern(LoadPattern::Plain {
            tag: 1,
            series: Box::new(LinearSeries(1.0)),
            loads,
            constant: None,
        })?;
        let mut an = Analysis::new(setup(Box::new(LoadControl::new(0.1)?), 1e-8)?);
        an.analyze(d, 10, 0.0, &mut [])?;
        d.load_const();
        d.set_time(0.0);
        Ok(())
    }
}

/// Newton with NormDispIncr `tol` (in, 20 iterations), the sparse LDLᵀ solver (every
/// element's tangent is symmetric) and reverse Cuthill-McKee numbering; on a failed step
/// KrylovNewton, NewtonLineSearch, then up to 4 halvings.
pub(crate) fn setup(integrator: Box<dyn Integrator>, tol: f64) -> Result<AnalysisSetup, Error> {
    Ok(AnalysisSetup::new(
        integrator,
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(tol, 20)?),
        Box::new(SparseCholesky::indefinite()),
    )
    .with_fallbacks(vec![
        Box::new(KrylovNewton::new(10)),
        Box::new(NewtonLineSearch::default()),
    ])
    .with_numberer(Numberer::Rcm)
    .with_policy(FallbackPolicy {
        try_algorithms: true,
        max_halvings: 4,
    }))
}
