//! User-facing tags and the dense indices used inside the kernel.

use serde::{Deserialize, Serialize};
use std::fmt;

/// The user's name for a node, as in OpenSees (`node 3 ...`).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct NodeTag(pub u32);

/// The user's name for an element, as in OpenSees (`element zeroLength 7 ...`).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct EleTag(pub u32);

/// Dense index of a node inside a [`crate::Domain`] (position in its node set). Stable:
/// nodes are never removed, so an index names the same node for the domain's life.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct NodeIdx(pub usize);

/// Stable handle of an element inside a [`crate::Domain`], issued by
/// [`crate::Domain::add_element`] in insertion order. It is not a position: removing another
/// element never changes what it names, and once its element is removed it names none.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct EleIdx(pub(crate) usize);

impl fmt::Display for NodeTag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "node {}", self.0)
    }
}

impl fmt::Display for EleTag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "element {}", self.0)
    }
}
