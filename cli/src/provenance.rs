//! Which materials and sections every element and section was built from, so that a failed
//! analysis names the material behind the element with the largest unbalance.

use crate::session::Session;
use std::collections::{BTreeMap, BTreeSet};

/// A prototype an element or section was built from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Part {
    /// `uniaxialMaterial tag`.
    Material(u32),
    /// `section tag`.
    Section(u32),
}

/// The parts looked up while a command builds an element or a section, and those of every
/// element and section built.
#[derive(Debug, Default)]
pub struct Provenance {
    scratch: BTreeSet<Part>,
    elements: BTreeMap<u32, Vec<Part>>,
    sections: BTreeMap<u32, Vec<Part>>,
}

impl Provenance {
    /// A command starts building an element or a section.
    pub fn start(&mut self) {
        self.scratch.clear();
    }

    /// The command looked up `part`.
    pub fn used(&mut self, part: Part) {
        self.scratch.insert(part);
    }

    /// Element `tag` was built from the parts looked up since [`Provenance::start`].
    pub fn finish_element(&mut self, tag: u32) {
        let parts = std::mem::take(&mut self.scratch).into_iter().collect();
        self.elements.insert(tag, parts);
    }

    /// Section `tag` was built from the parts looked up since [`Provenance::start`].
    pub fn finish_section(&mut self, tag: u32) {
        let parts = std::mem::take(&mut self.scratch).into_iter().collect();
        self.sections.insert(tag, parts);
    }
}

fn describe_part(s: &Session, part: Part, depth: usize) -> String {
    match part {
        Part::Material(tag) => match s.materials.get(&tag) {
            Some(m) => format!("material {tag} ({})", m.type_name()),
            None => format!("material {tag}"),
        },
        Part::Section(tag) => {
            let kind = s.sections.get(&tag).map(|x| x.type_name()).unwrap_or("?");
            let inner: Vec<String> = match s.provenance.sections.get(&tag) {
                Some(parts) if depth < 4 => parts
                    .iter()
                    .map(|&p| describe_part(s, p, depth + 1))
                    .collect(),
                _ => Vec::new(),
            };
            if inner.is_empty() {
                format!("section {tag} ({kind})")
            } else {
                format!("section {tag} ({kind} of {})", inner.join(", "))
            }
        }
    }
}

/// The materials and sections element `tag` was built from, e.g. `material 3 (Steel01)` or
/// `section 1 (FiberSection2d of material 1 (Concrete02), material 3 (Steel02))`; empty for
/// an element built from none.
pub fn element_parts(s: &Session, tag: u32) -> String {
    s.provenance
        .elements
        .get(&tag)
        .map(|parts| {
            parts
                .iter()
                .map(|&p| describe_part(s, p, 0))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .unwrap_or_default()
}
