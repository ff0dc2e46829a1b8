//! The bridge's dimensions, devices and records: the input kinematics at the supports.

use super::*;

/// The records: name, transverse (fault-normal) and longitudinal (fault-parallel) files.
/// Cape Mendocino's second horizontal component is not in `shared/ground_motions`.
pub const RECORDS: [(&str, &str, Option<&str>); 4] = [
    (
        "Newhall",
        "RSN1044_NORTHR_NWH360.AT2",
        Some("RSN1044_NORTHR_NWH090.AT2"),
    ),
    (
        "Rinaldi",
        "RSN1063_NORTHR_RRS228.AT2",
        Some("RSN1063_NORTHR_RRS318.AT2"),
    ),
    (
        "Sylmar",
        "RSN1086_NORTHR_SYL360.AT2",
        Some("RSN1086_NORTHR_SYL090.AT2"),
    ),
    ("Cape Mendocino", "CPM000.AT2", None),
];

/// Span length (m), two equal spans.
pub const SPAN: f64 = 59.5;

/// Deck: Young's modulus (kPa), area (m^2), in-plan second moment (m^4), mass (t/m).
pub const DECK: (f64, f64, f64, f64) = (2.8e7, 6.0, 70.0, 14.0);

/// Pier-cap and pile-cap masses (t).
pub const PIER_MASS: (f64, f64) = (250.0, 400.0);

/// Column pair per direction: lateral stiffness (kN/m), yield drift (m), hardening ratio.
pub const COLUMN: (f64, f64, f64) = (4.0e5, 0.025, 0.05);

/// Pile-group SSI per direction: stiffness (kN/m), dashpot (kN s/m).
pub const SSI: (f64, f64) = (1.2e6, 2.0e4);

/// Bearing stiffness per bearing (kN/m) and yield displacement (m), Section 3.3.2.
pub const BEARING: (f64, f64) = (5000.0, 0.06);

/// Bearings (and dampers, actuators per direction) at west end, pier top, east end.
pub const COUNT: [usize; 3] = [4, 2, 4];

/// Fluid damper `C_d` (kN (s/m)^0.35) and exponent, Section 3.2.3.
pub const DAMPER: (f64, f64) = (1090.0, 0.35);

/// Embankment first-mode frequency (Hz) and damping ratio.
pub const EMBANKMENT_FREQ: f64 = 6.4;

/// Embankment damping ratio.
pub const EMBANKMENT_DAMPING: f64 = 0.10;

/// Deck width (m): the in-plan rotational inertia of a lumped deck mass `m` is `m b^2 / 12`
/// (the explicit alpha-OS needs mass on every free DOF).
pub const DECK_WIDTH: f64 = 12.0;

/// Number of effective (mass) DOFs: deck x, y, rotation at 3 nodes, pier cap and pile cap x, y.
pub(super) const N_EFF: usize = 13;

/// Location names.
pub const LOCATIONS: [&str; 3] = ["West end", "Pier top", "East end"];

/// Direction names (0: x, 1: y).
pub const DIRECTIONS: [&str; 2] = ["Longitudinal", "Transverse"];

pub(super) const DECK_NODES: [u32; 3] = [11, 12, 13];

/// Support-side node of each bearing: west ground, pier cap, east ground.
pub(super) const BELOW: [u32; 3] = [1, 5, 2];

/// The bridge's dimensions, masses, supports, devices and embankment, with the defaults of
/// the constants above (Section 3.3.2 and the substitute's choices). The bearing stiffness
/// is each [`Case`]'s. Units kN, m, s, t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Span length (m), two equal spans.
    pub span: f64,
    /// Deck: Young's modulus (kPa), area (m^2), in-plan second moment (m^4), mass (t/m).
    pub deck: (f64, f64, f64, f64),
    /// Deck width (m): the in-plan rotational inertia of a lumped deck mass `m` is
    /// `m b^2 / 12`.
    pub deck_width: f64,
    /// Pier-cap and pile-cap masses (t).
    pub pier_mass: (f64, f64),
    /// Column pair per direction: lateral stiffness (kN/m), yield drift (m), hardening ratio.
    pub column: (f64, f64, f64),
    /// Pile-group SSI per direction: stiffness (kN/m), dashpot (kN s/m).
    pub ssi: (f64, f64),
    /// Yield displacement of the elastic-perfectly-plastic bearings (m).
    pub bearing_dy: f64,
    /// Bearings (and dampers, actuators per direction) at west end, pier top, east end.
    pub count: [usize; 3],
    /// Fluid damper `C_d` (kN (s/m)^alpha) and exponent `alpha`, one per bearing and
    /// direction.
    pub damper: (f64, f64),
    /// Embankment first-mode frequency (Hz) and damping ratio.
    pub embankment: (f64, f64),
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            span: SPAN,
            deck: DECK,
            deck_width: DECK_WIDTH,
            pier_mass: PIER_MASS,
            column: COLUMN,
            ssi: SSI,
            bearing_dy: BEARING.1,
            count: COUNT,
            damper: DAMPER,
            embankment: (EMBANKMENT_FREQ, EMBANKMENT_DAMPING),
        }
    }
}

impl Geometry {
    /// Total number of bearings.
    pub fn bearings(&self) -> usize {
        self.count.iter().sum()
    }

    /// Deck mass (t).
    pub fn deck_mass(&self) -> f64 {
        self.deck.3 * 2.0 * self.span
    }

    /// Reads record `index` of [`RECORDS`], truncated to `duration` s when given, with the
    /// abutments' motion amplified by this embankment.
    pub fn input(&self, index: usize, duration: Option<f64>) -> Result<Input, Error> {
        read_input(index, duration, self.embankment)
    }
}

/// Baseline-corrected kinematics at the pier (free field) and at the abutments.
#[derive(Clone, Debug)]
pub struct Input {
    /// Free-field kinematics per direction (`None`: no component).
    pub free: [Option<Kinematics>; 2],
    /// Embankment-crest kinematics per direction.
    pub abutment: [Option<Kinematics>; 2],
    /// Dominant circular frequency of the free-field record per direction (rad/s).
    pub omega: [Option<f64>; 2],
    /// Number of record samples used.
    pub samples: usize,
    /// Record step (s).
    pub dt: f64,
}

/// Free-field and embankment-crest kinematics of a record, the embankment a damped
/// oscillator of `(frequency Hz, damping ratio)`.
fn kinematics(
    acc: &[f64],
    dt: f64,
    embankment: (f64, f64),
) -> Result<(Kinematics, Kinematics), Error> {
    let free = baseline_correct(acc, dt, 4)?;
    let (freq, zeta) = embankment;
    let crest = sdof_response(&free.acc, dt, 1.0 / freq, zeta)?;
    Ok((free, baseline_correct(&crest.total_acc, dt, 4)?))
}

/// Reads record `index` of [`RECORDS`], truncated to `duration` s when given
/// ([`Geometry::input`] of the default embankment).
pub fn input(index: usize, duration: Option<f64>) -> Result<Input, Error> {
    Geometry::default().input(index, duration)
}

fn read_input(index: usize, duration: Option<f64>, embankment: (f64, f64)) -> Result<Input, Error> {
    let (_, trans, long) = RECORDS[index];
    let read = |f: &str| -> Result<GroundMotion, Error> {
        Ok(read_record(data_path(&format!("ground_motions/{f}"))?)?)
    };
    let t = read(trans)?;
    let l = long.map(read).transpose()?;
    let dt = t.dt();
    if let Some(l) = &l {
        if (l.dt() - dt).abs() > 1e-12 {
            return Err(Error::Invalid {
                model: "bridge2 input",
                reason: "the two components have different steps".into(),
            });
        }
    }
    let mut n = t.npts().min(l.as_ref().map_or(usize::MAX, |l| l.npts()));
    if let Some(d) = duration {
        n = n.min((d / dt).round() as usize + 1);
    }
    let mut free = [None, None];
    let mut abutment = [None, None];
    let mut omega = [None, None];
    for (dir, m) in [(0, l.as_ref()), (1, Some(&t))] {
        if let Some(m) = m {
            let acc = &m.accelerations_si()[..n];
            let (f, a) = kinematics(acc, dt, embankment)?;
            omega[dir] = Some(dominant_frequency(&f.acc, dt, (0.1, 0.5 / dt))?);
            free[dir] = Some(f);
            abutment[dir] = Some(a);
        }
    }
    Ok(Input {
        free,
        abutment,
        omega,
        samples: n,
        dt,
    })
}
