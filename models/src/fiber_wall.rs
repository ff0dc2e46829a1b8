//! `reference/fiber_cyclic`: the cantilever RC wall of OpenSees's fiber reference case
//! (README section 4, `model.py`). Kip-in units; 120 x 6 in section, 144 in tall; Concrete02
//! (confined boundary cores, unconfined cover and web) and Steel02 fibers; Corotational;
//! axial load 0.1 f'c Ag = 360 kip (LoadControl 0.1 x 10, then constant); then a cyclic
//! DisplacementControl protocol of the top node: 0.25, 0.5, 1, 1.5 and 2 % drift, two cycles
//! each, increments of at most 0.01 in.
//!
//! Two element models as the reference: 3 `forceBeamColumn` with Lobatto 5
//! ([`Variant::Force`]) and 6 `dispBeamColumn` with Lobatto 5 ([`Variant::Disp`]).

use crate::Error;
use seisfe_elements::{BeamIntegration, DispBeamColumn, ForceBeamColumn, GeomTransf};
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, FallbackPolicy, Integrator, LinearSeries, LoadPattern,
    NodeTag, Numberer, Section,
};
use seisfe_materials::{Concrete02, Fiber, FiberMaterial, FiberSection2d, Patch, Steel02};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{
    DisplacementControl, KrylovNewton, LoadControl, Newton, NewtonLineSearch, NormTest,
    TangentChoice,
};
use std::time::Instant;

/// Wall height (in).
pub const HW: f64 = 144.0;
/// Axial load 0.1 f'c Ag (kip).
pub const P_AX: f64 = 360.0;
/// Largest displacement increment of the protocol (in).
pub const DU_MAX: f64 = 0.01;

/// Which element model (the reference variants `force` and `disp`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// 3 forceBeamColumn, Lobatto 5.
    Force,
    /// 6 dispBeamColumn, Lobatto 5.
    Disp,
}

impl Variant {
    /// The reference's name of the variant (`force`, `disp`).
    pub fn name(self) -> &'static str {
        match self {
            Variant::Force => "force",
            Variant::Disp => "disp",
        }
    }

    /// Elements along the height.
    pub fn elements(self) -> usize {
        match self {
            Variant::Force => 3,
            Variant::Disp => 6,
        }
    }
}

/// The material of fiber tag `tag` (model.py: 1 confined and 2 unconfined Concrete02, 3 #11
/// and 4 #5 Steel02).
pub fn material(tag: u32) -> Result<FiberMaterial, Error> {
    Ok(match tag {
        1 => Concrete02::with_tension(-7.5, -0.00372, -1.5, -0.0186, 0.1, 0.5, 416.667)?.into(),
        2 => Concrete02::with_tension(-5.0, -0.00248, -1.0, -0.00496, 0.1, 0.5, 416.667)?.into(),
        3 => Steel02::with_transition(70.0, 29000.0, 0.01, 18.0, 0.925, 0.15)?.into(),
        4 => Steel02::with_transition(65.0, 29000.0, 0.01, 15.0, 0.925, 0.15)?.into(),
        _ => {
            return Err(Error::Invalid {
                model: "fiber_cyclic section",
                reason: format!("unknown material tag {tag}"),
            })
        }
    })
}

/// The wall section from an exact fiber list `(y, z, A, material tag)` (the reference run
/// writes it: `reference/fiber_cyclic/out/section_fibers.csv`).
pub fn section_from_fibers(fibers: &[(f64, f64, f64, u32)]) -> Result<FiberSection2d, Error> {
    let fibers = fibers
        .iter()
        .map(|&(y, z, a, tag)| Ok(Fiber::new(y, z, a, material(tag)?)?))
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(FiberSection2d::new(fibers)?)
}

/// The same section rebuilt from model.py's description with patches and bars: boundary
/// elements y in +-[40, 60] (confined core 19 x 1 cells over z in [-2, 2], face covers and a
/// 1 in end cover), an 80-cell web, 4 #11 bars per boundary element and 14 #5 web bars.
pub fn section_from_patches() -> Result<FiberSection2d, Error> {
    let mut fibers = Vec::new();
    let mut rect = |tag: u32, ny: usize, i: (f64, f64), j: (f64, f64)| {
        let patch = Patch::rect(ny, 1, i, j)?;
        fibers.extend(patch.fibers(material(tag)?));
        Ok::<(), Error>(())
    };
    for sgn in [1.0_f64, -1.0] {
        let (y0, y1) = ((40.0 * sgn).min(59.0 * sgn), (40.0 * sgn).max(59.0 * sgn));
        rect(1, 19, (y0, -2.0), (y1, 2.0))?;
        rect(2, 19, (y0, 2.0), (y1, 3.0))?;
        rect(2, 19, (y0, -3.0), (y1, -2.0))?;
        let (e0, e1) = ((59.0 * sgn).min(60.0 * sgn), (59.0 * sgn).max(60.0 * sgn));
        rect(2, 1, (e0, -3.0), (e1, 3.0))?;
    }
    rect(2, 80, (-40.0, -3.0), (40.0, 3.0))?;
    for sgn in [1.0, -1.0] {
        for yb in [57.5, 47.5] {
            for zb in [-1.5, 1.5] {
                fibers.push(Fiber::new(sgn * yb, zb, 1.56, material(3)?)?);
            }
        }
    }
    for k in -3..=3 {
        for zb in [-1.5, 1.5] {
            fibers.push(Fiber::new(12.0 * k as f64, zb, 0.31, material(4)?)?);
        }
    }
    Ok(FiberSection2d::new(fibers)?)
}

/// Protocol legs: 0.25, 0.5, 1, 1.5, 2 % drift, two cycles each, back to 0 at the end; each
/// leg split into `ceil(|leg| / DU_MAX)` equal increments. Returns `(increment, steps)`.
pub fn legs() -> Vec<(f64, usize)> {
    let mut pts = vec![0.0];
    for d in [0.25, 0.5, 1.0, 1.5, 2.0] {
        let a = d / 100.0 * HW;
        pts.extend([a, -a, a, -a]);
    }
    pts.push(0.0);
    pts.windows(2)
        .map(|w| {
            let n = ((w[1] - w[0]).abs() / DU_MAX - 1e-9).ceil() as usize;
            ((w[1] - w[0]) / n as f64, n)
        })
        .collect()
}

/// Steps of the protocol's first `cycles` amplitudes (two cycles each).
pub fn steps_of_amplitudes(amplitudes: usize) -> usize {
    legs().iter().take(4 * amplitudes).map(|l| l.1).sum()
}

/// Newton with model.py's test (NormDispIncr 1e-8 in, 100 iterations); on failure Newton
/// with the initial tangent, NewtonLineSearch, KrylovNewton (model.py's fallback order),
/// then halving of the increment.
fn setup(integrator: Box<dyn Integrator>) -> Result<AnalysisSetup, Error> {
    Ok(AnalysisSetup::new(
        integrator,
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-8, 100)?),
        Box::new(DenseLu::new()),
    )
    .with_fallbacks(vec![
        Box::new(Newton::new(TangentChoice::Initial)),
        Box::new(NewtonLineSearch::default()),
        Box::new(KrylovNewton::new(10)),
    ])
    .with_numberer(Numberer::Plain)
    .with_policy(FallbackPolicy {
        try_algorithms: true,
        max_halvings: 4,
    }))
}

/// The wall of `variant` with the axial load applied and held constant (time reset to 0),
/// and the lateral reference load (1 kip at the top) in place. Returns the domain and the
/// top node.
pub fn build(variant: Variant, sec: &FiberSection2d) -> Result<(Domain, NodeTag), Error> {
    let nel = variant.elements();
    let mut d = Domain::new(2, 3)?;
    let y = |k: usize| HW * k as f64 / nel as f64;
    for k in 0..=nel {
        d.add_node(NodeTag(k as u32 + 1), &[0.0, y(k)])?;
    }
    d.fix(NodeTag(1), &[true, true, true])?;
    let integ = BeamIntegration::lobatto(5)?;
    for k in 0..nel {
        let tag = EleTag(k as u32 + 1);
        let ends = [NodeTag(k as u32 + 1), NodeTag(k as u32 + 2)];
        let secs = vec![Box::new(sec.clone()) as Box<dyn Section>];
        let corot = GeomTransf::Corotational;
        match variant {
            Variant::Force => d.add_element_with(tag, &ends, |nodes, coords| {
                ForceBeamColumn::new_2d(nodes, coords, 2, secs, &integ, corot)
            })?,
            Variant::Disp => d.add_element_with(tag, &ends, |nodes, coords| {
                DispBeamColumn::new_2d(nodes, coords, 2, secs, &integ, corot)
            })?,
        };
    }
    let top = NodeTag(nel as u32 + 1);
    let load = d.nodal_load(top, &[0.0, -P_AX, 0.0])?;
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![load],
        constant: None,
    })?;
    let mut gravity = Analysis::new(setup(Box::new(LoadControl::new(0.1)?))?);
    gravity.analyze(&mut d, 10, 0.1, &mut [])?;
    d.load_const();
    d.set_time(0.0);
    let lateral = d.nodal_load(top, &[1.0, 0.0, 0.0])?;
    d.add_pattern(LoadPattern::Plain {
        tag: 2,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![lateral],
        constant: None,
    })?;
    Ok((d, top))
}

/// Result of a cyclic run.
#[derive(Clone, Debug, Default)]
pub struct Run {
    /// `(u_top, base shear)` per step.
    pub rows: Vec<(f64, f64)>,
    /// Newton iterations summed over the steps.
    pub iterations: usize,
    /// Steps that needed a fallback (another algorithm or a halved increment).
    pub fallback_steps: usize,
    /// Wall time of the cyclic loop (s).
    pub seconds: f64,
}

/// Runs the first `max_steps` steps of the cyclic protocol on a built wall ([`build`]);
/// `record` false skips the per-step reaction recording (for benchmarks);
/// `parallel_threshold` is passed to [`Analysis::set_parallel_threshold`] (`None`: default).
pub fn run_cyclic(
    d: &mut Domain,
    top: NodeTag,
    max_steps: usize,
    record: bool,
    parallel_threshold: Option<usize>,
) -> Result<Run, Error> {
    let mut an = Analysis::new(setup(Box::new(DisplacementControl::new(top, 0, DU_MAX)?))?);
    if let Some(threshold) = parallel_threshold {
        an.set_parallel_threshold(threshold);
    }
    let mut out = Run::default();
    let t0 = Instant::now();
    let mut done = 0;
    'legs: for (du, n) in legs() {
        an.setup_mut().integrator = Box::new(DisplacementControl::new(top, 0, du)?);
        for _ in 0..n {
            if done == max_steps {
                break 'legs;
            }
            let rep = an.step(d, 0.0)?;
            done += 1;
            out.iterations += rep.iterations;
            out.fallback_steps += usize::from(!rep.fallbacks.is_empty());
            if record {
                let u = d.node_disp(top, 0)?;
                let v = -d.node_reaction(NodeTag(1), 0)?;
                out.rows.push((u, v));
            }
        }
    }
    out.seconds = t0.elapsed().as_secs_f64();
    Ok(out)
}

/// Builds the wall of `variant` and runs the first `max_steps` steps of the protocol.
pub fn run(variant: Variant, sec: &FiberSection2d, max_steps: usize) -> Result<Run, Error> {
    let (mut d, top) = build(variant, sec)?;
    run_cyclic(&mut d, top, max_steps, true, None)
}

/// Comparison of a run with the reference over their common steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    /// Peak |V| of the reference over the steps compared (kip).
    pub peak: f64,
    /// max |V - V_ref| / peak.
    pub worst: f64,
    /// Largest |u - u_ref| (in): the protocols must coincide.
    pub max_du: f64,
}

/// Compares `(u, V)` rows step by step.
pub fn compare(run: &[(f64, f64)], reference: &[(f64, f64)]) -> Comparison {
    let n = run.len().min(reference.len());
    let peak = reference[..n].iter().fold(0.0_f64, |m, r| m.max(r.1.abs()));
    let (mut worst, mut max_du) = (0.0_f64, 0.0_f64);
    for (a, b) in run[..n].iter().zip(&reference[..n]) {
        worst = worst.max((a.1 - b.1).abs() / peak);
        max_du = max_du.max((a.0 - b.0).abs());
    }
    Comparison {
        peak,
        worst,
        max_du,
    }
}

/// Peak base shear of every half cycle (leg of the protocol): the largest `|V|` with the sign
/// of the leg's target, one entry per leg that the rows cover completely; the last leg
/// (back to zero) is left out.
pub fn half_cycle_peaks(rows: &[(f64, f64)]) -> Vec<f64> {
    let mut out = Vec::new();
    let mut start = 0;
    let legs = legs();
    for (du, n) in legs.iter().take(legs.len() - 1) {
        if start + n > rows.len() {
            break;
        }
        let seg = &rows[start..start + n];
        let peak = if *du > 0.0 {
            seg.iter().map(|r| r.1).fold(f64::MIN, f64::max)
        } else {
            seg.iter().map(|r| r.1).fold(f64::MAX, f64::min)
        };
        out.push(peak);
        start += n;
    }
    out
}
