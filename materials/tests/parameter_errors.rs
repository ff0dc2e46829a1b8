//! Bad parameters of the OpenSees-named materials give `InvalidParameter` naming the material
//! and the parameter (never a panic or a silently corrected value, as OpenSees does).

use seisfe_kernel::{MaterialError, UniaxialMaterial};
use seisfe_materials::*;

fn named<T: std::fmt::Debug>(r: Result<T, MaterialError>, material: &str, parameter: &str) {
    match r {
        Err(MaterialError::InvalidParameter {
            material: m,
            parameter: p,
            ..
        }) => assert_eq!((m, p), (material, parameter)),
        other => panic!("{material} {parameter}: expected InvalidParameter, got {other:?}"),
    }
}

fn steel() -> Box<dyn UniaxialMaterial> {
    Box::new(Steel01::new(50.0, 29000.0, 0.02).unwrap())
}

#[test]
fn hysteretic_rejects_bad_backbones_and_factors() {
    let pos = [(50.0, 0.002), (60.0, 0.01), (20.0, 0.03)];
    let neg = [(-40.0, -0.0015), (-55.0, -0.012), (-15.0, -0.035)];
    let h = |p, n, px| Hysteretic::new(p, n, px, 0.2, 0.0, 0.0, 0.0);
    named(
        h([(50.0, 0.002), (60.0, 0.001), (20.0, 0.03)], neg, 0.5),
        "Hysteretic",
        "e2p",
    );
    named(
        h(pos, [(-40.0, 0.001), (-55.0, -0.012), (-15.0, -0.035)], 0.5),
        "Hysteretic",
        "e1n",
    );
    named(
        h([(-5.0, 0.002), (60.0, 0.01), (20.0, 0.03)], neg, 0.5),
        "Hysteretic",
        "s1p",
    );
    named(h(pos, neg, 1.5), "Hysteretic", "pinchX");
    named(h(pos, neg, f64::NAN), "Hysteretic", "pinchX");
    named(
        Hysteretic::bilinear(
            [(50.0, 0.002), (65.0, 0.03)],
            [(-45.0, -0.002), (-50.0, -0.001)],
            1.0,
            1.0,
            0.0,
            0.0,
            -0.1,
        ),
        "Hysteretic",
        "e2n",
    );
    named(
        Hysteretic::new(pos, neg, 0.5, 0.2, 0.0, 0.0, -1.0),
        "Hysteretic",
        "beta",
    );
}

#[test]
fn wrappers_reject_bad_limits() {
    named(MinMax::new(steel(), 0.01, -0.01), "MinMax", "-max");
    named(MinMax::new(steel(), f64::NAN, 0.01), "MinMax", "-min");
    named(
        InitStrainMaterial::new(steel(), f64::INFINITY),
        "InitStrainMaterial",
        "eps0",
    );
    named(Series::new(Vec::new()), "Series", "materials");
    named(
        Series::with_iterations(vec![steel()], 0, 1e-10),
        "Series",
        "maxIter",
    );
    named(
        Fatigue::with_parameters(steel(), 1.5, 0.191, -0.458, -1e16, 1e16),
        "Fatigue",
        "Dmax",
    );
    named(
        Fatigue::with_parameters(steel(), 1.0, 0.191, 0.458, -1e16, 1e16),
        "Fatigue",
        "m",
    );
    named(
        Fatigue::with_parameters(steel(), 1.0, -0.1, -0.458, -1e16, 1e16),
        "Fatigue",
        "E0",
    );
}

#[test]
fn multilinear_concrete04_and_steel_mpf_reject_bad_values() {
    named(MultiLinear::new(&[(0.002, 50.0)]), "MultiLinear", "points");
    named(
        MultiLinear::new(&[(0.002, 50.0), (0.001, 60.0)]),
        "MultiLinear",
        "strain",
    );
    named(
        MultiLinear::new(&[(0.002, -50.0), (0.01, 60.0)]),
        "MultiLinear",
        "s1",
    );
    named(
        Concrete04::new(4.0, -0.002, -0.006, 3500.0),
        "Concrete04",
        "fpc",
    );
    named(
        Concrete04::new(-4.0, -0.002, -0.006, 0.0),
        "Concrete04",
        "Ec0",
    );
    named(
        Concrete04::with_tension(-4.0, -0.002, -0.006, 3500.0, -0.4, 0.001, 0.1),
        "Concrete04",
        "ft",
    );
    named(
        Concrete04::with_tension(-4.0, -0.002, -0.006, 3500.0, 0.4, 0.0001, 0.1),
        "Concrete04",
        "etu",
    );
    named(
        Concrete04::with_tension(-4.0, -0.002, -0.006, 3500.0, 0.4, 0.001, 0.0),
        "Concrete04",
        "beta",
    );
    named(
        SteelMPF::new(60.0, -65.0, 29000.0, 0.02, 0.015, 20.0, 0.925, 0.15),
        "SteelMPF",
        "fyn",
    );
    named(
        SteelMPF::new(60.0, 65.0, 29000.0, 1.0, 0.015, 20.0, 0.925, 0.15),
        "SteelMPF",
        "bp",
    );
    named(
        SteelMPF::new(60.0, 65.0, 29000.0, 0.02, 0.015, 20.0, 0.925, 0.0),
        "SteelMPF",
        "cR2",
    );
}

#[test]
fn non_finite_trial_strain_is_refused() {
    let mut m: Vec<Box<dyn UniaxialMaterial>> = vec![
        Box::new(MinMax::new(steel(), -0.01, 0.01).unwrap()),
        Box::new(Series::new(vec![steel(), steel()]).unwrap()),
        Box::new(Fatigue::new(steel()).unwrap()),
        Box::new(Concrete04::new(-4.0, -0.002, -0.006, 3500.0).unwrap()),
        Box::new(MultiLinear::new(&[(0.002, 50.0), (0.01, 60.0)]).unwrap()),
    ];
    for m in &mut m {
        let name = m.type_name();
        assert!(
            matches!(m.set_trial(f64::NAN, 0.0), Err(MaterialError::NonFinite { material, .. }) if material == name),
            "{name}"
        );
    }
}

#[test]
fn mod_imk_rejects_bad_parameters() {
    let p = ImkParameters {
        ke: 10000.0,
        alpha_pos: 0.03,
        alpha_neg: 0.03,
        my_pos: 100.0,
        my_neg: -100.0,
        lambda: [1.5; 4],
        c: [1.0; 4],
        theta_p_pos: 0.025,
        theta_p_neg: 0.025,
        theta_pc_pos: 0.3,
        theta_pc_neg: 0.3,
        res_pos: 0.4,
        res_neg: 0.4,
        theta_u_pos: 0.4,
        theta_u_neg: 0.4,
        d_pos: 1.0,
        d_neg: 1.0,
        n_factor: 0.0,
    };
    assert!(ModIMKPeakOriented::new(p).is_ok());
    let m = "ModIMKPeakOriented";
    named(
        ModIMKPeakOriented::new(ImkParameters { my_neg: 100.0, ..p }),
        m,
        "My_neg",
    );
    named(
        ModIMKPeakOriented::new(ImkParameters {
            theta_pc_pos: 0.0,
            ..p
        }),
        m,
        "theta_pc_pos",
    );
    named(
        ModIMKPeakOriented::new(ImkParameters {
            lambda: [1.0, -1.0, 1.0, 1.0],
            ..p
        }),
        m,
        "Lamda_C",
    );
    named(
        ModIMKPeakOriented::new(ImkParameters {
            theta_u_pos: 0.005,
            ..p
        }),
        m,
        "theta_u_pos",
    );
    named(
        ModIMKPeakOriented::new(ImkParameters {
            n_factor: f64::NAN,
            ..p
        }),
        m,
        "nFactor",
    );
}

#[test]
fn imk_bilin_rejects_bad_parameters() {
    let side = [0.025, 0.3, 0.4, 100.0, 1.1, 0.4];
    let ok = IMKBilin::new(10000.0, side, side, [1.5; 3], [1.0; 3], [1.0, 1.0]);
    assert!(ok.is_ok());
    let m = "IMKBilin";
    named(
        IMKBilin::new(-1.0, side, side, [1.5; 3], [1.0; 3], [1.0, 1.0]),
        m,
        "Ke",
    );
    named(
        IMKBilin::new(
            10000.0,
            [0.025, 0.3, 0.4, 100.0, 0.9, 0.4],
            side,
            [1.5; 3],
            [1.0; 3],
            [1.0, 1.0],
        ),
        m,
        "FmaxFy_pos",
    );
    named(
        IMKBilin::new(
            10000.0,
            side,
            [0.0, 0.3, 0.4, 100.0, 1.1, 0.4],
            [1.5; 3],
            [1.0; 3],
            [1.0, 1.0],
        ),
        m,
        "dp_neg",
    );
    named(
        IMKBilin::new(10000.0, side, side, [1.5, 0.0, 1.5], [1.0; 3], [1.0, 1.0]),
        m,
        "LamdaC",
    );
    named(
        IMKBilin::new(10000.0, side, side, [1.5; 3], [1.0; 3], [1.0, -1.0]),
        m,
        "D_neg",
    );
}

#[test]
fn pinching4_rejects_bad_backbones() {
    let side = |points| Pinching4Side {
        points,
        r_disp: 0.5,
        r_force: 0.25,
        u_force: 0.05,
    };
    let good = [(0.002, 250.0), (0.008, 400.0), (0.02, 450.0), (0.04, 100.0)];
    let none = [DamageLaw::NONE; 3];
    let sym = |p| Pinching4::symmetric(side(p), none, 10.0, Pinching4Damage::Energy);
    named(
        sym([(0.002, 250.0), (0.001, 400.0), (0.02, 450.0), (0.04, 100.0)]),
        "Pinching4",
        "d2p",
    );
    named(
        sym([
            (0.002, -250.0),
            (0.008, 400.0),
            (0.02, 450.0),
            (0.04, 100.0),
        ]),
        "Pinching4",
        "f1p",
    );
    named(
        sym([
            (0.002, 250.0),
            (0.008, f64::NAN),
            (0.02, 450.0),
            (0.04, 100.0),
        ]),
        "Pinching4",
        "f2p",
    );
    let neg = side([
        (-0.002, -250.0),
        (-0.008, -400.0),
        (0.02, -450.0),
        (-0.04, -100.0),
    ]);
    named(
        Pinching4::new(side(good), neg, none, 10.0, Pinching4Damage::Cycle),
        "Pinching4",
        "d3n",
    );
}

#[test]
fn reinforcing_steel_rejects_bad_parameters() {
    let rs = |fy, fu, esh, eult| ReinforcingSteel::new(fy, fu, 29000.0, 1000.0, esh, eult);
    named(rs(-60.0, 90.0, 0.008, 0.12), "ReinforcingSteel", "fy");
    named(rs(60.0, 50.0, 0.008, 0.12), "ReinforcingSteel", "fu");
    named(rs(60.0, 90.0, 0.001, 0.12), "ReinforcingSteel", "esh");
    named(rs(60.0, 90.0, 0.008, 0.005), "ReinforcingSteel", "eult");
    let dhakal = ReinforcingSteelOptions {
        buckling: Buckling::Dhakal {
            slenderness: 8.0,
            alpha: 0.5,
        },
        ..Default::default()
    };
    named(
        ReinforcingSteel::with_options(60.0, 90.0, 29000.0, 1000.0, 0.008, 0.12, dhakal),
        "ReinforcingSteel",
        "alpha",
    );
    let mut m = ReinforcingSteel::new(60.0, 90.0, 29000.0, 1000.0, 0.008, 0.12).unwrap();
    assert!(matches!(
        m.set_trial(-0.96, 0.0),
        Err(MaterialError::Other { .. })
    ));
}

#[test]
fn opensees_bouc_wen_rejects_bad_parameters() {
    named(
        BoucWen::opensees_degrading(
            0.1,
            100.0,
            1.0,
            0.5,
            0.5,
            1.0,
            [f64::NAN, 0.0, 0.0],
            1e-8,
            20,
        ),
        "BoucWen",
        "deltaA",
    );
    named(
        BoucWen::opensees_degrading(0.1, 100.0, 1.0, 0.5, 0.5, 1.0, [0.0; 3], -1e-8, 20),
        "BoucWen",
        "tol",
    );
    named(
        BoucWen::opensees_degrading(0.1, 100.0, 1.0, 0.5, 0.5, 1.0, [0.0; 3], 1e-8, 0),
        "BoucWen",
        "maxNumIter",
    );
}
