//! The eight-story building of Table 2.2 under active control (Section 2.5.3) and with the
//! passive designs identified from it (Section 2.6.3): the controllers (LQR with identity
//! weights, SMC with `alpha* = 0.9`, `u_max = 8500 kN`, `delta = 1e6`), runs of the nonlinear
//! FE model with the controller inside the alpha-OS integration
//! ([`seisfe_control::ControlledAlphaOs`]), runs of the reduced linear shear model
//! ([`seisfe_control::simulate()`]) and passive runs with per-story nonlinear viscous dampers.

use crate::excitation::{ground_acceleration_series, uniform_excitation};
use crate::shear_building::{shear_building_per_story, StoryDampers};
use crate::Error;
use faer::Mat;
use seisfe_control::{
    simulate, ControlForm, ControlledAlphaOs, Controller, LqrController, LqrDesign, ShearBuilding,
    SlidingSurface, SmcController, SmcParameters, StateSpace,
};
use seisfe_kernel::{Analysis, AnalysisSetup, EleTag, NodeTag, Numberer, Response, TimeSeries};
use seisfe_motions::{data::data_path, read_record, GroundMotion};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{KrylovNewton, Newmark, NewtonLineSearch, NormTest};

/// The record of Table 2.3 (the fault-normal 230 component of El Centro Array #5).
pub const RECORD: &str = "RSN180_IMPVALL.H_H-E05230.AT2";
/// Floor mass (t).
pub const MASS: f64 = 345.6;
/// Story stiffnesses of Table 2.2 (kN/m).
pub const K: [f64; 8] = [3.4e5, 3.2e5, 2.85e5, 2.69e5, 2.43e5, 2.07e5, 1.69e5, 1.37e5];
/// Yield drift (m) and post-yield ratio (Section 2.5.3).
pub const DY: f64 = 0.02;
/// Post-yield stiffness ratio.
pub const B: f64 = 0.1;
/// Story height (m), for drift ratios.
pub const STORY_HEIGHT: f64 = 3.05;

/// Which active controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Active {
    /// LQR, Eq. 2.30-2.33, gains folded into the effective mass (Eq. 2.34).
    Lqr,
    /// SMC, Eq. 2.39 in the device form Eq. 2.40 (restoring force from the FE model),
    /// evaluated at the predictor (Section 2.5.2).
    Smc,
}

impl Active {
    /// Label.
    pub fn label(self) -> &'static str {
        match self {
            Active::Lqr => "LQR",
            Active::Smc => "SMC",
        }
    }
}

/// Story properties of a run (the nominal ones, or disturbed as in Figure 2.13).
#[derive(Clone, Debug, PartialEq)]
pub struct Stories {
    /// Stiffness per story (kN/m).
    pub k: Vec<f64>,
    /// Yield drift per story (m).
    pub dy: Vec<f64>,
}

impl Stories {
    /// Table 2.2.
    pub fn nominal() -> Self {
        Self {
            k: K.to_vec(),
            dy: vec![DY; 8],
        }
    }

    /// Initial stiffness and yield displacement of the first story scaled by `1 + eps`
    /// (Section 2.6.3 (4): 10 %).
    pub fn disturbed(eps: f64) -> Self {
        let mut s = Self::nominal();
        s.k[0] *= 1.0 + eps;
        s.dy[0] *= 1.0 + eps;
        s
    }
}

/// Time histories of one run, one row per step (after the step).
#[derive(Clone, Debug, Default)]
pub struct History {
    /// Time (s).
    pub t: Vec<f64>,
    /// Story drifts (m).
    pub drift: Vec<Vec<f64>>,
    /// Floor velocities relative to the ground (m/s).
    pub vel: Vec<Vec<f64>>,
    /// Floor total accelerations (m/s^2).
    pub acc: Vec<Vec<f64>>,
    /// Story spring forces (kN).
    pub story_force: Vec<Vec<f64>>,
    /// Control forces (kN; empty rows without a controller).
    pub control: Vec<Vec<f64>>,
    /// Story damper forces `c |v|^alpha sgn v` (kN; 0 in a story without a damper), read
    /// from the damper material of each story element.
    pub damper_force: Vec<Vec<f64>>,
}

/// Peak absolute value per column.
pub fn peaks(rows: &[Vec<f64>]) -> Vec<f64> {
    let n = rows.first().map_or(0, Vec::len);
    (0..n)
        .map(|j| rows.iter().fold(0.0f64, |m, r| m.max(r[j].abs())))
        .collect()
}

/// The record.
pub fn record() -> Result<GroundMotion, Error> {
    Ok(read_record(data_path(&format!(
        "ground_motions/{RECORD}"
    ))?)?)
}

/// The reduced linear shear model (Eq. 2.28-2.29): no inherent damping, one actuator per
/// story between adjacent floors (`H = T_s^T`), uniform ground motion.
pub fn state_space() -> Result<(ShearBuilding, StateSpace), Error> {
    let bld = ShearBuilding::table_2_2();
    let n = bld.n();
    let ss = StateSpace::new(
        bld.mass().as_ref(),
        Mat::<f64>::zeros(n, n).as_ref(),
        bld.stiffness().as_ref(),
        bld.drift_matrix().transpose().as_ref(),
        Mat::from_fn(n, 1, |_, _| 1.0).as_ref(),
    )?;
    Ok((bld, ss))
}

/// The LQR control weight `R = LQR_R_SCALE I` (kN^-2 against `Q = I` in m, m/s). Identity
/// weights read literally in kN, m, s give a negligible gain (peak force below 1 kN, the
/// response is the uncontrolled one); the dissertation's units for "identity" are not
/// stated. `1e-7` is the round value whose response comes closest to column (4) of
/// Table 2.3 (story 1 drift 2.60 cm against 2.53 cm).
pub const LQR_R_SCALE: f64 = 1e-7;

/// The controller of Section 2.5.3 on `ss` (LQR with `R = LQR_R_SCALE I`); `device_form`
/// selects Eq. 2.40 for SMC (the FE model's measured restoring force) instead of the
/// elastic form Eq. 2.35.
pub fn controller(
    ss: &StateSpace,
    active: Active,
    device_form: bool,
) -> Result<Box<dyn Controller>, Error> {
    Ok(match active {
        Active::Lqr => {
            let q = Mat::<f64>::identity(ss.n_states(), ss.n_states());
            let r =
                faer::Scale(LQR_R_SCALE) * Mat::<f64>::identity(ss.n_controls(), ss.n_controls());
            let design = LqrDesign::new(ss, q.as_ref(), r.as_ref())?;
            Box::new(LqrController::new(ss, &design)?)
        }
        Active::Smc => Box::new(smc(ss, 0.9, 1e6, 8500.0, device_form)?),
    })
}

/// Runs the nonlinear FE model (Steel01 stories) over `steps` steps of `dt`: with
/// `active`, the controller inside the alpha-OS (alpha = 0); without, Newmark average
/// acceleration with KrylovNewton (the scheme validated against OpenSees in table2.3),
/// with per-story dampers `c` (`alpha_d` exponent; zero entries: no damper).
pub fn run_fe(
    motion: &GroundMotion,
    dt: f64,
    steps: usize,
    stories: &Stories,
    active: Option<Active>,
    dampers: Option<(&[f64], f64)>,
) -> Result<History, Error> {
    let dmp: Vec<Option<StoryDampers>> = match dampers {
        Some((c, alpha)) => c
            .iter()
            .map(|&c| (c > 0.0).then_some(StoryDampers { c, alpha }))
            .collect(),
        None => vec![None; 8],
    };
    let active = match active {
        Some(a) => {
            let (_, ss) = state_space()?;
            let form = match a {
                Active::Lqr => ControlForm::Folded,
                Active::Smc => ControlForm::Predictor,
            };
            Some((controller(&ss, a, true)?, form, 0.0))
        }
        None => None,
    };
    run_fe_with(motion, dt, steps, stories, active, &dmp)
}

/// [`run_fe`] with any controller acting in the form given (designed on [`state_space`])
/// inside the alpha-OS with the `alpha` given, and per-story dampers `dmp` (`None`: no
/// damper in that story).
pub fn run_fe_with(
    motion: &GroundMotion,
    dt: f64,
    steps: usize,
    stories: &Stories,
    active: Option<(Box<dyn Controller>, ControlForm, f64)>,
    dmp: &[Option<StoryDampers>],
) -> Result<History, Error> {
    let mut d = shear_building_per_story(&[MASS; 8], &stories.k, &stories.dy, B, dmp)?;
    d.add_pattern(uniform_excitation(1, 0, motion, 1.0)?)?;
    let mut probe = None;
    let integrator: Box<dyn seisfe_kernel::Integrator> = match active {
        Some((ctl, form, alpha)) => {
            let (_, ss) = state_space()?;
            let dofs: Vec<(NodeTag, usize)> = (1..=8).map(|i| (NodeTag(i), 0)).collect();
            let ground = Box::new(ground_acceleration_series(motion, 1.0)?);
            let integ = ControlledAlphaOs::new(alpha, ctl, form, &dofs, &ss, Some(ground))?;
            probe = Some(integ.probe());
            Box::new(integ)
        }
        None => Box::new(Newmark::average_acceleration()),
    };
    let mut analysis = Analysis::new(
        AnalysisSetup::new(
            integrator,
            Box::new(KrylovNewton::default()),
            Box::new(NormTest::norm_disp_incr(1e-10, 50)?),
            Box::new(DenseLu::new()),
        )
        .with_fallbacks(vec![Box::new(NewtonLineSearch::default())])
        .with_numberer(Numberer::Plain),
    );
    let mut h = History::default();
    for _ in 0..steps {
        analysis.step(&mut d, dt)?;
        let mut below = 0.0;
        let (mut drift, mut vel, mut acc, mut fs, mut fd) =
            (vec![], vec![], vec![], vec![], vec![]);
        for s in 1..=8u32 {
            let node = NodeTag(s);
            let u = d.node_disp(node, 0)?;
            drift.push(u - below);
            vel.push(d.node_vel(node, 0)?);
            acc.push(d.node_accel_total(node, 0)?);
            let material = |index: usize| -> Result<Option<f64>, Error> {
                Ok(d.element(EleTag(s))?
                    .response(&Response::Material { index })
                    .and_then(|r| r.first().copied()))
            };
            fs.push(material(0)?.unwrap_or(f64::NAN));
            let has_damper = dmp[s as usize - 1].is_some();
            fd.push(if has_damper {
                material(1)?.unwrap_or(f64::NAN)
            } else {
                0.0
            });
            below = u;
        }
        h.t.push(d.time());
        h.drift.push(drift);
        h.vel.push(vel);
        h.acc.push(acc);
        h.story_force.push(fs);
        h.damper_force.push(fd);
        h.control
            .push(probe.as_ref().map_or_else(Vec::new, |p| p.last().1));
    }
    Ok(h)
}

/// Runs the reduced linear shear model with the controller (elastic form) by exact
/// discretisation at `dt` over the record's samples resampled at `dt`.
pub fn run_linear(
    motion: &GroundMotion,
    dt: f64,
    steps: usize,
    active: Active,
) -> Result<History, Error> {
    let (bld, ss) = state_space()?;
    let series = ground_acceleration_series(motion, 1.0)?;
    let ground: Vec<f64> = (0..=steps).map(|k| series.factor(k as f64 * dt)).collect();
    let mut ctl = controller(&ss, active, false)?;
    let sim = simulate(&ss, Some(ctl.as_mut()), &ground, dt)?;
    let t = bld.drift_matrix();
    let mut h = History::default();
    // simulate's sample k is time k dt; keep samples 1..=steps as the FE rows
    for k in 1..=steps {
        let x = &sim.displacement[k];
        h.t.push(k as f64 * dt);
        h.drift.push(
            (0..8)
                .map(|i| (0..8).map(|j| t[(i, j)] * x[j]).sum())
                .collect(),
        );
        h.vel.push(sim.velocity[k].clone());
        h.acc.push(sim.total_accel[k].clone());
        h.story_force.push(
            (0..8)
                .map(|i| K[i] * h.drift.last().expect("pushed")[i])
                .collect(),
        );
        h.control.push(sim.control[k].clone());
        h.damper_force.push(vec![0.0; 8]);
    }
    Ok(h)
}

/// The SMC of Section 2.5.3 (`Q = I`, Eq. 2.39) on `ss` with the given `alpha*`, `delta`
/// and per-actuator `u_max`; `device_form` selects Eq. 2.40 instead of Eq. 2.35.
pub fn smc(
    ss: &StateSpace,
    alpha: f64,
    delta: f64,
    u_max: f64,
    device_form: bool,
) -> Result<SmcController, Error> {
    let q = Mat::<f64>::identity(ss.n_states(), ss.n_states());
    let surface = SlidingSurface::new(ss.a(), ss.b(), q.as_ref())?;
    let params = SmcParameters::uniform(ss.n_controls(), alpha, delta, u_max);
    Ok(if device_form {
        SmcController::with_devices(ss, &surface, params)?
    } else {
        SmcController::new(ss, &surface, params)?
    })
}

/// A reading of Eq. 2.39 that bounds the Euclidean norm of the control vector instead of
/// each actuator: the unsaturated law `alpha* G - delta lambda` scaled by
/// `min(1, u_max / |u|)` (kept for the sensitivity study of table2.3).
#[derive(Debug)]
pub struct NormSaturated {
    /// The unsaturated controller (`u_max` infinite).
    pub inner: SmcController,
    /// Bound on `|U|` (kN).
    pub u_max: f64,
}

impl Controller for NormSaturated {
    fn name(&self) -> &'static str {
        "SMC, norm-saturated"
    }
    fn n_dof(&self) -> usize {
        self.inner.n_dof()
    }
    fn n_controls(&self) -> usize {
        self.inner.n_controls()
    }
    fn location(&self) -> faer::MatRef<'_, f64> {
        self.inner.location()
    }
    fn control(
        &mut self,
        m: &seisfe_control::Measurement<'_>,
        u: &mut [f64],
    ) -> Result<(), seisfe_control::ControlError> {
        self.inner.control(m, u)?;
        let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm > self.u_max {
            u.iter_mut().for_each(|x| *x *= self.u_max / norm);
        }
        Ok(())
    }
}

/// Floor total accelerations of `h` as they would read with the control force of the
/// previous step `U_n` instead of `U_{n+1}` (the accelerations minus
/// `M^-1 H (U_{n+1} - U_n)`), for a recorder that lags the controller by one step.
pub fn accel_with_lagged_control(h: &History, ss: &StateSpace) -> Vec<Vec<f64>> {
    let loc = ss.location();
    let mut prev = vec![0.0; loc.ncols()];
    h.acc
        .iter()
        .zip(&h.control)
        .map(|(a, u)| {
            let row = a
                .iter()
                .enumerate()
                .map(|(i, &ai)| {
                    let f: f64 = (0..u.len()).map(|k| loc[(i, k)] * (u[k] - prev[k])).sum();
                    ai - f / MASS
                })
                .collect();
            prev.clone_from(u);
            row
        })
        .collect()
}
