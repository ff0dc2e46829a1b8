//! Element handles stay stable across `remove_element`, and element construction from node
//! tags reports the element's tag.

use faer::MatMut;
use seisfe_kernel::{
    Domain, EleTag, Element, ElementError, ElementTrial, ModelError, NodeIdx, NodeTag,
};

/// A two-node element with no stiffness, carrying a label to tell instances apart.
#[derive(Clone, Debug)]
struct Marker {
    nodes: Vec<NodeIdx>,
    label: f64,
    force: Vec<f64>,
}

impl Marker {
    fn new(nodes: &[NodeIdx], coords: &[&[f64]], label: f64) -> Result<Self, ElementError> {
        if coords.len() != 2 || coords[0] == coords[1] {
            return Err(ElementError::InvalidInput(
                "needs two distinct nodes".into(),
            ));
        }
        Ok(Self {
            nodes: nodes.to_vec(),
            label,
            force: vec![0.0; 2],
        })
    }
}

impl Element for Marker {
    fn type_name(&self) -> &'static str {
        "marker"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, _trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force
    }
    fn tangent(&self, _k: MatMut<'_, f64>) {}
    fn initial_stiffness(&self, _k: MatMut<'_, f64>) {}
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
    fn response(&self, _query: &seisfe_kernel::Response) -> Option<Vec<f64>> {
        Some(vec![self.label])
    }
}

fn label(e: &dyn Element) -> f64 {
    e.response(&seisfe_kernel::Response::GlobalForce)
        .expect("marker answers")[0]
}

fn chain(n: u32) -> Domain {
    let mut d = Domain::new(1, 1).unwrap();
    for i in 0..=n {
        d.add_node(NodeTag(i), &[i as f64]).unwrap();
    }
    d
}

#[test]
fn a_removed_element_never_changes_another_handle() {
    let mut d = chain(3);
    let mut handles = Vec::new();
    for i in 1..=3u32 {
        let h = d
            .add_element_with(EleTag(i), &[NodeTag(i - 1), NodeTag(i)], |n, c| {
                Marker::new(n, c, f64::from(i))
            })
            .unwrap();
        handles.push(h);
    }
    d.remove_element(EleTag(1)).unwrap();
    // the handles of elements 2 and 3 still name them (positions shifted underneath)
    assert_eq!(d.element_tag(handles[1]).unwrap(), EleTag(2));
    assert_eq!(d.element_tag(handles[2]).unwrap(), EleTag(3));
    assert_eq!(label(d.element_at(handles[2]).unwrap()), 3.0);
    assert_eq!(d.element_handle(EleTag(3)).unwrap(), handles[2]);
    // the removed element's handle names none, and a new element does not reuse it
    assert!(matches!(
        d.element_at(handles[0]),
        Err(ModelError::Invalid { .. })
    ));
    let h4 = d
        .add_element_with(EleTag(1), &[NodeTag(0), NodeTag(1)], |n, c| {
            Marker::new(n, c, 4.0)
        })
        .unwrap();
    assert_ne!(h4, handles[0]);
    assert!(d.element_at(handles[0]).is_err());
    assert_eq!(label(d.element(EleTag(1)).unwrap()), 4.0);
    assert_eq!(d.element_tags(), &[EleTag(2), EleTag(3), EleTag(1)]);
}

#[test]
fn construction_errors_carry_the_element_tag() {
    let mut d = chain(1);
    // coincident nodes: the constructor's error comes back with the tag
    d.add_node(NodeTag(9), &[1.0]).unwrap();
    let e = d
        .add_element_with(EleTag(7), &[NodeTag(1), NodeTag(9)], |n, c| {
            Marker::new(n, c, 0.0)
        })
        .unwrap_err();
    assert!(matches!(
        e,
        ModelError::Element {
            element: EleTag(7),
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        "element 7: invalid input: needs two distinct nodes"
    );
    // a missing node is named with the element that referred to it
    let e = d
        .add_element_with(EleTag(8), &[NodeTag(0), NodeTag(5)], |n, c| {
            Marker::new(n, c, 0.0)
        })
        .unwrap_err();
    assert_eq!(
        e,
        ModelError::MissingNode {
            context: "element 8".into(),
            node: NodeTag(5)
        }
    );
    assert!(d.element_tags().is_empty());
}

#[test]
fn errors_convert_into_model_error() {
    fn untagged() -> Result<(), ModelError> {
        Err(ElementError::InvalidInput("bad".into()))?
    }
    fn material() -> Result<(), ModelError> {
        Err(seisfe_kernel::MaterialError::NonFinite {
            material: "Steel01",
            value: f64::NAN,
        })?
    }
    assert_eq!(
        untagged().unwrap_err().to_string(),
        "element: invalid input: bad"
    );
    assert_eq!(
        material().unwrap_err().to_string(),
        "Steel01: non-finite trial input NaN"
    );
}
