//! The kernel tested through its public API on models of mock elements whose response is
//! known in closed form: DOF numbering with constraints, scatter assembly, the fallback and
//! step-halving policy, commit and revert through the analysis, and the state HHT commits.
//! Integrators, algorithms and linear solvers are the real ones of `seisfe-solvers`.

mod assembly;
mod commit;
mod dof_map;
mod fallback;
mod hht;
mod mocks;
