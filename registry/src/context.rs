//! What a factory may ask of the model being built: prototypes by tag, the nodes of a new
//! element, the model's dimensions, transformations and beam integrations.

use crate::error::Error;
use seisfe_elements::{BeamIntegration, GeomTransf};
use seisfe_kernel::{NodeIdx, Section, UniaxialMaterial};

/// A `geomTransf` definition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transf {
    /// Linear, PDelta or Corotational.
    pub kind: GeomTransf,
    /// `vecxz` (3D models).
    pub vecxz: [f64; 3],
}

/// A `beamIntegration` definition: the rule and the section at every point.
#[derive(Clone, Debug)]
pub struct Integration {
    /// The rule.
    pub rule: BeamIntegration,
    /// Section tag of every point (`rule.len()` of them), from end I to end J.
    pub sections: Vec<u32>,
}

/// The nodes of a new element, resolved by the model.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementNodes {
    /// Their indices in the model.
    pub idx: Vec<NodeIdx>,
    /// Their coordinates (`ndm` each).
    pub coords: Vec<Vec<f64>>,
    /// The model's number of dimensions.
    pub ndm: usize,
    /// The DOFs per node of the first node (the model's ndf when there is none).
    pub ndf: usize,
}

impl ElementNodes {
    /// The coordinates as slices, the form element constructors take.
    pub fn coord_refs(&self) -> Vec<&[f64]> {
        self.coords.iter().map(Vec::as_slice).collect()
    }
}

/// The model under construction, as factories see it. Every method's error names
/// `command` (the command being carried out, e.g. `element truss 3`).
pub trait BuildContext {
    /// The model's number of dimensions (an error when no model is defined yet).
    fn ndm(&mut self, command: &str) -> Result<usize, Error>;
    /// A copy of the prototype of `uniaxialMaterial tag`, marked as used.
    fn material(&mut self, tag: u32, command: &str) -> Result<Box<dyn UniaxialMaterial>, Error>;
    /// A copy of the prototype of `section tag`, marked as used.
    fn section(&mut self, tag: u32, command: &str) -> Result<Box<dyn Section>, Error>;
    /// `geomTransf tag`, if defined.
    fn transf(&self, tag: u32) -> Option<Transf>;
    /// `beamIntegration tag`, if defined.
    fn integration(&self, tag: u32) -> Option<Integration>;
    /// The nodes `nodes` of the new element `element` (an error names a missing node).
    fn element_nodes(
        &mut self,
        element: u32,
        nodes: &[u32],
        command: &str,
    ) -> Result<ElementNodes, Error>;
    /// Says `message` once to the user (a deliberate difference from OpenSees); by default
    /// nothing.
    fn note(&mut self, _message: String) {}
}
