//! The runs behind the DRB convergence studies (Figs. 4.19-4.25): the 4 m x 12 m block
//! (density 25 t/m³, `E_b = 30e9` kPa, `E_f = 30e9` kN/m³) as a
//! [`DeformableRockingBody`] under one input, for one setting of integrator, element count
//! and time step, and the analytical (Housner) block under the same input.

use crate::reference;
use crate::registry::ValidationError;
use seisfe::kernel::{PathSeries, TimeSeries, TrigSeries};
use seisfe::motions::pulses::TypeA;
use seisfe::motions::{data::data_path, read_record, Excitation, GroundMotion, G};
use seisfe::rocking::fe::{DeformableRockingBody, FeHistory, Scheme, TransientOptions};
use seisfe::rocking::rigid::{rock, BlockState, RigidBlock, RockingResponse};
use seisfe::rocking::RockingOptions;

/// The block: `2b x 2h = 4 m x 12 m`.
pub(super) fn block() -> Result<RigidBlock, ValidationError> {
    Ok(RigidBlock::new(2.0, 6.0)?)
}

/// Its mass: 4 x 12 x 1 m at 25 t/m³.
pub(super) const MASS: f64 = 1200.0;

/// Output step of the analytical block.
const HOUSNER_DT: f64 = 1e-3;

/// A ground motion of the studies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Input {
    /// Takatori 090, Kobe 1995 (`RSN1120_KOBE_TAK090.AT2`, unscaled; Fig. 4.18).
    Takatori,
    /// El Centro Array #12, 140 (`H-E12140.AT2`) x 5 (Fig. 4.23), as `reference/rock_drb`.
    ElCentro,
    /// The one-sine pulse of `reference/rock_drb`: 0.5 g, `T_p = 1.5 s`.
    Pulse,
}

/// An input ready for both models.
pub(super) struct Loaded {
    /// The record in m/s² (records only).
    record: Option<GroundMotion>,
    /// Its duration (s).
    pub duration: f64,
}

impl Input {
    /// Short name (OpenSees reference file prefix for El Centro and the pulse).
    pub fn name(self) -> &'static str {
        match self {
            Input::Takatori => "takatori",
            Input::ElCentro => "rec",
            Input::Pulse => "pulse",
        }
    }

    /// Reads the record (if any).
    pub fn load(self) -> Result<Loaded, ValidationError> {
        let read = |file: &str, scale: f64| -> Result<GroundMotion, ValidationError> {
            let gm = read_record(data_path(&format!("ground_motions/{file}"))?)?;
            Ok(gm.to_si().scaled(scale)?)
        };
        let record = match self {
            Input::Takatori => Some(read("RSN1120_KOBE_TAK090.AT2", 1.0)?),
            Input::ElCentro => Some(read("H-E12140.AT2", 5.0)?),
            Input::Pulse => None,
        };
        let duration = record
            .as_ref()
            .map_or(10.0, |r| (r.npts() - 1) as f64 * r.dt());
        Ok(Loaded { record, duration })
    }
}

impl Loaded {
    fn series(&self) -> Result<Box<dyn TimeSeries>, ValidationError> {
        Ok(match &self.record {
            Some(r) => Box::new(PathSeries::new(r.dt(), r.accelerations().to_vec(), 1.0)?),
            None => Box::new(TrigSeries::new(0.0, 1.5, 1.5, 0.5 * G)?),
        })
    }

    /// The analytical block over `t_end`, output every [`HOUSNER_DT`].
    pub fn housner(&self, t_end: f64) -> Result<RockingResponse, ValidationError> {
        let blk = block()?;
        let pulse = TypeA::new(0.5 * G, 1.5)?;
        let (ag, opts): (&dyn Excitation, _) = match &self.record {
            Some(r) => (r, RockingOptions::new(t_end).with_record_breakpoints(r)),
            None => (&pulse, RockingOptions::new(t_end).with_breakpoints(&[1.5])),
        };
        let mut opts = opts;
        opts.output_dt = HOUSNER_DT;
        Ok(rock(&blk, ag, &BlockState::at_rest(0.0), &opts)?)
    }

    /// The DRB with `v`'s settings over `t_end`.
    pub fn drb(&self, v: &Variant, t_end: f64) -> Result<FeHistory, ValidationError> {
        let mut drb = DeformableRockingBody::new(block()?, MASS)?;
        drb.nel = v.nel;
        let mut model = drb.build()?;
        let mut opts = TransientOptions::new(v.dt, t_end);
        opts.scheme = v.scheme;
        Ok(model.run(self.series()?, &opts)?)
    }
}

/// One setting of a study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Variant {
    /// Column elements.
    pub nel: usize,
    /// Integrator.
    pub scheme: Scheme,
    /// Time step (s).
    pub dt: f64,
}

impl Variant {
    /// `nel5 Newmark dt 1e-3`, `nel10 HHT(0.9) dt 1e-4`.
    pub fn label(&self) -> String {
        let scheme = match self.scheme {
            Scheme::Newmark => "Newmark".to_string(),
            Scheme::Hht(a) => format!("HHT({a})"),
        };
        format!("nel{} {scheme} dt {:e}", self.nel, self.dt)
    }

    /// The `reference/rock_drb` file of these settings, if OpenSees ran them.
    pub fn opensees_file(&self, input: Input) -> Option<String> {
        let scheme = match self.scheme {
            Scheme::Newmark => "newmark",
            Scheme::Hht(0.9) => "hht09",
            Scheme::Hht(_) => return None,
        };
        let dt = if self.dt == 1e-3 {
            "1e-3"
        } else if self.dt == 1e-4 {
            "1e-4"
        } else {
            return None;
        };
        (input != Input::Takatori).then(|| {
            format!(
                "reference/rock_drb/out/{}_nel{}_{scheme}_dt{dt}.csv",
                input.name(),
                self.nel
            )
        })
    }
}

/// An OpenSees history: time and `theta_base` (decimated as stored).
pub(super) fn opensees(file: &str) -> Result<(Vec<f64>, Vec<f64>), ValidationError> {
    let (header, rows) = reference::csv(file)?;
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| ValidationError::Reference {
                file: file.to_string(),
                message: format!("no column `{name}`"),
            })
    };
    let (it, ith) = (col("time")?, col("theta_base")?);
    Ok((
        rows.iter().map(|r| r[it]).collect(),
        rows.iter().map(|r| r[ith]).collect(),
    ))
}
