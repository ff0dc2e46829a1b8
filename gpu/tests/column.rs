//! The deformable column-foundation ensemble (Section 4.2.2, full-contact impact): Cpu and
//! Wgpu give the same numbers in f64; both match the rocking crate's event-driven
//! Dormand-Prince solver `rock_flexible` (an independent integration of Eq. 4.15-4.25);
//! full contact is the damped SDOF of Eq. 4.17 in closed form.

mod common;

use common::columns::{column_cases, column_ensemble, options, T_END};
use seisfe_gpu::{
    ColumnEnsemble, ColumnResult, ColumnSpec, Control, Cpu, EnsembleBackend, EnsembleError,
    EnsembleOptions, MotionSet, Precision,
};
use seisfe_motions::pulses::TypeA;
use seisfe_rocking::flexible::{rock_flexible, FlexibleColumn, ImpactMechanism};
use seisfe_rocking::RockingOptions;

/// Largest relative difference of the peak rotations and drifts, and the number of
/// differing overturn flags.
fn compare(a: &ColumnResult, b: &ColumnResult) -> (f64, f64, usize) {
    let rel = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .map(|(p, q)| (p - q).abs() / p.max(1e-300))
            .fold(0.0, f64::max)
    };
    let flags = (0..a.len())
        .filter(|&i| a.overturned[i] != b.overturned[i])
        .count();
    (
        rel(&a.peak_theta, &b.peak_theta),
        rel(&a.peak_drift, &b.peak_drift),
        flags,
    )
}

#[test]
fn cpu_and_wgpu_agree_to_rounding_in_f64() {
    let Some(gpu) = common::device() else { return };
    assert_eq!(gpu.precision(), Precision::F64, "{}", gpu.describe());
    // every other system with the check-uplift mechanism
    let (mut specs, motions) = column_cases(400, 21);
    for s in specs.iter_mut().skip(1).step_by(2) {
        s.mechanism = ImpactMechanism::CheckUplift;
    }
    let e = ColumnEnsemble::new(&specs, motions, options()).unwrap();
    let c = e.run(&Cpu::new()).unwrap();
    let g = e.run(gpu).unwrap();
    let (th, u, flags) = compare(&c, &g);
    let rocked = c.peak_theta.iter().filter(|&&p| p > 0.0).count();
    let overturned = c.overturned.iter().filter(|&&o| o).count();
    let impacts: u32 = c.impacts.iter().sum();
    eprintln!(
        "{} vs {}: peak theta rel. diff {th:e}, peak drift {u:e}; {rocked} of {} rocked, \
         {overturned} overturned, {impacts} impacts",
        g.backend,
        c.backend,
        e.len()
    );
    assert!(th < 1e-9 && u < 1e-9, "{th:e} {u:e}");
    assert_eq!(flags, 0);
    // the impact counts agree but in chattering (Zeno) sequences, where rounding decides
    // how many impacts fit before the per-step event limit
    let chattering = (0..e.len())
        .filter(|&i| c.impacts[i] != g.impacts[i])
        .count();
    for i in 0..e.len() {
        assert!(c.impacts[i] == g.impacts[i] || c.impacts[i].min(g.impacts[i]) > 50);
    }
    assert!(chattering <= 2, "{chattering}");
    assert!(rocked > 300, "{rocked}");
    for i in 0..e.len() {
        assert!((c.peak_theta_time[i] - g.peak_theta_time[i]).abs() < 1e-9);
        if c.overturned[i] {
            assert!((c.overturn_time[i] - g.overturn_time[i]).abs() < 1e-9);
        }
    }
}

/// Peak |θ|, peak |u| and overturning of the event-driven solver (rtol 1e-10, output
/// every 0.05 ms: the column vibrates at up to 30 rad/s after an impact) under the motion the ensemble saw.
fn reference(
    col: &FlexibleColumn,
    mechanism: ImpactMechanism,
    motions: &MotionSet,
    m: usize,
) -> (f64, f64, Option<f64>) {
    let gm = motions.ground_motion(m).unwrap();
    let mut opts = RockingOptions::new(T_END).with_record_breakpoints(&gm);
    opts.output_dt = 5e-5;
    let r = rock_flexible(col, mechanism, &gm, &opts).unwrap();
    let peak = |k: usize| r.y.iter().map(|y| y[k].abs()).fold(0.0, f64::max);
    (peak(0), peak(2), r.overturned)
}

/// Runs `n` random columns with `mechanism` on both backends against the event-driven
/// solver: worst relative peak errors of θ and u over survivors, and of the overturning
/// instants, per backend.
fn against_reference(n: usize, seed: u64, mechanism: ImpactMechanism) -> Vec<(f64, f64, f64)> {
    let (mut specs, motions) = column_cases(n, seed);
    for s in &mut specs {
        s.mechanism = mechanism;
    }
    let e = ColumnEnsemble::new(&specs, motions.clone(), options()).unwrap();
    let mut results = vec![e.run(&Cpu::new()).unwrap()];
    if let Some(gpu) = common::device() {
        results.push(e.run(gpu).unwrap());
    }
    let refs: Vec<_> = specs
        .iter()
        .map(|s| reference(&s.column, mechanism, &motions, s.motion))
        .collect();
    let mut worst = Vec::new();
    for r in &results {
        let (mut th, mut u, mut t_ov) = (0.0f64, 0.0f64, 0.0f64);
        let mut overturned = 0;
        for (i, (p_th, p_u, ov)) in refs.iter().enumerate() {
            assert_eq!(ov.is_some(), r.overturned[i], "system {i}: overturn flag");
            if let Some(t) = ov {
                overturned += 1;
                t_ov = t_ov.max((t - r.overturn_time[i]).abs());
                continue;
            }
            th = th.max((p_th - r.peak_theta[i]).abs() / p_th.max(1e-300));
            u = u.max((p_u - r.peak_drift[i]).abs() / p_u);
        }
        eprintln!(
            "{mechanism:?}, {}: vs event-driven solver, peak theta {th:e}, peak drift {u:e} \
             relative over {} survivors; overturning instants of {overturned} to {t_ov:e} s",
            r.backend,
            n - overturned
        );
        assert!(n - overturned > n / 2, "{overturned}");
        worst.push((th, u, t_ov));
    }
    worst
}

#[test]
fn both_backends_match_the_event_driven_solver_under_pulses() {
    for (th, u, t_ov) in against_reference(240, 5, ImpactMechanism::FullContact) {
        assert!(th < 1e-4 && u < 1e-3, "{th:e} {u:e}");
        assert!(t_ov < 1e-4, "{t_ov:e}");
    }
}

/// Under these pulses the column never satisfies Eq. 4.19 on the new pivot at an impact
/// (the rocking crate's solver continues rocking after none of its impacts either), so
/// this checks the check-uplift law's full-contact branch; the new-pivot branch (Eq. 4.26)
/// is exercised from released states in [`check_uplift_rocks_on_after_impacts_on_both_backends`].
#[test]
fn check_uplift_mechanism_matches_the_event_driven_solver() {
    for (th, u, t_ov) in against_reference(120, 17, ImpactMechanism::CheckUplift) {
        assert!(th < 1e-4 && u < 1e-3, "{th:e} {u:e}");
        assert!(t_ov < 1e-4, "{t_ov:e}");
    }
}

#[test]
fn full_contact_is_the_damped_oscillator_of_eq_4_17() {
    // no ground motion, a released column drift below the uplift margin: Eq. 4.17 is
    // u'' + 2 ξ w_n u' + w_n² u = 0, u = e^{-ξ w_n t} (u0 cos w_d t + ξ w_n u0 / w_d sin w_d t);
    // the error of RK4 falls 16-fold per halving of the step
    let (wn, xi, u0) = (12.0, 0.05, 0.01);
    let col = FlexibleColumn::new(10.0, 2.0, 0.8, 4.0, 1.0, wn, xi).unwrap();
    let mut motions = MotionSet::new(0.005).unwrap();
    motions
        .add_pulse(&TypeA::new(0.0, 1.0).unwrap(), 1.0, 2.0)
        .unwrap();
    let spec = ColumnSpec::new(col, 0).with_initial([0.0, 0.0, u0, 0.0]);
    let t = 2.0;
    let wd = wn * (1.0 - xi * xi).sqrt();
    let decay = (-xi * wn * t).exp();
    let (s, c) = (wd * t).sin_cos();
    let u = decay * (u0 * c + xi * wn * u0 / wd * s);
    let gpu = common::device();
    let mut errors = Vec::new();
    for substeps in [1, 2, 4] {
        let options = EnsembleOptions {
            substeps,
            ..Default::default()
        };
        let e = ColumnEnsemble::new(&[spec], motions.clone(), options).unwrap();
        assert_eq!(e.n_steps(), 400);
        let r = e.run(&Cpu::new()).unwrap();
        let y = r.final_state[0];
        assert!(r.final_in_contact[0] && r.impacts[0] == 0 && y[0] == 0.0);
        assert_eq!(r.peak_drift[0], u0);
        if let Some(g) = gpu {
            assert!((e.run(g).unwrap().final_state[0][2] - y[2]).abs() < 1e-15);
        }
        errors.push((y[2] - u).abs() / u0);
    }
    eprintln!("free vibration: error of u(2 s) / u0 at 1, 2, 4 substeps: {errors:?}");
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((3.7..4.3).contains(&order), "{order}");
    }
    assert!(errors[2] < 1e-8, "{:e}", errors[2]);
}

#[test]
fn bad_input_is_a_typed_error_before_any_run() {
    let (specs, motions) = column_cases(4, 1);
    let new = |s: &[ColumnSpec]| ColumnEnsemble::new(s, motions.clone(), options());
    assert!(matches!(new(&[]), Err(EnsembleError::NoSystems)));
    let mut bad = specs.clone();
    bad[2].column.wn = f64::NAN;
    assert!(matches!(
        new(&bad),
        Err(EnsembleError::BadParameter {
            system: 2,
            name: "wn",
            ..
        })
    ));
    let mut bad = specs.clone();
    bad[1].motion = motions.len();
    assert!(matches!(
        new(&bad),
        Err(EnsembleError::MotionIndex { system: 1, .. })
    ));
    let mut bad = specs.clone();
    bad[3].initial[0] = 1.0; // beyond the critical angle atan(b/H)
    assert!(matches!(
        new(&bad),
        Err(EnsembleError::BadParameter {
            system: 3,
            name: "theta0",
            ..
        })
    ));
    let mut bad = specs.clone();
    bad[0].scale = f64::INFINITY;
    assert!(new(&bad).is_err());
}

#[test]
fn progress_and_cancellation_on_both_backends() {
    let e = column_ensemble(64, 9);
    let control = Control::new();
    let r = e.run(&Cpu::new().with_control(control.clone())).unwrap();
    assert_eq!((r.len(), control.progress()), (64, (64, 64)));
    // cancelled while running: a typed error, and it stopped early
    let big = column_ensemble(4000, 9);
    let control = Control::new();
    let watcher = {
        let c = control.clone();
        std::thread::spawn(move || {
            while c.progress().0 == 0 {
                std::thread::yield_now();
            }
            c.cancel();
        })
    };
    let r = big.run(&Cpu::with_threads(1).with_control(control.clone()));
    watcher.join().unwrap();
    assert!(matches!(r, Err(EnsembleError::Cancelled)), "{r:?}");
    let (done, total) = control.progress();
    eprintln!("cpu: cancelled after {done} of {total} systems");
    assert!(done < total / 2, "{done} of {total}");
    if let Some(adapter) = seisfe_gpu::Wgpu::adapters().into_iter().next() {
        let gpu = seisfe_gpu::Wgpu::from_adapter(&adapter, Default::default()).unwrap();
        let control = Control::new();
        let gpu = gpu.with_control(control.clone());
        e.run(&gpu).unwrap();
        assert_eq!(control.progress(), (64, 64));
        control.cancel();
        assert!(matches!(e.run(&gpu), Err(EnsembleError::Cancelled)));
        // cancelled while running: 5 motion steps per dispatch, stopped after the first
        let control = Control::new();
        let gpu = seisfe_gpu::Wgpu::from_adapter(&adapter, Default::default())
            .unwrap()
            .with_dispatch_work(64 * 4 * 5)
            .with_control(control.clone());
        let watcher = {
            let c = control.clone();
            std::thread::spawn(move || {
                while c.progress().0 == 0 {
                    std::thread::yield_now();
                }
                c.cancel();
            })
        };
        let r = e.run(&gpu);
        watcher.join().unwrap();
        assert!(matches!(r, Err(EnsembleError::Cancelled)), "{r:?}");
        let (done, total) = control.progress();
        eprintln!("wgpu: cancelled after {done} of {total} system-equivalents");
        assert!(done < total / 2, "{done} of {total}");
    }
}

#[test]
fn f32_device_tracks_f64_to_single_precision() {
    let Some(gpu) = common::f32_device() else {
        return;
    };
    let e = column_ensemble(200, 13);
    let c = e.run(&Cpu::new()).unwrap();
    let g = e.run(&gpu).unwrap();
    assert_eq!(g.precision, Precision::F32);
    let (survivors, worst, flags) = common::single_precision_gap(
        (&c.peak_theta, &g.peak_theta),
        (&c.overturned, &g.overturned),
        |i| c.peak_over_alpha(i) < 0.9,
    );
    eprintln!(
        "columns, f32 vs f64: peak theta rel. diff {worst:e} over {} clear survivors, {flags} \
         overturn flags differ",
        survivors.len()
    );
    assert!(survivors.len() > e.len() / 2);
    assert!(worst < 1e-3, "{worst:e}");
    assert!(flags <= e.len() / 50, "{flags}");
}

#[test]
fn csv_and_json_read_back_exactly() {
    let e = column_ensemble(6, 4);
    let r = e.run(&Cpu::new()).unwrap();
    let mut out = Vec::new();
    r.write_csv(&mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 6);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), 15);
        assert_eq!(row[1].parse::<f64>().unwrap(), r.peak_theta[i]);
        assert_eq!(row[4].parse::<f64>().unwrap(), r.peak_drift[i]);
        assert_eq!(row[7].parse::<bool>().unwrap(), r.overturned[i]);
        assert_eq!(row[9].parse::<u32>().unwrap(), r.impacts[i]);
        assert_eq!(row[12].parse::<f64>().unwrap(), r.final_state[i][2]);
    }
    let mut json = Vec::new();
    r.write_json(&mut json).unwrap();
    let v: serde_json::Value = serde_json::from_slice(&json).unwrap();
    for i in 0..6 {
        assert_eq!(v["peak_theta"][i].as_f64().unwrap(), r.peak_theta[i]);
        assert_eq!(
            v["final_state"][i][3].as_f64().unwrap(),
            r.final_state[i][3]
        );
    }
}

#[test]
fn check_uplift_rocks_on_after_impacts_on_both_backends() {
    // released rocking on side +1 just before an impact, the deck displaced and moving
    // towards the other side: Eq. 4.19 holds on the new pivot at the impact,
    // (2 ξ w_n u' + w_n² u) H < -g (b (m + m_b)/m + u)
    let mut motions = MotionSet::new(0.005).unwrap();
    motions
        .add_pulse(&TypeA::new(0.0, 1.0).unwrap(), 1.0, 3.0)
        .unwrap();
    let specs: Vec<ColumnSpec> = (0..32)
        .map(|i| {
            let x = i as f64 / 32.0;
            let col = FlexibleColumn::new(10.0, 3.0, 1.0, 4.0, 0.5, 6.0 + 6.0 * x, 0.02).unwrap();
            let alpha = col.alpha();
            // just before an impact: θ small and closing, the deck displaced the other way
            ColumnSpec::new(col, 0).with_initial([0.01 * alpha, -0.05, -0.05 - 0.05 * x, -0.4])
        })
        .collect();
    let run = |mechanism, backend: &dyn seisfe_gpu::ColumnBackend| {
        let specs: Vec<ColumnSpec> = specs.iter().map(|s| s.with_mechanism(mechanism)).collect();
        ColumnEnsemble::new(&specs, motions.clone(), EnsembleOptions::default())
            .unwrap()
            .run(backend)
            .unwrap()
    };
    let full = run(ImpactMechanism::FullContact, &Cpu::new());
    let check = run(ImpactMechanism::CheckUplift, &Cpu::new());
    // the new-pivot branch fires and changes the response of some of them (7 of 32)
    let changed = (0..specs.len())
        .filter(|&i| (full.peak_drift[i] - check.peak_drift[i]).abs() > 1e-6 * full.peak_drift[i])
        .count();
    eprintln!(
        "check uplift: {changed} of {} responses differ from full contact",
        specs.len()
    );
    assert!(changed >= 4, "{changed}");
    if let Some(gpu) = common::device() {
        let g = run(ImpactMechanism::CheckUplift, gpu);
        let (th, u, flags) = compare(&check, &g);
        eprintln!(
            "check uplift, {} vs cpu: peak theta {th:e}, drift {u:e}",
            g.backend
        );
        assert!(th < 1e-9 && u < 1e-9 && flags == 0, "{th:e} {u:e} {flags}");
        assert_eq!(check.impacts, g.impacts);
    }
}
