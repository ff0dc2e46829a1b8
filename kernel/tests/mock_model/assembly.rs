//! Assembly through the scatter maps against a dense assembly written out by hand:
//! `T^T (cK K + cC C + cM M) T` with the full node-DOF matrices summed element by element and
//! the transformation `T` of the constraints written from their definitions.

use crate::mocks::Linear;
use seisfe_kernel::assembler::EvalContext;
use seisfe_kernel::{Assembler, Domain, EleTag, LoadPattern, NodeTag, Numberer};
use seisfe_kernel::{ConstantSeries, TangentCoefficients};

type Dense = Vec<Vec<f64>>;

/// A reproducible `n x n` matrix with entries in (-1, 1), plus `shift` on the diagonal.
fn matrix(n: usize, seed: u64, shift: f64) -> Vec<f64> {
    let mut x = seed;
    (0..n * n)
        .map(|k| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let r = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            r + if k % (n + 1) == 0 { shift } else { 0.0 }
        })
        .collect()
}

/// Element node tags, each element with 2 nodes of 2 DOFs.
const ELEMENTS: [[u32; 2]; 3] = [[1, 3], [2, 4], [3, 4]];
/// Nodal masses (node tag, mx, my).
const NODAL_MASS: [(u32, f64, f64); 2] = [(3, 2.0, 3.0), (4, 5.0, 0.0)];

struct Model {
    domain: Domain,
    /// Full 8 x 8 node-DOF stiffness, damping and mass, summed by hand.
    k: Dense,
    c: Dense,
    m: Dense,
}

/// The square of `dof_map.rs` (node 1 fixed, node 2 fixed in y, `equalDOF 2 3 1`) with three
/// 4-DOF elements carrying unrelated K, C, M (K and C not symmetric), and nodal masses.
fn model() -> Model {
    let mut domain = Domain::new(2, 2).unwrap();
    for (tag, xy) in [
        (1, [0.0, 0.0]),
        (2, [1.0, 0.0]),
        (3, [1.0, 1.0]),
        (4, [0.0, 1.0]),
    ] {
        domain.add_node(NodeTag(tag), &xy).unwrap();
    }
    domain.fix(NodeTag(1), &[true, true]).unwrap();
    domain.fix(NodeTag(2), &[false, true]).unwrap();
    domain.equal_dof(NodeTag(2), NodeTag(3), &[1]).unwrap();
    let zero = || vec![vec![0.0; 8]; 8];
    let (mut k, mut c, mut m) = (zero(), zero(), zero());
    for (e, nodes) in ELEMENTS.iter().enumerate() {
        let seed = 10 * e as u64;
        let (ke, ce, me) = (
            matrix(4, seed, 4.0),
            matrix(4, seed + 1, 1.0),
            matrix(4, seed + 2, 2.0),
        );
        // flat DOF of element DOF i: node n DOF d is 2 (n - 1) + d
        let flat = |i: usize| 2 * (nodes[i / 2] as usize - 1) + i % 2;
        for i in 0..4 {
            for j in 0..4 {
                k[flat(i)][flat(j)] += ke[i * 4 + j];
                c[flat(i)][flat(j)] += ce[i * 4 + j];
                m[flat(i)][flat(j)] += me[i * 4 + j];
            }
        }
        let idx: Vec<_> = nodes
            .iter()
            .map(|&t| domain.node_idx(NodeTag(t), "test").unwrap())
            .collect();
        let element = Linear::new(&idx, 2, ke).with_damping(ce).with_mass(me);
        domain
            .add_element(EleTag(e as u32 + 1), Box::new(element))
            .unwrap();
    }
    for (tag, mx, my) in NODAL_MASS {
        domain.set_mass(NodeTag(tag), &[mx, my]).unwrap();
        let off = 2 * (tag as usize - 1);
        m[off][off] += mx;
        m[off + 1][off + 1] += my;
    }
    Model { domain, k, c, m }
}

/// `T` (8 x 4) of the constraints in plain numbering: unknowns node 2 x, node 3 y, node 4 x,
/// node 4 y; node 3 x equals node 2 x; the fixed DOFs have no column.
fn transformation() -> Dense {
    let mut t = vec![vec![0.0; 4]; 8];
    for (dof, eq) in [(2, 0), (4, 0), (5, 1), (6, 2), (7, 3)] {
        t[dof][eq] = 1.0;
    }
    t
}

/// `T^T A T`.
fn reduce(a: &Dense, t: &Dense) -> Dense {
    let (n, neq) = (t.len(), t[0].len());
    let mut out = vec![vec![0.0; neq]; neq];
    for p in 0..neq {
        for q in 0..neq {
            for i in 0..n {
                for j in 0..n {
                    out[p][q] += t[i][p] * a[i][j] * t[j][q];
                }
            }
        }
    }
    out
}

/// The assembled values as a dense matrix, with `perm[eq]` the plain-numbering unknown of
/// each equation.
fn densify(asm: &Assembler, values: &[f64], perm: &[usize]) -> Dense {
    let p = &asm.pattern;
    let mut out = vec![vec![0.0; p.n]; p.n];
    for col in 0..p.n {
        for k in p.col_ptr[col]..p.col_ptr[col + 1] {
            out[perm[p.row_idx[k]]][perm[col]] += values[k];
        }
    }
    out
}

fn assert_close(a: &Dense, b: &Dense) {
    for (ra, rb) in a.iter().zip(b) {
        for (x, y) in ra.iter().zip(rb) {
            assert!((x - y).abs() < 1e-12, "{a:?}\n!=\n{b:?}");
        }
    }
}

/// Assembles `cK K + cC C + cM M` after evaluating the elements at rest.
fn assemble(numberer: Numberer, parallel_threshold: usize) -> (Dense, Model) {
    let mut model = model();
    let mut asm = Assembler::new(&model.domain, numberer).unwrap();
    asm.set_parallel_threshold(parallel_threshold);
    let neq = asm.dofs.neq;
    let zero = vec![0.0; neq];
    asm.set_trial(&model.domain, &zero, &zero, &zero, 0.0);
    let ctx = EvalContext {
        time: 0.0,
        dt: 0.1,
        dynamic: true,
    };
    asm.evaluate(&mut model.domain, ctx).unwrap();
    let coef = TangentCoefficients {
        stiffness: 1.3,
        damping: 0.7,
        mass: 2.1,
        initial_stiffness: false,
    };
    let mut values = vec![0.0; asm.pattern.nnz()];
    asm.assemble(&model.domain, coef, &mut values);
    // unknown of each equation in plain numbering (the order of `transformation`)
    let plain_owner = [2, 5, 6, 7];
    let perm: Vec<usize> = asm
        .dofs
        .eq_owner
        .iter()
        .map(|o| plain_owner.iter().position(|p| p == o).unwrap())
        .collect();
    (densify(&asm, &values, &perm), model)
}

fn expected(model: &Model) -> Dense {
    let a: Dense = (0..8)
        .map(|i| {
            (0..8)
                .map(|j| 1.3 * model.k[i][j] + 0.7 * model.c[i][j] + 2.1 * model.m[i][j])
                .collect()
        })
        .collect();
    reduce(&a, &transformation())
}

#[test]
fn scatter_assembly_equals_dense_assembly() {
    for numberer in [Numberer::Plain, Numberer::Rcm] {
        // sequential and parallel element loops
        for threshold in [usize::MAX, 0] {
            let (assembled, model) = assemble(numberer, threshold);
            assert_close(&assembled, &expected(&model));
        }
    }
}

#[test]
fn residual_and_mass_product_are_projected_node_forces() {
    let mut model = model();
    // a load on node 3 x (constrained: it acts on unknown 0) and node 4 y
    let loads = vec![
        model.domain.nodal_load(NodeTag(3), &[1.5, 0.0]).unwrap(),
        model.domain.nodal_load(NodeTag(4), &[0.0, -2.5]).unwrap(),
    ];
    model
        .domain
        .add_pattern(LoadPattern::Plain {
            tag: 1,
            series: Box::new(ConstantSeries(2.0)),
            loads,
            constant: None,
        })
        .unwrap();
    let mut asm = Assembler::new(&model.domain, Numberer::Plain).unwrap();
    assert_eq!(asm.dofs.eq_owner, vec![2, 5, 6, 7]);
    let u = [0.3, -0.2, 0.5, 0.1];
    let zero = [0.0; 4];
    asm.set_trial(&model.domain, &u, &zero, &zero, 1.0);
    let ctx = EvalContext {
        time: 1.0,
        dt: 0.0,
        dynamic: false,
    };
    asm.evaluate(&mut model.domain, ctx).unwrap();
    let mut r = [0.0; 4];
    asm.residual(&model.domain, ctx, &mut r);
    // by hand: node DOFs u_full = T u, external load 2 * P, r = T^T (f_ext - K u_full)
    let t = transformation();
    let u_full: Vec<f64> = (0..8)
        .map(|i| (0..4).map(|q| t[i][q] * u[q]).sum())
        .collect();
    let mut f = [0.0; 8];
    f[4] = 2.0 * 1.5;
    f[7] = 2.0 * -2.5;
    for (fi, ki) in f.iter_mut().zip(&model.k) {
        *fi -= ki.iter().zip(&u_full).map(|(k, u)| k * u).sum::<f64>();
    }
    for q in 0..4 {
        let expected: f64 = (0..8).map(|i| t[i][q] * f[i]).sum();
        assert!((r[q] - expected).abs() < 1e-12, "{r:?}");
    }
    // M x = T^T M T x
    let mut mx = [0.0; 4];
    asm.mass_product(&u, &mut mx);
    let m = reduce(&model.m, &t);
    for p in 0..4 {
        let expected: f64 = (0..4).map(|q| m[p][q] * u[q]).sum();
        assert!((mx[p] - expected).abs() < 1e-12, "{mx:?}");
    }
}
