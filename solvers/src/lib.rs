//! # seisfe-solvers
//!
//! Linear systems, eigen solvers, integrators, nonlinear algorithms and convergence tests
//! for seisfe, each implementing a trait of `seisfe-kernel`.
#![warn(missing_docs)]
// Index loops over several arrays at once read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod eigen;
pub mod linear;

pub mod algorithm;
pub mod integrator;
pub mod setup;
pub mod substructure;
pub mod test;

pub use algorithm::{
    Broyden, KrylovNewton, LinearAlgorithm, ModifiedNewton, Newton, NewtonLineSearch, TangentChoice,
};
pub use integrator::{
    AlphaOs, CentralDifference, DisplacementControl, GeneralizedAlpha, Hht, LoadControl, Newmark,
};
pub use test::{Measure, NormTest};
