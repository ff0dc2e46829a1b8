//! The CPU backend of the column-foundation ensemble: rayon across systems.

use super::{ColumnBackend, ColumnEnsemble, ColumnResult};
use crate::backend::{Cpu, EnsembleBackend, Precision};
use crate::error::EnsembleError;

impl ColumnBackend for Cpu {
    fn run_columns(&self, e: &ColumnEnsemble) -> Result<ColumnResult, EnsembleError> {
        let states = self.par_systems(e.len(), |i, stop| e.run_one(i, stop))?;
        Ok(e.result(&states, self.describe(), Precision::F64))
    }
}
