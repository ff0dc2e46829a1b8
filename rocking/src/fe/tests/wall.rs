//! The builders' generalisations for the rocking wall of Section 5.3: a column of
//! force-based beam-columns ([`ColumnBeams::Force`]), the uniform body and the two pivots
//! of the impact model, the augmented DRB of a block, Newmark's `γ`.

use super::{max_abs_diff, peak};
use crate::fe::{
    ColumnBeams, DeformableRockingBody, HalfSpace, ImpactBody, ImpactRockingColumn, SpringModel,
    TransientOptions,
};
use crate::rigid::{rock, BlockState, RigidBlock};
use crate::RockingOptions;
use seisfe_elements::{BeamIntegration, GeomTransf, ImpactRockingParams};
use seisfe_kernel::{Section, TrigSeries};
use seisfe_motions::pulses::TypeA;
use seisfe_motions::G;

/// The 8 m block of Fig. 4.15 (`tan α = 0.25`, 40 t) and its Type-A pulse 0.45 g, 1 s.
fn block() -> RigidBlock {
    RigidBlock::new(1.0, 4.0).unwrap()
}
const PULSE: (f64, f64) = (0.45 * G, 1.0);

fn pulse() -> Box<TrigSeries> {
    Box::new(TrigSeries::new(0.0, PULSE.1, PULSE.1, PULSE.0).unwrap())
}

/// A linear elastic section is integrated exactly by a force-based element: the SM with
/// force-based beams of the elastic section (`E A`, `E I`) gives the SM with elastic beams.
#[test]
fn force_based_column_of_an_elastic_section_equals_the_elastic_column() {
    let sm = SpringModel::new(block(), 40.0).unwrap();
    let s = sm.section;
    let section = seisfe_materials::ElasticSection2d::new(s.e, s.a, s.iz).unwrap();
    let force = ColumnBeams::Force {
        section: Box::new(section) as Box<dyn Section>,
        integration: BeamIntegration::lobatto(3).unwrap(),
        transf: GeomTransf::Corotational,
    };
    let opts = TransientOptions::new(1e-3, 3.0);
    let a = sm.build().unwrap().run(pulse(), &opts).unwrap();
    let b = sm.build_with(&force).unwrap().run(pulse(), &opts).unwrap();
    let d = max_abs_diff(&a.theta, &b.theta);
    assert!(peak(&a.theta) > 0.1 * block().slenderness());
    assert!(d < 1e-6 * peak(&a.theta), "{d}");
}

/// The impact column with a uniform body `2b x 2h` has the block's inertia about its pivot:
/// it rocks as the analytical block under the Fig. 4.15 pulse up to the block's first
/// impact (within 1 % of the peak there; the impacts themselves are modelled differently).
#[test]
fn uniform_impact_column_rocks_as_the_block() {
    let blk = block();
    let (b, h) = (blk.b(), blk.h());
    let mut col = ImpactRockingColumn::new(ImpactRockingParams {
        m_b: 0.0,
        m_r: 40.0,
        b,
        h,
        r_er: 1.0,
        r_el: 1.0,
        cp: 0.0,
        thetadot_min: 0.0,
        g: G,
    });
    col.body = ImpactBody::Uniform;
    // lumped masses: the inertia of the line exceeds the continuous one by ~1/(2 nel²)
    col.nel = 20;
    col.section.e = 3e10;
    let t_end = 3.0;
    let fe = col
        .build()
        .unwrap()
        .run(pulse(), &TransientOptions::new(1e-3, t_end))
        .unwrap();
    let an = rock(
        &blk.with_restitution(1.0).unwrap(),
        &TypeA::new(PULSE.0, PULSE.1).unwrap(),
        &BlockState::at_rest(0.0),
        &RockingOptions::new(t_end).with_breakpoints(&[PULSE.1]),
    )
    .unwrap();
    let stride = ((an.t[1] - an.t[0]) / 1e-3).round() as usize;
    let t1 = an.impacts[0].t;
    let n = an.t.iter().take_while(|&&t| t <= t1).count();
    let fe_theta: Vec<f64> = fe.theta.iter().step_by(stride).take(n).copied().collect();
    let d = max_abs_diff(&fe_theta, &an.theta[..n]);
    let p = peak(&an.theta[..n]);
    assert!(p > 0.05 * blk.slenderness(), "{p}");
    assert!(d < 0.01 * p, "{d} vs peak {p} up to {t1} s");
}

/// Two elements, one per pivot, with the same `r` are the single element with both
/// factors: same rotation; the right pivot's element acts only on impacts that close
/// `θ > 0` (moment against `θ̇ < 0`, i.e. OpenSees moment `+`... recorded as `M`), the left
/// one only on the others, and the two moments never act at once here.
#[test]
fn two_pivot_elements_equal_one_element_with_both_factors() {
    // the Fig. 4.36 column
    let one = super::impact::fig436();
    let two = ImpactRockingColumn {
        two_pivots: true,
        ..one
    };
    let (ap, tp) = (0.4514 * G, 1.0);
    let run = |c: &ImpactRockingColumn| {
        c.build()
            .unwrap()
            .run(
                Box::new(TrigSeries::new(0.0, tp, tp, ap).unwrap()),
                &TransientOptions::new(1e-3, 5.0),
            )
            .unwrap()
    };
    let (a, b) = (run(&one), run(&two));
    assert!(max_abs_diff(&a.theta, &b.theta) < 1e-9 * peak(&a.theta));
    let (mut right, mut left) = (0, 0);
    for (k, (r, l)) in b.interface_force.iter().zip(&b.recorded_force).enumerate() {
        let (mr, ml) = (r[0], l[0]);
        assert!(mr == 0.0 || ml == 0.0, "both pivots act at step {k}");
        // the sum is the single element's moment
        assert!((mr + ml - a.interface_force[k][0]).abs() <= 1e-9 * mr.abs().max(ml.abs()));
        right += usize::from(mr != 0.0);
        left += usize::from(ml != 0.0);
    }
    assert!(right > 0 && left > 0, "{right} {left}");
}

/// The augmented DRB of a block settles after gravity by the weight on the fibers
/// (`E_f 2b t`) plus the weight on the Gazetas vertical spring of the `2b x t` base.
#[test]
fn augmented_drb_of_a_block_settles_on_contact_and_soil() {
    let mut drb = DeformableRockingBody::new(block(), 40.0).unwrap();
    let soil = HalfSpace::new(2.5, 1000.0, 0.3).unwrap();
    drb.support = Some(soil);
    let m = drb.build().unwrap();
    let w = 40.0 * G;
    let (b, t) = (block().b(), drb.thickness);
    let kv = soil.rectangular(b, 0.5 * t).unwrap().k_v;
    let expected = -w / (drb.e_f * 2.0 * b * t) - w / kv;
    let v = m.domain.node_disp(m.base, 1).unwrap();
    assert!((v / expected - 1.0).abs() < 1e-6, "{v} vs {expected}");
}

/// `newmark_gamma = 1/2` is the average acceleration method of the default; `γ = 1` damps
/// the high modes: the quasi-rigid SM's rotation history stays close (within 5 % of the
/// peak before the first impact at 1.6 s) while differing from the undamped one.
#[test]
fn newmark_gamma_default_and_dissipative() {
    let sm = SpringModel::new(block(), 40.0).unwrap();
    let mut opts = TransientOptions::new(1e-3, 1.5);
    let a = sm.build().unwrap().run(pulse(), &opts).unwrap();
    opts.newmark_gamma = 0.5;
    let b = sm.build().unwrap().run(pulse(), &opts).unwrap();
    assert_eq!(a.theta, b.theta);
    opts.newmark_gamma = 1.0;
    let c = sm.build().unwrap().run(pulse(), &opts).unwrap();
    let d = max_abs_diff(&a.theta, &c.theta);
    assert!(d > 0.0 && d < 0.05 * peak(&a.theta), "{d}");
}
