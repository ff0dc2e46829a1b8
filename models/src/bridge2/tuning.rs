//! The optimal passive designs (Eq. 3.10-3.11), the six cases of Table 3.1 and the tuning
//! procedure that chose the controller weights.

use super::*;

/// The optimal passive design (Eq. 3.10-3.11) identified from an active run: per location
/// and direction, the loop of the bearing deformation against the total resisting force
/// (bearing force minus the control force on the deck), at the record's dominant frequency.
/// Directions without input keep the nominal bearing stiffness and no damping. Also
/// returns the locations whose effective stiffness had to be raised to a tenth of nominal.
/// The design is on the bridge of the run.
pub fn optimal_passive(
    h: &History,
    inp: &Input,
    k_nominal: f64,
) -> Result<(Case, Vec<String>), Error> {
    let count = h.geometry.count;
    let mut clamped = Vec::new();
    let mut k = [[0.0; 2]; 3];
    let mut c = [[0.0; 2]; 3];
    for l in 0..3 {
        for dir in 0..2 {
            let Some(omega) = inp.omega[dir] else {
                k[l][dir] = k_nominal * count[l] as f64;
                continue;
            };
            let disp: Vec<f64> = h.bearing.iter().map(|r| r[l][dir]).collect();
            let force: Vec<f64> = h
                .bearing_force
                .iter()
                .zip(&h.control)
                .map(|(f, u)| f[l][dir] - u[l][dir])
                .collect();
            let e = equivalent_linear(&disp, &force, omega)?;
            // an active force that overcompensates the bearing leaves a loop of negative
            // slope, which no passive bearing has: keep a tenth of the nominal stiffness
            let floor = 0.1 * k_nominal * count[l] as f64;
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
            geometry: h.geometry,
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

/// The Newhall study of table3.1 and table3.2: record 0 with the [`BEARING`] stiffness,
/// its first 12 s at one substep when `quick`, else the whole record at two substeps.
/// Returns the input, the study and the substeps.
pub fn newhall_study(quick: bool) -> Result<(Input, Study, usize), Error> {
    let (duration, substeps) = if quick { (Some(12.0), 1) } else { (None, 2) };
    let inp = input(0, duration)?;
    let s = study(&inp, BEARING.0, substeps)?;
    Ok((inp, s, substeps))
}

/// Runs the six cases with bearing stiffness `k` (kN/m per bearing) under `inp`.
pub fn study(inp: &Input, k: f64, substeps: usize) -> Result<Study, Error> {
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
                let index = PerformanceIndex::new(&histories[0].demands(dir))?;
                *r = Some(index.evaluate(&h.demands(dir))?);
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
pub fn tune(inp: &Input, substeps: usize) -> Result<Tuning, Error> {
    let k = BEARING.0;
    let unc = run(&Case::uncontrolled(k), inp, substeps)?;
    let index = (0..2)
        .map(|dir| PerformanceIndex::new(&unc.demands(dir)))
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
