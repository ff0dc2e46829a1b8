//! An FE model (a kernel [`Domain`]) as a substructure.

use super::{Substructure, SubstructureError};
use seisfe_kernel::assembler::EvalContext;
use seisfe_kernel::{Assembler, Domain, NodeTag, Numberer, TangentCoefficients};

/// A kernel [`Domain`] as a substructure, the role OpenSees plays under UI-SIMCOR: the
/// interface DOFs `(node, dof)` (0-based DOF) receive the trial displacements and
/// velocities, every element is evaluated there and the restoring forces are the element
/// forces summed at the interface DOFs (including rate-dependent element forces and the
/// domain's Rayleigh damping, if any). As the effective DOFs of UI-SIMCOR (Section 2.1),
/// the interface must list every free DOF of the domain (condense massless internal DOFs in
/// the model, or list them), and the domain carries no mass: mass and inherent damping
/// belong to the coordinator. The initial stiffness is the assembled initial stiffness.
#[derive(Debug)]
pub struct FeSubstructure {
    name: String,
    domain: Domain,
    asm: Assembler,
    /// Equation of each interface DOF.
    eqs: Vec<usize>,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    r: Vec<f64>,
    force: Vec<f64>,
    time: f64,
}

impl FeSubstructure {
    /// Wraps `domain` with interface DOFs `interface`.
    pub fn new(
        name: &str,
        domain: Domain,
        interface: &[(NodeTag, usize)],
    ) -> Result<Self, SubstructureError> {
        let asm = Assembler::new(&domain, Numberer::Plain)
            .map_err(|e| SubstructureError::model(name, e))?;
        let neq = asm.dofs.neq;
        let invalid = |reason: String| SubstructureError::Invalid {
            object: format!("FE substructure `{name}`"),
            reason,
        };
        let mut eqs = Vec::with_capacity(interface.len());
        let mut seen = vec![false; neq];
        for &(tag, dof) in interface {
            let idx = domain
                .node_idx(tag, name)
                .map_err(|e| SubstructureError::model(name, e))?;
            let eq = (dof < domain.node(idx).ndf)
                .then(|| asm.dofs.equation_of(domain.dof_offset(idx) + dof))
                .flatten()
                .ok_or_else(|| invalid(format!("node {tag} DOF {} is not a free DOF", dof + 1)))?;
            if std::mem::replace(&mut seen[eq], true) {
                return Err(invalid(format!("node {tag} DOF {} listed twice", dof + 1)));
            }
            eqs.push(eq);
        }
        if let Some(eq) = seen.iter().position(|s| !s) {
            let (node, dof) = asm.dofs.dof_node[asm.dofs.eq_owner[eq]];
            return Err(invalid(format!(
                "free DOF {} of node {} is not at the interface",
                dof + 1,
                domain.node(node).tag
            )));
        }
        if asm.massless_equations().len() != neq {
            return Err(invalid(
                "the domain carries mass; masses belong to the coordinator".into(),
            ));
        }
        let n = interface.len();
        let time = domain.time();
        Ok(Self {
            name: name.to_string(),
            domain,
            asm,
            eqs,
            u: vec![0.0; neq],
            v: vec![0.0; neq],
            a: vec![0.0; neq],
            r: vec![0.0; neq],
            force: vec![0.0; n],
            time,
        })
    }

    /// The matrix assembled with `coef` at the interface DOFs (`n x n`, column-major).
    fn interface_matrix(&self, coef: TangentCoefficients) -> Vec<f64> {
        let mut asm = self.asm.clone();
        let mut values = vec![0.0; asm.pattern.nnz()];
        asm.assemble(&self.domain, coef, &mut values);
        let n = self.eqs.len();
        let mut k = vec![0.0; n * n];
        for (j, &ej) in self.eqs.iter().enumerate() {
            for (i, &ei) in self.eqs.iter().enumerate() {
                if let Some(s) = asm.pattern.slot(ei, ej) {
                    k[i + n * j] = values[s];
                }
            }
        }
        k
    }

    /// The wrapped domain (committed state after [`Substructure::commit`]).
    pub fn domain(&self) -> &Domain {
        &self.domain
    }
}

impl Substructure for FeSubstructure {
    fn name(&self) -> &str {
        &self.name
    }
    fn num_dof(&self) -> usize {
        self.eqs.len()
    }
    fn set_trial(
        &mut self,
        d: &[f64],
        v: &[f64],
        dt: f64,
        time: f64,
    ) -> Result<(), SubstructureError> {
        for (i, &eq) in self.eqs.iter().enumerate() {
            self.u[eq] = d[i];
            self.v[eq] = v[i];
        }
        let ctx = EvalContext {
            time,
            dt,
            dynamic: true,
        };
        self.asm
            .set_trial(&self.domain, &self.u, &self.v, &self.a, time);
        self.asm
            .evaluate(&mut self.domain, ctx)
            .map_err(|source| SubstructureError::Kernel {
                name: self.name.clone(),
                source,
            })?;
        self.asm.residual(&self.domain, ctx, &mut self.r);
        for (f, &eq) in self.force.iter_mut().zip(&self.eqs) {
            *f = -self.r[eq];
        }
        self.time = time;
        Ok(())
    }
    fn restoring_force(&self) -> &[f64] {
        &self.force
    }
    fn initial_stiffness(&self) -> Vec<f64> {
        self.interface_matrix(TangentCoefficients {
            stiffness: 1.0,
            damping: 0.0,
            mass: 0.0,
            initial_stiffness: true,
        })
    }
    /// The assembled tangent and damping tangent of the elements at the last trial, at the
    /// interface DOFs.
    fn tangent(&self, k: &mut [f64], c: &mut [f64]) -> bool {
        for (coef, out) in [
            (TangentCoefficients::STATIC, k),
            (
                TangentCoefficients {
                    stiffness: 0.0,
                    damping: 1.0,
                    mass: 0.0,
                    initial_stiffness: false,
                },
                c,
            ),
        ] {
            for (o, x) in out.iter_mut().zip(self.interface_matrix(coef)) {
                *o += x;
            }
        }
        true
    }
    fn commit(&mut self) -> Result<(), SubstructureError> {
        self.asm
            .commit(&mut self.domain, self.time)
            .map_err(|source| SubstructureError::Kernel {
                name: self.name.clone(),
                source,
            })
    }
}
