//! The alpha-OS coordinator of substructured integration (UI-SIMCOR, Eq. 2.2-2.11).

use super::{Substructure, SubstructureError};
use crate::integrator::{carry_unbalance, corrector, predictor, right_hand_side, AlphaOs};
use crate::linear::DenseLu;
use seisfe_kernel::{LinearSolver, SparsityPattern};

mod iteration;
pub use iteration::AccelIteration;

/// Sends the trial state `d, v` at time `t` to `s` and returns its restoring force, every
/// component checked finite ([`SubstructureError::NonFinite`] names the first that is not).
fn trial_force<'a>(
    s: &'a mut dyn Substructure,
    d: &[f64],
    v: &[f64],
    dt: f64,
    t: f64,
) -> Result<&'a [f64], SubstructureError> {
    s.set_trial(d, v, dt, t)?;
    let r = s.restoring_force();
    if let Some((k, &value)) = r.iter().enumerate().find(|(_, rk)| !rk.is_finite()) {
        return Err(SubstructureError::NonFinite {
            name: s.name().to_string(),
            dof: k,
            value,
            time: t,
        });
    }
    Ok(r)
}

/// A substructure and the effective DOF of each of its interface DOFs.
pub struct Interface {
    /// The substructure.
    pub substructure: Box<dyn Substructure>,
    /// `dofs[k]`: the effective (global) DOF of interface DOF `k`.
    pub dofs: Vec<usize>,
}

/// Integrates `M a + C v + sum_s r_s(d, v) = f(t)` over the effective DOFs with the alpha-OS
/// scheme exactly as UI-SIMCOR (Eq. 2.2-2.8, with the device forces of Eq. 2.9-2.11 as more
/// substructures): each step, the predictor `d~, v~` (Eq. 2.3) is sent to every substructure,
/// the restoring forces are summed into `r~`, and with the summed initial stiffness `K_I`
/// one linear solve `M^ a_{n+1} = f^` (Eq. 2.6-2.8, `M^ = M + gamma dt (1+alpha) C +
/// beta dt^2 (1+alpha) K_I`) gives the acceleration; the corrector is Eq. 2.4. Every
/// substructure commits its predictor state. The formulas are those of the single-domain
/// [`AlphaOs`] (the alpha-weighted terms carried by `e_n = f_n - C v_n - r_n`).
pub struct AlphaOsCoordinator {
    scheme: AlphaOs,
    n: usize,
    mass: Vec<f64>,
    damping: Vec<f64>,
    k_init: Vec<f64>,
    parts: Vec<Interface>,
    /// Initial stiffness of each part (interface order, column-major).
    part_k: Vec<Vec<f64>>,
    /// The iteration on `a_{n+1}` and which parts it re-evaluates.
    iteration: AccelIteration,
    iterated: Vec<bool>,
    last_iterations: usize,
    /// `M^` (column-major) of the factored `dt`.
    m_hat: Vec<f64>,
    solver: DenseLu,
    /// Factorisation of the Newton Jacobian (Eq. 2.22).
    jacobian: DenseLu,
    factored_dt: Option<f64>,
    pattern: SparsityPattern,
    d: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    e: Vec<f64>,
    time: f64,
    work: Work,
}

#[derive(Default)]
struct Work {
    d: Vec<f64>,
    v: Vec<f64>,
    r: Vec<f64>,
    ma: Vec<f64>,
    sd: Vec<f64>,
    sv: Vec<f64>,
    values: Vec<f64>,
}

fn mat_vec(n: usize, m: &[f64], x: &[f64], y: &mut [f64]) {
    y.iter_mut().for_each(|v| *v = 0.0);
    for j in 0..n {
        for i in 0..n {
            y[i] += m[i + n * j] * x[j];
        }
    }
}

impl AlphaOsCoordinator {
    /// `n` effective DOFs with mass `mass` and damping `damping` (`n x n`, column-major),
    /// alpha in [-1/3, 0], the substructures with their DOF maps. Starts at rest at time 0.
    pub fn new(
        alpha: f64,
        n: usize,
        mass: Vec<f64>,
        damping: Vec<f64>,
        parts: Vec<Interface>,
    ) -> Result<Self, SubstructureError> {
        let invalid = |reason: String| SubstructureError::Invalid {
            object: "alpha-OS coordinator".into(),
            reason,
        };
        let scheme = AlphaOs::new(alpha).map_err(|e| invalid(e.to_string()))?;
        if mass.len() != n * n || damping.len() != n * n {
            return Err(invalid(format!(
                "mass ({}) and damping ({}) must have {n} x {n} entries",
                mass.len(),
                damping.len()
            )));
        }
        if let Some(x) = mass.iter().chain(&damping).find(|x| !x.is_finite()) {
            return Err(invalid(format!("non-finite mass or damping entry {x}")));
        }
        let mut k_init = vec![0.0; n * n];
        let mut part_k = Vec::with_capacity(parts.len());
        for p in &parts {
            let s = &p.substructure;
            let m = s.num_dof();
            if p.dofs.len() != m || p.dofs.iter().any(|&g| g >= n) {
                return Err(invalid(format!(
                    "substructure `{}` has {m} interface DOFs, map {:?} ({n} effective DOFs)",
                    s.name(),
                    p.dofs
                )));
            }
            let ks = s.initial_stiffness();
            if let Some(x) = ks.iter().find(|x| !x.is_finite()) {
                return Err(invalid(format!(
                    "substructure `{}`: non-finite initial stiffness {x}",
                    s.name()
                )));
            }
            for (b, &gb) in p.dofs.iter().enumerate() {
                for (a, &ga) in p.dofs.iter().enumerate() {
                    k_init[ga + n * gb] += ks[a + m * b];
                }
            }
            part_k.push(ks);
        }
        let pattern =
            SparsityPattern::from_entries(n, (0..n).flat_map(|j| (0..n).map(move |i| (i, j))));
        let mut solver = DenseLu::new();
        solver
            .analyze(&pattern)
            .map_err(|e| SubstructureError::Singular(e.to_string()))?;
        let mut jacobian = DenseLu::new();
        jacobian
            .analyze(&pattern)
            .map_err(|e| SubstructureError::Singular(e.to_string()))?;
        let z = vec![0.0; n];
        let work = Work {
            d: z.clone(),
            v: z.clone(),
            r: z.clone(),
            ma: z.clone(),
            values: vec![0.0; n * n],
            ..Default::default()
        };
        Ok(Self {
            scheme,
            n,
            mass,
            damping,
            k_init,
            iterated: vec![false; parts.len()],
            parts,
            part_k,
            iteration: AccelIteration::Explicit,
            last_iterations: 0,
            m_hat: vec![0.0; n * n],
            solver,
            jacobian,
            factored_dt: None,
            pattern,
            d: z.clone(),
            v: z.clone(),
            a: z.clone(),
            e: z,
            time: 0.0,
            work,
        })
    }

    /// The summed initial stiffness `K_I` (column-major).
    pub fn initial_stiffness(&self) -> &[f64] {
        &self.k_init
    }
    /// Displacements at the end of the last step.
    pub fn displacement(&self) -> &[f64] {
        &self.d
    }
    /// Velocities.
    pub fn velocity(&self) -> &[f64] {
        &self.v
    }
    /// Accelerations (relative).
    pub fn acceleration(&self) -> &[f64] {
        &self.a
    }
    /// Time.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The substructures.
    pub fn parts(&self) -> &[Interface] {
        &self.parts
    }

    /// Solves each step's acceleration by `iteration` (Eq. 2.19-2.24 or Eq. 3.3-3.5), the
    /// parts `iterated` (indices into the parts given to [`Self::new`], e.g. the nonlinear
    /// viscous dampers) evaluated at the corrected `d_{n+1}, v_{n+1}` of every iterate; the
    /// other parts keep the predictor force plus `K_I (d - d~)` (Eq. 2.5, 2.11). With
    /// [`AccelIteration::Explicit`] (the default) every part is taken at the predictor.
    /// Newton needs every iterated part to give its tangent ([`Substructure::tangent`]).
    ///
    /// [`Substructure::tangent`]: super::Substructure::tangent
    pub fn set_iteration(
        &mut self,
        iteration: AccelIteration,
        iterated: &[usize],
    ) -> Result<(), SubstructureError> {
        iteration.validate()?;
        let mut flags = vec![false; self.parts.len()];
        for &i in iterated {
            let p = self
                .parts
                .get(i)
                .ok_or_else(|| SubstructureError::Invalid {
                    object: "alpha-OS coordinator".into(),
                    reason: format!(
                        "iterated part {i} does not exist ({} parts)",
                        self.parts.len()
                    ),
                })?;
            let m = p.substructure.num_dof();
            let (mut k, mut c) = (vec![0.0; m * m], vec![0.0; m * m]);
            if matches!(iteration, AccelIteration::Newton { .. })
                && !p.substructure.tangent(&mut k, &mut c)
            {
                return Err(SubstructureError::Invalid {
                    object: "alpha-OS coordinator".into(),
                    reason: format!(
                        "Newton iteration needs the tangent of substructure `{}`, which gives none (use Broyden)",
                        p.substructure.name()
                    ),
                });
            }
            flags[i] = true;
        }
        self.iteration = iteration;
        self.iterated = flags;
        Ok(())
    }

    /// Iterations of the last step (linear solves for the acceleration; 1 when explicit).
    pub fn last_iterations(&self) -> usize {
        self.last_iterations
    }

    /// Starts from rest with the relative acceleration `a0` (effective DOF order) instead of
    /// zero: the consistent start under a force `f(0) != 0` (a record whose first sample is
    /// not zero: `M a0 = f(0)` at rest). Sets `e_0 = M a0` (Eq. 2.6's carried unbalance, as
    /// the kernel's [`AlphaOs`] takes it from the domain's initial acceleration); without it
    /// the first step misses `alpha f(0)`. Only before the first step.
    pub fn set_initial_acceleration(&mut self, a0: &[f64]) -> Result<(), SubstructureError> {
        if self.time != 0.0 || a0.len() != self.n || a0.iter().any(|x| !x.is_finite()) {
            return Err(SubstructureError::Invalid {
                object: "alpha-OS coordinator".into(),
                reason: format!(
                    "initial acceleration ({} finite values for {} DOFs) is set before the first step only",
                    a0.len(),
                    self.n
                ),
            });
        }
        self.a.copy_from_slice(a0);
        mat_vec(self.n, &self.mass, a0, &mut self.e);
        Ok(())
    }

    fn factor(&mut self, dt: f64) -> Result<(), SubstructureError> {
        if self.factored_dt == Some(dt) {
            return Ok(());
        }
        let (alpha, beta, gamma) = self.scheme.parameters();
        let (cc, ck) = (gamma * dt * (1.0 + alpha), beta * dt * dt * (1.0 + alpha));
        let n = self.n;
        for j in 0..n {
            for i in 0..n {
                let x = i + n * j;
                let s = self.pattern.slot(i, j).expect("full pattern");
                self.m_hat[x] = self.mass[x] + cc * self.damping[x] + ck * self.k_init[x];
                self.work.values[s] = self.m_hat[x];
            }
        }
        self.solver
            .factor(&self.work.values)
            .map_err(|e| SubstructureError::Singular(e.to_string()))?;
        self.factored_dt = Some(dt);
        Ok(())
    }

    /// One step of size `dt > 0` to `time + dt` under the external force `f` at the end of
    /// the step (effective DOF order, e.g. `-M iota a_g(t_{n+1})`).
    pub fn step(&mut self, dt: f64, f: &[f64]) -> Result<(), SubstructureError> {
        let n = self.n;
        if !(dt > 0.0 && dt.is_finite()) || f.len() != n {
            return Err(SubstructureError::Invalid {
                object: "alpha-OS coordinator".into(),
                reason: format!("step dt = {dt} with {} forces for {n} DOFs", f.len()),
            });
        }
        self.factor(dt)?;
        let (alpha, beta, gamma) = self.scheme.parameters();
        let t = self.time + dt;
        let w = &mut self.work;
        predictor(
            (beta, gamma),
            dt,
            (&self.d, &self.v, &self.a),
            &mut w.d,
            &mut w.v,
        );
        // unbalance without inertia at the predictor: f - C v~ - sum r~
        mat_vec(n, &self.damping, &w.v, &mut w.r);
        for i in 0..n {
            w.r[i] = f[i] - w.r[i];
        }
        let iterating = self.iteration != AccelIteration::Explicit;
        for (p, _) in self
            .parts
            .iter_mut()
            .zip(&self.iterated)
            .filter(|(_, &it)| !(iterating && it))
        {
            let s = p.substructure.as_mut();
            w.sd.clear();
            w.sv.clear();
            w.sd.extend(p.dofs.iter().map(|&g| w.d[g]));
            w.sv.extend(p.dofs.iter().map(|&g| w.v[g]));
            for (&g, &rk) in p.dofs.iter().zip(trial_force(s, &w.sd, &w.sv, dt, t)?) {
                w.r[g] -= rk;
            }
        }
        // the first step: e_0 = M a_0 (zero, or set by `set_initial_acceleration`)
        right_hand_side(alpha, &self.e, &mut w.r);
        if iterating {
            // w.r = b; the iterated parts enter F(a) (Eq. 2.19), solved for a_{n+1}
            self.last_iterations = self.iterate(dt, t)?;
        } else {
            self.solver
                .solve(&mut w.r)
                .map_err(|e| SubstructureError::Singular(e.to_string()))?;
            self.last_iterations = 1;
        }
        let w = &mut self.work;
        self.d.copy_from_slice(&w.d);
        self.v.copy_from_slice(&w.v);
        self.a.iter_mut().for_each(|a| *a = 0.0);
        corrector(
            (beta, gamma),
            dt,
            &w.r,
            (&mut self.d, &mut self.v, &mut self.a),
        );
        mat_vec(n, &self.mass, &self.a, &mut w.ma);
        carry_unbalance(alpha, &w.ma, &mut self.e);
        for p in &mut self.parts {
            p.substructure.commit()?;
        }
        self.time = t;
        Ok(())
    }
}
