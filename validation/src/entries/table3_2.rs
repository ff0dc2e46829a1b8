//! Table 3.2: the optimal passive designs identified from the LQR and SMC runs of
//! table3.1 by the energy-based equivalent stiffness and damping (Eq. 3.10-3.11), per
//! location and direction, per bearing (location totals divided by the number of bearings),
//! beside the dissertation's values (whose model has two pier bearings, south and north, and
//! a skew deck; ours are lumped per location), and the J* of the designs (Eq. 3.12).

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::bridge2::{model_json, newhall_study, Bearings, COUNT, DIRECTIONS, LOCATIONS};
use serde_json::json;

/// Table 3.2 as printed: (location, direction) -> (C_LQRY, K_LQRY, C_SMC, K_SMC), kN s/m, kN/m.
const TABLE_3_2: [(&str, &str, [f64; 4]); 8] = [
    ("South pier", "Transverse", [250.0, 3569.0, 820.0, 11760.0]),
    ("South pier", "Longitudinal", [212.0, 3107.0, 544.0, 9934.0]),
    ("North pier", "Transverse", [251.0, 3561.0, 861.0, 12401.0]),
    ("North pier", "Longitudinal", [250.0, 4113.0, 515.0, 9807.0]),
    ("East end", "Transverse", [76.0, 956.0, 176.0, 3038.0]),
    ("East end", "Longitudinal", [155.0, 2490.0, 172.0, 3337.0]),
    ("West end", "Transverse", [49.0, 582.0, 216.0, 3614.0]),
    ("West end", "Longitudinal", [119.0, 2112.0, 147.0, 2990.0]),
];

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "table3.2",
        title: "Optimal passive designs (Eq. 3.10-3.11) identified from LQR and SMC, substitute bridge under Newhall",
        status: Status::Substitute,
        quick_in_tests: false,
        run,
    }]
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (inp, s, _) = newhall_study(opts.quick)?;
    let mut rows = Vec::new();
    let mut totals = [[0.0; 2]; 2]; // [design][c, k]
                                    // per design: (ours C, printed C, ours K, printed K) per location and direction, the
                                    // printed pier values the mean of the south and north piers
    let mut bars: [Vec<[f64; 4]>; 2] = [Vec::new(), Vec::new()];
    let mut categories = Vec::new();
    for (d, name) in ["LQR", "SMC"].iter().enumerate() {
        let Bearings::Linear(k, c) = &s.designs[d].bearings else {
            return Err(ValidationError::Other("design is not linear".into()));
        };
        for (l, lname) in LOCATIONS.iter().enumerate() {
            for (dir, dname) in DIRECTIONS.iter().enumerate() {
                let n = COUNT[l] as f64;
                let (cb, kb) = (c[l][dir] / n, k[l][dir] / n);
                totals[d][0] += c[l][dir];
                totals[d][1] += k[l][dir];
                let printed: Vec<[f64; 4]> = TABLE_3_2
                    .iter()
                    .filter(|(loc, di, _)| {
                        di == dname
                            && match l {
                                0 => *loc == "West end",
                                1 => loc.ends_with("pier"),
                                _ => *loc == "East end",
                            }
                    })
                    .map(|r| r.2)
                    .collect();
                let mean = |k: usize| {
                    printed.iter().map(|p| p[k]).sum::<f64>() / printed.len().max(1) as f64
                };
                bars[d].push([cb, mean(2 * d), kb, mean(2 * d + 1)]);
                if d == 0 {
                    categories.push(format!("{lname} {}", &dname[..1]));
                }
                rows.push(json!({"design": name, "location": lname, "direction": dname,
                    "C_per_bearing_kNs_m": cb, "K_eff_per_bearing_kN_m": kb,
                    "dissertation_C_K": printed.iter().map(|p| [p[2 * d], p[2 * d + 1]]).collect::<Vec<_>>()}));
            }
        }
    }
    let cats: Vec<&str> = categories.iter().map(String::as_str).collect();
    let mut plot = Plot::figure(
        "Table 3.2: optimal passive designs per bearing (L longitudinal, T transverse), ours beside the printed (pier: mean of south and north)",
    );
    for (k, what, unit) in [
        (0, "damping C", "C (kN s/m)"),
        (2, "stiffness K", "K (kN/m)"),
    ] {
        for (d, name) in ["LQR", "SMC"].iter().enumerate() {
            let col = |j: usize| bars[d].iter().map(|r| r[j]).collect::<Vec<_>>();
            plot = plot.panel(
                Plot::bars(&format!("{what} from {name}"), unit, &cats)
                    .group("seisfe", &col(k))
                    .printed_group("Table 3.2", &col(k + 1)),
            );
        }
    }
    let mut checks = Vec::new();
    for (d, name) in ["LQR", "SMC"].iter().enumerate() {
        for (dir, dname) in DIRECTIONS.iter().enumerate() {
            checks.push(Check::at_most(
                format!("{dname}: optimal passive design from {name} lowers J* below 1"),
                s.j[2 + d][dir].unwrap_or(f64::NAN),
                1.0,
                "-",
            ));
        }
    }
    // Table 3.2: the SMC designs are stiffer and more damped than the LQRY designs
    checks.push(Check::at_most(
        "total damping: LQR design below SMC design (Table 3.2)",
        totals[0][0],
        totals[1][0],
        "kN s/m",
    ));
    checks.push(Check::at_most(
        "total effective stiffness: LQR design below SMC design (Table 3.2)",
        totals[0][1],
        totals[1][1],
        "kN/m",
    ));
    let mut inputs = model_json();
    inputs["record"] = json!({"name": "Newhall", "duration_s": inp.dt * (inp.samples - 1) as f64,
        "dominant_frequency_rad_s": inp.omega});
    Ok(Outcome {
        inputs,
        checks,
        plot: Some(plot),
        tables: json!({"designs": rows,
            "J_star_optimal_passive_lqr": s.j[2], "J_star_optimal_passive_smc": s.j[3],
            "J_star_lqr": s.j[4], "J_star_smc": s.j[5],
            "total_C_kNs_m": {"LQR": totals[0][0], "SMC": totals[1][0]},
            "total_K_kN_m": {"LQR": totals[0][1], "SMC": totals[1][1]}, "stiffness_raised": s.clamped}),
    })
}
