//! Seismic protective devices (Chapter 2-3): the MR damper (modified Bouc-Wen model of
//! Spencer et al. 1997, Eq. 2.12-2.14), the elastomeric bearing of the benchmark bridge
//! (Section 3.2.3) and the spring-dashpot soil-structure-interaction macro-element. The
//! nonlinear viscous damper (Eq. 2.20) and the Bouc-Wen isolator are uniaxial materials
//! (`seisfe_materials::Viscous`, `seisfe_materials::BoucWen`) used in a `zeroLength` or
//! `twoNodeLink`.

mod bearing;
mod mr_damper;
mod mr_model;
mod ssi;

pub use bearing::{BearingShear, ElastomericBearing};
pub use mr_damper::{MrDamper, VoltageCommand};
pub use mr_model::{MrDamperParams, MrState, MrStep};
pub use ssi::SsiFoundation;
