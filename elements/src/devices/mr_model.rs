//! The modified Bouc-Wen model of an MR damper (Spencer et al. 1997, Eq. 2.12-2.14) and its
//! implicit time integration.

use crate::validate::{invalid, non_negative, positive};
use seisfe_kernel::ElementError;
use seisfe_materials::bracketed_newton;
use serde::{Deserialize, Serialize};

const NAME: &str = "MRDamper";
const MAX_ITER: usize = 50;

/// Parameters of the modified Bouc-Wen MR damper model (Spencer et al. 1997, Fig. 2.1):
/// voltage-dependent `alpha(u) = alpha_a + alpha_b u`, `c0(u) = c0a + c0b u`,
/// `c1(u) = c1a + c1b u` of the filtered voltage `u`, springs `k0`, `k1` (the accumulator,
/// initial displacement `x0`), Bouc-Wen shape `gamma`, `beta`, `a`, `n`, filter rate `eta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MrDamperParams {
    /// `c0a` (force time / length).
    pub c0a: f64,
    /// `c0b` (force time / (length volt)).
    pub c0b: f64,
    /// `k0` (force / length).
    pub k0: f64,
    /// `c1a` (force time / length).
    pub c1a: f64,
    /// `c1b` (force time / (length volt)).
    pub c1b: f64,
    /// `k1` (force / length), the accumulator stiffness.
    pub k1: f64,
    /// `x0` (length), the initial displacement of the spring `k1`.
    pub x0: f64,
    /// `alpha_a` (force / length).
    pub alpha_a: f64,
    /// `alpha_b` (force / (length volt)).
    pub alpha_b: f64,
    /// `gamma` (length^-n), multiplies `|x' - y'| z |z|^(n-1)` (Eq. 2.14).
    pub gamma: f64,
    /// `beta` (length^-n), multiplies `(x' - y') |z|^n` (Eq. 2.14).
    pub beta: f64,
    /// `A` (dimensionless).
    pub a: f64,
    /// `n` (>= 1).
    pub n: f64,
    /// `eta` (1 / time), the rate of the first-order filter `u' = -eta (u - v)`.
    pub eta: f64,
}

impl MrDamperParams {
    /// The identification of Spencer et al. (1997), *Phenomenological model for
    /// magnetorheological dampers*, J. Eng. Mech. 123(3), in **N, cm, s**: `c0a = 21.0 N s/cm`,
    /// `c0b = 3.50 N s/(cm V)`, `k0 = 46.9 N/cm`, `c1a = 283 N s/cm`, `c1b = 2.95 N s/(cm V)`,
    /// `k1 = 5.00 N/cm`, `x0 = 14.3 cm`, `alpha_a = 140 N/cm`, `alpha_b = 695 N/(cm V)`,
    /// `gamma = beta = 363 cm^-2`, `A = 301`, `n = 2`, `eta = 190 1/s`.
    pub fn spencer_1997() -> Self {
        Self {
            c0a: 21.0,
            c0b: 3.50,
            k0: 46.9,
            c1a: 283.0,
            c1b: 2.95,
            k1: 5.00,
            x0: 14.3,
            alpha_a: 140.0,
            alpha_b: 695.0,
            gamma: 363.0,
            beta: 363.0,
            a: 301.0,
            n: 2.0,
            eta: 190.0,
        }
    }

    /// The same damper in another length unit: `factor` new units per old unit (0.01 from cm
    /// to m). Forces and time keep their units.
    pub fn with_length_unit(&self, factor: f64) -> Self {
        let per_len = 1.0 / factor;
        Self {
            c0a: self.c0a * per_len,
            c0b: self.c0b * per_len,
            k0: self.k0 * per_len,
            c1a: self.c1a * per_len,
            c1b: self.c1b * per_len,
            k1: self.k1 * per_len,
            x0: self.x0 * factor,
            alpha_a: self.alpha_a * per_len,
            alpha_b: self.alpha_b * per_len,
            gamma: self.gamma * per_len.powf(self.n),
            beta: self.beta * per_len.powf(self.n),
            ..*self
        }
    }

    /// Checks every parameter (typed error naming the first bad one).
    pub fn validate(&self) -> Result<(), ElementError> {
        for (name, v) in [
            ("c0a", self.c0a),
            ("c0b", self.c0b),
            ("k0", self.k0),
            ("c1b", self.c1b),
            ("k1", self.k1),
            ("alpha_a", self.alpha_a),
            ("alpha_b", self.alpha_b),
            ("beta", self.beta),
        ] {
            non_negative(NAME, name, v)?;
        }
        for (name, v) in [("c1a", self.c1a), ("A", self.a), ("eta", self.eta)] {
            positive(NAME, name, v)?;
        }
        if !self.x0.is_finite() {
            return Err(invalid(NAME, format!("`x0` = {} must be finite", self.x0)));
        }
        if !(self.n.is_finite() && self.n >= 1.0) {
            return Err(invalid(NAME, format!("`n` = {} must be >= 1", self.n)));
        }
        if !(self.gamma.is_finite() && self.gamma + self.beta > 0.0) {
            return Err(invalid(
                NAME,
                format!("`gamma` = {} needs gamma + beta > 0", self.gamma),
            ));
        }
        Ok(())
    }

    /// `(alpha, c0, c1)` at filtered voltage `u`.
    pub fn at_voltage(&self, u: f64) -> (f64, f64, f64) {
        (
            self.alpha_a + self.alpha_b * u,
            self.c0a + self.c0b * u,
            self.c1a + self.c1b * u,
        )
    }

    /// The right-hand side of Eq. 2.13-2.14 and the filter: `(y', z', u')` at displacement
    /// `x`, velocity `xd`, internal state `(y, z, u)` and commanded voltage `v`; and the force
    /// of Eq. 2.12.
    pub fn rates(&self, x: f64, xd: f64, y: f64, z: f64, u: f64, v: f64) -> ([f64; 3], f64) {
        let (alpha, c0, c1) = self.at_voltage(u);
        let yd = (alpha * z + c0 * xd + self.k0 * (x - y)) / (c0 + c1);
        let w = xd - yd;
        let az = z.abs();
        let zn1 = az.powf(self.n - 1.0);
        let zd = -self.gamma * w.abs() * z * zn1 - self.beta * w * zn1 * az + self.a * w;
        (
            [yd, zd, -self.eta * (u - v)],
            c1 * yd + self.k1 * (x - self.x0),
        )
    }
}

/// Internal state of the damper: `y` (displacement of the inner node), `z` (Bouc-Wen
/// variable, a length), `u` (filtered voltage).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MrState {
    /// Displacement `y` of Fig. 2.1.
    pub y: f64,
    /// Evolutionary variable `z`.
    pub z: f64,
    /// Filtered voltage `u`.
    pub u: f64,
}

/// Result of one implicit step: the state at the end, the force, `df/dx` and `df/dx'`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MrStep {
    /// State at the end of the step.
    pub state: MrState,
    /// Damper force (Eq. 2.12).
    pub force: f64,
    /// Consistent `d force / d x` at fixed `x'`.
    pub dforce_dx: f64,
    /// Consistent `d force / d x'` at fixed `x`.
    pub dforce_dxd: f64,
}

impl MrDamperParams {
    /// One backward-Euler step of size `dt > 0` from `start` to displacement `x` and velocity
    /// `xd` under the commanded voltage `v` (held over the step): the filter in closed form,
    /// `u = (u_c + dt eta v) / (1 + dt eta)`; the two coupled backward-Euler equations of
    /// Eq. 2.13-2.14 with `y' = (y - y_c) / dt` (the first is linear: `y` is eliminated and
    /// `z` found by a bracketed Newton iteration); the force
    /// `f = c1 y' + k1 (x - x0)` (Eq. 2.12) and its consistent derivatives from the implicit
    /// function theorem. Unlike the forward-Euler discretisation of Eq. 2.15-2.18 this is
    /// stable for any `dt` (the `z` equation is stiff: `A = 301` with `gamma = 363 cm^-2`).
    pub fn step(
        &self,
        start: &MrState,
        x: f64,
        xd: f64,
        v: f64,
        dt: f64,
    ) -> Result<MrStep, ElementError> {
        let u = (start.u + dt * self.eta * v) / (1.0 + dt * self.eta);
        let (alpha, c0, c1) = self.at_voltage(u);
        let cs = c0 + c1;
        let (yc, zc) = (start.y, start.z);
        // R1 (Eq. 2.13) is linear in y and z: y = y0 + ay z; then w = x' - y' is linear in z
        // and the z equation (Eq. 2.14) is a scalar equation g(z) = 0, solved by Newton's
        // method kept inside a sign-change bracket (bisection where a step leaves it).
        let d1 = 1.0 + dt * self.k0 / cs;
        let y0 = (yc + dt * (c0 * xd + self.k0 * x) / cs) / d1;
        let ay = dt * alpha / cs / d1;
        let n = self.n;
        let eval = |z: f64| {
            let y = y0 + ay * z;
            let w = xd - (y - yc) / dt;
            let az = z.abs();
            let zn1 = az.powf(n - 1.0);
            let h = -self.gamma * w.abs() * z * zn1 - self.beta * w * zn1 * az + self.a * w;
            let hw = -self.gamma * w.signum() * z * zn1 - self.beta * zn1 * az + self.a;
            let hz = -self.gamma * w.abs() * n * zn1 - self.beta * w * n * zn1 * z.signum();
            let g = z - zc - dt * h;
            let dg = 1.0 - dt * hz + hw * ay;
            (g, dg, y, hw, hz)
        };
        let z_bound = (self.a / (self.gamma + self.beta)).powf(1.0 / n);
        let scale = z_bound.max(zc.abs());
        let mut b = scale.max(f64::MIN_POSITIVE);
        let mut tries = 0;
        while !(eval(-b).0 <= 0.0 && eval(b).0 >= 0.0) {
            b *= 2.0;
            tries += 1;
            if tries > 60 {
                return Err(ElementError::NotConverged {
                    iterations: 0,
                    norm: eval(b).0.abs(),
                });
            }
        }
        let residual = |z: f64| {
            let (g, dg, ..) = eval(z);
            (g, dg)
        };
        let z = match bracketed_newton(residual, (-b, b), zc, scale, MAX_ITER) {
            Ok(z) if z.is_finite() => z,
            Ok(z) | Err(z) => {
                return Err(ElementError::NotConverged {
                    iterations: MAX_ITER,
                    norm: eval(z).0.abs(),
                })
            }
        };
        let (_, _, y, hw, hz) = eval(z);
        let jac = [[d1, -dt * alpha / cs], [hw, 1.0 - dt * hz]];
        // consistent derivatives: J [dy, dz] = -dR/dx dx - dR/dxd dxd
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        let solve_y = |b1: f64, b2: f64| (b1 * jac[1][1] - b2 * jac[0][1]) / det;
        let dy_dx = solve_y(dt * self.k0 / cs, 0.0);
        let dy_dxd = solve_y(dt * c0 / cs, dt * hw);
        let yd = (y - yc) / dt;
        Ok(MrStep {
            state: MrState { y, z, u },
            force: c1 * yd + self.k1 * (x - self.x0),
            dforce_dx: c1 * dy_dx / dt + self.k1,
            dforce_dxd: c1 * dy_dxd / dt,
        })
    }
}
