//! For the test suite (`python/tests/test_rocking.py`): the same ensemble runs built and
//! run entirely in Rust, the record read by `seisfe_motions::read_record` and the systems
//! made by the Rust constructors, so that the numpy path of `seisfe.rocking` (arrays in,
//! the record parsed in Python, arrays out) can be compared with the Rust API.

use crate::ensembles::{block_dict, column_dict, ensemble_err, podium_dict};
use crate::SeisfeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seisfe_gpu::{
    BlockSpec, ColumnBackend, ColumnEnsemble, ColumnSpec, Cpu, Ensemble, EnsembleBackend,
    EnsembleOptions, MotionSet, PodiumEnsemble, PodiumSpec,
};
use seisfe_rocking::flexible::FlexibleColumn;
use seisfe_rocking::podium::Podium;

fn motions(path: &str) -> PyResult<MotionSet> {
    let record = seisfe_motions::read_record(path)
        .map_err(|e| SeisfeError::new_err(format!("{path}: {e}")))?;
    let mut set = MotionSet::new(record.dt()).map_err(ensemble_err)?;
    set.add_record(&record).map_err(ensemble_err)?;
    Ok(set)
}

fn options(t_end: f64, substeps: u32) -> EnsembleOptions {
    EnsembleOptions {
        t_end: Some(t_end),
        substeps,
        ..Default::default()
    }
}

/// Blocks `BlockSpec::from_dimensions(b[i], h[i], 0)` under the AT2 record at `path` to
/// `t_end` on `Cpu::new()`: `(p, alpha, result)`.
#[pyfunction]
fn _reference_block_ensemble<'py>(
    py: Python<'py>,
    b: Vec<f64>,
    h: Vec<f64>,
    path: &str,
    t_end: f64,
) -> PyResult<(Vec<f64>, Vec<f64>, Bound<'py, PyDict>)> {
    let blocks: Vec<BlockSpec> = b
        .iter()
        .zip(&h)
        .map(|(&b, &h)| BlockSpec::from_dimensions(b, h, 0))
        .collect();
    let e = Ensemble::new(&blocks, motions(path)?, options(t_end, 1)).map_err(ensemble_err)?;
    let r = Cpu::new().run(&e).map_err(ensemble_err)?;
    let p = blocks.iter().map(|s| s.p).collect();
    let alpha = blocks.iter().map(|s| s.alpha).collect();
    Ok((p, alpha, block_dict(py, r, e.n_steps())?))
}

/// Columns `FlexibleColumn::new(m, m_b, I_bc, H, b, wn, xi)` at rest under the record at
/// `path` to `t_end` with `substeps` RK4 steps per record step, on `Cpu::new()`.
#[pyfunction]
fn _reference_column_ensemble<'py>(
    py: Python<'py>,
    params: Vec<[f64; 7]>,
    path: &str,
    t_end: f64,
    substeps: u32,
) -> PyResult<Bound<'py, PyDict>> {
    let mut specs = Vec::with_capacity(params.len());
    for [m, m_b, i_bc, height, b, wn, xi] in params {
        let col = FlexibleColumn::new(m, m_b, i_bc, height, b, wn, xi)
            .map_err(|e| SeisfeError::new_err(e.to_string()))?;
        specs.push(ColumnSpec::new(col, 0));
    }
    let e = ColumnEnsemble::new(&specs, motions(path)?, options(t_end, substeps))
        .map_err(ensemble_err)?;
    let r = Cpu::new().run_columns(&e).map_err(ensemble_err)?;
    column_dict(py, r, e.n_steps())
}

/// Podiums `Podium::new(b, h, gamma)` with band fraction `band` under the record at `path`
/// (x only) to `t_end`, on `Cpu::new()`.
#[pyfunction]
fn _reference_podium_ensemble<'py>(
    py: Python<'py>,
    params: Vec<[f64; 3]>,
    band: f64,
    path: &str,
    t_end: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let mut specs = Vec::with_capacity(params.len());
    for [b, h, gamma] in params {
        let podium = Podium::new(b, h, gamma).map_err(|e| SeisfeError::new_err(e.to_string()))?;
        specs.push(PodiumSpec {
            podium,
            band_fraction: band,
            x: 0,
            y: None,
            scale: 1.0,
        });
    }
    let e = PodiumEnsemble::new(&specs, motions(path)?, options(t_end, 1)).map_err(ensemble_err)?;
    let cpu = Cpu::new();
    let r = e.run(&cpu).map_err(ensemble_err)?;
    podium_dict(py, &r, cpu.describe(), e.n_steps())
}

/// Adds the reference runs to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_reference_block_ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(_reference_column_ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(_reference_podium_ensemble, m)?)?;
    Ok(())
}
