//! The zero-length impact rocking element (Section 4.3.3): a Gaussian impact force on the
//! rocking rotation, active while a rocking body passes through `θ = 0`.

use crate::validate::{invalid, non_negative, positive, trial_slice, two_nodes};
use faer::MatMut;
use seisfe_kernel::{Element, ElementError, ElementTrial, NodeIdx, Response};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

const NAME: &str = "ZeroLengthImpactRocking";
/// `θ_i = 2.576 n / √2`: the 99.5 % interval of the Gaussian (Eq. 4.34).
const WINDOW: f64 = 2.576;
/// Deactivation at `|θ| > 1.1 θ_i` (Eq. 4.35).
const RELEASE: f64 = 1.1;

/// Parameters of [`ZeroLengthImpactRocking`], named as in the dissertation's command
/// `ZeroLengthImpactRocking tag cNd rNd pNd m_b m_r b h r_er r_el Cp thetadot_min`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpactRockingParams {
    /// Mass of the foundation (rocks with the body, at the base), `m_b >= 0`.
    pub m_b: f64,
    /// Mass of the superstructure (lumped at height `h`), `m_r > 0`.
    pub m_r: f64,
    /// Half of the rocking base width, `b > 0`.
    pub b: f64,
    /// Height of the rocking component (total height for a column-foundation system, half
    /// height for a rectangular block), `h > 0`.
    pub h: f64,
    /// Restitution factor of impacts on the right pivot (`+x` corner), in `(0, 1]`.
    pub r_er: f64,
    /// Restitution factor of impacts on the left pivot (`-x` corner), in `(0, 1]`.
    pub r_el: f64,
    /// Proportionality constant `C_p` of the peak impact force to `|θ̇_i|` (Eq. 4.33), `>= 0`.
    pub cp: f64,
    /// Smallest `|θ̇|` that activates an impact, `θ̇_min >= 0` (Eq. 4.34).
    pub thetadot_min: f64,
    /// Gravity in model units (9.81 for kN-t-m or N-kg-m).
    pub g: f64,
}

/// An activated impact: the constants fixed at activation (Eq. 4.32-4.34).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ImpactPhase {
    /// Amplitude `E_ini (1 - r²) / (2 b n √π)` of the force on the pivot displacement.
    pub amplitude: f64,
    /// Width `n` (Eq. 4.33).
    pub n: f64,
    /// Activation angle `θ_i`.
    pub theta_i: f64,
    /// Sign of the resisting moment: that of `θ̇_i` (the force always opposes the motion).
    pub sign: f64,
    /// Energy at activation `E_ini`.
    pub e_ini: f64,
    /// Half base width `b` (the lever arm of the force on the rotation is `2 b`).
    pub b: f64,
}

impl ImpactPhase {
    /// The impact of width `n` that dissipates `E_ini (1 - r²)` through a base of half
    /// width `b`, resisting a motion of sign `sign`: amplitude `E_ini (1 - r²) / (2 b n √π)`
    /// (Eq. 4.32), `θ_i = 2.576 n / √2` (Eq. 4.34).
    pub fn new(e_ini: f64, r: f64, n: f64, b: f64, sign: f64) -> Self {
        Self {
            amplitude: e_ini * (1.0 - r * r) / (2.0 * b * n * PI.sqrt()),
            n,
            theta_i: WINDOW * n / 2f64.sqrt(),
            sign,
            e_ini,
            b,
        }
    }

    /// The impact force `F_i(θ)` (Eq. 4.32, positive).
    pub fn force(&self, theta: f64) -> f64 {
        let x = theta / self.n;
        self.amplitude * (-x * x).exp()
    }

    /// Resisting moment on `θ`, `M = ± 2 b F_i(θ)`, and its tangent `dM/dθ` (Eq. 4.36).
    pub fn moment(&self, theta: f64) -> (f64, f64) {
        let m = 2.0 * self.b * self.sign * self.force(theta);
        (m, m * (-2.0 * theta / (self.n * self.n)))
    }

    /// Whether the impact ends at `(theta, omega)`: `|θ| > 1.1 θ_i` (Eq. 4.35), or the body
    /// has turned back, `θ̇` against `θ̇_i` (`θ̇ θ̇_i < 0`). The second test is the first
    /// phenomenon the text gives for Eq. 4.35 ("the system moves away from impact shortly
    /// after the initiation of forces"): a rigid body dissipates only `E_ini (1 - r²)` and
    /// passes `θ = 0` with the sign of `θ̇_i`, so for it the test never fires; a flexible body
    /// whose base rotation rate reverses with the vibration of the body inside `θ_i` would
    /// otherwise be pushed away from `θ = 0` by the moment of fixed sign, which then no longer
    /// opposes the motion (it supplies energy instead of dissipating it).
    pub fn releases(&self, theta: f64, omega: f64) -> bool {
        theta.abs() > RELEASE * self.theta_i || omega * self.sign < 0.0
    }
}

impl ImpactRockingParams {
    /// Checks every parameter; `Err(InvalidInput)` names the first one out of range.
    pub fn validate(&self) -> Result<(), ElementError> {
        non_negative(NAME, "m_b", self.m_b)?;
        positive(NAME, "m_r", self.m_r)?;
        positive(NAME, "b", self.b)?;
        positive(NAME, "h", self.h)?;
        non_negative(NAME, "Cp", self.cp)?;
        non_negative(NAME, "thetadot_min", self.thetadot_min)?;
        positive(NAME, "g", self.g)?;
        for (name, r) in [("r_er", self.r_er), ("r_el", self.r_el)] {
            if !(r > 0.0 && r <= 1.0) {
                return Err(invalid(NAME, format!("`{name}` = {r} must lie in (0, 1]")));
            }
        }
        Ok(())
    }

    /// Rotational inertia about a pivot `I_o = m_r (b² + h²) + m_b b²`.
    pub fn pivot_inertia(&self) -> f64 {
        self.m_r * (self.b * self.b + self.h * self.h) + self.m_b * self.b * self.b
    }

    /// Energy of the body above rest at rotation `theta`, velocity `omega`:
    /// `½ I_o θ̇² + m_r g (R cos(α - |θ|) - h) + m_b g b sin|θ|` (`E_ini` of Eq. 4.32 when
    /// taken at activation).
    pub fn energy(&self, theta: f64, omega: f64) -> f64 {
        let r = self.b.hypot(self.h);
        let alpha = (self.b / self.h).atan();
        let a = theta.abs();
        0.5 * self.pivot_inertia() * omega * omega
            + self.m_r * self.g * (r * (alpha - a).cos() - self.h)
            + self.m_b * self.g * self.b * a.sin()
    }

    /// The constants an impact would take at `(theta, omega)` (counter-clockwise rotation
    /// and velocity) if the body approaches `θ = 0` (`θ θ̇ < 0`) faster than `θ̇_min`:
    /// `E_ini`, `n` of Eq. 4.33 with `r = r_er` for `θ > 0` (the right corner lands) and `r_el`
    /// otherwise, `θ_i = 2.576 n / √2`; `None` otherwise. The angle condition is not checked.
    pub fn phase_at(&self, theta: f64, omega: f64) -> Option<ImpactPhase> {
        if theta * omega >= 0.0 || omega.abs() <= self.thetadot_min {
            return None;
        }
        let r = if theta > 0.0 { self.r_er } else { self.r_el };
        let e_ini = self.energy(theta, omega);
        let loss = e_ini * (1.0 - r * r);
        let m_t = self.m_r + self.m_b;
        let n = loss / (2.0 * self.b * PI.sqrt() * (0.5 * m_t * self.g + self.cp * omega.abs()));
        (n > 0.0).then(|| ImpactPhase::new(e_ini, r, n, self.b, omega.signum()))
    }

    /// The impact that starts at `(theta, omega)` if all conditions of Eq. 4.34 hold:
    /// [`ImpactRockingParams::phase_at`] and `|θ| < θ_i`.
    pub fn activation(&self, theta: f64, omega: f64) -> Option<ImpactPhase> {
        self.phase_at(theta, omega)
            .filter(|p| theta.abs() < p.theta_i)
    }
}

/// Zero-length impact rocking element (Section 4.3.3) between the rocking body's base node
/// (the command's constrained node `cNd`) and the foundation node (retained node `rNd`), in
/// a 2D model with `ndf = 3`.
///
/// It acts on the relative rotation `θ = θ_c - θ_r` (counter-clockwise positive, OpenSees's
/// convention). Rocking about the two pivots is represented by rotation about the centre, so
/// the pivots' relative displacement is `u = 2 b θ` (Fig. 4.35) and the impact force
/// `F_i(θ) = E_ini (1 - r²) / (2 b n √π) exp(-θ² / n²)` (Eq. 4.32) acting on `u` is the moment
/// `M = ± 2 b F_i` on `θ`, with tangent `dM/dθ` from Eq. 4.36; over the whole impact it
/// dissipates `E_ini (1 - r²)`. The rocking itself (uplift at `m g b`) is the job of a
/// rotational spring in parallel (a `zeroLength` with a rigid-plastic `ElasticBilin`), as in
/// Fig. 4.35. The command's pivot node is not needed: `θ` fixes both pivots.
///
/// The activation and release conditions are checked on the converged state of each step
/// (in [`Element::commit`]): an inactive element activates when `|θ| < θ_i`, the body moves
/// towards `θ = 0` (`θ θ̇ < 0`, Eq. 4.34 for either side) and `|θ̇| > θ̇_min` at this and at
/// the previous converged step (the approach persists over a step), with
/// `n = E_ini (1 - r²) / (2 b √π (m_t g / 2 + C_p |θ̇|))` (Eq. 4.33), `θ_i = 2.576 n / √2`,
/// `m_t = m_r + m_b`, and `E_ini` the energy of the body above rest,
/// `½ I_o θ̇² + m_r g (R cos(α - |θ|) - h) + m_b g b sin|θ|`, with
/// `I_o = m_r (b² + h²) + m_b b²` about the pivot, `R = √(b² + h²)`, `α = atan(b / h)`.
/// The restitution factor is `r_er` when the right corner lands (`θ > 0` closing) and
/// `r_el` when the left one does. It releases when `|θ| > 1.1 θ_i` (Eq. 4.35) or when the
/// body turns back before passing through the impact (`θ̇` against `θ̇_i`, see
/// [`ImpactPhase::releases`]). Within a step
/// the force is a smooth function of `θ` alone, so the tangent is exact.
#[derive(Clone, Debug)]
pub struct ZeroLengthImpactRocking {
    nodes: [NodeIdx; 2],
    p: ImpactRockingParams,
    theta: f64,
    omega: f64,
    force: [f64; 6],
    k: f64,
    active: Option<ImpactPhase>,
    /// Committed `(θ, θ̇, impact)`.
    committed: (f64, f64, Option<ImpactPhase>),
}

impl ZeroLengthImpactRocking {
    /// The element between `nodes[0]` (constrained: the body's base) and `nodes[1]`
    /// (retained: the foundation), `ndm = 2`, using their 3 DOFs; `coords` as for any
    /// element (checked, not used).
    pub fn new(
        nodes: &[NodeIdx],
        coords: &[&[f64]],
        ndm: usize,
        params: ImpactRockingParams,
    ) -> Result<Self, ElementError> {
        if ndm != 2 {
            return Err(invalid(NAME, format!("needs ndm = 2, got {ndm}")));
        }
        let (nodes, _) = two_nodes(NAME, nodes, coords, ndm)?;
        params.validate()?;
        let p = params;
        Ok(Self {
            nodes,
            p,
            theta: 0.0,
            omega: 0.0,
            force: [0.0; 6],
            k: 0.0,
            active: None,
            committed: (0.0, 0.0, None),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ImpactRockingParams {
        &self.p
    }

    /// Whether an impact force is active (in the trial state).
    pub fn is_active(&self) -> bool {
        self.active.is_some()
    }

    /// Whether the body was already approaching the impact at the previous converged step:
    /// its velocity `omega_prev` then had the sign of the present one and exceeded `θ̇_min`.
    /// Eq. 4.34 asks for a structure that approaches the impact faster than `θ̇_min`; on a
    /// flexible body the base rotation rate also carries the body's vibration, which can
    /// exceed `θ̇_min` towards `θ = 0` for a single step during small uplifts (fig5.15: 45
    /// of 52 activations of the flexible wall without this test did not reach `θ = 0`). A
    /// rigid body approaches an impact over many steps, so for it the test changes nothing.
    fn approached(&self, omega_prev: f64) -> bool {
        omega_prev * self.omega > 0.0 && omega_prev.abs() > self.p.thetadot_min
    }

    fn state(&mut self) {
        let (m, k) = match &self.active {
            Some(imp) => imp.moment(self.theta),
            None => (0.0, 0.0),
        };
        self.force = [0.0, 0.0, m, 0.0, 0.0, -m];
        self.k = k;
    }
}

impl Element for ZeroLengthImpactRocking {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        w.put(&(
            self.theta,
            self.omega,
            self.force,
            self.k,
            self.active,
            self.committed,
        ))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        (
            self.theta,
            self.omega,
            self.force,
            self.k,
            self.active,
            self.committed,
        ) = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        3
    }
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError> {
        trial_slice("trial displacements", trial.u, 6)?;
        trial_slice("trial velocities", trial.v, 6)?;
        self.theta = trial.u[2] - trial.u[5];
        self.omega = trial.v[2] - trial.v[5];
        self.state();
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.force
    }
    fn tangent(&self, mut k: MatMut<'_, f64>) {
        k[(2, 2)] += self.k;
        k[(5, 5)] += self.k;
        k[(2, 5)] -= self.k;
        k[(5, 2)] -= self.k;
    }
    fn initial_stiffness(&self, _k: MatMut<'_, f64>) {}
    /// Accepts the step, then checks release (Eq. 4.35, or a turn back) and activation
    /// (Eq. 4.34) on the
    /// converged state; the force of the next trial follows the new status.
    fn commit(&mut self) -> Result<(), ElementError> {
        self.active = match self.active {
            Some(imp) if imp.releases(self.theta, self.omega) => None,
            Some(imp) => Some(imp),
            None => self
                .p
                .activation(self.theta, self.omega)
                .filter(|_| self.approached(self.committed.1)),
        };
        self.committed = (self.theta, self.omega, self.active);
        self.state();
        Ok(())
    }
    fn revert(&mut self) {
        (self.theta, self.omega, self.active) = self.committed;
        self.state();
    }
    fn revert_to_start(&mut self) {
        self.committed = (0.0, 0.0, None);
        self.revert();
    }
    /// `GlobalForce`; `LocalForce` (`[M]`, the moment on `θ`); `Deformation` (`[θ]`);
    /// `Named("impact")`: `[active (0/1), F_i, n, θ_i, E_ini]`.
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        match query {
            Response::GlobalForce => Some(self.force.to_vec()),
            Response::LocalForce => Some(vec![self.force[2]]),
            Response::Deformation => Some(vec![self.theta]),
            Response::Named(name) if name == "impact" => Some(match &self.active {
                Some(imp) => vec![1.0, imp.force(self.theta), imp.n, imp.theta_i, imp.e_ini],
                None => vec![0.0; 5],
            }),
            _ => None,
        }
    }
}
