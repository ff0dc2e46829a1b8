//! Single-point and multi-point constraints. Multi-point constraints are imposed by
//! transformation: a constrained DOF is a linear combination of retained DOFs.

use crate::tags::NodeIdx;
use crate::time_series::TimeSeries;

/// A single-point constraint on one DOF (0-based).
#[derive(Clone, Debug)]
pub struct SpConstraint {
    /// Node.
    pub node: NodeIdx,
    /// DOF (0-based).
    pub dof: usize,
    /// Fixed at zero or prescribed in time.
    pub kind: SpKind,
}

/// What a single-point constraint prescribes.
#[derive(Clone, Debug)]
pub enum SpKind {
    /// Fixed at zero (OpenSees `fix`).
    Fixed,
    /// Prescribed displacement `value * series(t)` (OpenSees `sp` in a pattern, or
    /// `imposedMotion`), with optional explicit velocity and acceleration series (otherwise
    /// differentiated from the displacement series).
    Prescribed {
        /// Value scale.
        value: f64,
        /// Displacement series.
        disp: Box<dyn TimeSeries>,
        /// Velocity series (same scale).
        vel: Option<Box<dyn TimeSeries>>,
        /// Acceleration series (same scale).
        accel: Option<Box<dyn TimeSeries>>,
    },
}

impl SpKind {
    /// Prescribed (displacement, velocity, acceleration) at time `t`.
    pub fn motion(&self, t: f64) -> (f64, f64, f64) {
        match self {
            SpKind::Fixed => (0.0, 0.0, 0.0),
            SpKind::Prescribed {
                value,
                disp,
                vel,
                accel,
            } => {
                let u = value * disp.factor(t);
                let v = match vel {
                    Some(s) => value * s.factor(t),
                    None => value * disp.rate(t),
                };
                let a = match (accel, vel) {
                    (Some(s), _) => value * s.factor(t),
                    (None, Some(s)) => value * s.rate(t),
                    (None, None) => {
                        let h = 1e-5_f64.max(t.abs() * 1e-8);
                        value * (disp.factor(t + h) - 2.0 * disp.factor(t) + disp.factor(t - h))
                            / (h * h)
                    }
                };
                (u, v, a)
            }
        }
    }
}

/// A multi-point constraint, as the OpenSees commands of the same names.
#[derive(Clone, Debug, PartialEq)]
pub enum MpConstraint {
    /// `equalDOF retained constrained dofs...` (0-based DOFs).
    EqualDof {
        /// Retained (master) node.
        retained: NodeIdx,
        /// Constrained (slave) node.
        constrained: NodeIdx,
        /// DOFs made equal.
        dofs: Vec<usize>,
    },
    /// `rigidLink beam|bar retained constrained` (small-displacement rigid body kinematics).
    RigidLink {
        /// `beam` (rigid-body motion: translations coupled to the rotation, and the
        /// rotations) or `bar` (the translations equal, as OpenSees's `RigidRod`).
        beam: bool,
        /// Retained node.
        retained: NodeIdx,
        /// Constrained node.
        constrained: NodeIdx,
    },
    /// `rigidDiaphragm perpDirn retained constrained...`: in-plane translations and the
    /// rotation about the normal follow the retained node (3D, ndf 6).
    RigidDiaphragm {
        /// Direction normal to the plane (0-based: 0 = x, 1 = y, 2 = z).
        perp_dir: usize,
        /// Retained node.
        retained: NodeIdx,
        /// Constrained nodes.
        constrained: Vec<NodeIdx>,
    },
}

/// One constrained DOF: `u[constrained] = sum coef * u[retained dof]` (DOF indices are
/// 0-based per node).
#[derive(Clone, Debug, PartialEq)]
pub struct DofRelation {
    /// Constrained node and DOF.
    pub constrained: (NodeIdx, usize),
    /// Retained node, DOF and coefficient.
    pub terms: Vec<(NodeIdx, usize, f64)>,
}

/// Rigid-body kinematics of a point at offset `r` from the retained node:
/// translation `t_i` of the constrained point in direction `i` (3D, ndf 6).
fn rigid_terms_3d(retained: NodeIdx, i: usize, r: [f64; 3]) -> Vec<(NodeIdx, usize, f64)> {
    // u = u_m + theta x r
    let mut terms = vec![(retained, i, 1.0)];
    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
    // (theta x r)_i = theta_j r_k - theta_k r_j
    if r[k] != 0.0 {
        terms.push((retained, 3 + j, r[k]));
    }
    if r[j] != 0.0 {
        terms.push((retained, 3 + k, -r[j]));
    }
    terms
}

impl MpConstraint {
    /// Expands the constraint into per-DOF relations, given node coordinates and ndf.
    pub fn relations(
        &self,
        coords: impl Fn(NodeIdx) -> Vec<f64>,
        ndf: impl Fn(NodeIdx) -> usize,
    ) -> Result<Vec<DofRelation>, String> {
        let offset = |m: NodeIdx, s: NodeIdx| {
            let (cm, cs) = (coords(m), coords(s));
            let mut r = [0.0; 3];
            for (i, ri) in r.iter_mut().enumerate().take(cm.len()) {
                *ri = cs[i] - cm[i];
            }
            r
        };
        match self {
            MpConstraint::EqualDof {
                retained,
                constrained,
                dofs,
            } => Ok(dofs
                .iter()
                .map(|&d| DofRelation {
                    constrained: (*constrained, d),
                    terms: vec![(*retained, d, 1.0)],
                })
                .collect()),
            MpConstraint::RigidLink {
                beam,
                retained,
                constrained,
            } => {
                let n = ndf(*retained);
                let r = offset(*retained, *constrained);
                let dim = coords(*retained).len();
                let mut rel = Vec::new();
                match (dim, n) {
                    (2, 3) | (2, 2) | (3, 3) | (3, 6) => {}
                    _ => {
                        return Err(format!(
                            "rigidLink needs ndm/ndf 2/2, 2/3, 3/3 or 3/6, got {dim}/{n}"
                        ))
                    }
                }
                let rotations = n == 3 && dim == 2 || n == 6;
                // a bar ties the translations only, one to one (OpenSees's RigidRod: the
                // rotations stay free and do not move the constrained node); a beam is the
                // rigid-body motion of the offset
                for i in 0..dim {
                    let terms = if !rotations || !*beam {
                        vec![(*retained, i, 1.0)]
                    } else if dim == 2 {
                        // u = u_m - dy theta, v = v_m + dx theta
                        let c = if i == 0 { -r[1] } else { r[0] };
                        let mut t = vec![(*retained, i, 1.0)];
                        if c != 0.0 {
                            t.push((*retained, 2, c));
                        }
                        t
                    } else {
                        rigid_terms_3d(*retained, i, r)
                    };
                    rel.push(DofRelation {
                        constrained: (*constrained, i),
                        terms,
                    });
                }
                if *beam && rotations {
                    for d in dim..n {
                        rel.push(DofRelation {
                            constrained: (*constrained, d),
                            terms: vec![(*retained, d, 1.0)],
                        });
                    }
                }
                Ok(rel)
            }
            MpConstraint::RigidDiaphragm {
                perp_dir,
                retained,
                constrained,
            } => {
                if ndf(*retained) != 6 || coords(*retained).len() != 3 || *perp_dir > 2 {
                    return Err(
                        "rigidDiaphragm needs a 3D model with ndf 6 and perpDirn 1, 2 or 3".into(),
                    );
                }
                let p = *perp_dir;
                let (a, b) = ((p + 1) % 3, (p + 2) % 3);
                let mut rel = Vec::new();
                for &s in constrained {
                    let mut r = offset(*retained, s);
                    r[p] = 0.0; // only in-plane offset
                    for i in [a, b] {
                        let terms: Vec<_> = rigid_terms_3d(*retained, i, r)
                            .into_iter()
                            .filter(|&(_, d, _)| d < 3 || d == 3 + p)
                            .collect();
                        rel.push(DofRelation {
                            constrained: (s, i),
                            terms,
                        });
                    }
                    rel.push(DofRelation {
                        constrained: (s, 3 + p),
                        terms: vec![(*retained, 3 + p, 1.0)],
                    });
                }
                Ok(rel)
            }
        }
    }
}
