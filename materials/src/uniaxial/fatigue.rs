//! Low-cycle fatigue failure of a wrapped material (OpenSees `Fatigue`, class
//! `FatigueMaterial`, Uriz 2005).

use crate::validate::{finite, invalid, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Fatigue";

/// OpenSees's stress and tangent factor of a failed material.
const FAILED: f64 = 1.0e-8;

/// Ranges below this are not counted (OpenSees's filter against round-off cycles).
const MIN_RANGE: f64 = 1.0e-10;

/// The rainflow counter and damage, changed only on commit (OpenSees's `A B C D X Y PCC ...`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Counter {
    /// Damage of the counted cycles (`DI`).
    damage: f64,
    /// Damage if the current strain were the last peak (`DL`).
    pseudo: f64,
    /// Peaks and valleys of the open ranges (`A, B, C, D`; 0 = not set, as in OpenSees).
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    /// The range under consideration and the previous adjacent one (`X`, `Y`).
    x: f64,
    y: f64,
    /// Consecutive ranges smaller than the previous one (`PCC`).
    pending: u8,
    /// Whether the second peak has been marked (`R1F`).
    second_peak: bool,
    /// Whether any strain has been committed (`SF`).
    started: bool,
    /// Last committed strain increment and strain (`PS`, `EP`).
    slope: f64,
    previous: f64,
}

/// A material that fails (stress and tangent times `1e-8`) once its Miner damage reaches
/// `Dmax` or a committed strain leaves `[min, max]`, OpenSees
/// `uniaxialMaterial Fatigue tag otherTag <-E0 E0> <-m m> <-min min> <-max max>` (defaults
/// `E0 = 0.191, m = -0.458`, Ballio and Castiglioni's values for steel braces; `Dmax = 1`).
///
/// Strain amplitudes are counted on commit with OpenSees's modified rainflow rule (Uriz 2005,
/// Sec. 3.3): a range `ε_r` counted as a full cycle adds `1 / N_f`, a half cycle `0.5 / N_f`,
/// with the Coffin-Manson life `ε_r = E0 N_f^m`, i.e. `N_f = (ε_r / E0)^(1/m)`. Between peaks the
/// damage is also evaluated as if the current strain were a peak; the material fails there
/// when that exceeds `Dmax` under positive stress ("pseudo peak"). The failure is permanent: the
/// wrapped material is no longer committed. As OpenSees's `FatigueMaterial`, except that
/// `revert` also restores the trial state of a failed material (OpenSees leaves it).
#[derive(Clone, Debug)]
pub struct Fatigue {
    material: Box<dyn UniaxialMaterial>,
    d_max: f64,
    e0: f64,
    m: f64,
    min: f64,
    max: f64,
    /// Trial strain and strain rate, and those of the last commit.
    strain: (f64, f64),
    committed: (f64, f64),
    counter: Counter,
    failed: bool,
}

impl Fatigue {
    /// OpenSees's defaults: `Dmax = 1, E0 = 0.191, m = -0.458`, no strain limits.
    pub fn new(material: Box<dyn UniaxialMaterial>) -> Result<Self, MaterialError> {
        Self::with_parameters(material, 1.0, 0.191, -0.458, -1.0e16, 1.0e16)
    }

    /// All parameters: `0 <= d_max <= 1`, `e0 > 0`, `m < 0`, `min < max`.
    pub fn with_parameters(
        material: Box<dyn UniaxialMaterial>,
        d_max: f64,
        e0: f64,
        m: f64,
        min: f64,
        max: f64,
    ) -> Result<Self, MaterialError> {
        let d_max = require(
            NAME,
            "Dmax",
            d_max,
            (0.0..=1.0).contains(&d_max),
            "must lie in [0, 1]",
        )?;
        let e0 = require(NAME, "E0", e0, e0 > 0.0, "must be > 0")?;
        let m = require(NAME, "m", m, m < 0.0, "must be < 0")?;
        let min = finite(NAME, "-min", min)?;
        let max = finite(NAME, "-max", max)?;
        if min >= max {
            return Err(invalid(NAME, "-max", max, "must exceed -min"));
        }
        Ok(Self {
            material,
            d_max,
            e0,
            m,
            min,
            max,
            strain: (0.0, 0.0),
            committed: (0.0, 0.0),
            counter: Counter::default(),
            failed: false,
        })
    }

    /// Damage of the counted cycles (OpenSees's `damage` response).
    pub fn damage(&self) -> f64 {
        self.counter.damage
    }

    /// Whether the material has failed.
    pub fn failed(&self) -> bool {
        self.failed
    }

    /// Damage of `cycles` (0.5 or 1) cycles of strain range `range`: `cycles / N_f`.
    fn miner(&self, cycles: f64, range: f64) -> f64 {
        cycles / (range / self.e0).powf(1.0 / self.m).abs()
    }

    /// `cycles / N_f` of `range`, or 0 for a range below the filter.
    fn filtered(&self, cycles: f64, range: f64) -> f64 {
        if range.abs() < MIN_RANGE {
            0.0
        } else {
            self.miner(cycles, range)
        }
    }

    /// The rainflow bookkeeping of a committed strain (OpenSees's `commitState`); returns
    /// whether the material fails.
    fn count(&mut self, strain: f64) -> bool {
        if strain >= self.max || strain <= self.min {
            self.counter.damage = self.d_max;
            self.counter.pseudo = self.d_max;
            return true;
        }
        let mut c = self.counter;
        if !c.started {
            c.a = strain;
            c.started = true;
            c.previous = strain;
            c.pending = 0;
            c.b = 0.0;
            c.c = 0.0;
            c.d = 0.0;
        }
        let slope = if c.previous == strain {
            c.slope
        } else {
            strain - c.previous
        };
        let mut failed = false;
        if sign(c.slope) != sign(slope) && sign(c.slope) != 0 {
            // A peak or valley at the previous strain.
            if !c.second_peak {
                c.b = c.previous;
                c.y = (c.b - c.a).abs();
                c.second_peak = true;
            } else {
                if c.pending == 1 {
                    c.d = c.previous;
                    c.x = (c.d - c.c).abs();
                } else {
                    c.c = c.previous;
                    c.x = (c.c - c.b).abs();
                }
                if c.x < c.y {
                    c.pending += 1;
                    if c.pending == 1 {
                        c.y = (c.c - c.b).abs();
                    } else if c.pending == 2 {
                        c.damage += self.miner(1.0, c.x);
                        c.d = 0.0;
                        c.c = 0.0;
                        c.y = (c.b - c.a).abs();
                        c.pending = 0;
                    }
                } else if c.pending == 1 {
                    c.damage += self.miner(1.0, c.y);
                    c.b = c.d;
                    c.c = 0.0;
                    c.d = 0.0;
                    c.y = (c.b - c.a).abs();
                    c.pending = 0;
                } else {
                    c.damage += self.miner(0.5, c.y);
                    c.a = c.b;
                    c.b = c.c;
                    c.c = 0.0;
                    c.d = 0.0;
                    c.y = c.x;
                    c.pending = 0;
                }
            }
            failed = c.damage >= self.d_max;
            c.pseudo = c.damage;
        }
        if !failed {
            // Damage as if the current strain were the last peak.
            let (b, cc, d) = (c.b != 0.0, c.c != 0.0, c.d != 0.0);
            if !b && !cc && !d {
                c.x = (strain - c.a).abs();
                c.pseudo = c.damage + self.filtered(0.5, c.x);
            } else if b && !cc && !d {
                c.x = (strain - c.b).abs();
                c.pseudo = c.damage + self.filtered(0.5, c.x) + self.filtered(0.5, c.y);
            } else if b && cc && !d {
                if (c.a - strain).abs() > (c.a - c.b).abs() {
                    c.x = (strain - c.a).abs();
                    c.pseudo = c.damage + self.filtered(1.0, c.y) + self.filtered(0.5, c.x);
                } else {
                    c.pseudo = c.damage
                        + self.filtered(1.0, (c.c - strain).abs())
                        + self.filtered(0.5, (c.a - c.b).abs());
                }
            }
            if c.pseudo > self.d_max && self.material.stress() > 0.0 {
                c.damage = c.pseudo;
                failed = true;
            }
        }
        c.slope = slope;
        c.previous = strain;
        self.counter = c;
        failed
    }
}

/// -1, 0 or 1 (OpenSees's `sign`).
fn sign(a: f64) -> i8 {
    if a < 0.0 {
        -1
    } else if a == 0.0 {
        0
    } else {
        1
    }
}

impl UniaxialMaterial for Fatigue {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.save_state(w)?;
        w.put(&(self.strain, self.committed, self.counter, self.failed))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.restore_state(r)?;
        (self.strain, self.committed, self.counter, self.failed) = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = (strain, strain_rate);
        self.material.set_trial(strain, strain_rate)
    }
    fn strain(&self) -> f64 {
        self.material.strain()
    }
    fn stress(&self) -> f64 {
        let s = self.material.stress();
        if self.failed {
            s * FAILED
        } else {
            s
        }
    }
    fn tangent(&self) -> f64 {
        if self.failed {
            FAILED * self.material.initial_tangent()
        } else {
            self.material.tangent()
        }
    }
    fn rate_tangent(&self) -> f64 {
        if self.failed {
            0.0
        } else {
            self.material.rate_tangent()
        }
    }
    fn initial_tangent(&self) -> f64 {
        self.material.initial_tangent()
    }
    fn commit(&mut self) {
        self.committed = self.strain;
        if self.failed {
            return;
        }
        self.failed = self.count(self.strain.0);
        if !self.failed {
            self.material.commit();
        }
    }
    fn revert(&mut self) {
        self.material.revert();
        self.strain = self.committed;
        if self.failed {
            // A failed material is no longer committed (OpenSees): its committed response is
            // the wrapped one at the last committed strain, from the state before the failure.
            // The same call succeeded then, from the same state, so it succeeds again.
            let (strain, rate) = self.committed;
            let again = self.material.set_trial(strain, rate);
            debug_assert!(again.is_ok());
        }
    }
    fn revert_to_start(&mut self) {
        self.failed = false;
        self.strain = (0.0, 0.0);
        self.committed = (0.0, 0.0);
        self.counter = Counter::default();
        self.material.revert_to_start();
    }
}
