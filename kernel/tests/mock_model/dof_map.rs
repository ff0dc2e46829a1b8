//! DOF numbering with single- and multi-point constraints, against the map worked out by
//! hand from the constraint definitions.

use crate::mocks::Linear;
use seisfe_kernel::dof_map::DofMap;
use seisfe_kernel::{Assembler, Domain, ModelError, MpConstraint, NodeIdx, NodeTag, Numberer};

/// Four nodes with 2 DOFs: node 1 fixed, node 2 fixed in y, node 3's x made equal to node
/// 2's (`equalDOF 2 3 1`), node 4 free. Flat DOFs: node n DOF d is `2 (n - 1) + d`.
fn constrained_square() -> Domain {
    let mut d = Domain::new(2, 2).unwrap();
    for (tag, xy) in [
        (1, [0.0, 0.0]),
        (2, [1.0, 0.0]),
        (3, [1.0, 1.0]),
        (4, [0.0, 1.0]),
    ] {
        d.add_node(NodeTag(tag), &xy).unwrap();
    }
    d.fix(NodeTag(1), &[true, true]).unwrap();
    d.fix(NodeTag(2), &[false, true]).unwrap();
    d.equal_dof(NodeTag(2), NodeTag(3), &[1]).unwrap();
    d
}

#[test]
fn plain_numbering_with_fix_and_equal_dof() {
    let map = DofMap::build(&constrained_square(), &[], Numberer::Plain).unwrap();
    // 8 DOFs - 3 fixed - 1 constrained; free DOFs numbered in node order: 2 (node 2 x),
    // 5 (node 3 y), 6 and 7 (node 4)
    assert_eq!(map.neq, 4);
    assert_eq!(map.ndofs(), 8);
    assert_eq!(map.eq_owner, vec![2, 5, 6, 7]);
    let eq: Vec<Vec<(usize, f64)>> = (0..8).map(|i| map.eq_terms(i).to_vec()).collect();
    let one = |e| vec![(e, 1.0)];
    assert_eq!(
        eq,
        vec![
            vec![],
            vec![],
            one(0),
            vec![],
            one(0),
            one(1),
            one(2),
            one(3)
        ]
    );
    // the fixed DOFs are the prescribed values 0, 1, 2 in the order they were fixed
    let sp: Vec<Vec<(usize, f64)>> = (0..8).map(|i| map.sp_terms(i).to_vec()).collect();
    assert_eq!(
        sp,
        vec![
            one(0),
            one(1),
            vec![],
            one(2),
            vec![],
            vec![],
            vec![],
            vec![]
        ]
    );
    assert_eq!(map.dof_node[4], (NodeIdx(2), 0));
    assert_eq!(map.equation_of(3), None);
    // node 3 x is unknown 0 itself
    assert_eq!(map.equation_of(4), Some(0));

    // u = T U + S up
    let mut u = vec![0.0; 8];
    map.expand(&[10.0, 20.0, 30.0, 40.0], &[-1.0, -2.0, -3.0], &mut u);
    assert_eq!(u, vec![-1.0, -2.0, 10.0, -3.0, 10.0, 20.0, 30.0, 40.0]);
    // T^T f: node 2 x and node 3 x add up on unknown 0; fixed DOFs drop out
    let f: Vec<f64> = (1..=8).map(f64::from).collect();
    let mut r = vec![0.0; 4];
    map.project(&f, &mut r);
    assert_eq!(r, vec![3.0 + 5.0, 6.0, 7.0, 8.0]);
}

#[test]
fn rigid_link_beam_is_small_rotation_kinematics() {
    // retained node at (0, 0), constrained at (2, 1): u2 = u1 - 1 theta1, v2 = v1 + 2 theta1,
    // theta2 = theta1
    let mut d = Domain::new(2, 3).unwrap();
    let a = d.add_node(NodeTag(1), &[0.0, 0.0]).unwrap();
    let b = d.add_node(NodeTag(2), &[2.0, 1.0]).unwrap();
    d.add_mp(MpConstraint::RigidLink {
        beam: true,
        retained: a,
        constrained: b,
    })
    .unwrap();
    let map = DofMap::build(&d, &[], Numberer::Plain).unwrap();
    assert_eq!(map.neq, 3);
    let sorted = |i| {
        let mut t = map.eq_terms(i).to_vec();
        t.sort_by_key(|x| x.0);
        t
    };
    assert_eq!(sorted(3), vec![(0, 1.0), (2, -1.0)]);
    assert_eq!(sorted(4), vec![(1, 1.0), (2, 2.0)]);
    assert_eq!(sorted(5), vec![(2, 1.0)]);
    let mut u = vec![0.0; 6];
    map.expand(&[0.1, 0.2, 0.01], &[], &mut u);
    let expected = [0.1, 0.2, 0.01, 0.1 - 0.01, 0.2 + 0.02, 0.01];
    for (x, e) in u.iter().zip(expected) {
        assert!((x - e).abs() < 1e-15, "{u:?}");
    }
}

fn reason(e: ModelError) -> String {
    match e {
        ModelError::Invalid { reason, .. } => reason,
        other => panic!("expected ModelError::Invalid, got {other:?}"),
    }
}

#[test]
fn conflicting_constraints_are_typed_errors() {
    // fixed and constrained
    let mut d = constrained_square();
    d.fix(NodeTag(3), &[true]).unwrap();
    let e = DofMap::build(&d, &[], Numberer::Plain).unwrap_err();
    assert!(reason(e).contains("both fixed and constrained"));
    // constrained twice
    let mut d = constrained_square();
    d.equal_dof(NodeTag(4), NodeTag(3), &[1]).unwrap();
    let e = DofMap::build(&d, &[], Numberer::Plain).unwrap_err();
    assert!(reason(e).contains("two multi-point constraints"));
    // a chain: node 3 x is constrained to node 2 and retained by node 4
    let mut d = constrained_square();
    d.equal_dof(NodeTag(3), NodeTag(4), &[1]).unwrap();
    let e = DofMap::build(&d, &[], Numberer::Plain).unwrap_err();
    assert!(reason(e).contains("chains are not supported"));
    // DOF out of range, 1-based in the message as the user wrote it
    let mut d = constrained_square();
    let e = d.equal_dof(NodeTag(2), NodeTag(4), &[3]).unwrap_err();
    assert_eq!(
        e,
        ModelError::DofOutOfRange {
            node: NodeTag(4),
            dof: 3,
            ndf: 2
        }
    );
}

/// Largest `|row - col|` of the stored entries.
fn bandwidth(asm: &Assembler) -> usize {
    let p = &asm.pattern;
    (0..p.n)
        .flat_map(|c| (p.col_ptr[c]..p.col_ptr[c + 1]).map(move |k| (c, k)))
        .map(|(c, k)| p.row_idx[k].abs_diff(c))
        .max()
        .unwrap_or(0)
}

#[test]
fn rcm_numbers_a_scrambled_chain_with_bandwidth_one() {
    // a chain of springs along x whose nodes are created out of order: node i sits at x = i,
    // springs join x = i and x = i + 1
    let order = [0, 7, 3, 9, 1, 5, 8, 2, 6, 4];
    let mut d = Domain::new(1, 1).unwrap();
    for &i in &order {
        d.add_node(NodeTag(i), &[f64::from(i)]).unwrap();
    }
    d.fix(NodeTag(0), &[true]).unwrap();
    for i in 0..9 {
        let a = d.node_idx(NodeTag(i), "test").unwrap();
        let b = d.node_idx(NodeTag(i + 1), "test").unwrap();
        d.add_element(
            seisfe_kernel::EleTag(i),
            Box::new(Linear::spring([a, b], 1.0)),
        )
        .unwrap();
    }
    let plain = Assembler::new(&d, Numberer::Plain).unwrap();
    let rcm = Assembler::new(&d, Numberer::Rcm).unwrap();
    assert_eq!(plain.dofs.neq, 9);
    assert_eq!(rcm.dofs.neq, 9);
    // a path graph has a numbering of bandwidth 1 and RCM finds it; node order does not
    assert!(bandwidth(&plain) > 1);
    assert_eq!(bandwidth(&rcm), 1);
    // the same 9 unknowns (the free DOFs), renumbered
    let mut a = plain.dofs.eq_owner.clone();
    let mut b = rcm.dofs.eq_owner.clone();
    a.sort_unstable();
    b.sort_unstable();
    assert_eq!(a, b);
    // and each DOF maps to its own owner's equation
    for i in 0..rcm.dofs.ndofs() {
        if let Some(eq) = rcm.dofs.equation_of(i) {
            assert_eq!(rcm.dofs.eq_owner[eq], i);
        }
    }
}
