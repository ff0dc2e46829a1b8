//! What a step that did not converge leaves behind to explain itself: where in the model the
//! unbalance of the last trial state concentrates (the element, and the node DOF with the
//! largest residual entry).

use crate::dof_map::DofMap;
use crate::domain::Domain;
use crate::tags::{EleTag, NodeTag};
use std::fmt;

/// Where the unbalance of a failed step concentrates: the residual `R = P - F(u)` (with the
/// integrator's inertia and damping terms) of the last trial state, spread onto the node
/// DOFs through the DOF map, summed over the DOFs of each element.
#[derive(Clone, Debug, PartialEq)]
pub struct Unbalance {
    /// The element whose DOFs carry the largest residual norm.
    pub element: EleTag,
    /// Its type (`Element::type_name`).
    pub element_type: &'static str,
    /// Euclidean norm of the residual over that element's DOFs.
    pub element_norm: f64,
    /// The node of the largest residual entry anywhere in the model.
    pub node: NodeTag,
    /// Its DOF (1-based).
    pub dof: usize,
    /// That entry.
    pub value: f64,
}

impl fmt::Display for Unbalance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "largest unbalance at {} DOF {} ({:.3e}); element with the largest unbalance: {} ({}), norm {:.3e}",
            self.node, self.dof, self.value, self.element, self.element_type, self.element_norm
        )
    }
}

/// The [`Unbalance`] of the equation residual `residual` (length `dofs.neq`); `None` for a
/// model without elements or a residual without a non-zero entry.
pub fn locate(domain: &Domain, dofs: &DofMap, residual: &[f64]) -> Option<Unbalance> {
    let node_residual: Vec<f64> = (0..dofs.ndofs())
        .map(|i| {
            dofs.eq_terms(i)
                .iter()
                .map(|&(eq, c)| c * residual.get(eq).copied().unwrap_or(0.0))
                .sum()
        })
        .collect();
    let (worst, value) = node_residual
        .iter()
        .copied()
        .enumerate()
        .filter(|(_, r)| r.is_finite())
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
    if value == 0.0 {
        return None;
    }
    let (node_idx, dof) = dofs.dof_node[worst];
    let mut best: Option<(EleTag, &'static str, f64)> = None;
    for &tag in domain.element_tags() {
        let Ok(element) = domain.element(tag) else {
            continue;
        };
        let sum: f64 = element
            .nodes()
            .iter()
            .flat_map(|&n| {
                let offset = domain.dof_offset(n);
                let ndf = element.ndf().min(domain.node(n).ndf);
                node_residual[offset..offset + ndf].iter()
            })
            .filter(|r| r.is_finite())
            .map(|r| r * r)
            .sum();
        if best.is_none_or(|(_, _, b)| sum > b) {
            best = Some((tag, element.type_name(), sum));
        }
    }
    let (element, element_type, sum) = best?;
    Some(Unbalance {
        element,
        element_type,
        element_norm: sum.sqrt(),
        node: domain.node(node_idx).tag,
        dof: dof + 1,
        value,
    })
}
