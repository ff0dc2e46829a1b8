//! # seisfe-materials
//!
//! Uniaxial materials and cross-sections for seisfe, implementing the kernel traits
//! [`seisfe_kernel::UniaxialMaterial`] and [`seisfe_kernel::Section`].
//!
//! Every material follows OpenSees's parameter names, order and sign conventions (so a model
//! moves across without re-deriving numbers): `Steel02(fy, E, b, R0, cR1, cR2, a1..a4, sigInit)`,
//! `Concrete02(fpc, epsc0, fpcu, epscu, lambda, ft, Ets)` with compressive values **negative**,
//! and so on. Unlike OpenSees, which silently flips a wrong sign or prints a warning, every
//! constructor here validates its parameters and returns
//! [`MaterialError::InvalidParameter`](seisfe_kernel::MaterialError::InvalidParameter) naming the
//! material, the parameter, the value and the reason. Every `set_trial` rejects non-finite input
//! with [`MaterialError::NonFinite`](seisfe_kernel::MaterialError::NonFinite).
//!
//! The trial / commit / revert protocol is OpenSees's: `set_trial` always starts from the last
//! committed state, so it may be called any number of times per step.
//!
//! ```
//! use seisfe_kernel::UniaxialMaterial;
//! use seisfe_materials::Steel01;
//! // uniaxialMaterial Steel01 1 400.0 200000.0 0.01: yield strain 0.002
//! let (fy, e0, b) = (400.0, 200e3, 0.01);
//! let mut steel = Steel01::new(fy, e0, b)?;
//! steel.set_trial(0.001, 0.0)?;
//! assert!((steel.stress() - e0 * 0.001).abs() < 1e-9); // elastic
//! steel.set_trial(0.004, 0.0)?;
//! // on the hardening branch: Fy + b E0 (eps - Fy / E0)
//! assert!((steel.stress() - (fy + b * e0 * (0.004 - fy / e0))).abs() < 1e-9);
//! assert!((steel.tangent() - b * e0).abs() < 1e-9);
//! // nothing was committed: back to the virgin state
//! steel.revert();
//! assert_eq!(steel.stress(), 0.0);
//! # Ok::<(), seisfe_kernel::MaterialError>(())
//! ```
#![warn(missing_docs)]

pub mod section;
pub mod uniaxial;
mod validate;

pub use section::{
    wall_shear_spring, ElasticSection2d, ElasticSection3d, Fiber, FiberMaterial, FiberSection2d,
    FiberSection3d, Layer, Patch, SectionAggregator,
};
pub use uniaxial::{bracketed_newton, BoucWen, Committed};
pub use uniaxial::{
    Buckling, DamageLaw, Pinching4, Pinching4Damage, Pinching4Side, ReinforcingSteel,
    ReinforcingSteelOptions,
};
pub use uniaxial::{
    Concrete01, Concrete02, Concrete04, Elastic, ElasticBilin, ElasticMultiLinear, ElasticPP,
    ElasticPPGap, Fatigue, Hysteretic, IMKBilin, ImkParameters, InitStrainMaterial, MinMax,
    ModIMKPeakOriented, MultiLinear, Parallel, Series, Steel01, Steel02, SteelMPF, Viscous, ENT,
};
