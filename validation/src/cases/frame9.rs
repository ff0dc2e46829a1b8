//! `reference/frame_modal_pdelta`: the 2D 3-bay 9-story steel moment frame (elastic
//! beam-columns, P-Delta columns), gravity by load control, then El Centro 1940 with 2 %
//! Rayleigh damping in modes 1 and 3 (mass and initial stiffness), Newmark average
//! acceleration, dt = 0.01 s, 20 s.

use crate::reference;
use crate::registry::ValidationError;
use seisfe::elements::GeomTransf;
use seisfe::models::{MemberProps, PlaneFrame};
use seisfe::motions::{data::data_path, read_record, G};
use seisfe::prelude::*;
use seisfe::solvers::eigen::DenseGeneralizedEigen;

/// The reference summary file.
pub const SUMMARY: &str = "reference/frame_modal_pdelta/summary.json";

/// Plate properties (fillets ignored) of a W shape from d, bf, tw, tf.
fn w_shape(v: &serde_json::Value, name: &str) -> Result<MemberProps, ValidationError> {
    let get = |k: &str| reference::number(v, &format!("/sections/{name}/{k}"), SUMMARY);
    let (d, bf, tw, tf) = (get("d")?, get("bf")?, get("tw")?, get("tf")?);
    let hw = d - 2.0 * tf;
    Ok(MemberProps {
        a: 2.0 * bf * tf + hw * tw,
        i: bf * d.powi(3) / 12.0 - (bf - tw) * hw.powi(3) / 12.0,
    })
}

/// The section names of the reference summary's list `key` (`columns_by_story`,
/// `beams_by_floor`).
pub(crate) fn section_names(
    summary: &serde_json::Value,
    key: &str,
) -> Result<Vec<String>, ValidationError> {
    summary
        .get(key)
        .and_then(|v| v.as_array())
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str().map(String::from))
                .collect()
        })
        .ok_or_else(|| ValidationError::Reference {
            file: SUMMARY.into(),
            message: format!("no {key}"),
        })
}

/// The frame of the reference, built from its section dimensions.
pub fn frame() -> Result<PlaneFrame, ValidationError> {
    let s = reference::json(SUMMARY)?;
    let names = |key: &str| section_names(&s, key);
    let columns = names("columns_by_story")?
        .iter()
        .map(|n| w_shape(&s, n))
        .collect::<Result<_, _>>()?;
    let beams = names("beams_by_floor")?
        .iter()
        .map(|n| w_shape(&s, n))
        .collect::<Result<_, _>>()?;
    Ok(PlaneFrame {
        bays: 3,
        bay_width: reference::number(&s, "/bay", SUMMARY)?,
        story_heights: reference::array(&s, "/story_heights", SUMMARY)?,
        columns,
        beams,
        e: 2.0e8,
        floor_mass: reference::number(&s, "/floor_mass_t", SUMMARY)?,
        column_transf: GeomTransf::PDelta,
        beam_transf: GeomTransf::Linear,
    })
}

/// Periods before and after gravity, and the analysis ready for the transient stage.
pub struct Prepared {
    /// The model after gravity (loads constant, time 0), with Rayleigh damping and the record.
    pub domain: Domain,
    /// Lowest 6 periods before gravity.
    pub periods_pre: Vec<f64>,
    /// Lowest 6 periods after gravity (P-Delta tangent).
    pub periods_post: Vec<f64>,
    /// Steps and dt of the transient stage.
    pub steps: usize,
    /// Time step.
    pub dt: f64,
}

/// The lowest `n` periods (dense generalized eigen on the current tangent).
pub fn periods(d: &mut Domain, n: usize) -> Result<Vec<f64>, ValidationError> {
    let mut eigen = EigenAnalysis::new(Box::new(DenseGeneralizedEigen::new()));
    Ok(eigen.solve(d, n)?.periods())
}

/// Builds the elastic model of the reference and prepares it (see [`prepare_domain`]).
pub fn prepare() -> Result<Prepared, ValidationError> {
    let f = frame()?;
    prepare_domain(f.build()?, &f, 1.0)
}

/// Computes the periods of a built frame model, applies gravity (W/6 at the exterior and W/3
/// at interior nodes, LoadControl 0.1 x 10, then `loadConst`), and sets up 2 % Rayleigh
/// damping in modes 1 and 3 (mass and initial stiffness) and El Centro x `scale`.
pub fn prepare_domain(
    mut d: Domain,
    f: &PlaneFrame,
    scale: f64,
) -> Result<Prepared, ValidationError> {
    let stories = f.story_heights.len();
    let periods_pre = periods(&mut d, 6)?;
    let w = f.floor_mass * G;
    let mut loads = Vec::new();
    for level in 1..=stories {
        for line in 0..=f.bays {
            let p = if line == 0 || line == f.bays {
                w / 6.0
            } else {
                w / 3.0
            };
            loads.push(d.nodal_load(PlaneFrame::node(line, level), &[0.0, -p, 0.0])?);
        }
    }
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads,
        constant: None,
    })?;
    let mut gravity = Analysis::new(AnalysisSetup {
        integrator: Box::new(LoadControl::new(0.1)?),
        algorithm: Box::new(Newton::default()),
        fallback_algorithms: vec![],
        test: Box::new(NormTest::norm_disp_incr(1e-10, 50)?),
        solver: Box::new(SparseLu::new()),
        numberer: Numberer::Rcm,
        policy: FallbackPolicy::default(),
    });
    gravity.analyze(&mut d, 10, 0.0, &mut [])?;
    d.load_const();
    d.set_time(0.0);
    let periods_post = periods(&mut d, 6)?;
    let two_pi = 2.0 * std::f64::consts::PI;
    d.set_rayleigh(Rayleigh::from_two_modes(
        two_pi / periods_pre[0],
        two_pi / periods_pre[2],
        0.02,
        RayleighStiffness::Initial,
    )?)?;
    let s = reference::json(SUMMARY)?;
    let record = read_record(data_path("ground_motions/elCentro.AT2")?)?;
    d.add_pattern(uniform_excitation(2, 0, &record, scale)?)?;
    let dt = reference::number(&s, "/dt", SUMMARY)?;
    let t_end = reference::number(&s, "/t_end", SUMMARY)?;
    Ok(Prepared {
        domain: d,
        periods_pre,
        periods_post,
        steps: (t_end / dt).round() as usize,
        dt,
    })
}

/// The transient analysis of the reference (Newton, NormDispIncr 1e-8, Newmark).
pub fn transient(neq: usize) -> Result<Analysis, ValidationError> {
    Ok(Analysis::new(AnalysisSetup {
        integrator: Box::new(Newmark::average_acceleration()),
        algorithm: Box::new(Newton::default()),
        fallback_algorithms: vec![Box::new(KrylovNewton::default())],
        test: Box::new(NormTest::norm_disp_incr(1e-8, 50)?),
        solver: default_solver(neq, false),
        numberer: Numberer::Rcm,
        policy: FallbackPolicy::default(),
    }))
}
