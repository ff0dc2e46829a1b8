//! The CPU backend: the scheme of [`crate::scheme`] in Rust, rayon across systems.

use super::lanes::{Chunk, LANES};
use super::{EnsembleBackend, Precision};
use crate::control::Control;
use crate::ensemble::Ensemble;
use crate::error::EnsembleError;
use crate::result::{EnsembleResult, History};
use crate::scheme::{Globals, SysState, Y};
use rayon::prelude::*;

/// Integrates the systems in parallel with rayon, f64, the rocking crate's physics
/// functions. With `threads = None` it uses rayon's global pool, else a pool of that
/// many threads.
#[derive(Debug, Clone, Default)]
pub struct Cpu {
    /// Worker threads (`None` = rayon's global pool).
    pub threads: Option<usize>,
    /// Progress and cancellation of the rigid-block runs, if watched.
    pub control: Option<Control>,
}

impl Cpu {
    /// On rayon's global pool.
    pub fn new() -> Self {
        Self::default()
    }

    /// The same backend reporting progress to, and stopping at the request of, `control`.
    pub fn with_control(mut self, control: Control) -> Self {
        self.control = Some(control);
        self
    }

    /// On a dedicated pool of `threads` threads (at least 1).
    pub fn with_threads(threads: usize) -> Self {
        Self {
            threads: Some(threads.max(1)),
            control: None,
        }
    }

    /// Runs `f` on this backend's threads (rayon's global pool or a pool of `threads`).
    pub(crate) fn in_pool<R: Send>(
        &self,
        f: impl FnOnce() -> R + Send,
    ) -> Result<R, EnsembleError> {
        match self.threads {
            None => Ok(f()),
            Some(n) => Ok(rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|_| EnsembleError::BadOption {
                    name: "threads",
                    value: n as f64,
                    reason: "a rayon thread pool of this size could not be built",
                })?
                .install(f)),
        }
    }

    /// Runs `run(i, stop)` for systems `i = 0..n` in parallel on this backend's threads,
    /// results in system order, reporting each finished system to the [`Control`] (a
    /// system stopped by a cancellation does not count as finished). `stop()` says whether
    /// the run was cancelled; if it was, the result is [`EnsembleError::Cancelled`].
    pub(crate) fn par_systems<R: Send>(
        &self,
        n: usize,
        run: impl Fn(usize, &dyn Fn() -> bool) -> R + Sync,
    ) -> Result<Vec<R>, EnsembleError> {
        let control = self.control.as_ref();
        if let Some(c) = control {
            c.start(n);
        }
        let stop = || control.is_some_and(Control::is_cancelled);
        let results = self.in_pool(|| {
            (0..n)
                .into_par_iter()
                .map(|i| {
                    let r = run(i, &stop);
                    if let Some(c) = control.filter(|c| !c.is_cancelled()) {
                        c.finished(1);
                    }
                    r
                })
                .collect::<Vec<_>>()
        })?;
        if stop() {
            return Err(EnsembleError::Cancelled);
        }
        Ok(results)
    }

    fn integrate(e: &Ensemble, control: Option<&Control>) -> Result<EnsembleResult, EnsembleError> {
        if let Some(c) = control {
            c.start(e.len());
        }
        let gl = e.globals();
        let every = e.options.history.as_ref().map_or(usize::MAX, |h| h.every);
        let n = e.len();
        let arch = pulp::Arch::new();
        // the results are written in place, chunk by chunk, in structure-of-arrays form
        // (no per-chunk allocation, no second pass over the systems)
        let mut r = EnsembleResult {
            peak: vec![0.0; n],
            peak_time: vec![0.0; n],
            overturned: vec![false; n],
            overturn_time: vec![0.0; n],
            impacts: vec![0; n],
            final_theta: vec![0.0; n],
            final_omega: vec![0.0; n],
            final_at_rest: vec![false; n],
            alpha: e.alpha.clone(),
            histories: Vec::new(),
            backend: String::new(),
            precision: Precision::F64,
        };
        let out = (
            r.peak.par_chunks_mut(LANES),
            r.peak_time.par_chunks_mut(LANES),
            r.overturned.par_chunks_mut(LANES),
            r.overturn_time.par_chunks_mut(LANES),
            r.impacts.par_chunks_mut(LANES),
            r.final_theta.par_chunks_mut(LANES),
            r.final_omega.par_chunks_mut(LANES),
            r.final_at_rest.par_chunks_mut(LANES),
        );
        let per_chunk: Vec<Vec<(usize, Vec<Y>)>> = out
            .into_par_iter()
            .enumerate()
            .map(|(index, (pk, pt, ov, ot, im, th, om, rest))| {
                let (first, count) = (index * LANES, pk.len());
                let mut c = Chunk::new(e, first, count);
                let kept: Vec<usize> = (0..count)
                    .filter(|&i| e.history_slot[c.system(i)].is_some())
                    .collect();
                let mut hist: Vec<Vec<Y>> = kept
                    .iter()
                    .map(|&i| {
                        let mut v = Vec::with_capacity(e.history_len());
                        v.push(c.state(i).y);
                        v
                    })
                    .collect();
                // compiled for the best instruction set of the machine (AVX2 + FMA where
                // present; only the explicit, exactly rounded mul_add are fused, so the
                // numbers do not change)
                arch.dispatch(Steps {
                    chunk: &mut c,
                    gl: &gl,
                    n_steps: e.n_steps,
                    every,
                    kept: &kept,
                    hist: &mut hist,
                    control,
                });
                // a chunk stopped by a cancellation does not count as finished
                if let Some(ctl) = control.filter(|c| !c.is_cancelled()) {
                    ctl.finished(count);
                }
                for i in 0..count {
                    let s: SysState = c.state(i);
                    (pk[i], pt[i], ov[i], ot[i]) =
                        (s.peak, s.peak_time, s.overturned, s.overturn_time);
                    (im[i], th[i], om[i], rest[i]) = (s.impacts, s.y.th, s.y.om, s.side == 0.0);
                }
                kept.iter().map(|&i| c.system(i)).zip(hist).collect()
            })
            .collect();
        if control.is_some_and(Control::is_cancelled) {
            return Err(EnsembleError::Cancelled);
        }
        let mut kept: Vec<Option<Vec<Y>>> = vec![None; n];
        for (s, v) in per_chunk.into_iter().flatten() {
            kept[s] = Some(v);
        }
        r.histories = e
            .options
            .history
            .iter()
            .flat_map(|h| h.systems.iter().map(move |&s| (s, h.every)))
            .map(|(s, every)| {
                let samples = kept[s].as_deref().unwrap_or(&[]);
                History {
                    system: s,
                    t: (0..samples.len())
                        .map(|i| (i * every) as f64 * gl.dt)
                        .collect(),
                    theta: samples.iter().map(|y| y.th).collect(),
                    omega: samples.iter().map(|y| y.om).collect(),
                }
            })
            .collect();
        Ok(r)
    }
}

/// All motion steps of one chunk, with the history samples of its recorded lanes.
struct Steps<'a, 'e> {
    chunk: &'a mut Chunk<'e>,
    gl: &'a Globals,
    n_steps: usize,
    every: usize,
    kept: &'a [usize],
    hist: &'a mut [Vec<Y>],
    control: Option<&'a Control>,
}

impl pulp::WithSimd for Steps<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let c = self.chunk;
        for k in 0..self.n_steps {
            if c.all_dead() && self.kept.is_empty()
                || self.control.is_some_and(Control::is_cancelled)
            {
                break;
            }
            c.motion_step(self.gl, k);
            if !self.kept.is_empty() && (k + 1) % self.every == 0 {
                for (v, &i) in self.hist.iter_mut().zip(self.kept) {
                    v.push(c.state(i).y);
                }
            }
        }
    }
}

impl EnsembleBackend for Cpu {
    fn describe(&self) -> String {
        match self.threads {
            None => format!("cpu (rayon, {} threads, f64)", rayon::current_num_threads()),
            Some(n) => format!("cpu (rayon, {n} threads, f64)"),
        }
    }

    fn precision(&self) -> Precision {
        Precision::F64
    }

    fn run(&self, ensemble: &Ensemble) -> Result<EnsembleResult, EnsembleError> {
        let mut result = self.in_pool(|| Self::integrate(ensemble, self.control.as_ref()))??;
        result.backend = self.describe();
        Ok(result)
    }
}
