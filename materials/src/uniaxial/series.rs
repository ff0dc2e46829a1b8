//! Materials in series (OpenSees `Series`, class `SeriesMaterial`).

use crate::validate::{invalid, positive};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Series";

/// OpenSees's bound on a component flexibility and on the series tangent (`1e12`).
const BOUND: f64 = 1.0e12;

/// `1 / k`, with OpenSees's bound `±1e12` where `|k| <= 1e-12`.
fn bounded_inverse(k: f64) -> f64 {
    if k.abs() > 1.0e-12 {
        1.0 / k
    } else if k < 0.0 {
        -BOUND
    } else {
        BOUND
    }
}

/// The state of the local iteration: the series response and each component's strain,
/// stress and flexibility at its last update.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Iterate {
    strain: f64,
    stress: f64,
    tangent: f64,
    /// Whether the components' strains are updated in the first pass (OpenSees `initialFlag`).
    started: bool,
    parts: Vec<[f64; 3]>,
}

/// Materials carrying one stress, OpenSees `uniaxialMaterial Series tag tag1 tag2 ...`: the
/// strain is the sum of the components' strains.
///
/// The compatible state is found as OpenSees's `SeriesMaterial` finds it (the beam-element
/// state determination with `b = [1 ... 1]`): from the last trial, the stress is predicted
/// with the last series tangent, each component's strain is corrected by its flexibility times
/// its stress unbalance, and the series stress by the series tangent `1 / Σ f_i` times the
/// strain residual; at most `max_iter` passes (OpenSees: 1), stopping once
/// `|Δσ Δε| < tol` (OpenSees: 1e-10). With one pass the components lag one trial behind, as in
/// OpenSees. Unlike OpenSees, `revert` restores the iteration state of the last commit, so a
/// trial after a revert gives what it gives right after that commit, and `revert_to_start`
/// returns the components to their virgin state.
#[derive(Clone, Debug)]
pub struct Series {
    materials: Vec<Box<dyn UniaxialMaterial>>,
    max_iter: usize,
    tol: f64,
    trial: Iterate,
    committed: Iterate,
}

impl Series {
    /// OpenSees's `Series` (one pass, tolerance 1e-10) of at least one material.
    pub fn new(materials: Vec<Box<dyn UniaxialMaterial>>) -> Result<Self, MaterialError> {
        Self::with_iterations(materials, 1, 1.0e-10)
    }

    /// With `max_iter >= 1` passes and the tolerance `tol > 0` on `|Δσ Δε|`.
    pub fn with_iterations(
        materials: Vec<Box<dyn UniaxialMaterial>>,
        max_iter: usize,
        tol: f64,
    ) -> Result<Self, MaterialError> {
        if materials.is_empty() {
            return Err(invalid(
                NAME,
                "materials",
                0.0,
                "at least one material is needed",
            ));
        }
        if max_iter == 0 {
            return Err(invalid(NAME, "maxIter", 0.0, "must be >= 1"));
        }
        let tol = positive(NAME, "tol", tol)?;
        let virgin = Self::virgin(&materials);
        Ok(Self {
            materials,
            max_iter,
            tol,
            trial: virgin.clone(),
            committed: virgin,
        })
    }

    /// The constructed state: zero component strains, stresses and flexibilities.
    fn virgin(materials: &[Box<dyn UniaxialMaterial>]) -> Iterate {
        Iterate {
            strain: 0.0,
            stress: 0.0,
            tangent: series_initial_tangent(materials),
            started: false,
            parts: vec![[0.0; 3]; materials.len()],
        }
    }

    /// The component materials.
    pub fn materials(&self) -> &[Box<dyn UniaxialMaterial>] {
        &self.materials
    }
}

/// `k = k1 k2 / (k1 + k2)` folded over the components (0 if a sum vanishes), as OpenSees.
fn series_initial_tangent(materials: &[Box<dyn UniaxialMaterial>]) -> f64 {
    let mut kf = materials[0].initial_tangent();
    for m in &materials[1..] {
        let k = m.initial_tangent();
        if kf + k == 0.0 {
            return 0.0;
        }
        kf = kf * k / (kf + k);
    }
    kf
}

impl UniaxialMaterial for Series {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for m in &self.materials {
            m.save_state(w)?;
        }
        w.put(&self.trial)?;
        w.put(&self.committed)?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for m in &mut self.materials {
            m.restore_state(r)?;
        }
        self.trial = r.get()?;
        self.committed = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let t = &mut self.trial;
        let mut dv = strain - t.strain;
        if dv.abs() < f64::EPSILON {
            return Ok(());
        }
        t.strain = strain;
        let mut dq = t.tangent * dv;
        t.stress += dq;
        for _ in 0..self.max_iter {
            let (mut f, mut vr) = (0.0, 0.0);
            for (m, p) in self.materials.iter_mut().zip(t.parts.iter_mut()) {
                // p = [strain, stress, flexibility] of the component.
                if t.started {
                    p[0] += p[2] * (t.stress - p[1]);
                }
                m.set_trial(p[0], 0.0)?;
                p[1] = m.stress();
                p[2] = bounded_inverse(m.tangent());
                f += p[2];
                vr += p[0] + p[2] * (t.stress - p[1]);
            }
            t.tangent = bounded_inverse(f);
            dv = t.strain - vr;
            dq = t.tangent * dv;
            if (dq * dv).abs() < self.tol {
                break;
            }
        }
        t.stress += dq;
        t.started = true;
        Ok(())
    }

    fn strain(&self) -> f64 {
        self.trial.strain
    }
    fn stress(&self) -> f64 {
        self.trial.stress
    }
    fn tangent(&self) -> f64 {
        self.trial.tangent
    }
    fn initial_tangent(&self) -> f64 {
        series_initial_tangent(&self.materials)
    }
    fn commit(&mut self) {
        for m in &mut self.materials {
            m.commit();
        }
        self.committed = self.trial.clone();
    }
    fn revert(&mut self) {
        for m in &mut self.materials {
            m.revert();
        }
        self.trial = self.committed.clone();
    }
    fn revert_to_start(&mut self) {
        for m in &mut self.materials {
            m.revert_to_start();
        }
        self.committed = Self::virgin(&self.materials);
        self.trial = self.committed.clone();
    }
}
