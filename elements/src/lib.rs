//! # seisfe-elements
//!
//! Elements for seisfe, implementing [`seisfe_kernel::Element`]: the elastic beam-column
//! (2D and 3D), the truss and corotational truss, `zeroLength` and `twoNodeLink`, and the
//! coordinate transformations of frame elements ([`CoordTransform`]: Linear, PDelta and
//! Corotational, 2D and 3D).
//!
//! Elements never reference the domain: a constructor takes the node indices, the node
//! coordinates (one `&[f64]` of length `ndm` per node) and the problem dimension `ndm`, and
//! validates everything, returning [`ElementError::InvalidInput`](seisfe_kernel::ElementError)
//! for bad input. State determination and tangent formation allocate nothing: every buffer
//! is sized in the constructor and small matrices are `nalgebra` fixed-size types.
//!
//! Parameter names and conventions follow OpenSees (`elasticBeamColumn`, `geomTransf` with
//! `vecxz`, `truss`/`corotTruss` with mass per length `rho`, `zeroLength -dir -orient`,
//! `twoNodeLink`), so a model moves across without re-deriving numbers.
#![warn(missing_docs)]

pub mod beam_column;
pub mod devices;
mod dual;
pub mod elastic_beam;
pub mod impact_rocking;
mod line_mass;
mod matrix;
pub mod springs;
pub mod timoshenko_beam;
pub mod transform;
pub mod truss;
mod validate;
pub mod zero_length_section;

pub use beam_column::{
    BeamIntegration, DispBeamColumn, ForceBeamColumn, ForceIteration, HingeKind, SectionRole,
};
pub use devices::{
    ElastomericBearing, MrDamper, MrDamperParams, MrState, SsiFoundation, VoltageCommand,
};
pub use elastic_beam::{ElasticBeamColumn, ElasticSection2d, ElasticSection3d, MomentRelease};
pub use impact_rocking::{ImpactPhase, ImpactRockingParams, ZeroLengthImpactRocking};
pub use line_mass::LineMass;
pub use springs::{LinkOptions, Orientation, TwoNodeLink, ZeroLength};
pub use timoshenko_beam::{ElasticTimoshenkoBeam, TimoshenkoSection2d, TimoshenkoSection3d};
pub use transform::{
    CoordTransform, CorotTransf2d, CorotTransf3d, GeomTransf, LinearTransf2d, LinearTransf3d,
};
pub use truss::{Truss, TrussGeometry};
pub use zero_length_section::ZeroLengthSection;
