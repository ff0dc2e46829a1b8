//! The rocking crate's single-system solvers (adaptive ODE integration with events) from
//! Python: one rigid block (Eq. 4.3-4.10), one column-foundation (Eq. 4.11-4.27), one
//! podium (Eq. 4.39-4.42) under a record given as samples with its step `dt` (m/s²),
//! returning the time histories as lists (arrays in `seisfe.rocking`). The GIL is released
//! while they run.

use crate::SeisfeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seisfe_motions::{GroundMotion, Units};
use seisfe_rocking::flexible::{rock_flexible, FlexibleColumn, ImpactMechanism};
use seisfe_rocking::podium::{rock_podium, Podium, PodiumStart};
use seisfe_rocking::rigid::{rock, BlockState, RigidBlock};
use seisfe_rocking::{Overturn, RockingError, RockingOptions};

fn rocking_err(e: RockingError) -> PyErr {
    SeisfeError::new_err(e.to_string())
}

fn record(what: &str, dt: f64, samples: Vec<f64>) -> PyResult<GroundMotion> {
    GroundMotion::new(dt, samples, Units::MetersPerSecondSquared)
        .map_err(|e| SeisfeError::new_err(format!("{what}: {e}")))
}

/// The solver options: end time, output step, tolerances, the record's samples as
/// breakpoints (the acceleration is linear between them), overturning angle.
fn options(
    gm: &GroundMotion,
    t_end: f64,
    output_dt: f64,
    rtol: f64,
    atol: f64,
    overturn_angle: Option<f64>,
) -> RockingOptions {
    let mut o = RockingOptions::new(t_end).with_record_breakpoints(gm);
    o.output_dt = output_dt;
    o.rtol = rtol;
    o.atol = atol;
    if let Some(a) = overturn_angle {
        o.overturn = Overturn::Angle(a);
    }
    o
}

/// A rigid block of half-width `b` and half-height `h` (m): `t, theta, omega` at
/// `output_dt` and at every event, `impacts` as `(t, omega_before, omega_after)`,
/// `uplifts` as `(t, side)`, `overturned` (time or None), `alpha`.
#[pyfunction]
#[pyo3(signature = (b, h, accel, dt, t_end, restitution=None, g=None, theta0=0.0, omega0=0.0, output_dt=1e-3, rtol=1e-10, atol=1e-12, overturn_angle=None))]
#[allow(clippy::too_many_arguments)]
fn rigid_block<'py>(
    py: Python<'py>,
    b: f64,
    h: f64,
    accel: Vec<f64>,
    dt: f64,
    t_end: f64,
    restitution: Option<f64>,
    g: Option<f64>,
    theta0: f64,
    omega0: f64,
    output_dt: f64,
    rtol: f64,
    atol: f64,
    overturn_angle: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut block = RigidBlock::new(b, h).map_err(rocking_err)?;
    if let Some(g) = g {
        block = block.with_gravity(g).map_err(rocking_err)?;
    }
    if let Some(r) = restitution {
        block = block.with_restitution(r).map_err(rocking_err)?;
    }
    let gm = record("rigid_block", dt, accel)?;
    let opts = options(&gm, t_end, output_dt, rtol, atol, overturn_angle);
    let start = if theta0 == 0.0 && omega0 == 0.0 {
        BlockState::at_rest(0.0)
    } else {
        BlockState::tilted(theta0, omega0)
    };
    let r = py
        .detach(|| rock(&block, &gm, &start, &opts))
        .map_err(rocking_err)?;
    let d = PyDict::new(py);
    d.set_item("t", r.t)?;
    d.set_item("theta", r.theta)?;
    d.set_item("omega", r.omega)?;
    let impacts: Vec<_> = r
        .impacts
        .iter()
        .map(|i| (i.t, i.omega_before, i.omega_after))
        .collect();
    d.set_item("impacts", impacts)?;
    let uplifts: Vec<_> = r.uplifts.iter().map(|u| (u.t, u.side)).collect();
    d.set_item("uplifts", uplifts)?;
    d.set_item("overturned", r.overturned)?;
    d.set_item("alpha", r.alpha)?;
    Ok(d)
}

/// A column-foundation `(m, m_b, I_bc, H, b, wn, xi)` from rest (g = 9.81): `t` and the
/// state rows `y = [θ, θ', u, u']`, `impacts` as `(t, side_before)`, `uplifts` as
/// `(t, side)`, `overturned`, `alpha`.
#[pyfunction]
#[pyo3(signature = (params, accel, dt, t_end, mechanism="full_contact", output_dt=1e-3, rtol=1e-10, atol=1e-12, overturn_angle=None))]
#[allow(clippy::too_many_arguments)]
fn column<'py>(
    py: Python<'py>,
    params: [f64; 7],
    accel: Vec<f64>,
    dt: f64,
    t_end: f64,
    mechanism: &str,
    output_dt: f64,
    rtol: f64,
    atol: f64,
    overturn_angle: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let [m, m_b, i_bc, height, b, wn, xi] = params;
    let col = FlexibleColumn::new(m, m_b, i_bc, height, b, wn, xi).map_err(rocking_err)?;
    let mech = match mechanism {
        "full_contact" => ImpactMechanism::FullContact,
        "check_uplift" => ImpactMechanism::CheckUplift,
        other => {
            return Err(SeisfeError::new_err(format!(
                "column: unknown mechanism '{other}' (full_contact or check_uplift)"
            )))
        }
    };
    let gm = record("column", dt, accel)?;
    let opts = options(&gm, t_end, output_dt, rtol, atol, overturn_angle);
    let r = py
        .detach(|| rock_flexible(&col, mech, &gm, &opts))
        .map_err(rocking_err)?;
    let d = PyDict::new(py);
    d.set_item("t", r.t)?;
    d.set_item("y", r.y)?;
    let impacts: Vec<_> = r.impacts.iter().map(|i| (i.t, i.side_before)).collect();
    d.set_item("impacts", impacts)?;
    let uplifts: Vec<_> = r.uplifts.iter().map(|u| (u.t, u.side)).collect();
    d.set_item("uplifts", uplifts)?;
    d.set_item("overturned", r.overturned)?;
    d.set_item("alpha", r.alpha)?;
    Ok(d)
}

/// A podium `(b, h, γ)` at rest under `accel_x` and optionally `accel_y` (same `dt`), with
/// the asymptotic law below `band_fraction α`: `t`, state rows `y = [θ, θ', φ, φ']`,
/// `impacts` as `(t, omega_before, omega_after)`, `uplifts` (times), `overturned`, `alpha`.
#[pyfunction]
#[pyo3(signature = (params, accel_x, dt, t_end, accel_y=None, band_fraction=1e-3, output_dt=1e-3, rtol=1e-10, atol=1e-12, overturn_angle=None))]
#[allow(clippy::too_many_arguments)]
fn podium<'py>(
    py: Python<'py>,
    params: [f64; 3],
    accel_x: Vec<f64>,
    dt: f64,
    t_end: f64,
    accel_y: Option<Vec<f64>>,
    band_fraction: f64,
    output_dt: f64,
    rtol: f64,
    atol: f64,
    overturn_angle: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let [b, h, gamma] = params;
    let p = Podium::new(b, h, gamma).map_err(rocking_err)?;
    let n = accel_x.len();
    let gx = record("podium accel_x", dt, accel_x)?;
    let gy = record(
        "podium accel_y",
        dt,
        accel_y.unwrap_or_else(|| vec![0.0; n]),
    )?;
    let opts = options(&gx, t_end, output_dt, rtol, atol, overturn_angle);
    let band = band_fraction * p.alpha();
    let r = py
        .detach(|| rock_podium(&p, &gx, &gy, PodiumStart::Rest, &opts, band))
        .map_err(rocking_err)?;
    let d = PyDict::new(py);
    d.set_item("t", r.t)?;
    d.set_item("y", r.y)?;
    let impacts: Vec<_> = r
        .impacts
        .iter()
        .map(|i| (i.t, i.omega_before, i.omega_after))
        .collect();
    d.set_item("impacts", impacts)?;
    d.set_item("uplifts", r.uplifts)?;
    d.set_item("overturned", r.overturned)?;
    d.set_item("alpha", r.alpha)?;
    Ok(d)
}

/// A ground-motion record file (PEER AT2, or any format `seisfe_motions::read_record`
/// detects): `(dt, accelerations in m/s²)`.
#[pyfunction]
fn read_record(path: &str) -> PyResult<(f64, Vec<f64>)> {
    let gm = seisfe_motions::read_record(path)
        .map_err(|e| SeisfeError::new_err(format!("{path}: {e}")))?;
    Ok((gm.dt(), gm.accelerations_si()))
}

/// Adds the single-system solvers and the record reader to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(read_record, m)?)?;
    m.add_function(wrap_pyfunction!(rigid_block, m)?)?;
    m.add_function(wrap_pyfunction!(column, m)?)?;
    m.add_function(wrap_pyfunction!(podium, m)?)?;
    Ok(())
}
