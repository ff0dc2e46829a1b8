//! OpenSees's defaults for an analysis, as [`AnalysisSetup`] constructors: what `analysis
//! Transient` (or `Static`) uses when the script named no integrator, algorithm, test,
//! numberer or system (OpenSees prints "... default will be used" for each).
//!
//! ```
//! use seisfe_kernel::{AnalysisSetup, Numberer};
//! use seisfe_solvers::{setup::OpenSeesDefaults, Hht, NormTest};
//! let setup = AnalysisSetup::transient(8)
//!     .with_integrator(Box::new(Hht::new(0.9)?))
//!     .with_test(Box::new(NormTest::norm_disp_incr(1e-8, 50)?))
//!     .with_numberer(Numberer::Plain);
//! assert_eq!(setup.numberer, Numberer::Plain);
//! # Ok::<(), seisfe_kernel::AnalysisError>(())
//! ```

use crate::linear::{Storage, SymmetryAware};
use crate::{LoadControl, Newmark, Newton, NormTest};
use seisfe_kernel::{AnalysisError, AnalysisSetup};

/// OpenSees's default convergence test: `test NormUnbalance 1e-6 25`.
pub const DEFAULT_TEST: (f64, usize) = (1e-6, 25);

/// [`AnalysisSetup`] with OpenSees's defaults; change any part with its `with_*` method.
pub trait OpenSeesDefaults: Sized {
    /// `analysis Transient` (`neq` is not needed any more: the solver chooses dense or sparse
    /// storage when it sees the model): Newmark average acceleration
    /// (`integrator Newmark 0.5 0.25`), Newton, `NormUnbalance 1e-6 25`, RCM numbering, no
    /// fallback algorithms and the default fallback policy. The system is
    /// [`SymmetryAware`] (dense or sparse by size) where OpenSees defaults to ProfileSPD:
    /// `L D L^T` when every element declares a symmetric tangent, LU otherwise (the
    /// non-symmetric tangents of dampers and rocking interfaces).
    fn transient(neq: usize) -> Self;
    /// `analysis Static` with `integrator LoadControl d_lambda` (OpenSees's default is
    /// `LoadControl 1.0`); the rest as [`OpenSeesDefaults::transient`].
    fn load_control(neq: usize, d_lambda: f64) -> Result<Self, AnalysisError>;
}

impl OpenSeesDefaults for AnalysisSetup {
    fn transient(_neq: usize) -> Self {
        let (tol, iter) = DEFAULT_TEST;
        AnalysisSetup::new(
            Box::new(Newmark::average_acceleration()),
            Box::new(Newton::default()),
            Box::new(NormTest::norm_unbalance(tol, iter).expect("the default test is valid")),
            Box::new(SymmetryAware::new(Storage::BySize)),
        )
    }

    fn load_control(neq: usize, d_lambda: f64) -> Result<Self, AnalysisError> {
        Ok(Self::transient(neq).with_integrator(Box::new(LoadControl::new(d_lambda)?)))
    }
}
