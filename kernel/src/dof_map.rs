//! The map from node DOFs to equations: free DOFs are unknowns, single-point constraints are
//! prescribed values, multi-point constraints are linear combinations (transformation method).

use crate::domain::Domain;
use crate::error::ModelError;
use crate::numbering::{reverse_cuthill_mckee, Numberer};
use crate::tags::NodeIdx;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Status {
    Free,
    Prescribed(usize),
    Constrained(usize),
}

/// How each node DOF is expressed in the unknowns: `u[d] = sum_k c_k U[eq_k] + sum_j c_j up[sp_j]`.
#[derive(Clone, Debug, Default)]
pub struct DofMap {
    /// Number of equations (unknowns).
    pub neq: usize,
    eq_ptr: Vec<usize>,
    eq_terms: Vec<(usize, f64)>,
    sp_ptr: Vec<usize>,
    sp_terms: Vec<(usize, f64)>,
    /// Node DOF (flat index) that owns each equation.
    pub eq_owner: Vec<usize>,
    /// Per node DOF: its equation when it is exactly one unknown with coefficient 1
    /// (the common case, expanded by a plain gather), else `usize::MAX`.
    direct: Vec<usize>,
    /// Node of each flat DOF index and its local DOF.
    pub dof_node: Vec<(NodeIdx, usize)>,
}

impl DofMap {
    /// Builds the map for a domain; `cliques` gives, per element, its flat node DOFs (for the
    /// numbering graph).
    pub fn build(
        domain: &Domain,
        element_dofs: &[Vec<usize>],
        numberer: Numberer,
    ) -> Result<Self, ModelError> {
        let ndofs = domain.total_dofs();
        let mut dof_node = Vec::with_capacity(ndofs);
        for (i, node) in domain.nodes().iter().enumerate() {
            for d in 0..node.ndf {
                dof_node.push((NodeIdx(i), d));
            }
        }
        let flat = |n: NodeIdx, d: usize| domain.dof_offset(n) + d;
        let mut status = vec![Status::Free; ndofs];
        for (k, sp) in domain.sps.iter().enumerate() {
            status[flat(sp.node, sp.dof)] = Status::Prescribed(k);
        }
        let mut relations = Vec::new();
        for mp in &domain.mps {
            let rel = mp
                .relations(|n| domain.node(n).coords.clone(), |n| domain.node(n).ndf)
                .map_err(|reason| ModelError::Invalid {
                    object: "multi-point constraint".into(),
                    reason,
                })?;
            relations.extend(rel);
        }
        for (k, r) in relations.iter().enumerate() {
            let (n, d) = r.constrained;
            let tag = domain.node(n).tag;
            if d >= domain.node(n).ndf {
                return Err(ModelError::DofOutOfRange {
                    node: tag,
                    dof: d + 1,
                    ndf: domain.node(n).ndf,
                });
            }
            let i = flat(n, d);
            match status[i] {
                Status::Free => status[i] = Status::Constrained(k),
                Status::Prescribed(_) => {
                    return Err(ModelError::Invalid {
                        object: tag.to_string(),
                        reason: format!(
                            "DOF {} is both fixed and constrained by a multi-point constraint",
                            d + 1
                        ),
                    })
                }
                Status::Constrained(_) => {
                    return Err(ModelError::Invalid {
                        object: tag.to_string(),
                        reason: format!(
                            "DOF {} is constrained by two multi-point constraints",
                            d + 1
                        ),
                    })
                }
            }
        }
        for r in &relations {
            for &(n, d, _) in &r.terms {
                if d >= domain.node(n).ndf {
                    return Err(ModelError::DofOutOfRange {
                        node: domain.node(n).tag,
                        dof: d + 1,
                        ndf: domain.node(n).ndf,
                    });
                }
                if let Status::Constrained(_) = status[flat(n, d)] {
                    return Err(ModelError::Invalid {
                        object: domain.node(n).tag.to_string(),
                        reason: format!(
                            "DOF {} is retained by one multi-point constraint and constrained by another (chains are not supported)",
                            d + 1
                        ),
                    });
                }
            }
        }
        // provisional numbering of free DOFs in node order
        let mut provisional = vec![usize::MAX; ndofs];
        let mut owner = Vec::new();
        for i in 0..ndofs {
            if status[i] == Status::Free {
                provisional[i] = owner.len();
                owner.push(i);
            }
        }
        let neq = owner.len();
        // free DOFs a flat DOF depends on
        let depends = |i: usize, out: &mut Vec<usize>| match status[i] {
            Status::Free => out.push(provisional[i]),
            Status::Prescribed(_) => {}
            Status::Constrained(k) => {
                for &(n, d, _) in &relations[k].terms {
                    let j = flat(n, d);
                    if status[j] == Status::Free {
                        out.push(provisional[j]);
                    }
                }
            }
        };
        let perm: Vec<usize> = match numberer {
            Numberer::Plain => (0..neq).collect(),
            Numberer::Rcm => {
                let mut adj = vec![Vec::new(); neq];
                let mut clique = Vec::new();
                let node_cliques = domain.nodes().iter().enumerate().map(|(n, node)| {
                    (0..node.ndf)
                        .map(|d| flat(NodeIdx(n), d))
                        .collect::<Vec<_>>()
                });
                for dofs in element_dofs.iter().cloned().chain(node_cliques) {
                    clique.clear();
                    for &i in &dofs {
                        depends(i, &mut clique);
                    }
                    clique.sort_unstable();
                    clique.dedup();
                    for &a in &clique {
                        for &b in &clique {
                            if a != b {
                                adj[a].push(b);
                            }
                        }
                    }
                }
                for a in &mut adj {
                    a.sort_unstable();
                    a.dedup();
                }
                reverse_cuthill_mckee(&adj)
            }
        };
        let mut eq_owner = vec![0; neq];
        for (p, &i) in owner.iter().enumerate() {
            eq_owner[perm[p]] = i;
        }
        let mut map = DofMap {
            neq,
            eq_ptr: vec![0],
            eq_terms: Vec::new(),
            sp_ptr: vec![0],
            sp_terms: Vec::new(),
            eq_owner,
            dof_node,
            direct: Vec::new(),
        };
        for i in 0..ndofs {
            match status[i] {
                Status::Free => map.eq_terms.push((perm[provisional[i]], 1.0)),
                Status::Prescribed(k) => map.sp_terms.push((k, 1.0)),
                Status::Constrained(k) => {
                    for &(n, d, c) in &relations[k].terms {
                        let j = flat(n, d);
                        match status[j] {
                            Status::Free => map.eq_terms.push((perm[provisional[j]], c)),
                            Status::Prescribed(s) => map.sp_terms.push((s, c)),
                            Status::Constrained(_) => unreachable!("checked above"),
                        }
                    }
                }
            }
            map.eq_ptr.push(map.eq_terms.len());
            map.sp_ptr.push(map.sp_terms.len());
        }
        map.direct = (0..ndofs)
            .map(|i| map.equation_of(i).unwrap_or(usize::MAX))
            .collect();
        Ok(map)
    }

    /// Number of node DOFs.
    pub fn ndofs(&self) -> usize {
        self.eq_ptr.len() - 1
    }

    /// Equation terms `(eq, coef)` of flat node DOF `i`.
    pub fn eq_terms(&self, i: usize) -> &[(usize, f64)] {
        &self.eq_terms[self.eq_ptr[i]..self.eq_ptr[i + 1]]
    }

    /// Prescribed terms `(sp index, coef)` of flat node DOF `i`.
    pub fn sp_terms(&self, i: usize) -> &[(usize, f64)] {
        &self.sp_terms[self.sp_ptr[i]..self.sp_ptr[i + 1]]
    }

    /// The unknown flat DOF `i` equals, if it is exactly one unknown with coefficient 1: a
    /// free DOF, or one made equal to a free DOF (`equalDOF`); `None` for fixed DOFs and
    /// combinations (rigid links).
    pub fn equation_of(&self, i: usize) -> Option<usize> {
        match (self.eq_terms(i), self.sp_terms(i)) {
            ([(eq, c)], []) if *c == 1.0 => Some(*eq),
            _ => None,
        }
    }

    /// Node DOF values from unknowns and prescribed values.
    pub fn expand(&self, unknowns: &[f64], prescribed: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            let eq = self.direct[i];
            if eq != usize::MAX {
                *o = unknowns[eq];
                continue;
            }
            let mut s = 0.0;
            for &(eq, c) in self.eq_terms(i) {
                s += c * unknowns[eq];
            }
            for &(k, c) in self.sp_terms(i) {
                s += c * prescribed[k];
            }
            *o = s;
        }
    }

    /// Projects node DOF forces onto the equations (`T^T f`), adding into `out`.
    pub fn project(&self, node_forces: &[f64], out: &mut [f64]) {
        for (i, &f) in node_forces.iter().enumerate() {
            if f != 0.0 {
                for &(eq, c) in self.eq_terms(i) {
                    out[eq] += c * f;
                }
            }
        }
    }
}
