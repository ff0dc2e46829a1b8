//! Fig. 5.4: mesh convergence of the force-based fiber model of the 9-story RC wall of
//! Section 5.3 (Fig. 5.3: 108 ft tall, 20 ft x 1.5 ft) under Takatori 090 (1995 Kobe): 1, 2
//! and 3 forceBeamColumn elements per story give the same peak top displacement.
//!
//! Fig. 5.3's reinforcement drawing is not in the text: the boundary elements, bar layout,
//! floor masses and gravity loads below are our choices (listed in the entry's inputs); the
//! materials are Tables 5.1-5.2 and the shear spring Eq. 5.1 (status `substitute`).

use crate::cases::frame9::periods;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::elements::{BeamIntegration, ForceBeamColumn, GeomTransf};
use seisfe::kernel::{ModelError, Section, SectionCode};
use seisfe::motions::{data::data_path, read_record, GroundMotion};
use seisfe::prelude::*;
use serde_json::json;

pub(super) fn entry() -> Entry {
    Entry {
        id: "fig5.4",
        title:
            "Mesh convergence of the force-based fiber model of the 9-story RC wall (Takatori 090)",
        status: Status::Substitute,
        // the quick form (three meshes, 8 s of record) takes ~20 s on a loaded 2-core machine
        quick_in_tests: false,
        run,
    }
}

const RECORD: &str = "RSN1120_KOBE_TAK090.AT2";
/// Story height (in), stories, wall length and thickness (in).
pub(super) const HS: f64 = 144.0;
pub(super) const STORIES: usize = 9;
pub(super) const LW: f64 = 240.0;
pub(super) const TW: f64 = 18.0;
/// Gravity per floor (kip) and g (in/s^2).
pub(super) const W_FLOOR: f64 = 240.0;
const G_IN: f64 = 386.089;
/// The record's accelerations come in m/s^2: to in/s^2.
const M_TO_IN: f64 = 1.0 / 0.0254;
/// Rayleigh damping ratio (Section 5.4.1: 5 % in modes 1 and 9).
const ZETA: f64 = 0.05;

fn err(e: impl std::fmt::Display) -> ValidationError {
    ValidationError::Other(format!("fig5.4 wall: {e}"))
}

/// Tables 5.1-5.2 (kip, in): 1 confined, 2 unconfined Concrete02; 3 #11, 4 #5 Steel02.
fn material(tag: u32) -> Result<FiberMaterial, ValidationError> {
    crate::cases::fiber_wall::material(tag)
}

/// The wall section: boundary elements 36 in long at both ends (confined core
/// 34.5 x 15 in, 1.5 in cover), 10 #11 per boundary element (5 per face, 8 in apart), the web
/// with #5 bars at 12 in on both faces; the fiber section aggregated with the Eq. 5.1 shear
/// spring (`G_eff = 0.04 E_c`, `kappa_s = 5/6`, `A_cv = 240 x 18 in^2`).
pub(super) fn section() -> Result<SectionAggregator, ValidationError> {
    let mut fibers = Vec::new();
    let mut rect = |tag: u32, ny: usize, i: (f64, f64), j: (f64, f64)| {
        let patch = Patch::rect(ny, 1, i, j).map_err(err)?;
        fibers.extend(patch.fibers(material(tag)?));
        Ok::<(), ValidationError>(())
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
                fibers.push(Fiber::new(y, z, 1.56, material(3)?).map_err(err)?);
            }
        }
    }
    for k in -6..=6 {
        for z in [-zb, zb] {
            fibers.push(Fiber::new(12.0 * k as f64, z, 0.31, material(4)?).map_err(err)?);
        }
    }
    let fiber = FiberSection2d::new(fibers).map_err(err)?;
    let ec = 57.0 * (5000.0_f64).sqrt();
    let spring = wall_shear_spring(0.04 * ec, 5.0 / 6.0, LW * TW).map_err(err)?;
    SectionAggregator::new(
        Some(Box::new(fiber)),
        vec![(
            Box::new(spring) as Box<dyn UniaxialMaterial>,
            SectionCode::Vy,
        )],
    )
    .map_err(err)
}

/// The fixed-base wall with `per_story` elements per story, gravity applied and held, and
/// Rayleigh damping; returns the domain and its roof node.
fn wall(per_story: usize, sec: &SectionAggregator) -> Result<(Domain, NodeTag), ValidationError> {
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
    let integ = BeamIntegration::lobatto(5).map_err(err)?;
    for k in 0..n {
        let tag = EleTag(k as u32 + 1);
        let (nodes, coords) =
            d.element_nodes(tag, &[NodeTag(k as u32 + 1), NodeTag(k as u32 + 2)])?;
        let secs = vec![Box::new(sec.clone()) as Box<dyn Section>];
        let el = ForceBeamColumn::new_2d(&nodes, &coords, 2, secs, &integ, GeomTransf::PDelta)
            .map_err(|source| ModelError::Element {
                element: tag,
                source,
            })?;
        d.add_element(tag, Box::new(el))?;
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

fn setup(
    integrator: Box<dyn seisfe::kernel::Integrator>,
) -> Result<AnalysisSetup, ValidationError> {
    Ok(AnalysisSetup {
        integrator,
        algorithm: Box::new(Newton::default()),
        fallback_algorithms: vec![
            Box::new(KrylovNewton::new(10)),
            Box::new(NewtonLineSearch::default()),
        ],
        test: Box::new(NormTest::norm_disp_incr(1e-8, 50)?),
        solver: Box::new(DenseLu::new()),
        numberer: Numberer::Plain,
        policy: FallbackPolicy {
            try_algorithms: true,
            max_halvings: 4,
        },
    })
}

/// Roof displacement history `(t, u)` of the wall with `per_story` elements per story under
/// the first `steps` steps of the record.
fn response(
    per_story: usize,
    sec: &SectionAggregator,
    record: &GroundMotion,
    steps: usize,
) -> Result<Vec<(f64, f64)>, ValidationError> {
    let (mut d, roof) = wall(per_story, sec)?;
    d.add_pattern(uniform_excitation(2, 0, record, M_TO_IN)?)?;
    let mut an = Analysis::new(setup(Box::new(Newmark::average_acceleration()))?);
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        an.step(&mut d, record.dt())?;
        out.push((d.time(), d.node_disp(roof, 0)?));
    }
    Ok(out)
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let record = read_record(data_path(&format!("ground_motions/{RECORD}"))?)?;
    let sec = section()?;
    // quick: the strong-motion window up to 8 s; full: the whole record
    let steps = if opts.quick {
        (8.0 / record.dt()).round() as usize
    } else {
        record.npts()
    };
    let mut plot = Plot::new(
        "Fig. 5.4: roof displacement of the 9-story wall, Takatori 090",
        "time (s)",
        "roof displacement (in)",
    );
    let mut peaks = Vec::new();
    for per_story in [1, 2, 3] {
        let h = response(per_story, &sec, &record, steps)?;
        peaks.push(h.iter().fold(0.0_f64, |m, p| m.max(p.1.abs())));
        plot = plot.line(
            &format!("{} element(s) per story", per_story),
            h.iter().step_by(2).copied().collect(),
        );
    }
    let checks = vec![
        Check::rel(
            "peak roof displacement, 1 vs 3 elements per story",
            peaks[0],
            peaks[2],
            0.03,
            "in",
        ),
        Check::rel(
            "peak roof displacement, 2 vs 3 elements per story",
            peaks[1],
            peaks[2],
            0.03,
            "in",
        ),
        // the comparison is made in the nonlinear range: peak roof drift above 0.2 %
        Check::at_most(
            "nonlinear range: -(peak roof drift) vs -0.2 %",
            -peaks[2] / (HS * STORIES as f64),
            -0.002,
            "-",
        ),
    ];
    Ok(Outcome {
        inputs: json!({
            "units": "kip, in, s",
            "wall": "9 stories x 144 in (108 ft), 240 x 18 in (Fig. 5.3), fixed base",
            "record": RECORD,
            "record_scale": 1.0,
            "duration_s": steps as f64 * record.dt(),
            "materials": "Tables 5.1-5.2: Concrete02 confined (-7.5, -0.00372, -1.5, -0.0186, 0.1, 0.5, 416.667), unconfined (-5.0, -0.00248, -1.0, -0.00496, 0.1, 0.5, 416.667); Steel02 #11 (70, 29000, 0.01, 18, 0.925, 0.15), #5 (65, 29000, 0.01, 15, 0.925, 0.15)",
            "section_choice": "boundary elements 36 in at each end: confined core 34.5 x 15 in (12 fibers), 1.5 in cover (face strips 12 fibers, end strip 1); web 168 in (28 fibers); 10 #11 per boundary element (5 per face, 8 in spacing); #5 at 12 in both faces in the web (26 bars)",
            "shear_spring": "Eq. 5.1: V = gamma G_eff kappa_s A_cv, G_eff = 0.04 Ec, Ec = 57 sqrt(5000 psi) ksi, kappa_s = 5/6, A_cv = 4320 in^2 (SectionAggregator, Vy)",
            "mass_choice": "240 kip per floor (tributary floor weight, so that the axial load at the base is 0.1 f'c Ag = 2160 kip), lumped at the floor nodes (horizontal), gravity as nodal loads",
            "elements": "forceBeamColumn, Lobatto 5, PDelta, 1 / 2 / 3 per story",
            "damping": "Rayleigh 5 % in modes 1 and 9 (Section 5.4.1), mass + initial stiffness",
            "analysis": "Newmark average acceleration, dt = record dt, Newton, NormDispIncr 1e-8 in",
        }),
        checks,
        plot: Some(plot),
        tables: json!({"peak_roof_disp_in": peaks}),
    })
}
