//! Control inside the alpha-OS integration of a finite-element model (Section 2.5): the
//! folded form against an independent dense implementation of Eq. 2.34 and against the
//! exact discretisation of the closed loop; the predictor form (Section 2.5.2) converging
//! to the exact closed loop; typed errors.

use faer::Mat;
use seisfe_control::{
    simulate, ControlError, ControlForm, ControlledAlphaOs, Controller, LqrController, LqrDesign,
    ShearBuilding, SlidingSurface, SmcController, SmcParameters, StateSpace,
};
use seisfe_elements::{Orientation, ZeroLength};
use seisfe_kernel::{
    Analysis, AnalysisError, AnalysisSetup, Domain, EleTag, FnSeries, LoadPattern, NodeTag,
    Numberer, TimeSeries,
};
use seisfe_materials::Elastic;
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{Newton, NormTest};

/// A smooth ground acceleration (m/s^2), zero at t = 0.
fn ground(t: f64) -> f64 {
    3.0 * (5.0 * t).sin() * (-0.2 * t).exp() + 1.5 * (13.0 * t).sin()
}

fn series() -> Box<dyn TimeSeries> {
    Box::new(FnSeries::new("test ground", ground))
}

/// The Table 2.2 building as an elastic FE model (ndm 1): node 0 fixed, floors 1..8.
fn fe_building(bld: &ShearBuilding) -> Domain {
    let mut d = Domain::new(1, 1).unwrap();
    d.add_node(NodeTag(0), &[0.0]).unwrap();
    d.fix(NodeTag(0), &[true]).unwrap();
    for (i, &m) in bld.masses.iter().enumerate() {
        d.add_node(NodeTag(i as u32 + 1), &[0.0]).unwrap();
        d.set_mass(NodeTag(i as u32 + 1), &[m]).unwrap();
    }
    for (i, &k) in bld.stiffnesses.iter().enumerate() {
        let tag = EleTag(i as u32 + 1);
        let (nodes, coords) = d
            .element_nodes(tag, &[NodeTag(i as u32), NodeTag(i as u32 + 1)])
            .unwrap();
        let e = ZeroLength::new(
            &nodes,
            &coords,
            1,
            1,
            vec![Box::new(Elastic::new(k).unwrap())],
            &[1],
            Orientation::default(),
        )
        .unwrap();
        d.add_element(tag, Box::new(e)).unwrap();
    }
    d.add_pattern(LoadPattern::UniformExcitation {
        tag: 1,
        dir: 0,
        accel: series(),
    })
    .unwrap();
    d
}

fn state_space(bld: &ShearBuilding) -> StateSpace {
    let n = bld.n();
    StateSpace::new(
        bld.mass().as_ref(),
        Mat::<f64>::zeros(n, n).as_ref(),
        bld.stiffness().as_ref(),
        bld.drift_matrix().transpose().as_ref(),
        Mat::from_fn(n, 1, |_, _| 1.0).as_ref(),
    )
    .unwrap()
}

fn dofs(n: usize) -> Vec<(NodeTag, usize)> {
    (1..=n).map(|i| (NodeTag(i as u32), 0)).collect()
}

fn lqr(ss: &StateSpace) -> LqrController {
    let q = Mat::<f64>::identity(ss.n_states(), ss.n_states());
    let r = Mat::<f64>::identity(ss.n_controls(), ss.n_controls());
    LqrController::new(ss, &LqrDesign::new(ss, q.as_ref(), r.as_ref()).unwrap()).unwrap()
}

/// Runs the FE model with the controlled alpha-OS; floor displacements and control forces
/// after every step.
fn run_fe(
    bld: &ShearBuilding,
    ss: &StateSpace,
    controller: Box<dyn Controller>,
    form: ControlForm,
    alpha: f64,
    dt: f64,
    steps: usize,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut d = fe_building(bld);
    let n = bld.n();
    let integ =
        ControlledAlphaOs::new(alpha, controller, form, &dofs(n), ss, Some(series())).unwrap();
    let probe = integ.probe();
    let mut an = Analysis::new(
        AnalysisSetup::new(
            Box::new(integ),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-10, 10).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain),
    );
    let (mut x, mut u) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        an.step(&mut d, dt).unwrap();
        x.push(
            (1..=n)
                .map(|i| d.node_disp(NodeTag(i as u32), 0).unwrap())
                .collect(),
        );
        u.push(probe.last().1);
    }
    (x, u)
}

/// Eq. 2.34 written out on dense matrices (independent of the kernel and of the
/// Woodbury update): alpha-OS of the closed loop `K_bar = -H G_x`, `C_bar = C - H G_x'`.
fn dense_eq_2_34(
    ss: &StateSpace,
    c: &LqrController,
    alpha: f64,
    dt: f64,
    steps: usize,
) -> Vec<Vec<f64>> {
    let n = ss.n_dof();
    let (gx, gv) = c.linear_gains().unwrap();
    let h = ss.location();
    let kbar = -(h * gx);
    let cbar = ss.damping() - h * gv;
    let ki = ss.stiffness();
    let m = ss.mass();
    let beta = (1.0 - alpha) * (1.0 - alpha) / 4.0;
    let gamma = (1.0 - 2.0 * alpha) / 2.0;
    let mhat = m
        + faer::Scale(gamma * dt * (1.0 + alpha)) * &cbar
        + faer::Scale(beta * dt * dt * (1.0 + alpha)) * (&kbar + ki);
    let lu = mhat.partial_piv_lu();
    let f = |t: f64| Mat::from_fn(n, 1, |i, _| -m[(i, i)] * ground(t));
    let (mut d, mut v, mut a) = (
        Mat::<f64>::zeros(n, 1),
        Mat::<f64>::zeros(n, 1),
        Mat::<f64>::zeros(n, 1),
    );
    // predictor of the "previous" step at t_0 is the initial state itself
    let (mut dp_prev, mut vp_prev) = (d.clone(), v.clone());
    let mut out = Vec::new();
    for k in 0..steps {
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        let dp = &d + faer::Scale(dt) * &v + faer::Scale(dt * dt / 2.0 * (1.0 - 2.0 * beta)) * &a;
        let vp = &v + faer::Scale(dt * (1.0 - gamma)) * &a;
        let rn = ki * &dp_prev;
        let r1 = ki * &dp;
        let fhat = faer::Scale(1.0 + alpha) * f(t1) - faer::Scale(alpha) * f(t0)
            + faer::Scale(alpha) * (rn + &kbar * &dp_prev)
            - faer::Scale(1.0 + alpha) * (r1 + &kbar * &dp)
            + faer::Scale(alpha) * (&cbar * &vp_prev)
            - faer::Scale(1.0 + alpha) * (&cbar * &vp)
            + faer::Scale(alpha)
                * ((faer::Scale(gamma * dt) * &cbar + faer::Scale(beta * dt * dt) * (&kbar + ki))
                    * &a);
        a = faer::linalg::solvers::Solve::solve(&lu, &fhat);
        d = &dp + faer::Scale(beta * dt * dt) * &a;
        v = &vp + faer::Scale(gamma * dt) * &a;
        dp_prev = dp;
        vp_prev = vp;
        out.push((0..n).map(|i| d[(i, 0)]).collect());
    }
    out
}

fn max_abs_diff(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max)
}

fn peak(a: &[Vec<f64>]) -> f64 {
    a.iter().flatten().fold(0.0, |m, x| m.max(x.abs()))
}

/// Max displacement error / peak of FE runs at the steps `dts` against the exact closed loop
/// (the same controller in `simulate` at the step `fine`), over `t_end`.
fn closed_loop_errors<C: Controller + Clone + 'static>(
    bld: &ShearBuilding,
    ss: &StateSpace,
    controller: &C,
    form: ControlForm,
    t_end: f64,
    fine: f64,
    dts: [f64; 2],
) -> Vec<f64> {
    let gsamp: Vec<f64> = (0..=(t_end / fine) as usize)
        .map(|k| ground(k as f64 * fine))
        .collect();
    let mut exact_controller = controller.clone();
    let exact = simulate(ss, Some(&mut exact_controller), &gsamp, fine).unwrap();
    dts.iter()
        .map(|&dt| {
            let steps = (t_end / dt).round() as usize;
            let (x, _) = run_fe(bld, ss, Box::new(controller.clone()), form, 0.0, dt, steps);
            let stride = (dt / fine).round() as usize;
            let sampled: Vec<Vec<f64>> = (1..=steps)
                .map(|k| exact.displacement[k * stride].clone())
                .collect();
            max_abs_diff(&x, &sampled) / peak(&sampled)
        })
        .collect()
}

#[test]
fn folded_form_equals_dense_eq_2_34() {
    let bld = ShearBuilding::table_2_2();
    let ss = state_space(&bld);
    let (alpha, dt, steps) = (-0.1, 0.01, 600);
    let c = lqr(&ss);
    let (x, _) = run_fe(
        &bld,
        &ss,
        Box::new(c.clone()),
        ControlForm::Folded,
        alpha,
        dt,
        steps,
    );
    let reference = dense_eq_2_34(&ss, &c, alpha, dt, steps);
    let err = max_abs_diff(&x, &reference) / peak(&reference);
    assert!(err < 1e-10, "folded vs dense Eq. 2.34: {err:e}");
}

#[test]
fn folded_form_converges_to_exact_closed_loop_at_second_order() {
    let bld = ShearBuilding::table_2_2();
    let ss = state_space(&bld);
    let c = lqr(&ss);
    // exact closed loop: the LQR law evaluated continuously = simulate with a tiny step
    let errs = closed_loop_errors(&bld, &ss, &c, ControlForm::Folded, 4.0, 2e-4, [0.02, 0.01]);
    eprintln!("folded errors {errs:?}");
    assert!(errs[1] < 1e-2, "dt = 0.01: relative error {:e}", errs[1]);
    let order = (errs[0] / errs[1]).log2();
    assert!(
        (1.7..2.3).contains(&order),
        "observed order {order} ({errs:?})"
    );
}

#[test]
fn predictor_form_smc_converges_to_the_sampled_closed_loop() {
    // SMC (Eq. 2.39) measured at the predictor state: as dt -> 0 the FE run approaches the
    // exact linear closed loop (the ZOH simulation at a tiny step); first-order agreement
    let bld = ShearBuilding::table_2_2();
    let ss = state_space(&bld);
    let q = Mat::<f64>::identity(16, 16);
    let surface = SlidingSurface::new(ss.a(), ss.b(), q.as_ref()).unwrap();
    let smc =
        SmcController::new(&ss, &surface, SmcParameters::uniform(8, 0.9, 1e6, 8500.0)).unwrap();
    let errs = closed_loop_errors(
        &bld,
        &ss,
        &smc,
        ControlForm::Predictor,
        3.0,
        1e-4,
        [0.004, 0.002],
    );
    eprintln!("predictor errors {errs:?}");
    assert!(errs[1] < 5e-3, "dt = 0.002: relative error {:e}", errs[1]);
    let order = (errs[0] / errs[1]).log2();
    assert!(
        (0.8..1.2).contains(&order),
        "observed order {order} ({errs:?})"
    );
}

#[test]
fn folded_form_needs_a_linear_controller_and_free_dofs() {
    let bld = ShearBuilding::table_2_2();
    let ss = state_space(&bld);
    let q = Mat::<f64>::identity(16, 16);
    let surface = SlidingSurface::new(ss.a(), ss.b(), q.as_ref()).unwrap();
    let smc =
        SmcController::new(&ss, &surface, SmcParameters::uniform(8, 0.9, 1e6, 8500.0)).unwrap();
    let err = ControlledAlphaOs::new(0.0, Box::new(smc), ControlForm::Folded, &dofs(8), &ss, None)
        .unwrap_err();
    assert!(
        matches!(
            err,
            ControlError::NotLinear {
                controller: "SMC controller",
                ..
            }
        ),
        "{err}"
    );
    // 7 DOFs listed for an 8-DOF controller
    let err = ControlledAlphaOs::new(
        0.0,
        Box::new(lqr(&ss)),
        ControlForm::Folded,
        &dofs(7),
        &ss,
        None,
    )
    .unwrap_err();
    assert!(
        matches!(
            err,
            ControlError::MeasurementLength {
                expected: 8,
                found: 7,
                ..
            }
        ),
        "{err}"
    );
    // a controlled DOF that is fixed in the model: typed error on the first step
    let mut wrong = dofs(8);
    wrong[0] = (NodeTag(0), 0);
    let integ = ControlledAlphaOs::new(
        0.0,
        Box::new(lqr(&ss)),
        ControlForm::Folded,
        &wrong,
        &ss,
        None,
    )
    .unwrap();
    let mut d = fe_building(&bld);
    let mut an = Analysis::new(
        AnalysisSetup::new(
            Box::new(integ),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-10, 10).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain),
    );
    let err = an.step(&mut d, 0.01).unwrap_err();
    assert!(
        matches!(err, AnalysisError::InvalidParameter { ref object, .. } if object.contains("node 0")),
        "{err}"
    );
}

/// A checkpoint of the controlled alpha-OS (LQR, folded form): a new model and analysis
/// restored from the state after 40 steps go on bit for bit as the run that never stopped.
#[test]
fn restored_controlled_analysis_continues_bit_for_bit() {
    let bld = ShearBuilding::table_2_2();
    let ss = state_space(&bld);
    let n = bld.n();
    let analysis = || {
        let integ = ControlledAlphaOs::new(
            -0.1,
            Box::new(lqr(&ss)),
            ControlForm::Folded,
            &dofs(n),
            &ss,
            Some(series()),
        )
        .unwrap();
        Analysis::new(
            AnalysisSetup::new(
                Box::new(integ),
                Box::new(Newton::default()),
                Box::new(NormTest::norm_disp_incr(1e-10, 10).unwrap()),
                Box::new(DenseLu::new()),
            )
            .with_numberer(Numberer::Plain),
        )
    };
    let disp = |d: &Domain| -> Vec<u64> {
        (1..=n)
            .map(|i| d.node_disp(NodeTag(i as u32), 0).unwrap().to_bits())
            .collect()
    };
    let (mut d, mut an) = (fe_building(&bld), analysis());
    for _ in 0..40 {
        an.step(&mut d, 0.01).unwrap();
    }
    let (ds, st) = (d.save_state().unwrap(), an.save_state().unwrap());
    let (mut d2, mut an2) = (fe_building(&bld), analysis());
    d2.restore_state(&ds).unwrap();
    an2.restore_state(&d2, &st).unwrap();
    for _ in 0..40 {
        an.step(&mut d, 0.01).unwrap();
        an2.step(&mut d2, 0.01).unwrap();
        assert_eq!(disp(&d2), disp(&d));
    }
}
