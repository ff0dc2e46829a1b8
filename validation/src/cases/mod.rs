//! Models of the OpenSees reference cases (`shared/reference/`), shared by the validation
//! entries, the tests and the criterion benchmarks.

pub mod bridge2;
pub mod fiber_wall;
pub mod frame9;
pub mod frame9_fiber;
pub mod hit3;
pub mod shear8_control;
