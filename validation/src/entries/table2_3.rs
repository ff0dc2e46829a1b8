//! Table 2.3: the 8-story inelastic shear building of Table 2.2 under El Centro Array #5,
//! uncontrolled and with nonlinear viscous dampers, against OpenSees's runs of the same model
//! (`reference/shear8_e05230`, `reference/shear8`) and the dissertation's columns.

use super::common::{PASSIVE_ACC, PASSIVE_DRIFT};
use crate::reference;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::{shear_building, StoryDampers};
use seisfe::motions::{data::data_path, read_record};
use seisfe::prelude::*;
use seisfe::solvers::eigen::DenseGeneralizedEigen;
use serde_json::json;

const MASS: f64 = 345.6;
const K: [f64; 8] = [3.4e5, 3.2e5, 2.85e5, 2.69e5, 2.43e5, 2.07e5, 1.69e5, 1.37e5];
const DY: f64 = 0.02;
const B: f64 = 0.1;
/// Table 2.3 columns (4), (5), (8), (9) as printed.
const LQR_DRIFT: [f64; 8] = [2.53, 2.03, 1.86, 1.77, 1.70, 1.65, 1.51, 1.08];
const SMC_DRIFT: [f64; 8] = [0.94, 0.95, 1.24, 0.95, 0.90, 0.83, 0.69, 0.42];
const LQR_ACC: [f64; 8] = [3.56, 3.63, 3.87, 4.11, 4.36, 3.97, 3.84, 4.80];
const SMC_ACC: [f64; 8] = [3.83, 3.93, 3.10, 3.25, 3.27, 3.25, 3.25, 3.25];
/// `alpha_i^*` of Section 2.5.3.
const SMC_ALPHA: f64 = 0.9;
/// Table 2.3 columns (2), (3), (6), (7) as printed.
const UNCONTROLLED_DRIFT: [f64; 8] = [4.77, 3.66, 3.17, 2.08, 2.41, 4.14, 3.46, 1.80];
const UNCONTROLLED_ACC: [f64; 8] = [6.39, 4.88, 4.56, 4.79, 5.64, 7.35, 5.91, 8.02];
/// Category names of the stories (floors) in the figure.
const STORIES: [&str; 8] = ["1", "2", "3", "4", "5", "6", "7", "8"];
/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "table2.3",
        title: "8-story shear building: uncontrolled, passive dampers, LQR and SMC inside the FE integration",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

/// Peaks of one time-history run.
pub(crate) struct Peaks {
    /// Peak |drift| per story (cm).
    pub drift_cm: Vec<f64>,
    /// Peak |total acceleration| per floor (m/s^2).
    pub acc: Vec<f64>,
    /// Roof displacement history (t, m).
    pub roof: Vec<(f64, f64)>,
    /// Mean iterations per step.
    pub iterations_mean: f64,
}

/// Integration scheme of a run.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Scheme {
    Newmark,
    AlphaOs(f64),
}

pub(crate) fn run_shear8(
    record_file: &str,
    dampers: Option<StoryDampers>,
    dt: f64,
    scheme: Scheme,
) -> Result<Peaks, ValidationError> {
    let record = read_record(data_path(&format!("ground_motions/{record_file}"))?)?;
    let mut d = shear_building(&[MASS; 8], &K, DY, B, dampers)?;
    d.add_pattern(uniform_excitation(1, 0, &record, 1.0)?)?;
    let integrator: Box<dyn seisfe::kernel::Integrator> = match scheme {
        Scheme::Newmark => Box::new(Newmark::average_acceleration()),
        Scheme::AlphaOs(a) => Box::new(AlphaOs::new(a)?),
    };
    // As the reference: Newton without dampers, KrylovNewton with them (plain Newton stalls
    // on the unbounded damper tangent at zero velocity).
    let algorithm: Box<dyn seisfe::kernel::Algorithm> = if dampers.is_some() {
        Box::new(KrylovNewton::default())
    } else {
        Box::new(Newton::default())
    };
    let mut analysis = Analysis::new(
        AnalysisSetup::new(
            integrator,
            algorithm,
            Box::new(NormTest::norm_disp_incr(1e-10, 50)?),
            Box::new(DenseLu::new()),
        )
        .with_fallbacks(vec![
            Box::new(KrylovNewton::new(6)),
            Box::new(NewtonLineSearch::default()),
        ])
        .with_numberer(Numberer::Plain),
    );
    let steps = (record.duration() / dt).round() as usize;
    let mut drift = vec![0.0f64; 8];
    let mut acc = vec![0.0f64; 8];
    let mut roof = Vec::with_capacity(steps);
    let mut iters = 0;
    for _ in 0..steps {
        iters += analysis.step(&mut d, dt)?.iterations;
        let mut below = 0.0;
        for s in 0..8 {
            let node = NodeTag(s as u32 + 1);
            let u = d.node_disp(node, 0)?;
            drift[s] = drift[s].max(((u - below) * 100.0).abs());
            acc[s] = acc[s].max(d.node_accel_total(node, 0)?.abs());
            below = u;
        }
        roof.push((d.time(), below));
    }
    Ok(Peaks {
        drift_cm: drift,
        acc,
        roof,
        iterations_mean: iters as f64 / steps as f64,
    })
}

fn per_story_checks(
    checks: &mut Vec<Check>,
    label: &str,
    ours: &Peaks,
    ref_drift: &[f64],
    ref_acc: &[f64],
    rel: f64,
) {
    for (s, (&value, &reference)) in ours.drift_cm.iter().zip(ref_drift).enumerate() {
        let name = format!("{label} drift story {}", s + 1);
        checks.push(Check::rel(name, value, reference, rel, "cm"));
    }
    for (s, (&value, &reference)) in ours.acc.iter().zip(ref_acc).enumerate() {
        let name = format!("{label} total accel floor {}", s + 1);
        checks.push(Check::rel(name, value, reference, rel, "m/s^2"));
    }
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let e230 = "RSN180_IMPVALL.H_H-E05230.AT2";
    let f20 = "reference/shear8_e05230/c20MN/summary.json";
    let f5 = "reference/shear8_e05230/c5MN/summary.json";
    let r20 = reference::json(f20)?;
    let r5 = reference::json(f5)?;
    let dt = reference::number(&r20, "/motion_dt", f20)?;
    let mut checks = Vec::new();
    let mut tables = serde_json::Map::new();

    // the 8 elastic periods against OpenSees's eigen (1e-6 relative)
    let mut elastic = shear_building(&[MASS; 8], &K, DY, B, None)?;
    let modes =
        EigenAnalysis::new(Box::new(DenseGeneralizedEigen::new())).solve(&mut elastic, 8)?;
    let ref_periods = reference::array(&r20, "/periods_s_opensees", f20)?;
    for (i, (t, r)) in modes.periods().iter().zip(&ref_periods).enumerate() {
        checks.push(Check::rel(
            format!("period {} vs OpenSees", i + 1),
            *t,
            *r,
            1e-6,
            "s",
        ));
    }
    tables.insert("periods_s".into(), json!(modes.periods()));

    let unc = run_shear8(e230, None, dt, Scheme::Newmark)?;
    per_story_checks(
        &mut checks,
        "uncontrolled vs OpenSees",
        &unc,
        &reference::array(&r20, "/variants/a_dt1/peak_drift_cm", f20)?,
        &reference::array(&r20, "/variants/a_dt1/peak_total_acc_m_s2", f20)?,
        0.01,
    );
    let mut plot = Plot::new(
        "Table 2.3 case: roof displacement, El Centro Array #5 (230)",
        "time (s)",
        "roof displacement (m)",
    )
    .line(
        "seisfe Newmark, uncontrolled",
        unc.roof.iter().step_by(4).copied().collect(),
    );
    tables.insert("uncontrolled_newmark".into(), json!({"drift_cm": unc.drift_cm, "total_acc": unc.acc,
        "dissertation_col2": UNCONTROLLED_DRIFT, "dissertation_col6": UNCONTROLLED_ACC, "iterations_mean": unc.iterations_mean}));

    active_columns(&mut checks, &mut tables, &unc, dt, opts.quick)?;

    if !opts.quick {
        let c5 = StoryDampers {
            c: 5000.0,
            alpha: 0.5,
        };
        let p5 = run_shear8(e230, Some(c5), dt, Scheme::Newmark)?;
        per_story_checks(
            &mut checks,
            "dampers 5 MN(s/m)^0.5 vs OpenSees",
            &p5,
            &reference::array(&r5, "/variants/b_dt1/peak_drift_cm", f5)?,
            &reference::array(&r5, "/variants/b_dt1/peak_total_acc_m_s2", f5)?,
            0.01,
        );
        tables.insert("passive_5MN".into(), json!({"drift_cm": p5.drift_cm, "total_acc": p5.acc,
            "dissertation_col3": PASSIVE_DRIFT, "dissertation_col7": PASSIVE_ACC, "iterations_mean": p5.iterations_mean}));
        plot = plot.line(
            "seisfe, dampers 5 MN(s/m)^0.5",
            p5.roof.iter().step_by(4).copied().collect(),
        );

        let c20 = StoryDampers {
            c: 20000.0,
            alpha: 0.5,
        };
        let p20 = run_shear8(e230, Some(c20), dt, Scheme::Newmark)?;
        per_story_checks(
            &mut checks,
            "dampers 20 MN(s/m)^0.5 vs OpenSees",
            &p20,
            &reference::array(&r20, "/variants/b_dt1/peak_drift_cm", f20)?,
            &reference::array(&r20, "/variants/b_dt1/peak_total_acc_m_s2", f20)?,
            0.01,
        );
        tables.insert("passive_20MN".into(), json!({"drift_cm": p20.drift_cm, "total_acc": p20.acc,
            "dissertation_col3": PASSIVE_DRIFT, "dissertation_col7": PASSIVE_ACC, "iterations_mean": p20.iterations_mean}));

        // alpha-OS: within 3 % of OpenSees's Newmark at the same dt; dt-converged (dt/10 within
        // 1 % of dt/20). At the record dt the yielding building is not dt-converged for any
        // scheme (OpenSees's own Newmark differs by up to 5 % in drift and 9 % in
        // acceleration between dt and dt/10, reference/README.md), so dt vs dt/10 is reported,
        // not checked.
        let os = run_shear8(e230, None, dt, Scheme::AlphaOs(0.0))?;
        let os10 = run_shear8(e230, None, dt / 10.0, Scheme::AlphaOs(0.0))?;
        let os20 = run_shear8(e230, None, dt / 20.0, Scheme::AlphaOs(0.0))?;
        let a10_drift = reference::array(&r20, "/variants/a_dt10/peak_drift_cm", f20)?;
        let a10_acc = reference::array(&r20, "/variants/a_dt10/peak_total_acc_m_s2", f20)?;
        per_story_checks(
            &mut checks,
            "alpha-OS vs OpenSees Newmark",
            &os,
            &reference::array(&r20, "/variants/a_dt1/peak_drift_cm", f20)?,
            &reference::array(&r20, "/variants/a_dt1/peak_total_acc_m_s2", f20)?,
            0.03,
        );
        per_story_checks(
            &mut checks,
            "alpha-OS dt/10 vs OpenSees Newmark dt/10",
            &os10,
            &a10_drift,
            &a10_acc,
            0.03,
        );
        per_story_checks(
            &mut checks,
            "alpha-OS dt/10 vs own dt/20",
            &os10,
            &os20.drift_cm,
            &os20.acc,
            0.01,
        );
        let rel_diff = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs() / y.abs())
                .fold(0.0, f64::max)
        };
        tables.insert(
            "uncontrolled_alpha_os".into(),
            json!({"drift_cm": os.drift_cm, "total_acc": os.acc,
            "dt10_drift_cm": os10.drift_cm, "dt10_total_acc": os10.acc,
            "dt_vs_dt10_max_rel_diff_drift": rel_diff(&os.drift_cm, &os10.drift_cm),
            "dt_vs_dt10_max_rel_diff_acc": rel_diff(&os.acc, &os10.acc)}),
        );
        plot = plot.line(
            "seisfe alpha-OS, uncontrolled",
            os.roof.iter().step_by(4).copied().collect(),
        );

        // the 140 component (reference/shear8)
        let f140 = "reference/shear8/summary.json";
        let r140 = reference::json(f140)?;
        let e140 = "RSN180_IMPVALL.H_H-E05140.AT2";
        let a140 = run_shear8(e140, None, dt, Scheme::Newmark)?;
        per_story_checks(
            &mut checks,
            "140 comp uncontrolled vs OpenSees",
            &a140,
            &reference::array(&r140, "/variants/a_dt1/peak_drift_cm", f140)?,
            &reference::array(&r140, "/variants/a_dt1/peak_total_acc_m_s2", f140)?,
            0.01,
        );
        let b140 = run_shear8(e140, Some(c20), dt, Scheme::Newmark)?;
        per_story_checks(
            &mut checks,
            "140 comp dampers 20 MN vs OpenSees",
            &b140,
            &reference::array(&r140, "/variants/b_dt1/peak_drift_cm", f140)?,
            &reference::array(&r140, "/variants/b_dt1/peak_total_acc_m_s2", f140)?,
            0.01,
        );
    }
    Ok(Outcome {
        inputs: json!({
            "model": "Table 2.2: 8 floors of 345.6 t, Steel01(Fy = 0.02 k, E0 = k, b = 0.1) story springs, no inherent damping",
            "stiffness_kN_per_m": K,
            "record": e230,
            "record_note": "the dissertation's 'fault normal component of El Centro Array no. 5' matches the 230 component (reference/README.md)",
            "dt": dt,
            "integrator": "Newmark(1/2, 1/4); alpha-OS(alpha = 0) where stated",
            "test": "NormDispIncr 1e-10, 50",
            "dampers": "Viscous(c, 0.5) per story; the table's passive column behaves as c = 5 MN(s/m)^0.5 (both readings shown)",
            "active": "one actuator per story (H = T_s^T), controller inside the alpha-OS (alpha = 0) of the FE model at the record dt: LQR folded into the effective mass (Eq. 2.34), SMC device form (Eq. 2.40) measured at the predictor (Section 2.5.2)",
            "lqr_weights": format!("Q = I (m, m/s), R = {:e} I (kN^-2): identity weights read literally in kN, m, s give a negligible gain (peak force < 1 kN)", seisfe::models::shear8_control::LQR_R_SCALE),
            "smc": "Q = I, alpha* = 0.9, u_max = 8500 kN, delta = 1e6",
        }),
        checks,
        plot: Some(
            Plot::figure("Table 2.3: 8-story shear building under El Centro Array #5 (230)")
                .panel(
                    Plot::bars(
                        "Uncontrolled: peak inter-story drift",
                        "peak drift (cm)",
                        &STORIES,
                    )
                    .x_label("story")
                    .group("seisfe", &unc.drift_cm)
                    .printed_group("Table 2.3 column (2)", &UNCONTROLLED_DRIFT),
                )
                .panel(
                    Plot::bars(
                        "Uncontrolled: peak total acceleration",
                        "peak total acceleration (m/s^2)",
                        &STORIES,
                    )
                    .x_label("floor")
                    .group("seisfe", &unc.acc)
                    .printed_group("Table 2.3 column (6)", &UNCONTROLLED_ACC),
                )
                .panel(plot),
        ),
        tables: serde_json::Value::Object(tables),
    })
}

/// Columns (4), (5), (8), (9): LQR (gains folded into the alpha-OS effective mass, Eq. 2.34)
/// and SMC (device form Eq. 2.40 at the predictor, Section 2.5.2) on the nonlinear FE model.
/// Without `quick`, also the SMC's sensitivity to the conventions the text leaves open.
fn active_columns(
    checks: &mut Vec<Check>,
    tables: &mut serde_json::Map<String, serde_json::Value>,
    unc: &Peaks,
    dt: f64,
    quick: bool,
) -> Result<(), ValidationError> {
    use seisfe::models::shear8_control::{peaks, record, run_fe, Active, Stories};
    let motion = record()?;
    let steps = (motion.duration() / dt).round() as usize;
    let mut out = Vec::new();
    for active in [Active::Lqr, Active::Smc] {
        let h = run_fe(&motion, dt, steps, &Stories::nominal(), Some(active), None)?;
        let drift: Vec<f64> = peaks(&h.drift).iter().map(|d| d * 100.0).collect();
        let acc = peaks(&h.acc);
        let force = peaks(&h.control);
        let label = active.label();
        for (s, (&d, &u)) in drift.iter().zip(&unc.drift_cm).enumerate() {
            let name = format!("{label} drift story {} below uncontrolled", s + 1);
            checks.push(Check::at_most(name, d, u, "cm"));
        }
        let (ref_d, ref_a) = match active {
            Active::Lqr => (LQR_DRIFT, LQR_ACC),
            Active::Smc => (SMC_DRIFT, SMC_ACC),
        };
        for (s, (&a, &u)) in acc.iter().zip(&unc.acc).enumerate() {
            let name = format!("{label} total accel floor {} below uncontrolled", s + 1);
            checks.push(Check::at_most(name, a, u, "m/s^2"));
        }
        if active == Active::Smc {
            // Eq. 2.39 unsaturated with full actuation (S = x + x', Appendix A.1) gives
            // exactly a_tot = alpha* a_g - alpha* x' - (1 - alpha*) M^-1 F_s - delta M^-1 H
            // H^T M^-1 S: where the state is small (floors 4-8) the peak total acceleration
            // is alpha* PGA, independent of the structure
            let plateau = SMC_ALPHA * motion.to_si().pga();
            for (s, &a) in acc.iter().enumerate().skip(3) {
                let name = format!("SMC total accel floor {} vs alpha* PGA", s + 1);
                checks.push(Check::rel(name, a, plateau, 0.02, "m/s^2"));
            }
            tables.insert(
                "smc_plateau".into(),
                json!({"alpha_star_pga": plateau,
                       "pga_implied_by_col9_floors_4_8": SMC_ACC[7] / SMC_ALPHA,
                       "record_pga": motion.to_si().pga()}),
            );
            // SMC does not depend on the weight scale (full actuation: S = x + x'), so the
            // dissertation's columns (5), (9) are reproduced without substitution
            for (s, (&d, &r)) in drift.iter().zip(&SMC_DRIFT).enumerate() {
                let name = format!("SMC drift story {} vs dissertation col (5)", s + 1);
                checks.push(Check::rel(name, d, r, 0.15, "cm"));
            }
            for (s, (&a, &r)) in acc.iter().zip(&SMC_ACC).enumerate() {
                let name = format!("SMC total accel floor {} vs dissertation col (9)", s + 1);
                checks.push(Check::rel(name, a, r, 0.15, "m/s^2"));
            }
        }
        tables.insert(
            format!("{}_fe", label.to_lowercase()),
            json!({"drift_cm": drift, "total_acc": acc, "peak_control_kN": force,
                   "dissertation_drift": ref_d, "dissertation_acc": ref_a}),
        );
        out.push((drift, acc));
    }
    if !quick {
        tables.insert(
            "smc_sensitivity".into(),
            smc_sensitivity(&motion, dt, steps)?,
        );
    }
    let (lqr, smc) = (&out[0], &out[1]);
    for (s, (&m, &l)) in smc.0.iter().zip(&lqr.0).enumerate() {
        let name = format!("SMC drift story {} below LQR", s + 1);
        checks.push(Check::at_most(name, m, l, "cm"));
    }
    Ok(())
}

/// Peak floor accelerations, drifts and control forces of the SMC on the FE model under each
/// reading of the conventions Section 2.5.3 leaves open (the baseline is the one of
/// columns (5), (9) above).
fn smc_sensitivity(
    motion: &seisfe::motions::GroundMotion,
    dt: f64,
    steps: usize,
) -> Result<serde_json::Value, ValidationError> {
    use seisfe::models::shear8_control::{
        accel_with_lagged_control, peaks, run_fe_with, smc, state_space, NormSaturated, Stories,
    };
    use seisfe_control::{ControlForm, Controller};
    let (_, ss) = state_space()?;
    let base = || smc(&ss, SMC_ALPHA, 1e6, 8500.0, true);
    // the record scaled to the PGA that column (9)'s plateau implies (a diagnostic, not
    // a substitute: the table keeps the record as stored)
    let implied = motion.scaled(SMC_ACC[7] / SMC_ALPHA / motion.to_si().pga())?;
    // (name, controller, time step, record, alpha of the alpha-OS)
    type Variant<'a> = (
        &'a str,
        Box<dyn Controller>,
        f64,
        &'a seisfe::motions::GroundMotion,
        f64,
    );
    let variants: Vec<Variant<'_>> = vec![
        (
            "baseline: device form, per-actuator u_max, delta 1e6 kN t/m",
            Box::new(base()?),
            dt,
            motion,
            0.0,
        ),
        (
            "baseline at dt/10",
            Box::new(base()?),
            dt / 10.0,
            motion,
            0.0,
        ),
        (
            "baseline, alpha-OS alpha = -0.05",
            Box::new(base()?),
            dt,
            motion,
            -0.05,
        ),
        (
            "baseline, alpha-OS alpha = -1/3",
            Box::new(base()?),
            dt,
            motion,
            -1.0 / 3.0,
        ),
        (
            "delta 1e3 (1e6 with mass in kg)",
            Box::new(smc(&ss, SMC_ALPHA, 1e3, 8500.0, true)?),
            dt,
            motion,
            0.0,
        ),
        (
            "delta 0",
            Box::new(smc(&ss, SMC_ALPHA, 0.0, 8500.0, true)?),
            dt,
            motion,
            0.0,
        ),
        (
            "delta 1e7",
            Box::new(smc(&ss, SMC_ALPHA, 1e7, 8500.0, true)?),
            dt,
            motion,
            0.0,
        ),
        (
            "alpha* 1.0",
            Box::new(smc(&ss, 1.0, 1e6, 8500.0, true)?),
            dt,
            motion,
            0.0,
        ),
        (
            "alpha* 0.8",
            Box::new(smc(&ss, 0.8, 1e6, 8500.0, true)?),
            dt,
            motion,
            0.0,
        ),
        (
            "no saturation",
            Box::new(smc(&ss, SMC_ALPHA, 1e6, f64::INFINITY, true)?),
            dt,
            motion,
            0.0,
        ),
        (
            "u_max 8500 kN on the vector norm",
            Box::new(NormSaturated {
                inner: smc(&ss, SMC_ALPHA, 1e6, f64::INFINITY, true)?,
                u_max: 8500.0,
            }),
            dt,
            motion,
            0.0,
        ),
        (
            "elastic form Eq. 2.35 (no measured restoring force)",
            Box::new(smc(&ss, SMC_ALPHA, 1e6, 8500.0, false)?),
            dt,
            motion,
            0.0,
        ),
        (
            "baseline, record scaled to PGA 3.61 m/s^2 (col. 9 plateau / alpha*)",
            Box::new(base()?),
            dt,
            &implied,
            0.0,
        ),
    ];
    let none = vec![None; 8];
    let mut rows = serde_json::Map::new();
    for (name, ctl, step, motion, alpha_os) in variants {
        let n = (steps as f64 * dt / step).round() as usize;
        let active = Some((ctl, ControlForm::Predictor, alpha_os));
        let h = run_fe_with(motion, step, n, &Stories::nominal(), active, &none)?;
        let drift: Vec<f64> = peaks(&h.drift).iter().map(|d| d * 100.0).collect();
        let mut row = json!({"drift_cm": drift, "total_acc": peaks(&h.acc), "peak_control_kN": peaks(&h.control)});
        if step == dt {
            row["total_acc_recorded_with_U_n"] = json!(peaks(&accel_with_lagged_control(&h, &ss)));
        }
        rows.insert(name.into(), row);
    }
    Ok(serde_json::Value::Object(rows))
}
