//! Test-only models: a linear spring element and SDOF / chain builders.
#![allow(dead_code)]

use faer::MatMut;
use seisfe_kernel::*;
use seisfe_solvers::*;

/// A linear axial spring between two 1-DOF nodes: f = k (u2 - u1) [-1, 1].
#[derive(Clone, Debug)]
pub struct Spring {
    pub nodes: [NodeIdx; 2],
    pub k: f64,
    pub f: [f64; 2],
}

impl Spring {
    pub fn new(a: NodeIdx, b: NodeIdx, k: f64) -> Self {
        Self {
            nodes: [a, b],
            k,
            f: [0.0; 2],
        }
    }
}

impl Element for Spring {
    fn type_name(&self) -> &'static str {
        "testSpring"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, t: &ElementTrial<'_>) -> Result<(), ElementError> {
        let s = self.k * (t.u[1] - t.u[0]);
        self.f = [-s, s];
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.f
    }
    fn tangent(&self, mut k: MatMut<'_, f64>) {
        k[(0, 0)] = self.k;
        k[(1, 1)] = self.k;
        k[(0, 1)] = -self.k;
        k[(1, 0)] = -self.k;
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        self.tangent(k)
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
}

/// Adds `s [[1, -1], [-1, 1]]` to the 2x2 matrix `k` of a two-node 1-DOF element (a
/// stiffness or damping of `s` between the nodes).
pub fn add_pair(mut k: MatMut<'_, f64>, s: f64) {
    k[(0, 0)] += s;
    k[(1, 1)] += s;
    k[(0, 1)] -= s;
    k[(1, 0)] -= s;
}

/// Fixed node 0, free node 1 of mass m, spring k.
pub fn sdof(m: f64, k: f64) -> Domain {
    chain(&[m], &[k])
}

/// A fixed base node 0 and floors 1..=n with masses `m` and story springs `k`.
pub fn chain(m: &[f64], k: &[f64]) -> Domain {
    let mut d = Domain::new(1, 1).unwrap();
    d.add_node(NodeTag(0), &[0.0]).unwrap();
    d.fix(NodeTag(0), &[true]).unwrap();
    for (i, &mi) in m.iter().enumerate() {
        let tag = NodeTag(i as u32 + 1);
        d.add_node(tag, &[(i + 1) as f64]).unwrap();
        d.set_mass(tag, &[mi]).unwrap();
    }
    for (i, &ki) in k.iter().enumerate() {
        let (a, b) = (NodeIdx(i), NodeIdx(i + 1));
        d.add_element(EleTag(i as u32 + 1), Box::new(Spring::new(a, b, ki)))
            .unwrap();
    }
    d
}

pub fn setup(integrator: Box<dyn Integrator>) -> AnalysisSetup {
    AnalysisSetup::new(
        integrator,
        Box::new(Newton::default()),
        Box::new(NormTest::norm_disp_incr(1e-12, 20).unwrap()),
        Box::new(seisfe_solvers::linear::DenseLu::new()),
    )
    .with_numberer(Numberer::Plain)
}
