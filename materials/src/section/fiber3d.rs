//! Three-dimensional fiber section (OpenSees `section Fiber <-GJ>` in a 3D model).

use super::fiber::Fiber;
use super::fiber_set::FiberSet;
use crate::validate::positive;
use faer::MatMut;
use seisfe_kernel::{
    check_finite, MaterialError, Response, Section, SectionCode, UniaxialMaterial,
};

const NAME: &str = "FiberSection3d";
const CODES: [SectionCode; 4] = [
    SectionCode::P,
    SectionCode::Mz,
    SectionCode::My,
    SectionCode::T,
];

/// Strain row of a fiber: `eps = eps_a - (y - y_bar) kappa_z + (z - z_bar) kappa_y`.
fn arm(f: &Fiber, y_bar: f64, z_bar: f64) -> [f64; 3] {
    [1.0, -(f.y - y_bar), f.z - z_bar]
}

/// Fiber section with resultants (P, Mz, My) and, with a torsional stiffness `GJ`,
/// an uncoupled elastic torsion T = GJ theta (OpenSees `section Fiber tag -GJ GJ`).
///
/// As OpenSees's `FiberSection3d`: `eps = eps_a - y kappa_z + z kappa_y` with `y, z` measured
/// from the area centroid, `P = sum(sig A)`, `Mz = -sum(sig A y)`, `My = sum(sig A z)`.
/// State determination allocates nothing.
#[derive(Clone, Debug)]
pub struct FiberSection3d {
    set: FiberSet,
    gj: Option<f64>,
    def: [f64; 4],
    committed_def: [f64; 4],
    res: [f64; 4],
    k: [[f64; 3]; 3],
}

impl FiberSection3d {
    /// Section (P, Mz, My) from fibers; errors if there is none.
    pub fn new(fibers: Vec<Fiber>) -> Result<Self, MaterialError> {
        Self::build(fibers, None)
    }

    /// Section (P, Mz, My, T) with elastic torsional stiffness `gj > 0`.
    pub fn with_torsion(fibers: Vec<Fiber>, gj: f64) -> Result<Self, MaterialError> {
        Self::build(fibers, Some(positive(NAME, "GJ", gj)?))
    }

    fn build(fibers: Vec<Fiber>, gj: Option<f64>) -> Result<Self, MaterialError> {
        let set = FiberSet::new(NAME, fibers)?;
        let mut s = Self {
            set,
            gj,
            def: [0.0; 4],
            committed_def: [0.0; 4],
            res: [0.0; 4],
            k: [[0.0; 3]; 3],
        };
        s.revert_to_start();
        Ok(s)
    }

    /// The fibers.
    pub fn fibers(&self) -> &[Fiber] {
        &self.set.fibers
    }

    /// Area centroid `(y_bar, z_bar)`.
    pub fn centroid(&self) -> (f64, f64) {
        (self.set.y_bar, self.set.z_bar)
    }

    fn n(&self) -> usize {
        if self.gj.is_some() {
            4
        } else {
            3
        }
    }

    /// Recomputes resultants and tangent from the fibers' current states.
    fn refresh(&mut self) {
        let mut r = [0.0; 3];
        self.set.sum(arm, false, &mut r, &mut self.k);
        self.store(r);
    }

    /// Stores the fiber resultants and the elastic torque.
    fn store(&mut self, r: [f64; 3]) {
        self.res[..3].copy_from_slice(&r);
        self.res[3] = self.gj.unwrap_or(0.0) * self.def[3];
    }

    fn write(&self, k3: &[[f64; 3]; 3], mut k: MatMut<'_, f64>) {
        let n = self.n();
        for i in 0..n {
            for j in 0..n {
                k[(i, j)] = if i < 3 && j < 3 {
                    k3[i][j]
                } else if i == j {
                    self.gj.unwrap_or(0.0)
                } else {
                    0.0
                };
            }
        }
    }
}

impl Section for FiberSection3d {
    fn state_cost(&self) -> usize {
        self.set.fibers.len()
    }
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for f in &self.set.fibers {
            f.material.save_state(w)?;
        }
        w.put(&(self.def, self.committed_def, self.res, self.k))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for f in &mut self.set.fibers {
            f.material.restore_state(r)?;
        }
        (self.def, self.committed_def, self.res, self.k) = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn codes(&self) -> &[SectionCode] {
        &CODES[..self.n()]
    }
    fn set_trial(&mut self, deformation: &[f64]) -> Result<(), MaterialError> {
        check_finite(NAME, deformation)?;
        let n = self.n();
        if deformation.len() != n {
            return Err(MaterialError::Other {
                material: NAME,
                message: format!("expected {n} deformations, got {}", deformation.len()),
            });
        }
        self.def[..n].copy_from_slice(deformation);
        let d = [self.def[0], self.def[1], self.def[2]];
        let mut r = [0.0; 3];
        self.set.set_trial(arm, &d, &mut r, &mut self.k)?;
        self.store(r);
        Ok(())
    }
    fn deformation(&self) -> &[f64] {
        &self.def[..self.n()]
    }
    fn resultant(&self) -> &[f64] {
        &self.res[..self.n()]
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        self.write(&self.k, k);
    }
    fn initial_tangent(&self, k: MatMut<'_, f64>) {
        let (mut r, mut k0) = ([0.0; 3], [[0.0; 3]; 3]);
        self.set.sum(arm, true, &mut r, &mut k0);
        self.write(&k0, k);
    }
    fn commit(&mut self) {
        self.set.commit();
        self.committed_def = self.def;
    }
    fn revert(&mut self) {
        self.set.revert();
        self.def = self.committed_def;
        self.refresh();
    }
    fn revert_to_start(&mut self) {
        self.set.revert_to_start();
        self.def = [0.0; 4];
        self.committed_def = [0.0; 4];
        self.refresh();
    }
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match *query {
            Response::Fiber { y, z, .. } => self.set.nearest(y, z),
            _ => None,
        }
    }
}
