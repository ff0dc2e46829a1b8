//! Fiber layouts: OpenSees's `patch rect/quad/circ` and `layer straight/circ`.

use super::fiber::{Fiber, FiberMaterial};
use crate::validate::{finite, invalid, non_negative, positive};
use seisfe_kernel::MaterialError;

/// A point `(y, z)` of the section plane.
type Point = (f64, f64);

/// A region of the section discretized into fiber cells (OpenSees `patch`).
#[derive(Clone, Debug, PartialEq)]
pub enum Patch {
    /// Quadrilateral with vertices I, J, K, L; `n_ij` cells along I-J and `n_jk` along J-K
    /// (OpenSees `patch quad matTag nIJ nJK yI zI yJ zJ yK zK yL zL`; rectangles too).
    Quad {
        /// Subdivisions along edge I-J.
        n_ij: usize,
        /// Subdivisions along edge J-K.
        n_jk: usize,
        /// Vertices I, J, K, L (either orientation).
        vertices: [Point; 4],
    },
    /// Annular sector, OpenSees `patch circ matTag nc nr yC zC rInt rExt <startAng endAng>`
    /// (angles in degrees from the y axis, default 0 to 360).
    Circ {
        /// Subdivisions around the circumference.
        nc: usize,
        /// Subdivisions along the radius.
        nr: usize,
        /// Centre.
        center: Point,
        /// Inner radius (>= 0).
        int_rad: f64,
        /// Outer radius (> inner).
        ext_rad: f64,
        /// Start angle, degrees.
        start_ang: f64,
        /// End angle, degrees.
        end_ang: f64,
    },
}

fn subdivisions(
    what: &'static str,
    parameter: &'static str,
    n: usize,
) -> Result<usize, MaterialError> {
    if n == 0 {
        Err(invalid(
            what,
            parameter,
            0.0,
            "number of subdivisions must be positive",
        ))
    } else if n > MAX_FIBERS {
        Err(invalid(
            what,
            parameter,
            n as f64,
            "more than 10^7 fibers in one patch or layer",
        ))
    } else {
        Ok(n)
    }
}

/// The most fibers one patch or layer may hold (10^7 fibers of a section already take
/// gigabytes, with a material copy each): more is refused rather than exhausting memory.
const MAX_FIBERS: usize = 10_000_000;

/// Checks that `n1 x n2` cells stay within [`MAX_FIBERS`].
fn cells(what: &'static str, n1: usize, n2: usize) -> Result<(), MaterialError> {
    match n1.checked_mul(n2) {
        Some(n) if n <= MAX_FIBERS => Ok(()),
        _ => Err(invalid(
            what,
            "subdivisions",
            n1 as f64 * n2 as f64,
            "more than 10^7 fibers in one patch",
        )),
    }
}

fn point(what: &'static str, p: Point) -> Result<Point, MaterialError> {
    Ok((finite(what, "y", p.0)?, finite(what, "z", p.1)?))
}

/// One fiber per cell `(y, z, area)`, each with a copy of `material`.
fn to_fibers(cells: Vec<(f64, f64, f64)>, material: FiberMaterial) -> Vec<Fiber> {
    cells
        .into_iter()
        .map(|(y, z, area)| Fiber {
            y,
            z,
            area,
            material: material.clone(),
        })
        .collect()
}

/// Signed area and centroid of a polygon (shoelace formula).
fn polygon(v: &[Point; 4]) -> (f64, Point) {
    let (mut a, mut cy, mut cz) = (0.0, 0.0, 0.0);
    for i in 0..4 {
        let (y0, z0) = v[i];
        let (y1, z1) = v[(i + 1) % 4];
        let cross = y0 * z1 - y1 * z0;
        a += cross;
        cy += (y0 + y1) * cross;
        cz += (z0 + z1) * cross;
    }
    a *= 0.5;
    (a, (cy / (6.0 * a), cz / (6.0 * a)))
}

impl Patch {
    /// Rectangle from corner I `(y_i, z_i)` to the opposite corner J `(y_j, z_j)` with
    /// `ny x nz` cells, OpenSees `patch rect matTag ny nz yI zI yJ zJ`.
    pub fn rect(ny: usize, nz: usize, i: Point, j: Point) -> Result<Self, MaterialError> {
        const W: &str = "patch rect";
        subdivisions(W, "numSubdivY", ny)?;
        subdivisions(W, "numSubdivZ", nz)?;
        cells(W, ny, nz)?;
        let (i, j) = (point(W, i)?, point(W, j)?);
        let area = (j.0 - i.0) * (j.1 - i.1);
        if area == 0.0 {
            return Err(invalid(W, "area", area, "the patch has zero area"));
        }
        Ok(Patch::Quad {
            n_ij: ny,
            n_jk: nz,
            vertices: [i, (j.0, i.1), j, (i.0, j.1)],
        })
    }

    /// Quadrilateral I, J, K, L with `n_ij x n_jk` cells, OpenSees `patch quad`.
    pub fn quad(n_ij: usize, n_jk: usize, vertices: [Point; 4]) -> Result<Self, MaterialError> {
        const W: &str = "patch quad";
        subdivisions(W, "nIJ", n_ij)?;
        subdivisions(W, "nJK", n_jk)?;
        cells(W, n_ij, n_jk)?;
        for v in vertices {
            point(W, v)?;
        }
        let (area, _) = polygon(&vertices);
        if area == 0.0 {
            return Err(invalid(W, "area", area, "the patch has zero area"));
        }
        Ok(Patch::Quad {
            n_ij,
            n_jk,
            vertices,
        })
    }

    /// Full circle or annulus, OpenSees `patch circ matTag nc nr yC zC rInt rExt`.
    pub fn circ(
        nc: usize,
        nr: usize,
        center: Point,
        int_rad: f64,
        ext_rad: f64,
    ) -> Result<Self, MaterialError> {
        Self::circ_sector(nc, nr, center, int_rad, ext_rad, 0.0, 360.0)
    }

    /// Annular sector between `start_ang` and `end_ang` (degrees), OpenSees `patch circ`.
    pub fn circ_sector(
        nc: usize,
        nr: usize,
        center: Point,
        int_rad: f64,
        ext_rad: f64,
        start_ang: f64,
        end_ang: f64,
    ) -> Result<Self, MaterialError> {
        const W: &str = "patch circ";
        subdivisions(W, "numSubdivCirc", nc)?;
        subdivisions(W, "numSubdivRad", nr)?;
        cells(W, nc, nr)?;
        point(W, center)?;
        non_negative(W, "intRad", int_rad)?;
        if finite(W, "extRad", ext_rad)? <= int_rad {
            return Err(invalid(
                W,
                "extRad",
                ext_rad,
                "must exceed intRad (zero area otherwise)",
            ));
        }
        let span = finite(W, "endAng", end_ang)? - finite(W, "startAng", start_ang)?;
        if !(span > 0.0 && span <= 360.0) {
            return Err(invalid(
                W,
                "endAng",
                end_ang,
                "endAng - startAng must lie in (0, 360]",
            ));
        }
        Ok(Patch::Circ {
            nc,
            nr,
            center,
            int_rad,
            ext_rad,
            start_ang,
            end_ang,
        })
    }

    /// The cells `(y, z, area)` of the patch.
    pub fn cells(&self) -> Vec<(f64, f64, f64)> {
        match *self {
            Patch::Quad {
                n_ij,
                n_jk,
                vertices: v,
            } => {
                let map = |xi: f64, eta: f64| -> Point {
                    let n = [
                        0.25 * (1.0 - xi) * (1.0 - eta),
                        0.25 * (1.0 + xi) * (1.0 - eta),
                        0.25 * (1.0 + xi) * (1.0 + eta),
                        0.25 * (1.0 - xi) * (1.0 + eta),
                    ];
                    (
                        (0..4).map(|k| n[k] * v[k].0).sum(),
                        (0..4).map(|k| n[k] * v[k].1).sum(),
                    )
                };
                let (dxi, deta) = (2.0 / n_ij as f64, 2.0 / n_jk as f64);
                let mut cells = Vec::with_capacity(n_ij * n_jk);
                for j in 0..n_jk {
                    let (e0, e1) = (-1.0 + deta * j as f64, -1.0 + deta * (j + 1) as f64);
                    for i in 0..n_ij {
                        let (x0, x1) = (-1.0 + dxi * i as f64, -1.0 + dxi * (i + 1) as f64);
                        let quad = [map(x0, e0), map(x1, e0), map(x1, e1), map(x0, e1)];
                        let (a, (y, z)) = polygon(&quad);
                        cells.push((y, z, a.abs()));
                    }
                }
                cells
            }
            Patch::Circ {
                nc,
                nr,
                center,
                int_rad,
                ext_rad,
                start_ang,
                end_ang,
            } => {
                let dtheta = (end_ang - start_ang).to_radians() / nc as f64;
                let dr = (ext_rad - int_rad) / nr as f64;
                let half = 0.5 * dtheta;
                let mut cells = Vec::with_capacity(nc * nr);
                for j in 0..nr {
                    let (r1, r2) = (int_rad + dr * j as f64, int_rad + dr * (j + 1) as f64);
                    let area = half * (r2 * r2 - r1 * r1);
                    // Centroid radius of an annular sector of half-angle `half`.
                    let rc = 2.0 * half.sin() * (r2.powi(3) - r1.powi(3))
                        / (3.0 * half * (r2 * r2 - r1 * r1));
                    for i in 0..nc {
                        let theta = start_ang.to_radians() + dtheta * (i as f64 + 0.5);
                        cells.push((
                            center.0 + rc * theta.cos(),
                            center.1 + rc * theta.sin(),
                            area,
                        ));
                    }
                }
                cells
            }
        }
    }

    /// Fibers of this patch, each with a copy of `material`.
    pub fn fibers(&self, material: impl Into<FiberMaterial>) -> Vec<Fiber> {
        to_fibers(self.cells(), material.into())
    }
}

/// A row of reinforcing bars (OpenSees `layer`).
#[derive(Clone, Debug, PartialEq)]
pub enum Layer {
    /// Bars evenly spaced from `start` to `end`, both included
    /// (OpenSees `layer straight matTag n A yStart zStart yEnd zEnd`).
    Straight {
        /// Number of bars.
        n: usize,
        /// Area of one bar.
        area: f64,
        /// First bar.
        start: Point,
        /// Last bar.
        end: Point,
    },
    /// Bars on an arc, OpenSees `layer circ matTag n A yC zC r <startAng endAng>`.
    Circ {
        /// Number of bars.
        n: usize,
        /// Area of one bar.
        area: f64,
        /// Centre.
        center: Point,
        /// Radius.
        radius: f64,
        /// Angle of the first bar, degrees.
        start_ang: f64,
        /// Angle of the last bar, degrees.
        end_ang: f64,
    },
}

impl Layer {
    /// Straight layer of `n` bars of area `area`.
    pub fn straight(n: usize, area: f64, start: Point, end: Point) -> Result<Self, MaterialError> {
        const W: &str = "layer straight";
        subdivisions(W, "numFiber", n)?;
        positive(W, "areaFiber", area)?;
        Ok(Layer::Straight {
            n,
            area,
            start: point(W, start)?,
            end: point(W, end)?,
        })
    }

    /// Full circle of `n` bars; as OpenSees, the last bar sits at `360 - 360/n` degrees so
    /// that no two bars coincide.
    pub fn circ(n: usize, area: f64, center: Point, radius: f64) -> Result<Self, MaterialError> {
        subdivisions("layer circ", "numFiber", n)?;
        Self::circ_arc(n, area, center, radius, 0.0, 360.0 - 360.0 / n as f64)
    }

    /// Arc of `n` bars from `start_ang` to `end_ang` (degrees), both included.
    pub fn circ_arc(
        n: usize,
        area: f64,
        center: Point,
        radius: f64,
        start_ang: f64,
        end_ang: f64,
    ) -> Result<Self, MaterialError> {
        const W: &str = "layer circ";
        subdivisions(W, "numFiber", n)?;
        positive(W, "areaFiber", area)?;
        positive(W, "radius", radius)?;
        Ok(Layer::Circ {
            n,
            area,
            center: point(W, center)?,
            radius,
            start_ang: finite(W, "startAng", start_ang)?,
            end_ang: finite(W, "endAng", end_ang)?,
        })
    }

    /// The bars `(y, z, area)`.
    pub fn cells(&self) -> Vec<(f64, f64, f64)> {
        let fraction = |n: usize, i: usize| {
            if n == 1 {
                0.5
            } else {
                i as f64 / (n - 1) as f64
            }
        };
        match *self {
            Layer::Straight {
                n,
                area,
                start,
                end,
            } => (0..n)
                .map(|i| {
                    let t = fraction(n, i);
                    (
                        start.0 + t * (end.0 - start.0),
                        start.1 + t * (end.1 - start.1),
                        area,
                    )
                })
                .collect(),
            Layer::Circ {
                n,
                area,
                center,
                radius,
                start_ang,
                end_ang,
            } => (0..n)
                .map(|i| {
                    let t = if n == 1 { 0.0 } else { fraction(n, i) };
                    let theta = (start_ang + t * (end_ang - start_ang)).to_radians();
                    (
                        center.0 + radius * theta.cos(),
                        center.1 + radius * theta.sin(),
                        area,
                    )
                })
                .collect(),
        }
    }

    /// Fibers of this layer, each with a copy of `material`.
    pub fn fibers(&self, material: impl Into<FiberMaterial>) -> Vec<Fiber> {
        to_fibers(self.cells(), material.into())
    }
}
