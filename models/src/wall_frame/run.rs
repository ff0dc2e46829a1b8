//! The transient stage of the wall-frame: uniform ground acceleration along x and the
//! response Section 5.4 discusses (rocking angle, top displacements and accelerations,
//! exterior-column drifts, base moments, shears and moment-curvature).

use super::{setup, Base, WallFrame};
use crate::Error;
use seisfe_kernel::{Analysis, LoadPattern, NodeTag, PathSeries, Response as Query};
use seisfe_motions::GroundMotion;
use seisfe_solvers::Newmark;

/// Settings of the transient stage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransientSettings {
    /// Time step (s).
    pub dt: f64,
    /// Duration (s).
    pub t_end: f64,
    /// Newmark's `γ`, with `β = (γ + 1/2)² / 4` (1/2: average acceleration).
    pub gamma: f64,
    /// NormDispIncr tolerance (in).
    pub tol: f64,
}

impl TransientSettings {
    /// Average acceleration, tolerance 1e-5 in, over `t_end` with step `dt`.
    pub fn new(dt: f64, t_end: f64) -> Self {
        Self {
            dt,
            t_end,
            gamma: 0.5,
            tol: 1e-5,
        }
    }
}

/// The recorded response, one row per step (the first row at t = 0 after gravity).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Response {
    /// Time (s).
    pub t: Vec<f64>,
    /// Rocking rotation of the wall's base (rad; 0 on a fixed base).
    pub theta: Vec<f64>,
    /// Roof displacement (in, relative to the ground): wall, exterior column (the far line),
    /// interior column (the middle line).
    pub u_top: Vec<[f64; 3]>,
    /// Total roof acceleration (in/s²) at the same three nodes.
    pub a_top: Vec<[f64; 3]>,
    /// Interstory drift ratios of the exterior column (far line) at each story, minus the
    /// rocking rotation `θ` (the rigid-body drift; Fig. 5.27's "elastic deformation" drift).
    pub drift: Vec<Vec<f64>>,
    /// `(curvature, moment)` at the wall's base section (first integration point).
    pub wall_base: Vec<(f64, f64)>,
    /// `(curvature, moment)` at the wall's second integration point of the first element.
    pub wall_second: Vec<(f64, f64)>,
    /// `(curvature, moment)` at the base of the exterior (far line) and of the interior
    /// (middle line) first-story columns.
    pub column_base: Vec<[(f64, f64); 2]>,
    /// Sum of the horizontal shears at the bases of the columns (kip).
    pub column_shear: Vec<f64>,
    /// Strain of the extreme boundary bar (the most strained of both ends) at the wall's base.
    pub wall_bar_strain: Vec<f64>,
    /// Newton iterations of each step.
    pub iterations: Vec<usize>,
    /// Steps that needed a fallback (another algorithm or a halved step).
    pub fallback_steps: usize,
}

/// Peak values of a [`Response`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Peaks {
    /// `max |θ|` (rad).
    pub theta: f64,
    /// `max |u_top|` of the wall, exterior and interior column (in).
    pub u_top: [f64; 3],
    /// `max |a_top|` (in/s²).
    pub a_top: [f64; 3],
    /// Largest exterior-column drift ratio over the stories (minus `θ`).
    pub drift: f64,
    /// `max |M|` at the wall's base (kip-in).
    pub wall_moment: f64,
    /// `max |κ|` at the wall's base (1/in).
    pub wall_curvature: f64,
    /// Largest tensile strain of the extreme boundary bar at the wall's base.
    pub wall_bar_strain: f64,
    /// `max |Σ V|` at the column bases (kip).
    pub column_shear: f64,
    /// Roof displacement of the wall averaged over the last second (in).
    pub residual: f64,
}

fn peak(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

impl Response {
    /// The peaks.
    pub fn peaks(&self) -> Peaks {
        let dt = if self.t.len() > 1 {
            self.t[1] - self.t[0]
        } else {
            1.0
        };
        let tail = ((1.0 / dt).round() as usize).clamp(1, self.t.len().max(1));
        let last = &self.u_top[self.u_top.len() - tail.min(self.u_top.len())..];
        Peaks {
            theta: peak(self.theta.iter().copied()),
            u_top: [0, 1, 2].map(|k| peak(self.u_top.iter().map(|u| u[k]))),
            a_top: [0, 1, 2].map(|k| peak(self.a_top.iter().map(|a| a[k]))),
            drift: peak(self.drift.iter().flatten().copied()),
            wall_moment: peak(self.wall_base.iter().map(|p| p.1)),
            wall_curvature: peak(self.wall_base.iter().map(|p| p.0)),
            wall_bar_strain: self.wall_bar_strain.iter().fold(0.0, |m, &x| m.max(x)),
            column_shear: peak(self.column_shear.iter().copied()),
            residual: last.iter().map(|u| u[0]).sum::<f64>() / last.len().max(1) as f64,
        }
    }

    /// Peak `|a_top|` of node `k` (0 wall, 1 exterior, 2 interior) from time `t0` on.
    pub fn peak_accel_after(&self, k: usize, t0: f64) -> f64 {
        peak(
            self.t
                .iter()
                .zip(&self.a_top)
                .filter(|(t, _)| **t >= t0)
                .map(|(_, a)| a[k]),
        )
    }

    /// First time `|θ| > level` (infinite if never).
    pub fn first_exceeding(&self, level: f64) -> f64 {
        self.t
            .iter()
            .zip(&self.theta)
            .find(|(_, x)| x.abs() > level)
            .map_or(f64::INFINITY, |(&t, _)| t)
    }
}

impl WallFrame {
    /// Runs the transient stage under `motion` (any units) times `scale` from t = 0 for
    /// `settings.t_end` seconds and records the [`Response`] at every step.
    pub fn run(
        &mut self,
        motion: &GroundMotion,
        scale: f64,
        settings: &TransientSettings,
    ) -> Result<Response, Error> {
        let invalid = |what: &str, v: f64| Error::Invalid {
            model: "WallFrame::run",
            reason: format!("{what} = {v} must be finite and > 0"),
        };
        for (what, v) in [
            ("dt", settings.dt),
            ("t_end", settings.t_end),
            ("tol", settings.tol),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(what, v));
            }
        }
        if !scale.is_finite() {
            return Err(invalid("scale", scale));
        }
        let in_per_s2 = motion.units().to_si_factor() / 0.0254 * scale;
        let accel: Vec<f64> = motion
            .accelerations()
            .iter()
            .map(|a| a * in_per_s2)
            .collect();
        self.domain.add_pattern(LoadPattern::UniformExcitation {
            tag: 2,
            dir: 0,
            accel: Box::new(PathSeries::new(motion.dt(), accel, 1.0)?),
        })?;
        let g = settings.gamma;
        let newmark = Newmark::new(g, (g + 0.5).powi(2) / 4.0)?;
        let mut an = Analysis::new(setup(Box::new(newmark), settings.tol)?);
        an.set_parallel_threshold(usize::MAX);
        let steps = (settings.t_end / settings.dt).round() as usize;
        let mut r = Response::default();
        self.record(&mut r, 0)?;
        for _ in 0..steps {
            let rep = an.step(&mut self.domain, settings.dt)?;
            r.fallback_steps += usize::from(!rep.fallbacks.is_empty());
            self.record(&mut r, rep.iterations)?;
        }
        Ok(r)
    }

    /// `(κ, M)` of integration point `point` of element `tag`.
    fn moment_curvature(
        &self,
        tag: seisfe_kernel::EleTag,
        point: usize,
    ) -> Result<(f64, f64), Error> {
        let e = self.domain.element(tag)?;
        let force = e
            .response(&Query::SectionForce { point })
            .unwrap_or_default();
        let def = e
            .response(&Query::SectionDeformation { point })
            .unwrap_or_default();
        Ok((
            def.get(1).copied().unwrap_or(f64::NAN),
            force.get(1).copied().unwrap_or(f64::NAN),
        ))
    }

    fn record(&self, r: &mut Response, iterations: usize) -> Result<(), Error> {
        let d = &self.domain;
        let p = &self.params;
        let (n, far, mid) = (p.stories, p.bays, p.bays / 2);
        let theta = match p.base {
            Base::Fixed => 0.0,
            Base::Rocking(_) => -d.node_disp(Self::wall_node(0), 2)?,
        };
        r.t.push(d.time());
        r.theta.push(theta);
        let roofs: [NodeTag; 3] = [
            Self::wall_node(n),
            Self::column_node(far, n),
            Self::column_node(mid, n),
        ];
        let mut u = [0.0; 3];
        let mut a = [0.0; 3];
        for k in 0..3 {
            u[k] = d.node_disp(roofs[k], 0)?;
            a[k] = d.node_accel_total(roofs[k], 0)?;
        }
        r.u_top.push(u);
        r.a_top.push(a);
        let mut drift = Vec::with_capacity(n);
        let mut below = 0.0;
        for level in 1..=n {
            let x = d.node_disp(Self::column_node(far, level), 0)?;
            // θ > 0 tips the wall towards +x: a rigid-body drift of θ
            drift.push((x - below) / p.story_height - theta);
            below = x;
        }
        r.drift.push(drift);
        r.wall_base
            .push(self.moment_curvature(Self::wall_element(1), 0)?);
        r.wall_second
            .push(self.moment_curvature(Self::wall_element(1), 1)?);
        r.column_base.push([
            self.moment_curvature(Self::column_element(far, 1), 0)?,
            self.moment_curvature(Self::column_element(mid, 1), 0)?,
        ]);
        let mut shear = 0.0;
        for line in 0..=p.bays {
            let f = d
                .element(Self::column_element(line, 1))?
                .response(&Query::GlobalForce)
                .unwrap_or_default();
            shear += f.first().copied().unwrap_or(0.0);
        }
        r.column_shear.push(shear);
        let wall = d.element(Self::wall_element(1))?;
        let y = crate::wall9::LW / 2.0 - 3.0;
        let zb = crate::wall9::TW / 2.0 - 2.5;
        let strain = [y, -y]
            .map(|y| {
                wall.response(&Query::Fiber { point: 0, y, z: zb })
                    .and_then(|v| v.get(1).copied())
                    .unwrap_or(f64::NAN)
            })
            .into_iter()
            .fold(f64::MIN, f64::max);
        r.wall_bar_strain.push(strain);
        r.iterations.push(iterations);
        Ok(())
    }
}
