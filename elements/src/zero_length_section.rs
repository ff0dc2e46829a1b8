//! OpenSees `zeroLengthSection`: a section between two (usually coincident) nodes.

use crate::springs::Orientation;
use crate::validate::{invalid, trial_slice, two_nodes};
use faer::{Mat, MatMut};
use seisfe_kernel::{Element, ElementError, NodeIdx, Response, Section, SectionCode};

const NAME: &str = "zeroLengthSection";

/// Zero-length section element, OpenSees
/// `element zeroLengthSection tag iNode jNode secTag <-orient x1 x2 x3 yp1 yp2 yp3>`.
///
/// The section deformation is `e = A (u_J - u_I)` in the element's local axes
/// ([`Orientation`], as `-orient`): code `P` takes the relative displacement along local
/// x, `Vy`/`Vz` along local y/z, `T`/`My`/`Mz` the relative rotation about local x/y/z
/// (in 2D with `ndf = 3` the rotation about z). The resisting force is `A^T s` on node J and
/// its opposite on node I, the tangent `A^T k_s A`. As in OpenSees the node distance does
/// not enter.
///
/// With `-orient 0 1 0 -1 0 0` (local x vertical, local y = -global X) a fiber at local `y`
/// sits at global `X = -y`, and the fiber strain `eps_a - y kappa` of a planar fiber section
/// is the opening of the joint there: the contact interface of the deformable rocking body.
#[derive(Clone, Debug)]
pub struct ZeroLengthSection {
    nodes: [NodeIdx; 2],
    ndf: usize,
    section: Box<dyn Section>,
    /// One row of `A` (element DOFs: node I then node J) per section code.
    rows: Vec<[f64; 12]>,
    def: Vec<f64>,
    force: [f64; 12],
    k: Mat<f64>,
    k_init: Mat<f64>,
    ks: Mat<f64>,
    rayleigh: bool,
}

impl ZeroLengthSection {
    /// `zeroLengthSection` between `nodes[0]` (I) and `nodes[1]` (J) in a model of dimension
    /// `ndm` with `ndf` DOFs per node: `(2, 3)` (codes P, Vy, Mz) or `(3, 6)` (all codes).
    /// Errors if the section carries a code the model cannot deform (e.g. `My` in 2D).
    pub fn new(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        ndf: usize,
        section: Box<dyn Section>,
        orient: Orientation,
    ) -> Result<Self, ElementError> {
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        if !matches!((ndm, ndf), (2, 3) | (3, 6)) {
            return Err(invalid(
                NAME,
                format!("ndm = {ndm}, ndf = {ndf} is not supported (use 2/3 or 3/6)"),
            ));
        }
        let axes = orient.axes(NAME)?;
        let rows = section
            .codes()
            .iter()
            .map(|&code| row(code, ndm, ndf, &axes))
            .collect::<Result<Vec<_>, _>>()?;
        let order = rows.len();
        let nd = 2 * ndf;
        let mut ks = Mat::zeros(order, order);
        section.initial_tangent(ks.as_mut());
        let mut k_init = Mat::zeros(nd, nd);
        congruence(&rows, &ks, nd, k_init.as_mut());
        let mut e = Self {
            nodes,
            ndf,
            section,
            rows,
            def: vec![0.0; order],
            force: [0.0; 12],
            k: Mat::zeros(nd, nd),
            k_init,
            ks,
            rayleigh: false,
        };
        e.section.revert_to_start();
        e.refresh();
        Ok(e)
    }

    /// Lets the domain's Rayleigh damping act on the element (OpenSees `-doRayleigh 1`;
    /// without it, as in OpenSees, the element takes none).
    pub fn with_rayleigh(mut self, on: bool) -> Self {
        self.rayleigh = on;
        self
    }

    /// The section (for queries of its fibers).
    pub fn section(&self) -> &dyn Section {
        self.section.as_ref()
    }

    /// Force and tangent from the section's current state.
    fn refresh(&mut self) {
        let nd = 2 * self.ndf;
        self.force = [0.0; 12];
        for (row, s) in self.rows.iter().zip(self.section.resultant()) {
            for (f, a) in self.force[..nd].iter_mut().zip(row) {
                *f += a * s;
            }
        }
        self.ks.fill(0.0);
        self.section.tangent(self.ks.as_mut());
        self.k.fill(0.0);
        congruence(&self.rows, &self.ks, nd, self.k.as_mut());
    }
}

/// The row of `A` of section code `code`.
fn row(
    code: SectionCode,
    ndm: usize,
    ndf: usize,
    axes: &[[f64; 3]; 3],
) -> Result<[f64; 12], ElementError> {
    // (axis, rotational?) of the code
    let (axis, rotation) = match code {
        SectionCode::P => (0, false),
        SectionCode::Vy => (1, false),
        SectionCode::Vz => (2, false),
        SectionCode::T => (0, true),
        SectionCode::My => (1, true),
        SectionCode::Mz => (2, true),
    };
    let mut c = [0.0; 6];
    if ndm == 2 {
        match (axis, rotation) {
            (0 | 1, false) => c[..2].copy_from_slice(&axes[axis][..2]),
            (2, true) => c[2] = axes[2][2],
            _ => {
                return Err(invalid(
                    NAME,
                    format!("section code {code:?} has no deformation in a 2D model"),
                ))
            }
        }
    } else if rotation {
        c[3..6].copy_from_slice(&axes[axis]);
    } else {
        c[..3].copy_from_slice(&axes[axis]);
    }
    let mut r = [0.0; 12];
    for k in 0..ndf {
        r[k] = -c[k];
        r[ndf + k] = c[k];
    }
    Ok(r)
}

/// `k = A^T ks A` (the view is zeroed by the caller).
fn congruence(rows: &[[f64; 12]], ks: &Mat<f64>, nd: usize, mut k: MatMut<'_, f64>) {
    for (a, ra) in rows.iter().enumerate() {
        for (b, rb) in rows.iter().enumerate() {
            let kab = ks[(a, b)];
            if kab == 0.0 {
                continue;
            }
            for j in 0..nd {
                for i in 0..nd {
                    k[(i, j)] += kab * ra[i] * rb[j];
                }
            }
        }
    }
}

impl Element for ZeroLengthSection {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.section.save_state(w)?;
        w.put(&(&self.def, self.force))?;
        crate::state::put_mat(w, &self.k)?;
        crate::state::put_mat(w, &self.ks)?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.section.restore_state(r)?;
        (self.def, self.force) = r.get()?;
        crate::state::get_mat(r, &mut self.k)?;
        crate::state::get_mat(r, &mut self.ks)?;
        Ok(())
    }
    fn rayleigh_damping(&self) -> bool {
        self.rayleigh
    }
    /// `T^T k_s T` with the symmetric section tangent of every built-in section.
    fn symmetric_tangent(&self) -> bool {
        true
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        self.ndf
    }
    fn update(&mut self, trial: &seisfe_kernel::ElementTrial<'_>) -> Result<(), ElementError> {
        let nd = 2 * self.ndf;
        trial_slice("trial displacements", trial.u, nd)?;
        for (d, row) in self.def.iter_mut().zip(&self.rows) {
            *d = (0..nd).map(|k| row[k] * trial.u[k]).sum();
        }
        self.section.set_trial(&self.def)?;
        self.refresh();
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force[..2 * self.ndf]
    }
    fn tangent(&self, mut k: MatMut<'_, f64>) {
        k.copy_from(&self.k);
    }
    fn initial_stiffness(&self, mut k: MatMut<'_, f64>) {
        k.copy_from(&self.k_init);
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        self.section.commit();
        Ok(())
    }
    fn revert(&mut self) {
        self.section.revert();
        self.refresh();
    }
    fn revert_to_start(&mut self) {
        self.section.revert_to_start();
        self.refresh();
    }
    /// `GlobalForce`; `LocalForce` / `SectionForce { 0 }` (the section resultants);
    /// `Deformation` / `SectionDeformation { 0 }` (the section deformations); anything else
    /// (e.g. `Fiber`) is passed to the section.
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::GlobalForce => Some(self.resisting_force().to_vec()),
            Response::LocalForce | Response::SectionForce { point: 0 } => {
                Some(self.section.resultant().to_vec())
            }
            Response::Deformation | Response::SectionDeformation { point: 0 } => {
                Some(self.section.deformation().to_vec())
            }
            other => self.section.response(other),
        }
    }
}
