//! Nonlinear viscous damper (OpenSees `Viscous C alpha <minVel>`).

use crate::validate::{non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "Viscous";

/// OpenSees's default `minVel`.
pub const DEFAULT_MIN_VEL: f64 = 1.0e-11;

/// Nonlinear viscous law `stress = C |eps_dot|^alpha sgn(eps_dot)`, OpenSees
/// `uniaxialMaterial Viscous C alpha <minVel>` (the fluid viscous damper, F = C |v|^alpha sgn v).
///
/// `tangent()` is 0; `rate_tangent()` is `alpha C max(|eps_dot|, minVel)^(alpha - 1)`, the
/// OpenSees damping tangent: the floor `minVel` (default `1e-11`) keeps it finite at zero rate
/// for `alpha < 1`. The stress itself uses the true rate, as OpenSees does.
#[derive(Clone, Debug, PartialEq)]
pub struct Viscous {
    c: f64,
    alpha: f64,
    min_vel: f64,
    strain: f64,
    rate: f64,
    committed: (f64, f64),
}

impl Viscous {
    /// Damper of coefficient `c >= 0` and exponent `0 < alpha <= 1`, default `minVel`.
    pub fn new(c: f64, alpha: f64) -> Result<Self, MaterialError> {
        Self::with_min_vel(c, alpha, DEFAULT_MIN_VEL)
    }

    /// Damper with an explicit `min_vel > 0`.
    pub fn with_min_vel(c: f64, alpha: f64, min_vel: f64) -> Result<Self, MaterialError> {
        Ok(Self {
            c: non_negative(NAME, "C", c)?,
            alpha: require(
                NAME,
                "alpha",
                alpha,
                alpha > 0.0 && alpha <= 1.0,
                "must lie in (0, 1]",
            )?,
            min_vel: positive(NAME, "minVel", min_vel)?,
            strain: 0.0,
            rate: 0.0,
            committed: (0.0, 0.0),
        })
    }
}

impl UniaxialMaterial for Viscous {
    seisfe_kernel::serde_state!(strain, rate, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = strain;
        self.rate = strain_rate;
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        let s = self.c * self.rate.abs().powf(self.alpha);
        if self.rate < 0.0 {
            -s
        } else {
            s
        }
    }
    fn tangent(&self) -> f64 {
        0.0
    }
    fn rate_tangent(&self) -> f64 {
        self.alpha * self.c * self.rate.abs().max(self.min_vel).powf(self.alpha - 1.0)
    }
    fn initial_tangent(&self) -> f64 {
        0.0
    }
    fn commit(&mut self) {
        self.committed = (self.strain, self.rate);
    }
    fn revert(&mut self) {
        (self.strain, self.rate) = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = (0.0, 0.0);
        self.revert();
    }
}
