//! The 3-story frame of Section 2.4 (Fig. 2.3) with the four protection strategies of
//! Fig. 2.4-2.7, run monolithically (one kernel domain) and partitioned (an FE substructure
//! of the frame plus a device substructure, integrated by the alpha-OS coordinator as
//! UI-SIMCOR does, Eq. 2.2-2.11).
//!
//! Substitute frame: the HIT test structure (Xi 2014) is not described in the dissertation,
//! so this is a laboratory-scale bilinear shear frame (1D, one horizontal DOF per level):
//! floor masses [`FLOOR_MASS`], story stiffnesses [`STORY_K`] (fixed-base first period
//! about 0.3 s), `Steel01` stories yielding at [`YIELD_DRIFT`] with post-yield ratio
//! [`POST_YIELD`], mass-proportional damping [`ZETA`] at the first fixed-base mode. The
//! scale follows the Table 2.1 devices (isolator `K = 131.35 N/m`, damper `c = 300
//! N (s/m)^0.5`), which are only meaningful on a structure of tens of kilograms. Units N, m,
//! kg, s. [`Hit3Params`] holds these values (its defaults are the constants below) and runs
//! the model; [`monolithic`] and [`partitioned`] run the defaults.

use crate::excitation::{ground_acceleration_series, uniform_excitation};
use crate::Error;
use seisfe_elements::{MrDamper, MrDamperParams, Orientation, VoltageCommand, ZeroLength};
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, Element, FallbackPolicy, Integrator, NodeIdx, NodeTag,
    Numberer, Rayleigh, TimeSeries, UniaxialMaterial,
};
use seisfe_materials::{BoucWen, Steel01, Viscous};
use seisfe_motions::{data::data_path, read_record, GroundMotion};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::substructure::{
    AccelIteration, AlphaOsCoordinator, DeviceSubstructure, FeSubstructure, Interface,
    MappedElement,
};
use seisfe_solvers::{KrylovNewton, Newton, NewtonLineSearch, NormTest};

/// Floor masses (kg), bottom up.
pub const FLOOR_MASS: [f64; 3] = [20.0; 3];
/// Mass of the base slab above the isolators (kg).
pub const BASE_MASS: f64 = 20.0;
/// Story stiffnesses (N/m), bottom up.
pub const STORY_K: [f64; 3] = [45.0e3, 40.0e3, 35.0e3];
/// Yield drift of every story (m).
pub const YIELD_DRIFT: f64 = 0.005;
/// Post-yield stiffness ratio of the stories.
pub const POST_YIELD: f64 = 0.05;
/// Damping ratio (mass proportional) at the first fixed-base mode.
pub const ZETA: f64 = 0.02;
/// The nonlinear damper of Table 2.1: `c` (N (s/m)^alpha) and `alpha`.
pub const DAMPER: (f64, f64) = (300.0, 0.5);
/// The Bouc-Wen isolator of Table 2.1 (Wen 1976): `K, alpha, Dy, gamma, beta, n, A`.
pub const ISOLATOR: [f64; 7] = [131.35, 0.1, 0.25, 0.5, 0.5, 20.0, 1.0];
/// Constant command voltage of the MR damper (V).
pub const MR_VOLTS: f64 = 0.0;
/// The record of Fig. 2.4-2.7: El Centro 1940 N-S, Peknold version.
pub const RECORD: &str = "elCentro.AT2";

/// The frame's and the devices' parameters, with the defaults of the module's constants
/// (Table 2.1 devices on the substitute frame). Units N, m, kg, s.
#[derive(Clone, Debug, PartialEq)]
pub struct Hit3Params {
    /// Floor masses (kg), bottom up.
    pub floor_mass: [f64; 3],
    /// Mass of the base slab above the isolators (kg).
    pub base_mass: f64,
    /// Story stiffnesses (N/m), bottom up.
    pub story_k: [f64; 3],
    /// Yield drift of every story (m).
    pub yield_drift: f64,
    /// Post-yield stiffness ratio of the stories.
    pub post_yield: f64,
    /// Damping ratio (mass proportional) at the first fixed-base mode.
    pub zeta: f64,
    /// The nonlinear damper: `c` (N (s/m)^alpha) and `alpha`.
    pub damper: (f64, f64),
    /// The Bouc-Wen isolator: `K, alpha, Dy, gamma, beta, n, A`.
    pub isolator: [f64; 7],
    /// Constant command voltage of the MR damper (V).
    pub mr_volts: f64,
}

impl Default for Hit3Params {
    fn default() -> Self {
        Self {
            floor_mass: FLOOR_MASS,
            base_mass: BASE_MASS,
            story_k: STORY_K,
            yield_drift: YIELD_DRIFT,
            post_yield: POST_YIELD,
            zeta: ZETA,
            damper: DAMPER,
            isolator: ISOLATOR,
            mr_volts: MR_VOLTS,
        }
    }
}

/// The four strategies of Fig. 2.3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// (a) Bouc-Wen isolators below a base slab (Fig. 2.4).
    Isolation,
    /// (b) an MR damper between the first floor and the fixed outside frame (Fig. 2.5).
    MrDamper,
    /// (c) nonlinear viscous dampers in every story (Fig. 2.6).
    ViscousDampers,
    /// (d) isolation plus a nonlinear damper between the first floor and the outside frame
    /// (Fig. 2.7).
    IsolationDamper,
}

impl Strategy {
    /// Whether the frame sits on isolators (a base level DOF).
    pub fn isolated(self) -> bool {
        matches!(self, Self::Isolation | Self::IsolationDamper)
    }
    /// Number of levels with a DOF (floors, plus the base if isolated).
    pub fn levels(self) -> usize {
        if self.isolated() {
            4
        } else {
            3
        }
    }
}

const GROUND: NodeTag = NodeTag(0);
const BASE: NodeTag = NodeTag(4);

/// Node of level `l`: 0..3 the floors bottom up, 3 the base slab (isolated only).
fn level_node(l: usize) -> NodeTag {
    if l < 3 {
        NodeTag(l as u32 + 1)
    } else {
        BASE
    }
}

/// Effective DOF of a node (`None` for the ground).
fn dof_of(tag: NodeTag) -> Option<usize> {
    match tag.0 {
        0 => None,
        4 => Some(3),
        k => Some(k as usize - 1),
    }
}

#[derive(Clone, Copy, Debug)]
enum Kind {
    Story(usize),
    Isolator,
    Viscous,
    Mr,
}

fn element(p: &Hit3Params, kind: Kind, nodes: &[NodeIdx]) -> Result<Box<dyn Element>, Error> {
    let coords: [&[f64]; 2] = [&[0.0], &[0.0]];
    let spring = |m: Box<dyn UniaxialMaterial>| {
        let e = ZeroLength::new(nodes, &coords, 1, 1, vec![m], &[1], Orientation::default())?;
        Ok::<Box<dyn Element>, Error>(Box::new(e))
    };
    match kind {
        Kind::Story(s) => spring(Box::new(Steel01::new(
            p.story_k[s] * p.yield_drift,
            p.story_k[s],
            p.post_yield,
        )?)),
        Kind::Isolator => {
            let [k, a, dy, g, b, n, aa] = p.isolator;
            spring(Box::new(BoucWen::new(k, a, dy, g, b, n, aa)?))
        }
        Kind::Viscous => spring(Box::new(Viscous::new(p.damper.0, p.damper.1)?)),
        Kind::Mr => {
            let v = VoltageCommand::new(p.mr_volts);
            let o = Orientation::default();
            let e = MrDamper::new(nodes, &coords, 1, 1, 1, o, mr_params(), v)?;
            Ok(Box::new(e))
        }
    }
}

/// The MR damper: Spencer et al. (1997) in m, without the accumulator preload `k1 x0` (a
/// constant force that would only shift the static position).
pub fn mr_params() -> MrDamperParams {
    MrDamperParams {
        x0: 0.0,
        ..MrDamperParams::spencer_1997().with_length_unit(0.01)
    }
}

/// The frame stories of a strategy, (kind, node i, node j).
fn frame_parts(s: Strategy) -> Vec<(Kind, NodeTag, NodeTag)> {
    let below = if s.isolated() { BASE } else { GROUND };
    vec![
        (Kind::Story(0), below, NodeTag(1)),
        (Kind::Story(1), NodeTag(1), NodeTag(2)),
        (Kind::Story(2), NodeTag(2), NodeTag(3)),
    ]
}

/// The devices of a strategy.
fn device_parts(s: Strategy) -> Vec<(Kind, NodeTag, NodeTag)> {
    match s {
        Strategy::Isolation => vec![(Kind::Isolator, GROUND, BASE)],
        Strategy::MrDamper => vec![(Kind::Mr, GROUND, NodeTag(1))],
        Strategy::ViscousDampers => vec![
            (Kind::Viscous, GROUND, NodeTag(1)),
            (Kind::Viscous, NodeTag(1), NodeTag(2)),
            (Kind::Viscous, NodeTag(2), NodeTag(3)),
        ],
        Strategy::IsolationDamper => vec![
            (Kind::Isolator, GROUND, BASE),
            (Kind::Viscous, GROUND, NodeTag(1)),
        ],
    }
}

/// Lumped mass of each level DOF.
fn masses(p: &Hit3Params, s: Strategy) -> Vec<f64> {
    let mut m = p.floor_mass.to_vec();
    if s.isolated() {
        m.push(p.base_mass);
    }
    m
}

impl Hit3Params {
    /// Mass-proportional coefficient `a0 = 2 zeta w1` at the first fixed-base mode of the
    /// uniform-chain estimate `w1 = 2 sqrt(k/m) sin(pi / 14)` (mean k, m).
    pub fn rayleigh_a0(&self) -> f64 {
        let k = self.story_k.iter().sum::<f64>() / 3.0;
        let m = self.floor_mass.iter().sum::<f64>() / 3.0;
        let w1 = 2.0 * (k / m).sqrt() * (std::f64::consts::PI / 14.0).sin();
        2.0 * self.zeta * w1
    }
}

/// [`Hit3Params::rayleigh_a0`] of the default frame.
pub fn rayleigh_a0() -> f64 {
    Hit3Params::default().rayleigh_a0()
}

/// A domain with the given parts; with masses, damping and the excitation if `whole`.
fn domain(
    p: &Hit3Params,
    s: Strategy,
    parts: &[(Kind, NodeTag, NodeTag)],
    whole: Option<&GroundMotion>,
) -> Result<Domain, Error> {
    let mut d = Domain::new(1, 1)?;
    d.add_node(GROUND, &[0.0])?;
    d.fix(GROUND, &[true])?;
    let m = masses(p, s);
    for (l, &ml) in m.iter().enumerate() {
        d.add_node(level_node(l), &[0.0])?;
        if whole.is_some() {
            d.set_mass(level_node(l), &[ml])?;
        }
    }
    for (k, &(kind, i, j)) in parts.iter().enumerate() {
        let tag = EleTag(k as u32 + 1);
        let (nodes, _) = d.element_nodes(tag, &[i, j])?;
        d.add_element(tag, element(p, kind, &nodes)?)?;
    }
    if let Some(record) = whole {
        d.set_rayleigh(Rayleigh {
            alpha_m: p.rayleigh_a0(),
            ..Rayleigh::default()
        })?;
        d.add_pattern(uniform_excitation(1, 0, record, 1.0)?)?;
    }
    Ok(d)
}

/// Time histories at every step: `t`, drift per level (stories 1-3 then the isolator
/// displacement) and absolute acceleration per level (floors 1-3 then the base).
#[derive(Clone, Debug, Default)]
pub struct History {
    /// Times.
    pub t: Vec<f64>,
    /// `drift[l][k]` of level `l` at step `k` (m).
    pub drift: Vec<Vec<f64>>,
    /// `acc[l][k]` absolute acceleration (m/s^2).
    pub acc: Vec<Vec<f64>>,
}

impl History {
    fn new(levels: usize) -> Self {
        Self {
            t: Vec::new(),
            drift: vec![Vec::new(); levels],
            acc: vec![Vec::new(); levels],
        }
    }
    /// Records displacements `u` (relative, per level) and absolute accelerations.
    fn push(&mut self, s: Strategy, t: f64, u: &[f64], acc: &[f64]) {
        self.t.push(t);
        let base = if s.isolated() { u[3] } else { 0.0 };
        for l in 0..s.levels() {
            let below = match l {
                0 => base,
                3 => 0.0,
                _ => u[l - 1],
            };
            self.drift[l].push(u[l] - below);
            self.acc[l].push(acc[l]);
        }
    }
}

/// Iterations on the acceleration of a partitioned run (1 per step when explicit).
#[derive(Clone, Copy, Debug, Default)]
pub struct Iterations {
    /// Steps.
    pub steps: usize,
    /// Largest count of one step.
    pub most: usize,
    /// Sum over the steps.
    pub total: usize,
}

impl Iterations {
    /// Mean per step.
    pub fn mean(&self) -> f64 {
        self.total as f64 / self.steps.max(1) as f64
    }
}

/// The record (SI units).
pub fn record() -> Result<GroundMotion, Error> {
    Ok(read_record(data_path(&format!(
        "ground_motions/{RECORD}"
    ))?)?)
}

impl Hit3Params {
    /// The monolithic model (frame and devices in one kernel domain) under `record` for
    /// `t_end` with steps `dt`, integrated by `integrator` with Krylov-Newton (as the OpenSees
    /// reference runs of `table2.3` with dampers; the damper tangent is unbounded at v = 0).
    /// Converged on the unbalance (`1e-4` N: 2.5e-6 of the peak story force, 5e-6 m/s^2 of floor acceleration; tighter is not reached where Newton cycles on the `sqrt(v)` damper near `v = 0`): an increment test is fooled at rest, where the
    /// damper tangent `alpha c minVel^(alpha - 1)` makes every Newton increment tiny while the
    /// force is still wrong (with `NormDispIncr 1e-12` the first step's floor-1 acceleration
    /// was off by 5 % of the peak: the failure `fig2.7` had).
    pub fn monolithic(
        &self,
        s: Strategy,
        record: &GroundMotion,
        integrator: Box<dyn Integrator>,
        dt: f64,
        t_end: f64,
    ) -> Result<History, Error> {
        let mut parts = frame_parts(s);
        parts.extend(device_parts(s));
        let mut d = domain(self, s, &parts, Some(record))?;
        let mut an = Analysis::new(
            AnalysisSetup::new(
                integrator,
                Box::new(KrylovNewton::default()),
                Box::new(NormTest::norm_unbalance(1e-4, 100)?),
                Box::new(DenseLu::new()),
            )
            .with_fallbacks(vec![
                Box::new(Newton::default()),
                Box::new(NewtonLineSearch::default()),
            ])
            .with_numberer(Numberer::Plain)
            .with_policy(FallbackPolicy {
                max_halvings: 8,
                ..FallbackPolicy::default()
            }),
        );
        let steps = (t_end / dt).round() as usize;
        let n = s.levels();
        // the consistent start: at rest, relative acceleration -a_g(0) (the record's first
        // sample is not zero)
        let ag0 = ground_acceleration_series(record, 1.0)?.factor(0.0);
        for l in 0..n {
            d.set_node_accel(level_node(l), 0, -ag0)?;
        }
        let mut h = History::new(n);
        let (mut u, mut a) = (vec![0.0; n], vec![0.0; n]);
        for _ in 0..steps {
            an.step(&mut d, dt)?;
            for l in 0..n {
                u[l] = d.node_disp(level_node(l), 0)?;
                a[l] = d.node_accel_total(level_node(l), 0)?;
            }
            h.push(s, d.time(), &u, &a);
        }
        Ok(h)
    }

    /// The partitioned model: the frame as an [`FeSubstructure`] (massless kernel domain, every
    /// level DOF at the interface), the devices as [`DeviceSubstructure`]s (the rate-independent
    /// ones, and the nonlinear viscous dampers apart), masses, damping and the ground force
    /// `-M iota a_g` in the [`AlphaOsCoordinator`] (alpha-OS, `alpha`). With `iteration` other
    /// than [`AccelIteration::Explicit`] the viscous dampers are iterated on the acceleration
    /// (Eq. 2.19-2.24 or Eq. 3.3-3.5), the other parts stay at the predictor. Returns the
    /// history and the iteration counts.
    pub fn partitioned(
        &self,
        s: Strategy,
        record: &GroundMotion,
        alpha: f64,
        iteration: AccelIteration,
        dt: f64,
        t_end: f64,
    ) -> Result<(History, Iterations), Error> {
        let n = s.levels();
        let interface: Vec<(NodeTag, usize)> = (0..n).map(|l| (level_node(l), 0)).collect();
        let frame_domain = domain(self, s, &frame_parts(s), None)?;
        let frame = FeSubstructure::new("frame", frame_domain, &interface)?;
        let (mut devices, mut dampers): (Vec<MappedElement>, Vec<MappedElement>) = (vec![], vec![]);
        for (kind, i, j) in device_parts(s) {
            let e = (
                element(self, kind, &[NodeIdx(0), NodeIdx(1)])?,
                vec![dof_of(i), dof_of(j)],
            );
            if matches!(kind, Kind::Viscous) {
                dampers.push(e);
            } else {
                devices.push(e);
            }
        }
        let m = masses(self, s);
        let mut mass = vec![0.0; n * n];
        for (l, &ml) in m.iter().enumerate() {
            mass[l + n * l] = ml;
        }
        let a0 = self.rayleigh_a0();
        let damping: Vec<f64> = mass.iter().map(|x| x * a0).collect();
        let all: Vec<usize> = (0..n).collect();
        let mut parts = vec![Interface {
            substructure: Box::new(frame),
            dofs: all.clone(),
        }];
        let mut iterated = vec![];
        for (name, set) in [("devices", devices), ("dampers", dampers)] {
            if set.is_empty() {
                continue;
            }
            if name == "dampers" {
                iterated.push(parts.len());
            }
            parts.push(Interface {
                substructure: Box::new(DeviceSubstructure::new(name, n, set)?),
                dofs: all.clone(),
            });
        }
        let mut co = AlphaOsCoordinator::new(alpha, n, mass, damping, parts)?;
        co.set_iteration(iteration, &iterated)?;
        let ag = ground_acceleration_series(record, 1.0)?;
        co.set_initial_acceleration(&vec![-ag.factor(0.0); n])?;
        let steps = (t_end / dt).round() as usize;
        let mut h = History::new(n);
        let mut f = vec![0.0; n];
        let mut acc = vec![0.0; n];
        let mut its = Iterations {
            steps,
            ..Iterations::default()
        };
        for k in 1..=steps {
            let t = k as f64 * dt;
            let g = ag.factor(t);
            for l in 0..n {
                f[l] = -m[l] * g;
            }
            co.step(dt, &f)?;
            its.most = its.most.max(co.last_iterations());
            its.total += co.last_iterations();
            for (x, &a) in acc.iter_mut().zip(co.acceleration()) {
                *x = a + g;
            }
            h.push(s, co.time(), co.displacement(), &acc);
        }
        Ok((h, its))
    }
}

/// [`Hit3Params::monolithic`] of the default frame.
pub fn monolithic(
    s: Strategy,
    record: &GroundMotion,
    integrator: Box<dyn Integrator>,
    dt: f64,
    t_end: f64,
) -> Result<History, Error> {
    Hit3Params::default().monolithic(s, record, integrator, dt, t_end)
}

/// [`Hit3Params::partitioned`] of the default frame.
pub fn partitioned(
    s: Strategy,
    record: &GroundMotion,
    alpha: f64,
    iteration: AccelIteration,
    dt: f64,
    t_end: f64,
) -> Result<(History, Iterations), Error> {
    Hit3Params::default().partitioned(s, record, alpha, iteration, dt, t_end)
}
