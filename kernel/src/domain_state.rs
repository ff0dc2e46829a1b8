//! The saved state of a [`Domain`] (checkpoints, [`crate::snapshot`]): time, node response,
//! load factors frozen by `loadConst`, Rayleigh coefficients and every element's history.

use crate::domain::Domain;
use crate::modal_damping::ModalDamping;
use crate::pattern::LoadPattern;
use crate::rayleigh::Rayleigh;
use crate::snapshot::{ComponentState, Fingerprint, StateError, StateReader, StateWriter};
use serde::{Deserialize, Serialize};

/// What a [`Domain`] needs to go on from a committed step, beyond what the script that
/// built it defines.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DomainState {
    /// Committed time.
    pub time: f64,
    /// Committed displacements, velocities, accelerations, reactions and reactions with
    /// inertia and damping (all node DOFs).
    pub response: [Vec<f64>; 5],
    /// Rayleigh damping.
    pub rayleigh: Option<Rayleigh>,
    /// Modal damping and how many times it was set (a reused factorization depends on it).
    pub modal_damping: (Option<ModalDamping>, u64),
    /// Each pattern's tag and the factor `loadConst` froze (`None` for a live one).
    pub patterns: Vec<(u32, Option<f64>)>,
    /// Every element's state, in the domain's order.
    pub elements: Vec<ComponentState>,
}

fn mismatch(object: &str, expected: impl ToString, found: impl ToString) -> StateError {
    StateError::Mismatch {
        object: object.into(),
        expected: expected.to_string(),
        found: found.to_string(),
    }
}

impl Domain {
    /// A hash of what a checkpoint must match: dimensions, node tags and DOF counts,
    /// element tags, types and DOF counts, constraints and pattern tags. A snapshot of a
    /// model with another fingerprint is refused.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fingerprint::default();
        h.u64(self.ndm() as u64).u64(self.ndf() as u64);
        h.u64(self.nodes().len() as u64);
        for n in self.nodes() {
            h.u64(u64::from(n.tag.0)).u64(n.ndf as u64);
        }
        h.u64(self.elements.len() as u64);
        for (e, tag) in self.elements.iter().zip(self.element_tags()) {
            h.u64(u64::from(tag.0))
                .str(e.type_name())
                .u64(e.num_dof() as u64);
        }
        h.u64(self.sps.len() as u64).u64(self.mps.len() as u64);
        for p in &self.patterns {
            h.u64(u64::from(p.tag()));
        }
        h.finish()
    }

    /// The state to restore with [`Domain::restore_state`] (call it after a committed step).
    pub fn save_state(&self) -> Result<DomainState, StateError> {
        let elements = self
            .elements
            .iter()
            .zip(self.element_tags())
            .map(|(e, tag)| {
                let mut w = StateWriter::new();
                e.save_state(&mut w).map_err(|err| match err {
                    StateError::Unsupported { component } => StateError::Unsupported {
                        component: format!("element {} ({component})", tag.0),
                    },
                    other => other,
                })?;
                Ok(ComponentState {
                    tag: tag.0,
                    kind: e.type_name().into(),
                    bytes: w.into_bytes(),
                })
            })
            .collect::<Result<_, StateError>>()?;
        Ok(DomainState {
            time: self.time,
            response: [
                self.disp.clone(),
                self.vel.clone(),
                self.accel.clone(),
                self.reaction.clone(),
                self.reaction_dynamic.clone(),
            ],
            rayleigh: self.rayleigh,
            modal_damping: (self.modal_damping.clone(), self.modal_generation),
            patterns: self
                .patterns
                .iter()
                .map(|p| match p {
                    LoadPattern::Plain { tag, constant, .. } => (*tag, *constant),
                    other => (other.tag(), None),
                })
                .collect(),
            elements,
        })
    }

    /// Puts this domain (built as the one saved, e.g. by the same script) in the saved
    /// state. Fails, naming the object, when the model differs from the saved one.
    pub fn restore_state(&mut self, s: &DomainState) -> Result<(), StateError> {
        let n = self.disp.len();
        if s.response.iter().any(|v| v.len() != n) {
            return Err(mismatch("domain", format!("{n} DOFs"), s.response[0].len()));
        }
        if s.elements.len() != self.elements.len() {
            return Err(mismatch(
                "domain",
                format!("{} elements", self.elements.len()),
                format!("{} elements", s.elements.len()),
            ));
        }
        if s.patterns.len() != self.patterns.len() {
            return Err(mismatch(
                "domain",
                format!("{} patterns", self.patterns.len()),
                format!("{} patterns", s.patterns.len()),
            ));
        }
        let tags = self.element_tags().to_vec();
        for ((e, tag), saved) in self.elements.iter_mut().zip(tags).zip(&s.elements) {
            let object = format!("element {}", tag.0);
            let mut r: StateReader<'_> = saved.reader(&object, tag.0, e.type_name())?;
            e.restore_state(&mut r)?;
            r.finish()?;
        }
        for (p, &(tag, factor)) in self.patterns.iter_mut().zip(&s.patterns) {
            if p.tag() != tag {
                return Err(mismatch("load pattern", p.tag(), tag));
            }
            if let LoadPattern::Plain { constant, .. } = p {
                *constant = factor;
            }
        }
        let [d, v, a, r, rd] = &s.response;
        self.disp.clone_from(d);
        self.vel.clone_from(v);
        self.accel.clone_from(a);
        self.reaction.clone_from(r);
        self.reaction_dynamic.clone_from(rd);
        self.time = s.time;
        self.rayleigh = s.rayleigh;
        let (modal, generation) = &s.modal_damping;
        self.modal_damping.clone_from(modal);
        self.modal_generation = *generation;
        Ok(())
    }
}
