//! Fig. 2.2: the MR damper element integrated in the time steps of a kernel transient
//! analysis against the same model (Spencer et al. 1997, Eq. 2.12-2.14) solved by the
//! adaptive Dormand-Prince integrator of the rocking crate, under a prescribed harmonic
//! displacement (1 cm, 2.5 Hz, as the tests of Spencer et al. 1997) at 0 V and 2.25 V.
//!
//! Substitute: the dissertation used Xi's (2014) calibration (Table 4.11 of Xi, not in the
//! text); here the widely reproduced identification of Spencer et al. (1997) in N, cm, s.
//! The check: the element force within 1 % of the peak force at every step.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::elements::{MrDamper, MrDamperParams, VoltageCommand};
use seisfe::prelude::*;
use seisfe::rocking::ode::{integrate, EventSystem, OdeOptions};
use serde_json::json;
use std::f64::consts::PI;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig2.2",
        title:
            "MR damper element (time-stepped) vs adaptive ODE solution under harmonic displacement",
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }]
}

const AMP: f64 = 1.0; // cm
const FREQ: f64 = 2.5; // Hz

fn motion(t: f64) -> (f64, f64) {
    let w = 2.0 * PI * FREQ;
    (AMP * (w * t).sin(), AMP * w * (w * t).cos())
}

/// The element in a domain: node 1 fixed, node 2 prescribed; Newmark average acceleration
/// with Newton, `steps` of `dt`; returns the force at every step.
fn element_run(
    p: MrDamperParams,
    volts: f64,
    dt: f64,
    steps: usize,
) -> Result<Vec<(f64, f64, f64, f64)>, ValidationError> {
    let mut d = Domain::new(1, 1)?;
    d.add_node(NodeTag(1), &[0.0])?;
    d.add_node(NodeTag(2), &[0.0])?;
    d.fix(NodeTag(1), &[true])?;
    // a free node with mass keeps one equation in the system (the damper's nodes are
    // both prescribed): an SDOF on an elastic spring, not coupled to the damper
    d.add_node(NodeTag(3), &[0.0])?;
    d.set_mass(NodeTag(3), &[1.0])?;
    d.prescribe(
        NodeTag(2),
        0,
        1.0,
        Box::new(FnSeries::new("x", |t| motion(t).0)),
        Some(Box::new(FnSeries::new("v", |t| motion(t).1))),
        None,
    )?;
    let v = VoltageCommand::new(volts);
    d.add_element_with(EleTag(1), &[NodeTag(1), NodeTag(2)], |nodes, c| {
        MrDamper::new(nodes, c, 1, 1, 1, Orientation::default(), p, v)
    })?;
    let (nodes, c) = d.element_nodes(EleTag(2), &[NodeTag(1), NodeTag(3)])?;
    let spring = ZeroLength::new(
        &nodes,
        &c,
        1,
        1,
        vec![Box::new(Elastic::new(100.0)?)],
        &[1],
        Orientation::default(),
    )?;
    d.add_element(EleTag(2), Box::new(spring))?;
    let mut an = Analysis::new(
        AnalysisSetup::new(
            Box::new(Newmark::average_acceleration()),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-12, 20)?),
            default_solver(1, false),
        )
        .with_numberer(Numberer::Plain),
    );
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        an.step(&mut d, dt)?;
        let f = d.element(EleTag(1))?.response(&Response::LocalForce);
        let f = f.map_or(f64::NAN, |f| f[0]);
        let (x, xd) = (d.node_disp(NodeTag(2), 0)?, d.node_vel(NodeTag(2), 0)?);
        out.push((d.time(), x, xd, f));
    }
    Ok(out)
}

/// Eq. 2.13-2.14 and the voltage filter as an ODE in (y, z, u).
struct Ode {
    p: MrDamperParams,
    volts: f64,
}

impl EventSystem<3> for Ode {
    fn rhs(&self, t: f64, s: &[f64; 3]) -> [f64; 3] {
        let (x, xd) = motion(t);
        self.p.rates(x, xd, s[0], s[1], s[2], self.volts).0
    }
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let p = MrDamperParams::spencer_1997();
    let dt: f64 = 2.0e-5;
    let t_end: f64 = if opts.quick { 0.5 } else { 2.0 };
    let steps = (t_end / dt).round() as usize;
    let mut checks = Vec::new();
    let mut plot = Plot::new(
        "MR damper: force-displacement, element vs ODE (1 cm, 2.5 Hz)",
        "displacement (cm)",
        "force (N)",
    );
    let mut tables = serde_json::Map::new();
    for volts in [0.0, 2.25] {
        let el = element_run(p, volts, dt, steps)?;
        let mut ode = Ode { p, volts };
        let o = OdeOptions {
            rtol: 1e-10,
            atol: 1e-12,
            max_step: 1e-3,
            output_dt: Some(dt),
            ..OdeOptions::default()
        };
        let traj = integrate(&mut ode, 0.0, [0.0; 3], t_end, &o)?;
        let ode_force: Vec<f64> = traj
            .t
            .iter()
            .zip(&traj.y)
            .map(|(&t, s)| {
                let (x, xd) = motion(t);
                p.rates(x, xd, s[0], s[1], s[2], volts).1
            })
            .collect();
        let peak = ode_force.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
        let mut worst: f64 = 0.0;
        for (k, &(t, _, _, f)) in el.iter().enumerate() {
            let i = (t / dt).round() as usize;
            if let Some(&fo) = ode_force.get(i) {
                worst = worst.max((f - fo).abs());
            } else {
                return Err(ValidationError::Other(format!(
                    "no ODE sample at step {k} (t = {t})"
                )));
            }
        }
        checks.push(Check::at_most(
            format!("{volts} V: max |element - ODE| force / peak force"),
            worst / peak,
            0.01,
            "-",
        ));
        checks.push(Check::at_most(
            format!("{volts} V: prescribed displacement reached the element (max error)"),
            el.iter()
                .map(|&(t, x, _, _)| (x - motion(t).0).abs())
                .fold(0.0, f64::max),
            1e-12,
            "cm",
        ));
        let every = (el.len() / 400).max(1);
        let last_cycle = |k: usize| el[k].0 >= t_end - 1.0 / FREQ - 1e-12;
        let fd: Vec<(f64, f64)> = (0..el.len())
            .filter(|&k| last_cycle(k) && k % every == 0)
            .map(|k| (el[k].1, el[k].3))
            .collect();
        let fd_ode: Vec<(f64, f64)> = (0..el.len())
            .filter(|&k| last_cycle(k) && k % (4 * every) == 0)
            .map(|k| {
                (
                    motion(el[k].0).0,
                    ode_force[(el[k].0 / dt).round() as usize],
                )
            })
            .collect();
        let fv: Vec<(f64, f64)> = (0..el.len())
            .filter(|&k| last_cycle(k) && k % every == 0)
            .map(|k| (el[k].2, el[k].3))
            .collect();
        plot = plot
            .line(&format!("element, {volts} V"), fd)
            .markers(&format!("ODE (Dormand-Prince), {volts} V"), fd_ode);
        tables.insert(
            format!("force_velocity_{volts}V"),
            json!({"velocity_cm_s_force_N": fv, "peak_force_N": peak, "ode_steps": traj.stats.accepted}),
        );
    }
    Ok(Outcome {
        inputs: json!({
            "model": "modified Bouc-Wen (Spencer et al. 1997, Eq. 2.12-2.14), units N, cm, s",
            "parameters": format!("{p:?}"),
            "displacement": "x = 1 cm sin(2 pi 2.5 t), from rest",
            "voltages_V": [0.0, 2.25],
            "element": "MRDamper in a kernel transient analysis (Newmark average acceleration, Newton), dt = 2e-5 s; internal state by backward Euler",
            "ode": "rocking::ode::integrate (Dormand-Prince 5(4)), rtol 1e-10, atol 1e-12",
            "duration_s": t_end,
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
