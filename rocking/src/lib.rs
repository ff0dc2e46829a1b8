//! Rocking: analytical rocking ODEs, impact laws, event-driven integration, spectra, PSDM.
//!
//! * [`ode`]: an event-driven Dormand-Prince 5(4) integrator with dense output.
//! * [`rigid`]: the free-standing rigid block (Eq. 4.1-4.10) and the ODE of the spring
//!   model, with [`rigid::rock`] solving them event by event.
//!
//! * [`flexible`]: the deformable rocking column-foundation (Eq. 4.11-4.27).
//! * [`podium`]: the 3D wobbling rocking podium (Eq. 4.38-4.42).
//! * [`spectra`]: rocking and overturning spectra over pulse period and amplitude.
//! * [`psdm`]: the probabilistic seismic demand model (Eq. 4.43-4.44).
//! * [`fe`]: finite-element rocking models on the seisfe kernel (SM, DRB, impact rocking
//!   element; Section 4.3).
//!
//! Ground motions are [`seisfe_motions::Excitation`]s (m/s²).
//!
//! A block released from a tilt rocks freely; each impact multiplies its angular velocity
//! by Housner's `1 - 1.5 sin² α` (Eq. 4.10), and the first impact comes after a quarter of
//! the free-rocking period, close to Housner's `T = 4/p arccosh(1 / (1 - θ0/α))` for a
//! slender block:
//!
//! ```
//! use seisfe_motions::Excitation;
//! use seisfe_rocking::rigid::{rock, BlockState, RigidBlock};
//! use seisfe_rocking::RockingOptions;
//!
//! struct AtRest;
//! impl Excitation for AtRest {
//!     fn accel(&self, _t: f64) -> f64 { 0.0 }
//! }
//! // half-width 0.25 m, half-height 1.5 m: alpha = atan(1/6)
//! let block = RigidBlock::new(0.25, 1.5)?;
//! let alpha = block.slenderness();
//! let start = BlockState::tilted(0.5 * alpha, 0.0);
//! let r = rock(&block, &AtRest, &start, &RockingOptions::new(3.0))?;
//! let first = r.impacts[0];
//! let ratio = first.omega_after / first.omega_before;
//! assert!((ratio - (1.0 - 1.5 * alpha.sin().powi(2))).abs() < 1e-9);
//! let housner = 4.0 / block.p() * 2f64.acosh(); // 1 / (1 - 1/2) = 2
//! assert!((first.t - housner / 4.0).abs() < alpha * alpha * housner / 4.0);
//! # Ok::<(), seisfe_rocking::RockingError>(())
//! ```
#![warn(missing_docs)]

pub mod error;
pub mod fe;
pub mod flexible;
pub mod ode;
mod options;
pub mod podium;
pub mod psdm;
pub mod rigid;
pub mod spectra;

pub use error::{OdeError, RockingError};
pub use options::{Overturn, RockingOptions};
