//! The trial / committed pair of a material's history variables (OpenSees's `T*` and `C*`
//! members), with the protocol every path-dependent material shares.

use serde::{Deserialize, Serialize};

/// A material's history `S` at the trial and at the last committed state.
///
/// `set_trial` of a material starts from [`Committed::start_trial`] (a copy of the committed
/// history), so it may be called any number of times per step; [`Committed::commit`] accepts the
/// trial, [`Committed::revert`] drops it and [`Committed::revert_to_start`] returns both to the
/// virgin history.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Committed<S> {
    trial: S,
    committed: S,
}

impl<S: Clone> Committed<S> {
    /// Both states at `virgin`.
    pub fn new(virgin: S) -> Self {
        Self {
            trial: virgin.clone(),
            committed: virgin,
        }
    }

    /// The trial history.
    pub fn trial(&self) -> &S {
        &self.trial
    }

    /// The trial history, to update in place.
    pub fn trial_mut(&mut self) -> &mut S {
        &mut self.trial
    }

    /// The last committed history.
    pub fn committed(&self) -> &S {
        &self.committed
    }

    /// Resets the trial to the committed history and returns it for the new trial.
    pub fn start_trial(&mut self) -> &mut S {
        self.trial.clone_from(&self.committed);
        &mut self.trial
    }

    /// Replaces the trial history.
    pub fn set(&mut self, trial: S) {
        self.trial = trial;
    }

    /// Accepts the trial history.
    pub fn commit(&mut self) {
        self.committed.clone_from(&self.trial);
    }

    /// Drops the trial history (back to the committed one).
    pub fn revert(&mut self) {
        self.trial.clone_from(&self.committed);
    }

    /// Both states back to `virgin`.
    pub fn revert_to_start(&mut self, virgin: S) {
        self.trial.clone_from(&virgin);
        self.committed = virgin;
    }
}
