//! # seisfe-motions
//!
//! Ground motions for seisfe: PEER AT2 and column readers ([`read`]), the [`GroundMotion`]
//! record with OpenSees `PathSeries` interpolation, generated [`pulses`], integration and
//! baseline correction, intensity measures, elastic response spectra and the rotation of two
//! horizontal components to fault-normal / fault-parallel ([`rotation`]).
//!
//! Everything that drives an analysis implements [`Excitation`] (ground acceleration in
//! m/s² at time t), so solvers take `&dyn Excitation`.
//!
//! ```
//! use seisfe_motions::{pulses::TypeA, Excitation, GroundMotion, G};
//! let pulse = TypeA::new(0.45 * G, 1.0)?;
//! let gm = GroundMotion::from_excitation(&pulse, 0.005, 401)?;
//! let spectrum = gm.response_spectrum(&[0.5, 1.0, 2.0], 0.05)?;
//! assert!(spectrum.psa.iter().all(|&a| a > 0.0));
//! # Ok::<(), seisfe_motions::MotionError>(())
//! ```
#![warn(missing_docs)]

pub mod baseline;
pub mod data;
mod error;
mod excitation;
pub mod integrate;
pub mod intensity;
mod lstsq;
mod motion;
pub mod pulses;
pub mod read;
pub mod rotation;
pub mod spectrum;
mod units;

pub use error::MotionError;
pub use excitation::{Excitation, GroundKinematics};
pub use motion::{GroundMotion, Metadata};
pub use read::{
    detect_format, read_columns, read_peer_at2, read_record, read_record_with, ColumnSpec,
    RecordFormat,
};
pub use units::{Units, G};
