//! A 3D frame with rigid diaphragms and equalDOF: reactions balance the applied loads, and
#![allow(clippy::needless_range_loop)] // dense matrix loops read as the formulas
//! the modes equal those of the unconstrained model reduced by a constraint matrix T built
//! by hand (K_r = T^T K T, M_r = T^T M T).

use seisfe::elements::{ElasticBeamColumn, ElasticSection3d, GeomTransf, LineMass};
use seisfe::kernel::assembler::EvalContext;
use seisfe::kernel::{Assembler, MpConstraint, TangentCoefficients};
use seisfe::kernel::{EigenSolver, SparsityPattern};
use seisfe::prelude::*;
use seisfe::solvers::eigen::DenseGeneralizedEigen;

const H: f64 = 3.5;
const SPAN: f64 = 6.0;
const CORNERS: [(f64, f64); 4] = [(0.0, 0.0), (SPAN, 0.0), (SPAN, SPAN), (0.0, SPAN)];
const CENTRE: (f64, f64) = (SPAN / 2.0, SPAN / 2.0);

fn corner(floor: u32, c: usize) -> NodeTag {
    NodeTag(10 * floor + c as u32)
}
fn master(floor: u32) -> NodeTag {
    NodeTag(100 + floor)
}
const EXTRA: NodeTag = NodeTag(200);
const TIP: NodeTag = NodeTag(201);

fn beam(d: &mut Domain, tag: u32, a: NodeTag, b: NodeTag, vecxz: [f64; 3]) {
    let tag = EleTag(tag);
    let (nodes, coords) = d.element_nodes(tag, &[a, b]).unwrap();
    let s = ElasticSection3d {
        e: 3.0e7,
        a: 0.16,
        iz: 2.1e-3,
        iy: 1.7e-3,
        g: 1.25e7,
        j: 3.6e-3,
    };
    let e = ElasticBeamColumn::new_3d(
        &nodes,
        &coords,
        3,
        s,
        GeomTransf::Linear,
        vecxz,
        LineMass::None,
    )
    .unwrap();
    d.add_element(tag, Box::new(e)).unwrap();
}

/// The frame; `constrained` adds the diaphragms and the equalDOF.
fn frame(constrained: bool) -> Domain {
    let mut d = Domain::new(3, 6).unwrap();
    for floor in 0..=2u32 {
        for (c, &(x, y)) in CORNERS.iter().enumerate() {
            let n = corner(floor, c);
            d.add_node(n, &[x, y, H * floor as f64]).unwrap();
            if floor == 0 {
                d.fix(n, &[true; 6]).unwrap();
            } else {
                d.set_mass(n, &[2.0, 2.0, 2.0, 0.0, 0.0, 0.0]).unwrap();
            }
        }
        if floor > 0 {
            let m = master(floor);
            d.add_node(m, &[CENTRE.0, CENTRE.1, H * floor as f64])
                .unwrap();
            d.set_mass(m, &[10.0, 10.0, 0.0, 0.0, 0.0, 60.0]).unwrap();
            d.fix(m, &[false, false, true, true, true, false]).unwrap();
        }
    }
    // a balcony: a node at the roof corner 0, attached by the diaphragm and by equalDOF
    d.add_node(EXTRA, &[0.0, 0.0, 2.0 * H]).unwrap();
    d.set_mass(EXTRA, &[1.5, 1.5, 1.5, 0.0, 0.0, 0.0]).unwrap();
    d.add_node(TIP, &[-2.0, 0.0, 2.0 * H]).unwrap();
    d.set_mass(TIP, &[0.8, 0.8, 0.8, 0.01, 0.01, 0.01]).unwrap();
    let mut tag = 1;
    for floor in 1..=2u32 {
        for c in 0..4 {
            beam(
                &mut d,
                tag,
                corner(floor - 1, c),
                corner(floor, c),
                [1.0, 0.0, 0.0],
            );
            tag += 1;
            beam(
                &mut d,
                tag,
                corner(floor, c),
                corner(floor, (c + 1) % 4),
                [0.0, 0.0, 1.0],
            );
            tag += 1;
        }
    }
    beam(&mut d, tag, EXTRA, TIP, [0.0, 0.0, 1.0]);
    if constrained {
        for floor in 1..=2u32 {
            let m = d.node_idx(master(floor), "test").unwrap();
            let mut slaves: Vec<_> = (0..4)
                .map(|c| d.node_idx(corner(floor, c), "test").unwrap())
                .collect();
            if floor == 2 {
                slaves.push(d.node_idx(EXTRA, "test").unwrap());
            }
            d.add_mp(MpConstraint::RigidDiaphragm {
                perp_dir: 2,
                retained: m,
                constrained: slaves,
            })
            .unwrap();
        }
        d.equal_dof(corner(2, 0), EXTRA, &[3, 4, 5]).unwrap();
    }
    d
}

fn setup(n: usize) -> AnalysisSetup {
    AnalysisSetup::new(
        Box::new(LoadControl::new(1.0).unwrap()),
        Box::new(Newton::default()),
        Box::new(NormTest::norm_unbalance(1e-8, 10).unwrap()),
        default_solver(n, false),
    )
}

#[test]
fn reactions_balance_the_applied_loads() {
    let mut d = frame(true);
    let loads = vec![
        d.nodal_load(master(1), &[12.0, -7.0, 0.0, 0.0, 0.0, 30.0])
            .unwrap(),
        d.nodal_load(master(2), &[20.0, 5.0, 0.0, 0.0, 0.0, -11.0])
            .unwrap(),
        d.nodal_load(TIP, &[0.0, 3.0, -9.0, 0.0, 0.0, 0.0]).unwrap(),
    ];
    let applied: Vec<(f64, f64, f64, [f64; 6])> = loads
        .iter()
        .map(|l| {
            let c = &d.node(l.node).coords;
            let mut v = [0.0; 6];
            v.copy_from_slice(&l.values);
            (c[0], c[1], c[2], v)
        })
        .collect();
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads,
        constant: None,
    })
    .unwrap();
    let mut an = Analysis::new(setup(60));
    an.step(&mut d, 0.0).unwrap();
    // global equilibrium: base reactions + applied loads = 0 (forces and moments about the origin)
    let mut total = [0.0f64; 6];
    let mut add = |x: f64, y: f64, z: f64, f: [f64; 6]| {
        for i in 0..3 {
            total[i] += f[i];
        }
        total[3] += f[3] + y * f[2] - z * f[1];
        total[4] += f[4] + z * f[0] - x * f[2];
        total[5] += f[5] + x * f[1] - y * f[0];
    };
    for &(x, y, z, f) in &applied {
        add(x, y, z, f);
    }
    for (c, &(x, y)) in CORNERS.iter().enumerate() {
        let mut r = [0.0; 6];
        for (k, rk) in r.iter_mut().enumerate() {
            *rk = d.node_reaction(corner(0, c), k).unwrap();
        }
        add(x, y, 0.0, r);
    }
    let scale = 20.0;
    for (k, t) in total.iter().enumerate() {
        assert!(
            t.abs() < 1e-9 * scale * 10.0,
            "equilibrium component {k}: {t}"
        );
    }
    // the diaphragm keeps the slab rigid in its plane: corner displacements follow the master
    let (um, vm, rz) = (
        d.node_disp(master(2), 0).unwrap(),
        d.node_disp(master(2), 1).unwrap(),
        d.node_disp(master(2), 5).unwrap(),
    );
    let (x, y) = CORNERS[2];
    let ux = d.node_disp(corner(2, 2), 0).unwrap();
    let uy = d.node_disp(corner(2, 2), 1).unwrap();
    assert!((ux - (um - (y - CENTRE.1) * rz)).abs() < 1e-14);
    assert!((uy - (vm + (x - CENTRE.0) * rz)).abs() < 1e-14);
    assert!(um.abs() > 1e-6);
}

/// Dense K and M of the unconstrained model, with the node DOF of each equation.
type Dense = Vec<Vec<f64>>;

fn unconstrained_matrices() -> (Dense, Dense, Vec<(NodeTag, usize)>) {
    let mut d = frame(false);
    let mut asm = Assembler::new(&d, Numberer::Plain).unwrap();
    let n = asm.dofs.neq;
    let z = vec![0.0; n];
    asm.set_trial(&d, &z, &z, &z, 0.0);
    asm.evaluate(
        &mut d,
        EvalContext {
            time: 0.0,
            dt: 0.0,
            dynamic: false,
        },
    )
    .unwrap();
    let mut kv = vec![0.0; asm.pattern.nnz()];
    let mut mv = vec![0.0; asm.pattern.nnz()];
    asm.assemble(&d, TangentCoefficients::STATIC, &mut kv);
    asm.assemble(
        &d,
        TangentCoefficients {
            stiffness: 0.0,
            damping: 0.0,
            mass: 1.0,
            initial_stiffness: false,
        },
        &mut mv,
    );
    let dense = |v: &[f64]| {
        let mut a = vec![vec![0.0; n]; n];
        for c in 0..n {
            for p in asm.pattern.col_ptr[c]..asm.pattern.col_ptr[c + 1] {
                a[asm.pattern.row_idx[p]][c] = v[p];
            }
        }
        a
    };
    let owners = (0..n)
        .map(|eq| {
            let (node, dof) = asm.dofs.dof_node[asm.dofs.eq_owner[eq]];
            (d.node(node).tag, dof)
        })
        .collect();
    (dense(&kv), dense(&mv), owners)
}

#[test]
fn periods_equal_those_of_the_hand_reduced_model() {
    let (k, m, owners) = unconstrained_matrices();
    let n = owners.len();
    // independent coordinates q: master ux, uy, rz; corner uz, rx, ry; tip all six
    let mut q: Vec<(NodeTag, usize)> = Vec::new();
    for floor in 1..=2 {
        q.extend([(master(floor), 0), (master(floor), 1), (master(floor), 5)]);
        for c in 0..4 {
            q.extend([
                (corner(floor, c), 2),
                (corner(floor, c), 3),
                (corner(floor, c), 4),
            ]);
        }
    }
    q.extend((0..6).map(|k| (TIP, k)));
    let qi = |t: NodeTag, k: usize| q.iter().position(|&e| e == (t, k)).unwrap();
    let nq = q.len();
    let mut t = vec![vec![0.0; nq]; n];
    for (row, &(node, dof)) in owners.iter().enumerate() {
        let floor_corner = (1..=2u32)
            .flat_map(|f| (0..4).map(move |c| (f, c)))
            .find(|&(f, c)| corner(f, c) == node);
        let slave = match (floor_corner, node) {
            (Some((f, c)), _) => Some((f, CORNERS[c], node)),
            (None, EXTRA) => Some((2, CORNERS[0], corner(2, 0))),
            _ => None,
        };
        match slave {
            Some((f, (x, y), own)) => match dof {
                0 => {
                    t[row][qi(master(f), 0)] = 1.0;
                    t[row][qi(master(f), 5)] = -(y - CENTRE.1);
                }
                1 => {
                    t[row][qi(master(f), 1)] = 1.0;
                    t[row][qi(master(f), 5)] = x - CENTRE.0;
                }
                5 => t[row][qi(master(f), 5)] = 1.0,
                k => t[row][qi(own, k)] = 1.0,
            },
            None => t[row][qi(node, dof)] = 1.0,
        }
    }
    let reduce = |a: &Vec<Vec<f64>>| {
        let mut at = vec![vec![0.0; nq]; n];
        for i in 0..n {
            for j in 0..nq {
                at[i][j] = (0..n).map(|k| a[i][k] * t[k][j]).sum();
            }
        }
        let mut r = vec![vec![0.0; nq]; nq];
        for i in 0..nq {
            for j in 0..nq {
                r[i][j] = (0..n).map(|k| t[k][i] * at[k][j]).sum();
            }
        }
        r
    };
    let (kr, mr) = (reduce(&k), reduce(&m));
    let full =
        SparsityPattern::from_entries(nq, (0..nq).flat_map(|i| (0..nq).map(move |j| (i, j))));
    let flat = |a: &Vec<Vec<f64>>| {
        let mut v = vec![0.0; full.nnz()];
        for c in 0..nq {
            for p in full.col_ptr[c]..full.col_ptr[c + 1] {
                v[p] = a[full.row_idx[p]][c];
            }
        }
        v
    };
    let modes = 8;
    let hand = DenseGeneralizedEigen::new()
        .solve(&full, &flat(&kr), &flat(&mr), modes)
        .unwrap();
    let mut d = frame(true);
    let ours = EigenAnalysis::new(Box::new(DenseGeneralizedEigen::new()))
        .solve(&mut d, modes)
        .unwrap();
    for (i, (a, b)) in ours.eigenvalues.iter().zip(&hand.eigenvalues).enumerate() {
        assert!(
            (a - b).abs() <= 1e-9 * b.abs(),
            "mode {}: {a} vs hand-reduced {b}",
            i + 1
        );
    }
}
