//! Helpers that several entries share: the no-motion excitation, comparisons with the analytical rocking block, the passive designs
//! of Table 2.4, the checks of the rocking-wall figures and the runs of the wall-frame building. Entries import from here, never
//! from each other.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use faer::Mat;
use seisfe::kernel::TrigSeries;
use seisfe::models::rocking_wall::Run;
use seisfe::models::shear8_control::{peaks, run_fe, History, Stories};
use seisfe::models::wall_frame::{
    Base, Response as WallFrameResponse, RockingBase, TransientSettings, WallFrame, WallFrameParams,
};
use seisfe::motions::pulses::TypeA;
use seisfe::motions::{Excitation, GroundMotion};
use seisfe::rocking::fe::{FeHistory, RockingPier, SpringModel, TransientOptions};
use seisfe::rocking::flexible::{rock_flexible_from, FlexibleResponse, ImpactLaw, ImpactMechanism};
use seisfe::rocking::rigid::{rock, BlockState, RigidBlock, RockingResponse};
use seisfe::rocking::RockingOptions;
use seisfe_control::{EquivalentAverage, NoniterativeDesign, ShearBuilding};
use serde_json::json;

// --- excitation ----------------------------------------------------------------------------

/// No ground motion.
pub(super) struct Quiet;

impl Excitation for Quiet {
    fn accel(&self, _t: f64) -> f64 {
        0.0
    }
}

// --- the spring model against the analytical block ---------------------------------------

/// The SM of a block and the analytical (Housner) block under the same Type-A pulse.
pub(super) struct SmVsHousner {
    /// The block.
    pub block: RigidBlock,
    /// Its spring model.
    pub sm: SpringModel,
    /// The SM's history.
    pub fe: FeHistory,
    /// The analytical response.
    pub housner: RockingResponse,
}

/// Runs the SM (Newmark, step `dt`) of the block of half-width `b`, half-height `h` and mass
/// `mass`, and the analytical block, under the Type-A pulse `ap`, `tp` for `t_end` seconds.
pub(super) fn sm_vs_housner(
    b: f64,
    h: f64,
    mass: f64,
    ap: f64,
    tp: f64,
    dt: f64,
    t_end: f64,
) -> Result<SmVsHousner, ValidationError> {
    let block = RigidBlock::new(b, h)?;
    let sm = SpringModel::new(block, mass)?;
    let mut model = sm.build()?;
    let fe = model.run(
        Box::new(TrigSeries::new(0.0, tp, tp, ap)?),
        &TransientOptions::new(dt, t_end),
    )?;
    let pulse = TypeA::new(ap, tp)?;
    let housner = rock(
        &block,
        &pulse,
        &BlockState::at_rest(0.0),
        &RockingOptions::new(t_end).with_breakpoints(&[tp]),
    )?;
    Ok(SmVsHousner {
        block,
        sm,
        fe,
        housner,
    })
}

// --- the passive designs of Table 2.4 ------------------------------------------------------

pub(super) const PASSIVE_DRIFT: [f64; 8] = [2.33, 2.11, 2.08, 1.87, 1.68, 1.46, 1.11, 0.55];

pub(super) const PASSIVE_ACC: [f64; 8] = [2.88, 2.55, 2.73, 3.01, 3.35, 3.74, 4.11, 4.29];

/// Table 2.4, passive control SMC.
pub(super) const SMC_ROW: [f64; 8] = [13.3, 9.6, 5.1, 8.5, 9.9, 8.9, 7.7, 5.4];

/// Table 2.4, hybrid genetic (Xie et al. 2018).
pub(super) const GENETIC_ROW: [f64; 8] = [12.4, 9.7, 7.9, 7.1, 6.5, 6.4, 8.3, 8.0];

/// Upper bound of `c_d` (kN (s/m)^0.5).
const C_MAX: f64 = 50_000.0;

/// The passive case of Table 2.3: `c_d = 20 MN(s/m)^0.5` per story, as printed.
const TABLE_2_3_C: f64 = 20_000.0;

/// The factor between the dissertation's damper coefficients and ours (`c_ours =
/// c_printed / factor`).
#[derive(Clone, Copy, Debug)]
pub(super) struct DamperScale {
    /// `c_printed / c_ours`.
    pub factor: f64,
    /// RMS relative misfit of the peak drifts and accelerations of the passive run with
    /// `20 MN / factor` per story against Table 2.3 columns (3) and (7).
    pub misfit: f64,
}

/// RMS relative misfit of the passive run with `c` per story against Table 2.3 (3), (7).
fn table_2_3_misfit(motion: &GroundMotion, c: f64) -> Result<f64, ValidationError> {
    let dt = motion.dt();
    let steps = (motion.duration() / dt).round() as usize;
    let h = run_fe(
        motion,
        dt,
        steps,
        &Stories::nominal(),
        None,
        Some((&[c; 8], 0.5)),
    )?;
    let drift_cm = peaks(&h.drift)
        .iter()
        .map(|d| 100.0 * d)
        .collect::<Vec<_>>();
    let sq = |ours: &[f64], table: &[f64]| -> f64 {
        ours.iter()
            .zip(table)
            .map(|(o, t)| ((o - t) / t).powi(2))
            .sum()
    };
    let total = sq(&drift_cm, &PASSIVE_DRIFT) + sq(&peaks(&h.acc), &PASSIVE_ACC);
    Ok((total / 16.0).sqrt())
}

/// The dissertation's damper-coefficient scale, fitted to its own passive case: the factor
/// `f` in `[1, 8]` for which dampers `20 MN(s/m)^0.5 / f` per story reproduce the peak
/// drifts and accelerations of Table 2.3 columns (3) and (7) best (least RMS relative
/// misfit, golden-section search to `0.01` in `f`). Independent of Table 2.4.
pub(super) fn damper_scale(motion: &GroundMotion) -> Result<DamperScale, ValidationError> {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let misfit = |f: f64| table_2_3_misfit(motion, TABLE_2_3_C / f);
    let (mut a, mut b) = (1.0f64, 8.0f64);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (misfit(x1)?, misfit(x2)?);
    while b - a > 0.01 {
        if f1 < f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - g * (b - a);
            f1 = misfit(x1)?;
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (b - a);
            f2 = misfit(x2)?;
        }
    }
    let factor = 0.5 * (a + b);
    Ok(DamperScale {
        factor,
        misfit: misfit(factor)?,
    })
}

fn design_problem() -> Result<NoniterativeDesign, ValidationError> {
    let bld = ShearBuilding::table_2_2();
    let t_d = bld.drift_matrix();
    let h = t_d.transpose().to_owned();
    // beta = 1 (no weakening): no T_s columns, Err = -H U - F_d
    let t_s = Mat::<f64>::zeros(bld.n(), 0);
    Ok(NoniterativeDesign::new(
        h.as_ref(),
        t_s.as_ref(),
        t_d.as_ref(),
        0.5,
    )?)
}

/// The noniterative design (Eq. 2.41-2.49, `beta = 1`, `W = I`) from an active run, with
/// the error in DOF space (Eq. 2.41 as printed: `H = T_s^T` maps the story actuators to
/// the floors, the damper forces enter as `T_d^T f_d`).
pub(super) fn noniterative(h: &History, dt: f64) -> Result<Vec<f64>, ValidationError> {
    let mut d = design_problem()?;
    let last = h.t.len() - 1;
    for k in 0..=last {
        let w = if k == 0 || k == last { dt / 2.0 } else { dt };
        d.add_sample(w, &h.control[k], &[], &h.vel[k], None)?;
    }
    Ok(d.solve((&[], &[]), (&[0.0; 8], &[C_MAX; 8]))?.c_d)
}

/// The same design with the error in story (actuator) space, `Err = -U - diag(c_d) |v_s|^a
/// sgn v_s` over the story velocities `v_s = T_d x'` (`H = T_d = I`): each damper fitted
/// to its own story's actuator force.
pub(super) fn noniterative_story(h: &History, dt: f64) -> Result<Vec<f64>, ValidationError> {
    let eye = Mat::<f64>::identity(8, 8);
    let t_s = Mat::<f64>::zeros(8, 0);
    let mut d = NoniterativeDesign::new(eye.as_ref(), t_s.as_ref(), eye.as_ref(), 0.5)?;
    let t_d = ShearBuilding::table_2_2().drift_matrix();
    let last = h.t.len() - 1;
    for k in 0..=last {
        let w = if k == 0 || k == last { dt / 2.0 } else { dt };
        let v: Vec<f64> = (0..8)
            .map(|i| (0..8).map(|j| t_d[(i, j)] * h.vel[k][j]).sum())
            .collect();
        d.add_sample(w, &h.control[k], &[], &v, None)?;
    }
    Ok(d.solve((&[], &[]), (&[0.0; 8], &[C_MAX; 8]))?.c_d)
}

/// The equivalent-average design (Eq. 2.50-2.51) over `window` (s).
pub(super) fn average(h: &History, window: (f64, f64)) -> Result<Vec<f64>, ValidationError> {
    let d = design_problem()?;
    let mut avg = EquivalentAverage::new(8, window)?;
    for k in 0..h.t.len() {
        avg.add_sample(&d, h.t[k], &h.control[k], &[], &h.vel[k])?;
    }
    Ok(avg.solve(&[0.0; 8], &[C_MAX; 8])?)
}

/// kN (s/m)^0.5 to MN (s/m)^0.5.
pub(super) fn mn(c: &[f64]) -> Vec<f64> {
    c.iter().map(|x| x / 1000.0).collect()
}

// --- the rocking wall against the analytical block (fig5.6-fig5.15) -----------------------

/// An FE history compared with the analytical block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct VsHousner {
    /// FE peak / analytical peak.
    pub peak_ratio: f64,
    /// max |θ - θ_H| up to `t_window` / analytical peak.
    pub window_error: f64,
    /// The window (s): up to the analytical block's peak.
    pub t_window: f64,
    /// max |θ - θ_H| over the whole run / analytical peak.
    pub whole_error: f64,
    /// First time `|θ| > 0.1 α`: FE and analytical (s; infinite if never).
    pub onset: (f64, f64),
}

/// First time `|θ| > 0.1 α` (infinite if never).
fn onset(t: &[f64], theta: &[f64], alpha: f64) -> f64 {
    t.iter()
        .zip(theta)
        .find(|(_, x)| x.abs() > 0.1 * alpha)
        .map_or(f64::INFINITY, |(&t, _)| t)
}

/// Compares `h` with `an` at the FE steps that coincide with the analytical samples.
pub(super) fn vs_housner(h: &FeHistory, an: &RockingResponse) -> VsHousner {
    let (an_peak, t_window) = an.peak();
    let dt_h = an.t[1] - an.t[0];
    let pairs: Vec<(f64, f64, f64)> = h
        .t
        .iter()
        .zip(&h.theta)
        .filter_map(|(&t, &a)| {
            let k = (t / dt_h).round() as usize;
            ((t - k as f64 * dt_h).abs() < 1e-9 && k < an.theta.len()).then(|| (t, a, an.theta[k]))
        })
        .collect();
    let error = |upto: f64| {
        pairs
            .iter()
            .filter(|p| p.0 <= upto)
            .fold(0.0f64, |e, p| e.max((p.1 - p.2).abs()))
            / an_peak
    };
    VsHousner {
        peak_ratio: h.peak() / an_peak,
        window_error: error(t_window),
        t_window,
        whole_error: error(f64::INFINITY),
        onset: (
            onset(&h.t, &h.theta, an.alpha),
            onset(&an.t, &an.theta, an.alpha),
        ),
    }
}

/// The analytical block's rotation / α, every 20 ms, as a plot line.
pub(super) fn housner_line(plot: Plot, an: &RockingResponse) -> Plot {
    let pts =
        an.t.iter()
            .zip(&an.theta)
            .step_by(4)
            .map(|(&t, &x)| (t, x / an.alpha))
            .collect();
    plot.line("analytical rigid block", pts)
}

/// An FE rotation history / α, every 20 ms, as a plot line.
pub(super) fn fe_line(plot: Plot, label: &str, h: &FeHistory, alpha: f64) -> Plot {
    let k = ((0.02 / (h.t[1] - h.t[0])).round() as usize).max(1);
    let pts =
        h.t.iter()
            .zip(&h.theta)
            .step_by(k)
            .map(|(&t, &x)| (t, x / alpha))
            .collect();
    plot.line(label, pts)
}

/// An entry's run function.
/// The largest `|x|` of `values` (0 for none).
pub(super) fn abs_max(values: impl IntoIterator<Item = f64>) -> f64 {
    values.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

pub(super) type RunFn = fn(&RunOptions) -> Result<Outcome, ValidationError>;

/// The entry `id` of a rigid / flexible pair of wall figures: `rigid` (its id, title and
/// run; in the quick tests) when `id` is the rigid one's, else `flexible` (title, run).
pub(super) fn pair_entry(
    id: &'static str,
    rigid: (&'static str, &'static str, RunFn),
    flexible: (&'static str, RunFn),
) -> Entry {
    let (title, run) = if id == rigid.0 {
        (rigid.1, rigid.2)
    } else {
        flexible
    };
    Entry {
        id,
        title,
        status: Status::Substitute,
        quick_in_tests: id == rigid.0,
        run,
    }
}

/// Tolerance of the history up to the analytical peak, relative to the peak.
pub(super) const WINDOW_TOL: f64 = 0.3;

/// Tolerance of the peak, relative to the analytical peak.
pub(super) const PEAK_TOL: f64 = 0.15;

/// The onset of rocking: first `|θ| > 0.1 α` within 0.05 s of the analytical block's.
pub(super) fn onset_check(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    checks.push(Check::abs(
        format!("{label}: onset of rocking (first |theta| > 0.1 alpha) vs analytical"),
        c.onset.0,
        c.onset.1,
        0.05,
        "s",
    ));
}

/// The history up to the analytical peak ([`WINDOW_TOL`]) and the peak ([`PEAK_TOL`]),
/// relative to the analytical peak.
pub(super) fn peak_checks(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    window_check(checks, label, c);
    peak_check(checks, label, c);
}

/// The history up to the analytical peak within [`WINDOW_TOL`] of it.
pub(super) fn window_check(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    checks.push(Check::at_most(
        format!(
            "{label}: max |theta - theta_analytical| up to the analytical peak ({:.2} s) / analytical peak",
            c.t_window
        ),
        c.window_error,
        WINDOW_TOL,
        "-",
    ));
}

/// The peak within [`PEAK_TOL`] of the analytical peak.
pub(super) fn peak_check(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    checks.push(Check::abs(
        format!("{label}: peak / analytical peak"),
        c.peak_ratio,
        1.0,
        PEAK_TOL,
        "-",
    ));
}

/// A table row of one run.
pub(super) fn row(
    r: &Run,
    h: &seisfe::rocking::fe::FeHistory,
    c: &VsHousner,
    alpha: f64,
) -> serde_json::Value {
    json!({
        "run": r.label(),
        "peak_over_alpha": h.peak() / alpha,
        "overturned": h.peak() > alpha,
        "peak_vs_analytical": c.peak_ratio,
        "error_up_to_analytical_peak": c.window_error,
        "onset_s": c.onset.0,
        "whole_record_error": c.whole_error,
        "iterations_mean": h.iterations.iter().sum::<usize>() as f64 / (h.iterations.len() - 1).max(1) as f64,
    })
}

/// The inputs every wall entry reports.
pub(super) fn inputs(t_end: f64, quick: bool) -> serde_json::Value {
    json!({
        "units": "kip, in, s",
        "wall": "9 stories x 144 in (108 ft), 240 x 18 in (Fig. 5.3), free-standing, 1 element per story",
        "rigid": "elastic corotational beams, E_b = 30e7 ksi, A = 4320 in^2, I = 18 x 240^3 / 12 in^4",
        "flexible": "forceBeamColumn Lobatto 5, Corotational, the fiber + shear-spring section of fig5.4 (Tables 5.1-5.2)",
        "mass_choice": "240 kip per floor, 2160 kip spread as a uniform block (m/9 per floor node, half at base and roof); g = 9.81 m/s^2 = 386.22 in/s^2",
        "record": "H-E12140.AT2 (El Centro Array #12, 140) x 5",
        "analytical": "rigid block 2b x 2h = 240 x 1296 in, Housner impacts r = 1 - 1.5 sin^2 alpha (tan alpha = 0.185)",
        "sm": "ElasticBilin(My/1e-5, 0, 1e-5) + Viscous(c of Eq. 4.31), dI = 4/3 m R^2 sin^2 alpha",
        "drb": "101 ENT(E_f) fibers over 240 x 18 in, dI = 1/3 m R^2 sin^2 alpha",
        "augmented_drb": "DRB (E_f = 30e9) on a massless slab on Gazetas springs/dashpots, rho = 2.5 t/m^3, Vs = 1000 m/s, nu = 0.3 (our choice), dt = 0.5 ms (100 steps per vertical period of the wall on the support)",
        "impact": "two ZeroLengthImpactRocking (one per pivot), r = 0.9, Cp = 850 k-in/(rad s), thetadot_min = 0.01 (our choice, fig4.36's; 0.1 as sensitivity), m_r = m at h = 648 in (the element's point-mass E_ini), rotational spring My = m g b, dI = 4/3 m b^2, Newmark gamma = 1 (our choice)",
        "newmark_beta": "(gamma + 1/2)^2 / 4",
        "duration_s": t_end,
        "quick": quick,
    })
}

// --- the 9-story wall-frame building of Section 5.4 (fig5.20-fig5.29, table5.6) ----------

/// The fixed-base and the rocking building under one motion.
pub(super) struct WallFramePair {
    /// Fixed base.
    pub fixed: WallFrameResponse,
    /// Free to rock.
    pub rocking: WallFrameResponse,
    /// Periods of the first modes of the fixed-base model (s).
    pub periods: Vec<f64>,
    /// Wall time of the two analyses (s, run side by side).
    pub seconds: f64,
}

/// The wall-frame's parameters with a fixed or a rocking base (the defaults of
/// [`WallFrameParams`], `RockingBase::default()`).
pub(super) fn wall_frame_params(rocking: bool) -> WallFrameParams {
    WallFrameParams {
        base: if rocking {
            Base::Rocking(RockingBase::default())
        } else {
            Base::Fixed
        },
        ..WallFrameParams::default()
    }
}

/// Builds and runs one base condition.
pub(super) fn wall_frame_run(
    rocking: bool,
    motion: &GroundMotion,
    scale: f64,
    settings: &TransientSettings,
) -> Result<(WallFrameResponse, Vec<f64>), ValidationError> {
    let mut model = WallFrame::build(&wall_frame_params(rocking))?;
    let r = model.run(motion, scale, settings)?;
    Ok((r, model.periods))
}

/// A rayon pool of its own for an ensemble of wall-frame analyses, one thread per core: the
/// models' eigen analysis hands work to the global pool (faer), which must stay free while
/// the ensemble's threads wait for it.
pub(super) fn ensemble_pool() -> Result<rayon::ThreadPool, ValidationError> {
    let n = std::thread::available_parallelism().map_or(1, |n| n.get());
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .map_err(|e| ValidationError::Other(format!("ensemble thread pool: {e}")))
}

/// Both base conditions under `motion` x `scale`, side by side ([`ensemble_pool`]).
pub(super) fn wall_frame_pair(
    motion: &GroundMotion,
    scale: f64,
    settings: &TransientSettings,
) -> Result<WallFramePair, ValidationError> {
    let start = std::time::Instant::now();
    let (fixed, rocking) = ensemble_pool()?.join(
        || wall_frame_run(false, motion, scale, settings),
        || wall_frame_run(true, motion, scale, settings),
    );
    let (fixed, periods) = fixed?;
    Ok(WallFramePair {
        fixed,
        rocking: rocking?.0,
        periods,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The inputs every wall-frame entry reports: every choice the text leaves open.
pub(super) fn wall_frame_inputs() -> serde_json::Value {
    let p = WallFrameParams::default();
    let rb = RockingBase::default();
    let member = |m: &seisfe::models::wall_frame::RcMember| {
        format!(
            "{} x {} in (width x depth), {} bars {:?} (count, offset from centre in), cover {} in to bar centres, {} core fiber layers; As = {:.2} in^2 ({:.2} %)",
            m.b,
            m.h,
            match m.bar {
                seisfe::models::wall_frame::Bar::No6 => "#6",
                seisfe::models::wall_frame::Bar::No8 => "#8",
            },
            m.layers,
            m.cover,
            m.core_fibers,
            m.steel_area(),
            100.0 * m.steel_area() / m.gross_area()
        )
    };
    json!({
        "units": "kip, in, s",
        "geometry": format!("9 stories x {} in; SMF of {} bays x {} in (columns at x = 0..{}); wall centreline at x = -{} in (our layout: beside the first column line, Fig. 5.19)", p.story_height, p.bays, p.bay, p.bay * p.bays as f64, p.link_length),
        "link": format!("per floor an elastic truss pinned to the wall node and the first column's node, E = 29000 ksi, A = {} in^2 (our choice: horizontal force only, lets the wall uplift)", p.link_area),
        "wall": format!("the Section 5.3 wall (wall9 section: BE 36 in, confined core, #5 web bars at 12 in, Eq. 5.1 shear spring) with {} in^2 at each of the 10 boundary-bar positions (A.3: 30 #11 per boundary element); forceBeamColumn Lobatto {}, PDelta, 1 per story", p.wall_boundary_bar_area, p.wall_points),
        "beams": member(&p.beam),
        "exterior_columns": member(&p.exterior_column),
        "interior_columns": member(&p.interior_column),
        "frame_elements": format!("forceBeamColumn Lobatto {}, beams Linear, columns PDelta; rigid beam-column joints", p.frame_points),
        "member_design": "our design (Figs. 5.17-5.18 are not in the text): axial strength phi Pn,max >= 1.2 D + 1.6 L (interior 1159 kip vs 2132 kip, exterior 607 vs 1572), strong column / weak beam (sum Mnc > 1.2 sum Mnb), ASCE 7 drift Cd delta_e <= 2 % under A.3's equivalent lateral forces with C_s from the computed period (12.8.6.2; 1.97 %, models crate test); beams 24 in deep instead of A.3's 20 in (which miss the drift limit by 4 %)",
        "materials": "Tables 5.3-5.4: Steel02 #6 (65, 29000, 0.01, 16), #8 (65, 29000, 0.01, 17), #11 (70, 29000, 0.01, 18), #5 (65, 29000, 0.01, 15), cR1 0.925, cR2 0.15; Concrete02 confined (-7.5, -0.00372, -1.5, -0.0186, 0.1, 0.5, 416.667), unconfined (-5, -0.00248, -1, -0.00496, 0.1, 0.5, 416.667)",
        "gravity": format!("wall per floor: D = {:.1} kip (A.3: 2841 / 9), L = {} kip (23.1 psf reduced); columns: D = 135 psf and L = 50 psf reduced by ASCE 7 4.8.1 (K_LL = 4) on {} ft x half a bay each side; analysis load D + {} L as nodal loads; mass D / g at the floor nodes (our choice of the columns' tributary and of the combination)", p.wall_dead, p.wall_live, p.tributary_width_ft, p.live_factor),
        "rocking_base": format!("two ZeroLengthImpactRocking (one per pivot), r = {} (text 0.8-0.9), Cp = {} k-in/(rad s) (text 850-1500), thetadot_min = {} rad/s (our choice), m_r = wall mass sum D / g at h = 648 in, b = 120 in; rotational spring ElasticBilin(W b / theta_y, 0, theta_y = {}), W = wall gravity load; dI_o = 4/3 m b^2 over the wall nodes (Section 5.3's impact model)", rb.r, rb.cp, rb.thetadot_min, rb.theta_y),
        "damping": "Rayleigh 5 % in modes 1 and 9 of each model (mass + initial stiffness; springs, links and impact elements take none)",
        "analysis": "Newmark average acceleration, Newton, NormDispIncr 1e-6 in (fallbacks KrylovNewton, NewtonLineSearch, 4 halvings)",
        "outputs": "exterior column = the far column line (x = 1200 in), interior = the middle line (x = 600 in); drift of the rocking model = story drift ratio minus the rocking rotation theta (Fig. 5.27); column base shear = sum over the five first-story columns; wall base moment and curvature at the first integration point of the first wall element",
    })
}

// --- the rigid Chen pier in free rocking, in closed form (fig4.10, fig4.28) ---------------

/// A rigid pier of point masses: the deck `m` at height `h` over the footing centre, the
/// footing `m_b` at its centre, on a footing of half-width `b`; released from rest at
/// `θ0` it rocks on the corners. Conservation of energy between impacts and of angular
/// momentum about the new corner at an impact (Housner 1963) give the whole free rocking
/// in closed form, independently of the ODE and FE solvers.
#[derive(Clone, Copy, Debug)]
pub(super) struct RigidPier {
    /// Deck mass.
    pub m: f64,
    /// Footing mass.
    pub m_b: f64,
    /// Deck height over the footing.
    pub h: f64,
    /// Footing half-width.
    pub b: f64,
    /// Gravity.
    pub g: f64,
}

impl RigidPier {
    /// The rigid counterpart of an FE / analytical pier.
    pub fn of(p: &RockingPier) -> Self {
        Self {
            m: p.m,
            m_b: p.m_b,
            h: p.height,
            b: p.b,
            g: p.g,
        }
    }

    /// Moment of inertia about a corner, `m (h² + b²) + m_b b²`.
    pub fn inertia(&self) -> f64 {
        self.m * (self.h * self.h + self.b * self.b) + self.m_b * self.b * self.b
    }

    /// Potential energy at the rotation `θ >= 0` (heights over the pivot).
    fn potential(&self, theta: f64) -> f64 {
        let (s, c) = theta.sin_cos();
        self.g * (self.m * (self.b * s + self.h * c) + self.m_b * self.b * s)
    }

    /// Angular velocity after / before an impact: angular momentum about the new corner,
    /// `(m (h² - b²) - m_b b²) / I_o`.
    pub fn restitution(&self) -> f64 {
        (self.m * (self.h * self.h - self.b * self.b) - self.m_b * self.b * self.b) / self.inertia()
    }

    /// Time to fall from rest at `θ0 > 0` to `θ = 0`: `∫ dθ / θ'` with
    /// `I_o θ'² / 2 = V(θ0) - V(θ)`, by the midpoint rule in `s` (`θ = θ0 (1 - s²)`, which
    /// removes the inverse-square-root end singularity).
    pub fn fall_time(&self, theta0: f64) -> f64 {
        let n = 4000;
        let io = self.inertia();
        let v0 = self.potential(theta0);
        (0..n)
            .map(|k| {
                let s = (k as f64 + 0.5) / n as f64;
                let th = theta0 * (1.0 - s * s);
                let w = (2.0 * (v0 - self.potential(th)) / io).sqrt();
                2.0 * theta0 * s / w / n as f64
            })
            .sum()
    }

    /// The peak after an impact from the peak `theta`: the kinetic energy `r² (V(θ) - V(0))`
    /// lifts it to `θ1` with `V(θ1) - V(0)` equal to it (bisection to 1e-14).
    pub fn next_peak(&self, theta: f64) -> f64 {
        let e = self.restitution().powi(2) * (self.potential(theta) - self.potential(0.0));
        let (mut lo, mut hi) = (0.0, theta);
        while hi - lo > 1e-14 {
            let mid = 0.5 * (lo + hi);
            if self.potential(mid) - self.potential(0.0) < e {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The first `n` impacts of free rocking from rest at `θ0`: `(time, peak after it)`.
    pub fn impacts(&self, theta0: f64, n: usize) -> Vec<(f64, f64)> {
        let (mut t, mut peak) = (self.fall_time(theta0), theta0);
        let mut out = Vec::new();
        for _ in 0..n {
            peak = self.next_peak(peak);
            out.push((t, peak));
            t += 2.0 * self.fall_time(peak);
        }
        out
    }
}

/// The Chen (2017) pier ([`RockingPier::chen2017`]) with the column frequency `freq` (Hz).
pub(super) fn chen_pier(freq: f64) -> RockingPier {
    RockingPier {
        freq,
        ..RockingPier::chen2017()
    }
}

/// Free rocking of the analytical model of `pier` (full-contact impacts, Eq. 4.22)
/// released from rest at `theta0`, for `t_end`, sampled every millisecond.
pub(super) fn free_rocking(
    pier: &RockingPier,
    theta0: f64,
    t_end: f64,
) -> Result<FlexibleResponse, ValidationError> {
    let col = pier.analytical()?;
    let mut opts = RockingOptions::new(t_end);
    opts.output_dt = 1e-3;
    Ok(rock_flexible_from(
        &col,
        ImpactLaw::Mechanism(ImpactMechanism::FullContact),
        &Quiet,
        theta0,
        &opts,
    )?)
}

/// Impacts of a rotation history (changes of sign of `θ`, through an exact zero or
/// linearly interpolated; a change within `min_gap` of the last one is the same impact
/// rebounding) and the peak `|θ|` of the excursion after each: `(time, peak)`.
pub(super) fn impacts_of(t: &[f64], theta: &[f64], min_gap: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut last: Option<(f64, f64)> = None; // the last nonzero sample
    let mut zero_at: Option<f64> = None; // the first exact zero after it
    for (&tk, &x) in t.iter().zip(theta) {
        if x == 0.0 {
            zero_at = zero_at.or(Some(tk));
            continue;
        }
        if let Some((tp, xp)) = last {
            if (xp > 0.0) != (x > 0.0) {
                let tc = zero_at.unwrap_or(tp + (tk - tp) * xp / (xp - x));
                if out.last().is_none_or(|l| tc - l.0 > min_gap) {
                    out.push((tc, 0.0));
                }
            }
        }
        if let Some(l) = out.last_mut() {
            l.1 = l.1.max(x.abs());
        }
        last = Some((tk, x));
        zero_at = None;
    }
    out
}
