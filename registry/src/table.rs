//! The registry of named components: element, uniaxial-material and section factories keyed
//! by their OpenSees names, each with a one-line usage.

use crate::args::Args;
use crate::context::BuildContext;
use crate::error::Error;
use seisfe_kernel::{Element, Section, UniaxialMaterial};
use std::fmt;

/// Builds an element from the words after `element NAME tag` (`tag` is the element tag).
pub type ElementFactory =
    fn(&mut dyn BuildContext, &mut Args, u32) -> Result<Box<dyn Element>, Error>;

/// Builds a material from the words after `uniaxialMaterial NAME tag`.
pub type MaterialFactory =
    fn(&mut dyn BuildContext, &mut Args) -> Result<Box<dyn UniaxialMaterial>, Error>;

/// Builds a section from the words after `section NAME tag`.
pub type SectionFactory = fn(&mut dyn BuildContext, &mut Args) -> Result<SectionDef, Error>;

/// What a section factory gives.
pub enum SectionDef {
    /// A finished section.
    Built(Box<dyn Section>),
    /// A fiber section whose fibers come from the `patch`, `layer` and `fiber` commands of
    /// the block `body` (evaluated next by the front end).
    Fibers {
        /// Torsional stiffness `GJ` (needed in 3D).
        gj: Option<f64>,
        /// The block's script.
        body: String,
    },
}

/// One named component.
#[derive(Clone, Copy)]
pub struct Entry<F> {
    /// The OpenSees name (`Steel02`, `zeroLength`, ...).
    pub name: &'static str,
    /// The arguments after the name and tag, OpenSees's syntax (`<...>` optional).
    pub usage: &'static str,
    /// Forms and options of the OpenSees component that are refused (empty: none known).
    pub not_yet: &'static str,
    /// The factory.
    pub build: F,
}

/// The element, uniaxial-material and section factories a front end looks names up in.
/// [`Registry::builtin`] (also [`Default`]) holds every built-in component; a downstream
/// crate adds its own with [`Registry::add_element`] and friends.
#[derive(Clone)]
pub struct Registry {
    elements: Vec<Entry<ElementFactory>>,
    materials: Vec<Entry<MaterialFactory>>,
    sections: Vec<Entry<SectionFactory>>,
}

fn upsert<F>(list: &mut Vec<Entry<F>>, entry: Entry<F>) {
    match list.iter_mut().find(|e| e.name == entry.name) {
        Some(old) => *old = entry,
        None => list.push(entry),
    }
}

fn names<F>(list: &[Entry<F>]) -> Vec<&'static str> {
    list.iter().map(|e| e.name).collect()
}

fn find<'a, F>(list: &'a [Entry<F>], name: &str) -> Option<&'a Entry<F>> {
    list.iter().find(|e| e.name == name)
}

impl Registry {
    /// No components at all.
    pub fn empty() -> Self {
        Self {
            elements: Vec::new(),
            materials: Vec::new(),
            sections: Vec::new(),
        }
    }

    /// Adds (or, under an existing name, replaces) an element.
    pub fn add_element(&mut self, entry: Entry<ElementFactory>) -> &mut Self {
        upsert(&mut self.elements, entry);
        self
    }

    /// Adds (or, under an existing name, replaces) a uniaxial material.
    pub fn add_material(&mut self, entry: Entry<MaterialFactory>) -> &mut Self {
        upsert(&mut self.materials, entry);
        self
    }

    /// Adds (or, under an existing name, replaces) a section.
    pub fn add_section(&mut self, entry: Entry<SectionFactory>) -> &mut Self {
        upsert(&mut self.sections, entry);
        self
    }

    /// The element registered as `name`.
    pub fn element(&self, name: &str) -> Option<&Entry<ElementFactory>> {
        find(&self.elements, name)
    }

    /// The uniaxial material registered as `name`.
    pub fn material(&self, name: &str) -> Option<&Entry<MaterialFactory>> {
        find(&self.materials, name)
    }

    /// The section registered as `name`.
    pub fn section(&self, name: &str) -> Option<&Entry<SectionFactory>> {
        find(&self.sections, name)
    }

    /// Every element, in the order added.
    pub fn elements(&self) -> &[Entry<ElementFactory>] {
        &self.elements
    }

    /// Every uniaxial material, in the order added.
    pub fn materials(&self) -> &[Entry<MaterialFactory>] {
        &self.materials
    }

    /// Every section, in the order added.
    pub fn sections(&self) -> &[Entry<SectionFactory>] {
        &self.sections
    }
}

impl Default for Registry {
    /// [`Registry::builtin`].
    fn default() -> Self {
        Self::builtin()
    }
}

impl fmt::Debug for Registry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Registry")
            .field("elements", &names(&self.elements))
            .field("materials", &names(&self.materials))
            .field("sections", &names(&self.sections))
            .finish()
    }
}
