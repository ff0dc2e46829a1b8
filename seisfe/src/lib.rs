//! # seisfe
//!
//! Nonlinear seismic analysis of structures in Rust: a trait-based finite-element kernel in
//! the spirit of OpenSees (Element, UniaxialMaterial, Section, Integrator, Algorithm,
//! ConvergenceTest, LinearSolver), with materials, elements, solvers, ground motions and
//! rocking models. This facade re-exports the workspace crates and offers a [`prelude`].
//!
//! ```
//! use seisfe::prelude::*;
//! // an SDOF: fixed node 0, node 1 with mass 1 t, an elastic spring of 100 kN/m
//! let mut d = Domain::new(1, 1)?;
//! d.add_node(NodeTag(0), &[0.0])?;
//! d.add_node(NodeTag(1), &[0.0])?;
//! d.fix(NodeTag(0), &[true])?;
//! d.set_mass(NodeTag(1), &[1.0])?;
//! d.add_element_with(EleTag(1), &[NodeTag(0), NodeTag(1)], |nodes, coords| {
//!     let spring = Elastic::new(100.0)?;
//!     ZeroLength::new(nodes, coords, 1, 1, vec![Box::new(spring)], &[1], Orientation::default())
//! })?;
//! assert_eq!(d.element_tags().len(), 1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

pub use seisfe_control as control;
pub use seisfe_elements as elements;
pub use seisfe_kernel as kernel;
pub use seisfe_materials as materials;
pub use seisfe_models as models;
pub use seisfe_motions as motions;
pub use seisfe_rocking as rocking;
pub use seisfe_solvers as solvers;

/// The names most analyses need.
pub mod prelude {
    pub use seisfe_elements::{
        CoordTransform, CorotTransf2d, CorotTransf3d, ElasticBeamColumn, LinearTransf2d,
        LinearTransf3d, Orientation, TwoNodeLink, ZeroLength,
    };
    pub use seisfe_kernel::{
        Analysis, AnalysisError, AnalysisSetup, ConstantSeries, Domain, DriftRecorder,
        EigenAnalysis, EleTag, Element, ElementRecorder, FallbackPolicy, FnSeries, LinearSeries,
        LoadPattern, ModelError, Modes, NodeQuantity, NodeRecorder, NodeTag, Numberer, PathSeries,
        Rayleigh, RayleighStiffness, Recorder, Response, Section, Sink, TimeSeries, TrigSeries,
        UniaxialMaterial,
    };
    pub use seisfe_materials::*;
    pub use seisfe_models::excitation::{ground_acceleration_series, uniform_excitation};
    pub use seisfe_motions::{read_record, Excitation, GroundMotion, G};
    pub use seisfe_solvers::linear::{
        default_solver, DenseCholesky, DenseLu, SparseCholesky, SparseLu, Storage, SymmetryAware,
    };
    pub use seisfe_solvers::setup::OpenSeesDefaults;
    pub use seisfe_solvers::{
        AlphaOs, Broyden, CentralDifference, DisplacementControl, GeneralizedAlpha, Hht,
        KrylovNewton, LinearAlgorithm, LoadControl, ModifiedNewton, Newmark, Newton,
        NewtonLineSearch, NormTest, TangentChoice,
    };
}
