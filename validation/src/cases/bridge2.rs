//! The substitute for the benchmark highway bridge of Chapter 3 (the 91/5 overcrossing
//! model is not available): a two-span isolated bridge in plan (ndm 2, ndf 3: x
//! longitudinal, y transverse), both horizontal directions in one analysis.
//!
//! * deck: two elastic beams of span [`SPAN`] (in-plan bending for the transverse
//!   direction, axial for the longitudinal), mass lumped at the west end, the bridge center
//!   (over the pier) and the east end;
//! * isolation (Section 3.3.2): elastic-perfectly-plastic bearings of `k = 5 MN/m`, yield
//!   `0.06 m` per bearing, 4 at each abutment and 2 on the pier top (10 bearings, lumped
//!   per location: the bearings of one location move together in this model);
//! * pier: the column pair as a bilinear lateral spring per direction (the bilinear
//!   moment-curvature of Section 3.2.3 condensed to a force-drift law), pier-cap mass;
//! * foundation: a pile-cap mass on frequency-independent SSI springs and dashpots
//!   ([`seisfe::elements::SsiFoundation`]);
//! * input (Eq. 3.1-3.2): multi-support excitation in absolute coordinates, the free-field
//!   record at the pier foundation and the embankment-amplified record at both abutments
//!   (prescribed displacement, velocity, acceleration from baseline-corrected integration);
//!   the embankment is its first shear-wedge mode, a damped oscillator of
//!   [`EMBANKMENT_FREQ`] (`2.4 V_s / H` with `V_s = 150 m/s`, `H = 9 m`) and
//!   [`EMBANKMENT_DAMPING`] (substitute values: the text gives none);
//! * devices: nonlinear fluid dampers `C_d = 1.09 MN (s/m)^0.35`, `alpha_d = 0.35`, one per
//!   bearing and direction (initial passive design); actuators at each location in both
//!   directions (LQR, SMC); linear bearings and dampers of the optimal passive design.
//! * controllers: the LQR on the support-relative state, the SMC on the absolute state (see
//!   [`Active`]), both designed on the bearings linearised at
//!   [`DESIGN_BEARING_DISPLACEMENT`] ([`design_case`]), weights from [`tune`].
//!
//! Units kN, m, s, t.

use crate::registry::ValidationError;
use faer::Mat;
use seisfe::elements::devices::BearingShear;
use seisfe::elements::{
    ElasticBeamColumn, ElasticSection2d, ElastomericBearing, GeomTransf, LineMass, SsiFoundation,
};
use seisfe::motions::baseline::baseline_correct;
use seisfe::motions::spectrum::sdof_response;
use seisfe::motions::{data::data_path, integrate::Kinematics, read_record};
use seisfe::prelude::*;
use seisfe_control::{
    dominant_frequency, equivalent_linear, quasi_static_influence, CondensedModel, ControlForm,
    ControlledAlphaOs, Controller, Demands, LqrController, LqrDesign, OutputMap, PerformanceIndex,
    SlidingSurface, SmcController, SmcParameters, StateSpace, SupportMotion, SupportRelative,
};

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
/// Actuator capacity per actuator (kN, Section 3.3.1).
pub const U_MAX: f64 = 2500.0;
/// LQR output weights (Eq. 3.9): deck acceleration `q_a = 1e3` as in the text, bearing
/// deformation `q_d = 1e4` per bearing (the text's `1e6` stiffens this model's bearings
/// and raises the deck acceleration). `q_d` and [`LQR_R`] are the choice of the procedure
/// [`tune`] on the Newhall record (the text chooses its weights by trial and error).
pub const LQR_Q: (f64, f64) = (1e3, 1e4);
/// LQR control weight `R = LQR_R I` per actuator (kN^-2), chosen by [`tune`] (the text's
/// `R = I` read in kN gives peak forces below 10 kN on this model).
pub const LQR_R: f64 = 1e-2;
/// Deck width (m): the in-plan rotational inertia of a lumped deck mass `m` is `m b^2 / 12`
/// (the explicit alpha-OS needs mass on every free DOF).
pub const DECK_WIDTH: f64 = 12.0;
/// Number of effective (mass) DOFs: deck x, y, rotation at 3 nodes, pier cap and pile cap x, y.
const N_EFF: usize = 13;
/// SMC: the text's state weights (Section 3.3.1) times this factor, the 1 on the other
/// states unscaled (with the text's values the saturated 2500 kN forces chatter); chosen
/// with [`SMC_ALPHA`] by the procedure [`tune`] on the Newhall record.
pub const SMC_WEIGHT_SCALE: f64 = 1e-5;
/// SMC `alpha*` of Eq. 2.39, chosen by [`tune`] (peak forces below the 2500 kN saturation).
pub const SMC_ALPHA: f64 = 0.3;
/// SMC sliding margin `delta` (kN t m/s; the text's 100 "kN kg m/s" makes the saturated
/// Lyapunov term dominate).
pub const SMC_DELTA: f64 = 1e-3;
/// Bearing displacement amplitude (m) at which the controllers' design model linearises
/// the elastic-perfectly-plastic bearings: secant stiffness and the viscous damping of the
/// same hysteresis loop ([`equivalent_bearing_damping`]).
pub const DESIGN_BEARING_DISPLACEMENT: f64 = 0.15;
/// Location names.
pub const LOCATIONS: [&str; 3] = ["West end", "Pier top", "East end"];
/// Direction names (0: x, 1: y).
pub const DIRECTIONS: [&str; 2] = ["Longitudinal", "Transverse"];

const DECK_NODES: [u32; 3] = [11, 12, 13];
/// Support-side node of each bearing: west ground, pier cap, east ground.
const BELOW: [u32; 3] = [1, 5, 2];

fn other(e: impl std::fmt::Display) -> ValidationError {
    ValidationError::Other(e.to_string())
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

fn kinematics(acc: &[f64], dt: f64) -> Result<(Kinematics, Kinematics), ValidationError> {
    let free = baseline_correct(acc, dt, 4)?;
    let crest = sdof_response(&free.acc, dt, 1.0 / EMBANKMENT_FREQ, EMBANKMENT_DAMPING)?;
    Ok((free, baseline_correct(&crest.total_acc, dt, 4)?))
}

/// Reads record `index` of [`RECORDS`], truncated to `duration` s when given.
pub fn input(index: usize, duration: Option<f64>) -> Result<Input, ValidationError> {
    let (_, trans, long) = RECORDS[index];
    let read = |f: &str| -> Result<GroundMotion, ValidationError> {
        Ok(read_record(data_path(&format!("ground_motions/{f}"))?)?)
    };
    let t = read(trans)?;
    let l = long.map(read).transpose()?;
    let dt = t.dt();
    if let Some(l) = &l {
        if (l.dt() - dt).abs() > 1e-12 {
            return Err(other("the two components have different steps"));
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
            let (f, a) = kinematics(acc, dt)?;
            omega[dir] = Some(dominant_frequency(&f.acc, dt, (0.1, 0.5 / dt)).map_err(other)?);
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

/// The bearing law of a run.
#[derive(Clone, Debug, PartialEq)]
pub enum Bearings {
    /// Elastic-perfectly-plastic, stiffness per bearing (kN/m) and yield displacement.
    Epp(f64, f64),
    /// Linear springs and dashpots per location and direction (totals of the location):
    /// `k[loc][dir]`, `c[loc][dir]` (the optimal passive design).
    Linear([[f64; 2]; 3], [[f64; 2]; 3]),
}

/// Which active controller.
///
/// The LQR measures the dynamic state relative to the quasi-static support motion
/// ([`SupportRelative`]): its outputs, the deck total acceleration (exact in these
/// coordinates without the `H F_e` term of Eq. 3.6) and the bearing deformations, are
/// physical. The SMC measures the absolute state, as UI-SIMCOR integrates Eq. 3.2 (Section
/// 3.2: `X_s` absolute): its surface weights the deck displacements and velocities, which
/// in absolute coordinates hold the deck still in space; and the device form of Eq. 2.40
/// needs no separate `E F_e`, since the measured restoring force holds `K_sg X_g`. In
/// support-relative coordinates the equivalent control `G` would cancel the excitation
/// `-M R X_g''` and tie the deck to the ground (Newhall longitudinal: deck acceleration
/// 2.07 -> 4.06 m/s^2, `J*` 1.13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Active {
    /// Output-weighted LQR (Eq. 3.6-3.9), folded into the alpha-OS (Eq. 2.34).
    Lqr {
        /// Bearing-deformation weight `q_d` per bearing (the acceleration weight is
        /// `LQR_Q.0`).
        q_d: f64,
        /// Control weight per actuator (kN^-2).
        r: f64,
    },
    /// SMC (Eq. 2.39-2.40), predictor form, with `alpha*` and the saturation force per
    /// actuator `u_max` (kN).
    Smc {
        /// Factor on the Section 3.3.1 surface weights.
        scale: f64,
        /// `alpha*` of Eq. 2.39.
        alpha: f64,
        /// Saturation per actuator (kN).
        u_max: f64,
    },
}

/// One design case.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Bearings.
    pub bearings: Bearings,
    /// Nonlinear fluid dampers of the initial passive design.
    pub dampers: bool,
    /// Active control.
    pub active: Option<Active>,
}

impl Case {
    /// Bearings only.
    pub fn uncontrolled(k: f64) -> Self {
        Self {
            bearings: Bearings::Epp(k, BEARING.1),
            dampers: false,
            active: None,
        }
    }
    /// Bearings and the fluid dampers.
    pub fn initial_passive(k: f64) -> Self {
        Self {
            dampers: true,
            ..Self::uncontrolled(k)
        }
    }
    /// Bearings and actuators.
    pub fn active(k: f64, a: Active) -> Self {
        Self {
            active: Some(a),
            ..Self::uncontrolled(k)
        }
    }
}

/// Histories of a run, one row per step.
#[derive(Clone, Debug, Default)]
pub struct History {
    /// Time (s).
    pub t: Vec<f64>,
    /// Bearing deformation `[loc][dir]` per step (m).
    pub bearing: Vec<[[f64; 2]; 3]>,
    /// Bearing force `[loc][dir]` per step (kN, location total).
    pub bearing_force: Vec<[[f64; 2]; 3]>,
    /// Control forces `[loc][dir]` on the deck (kN, location total).
    pub control: Vec<[[f64; 2]; 3]>,
    /// Total deck acceleration at the bridge center `[dir]` (m/s^2).
    pub deck_accel: Vec<[f64; 2]>,
}

impl History {
    /// Peak |bearing deformation| `[loc][dir]`.
    pub fn bearing_peaks(&self) -> [[f64; 2]; 3] {
        let mut p = [[0.0f64; 2]; 3];
        for row in &self.bearing {
            for l in 0..3 {
                for d in 0..2 {
                    p[l][d] = p[l][d].max(row[l][d].abs());
                }
            }
        }
        p
    }
    /// Peak |deck acceleration| `[dir]`.
    pub fn accel_peaks(&self) -> [f64; 2] {
        let mut p = [0.0f64; 2];
        for row in &self.deck_accel {
            for d in 0..2 {
                p[d] = p[d].max(row[d].abs());
            }
        }
        p
    }
    /// Peak |control force| per actuator (kN).
    pub fn control_peak(&self) -> f64 {
        let mut p = 0.0f64;
        for row in &self.control {
            for (l, r) in row.iter().enumerate() {
                for f in r {
                    p = p.max(f.abs() / COUNT[l] as f64);
                }
            }
        }
        p
    }
    /// The demands of Eq. 3.12 in direction `dir`: each of the 10 bearings with its
    /// location's peak, the deck acceleration peak.
    pub fn demands(&self, dir: usize) -> Demands {
        let p = self.bearing_peaks();
        let bearings = (0..3)
            .flat_map(|l| std::iter::repeat_n(p[l][dir], COUNT[l]))
            .collect();
        Demands {
            bearings,
            deck_accel: self.accel_peaks()[dir],
        }
    }
}

fn zero_length(
    d: &mut Domain,
    tag: u32,
    nodes: [u32; 2],
    materials: Vec<Box<dyn UniaxialMaterial>>,
    dirs: &[usize],
) -> Result<(), ValidationError> {
    let (idx, coords) = d.element_nodes(EleTag(tag), &[NodeTag(nodes[0]), NodeTag(nodes[1])])?;
    let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
    let e = ZeroLength::new(&idx, &coords, 2, 3, materials, dirs, Orientation::default())
        .map_err(other)?;
    d.add_element(EleTag(tag), Box::new(e))?;
    Ok(())
}

/// The model without support conditions on x, y (rotations of ground and pier nodes
/// fixed): the caller prescribes or fixes the supports.
fn model(case: &Case) -> Result<Domain, ValidationError> {
    let mut d = Domain::new(2, 3)?;
    let (_, _, _, rho) = DECK;
    let x = [0.0, SPAN, 2.0 * SPAN];
    for (tag, xi) in [(1, x[0]), (2, x[2]), (3, x[1]), (4, x[1]), (5, x[1])] {
        d.add_node(NodeTag(tag), &[xi, 0.0])?;
        d.fix(NodeTag(tag), &[false, false, true])?;
    }
    d.set_mass(NodeTag(4), &[PIER_MASS.1, PIER_MASS.1, 0.0])?;
    d.set_mass(NodeTag(5), &[PIER_MASS.0, PIER_MASS.0, 0.0])?;
    for (i, &tag) in DECK_NODES.iter().enumerate() {
        d.add_node(NodeTag(tag), &[x[i], 0.0])?;
        let m = rho * SPAN * if i == 1 { 1.0 } else { 0.5 };
        d.set_mass(NodeTag(tag), &[m, m, m * DECK_WIDTH * DECK_WIDTH / 12.0])?;
    }
    // bearings
    for l in 0..3 {
        let n = COUNT[l] as f64;
        let mats: Vec<Box<dyn UniaxialMaterial>> = match &case.bearings {
            Bearings::Epp(k, dy) => {
                let b = ElastomericBearing {
                    shear: BearingShear::ElasticPerfectlyPlastic { k: n * k, dy: *dy },
                    axial_k: 1.0,
                };
                vec![
                    b.shear_material().map_err(other)?,
                    b.shear_material().map_err(other)?,
                ]
            }
            Bearings::Linear(k, c) => (0..2)
                .map(
                    |dir| -> Result<Box<dyn UniaxialMaterial>, ValidationError> {
                        Ok(Box::new(
                            Elastic::with_damping(k[l][dir], c[l][dir]).map_err(other)?,
                        ))
                    },
                )
                .collect::<Result<_, _>>()?,
        };
        zero_length(
            &mut d,
            1 + l as u32,
            [BELOW[l], DECK_NODES[l]],
            mats,
            &[1, 2],
        )?;
        if case.dampers {
            let mats: Vec<Box<dyn UniaxialMaterial>> = (0..2)
                .map(|_| -> Result<Box<dyn UniaxialMaterial>, ValidationError> {
                    Ok(Box::new(
                        Viscous::new(n * DAMPER.0, DAMPER.1).map_err(other)?,
                    ))
                })
                .collect::<Result<_, _>>()?;
            zero_length(
                &mut d,
                21 + l as u32,
                [BELOW[l], DECK_NODES[l]],
                mats,
                &[1, 2],
            )?;
        }
    }
    // SSI and column
    let ssi = SsiFoundation {
        springs: vec![(1, SSI.0, SSI.1), (2, SSI.0, SSI.1)],
    };
    let (idx, coords) = d.element_nodes(EleTag(4), &[NodeTag(3), NodeTag(4)])?;
    let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
    let e = ssi
        .element(&idx, &coords, 2, 3, Orientation::default())
        .map_err(other)?;
    d.add_element(EleTag(4), Box::new(e))?;
    let (k, dy, b) = COLUMN;
    let col = || -> Result<Box<dyn UniaxialMaterial>, ValidationError> {
        Ok(Box::new(Steel01::new(k * dy, k, b).map_err(other)?))
    };
    zero_length(&mut d, 5, [4, 5], vec![col()?, col()?], &[1, 2])?;
    // deck
    let (e, a, i, _) = DECK;
    for (tag, n) in [(6, [11, 12]), (7, [12, 13])] {
        let (idx, coords) = d.element_nodes(EleTag(tag), &[NodeTag(n[0]), NodeTag(n[1])])?;
        let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
        let beam = ElasticBeamColumn::new_2d(
            &idx,
            &coords,
            2,
            ElasticSection2d { e, a, iz: i },
            GeomTransf::Linear,
            LineMass::None,
        )
        .map_err(other)?;
        d.add_element(EleTag(tag), Box::new(beam))?;
    }
    Ok(d)
}

/// Support DOFs in the order of the influence matrix: (node, dof) for x then y.
const SUPPORTS: [(u32, usize); 6] = [(1, 0), (3, 0), (2, 0), (1, 1), (3, 1), (2, 1)];

/// x then y of deck west, center, east, pier cap, pile cap; then the deck rotations.
fn effective_dofs() -> Vec<(NodeTag, usize)> {
    let mut v: Vec<(NodeTag, usize)> = (0..2)
        .flat_map(|dir| {
            [11, 12, 13, 5, 4]
                .into_iter()
                .map(move |n| (NodeTag(n), dir))
        })
        .collect();
    v.extend(DECK_NODES.iter().map(|&n| (NodeTag(n), 2)));
    v
}

fn support_kinematics(inp: &Input, node: u32, dir: usize) -> Option<&Kinematics> {
    if node == 3 {
        inp.free[dir].as_ref()
    } else {
        inp.abutment[dir].as_ref()
    }
}

fn series(values: &[f64], dt: f64) -> Result<Box<dyn TimeSeries>, ValidationError> {
    Ok(Box::new(PathSeries::new(dt, values.to_vec(), 1.0)?))
}

fn support_motion(inp: &Input, node: u32, dir: usize) -> Result<SupportMotion, ValidationError> {
    let zeros = vec![0.0; inp.samples];
    let (d, v, a) = match support_kinematics(inp, node, dir) {
        Some(k) => (&k.disp, &k.vel, &k.acc),
        None => (&zeros, &zeros, &zeros),
    };
    Ok(SupportMotion {
        disp: series(d, inp.dt)?,
        vel: series(v, inp.dt)?,
        accel: series(a, inp.dt)?,
    })
}

/// Design damping of the controllers: stiffness-proportional, [`DESIGN_DAMPING`] at
/// [`DESIGN_DAMPING_FREQ`] Hz, plus the SSI dashpots (without it undamped modes that the
/// actuators do not reach make the Riccati equation unsolvable).
pub const DESIGN_DAMPING: f64 = 0.02;
/// Frequency (Hz) of [`DESIGN_DAMPING`].
pub const DESIGN_DAMPING_FREQ: f64 = 5.0;

/// The fixed-support models on the 13 mass DOFs with the 6 actuators (`[loc][dir]` order:
/// west x, pier x, east x, west y, pier y, east y): without damping (the measured restoring
/// force of the FE model holds all of its damping forces) and with the design damping
/// (with, for a design case from [`design_case`], the [`equivalent_bearing_damping`] of its
/// secant bearings); and the quasi-static influence `R` of the 6 support DOFs.
pub fn state_space(case: &Case) -> Result<(StateSpace, StateSpace, Mat<f64>), ValidationError> {
    let mut d = model(&Case {
        dampers: false,
        active: None,
        ..case.clone()
    })?;
    let mut dofs = effective_dofs();
    dofs.extend(SUPPORTS.iter().map(|&(n, k)| (NodeTag(n), k)));
    let cm = CondensedModel::from_domain(&mut d, &dofs).map_err(other)?;
    let n = N_EFF;
    let k_ss = cm.stiffness.submatrix(0, 0, n, n).to_owned();
    let k_sg = cm.stiffness.submatrix(0, n, n, 6).to_owned();
    let r = quasi_static_influence(k_ss.as_ref(), k_sg.as_ref()).map_err(other)?;
    let h = Mat::from_fn(n, 6, |i, c| {
        let (dir, l) = (c / 3, c % 3);
        let deck = 5 * dir + l;
        let cap = 5 * dir + 3;
        if i == deck {
            1.0
        } else if l == 1 && i == cap {
            -1.0
        } else {
            0.0
        }
    });
    let a1 = 2.0 * DESIGN_DAMPING / (2.0 * std::f64::consts::PI * DESIGN_DAMPING_FREQ);
    let c = Mat::from_fn(n, n, |i, j| {
        let ssi = if i == j && (i == 4 || i == 9) {
            SSI.1
        } else {
            0.0
        };
        a1 * k_ss[(i, j)] + ssi
    });
    // the hysteretic damping of the linearised bearings, location totals
    let cb = equivalent_bearing_damping(&case.bearings);
    let tb = bearing_map();
    let c = Mat::from_fn(n, n, |i, j| {
        c[(i, j)]
            + (0..6)
                .map(|b| tb[(b, i)] * cb[b % 3] * tb[(b, j)])
                .sum::<f64>()
    });
    let build = |c: &Mat<f64>| {
        StateSpace::new(
            cm.mass.submatrix(0, 0, n, n),
            c.as_ref(),
            k_ss.as_ref(),
            h.as_ref(),
            Mat::<f64>::zeros(n, 1).as_ref(),
        )
        .map_err(other)
    };
    Ok((build(&Mat::zeros(n, n))?, build(&c)?, r))
}

/// Viscous damping per location (kN s/m) equivalent to the hysteresis of the bearings of a
/// design model (`Bearings::Epp(k_sec, d_y)`, secant at `d =` [`DESIGN_BEARING_DISPLACEMENT`]):
/// the loop of amplitude `d` dissipates `W_D = 4 F_y (d - d_y)`, `F_y = k_sec d`, and
/// Eq. 3.11 at the secant isolation frequency `Omega = sqrt(10 k_sec / m_deck)` gives
/// `c = 4 W_D / (pi Omega (2 d)^2) = 4 k_sec (d - d_y) / (pi Omega d)` per bearing. Without it the design
/// model sees an isolation mode with 0.2 % damping and the LQR adds damping force that the
/// yielding bearings already provide. Zero for linear bearings.
pub fn equivalent_bearing_damping(bearings: &Bearings) -> [f64; 3] {
    let Bearings::Epp(k_sec, dy) = *bearings else {
        return [0.0; 3];
    };
    let d = DESIGN_BEARING_DISPLACEMENT.max(dy);
    let n: usize = COUNT.iter().sum();
    let omega = (n as f64 * k_sec / (DECK.3 * 2.0 * SPAN)).sqrt();
    let per = 4.0 * k_sec * (d - dy) / (std::f64::consts::PI * omega * d);
    [0, 1, 2].map(|l| per * COUNT[l] as f64)
}

/// Bearing deformations of the dynamic state: rows `[dir][loc]` (6 x 13).
fn bearing_map() -> Mat<f64> {
    Mat::from_fn(6, N_EFF, |row, i| {
        let (dir, l) = (row / 3, row % 3);
        if i == 5 * dir + l {
            1.0
        } else if l == 1 && i == 5 * dir + 3 {
            -1.0
        } else {
            0.0
        }
    })
}

fn controller(
    ss: &StateSpace,
    design: &StateSpace,
    active: Active,
) -> Result<Box<dyn Controller>, ValidationError> {
    let count = |c: usize| COUNT[c % 3] as f64;
    Ok(match active {
        Active::Lqr { q_d, r: r_w } => {
            let ta = Mat::from_fn(2, N_EFF, |row, i| f64::from(u8::from(i == 5 * row + 1)));
            let out = OutputMap::stack(&[
                OutputMap::total_acceleration(design, ta.as_ref()).map_err(other)?,
                OutputMap::displacements(design, bearing_map().as_ref()).map_err(other)?,
            ])
            .map_err(other)?;
            // one weight per bearing and per actuator: a location of n bearings weighs n q_d
            // on its deformation and 1/n on its (n times larger) lumped force
            let q = Mat::from_fn(8, 8, |i, j| match (i == j, i < 2) {
                (false, _) => 0.0,
                (true, true) => LQR_Q.0,
                (true, false) => q_d * count(i - 2),
            });
            let rw = Mat::from_fn(6, 6, |i, j| if i == j { r_w / count(i) } else { 0.0 });
            let design =
                LqrDesign::output_weighted(design, &out, q.as_ref(), rw.as_ref()).map_err(other)?;
            Box::new(LqrController::new(ss, &design).map_err(other)?)
        }
        Active::Smc {
            scale,
            alpha,
            u_max,
        } => {
            let surface = smc_surface(design, scale)?;
            let u_max: Vec<f64> = (0..6).map(|c| u_max * count(c)).collect();
            let params = SmcParameters {
                alpha: vec![alpha; 6],
                delta: vec![SMC_DELTA; 6],
                u_max,
            };
            Box::new(SmcController::with_devices(ss, &surface, params).map_err(other)?)
        }
    })
}

/// The SMC sliding surface (Appendix A.1) on the design model: Section 3.3.1's weights on
/// the bearing displacements (rows of the deformation map on the absolute state: deck minus
/// pier cap at the pier, the deck at the abutments, whose ground is not a state), the deck
/// displacements and velocities, times `scale`, plus 1 on every state.
pub fn smc_surface(design: &StateSpace, scale: f64) -> Result<SlidingSurface, ValidationError> {
    let tb = bearing_map();
    let ns = 2 * N_EFF;
    let mut q = Mat::<f64>::identity(ns, ns);
    let mut add = |row: Vec<f64>, w: f64| {
        let w = w * scale;
        for i in 0..ns {
            for j in 0..ns {
                q[(i, j)] += w * row[i] * row[j];
            }
        }
    };
    for b in 0..6 {
        let (dir, l) = (b / 3, b % 3);
        let w = match (dir, l) {
            (0, _) => 1e8,
            (_, 1) => 750.0,
            _ => 1e7,
        };
        add(
            (0..ns)
                .map(|i| if i < N_EFF { tb[(b, i)] } else { 0.0 })
                .collect(),
            w * COUNT[l] as f64,
        );
    }
    let unit = |i: usize| (0..ns).map(|j| f64::from(u8::from(j == i))).collect();
    add(unit(5 + 1), 100.0);
    for l in 0..3 {
        add(unit(l), 1e4);
        add(unit(N_EFF + l), 100.0);
    }
    SlidingSurface::new(design.a(), design.b(), q.as_ref()).map_err(other)
}

/// The controllers' design model: the bearings linearised at their secant stiffness at
/// [`DESIGN_BEARING_DISPLACEMENT`] (the elastic stiffness overstates the force of a yielded
/// bearing several times), their hysteresis as [`equivalent_bearing_damping`].
pub fn design_case(case: &Case) -> Case {
    let bearings = match case.bearings {
        Bearings::Epp(k, dy) => Bearings::Epp(k * dy / DESIGN_BEARING_DISPLACEMENT.max(dy), dy),
        ref b => b.clone(),
    };
    Case {
        bearings,
        ..case.clone()
    }
}

/// Runs `case` under `inp` at `substeps` analysis steps per record step.
pub fn run(case: &Case, inp: &Input, substeps: usize) -> Result<History, ValidationError> {
    let mut d = model(case)?;
    for &(node, dir) in &SUPPORTS {
        let m = support_motion(inp, node, dir)?;
        d.prescribe(NodeTag(node), dir, 1.0, m.disp, Some(m.vel), Some(m.accel))?;
    }
    let mut probe = None;
    let integrator: Box<dyn seisfe::kernel::Integrator> = match case.active {
        Some(a) => {
            let (ss, _, r) = state_space(case)?;
            let (_, design, _) = state_space(&design_case(case))?;
            let inner = controller(&ss, &design, a)?;
            // coordinates of each controller: see [`Active`]
            let (measured, form): (Box<dyn Controller>, _) = match a {
                Active::Lqr { .. } => {
                    let supports = SUPPORTS
                        .iter()
                        .map(|&(n, k)| support_motion(inp, n, k))
                        .collect::<Result<Vec<_>, _>>()?;
                    let wrapped =
                        SupportRelative::new(&ss, inner, r.as_ref(), supports).map_err(other)?;
                    (Box::new(wrapped), ControlForm::Folded)
                }
                Active::Smc { .. } => (inner, ControlForm::Predictor),
            };
            let integ = ControlledAlphaOs::new(0.0, measured, form, &effective_dofs(), &ss, None)
                .map_err(other)?;
            probe = Some(integ.probe());
            Box::new(integ)
        }
        None => Box::new(Newmark::average_acceleration()),
    };
    let mut analysis = Analysis::new(AnalysisSetup {
        integrator,
        algorithm: Box::new(KrylovNewton::default()),
        fallback_algorithms: vec![Box::new(NewtonLineSearch::default())],
        test: Box::new(NormTest::norm_disp_incr(1e-8, 50)?),
        solver: Box::new(DenseLu::new()),
        numberer: Numberer::Plain,
        policy: FallbackPolicy::default(),
    });
    let dt = inp.dt / substeps as f64;
    let steps = (inp.samples - 1) * substeps;
    let mut h = History::default();
    for _ in 0..steps {
        analysis.step(&mut d, dt)?;
        let mut bearing = [[0.0; 2]; 3];
        let mut force = [[0.0; 2]; 3];
        let mut control = [[0.0; 2]; 3];
        for l in 0..3 {
            let e = d.element(EleTag(1 + l as u32))?;
            for dir in 0..2 {
                bearing[l][dir] = d.node_disp(NodeTag(DECK_NODES[l]), dir)?
                    - d.node_disp(NodeTag(BELOW[l]), dir)?;
                force[l][dir] = e
                    .response(&Response::Material { index: dir })
                    .and_then(|r| r.first().copied())
                    .unwrap_or(f64::NAN);
            }
        }
        if let Some(p) = &probe {
            let u = p.last().1;
            for (c, &uc) in u.iter().enumerate() {
                control[c % 3][c / 3] = uc;
            }
        }
        h.t.push(d.time());
        h.bearing.push(bearing);
        h.bearing_force.push(force);
        h.control.push(control);
        h.deck_accel.push([
            d.node_accel_total(NodeTag(12), 0)?,
            d.node_accel_total(NodeTag(12), 1)?,
        ]);
    }
    Ok(h)
}

/// The optimal passive design (Eq. 3.10-3.11) identified from an active run: per location
/// and direction, the loop of the bearing deformation against the total resisting force
/// (bearing force minus the control force on the deck), at the record's dominant frequency.
/// Directions without input keep the nominal bearing stiffness and no damping. Also
/// returns the locations whose effective stiffness had to be raised to a tenth of nominal.
pub fn optimal_passive(
    h: &History,
    inp: &Input,
    k_nominal: f64,
) -> Result<(Case, Vec<String>), ValidationError> {
    let mut clamped = Vec::new();
    let mut k = [[0.0; 2]; 3];
    let mut c = [[0.0; 2]; 3];
    for l in 0..3 {
        for dir in 0..2 {
            let Some(omega) = inp.omega[dir] else {
                k[l][dir] = k_nominal * COUNT[l] as f64;
                continue;
            };
            let disp: Vec<f64> = h.bearing.iter().map(|r| r[l][dir]).collect();
            let force: Vec<f64> = h
                .bearing_force
                .iter()
                .zip(&h.control)
                .map(|(f, u)| f[l][dir] - u[l][dir])
                .collect();
            let e = equivalent_linear(&disp, &force, omega).map_err(other)?;
            // an active force that overcompensates the bearing leaves a loop of negative
            // slope, which no passive bearing has: keep a tenth of the nominal stiffness
            let floor = 0.1 * k_nominal * COUNT[l] as f64;
            if e.k_eff.is_nan() || e.k_eff <= floor {
                clamped.push(format!(
                    "{} {}: k_eff {:.0} kN/m raised to {floor:.0}",
                    LOCATIONS[l], DIRECTIONS[dir], e.k_eff
                ));
            }
            k[l][dir] = e.k_eff.max(floor);
            c[l][dir] = e.c.max(0.0);
        }
    }
    Ok((
        Case {
            bearings: Bearings::Linear(k, c),
            dampers: false,
            active: None,
        },
        clamped,
    ))
}

/// The six design cases of Table 3.1, in this order.
pub const CASES: [&str; 6] = [
    "Uncontrolled",
    "Initial passive",
    "Optimal passive (LQR)",
    "Optimal passive (SMC)",
    "LQR",
    "SMC",
];

/// All cases of one bridge system under one record.
#[derive(Clone, Debug)]
pub struct Study {
    /// Histories in the order of [`CASES`].
    pub histories: Vec<History>,
    /// The optimal passive designs identified from LQR and from SMC.
    pub designs: [Case; 2],
    /// `J*` (Eq. 3.12) per case and direction (`None`: no input in that direction).
    pub j: Vec<[Option<f64>; 2]>,
    /// Design locations whose effective stiffness was raised (see [`optimal_passive`]).
    pub clamped: Vec<String>,
}

/// The SMC of Section 3.3.1: [`SMC_WEIGHT_SCALE`], [`SMC_ALPHA`], saturated at 2500 kN
/// per actuator.
pub fn smc() -> Active {
    Active::Smc {
        scale: SMC_WEIGHT_SCALE,
        alpha: SMC_ALPHA,
        u_max: U_MAX,
    }
}

/// The LQR of Section 3.3.1 with [`LQR_Q`] and [`LQR_R`].
pub fn lqr() -> Active {
    Active::Lqr {
        q_d: LQR_Q.1,
        r: LQR_R,
    }
}

/// The Newhall study of table3.1 and table3.2: record 0 with the [`BEARING`] stiffness,
/// its first 12 s at one substep when `quick`, else the whole record at two substeps.
/// Returns the input, the study and the substeps.
pub fn newhall_study(quick: bool) -> Result<(Input, Study, usize), ValidationError> {
    let (duration, substeps) = if quick { (Some(12.0), 1) } else { (None, 2) };
    let inp = input(0, duration)?;
    let s = study(&inp, BEARING.0, substeps)?;
    Ok((inp, s, substeps))
}

/// Runs the six cases with bearing stiffness `k` (kN/m per bearing) under `inp`.
pub fn study(inp: &Input, k: f64, substeps: usize) -> Result<Study, ValidationError> {
    let unc = run(&Case::uncontrolled(k), inp, substeps)?;
    let ip = run(&Case::initial_passive(k), inp, substeps)?;
    let lqr = run(&Case::active(k, lqr()), inp, substeps)?;
    let smc = run(&Case::active(k, smc()), inp, substeps)?;
    let (d_lqr, c_lqr) = optimal_passive(&lqr, inp, k)?;
    let (d_smc, c_smc) = optimal_passive(&smc, inp, k)?;
    let clamped: Vec<String> = (c_lqr.iter().map(|c| format!("LQR design: {c}")))
        .chain(c_smc.iter().map(|c| format!("SMC design: {c}")))
        .collect();
    let designs = [d_lqr, d_smc];
    let op_lqr = run(&designs[0], inp, substeps)?;
    let op_smc = run(&designs[1], inp, substeps)?;
    let histories = vec![unc, ip, op_lqr, op_smc, lqr, smc];
    let mut j = Vec::new();
    for h in &histories {
        let mut row = [None, None];
        for (dir, r) in row.iter_mut().enumerate() {
            if inp.free[dir].is_some() {
                let index = PerformanceIndex::new(&histories[0].demands(dir)).map_err(other)?;
                *r = Some(index.evaluate(&h.demands(dir)).map_err(other)?);
            }
        }
        j.push(row);
    }
    Ok(Study {
        histories,
        designs,
        j,
        clamped,
    })
}

/// Grid of the LQR tuning ([`tune`]): bearing weight `q_d` per bearing, then control weight
/// `R` per actuator (decades; `q_a` stays the text's `1e3`).
pub const LQR_GRID: ([f64; 5], [f64; 4]) = ([1e2, 1e3, 1e4, 1e5, 1e6], [1e-3, 1e-2, 1e-1, 1.0]);
/// Grid of the SMC tuning ([`tune`]): weight scale (decades), then `alpha*`.
pub const SMC_GRID: ([f64; 5], [f64; 5]) =
    ([1e-8, 1e-7, 1e-6, 1e-5, 1e-4], [0.1, 0.3, 0.5, 0.7, 0.9]);

/// One point of the tuning grid.
#[derive(Clone, Debug)]
pub struct Trial {
    /// The controller tried.
    pub active: Active,
    /// `J*` per direction (NaN when the run failed).
    pub j: [f64; 2],
    /// Peak force per actuator (kN).
    pub peak_force: f64,
    /// Whether the run stayed below the actuator capacity and finite.
    pub feasible: bool,
}

/// The tuning procedure's result: every trial and the choice per controller.
#[derive(Clone, Debug)]
pub struct Tuning {
    /// LQR trials over [`LQR_GRID`].
    pub lqr: Vec<Trial>,
    /// SMC trials over [`SMC_GRID`].
    pub smc: Vec<Trial>,
    /// The chosen LQR (`None`: no feasible point).
    pub best_lqr: Option<Active>,
    /// The chosen SMC.
    pub best_smc: Option<Active>,
}

/// The reproducible stand-in for the text's trial and error (Section 3.3.1): on the bridge
/// with the [`BEARING`] stiffness under `inp` (the Newhall record only; the other records
/// and stiffnesses of fig3.10 and fig3.11 are then out-of-sample), every point of
/// [`LQR_GRID`] and [`SMC_GRID`] is run; a point is feasible when its peak force per
/// actuator stays below [`U_MAX`] (unsaturated) and its response finite; the choice
/// minimises the larger of the two directions' `J*` (Eq. 3.12).
pub fn tune(inp: &Input, substeps: usize) -> Result<Tuning, ValidationError> {
    let k = BEARING.0;
    let unc = run(&Case::uncontrolled(k), inp, substeps)?;
    let index = (0..2)
        .map(|dir| PerformanceIndex::new(&unc.demands(dir)).map_err(other))
        .collect::<Result<Vec<_>, _>>()?;
    let trial = |active: Active| -> Trial {
        let Ok(h) = run(&Case::active(k, active), inp, substeps) else {
            return Trial {
                active,
                j: [f64::NAN; 2],
                peak_force: f64::NAN,
                feasible: false,
            };
        };
        let j = [0, 1].map(|dir| index[dir].evaluate(&h.demands(dir)).unwrap_or(f64::NAN));
        let peak_force = h.control_peak();
        let feasible = j.iter().all(|v| v.is_finite()) && peak_force < U_MAX * (1.0 - 1e-9);
        Trial {
            active,
            j,
            peak_force,
            feasible,
        }
    };
    let best = |trials: &[Trial]| {
        trials
            .iter()
            .filter(|t| t.feasible)
            .min_by(|a, b| a.j[0].max(a.j[1]).total_cmp(&b.j[0].max(b.j[1])))
            .map(|t| t.active)
    };
    let lqr: Vec<Trial> = LQR_GRID
        .0
        .iter()
        .flat_map(|&q_d| LQR_GRID.1.iter().map(move |&r| Active::Lqr { q_d, r }))
        .map(trial)
        .collect();
    let smc: Vec<Trial> = SMC_GRID
        .0
        .iter()
        .flat_map(|&scale| {
            SMC_GRID.1.iter().map(move |&alpha| Active::Smc {
                scale,
                alpha,
                u_max: U_MAX,
            })
        })
        .map(trial)
        .collect();
    Ok(Tuning {
        best_lqr: best(&lqr),
        best_smc: best(&smc),
        lqr,
        smc,
    })
}

/// The substitute model's parameters, for the entries' `inputs`.
pub fn model_json() -> serde_json::Value {
    serde_json::json!({
        "model": "substitute: two-span isolated bridge in plan (ndm 2, ndf 3), both horizontal directions in one analysis; the 91/5 overcrossing model is not available",
        "span_m": SPAN,
        "deck_E_A_I_rho": DECK,
        "pier_cap_and_pile_cap_mass_t": PIER_MASS,
        "column_pair_k_dy_b": COLUMN,
        "ssi_k_c_per_direction": SSI,
        "bearing_k_dy_per_bearing": BEARING,
        "bearings_west_pier_east": COUNT,
        "fluid_damper_cd_alpha": DAMPER,
        "embankment_amplification": {"first_mode_hz": EMBANKMENT_FREQ, "damping": EMBANKMENT_DAMPING,
            "model": "damped oscillator (first shear-wedge mode, 2.4 Vs/H with Vs = 150 m/s, H = 9 m)"},
        "input": "multi-support (Eq. 3.1-3.2), absolute coordinates: free field at the pier foundation, amplified at both abutments; baseline correction order 4",
        "design_damping": {"stiffness_proportional": DESIGN_DAMPING, "at_hz": DESIGN_DAMPING_FREQ, "plus": "SSI dashpots"},
        "lqr": {"form": "output-weighted (Eq. 3.6-3.9): y = [deck center total accelerations; bearing deformations]", "q_a": LQR_Q.0, "q_d_per_bearing": LQR_Q.1, "R_per_actuator": LQR_R, "integration": "alpha-OS, gains folded (Eq. 2.34)"},
        "smc": {"weights": "Section 3.3.1 (1e8 longitudinal bearing displacements, 1e7 transverse abutment bearings, 750 transverse pier bearings, 100 deck center transverse displacement, 1e4 deck longitudinal displacements, 100 deck longitudinal velocities) times SMC_WEIGHT_SCALE, plus 1 on every state", "weight_scale": SMC_WEIGHT_SCALE, "delta": SMC_DELTA, "alpha_star": SMC_ALPHA, "u_max_per_actuator_kN": U_MAX, "integration": "alpha-OS, predictor form, device form Eq. 2.40 on the absolute state (the measured restoring force holds K_sg X_g, so no separate E F_e)"},
        "controller_weights": "chosen by bridge2::tune on Newhall with k = 5000 kN/m (grid in table3.1); the other stiffnesses (fig3.10) and records (fig3.11) run the same controllers out of sample",
        "design_bearing_secant_at_m": DESIGN_BEARING_DISPLACEMENT,
        "design_bearing_hysteretic_damping_kNs_m_per_location": equivalent_bearing_damping(&design_case(&Case::uncontrolled(BEARING.0)).bearings),
        "controllers_measure": {"lqr": "the dynamic state x - R X_g (R = -K_ss^-1 K_sg), seisfe_control::SupportRelative", "smc": "the absolute state (Section 3.2: X_s absolute)"},
        "passive_integration": "Newmark average acceleration, KrylovNewton",
        "optimal_passive": "linear bearings k_eff (Eq. 3.10) and linear dampers C(Omega) (Eq. 3.11) per location and direction, Omega the dominant frequency of the free-field component's Fourier spectrum",
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Moving every support of one direction by the same amount moves the whole model
    /// rigidly: `R 1 = 1` on that direction's DOFs, 0 on the others and on the rotations.
    #[test]
    fn quasi_static_influence_is_a_rigid_body_motion() {
        let (_, _, r) = state_space(&Case::uncontrolled(BEARING.0)).unwrap();
        for dir in 0..2 {
            for i in 0..N_EFF {
                let sum: f64 = (0..3).map(|s| r[(i, 3 * dir + s)]).sum();
                let expect = if i < 10 && i / 5 == dir { 1.0 } else { 0.0 };
                assert!((sum - expect).abs() < 1e-9, "dof {i} dir {dir}: {sum}");
            }
        }
    }

    /// The SMC surface of every isolation system of Section 3.4.2 makes the reduced motion on
    /// the surface stable (Appendix A.1: eigenvalues of `A11 - A12 P1` in the left half
    /// plane), with the Eq. a.5 residual at round-off; `P B` is invertible (Eq. 2.39).
    #[test]
    fn smc_surface_is_stable_for_every_isolation_system() {
        for k in [2500.0, 5000.0, 10000.0, 15000.0] {
            let (_, design, _) = state_space(&design_case(&Case::uncontrolled(k))).unwrap();
            let surface = smc_surface(&design, SMC_WEIGHT_SCALE).unwrap();
            let eig = surface.reduced.eigenvalues().unwrap();
            let max_re = eig.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
            assert!(max_re < 0.0, "k = {k}: eigenvalue real part {max_re}");
            assert!(
                surface.residual < 1e-10,
                "k = {k}: residual {}",
                surface.residual
            );
            let params = SmcParameters::uniform(6, SMC_ALPHA, SMC_DELTA, U_MAX);
            assert!(SmcController::with_devices(&design, &surface, params).is_ok());
        }
    }

    /// The design damping of an EPP bearing dissipates per cycle what the bearing itself
    /// dissipates on a harmonic cycle of amplitude `DESIGN_BEARING_DISPLACEMENT`: the loop
    /// area of the bearing material integrated numerically against `pi c Omega d^2`.
    #[test]
    fn equivalent_damping_dissipates_the_bearing_loop() {
        let k0 = BEARING.0;
        let design = design_case(&Case::uncontrolled(k0));
        let Bearings::Epp(k_sec, _) = design.bearings else {
            panic!("design bearings are EPP")
        };
        let c = equivalent_bearing_damping(&design.bearings)[0] / COUNT[0] as f64;
        let omega = (10.0 * k_sec / (DECK.3 * 2.0 * SPAN)).sqrt();
        let d = DESIGN_BEARING_DISPLACEMENT;
        let b = ElastomericBearing {
            shear: BearingShear::ElasticPerfectlyPlastic {
                k: k0,
                dy: BEARING.1,
            },
            axial_k: 1.0,
        };
        let mut m = b.shear_material().unwrap();
        // one cycle to settle the loop, then integrate F du over the second
        let n = 20000;
        let mut w = 0.0;
        let (mut u0, mut f0) = (0.0, 0.0);
        for i in 1..=2 * n {
            let u = d * (2.0 * std::f64::consts::PI * i as f64 / n as f64).sin();
            m.set_trial(u, 0.0).unwrap();
            m.commit();
            let f = m.stress();
            if i > n {
                w += 0.5 * (f + f0) * (u - u0);
            }
            (u0, f0) = (u, f);
        }
        let viscous = std::f64::consts::PI * c * omega * d * d;
        assert!((w - viscous).abs() < 1e-3 * w, "{w} vs {viscous}");
    }

    /// The longitudinal isolated mode: the rigid deck (mass `rho 2 L`) on the ten bearings,
    /// the pier bearings in series with the column and the SSI spring,
    /// `T = 2 pi sqrt(m / k)` within 2 % (the pier and pile-cap masses shift it slightly).
    #[test]
    fn longitudinal_isolation_period() {
        let (ss, _, _) = state_space(&Case::uncontrolled(BEARING.0)).unwrap();
        let k = |n: usize| n as f64 * BEARING.0;
        let pier = 1.0 / (1.0 / k(COUNT[1]) + 1.0 / COLUMN.0 + 1.0 / SSI.0);
        let k_total = k(COUNT[0]) + k(COUNT[2]) + pier;
        let m = DECK.3 * 2.0 * SPAN;
        let t_closed = 2.0 * std::f64::consts::PI * (m / k_total).sqrt();
        // the lowest eigenvalue of M^-1 K on the longitudinal DOFs (indices 0..5)
        let mk = Mat::from_fn(5, 5, |i, j| ss.stiffness()[(i, j)] / ss.mass()[(i, i)]);
        let eig = mk.eigenvalues().unwrap();
        let w2 = eig.iter().map(|z| z.re).fold(f64::INFINITY, f64::min);
        let t = 2.0 * std::f64::consts::PI / w2.sqrt();
        assert!((t - t_closed).abs() < 0.02 * t_closed, "{t} vs {t_closed}");
    }
}
