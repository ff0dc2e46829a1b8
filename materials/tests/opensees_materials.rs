//! Materials driven through the strain paths of `tests/opensees/gen.py` and compared increment
//! by increment with real OpenSees's stress and tangent (`tests/opensees/<case>.csv`, written by
//! that script with OpenSeesPy; every increment committed, as OpenSees's `setStrain`).
//! Errors are relative to the reference's peak |stress| and peak |tangent|.

use seisfe_kernel::UniaxialMaterial;
use seisfe_materials::*;

/// Rows (strain, stress, tangent) of `tests/opensees/<case>.csv`.
fn load(case: &str) -> Vec<[f64; 3]> {
    let path = format!("{}/tests/opensees/{case}.csv", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

/// Drives `m` through the case's strains; asserts stress and tangent within 1e-9 relative.
fn check(case: &str, mut m: impl UniaxialMaterial) {
    let rows = load(case);
    let peak_s = rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    let peak_t = rows.iter().map(|r| r[2].abs()).fold(0.0, f64::max);
    let (mut es, mut et) = (0.0f64, 0.0f64);
    let mut first_bad = None;
    for (i, r) in rows.iter().enumerate() {
        m.set_trial(r[0], 0.0).unwrap();
        m.commit();
        let ds = (m.stress() - r[1]).abs() / peak_s;
        let dt = (m.tangent() - r[2]).abs() / peak_t;
        if (ds > 1e-9 || dt > 1e-9) && first_bad.is_none() {
            first_bad = Some(format!(
                "row {i}: strain {} stress {} vs {}, tangent {} vs {}",
                r[0],
                m.stress(),
                r[1],
                m.tangent(),
                r[2]
            ));
        }
        es = es.max(ds);
        et = et.max(dt);
    }
    println!(
        "{case}: {} increments, max stress error {es:.2e} (of {peak_s}), max tangent error {et:.2e} (of {peak_t})",
        rows.len()
    );
    if let Some(bad) = first_bad {
        panic!("{case}: first disagreement at {bad}; max errors stress {es:e}, tangent {et:e}");
    }
}

#[test]
fn hysteretic_matches_opensees() {
    let m = Hysteretic::new(
        [(50.0, 0.002), (60.0, 0.01), (20.0, 0.03)],
        [(-40.0, -0.0015), (-55.0, -0.012), (-15.0, -0.035)],
        0.8,
        0.2,
        0.01,
        0.02,
        0.3,
    );
    check("hysteretic3", m.unwrap());
    let m = Hysteretic::new(
        [(50.0, 0.002), (60.0, 0.01), (-5.0, 0.03)],
        [(-40.0, -0.0015), (-50.0, -0.008), (-4.0, -0.02)],
        0.5,
        0.4,
        0.0,
        0.0,
        0.0,
    );
    check("hysteretic3_zero", m.unwrap());
    let m = Hysteretic::bilinear(
        [(50.0, 0.002), (65.0, 0.03)],
        [(-45.0, -0.002), (-50.0, -0.04)],
        1.0,
        1.0,
        0.0,
        0.0,
        0.5,
    );
    check("hysteretic2", m.unwrap());
    let m = Hysteretic::bilinear(
        [(50.0, 0.002), (30.0, 0.03)],
        [(-45.0, -0.002), (-20.0, -0.04)],
        0.3,
        0.1,
        0.05,
        0.05,
        0.0,
    );
    check("hysteretic2_pinch_soft", m.unwrap());
}

fn steel01() -> Box<dyn UniaxialMaterial> {
    Box::new(Steel01::new(50.0, 29000.0, 0.02).unwrap())
}

fn steel02() -> Box<dyn UniaxialMaterial> {
    Box::new(Steel02::with_transition(60.0, 29000.0, 0.01, 18.0, 0.925, 0.15).unwrap())
}

#[test]
fn minmax_matches_opensees() {
    check("minmax", MinMax::new(steel01(), -0.02, 0.03).unwrap());
    check("minmax_min", MinMax::new(steel02(), -0.011, 1e16).unwrap());
}

#[test]
fn series_matches_opensees() {
    let elastic = Box::new(Elastic::new(58000.0).unwrap());
    check(
        "series_steel01",
        Series::new(vec![steel01(), elastic]).unwrap(),
    );
    let hyst = Hysteretic::bilinear(
        [(50.0, 0.002), (65.0, 0.03)],
        [(-45.0, -0.002), (-50.0, -0.04)],
        0.8,
        0.3,
        0.0,
        0.0,
        0.0,
    )
    .unwrap();
    check(
        "series_steel02",
        Series::new(vec![steel02(), Box::new(hyst)]).unwrap(),
    );
}

#[test]
fn init_strain_matches_opensees() {
    check(
        "initstrain",
        InitStrainMaterial::new(steel01(), 0.001).unwrap(),
    );
    check(
        "initstrain_steel02",
        InitStrainMaterial::new(steel02(), -0.003).unwrap(),
    );
}

#[test]
fn multilinear_matches_opensees() {
    let m = MultiLinear::new(&[(0.002, 50.0), (0.01, 60.0), (0.03, 62.0)]).unwrap();
    check("multilinear", m);
    let m = MultiLinear::new(&[(0.002, 50.0), (0.005, 56.0), (0.01, 40.0), (0.03, 35.0)]).unwrap();
    check("multilinear_soft", m);
}

#[test]
fn fatigue_matches_opensees() {
    let m = Fatigue::with_parameters(steel01(), 1.0, 0.03, -0.5, -1e16, 1e16).unwrap();
    check("fatigue", m.clone());
    check("fatigue_nozero", m);
    let m = Fatigue::with_parameters(steel02(), 1.0, 0.191, -0.458, -1e16, 0.045).unwrap();
    check("fatigue_defaults", m);
}

#[test]
fn concrete04_matches_opensees() {
    check(
        "concrete04",
        Concrete04::new(-4.0, -0.002, -0.006, 3500.0).unwrap(),
    );
    let m = Concrete04::with_tension(-4.0, -0.002, -0.006, 3500.0, 0.4, 0.0008, 0.2).unwrap();
    check("concrete04_tension", m);
    let m = Concrete04::with_tension(-6.0, -0.0025, -0.012, 4000.0, 0.5, 0.001, 0.1).unwrap();
    check("concrete04_beta", m);
}

#[test]
fn steel_mpf_matches_opensees() {
    let m = SteelMPF::new(60.0, 65.0, 29000.0, 0.02, 0.015, 20.0, 0.925, 0.15).unwrap();
    check("steelmpf", m.clone());
    check("steelmpf_nozero", m);
    let m = SteelMPF::with_isotropic(
        60.0,
        55.0,
        29000.0,
        0.01,
        0.02,
        18.0,
        0.9,
        0.1,
        [0.02, 1.0, 0.03, 1.5],
    )
    .unwrap();
    check("steelmpf_iso", m);
}

fn imk(n_factor: f64) -> ImkParameters {
    ImkParameters {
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
        n_factor,
    }
}

#[test]
fn mod_imk_peak_oriented_matches_opensees() {
    check("modimk", ModIMKPeakOriented::new(imk(0.0)).unwrap());
    let p = ImkParameters {
        alpha_pos: 0.02,
        alpha_neg: 0.04,
        my_neg: -80.0,
        lambda: [0.6, 0.8, 1.0, 0.7],
        c: [1.2, 1.0, 1.1, 0.9],
        theta_p_pos: 0.02,
        theta_p_neg: 0.03,
        theta_pc_pos: 0.06,
        theta_pc_neg: 0.08,
        res_pos: 0.3,
        res_neg: 0.2,
        theta_u_pos: 0.09,
        theta_u_neg: 0.12,
        d_pos: 1.0,
        d_neg: 0.8,
        ..imk(10.0)
    };
    check("modimk_n", ModIMKPeakOriented::new(p).unwrap());
    let p = ImkParameters { n_factor: 0.0, ..p };
    check("modimk_nozero", ModIMKPeakOriented::new(p).unwrap());
    check("modimk_nan_nozero", ModIMKPeakOriented::new(p).unwrap());
}

#[test]
fn imk_bilin_matches_opensees() {
    let side = [0.025, 0.3, 0.4, 100.0, 1.1, 0.4];
    let m = IMKBilin::new(10000.0, side, side, [1.5; 3], [1.0; 3], [1.0, 1.0]).unwrap();
    check("imkbilin", m);
    let m = IMKBilin::new(
        10000.0,
        [0.02, 0.06, 0.09, 100.0, 1.15, 0.3],
        [0.03, 0.08, 0.12, 80.0, 1.2, 0.2],
        [0.6, 0.8, 0.7],
        [1.2, 1.0, 0.9],
        [1.0, 0.8],
    )
    .unwrap();
    check("imkbilin_asym", m.clone());
    check("imkbilin_nozero", m);
}

/// `Pinching4Side` from OpenSees's `f1 d1 f2 d2 f3 d3 f4 d4` and `rDisp rForce uForce`.
fn pinching_side(v: [f64; 8], r: [f64; 3]) -> Pinching4Side {
    Pinching4Side {
        points: [(v[1], v[0]), (v[3], v[2]), (v[5], v[4]), (v[7], v[6])],
        r_disp: r[0],
        r_force: r[1],
        u_force: r[2],
    }
}

/// Damage laws `[K, D, F]` from OpenSees's 15 numbers `gK1 .. gFLim`.
fn pinching_laws(v: [f64; 15]) -> [DamageLaw; 3] {
    let law = |k: usize| DamageLaw {
        g: [v[k], v[k + 1], v[k + 2], v[k + 3]],
        limit: v[k + 4],
    };
    [law(0), law(5), law(10)]
}

#[test]
fn pinching4_matches_opensees() {
    let pos = pinching_side(
        [250.0, 0.002, 400.0, 0.008, 450.0, 0.02, 100.0, 0.04],
        [0.5, 0.25, 0.05],
    );
    let neg = pinching_side(
        [
            -200.0, -0.0015, -350.0, -0.007, -400.0, -0.025, -80.0, -0.045,
        ],
        [0.4, 0.2, 0.1],
    );
    let laws = pinching_laws([
        1.0, 0.2, 0.3, 0.2, 0.9, 0.5, 0.5, 2.0, 2.0, 0.5, 1.0, 0.0, 1.0, 1.0, 0.9,
    ]);
    for (case, damage) in [
        ("pinching4_energy", Pinching4Damage::Energy),
        ("pinching4_cycle", Pinching4Damage::Cycle),
    ] {
        check(case, Pinching4::new(pos, neg, laws, 10.0, damage).unwrap());
    }
    let sym = pinching_side(
        [250.0, 0.002, 400.0, 0.008, 450.0, 0.02, 420.0, 0.04],
        [0.3, 0.2, 0.3],
    );
    let none = [DamageLaw::NONE; 3];
    check(
        "pinching4_sym",
        Pinching4::symmetric(sym, none, 10.0, Pinching4Damage::Energy).unwrap(),
    );
    let sym = pinching_side(
        [100.0, 0.004, 160.0, 0.01, 180.0, 0.03, 60.0, 0.05],
        [0.8, 0.1, 0.0],
    );
    let laws = pinching_laws([
        0.6, 0.3, 1.0, 1.0, 0.8, 0.3, 0.2, 1.5, 1.5, 0.6, 0.4, 0.2, 1.0, 1.0, 0.7,
    ]);
    check(
        "pinching4_sym_cycle",
        Pinching4::symmetric(sym, laws, 5.0, Pinching4Damage::Cycle).unwrap(),
    );
}

fn reinforcing(o: ReinforcingSteelOptions) -> ReinforcingSteel {
    ReinforcingSteel::with_options(60.0, 90.0, 29000.0, 1000.0, 0.008, 0.12, o).unwrap()
}

#[test]
fn reinforcing_steel_matches_opensees() {
    let d = ReinforcingSteelOptions::default();
    check("reinforcing", reinforcing(d));
    let gomes = Buckling::Gomes {
        slenderness: 6.0,
        reduction: 0.4,
        gamma: 0.5,
    };
    check(
        "reinforcing_gabuck",
        reinforcing(ReinforcingSteelOptions {
            buckling: gomes,
            ..d
        }),
    );
    let dhakal = Buckling::Dhakal {
        slenderness: 8.0,
        alpha: 0.9,
    };
    check(
        "reinforcing_dmbuck",
        reinforcing(ReinforcingSteelOptions {
            buckling: dhakal,
            ..d
        }),
    );
    check(
        "reinforcing_fatigue",
        reinforcing(ReinforcingSteelOptions {
            fatigue: [0.26, 0.506, 0.389],
            ..d
        }),
    );
    // nested inner loops: the transition branches 9 .. 20 and the wrap past the last rule
    check("reinforcing_nested", reinforcing(d));
    check(
        "reinforcing_nested_dmbuck",
        reinforcing(ReinforcingSteelOptions {
            buckling: dhakal,
            ..d
        }),
    );
    // the bar fails (fatigue, with Dhakal buckling) at row 496: zero stress and tangent after
    check(
        "reinforcing_fatigue_fail",
        reinforcing(ReinforcingSteelOptions {
            fatigue: [0.12, 0.5, 0.2],
            buckling: Buckling::Dhakal {
                slenderness: 10.0,
                alpha: 0.75,
            },
            ..d
        }),
    );
    check(
        "reinforcing_iso_mp",
        reinforcing(ReinforcingSteelOptions {
            mp_curve: [0.3, 20.0, 3.0],
            iso_hard: [4.3, 0.01],
            ..d
        }),
    );
}

#[test]
fn bouc_wen_matches_opensees() {
    check(
        "boucwen",
        BoucWen::opensees(0.1, 100.0, 1.0, 0.5, 0.5, 1.0).unwrap(),
    );
    check(
        "boucwen_n3",
        BoucWen::opensees_degrading(0.05, 80.0, 3.0, 0.3, 0.7, 1.0, [0.0; 3], 1e-10, 30).unwrap(),
    );
    check(
        "boucwen_degrading",
        BoucWen::opensees_degrading(0.1, 100.0, 1.5, 0.4, 0.6, 1.0, [0.02, 0.05, 0.04], 1e-8, 20)
            .unwrap(),
    );
}
