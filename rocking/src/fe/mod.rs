//! Finite-element rocking models built on the seisfe kernel (Section 4.3): the spring model
//! ([`SpringModel`], Section 4.3.2(1)), the deformable rocking body
//! ([`DeformableRockingBody`], Section 4.3.2(2)) and the column rocking on a rotational spring
//! with the zero-length impact rocking element ([`ImpactRockingColumn`], Section 4.3.3),
//! with the ODE of that impact model ([`ImpactRockingOde`]) to verify it; and the SM, DRB
//! and augmented DRB (support springs and dashpots of [`HalfSpace`], Gazetas 1983) of a
//! flexible column-foundation ([`RockingPier`], Section 4.3.2(3)-(4)).
//!
//! Each builder returns a [`ColumnModel`]: a 2D domain (ndm 2, ndf 3) in which the gravity
//! stage has been run (static LoadControl 0.1 x 10, `loadConst -time 0`, as the OpenSees
//! scripts of `reference/rock_sm` and `reference/rock_drb`); [`ColumnModel::run`] then
//! applies a uniform ground acceleration along x and records the rocking response. Rotations
//! follow the references' convention: `θ > 0` when the top moves towards `+x`, i.e. minus
//! the OpenSees rotation about z.

mod column;
mod drb;
mod error;
mod gazetas;
mod impact;
mod impact_ode;
mod pier;
mod run;
mod spring_model;

pub use column::{ColumnBeams, ColumnModel};
pub use drb::DeformableRockingBody;
pub use error::FeError;
pub use gazetas::{FootingImpedance, HalfSpace};
pub use impact::{ImpactBody, ImpactRockingColumn};
pub use impact_ode::{ImpactOdeResponse, ImpactRockingOde};
pub use pier::{PierModel, RockingPier};
pub use run::{FeHistory, Scheme, TransientOptions};
pub use spring_model::SpringModel;

#[cfg(test)]
mod tests;
