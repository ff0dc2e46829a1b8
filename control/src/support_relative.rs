//! A controller designed on the fixed-support model acting on a structure under
//! multi-support excitation solved in absolute coordinates (Eq. 3.1-3.2).
//!
//! With support displacements `X_g(t)` the absolute response of the effective DOFs splits
//! into the quasi-static part `R X_g`, `R = -K_ss^-1 K_sg` (the displacements the supports
//! impose on the stiffness alone), and the dynamic part `y = x - R X_g`. Expanding Eq. 3.2
//! for lumped masses (`M_sg = 0`): `M_ss y'' + F_s(x) = H U - M_ss R X_g''`, the
//! fixed-support model of [`StateSpace`] under the external force `F_e = -M_ss R X_g''`.
//! [`SupportRelative`] hands its inner controller (designed on that model) the dynamic
//! state `(x - R X_g, x' - R X_g')` and, as the measured device forces `f^p`, the support
//! accelerations `X_g''`: an [`crate::SmcController`] built with
//! `with_device_location(ss, M_ss R)` then carries the excitation term `E F_e` of Eq. 2.39
//! exactly. The restoring force is passed through unchanged (the absolute `F_s = K_ss x +
//! K_sg X_g` of the linear part equals `K_ss y`).
//!
//! The coordinates change what a sliding surface's weights mean: on the dynamic state the
//! equivalent control cancels `-M_ss R X_g''`, which drives an isolated structure to follow
//! its supports (its total acceleration towards theirs). A surface meant to hold a deck still
//! in space acts on the absolute state instead, where the device form (Eq. 2.40) needs no
//! separate `E F_e`: the measured `F_s` holds `K_sg X_g`.

use crate::controller::{Controller, Measurement};
use crate::dense::{check_finite, check_shape, solve};
use crate::error::ControlError;
use crate::state_space::StateSpace;
use faer::{Mat, MatRef};
use seisfe_kernel::TimeSeries;

const OBJECT: &str = "support-relative controller";

/// Displacement, velocity and acceleration series of one support DOF.
#[derive(Debug)]
pub struct SupportMotion {
    /// `X_g(t)`.
    pub disp: Box<dyn TimeSeries>,
    /// `X_g'(t)`.
    pub vel: Box<dyn TimeSeries>,
    /// `X_g''(t)`.
    pub accel: Box<dyn TimeSeries>,
}

/// The quasi-static influence matrix `R = -K_ss^-1 K_sg` (`n x g`) of Eq. 3.2.
pub fn quasi_static_influence(
    k_ss: MatRef<'_, f64>,
    k_sg: MatRef<'_, f64>,
) -> Result<Mat<f64>, ControlError> {
    check_shape(OBJECT, "K_sg", k_sg, k_ss.nrows(), k_sg.ncols())?;
    check_finite(OBJECT, "K_sg", k_sg)?;
    let x = solve(OBJECT, "K_ss", k_ss, k_sg)?;
    Ok(Mat::from_fn(x.nrows(), x.ncols(), |i, j| -x[(i, j)]))
}

/// The wrapper: measures the dynamic state relative to the quasi-static support motion.
#[derive(Debug)]
pub struct SupportRelative {
    inner: Box<dyn Controller>,
    r: Mat<f64>,
    supports: Vec<SupportMotion>,
    x: Vec<f64>,
    v: Vec<f64>,
    ag: Vec<f64>,
}

impl SupportRelative {
    /// `inner` designed on `ss` (the fixed-support model), influence `R` (`n x g`) and one
    /// [`SupportMotion`] per support DOF (`g` of them).
    pub fn new(
        ss: &StateSpace,
        inner: Box<dyn Controller>,
        r: MatRef<'_, f64>,
        supports: Vec<SupportMotion>,
    ) -> Result<Self, ControlError> {
        let n = ss.n_dof();
        if inner.n_dof() != n {
            return Err(ControlError::MeasurementLength {
                object: OBJECT,
                what: "inner controller DOFs",
                expected: n,
                found: inner.n_dof(),
            });
        }
        check_shape(OBJECT, "quasi-static influence R", r, n, supports.len())?;
        check_finite(OBJECT, "quasi-static influence R", r)?;
        Ok(Self {
            inner,
            r: r.to_owned(),
            x: vec![0.0; n],
            v: vec![0.0; n],
            ag: vec![0.0; supports.len()],
            supports,
        })
    }
}

impl Controller for SupportRelative {
    fn name(&self) -> &'static str {
        OBJECT
    }
    fn n_dof(&self) -> usize {
        self.inner.n_dof()
    }
    fn n_controls(&self) -> usize {
        self.inner.n_controls()
    }
    fn location(&self) -> MatRef<'_, f64> {
        self.inner.location()
    }
    fn control(&mut self, m: &Measurement<'_>, u: &mut [f64]) -> Result<(), ControlError> {
        let n = self.n_dof();
        m.check(OBJECT, n)?;
        let t = m.time;
        self.x.copy_from_slice(m.displacement);
        self.v.copy_from_slice(m.velocity);
        for (k, s) in self.supports.iter().enumerate() {
            let (dg, vg) = (s.disp.factor(t), s.vel.factor(t));
            self.ag[k] = s.accel.factor(t);
            for i in 0..n {
                self.x[i] -= self.r[(i, k)] * dg;
                self.v[i] -= self.r[(i, k)] * vg;
            }
        }
        let mut meas = Measurement::new(t, &self.x, &self.v, 0.0).with_device_force(&self.ag);
        if let Some(f) = m.restoring_force {
            meas = meas.with_restoring_force(f);
        }
        self.inner.control(&meas, u)
    }
    fn linear_gains(&self) -> Option<(MatRef<'_, f64>, MatRef<'_, f64>)> {
        self.inner.linear_gains()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lqr::LqrController;
    use seisfe_kernel::FnSeries;

    /// Two springs in series between two supports, one mass between them:
    /// `R = [k1, k2] / (k1 + k2)` (the mass follows the stiffness-weighted support mean).
    #[test]
    fn influence_of_two_supports() {
        let (k1, k2) = (3.0, 5.0);
        let kss = Mat::from_fn(1, 1, |_, _| k1 + k2);
        let ksg = Mat::from_fn(1, 2, |_, j| if j == 0 { -k1 } else { -k2 });
        let r = quasi_static_influence(kss.as_ref(), ksg.as_ref()).unwrap();
        assert!((r[(0, 0)] - k1 / (k1 + k2)).abs() < 1e-15);
        assert!((r[(0, 1)] - k2 / (k1 + k2)).abs() < 1e-15);
    }

    /// A gain on the dynamic state sees zero when the structure moves quasi-statically with
    /// its supports, and the difference otherwise.
    #[test]
    fn measures_the_dynamic_state() {
        let one = Mat::from_fn(1, 1, |_, _| 1.0);
        let ss = StateSpace::new(
            one.as_ref(),
            Mat::<f64>::zeros(1, 1).as_ref(),
            Mat::from_fn(1, 1, |_, _| 8.0).as_ref(),
            one.as_ref(),
            Mat::<f64>::zeros(1, 1).as_ref(),
        )
        .unwrap();
        let gain = Mat::from_fn(1, 2, |_, j| if j == 0 { -2.0 } else { -0.5 });
        let lqr = LqrController::from_gain(&ss, gain.as_ref()).unwrap();
        let r = Mat::from_fn(1, 1, |_, _| 0.25);
        let motion = SupportMotion {
            disp: Box::new(FnSeries::new("d", |t: f64| 2.0 * t)),
            vel: Box::new(FnSeries::new("v", |_t: f64| 2.0)),
            accel: Box::new(FnSeries::new("a", |_t: f64| 0.0)),
        };
        let mut c = SupportRelative::new(&ss, Box::new(lqr), r.as_ref(), vec![motion]).unwrap();
        let mut u = [0.0];
        // at t = 2: quasi-static x = 0.25 * 4 = 1, v = 0.5
        c.control(&Measurement::new(2.0, &[1.0], &[0.5], 0.0), &mut u)
            .unwrap();
        assert!(u[0].abs() < 1e-15);
        c.control(&Measurement::new(2.0, &[1.5], &[0.7], 0.0), &mut u)
            .unwrap();
        assert!((u[0] - (-2.0 * 0.5 - 0.5 * 0.2)).abs() < 1e-14);
        // wrong influence shape: typed error
        let bad = Mat::<f64>::zeros(2, 1);
        let lqr = LqrController::from_gain(&ss, gain.as_ref()).unwrap();
        assert!(SupportRelative::new(&ss, Box::new(lqr), bad.as_ref(), vec![]).is_err());
    }
}
