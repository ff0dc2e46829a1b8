//! The MR damper element: the modified Bouc-Wen model between two nodes along one local
//! direction, with a voltage a controller commands between steps.

use super::mr_model::{MrDamperParams, MrState, MrStep};
use crate::springs::{direction_coefficients, Orientation};
use crate::validate::{invalid, trial_slice, two_nodes};
use faer::MatMut;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

const NAME: &str = "MRDamper";

/// A commanded voltage shared between a controller and the MR damper elements it drives
/// (cloning shares the value). The element reads it at every state determination, so a
/// controller sets it between steps and it is held over the step (zero-order hold).
#[derive(Clone, Debug, Default)]
pub struct VoltageCommand(Arc<AtomicU64>);

impl VoltageCommand {
    /// A command starting at `volts`.
    pub fn new(volts: f64) -> Self {
        Self(Arc::new(AtomicU64::new(volts.to_bits())))
    }
    /// Sets the commanded voltage (negative or non-finite values are clipped to 0).
    pub fn set(&self, volts: f64) {
        let v = if volts.is_finite() {
            volts.max(0.0)
        } else {
            0.0
        };
        self.0.store(v.to_bits(), Ordering::Relaxed);
    }
    /// The commanded voltage.
    pub fn get(&self) -> f64 {
        f64::from_bits(self.0.load(Ordering::Relaxed))
    }
}

/// MR damper between two nodes (Spencer et al. 1997, Eq. 2.12-2.14): the deformation
/// `x = t . u` is the relative displacement of node J with respect to node I along local
/// direction `dir` (as `zeroLength -dir`), `x' = t . v`; the force `f` acts along it.
/// Tangent `df/dx t t^T`, damping `df/dx' t t^T`, both consistent with the backward-Euler
/// integration of the internal state over the element trial's `dt` (see
/// [`MrDamperParams::step`]). In a static analysis (`dt = 0`) the internal state is frozen.
/// Rate and history dependent: the state advances from the committed one at every update.
#[derive(Clone, Debug)]
pub struct MrDamper {
    nodes: [NodeIdx; 2],
    ndf: usize,
    row: [f64; 12],
    params: MrDamperParams,
    voltage: VoltageCommand,
    /// Committed (step result, x, x').
    committed: (MrStep, f64, f64),
    trial: MrStep,
    x: f64,
    xd: f64,
    force: [f64; 12],
}

impl MrDamper {
    /// MR damper between `nodes` (coordinates `coords`, dimension `ndm`, first `ndf` DOFs
    /// per node, as [`crate::ZeroLength`]) along local direction `dir` of `orient`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        ndf: usize,
        dir: usize,
        orient: Orientation,
        params: MrDamperParams,
        voltage: VoltageCommand,
    ) -> Result<Self, ElementError> {
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        params.validate()?;
        let axes = orient.axes(NAME)?;
        let c = direction_coefficients(NAME, ndm, ndf, dir, &axes)?;
        let mut row = [0.0; 12];
        for k in 0..ndf {
            row[k] = -c[k];
            row[ndf + k] = c[k];
        }
        let v = voltage.get();
        if !(v.is_finite() && v >= 0.0) {
            return Err(invalid(NAME, format!("commanded voltage {v} must be >= 0")));
        }
        let rest = Self::at_rest(&params);
        let mut e = Self {
            nodes,
            ndf,
            row,
            params,
            voltage,
            committed: (rest, 0.0, 0.0),
            trial: rest,
            x: 0.0,
            xd: 0.0,
            force: [0.0; 12],
        };
        e.set_force();
        Ok(e)
    }

    /// The virgin state: only the accumulator force `-k1 x0`.
    fn at_rest(p: &MrDamperParams) -> MrStep {
        MrStep {
            state: MrState::default(),
            force: -p.k1 * p.x0,
            dforce_dx: p.k1,
            dforce_dxd: 0.0,
        }
    }

    /// The shared voltage command of this damper.
    pub fn voltage(&self) -> &VoltageCommand {
        &self.voltage
    }

    /// Internal state at the trial state.
    pub fn state(&self) -> MrState {
        self.trial.state
    }

    /// Damper force at the trial state.
    pub fn damper_force(&self) -> f64 {
        self.trial.force
    }

    fn set_force(&mut self) {
        let nd = 2 * self.ndf;
        for k in 0..nd {
            self.force[k] = self.row[k] * self.trial.force;
        }
    }

    fn outer(&self, mut k: MatMut<'_, f64>, c: f64) {
        let nd = 2 * self.ndf;
        for j in 0..nd {
            for i in 0..nd {
                k[(i, j)] += c * self.row[i] * self.row[j];
            }
        }
    }
}

impl Element for MrDamper {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(&(
            self.committed,
            self.trial,
            self.x,
            self.xd,
            self.voltage.get(),
        ))?;
        w.put(&self.force[..])?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        let volts: f64;
        (self.committed, self.trial, self.x, self.xd, volts) = r.get()?;
        self.voltage.set(volts);
        r.get_into(&mut self.force)?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        self.ndf
    }
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        let nd = 2 * self.ndf;
        trial_slice("trial displacements", trial.u, nd)?;
        trial_slice("trial velocities", trial.v, nd)?;
        let x: f64 = (0..nd).map(|k| self.row[k] * trial.u[k]).sum();
        let xd: f64 = (0..nd).map(|k| self.row[k] * trial.v[k]).sum();
        let start = self.committed.0;
        (self.x, self.xd) = (x, xd);
        self.trial = if trial.dt > 0.0 {
            self.params
                .step(&start.state, x, xd, self.voltage.get(), trial.dt)?
        } else {
            // frozen internal state: y' = 0
            MrStep {
                state: start.state,
                force: self.params.k1 * (x - self.params.x0),
                dforce_dx: self.params.k1,
                dforce_dxd: 0.0,
            }
        };
        self.set_force();
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force[..2 * self.ndf]
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        self.outer(k, self.trial.dforce_dx);
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        self.outer(k, self.params.k1);
    }
    fn has_damping(&self) -> bool {
        true
    }
    fn damping(&self, c: MatMut<'_, f64>) {
        self.outer(c, self.trial.dforce_dxd);
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        self.committed = (self.trial, self.x, self.xd);
        Ok(())
    }
    fn revert(&mut self) {
        (self.trial, self.x, self.xd) = self.committed;
        self.set_force();
    }
    fn revert_to_start(&mut self) {
        let rest = Self::at_rest(&self.params);
        self.committed = (rest, 0.0, 0.0);
        self.revert();
    }
    /// `GlobalForce`; `LocalForce`: `[f]`; `Deformation`: `[x]`; `Material { index: 0 }`:
    /// `[f, x, y, z, u]` (force, deformation and the internal state).
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        let s = self.trial.state;
        match query {
            Response::GlobalForce => Some(self.resisting_force().to_vec()),
            Response::LocalForce => Some(vec![self.trial.force]),
            Response::Deformation => Some(vec![self.x]),
            Response::Material { index: 0 } => Some(vec![self.trial.force, self.x, s.y, s.z, s.u]),
            _ => None,
        }
    }
}
