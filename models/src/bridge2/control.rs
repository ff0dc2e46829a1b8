//! The controllers' design model (the bearings linearised) and the LQR and SMC of Section 3.3.1.

use super::*;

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
pub fn state_space(case: &Case) -> Result<(StateSpace, StateSpace, Mat<f64>), Error> {
    let mut d = model(&Case {
        dampers: false,
        active: None,
        ..case.clone()
    })?;
    let mut dofs = effective_dofs();
    dofs.extend(SUPPORTS.iter().map(|&(n, k)| (NodeTag(n), k)));
    let cm = CondensedModel::from_domain(&mut d, &dofs)?;
    let n = N_EFF;
    let k_ss = cm.stiffness.submatrix(0, 0, n, n).to_owned();
    let k_sg = cm.stiffness.submatrix(0, n, n, 6).to_owned();
    let r = quasi_static_influence(k_ss.as_ref(), k_sg.as_ref())?;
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
            case.geometry.ssi.1
        } else {
            0.0
        };
        a1 * k_ss[(i, j)] + ssi
    });
    // the hysteretic damping of the linearised bearings, location totals
    let cb = equivalent_bearing_damping(&case.geometry, &case.bearings);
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
    };
    Ok((build(&Mat::zeros(n, n))?, build(&c)?, r))
}

/// Viscous damping per location (kN s/m) equivalent to the hysteresis of the bearings of a
/// design model (`Bearings::Epp(k_sec, d_y)`, secant at `d =` [`DESIGN_BEARING_DISPLACEMENT`]):
/// the loop of amplitude `d` dissipates `W_D = 4 F_y (d - d_y)`, `F_y = k_sec d`, and
/// Eq. 3.11 at the secant isolation frequency `Omega = sqrt(10 k_sec / m_deck)` gives
/// `c = 4 W_D / (pi Omega (2 d)^2) = 4 k_sec (d - d_y) / (pi Omega d)` per bearing. Without it the design
/// model sees an isolation mode with 0.2 % damping and the LQR adds damping force that the
/// yielding bearings already provide. Zero for linear bearings. (10 bearings and the deck
/// mass `m_deck` are those of `geometry`.)
pub fn equivalent_bearing_damping(geometry: &Geometry, bearings: &Bearings) -> [f64; 3] {
    let Bearings::Epp(k_sec, dy) = *bearings else {
        return [0.0; 3];
    };
    let d = DESIGN_BEARING_DISPLACEMENT.max(dy);
    let n = geometry.bearings();
    let omega = (n as f64 * k_sec / geometry.deck_mass()).sqrt();
    let per = 4.0 * k_sec * (d - dy) / (std::f64::consts::PI * omega * d);
    [0, 1, 2].map(|l| per * geometry.count[l] as f64)
}

/// Bearing deformations of the dynamic state: rows `[dir][loc]` (6 x 13).
pub(super) fn bearing_map() -> Mat<f64> {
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

pub(super) fn controller(
    ss: &StateSpace,
    design: &StateSpace,
    active: Active,
    geometry: &Geometry,
) -> Result<Box<dyn Controller>, Error> {
    let count = |c: usize| geometry.count[c % 3] as f64;
    Ok(match active {
        Active::Lqr { q_d, r: r_w } => {
            let ta = Mat::from_fn(2, N_EFF, |row, i| f64::from(u8::from(i == 5 * row + 1)));
            let out = OutputMap::stack(&[
                OutputMap::total_acceleration(design, ta.as_ref())?,
                OutputMap::displacements(design, bearing_map().as_ref())?,
            ])?;
            // one weight per bearing and per actuator: a location of n bearings weighs n q_d
            // on its deformation and 1/n on its (n times larger) lumped force
            let q = Mat::from_fn(8, 8, |i, j| match (i == j, i < 2) {
                (false, _) => 0.0,
                (true, true) => LQR_Q.0,
                (true, false) => q_d * count(i - 2),
            });
            let rw = Mat::from_fn(6, 6, |i, j| if i == j { r_w / count(i) } else { 0.0 });
            let design = LqrDesign::output_weighted(design, &out, q.as_ref(), rw.as_ref())?;
            Box::new(LqrController::new(ss, &design)?)
        }
        Active::Smc {
            scale,
            alpha,
            u_max,
        } => {
            let surface = smc_surface(design, scale, geometry)?;
            let u_max: Vec<f64> = (0..6).map(|c| u_max * count(c)).collect();
            let params = SmcParameters {
                alpha: vec![alpha; 6],
                delta: vec![SMC_DELTA; 6],
                u_max,
            };
            Box::new(SmcController::with_devices(ss, &surface, params)?)
        }
    })
}

/// The SMC sliding surface (Appendix A.1) on the design model: Section 3.3.1's weights on
/// the bearing displacements (rows of the deformation map on the absolute state: deck minus
/// pier cap at the pier, the deck at the abutments, whose ground is not a state), the deck
/// displacements and velocities, times `scale`, plus 1 on every state; a location's bearing
/// weight is per bearing (times the `geometry`'s count).
pub fn smc_surface(
    design: &StateSpace,
    scale: f64,
    geometry: &Geometry,
) -> Result<SlidingSurface, Error> {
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
            w * geometry.count[l] as f64,
        );
    }
    let unit = |i: usize| (0..ns).map(|j| f64::from(u8::from(j == i))).collect();
    add(unit(5 + 1), 100.0);
    for l in 0..3 {
        add(unit(l), 1e4);
        add(unit(N_EFF + l), 100.0);
    }
    Ok(SlidingSurface::new(design.a(), design.b(), q.as_ref())?)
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
