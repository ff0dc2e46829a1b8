//! The reinforced-concrete members of the special moment frame (Figs. 5.17-5.18, whose
//! drawings are not in the text): rectangular fiber sections of the Table 5.4 concretes
//! (confined core, unconfined cover) and the Table 5.3 bars.

use crate::fiber_wall::material as wall_material;
use crate::Error;
use seisfe_materials::{Fiber, FiberMaterial, FiberSection2d, Patch, Steel02};

/// Area of a #6 bar (in²).
pub const BAR_6: f64 = 0.44;
/// Area of a #8 bar (in²).
pub const BAR_8: f64 = 0.79;

/// A bar size of Table 5.3 (`#5` and `#11` are the wall's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bar {
    /// #6: Steel02(65, 29000, 0.01, 16, 0.925, 0.15), 0.44 in².
    No6,
    /// #8: Steel02(65, 29000, 0.01, 17, 0.925, 0.15), 0.79 in².
    No8,
}

impl Bar {
    /// Area of one bar (in²).
    pub fn area(self) -> f64 {
        match self {
            Bar::No6 => BAR_6,
            Bar::No8 => BAR_8,
        }
    }

    /// Its Steel02 of Table 5.3.
    pub fn material(self) -> Result<FiberMaterial, Error> {
        let r0 = match self {
            Bar::No6 => 16.0,
            Bar::No8 => 17.0,
        };
        Ok(Steel02::with_transition(65.0, 29000.0, 0.01, r0, 0.925, 0.15)?.into())
    }
}

/// A rectangular RC member: width `b` (out of plane), depth `h` (in the frame's plane),
/// clear cover to the bar centres `cover`, and layers of bars `(count, offset)` with the
/// offset of the layer from the section's centre along the depth (positive towards the top
/// or the `+x` face). Fibers: the confined core (Table 5.4, confined) in `core_fibers`
/// layers through the depth, the two cover strips over the depth (one fiber each), and the
/// two side covers (unconfined) beside the core as one fiber per core layer (the section is
/// planar: only a fiber's depth and area count).
#[derive(Clone, Debug, PartialEq)]
pub struct RcMember {
    /// Width (in).
    pub b: f64,
    /// Depth (in).
    pub h: f64,
    /// Cover to the bar centres (in); the confined core is the region inside it.
    pub cover: f64,
    /// Bar size.
    pub bar: Bar,
    /// Layers of bars: `(count, offset from the centre along the depth)`.
    pub layers: Vec<(usize, f64)>,
    /// Fiber layers of the confined core through the depth.
    pub core_fibers: usize,
}

impl RcMember {
    /// Total steel area (in²).
    pub fn steel_area(&self) -> f64 {
        self.layers.iter().map(|l| l.0 as f64).sum::<f64>() * self.bar.area()
    }

    /// Gross area (in²).
    pub fn gross_area(&self) -> f64 {
        self.b * self.h
    }

    /// The fiber section (Table 5.4 concretes, Table 5.3 bars).
    pub fn section(&self) -> Result<FiberSection2d, Error> {
        let (b, h, c) = (self.b, self.h, self.cover);
        if !(b > 2.0 * c && h > 2.0 * c && c > 0.0) || self.core_fibers == 0 {
            return Err(Error::Invalid {
                model: "wall-frame RC member",
                reason: format!(
                    "b = {b}, h = {h} must exceed twice the cover {c} > 0, with core fibers >= 1"
                ),
            });
        }
        let (yc, zc) = (h / 2.0 - c, b / 2.0 - c);
        let mut fibers = Vec::new();
        let confined = wall_material(1)?;
        let unconfined = wall_material(2)?;
        // core, then the cover strips above and below, then the side covers (z only sets
        // the areas: the section is planar)
        fibers.extend(Patch::rect(self.core_fibers, 1, (-yc, -zc), (yc, zc))?.fibers(confined));
        fibers.extend(
            Patch::rect(1, 1, (yc, -b / 2.0), (h / 2.0, b / 2.0))?.fibers(unconfined.clone()),
        );
        fibers.extend(
            Patch::rect(1, 1, (-h / 2.0, -b / 2.0), (-yc, b / 2.0))?.fibers(unconfined.clone()),
        );
        fibers.extend(
            Patch::rect(
                self.core_fibers,
                1,
                (-yc, -b / 2.0),
                (yc, -b / 2.0 + 2.0 * c),
            )?
            .fibers(unconfined),
        );
        let steel = self.bar.material()?;
        for &(n, y) in &self.layers {
            if n == 0 || y.abs() > yc + 1e-9 {
                return Err(Error::Invalid {
                    model: "wall-frame RC member",
                    reason: format!("bar layer ({n} bars at {y} in) empty or outside the core"),
                });
            }
            fibers.push(Fiber::new(
                y,
                0.0,
                n as f64 * self.bar.area(),
                steel.clone(),
            )?);
        }
        Ok(FiberSection2d::new(fibers)?)
    }
}
