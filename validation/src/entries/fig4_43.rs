//! Fig. 4.43 and Fig. 4.44: probabilistic seismic demand model (Eq. 4.43-4.44) of the 3D
//! wobbling rocking podium of Section 4.4.3 (b = 122.25 mm, 2h = 1000 mm, γ = 3.214), and
//! the cumulative distributions of its demand.
//!
//! The dissertation's 200 shaking-table motions (and their 600 scaled copies) are not
//! available, so the suite is built from every record in `shared/ground_motions/`: each
//! record drives the podium in x, with its orthogonal companion (same NGA-West2 RSN) in y
//! where the collection has one and no y motion otherwise, at several scale factors.
//! Demand: the peak horizontal slab displacement relative to the ground; runs that
//! overturn get the dissertation's 315 mm restrainer bound, runs that never uplift have no
//! (positive) demand and are left out of the fit. Status `substitute`.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::motions::data::data_path;
use seisfe::motions::{read_record, GroundMotion};
use seisfe::rocking::podium::Podium;
use seisfe::rocking::psdm::{
    bootstrap_demand_model, empirical_cdf, fit_demand_model, DemandModel, SplitMix64,
};
use seisfe_gpu::{
    Control, Cpu, EnsembleBackend, EnsembleOptions, MotionSet, PodiumEnsemble, PodiumSpec,
};
use serde_json::json;
use std::io::IsTerminal;
use std::sync::OnceLock;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![entry(), entry_cdf()]
}

fn entry() -> Entry {
    Entry {
        id: "fig4.43",
        title: "PSDM of the 3D rocking podium: slab displacement vs PGA and PGV (Eq. 4.43-4.44)",
        status: Status::Substitute,
        quick_in_tests: true,
        run: run_psdm,
    }
}

fn entry_cdf() -> Entry {
    Entry {
        id: "fig4.44",
        title: "CDFs of the podium demand: simulated, PSDM-resampled, dissertation's Table A.1",
        status: Status::Substitute,
        quick_in_tests: true,
        run: run_cdf,
    }
}

/// Column radius, half-height and mass ratio (Section 4.4.3).
const B: f64 = 0.12225;
const H: f64 = 0.5;
const GAMMA: f64 = 3.214;
/// Target PGAs per record, as multiples of the uplift acceleration `g tan α`: record `r`
/// is scaled to `k = K0 + K_SPAN (j + f_r) / N_SCALES`, `j = 0..N_SCALES`, with the offset
/// `f_r = frac(0.618 r)` spreading the PGAs continuously over [K0, K0 + K_SPAN]. The
/// unscaled records (0.08-1.5 g) mostly overturn this 1 m podium or leave it at rest;
/// above about twice the uplift acceleration most runs overturn.
const N_SCALES: usize = 14;
/// Scale factors per record in the quick form.
const QUICK_SCALES: usize = 4;
/// Common time step of the ensemble (s): the finest of the shared records.
const DT: f64 = 0.005;
/// Band of Eq. 4.41 as a fraction of α.
const BAND: f64 = 1e-3;
const K0: f64 = 1.0;
const K_SPAN: f64 = 0.8;
/// Restrainer bound on the displacement (m), assigned to overturned runs as in the text.
const RESTRAINER: f64 = 0.315;
/// Free time after each record (s).
const FREE: f64 = 5.0;
/// Records of the quick form (5 records x 4 scales = 20 runs): the shortest ones.
/// The full form: every record x 14 scales (over 800 runs).
const QUICK_RECORDS: usize = 5;
const RESAMPLES: usize = 400;

/// One run's intensity measures and demand.
#[derive(Clone, Debug)]
struct Sample {
    record: String,
    scale: f64,
    pga_g: f64,
    pgv: f64,
    /// Peak slab displacement (m); `None` when it never uplifted.
    demand: Option<f64>,
    overturned: bool,
}

struct Suite {
    samples: Vec<Sample>,
    records: Vec<String>,
    skipped: Vec<String>,
    /// The ensemble that ran the suite.
    ensemble: String,
    /// Its wall time (s).
    seconds: f64,
}

/// The companion component of an NGA-West2 record (`RSN<n>_...`) among `names`.
fn companion<'a>(name: &str, names: &'a [String]) -> Option<&'a String> {
    let key = name.split('_').next().filter(|k| k.starts_with("RSN"))?;
    names
        .iter()
        .find(|n| n.as_str() != name && n.split('_').next() == Some(key))
}

fn build_suite(quick: bool) -> Result<Suite, ValidationError> {
    let dir = data_path("ground_motions")?;
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| ValidationError::Other(format!("{}: {e}", dir.display())))?
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| !n.ends_with(".csv") && !n.ends_with(".md"))
        .collect();
    names.sort();
    let mut records: Vec<(String, GroundMotion)> = Vec::new();
    let mut skipped = Vec::new();
    for n in &names {
        match read_record(dir.join(n)) {
            Ok(gm) => records.push((n.clone(), gm.to_si())),
            Err(e) => skipped.push(format!("{n}: {e}")),
        }
    }
    let read_names: Vec<String> = records.iter().map(|r| r.0.clone()).collect();
    if quick {
        records.sort_by(|a, b| a.1.duration().total_cmp(&b.1.duration()));
        records.truncate(QUICK_RECORDS);
    }
    let all: Vec<(String, GroundMotion)> = if quick {
        // companions of the quick records must still be readable
        read_names
            .iter()
            .filter_map(|n| {
                read_record(dir.join(n))
                    .ok()
                    .map(|g| (n.clone(), g.to_si()))
            })
            .collect()
    } else {
        records.clone()
    };
    // one motion per record (and companion) at the common dt; each run scales its pair
    let mut motions = MotionSet::new(DT)?;
    let mut runs: Vec<(String, f64, f64, f64, PodiumSpec)> = Vec::new();
    let uplift = seisfe::motions::G * (B / H);
    let podium = podium()?;
    let n_scales = if quick { QUICK_SCALES } else { N_SCALES };
    let mut t_end: f64 = 0.0;
    for (r, (name, gm)) in records.iter().enumerate() {
        let mate = companion(name, &read_names)
            .and_then(|m| all.iter().find(|(n, _)| n == m))
            .map(|(_, g)| g);
        let x = motions.add_record(gm)?;
        let y = mate.map(|g| motions.add_record(g)).transpose()?;
        t_end = t_end.max(gm.duration().max(mate.map_or(0.0, |g| g.duration())));
        let peak = gm.pga().max(mate.map_or(0.0, |g| g.pga()));
        let pgv = gm.pgv().max(mate.map_or(0.0, |g| g.pgv()));
        let offset = (0.618_034 * r as f64).fract();
        for j in 0..n_scales {
            let k = K0 + K_SPAN * (j as f64 + offset) / n_scales as f64;
            let s = k * uplift / peak;
            let spec = PodiumSpec {
                podium,
                band_fraction: BAND,
                x,
                y,
                scale: s,
            };
            runs.push((name.clone(), s, s * peak, s * pgv, spec));
        }
    }
    let specs: Vec<PodiumSpec> = runs.iter().map(|r| r.4).collect();
    let options = EnsembleOptions {
        t_end: Some(t_end + FREE),
        ..Default::default()
    };
    let control = Control::new();
    let cpu = Cpu::new().with_control(control.clone());
    // a progress bar where a person watches (stderr is a terminal), none in logs
    let bar = std::io::stderr()
        .is_terminal()
        .then(|| control.progress_bar("fig4.43 podiums"));
    let start = std::time::Instant::now();
    let peaks = PodiumEnsemble::new(&specs, motions, options).and_then(|e| e.run(&cpu))?;
    let seconds = start.elapsed().as_secs_f64();
    if let Some(b) = bar {
        b.finish();
    }
    let mut samples = Vec::with_capacity(peaks.len());
    for ((name, s, pga, pgv, _), peak) in runs.iter().zip(peaks) {
        let overturned = peak.overturned.is_some();
        samples.push(Sample {
            record: name.clone(),
            scale: *s,
            pga_g: pga / seisfe::motions::G,
            pgv: *pgv,
            demand: if overturned {
                Some(RESTRAINER)
            } else {
                (peak.peak_tilt > 0.0).then_some(peak.peak_displacement)
            },
            overturned,
        });
    }
    Ok(Suite {
        samples,
        records: records.into_iter().map(|r| r.0).collect(),
        skipped,
        ensemble: format!("{} podiums on {}", specs.len(), cpu.describe()),
        seconds,
    })
}

fn podium() -> Result<Podium, ValidationError> {
    Ok(Podium::new(B, H, GAMMA)?)
}

/// The suite of a form, run once per process and shared by fig4.43 and fig4.44.
fn suite(quick: bool) -> Result<&'static Suite, ValidationError> {
    static FULL: OnceLock<Result<Suite, String>> = OnceLock::new();
    static QUICK: OnceLock<Result<Suite, String>> = OnceLock::new();
    let cell = if quick { &QUICK } else { &FULL };
    cell.get_or_init(|| build_suite(quick).map_err(|e| e.to_string()))
        .as_ref()
        .map_err(|e| ValidationError::Other(e.clone()))
}

/// `(IM, demand)` pairs with positive demand.
fn pairs(samples: &[Sample], im: impl Fn(&Sample) -> f64) -> (Vec<f64>, Vec<f64>) {
    samples
        .iter()
        .filter_map(|s| s.demand.map(|d| (im(s), d)))
        .unzip()
}

/// 95 % percentile interval of a parameter over bootstrap fits.
fn interval(fits: &[DemandModel], param: impl Fn(&DemandModel) -> f64) -> (f64, f64) {
    let mut v: Vec<f64> = fits.iter().map(param).collect();
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((q * (v.len() - 1) as f64).round() as usize).min(v.len() - 1)];
    (at(0.025), at(0.975))
}

fn fit_checks(
    label: &str,
    im: &[f64],
    sd: &[f64],
    checks: &mut Vec<Check>,
) -> Result<(DemandModel, serde_json::Value), ValidationError> {
    let fit = fit_demand_model(im, sd)?;
    let boot = bootstrap_demand_model(im, sd, RESAMPLES, 2019)?;
    checks.push(Check::at_most(
        format!("{label}: exponent b > 0 (demand grows with intensity): -b"),
        -fit.b,
        0.0,
        "-",
    ));
    let (b_lo, b_hi) = interval(&boot.fits, |f| f.b);
    let (a_lo, a_hi) = interval(&boot.fits, |f| f.a.ln());
    // the estimate lies inside its own bootstrap 95 % interval: value = distance outside
    let outside = |x: f64, lo: f64, hi: f64| (lo - x).max(x - hi).max(0.0);
    checks.push(Check::at_most(
        format!("{label}: b outside its bootstrap 95 % interval [{b_lo:.3}, {b_hi:.3}]"),
        outside(fit.b, b_lo, b_hi),
        0.0,
        "-",
    ));
    checks.push(Check::at_most(
        format!("{label}: ln a outside its bootstrap 95 % interval [{a_lo:.3}, {a_hi:.3}]"),
        outside(fit.a.ln(), a_lo, a_hi),
        0.0,
        "-",
    ));
    let (b_mean, b_std) = boot.mean_std(|f| f.b);
    let (s_mean, _) = boot.mean_std(|f| f.sigma);
    Ok((
        fit,
        json!({"a": fit.a, "b": fit.b, "sigma": fit.sigma, "r2": fit.r2, "n": fit.n,
               "bootstrap": {"resamples": RESAMPLES, "b_mean": b_mean, "b_std": b_std,
                             "b_95": [b_lo, b_hi], "ln_a_95": [a_lo, a_hi], "sigma_mean": s_mean}}),
    ))
}

fn suite_inputs(s: &Suite) -> serde_json::Value {
    let n_up = s.samples.iter().filter(|x| x.demand.is_some()).count();
    let n_over = s.samples.iter().filter(|x| x.overturned).count();
    json!({
        "podium": {"b_m": B, "h_m": H, "gamma": GAMMA, "alpha": (B / H).atan(),
                   "source": "Section 4.4.3: b = 122.25 mm, 2h = 1000 mm, R = 514.7 mm, alpha = 0.24, gamma = 3.214"},
        "suite": "every record in shared/ground_motions/ as x motion, its NGA-West2 companion (same RSN) as y motion where present (else none), scaled by each factor",
        "scaling": format!("each record (with its companion) scaled to {N_SCALES} PGAs k g tan(alpha), k spread over [{K0}, {}] with a per-record offset", K0 + K_SPAN),
        "records": s.records,
        "records_skipped": s.skipped,
        "runs": s.samples.len(),
        "ensemble": s.ensemble,
        "ensemble_wall_seconds": s.seconds,
        "runs_uplifted": n_up,
        "runs_overturned_assigned_315mm": n_over,
        "demand": "peak slab displacement relative to the ground, 2 [b (1 - cos theta) + h sin theta] (m)",
        "im": "PGA (g) and PGV (m/s, no baseline correction): larger of the two components",
        "solver": format!("seisfe-gpu PodiumEnsemble (fixed-step RK4 at dt = {DT} s with step doubling near the band, events located by Illinois iterations; agrees with rock_podium to 6e-7 of the peak under pulses, 1.9e-3 under the Rinaldi pair), band of Eq. 4.41: {BAND} alpha, records resampled to dt, run to the end of the longest record + {FREE} s"),
        "substitute_for": "the dissertation's 200 shaking-table motions and 600 scaled copies (unavailable)",
    })
}

fn run_psdm(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let s = suite(opts.quick)?;
    let mut checks = Vec::new();
    let (im_a, sd_a) = pairs(&s.samples, |x| x.pga_g);
    let (im_v, sd_v) = pairs(&s.samples, |x| x.pgv);
    let (fa, ta) = fit_checks("PGA", &im_a, &sd_a, &mut checks)?;
    let (fv, tv) = fit_checks("PGV", &im_v, &sd_v, &mut checks)?;
    let runs_table: Vec<serde_json::Value> = s
        .samples
        .iter()
        .map(|x| {
            json!({"record": x.record, "scale": x.scale, "pga_g": x.pga_g, "pgv": x.pgv,
                        "demand_m": x.demand, "overturned": x.overturned})
        })
        .collect();
    let curve = |f: &DemandModel, im: &[f64], k: f64| -> Vec<(f64, f64)> {
        let (lo, hi) = im
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
        (0..=40)
            .map(|i| {
                let x = lo * (hi / lo).powf(i as f64 / 40.0);
                (x.ln(), f.quantile_band(x, k).ln())
            })
            .collect()
    };
    let log_pts = |im: &[f64], sd: &[f64]| -> Vec<(f64, f64)> {
        im.iter().zip(sd).map(|(x, y)| (x.ln(), y.ln())).collect()
    };
    let plot = Plot::new(
        "Fig. 4.43: PSDM of the podium's slab displacement (ln-ln)",
        "ln IM (PGA in g; PGV in m/s)",
        "ln S_D (m)",
    )
    .markers("runs vs PGA", log_pts(&im_a, &sd_a))
    .line(
        &format!("PGA: a = {:.3}, b = {:.2}, R2 = {:.2}", fa.a, fa.b, fa.r2),
        curve(&fa, &im_a, 0.0),
    )
    .line("PGA: median +- 2 sigma", curve(&fa, &im_a, 2.0))
    .markers("runs vs PGV", log_pts(&im_v, &sd_v))
    .line(
        &format!("PGV: a = {:.3}, b = {:.2}, R2 = {:.2}", fv.a, fv.b, fv.r2),
        curve(&fv, &im_v, 0.0),
    );
    Ok(Outcome {
        inputs: suite_inputs(s),
        checks,
        plot: Some(plot),
        tables: json!({"pga": ta, "pgv": tv, "runs": runs_table,
            "dissertation": "a, b, sigma and R^2 appear only in the figure (not in the text); the text says R^2 for PGA is much larger than for PGV",
            "r2_pga_minus_r2_pgv": fa.r2 - fv.r2}),
    })
}

/// The dissertation's Table A.1 (3D MATLAB model and PSDM columns, mm), read from the text.
fn table_a1() -> Result<(Vec<f64>, Vec<f64>), ValidationError> {
    let path = data_path("seeds/000_439b7d678830e756.txt")?;
    let text = std::fs::read_to_string(&path).map_err(|e| ValidationError::Reference {
        file: path.display().to_string(),
        message: e.to_string(),
    })?;
    let mut seen = std::collections::HashSet::new();
    let (mut matlab, mut psdm) = (Vec::new(), Vec::new());
    for line in text.lines() {
        let f: Vec<&str> = line.split('\t').collect();
        let id = f[0];
        let is_gm = (id.starts_with("EC") || id.starts_with("CC"))
            && id.len() > 2
            && id[2..].chars().all(|c| c.is_ascii_digit());
        if !is_gm || f.len() < 4 || !seen.insert(id.to_string()) {
            continue;
        }
        if let (Ok(m), Ok(p)) = (f[2].trim().parse::<f64>(), f[3].trim().parse::<f64>()) {
            matlab.push(m);
            psdm.push(p);
        }
    }
    Ok((matlab, psdm))
}

/// Two-sample Kolmogorov-Smirnov distance between two sorted samples.
fn ks_distance(a: &[f64], b: &[f64]) -> f64 {
    let (mut i, mut j, mut d) = (0, 0, 0.0f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        d = d.max((i as f64 / a.len() as f64 - j as f64 / b.len() as f64).abs());
    }
    d
}

/// A standard normal draw truncated to ±2 (Box-Muller, redrawn outside), as the text's
/// "random number within the two-sigma range".
fn normal_within_two(rng: &mut SplitMix64) -> f64 {
    loop {
        let u1 = rng.next_f64().max(f64::MIN_POSITIVE);
        let u2 = rng.next_f64();
        let z = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
        if z.abs() <= 2.0 {
            return z;
        }
    }
}

fn run_cdf(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let s = suite(opts.quick)?;
    // The PSDM describes the rocking demand: runs that overturned (clamped at the restrainer
    // bound) form a second cluster a lognormal model cannot describe, so the CDFs are
    // compared over the runs that rocked and stayed up; the all-runs distance is reported.
    let all_distance = {
        let (im, sd) = pairs(&s.samples, |x| x.pga_g);
        let fit = fit_demand_model(&im, &sd)?;
        let mut rng = SplitMix64::new(44);
        let predicted: Vec<f64> = im
            .iter()
            .map(|&x| fit.median(x) * (fit.sigma * normal_within_two(&mut rng)).exp())
            .collect();
        ks_distance(&empirical_cdf(&sd).0, &empirical_cdf(&predicted).0)
    };
    let rocked: Vec<Sample> = s
        .samples
        .iter()
        .filter(|x| !x.overturned)
        .cloned()
        .collect();
    let (im, sd) = pairs(&rocked, |x| x.pga_g);
    let fit = fit_demand_model(&im, &sd)?;
    // the PSDM prediction: at each run's PGA, the median times exp(sigma z), |z| <= 2
    let mut rng = SplitMix64::new(44);
    let predicted: Vec<f64> = im
        .iter()
        .map(|&x| fit.median(x) * (fit.sigma * normal_within_two(&mut rng)).exp())
        .collect();
    let (sim_x, sim_f) = empirical_cdf(&sd);
    let (pred_x, pred_f) = empirical_cdf(&predicted);
    let d = ks_distance(&sim_x, &pred_x);
    let n = sim_x.len() as f64;
    // two-sample KS critical distance at the 1 % level: 1.63 sqrt(2 / n)
    let d_crit = 1.63 * (2.0 / n).sqrt();
    let checks = vec![Check::at_most(
        "KS distance, simulated vs PSDM-resampled demand of the runs that did not overturn (1 % critical value)",
        d,
        d_crit,
        "-",
    )];
    let median = |v: &[f64]| v[v.len() / 2];
    let (matlab, psdm) = table_a1()?;
    let (mx, mf) = empirical_cdf(&matlab.iter().map(|v| v / 1000.0).collect::<Vec<_>>());
    let (px, pf) = empirical_cdf(&psdm.iter().map(|v| v / 1000.0).collect::<Vec<_>>());
    let to_pts = |x: &[f64], f: &[f64]| -> Vec<(f64, f64)> {
        x.iter().copied().zip(f.iter().copied()).collect()
    };
    let plot = Plot::new(
        "Fig. 4.44: CDFs of the podium's peak slab displacement",
        "displacement (m)",
        "cumulative probability",
    )
    .line("seisfe: simulated suite", to_pts(&sim_x, &sim_f))
    .line(
        "seisfe: PSDM prediction (+-2 sigma)",
        to_pts(&pred_x, &pred_f),
    )
    .line("dissertation Table A.1: 3D MATLAB model", to_pts(&mx, &mf))
    .line("dissertation Table A.1: PSDM", to_pts(&px, &pf));
    Ok(Outcome {
        inputs: suite_inputs(s),
        checks,
        plot: Some(plot),
        tables: json!({"ks_distance": d, "ks_critical_1pct": d_crit,
            "ks_distance_all_runs_including_overturned": all_distance,
            "median_simulated_m": median(&sim_x), "median_predicted_m": median(&pred_x),
            "dissertation_table_a1_n": matlab.len(),
            "dissertation_median_matlab_m": median(&mx), "dissertation_median_psdm_m": median(&px),
            "note": "the dissertation's CDFs come from its 200 shaking-table motions; ours from a substitute suite, so the curves are compared by shape, not checked"}),
    })
}
