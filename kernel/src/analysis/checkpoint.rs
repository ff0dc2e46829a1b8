//! The saved state of an [`Analysis`] (checkpoints, [`crate::snapshot`]): the step state,
//! the integrator's history and the matrix of a reused factorization.

use super::{Analysis, FactorKey};
use crate::domain::Domain;
use crate::integrator::StepState;
use crate::rayleigh::Rayleigh;
use crate::snapshot::{ComponentState, StateError, StateWriter};
use serde::{Deserialize, Serialize};

/// The matrix whose factors an analysis reuses across steps (a constant tangent, the
/// initial stiffness, an explicit scheme), so that the restored analysis factors the very
/// same values instead of assembling them at a later state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FactoredMatrix {
    /// Step size the matrix was formed for.
    pub dt: f64,
    /// Whether it is the initial stiffness.
    pub initial_stiffness: bool,
    /// Rayleigh coefficients it was formed with.
    pub rayleigh: Option<Rayleigh>,
    /// The domain's modal-damping generation it was formed with.
    pub modal: u64,
    /// Its values in the pattern's order.
    pub values: Vec<f64>,
}

/// What an [`Analysis`] needs to go on from a committed step.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct AnalysisState {
    /// The integrator's history ([`crate::Integrator::save_state`]), its kind its name.
    pub integrator: ComponentState,
    /// The unknowns (committed and trial) in equation space.
    pub step: StepState,
    /// The reused factorization's matrix, if any.
    pub factored: Option<FactoredMatrix>,
}

fn analysis_error(e: impl ToString) -> StateError {
    StateError::Decode {
        component: "analysis".into(),
        reason: e.to_string(),
    }
}

impl Analysis {
    /// The state to restore with [`Analysis::restore_state`] (after a committed step).
    pub fn save_state(&self) -> Result<AnalysisState, StateError> {
        let integrator = &self.setup.integrator;
        let mut w = StateWriter::new();
        integrator.save_state(&mut w)?;
        Ok(AnalysisState {
            integrator: ComponentState {
                tag: 0,
                kind: integrator.name().into(),
                bytes: w.into_bytes(),
            },
            step: self.st.clone(),
            factored: self.factored.map(|k| FactoredMatrix {
                dt: k.dt,
                initial_stiffness: k.initial_stiffness,
                rayleigh: k.rayleigh,
                modal: k.modal,
                values: self.values.clone(),
            }),
        })
    }

    /// Puts this analysis (same strategy as the saved one) in the saved state, for
    /// `domain` already restored with [`Domain::restore_state`]: the next step is then the
    /// one the saved analysis would have taken, bit for bit.
    pub fn restore_state(&mut self, domain: &Domain, s: &AnalysisState) -> Result<(), StateError> {
        self.prepare(domain).map_err(analysis_error)?;
        let asm = self.asm.as_mut().expect("prepared");
        let neq = asm.dofs.neq;
        if s.step.u.len() != neq || s.step.u_c.len() != neq {
            return Err(StateError::Mismatch {
                object: "analysis".into(),
                expected: format!("{neq} equations"),
                found: format!("{} equations", s.step.u.len()),
            });
        }
        asm.restore_committed(domain);
        let integrator = self.setup.integrator.as_mut();
        let name = integrator.name();
        let mut r = s.integrator.reader("integrator", 0, name)?;
        integrator.restore_state(&mut r)?;
        r.finish()?;
        self.st = s.step.clone();
        self.factored = None;
        if let Some(f) = &s.factored {
            if f.values.len() != self.values.len() {
                return Err(analysis_error(format!(
                    "factored matrix of {} values, the pattern has {}",
                    f.values.len(),
                    self.values.len()
                )));
            }
            self.values.clone_from(&f.values);
            self.setup
                .solver
                .factor(&self.values)
                .map_err(analysis_error)?;
            self.factored = Some(FactorKey {
                dt: f.dt,
                initial_stiffness: f.initial_stiffness,
                rayleigh: f.rayleigh,
                modal: f.modal,
            });
        }
        Ok(())
    }
}
