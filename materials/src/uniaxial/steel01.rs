//! Bilinear kinematic-hardening steel with optional isotropic hardening (OpenSees `Steel01`).

use crate::validate::{non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Steel01";

/// Loading direction of the last strain increment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Loading {
    None,
    Up,
    Down,
}

/// History and response of one state (trial or committed).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    min_strain: f64,
    max_strain: f64,
    shift_p: f64,
    shift_n: f64,
    loading: Loading,
    strain: f64,
    stress: f64,
    tangent: f64,
}

impl State {
    fn virgin(e0: f64) -> Self {
        Self {
            min_strain: 0.0,
            max_strain: 0.0,
            shift_p: 1.0,
            shift_n: 1.0,
            loading: Loading::None,
            strain: 0.0,
            stress: 0.0,
            tangent: e0,
        }
    }
}

/// Bilinear steel with kinematic hardening ratio `b` and the optional isotropic hardening
/// `a1..a4` of OpenSees `uniaxialMaterial Steel01 Fy E0 b <a1 a2 a3 a4>` (defaults
/// `a1 = 0, a2 = 55, a3 = 0, a4 = 55`, i.e. none). The stress is bounded by the hardening
/// lines `b E0 eps ± (1 - b) Fy shift`, where the shifts grow with the plastic excursion
/// `(eps_max - eps_min) / (2 a epsy)` raised to 0.8 at each load reversal.
#[derive(Clone, Debug, PartialEq)]
pub struct Steel01 {
    fy: f64,
    e0: f64,
    b: f64,
    a: [f64; 4],
    trial: State,
    committed: State,
}

impl Steel01 {
    /// `Steel01 Fy E0 b` without isotropic hardening.
    pub fn new(fy: f64, e0: f64, b: f64) -> Result<Self, MaterialError> {
        Self::with_isotropic(fy, e0, b, [0.0, 55.0, 0.0, 55.0])
    }

    /// `Steel01 Fy E0 b a1 a2 a3 a4` (`a1, a3 >= 0`; `a2, a4 > 0`).
    pub fn with_isotropic(fy: f64, e0: f64, b: f64, a: [f64; 4]) -> Result<Self, MaterialError> {
        let fy = positive(NAME, "Fy", fy)?;
        let e0 = positive(NAME, "E0", e0)?;
        let b = require(NAME, "b", b, (0.0..1.0).contains(&b), "must lie in [0, 1)")?;
        non_negative(NAME, "a1", a[0])?;
        positive(NAME, "a2", a[1])?;
        non_negative(NAME, "a3", a[2])?;
        positive(NAME, "a4", a[3])?;
        let virgin = State::virgin(e0);
        Ok(Self {
            fy,
            e0,
            b,
            a,
            trial: virgin,
            committed: virgin,
        })
    }

    /// Trial state for a strain increment `d` from the committed state (OpenSees's algorithm).
    fn determine(&self, strain: f64, d: f64) -> State {
        let c = self.committed;
        let mut t = c;
        t.strain = strain;
        let fy_1mb = self.fy * (1.0 - self.b);
        let esh = self.b * self.e0;
        let epsy = self.fy / self.e0;
        let c1 = esh * strain;
        let elastic = c.stress + self.e0 * d;
        t.stress = elastic
            .min(c1 + t.shift_p * fy_1mb)
            .max(c1 - t.shift_n * fy_1mb);
        t.tangent = if (t.stress - elastic).abs() < f64::EPSILON {
            self.e0
        } else {
            esh
        };
        if t.loading == Loading::None {
            t.loading = if d > 0.0 { Loading::Up } else { Loading::Down };
        }
        if t.loading == Loading::Up && d < 0.0 {
            t.loading = Loading::Down;
            t.max_strain = t.max_strain.max(c.strain);
            let x = (t.max_strain - t.min_strain) / (2.0 * self.a[1] * epsy);
            t.shift_n = 1.0 + self.a[0] * x.powf(0.8);
        }
        if t.loading == Loading::Down && d > 0.0 {
            t.loading = Loading::Up;
            t.min_strain = t.min_strain.min(c.strain);
            let x = (t.max_strain - t.min_strain) / (2.0 * self.a[3] * epsy);
            t.shift_p = 1.0 + self.a[2] * x.powf(0.8);
        }
        t
    }
}

impl UniaxialMaterial for Steel01 {
    seisfe_kernel::serde_state!(trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let d = strain - self.committed.strain;
        self.trial = if d.abs() > f64::EPSILON {
            self.determine(strain, d)
        } else {
            self.committed
        };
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
        self.e0
    }
    fn commit(&mut self) {
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = State::virgin(self.e0);
        self.trial = self.committed;
    }
}
