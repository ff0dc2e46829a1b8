//! A substructure made of elements (devices) whose DOFs map onto interface DOFs.

use super::{Substructure, SubstructureError};
use faer::Mat;
use seisfe_kernel::{Element, ElementTrial};

/// An element and its DOF map: element DOF `k` is interface DOF `map[k]`, or fixed if `None`.
pub type MappedElement = (Box<dyn Element>, Vec<Option<usize>>);

/// A set of elements (MR dampers, Bouc-Wen isolators in `zeroLength`s, viscous dampers) used
/// as one substructure, as the MATLAB device elements of Section 2.3: element DOF `k` of
/// element `e` is interface DOF `maps[e][k]`, or fixed (zero motion) where `None`.
#[derive(Debug)]
pub struct DeviceSubstructure {
    name: String,
    n: usize,
    elements: Vec<MappedElement>,
    force: Vec<f64>,
    committed: Vec<Vec<f64>>,
    work: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>,
}

impl DeviceSubstructure {
    /// `n` interface DOFs; each element with its DOF map (length `num_dof()`).
    pub fn new(
        name: &str,
        n: usize,
        elements: Vec<MappedElement>,
    ) -> Result<Self, SubstructureError> {
        for (i, (e, map)) in elements.iter().enumerate() {
            if map.len() != e.num_dof() || map.iter().flatten().any(|&d| d >= n) {
                return Err(SubstructureError::Invalid {
                    object: format!("device substructure `{name}`"),
                    reason: format!(
                        "element {i} ({}) has {} DOFs, map {map:?} (interface size {n})",
                        e.type_name(),
                        e.num_dof()
                    ),
                });
            }
        }
        let committed = elements
            .iter()
            .map(|(e, _)| vec![0.0; e.num_dof()])
            .collect();
        let work = elements
            .iter()
            .map(|(e, _)| {
                let z = vec![0.0; e.num_dof()];
                (z.clone(), z.clone(), z)
            })
            .collect();
        Ok(Self {
            name: name.to_string(),
            n,
            elements,
            force: vec![0.0; n],
            committed,
            work,
        })
    }
}

/// Adds the element matrix `ke` into the `n x n` interface matrix `out` through `map`.
fn scatter(n: usize, map: &[Option<usize>], ke: &Mat<f64>, out: &mut [f64]) {
    for (a, ia) in map.iter().enumerate() {
        for (b, ib) in map.iter().enumerate() {
            if let (Some(i), Some(j)) = (ia, ib) {
                out[i + n * j] += ke[(a, b)];
            }
        }
    }
}

impl Substructure for DeviceSubstructure {
    fn name(&self) -> &str {
        &self.name
    }
    fn num_dof(&self) -> usize {
        self.n
    }
    fn set_trial(
        &mut self,
        d: &[f64],
        v: &[f64],
        dt: f64,
        time: f64,
    ) -> Result<(), SubstructureError> {
        self.force.iter_mut().for_each(|f| *f = 0.0);
        for (i, ((e, map), (u, ve, a))) in self.elements.iter_mut().zip(&mut self.work).enumerate()
        {
            for (k, m) in map.iter().enumerate() {
                (u[k], ve[k]) = m.map_or((0.0, 0.0), |j| (d[j], v[j]));
            }
            let trial = ElementTrial {
                u,
                v: ve,
                a,
                u_committed: &self.committed[i],
                dt,
                time,
            };
            e.update(&trial)
                .map_err(|source| SubstructureError::Element {
                    name: self.name.clone(),
                    index: i,
                    time,
                    source,
                })?;
            for (k, &f) in e.resisting_force().iter().enumerate() {
                if let Some(j) = map[k] {
                    self.force[j] += f;
                }
            }
        }
        Ok(())
    }
    fn restoring_force(&self) -> &[f64] {
        &self.force
    }
    fn initial_stiffness(&self) -> Vec<f64> {
        let n = self.n;
        let mut k = vec![0.0; n * n];
        for (e, map) in &self.elements {
            let m = e.num_dof();
            let mut ke = Mat::<f64>::zeros(m, m);
            e.initial_stiffness(ke.as_mut());
            scatter(n, map, &ke, &mut k);
        }
        k
    }
    fn tangent(&self, k: &mut [f64], c: &mut [f64]) -> bool {
        for (e, map) in &self.elements {
            let m = e.num_dof();
            let mut ke = Mat::<f64>::zeros(m, m);
            e.tangent(ke.as_mut());
            scatter(self.n, map, &ke, k);
            ke.fill(0.0);
            e.damping(ke.as_mut());
            scatter(self.n, map, &ke, c);
        }
        true
    }
    fn commit(&mut self) -> Result<(), SubstructureError> {
        for (i, (e, _)) in self.elements.iter_mut().enumerate() {
            e.commit().map_err(|source| SubstructureError::Element {
                name: self.name.clone(),
                index: i,
                time: f64::NAN,
                source,
            })?;
            self.committed[i].copy_from_slice(&self.work[i].0);
        }
        Ok(())
    }
}
