//! Nonlinear beam-columns with sections at integration points: the force-based
//! ([`ForceBeamColumn`], OpenSees `forceBeamColumn`, and with
//! [`ForceBeamColumn::with_cbdi`] OpenSees `forceBeamColumnCBDI`) and the displacement-based
//! ([`DispBeamColumn`], OpenSees `dispBeamColumn`) elements, 2D and 3D, with any
//! [`CoordTransform`](crate::CoordTransform) and any [`Section`](seisfe_kernel::Section), and
//! the integration rules along the element ([`BeamIntegration`]: Lobatto, Legendre,
//! UserDefined).
//!
//! Both share OpenSees's basic system (2D `[N, M_I, M_J]`, 3D `[N, Mz_I, Mz_J, My_I, My_J,
//! T]`), section sign conventions and recorder queries (`basicForce`, `section i force`,
//! `section i deformation`, `section i fiber y z`).

// Index loops over several small arrays at once read like the equations they implement.
#![allow(clippy::needless_range_loop)]

mod cbdi;
mod compatibility;
mod dense;
mod disp_based;
mod force_based;
mod integration;
mod interpolation;
mod stations;

pub use compatibility::ForceIteration;
pub use disp_based::DispBeamColumn;
pub use force_based::ForceBeamColumn;
pub use integration::{BeamIntegration, HingeKind, SectionRole, MAX_POINTS};
