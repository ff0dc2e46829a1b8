//! The transient stage: uniform ground acceleration along x, Newmark or HHT, and the
//! recorded rocking response.

use super::column::ColumnModel;
use super::error::{positive, FeError};
use seisfe_kernel::{Algorithm, Analysis, AnalysisSetup, Integrator, LoadPattern, TimeSeries};
use seisfe_solvers::linear::default_solver;
use seisfe_solvers::{Hht, KrylovNewton, Newmark, Newton, NewtonLineSearch, NormTest};

/// Time-stepping scheme of the transient stage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scheme {
    /// Newmark, average acceleration (γ = 1/2, β = 1/4) unless
    /// [`TransientOptions::newmark_gamma`] says otherwise.
    Newmark,
    /// HHT with OpenSees's `alpha` in [2/3, 1] (`integrator HHT alpha`; 1 = Newmark).
    Hht(f64),
}

/// Settings of the transient stage (OpenSees: `analyze(n, dt)` with Newton and
/// `test NormDispIncr tol 50`; on a failed step KrylovNewton, then NewtonLineSearch, then
/// step halving, as the reference scripts' fallback).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransientOptions {
    /// Time step.
    pub dt: f64,
    /// Duration.
    pub t_end: f64,
    /// Integrator.
    pub scheme: Scheme,
    /// Tolerance of the displacement-increment norm test.
    pub tol: f64,
    /// Newmark's `γ` when `scheme` is [`Scheme::Newmark`] (default 1/2, average
    /// acceleration), with `β = (γ + 1/2)² / 4`: `γ > 1/2` adds numerical dissipation
    /// (OpenSees `integrator Newmark γ β`; the "Newmark γ = 1.0" of Figs. 5.7 and 5.11).
    pub newmark_gamma: f64,
}

impl TransientOptions {
    /// Newmark, tolerance 1e-10 (the references' settings).
    pub fn new(dt: f64, t_end: f64) -> Self {
        Self {
            dt,
            t_end,
            scheme: Scheme::Newmark,
            tol: 1e-10,
            newmark_gamma: 0.5,
        }
    }
}

/// Recorded response, one row per step (the first row is the state after gravity, t = 0).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FeHistory {
    /// Time.
    pub t: Vec<f64>,
    /// Rocking rotation of the base (`θ > 0`: top towards `+x`).
    pub theta: Vec<f64>,
    /// Its angular velocity.
    pub omega: Vec<f64>,
    /// Rotation of the top node (same sign convention).
    pub theta_top: Vec<f64>,
    /// Horizontal displacement of the top node (relative to the ground).
    pub u_top: Vec<f64>,
    /// Vertical displacement of the base node (uplift of the base centre).
    pub v_base: Vec<f64>,
    /// Newton iterations of each step.
    pub iterations: Vec<usize>,
    /// The interface element's `LocalForce` response at each step.
    pub interface_force: Vec<Vec<f64>>,
    /// The first `LocalForce` component of each of [`ColumnModel::recorded`] at each step
    /// (empty rows when none is recorded).
    pub recorded_force: Vec<Vec<f64>>,
}

impl FeHistory {
    /// `max |θ|`.
    pub fn peak(&self) -> f64 {
        self.theta.iter().fold(0.0, |m, x| m.max(x.abs()))
    }
}

impl ColumnModel {
    /// Runs the transient stage under the ground acceleration `accel` (model units, along
    /// x) and records the response at every step.
    pub fn run(
        &mut self,
        accel: Box<dyn TimeSeries>,
        opts: &TransientOptions,
    ) -> Result<FeHistory, FeError> {
        let model = "ColumnModel::run";
        let dt = positive(model, "dt", opts.dt)?;
        let t_end = positive(model, "t_end", opts.t_end)?;
        positive(model, "tol", opts.tol)?;
        let integrator: Box<dyn Integrator> = match opts.scheme {
            Scheme::Newmark => {
                let gamma = opts.newmark_gamma;
                Box::new(Newmark::new(gamma, (gamma + 0.5).powi(2) / 4.0)?)
            }
            Scheme::Hht(alpha) => Box::new(Hht::new(alpha)?),
        };
        let fallback: Vec<Box<dyn Algorithm>> = vec![
            Box::new(KrylovNewton::default()),
            Box::new(NewtonLineSearch::default()),
        ];
        self.domain.add_pattern(LoadPattern::UniformExcitation {
            tag: 2,
            dir: 0,
            accel,
        })?;
        let mut an = Analysis::new(
            AnalysisSetup::new(
                integrator,
                Box::new(Newton::default()),
                Box::new(NormTest::norm_disp_incr(opts.tol, 50)?),
                default_solver(self.domain.total_dofs(), false),
            )
            .with_fallbacks(fallback),
        );
        let steps = (t_end / dt).round() as usize;
        let mut h = FeHistory::default();
        self.record(&mut h, 0)?;
        for _ in 0..steps {
            let report = an.step(&mut self.domain, dt)?;
            self.record(&mut h, report.iterations)?;
        }
        Ok(h)
    }

    fn record(&self, h: &mut FeHistory, iterations: usize) -> Result<(), FeError> {
        let d = &self.domain;
        h.t.push(d.time());
        h.theta.push(-d.node_disp(self.base, 2)?);
        h.omega.push(-d.node_vel(self.base, 2)?);
        h.theta_top.push(-d.node_disp(self.top, 2)?);
        h.u_top.push(d.node_disp(self.top, 0)?);
        h.v_base.push(d.node_disp(self.base, 1)?);
        h.iterations.push(iterations);
        let force = |tag| -> Result<Vec<f64>, FeError> {
            Ok(d.element(tag)?
                .response(&seisfe_kernel::Response::LocalForce)
                .unwrap_or_default())
        };
        h.interface_force.push(force(self.interface)?);
        let recorded = self
            .recorded
            .iter()
            .map(|&tag| Ok(force(tag)?.first().copied().unwrap_or(0.0)))
            .collect::<Result<Vec<_>, FeError>>()?;
        h.recorded_force.push(recorded);
        Ok(())
    }
}
