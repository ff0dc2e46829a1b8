//! A downstream crate extending seisfe: a new material ([`CubicSpring`], a Duffing-type
//! nonlinear elastic law) and a new element ([`GroundSpring`], one node tied to the ground by
//! a uniaxial material), written against the public traits of `seisfe::kernel` only, and
//! both registered by name ([`registry`]) for the seisfe CLI of this crate's binary
//! (`cargo run -p seisfe-example-custom-element -- run examples/custom-element/model.tcl`).

mod registry;
pub use registry::registry;

use seisfe::kernel::faer::MatMut;
use seisfe::kernel::{
    check_finite, Element, ElementError, ElementTrial, MaterialError, NodeIdx, UniaxialMaterial,
};

/// `stress = k strain + h strain^3` (nonlinear elastic, no history).
#[derive(Clone, Debug)]
pub struct CubicSpring {
    k: f64,
    h: f64,
    strain: f64,
}

impl CubicSpring {
    /// With linear stiffness `k > 0` and cubic coefficient `h >= 0`.
    pub fn new(k: f64, h: f64) -> Result<Self, MaterialError> {
        if !(k > 0.0 && k.is_finite()) {
            return Err(MaterialError::InvalidParameter {
                material: "CubicSpring",
                parameter: "k",
                value: k,
                reason: "must be positive and finite".into(),
            });
        }
        if !(h >= 0.0 && h.is_finite()) {
            return Err(MaterialError::InvalidParameter {
                material: "CubicSpring",
                parameter: "h",
                value: h,
                reason: "must be non-negative and finite".into(),
            });
        }
        Ok(Self { k, h, strain: 0.0 })
    }
}

impl UniaxialMaterial for CubicSpring {
    fn type_name(&self) -> &'static str {
        "CubicSpring"
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite("CubicSpring", &[strain, strain_rate])?;
        self.strain = strain;
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        self.k * self.strain + self.h * self.strain.powi(3)
    }
    fn tangent(&self) -> f64 {
        self.k + 3.0 * self.h * self.strain * self.strain
    }
    fn initial_tangent(&self) -> f64 {
        self.k
    }
    fn commit(&mut self) {}
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {
        self.strain = 0.0;
    }
}

/// One node tied to the ground in DOF `dof` by a material: force `sigma(u_dof)`.
#[derive(Clone, Debug)]
pub struct GroundSpring {
    node: [NodeIdx; 1],
    ndf: usize,
    dof: usize,
    material: Box<dyn UniaxialMaterial>,
    force: Vec<f64>,
}

impl GroundSpring {
    /// Acts on DOF `dof` (0-based) of `node`, which has at least `ndf > dof` DOFs.
    pub fn new(
        node: NodeIdx,
        ndf: usize,
        dof: usize,
        material: Box<dyn UniaxialMaterial>,
    ) -> Result<Self, ElementError> {
        if dof >= ndf {
            return Err(ElementError::InvalidInput(format!(
                "groundSpring: DOF {} outside the {ndf} DOFs",
                dof + 1
            )));
        }
        Ok(Self {
            node: [node],
            ndf,
            dof,
            material,
            force: vec![0.0; ndf],
        })
    }
}

impl Element for GroundSpring {
    fn type_name(&self) -> &'static str {
        "groundSpring"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.node
    }
    fn ndf(&self) -> usize {
        self.ndf
    }
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        self.material
            .set_trial(trial.u[self.dof], trial.v[self.dof])?;
        self.force[self.dof] = self.material.stress();
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force
    }
    fn tangent(&self, mut k: MatMut<'_, f64>) {
        k[(self.dof, self.dof)] = self.material.tangent();
    }
    fn initial_stiffness(&self, mut k: MatMut<'_, f64>) {
        k[(self.dof, self.dof)] = self.material.initial_tangent();
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        self.material.commit();
        Ok(())
    }
    fn revert(&mut self) {
        self.material.revert();
    }
    fn revert_to_start(&mut self) {
        self.material.revert_to_start();
    }
}
