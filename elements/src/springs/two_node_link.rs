//! OpenSees `twoNodeLink` of finite (or zero) length.

use super::orientation::{direction_coefficients, Orientation};
use super::set::SpringSet;
use super::zero_length::check_materials;
use crate::matrix::{norm, unit};
use crate::validate::{invalid, two_nodes};
use seisfe_kernel::{ElementError, NodeIdx, UniaxialMaterial};

const NAME: &str = "twoNodeLink";

/// Options of a [`TwoNodeLink`] (OpenSees `-orient` and `-shearDist`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkOptions {
    /// Local x axis; `None`: from node I to node J (global X for a zero-length link).
    pub x: Option<[f64; 3]>,
    /// Vector in the local x-y plane; `None`: `(-x_2, x_1, 0)` (the in-plane normal of `x`;
    /// give it explicitly for a link along global Z).
    pub yp: Option<[f64; 3]>,
    /// Position of the shear centre from node I as a fraction of the length (default 0.5).
    pub shear_dist: f64,
}

impl Default for LinkOptions {
    fn default() -> Self {
        Self {
            x: None,
            yp: None,
            shear_dist: 0.5,
        }
    }
}

/// Two-node link: material `i` acts on the basic deformation along local direction
/// `dirs[i]` (1-based as in [`super::ZeroLength`]): the relative displacement of J with
/// respect to I along the local axes; for the shear directions of a link of length `L` with
/// rotational DOFs, minus the rotations times their lever arms to the shear centre
/// (`d_y = u_yJ - u_yI - L (s rz_I + (1 - s) rz_J)`, `d_z = u_zJ - u_zI + L (s ry_I +
/// (1 - s) ry_J)`, `s = shear_dist`) as OpenSees. Small displacements; the P-Delta moment
/// distribution of OpenSees (`-pDelta`) is not implemented.
#[derive(Clone, Debug)]
pub struct TwoNodeLink {
    core: SpringSet,
}

impl TwoNodeLink {
    /// `twoNodeLink` between `nodes[0]` and `nodes[1]` at `coords`, dimension `ndm`, first
    /// `ndf` DOFs of each node (1/1, 2/2, 2/3, 3/3 or 3/6), one material per entry of `dirs`.
    pub fn new(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        ndf: usize,
        materials: Vec<Box<dyn UniaxialMaterial>>,
        dirs: &[usize],
        options: LinkOptions,
    ) -> Result<Self, ElementError> {
        let (nodes, x) = two_nodes(NAME, nodes, coords, ndm)?;
        check_materials(NAME, &materials, dirs)?;
        let s = options.shear_dist;
        if !s.is_finite() {
            return Err(invalid(NAME, format!("shear_dist = {s} is not finite")));
        }
        let chord = [0, 1, 2].map(|i| x[1][i] - x[0][i]);
        let len = norm(chord);
        let scale = x.iter().flatten().fold(1.0_f64, |m, v| m.max(v.abs()));
        let xa = match options.x {
            Some(v) => v,
            None => unit(chord, scale).unwrap_or([1.0, 0.0, 0.0]),
        };
        let yp = options.yp.unwrap_or([-xa[1], xa[0], 0.0]);
        let axes = Orientation { x: xa, yp }.axes(NAME)?;
        // local DOF coefficients of each local direction of one node
        let local: Vec<[f64; 6]> = (1..=ndf)
            .map(|d| direction_coefficients(NAME, ndm, ndf, d, &axes))
            .collect::<Result<_, _>>()?;
        let rows = dirs
            .iter()
            .map(|&d| {
                direction_coefficients(NAME, ndm, ndf, d, &axes)?;
                // basic row in local DOFs: (node, local dof, coefficient)
                let mut terms = vec![(0, d - 1, -1.0), (1, d - 1, 1.0)];
                match (ndf, d) {
                    (3, 2) if ndm == 2 => {
                        terms.push((0, 2, -s * len));
                        terms.push((1, 2, -(1.0 - s) * len));
                    }
                    (6, 2) => {
                        terms.push((0, 5, -s * len));
                        terms.push((1, 5, -(1.0 - s) * len));
                    }
                    (6, 3) => {
                        terms.push((0, 4, s * len));
                        terms.push((1, 4, (1.0 - s) * len));
                    }
                    _ => {}
                }
                let mut row = [0.0; 12];
                for (node, ld, coef) in terms {
                    for k in 0..ndf {
                        row[node * ndf + k] += coef * local[ld][k];
                    }
                }
                Ok(row)
            })
            .collect::<Result<Vec<_>, ElementError>>()?;
        Ok(Self {
            core: SpringSet::new(NAME, nodes, ndf, rows, materials)?,
        })
    }

    /// Lets the domain's Rayleigh damping act on the element (OpenSees `-doRayleigh 1`;
    /// without it, as in OpenSees, the element takes none).
    pub fn with_rayleigh(mut self, on: bool) -> Self {
        self.core.rayleigh = on;
        self
    }
}

super::delegate_element!(TwoNodeLink);
