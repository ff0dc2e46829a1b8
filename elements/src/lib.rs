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
//!
//! ```
//! use seisfe_elements::{LineMass, Truss, TrussGeometry};
//! use seisfe_kernel::{faer::Mat, Element, ElementTrial, NodeIdx};
//! use seisfe_materials::Elastic;
//! // element truss 1 1 2 0.01 1, from (0, 0) to (3, 4): L = 5, direction (0.6, 0.8)
//! let (e, area) = (200e3, 0.01);
//! let coords: [&[f64]; 2] = [&[0.0, 0.0], &[3.0, 4.0]];
//! let material = Box::new(Elastic::new(e)?);
//! let nodes = [NodeIdx(0), NodeIdx(1)];
//! let (geometry, mass) = (TrussGeometry::Linear, LineMass::None);
//! let mut truss = Truss::new(&nodes, &coords, 2, area, material, geometry, mass)?;
//! // node 2 moves 1e-3 along the axis: axial force EA/L 1e-3, along the axis
//! let u = [0.0, 0.0, 0.6e-3, 0.8e-3];
//! let zero = [0.0; 4];
//! let trial = ElementTrial { u: &u, v: &zero, a: &zero, u_committed: &zero, dt: 0.0, time: 0.0 };
//! truss.update(&trial)?;
//! let ea_l = e * area / 5.0;
//! let f = truss.resisting_force();
//! assert!((f[2] - 0.6 * ea_l * 1e-3).abs() < 1e-9 && (f[3] - 0.8 * ea_l * 1e-3).abs() < 1e-9);
//! // stiffness EA/L [c^2 cs; cs s^2] per node pair
//! let mut k = Mat::zeros(4, 4);
//! truss.tangent(k.as_mut());
//! assert!((k[(0, 0)] - 0.36 * ea_l).abs() < 1e-9 && (k[(0, 3)] + 0.48 * ea_l).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

pub mod beam_column;
pub mod devices;
mod dual;
pub mod elastic_beam;
pub mod impact_rocking;
mod line_mass;
mod matrix;
pub mod springs;
mod state;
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
