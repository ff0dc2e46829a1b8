//! Planar fiber section (OpenSees `section Fiber` in a 2D model).

use super::fiber::Fiber;
use super::fiber_set::FiberSet;
use faer::MatMut;
use seisfe_kernel::{
    check_finite, MaterialError, Response, Section, SectionCode, UniaxialMaterial,
};

const NAME: &str = "FiberSection2d";
const CODES: [SectionCode; 2] = [SectionCode::P, SectionCode::Mz];

/// Strain row of a fiber: `eps = eps_a - (y - y_bar) kappa_z` (OpenSees's sign convention).
fn arm(f: &Fiber, y_bar: f64, _z_bar: f64) -> [f64; 2] {
    [1.0, -(f.y - y_bar)]
}

/// Planar fiber section with resultants (P, Mz) and deformations (axial strain, curvature).
///
/// As OpenSees's `FiberSection2d`: fiber strain `eps = eps_a - (y - y_bar) kappa`,
/// `P = sum(sig A)`, `Mz = -sum(sig A (y - y_bar))`, with `y_bar` the area centroid; the fiber
/// `z` is kept only for recorder queries. State determination allocates nothing.
#[derive(Clone, Debug)]
pub struct FiberSection2d {
    set: FiberSet,
    def: [f64; 2],
    committed_def: [f64; 2],
    res: [f64; 2],
    k: [[f64; 2]; 2],
}

impl FiberSection2d {
    /// Section from fibers (built with [`Patch`](super::Patch), [`Layer`](super::Layer),
    /// [`Fiber::new`]); errors if there is none.
    pub fn new(fibers: Vec<Fiber>) -> Result<Self, MaterialError> {
        let set = FiberSet::new(NAME, fibers)?;
        let mut s = Self {
            set,
            def: [0.0; 2],
            committed_def: [0.0; 2],
            res: [0.0; 2],
            k: [[0.0; 2]; 2],
        };
        s.revert_to_start();
        Ok(s)
    }

    /// The fibers.
    pub fn fibers(&self) -> &[Fiber] {
        &self.set.fibers
    }

    /// Area centroid `y_bar` the curvature acts about.
    pub fn centroid(&self) -> f64 {
        self.set.y_bar
    }

    fn refresh(&mut self) {
        self.set.sum(arm, false, &mut self.res, &mut self.k);
    }
}

impl Section for FiberSection2d {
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
        &CODES
    }
    fn set_trial(&mut self, deformation: &[f64]) -> Result<(), MaterialError> {
        check_finite(NAME, deformation)?;
        let d: [f64; 2] = deformation.try_into().map_err(|_| MaterialError::Other {
            material: NAME,
            message: format!("expected 2 deformations, got {}", deformation.len()),
        })?;
        self.def = d;
        self.set.set_trial(arm, &d, &mut self.res, &mut self.k)
    }
    fn deformation(&self) -> &[f64] {
        &self.def
    }
    fn resultant(&self) -> &[f64] {
        &self.res
    }
    fn tangent(&self, mut k: MatMut<'_, f64>) {
        for i in 0..2 {
            for j in 0..2 {
                k[(i, j)] = self.k[i][j];
            }
        }
    }
    fn initial_tangent(&self, mut k: MatMut<'_, f64>) {
        let (mut r, mut k0) = ([0.0; 2], [[0.0; 2]; 2]);
        self.set.sum(arm, true, &mut r, &mut k0);
        for i in 0..2 {
            for j in 0..2 {
                k[(i, j)] = k0[i][j];
            }
        }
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
        self.def = [0.0; 2];
        self.committed_def = [0.0; 2];
        self.refresh();
    }
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match *query {
            Response::Fiber { y, z, .. } => self.set.nearest(y, z),
            _ => None,
        }
    }
}
