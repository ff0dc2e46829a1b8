//! Popovics concrete with Karsan-Jirsa unloading and exponential tension softening (OpenSees
//! `Concrete04`, N. Mitra 2004).

use super::committed::Committed;
use crate::validate::{invalid, negative, non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Concrete04";

/// History and response of one state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    /// Most compressive strain reached.
    min_strain: f64,
    /// Largest tensile strain reached.
    max_strain: f64,
    /// Zero-stress strain of the compressive unloading line, and its slope.
    end_strain: f64,
    unload_slope: f64,
    /// Secant slope of the tensile unloading / reloading line through the origin.
    ten_slope: f64,
    strain: f64,
    stress: f64,
    tangent: f64,
}

/// OpenSees `uniaxialMaterial Concrete04 fpc epsc0 epscu Ec0 <ft etu <beta>>`; compressive
/// values **negative**.
///
/// Compression envelope (Popovics 1973): `σ = fpc η r / (r - 1 + η^r)`, `η = ε / epsc0`,
/// `r = Ec0 / (Ec0 - fpc / epsc0)` (400 where the secant exceeds `Ec0`); beyond `epscu` the
/// concrete has crushed (zero stress). Unloading from the envelope goes to the plastic strain of
/// Karsan and Jirsa (1969), `ε_p / epsc0 = 0.145 η² + 0.13 η` for `η < 2`, else
/// `0.707 (η - 2) + 0.834`, with slope `Ec0` unless that would overshoot; reloading retraces the
/// unloading line. Tension: linear to `ft` at `ft / Ec0`, then `σ = ft beta^((ε - ε_t) / (etu -
/// ε_t))` up to `etu` (zero after), unloading and reloading through the origin. Without `ft`
/// the concrete has no tension. `beta` defaults to 0.1. OpenSees's algorithm (its branch order
/// and the cases it leaves the committed stress in place) is kept.
#[derive(Clone, Debug, PartialEq)]
pub struct Concrete04 {
    fpc: f64,
    epsc0: f64,
    epscu: f64,
    ec0: f64,
    ft: f64,
    etu: f64,
    beta: f64,
    state: Committed<State>,
}

impl Concrete04 {
    /// `Concrete04 fpc epsc0 epscu Ec0`: no tension.
    pub fn new(fpc: f64, epsc0: f64, epscu: f64, ec0: f64) -> Result<Self, MaterialError> {
        let m = Self::build(fpc, epsc0, epscu, ec0, 0.0, 0.0, 0.0)?;
        Ok(m.with_virgin(0.0))
    }

    /// `Concrete04 fpc epsc0 epscu Ec0 ft etu <beta>` (`beta` 0.1 in OpenSees when omitted):
    /// `ft >= 0`, `etu > ft / Ec0`, `0 < beta <= 1`.
    #[allow(clippy::too_many_arguments)]
    pub fn with_tension(
        fpc: f64,
        epsc0: f64,
        epscu: f64,
        ec0: f64,
        ft: f64,
        etu: f64,
        beta: f64,
    ) -> Result<Self, MaterialError> {
        let m = Self::build(fpc, epsc0, epscu, ec0, ft, etu, beta)?;
        non_negative(NAME, "ft", ft)?;
        require(NAME, "etu", etu, etu > ft / m.ec0, "must exceed ft / Ec0")?;
        require(
            NAME,
            "beta",
            beta,
            beta > 0.0 && beta <= 1.0,
            "must lie in (0, 1]",
        )?;
        let ec0 = m.ec0;
        Ok(m.with_virgin(ec0))
    }

    fn build(
        fpc: f64,
        epsc0: f64,
        epscu: f64,
        ec0: f64,
        ft: f64,
        etu: f64,
        beta: f64,
    ) -> Result<Self, MaterialError> {
        let fpc = negative(NAME, "fpc", fpc)?;
        let epsc0 = negative(NAME, "epsc0", epsc0)?;
        let epscu = negative(NAME, "epscu", epscu)?;
        let ec0 = positive(NAME, "Ec0", ec0)?;
        if !(ft.is_finite() && etu.is_finite() && beta.is_finite()) {
            let v = [ft, etu, beta].into_iter().find(|v| !v.is_finite());
            return Err(invalid(
                NAME,
                "ft etu beta",
                v.unwrap_or(f64::NAN),
                "must be finite",
            ));
        }
        let virgin = Self::virgin(ec0, 0.0);
        Ok(Self {
            fpc,
            epsc0,
            epscu,
            ec0,
            ft,
            etu,
            beta,
            state: Committed::new(virgin),
        })
    }

    fn virgin(ec0: f64, ten_slope: f64) -> State {
        State {
            min_strain: 0.0,
            max_strain: 0.0,
            end_strain: 0.0,
            unload_slope: ec0,
            ten_slope,
            strain: 0.0,
            stress: 0.0,
            tangent: ec0,
        }
    }

    fn with_virgin(mut self, ten_slope: f64) -> Self {
        self.state
            .revert_to_start(Self::virgin(self.ec0, ten_slope));
        self
    }

    /// Popovics envelope at `t.strain` (zero past `epscu`).
    fn compression_envelope(&self, t: &mut State) {
        if t.strain >= self.epscu {
            let secant = self.fpc / self.epsc0;
            let r = if secant >= self.ec0 {
                400.0
            } else {
                self.ec0 / (self.ec0 - secant)
            };
            let eta = t.strain / self.epsc0;
            let eta_r = eta.powf(r);
            t.stress = self.fpc * eta * r / (r - 1.0 + eta_r);
            t.tangent =
                self.fpc * r * (r - 1.0) * (1.0 - eta_r) / ((r - 1.0 + eta_r).powi(2) * self.epsc0);
        } else {
            t.stress = 0.0;
            t.tangent = 0.0;
        }
    }

    /// The unloading line from a new envelope point (Karsan-Jirsa plastic strain).
    fn compression_unloading(&self, t: &mut State) {
        let eta = t.min_strain.max(self.epscu) / self.epsc0;
        let ratio = if eta < 2.0 {
            0.145 * eta * eta + 0.13 * eta
        } else {
            0.707 * (eta - 2.0) + 0.834
        };
        t.end_strain = ratio * self.epsc0;
        let span = t.min_strain - t.end_strain;
        let elastic = t.stress / self.ec0;
        if span > -f64::EPSILON {
            t.unload_slope = self.ec0;
        } else if span <= elastic {
            t.end_strain = t.min_strain - span;
            t.unload_slope = t.stress / span;
        } else {
            t.end_strain = t.min_strain - elastic;
            t.unload_slope = self.ec0;
        }
    }

    /// Tension envelope at `t.strain` and the secant for unloading from it.
    fn tension_envelope(&self, t: &mut State) {
        let ect = self.ft / self.ec0;
        if t.strain <= ect {
            t.stress = t.strain * self.ec0;
            t.tangent = self.ec0;
        } else if t.strain > self.etu {
            t.stress = 0.0;
            t.tangent = 0.0;
        } else {
            let decay = self.beta.powf((t.strain - ect) / (self.etu - ect));
            t.stress = self.ft * decay;
            t.tangent = self.ft * decay * self.beta.ln() / (self.etu - ect);
        }
        t.ten_slope = t.stress / t.strain;
    }
}

impl UniaxialMaterial for Concrete04 {
    seisfe_kernel::serde_state!(state);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let c = *self.state.committed();
        let mut t = c;
        if self.ft == 0.0 && strain > 0.0 {
            t.strain = strain;
            t.stress = 0.0;
            t.tangent = 0.0;
            t.ten_slope = 0.0;
            self.state.set(t);
            return Ok(());
        }
        let d = strain - c.strain;
        if d.abs() < f64::EPSILON {
            self.state.set(t);
            return Ok(());
        }
        t.strain = strain;
        if d <= 0.0 {
            if strain > 0.0 {
                // Tension unloading toward the origin.
                t.tangent = t.ten_slope;
                t.stress = strain * t.ten_slope;
            } else if strain <= t.min_strain {
                t.min_strain = strain;
                self.compression_envelope(&mut t);
                self.compression_unloading(&mut t);
            } else if strain < t.end_strain {
                t.tangent = t.unload_slope;
                t.stress = t.tangent * (strain - t.end_strain);
            } else {
                t.stress = 0.0;
                t.tangent = 0.0;
            }
        } else if strain >= 0.0 {
            if strain < t.max_strain {
                t.stress = strain * c.ten_slope;
                t.tangent = c.ten_slope;
            } else {
                t.max_strain = strain;
                self.tension_envelope(&mut t);
            }
        } else if strain <= t.end_strain {
            t.tangent = t.unload_slope;
            t.stress = t.tangent * (strain - t.end_strain);
        } else {
            t.stress = 0.0;
            t.tangent = 0.0;
        }
        self.state.set(t);
        Ok(())
    }

    fn strain(&self) -> f64 {
        self.state.trial().strain
    }
    fn stress(&self) -> f64 {
        self.state.trial().stress
    }
    fn tangent(&self) -> f64 {
        self.state.trial().tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.ec0
    }
    fn commit(&mut self) {
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
    }
    fn revert_to_start(&mut self) {
        let ten = if self.ft == 0.0 { 0.0 } else { self.ec0 };
        self.state.revert_to_start(Self::virgin(self.ec0, ten));
    }
}
