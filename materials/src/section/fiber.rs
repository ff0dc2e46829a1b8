//! One fiber of a fiber section and the material it carries.

use crate::uniaxial::{Concrete01, Concrete02, Elastic, ElasticPP, Steel01, Steel02, ENT};
use crate::validate::{finite, positive};
use seisfe_kernel::{MaterialError, UniaxialMaterial};

/// The material of a fiber: the built-in laws are held by value and dispatched statically
/// (no virtual call, no pointer chase in the fiber loop); any other
/// [`UniaxialMaterial`] plugs in through [`FiberMaterial::Other`].
#[derive(Clone, Debug)]
pub enum FiberMaterial {
    /// [`Elastic`].
    Elastic(Elastic),
    /// [`ElasticPP`].
    ElasticPP(ElasticPP),
    /// [`ENT`].
    ENT(ENT),
    /// [`Steel01`].
    Steel01(Steel01),
    /// [`Steel02`].
    Steel02(Steel02),
    /// [`Concrete01`].
    Concrete01(Concrete01),
    /// [`Concrete02`].
    Concrete02(Concrete02),
    /// Any other material, through dynamic dispatch.
    Other(Box<dyn UniaxialMaterial>),
}

/// Calls `$body` with `$m` bound to the inner material, whatever the variant.
macro_rules! dispatch {
    ($self:expr, $m:ident => $body:expr) => {
        match $self {
            FiberMaterial::Elastic($m) => $body,
            FiberMaterial::ElasticPP($m) => $body,
            FiberMaterial::ENT($m) => $body,
            FiberMaterial::Steel01($m) => $body,
            FiberMaterial::Steel02($m) => $body,
            FiberMaterial::Concrete01($m) => $body,
            FiberMaterial::Concrete02($m) => $body,
            FiberMaterial::Other($m) => $body,
        }
    };
}

impl UniaxialMaterial for FiberMaterial {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        dispatch!(self, m => m.save_state(w))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        dispatch!(self, m => m.restore_state(r))?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        dispatch!(self, m => m.type_name())
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        dispatch!(self, m => m.set_trial(strain, strain_rate))
    }
    fn strain(&self) -> f64 {
        dispatch!(self, m => m.strain())
    }
    fn stress(&self) -> f64 {
        dispatch!(self, m => m.stress())
    }
    fn tangent(&self) -> f64 {
        dispatch!(self, m => m.tangent())
    }
    fn rate_tangent(&self) -> f64 {
        dispatch!(self, m => m.rate_tangent())
    }
    fn initial_tangent(&self) -> f64 {
        dispatch!(self, m => m.initial_tangent())
    }
    fn commit(&mut self) {
        dispatch!(self, m => m.commit())
    }
    fn revert(&mut self) {
        dispatch!(self, m => m.revert())
    }
    fn revert_to_start(&mut self) {
        dispatch!(self, m => m.revert_to_start())
    }
}

macro_rules! from_material {
    ($($t:ident),*) => {$(
        impl From<$t> for FiberMaterial {
            fn from(m: $t) -> Self {
                FiberMaterial::$t(m)
            }
        }
    )*};
}
from_material!(Elastic, ElasticPP, ENT, Steel01, Steel02, Concrete01, Concrete02);

impl From<Box<dyn UniaxialMaterial>> for FiberMaterial {
    fn from(m: Box<dyn UniaxialMaterial>) -> Self {
        FiberMaterial::Other(m)
    }
}

/// A fiber: location `(y, z)` in section coordinates, area and material
/// (OpenSees `fiber y z A matTag`).
#[derive(Clone, Debug)]
pub struct Fiber {
    /// Local y coordinate.
    pub y: f64,
    /// Local z coordinate.
    pub z: f64,
    /// Area (> 0).
    pub area: f64,
    /// Its material.
    pub material: FiberMaterial,
}

impl Fiber {
    /// A single fiber; `y, z` finite, `area > 0`.
    pub fn new(
        y: f64,
        z: f64,
        area: f64,
        material: impl Into<FiberMaterial>,
    ) -> Result<Self, MaterialError> {
        Ok(Self {
            y: finite("fiber", "y", y)?,
            z: finite("fiber", "z", z)?,
            area: positive("fiber", "A", area)?,
            material: material.into(),
        })
    }
}
