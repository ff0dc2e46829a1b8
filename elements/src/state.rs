//! Saving and restoring element state for checkpoints ([`seisfe_kernel::snapshot`]):
//! helpers for the matrix types elements keep.

use faer::Mat;
use seisfe_kernel::snapshot::{StateError, StateReader, StateWriter};

/// Writes a matrix (column by column).
pub(crate) fn put_mat(w: &mut StateWriter, m: &Mat<f64>) -> Result<(), StateError> {
    let values: Vec<f64> = (0..m.ncols())
        .flat_map(|j| (0..m.nrows()).map(move |i| m[(i, j)]))
        .collect();
    w.put(&values)
}

/// Reads a matrix written by [`put_mat`] into `m` (of the same shape).
pub(crate) fn get_mat(r: &mut StateReader<'_>, m: &mut Mat<f64>) -> Result<(), StateError> {
    let mut values = vec![0.0; m.nrows() * m.ncols()];
    r.get_into(&mut values)?;
    let n = m.nrows();
    for j in 0..m.ncols() {
        for i in 0..n {
            m[(i, j)] = values[j * n + i];
        }
    }
    Ok(())
}
