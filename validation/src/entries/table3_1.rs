//! Table 3.1 (and Figure 3.7): the substitute two-span isolated bridge
//! ([`seisfe::models::bridge2`]) under the Newhall record with amplified abutment motion:
//! uncontrolled, initial passive (fluid dampers), optimal passive (Eq. 3.10-3.11 from
//! LQR), LQR and SMC; peak bearing displacements per location, deck acceleration at the
//! bridge center and `J*` (Eq. 3.12), beside the dissertation's columns.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::bridge2::{
    lqr, model_json, newhall_study, smc, tune, Active, Trial, CASES, DIRECTIONS, LOCATIONS,
};
use serde_json::json;

/// Table 3.1 as printed: per direction (longitudinal, transverse), per case
/// (uncontrolled, initial passive, optimal passive, LQR, SMC): west, pier, east, a_m, J*.
const TABLE_3_1: [[[f64; 5]; 5]; 2] = [
    [
        [0.21, 0.20, 0.20, 1.15, 1.00],
        [0.12, 0.13, 0.09, 4.46, 2.22],
        [0.16, 0.14, 0.14, 0.81, 0.72],
        [0.18, 0.17, 0.16, 0.85, 0.79],
        [0.17, 0.16, 0.14, 0.99, 0.81],
    ],
    [
        [0.47, 0.47, 0.49, 4.17, 1.00],
        [0.12, 0.11, 0.20, 7.25, 1.03],
        [0.51, 0.50, 0.49, 1.19, 0.67],
        [0.36, 0.33, 0.35, 1.61, 0.56],
        [0.21, 0.21, 0.24, 3.35, 0.63],
    ],
];
/// Our case index of each printed column.
const COLUMNS: [usize; 5] = [0, 1, 2, 4, 5];

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "table3.1",
        title: "Isolated two-span bridge (substitute) under Newhall: uncontrolled, initial passive, optimal passive, LQR, SMC with J*",
        status: Status::Substitute,
        quick_in_tests: false,
        run,
    }]
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (inp, s, substeps) = newhall_study(opts.quick)?;
    let mut checks = Vec::new();
    let mut rows = serde_json::Map::new();
    for (c, name) in CASES.iter().enumerate() {
        let h = &s.histories[c];
        let p = h.bearing_peaks();
        let a = h.accel_peaks();
        let mut per_dir = serde_json::Map::new();
        for (dir, dname) in DIRECTIONS.iter().enumerate() {
            let mut m = serde_json::Map::new();
            for (l, lname) in LOCATIONS.iter().enumerate() {
                m.insert(format!("du_{lname}_m"), json!(p[l][dir]));
            }
            m.insert("a_m_m_s2".into(), json!(a[dir]));
            m.insert("J_star".into(), json!(s.j[c][dir]));
            if let Some(col) = COLUMNS.iter().position(|&k| k == c) {
                m.insert("dissertation".into(), json!(TABLE_3_1[dir][col]));
            }
            per_dir.insert(dname.to_string(), serde_json::Value::Object(m));
        }
        per_dir.insert("peak_force_per_actuator_kN".into(), json!(h.control_peak()));
        rows.insert(name.to_string(), serde_json::Value::Object(per_dir));
    }
    let j = |c: usize, dir: usize| s.j[c][dir].unwrap_or(f64::NAN);
    let mean_du =
        |c: usize, dir: usize| s.histories[c].demands(dir).bearings.iter().sum::<f64>() / 10.0;
    for (dir, dname) in DIRECTIONS.iter().enumerate() {
        let acc = |c: usize| s.histories[c].accel_peaks()[dir];
        checks.push(Check::at_most(
            format!("{dname}: initial passive raises the deck acceleration (uncontrolled <= initial passive)"),
            acc(0),
            acc(1),
            "m/s^2",
        ));
        checks.push(Check::at_most(
            format!("{dname}: initial passive lowers the mean bearing displacement"),
            mean_du(1, dir),
            mean_du(0, dir),
            "m",
        ));
        checks.push(Check::at_most(
            format!("{dname}: initial passive raises J* (1 <= J*)"),
            1.0,
            j(1, dir),
            "-",
        ));
        for (c, what) in [(4, "LQR"), (5, "SMC"), (2, "optimal passive (LQR)")] {
            checks.push(Check::at_most(
                format!("{dname}: {what} lowers J* below 1"),
                j(c, dir),
                1.0,
                "-",
            ));
        }
    }
    // Figure 3.4: the embankment amplifies the free-field motion at the abutments
    let pga = |k: &Option<seisfe::motions::integrate::Kinematics>| {
        k.as_ref().map_or(f64::NAN, |k| {
            k.acc.iter().fold(0.0f64, |m, a| m.max(a.abs()))
        })
    };
    let mut pgas = Vec::new();
    for (dir, dname) in DIRECTIONS.iter().enumerate() {
        let (free, abut) = (pga(&inp.free[dir]), pga(&inp.abutment[dir]));
        pgas.push(json!({"direction": dname, "free_field_m_s2": free, "abutment_m_s2": abut}));
        checks.push(Check::at_most(
            format!("{dname}: abutment PGA above free-field PGA (Figure 3.4)"),
            free,
            abut,
            "m/s^2",
        ));
    }
    for (c, what) in [(4, "LQR"), (5, "SMC")] {
        checks.push(Check::at_most(
            format!("{what}: peak force per actuator within 2500 kN (Section 3.3.1)"),
            s.histories[c].control_peak(),
            2500.0 * (1.0 + 1e-9),
            "kN",
        ));
    }
    // the tuning procedure (full record only): the constants are its choice
    let mut tuning = serde_json::Value::Null;
    if !opts.quick {
        let t = tune(&inp, substeps)?;
        let grid = |trials: &[Trial]| -> Vec<serde_json::Value> {
            trials
                .iter()
                .map(|t| json!({"controller": format!("{:?}", t.active), "J_star": t.j, "peak_force_per_actuator_kN": t.peak_force, "feasible": t.feasible}))
                .collect()
        };
        for (what, chosen, constants) in [("LQR", t.best_lqr, lqr()), ("SMC", t.best_smc, smc())] {
            let (chosen, constants) = (weights(chosen), weights(Some(constants)));
            for i in 0..2 {
                checks.push(Check::abs(
                    format!("{what}: weight {i} of the constants is the tuning's choice (log10)"),
                    chosen[i].log10(),
                    constants[i].log10(),
                    1e-12,
                    "-",
                ));
            }
        }
        tuning = json!({"procedure": "Newhall, bearing k = 5000 kN/m: minimise max(J*_L, J*_T) over the grid, peak force per actuator below 2500 kN", "lqr": grid(&t.lqr), "smc": grid(&t.smc)});
    }
    let mut fig = Plot::figure(
        "Table 3.1: substitute bridge under Newhall, ours (solid) beside the printed columns (pale)",
    );
    let names: Vec<&str> = COLUMNS.iter().map(|&c| CASES[c]).collect();
    for (dir, dname) in DIRECTIONS.iter().enumerate() {
        let ours_j: Vec<f64> = COLUMNS.iter().map(|&c| j(c, dir)).collect();
        let ours_a: Vec<f64> = COLUMNS
            .iter()
            .map(|&c| s.histories[c].accel_peaks()[dir])
            .collect();
        let printed = |k: usize| -> Vec<f64> { (0..5).map(|col| TABLE_3_1[dir][col][k]).collect() };
        fig = fig
            .panel(
                Plot::bars(&format!("{dname}: performance index J*"), "J*", &names)
                    .group("seisfe", &ours_j)
                    .printed_group("Table 3.1", &printed(4)),
            )
            .panel(
                Plot::bars(
                    &format!("{dname}: peak deck acceleration at the center"),
                    "a_m (m/s^2)",
                    &names,
                )
                .group("seisfe", &ours_a)
                .printed_group("Table 3.1", &printed(3)),
            );
    }
    let mut plot = Plot::new(
        "Figure 3.7: transverse deck total acceleration at the bridge center",
        "time (s)",
        "total acceleration (m/s^2)",
    );
    for c in [1, 4, 5] {
        let h = &s.histories[c];
        plot = plot.line(
            CASES[c],
            h.t.iter()
                .zip(&h.deck_accel)
                .map(|(t, a)| (*t, a[1]))
                .collect(),
        );
    }
    let mut inputs = model_json();
    inputs["record"] = json!({"transverse": seisfe::models::bridge2::RECORDS[0].1, "longitudinal": seisfe::models::bridge2::RECORDS[0].2,
        "duration_s": inp.dt * (inp.samples - 1) as f64, "dt": inp.dt, "substeps": substeps,
        "dominant_frequency_rad_s": inp.omega});
    Ok(Outcome {
        inputs,
        checks,
        plot: Some(fig.panel(plot)),
        tables: json!({"cases": rows, "pga": pgas, "tuning": tuning, "dissertation_columns": ["Uncontrolled", "Initial passive", "Optimal passive", "LQR", "SMC"],
            "dissertation_rows": "west end, pier top, east end du (m), a_m (m/s^2), J*"}),
    })
}

/// The two tuned weights of a controller (`q_d`, `R` of the LQR; scale, `alpha*` of the SMC),
/// NaN when none was feasible.
fn weights(a: Option<Active>) -> [f64; 2] {
    match a {
        Some(Active::Lqr { q_d, r }) => [q_d, r],
        Some(Active::Smc { scale, alpha, .. }) => [scale, alpha],
        None => [f64::NAN; 2],
    }
}
