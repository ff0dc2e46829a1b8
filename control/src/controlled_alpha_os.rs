//! Active control inside the time integration of a finite-element model: the alpha-OS
//! scheme (Eq. 2.2-2.8) with the forces `H U` of a [`Controller`] applied as nodal loads at
//! the controlled DOFs, in the two forms of Section 2.5:
//!
//! * [`ControlForm::Predictor`] (Section 2.5.2): the controller measures the predictor
//!   state `(d~_{n+1}, v~_{n+1})` of Eq. 2.3 (with the restoring force the model returns
//!   there and the ground acceleration at `t_{n+1}`), and `U_{n+1}` enters the equivalent
//!   external force: the right-hand side of Eq. 2.6 becomes
//!   `(1+alpha)(f_{n+1} + H U_{n+1} - C v~ - r~) - alpha e_n`, where the carried unbalance
//!   `e_n` holds `H U_n` (the `- alpha (f_n + H U_n)` term). Any control law works.
//! * [`ControlForm::Folded`] (Eq. 2.34): a linear feedback `U = G_x x + G_x' x'` is
//!   evaluated at the corrected state `(d_{n+1}, v_{n+1})` of Eq. 2.4, i.e. folded into the
//!   effective mass `M^ = M + gamma dt (1+alpha) C_bar + beta dt^2 (1+alpha)(K_bar + K^I)`
//!   with `K_bar = -H G_x`, `C_bar = C - H G_x'`. The kernel factors the uncontrolled
//!   `M^_0`; the rank-`r` correction `- H G^` with `G^ = (1+alpha)(beta dt^2 G_x +
//!   gamma dt G_x')` is applied exactly by the Sherman-Morrison-Woodbury identity
//!   `a = a_0 + Y (I - G^ Y)^-1 G^ a_0`, `Y = M^_0^-1 H` (`r` solves per time-step size).
//!
//! The measured restoring force (Eq. 2.40's `F_s`) at the controlled DOFs is recovered from
//! the kernel's unbalance `R` at the predictor: `F_s = -(R + M iota a_g + C v~)` with the
//! effective mass, damping and influence of the [`StateSpace`] the controller was designed
//! on. It holds every internal force of the model at those DOFs (devices modelled as
//! elements included) and, when the model has plain nodal loads there, minus those loads.

use crate::controller::{Controller, Measurement};
use crate::dense::{check_shape, check_square, inverse};
use crate::error::ControlError;
use crate::state_space::StateSpace;
use faer::Mat;
use seisfe_kernel::{
    AnalysisError, Integrator, NodeTag, StepState, SystemOps, TangentCoefficients, TimeSeries,
};
use seisfe_solvers::AlphaOs;
use std::sync::{Arc, Mutex};

const OBJECT: &str = "controlled alpha-OS";

/// How the control forces enter the alpha-OS step (Section 2.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlForm {
    /// Controller evaluated at the predictor state, forces into the right-hand side
    /// (Section 2.5.2; any control law).
    Predictor,
    /// Linear gains folded into the effective mass (Eq. 2.34; linear feedback only).
    Folded,
}

/// The control forces applied in the last committed step, shared with the caller (the
/// integrator itself moves into the analysis).
#[derive(Clone, Debug, Default)]
pub struct ControlProbe(Arc<Mutex<(f64, Vec<f64>)>>);

impl ControlProbe {
    /// `(t_{n+1}, U_{n+1})` of the last step (`U` empty before the first step).
    pub fn last(&self) -> (f64, Vec<f64>) {
        self.0.lock().map(|g| g.clone()).unwrap_or_default()
    }

    fn set(&self, t: f64, u: &[f64]) {
        if let Ok(mut g) = self.0.lock() {
            g.0 = t;
            g.1.clear();
            g.1.extend_from_slice(u);
        }
    }
}

/// Folded-form work: `Y = M^_0^-1 H` and `(I - G^ Y)^-1` for one step size.
#[derive(Debug)]
struct Woodbury {
    dt: f64,
    /// `Y` (`neq x r`), column-major by control.
    y: Vec<Vec<f64>>,
    s_inv: Mat<f64>,
    /// `G^ / (1+alpha) = beta dt^2 G_x + gamma dt G_x'` (`r x n`).
    g_hat: Mat<f64>,
}

/// The alpha-OS integrator with an active controller acting at the effective DOFs.
#[derive(Debug)]
pub struct ControlledAlphaOs {
    inner: AlphaOs,
    controller: Box<dyn Controller>,
    form: ControlForm,
    dofs: Vec<(NodeTag, usize)>,
    eqs: Vec<usize>,
    mass: Mat<f64>,
    damping: Mat<f64>,
    iota: Vec<f64>,
    ground: Option<Box<dyn TimeSeries>>,
    x: Vec<f64>,
    v: Vec<f64>,
    fs: Vec<f64>,
    u: Vec<f64>,
    woodbury: Option<Woodbury>,
    error: Option<ControlError>,
    probe: ControlProbe,
}

impl ControlledAlphaOs {
    /// The alpha-OS with `alpha` in [-1/3, 0] and `controller` acting at the node DOFs
    /// `dofs` (0-based DOF, in the order of the controller's states), designed on `ss`
    /// (its mass, damping and influence give the measured restoring force). `ground` is the
    /// ground acceleration along the influence vector (the series of the model's uniform
    /// excitation; `None`: no ground motion). [`ControlForm::Folded`] needs a controller with
    /// [`Controller::linear_gains`].
    pub fn new(
        alpha: f64,
        controller: Box<dyn Controller>,
        form: ControlForm,
        dofs: &[(NodeTag, usize)],
        ss: &StateSpace,
        ground: Option<Box<dyn TimeSeries>>,
    ) -> Result<Self, ControlError> {
        let inner = AlphaOs::new(alpha).map_err(|_| ControlError::InvalidParameter {
            object: OBJECT,
            name: "alpha",
            value: alpha,
            reason: "must lie in [-1/3, 0]",
        })?;
        let n = ss.n_dof();
        if controller.n_dof() != n || dofs.len() != n {
            return Err(ControlError::MeasurementLength {
                object: OBJECT,
                what: "controlled DOFs (controller states / listed DOFs vs model)",
                expected: n,
                found: if controller.n_dof() != n {
                    controller.n_dof()
                } else {
                    dofs.len()
                },
            });
        }
        let r = controller.n_controls();
        check_shape(OBJECT, "controller location H", controller.location(), n, r)?;
        if form == ControlForm::Folded {
            let Some((gx, gv)) = controller.linear_gains() else {
                return Err(ControlError::NotLinear {
                    object: OBJECT,
                    controller: controller.name(),
                });
            };
            for g in [gx, gv] {
                if g.nrows() != r || g.ncols() != n {
                    return Err(ControlError::GainShape {
                        object: OBJECT,
                        expected_rows: r,
                        expected_cols: n,
                        found_rows: g.nrows(),
                        found_cols: g.ncols(),
                    });
                }
            }
        }
        check_square(OBJECT, "mass", ss.mass(), n)?;
        Ok(Self {
            inner,
            controller,
            form,
            dofs: dofs.to_vec(),
            eqs: Vec::new(),
            mass: ss.mass().to_owned(),
            damping: ss.damping().to_owned(),
            iota: (0..n).map(|i| ss.influence()[(i, 0)]).collect(),
            ground,
            x: vec![0.0; n],
            v: vec![0.0; n],
            fs: vec![0.0; n],
            u: vec![0.0; r],
            woodbury: None,
            error: None,
            probe: ControlProbe::default(),
        })
    }

    /// A handle on the control forces of the last step.
    pub fn probe(&self) -> ControlProbe {
        self.probe.clone()
    }

    fn resolve_equations(&mut self, ops: &dyn SystemOps) -> Result<(), AnalysisError> {
        if !self.eqs.is_empty() {
            return Ok(());
        }
        for &(node, dof) in &self.dofs {
            let eq = ops
                .equation(node, dof)
                .ok_or_else(|| AnalysisError::InvalidParameter {
                    object: format!("{OBJECT}: controlled DOF {dof} of node {}", node.0),
                    reason: "is not a free equation of the model".into(),
                })?;
            self.eqs.push(eq);
        }
        Ok(())
    }

    /// `Y` and `(I - G^ Y)^-1` for step `dt` (the kernel's factorization is current).
    fn ensure_woodbury(
        &mut self,
        dt: f64,
        neq: usize,
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        if self.woodbury.as_ref().is_none_or(|w| w.dt != dt) {
            let (gx, gv) = self
                .controller
                .linear_gains()
                .expect("checked at construction");
            let (b, g) = (self.inner.beta() * dt * dt, self.inner.gamma() * dt);
            let g_hat = Mat::from_fn(gx.nrows(), gx.ncols(), |i, j| {
                b * gx[(i, j)] + g * gv[(i, j)]
            });
            let h = self.controller.location();
            let r = h.ncols();
            let mut y = Vec::with_capacity(r);
            for k in 0..r {
                let mut col = vec![0.0; neq];
                for (i, &eq) in self.eqs.iter().enumerate() {
                    col[eq] += h[(i, k)];
                }
                ops.solve(&mut col)?;
                y.push(col);
            }
            let c = 1.0 + self.inner.alpha();
            let s = Mat::from_fn(r, r, |i, k| {
                let gy: f64 = (0..self.eqs.len())
                    .map(|j| g_hat[(i, j)] * y[k][self.eqs[j]])
                    .sum();
                f64::from(u8::from(i == k)) - c * gy
            });
            let s_inv = inverse(OBJECT, "I - G^ M^-1 H (Eq. 2.34)", s.as_ref()).map_err(|e| {
                AnalysisError::InvalidParameter {
                    object: OBJECT.into(),
                    reason: e.to_string(),
                }
            })?;
            self.woodbury = Some(Woodbury {
                dt,
                y,
                s_inv,
                g_hat,
            });
        }
        Ok(())
    }
}

impl Integrator for ControlledAlphaOs {
    fn name(&self) -> &'static str {
        "AlphaOS (controlled)"
    }
    fn is_explicit(&self) -> bool {
        true
    }
    fn validate(&self, dt: f64) -> Result<(), AnalysisError> {
        self.inner.validate(dt)
    }
    fn predict(
        &mut self,
        st: &mut StepState,
        dt: f64,
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        self.resolve_equations(ops)?;
        self.error = None;
        self.inner.predict(st, dt, ops)
    }
    fn coefficients(&self, st: &StepState) -> TangentCoefficients {
        self.inner.coefficients(st)
    }
    fn right_hand_side(&mut self, st: &StepState, residual: &mut [f64]) {
        let ag = self.ground.as_ref().map_or(0.0, |g| g.factor(st.time));
        let n = self.eqs.len();
        for (i, &eq) in self.eqs.iter().enumerate() {
            self.x[i] = st.u[eq];
            self.v[i] = st.v[eq];
        }
        for (i, &eq) in self.eqs.iter().enumerate() {
            let mut f = residual[eq];
            for j in 0..n {
                f += self.mass[(i, j)] * self.iota[j] * ag + self.damping[(i, j)] * self.v[j];
            }
            self.fs[i] = -f;
        }
        let meas = Measurement::new(st.time, &self.x, &self.v, ag).with_restoring_force(&self.fs);
        match self.controller.control(&meas, &mut self.u) {
            Ok(()) => {
                let h = self.controller.location();
                for (i, &eq) in self.eqs.iter().enumerate() {
                    for (k, &uk) in self.u.iter().enumerate() {
                        residual[eq] += h[(i, k)] * uk;
                    }
                }
            }
            Err(e) => self.error = Some(e),
        }
        self.inner.right_hand_side(st, residual);
    }
    fn correct(
        &mut self,
        st: &mut StepState,
        delta: &mut [f64],
        ops: &mut dyn SystemOps,
    ) -> Result<(), AnalysisError> {
        if let Some(e) = self.error.take() {
            return Err(AnalysisError::InvalidParameter {
                object: format!("{OBJECT} at time {}", st.time),
                reason: e.to_string(),
            });
        }
        if self.form == ControlForm::Folded {
            let c = 1.0 + self.inner.alpha();
            self.ensure_woodbury(st.dt, delta.len(), ops)?;
            let w = self.woodbury.as_ref().expect("just formed");
            let r = w.s_inv.nrows();
            // z = G^ a_0, then a = a_0 + Y (I - G^ Y)^-1 z
            let z: Vec<f64> = (0..r)
                .map(|i| {
                    c * (0..self.eqs.len())
                        .map(|j| w.g_hat[(i, j)] * delta[self.eqs[j]])
                        .sum::<f64>()
                })
                .collect();
            for k in 0..r {
                let wk: f64 = (0..r).map(|l| w.s_inv[(k, l)] * z[l]).sum();
                for (d, y) in delta.iter_mut().zip(&w.y[k]) {
                    *d += y * wk;
                }
            }
            // the force actually applied: U_{n+1} = G z_{n+1} = U~ + (beta dt^2 G_x +
            // gamma dt G_x') a_{n+1} (the predictor acceleration is zero)
            for (i, ui) in self.u.iter_mut().enumerate() {
                *ui += (0..self.eqs.len())
                    .map(|j| w.g_hat[(i, j)] * delta[self.eqs[j]])
                    .sum::<f64>();
            }
        }
        self.probe.set(st.time, &self.u);
        self.inner.correct(st, delta, ops)
    }
    fn commit(&mut self, st: &StepState, ops: &mut dyn SystemOps) {
        self.inner.commit(st, ops);
    }
    /// The alpha-OS history and the last control force: the controllers keep nothing
    /// across steps (their work vectors follow from each measurement), and the Woodbury
    /// factors are formed again from the restored factorization at the next step.
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.inner.save_state(w)?;
        w.put(&self.u)
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.inner.restore_state(r)?;
        self.u = r.get()?;
        self.woodbury = None;
        Ok(())
    }
}
