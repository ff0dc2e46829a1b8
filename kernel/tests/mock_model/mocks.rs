//! Mock elements whose response is known in closed form, for testing the kernel through its
//! public API only.

use faer::MatMut;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response};

/// Row-major `n x n` matrix times a vector.
fn mat_vec(m: &[f64], x: &[f64], out: &mut [f64]) {
    let n = x.len();
    for (i, o) in out.iter_mut().enumerate() {
        *o = (0..n).map(|j| m[i * n + j] * x[j]).sum();
    }
}

fn write(m: &[f64], mut out: MatMut<'_, f64>) {
    let n = out.nrows();
    for i in 0..n {
        for j in 0..n {
            out[(i, j)] = m[i * n + j];
        }
    }
}

/// The stiffness matrix `t [[1, -1], [-1, 1]]` of a 1-DOF spring.
fn spring_matrix(t: f64, mut k: MatMut<'_, f64>) {
    k[(0, 0)] = t;
    k[(1, 1)] = t;
    k[(0, 1)] = -t;
    k[(1, 0)] = -t;
}

/// An element with constant stiffness `K`, damping `C` and mass `M` (row-major, element DOF
/// order): resisting force `K u + C v`.
#[derive(Clone, Debug)]
pub struct Linear {
    nodes: Vec<NodeIdx>,
    ndf: usize,
    k: Vec<f64>,
    c: Option<Vec<f64>>,
    m: Option<Vec<f64>>,
    force: Vec<f64>,
}

impl Linear {
    /// On `nodes` with `ndf` DOFs each and stiffness `k` (length `(nodes * ndf)^2`).
    pub fn new(nodes: &[NodeIdx], ndf: usize, k: Vec<f64>) -> Self {
        let n = nodes.len() * ndf;
        assert_eq!(k.len(), n * n);
        Self {
            nodes: nodes.to_vec(),
            ndf,
            k,
            c: None,
            m: None,
            force: vec![0.0; n],
        }
    }

    /// A 1-DOF spring of stiffness `k` between two nodes.
    pub fn spring(nodes: [NodeIdx; 2], k: f64) -> Self {
        Self::new(&nodes, 1, vec![k, -k, -k, k])
    }

    /// With a damping matrix.
    pub fn with_damping(mut self, c: Vec<f64>) -> Self {
        assert_eq!(c.len(), self.k.len());
        self.c = Some(c);
        self
    }

    /// With a mass matrix.
    pub fn with_mass(mut self, m: Vec<f64>) -> Self {
        assert_eq!(m.len(), self.k.len());
        self.m = Some(m);
        self
    }
}

impl Element for Linear {
    fn type_name(&self) -> &'static str {
        "mockLinear"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        self.ndf
    }
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        mat_vec(&self.k, trial.u, &mut self.force);
        if let Some(c) = &self.c {
            let mut cv = vec![0.0; self.force.len()];
            mat_vec(c, trial.v, &mut cv);
            self.force.iter_mut().zip(cv).for_each(|(f, x)| *f += x);
        }
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        write(&self.k, k);
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        write(&self.k, k);
    }
    fn has_damping(&self) -> bool {
        self.c.is_some()
    }
    fn damping(&self, c: MatMut<'_, f64>) {
        if let Some(m) = &self.c {
            write(m, c);
        }
    }
    fn has_mass(&self) -> bool {
        self.m.is_some()
    }
    fn mass(&self, m: MatMut<'_, f64>) {
        if let Some(v) = &self.m {
            write(v, m);
        }
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
}

/// The state a [`Bilinear`] spring reports for `Response::Named("state")`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringState {
    /// Committed deformation.
    pub deformation: f64,
    /// Committed plastic deformation.
    pub plastic: f64,
    /// Calls of `commit`.
    pub commits: usize,
    /// Calls of `revert`.
    pub reverts: usize,
}

/// A 1-DOF spring between two nodes, bilinear with kinematic hardening (elastic stiffness
/// `k`, yield force `fy`, post-yield stiffness `b k`), whose state determination fails
/// (`ElementError::NotConverged`) when the deformation moves by more than `max_step` from the
/// committed one in one trial: a model that cannot take large steps.
#[derive(Clone, Debug)]
pub struct Bilinear {
    nodes: [NodeIdx; 2],
    k: f64,
    fy: f64,
    /// Plastic modulus `H = b k / (1 - b)`, so that `k H / (k + H) = b k`.
    h: f64,
    max_step: f64,
    committed: (f64, f64, f64),
    trial: (f64, f64, f64),
    tangent: f64,
    force: [f64; 2],
    commits: usize,
    reverts: usize,
}

impl Bilinear {
    /// With `0 <= b < 1` and no step limit.
    pub fn new(nodes: [NodeIdx; 2], k: f64, fy: f64, b: f64) -> Self {
        Self {
            nodes,
            k,
            fy,
            h: b * k / (1.0 - b),
            max_step: f64::INFINITY,
            committed: (0.0, 0.0, 0.0),
            trial: (0.0, 0.0, 0.0),
            tangent: k,
            force: [0.0; 2],
            commits: 0,
            reverts: 0,
        }
    }

    /// Failing when a trial deformation is more than `max_step` from the committed one.
    pub fn with_max_step(mut self, max_step: f64) -> Self {
        self.max_step = max_step;
        self
    }

    /// The committed state, as the element reports it.
    pub fn state(e: &dyn Element) -> SpringState {
        let s = e
            .response(&Response::Named("state".into()))
            .expect("a Bilinear spring reports its state");
        SpringState {
            deformation: s[0],
            plastic: s[1],
            commits: s[2] as usize,
            reverts: s[3] as usize,
        }
    }
}

impl Element for Bilinear {
    fn type_name(&self) -> &'static str {
        "mockBilinear"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        let d = trial.u[1] - trial.u[0];
        let (d_c, plastic_c, back_c) = self.committed;
        if (d - d_c).abs() > self.max_step {
            return Err(ElementError::NotConverged {
                iterations: 0,
                norm: (d - d_c).abs(),
            });
        }
        // elastic predictor, return mapping onto |f - q| = fy
        let f_trial = self.k * (d - plastic_c);
        let xi = f_trial - back_c;
        let overshoot = xi.abs() - self.fy;
        // on the yield surface to round-off counts as elastic (the committed state is there)
        let (f, plastic, back, tangent) = if overshoot > 1e-9 * self.fy {
            let dg = overshoot / (self.k + self.h);
            let s = xi.signum();
            (
                f_trial - self.k * dg * s,
                plastic_c + dg * s,
                back_c + self.h * dg * s,
                self.k * self.h / (self.k + self.h),
            )
        } else {
            (f_trial, plastic_c, back_c, self.k)
        };
        self.trial = (d, plastic, back);
        self.tangent = tangent;
        self.force = [-f, f];
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        spring_matrix(self.tangent, k);
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        spring_matrix(self.k, k);
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        self.committed = self.trial;
        self.commits += 1;
        Ok(())
    }
    fn revert(&mut self) {
        self.trial = self.committed;
        self.reverts += 1;
    }
    fn revert_to_start(&mut self) {
        self.committed = (0.0, 0.0, 0.0);
        self.trial = self.committed;
        self.tangent = self.k;
        self.force = [0.0; 2];
    }
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::Named(name) if name == "state" => Some(vec![
                self.committed.0,
                self.committed.1,
                self.commits as f64,
                self.reverts as f64,
            ]),
            _ => None,
        }
    }
}

/// A softening 1-DOF spring between two nodes, `f = fy tanh(k d / fy)` (initial stiffness
/// `k`, tangent `k / cosh^2(k d / fy)`, limit force `fy`): under a load `P < fy` it settles
/// at `d = fy / k atanh(P / fy)`, which Newton reaches fast and the initial-stiffness
/// iteration slowly (its contraction factor is `1 - tangent / k`).
#[derive(Clone, Debug)]
pub struct Tanh {
    nodes: [NodeIdx; 2],
    k: f64,
    fy: f64,
    tangent: f64,
    force: [f64; 2],
}

impl Tanh {
    /// With initial stiffness `k` and limit force `fy`.
    pub fn new(nodes: [NodeIdx; 2], k: f64, fy: f64) -> Self {
        Self {
            nodes,
            k,
            fy,
            tangent: k,
            force: [0.0; 2],
        }
    }
}

impl Element for Tanh {
    fn type_name(&self) -> &'static str {
        "mockTanh"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        let x = self.k * (trial.u[1] - trial.u[0]) / self.fy;
        let f = self.fy * x.tanh();
        self.tangent = self.k / x.cosh().powi(2);
        self.force = [-f, f];
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        spring_matrix(self.tangent, k);
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        spring_matrix(self.k, k);
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
}
