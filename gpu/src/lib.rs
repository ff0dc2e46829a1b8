//! # seisfe-gpu
//!
//! Ensembles of rocking ODEs integrated at once: N free-standing rigid blocks (Eq. 4.3,
//! uplift Eq. 4.4, Housner's impact law Eq. 4.10) under M ground motions, on the CPU
//! ([`Cpu`], rayon across systems) or on a GPU ([`Wgpu`], a WGSL compute shader with one
//! invocation per system), with the same fixed-step scheme (see [`Ensemble`]) and, in f64,
//! the same numbers to rounding. [`Backend::auto`] picks a hardware adapter, else software
//! Vulkan (Mesa llvmpipe: packages `mesa-vulkan-drivers` and `libvulkan1`), else the CPU.
//!
//! Two more models run the same way, each with its own fixed-step scheme mirrored by a
//! shader: the deformable column-foundation of Section 4.2.2 with the full-contact impact
//! ([`ColumnEnsemble`], Eq. 4.15-4.25, `shaders/column.wgsl`) and the 3D wobbling podium
//! of Section 4.4.3 ([`PodiumEnsemble`], Eq. 4.39-4.42, `shaders/podium.wgsl`); both take
//! any [`ColumnBackend`] / [`PodiumBackend`] ([`Cpu`], [`Wgpu`], [`Backend`]). Every run
//! reports progress to, and stops at the request of, a [`Control`] (drawn as a terminal
//! bar by [`Control::progress_bar`]).
//!
//! In f64 the shader computes sin and cos itself (`shaders/trig_f64.wgsl`: Cody-Waite
//! reduction and polynomial kernels from + - * only), since f64 transcendental builtins are
//! missing or wrong on some drivers (llvmpipe); every device is self-tested against the
//! CPU when it is opened.
//!
//! ## Features
//!
//! `wgpu` (on by default) builds the GPU backend ([`Wgpu`], the module [`wgpu`] and the GPU
//! adapters [`Backend::auto`] tries). For the CPU ensembles alone, without wgpu and its
//! dependencies, depend on `seisfe-gpu = { ..., default-features = false }` (or build with
//! `cargo build -p seisfe-gpu --no-default-features`): the same ensembles, results and
//! [`Backend::auto`], which then always chooses [`Cpu`].
//!
//! ```
//! use seisfe_gpu::{BlockSpec, Cpu, Ensemble, EnsembleBackend, EnsembleOptions, MotionSet};
//! use seisfe_motions::{pulses::TypeA, G};
//! let mut motions = MotionSet::new(0.005)?;
//! motions.add_pulse(&TypeA::new(0.5 * G, 1.0)?, 1.0, 3.0)?;
//! let blocks: Vec<_> = (0..100)
//!     .map(|i| BlockSpec::new(2.0, 0.1 + 0.001 * i as f64, 0))
//!     .collect();
//! let ensemble = Ensemble::new(&blocks, motions, EnsembleOptions::default())?;
//! let result = Cpu::new().run(&ensemble)?;
//! assert!(result.peak_over_alpha(0) > 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

mod backend;
mod block;
mod column;
mod control;
mod ensemble;
mod error;
mod motions;
mod options;
mod podium;
mod progress;
mod result;
mod root;
mod scheme;
mod trig;
#[cfg(feature = "wgpu")]
pub mod wgpu;

pub use backend::{Backend, Cpu, EnsembleBackend, Precision, Selection};
pub use block::BlockSpec;
pub use column::{ColumnBackend, ColumnEnsemble, ColumnResult, ColumnSpec};
pub use control::Control;
pub use ensemble::Ensemble;
pub use error::EnsembleError;
pub use motions::MotionSet;
pub use options::{EnsembleOptions, HistorySpec, Overturn};
pub use podium::{PodiumBackend, PodiumEnsemble, PodiumResult, PodiumSpec};
pub use progress::ProgressBar;
pub use result::{EnsembleResult, History};
#[cfg(feature = "wgpu")]
pub use wgpu::Wgpu;
