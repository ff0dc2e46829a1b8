//! Figures 2.10-2.13: peak inter-story drift ratios and peak floor accelerations of the
//! eight-story building of Table 2.2 under El Centro Array #5, actively controlled (LQR,
//! SMC inside the alpha-OS, table2.3's runs) and passively controlled by the nonlinear
//! viscous dampers identified from them (table2.4's designs, simulated with Newmark and
//! Krylov-Newton): Fig. 2.10 noniterative vs equivalent-average designs from SMC, Fig. 2.11
//! LQR vs SMC (active and passive), Fig. 2.12 our designs vs the hybrid-genetic row of
//! Table 2.4, Fig. 2.13 SMC on the original vs the first-story-disturbed (10 % stiffness and
//! yield drift) structure. Checks are the text's claims (Section 2.6.3).

use super::common::RunFn;
use super::common::{
    average, damper_scale, noniterative, noniterative_story, DamperScale, GENETIC_ROW, SMC_ROW,
};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::shear8_control::{
    peaks, record, run_fe, Active, History, Stories, STORY_HEIGHT,
};
use serde_json::json;

/// `quick_in_tests`: the entries whose checks all pass (about 1 s each).
fn entry(id: &'static str, title: &'static str, quick_in_tests: bool, run: RunFn) -> Entry {
    Entry {
        id,
        title,
        status: Status::Exact,
        quick_in_tests,
        run,
    }
}

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![entry_10(), entry_11(), entry_12(), entry_13()]
}

/// `fig2.10`.
fn entry_10() -> Entry {
    entry(
        "fig2.10",
        "Active SMC vs passive designs from it (noniterative, equivalent-average whole and peak window)",
        false,
        |o| run(Figure::F10, o),
    )
}
/// `fig2.11`.
fn entry_11() -> Entry {
    entry(
        "fig2.11",
        "LQR vs SMC, active and passive (noniterative designs)",
        true,
        |o| run(Figure::F11, o),
    )
}
/// `fig2.12`.
fn entry_12() -> Entry {
    entry(
        "fig2.12",
        "Passive designs from LQR and SMC vs the hybrid-genetic design of Table 2.4",
        false,
        |o| run(Figure::F12, o),
    )
}
/// `fig2.13`.
fn entry_13() -> Entry {
    entry(
        "fig2.13",
        "SMC on the original vs the first-story-disturbed (10 %) structure",
        false,
        |o| run(Figure::F13, o),
    )
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Figure {
    F10,
    F11,
    F12,
    F13,
}

/// Peak drift ratio (%) and peak total acceleration (m/s^2) per story of a run.
struct Peaks {
    label: String,
    drift: Vec<f64>,
    acc: Vec<f64>,
}

impl Peaks {
    fn of(label: &str, h: &History) -> Self {
        Self {
            label: label.into(),
            drift: peaks(&h.drift)
                .iter()
                .map(|d| 100.0 * d / STORY_HEIGHT)
                .collect(),
            acc: peaks(&h.acc),
        }
    }
}

fn max(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(*x))
}

/// Largest `|a - b| / b` over the stories.
fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / y)
        .fold(0.0, f64::max)
}

/// Smallest `a / b` over the stories.
fn min_ratio(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x / y).fold(f64::MAX, f64::min)
}

fn run(fig: Figure, _opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let motion = record()?;
    let dt = motion.dt();
    let steps = (motion.duration() / dt).round() as usize;
    let nominal = Stories::nominal();
    let fe = |active, dampers: Option<&[f64]>, stories: &Stories| {
        run_fe(
            &motion,
            dt,
            steps,
            stories,
            active,
            dampers.map(|c| (c, 0.5)),
        )
    };
    let unc = Peaks::of("uncontrolled", &fe(None, None, &nominal)?);
    let lqr_h = fe(Some(Active::Lqr), None, &nominal)?;
    let smc_h = fe(Some(Active::Smc), None, &nominal)?;
    let (lqr, smc) = (
        Peaks::of("LQR (active)", &lqr_h),
        Peaks::of("SMC (active)", &smc_h),
    );
    let passive = |label: &str, c: &[f64]| -> Result<Peaks, ValidationError> {
        Ok(Peaks::of(label, &fe(None, Some(c), &nominal)?))
    };
    // the printed rows of Table 2.4 on our damper scale (table2.4's `damper_scale`)
    let printed = |row: &[f64], factor: f64| -> Vec<f64> {
        row.iter().map(|c| c * 1000.0 / factor).collect()
    };
    // a printed row simulated on that scale
    let on_scale = |label: &str, row: &[f64]| -> Result<(DamperScale, Peaks), ValidationError> {
        let scale = damper_scale(&motion)?;
        let peaks = passive(label, &printed(row, scale.factor))?;
        Ok((scale, peaks))
    };
    let mut checks = Vec::new();
    let mut diagnostics = serde_json::Map::new();
    let mut shown: Vec<Peaks> = vec![unc];
    match fig {
        Figure::F10 => {
            let non = passive("noniterative opt. (from SMC)", &noniterative(&smc_h, dt)?)?;
            let whole = passive(
                "equivalent average opt. (whole record)",
                &average(&smc_h, (0.0, motion.duration()))?,
            )?;
            let peak = passive(
                "equivalent average opt._Peak (2-8 s)",
                &average(&smc_h, (2.0, 8.0))?,
            )?;
            // (i) passive accelerations match the active ones; drifts larger than active
            checks.push(Check::at_most(
                "noniterative from SMC: max story |peak accel - active SMC| / active",
                max_rel(&non.acc, &smc.acc),
                0.25,
                "-",
            ));
            checks.push(Check::at_most(
                "noniterative from SMC: active SMC drift / passive drift, largest over stories (passive drift larger)",
                1.0 / min_ratio(&non.drift, &smc.drift),
                1.0,
                "-",
            ));
            // (ii) the whole-record average is further off the active drifts than the
            // noniterative design
            checks.push(Check::at_most(
                "noniterative max story drift misfit / whole-record average misfit",
                max_rel(&non.drift, &smc.drift) / max_rel(&whole.drift, &smc.drift),
                1.0,
                "-",
            ));
            // the same measure for the printed SMC design of Table 2.4 on our scale
            let (scale, row) = on_scale("Table 2.4 SMC row / damper scale", &SMC_ROW)?;
            diagnostics.insert(
                "printed_smc_row_over_scale".into(),
                json!({"damper_scale": scale.factor,
                    "max_rel_acc_vs_active_smc": max_rel(&row.acc, &smc.acc),
                    "drift_over_active_smc_min": min_ratio(&row.drift, &smc.drift)}),
            );
            shown.extend([smc, non, whole, peak, row]);
        }
        Figure::F11 => {
            let p_lc = passive("passive control from LC", &noniterative(&lqr_h, dt)?)?;
            let p_smc = passive("passive control from SMC", &noniterative(&smc_h, dt)?)?;
            checks.push(Check::at_most(
                "active: SMC drift / LQR drift, largest over stories",
                1.0 / min_ratio(&lqr.drift, &smc.drift),
                1.0,
                "-",
            ));
            checks.push(Check::at_most(
                "passive: largest drift ratio from SMC / from LC",
                max(&p_smc.drift) / max(&p_lc.drift),
                1.0,
                "-",
            ));
            shown.extend([lqr, smc, p_lc, p_smc]);
        }
        Figure::F12 => {
            let genetic: Vec<f64> = GENETIC_ROW.iter().map(|c| c * 1000.0).collect();
            let p_gen = passive("hybrid genetic (Table 2.4)", &genetic)?;
            let p_lc = passive("passive from LC", &noniterative(&lqr_h, dt)?)?;
            let p_smc = passive("passive from SMC", &noniterative(&smc_h, dt)?)?;
            let p_smc_story = passive(
                "passive from SMC (story-space error)",
                &noniterative_story(&smc_h, dt)?,
            )?;
            // (ii) SMC design below the LQR design and the hybrid-genetic one
            checks.push(Check::at_most(
                "largest drift ratio: passive from SMC / passive from LC",
                max(&p_smc.drift) / max(&p_lc.drift),
                1.0,
                "-",
            ));
            checks.push(Check::at_most(
                "largest drift ratio: passive from SMC / hybrid genetic (text: below 1)",
                max(&p_smc.drift) / max(&p_gen.drift),
                1.0,
                "-",
            ));
            checks.push(Check::at_most(
                "largest drift ratio: passive from SMC (story-space error) / hybrid genetic",
                max(&p_smc_story.drift) / max(&p_gen.drift),
                1.0,
                "-",
            ));
            // (i) the designs fit the genetic optimum's response
            checks.push(Check::at_most(
                "passive from SMC (story-space error): max story |peak accel - genetic| / genetic",
                max_rel(&p_smc_story.acc, &p_gen.acc),
                0.25,
                "-",
            ));
            // the hybrid-genetic row on our damper scale (Table 2.3's passive case fits
            // 20 MN(s/m)^0.5 / scale), and the printed SMC row on the same scale
            let (scale, p_gen_s) = on_scale("hybrid genetic / damper scale", &GENETIC_ROW)?;
            let p_row_s = passive(
                "Table 2.4 SMC row / damper scale",
                &printed(&SMC_ROW, scale.factor),
            )?;
            checks.push(Check::at_most(
                "largest drift ratio: passive from SMC / hybrid genetic on the damper scale",
                max(&p_smc.drift) / max(&p_gen_s.drift),
                1.0,
                "-",
            ));
            checks.push(Check::at_most(
                "passive from SMC: max story |peak accel - genetic| / genetic, on the damper scale",
                max_rel(&p_smc.acc, &p_gen_s.acc),
                0.25,
                "-",
            ));
            checks.push(Check::at_most(
                "largest drift ratio: passive from SMC (story-space error) / hybrid genetic on the damper scale",
                max(&p_smc_story.drift) / max(&p_gen_s.drift),
                1.0,
                "-",
            ));
            diagnostics.insert(
                "printed_rows_over_scale".into(),
                json!({"damper_scale": scale.factor,
                    "largest_drift_smc_row_over_genetic_row": max(&p_row_s.drift) / max(&p_gen_s.drift),
                    "largest_acc_smc_row_over_genetic_row": max(&p_row_s.acc) / max(&p_gen_s.acc)}),
            );
            shown.extend([p_gen, p_lc, p_smc, p_smc_story, p_gen_s, p_row_s]);
        }
        Figure::F13 => {
            let dist = Peaks::of(
                "SMC, disturbed (story 1: k, dy x 1.1)",
                &fe(Some(Active::Smc), None, &Stories::disturbed(0.1))?,
            );
            checks.push(Check::at_most(
                "max story |peak drift disturbed - original| / original",
                max_rel(&dist.drift, &smc.drift),
                0.1,
                "-",
            ));
            checks.push(Check::at_most(
                "max story |peak accel disturbed - original| / original",
                max_rel(&dist.acc, &smc.acc),
                0.05,
                "-",
            ));
            let genetic: Vec<f64> = GENETIC_ROW.iter().map(|c| c * 1000.0).collect();
            let p_gen = passive("hybrid genetic (Table 2.4)", &genetic)?;
            // "both peak drift ratio and peak floor acceleration of the SMC method can be
            // 20 % ~ 50 % less than those of the hybrid genetic method"
            checks.push(Check::at_most(
                "active SMC largest drift ratio / hybrid genetic",
                max(&smc.drift) / max(&p_gen.drift),
                0.8,
                "-",
            ));
            checks.push(Check::at_most(
                "active SMC largest floor acceleration / hybrid genetic",
                max(&smc.acc) / max(&p_gen.acc),
                0.8,
                "-",
            ));
            let (_, p_gen_s) = on_scale("hybrid genetic / damper scale", &GENETIC_ROW)?;
            checks.push(Check::at_most(
                "active SMC largest drift ratio / hybrid genetic on the damper scale",
                max(&smc.drift) / max(&p_gen_s.drift),
                0.8,
                "-",
            ));
            checks.push(Check::at_most(
                "active SMC largest floor acceleration / hybrid genetic on the damper scale",
                max(&smc.acc) / max(&p_gen_s.acc),
                0.8,
                "-",
            ));
            shown.extend([smc, dist, p_gen, p_gen_s]);
        }
    }
    let story = |v: &[f64]| -> Vec<(f64, f64)> {
        v.iter()
            .enumerate()
            .map(|(i, &x)| (x, (i + 1) as f64))
            .collect()
    };
    let mut plot = Plot::new(
        "Peak inter-story drift ratio per story",
        "peak inter-story drift ratio (%)",
        "story",
    );
    let mut rows = serde_json::Map::new();
    for p in &shown {
        plot = plot.line(&p.label, story(&p.drift));
        rows.insert(
            p.label.clone(),
            json!({"peak_drift_ratio_pct": p.drift, "peak_total_acc_m_s2": p.acc}),
        );
    }
    Ok(Outcome {
        inputs: json!({
            "record": seisfe::models::shear8_control::RECORD,
            "dt": dt,
            "building": "Table 2.2, Steel01 stories (dy = 0.02 m, b = 0.1), no inherent damping",
            "active": "LQR (Q = I, R = 1e-7 I) folded into the alpha-OS; SMC alpha* = 0.9, u_max = 8500 kN, delta = 1e6 at the predictor",
            "passive": "Viscous(c_d, 0.5) per story, Newmark average acceleration, Krylov-Newton",
            "damper_scale": "printed coefficients (Table 2.4) / the factor fitted to Table 2.3 columns (3), (7) (table2.4)",
        }),
        checks,
        plot: Some(plot),
        tables: json!({ "runs": rows, "diagnostics": diagnostics }),
    })
}
