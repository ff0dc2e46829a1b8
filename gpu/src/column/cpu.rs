//! The CPU backend of the column-foundation ensemble: rayon across systems.

use super::{ColumnBackend, ColumnEnsemble, ColumnResult};
use crate::backend::{Cpu, EnsembleBackend, Precision};
use crate::control::Control;
use crate::error::EnsembleError;
use rayon::prelude::*;

impl ColumnBackend for Cpu {
    fn run_columns(&self, e: &ColumnEnsemble) -> Result<ColumnResult, EnsembleError> {
        let control = self.control.as_ref();
        if let Some(c) = control {
            c.start(e.len());
        }
        let stop = || control.is_some_and(Control::is_cancelled);
        let states = self.in_pool(|| {
            (0..e.len())
                .into_par_iter()
                .map(|i| {
                    let st = e.run_one(i, stop);
                    // a system stopped by a cancellation does not count as finished
                    if let Some(c) = control.filter(|c| !c.is_cancelled()) {
                        c.finished(1);
                    }
                    st
                })
                .collect::<Vec<_>>()
        })?;
        if stop() {
            return Err(EnsembleError::Cancelled);
        }
        Ok(e.result(&states, self.describe(), Precision::F64))
    }
}
