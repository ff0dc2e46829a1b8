//! Checkpoints of elements ([`seisfe_kernel::snapshot`]): a virgin copy given the saved
//! state of an element after a random committed path answers every later trial bit for
//! bit as the original (forces and tangents), for the elements whose state the CLI tests
//! (`cli/tests/checkpoint_resume.rs`) do not reach through a script: the impact-rocking
//! element, and the 3D corotational transformation of an elastic beam.

mod common;

use common::*;
use proptest::prelude::*;
use seisfe_elements::{
    ElasticSection3d, GeomTransf, ImpactRockingParams, LineMass, Truss, TrussGeometry,
    ZeroLengthImpactRocking,
};
use seisfe_kernel::snapshot::{StateReader, StateWriter};
use seisfe_kernel::{Element, NodeIdx};

const N2: [NodeIdx; 2] = [NodeIdx(0), NodeIdx(1)];

/// Element `kind`, and the scale of its displacements.
fn element(kind: usize) -> (Box<dyn Element>, f64) {
    match kind {
        0 => {
            let p = ImpactRockingParams {
                m_b: 0.0,
                m_r: 10.0,
                b: 1.7,
                h: 6.8,
                r_er: 0.75,
                r_el: 0.75,
                cp: 1300.0,
                thetadot_min: 0.01,
                g: 9.81,
            };
            let x = [0.0, 0.0];
            let e = ZeroLengthImpactRocking::new(&N2, &[&x, &x], 2, p).unwrap();
            (Box::new(e), 0.05)
        }
        1 => {
            let sec = ElasticSection3d {
                e: 2.0e4,
                a: 0.3,
                iz: 4.0e-3,
                iy: 2.5e-3,
                g: 8.0e3,
                j: 1.5e-3,
            };
            let e = beam_3d(
                [0.0; 3],
                [0.6, 0.0, 0.8],
                GeomTransf::Corotational,
                [0.0, 1.0, 0.0],
                sec,
            );
            (Box::new(e), 0.2)
        }
        3 => {
            // forceBeamColumnCBDI (its `fresh` flag travels with the state).
            let sec = seisfe_materials::ElasticSection2d::new(2.0e7, 0.1, 1.0e-3).unwrap();
            let integ = seisfe_elements::BeamIntegration::lobatto(5).unwrap();
            let c: [&[f64]; 2] = [&[0.0, 0.0], &[0.6, 2.8]];
            let e = seisfe_elements::ForceBeamColumn::new_2d(
                &N2,
                &c,
                2,
                vec![Box::new(sec)],
                &integ,
                GeomTransf::PDelta,
            )
            .and_then(|e| e.with_cbdi(&integ))
            .unwrap();
            (Box::new(e), 1e-3)
        }
        _ => {
            let steel = seisfe_materials::Steel02::new(0.3, 200.0, 0.02).unwrap();
            let c: [&[f64]; 2] = [&[0.0, 0.0, 0.0], &[0.6, 0.0, 0.8]];
            let e = Truss::new(
                &N2,
                &c,
                3,
                0.01,
                Box::new(steel),
                TrussGeometry::Corotational,
                LineMass::None,
            )
            .unwrap();
            (Box::new(e), 0.01)
        }
    }
}

fn bits(e: &dyn Element) -> Vec<u64> {
    let k = tangent(e);
    let kv = (0..k.nrows()).flat_map(|i| (0..k.ncols()).map(move |j| (i, j)));
    e.resisting_force()
        .iter()
        .copied()
        .chain(kv.map(|(i, j)| k[(i, j)]))
        .map(f64::to_bits)
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn restored_element_continues_bit_for_bit(
        kind in 0..4usize,
        before in prop::collection::vec(prop::collection::vec(-1.0..1.0_f64, 12), 1..6),
        after in prop::collection::vec(prop::collection::vec(-1.0..1.0_f64, 12), 1..6),
    ) {
        let (mut a, scale) = element(kind);
        let (mut b, _) = element(kind);
        let n = a.num_dof();
        let step = |e: &mut dyn Element, u: &[f64]| {
            let u: Vec<f64> = u[..n].iter().map(|x| x * scale).collect();
            let v: Vec<f64> = u.iter().map(|x| 10.0 * x).collect();
            update(e, &u, &v);
            e.commit().unwrap();
        };
        for u in &before {
            step(a.as_mut(), u);
        }
        let mut w = StateWriter::new();
        a.save_state(&mut w).unwrap();
        let bytes = w.into_bytes();
        let mut r = StateReader::new(&bytes, a.type_name());
        b.restore_state(&mut r).unwrap();
        r.finish().unwrap();
        prop_assert_eq!(bits(b.as_ref()), bits(a.as_ref()));
        for u in &after {
            step(a.as_mut(), u);
            step(b.as_mut(), u);
            prop_assert_eq!(bits(b.as_ref()), bits(a.as_ref()));
        }
    }
}
