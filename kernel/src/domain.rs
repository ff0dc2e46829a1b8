//! The model: nodes, elements, constraints, load patterns, damping, and the committed
//! nodal response. Addressed by dense indices inside, by user tags at the edge.

use crate::constraint::{MpConstraint, SpConstraint, SpKind};
use crate::element::{Element, ElementError};
use crate::error::ModelError;
use crate::modal_damping::ModalDamping;
use crate::node::Node;
use crate::pattern::{LoadPattern, NodalLoad};
use crate::rayleigh::Rayleigh;
use crate::tags::{EleIdx, EleTag, NodeIdx, NodeTag};
use crate::time_series::TimeSeries;
use std::collections::HashMap;

/// The finite-element model and its committed state. Many domains can live side by side.
#[derive(Clone, Debug)]
pub struct Domain {
    ndm: usize,
    ndf: usize,
    nodes: Vec<Node>,
    node_index: HashMap<NodeTag, NodeIdx>,
    pub(crate) elements: Vec<Box<dyn Element>>,
    ele_tags: Vec<EleTag>,
    /// The handle of each element, parallel to `elements`; increasing, since handles are
    /// issued in insertion order and removal keeps the order.
    ele_handles: Vec<EleIdx>,
    next_handle: usize,
    ele_index: HashMap<EleTag, EleIdx>,
    pub(crate) sps: Vec<SpConstraint>,
    pub(crate) mps: Vec<MpConstraint>,
    pub(crate) patterns: Vec<LoadPattern>,
    pub(crate) rayleigh: Option<Rayleigh>,
    pub(crate) modal_damping: Option<ModalDamping>,
    /// Counts the changes of `modal_damping` (a reused factorization depends on it).
    pub(crate) modal_generation: u64,
    pub(crate) time: f64,
    dof_offset: Vec<usize>,
    pub(crate) disp: Vec<f64>,
    pub(crate) vel: Vec<f64>,
    pub(crate) accel: Vec<f64>,
    pub(crate) reaction: Vec<f64>,
    /// Reactions with the inertia and damping forces (OpenSees `reactions -dynamic`).
    pub(crate) reaction_dynamic: Vec<f64>,
    version: u64,
}

fn check_finite_all(object: String, values: &[f64]) -> Result<(), ModelError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(ModelError::Invalid {
            object,
            reason: "non-finite value".into(),
        })
    }
}

/// The error for a handle whose element was removed.
fn removed(handle: EleIdx) -> ModelError {
    ModelError::Invalid {
        object: format!("element handle {}", handle.0),
        reason: "its element was removed".into(),
    }
}

impl Domain {
    /// A model with `ndm` dimensions (1, 2 or 3) and `ndf` DOFs per node by default
    /// (OpenSees `model basic -ndm ndm -ndf ndf`).
    pub fn new(ndm: usize, ndf: usize) -> Result<Self, ModelError> {
        if !(1..=3).contains(&ndm) || !(1..=6).contains(&ndf) {
            return Err(ModelError::Invalid {
                object: "model".into(),
                reason: format!("ndm must be 1..3 and ndf 1..6, got ndm {ndm} ndf {ndf}"),
            });
        }
        Ok(Self {
            ndm,
            ndf,
            nodes: Vec::new(),
            node_index: HashMap::new(),
            elements: Vec::new(),
            ele_tags: Vec::new(),
            ele_handles: Vec::new(),
            next_handle: 0,
            ele_index: HashMap::new(),
            sps: Vec::new(),
            mps: Vec::new(),
            patterns: Vec::new(),
            rayleigh: None,
            modal_damping: None,
            modal_generation: 0,
            time: 0.0,
            dof_offset: vec![0],
            disp: Vec::new(),
            vel: Vec::new(),
            accel: Vec::new(),
            reaction: Vec::new(),
            reaction_dynamic: Vec::new(),
            version: 0,
        })
    }

    /// Number of dimensions.
    pub fn ndm(&self) -> usize {
        self.ndm
    }
    /// Default DOFs per node.
    pub fn ndf(&self) -> usize {
        self.ndf
    }
    /// Current (committed) time.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Sets the time (OpenSees `setTime`).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }
    /// A counter that changes whenever nodes, elements or constraints change (analyses
    /// rebuild their numbering when it does).
    pub fn version(&self) -> u64 {
        self.version
    }

    /// Adds a node with the default ndf.
    pub fn add_node(&mut self, tag: NodeTag, coords: &[f64]) -> Result<NodeIdx, ModelError> {
        self.add_node_ndf(tag, coords, self.ndf)
    }

    /// Adds a node with its own ndf.
    pub fn add_node_ndf(
        &mut self,
        tag: NodeTag,
        coords: &[f64],
        ndf: usize,
    ) -> Result<NodeIdx, ModelError> {
        if self.node_index.contains_key(&tag) {
            return Err(ModelError::DuplicateNode(tag));
        }
        if coords.len() != self.ndm {
            return Err(ModelError::Invalid {
                object: tag.to_string(),
                reason: format!(
                    "{} coordinates given, model has ndm {}",
                    coords.len(),
                    self.ndm
                ),
            });
        }
        check_finite_all(tag.to_string(), coords)?;
        if !(1..=6).contains(&ndf) {
            return Err(ModelError::Invalid {
                object: tag.to_string(),
                reason: format!("ndf must be 1..6, got {ndf}"),
            });
        }
        let idx = NodeIdx(self.nodes.len());
        self.nodes.push(Node {
            tag,
            coords: coords.to_vec(),
            ndf,
            mass: vec![0.0; ndf],
        });
        self.node_index.insert(tag, idx);
        let end = self.dof_offset.last().copied().unwrap_or(0) + ndf;
        self.dof_offset.push(end);
        for v in [
            &mut self.disp,
            &mut self.vel,
            &mut self.accel,
            &mut self.reaction,
            &mut self.reaction_dynamic,
        ] {
            v.resize(end, 0.0);
        }
        self.version += 1;
        Ok(idx)
    }

    /// Sets the lumped mass of a node (one value per DOF; OpenSees `mass`).
    pub fn set_mass(&mut self, tag: NodeTag, mass: &[f64]) -> Result<(), ModelError> {
        let idx = self.node_idx(tag, "mass")?;
        let node = &mut self.nodes[idx.0];
        if mass.len() > node.ndf {
            return Err(ModelError::Invalid {
                object: tag.to_string(),
                reason: format!("{} mass values for {} DOFs", mass.len(), node.ndf),
            });
        }
        check_finite_all(format!("mass of {tag}"), mass)?;
        if mass.iter().any(|&m| m < 0.0) {
            return Err(ModelError::Invalid {
                object: format!("mass of {tag}"),
                reason: "negative mass".into(),
            });
        }
        node.mass.iter_mut().for_each(|m| *m = 0.0);
        node.mass[..mass.len()].copy_from_slice(mass);
        self.version += 1;
        Ok(())
    }

    /// Dense index of a node tag; `context` names the caller for the error.
    pub fn node_idx(&self, tag: NodeTag, context: &str) -> Result<NodeIdx, ModelError> {
        self.node_index
            .get(&tag)
            .copied()
            .ok_or_else(|| ModelError::MissingNode {
                context: context.to_string(),
                node: tag,
            })
    }

    /// The node at a dense index.
    pub fn node(&self, idx: NodeIdx) -> &Node {
        &self.nodes[idx.0]
    }

    /// All nodes, in index order.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Coordinates of a node by tag.
    pub fn coords(&self, tag: NodeTag) -> Result<&[f64], ModelError> {
        let idx = self.node_idx(tag, "coordinates")?;
        Ok(&self.nodes[idx.0].coords)
    }

    /// Adds an element built on this domain's nodes. The returned handle keeps naming this
    /// element for the domain's life: removing other elements does not change its meaning,
    /// and after this element is removed it names none ([`Domain::element_at`]).
    pub fn add_element(
        &mut self,
        tag: EleTag,
        element: Box<dyn Element>,
    ) -> Result<EleIdx, ModelError> {
        if self.ele_index.contains_key(&tag) {
            return Err(ModelError::DuplicateElement(tag));
        }
        for n in element.nodes() {
            let node = self.nodes.get(n.0).ok_or_else(|| ModelError::Invalid {
                object: tag.to_string(),
                reason: format!("node index {} does not exist", n.0),
            })?;
            if node.ndf < element.ndf() {
                return Err(ModelError::Invalid {
                    object: tag.to_string(),
                    reason: format!(
                        "{} uses {} DOFs per node but {} has {}",
                        element.type_name(),
                        element.ndf(),
                        node.tag,
                        node.ndf
                    ),
                });
            }
        }
        let handle = EleIdx(self.next_handle);
        self.next_handle += 1;
        self.elements.push(element);
        self.ele_tags.push(tag);
        self.ele_handles.push(handle);
        self.ele_index.insert(tag, handle);
        self.version += 1;
        Ok(handle)
    }

    /// Builds an element on tagged nodes and adds it: `build` receives the nodes' indices and
    /// coordinates (what every element constructor takes), and an [`ElementError`] it
    /// returns is reported as [`ModelError::Element`] with `tag`.
    pub fn add_element_with<E: Element + 'static>(
        &mut self,
        tag: EleTag,
        nodes: &[NodeTag],
        build: impl FnOnce(&[NodeIdx], &[&[f64]]) -> Result<E, ElementError>,
    ) -> Result<EleIdx, ModelError> {
        let (idx, coords) = self.element_nodes(tag, nodes)?;
        let element = build(&idx, &coords).map_err(|source| ModelError::Element {
            element: tag,
            source,
        })?;
        self.add_element(tag, Box::new(element))
    }

    /// Node indices and coordinates for tags, as element constructors take them; errors
    /// name the element.
    pub fn element_nodes(
        &self,
        element: EleTag,
        tags: &[NodeTag],
    ) -> Result<(Vec<NodeIdx>, Vec<&[f64]>), ModelError> {
        let mut idx = Vec::with_capacity(tags.len());
        let mut coords = Vec::with_capacity(tags.len());
        for &t in tags {
            let i = self.node_idx(t, &element.to_string())?;
            idx.push(i);
            coords.push(self.nodes[i.0].coords.as_slice());
        }
        Ok((idx, coords))
    }

    /// Position in `elements` of a live handle.
    fn position(&self, handle: EleIdx) -> Option<usize> {
        self.ele_handles.binary_search(&handle).ok()
    }

    /// Element by tag.
    pub fn element(&self, tag: EleTag) -> Result<&dyn Element, ModelError> {
        self.element_at(self.element_handle(tag)?)
    }

    /// The handle of an element by tag (as [`Domain::add_element`] returned it).
    pub fn element_handle(&self, tag: EleTag) -> Result<EleIdx, ModelError> {
        self.ele_index
            .get(&tag)
            .copied()
            .ok_or(ModelError::MissingElement(tag))
    }

    /// Element by handle; an error once that element was removed.
    pub fn element_at(&self, handle: EleIdx) -> Result<&dyn Element, ModelError> {
        let pos = self.position(handle).ok_or_else(|| removed(handle))?;
        Ok(self.elements[pos].as_ref())
    }

    /// Tag of the element a handle names; an error once that element was removed.
    pub fn element_tag(&self, handle: EleIdx) -> Result<EleTag, ModelError> {
        let pos = self.position(handle).ok_or_else(|| removed(handle))?;
        Ok(self.ele_tags[pos])
    }

    /// Element tags, in index order.
    pub fn element_tags(&self) -> &[EleTag] {
        &self.ele_tags
    }

    /// Removes an element (OpenSees `remove element`).
    pub fn remove_element(&mut self, tag: EleTag) -> Result<Box<dyn Element>, ModelError> {
        let handle = self
            .ele_index
            .remove(&tag)
            .ok_or(ModelError::MissingElement(tag))?;
        let pos = self.position(handle).ok_or_else(|| removed(handle))?;
        let e = self.elements.remove(pos);
        self.ele_tags.remove(pos);
        self.ele_handles.remove(pos);
        self.version += 1;
        Ok(e)
    }

    fn check_dof(&self, tag: NodeTag, dof: usize) -> Result<NodeIdx, ModelError> {
        let idx = self.node_idx(tag, "constraint")?;
        let ndf = self.nodes[idx.0].ndf;
        if dof >= ndf {
            return Err(ModelError::DofOutOfRange {
                node: tag,
                dof: dof + 1,
                ndf,
            });
        }
        Ok(idx)
    }

    /// Fixes DOFs of a node: `flags[d] = true` fixes DOF d (OpenSees `fix tag 1 1 0`).
    pub fn fix(&mut self, tag: NodeTag, flags: &[bool]) -> Result<(), ModelError> {
        for (d, &f) in flags.iter().enumerate() {
            if f {
                let node = self.check_dof(tag, d)?;
                self.push_sp(SpConstraint {
                    node,
                    dof: d,
                    kind: SpKind::Fixed,
                })?;
            }
        }
        Ok(())
    }

    /// Prescribes a DOF (0-based) to follow `value * series(t)` (OpenSees `sp` /
    /// `imposedMotion`); velocity and acceleration series are optional.
    pub fn prescribe(
        &mut self,
        tag: NodeTag,
        dof: usize,
        value: f64,
        disp: Box<dyn TimeSeries>,
        vel: Option<Box<dyn TimeSeries>>,
        accel: Option<Box<dyn TimeSeries>>,
    ) -> Result<(), ModelError> {
        let node = self.check_dof(tag, dof)?;
        self.push_sp(SpConstraint {
            node,
            dof,
            kind: SpKind::Prescribed {
                value,
                disp,
                vel,
                accel,
            },
        })
    }

    fn push_sp(&mut self, sp: SpConstraint) -> Result<(), ModelError> {
        if self
            .sps
            .iter()
            .any(|s| s.node == sp.node && s.dof == sp.dof)
        {
            return Err(ModelError::Invalid {
                object: self.nodes[sp.node.0].tag.to_string(),
                reason: format!("DOF {} is constrained twice", sp.dof + 1),
            });
        }
        self.sps.push(sp);
        self.version += 1;
        Ok(())
    }

    /// Adds a multi-point constraint (equalDOF, rigidLink, rigidDiaphragm).
    pub fn add_mp(&mut self, mp: MpConstraint) -> Result<(), ModelError> {
        let check = |n: NodeIdx| {
            if n.0 < self.nodes.len() {
                Ok(())
            } else {
                Err(ModelError::Invalid {
                    object: "multi-point constraint".into(),
                    reason: format!("node index {} does not exist", n.0),
                })
            }
        };
        match &mp {
            MpConstraint::EqualDof {
                retained,
                constrained,
                dofs,
            } => {
                check(*retained)?;
                check(*constrained)?;
                let ndf = self.nodes[retained.0]
                    .ndf
                    .min(self.nodes[constrained.0].ndf);
                if let Some(&d) = dofs.iter().find(|&&d| d >= ndf) {
                    return Err(ModelError::DofOutOfRange {
                        node: self.nodes[constrained.0].tag,
                        dof: d + 1,
                        ndf,
                    });
                }
            }
            MpConstraint::RigidLink {
                retained,
                constrained,
                ..
            } => {
                check(*retained)?;
                check(*constrained)?;
            }
            MpConstraint::RigidDiaphragm {
                retained,
                constrained,
                ..
            } => {
                check(*retained)?;
                constrained.iter().try_for_each(|&n| check(n))?;
            }
        }
        self.mps.push(mp);
        self.version += 1;
        Ok(())
    }

    /// `equalDOF retained constrained dofs` with 1-based DOFs as OpenSees.
    pub fn equal_dof(
        &mut self,
        retained: NodeTag,
        constrained: NodeTag,
        dofs_1based: &[usize],
    ) -> Result<(), ModelError> {
        let r = self.node_idx(retained, "equalDOF")?;
        let c = self.node_idx(constrained, "equalDOF")?;
        if let Some(&bad) = dofs_1based.iter().find(|&&d| d == 0) {
            return Err(ModelError::DofOutOfRange {
                node: constrained,
                dof: bad,
                ndf: self.nodes[c.0].ndf,
            });
        }
        self.add_mp(MpConstraint::EqualDof {
            retained: r,
            constrained: c,
            dofs: dofs_1based.iter().map(|d| d - 1).collect(),
        })
    }

    /// The load pattern with tag `tag`, if any.
    pub fn pattern(&self, tag: u32) -> Option<&LoadPattern> {
        self.patterns.iter().find(|p| p.tag() == tag)
    }

    /// Adds a load pattern; its tag must be unique.
    pub fn add_pattern(&mut self, pattern: LoadPattern) -> Result<(), ModelError> {
        if self.patterns.iter().any(|p| p.tag() == pattern.tag()) {
            return Err(ModelError::Invalid {
                object: format!("pattern {}", pattern.tag()),
                reason: "duplicate pattern tag".into(),
            });
        }
        if let LoadPattern::Plain { loads, .. } = &pattern {
            self.check_loads(pattern.tag(), loads)?;
        }
        self.patterns.push(pattern);
        Ok(())
    }

    /// Loads of the plain pattern `tag` that keep a factor of 1 whatever its series does
    /// (OpenSees `load node values -const`: `NodalLoad::applyLoad` uses 1 for a constant
    /// load). They are kept as a plain pattern under the same tag frozen at 1, so they are
    /// not part of the reference load of displacement control, `loadConst` leaves them, and
    /// `remove loadPattern tag` removes them with the pattern.
    pub fn add_constant_loads(
        &mut self,
        tag: u32,
        loads: Vec<NodalLoad>,
    ) -> Result<(), ModelError> {
        let series = self
            .patterns
            .iter()
            .find_map(|p| match p {
                LoadPattern::Plain { tag: t, series, .. } if *t == tag => Some(series.clone()),
                _ => None,
            })
            .ok_or_else(|| ModelError::Invalid {
                object: format!("pattern {tag}"),
                reason: "constant loads need their plain pattern first".into(),
            })?;
        self.check_loads(tag, &loads)?;
        self.patterns.push(LoadPattern::Plain {
            tag,
            series,
            loads,
            constant: Some(1.0),
        });
        Ok(())
    }

    fn check_loads(&self, tag: u32, loads: &[NodalLoad]) -> Result<(), ModelError> {
        for l in loads {
            let node = self
                .nodes
                .get(l.node.0)
                .ok_or_else(|| ModelError::Invalid {
                    object: format!("pattern {tag}"),
                    reason: format!("node index {} does not exist", l.node.0),
                })?;
            if l.values.len() > node.ndf {
                return Err(ModelError::Invalid {
                    object: format!("load on {}", node.tag),
                    reason: format!("{} values for {} DOFs", l.values.len(), node.ndf),
                });
            }
            check_finite_all(format!("load on {}", node.tag), &l.values)?;
        }
        Ok(())
    }

    /// A nodal load by tag, for building [`LoadPattern::Plain`].
    pub fn nodal_load(&self, tag: NodeTag, values: &[f64]) -> Result<NodalLoad, ModelError> {
        Ok(NodalLoad {
            node: self.node_idx(tag, "load")?,
            values: values.to_vec(),
        })
    }

    /// Removes a load pattern by tag.
    pub fn remove_pattern(&mut self, tag: u32) -> Result<(), ModelError> {
        let before = self.patterns.len();
        self.patterns.retain(|p| p.tag() != tag);
        if self.patterns.len() == before {
            return Err(ModelError::Invalid {
                object: format!("pattern {tag}"),
                reason: "does not exist".into(),
            });
        }
        Ok(())
    }

    /// Freezes every plain pattern at its current factor (OpenSees `loadConst`).
    pub fn load_const(&mut self) {
        let t = self.time;
        for p in &mut self.patterns {
            if let LoadPattern::Plain {
                series, constant, ..
            } = p
            {
                if constant.is_none() {
                    *constant = Some(series.factor(t));
                }
            }
        }
    }

    /// Sets (or, with `None`, removes) modal damping (OpenSees `modalDamping`); its shapes
    /// must span this domain's DOFs (build it from this domain's modes).
    pub fn set_modal_damping(&mut self, m: Option<ModalDamping>) -> Result<(), ModelError> {
        if let Some(md) = &m {
            if md.num_dofs() != self.total_dofs() {
                return Err(ModelError::Invalid {
                    object: "modalDamping".into(),
                    reason: format!(
                        "its mode shapes have {} DOFs, the model {}: run eigen again after \
                         changing the model",
                        md.num_dofs(),
                        self.total_dofs()
                    ),
                });
            }
        }
        self.modal_damping = m;
        self.modal_generation += 1;
        Ok(())
    }

    /// Sets Rayleigh damping.
    pub fn set_rayleigh(&mut self, r: Rayleigh) -> Result<(), ModelError> {
        check_finite_all(
            "rayleigh".into(),
            &[r.alpha_m, r.beta_k, r.beta_k_init, r.beta_k_comm],
        )?;
        self.rayleigh = Some(r);
        Ok(())
    }

    /// Offset of a node's first DOF in the flat nodal arrays.
    pub fn dof_offset(&self, idx: NodeIdx) -> usize {
        self.dof_offset[idx.0]
    }

    /// Total node DOFs.
    pub fn total_dofs(&self) -> usize {
        *self.dof_offset.last().unwrap_or(&0)
    }

    fn node_value(&self, values: &[f64], tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        let idx = self.node_idx(tag, "response")?;
        let ndf = self.nodes[idx.0].ndf;
        if dof >= ndf {
            return Err(ModelError::DofOutOfRange {
                node: tag,
                dof: dof + 1,
                ndf,
            });
        }
        Ok(values[self.dof_offset[idx.0] + dof])
    }

    /// Committed displacement of a node DOF (0-based), relative to the ground under uniform
    /// excitation.
    pub fn node_disp(&self, tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        self.node_value(&self.disp, tag, dof)
    }
    /// Committed velocity (relative).
    pub fn node_vel(&self, tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        self.node_value(&self.vel, tag, dof)
    }
    /// Committed acceleration (relative).
    pub fn node_accel(&self, tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        self.node_value(&self.accel, tag, dof)
    }
    /// Committed total acceleration: relative plus the ground accelerations of every uniform
    /// excitation in this DOF's direction at the current time.
    pub fn node_accel_total(&self, tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        Ok(self.node_accel(tag, dof)? + self.ground_accel(dof))
    }
    /// Reaction at the last committed state as OpenSees's `recorder Node ... reaction` and
    /// `reactions` compute it (`Domain::calculateNodalReactions(0)`): the elements' resisting
    /// forces minus the applied loads and the loads of the ground motions (`-M ι ü_g`),
    /// without the inertia of the relative motion and without damping forces.
    pub fn node_reaction(&self, tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        self.node_value(&self.reaction, tag, dof)
    }
    /// Reaction including the inertia of the relative motion and the damping forces
    /// (Rayleigh, modal): OpenSees's `reactions -dynamic` and `recorder Node ...
    /// reactionIncInertia` (`calculateNodalReactions(1)`), i.e. what the supports carry.
    pub fn node_reaction_dynamic(&self, tag: NodeTag, dof: usize) -> Result<f64, ModelError> {
        self.node_value(&self.reaction_dynamic, tag, dof)
    }

    fn set_node_value(
        &mut self,
        which: usize,
        tag: NodeTag,
        dof: usize,
        value: f64,
    ) -> Result<(), ModelError> {
        let idx = self.check_dof(tag, dof)?;
        if !value.is_finite() {
            return Err(ModelError::Invalid {
                object: tag.to_string(),
                reason: format!("non-finite initial value for DOF {}", dof + 1),
            });
        }
        let i = self.dof_offset[idx.0] + dof;
        match which {
            0 => self.disp[i] = value,
            1 => self.vel[i] = value,
            _ => self.accel[i] = value,
        }
        // analyses re-read the committed state when the version changes
        self.version += 1;
        Ok(())
    }

    /// Sets the committed displacement of a node DOF (0-based; OpenSees `setNodeDisp`),
    /// e.g. as an initial condition.
    pub fn set_node_disp(
        &mut self,
        tag: NodeTag,
        dof: usize,
        value: f64,
    ) -> Result<(), ModelError> {
        self.set_node_value(0, tag, dof, value)
    }
    /// Sets the committed velocity (OpenSees `setNodeVel`).
    pub fn set_node_vel(&mut self, tag: NodeTag, dof: usize, value: f64) -> Result<(), ModelError> {
        self.set_node_value(1, tag, dof, value)
    }
    /// Sets the committed acceleration (OpenSees `setNodeAccel`).
    pub fn set_node_accel(
        &mut self,
        tag: NodeTag,
        dof: usize,
        value: f64,
    ) -> Result<(), ModelError> {
        self.set_node_value(2, tag, dof, value)
    }

    /// Sum of uniform-excitation ground accelerations in direction `dir` at the current time.
    pub fn ground_accel(&self, dir: usize) -> f64 {
        self.patterns
            .iter()
            .map(|p| match p {
                LoadPattern::UniformExcitation { dir: d, accel, .. } if *d == dir => {
                    accel.factor(self.time)
                }
                _ => 0.0,
            })
            .sum()
    }

    /// Committed displacements of all node DOFs (flat, see [`Domain::dof_offset`]).
    pub fn displacements(&self) -> &[f64] {
        &self.disp
    }

    /// Returns every element to its virgin state and zeroes the response and time.
    pub fn revert_to_start(&mut self) {
        for e in &mut self.elements {
            e.revert_to_start();
        }
        for v in [
            &mut self.disp,
            &mut self.vel,
            &mut self.accel,
            &mut self.reaction,
            &mut self.reaction_dynamic,
        ] {
            v.iter_mut().for_each(|x| *x = 0.0);
        }
        self.time = 0.0;
    }
}
