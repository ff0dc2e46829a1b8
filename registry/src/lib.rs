//! # seisfe-registry
//!
//! One table from an OpenSees name to a factory, shared by every front end (the Tcl
//! interpreter, the native model file, `seisfe check`):
//!
//! - [`Registry`]: element, uniaxial-material and section factories keyed by their
//!   OpenSees names (`uniaxialMaterial Steel02 ...` looks up `"Steel02"`), each with a
//!   one-line usage; [`Registry::builtin`] holds every built-in component and a downstream
//!   crate adds its own ([`Registry::add_element`], [`Registry::add_material`],
//!   [`Registry::add_section`]).
//! - [`CommandTable`]: the commands of a front end, name to handler, the one list both for
//!   registering Tcl procedures and for dispatch.
//! - [`Args`]: the argument parser, whose [`Error`]s name the command and the argument.
//! - [`compatibility_markdown`]: the compatibility table generated from both.
//!
//! A factory receives the words after `TYPE tag` and a [`BuildContext`] (prototypes by
//! tag, node lookup, ndm, transformations, integrations):
//!
//! ```
//! use seisfe_registry::{Entry, ErrorContext, Registry};
//! use seisfe_materials::Elastic;
//!
//! let mut registry = Registry::builtin();
//! registry.add_material(Entry {
//!     name: "Stiff",
//!     usage: "`E` (an elastic material)",
//!     not_yet: "",
//!     build: |_cx, a| Ok(Box::new(Elastic::new(a.f64("E")?).ctx(a.command())?)),
//! });
//! assert!(registry.material("Stiff").is_some() && registry.material("Steel02").is_some());
//! ```
#![warn(missing_docs)]

pub mod args;
pub mod builtin;
pub mod commands;
pub mod context;
pub mod doc;
pub mod error;
pub mod table;

pub use args::Args;
pub use commands::{Command, CommandTable, Handler};
pub use context::{BuildContext, ElementNodes, Integration, Transf};
pub use doc::compatibility_markdown;
pub use error::{Error, ErrorContext};
pub use table::{ElementFactory, Entry, MaterialFactory, Registry, SectionDef, SectionFactory};
