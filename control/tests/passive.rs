//! Bound-constrained least squares (exact KKT points by construction) and the noniterative
//! passive design of Eq. 2.41-2.49 on synthetic data with a known answer.

use faer::Mat;
use proptest::prelude::*;
use seisfe_control::{box_qp, BoundState, ControlError, NoniterativeDesign, ShearBuilding};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Choose A, a point y* with a random pattern of free / lower / upper variables and
    /// multipliers of the right sign; set d = Psi y* - lambda / 2 with Psi = A^T A: y* is the
    /// unique minimiser of y^T Psi y - 2 d^T y on the box.
    #[test]
    fn box_qp_finds_the_constructed_kkt_point(
        (n, a, pattern, mult) in (1usize..=7).prop_flat_map(|n| (
            Just(n),
            proptest::collection::vec(-1.0f64..1.0, (n + 3) * n),
            proptest::collection::vec(0u8..3, n),
            proptest::collection::vec(0.1f64..2.0, n),
        ))
    ) {
        let m = n + 3;
        let am = Mat::from_fn(m, n, |i, j| a[i * n + j] + if i == j { 2.0 } else { 0.0 });
        let psi = am.transpose() * &am;
        let lower = vec![-1.0; n];
        let upper = vec![2.0; n];
        let y_star: Vec<f64> = (0..n).map(|i| match pattern[i] { 0 => 0.3 + 0.1 * i as f64, 1 => -1.0, _ => 2.0 }).collect();
        // gradient 2 (Psi y - d) = lambda: >= 0 at lower, <= 0 at upper, 0 free
        let lambda: Vec<f64> = (0..n).map(|i| match pattern[i] { 0 => 0.0, 1 => mult[i], _ => -mult[i] }).collect();
        let d: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| psi[(i, j)] * y_star[j]).sum::<f64>() - 0.5 * lambda[i])
            .collect();
        let sol = box_qp(psi.as_ref(), &d, &lower, &upper).unwrap();
        for i in 0..n {
            prop_assert!((sol.y[i] - y_star[i]).abs() < 1e-10, "y[{i}] = {} vs {}", sol.y[i], y_star[i]);
            let expected = match pattern[i] { 0 => BoundState::Free, 1 => BoundState::Lower, _ => BoundState::Upper };
            prop_assert_eq!(sol.state[i], expected);
            prop_assert!((sol.multipliers[i] - lambda[i]).abs() < 1e-9 * (1.0 + lambda[i].abs()));
        }
    }
}

#[test]
fn box_qp_rejects_bad_input() {
    let psi = Mat::<f64>::identity(2, 2);
    assert!(matches!(
        box_qp(psi.as_ref(), &[1.0, 1.0], &[0.0, 1.0], &[1.0, 0.0]),
        Err(ControlError::InvalidParameter { name: "bounds", .. })
    ));
    let singular = Mat::<f64>::zeros(2, 2);
    assert!(matches!(
        box_qp(singular.as_ref(), &[1.0, 1.0], &[0.0, 0.0], &[1.0, 1.0]),
        Err(ControlError::NotPositive { .. })
    ));
    assert!(matches!(
        box_qp(psi.as_ref(), &[1.0], &[0.0, 0.0], &[1.0, 1.0]),
        Err(ControlError::Shape { what: "d", .. })
    ));
}

/// One record sample: control forces, element restoring forces, velocities.
type Sample = (Vec<f64>, Vec<f64>, Vec<f64>);

/// Synthetic "active" record that a passive design reproduces exactly:
/// `H U = T_s F_s - T_s diag(beta) F_s - T_d^T diag(c) |T_d v|^a sgn` with `H = I`.
fn synthetic(beta: &[f64], c: &[f64], alpha: f64) -> (ShearBuilding, Vec<Sample>) {
    let bld = ShearBuilding::new(vec![1.0; 3], vec![1.0; 3]).unwrap();
    let t = bld.drift_matrix(); // drift = T x; story forces act on the floors through T^T
    let mut samples = Vec::new();
    for k in 0..400 {
        let tk = k as f64 * 0.01;
        let f_s: Vec<f64> = (0..3)
            .map(|e| 100.0 * (1.3 * tk + e as f64).sin())
            .collect();
        let v: Vec<f64> = (0..3)
            .map(|i| 0.4 * (2.1 * tk + 0.7 * i as f64).cos() * (i as f64 + 1.0))
            .collect();
        let mut hu = vec![0.0; 3];
        for i in 0..3 {
            for e in 0..3 {
                hu[i] += t[(e, i)] * (1.0 - beta[e]) * f_s[e];
            }
            for dmp in 0..3 {
                let vd: f64 = (0..3).map(|j| t[(dmp, j)] * v[j]).sum();
                hu[i] -= t[(dmp, i)] * c[dmp] * vd.abs().powf(alpha).copysign(vd);
            }
        }
        samples.push((hu, f_s, v));
    }
    (bld, samples)
}

#[test]
fn passive_design_recovers_the_generating_structure() {
    let (beta, c, alpha) = ([0.8, 0.6, 0.9], [20.0, 5.0, 12.0], 0.5);
    let (bld, samples) = synthetic(&beta, &c, alpha);
    let t = bld.drift_matrix();
    let h = Mat::<f64>::identity(3, 3);
    let ts = t.transpose().to_owned();
    let mut des = NoniterativeDesign::new(h.as_ref(), ts.as_ref(), t.as_ref(), alpha).unwrap();
    let last = samples.len() - 1;
    for (k, (u, f, v)) in samples.iter().enumerate() {
        let w = if k == 0 || k == last { 0.005 } else { 0.01 };
        des.add_sample(w, u, f, v, None).unwrap();
    }
    let out = des
        .solve((&[0.0; 3], &[1.0; 3]), (&[0.0; 3], &[50.0; 3]))
        .unwrap();
    for e in 0..3 {
        assert!((out.beta[e] - beta[e]).abs() < 1e-9, "beta {:?}", out.beta);
        assert!((out.c_d[e] - c[e]).abs() < 1e-8, "c {:?}", out.c_d);
    }
    assert!(
        out.error.abs() < 1e-9 * out.error_at_zero,
        "error {} of {}",
        out.error,
        out.error_at_zero
    );
    assert!(out.solution.state.iter().all(|s| *s == BoundState::Free));
}

#[test]
fn passive_design_with_an_active_damper_bound() {
    // the generating damper 2 (c = 30) exceeds the bound 25: it sits at the bound with a
    // negative multiplier (the error would fall if c_2 could grow), and the error is the
    // minimum over the box, checked against every feasible one-variable move
    let (beta, c, alpha) = ([0.8, 0.6, 0.9], [20.0, 30.0, 12.0], 0.5);
    let (bld, samples) = synthetic(&beta, &c, alpha);
    let t = bld.drift_matrix();
    let h = Mat::<f64>::identity(3, 3);
    let ts = t.transpose().to_owned();
    let mut des = NoniterativeDesign::new(h.as_ref(), ts.as_ref(), t.as_ref(), alpha).unwrap();
    for (u, f, v) in &samples {
        des.add_sample(0.01, u, f, v, None).unwrap();
    }
    let out = des
        .solve((&[0.0; 3], &[1.0; 3]), (&[0.0; 3], &[25.0; 3]))
        .unwrap();
    assert_eq!(out.c_d[1], 25.0);
    assert_eq!(out.solution.state[4], BoundState::Upper);
    assert!(out.solution.multipliers[4] < 0.0);
    let y: Vec<f64> = out.beta.iter().chain(&out.c_d).copied().collect();
    for p in 0..6 {
        for s in [-1e-3, 1e-3] {
            let mut z = y.clone();
            z[p] += s;
            let feasible = if p < 3 {
                (0.0..=1.0).contains(&z[p])
            } else {
                (0.0..=25.0).contains(&z[p])
            };
            if feasible {
                assert!(des.error(&z) > out.error, "move {p} {s} lowers the error");
            }
        }
    }
}

#[test]
fn passive_design_rejects_bad_input() {
    let h = Mat::<f64>::identity(2, 2);
    assert!(matches!(
        NoniterativeDesign::new(h.as_ref(), h.as_ref(), h.as_ref(), 0.0),
        Err(ControlError::InvalidParameter {
            name: "alpha_d",
            ..
        })
    ));
    let mut des = NoniterativeDesign::new(h.as_ref(), h.as_ref(), h.as_ref(), 1.0).unwrap();
    assert!(matches!(
        des.add_sample(0.01, &[1.0], &[1.0, 2.0], &[0.0, 0.0], None),
        Err(ControlError::MeasurementLength {
            what: "control forces U",
            ..
        })
    ));
    assert!(matches!(
        des.solve((&[0.0; 2], &[1.0; 2]), (&[0.0; 2], &[1.0; 2])),
        Err(ControlError::InvalidParameter {
            name: "samples",
            ..
        })
    ));
}

#[test]
fn equivalent_average_recovers_dampers_that_reproduce_the_control_force() {
    // control forces that equal the forces of known dampers c* (alpha = 0.5): every
    // per-sample estimate of Eq. 2.50 is c*, so is their average (Eq. 2.51)
    let bld = ShearBuilding::table_2_2();
    let n = bld.n();
    let t_d = bld.drift_matrix();
    let h = t_d.transpose().to_owned();
    let t_s = Mat::<f64>::zeros(n, 0);
    let design = NoniterativeDesign::new(h.as_ref(), t_s.as_ref(), t_d.as_ref(), 0.5).unwrap();
    let c_star: Vec<f64> = (0..n).map(|i| 1000.0 * (1.0 + i as f64)).collect();
    let mut avg = seisfe_control::EquivalentAverage::new(n, (0.0, 10.0)).unwrap();
    for k in 0..=200 {
        let t = k as f64 * 0.05;
        let v: Vec<f64> = (0..n)
            .map(|i| (1.3 * t + 0.7 * i as f64).sin() * (1.0 + i as f64))
            .collect();
        // U_i = -c*_i |v_d,i|^0.5 sgn v_d,i, with H = T_d^T: H U = -F_d (Eq. 2.43)
        let u: Vec<f64> = (0..n)
            .map(|i| {
                let vd: f64 = (0..n).map(|j| t_d[(i, j)] * v[j]).sum();
                -c_star[i] * vd.abs().sqrt().copysign(vd)
            })
            .collect();
        avg.add_sample(&design, t, &u, &[], &v).unwrap();
    }
    let c = avg.solve(&[0.0; 8], &[5e4; 8]).unwrap();
    for i in 0..n {
        assert!(
            (c[i] - c_star[i]).abs() < 1e-8 * c_star[i],
            "c[{i}] = {} vs {}",
            c[i],
            c_star[i]
        );
    }
    // an empty window is a typed error
    let empty = seisfe_control::EquivalentAverage::new(n, (20.0, 30.0)).unwrap();
    assert!(matches!(
        empty.solve(&[0.0; 8], &[1.0; 8]),
        Err(ControlError::InvalidParameter { .. })
    ));
}
