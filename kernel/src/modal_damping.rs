//! Modal damping (OpenSees `modalDamping`): viscous damping of chosen ratios in the modes of
//! an eigen analysis, `C = sum_k 2 zeta_k omega_k (M phi_k)(M phi_k)^T` with mass-normalized
//! mode shapes (`phi_k^T M phi_k = 1`), so that `phi_k^T C phi_k = 2 zeta_k omega_k` and the
//! modes stay uncoupled (Chopra 2012, Eq. 11.4.6; Chopra and McKenna 2016).
//!
//! `C` is full where the stiffness is sparse: as OpenSees, the damping force `C v` enters the
//! residual in full and the tangent only at the entries the matrix storage holds, so a
//! Newton iteration converges to the same state with more iterations (and `algorithm
//! Linear` is not exact with it).

use crate::assembler::Assembler;
use crate::domain::Domain;
use crate::eigen::Modes;
use crate::error::ModelError;
use crate::numbering::Numberer;

/// The modes of a modal damping: `2 zeta_k omega_k` and `M phi_k` (node-DOF space).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModalDamping {
    modes: Vec<(f64, Vec<f64>)>,
}

impl ModalDamping {
    /// From the circular frequencies `omegas`, the damping ratios `zetas` (one per mode, or
    /// one for every mode) and the products `M phi_k` of the mass-normalized shapes (node-DOF
    /// space, each of the domain's DOF count).
    pub fn new(
        omegas: &[f64],
        zetas: &[f64],
        mass_shapes: Vec<Vec<f64>>,
    ) -> Result<Self, ModelError> {
        let invalid = |reason: String| ModelError::Invalid {
            object: "modalDamping".into(),
            reason,
        };
        if omegas.is_empty() || omegas.len() != mass_shapes.len() {
            return Err(invalid(format!(
                "needs the modes of an eigen analysis ({} frequencies, {} shapes)",
                omegas.len(),
                mass_shapes.len()
            )));
        }
        if zetas.len() != 1 && zetas.len() != omegas.len() {
            return Err(invalid(format!(
                "{} damping factors for {} modes: give one factor or one per mode",
                zetas.len(),
                omegas.len()
            )));
        }
        if let Some(z) = zetas.iter().find(|z| !(z.is_finite() && **z >= 0.0)) {
            return Err(invalid(format!(
                "damping factor {z} must be finite and non-negative"
            )));
        }
        if let Some(w) = omegas.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
            return Err(invalid(format!(
                "circular frequency {w} is not finite and non-negative (a negative eigenvalue?)"
            )));
        }
        let modes = omegas
            .iter()
            .zip(mass_shapes)
            .enumerate()
            .map(|(k, (w, mphi))| {
                let zeta = if zetas.len() == 1 { zetas[0] } else { zetas[k] };
                (2.0 * zeta * w, mphi)
            })
            .collect();
        Ok(Self { modes })
    }

    /// For `domain` from its `modes` with the ratios `zetas` (one per mode, or one for every
    /// mode): `M phi_k` from the domain's nodal and element masses. The ratios are the modal
    /// damping ratios for mass-normalized shapes (as [`crate::EigenAnalysis`] gives them); a
    /// shape scaled by `s` scales its term of `C` by `s^2` (OpenSees does this with the
    /// unit-largest-component shapes of `eigen -fullGenLapack`, and so does the
    /// `modalDamping` command, to give its numbers).
    pub fn from_modes(domain: &Domain, modes: &Modes, zetas: &[f64]) -> Result<Self, ModelError> {
        let n = domain.total_dofs();
        if let Some(phi) = modes.shapes.iter().find(|phi| phi.len() != n) {
            return Err(ModelError::Invalid {
                object: "modalDamping".into(),
                reason: format!(
                    "the modes have {} DOFs, the model {n}: run eigen again after changing the model",
                    phi.len()
                ),
            });
        }
        let asm = Assembler::new(domain, Numberer::Plain)?;
        let mass_shapes = modes
            .shapes
            .iter()
            .map(|phi| {
                let mut out = vec![0.0; n];
                asm.mass_product_dofs(phi, &mut out);
                out
            })
            .collect();
        Self::new(&modes.omegas(), zetas, mass_shapes)
    }

    /// Number of DOFs of the shapes.
    pub(crate) fn num_dofs(&self) -> usize {
        self.modes.first().map_or(0, |(_, m)| m.len())
    }

    /// `force -= C v` (node-DOF space).
    pub(crate) fn subtract_force(&self, v: &[f64], force: &mut [f64]) {
        for (c, mphi) in &self.modes {
            let s: f64 = mphi.iter().zip(v).map(|(u, v)| u * v).sum();
            if s != 0.0 {
                for (f, u) in force.iter_mut().zip(mphi) {
                    *f -= c * s * u;
                }
            }
        }
    }

    /// The modes in equation space: `(2 zeta omega, project(M phi))`, by `project`.
    pub(crate) fn equation_modes(
        &self,
        neq: usize,
        mut project: impl FnMut(&[f64], &mut [f64]),
    ) -> Vec<(f64, Vec<f64>)> {
        self.modes
            .iter()
            .map(|(c, mphi)| {
                let mut e = vec![0.0; neq];
                project(mphi, &mut e);
                (*c, e)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `M = diag(2, 1)`, `K = [[3, -1], [-1, 1]]`: `phi_j^T C phi_k = 2 zeta_k omega_k
    /// delta_jk` for the mass-normalized modes (the damping is modal).
    #[test]
    fn modal_damping_is_diagonal_in_the_modes_with_the_given_ratios() {
        let m = [2.0, 1.0];
        // det([[3 - 2l, -1], [-1, 1 - l]]) = 2 l^2 - 5 l + 2 = 0 -> l = 1/2, 2
        let lambdas = [0.5f64, 2.0];
        let shape = |l: f64| {
            // (3 - 2 l) x - y = 0 -> y = (3 - 2 l) x; normalize x^T M x = 1
            let (x, y) = (1.0, 3.0 - 2.0 * l);
            let n = (m[0] * x * x + m[1] * y * y).sqrt();
            [x / n, y / n]
        };
        let phis = lambdas.map(shape);
        let omegas = lambdas.map(f64::sqrt);
        let zetas = [0.05, 0.02];
        let mphi = phis
            .iter()
            .map(|p| vec![m[0] * p[0], m[1] * p[1]])
            .collect();
        let md = ModalDamping::new(&omegas, &zetas, mphi).unwrap();
        for (j, pj) in phis.iter().enumerate() {
            for (k, pk) in phis.iter().enumerate() {
                let mut f = [0.0; 2];
                md.subtract_force(pk, &mut f);
                let c_jk = -(pj[0] * f[0] + pj[1] * f[1]);
                let expected = if j == k {
                    2.0 * zetas[k] * omegas[k]
                } else {
                    0.0
                };
                assert!(
                    (c_jk - expected).abs() < 1e-14,
                    "({j}, {k}): {c_jk} vs {expected}"
                );
            }
        }
    }

    #[test]
    fn bad_factors_are_typed_errors() {
        let mphi = || vec![vec![1.0, 0.0], vec![0.0, 1.0]];
        assert!(ModalDamping::new(&[1.0, 2.0], &[0.05, 0.02, 0.01], mphi()).is_err());
        assert!(ModalDamping::new(&[1.0, 2.0], &[f64::NAN], mphi()).is_err());
        assert!(ModalDamping::new(&[1.0, 2.0], &[-0.05], mphi()).is_err());
        assert!(ModalDamping::new(&[], &[0.05], vec![]).is_err());
        assert!(ModalDamping::new(&[1.0, 2.0], &[0.05], mphi()).is_ok());
    }
}
