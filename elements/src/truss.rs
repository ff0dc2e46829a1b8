//! Truss (OpenSees `truss`) and corotational truss (OpenSees `corotTruss`), 1D/2D/3D, with a
//! uniaxial material and area `A`.
//!
//! * Linear: strain `e0 . (u_J - u_I) / L`, force along the initial axis `e0`.
//! * Corotational: strain `(Ln - L) / L` of the current chord (engineering strain, as
//!   `corotTruss`), force `N = A stress` along the current chord `n`; tangent
//!   `(A E_t / L) n n^T + (N / Ln) (I - n n^T)` on the relative displacement.
//!
//! The material receives the strain rate `n . (v_J - v_I) / L`, so rate-dependent materials
//! (dampers) work; their force is part of the resisting force and
//! [`Element::damping`] returns `(A c / L) n n^T` with `c` the material's rate tangent. In
//! the corotational truss the tangent also contains the change of the strain rate with the
//! chord direction, so it is the exact derivative of the force.

use crate::line_mass::LineMass;
use crate::validate::{positive, trial_slice, two_nodes};
use faer::MatMut;
use nalgebra::{SMatrix, SVector};
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response, UniaxialMaterial};

type V3 = SVector<f64, 3>;
type M3 = SMatrix<f64, 3, 3>;

/// Kinematics of a [`Truss`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrussGeometry {
    /// Small displacements (OpenSees `truss`).
    Linear,
    /// Exact chord kinematics (OpenSees `corotTruss`).
    Corotational,
}

/// Two-node truss element; `ndf = ndm`.
#[derive(Clone, Debug)]
pub struct Truss {
    geometry: TrussGeometry,
    nodes: [NodeIdx; 2],
    ndm: usize,
    area: f64,
    l0: f64,
    d0: V3,
    material: Box<dyn UniaxialMaterial>,
    /// Mass per length and whether consistent.
    mass: Option<(f64, bool)>,
    // trial state
    du: V3,
    dv: V3,
    n: V3,
    ln: f64,
    force: [f64; 6],
    /// Committed copy of the trial kinematics and force.
    committed: Kinematics,
    /// Whether the domain's Rayleigh damping acts on the element (OpenSees `-doRayleigh`).
    rayleigh: bool,
}

/// The part of the trial state that `revert` restores (the material restores its own).
#[derive(Clone, Copy, Debug)]
struct Kinematics {
    du: V3,
    dv: V3,
    n: V3,
    ln: f64,
    force: [f64; 6],
}

impl Truss {
    /// Truss between `nodes[0]` and `nodes[1]` at `coords` (each of length `ndm`), area
    /// `area`, material `material` (stress-strain), mass `mass` per unit length.
    pub fn new(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        area: f64,
        material: Box<dyn UniaxialMaterial>,
        geometry: TrussGeometry,
        mass: LineMass,
    ) -> Result<Self, ElementError> {
        let name = name(geometry);
        let (nodes, x) = two_nodes(name, nodes, coords, ndm)?;
        let area = positive(name, "A", area)?;
        let d0 = V3::from_fn(|i, _| x[1][i] - x[0][i]);
        let l0 = d0.norm();
        let scale = x.iter().flatten().fold(1.0_f64, |m, v| m.max(v.abs()));
        if l0 <= 1e-12 * scale {
            return Err(crate::validate::invalid(name, "zero length"));
        }
        let mut t = Self {
            geometry,
            nodes,
            ndm,
            area,
            l0,
            d0,
            material,
            mass: mass.per_length(name)?,
            du: V3::zeros(),
            dv: V3::zeros(),
            n: d0 / l0,
            ln: l0,
            force: [0.0; 6],
            committed: Kinematics {
                du: V3::zeros(),
                dv: V3::zeros(),
                n: d0 / l0,
                ln: l0,
                force: [0.0; 6],
            },
            rayleigh: false,
        };
        t.state(V3::zeros(), V3::zeros())?;
        t.committed = t.kinematics();
        Ok(t)
    }

    /// Lets the domain's Rayleigh damping act on the element, its mass included (OpenSees
    /// `-doRayleigh 1`; without it, as in OpenSees `Truss::getDamp`, the truss takes none).
    pub fn with_rayleigh(mut self, on: bool) -> Self {
        self.rayleigh = on;
        self
    }

    /// Axial force `N = A stress` at the trial state.
    pub fn axial_force(&self) -> f64 {
        self.area * self.material.stress()
    }

    /// State determination at relative displacement `du` and velocity `dv` (`u_J - u_I`).
    fn state(&mut self, du: V3, dv: V3) -> Result<(), ElementError> {
        let l0 = self.l0;
        let strain = match self.geometry {
            TrussGeometry::Linear => self.n.dot(&du) / l0,
            TrussGeometry::Corotational => {
                let d = self.d0 + du;
                let ln = d.norm();
                if ln.is_nan() || ln <= 1e-12 * l0 {
                    return Err(ElementError::NonFinite(
                        "corotTruss chord length (collapsed element)",
                    ));
                }
                self.ln = ln;
                self.n = d / ln;
                (ln * ln - l0 * l0) / ((ln + l0) * l0)
            }
        };
        let rate = self.n.dot(&dv) / l0;
        self.material.set_trial(strain, rate)?;
        self.du = du;
        self.dv = dv;
        let nf = self.axial_force();
        for i in 0..self.ndm {
            self.force[i] = -nf * self.n[i];
            self.force[self.ndm + i] = nf * self.n[i];
        }
        Ok(())
    }

    fn kinematics(&self) -> Kinematics {
        Kinematics {
            du: self.du,
            dv: self.dv,
            n: self.n,
            ln: self.ln,
            force: self.force,
        }
    }

    fn restore(&mut self, k: Kinematics) {
        self.du = k.du;
        self.dv = k.dv;
        self.n = k.n;
        self.ln = k.ln;
        self.force = k.force;
    }

    /// Writes `[[kr, -kr], [-kr, kr]]` into `k`.
    fn scatter(&self, kr: &M3, k: &mut MatMut<'_, f64>) {
        let d = self.ndm;
        for i in 0..d {
            for j in 0..d {
                let v = kr[(i, j)];
                k[(i, j)] += v;
                k[(d + i, d + j)] += v;
                k[(i, d + j)] -= v;
                k[(d + i, j)] -= v;
            }
        }
    }

    fn relative(&self, x: &[f64]) -> V3 {
        let d = self.ndm;
        V3::from_fn(|i, _| if i < d { x[d + i] - x[i] } else { 0.0 })
    }
}

fn name(g: TrussGeometry) -> &'static str {
    match g {
        TrussGeometry::Linear => "truss",
        TrussGeometry::Corotational => "corotTruss",
    }
}

impl Element for Truss {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.save_state(w)?;
        for v in [&self.du, &self.dv, &self.n] {
            w.put(v.as_slice())?;
        }
        w.put(&(self.ln, self.force))?;
        let c = &self.committed;
        for v in [&c.du, &c.dv, &c.n] {
            w.put(v.as_slice())?;
        }
        w.put(&(c.ln, c.force))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.restore_state(r)?;
        for v in [&mut self.du, &mut self.dv, &mut self.n] {
            r.get_into(v.as_mut_slice())?;
        }
        (self.ln, self.force) = r.get()?;
        let c = &mut self.committed;
        for v in [&mut c.du, &mut c.dv, &mut c.n] {
            r.get_into(v.as_mut_slice())?;
        }
        (c.ln, c.force) = r.get()?;
        Ok(())
    }
    fn rayleigh_damping(&self) -> bool {
        self.rayleigh
    }
    fn constant_tangent(&self) -> bool {
        self.geometry == TrussGeometry::Linear && self.material.constant_tangent()
    }
    /// The corotational truss's rate term `n (P dv)^T` is not symmetric.
    fn symmetric_tangent(&self) -> bool {
        self.geometry == TrussGeometry::Linear
    }
    fn type_name(&self) -> &'static str {
        name(self.geometry)
    }

    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }

    fn ndf(&self) -> usize {
        self.ndm
    }

    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        let nd = 2 * self.ndm;
        trial_slice("trial displacements", trial.u, nd)?;
        trial_slice("trial velocities", trial.v, nd)?;
        self.state(self.relative(trial.u), self.relative(trial.v))
    }

    fn resisting_force(&self) -> &[f64] {
        &self.force[..2 * self.ndm]
    }

    fn tangent(&self, mut k: MatMut<'_, f64>) {
        let a = self.area;
        let nn = self.n * self.n.transpose();
        let mut kr = nn * (a * self.material.tangent() / self.l0);
        if self.geometry == TrussGeometry::Corotational {
            let p = M3::identity() - nn;
            kr += p * (self.axial_force() / self.ln);
            // strain rate n . dv / L changes with the chord direction
            let c = self.material.rate_tangent();
            if c != 0.0 {
                kr += self.n * (p * self.dv).transpose() * (a * c / (self.l0 * self.ln));
            }
        }
        self.scatter(&kr, &mut k);
    }

    fn initial_stiffness(&self, mut k: MatMut<'_, f64>) {
        let e0 = self.d0 / self.l0;
        let kr = e0 * e0.transpose() * (self.area * self.material.initial_tangent() / self.l0);
        self.scatter(&kr, &mut k);
    }

    fn has_damping(&self) -> bool {
        true
    }

    fn damping(&self, mut c: MatMut<'_, f64>) {
        let cr = self.n * self.n.transpose() * (self.area * self.material.rate_tangent() / self.l0);
        self.scatter(&cr, &mut c);
    }

    fn has_mass(&self) -> bool {
        self.mass.is_some()
    }

    fn mass(&self, mut m: MatMut<'_, f64>) {
        let Some((rho, consistent)) = self.mass else {
            return;
        };
        let total = rho * self.l0;
        let (diag, off) = if consistent {
            (total / 3.0, total / 6.0)
        } else {
            (total / 2.0, 0.0)
        };
        let d = self.ndm;
        for i in 0..d {
            m[(i, i)] += diag;
            m[(d + i, d + i)] += diag;
            m[(i, d + i)] += off;
            m[(d + i, i)] += off;
        }
    }

    fn commit(&mut self) -> Result<(), ElementError> {
        self.material.commit();
        self.committed = self.kinematics();
        Ok(())
    }

    fn revert(&mut self) {
        self.material.revert();
        self.restore(self.committed);
    }

    fn revert_to_start(&mut self) {
        self.material.revert_to_start();
        self.n = self.d0 / self.l0;
        self.ln = self.l0;
        // The virgin material accepts the zero state (it did in the constructor).
        let _ = self.state(V3::zeros(), V3::zeros());
        self.committed = self.kinematics();
    }

    /// `GlobalForce`; `LocalForce` (the axial force `[N]`); `Deformation` (the elongation
    /// `[strain L]`); `Material { index: 0 }` (`[stress, strain, tangent]`).
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        let m = &self.material;
        match query {
            Response::GlobalForce => Some(self.resisting_force().to_vec()),
            Response::LocalForce => Some(vec![self.axial_force()]),
            Response::Deformation => Some(vec![m.strain() * self.l0]),
            Response::Material { index: 0 } => Some(vec![m.stress(), m.strain(), m.tangent()]),
            _ => None,
        }
    }
}
