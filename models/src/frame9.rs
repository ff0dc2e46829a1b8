//! `reference/frame_modal_pdelta`: the 2D 3-bay 9-story steel moment frame (elastic
//! beam-columns, P-Delta columns), gravity by load control, then El Centro 1940 with 2 %
//! Rayleigh damping in modes 1 and 3 (mass and initial stiffness), Newmark average
//! acceleration, dt = 0.01 s, 20 s. The frame's dimensions and W shapes are those of the
//! reference's `summary.json` ([`Frame9::from_summary`]); the caller reads the file.

use crate::excitation::uniform_excitation;
use crate::frame::{MemberProps, PlaneFrame};
use crate::Error;
use seisfe_elements::GeomTransf;
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EigenAnalysis, LinearSeries, LoadPattern, Rayleigh,
    RayleighStiffness,
};
use seisfe_motions::{data::data_path, read_record, G};
use seisfe_solvers::eigen::DenseGeneralizedEigen;
use seisfe_solvers::linear::{Storage, SymmetryAware};
use seisfe_solvers::setup::OpenSeesDefaults;
use seisfe_solvers::{KrylovNewton, NormTest};

/// The reference summary file (relative to the data directory).
pub const SUMMARY: &str = "reference/frame_modal_pdelta/summary.json";

/// Plate dimensions of a W shape (m): depth, flange width, web and flange thickness.
#[derive(Clone, Debug, PartialEq)]
pub struct WShape {
    /// Name, e.g. `W14x257`.
    pub name: String,
    /// Depth `d`.
    pub d: f64,
    /// Flange width `bf`.
    pub bf: f64,
    /// Web thickness `tw`.
    pub tw: f64,
    /// Flange thickness `tf`.
    pub tf: f64,
}

impl WShape {
    /// Plate properties (fillets ignored): `A = 2 bf tf + hw tw`,
    /// `I = bf d^3 / 12 - (bf - tw) hw^3 / 12`, `hw = d - 2 tf`.
    pub fn props(&self) -> MemberProps {
        let hw = self.d - 2.0 * self.tf;
        MemberProps {
            a: 2.0 * self.bf * self.tf + hw * self.tw,
            i: self.bf * self.d.powi(3) / 12.0 - (self.bf - self.tw) * hw.powi(3) / 12.0,
        }
    }
}

/// The reference frame's parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame9 {
    /// Bay width (m); 3 bays.
    pub bay_width: f64,
    /// Story heights, bottom up (m).
    pub story_heights: Vec<f64>,
    /// Column shape per story.
    pub columns: Vec<WShape>,
    /// Beam shape per floor.
    pub beams: Vec<WShape>,
    /// Mass per floor (t).
    pub floor_mass: f64,
    /// Time step of the transient stage (s).
    pub dt: f64,
    /// Duration of the transient stage (s).
    pub t_end: f64,
}

/// Young's modulus of the steel (kPa).
pub const E: f64 = 2.0e8;
/// Bays of the frame.
pub const BAYS: usize = 3;

fn invalid(reason: String) -> Error {
    Error::Invalid {
        model: "frame_modal_pdelta summary",
        reason,
    }
}

fn number(v: &serde_json::Value, pointer: &str) -> Result<f64, Error> {
    v.pointer(pointer)
        .and_then(|x| x.as_f64())
        .ok_or_else(|| invalid(format!("no number at {pointer}")))
}

impl Frame9 {
    /// The frame described by the reference's `summary.json` (parsed by the caller):
    /// `bay`, `story_heights`, `floor_mass_t`, `dt`, `t_end`, the section names
    /// `columns_by_story` and `beams_by_floor` and their `sections/NAME/{d,bf,tw,tf}`.
    pub fn from_summary(s: &serde_json::Value) -> Result<Self, Error> {
        let shapes = |key: &str| -> Result<Vec<WShape>, Error> {
            let names = s
                .get(key)
                .and_then(|v| v.as_array())
                .ok_or_else(|| invalid(format!("no {key}")))?;
            names
                .iter()
                .filter_map(|x| x.as_str())
                .map(|name| {
                    let get = |k: &str| number(s, &format!("/sections/{name}/{k}"));
                    Ok(WShape {
                        name: name.to_string(),
                        d: get("d")?,
                        bf: get("bf")?,
                        tw: get("tw")?,
                        tf: get("tf")?,
                    })
                })
                .collect()
        };
        let story_heights = s
            .pointer("/story_heights")
            .and_then(|v| v.as_array())
            .map(|a| a.iter().filter_map(|x| x.as_f64()).collect())
            .ok_or_else(|| invalid("no numeric array at /story_heights".into()))?;
        Ok(Self {
            bay_width: number(s, "/bay")?,
            story_heights,
            columns: shapes("columns_by_story")?,
            beams: shapes("beams_by_floor")?,
            floor_mass: number(s, "/floor_mass_t")?,
            dt: number(s, "/dt")?,
            t_end: number(s, "/t_end")?,
        })
    }

    /// The elastic frame: the shapes' plate properties, columns P-Delta, beams linear.
    pub fn plane_frame(&self) -> PlaneFrame {
        PlaneFrame {
            bays: BAYS,
            bay_width: self.bay_width,
            story_heights: self.story_heights.clone(),
            columns: self.columns.iter().map(WShape::props).collect(),
            beams: self.beams.iter().map(WShape::props).collect(),
            e: E,
            floor_mass: self.floor_mass,
            column_transf: GeomTransf::PDelta,
            beam_transf: GeomTransf::Linear,
        }
    }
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
pub fn periods(d: &mut Domain, n: usize) -> Result<Vec<f64>, Error> {
    let mut eigen = EigenAnalysis::new(Box::new(DenseGeneralizedEigen::new()));
    Ok(eigen.solve(d, n)?.periods())
}

/// Builds the elastic model of the reference and prepares it (see [`prepare_domain`]).
pub fn prepare(f: &Frame9) -> Result<Prepared, Error> {
    prepare_domain(f.plane_frame().build()?, f, 1.0)
}

/// Computes the periods of a built frame model, applies gravity (W/6 at the exterior and W/3
/// at interior nodes, LoadControl 0.1 x 10, then `loadConst`), and sets up 2 % Rayleigh
/// damping in modes 1 and 3 (mass and initial stiffness) and El Centro x `scale`.
pub fn prepare_domain(mut d: Domain, f: &Frame9, scale: f64) -> Result<Prepared, Error> {
    let stories = f.story_heights.len();
    let periods_pre = periods(&mut d, 6)?;
    let w = f.floor_mass * G;
    let mut loads = Vec::new();
    for level in 1..=stories {
        for line in 0..=BAYS {
            let p = if line == 0 || line == BAYS {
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
    let mut gravity = Analysis::new(
        AnalysisSetup::load_control(d.total_dofs(), 0.1)?
            .with_test(Box::new(NormTest::norm_disp_incr(1e-10, 50)?))
            .with_solver(Box::new(SymmetryAware::new(Storage::BySize))),
    );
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
    let record = read_record(data_path("ground_motions/elCentro.AT2")?)?;
    d.add_pattern(uniform_excitation(2, 0, &record, scale)?)?;
    Ok(Prepared {
        domain: d,
        periods_pre,
        periods_post,
        steps: (f.t_end / f.dt).round() as usize,
        dt: f.dt,
    })
}

/// The transient analysis of the reference (Newton, NormDispIncr 1e-8, Newmark; on a failed
/// step KrylovNewton).
pub fn transient(neq: usize) -> Result<Analysis, Error> {
    Ok(Analysis::new(
        AnalysisSetup::transient(neq)
            .with_fallbacks(vec![Box::new(KrylovNewton::default())])
            .with_test(Box::new(NormTest::norm_disp_incr(1e-8, 50)?)),
    ))
}
