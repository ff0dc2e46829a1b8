//! Errors of model building and analysis. Each names the object (node, element, DOF), and
//! for analysis failures the time, the algorithm tried, the iterations and the last norm.

use crate::diagnosis::Unbalance;
use crate::element::ElementError;
use crate::linear::SolveError;
use crate::material::MaterialError;
use crate::tags::{EleTag, NodeTag};
use thiserror::Error;

/// Error while building or changing the model.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum ModelError {
    /// A node tag used twice.
    #[error("duplicate {0}")]
    DuplicateNode(NodeTag),
    /// An element tag used twice.
    #[error("duplicate {0}")]
    DuplicateElement(EleTag),
    /// A tag that names no node.
    #[error("{context}: {node} does not exist")]
    MissingNode {
        /// What referred to it.
        context: String,
        /// The tag.
        node: NodeTag,
    },
    /// A tag that names no element.
    #[error("{0} does not exist")]
    MissingElement(EleTag),
    /// A DOF index outside the node's DOFs.
    #[error("{node}: DOF {dof} out of range (node has {ndf} DOFs)")]
    DofOutOfRange {
        /// The node.
        node: NodeTag,
        /// 1-based DOF as the user gave it.
        dof: usize,
        /// DOFs of the node.
        ndf: usize,
    },
    /// Anything invalid about a node, constraint, load or series, explained.
    #[error("{object}: {reason}")]
    Invalid {
        /// The object, e.g. "node 3" or "rayleigh".
        object: String,
        /// What is wrong.
        reason: String,
    },
    /// An element rejected its construction input.
    #[error("{element}: {source}")]
    Element {
        /// The element.
        element: EleTag,
        /// Its error.
        source: ElementError,
    },
    /// An element rejected its construction input where no tag is known (`?` on an element
    /// constructor). [`crate::Domain::add_element_with`] builds an element on tagged nodes
    /// and reports [`ModelError::Element`] with its tag instead.
    #[error("element: {0}")]
    UntaggedElement(#[from] ElementError),
    /// A material or section rejected its parameters (`?` on a material constructor).
    #[error("{0}")]
    Material(#[from] MaterialError),
}

/// Error of an analysis step or analysis set-up.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum AnalysisError {
    /// The model is not fit for analysis.
    #[error("model: {0}")]
    Model(#[from] ModelError),
    /// An element failed during state determination.
    #[error("{element} at time {time}: {source}")]
    Element {
        /// The element.
        element: EleTag,
        /// Time at which it failed.
        time: f64,
        /// Its error.
        source: ElementError,
    },
    /// Singular system; names the DOF.
    #[error("singular system at {node} DOF {dof} (time {time}): {source}")]
    Singular {
        /// Node of the equation.
        node: NodeTag,
        /// 1-based DOF.
        dof: usize,
        /// Time.
        time: f64,
        /// The solver's error.
        source: SolveError,
    },
    /// Any other solver failure.
    #[error("linear solver at time {time}: {source}")]
    Solver {
        /// Time.
        time: f64,
        /// The solver's error.
        source: SolveError,
    },
    /// A free DOF with zero mass in an explicit analysis.
    #[error("{node} DOF {dof} is free but has no mass: the explicit integrator {integrator} needs mass (or damping) on every free DOF")]
    MasslessDof {
        /// Node.
        node: NodeTag,
        /// 1-based DOF.
        dof: usize,
        /// Integrator name.
        integrator: &'static str,
    },
    /// A step that did not converge with any algorithm of the fallback policy.
    #[error("step to time {time} did not converge: {attempts}{}", unbalance_note(.unbalance))]
    NotConverged {
        /// Target time of the step.
        time: f64,
        /// Every attempt, e.g. "Newton: 50 iterations, last norm 3.1e-4; KrylovNewton: ...".
        attempts: String,
        /// Where the unbalance of the last attempt's final trial state concentrates (`None`
        /// when it could not be evaluated).
        unbalance: Option<Box<Unbalance>>,
    },
    /// A NaN or infinite value appeared in the solution.
    #[error("non-finite value in {what} at time {time}")]
    NonFinite {
        /// What was non-finite.
        what: &'static str,
        /// Time.
        time: f64,
    },
    /// A parameter of the analysis (integrator, test, dt) is invalid.
    #[error("{object}: {reason}")]
    InvalidParameter {
        /// The object.
        object: String,
        /// What is wrong.
        reason: String,
    },
    /// A recorder could not write.
    #[error("recorder {recorder}: {message}")]
    Recorder {
        /// Recorder description.
        recorder: String,
        /// The I/O error.
        message: String,
    },
}

/// `"; <unbalance>"`, or nothing.
fn unbalance_note(unbalance: &Option<Box<Unbalance>>) -> String {
    unbalance
        .as_ref()
        .map(|u| format!("; {u}"))
        .unwrap_or_default()
}
