//! Typed errors of the control crate: each names the object and what is wrong with it.

use thiserror::Error;

/// Error of a control computation or of a controller's input.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum ControlError {
    /// A matrix or vector has the wrong dimensions.
    #[error(
        "{object}: {what} is {found_rows}x{found_cols}, expected {expected_rows}x{expected_cols}"
    )]
    Shape {
        /// The object being built or evaluated.
        object: &'static str,
        /// Which argument.
        what: &'static str,
        /// Expected rows.
        expected_rows: usize,
        /// Expected columns.
        expected_cols: usize,
        /// Rows given.
        found_rows: usize,
        /// Columns given.
        found_cols: usize,
    },
    /// A controller gain does not fit the model it is used with.
    #[error("{object}: gain is {found_rows}x{found_cols}, expected {expected_rows}x{expected_cols} (controls x states)")]
    GainShape {
        /// The controller.
        object: &'static str,
        /// Expected rows (number of controls).
        expected_rows: usize,
        /// Expected columns (number of states).
        expected_cols: usize,
        /// Rows given.
        found_rows: usize,
        /// Columns given.
        found_cols: usize,
    },
    /// A measurement slice has the wrong length.
    #[error("{object}: measured {what} has length {found}, expected {expected}")]
    MeasurementLength {
        /// The controller.
        object: &'static str,
        /// Which measurement.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A NaN or infinity in an input.
    #[error("{object}: {what} has a non-finite entry at ({row}, {col})")]
    NonFinite {
        /// The object.
        object: &'static str,
        /// Which argument.
        what: &'static str,
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
    },
    /// A matrix that must be symmetric is not.
    #[error("{object}: {what} is not symmetric (|a_ij - a_ji| = {asymmetry:e} at ({row}, {col}))")]
    NotSymmetric {
        /// The object.
        object: &'static str,
        /// Which argument.
        what: &'static str,
        /// Row of the worst entry.
        row: usize,
        /// Column of the worst entry.
        col: usize,
        /// Size of the asymmetry.
        asymmetry: f64,
    },
    /// A matrix that must be positive definite (or semi-definite) is not.
    #[error("{object}: {what} is not positive {kind} (eigenvalue {eigenvalue:e})")]
    NotPositive {
        /// The object.
        object: &'static str,
        /// Which argument.
        what: &'static str,
        /// "definite" or "semi-definite".
        kind: &'static str,
        /// The offending (smallest) eigenvalue.
        eigenvalue: f64,
    },
    /// A matrix that must be inverted is singular to working precision.
    #[error("{object}: {what} is singular (reciprocal condition estimate {rcond:e})")]
    Singular {
        /// The object.
        object: &'static str,
        /// Which matrix.
        what: &'static str,
        /// Smallest over largest singular value (or pivot ratio).
        rcond: f64,
    },
    /// The pair (A, B) has an uncontrollable mode that is not asymptotically stable.
    #[error("{object}: (A, B) is not stabilisable: mode {re:+e}{im:+e}i fails the PBH rank test (rank {rank} < {n})")]
    NotStabilisable {
        /// The object.
        object: &'static str,
        /// Real part of the mode.
        re: f64,
        /// Imaginary part of the mode.
        im: f64,
        /// Rank of `[A - lambda I, B]`.
        rank: usize,
        /// State dimension.
        n: usize,
    },
    /// A matrix that must be Hurwitz (all eigenvalues in the open left half-plane) is not.
    #[error("{object}: {what} is not Hurwitz (eigenvalue with real part {max_real:e})")]
    NotHurwitz {
        /// The object.
        object: &'static str,
        /// Which matrix.
        what: &'static str,
        /// Largest real part of its eigenvalues.
        max_real: f64,
    },
    /// The Hamiltonian matrix has eigenvalues on the imaginary axis, so no stabilising
    /// Riccati solution exists ((Q, A) not detectable on the imaginary axis).
    #[error("{object}: Hamiltonian has an eigenvalue {re:+e}{im:+e}i on the imaginary axis")]
    ImaginaryAxis {
        /// The object.
        object: &'static str,
        /// Real part.
        re: f64,
        /// Imaginary part.
        im: f64,
    },
    /// An iteration did not converge.
    #[error(
        "{object}: {method} did not converge in {iterations} iterations (last change {change:e})"
    )]
    NotConverged {
        /// The object.
        object: &'static str,
        /// The iteration.
        method: &'static str,
        /// Iterations performed.
        iterations: usize,
        /// Last relative change.
        change: f64,
    },
    /// A computed solution fails its residual check.
    #[error("{object}: relative residual {residual:e} exceeds {tolerance:e}")]
    Residual {
        /// The object.
        object: &'static str,
        /// Relative residual reached.
        residual: f64,
        /// Tolerance asked for.
        tolerance: f64,
    },
    /// A scalar parameter out of its range.
    #[error("{object}: parameter {name} = {value} is invalid: {reason}")]
    InvalidParameter {
        /// The object.
        object: &'static str,
        /// Parameter name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// Why it is invalid.
        reason: &'static str,
    },
    /// A form that needs a linear state feedback got a nonlinear control law.
    #[error("{object}: controller {controller} is not a linear state feedback (no gains to fold into the effective mass, Eq. 2.34)")]
    NotLinear {
        /// The object.
        object: &'static str,
        /// The controller's name.
        controller: &'static str,
    },
    /// A condensed (non-effective) DOF carries mass, so static condensation would lose it.
    #[error("state-space extraction: equation {equation} is not an effective DOF but carries mass {mass:e}")]
    MassOnCondensedDof {
        /// Equation number in the assembled system.
        equation: usize,
        /// Largest mass entry in its row.
        mass: f64,
    },
    /// An effective DOF chosen for the extraction is not a free equation of the model.
    #[error("state-space extraction: node {node} DOF {dof} is {reason}")]
    EffectiveDof {
        /// Node tag.
        node: u32,
        /// 0-based DOF.
        dof: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// The model could not be assembled.
    #[error("state-space extraction: {0}")]
    Model(#[from] seisfe_kernel::ModelError),
    /// The elements could not be evaluated.
    #[error("state-space extraction: {0}")]
    Analysis(#[from] seisfe_kernel::AnalysisError),
}
