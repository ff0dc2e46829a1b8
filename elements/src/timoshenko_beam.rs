//! Elastic Timoshenko beam (OpenSees `element ElasticTimoshenkoBeam`,
//! `ElasticTimoshenkoBeam2d/3d` by A. Schellenberg), 2D and 3D.
//!
//! A straight prismatic beam with shear deformation: with `phi = 12 E I / (L^2 G A_v)` the
//! ratio of bending to shear flexibility, the local bending stiffness on `[w_I, theta_I,
//! w_J, theta_J]` is
//!
//! ```text
//! E I / (L^3 (1 + phi)) [ 12    6L          -12   6L
//!                         6L    L^2 (4+phi) -6L   L^2 (2-phi)
//!                         -12   -6L         12    -6L
//!                         6L    L^2 (2-phi) -6L   L^2 (4+phi) ]
//! ```
//!
//! (a cantilever's tip deflection is `P L^3 / (3 E I) + P L / (G A_v)`), `EA/L` axially and
//! in 3D `G J / L` in torsion. The element works in the local system of its *initial*
//! geometry (global-to-local rotation `T` of the transformation's axes): forces
//! `q = k_l T u`, global `T^T q`. With a `PDelta` transformation it adds, as OpenSees, the
//! consistent geometric stiffness of the Timoshenko beam times the axial force
//! `N = (k_l T u)_{N_J}` (2D only: OpenSees's 3D element applies none, so seisfe refuses a
//! non-linear transformation in 3D rather than ignore it); the tangent is
//! `T^T (k_l + N k_g) T`, OpenSees's (which omits `dN/du k_g u_l`). A `Corotational`
//! transformation is treated as `PDelta`, as OpenSees does (with a warning there).
//!
//! Mass (`-mass rho`, per unit length): lumped `rho L / 2` on the translations (default),
//! or consistent (`-cMass`): the Timoshenko beam's translational and rotary-inertia
//! matrices (functions of `phi`), linear axial and (3D) torsional `rho J/A` terms.

use crate::line_mass::LineMass;
use crate::transform::axes::{axes_2d, axes_3d, block_rotation};
use crate::transform::GeomTransf;
use crate::validate::{invalid, positive, two_nodes};
use faer::MatMut;
use nalgebra::SMatrix;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response};

const NAME: &str = "ElasticTimoshenkoBeam";

/// Section constants of the 2D element (OpenSees `E G A Iz Avy`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimoshenkoSection2d {
    /// Young's modulus `E`.
    pub e: f64,
    /// Shear modulus `G`.
    pub g: f64,
    /// Area `A`.
    pub a: f64,
    /// Second moment of area about local z, `Iz`.
    pub iz: f64,
    /// Shear area along local y, `Avy`.
    pub avy: f64,
}

/// Section constants of the 3D element (OpenSees `E G A Jx Iy Iz Avy Avz`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimoshenkoSection3d {
    /// Young's modulus `E`.
    pub e: f64,
    /// Shear modulus `G`.
    pub g: f64,
    /// Area `A`.
    pub a: f64,
    /// Torsional constant `Jx`.
    pub jx: f64,
    /// Second moment of area about local y, `Iy`.
    pub iy: f64,
    /// Second moment of area about local z, `Iz`.
    pub iz: f64,
    /// Shear area along local y, `Avy` (bending about z).
    pub avy: f64,
    /// Shear area along local z, `Avz` (bending about y).
    pub avz: f64,
}

/// Local matrices are row-major `n x n` in a 12 x 12 buffer.
type Buf = [f64; 144];

/// Elastic Timoshenko beam element (2D: ndf 3, 3D: ndf 6).
#[derive(Clone, Debug)]
pub struct ElasticTimoshenkoBeam {
    nodes: [NodeIdx; 2],
    /// Element DOFs (6 or 12).
    n: usize,
    /// Index of the axial force at end J in the local force vector (3 or 6).
    axial_j: usize,
    /// Local elastic stiffness `k_l`.
    kl: Buf,
    /// Local geometric stiffness per unit axial force (`None`: linear geometry).
    kg: Option<Buf>,
    /// Global-to-local rotation `T`.
    t: Buf,
    /// Global mass.
    mass: Buf,
    has_mass: bool,
    /// Local end forces at the trial state.
    ql: [f64; 12],
    /// Global end displacements at the trial and the committed state.
    u: [f64; 12],
    u_committed: [f64; 12],
    /// Axial force used by the geometric stiffness at the trial state.
    axial: f64,
    force: [f64; 12],
}

/// Writes the 4 x 4 symmetric bending block `b` (on `[w_I, theta_I, w_J, theta_J]`) into
/// the local DOFs `d` of `m`, with the translation-rotation couplings times `sign` (-1 for
/// bending about local y, where the rotation is `-dw/dx`).
fn put_bending(m: &mut Buf, n: usize, d: [usize; 4], b: [[f64; 4]; 4], sign: f64) {
    for r in 0..4 {
        for c in 0..4 {
            let coupling = (r % 2) != (c % 2);
            let s = if coupling { sign } else { 1.0 };
            m[d[r] * n + d[c]] += s * b[r][c];
        }
    }
}

/// `[diag off; off diag]` added on DOFs `i`, `j` (axial and torsional terms).
fn put_pair(m: &mut Buf, n: usize, i: usize, j: usize, diag: f64, off: f64) {
    m[i * n + i] += diag;
    m[j * n + j] += diag;
    m[i * n + j] += off;
    m[j * n + i] += off;
}

/// Bending stiffness block of a Timoshenko beam (`ei` = `E I`, `phi` the shear ratio).
fn bending_stiffness(ei: f64, l: f64, phi: f64) -> [[f64; 4]; 4] {
    let a = ei / (l * l * l * (1.0 + phi));
    let (s, l2) = (6.0 * l * a, l * l * a);
    [
        [12.0 * a, s, -12.0 * a, s],
        [s, (4.0 + phi) * l2, -s, (2.0 - phi) * l2],
        [-12.0 * a, -s, 12.0 * a, -s],
        [s, (2.0 - phi) * l2, -s, (4.0 + phi) * l2],
    ]
}

/// Consistent geometric stiffness per unit axial force of a Timoshenko beam.
fn bending_geometric(l: f64, phi: f64) -> [[f64; 4]; 4] {
    let b = 1.0 / (30.0 * l * (1.0 + phi).powi(2));
    let g1 = b * (30.0 * phi * phi + 60.0 * phi + 36.0);
    let g2 = b * l * l * (2.5 * phi * phi + 5.0 * phi + 4.0);
    let g3 = -b * l * l * (2.5 * phi * phi + 5.0 * phi + 1.0);
    let s = 3.0 * b * l;
    [
        [g1, s, -g1, s],
        [s, g2, -s, g3],
        [-g1, -s, g1, -s],
        [s, g3, -s, g2],
    ]
}

/// Consistent bending mass (translational plus rotary inertia) of a Timoshenko beam with
/// mass per length `rho` and rotary inertia per length `rho I / A`.
fn bending_mass(rho: f64, i_over_a: f64, l: f64, phi: f64) -> [[f64; 4]; 4] {
    let (p2, c1) = (phi * phi, rho * l / 210.0 / (1.0 + phi).powi(2));
    let t11 = c1 * (70.0 * p2 + 147.0 * phi + 78.0);
    let t13 = c1 * (35.0 * p2 + 63.0 * phi + 27.0);
    let t22 = c1 * l * l / 4.0 * (7.0 * p2 + 14.0 * phi + 8.0);
    let t24 = -c1 * l * l / 4.0 * (7.0 * p2 + 14.0 * phi + 6.0);
    let t12 = c1 * l / 4.0 * (35.0 * p2 + 77.0 * phi + 44.0);
    let t14 = -c1 * l / 4.0 * (35.0 * p2 + 63.0 * phi + 26.0);
    let c2 = rho * i_over_a / (30.0 * l * (1.0 + phi).powi(2));
    let r11 = 36.0 * c2;
    let r22 = c2 * l * l * (10.0 * p2 + 5.0 * phi + 4.0);
    let r24 = c2 * l * l * (5.0 * p2 - 5.0 * phi - 1.0);
    let r12 = -c2 * l * (15.0 * phi - 3.0);
    [
        [t11 + r11, t12 + r12, t13 - r11, t14 + r12],
        [t12 + r12, t22 + r22, -t14 - r12, t24 + r24],
        [t13 - r11, -t14 - r12, t11 + r11, -t12 - r12],
        [t14 + r12, t24 + r24, -t12 - r12, t22 + r22],
    ]
}

impl ElasticTimoshenkoBeam {
    /// 2D element (`ndm` must be 2). `transf` Linear: small displacements; PDelta (or
    /// Corotational, treated as PDelta as OpenSees): plus the geometric stiffness.
    pub fn new_2d(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        s: TimoshenkoSection2d,
        transf: GeomTransf,
        mass: LineMass,
    ) -> Result<Self, ElementError> {
        if ndm != 2 {
            return Err(invalid(NAME, format!("new_2d needs ndm = 2, got {ndm}")));
        }
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        let (e, g) = (positive(NAME, "E", s.e)?, positive(NAME, "G", s.g)?);
        let (a, iz) = (positive(NAME, "A", s.a)?, positive(NAME, "Iz", s.iz)?);
        let avy = positive(NAME, "Avy", s.avy)?;
        let (l, axes) = axes_2d(NAME, coords[0], coords[1])?;
        let phi = 12.0 * e * iz / (l * l * g * avy);
        let n = 6;
        let mut kl = [0.0; 144];
        put_pair(&mut kl, n, 0, 3, e * a / l, -e * a / l);
        put_bending(
            &mut kl,
            n,
            [1, 2, 4, 5],
            bending_stiffness(e * iz, l, phi),
            1.0,
        );
        let kg = (transf != GeomTransf::Linear).then(|| {
            let mut kg = [0.0; 144];
            put_bending(&mut kg, n, [1, 2, 4, 5], bending_geometric(l, phi), 1.0);
            kg
        });
        let mut m = [0.0; 144];
        let has_mass = match mass.per_length(NAME)? {
            None => false,
            Some((rho, false)) => {
                for i in [0, 1, 3, 4] {
                    m[i * n + i] = 0.5 * rho * l;
                }
                true
            }
            Some((rho, true)) => {
                put_pair(&mut m, n, 0, 3, rho * l / 3.0, rho * l / 6.0);
                let b = bending_mass(rho, iz / a, l, phi);
                put_bending(&mut m, n, [1, 2, 4, 5], b, 1.0);
                true
            }
        };
        let t = block_rotation::<6>(&axes);
        Ok(Self::assemble(nodes, n, kl, kg, rotation(&t), m, has_mass))
    }

    /// 3D element (`ndm` must be 3) with `vecxz` in the local x-z plane. Only a `Linear`
    /// transformation: OpenSees's `ElasticTimoshenkoBeam3d` applies no geometric stiffness
    /// whatever its transformation, so PDelta and Corotational are refused.
    pub fn new_3d(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        s: TimoshenkoSection3d,
        transf: GeomTransf,
        vecxz: [f64; 3],
        mass: LineMass,
    ) -> Result<Self, ElementError> {
        if ndm != 3 {
            return Err(invalid(NAME, format!("new_3d needs ndm = 3, got {ndm}")));
        }
        if transf != GeomTransf::Linear {
            return Err(invalid(
                NAME,
                format!(
                    "the 3D element takes a Linear transformation only, not {transf:?} \
                     (OpenSees's ElasticTimoshenkoBeam3d ignores its geometric stiffness)"
                ),
            ));
        }
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        let (e, g) = (positive(NAME, "E", s.e)?, positive(NAME, "G", s.g)?);
        let (a, jx) = (positive(NAME, "A", s.a)?, positive(NAME, "Jx", s.jx)?);
        let (iy, iz) = (positive(NAME, "Iy", s.iy)?, positive(NAME, "Iz", s.iz)?);
        let (avy, avz) = (positive(NAME, "Avy", s.avy)?, positive(NAME, "Avz", s.avz)?);
        let (l, axes) = axes_3d(NAME, coords[0], coords[1], vecxz)?;
        let phi_y = 12.0 * e * iy / (l * l * g * avz);
        let phi_z = 12.0 * e * iz / (l * l * g * avy);
        let n = 12;
        let (dz, dy) = ([1, 5, 7, 11], [2, 4, 8, 10]);
        let mut kl = [0.0; 144];
        put_pair(&mut kl, n, 0, 6, e * a / l, -e * a / l);
        put_pair(&mut kl, n, 3, 9, g * jx / l, -g * jx / l);
        put_bending(&mut kl, n, dz, bending_stiffness(e * iz, l, phi_z), 1.0);
        put_bending(&mut kl, n, dy, bending_stiffness(e * iy, l, phi_y), -1.0);
        let mut m = [0.0; 144];
        let has_mass = match mass.per_length(NAME)? {
            None => false,
            Some((rho, false)) => {
                for i in [0, 1, 2, 6, 7, 8] {
                    m[i * n + i] = 0.5 * rho * l;
                }
                true
            }
            Some((rho, true)) => {
                put_pair(&mut m, n, 0, 6, rho * l / 3.0, rho * l / 6.0);
                let rj = rho * jx / a * l;
                put_pair(&mut m, n, 3, 9, rj / 3.0, rj / 6.0);
                put_bending(&mut m, n, dz, bending_mass(rho, iz / a, l, phi_z), 1.0);
                put_bending(&mut m, n, dy, bending_mass(rho, iy / a, l, phi_y), -1.0);
                true
            }
        };
        let t = block_rotation::<12>(&axes);
        Ok(Self::assemble(
            nodes,
            n,
            kl,
            None,
            rotation(&t),
            m,
            has_mass,
        ))
    }

    fn assemble(
        nodes: [NodeIdx; 2],
        n: usize,
        kl: Buf,
        kg: Option<Buf>,
        t: Buf,
        local_mass: Buf,
        has_mass: bool,
    ) -> Self {
        let mut mass = [0.0; 144];
        congruent(&t, &local_mass, n, &mut mass);
        Self {
            nodes,
            n,
            axial_j: n / 2,
            kl,
            kg,
            t,
            mass,
            has_mass,
            ql: [0.0; 12],
            u: [0.0; 12],
            u_committed: [0.0; 12],
            axial: 0.0,
            force: [0.0; 12],
        }
    }

    /// Local end forces `[N_I, V_I, M_I, N_J, V_J, M_J]` (2D) at the trial state, as
    /// OpenSees's `localForce`.
    pub fn local_force(&self) -> &[f64] {
        &self.ql[..self.n]
    }

    /// Sets the trial state from global end displacements `u`.
    fn set_displacement(&mut self, u: &[f64]) {
        let n = self.n;
        self.u[..n].copy_from_slice(&u[..n]);
        let mut ul = [0.0; 12];
        mat_vec(&self.t, n, &u[..n], &mut ul[..n]);
        mat_vec(&self.kl, n, &ul[..n], &mut self.ql[..n]);
        self.axial = self.ql[self.axial_j];
        if let Some(kg) = &self.kg {
            let mut g = [0.0; 12];
            mat_vec(kg, n, &ul[..n], &mut g[..n]);
            for (q, g) in self.ql[..n].iter_mut().zip(&g[..n]) {
                *q += self.axial * g;
            }
        }
        for i in 0..n {
            self.force[i] = (0..n).map(|r| self.t[r * n + i] * self.ql[r]).sum();
        }
    }

    /// Adds `T^T k T` into `k_out`.
    fn add_global(&self, k: &Buf, mut out: MatMut<'_, f64>) {
        let n = self.n;
        let mut g = [0.0; 144];
        congruent(&self.t, k, n, &mut g);
        for i in 0..n {
            for j in 0..n {
                out[(i, j)] += g[i * n + j];
            }
        }
    }
}

/// Copies a fixed-size rotation into a row-major buffer.
fn rotation<const N: usize>(t: &SMatrix<f64, N, N>) -> Buf {
    let mut b = [0.0; 144];
    for i in 0..N {
        for j in 0..N {
            b[i * N + j] = t[(i, j)];
        }
    }
    b
}

/// `y = A x` for a row-major `n x n` buffer.
fn mat_vec(a: &Buf, n: usize, x: &[f64], y: &mut [f64]) {
    for i in 0..n {
        y[i] = (0..n).map(|j| a[i * n + j] * x[j]).sum();
    }
}

/// `out = T^T k T` for row-major `n x n` buffers.
fn congruent(t: &Buf, k: &Buf, n: usize, out: &mut Buf) {
    let mut kt = [0.0; 144];
    for i in 0..n {
        for j in 0..n {
            kt[i * n + j] = (0..n).map(|r| k[i * n + r] * t[r * n + j]).sum();
        }
    }
    for i in 0..n {
        for j in 0..n {
            out[i * n + j] = (0..n).map(|r| t[r * n + i] * kt[r * n + j]).sum();
        }
    }
}

impl Element for ElasticTimoshenkoBeam {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(&(self.ql, self.u, self.u_committed, self.axial, self.force))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        (self.ql, self.u, self.u_committed, self.axial, self.force) = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }

    fn ndf(&self) -> usize {
        self.n / 2
    }

    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        if trial.u.len() < self.n {
            return Err(invalid(NAME, "trial displacement slice too short"));
        }
        if let Some(v) = trial.u[..self.n].iter().find(|v| !v.is_finite()) {
            return Err(invalid(
                NAME,
                format!("trial displacement {v} is not finite"),
            ));
        }
        self.set_displacement(trial.u);
        Ok(())
    }

    fn resisting_force(&self) -> &[f64] {
        &self.force[..self.n]
    }

    fn tangent(&self, k: MatMut<'_, f64>) {
        match &self.kg {
            None => self.add_global(&self.kl, k),
            Some(kg) => {
                let mut kt = self.kl;
                for (a, g) in kt.iter_mut().zip(kg) {
                    *a += self.axial * g;
                }
                self.add_global(&kt, k);
            }
        }
    }

    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        self.add_global(&self.kl, k);
    }

    fn has_mass(&self) -> bool {
        self.has_mass
    }

    fn mass(&self, mut m: MatMut<'_, f64>) {
        let n = self.n;
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] += self.mass[i * n + j];
            }
        }
    }

    fn commit(&mut self) -> Result<(), ElementError> {
        self.u_committed = self.u;
        Ok(())
    }

    fn revert(&mut self) {
        let u = self.u_committed;
        self.set_displacement(&u);
    }

    fn revert_to_start(&mut self) {
        self.u_committed = [0.0; 12];
        self.set_displacement(&[0.0; 12]);
    }

    /// `GlobalForce`; `LocalForce` (OpenSees's `localForce`: the local end forces).
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::GlobalForce => Some(self.resisting_force().to_vec()),
            Response::LocalForce => Some(self.local_force().to_vec()),
            _ => None,
        }
    }
}
