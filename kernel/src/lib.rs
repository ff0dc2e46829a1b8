//! # seisfe-kernel
//!
//! The finite-element kernel of seisfe: the model ([`Domain`]), the traits every element,
//! material, section, integrator, algorithm, convergence test and linear solver implements,
//! DOF numbering, sparse assembly through a precomputed scatter map, the analysis drivers
//! and the recorders. The kernel knows only traits, never a concrete element or solver.
//!
//! The traits take [`faer`] matrix views (`Element::tangent(&self, k: faer::MatMut<f64>)`);
//! the kernel re-exports the `faer` it is built with, so an implementation outside the
//! workspace names `seisfe_kernel::faer::MatMut` and never has to match faer's version.
//!
//! A model is numbered into equations by its constraints:
//!
//! ```
//! use seisfe_kernel::{Assembler, Domain, NodeTag, Numberer};
//! // model basic -ndm 2 -ndf 2: node 1 fixed, node 3's x tied to node 2's (equalDOF 2 3 1)
//! let mut d = Domain::new(2, 2)?;
//! for (tag, x) in [(1, 0.0), (2, 1.0), (3, 2.0)] {
//!     d.add_node(NodeTag(tag), &[x, 0.0])?;
//! }
//! d.fix(NodeTag(1), &[true, true])?;
//! d.equal_dof(NodeTag(2), NodeTag(3), &[1])?;
//! // 6 DOFs - 2 fixed - 1 constrained = 3 equations
//! let asm = Assembler::new(&d, Numberer::Rcm)?;
//! assert_eq!(asm.dofs.neq, 3);
//! # Ok::<(), seisfe_kernel::ModelError>(())
//! ```
//!
//! and analysed by an [`Analysis`] (see its example) with integrators, algorithms, tests and
//! solvers from `seisfe-solvers`.
#![warn(missing_docs)]

pub use faer;

pub mod algorithm;
pub mod analysis;
pub mod assembler;
pub mod constraint;
pub mod diagnosis;
pub mod dof_map;
pub mod domain;
pub mod domain_state;
pub mod eigen;
pub mod element;
pub mod error;
pub mod integrator;
pub mod linear;
pub mod material;
pub mod modal_damping;
pub mod node;
pub mod numbering;
pub mod pattern;
pub mod rayleigh;
pub mod recorder;
pub mod response;
pub mod setup;
pub mod snapshot;
pub mod tags;
pub mod time_series;

pub use algorithm::{Algorithm, ConvergenceTest, NonlinearSystem, StepStats, TestStatus};
pub use analysis::{
    Analysis, AnalysisSetup, FallbackEvent, FallbackPolicy, RunReport, StaticAnalysis, StepReport,
    TransientAnalysis,
};
pub use assembler::{Assembler, TangentCoefficients};
pub use constraint::{MpConstraint, SpKind};
pub use diagnosis::Unbalance;
pub use domain::Domain;
pub use domain_state::DomainState;
pub use eigen::{EigenAnalysis, Modes};
pub use element::{Element, ElementError, ElementTrial};
pub use error::{AnalysisError, ModelError};
pub use integrator::{Integrator, StepState, SystemOps};
pub use linear::{EigenSolution, EigenSolver, LinearSolver, SolveError, SparsityPattern};
pub use material::{check_finite, MaterialError, Section, SectionCode, UniaxialMaterial};
pub use modal_damping::ModalDamping;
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
