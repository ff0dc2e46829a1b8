//! Property tests run on every uniaxial material: (a) the tangent equals the finite-difference
//! derivative of the stress (one-sided at a kink), the rate tangent that in the strain rate;
//! (b) revert restores the committed state exactly; (c) revert_to_start gives the virgin
//! response.

use proptest::prelude::*;
use seisfe_kernel::UniaxialMaterial;
use seisfe_materials::*;

/// A material under test with its strain scale and stiffness scale.
struct Case {
    name: &'static str,
    material: Box<dyn UniaxialMaterial>,
    strain: f64,
    stiffness: f64,
    /// The tangent is the secant of the step from the committed state (OpenSees's `IMKBilin`),
    /// checked as such instead of against the derivative.
    secant: bool,
    /// The tangent is by design not the derivative (OpenSees's `ReinforcingSteel` with
    /// buckling: the unbuckled tangent plus the buckling curve's slope at a fixed unbuckled
    /// stress; with fatigue: without the derivative of the strength factor); only the revert
    /// properties are checked.
    derivative: bool,
}

fn case(
    name: &'static str,
    m: impl UniaxialMaterial + 'static,
    strain: f64,
    stiffness: f64,
) -> Case {
    Case {
        name,
        material: Box::new(m),
        strain,
        stiffness,
        secant: false,
        derivative: true,
    }
}

fn cases() -> Vec<Case> {
    let steel01 = Steel01::new(50.0, 29000.0, 0.02).unwrap();
    vec![
        case(
            "Elastic",
            Elastic::with_damping(200.0, 3.0).unwrap(),
            0.01,
            200.0,
        ),
        case(
            "ElasticPP",
            ElasticPP::asymmetric(29000.0, 0.002, -0.001, 0.0005).unwrap(),
            0.002,
            29000.0,
        ),
        case(
            "ElasticPPGap",
            ElasticPPGap::with_hardening(1000.0, 2.0, 0.001, 0.1, false).unwrap(),
            0.002,
            1000.0,
        ),
        case(
            "ElasticPPGap-damage",
            ElasticPPGap::with_hardening(1000.0, 2.0, 0.001, 0.1, true).unwrap(),
            0.002,
            1000.0,
        ),
        case(
            "ElasticPPGap-compression",
            ElasticPPGap::with_hardening(1000.0, -2.0, -0.001, 0.05, false).unwrap(),
            0.002,
            1000.0,
        ),
        case("Steel01", steel01.clone(), 0.0017, 29000.0),
        case(
            "Steel01-iso",
            Steel01::with_isotropic(50.0, 29000.0, 0.02, [0.04, 1.0, 0.04, 1.0]).unwrap(),
            0.0017,
            29000.0,
        ),
        case("ENT", ENT::new(3.0e4).unwrap(), 0.001, 3.0e4),
        case(
            "ElasticMultiLinear",
            ElasticMultiLinear::with_damping(
                &[-0.01, -0.002, 0.0, 0.001, 0.003],
                &[-12.0, -9.0, 0.0, 10.0, 15.0],
                0.5,
            )
            .unwrap(),
            0.002,
            1.0e4,
        ),
        case(
            "ElasticBilin",
            ElasticBilin::asymmetric(1.0e4, 500.0, 0.001, 2.0e4, -100.0, -0.0005).unwrap(),
            0.001,
            2.0e4,
        ),
        case("Viscous", Viscous::new(20.0, 0.5).unwrap(), 0.01, 20.0),
        case(
            "Parallel",
            Parallel::new(vec![
                Box::new(steel01.clone()),
                Box::new(Viscous::new(20.0, 0.35).unwrap()),
            ])
            .unwrap(),
            0.0017,
            29000.0,
        ),
        case(
            "Steel02",
            Steel02::with_transition(65.0, 29000.0, 0.01, 15.0, 0.925, 0.15).unwrap(),
            0.0022,
            29000.0,
        ),
        case(
            "Steel02-iso-sigInit",
            Steel02::with_isotropic(
                65.0,
                29000.0,
                0.01,
                18.0,
                0.925,
                0.15,
                [0.04, 1.0, 0.04, 1.0],
                20.0,
            )
            .unwrap(),
            0.0022,
            29000.0,
        ),
        case(
            "Concrete01",
            Concrete01::new(-5.0, -0.002, -1.0, -0.006).unwrap(),
            0.002,
            5000.0,
        ),
        case(
            "Concrete02",
            Concrete02::with_tension(-7.5, -0.00372, -1.5, -0.0186, 0.1, 0.5, 416.667).unwrap(),
            0.003,
            4032.0,
        ),
        case(
            "Concrete02-defaults",
            Concrete02::new(-5.0, -0.002, -1.0, -0.006).unwrap(),
            0.002,
            5000.0,
        ),
        case("Hysteretic", hysteretic(), 0.002, 25000.0),
        case(
            "Hysteretic-bilinear",
            Hysteretic::bilinear(
                [(50.0, 0.002), (30.0, 0.03)],
                [(-45.0, -0.002), (-20.0, -0.04)],
                0.3,
                0.1,
                0.05,
                0.05,
                0.0,
            )
            .unwrap(),
            0.002,
            25000.0,
        ),
        case(
            "MinMax",
            MinMax::new(Box::new(steel01.clone()), -0.004, 0.005).unwrap(),
            0.0017,
            29000.0,
        ),
        case(
            "Series",
            Series::new(vec![
                Box::new(steel01.clone()),
                Box::new(Elastic::new(58000.0).unwrap()),
            ])
            .unwrap(),
            0.0026,
            19333.0,
        ),
        case(
            "InitStrainMaterial",
            InitStrainMaterial::new(Box::new(steel01.clone()), 0.001).unwrap(),
            0.0017,
            29000.0,
        ),
        case(
            "MultiLinear",
            MultiLinear::new(&[(0.002, 50.0), (0.005, 56.0), (0.01, 40.0), (0.03, 35.0)]).unwrap(),
            0.002,
            25000.0,
        ),
        case(
            "Fatigue",
            Fatigue::with_parameters(Box::new(steel01.clone()), 1.0, 0.01, -0.5, -0.006, 0.006)
                .unwrap(),
            0.0017,
            29000.0,
        ),
        case(
            "Concrete04",
            Concrete04::with_tension(-4.0, -0.002, -0.006, 3500.0, 0.4, 0.0008, 0.2).unwrap(),
            0.0015,
            3500.0,
        ),
        case(
            "Concrete04-no-tension",
            Concrete04::new(-4.0, -0.002, -0.006, 3500.0).unwrap(),
            0.0015,
            3500.0,
        ),
        case(
            "SteelMPF",
            SteelMPF::with_isotropic(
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
            .unwrap(),
            0.0021,
            29000.0,
        ),
        case(
            "ModIMKPeakOriented",
            ModIMKPeakOriented::new(ImkParameters {
                ke: 10000.0,
                alpha_pos: 0.02,
                alpha_neg: 0.04,
                my_pos: 100.0,
                my_neg: -80.0,
                lambda: [0.6, 0.8, 1.0, 0.7],
                // Integer exponents: a non-integer power of a negative energy ratio is NaN in
                // OpenSees, and its force can then be undefined (refused here).
                c: [1.0; 4],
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
                n_factor: 0.0,
            })
            .unwrap(),
            0.01,
            10000.0,
        ),
        Case {
            secant: true,
            ..case(
                "IMKBilin",
                IMKBilin::new(
                    10000.0,
                    [0.02, 0.06, 0.09, 100.0, 1.15, 0.3],
                    [0.03, 0.08, 0.12, 80.0, 1.2, 0.2],
                    [0.6, 0.8, 0.7],
                    [1.2, 1.0, 0.9],
                    [1.0, 0.8],
                )
                .unwrap(),
                0.01,
                10000.0,
            )
        },
        case(
            "Pinching4-energy",
            pinching4(Pinching4Damage::Energy),
            0.01,
            125000.0,
        ),
        case(
            "Pinching4-cycle",
            pinching4(Pinching4Damage::Cycle),
            0.01,
            125000.0,
        ),
        case(
            "ReinforcingSteel",
            reinforcing(ReinforcingSteelOptions::default()),
            0.01,
            29000.0,
        ),
        case(
            "ReinforcingSteel-iso",
            reinforcing(ReinforcingSteelOptions {
                iso_hard: [4.3, 0.01],
                mp_curve: [0.3, 20.0, 3.0],
                ..Default::default()
            }),
            0.01,
            29000.0,
        ),
        // OpenSees's tangent leaves out the strain derivative of the fatigue strength factor
        Case {
            derivative: false,
            ..case(
                "ReinforcingSteel-fatigue",
                reinforcing(ReinforcingSteelOptions {
                    fatigue: [0.26, 0.506, 0.389],
                    ..Default::default()
                }),
                0.01,
                29000.0,
            )
        },
        Case {
            derivative: false,
            ..case(
                "ReinforcingSteel-GABuck",
                reinforcing(ReinforcingSteelOptions {
                    buckling: Buckling::Gomes {
                        slenderness: 6.0,
                        reduction: 0.4,
                        gamma: 0.5,
                    },
                    ..Default::default()
                }),
                0.01,
                29000.0,
            )
        },
        Case {
            derivative: false,
            ..case(
                "ReinforcingSteel-DMBuck",
                reinforcing(ReinforcingSteelOptions {
                    buckling: Buckling::Dhakal {
                        slenderness: 8.0,
                        alpha: 0.9,
                    },
                    ..Default::default()
                }),
                0.01,
                29000.0,
            )
        },
        case(
            "BoucWen-OpenSees-degrading",
            BoucWen::opensees_degrading(
                0.1,
                100.0,
                1.5,
                0.4,
                0.6,
                1.0,
                [0.02, 0.05, 0.04],
                1e-12,
                50,
            )
            .unwrap(),
            0.5,
            100.0,
        ),
    ]
}

fn pinching4(damage: Pinching4Damage) -> Pinching4 {
    let side = |p: [(f64, f64); 4], r: [f64; 3]| Pinching4Side {
        points: p,
        r_disp: r[0],
        r_force: r[1],
        u_force: r[2],
    };
    let law = |g: [f64; 4], limit: f64| DamageLaw { g, limit };
    Pinching4::new(
        side(
            [(0.002, 250.0), (0.008, 400.0), (0.02, 450.0), (0.04, 100.0)],
            [0.5, 0.25, 0.05],
        ),
        side(
            [
                (-0.0015, -200.0),
                (-0.007, -350.0),
                (-0.025, -400.0),
                (-0.045, -80.0),
            ],
            [0.4, 0.2, 0.1],
        ),
        [
            law([1.0, 0.2, 0.3, 0.2], 0.9),
            law([0.5, 0.5, 2.0, 2.0], 0.5),
            law([1.0, 0.0, 1.0, 1.0], 0.9),
        ],
        10.0,
        damage,
    )
    .unwrap()
}

fn reinforcing(o: ReinforcingSteelOptions) -> ReinforcingSteel {
    ReinforcingSteel::with_options(60.0, 90.0, 29000.0, 1000.0, 0.008, 0.12, o).unwrap()
}

fn hysteretic() -> Hysteretic {
    Hysteretic::new(
        [(50.0, 0.002), (60.0, 0.01), (20.0, 0.03)],
        [(-40.0, -0.0015), (-55.0, -0.012), (-15.0, -0.035)],
        0.8,
        0.2,
        0.01,
        0.02,
        0.3,
    )
    .unwrap()
}

/// Drives the material through committed strains `history * scale` (rate `rate`).
fn drive(m: &mut dyn UniaxialMaterial, history: &[f64], scale: f64, rate: f64) {
    for &h in history {
        m.set_trial(h * scale, rate).unwrap();
        m.commit();
    }
}

/// Checks the tangent against the derivative of the stress at `x`: central difference, or,
/// when the one-sided slopes differ (a kink within `h`), one of them. `f` returns (stress,
/// tangent); it is evaluated at `x - h`, `x + h` and last at `x`, whose tangent is checked (a
/// material whose trial state follows the trial path, as `Series`, is then at `x`).
fn derivative_ok(
    f: &mut dyn FnMut(f64) -> (f64, f64),
    x: f64,
    h: f64,
    tol: f64,
) -> Result<(), String> {
    let (fm, fp) = (f(x - h).0, f(x + h).0);
    let (f0, k) = f(x);
    let central = (fp - fm) / (2.0 * h);
    let (left, right) = ((f0 - fm) / h, (fp - f0) / h);
    let close = |a: f64| (a - k).abs() <= tol;
    if close(central) || ((left - right).abs() > tol && (close(left) || close(right))) {
        Ok(())
    } else {
        Err(format!(
            "tangent {k} vs central {central} (left {left}, right {right}) at {x}"
        ))
    }
}

proptest! {
    #[test]
    fn tangent_equals_finite_difference(
        history in prop::collection::vec(-4.0f64..4.0, 0..6),
        x in -4.0f64..4.0,
        rate in prop_oneof![-1.0f64..-1e-3, 1e-3f64..1.0],
    ) {
        for mut c in cases() {
            let m = c.material.as_mut();
            drive(m, &history, c.strain, rate);
            let eps = x * c.strain;
            let tol = 1e-6 * c.stiffness;
            let h = 1e-8 * c.strain;
            if c.secant {
                let (e0, s0, k0) = (m.strain(), m.stress(), m.tangent());
                m.set_trial(eps, rate).unwrap();
                // A failed material keeps zero stress and its last tangent (OpenSees).
                let failed = m.stress() == 0.0 && s0 == 0.0 && m.tangent() == k0;
                if eps != e0 && !failed {
                    let secant = (m.stress() - s0) / (eps - e0);
                    let k = if secant == 0.0 { 1e-6 } else { secant };
                    prop_assert!((m.tangent() - k).abs() <= 1e-9 * c.stiffness, "{}: tangent {} vs secant {}", c.name, m.tangent(), k);
                }
                continue;
            }
            if !c.derivative {
                continue;
            }
            // Warm-up trials around `eps` (a no-op for path-independent trials).
            for e in [eps, eps + 0.5 * h, eps - 0.5 * h] {
                m.set_trial(e, rate).unwrap();
            }
            let mut f = |e: f64| { m.set_trial(e, rate).unwrap(); (m.stress(), m.tangent()) };
            derivative_ok(&mut f, eps, h, tol).map_err(|e| TestCaseError::fail(format!("{}: {e}", c.name)))?;
            // Rate tangent against the derivative in the strain rate (away from zero rate).
            let m = c.material.as_mut();
            m.set_trial(eps, rate).unwrap();
            let c_rate = m.rate_tangent();
            let mut g = |v: f64| { m.set_trial(eps, v).unwrap(); (m.stress(), c_rate) };
            let tol_rate = 1e-6 * c_rate.abs().max(1e-3 * c.stiffness);
            derivative_ok(&mut g, rate, 1e-7 * rate.abs(), tol_rate).map_err(|e| TestCaseError::fail(format!("{} (rate): {e}", c.name)))?;
        }
    }

    #[test]
    fn revert_restores_committed_state(
        history in prop::collection::vec(-4.0f64..4.0, 1..6),
        x in -4.0f64..4.0,
        y in -4.0f64..4.0,
        rate in -1.0f64..1.0,
    ) {
        for mut c in cases() {
            let m = c.material.as_mut();
            drive(m, &history, c.strain, rate);
            let committed = (m.strain(), m.stress(), m.tangent());
            m.set_trial(x * c.strain, rate).unwrap();
            let first = (m.stress(), m.tangent(), m.rate_tangent());
            m.revert();
            prop_assert_eq!((m.strain(), m.stress(), m.tangent()), committed, "{} after revert", c.name);
            m.set_trial(y * c.strain, -rate).unwrap();
            m.revert();
            m.set_trial(x * c.strain, rate).unwrap();
            prop_assert_eq!((m.stress(), m.tangent(), m.rate_tangent()), first, "{} repeated trial", c.name);
        }
    }

    #[test]
    fn revert_to_start_gives_virgin_response(
        history in prop::collection::vec(-4.0f64..4.0, 0..6),
        probe in prop::collection::vec(-4.0f64..4.0, 1..6),
        rate in -1.0f64..1.0,
    ) {
        for (mut used, virgin) in cases().into_iter().zip(cases()) {
            let m = used.material.as_mut();
            drive(m, &history, used.strain, rate);
            m.revert_to_start();
            let mut fresh = virgin.material;
            prop_assert_eq!(m.stress(), fresh.stress(), "{} virgin stress", used.name);
            prop_assert_eq!(m.tangent(), fresh.tangent(), "{} virgin tangent", used.name);
            for &p in &probe {
                m.set_trial(p * used.strain, rate).unwrap();
                fresh.set_trial(p * used.strain, rate).unwrap();
                prop_assert_eq!((m.stress(), m.tangent()), (fresh.stress(), fresh.tangent()), "{}", used.name);
                m.commit();
                fresh.commit();
            }
        }
    }
}

/// The material's history written by `save_state` and read back into `into`.
fn transfer(from: &dyn UniaxialMaterial, into: &mut dyn UniaxialMaterial) {
    let mut w = seisfe_kernel::snapshot::StateWriter::new();
    from.save_state(&mut w).unwrap();
    let bytes = w.into_bytes();
    let mut r = seisfe_kernel::snapshot::StateReader::new(&bytes, from.type_name());
    into.restore_state(&mut r).unwrap();
    r.finish().unwrap();
}

/// Bits of the trial response, so that `-0.0` and `0.0` (and NaN payloads) differ.
fn bits(m: &dyn UniaxialMaterial) -> [u64; 4] {
    [m.strain(), m.stress(), m.tangent(), m.rate_tangent()].map(f64::to_bits)
}

proptest! {
    /// A checkpoint of every material: a virgin copy given the saved history (after a
    /// committed step and after an uncommitted trial) then answers every later trial and
    /// commit bit for bit as the original.
    #[test]
    fn restored_state_continues_bit_for_bit(
        history in prop::collection::vec(-4.0f64..4.0, 1..8),
        trial in -4.0f64..4.0,
        after in prop::collection::vec(-4.0f64..4.0, 1..8),
        rate in -1.0f64..1.0,
    ) {
        for (mut c, virgin) in cases().into_iter().zip(cases()) {
            let m = c.material.as_mut();
            drive(m, &history, c.strain, rate);
            let mut copy = virgin.material;
            // an uncommitted trial is kept too (the state at any point, not only at commits)
            m.set_trial(trial * c.strain, rate).unwrap();
            transfer(m, copy.as_mut());
            prop_assert_eq!(bits(copy.as_ref()), bits(m), "{} restored", c.name);
            for &e in &after {
                let (a, b) = (m.set_trial(e * c.strain, -rate), copy.set_trial(e * c.strain, -rate));
                prop_assert_eq!(a.is_ok(), b.is_ok(), "{}", c.name);
                prop_assert_eq!(bits(copy.as_ref()), bits(m), "{} trial {}", c.name, e);
                m.commit();
                copy.commit();
            }
            m.revert();
            copy.revert();
            prop_assert_eq!(bits(copy.as_ref()), bits(m), "{} revert", c.name);
        }
    }
}

/// A material outside the library that does not implement checkpoints is refused by name.
#[test]
fn a_material_without_state_support_refuses() {
    #[derive(Clone, Debug)]
    struct Plain;
    impl UniaxialMaterial for Plain {
        fn type_name(&self) -> &'static str {
            "PlainTestMaterial"
        }
        fn set_trial(&mut self, _: f64, _: f64) -> Result<(), seisfe_kernel::MaterialError> {
            Ok(())
        }
        fn strain(&self) -> f64 {
            0.0
        }
        fn stress(&self) -> f64 {
            0.0
        }
        fn tangent(&self) -> f64 {
            1.0
        }
        fn initial_tangent(&self) -> f64 {
            1.0
        }
        fn commit(&mut self) {}
        fn revert(&mut self) {}
        fn revert_to_start(&mut self) {}
    }
    let mut w = seisfe_kernel::snapshot::StateWriter::new();
    let e = Plain.save_state(&mut w).unwrap_err();
    assert!(e.to_string().contains("PlainTestMaterial"), "{e}");
}
