//! Bilinear nonlinear-elastic material (OpenSees `ElasticBilin`).

use crate::validate::{finite, negative, non_negative, positive};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "ElasticBilin";

/// Bilinear **nonlinear elastic** law, OpenSees
/// `uniaxialMaterial ElasticBilin E1P E2P eps2P <E1N E2N eps2N>`: slope `E1` up to the
/// break strain, `E2` beyond it, on each side; loading and unloading follow the same curve.
///
/// With `E2 = 0` and a tiny break strain it is the rigid-plastic nonlinear-elastic spring of
/// the rocking spring model (`ElasticBilin(My/theta_y, 0, theta_y)`): the moment is
/// `My sgn(theta)` once `|theta| > theta_y`, and, unlike an elastic-plastic law, it does not
/// resist the return motion after a reversal. See [`ElasticBilin::rigid_plastic`].
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticBilin {
    e1p: f64,
    e2p: f64,
    eps2p: f64,
    e1n: f64,
    e2n: f64,
    eps2n: f64,
    strain: f64,
    committed: f64,
}

impl ElasticBilin {
    /// Symmetric curve: `E1` (>= 0) up to `|eps| = eps2` (> 0), then `E2` (any sign).
    pub fn new(e1: f64, e2: f64, eps2: f64) -> Result<Self, MaterialError> {
        let eps2 = positive(NAME, "eps2P", eps2)?;
        Self::asymmetric(e1, e2, eps2, e1, e2, -eps2)
    }

    /// Asymmetric curve; `eps2p > 0` and `eps2n < 0` are the break strains.
    pub fn asymmetric(
        e1p: f64,
        e2p: f64,
        eps2p: f64,
        e1n: f64,
        e2n: f64,
        eps2n: f64,
    ) -> Result<Self, MaterialError> {
        Ok(Self {
            e1p: non_negative(NAME, "E1P", e1p)?,
            e2p: finite(NAME, "E2P", e2p)?,
            eps2p: positive(NAME, "eps2P", eps2p)?,
            e1n: non_negative(NAME, "E1N", e1n)?,
            e2n: finite(NAME, "E2N", e2n)?,
            eps2n: negative(NAME, "eps2N", eps2n)?,
            strain: 0.0,
            committed: 0.0,
        })
    }

    /// Rigid-plastic nonlinear-elastic spring of yield value `my > 0` reached at `theta_y > 0`:
    /// `ElasticBilin(my / theta_y, 0, theta_y)`, the rocking spring of the spring model.
    pub fn rigid_plastic(my: f64, theta_y: f64) -> Result<Self, MaterialError> {
        let my = positive(NAME, "My", my)?;
        let theta_y = positive(NAME, "eps2P", theta_y)?;
        Self::new(my / theta_y, 0.0, theta_y)
    }

    fn response(&self) -> (f64, f64) {
        let eps = self.strain;
        if eps >= 0.0 {
            if eps < self.eps2p {
                (self.e1p * eps, self.e1p)
            } else {
                (
                    self.e1p * self.eps2p + (eps - self.eps2p) * self.e2p,
                    self.e2p,
                )
            }
        } else if eps > self.eps2n {
            (self.e1n * eps, self.e1n)
        } else {
            (
                self.e1n * self.eps2n + (eps - self.eps2n) * self.e2n,
                self.e2n,
            )
        }
    }
}

impl UniaxialMaterial for ElasticBilin {
    seisfe_kernel::serde_state!(strain, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = strain;
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        self.response().0
    }
    fn tangent(&self) -> f64 {
        self.response().1
    }
    fn initial_tangent(&self) -> f64 {
        self.e1p
    }
    fn commit(&mut self) {
        self.committed = self.strain;
    }
    fn revert(&mut self) {
        self.strain = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = 0.0;
        self.strain = 0.0;
    }
}
