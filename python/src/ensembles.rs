//! The ensembles of `seisfe-gpu` from Python: parameters per system and records as float
//! lists (the Python half passes numpy arrays as lists and turns the results back into
//! arrays), run on the Cpu or Wgpu backend without the GIL, with a progress callback and
//! cancel (Ctrl-C, or an exception raised by the callback, stops the run and is raised).

use crate::SeisfeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seisfe_gpu::{
    Backend, BlockSpec, ColumnBackend, ColumnEnsemble, ColumnSpec, Control, Cpu, Ensemble,
    EnsembleBackend, EnsembleError, EnsembleOptions, HistorySpec, MotionSet, Overturn,
    PodiumEnsemble, PodiumSpec,
};
use seisfe_motions::{GroundMotion, Units};
use seisfe_rocking::flexible::{FlexibleColumn, ImpactMechanism};
use seisfe_rocking::podium::Podium;
use std::sync::mpsc;
use std::time::Duration;

/// The error of an ensemble (names the system or option), as `SeisfeError`.
pub(crate) fn ensemble_err(e: EnsembleError) -> PyErr {
    SeisfeError::new_err(e.to_string())
}

/// The motion set of `records` (each sampled at `dt`, m/s²).
pub(crate) fn motion_set(dt: f64, records: Vec<Vec<f64>>) -> PyResult<MotionSet> {
    let mut set = MotionSet::new(dt).map_err(ensemble_err)?;
    for (i, r) in records.into_iter().enumerate() {
        let gm = GroundMotion::new(dt, r, Units::MetersPerSecondSquared)
            .map_err(|e| SeisfeError::new_err(format!("record {i}: {e}")))?;
        set.add_record(&gm).map_err(ensemble_err)?;
    }
    Ok(set)
}

/// The options shared by the three ensembles, a dict with every key (the Rust defaults
/// where `None`).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct Options {
    t_end: Option<f64>,
    substeps: Option<u32>,
    g: Option<f64>,
    rest_velocity: Option<f64>,
    max_events_per_step: Option<u32>,
    newton_iterations: Option<u32>,
    overturn_angle: Option<f64>,
    history_systems: Option<Vec<usize>>,
    history_every: Option<usize>,
}

impl Options {
    fn build(self) -> EnsembleOptions {
        let d = EnsembleOptions::default();
        EnsembleOptions {
            t_end: self.t_end,
            substeps: self.substeps.unwrap_or(d.substeps),
            g: self.g.unwrap_or(d.g),
            rest_velocity: self.rest_velocity.unwrap_or(d.rest_velocity),
            max_events_per_step: self.max_events_per_step.unwrap_or(d.max_events_per_step),
            newton_iterations: self.newton_iterations.unwrap_or(d.newton_iterations),
            overturn: self.overturn_angle.map_or(d.overturn, Overturn::Angle),
            history: self.history_systems.map(|systems| HistorySpec {
                systems,
                every: self.history_every.unwrap_or(1),
            }),
        }
    }
}

/// The backend named `name` (`cpu`, `wgpu`, `auto`), reporting to `control`; `threads`
/// gives the Cpu backend its own pool.
fn backend(name: &str, threads: Option<usize>, control: Control) -> PyResult<Backend> {
    let cpu = || match threads {
        Some(n) => Cpu::with_threads(n),
        None => Cpu::new(),
    };
    let chosen = match name {
        "cpu" => Backend::Cpu(cpu()),
        "wgpu" => wgpu_backend()?,
        "auto" => match Backend::auto().backend {
            Backend::Cpu(_) => Backend::Cpu(cpu()),
            other => other,
        },
        other => {
            return Err(SeisfeError::new_err(format!(
                "backend: unknown backend '{other}' (cpu, wgpu or auto)"
            )))
        }
    };
    Ok(match chosen {
        Backend::Cpu(c) => Backend::Cpu(c.with_control(control)),
        Backend::Wgpu(w) => Backend::Wgpu(Box::new(w.with_control(control))),
    })
}

fn wgpu_backend() -> PyResult<Backend> {
    let w = seisfe_gpu::Wgpu::new().map_err(ensemble_err)?;
    Ok(Backend::Wgpu(Box::new(w)))
}

/// Runs `run` on a worker thread with the GIL released; every `interval` seconds the GIL is
/// taken back to check for signals (Ctrl-C) and to call `progress(done, total)`. A raised
/// exception cancels the run through `control` and is raised here.
fn run_detached<R: Send>(
    py: Python<'_>,
    control: &Control,
    progress: Option<Py<PyAny>>,
    interval: f64,
    run: impl FnOnce() -> Result<R, EnsembleError> + Send,
) -> PyResult<R> {
    if !(interval > 0.0 && interval.is_finite()) {
        return Err(SeisfeError::new_err(format!(
            "progress_interval: must be positive and finite, got {interval}"
        )));
    }
    let tick = Duration::from_secs_f64(interval);
    let mut raised: Option<PyErr> = None;
    let outcome = py.detach(|| {
        std::thread::scope(|s| {
            let (tx, rx) = mpsc::channel();
            s.spawn(move || {
                // the receiver lives until the result arrives
                let _ = tx.send(run());
            });
            loop {
                match rx.recv_timeout(tick) {
                    Ok(result) => return Some(result),
                    Err(mpsc::RecvTimeoutError::Disconnected) => return None,
                    Err(mpsc::RecvTimeoutError::Timeout) if raised.is_none() => {
                        Python::attach(|py| {
                            let (done, total) = control.progress();
                            let checked = py.check_signals().and_then(|()| match &progress {
                                Some(f) => f.bind(py).call1((done, total)).map(drop),
                                None => Ok(()),
                            });
                            if let Err(e) = checked {
                                control.cancel();
                                raised = Some(e);
                            }
                        });
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => {}
                }
            }
        })
    });
    if let Some(e) = raised {
        return Err(e);
    }
    match outcome {
        Some(result) => {
            let r = result.map_err(ensemble_err)?;
            if let Some(f) = &progress {
                let (done, total) = control.progress();
                f.bind(py).call1((done, total))?;
            }
            Ok(r)
        }
        None => Err(SeisfeError::new_err(
            "ensemble run: the worker thread panicked",
        )),
    }
}

fn same_len(what: &str, n: usize, lens: &[(&str, usize)]) -> PyResult<()> {
    for (name, len) in lens {
        if *len != n {
            return Err(SeisfeError::new_err(format!(
                "{what}: parameter '{name}' has {len} values, expected {n} (one per system)"
            )));
        }
    }
    Ok(())
}

/// Rigid blocks (Eq. 4.3, 4.4, 4.10) under `records` (m/s², step `dt`); one entry per system
/// in `p`, `alpha`, `restitution`, `theta0`, `omega0`, `motion`. Returns the fields of
/// `seisfe_gpu::EnsembleResult` as lists.
#[pyfunction]
#[pyo3(signature = (p, alpha, restitution, theta0, omega0, motion, records, dt, options, backend="cpu", threads=None, progress=None, progress_interval=0.1))]
#[allow(clippy::too_many_arguments)]
fn block_ensemble<'py>(
    py: Python<'py>,
    p: Vec<f64>,
    alpha: Vec<f64>,
    restitution: Vec<f64>,
    theta0: Vec<f64>,
    omega0: Vec<f64>,
    motion: Vec<usize>,
    records: Vec<Vec<f64>>,
    dt: f64,
    options: Options,
    backend: &str,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
    progress_interval: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let n = p.len();
    same_len(
        "block_ensemble",
        n,
        &[
            ("alpha", alpha.len()),
            ("restitution", restitution.len()),
            ("theta0", theta0.len()),
            ("omega0", omega0.len()),
            ("motion", motion.len()),
        ],
    )?;
    let blocks: Vec<BlockSpec> = (0..n)
        .map(|i| BlockSpec {
            p: p[i],
            alpha: alpha[i],
            restitution: restitution[i],
            theta0: theta0[i],
            omega0: omega0[i],
            motion: motion[i],
        })
        .collect();
    let ensemble =
        Ensemble::new(&blocks, motion_set(dt, records)?, options.build()).map_err(ensemble_err)?;
    let control = Control::new();
    let b = self::backend(backend, threads, control.clone())?;
    let r = run_detached(py, &control, progress, progress_interval, || {
        b.run(&ensemble)
    })?;
    block_dict(py, r, ensemble.n_steps())
}

/// Deformable column-foundations (Eq. 4.11-4.27): per system `m, m_b, I_bc, H, b, wn, xi, g`,
/// the initial state rows `[θ, θ', u, u']`, motion index, scale and mechanism
/// (`full_contact` or `check_uplift`). Returns the fields of `seisfe_gpu::ColumnResult`.
#[pyfunction]
#[pyo3(signature = (params, initial, motion, scale, mechanism, records, dt, options, backend="cpu", threads=None, progress=None, progress_interval=0.1))]
#[allow(clippy::too_many_arguments)]
fn column_ensemble<'py>(
    py: Python<'py>,
    params: Vec<[f64; 8]>,
    initial: Vec<[f64; 4]>,
    motion: Vec<usize>,
    scale: Vec<f64>,
    mechanism: Vec<String>,
    records: Vec<Vec<f64>>,
    dt: f64,
    options: Options,
    backend: &str,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
    progress_interval: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let n = params.len();
    same_len(
        "column_ensemble",
        n,
        &[
            ("initial", initial.len()),
            ("motion", motion.len()),
            ("scale", scale.len()),
            ("mechanism", mechanism.len()),
        ],
    )?;
    let mut specs = Vec::with_capacity(n);
    for i in 0..n {
        let [m, m_b, i_bc, height, b, wn, xi, g] = params[i];
        let mech = match mechanism[i].as_str() {
            "full_contact" => ImpactMechanism::FullContact,
            "check_uplift" => ImpactMechanism::CheckUplift,
            other => {
                return Err(SeisfeError::new_err(format!(
                    "column_ensemble: system {i}: unknown mechanism '{other}' (full_contact or check_uplift)"
                )))
            }
        };
        // the ensemble checks every value and names the system
        let column = FlexibleColumn {
            m,
            m_b,
            i_bc,
            height,
            b,
            wn,
            xi,
            g,
        };
        specs.push(
            ColumnSpec::new(column, motion[i])
                .with_initial(initial[i])
                .with_scale(scale[i])
                .with_mechanism(mech),
        );
    }
    let ensemble = ColumnEnsemble::new(&specs, motion_set(dt, records)?, options.build())
        .map_err(ensemble_err)?;
    let control = Control::new();
    let b = self::backend(backend, threads, control.clone())?;
    let r = run_detached(py, &control, progress, progress_interval, || {
        b.run_columns(&ensemble)
    })?;
    column_dict(py, r, ensemble.n_steps())
}

/// Wobbling podiums (Eq. 4.39-4.42): per system `b, h, γ, g`, the band fraction, the x and
/// y motion indices (y < 0: none) and the scale. Returns `peak_tilt, peak_time,
/// peak_displacement, impacts, overturned, overturn_time` (NaN where not overturned).
#[pyfunction]
#[pyo3(signature = (params, band_fraction, x, y, scale, records, dt, options, backend="cpu", threads=None, progress=None, progress_interval=0.1))]
#[allow(clippy::too_many_arguments)]
fn podium_ensemble<'py>(
    py: Python<'py>,
    params: Vec<[f64; 4]>,
    band_fraction: Vec<f64>,
    x: Vec<usize>,
    y: Vec<i64>,
    scale: Vec<f64>,
    records: Vec<Vec<f64>>,
    dt: f64,
    options: Options,
    backend: &str,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
    progress_interval: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let n = params.len();
    same_len(
        "podium_ensemble",
        n,
        &[
            ("band_fraction", band_fraction.len()),
            ("x", x.len()),
            ("y", y.len()),
            ("scale", scale.len()),
        ],
    )?;
    let specs: Vec<PodiumSpec> = (0..n)
        .map(|i| {
            let [b, h, gamma, g] = params[i];
            PodiumSpec {
                podium: Podium { b, h, gamma, g },
                band_fraction: band_fraction[i],
                x: x[i],
                y: usize::try_from(y[i]).ok(),
                scale: scale[i],
            }
        })
        .collect();
    let ensemble = PodiumEnsemble::new(&specs, motion_set(dt, records)?, options.build())
        .map_err(ensemble_err)?;
    let control = Control::new();
    let b = self::backend(backend, threads, control.clone())?;
    let r = run_detached(py, &control, progress, progress_interval, || {
        ensemble.run(&b)
    })?;
    podium_dict(py, &r, b.describe(), ensemble.n_steps())
}

/// The fields of a block ensemble's result as lists.
pub(crate) fn block_dict(
    py: Python<'_>,
    r: seisfe_gpu::EnsembleResult,
    n_steps: usize,
) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("peak", r.peak)?;
    d.set_item("peak_time", r.peak_time)?;
    d.set_item("overturned", r.overturned)?;
    d.set_item("overturn_time", r.overturn_time)?;
    d.set_item("impacts", r.impacts)?;
    d.set_item("final_theta", r.final_theta)?;
    d.set_item("final_omega", r.final_omega)?;
    d.set_item("final_at_rest", r.final_at_rest)?;
    d.set_item("alpha", r.alpha)?;
    let histories: Vec<_> = r
        .histories
        .into_iter()
        .map(|h| (h.system, h.t, h.theta, h.omega))
        .collect();
    d.set_item("histories", histories)?;
    d.set_item("backend", r.backend)?;
    d.set_item("precision", format!("{:?}", r.precision))?;
    d.set_item("n_steps", n_steps)?;
    Ok(d)
}

/// The fields of a column ensemble's result as lists.
pub(crate) fn column_dict(
    py: Python<'_>,
    r: seisfe_gpu::ColumnResult,
    n_steps: usize,
) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("peak_theta", r.peak_theta)?;
    d.set_item("peak_theta_time", r.peak_theta_time)?;
    d.set_item("peak_drift", r.peak_drift)?;
    d.set_item("peak_drift_time", r.peak_drift_time)?;
    d.set_item("overturned", r.overturned)?;
    d.set_item("overturn_time", r.overturn_time)?;
    d.set_item("impacts", r.impacts)?;
    d.set_item("final_state", r.final_state)?;
    d.set_item("final_in_contact", r.final_in_contact)?;
    d.set_item("alpha", r.alpha)?;
    d.set_item("height", r.height)?;
    d.set_item("backend", r.backend)?;
    d.set_item("precision", format!("{:?}", r.precision))?;
    d.set_item("n_steps", n_steps)?;
    Ok(d)
}

/// The fields of a podium ensemble's result as lists.
pub(crate) fn podium_dict<'py>(
    py: Python<'py>,
    r: &[seisfe_gpu::PodiumResult],
    backend: String,
    n_steps: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(
        "peak_tilt",
        r.iter().map(|p| p.peak_tilt).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "peak_time",
        r.iter().map(|p| p.peak_time).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "peak_displacement",
        r.iter().map(|p| p.peak_displacement).collect::<Vec<_>>(),
    )?;
    d.set_item("impacts", r.iter().map(|p| p.impacts).collect::<Vec<_>>())?;
    d.set_item(
        "overturned",
        r.iter().map(|p| p.overturned.is_some()).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "overturn_time",
        r.iter()
            .map(|p| p.overturned.unwrap_or(f64::NAN))
            .collect::<Vec<_>>(),
    )?;
    d.set_item("backend", backend)?;
    d.set_item("n_steps", n_steps)?;
    Ok(d)
}

/// Adds the ensemble functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(block_ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(column_ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(podium_ensemble, m)?)?;
    Ok(())
}
