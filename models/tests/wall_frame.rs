//! The 9-story wall-frame of Section 5.4: loads against Appendix A.3's hand numbers, the
//! member design against ACI 318 / ASCE 7 (axial strength, drift under A.3's equivalent
//! lateral forces), gravity equilibrium, and the fault-normal records.

use seisfe_kernel::{Analysis, LinearSeries, LoadPattern};
use seisfe_models::wall_frame::{
    column_loads, live_load_reduction, table_5_5, table_5_5_motion, Base, RcMember, RockingBase,
    WallFrame, WallFrameParams,
};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{LoadControl, Newton, NormTest};

#[test]
fn live_load_reduction_gives_appendix_a3s_23_1_psf() {
    // A.3: 50 psf (0.25 + 15 / sqrt(4 x 1250)) = 23.1 psf
    assert!((50.0 * live_load_reduction(4.0, 1250.0) - 23.1).abs() < 0.05);
    assert_eq!(live_load_reduction(4.0, 90.0), 1.0);
}

#[test]
fn column_tributary_loads() {
    let p = WallFrameParams::default();
    // 135 psf on 25 ft x 12.5 ft and 25 ft x 25 ft
    let (d_ext, l_ext) = column_loads(&p, 0);
    let (d_int, l_int) = column_loads(&p, 2);
    assert!((d_ext - 0.135 * 312.5).abs() < 1e-9);
    assert!((d_int - 0.135 * 625.0).abs() < 1e-9);
    // 50 psf x (0.25 + 15 / sqrt(4 A_T))
    assert!((l_ext - 0.05 * (0.25 + 15.0 / 1250f64.sqrt()) * 312.5).abs() < 1e-9);
    assert!((l_int - 0.05 * 0.55 * 625.0).abs() < 1e-9);
}

/// ACI 318-11 Eq. 10-2 with tied columns: `φ P_n,max = 0.80 φ (0.85 f'c (A_g - A_st) + f_y A_st)`,
/// `φ = 0.65`, f'c = 5 ksi (Table 5.4's unconfined), f_y = 65 ksi (Table 5.3).
fn phi_pn_max(m: &RcMember) -> f64 {
    let ast = m.steel_area();
    0.8 * 0.65 * (0.85 * 5.0 * (m.gross_area() - ast) + 65.0 * ast)
}

#[test]
fn columns_carry_the_factored_gravity_load() {
    let p = WallFrameParams::default();
    for (line, member) in [(0, &p.exterior_column), (2, &p.interior_column)] {
        let (d, l) = column_loads(&p, line);
        let pu = p.stories as f64 * (1.2 * d + 1.6 * l);
        assert!(
            pu < phi_pn_max(member),
            "line {line}: Pu {pu} vs {}",
            phi_pn_max(member)
        );
        let rho = member.steel_area() / member.gross_area();
        assert!((0.01..=0.06).contains(&rho), "ACI 21.6.3.1: rho = {rho}");
    }
}

#[test]
fn gravity_is_in_equilibrium_with_the_base_reactions() {
    for base in [Base::Fixed, Base::Rocking(RockingBase::default())] {
        let p = WallFrameParams {
            base,
            ..WallFrameParams::default()
        };
        let wf = WallFrame::build(&p).unwrap();
        let mut total = 0.0;
        for line in 0..=p.bays {
            let (d, l) = column_loads(&p, line);
            total += p.stories as f64 * (d + p.live_factor * l);
        }
        total += p.stories as f64 * (p.wall_dead + p.live_factor * p.wall_live);
        let mut reactions = 0.0;
        for line in 0..=p.bays {
            reactions += wf
                .domain
                .node_reaction(WallFrame::column_node(line, 0), 1)
                .unwrap();
        }
        reactions += wf.domain.node_reaction(WallFrame::wall_node(0), 1).unwrap();
        assert!(
            ((reactions - total) / total).abs() < 1e-6,
            "{base:?}: reactions {reactions} vs loads {total}"
        );
    }
}

#[test]
fn rocking_base_has_the_fixed_base_periods_before_uplift() {
    let fixed = WallFrame::build(&WallFrameParams::default()).unwrap();
    let rocking = WallFrame::build(&WallFrameParams {
        base: Base::Rocking(RockingBase::default()),
        ..WallFrameParams::default()
    })
    .unwrap();
    // the rigid-plastic spring (theta_y = 1e-5) holds the base; only the rotational mass
    // dI_o of the rocking block differs
    let rel = (rocking.periods[0] - fixed.periods[0]) / fixed.periods[0];
    assert!(
        rel.abs() < 0.02,
        "T1 {} vs {}",
        rocking.periods[0],
        fixed.periods[0]
    );
}

#[test]
fn drift_under_appendix_a3_equivalent_lateral_forces_meets_asce_7() {
    // A.3's F_x (kip) for W = 4965 kip and C_s = 0.143, scaled to this model's seismic weight
    let fx = [14.0, 29.0, 45.0, 61.0, 78.0, 95.0, 112.0, 130.0, 147.0];
    let p = WallFrameParams::default();
    let mut wf = WallFrame::build(&p).unwrap();
    let mut w = 0.0;
    for line in 0..=p.bays {
        w += p.stories as f64 * column_loads(&p, line).0;
    }
    w += p.stories as f64 * p.wall_dead;
    // ASCE 7-10 12.8.6.2: drift forces from the computed period, C_s = S_D1 / (T R / I)
    // (S_D1 = 0.9 g, R = 7), not above A.3's 0.143, not below 0.5 S_1 / (R / I) = 0.064
    let cs = (0.9 / (wf.periods[0] * 7.0)).clamp(0.064, 0.143);
    let scale = w / 4965.0 * cs / 0.143;
    let d = &mut wf.domain;
    let loads = (1..=p.stories)
        .map(|k| d.nodal_load(WallFrame::column_node(0, k), &[fx[k - 1] * scale, 0.0, 0.0]))
        .collect::<Result<Vec<_>, _>>()
        .unwrap();
    d.add_pattern(LoadPattern::Plain {
        tag: 7,
        series: Box::new(LinearSeries(1.0)),
        loads,
        constant: None,
    })
    .unwrap();
    let mut an = Analysis::new(seisfe_kernel::AnalysisSetup::new(
        Box::new(LoadControl::new(0.1).unwrap()),
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-8, 50).unwrap()),
        Box::new(DenseLu::new()),
    ));
    an.analyze(d, 10, 0.0, &mut []).unwrap();
    let mut worst = 0.0f64;
    let mut below = 0.0;
    for k in 1..=p.stories {
        let u = d.node_disp(WallFrame::column_node(p.bays, k), 0).unwrap();
        worst = worst.max((u - below) / p.story_height);
        below = u;
    }
    // ASCE 7-10 12.8.6 and Table 12.12-1: Cd = 5.5 (dual system, special RC walls with SMF),
    // I_e = 1, limit 0.020 h_sx
    assert!(5.5 * worst <= 0.020, "Cd x drift = {}", 5.5 * worst);
    assert!(worst > 0.0);
}

#[test]
fn table_5_5_motions_at_hand() {
    let Ok(_) = seisfe_motions::data::data_path("ground_motions/MANIFEST.csv") else {
        return;
    };
    let mut at_hand = 0;
    for rec in table_5_5() {
        if let Some((gm, angle)) = table_5_5_motion(&rec).unwrap() {
            at_hand += 1;
            assert!(gm.npts() > 100);
            assert!((0.0..=90.0).contains(&angle));
            if rec.files.len() == 2 {
                assert_eq!(angle, 0.0);
            }
        } else {
            assert!(rec.note.starts_with("missing"), "row {}", rec.no);
        }
    }
    assert_eq!(at_hand, 11);
}
