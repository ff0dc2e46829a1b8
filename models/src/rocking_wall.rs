//! The free-standing 9-story rocking shear wall of Section 5.3 (Figs. 5.5-5.15): the wall of
//! [`crate::wall9`] (9 stories x 144 in, 240 x 18 in,
//! kip-in-s) made to rock on its base with the FE rocking models of Chapter 4 (SM, DRB,
//! augmented DRB, impact element), rigid (`E_b = 30e7`, elastic beams) or flexible (the
//! force-based fiber wall of Section 5.2), under El Centro Array #12, 140 x 5, and the
//! analytical rigid block of the same geometry under the same record.
//!
//! Choices the text leaves open (hence `substitute`): the wall's weight, 240 kip per floor
//! (that of `fig5.4`) spread uniformly over the height as the block the analytical model
//! assumes (one element per story, `m / 9` per floor node, half at the base and the roof);
//! the wall's width enters through the rotational-mass correction `ΔI_o` of each model
//! instead of Fig. 5.5's rigid arms (the same inertia about the pivots); g = 9.81 m/s² in
//! inches; the Newmark `β = (γ + 1/2)² / 4` for `γ ≠ 1/2`.

use crate::wall9::{section, HS, LW, STORIES, TW, W_FLOOR};
use crate::Error;
use seisfe_elements::{BeamIntegration, ElasticSection2d, GeomTransf, ImpactRockingParams};
use seisfe_kernel::{PathSeries, Section};
use seisfe_motions::{data::data_path, read_record, GroundMotion, G};
use seisfe_rocking::fe::{
    ColumnBeams, ColumnModel, DeformableRockingBody, FeHistory, HalfSpace, ImpactBody,
    ImpactRockingColumn, Scheme, SpringModel, TransientOptions,
};
use seisfe_rocking::rigid::{rock, BlockState, RigidBlock, RockingResponse};
use seisfe_rocking::RockingOptions;

/// Inches per metre.
const IN_PER_M: f64 = 1.0 / 0.0254;
/// g in in/s² (the records' 9.81 m/s², so that the FE wall and the analytical block see
/// the same g).
pub const G_IN: f64 = G * IN_PER_M;
/// Scale of the record.
const SCALE: f64 = 5.0;
/// Young's modulus of the rigid wall `E_b = 30e7` (Section 5.3).
pub const E_RIGID: f64 = 30e7;

/// The record, El Centro Array #12, 140 (`H-E12140.AT2`) x 5, in m/s².
pub fn record() -> Result<GroundMotion, Error> {
    let gm = read_record(data_path("ground_motions/H-E12140.AT2")?)?;
    Ok(gm.to_si().scaled(SCALE)?)
}

/// Half width `b` and half height `h` of the wall (in).
pub fn half_sizes() -> (f64, f64) {
    (LW / 2.0, HS * STORIES as f64 / 2.0)
}

/// The wall as a rigid block in inches, g in in/s².
pub fn block() -> Result<RigidBlock, Error> {
    let (b, h) = half_sizes();
    Ok(RigidBlock::new(b, h).and_then(|blk| blk.with_gravity(G_IN))?)
}

/// The wall's mass (kip s²/in): 240 kip per floor.
pub fn mass() -> f64 {
    W_FLOOR * STORIES as f64 / G_IN
}

/// The analytical rigid block (Housner impacts, `r = 1 - 1.5 sin² α`) under the record over
/// `t_end`, output every 5 ms.
pub fn housner(gm: &GroundMotion, t_end: f64) -> Result<RockingResponse, Error> {
    let (b, h) = half_sizes();
    let blk = RigidBlock::new(b / IN_PER_M, h / IN_PER_M)?;
    let mut opts = RockingOptions::new(t_end).with_record_breakpoints(gm);
    opts.output_dt = 5e-3;
    Ok(rock(&blk, gm, &BlockState::at_rest(0.0), &opts)?)
}

/// Rigid (elastic `E_b = 30e7`) or flexible (fiber) wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wall {
    /// Elastic beams, `E_b = 30e7` ksi, the gross section 240 x 18 in.
    Rigid,
    /// The force-based fiber wall of `fig5.4` (Lobatto 5, Corotational).
    Flexible,
}

impl Wall {
    /// The column's beams.
    pub fn beams(self) -> Result<ColumnBeams, Error> {
        Ok(match self {
            Wall::Rigid => ColumnBeams::Elastic(ElasticSection2d {
                e: E_RIGID,
                a: LW * TW,
                iz: TW * LW.powi(3) / 12.0,
            }),
            Wall::Flexible => ColumnBeams::Force {
                section: Box::new(section()?) as Box<dyn Section>,
                integration: BeamIntegration::lobatto(5)?,
                transf: GeomTransf::Corotational,
            },
        })
    }

    /// `rigid` / `flexible`.
    pub fn name(self) -> &'static str {
        match self {
            Wall::Rigid => "rigid",
            Wall::Flexible => "flexible",
        }
    }
}

/// Which FE rocking model (Section 4.3) with its model parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// Spring model.
    Sm,
    /// DRB with contact stiffness `E_f` (kip/in³).
    Drb(f64),
    /// Augmented DRB (`E_f = 30e9`) on the half-space [`soil`], run at [`augmented_dt`].
    AugmentedDrb,
    /// Two impact elements (`r`, `C_p`, `θ̇_min`) and the rotational spring (Fig. 5.13).
    Impact(f64, f64, f64),
}

/// Contact stiffness of the DRB fibers chosen in Section 5.3: `E_f = 30e9` kip/in³.
pub const E_F: f64 = 30e9;

/// The augmented DRB's half-space: `ρ = 2.5 t/m³`, `V_s = 1000 m/s`, `ν = 0.3` (those of
/// `fig4.30`; the text gives none for the wall), in kip-in-s.
pub fn soil() -> Result<HalfSpace, Error> {
    // 1 kip s²/in⁴ = (4448.2216 N s² / 0.0254 m) / (0.0254 m)³ in kg/m³
    let kg_m3 = 4448.2216152605 / 0.0254_f64.powi(4);
    Ok(HalfSpace::new(2.5e3 / kg_m3, 1000.0 * IN_PER_M, 0.3)?)
}

/// Steps per vertical period `T_v` of the wall on the support that the augmented DRB's time
/// step resolves.
const STEPS_PER_TV: f64 = 100.0;

/// Time step of the augmented DRB: the record's 5 ms divided into the fewest equal steps
/// no longer than `T_v / 100`, `T_v = 2π √(m / K_v)` the wall bouncing on the support's
/// vertical spring (0.054 s with [`soil`]: `dt` = 0.5 ms). At 5 ms (11 steps per `T_v`)
/// the rigid wall overturns after 24 s under the record; its peak converges as `dt` falls
/// (0.93 α at 2 ms, 0.89 α at 1 ms, 0.800 α at 0.5 ms, 0.802 α at 0.2 ms).
pub fn augmented_dt() -> Result<f64, Error> {
    let tv = soil()?
        .rectangular(half_sizes().0, TW / 2.0)
        .and_then(|f| f.vertical_period(mass()))?;
    let dt = 5e-3;
    Ok(dt / (dt * STEPS_PER_TV / tv).ceil())
}

impl Model {
    /// Builds the model of `wall` (gravity applied).
    pub fn build(self, wall: Wall) -> Result<ColumnModel, Error> {
        let blk = block()?;
        let beams = wall.beams()?;
        let nel = STORIES;
        let model = match self {
            Model::Sm => {
                let mut sm = SpringModel::new(blk, mass())?;
                sm.nel = nel;
                sm.build_with(&beams)
            }
            Model::Drb(_) | Model::AugmentedDrb => {
                let mut drb = DeformableRockingBody::new(blk, mass())?;
                drb.nel = nel;
                drb.thickness = TW;
                drb.e_b = E_RIGID;
                if let Model::Drb(e_f) = self {
                    drb.e_f = e_f;
                } else {
                    drb.e_f = E_F;
                    drb.support = Some(soil()?);
                }
                drb.build_with(&beams)
            }
            Model::Impact(r, cp, thetadot_min) => {
                let (b, h) = half_sizes();
                let mut m = ImpactRockingColumn::new(ImpactRockingParams {
                    m_b: 0.0,
                    m_r: mass(),
                    b,
                    h,
                    r_er: r,
                    r_el: r,
                    cp,
                    thetadot_min,
                    g: G_IN,
                });
                m.nel = nel;
                m.body = ImpactBody::Uniform;
                m.two_pivots = true;
                m.build_with(&beams)
            }
        };
        Ok(model?)
    }
}

/// One run: model, wall, integrator settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Run {
    /// The FE model.
    pub model: Model,
    /// Rigid or flexible.
    pub wall: Wall,
    /// Integrator.
    pub scheme: Scheme,
    /// Newmark's γ (with `Scheme::Newmark`).
    pub gamma: f64,
    /// Time step (s).
    pub dt: f64,
    /// NormDispIncr tolerance (in).
    pub tol: f64,
}

impl Run {
    /// Newmark `γ`, `dt = 5 ms`, tolerance 1e-8.
    pub fn newmark(model: Model, wall: Wall, gamma: f64) -> Self {
        Self {
            model,
            wall,
            scheme: Scheme::Newmark,
            gamma,
            dt: 5e-3,
            tol: 1e-8,
        }
    }

    /// HHT `α`, `dt = 5 ms`, tolerance 1e-8.
    pub fn hht(model: Model, wall: Wall, alpha: f64) -> Self {
        Self {
            scheme: Scheme::Hht(alpha),
            ..Self::newmark(model, wall, 0.5)
        }
    }

    /// A label such as `SM rigid Newmark gamma 1 dt 5e-3`.
    pub fn label(&self) -> String {
        let model = match self.model {
            Model::Sm => "SM".to_string(),
            Model::Drb(e_f) => format!("DRB E_f {e_f:e}"),
            Model::AugmentedDrb => "augmented DRB".to_string(),
            Model::Impact(r, cp, tdm) => format!("impact r {r} Cp {cp} thetadot_min {tdm}"),
        };
        let scheme = match self.scheme {
            Scheme::Newmark => format!("Newmark gamma {}", self.gamma),
            Scheme::Hht(a) => format!("HHT alpha {a}"),
        };
        format!(
            "{model} {} {scheme} dt {:e} tol {:e}",
            self.wall.name(),
            self.dt,
            self.tol
        )
    }

    /// Runs it under `gm` (m/s²) for `t_end` seconds.
    pub fn run(&self, gm: &GroundMotion, t_end: f64) -> Result<FeHistory, Error> {
        let mut model = self.model.build(self.wall)?;
        let accel: Vec<f64> = gm.accelerations().iter().map(|a| a * IN_PER_M).collect();
        let mut opts = TransientOptions::new(self.dt, t_end);
        opts.scheme = self.scheme;
        opts.newmark_gamma = self.gamma;
        opts.tol = self.tol;
        let ground = Box::new(PathSeries::new(gm.dt(), accel, 1.0)?);
        Ok(model.run(ground, &opts)?)
    }
}
