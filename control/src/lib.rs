//! # seisfe-control
//!
//! Structural control for seisfe, after Chapter 2 of the dissertation:
//!
//! * [`StateSpace`]: the first-order model `z' = A z + B U + E F_e` (Eq. 2.28-2.29), built
//!   from dense `M, C, K` or extracted from a finite-element [`seisfe_kernel::Domain`] by
//!   static condensation of the massless DOFs ([`StateSpace::from_domain`],
//!   [`CondensedModel`], as UI-SIMCOR, Section 2.1);
//! * [`Care`]: the continuous algebraic Riccati equation (sign-function initialisation,
//!   Newton-Kleinman refinement, PBH stabilisability and Hamiltonian checks, residual);
//! * [`LqrDesign`] / [`LqrController`]: LQR in the dissertation's scaling (Eq. 2.30-2.33) and the
//!   output-weighted form (Eq. 3.6-3.9);
//! * [`SlidingSurface`] / [`SmcController`]: sliding-mode control of Yang et al. (1995) with the
//!   regular-form surface (Eq. a.1-a.6) and the saturated controller (Eq. 2.39, 2.40);
//! * [`Controller`]: the interface a time integrator calls at its predictor state;
//! * [`ControlledAlphaOs`]: the controller inside the alpha-OS time integration of a
//!   finite-element model (predictor form of Section 2.5.2, folded form of Eq. 2.34);
//! * [`simulate()`]: exact-discretisation time stepping of a linear model under control;
//! * [`NoniterativeDesign`]: the noniterative weighted least-squares passive design
//!   (Eq. 2.41-2.49) with the exact bound-constrained solver [`box_qp()`].
//! * [`equivalent_linear()`] / [`dominant_frequency()`]: the energy-based equivalent
//!   stiffness and damping of Eq. 3.10-3.11; [`PerformanceIndex`]: `J*` of Eq. 3.12;
//!   [`SupportRelative`]: a fixed-support design under multi-support excitation (Eq. 3.2).
#![warn(missing_docs)]
// `!(x > 0.0)` is used on purpose: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod box_qp;
pub mod building;
pub mod condensation;
pub mod controlled_alpha_os;
pub mod controller;
mod dense;
pub mod dominant_frequency;
pub mod equivalent_energy;
pub mod error;
pub mod expm;
pub mod lqr;
pub mod lyapunov;
pub mod passive;
pub mod performance;
pub mod riccati;
mod sign;
pub mod simulate;
pub mod sliding;
pub mod smc;
pub mod stabilisability;
pub mod state_space;
pub mod support_relative;

pub use box_qp::{box_qp, BoundState, BoxQpSolution};
pub use building::ShearBuilding;
pub use condensation::CondensedModel;
pub use controlled_alpha_os::{ControlForm, ControlProbe, ControlledAlphaOs};
pub use controller::{Controller, Measurement};
pub use dominant_frequency::{dominant_frequency, fourier_amplitude};
pub use equivalent_energy::{equivalent_linear, EquivalentLinear};
pub use error::ControlError;
pub use expm::expm;
pub use lqr::{LqrController, LqrDesign, OutputMap};
pub use lyapunov::{lyapunov, LyapunovSolution};
pub use passive::{EquivalentAverage, NoniterativeDesign, PassiveDesign};
pub use performance::{Demands, PerformanceIndex};
pub use riccati::{Care, CareSolution};
pub use simulate::{simulate, Discretization, Simulation};
pub use sliding::SlidingSurface;
pub use smc::{SmcController, SmcParameters};
pub use stabilisability::check_pbh;
pub use state_space::StateSpace;
pub use support_relative::{quasi_static_influence, SupportMotion, SupportRelative};
