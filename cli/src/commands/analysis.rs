//! The solution strategy (`constraints`, `numberer`, `system`, `test`, `algorithm`,
//! `integrator`, `analysis`) under OpenSees's names and argument orders, and `analyze`,
//! `eigen`, `loadConst`, `setTime`, `getTime`, `testIter`, `testNorm`, `wipeAnalysis`.

use crate::args::Args;
use crate::commands::recorder::record_all;
use crate::error::{CliError, Context};
use crate::failure::record_failure;
use crate::session::{Reply, Session};
use seisfe::kernel::{
    Algorithm, Analysis, AnalysisError, AnalysisSetup, ConvergenceTest, EigenAnalysis, EigenSolver,
    FallbackPolicy, Integrator, LinearSolver, NodeTag, Numberer,
};
use seisfe::solvers::eigen::{DenseGeneralizedEigen, SparseShiftInvertLanczos};
use seisfe::solvers::linear::{DenseCholesky, SparseCholesky, Storage, SymmetryAware};
use seisfe::solvers::{
    AlphaOs, Broyden, CentralDifference, DisplacementControl, GeneralizedAlpha, Hht, KrylovNewton,
    LinearAlgorithm, LoadControl, ModifiedNewton, Newmark, Newton, NewtonLineSearch, NormTest,
    TangentChoice,
};

/// Static or transient.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `analysis Static`.
    Static,
    /// `analysis Transient` (and `VariableTransient`, run with fixed steps).
    Transient,
}

/// The strategy commands given so far (their words, re-parsed when the analysis is built)
/// and the analysis object.
#[derive(Default)]
pub struct Strategy {
    /// `model basic ... -ndf` given a second time: ndf of the nodes that follow.
    pub default_ndf: Option<usize>,
    integrator: Option<Vec<String>>,
    algorithm: Option<Vec<String>>,
    test: Option<Vec<String>>,
    system: Option<Vec<String>>,
    numberer: Numberer,
    kind: Option<Kind>,
    analysis: Option<Analysis>,
    last_iterations: usize,
    last_norm: f64,
    /// Mode shapes of the last `eigen` over all node DOFs, scaled as OpenSees's solver
    /// scales them (`nodeEigenvector`).
    pub eigenvectors: Vec<Vec<f64>>,
    /// Eigenvalues of the last `eigen` (for `modalDamping`, with [`Self::eigenvectors`]).
    pub eigenvalues: Vec<f64>,
}

impl Strategy {
    /// The analysis object, once built.
    pub(crate) fn analysis_mut(&mut self) -> Option<&mut Analysis> {
        self.analysis.as_mut()
    }
    /// Iterations and norm of the last step (`testIter`, `testNorm`).
    pub(crate) fn last_step(&self) -> (usize, f64) {
        (self.last_iterations, self.last_norm)
    }
    /// Sets what [`Strategy::last_step`] returns (restoring a checkpoint).
    pub(crate) fn set_last_step(&mut self, (iterations, norm): (usize, f64)) {
        self.last_iterations = iterations;
        self.last_norm = norm;
    }
}

fn integrator(words: &[String]) -> Result<Box<dyn Integrator>, CliError> {
    let mut a = Args::new("integrator", words.to_vec());
    let name = a.word("type")?;
    a.rename(format!("integrator {name}"));
    let cmd = a.command().to_string();
    let i: Box<dyn Integrator> = match name.as_str() {
        "Newmark" => Box::new(Newmark::new(a.f64("gamma")?, a.f64("beta")?).ctx(&cmd)?),
        "HHT" => {
            let alpha = a.f64("alpha")?;
            if a.next_is_number() {
                // OpenSees's OPS_HHT passes the two numbers to HHT(alpha, beta, gamma): the
                // first is beta, whatever its usage message (`<$gamma $beta>`) says
                let (b, g) = (a.f64("beta")?, a.f64("gamma")?);
                Box::new(GeneralizedAlpha::with_newmark(1.0, alpha, g, b).ctx(&cmd)?)
            } else {
                Box::new(Hht::new(alpha).ctx(&cmd)?)
            }
        }
        "GeneralizedAlpha" => {
            let (am, af) = (a.f64("alphaM")?, a.f64("alphaF")?);
            if a.next_is_number() {
                // as HHT: OpenSees reads the first optional number as beta, the second as gamma
                let (b, g) = (a.f64("beta")?, a.f64("gamma")?);
                Box::new(GeneralizedAlpha::with_newmark(am, af, g, b).ctx(&cmd)?)
            } else {
                Box::new(GeneralizedAlpha::new(am, af).ctx(&cmd)?)
            }
        }
        "AlphaOS" | "AlphaOSGeneralized" => Box::new(AlphaOs::new(a.f64("alpha")?).ctx(&cmd)?),
        "CentralDifference" => Box::new(CentralDifference::new()),
        "LoadControl" => {
            let dl = a.f64("dLambda")?;
            let (num_iter, lo, hi) = adaptive_bounds(&mut a, dl, ["minLambda", "maxLambda"])?;
            Box::new(LoadControl::adaptive(dl, num_iter, lo, hi).ctx(&cmd)?)
        }
        "DisplacementControl" => {
            let node = a.tag("nodeTag")?;
            let dof = a.usize("dof")?;
            let du = a.f64("incr")?;
            let (num_iter, lo, hi) = adaptive_bounds(&mut a, du, ["dUmin", "dUmax"])?;
            if dof == 0 {
                return Err(a.error("dof is 1-based"));
            }
            Box::new(
                DisplacementControl::adaptive(NodeTag(node), dof - 1, du, num_iter, lo, hi)
                    .ctx(&cmd)?,
            )
        }
        other => return Err(a.error(format!("unknown or unsupported integrator '{other}'"))),
    };
    a.finish()?;
    Ok(i)
}

/// The optional `numIter min max` of `LoadControl` / `DisplacementControl` (OpenSees reads them
/// only as a triple; without them the increment is constant: `min = max = incr`).
fn adaptive_bounds(
    a: &mut Args,
    incr: f64,
    [min, max]: [&str; 2],
) -> Result<(usize, f64, f64), CliError> {
    if !a.next_is_number() {
        return Ok((1, incr, incr));
    }
    let num_iter = a.usize("numIter")?;
    if !a.next_is_number() {
        return Err(a.error(format!("numIter must be followed by {min} and {max}")));
    }
    Ok((num_iter, a.f64(min)?, a.f64(max)?))
}

fn algorithm(words: &[String]) -> Result<Box<dyn Algorithm>, CliError> {
    let mut a = Args::new("algorithm", words.to_vec());
    let name = a.word("type")?;
    a.rename(format!("algorithm {name}"));
    let tangent = |a: &mut Args| -> Result<TangentChoice, CliError> {
        match a.opt_word().as_deref() {
            None | Some("-current") => Ok(TangentChoice::Current),
            Some("-initial") => Ok(TangentChoice::Initial),
            Some(other) => Err(a.unknown_option(other)),
        }
    };
    let alg: Box<dyn Algorithm> = match name.as_str() {
        "Newton" | "NewtonRaphson" => Box::new(Newton::new(tangent(&mut a)?)),
        "ModifiedNewton" => Box::new(ModifiedNewton::new(tangent(&mut a)?)),
        "KrylovNewton" => {
            let mut dim = None;
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-maxDim" => dim = Some(a.usize("maxDim")?),
                    other => return Err(a.unknown_option(other)),
                }
            }
            Box::new(dim.map(KrylovNewton::new).unwrap_or_default())
        }
        "Broyden" => {
            let count = if a.next_is_number() {
                a.usize("count")?
            } else {
                10
            };
            Box::new(Broyden::new(count))
        }
        "NewtonLineSearch" => {
            let (mut tol, mut it, mut lo, mut hi) = (0.8, 10, 0.1, 10.0);
            if a.next_is_number() {
                tol = a.f64("ratio")?;
            }
            while let Some(opt) = a.opt_word() {
                match opt.as_str() {
                    "-tol" => tol = a.f64("tol")?,
                    "-maxIter" => it = a.usize("maxIter")?,
                    "-minEta" => lo = a.f64("minEta")?,
                    "-maxEta" => hi = a.f64("maxEta")?,
                    "-type" => {
                        let t = a.word("type")?;
                        if t != "Bisection" && t != "InitialInterpolated" {
                            return Err(a.error(format!("line search type '{t}' not supported")));
                        }
                    }
                    other => return Err(a.unknown_option(other)),
                }
            }
            Box::new(NewtonLineSearch::new(tol, it, lo, hi))
        }
        "Linear" => {
            if let Some(opt) = a.opt_word() {
                if opt != "-initial" && opt != "-factorOnce" {
                    return Err(a.unknown_option(&opt));
                }
            }
            Box::new(LinearAlgorithm)
        }
        other => return Err(a.error(format!("unknown or unsupported algorithm '{other}'"))),
    };
    a.finish()?;
    Ok(alg)
}

fn test(s: &mut Session, words: &[String]) -> Result<Box<dyn ConvergenceTest>, CliError> {
    let mut a = Args::new("test", words.to_vec());
    let name = a.word("type")?;
    a.rename(format!("test {name}"));
    let cmd = a.command().to_string();
    let tol = a.f64("tol")?;
    // OpenSees's default when maxIter is left out
    let iter = if a.is_empty() {
        10
    } else {
        a.usize("maxIter")?
    };
    let print = a.opt_f64("printFlag", 0.0)?;
    let norm = a.opt_f64("normType", 2.0)?;
    a.finish()?;
    if norm != 2.0 {
        return Err(a.error("only the 2-norm (normType 2) is supported"));
    }
    if print != 0.0 {
        s.note(format!(
            "{cmd}: printFlag {print} accepted, iterations are not printed"
        ));
    }
    let t = match name.as_str() {
        "NormDispIncr" => NormTest::norm_disp_incr(tol, iter),
        "NormUnbalance" => NormTest::norm_unbalance(tol, iter),
        "EnergyIncr" => NormTest::energy_incr(tol, iter),
        other => return Err(a.error(format!("unknown or unsupported test '{other}'"))),
    };
    Ok(Box::new(t.ctx(&cmd)?))
}

fn solver(s: &mut Session, words: &[String]) -> Result<Box<dyn LinearSolver>, CliError> {
    let mut a = Args::new("system", words.to_vec());
    let name = a.word("type")?;
    let (label, solver): (&str, Box<dyn LinearSolver>) = match name.as_str() {
        "FullGeneral" => (
            "dense LU (L D L^T when every element's tangent is symmetric)",
            Box::new(SymmetryAware::new(Storage::Dense)),
        ),
        "BandSPD" | "ProfileSPD" | "SparseSPD" | "SparseSYM" => {
            ("SparseCholesky", Box::new(SparseCholesky::new()))
        }
        "BandGeneral" | "SparseGeneral" | "SparseGEN" | "UmfPack" | "Umfpack" | "SuperLU"
        | "Mumps" | "PFEM" | "Diagonal" | "MPIDiagonal" => (
            "LU, dense below 200 equations and sparse from there (L D L^T when every \
                 element's tangent is symmetric)",
            Box::new(SymmetryAware::new(Storage::BySize)),
        ),
        "FullSPD" => ("DenseCholesky", Box::new(DenseCholesky::new())),
        other => {
            return Err(CliError::input(
                "system",
                format!("unknown linear system '{other}'"),
            ))
        }
    };
    // options such as -piv or -lvalueFact tune OpenSees's own solvers: accepted, unused
    s.note(format!("system {name} runs on seisfe's {label}"));
    Ok(solver)
}

fn build(s: &mut Session, kind: Kind) -> Result<Analysis, CliError> {
    let default_integrator: Vec<String> = match kind {
        Kind::Static => vec!["LoadControl".into(), "1.0".into()],
        Kind::Transient => vec!["Newmark".into(), "0.5".into(), "0.25".into()],
    };
    let iw = s.strategy.integrator.clone().unwrap_or(default_integrator);
    let integ = integrator(&iw)?;
    if integ.is_static() != (kind == Kind::Static) {
        return Err(CliError::input(
            "analysis",
            format!(
                "integrator {} does not suit a {kind:?} analysis",
                iw.first().map(String::as_str).unwrap_or("")
            ),
        ));
    }
    let alg = algorithm(
        &s.strategy
            .algorithm
            .clone()
            .unwrap_or_else(|| vec!["Newton".into()]),
    )?;
    let tw = s
        .strategy
        .test
        .clone()
        .unwrap_or_else(|| vec!["NormUnbalance".into(), "1e-6".into(), "25".into()]);
    let t = test(s, &tw)?;
    let sw = s
        .strategy
        .system
        .clone()
        .unwrap_or_else(|| vec!["ProfileSPD".into()]);
    let solver = solver(s, &sw)?;
    Ok(Analysis::new(AnalysisSetup {
        integrator: integ,
        algorithm: alg,
        fallback_algorithms: Vec::new(),
        test: t,
        solver,
        numberer: s.strategy.numberer,
        // OpenSees: a failed step is reported to the script, which decides what to try
        policy: FallbackPolicy {
            try_algorithms: false,
            max_halvings: 0,
        },
    }))
}

/// One of `constraints`, `numberer`, `system`, `test`, `algorithm`, `integrator`, `analysis`.
pub fn strategy_command(s: &mut Session, a: &mut Args, name: &str) -> Result<Reply, CliError> {
    let mut words = Vec::new();
    while let Some(w) = a.opt_word() {
        words.push(w);
    }
    if words.is_empty() {
        return Err(a.error("missing the type"));
    }
    match name {
        "constraints" => {
            let kind = words[0].as_str();
            match kind {
                "Plain" | "Transformation" | "Penalty" | "Lagrange" | "Auto" => s.note(format!(
                    "constraints {kind}: seisfe eliminates constraints by transformation"
                )),
                other => return Err(a.error(format!("unknown constraint handler '{other}'"))),
            }
        }
        "numberer" => {
            s.strategy.numberer = match words[0].as_str() {
                "Plain" => Numberer::Plain,
                "RCM" | "AMD" | "ParallelRCM" | "ParallelPlain" => Numberer::Rcm,
                other => return Err(a.error(format!("unknown numberer '{other}'"))),
            };
            s.strategy.analysis = None;
        }
        "system" => {
            solver(s, &words)?;
            s.strategy.system = Some(words);
            s.strategy.analysis = None;
        }
        "test" => {
            let t = test(s, &words)?;
            s.strategy.test = Some(words);
            if let Some(an) = s.strategy.analysis.as_mut() {
                an.setup_mut().test = t;
            }
        }
        "algorithm" => {
            let alg = algorithm(&words)?;
            s.strategy.algorithm = Some(words);
            if let Some(an) = s.strategy.analysis.as_mut() {
                an.setup_mut().algorithm = alg;
            }
        }
        "integrator" => {
            integrator(&words)?;
            s.strategy.integrator = Some(words);
            s.strategy.analysis = None;
        }
        _ => {
            let kind = match words[0].as_str() {
                "Static" => Kind::Static,
                "Transient" => Kind::Transient,
                "VariableTransient" => {
                    s.note("analysis VariableTransient runs with fixed steps".into());
                    Kind::Transient
                }
                other => return Err(a.error(format!("unknown analysis type '{other}'"))),
            };
            s.domain("analysis")?;
            s.strategy.analysis = Some(build(s, kind)?);
            s.strategy.kind = Some(kind);
        }
    }
    Ok(Reply::empty())
}

/// Reports the failed step `k + 1` of `n` of this call (the step after the committed ones)
/// and records it for the run summary.
fn failure(s: &mut Session, e: &AnalysisError, k: usize, n: usize) -> Reply {
    let algorithm = s
        .strategy
        .algorithm
        .as_ref()
        .map_or_else(|| "Newton".to_string(), |w| w.join(" "));
    let report = record_failure(s, s.stats.steps + 1, &algorithm, e);
    eprintln!(
        "WARNING analyze: gave up at step {} of this call ({n} asked), {report}",
        k + 1
    );
    s.stats.failed_calls += 1;
    s.stats.last_failed = true;
    Reply::Value("-3".into())
}

/// `analyze numIncr <dt>`: 0 on success, a negative number when a step fails (as OpenSees).
pub fn analyze(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let n = a.usize("numIncr")?;
    let kind = s.strategy.kind.ok_or_else(|| {
        a.error("no analysis defined yet (use 'analysis Static' or 'analysis Transient')")
    })?;
    let dt = match kind {
        Kind::Transient => a.f64("dt")?,
        Kind::Static => a.opt_f64("dt", 0.0)?,
    };
    a.finish()?;
    if kind == Kind::Transient && dt <= 0.0 {
        return Err(a.error(format!("dt must be positive, got {dt}")));
    }
    s.domain("analyze")?;
    s.flush_pattern()?;
    s.stats.analyze_calls += 1;
    if s.mode.check_only {
        return Ok(Reply::Value("0".into()));
    }
    if s.strategy.analysis.is_none() {
        s.strategy.analysis = Some(build(s, kind)?);
    }
    let report_every = if s.mode.progress && n >= 100 {
        n / 10
    } else {
        0
    };
    let done = crate::checkpoint::resume_call(s)?;
    for k in done..n {
        let (Some(an), Some(d)) = (s.strategy.analysis.as_mut(), s.domain.as_mut()) else {
            return Err(a.error("no model or analysis"));
        };
        match an.step(d, dt) {
            Ok(r) => {
                s.strategy.last_iterations = r.iterations;
                s.strategy.last_norm = r.norm;
                s.stats.steps += 1;
                s.stats.iterations += r.iterations;
                record_all(s)?;
                crate::checkpoint::after_step(s, k + 1)?;
                if report_every > 0 && (k + 1) % report_every == 0 {
                    let t = s.domain.as_ref().map(|d| d.time()).unwrap_or(0.0);
                    eprintln!(
                        "analyze: {}% (step {}/{n}, t = {t:.6})",
                        (200 * (k + 1) + n) / (2 * n),
                        k + 1
                    );
                }
            }
            Err(AnalysisError::InvalidParameter { object, reason }) => {
                return Err(CliError::input(&object, reason))
            }
            Err(e) => return Ok(failure(s, &e, k, n)),
        }
    }
    s.stats.last_failed = false;
    Ok(Reply::Value("0".into()))
}

/// `eigen <-fullGenLapack|-genBandArpack|...> <-findLargest> numModes`: the eigenvalues
/// `omega^2` (the largest with `-findLargest`, unless `-fullGenLapack`, as OpenSees).
pub fn eigen(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let (mut dense, mut largest) = (false, false);
    let mut n = None;
    while let Some(w) = a.opt_word() {
        match w.as_str() {
            "-fullGenLapack" => dense = true,
            "-findLargest" => largest = true,
            "-genBandArpack" | "-symmBandLapack" | "-standard" | "-generalized" => {}
            _ => {
                let v = w.parse::<usize>().ok().filter(|&v| v > 0);
                n = Some(v.ok_or_else(|| {
                    a.error(format!("numModes must be a positive integer, got '{w}'"))
                })?);
            }
        }
    }
    let n = n.ok_or_else(|| a.error("missing numModes"))?;
    s.flush_pattern()?;
    s.strategy.eigenvectors.clear();
    s.strategy.eigenvalues.clear();
    let d = s.domain("eigen")?;
    // OpenSees's FullGenEigenSolver ignores -findLargest; its ARPACK solvers honour it
    let largest = largest && !dense;
    let solver: Box<dyn EigenSolver> = if dense || largest || d.total_dofs() <= 600 {
        Box::new(DenseGeneralizedEigen::new().largest(largest))
    } else {
        Box::new(SparseShiftInvertLanczos::new())
    };
    match EigenAnalysis::new(solver).solve(d, n) {
        Ok(modes) => {
            let v: Vec<String> = modes.eigenvalues.iter().map(|l| format!("{l}")).collect();
            s.strategy.eigenvectors = modes
                .shapes
                .into_iter()
                .map(|phi| if dense { unit_max(phi) } else { phi })
                .collect();
            s.strategy.eigenvalues = modes.eigenvalues;
            Ok(Reply::Value(v.join(" ")))
        }
        Err(AnalysisError::InvalidParameter { object, reason }) => {
            Err(CliError::input(&object, reason))
        }
        Err(e) => Err(a.error(e.to_string())),
    }
}

/// `phi / phi_k` with `|phi_k|` the largest component: the scaling of LAPACK's `dggev`
/// behind OpenSees's `eigen -fullGenLapack` (a largest component of magnitude 1).
fn unit_max(phi: Vec<f64>) -> Vec<f64> {
    let peak = phi.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if peak > 0.0 {
        phi.into_iter().map(|v| v / peak).collect()
    } else {
        phi
    }
}

/// `loadConst <-time t>`.
pub fn load_const(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let mut time = None;
    while let Some(w) = a.opt_word() {
        match w.as_str() {
            "-time" => time = Some(a.f64("time")?),
            other => return Err(a.unknown_option(other)),
        }
    }
    s.flush_pattern()?;
    let d = s.domain("loadConst")?;
    d.load_const();
    if let Some(t) = time {
        d.set_time(t);
    }
    Ok(Reply::empty())
}

/// `setTime t`.
pub fn set_time(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    let t = a.f64("time")?;
    a.finish()?;
    s.domain("setTime")?.set_time(t);
    Ok(Reply::empty())
}

/// `getTime`.
pub fn get_time(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    Ok(Reply::Value(format!("{}", s.domain("getTime")?.time())))
}

/// `testIter` / `testNorm`: of the last step.
pub fn test_info(s: &mut Session, a: &mut Args, name: &str) -> Result<Reply, CliError> {
    a.finish()?;
    Ok(Reply::Value(if name == "testIter" {
        s.strategy.last_iterations.to_string()
    } else {
        format!("{}", s.strategy.last_norm)
    }))
}

/// `wipeAnalysis`: forgets the strategy, keeps the model.
pub fn wipe_analysis(s: &mut Session, a: &mut Args) -> Result<Reply, CliError> {
    a.finish()?;
    // the model's state stays: the default ndf and the eigenvectors (OpenSees keeps them
    // in the nodes)
    let ndf = s.strategy.default_ndf;
    let eigenvectors = std::mem::take(&mut s.strategy.eigenvectors);
    let eigenvalues = std::mem::take(&mut s.strategy.eigenvalues);
    s.strategy = Strategy {
        default_ndf: ndf,
        eigenvectors,
        eigenvalues,
        ..Strategy::default()
    };
    Ok(Reply::empty())
}
