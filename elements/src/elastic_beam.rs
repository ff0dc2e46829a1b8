//! Elastic beam-column (OpenSees `elasticBeamColumn`), 2D and 3D, with any
//! [`CoordTransform`].
//!
//! Basic stiffness of the Euler-Bernoulli element (OpenSees `ElasticBeam2d/3d`):
//! `EA/L` axially, `[4EI/L 2EI/L; 2EI/L 4EI/L]` on the end rotations about each bending axis
//! and `GJ/L` in torsion; the basic forces are `q = kb v` with `v` the basic deformations of
//! the transformation, and the global force and tangent come from the transformation
//! (including its geometric stiffness).
//!
//! Moment releases (OpenSees `-release` / `-releasez` in 2D, `-releasez` / `-releasey` in
//! 3D, codes 0 none, 1 end I, 2 end J, 3 both; see [`MomentRelease`]) condense the released
//! end moment out of the bending block: with end I released the block becomes
//! `[0 0; 0 3EI/L]` (the propped cantilever's `3EI/L`), with J released `[3EI/L 0; 0 0]`,
//! with both zero, as OpenSees's `ElasticBeam2d/3d` (3.7). The mass matrix is unchanged by a
//! release, as OpenSees's.

use crate::line_mass::LineMass;
use crate::transform::axes::block_rotation;
use crate::transform::{CoordTransform, GeomTransf};
use crate::validate::{positive, two_nodes};
use faer::MatMut;
use nalgebra::SMatrix;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response};

const NAME: &str = "elasticBeamColumn";

/// Section constants of a 2D elastic beam-column (OpenSees `A E Iz`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticSection2d {
    /// Young's modulus `E`.
    pub e: f64,
    /// Cross-section area `A`.
    pub a: f64,
    /// Second moment of area about the local z axis `Iz`.
    pub iz: f64,
}

/// Section constants of a 3D elastic beam-column (OpenSees `A E G J Iy Iz`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticSection3d {
    /// Young's modulus `E`.
    pub e: f64,
    /// Cross-section area `A`.
    pub a: f64,
    /// Second moment of area about the local z axis `Iz`.
    pub iz: f64,
    /// Second moment of area about the local y axis `Iy`.
    pub iy: f64,
    /// Shear modulus `G`.
    pub g: f64,
    /// Torsional constant `J`.
    pub j: f64,
}

/// A moment release at the ends of an elastic beam-column (OpenSees `-release code`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MomentRelease {
    /// No release (code 0).
    #[default]
    None,
    /// The moment at end I is zero (code 1).
    I,
    /// The moment at end J is zero (code 2).
    J,
    /// Both end moments are zero (code 3).
    Both,
}

impl MomentRelease {
    /// The release of OpenSees code `code` (0, 1, 2 or 3).
    pub fn from_code(code: i64) -> Result<Self, ElementError> {
        Ok(match code {
            0 => Self::None,
            1 => Self::I,
            2 => Self::J,
            3 => Self::Both,
            other => {
                return Err(crate::validate::invalid(
                    NAME,
                    format!("release code {other} must be 0 (none), 1 (I), 2 (J) or 3 (both)"),
                ))
            }
        })
    }

    /// Condenses the released end moments out of the bending block on basic DOFs `i`, `j`
    /// of the row-major `n x n` basic stiffness (static condensation of a zero end moment).
    fn condense(self, kb: &mut [f64; 36], n: usize, i: usize, j: usize) {
        let (kept, released) = match self {
            Self::None => return,
            Self::I => (Some(j), i),
            Self::J => (Some(i), j),
            Self::Both => (None, i),
        };
        if kb[released * n + released] == 0.0 {
            return; // already released
        }
        if let Some(k) = kept {
            let condensed = kb[k * n + k]
                - kb[k * n + released] * kb[released * n + k] / kb[released * n + released];
            kb[k * n + k] = condensed;
        } else {
            kb[j * n + j] = 0.0;
        }
        kb[released * n + released] = 0.0;
        kb[i * n + j] = 0.0;
        kb[j * n + i] = 0.0;
    }
}

/// Elastic beam-column element (2D: ndf 3, 3D: ndf 6).
#[derive(Clone, Debug)]
pub struct ElasticBeamColumn {
    nodes: [NodeIdx; 2],
    transf: Box<dyn CoordTransform>,
    nb: usize,
    ndof: usize,
    /// Basic stiffness, row-major `nb x nb`.
    kb: [f64; 36],
    q: [f64; 6],
    force: [f64; 12],
    /// Global mass, row-major `ndof x ndof`.
    mass: [f64; 144],
    has_mass: bool,
}

impl ElasticBeamColumn {
    /// 2D element between `nodes[0]` and `nodes[1]` at `coords` (`ndm` must be 2).
    pub fn new_2d(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        section: ElasticSection2d,
        transf: GeomTransf,
        mass: LineMass,
    ) -> Result<Self, ElementError> {
        if ndm != 2 {
            return Err(crate::validate::invalid(
                NAME,
                format!("new_2d needs ndm = 2, got {ndm}"),
            ));
        }
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        let e = positive(NAME, "E", section.e)?;
        let a = positive(NAME, "A", section.a)?;
        let iz = positive(NAME, "Iz", section.iz)?;
        let transf = transf.build_2d(coords[0], coords[1])?;
        let l = transf.initial_length();
        let mut kb = [0.0; 36];
        kb[0] = e * a / l;
        set_bending(&mut kb, 3, 1, 2, e * iz / l);
        let mut el = Self::assemble(nodes, transf, 3, kb);
        el.set_mass_2d(mass, l)?;
        Ok(el)
    }

    /// 3D element (`ndm` must be 3) with `vecxz` in the local x-z plane (OpenSees
    /// `geomTransf ... vecxz`).
    pub fn new_3d(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        section: ElasticSection3d,
        transf: GeomTransf,
        vecxz: [f64; 3],
        mass: LineMass,
    ) -> Result<Self, ElementError> {
        if ndm != 3 {
            return Err(crate::validate::invalid(
                NAME,
                format!("new_3d needs ndm = 3, got {ndm}"),
            ));
        }
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        let e = positive(NAME, "E", section.e)?;
        let a = positive(NAME, "A", section.a)?;
        let iz = positive(NAME, "Iz", section.iz)?;
        let iy = positive(NAME, "Iy", section.iy)?;
        let g = positive(NAME, "G", section.g)?;
        let j = positive(NAME, "J", section.j)?;
        let transf = transf.build_3d(coords[0], coords[1], vecxz)?;
        let l = transf.initial_length();
        let mut kb = [0.0; 36];
        kb[0] = e * a / l;
        set_bending(&mut kb, 6, 1, 2, e * iz / l);
        set_bending(&mut kb, 6, 3, 4, e * iy / l);
        kb[5 * 6 + 5] = g * j / l;
        let mut el = Self::assemble(nodes, transf, 6, kb);
        el.set_mass_3d(mass, l, j / a)?;
        Ok(el)
    }

    fn assemble(
        nodes: [NodeIdx; 2],
        transf: Box<dyn CoordTransform>,
        nb: usize,
        kb: [f64; 36],
    ) -> Self {
        let ndof = 2 * transf.ndf();
        let mut el = Self {
            nodes,
            transf,
            nb,
            ndof,
            kb,
            q: [0.0; 6],
            force: [0.0; 12],
            mass: [0.0; 144],
            has_mass: false,
        };
        el.recompute();
        el
    }

    /// Releases the end moments about the local z axis (2D: the only bending axis; OpenSees
    /// `-release` / `-releasez`).
    pub fn with_release_z(mut self, release: MomentRelease) -> Self {
        release.condense(&mut self.kb, self.nb, 1, 2);
        self.recompute();
        self
    }

    /// Releases the end moments about the local y axis (3D only; OpenSees `-releasey`).
    pub fn with_release_y(mut self, release: MomentRelease) -> Result<Self, ElementError> {
        if self.nb != 6 {
            return Err(crate::validate::invalid(
                NAME,
                "-releasey needs a 3D element (a 2D element bends about z only)",
            ));
        }
        release.condense(&mut self.kb, 6, 3, 4);
        self.recompute();
        Ok(self)
    }

    /// The coordinate transformation.
    pub fn transformation(&self) -> &dyn CoordTransform {
        self.transf.as_ref()
    }

    /// Basic forces `q = kb v` at the trial state.
    pub fn basic_force(&self) -> &[f64] {
        &self.q[..self.nb]
    }

    fn recompute(&mut self) {
        let v = self.transf.basic_deformation();
        let nb = self.nb;
        for i in 0..nb {
            self.q[i] = (0..nb).map(|j| self.kb[i * nb + j] * v[j]).sum();
        }
        self.transf
            .global_force(&self.q[..nb], &mut self.force[..self.ndof]);
    }

    fn set_mass_2d(&mut self, mass: LineMass, l: f64) -> Result<(), ElementError> {
        let Some((m, consistent)) = mass.per_length(NAME)? else {
            return Ok(());
        };
        let mut ml = SMatrix::<f64, 6, 6>::zeros();
        if consistent {
            axial_mass(&mut ml, 0, 3, m * l);
            bending_mass(&mut ml, [1, 2, 4, 5], m * l, l, 1.0);
        } else {
            for i in [0, 1, 3, 4] {
                ml[(i, i)] = m * l / 2.0;
            }
        }
        let t = block_rotation::<6>(&self.transf.initial_axes());
        self.store_mass(&(t.transpose() * ml * t));
        Ok(())
    }

    fn set_mass_3d(&mut self, mass: LineMass, l: f64, j_over_a: f64) -> Result<(), ElementError> {
        let Some((m, consistent)) = mass.per_length(NAME)? else {
            return Ok(());
        };
        let mut ml = SMatrix::<f64, 12, 12>::zeros();
        if consistent {
            axial_mass(&mut ml, 0, 6, m * l);
            bending_mass(&mut ml, [1, 5, 7, 11], m * l, l, 1.0);
            bending_mass(&mut ml, [2, 4, 8, 10], m * l, l, -1.0);
            axial_mass(&mut ml, 3, 9, m * l * j_over_a);
        } else {
            for i in [0, 1, 2, 6, 7, 8] {
                ml[(i, i)] = m * l / 2.0;
            }
        }
        let t = block_rotation::<12>(&self.transf.initial_axes());
        self.store_mass(&(t.transpose() * ml * t));
        Ok(())
    }

    fn store_mass<const N: usize>(&mut self, mg: &SMatrix<f64, N, N>) {
        for i in 0..N {
            for j in 0..N {
                self.mass[i * N + j] = mg[(i, j)];
            }
        }
        self.has_mass = true;
    }
}

/// Writes `[4k 2k; 2k 4k]` on basic DOFs `i`, `j` of the row-major `n x n` matrix.
fn set_bending(kb: &mut [f64; 36], n: usize, i: usize, j: usize, k: f64) {
    kb[i * n + i] = 4.0 * k;
    kb[j * n + j] = 4.0 * k;
    kb[i * n + j] = 2.0 * k;
    kb[j * n + i] = 2.0 * k;
}

/// Linear shape functions: `m/6 [2 1; 1 2]` on DOFs `i`, `j`.
fn axial_mass<const N: usize>(ml: &mut SMatrix<f64, N, N>, i: usize, j: usize, m: f64) {
    ml[(i, i)] += m / 3.0;
    ml[(j, j)] += m / 3.0;
    ml[(i, j)] += m / 6.0;
    ml[(j, i)] += m / 6.0;
}

/// Cubic Hermitian consistent mass on `[w_I, rot_I, w_J, rot_J]`; `sign` = -1 for bending
/// about local y, where the rotation is `-dw/dx`.
fn bending_mass<const N: usize>(
    ml: &mut SMatrix<f64, N, N>,
    d: [usize; 4],
    m: f64,
    l: f64,
    sign: f64,
) {
    let s = sign * l;
    let c = [
        [156.0, 22.0 * s, 54.0, -13.0 * s],
        [22.0 * s, 4.0 * l * l, 13.0 * s, -3.0 * l * l],
        [54.0, 13.0 * s, 156.0, -22.0 * s],
        [-13.0 * s, -3.0 * l * l, -22.0 * s, 4.0 * l * l],
    ];
    for a in 0..4 {
        for b in 0..4 {
            ml[(d[a], d[b])] += m / 420.0 * c[a][b];
        }
    }
}

impl Element for ElasticBeamColumn {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.transf.save_state(w)?;
        w.put(&self.q)?;
        w.put(&self.force[..])?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.transf.restore_state(r)?;
        self.q = r.get()?;
        r.get_into(&mut self.force)?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }

    fn ndf(&self) -> usize {
        self.ndof / 2
    }

    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        if trial.u.len() < self.ndof {
            return Err(crate::validate::invalid(
                NAME,
                "trial displacement slice too short",
            ));
        }
        self.transf.update(&trial.u[..self.ndof])?;
        self.recompute();
        Ok(())
    }

    fn resisting_force(&self) -> &[f64] {
        &self.force[..self.ndof]
    }

    fn tangent(&self, k: MatMut<'_, f64>) {
        let nb = self.nb;
        self.transf
            .global_stiffness(&self.q[..nb], &self.kb[..nb * nb], k);
    }

    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        let nb = self.nb;
        self.transf.initial_global_stiffness(&self.kb[..nb * nb], k);
    }

    fn constant_tangent(&self) -> bool {
        self.transf.is_linear()
    }

    fn symmetric_tangent(&self) -> bool {
        self.transf.symmetric_tangent()
    }

    fn has_mass(&self) -> bool {
        self.has_mass
    }

    fn mass(&self, mut m: MatMut<'_, f64>) {
        let n = self.ndof;
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] += self.mass[i * n + j];
            }
        }
    }

    fn commit(&mut self) -> Result<(), ElementError> {
        self.transf.commit();
        self.recompute();
        Ok(())
    }

    fn revert(&mut self) {
        self.transf.revert();
        self.recompute();
    }

    fn revert_to_start(&mut self) {
        self.transf.revert_to_start();
        self.recompute();
    }

    /// `GlobalForce`; `LocalForce` (end forces from the basic forces, as OpenSees's
    /// `localForce`: shears `(M_I + M_J) / L`, no P-Delta shear); `Deformation`
    /// (basic deformations); `Named("basicForce")` (basic forces).
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::GlobalForce => Some(self.resisting_force().to_vec()),
            Response::LocalForce => Some(crate::transform::local_force_from_basic(
                self.basic_force(),
                self.transf.initial_length(),
            )),
            Response::Deformation => Some(self.transf.basic_deformation().to_vec()),
            Response::Named(n) if n == "basicForce" => Some(self.basic_force().to_vec()),
            _ => None,
        }
    }
}
