//! The materials of a zero-length or link element and their constant basic rows.

use faer::MatMut;
use seisfe_kernel::{ElementError, NodeIdx, Response, UniaxialMaterial};

/// Materials acting on basic deformations `d_i = rows[i] . u`.
#[derive(Clone, Debug)]
pub(crate) struct SpringSet {
    pub name: &'static str,
    pub nodes: [NodeIdx; 2],
    pub ndf: usize,
    rows: Vec<[f64; 12]>,
    materials: Vec<Box<dyn UniaxialMaterial>>,
    force: [f64; 12],
    force_c: [f64; 12],
    /// Whether the domain's Rayleigh damping acts on the element (OpenSees `-doRayleigh`).
    pub rayleigh: bool,
}

impl SpringSet {
    /// Writes every material's state and the forces (checkpoints).
    pub(crate) fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for m in &self.materials {
            m.save_state(w)?;
        }
        w.put(&(self.force, self.force_c))
    }
    /// Reads back what [`SpringSet::save_state`] wrote.
    pub(crate) fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for m in &mut self.materials {
            m.restore_state(r)?;
        }
        (self.force, self.force_c) = r.get()?;
        Ok(())
    }

    /// A set with one row per material (`rows.len() == materials.len()`, checked by callers).
    pub fn new(
        name: &'static str,
        nodes: [NodeIdx; 2],
        ndf: usize,
        rows: Vec<[f64; 12]>,
        materials: Vec<Box<dyn UniaxialMaterial>>,
    ) -> Result<Self, ElementError> {
        let mut s = Self {
            name,
            nodes,
            ndf,
            rows,
            materials,
            force: [0.0; 12],
            force_c: [0.0; 12],
            rayleigh: false,
        };
        s.state([0.0; 12], [0.0; 12])?;
        s.force_c = s.force;
        Ok(s)
    }

    fn nd(&self) -> usize {
        2 * self.ndf
    }

    pub fn update(&mut self, u: &[f64], v: &[f64]) -> Result<(), ElementError> {
        let nd = self.nd();
        crate::validate::trial_slice("trial displacements", u, nd)?;
        crate::validate::trial_slice("trial velocities", v, nd)?;
        let (mut a, mut b) = ([0.0; 12], [0.0; 12]);
        a[..nd].copy_from_slice(&u[..nd]);
        b[..nd].copy_from_slice(&v[..nd]);
        self.state(a, b)
    }

    fn state(&mut self, u: [f64; 12], v: [f64; 12]) -> Result<(), ElementError> {
        let nd = self.nd();
        self.force = [0.0; 12];
        for (row, m) in self.rows.iter().zip(self.materials.iter_mut()) {
            let d: f64 = (0..nd).map(|k| row[k] * u[k]).sum();
            let r: f64 = (0..nd).map(|k| row[k] * v[k]).sum();
            m.set_trial(d, r)?;
            let s = m.stress();
            for (f, t) in self.force[..nd].iter_mut().zip(row) {
                *f += t * s;
            }
        }
        Ok(())
    }

    pub fn force(&self) -> &[f64] {
        &self.force[..self.nd()]
    }

    /// Adds `sum_i coef(material_i) t_i t_i^T` into `k`.
    pub fn matrix(&self, mut k: MatMut<'_, f64>, coef: impl Fn(&dyn UniaxialMaterial) -> f64) {
        let nd = self.nd();
        for (row, m) in self.rows.iter().zip(&self.materials) {
            let c = coef(m.as_ref());
            if c == 0.0 {
                continue;
            }
            for j in 0..nd {
                for i in 0..nd {
                    k[(i, j)] += c * row[i] * row[j];
                }
            }
        }
    }

    /// Whether every material has a constant tangent and rate tangent
    /// ([`UniaxialMaterial::constant_tangent`]): then so has the element.
    pub fn constant(&self) -> bool {
        self.materials.iter().all(|m| m.constant_tangent())
    }

    /// Whether any material has a non-zero rate tangent at the trial state.
    pub fn rate_dependent(&self) -> bool {
        self.materials.iter().any(|m| m.rate_tangent() != 0.0)
    }

    pub fn commit(&mut self) {
        self.materials.iter_mut().for_each(|m| m.commit());
        self.force_c = self.force;
    }

    /// The materials restore their committed state, the element its committed force.
    pub fn revert(&mut self) {
        self.materials.iter_mut().for_each(|m| m.revert());
        self.force = self.force_c;
    }

    pub fn revert_to_start(&mut self) {
        self.materials.iter_mut().for_each(|m| m.revert_to_start());
        // Virgin materials accept the zero state.
        let _ = self.state([0.0; 12], [0.0; 12]);
        self.force_c = self.force;
    }

    pub fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::GlobalForce => Some(self.force().to_vec()),
            Response::LocalForce => Some(self.materials.iter().map(|m| m.stress()).collect()),
            Response::Deformation => Some(self.materials.iter().map(|m| m.strain()).collect()),
            Response::Material { index } => {
                let m = self.materials.get(*index)?;
                Some(vec![m.stress(), m.strain(), m.tangent()])
            }
            _ => None,
        }
    }
}
