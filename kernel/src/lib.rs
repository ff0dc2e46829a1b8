//! # seisfe-kernel
//!
//! The finite-element kernel of seisfe: the model ([`Domain`]), the traits every element,
//! material, section, integrator, algorithm, convergence test and linear solver implements,
//! DOF numbering, sparse assembly through a precomputed scatter map, the analysis drivers
//! and the recorders. The kernel knows only traits, never a concrete element or solver.
#![warn(missing_docs)]

pub mod algorithm;
pub mod analysis;
pub mod assembler;
pub mod constraint;
pub mod dof_map;
pub mod domain;
pub mod eigen;
pub mod element;
pub mod error;
pub mod integrator;
pub mod linear;
pub mod material;
pub mod node;
pub mod numbering;
pub mod pattern;
pub mod rayleigh;
pub mod recorder;
pub mod response;
pub mod setup;
pub mod tags;
pub mod time_series;

pub use algorithm::{Algorithm, ConvergenceTest, NonlinearSystem, StepStats, TestStatus};
pub use analysis::{
    Analysis, AnalysisSetup, FallbackEvent, FallbackPolicy, RunReport, StaticAnalysis, StepReport,
    TransientAnalysis,
};
pub use assembler::{Assembler, TangentCoefficients};
pub use constraint::{MpConstraint, SpKind};
pub use domain::Domain;
pub use eigen::{EigenAnalysis, Modes};
pub use element::{Element, ElementError, ElementTrial};
pub use error::{AnalysisError, ModelError};
pub use integrator::{Integrator, StepState, SystemOps};
pub use linear::{EigenSolution, EigenSolver, LinearSolver, SolveError, SparsityPattern};
pub use material::{check_finite, MaterialError, Section, SectionCode, UniaxialMaterial};
pub use numbering::Numberer;
pub use pattern::{LoadPattern, NodalLoad};
pub use rayleigh::{Rayleigh, RayleighStiffness};
pub use recorder::{
    DriftRecorder, ElementRecorder, EnvelopeNodeRecorder, NodeQuantity, NodeRecorder, Recorder,
    Sink,
};
pub use response::Response;
pub use tags::{EleIdx, EleTag, NodeIdx, NodeTag};
pub use time_series::{ConstantSeries, FnSeries, LinearSeries, PathSeries, TimeSeries, TrigSeries};
