//! # seisfe-models
//!
//! Reusable structural models: each a set of typed parameters with defaults from the
//! dissertation (the constants of each module cite their table, section or equation) and a
//! builder that returns a [`seisfe_kernel::Domain`] with what the analyses need. Models take
//! their data as parameters (records are read through the data directory, `SEISFE_DATA`);
//! reading OpenSees reference results is the caller's (the validation crate's) business.
//! Errors are this crate's [`Error`].
//!
//! * [`shear_building`](mod@shear_building): the inelastic shear building of Chapter 2 (Table 2.2);
//! * [`frame`]: plane moment frames and regular 3D frames of elastic beam-columns;
//! * [`frame9`], [`frame9_fiber`]: the 9-story steel frame of `reference/frame_modal_pdelta`;
//! * [`hit3`]: the 3-story device frame of Section 2.4, monolithic and partitioned;
//! * [`shear8_control`]: the eight-story building under active control (Section 2.5.3);
//! * [`bridge2`]: the isolated bridge of Chapter 3 (geometry and records, model, control
//!   design, tuning);
//! * [`fiber_wall`]: the RC wall of `reference/fiber_cyclic`;
//! * [`wall9`], [`rocking_wall`]: the 9-story RC wall of Section 5.3, fixed and rocking;
//! * [`wall_frame`]: the 9-story rocking wall-frame building of Section 5.4 and its records;
//! * [`excitation`]: ground motions as time series and load patterns.
#![warn(missing_docs)]
// Index loops over several arrays at once read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod bridge2;
mod error;
pub mod excitation;
pub mod fiber_wall;
pub mod frame;
pub mod frame9;
pub mod frame9_fiber;
pub mod hit3;
pub mod rocking_wall;
pub mod shear8_control;
pub mod shear_building;
pub mod wall9;
pub mod wall_frame;

pub use error::Error;
pub use frame::{grid_frame_3d, MemberProps, PlaneFrame};
pub use shear_building::{
    shear_building, shear_building_per_story, ShearBuildingParams, StoryDampers,
};
