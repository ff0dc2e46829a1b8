//! The podium ensemble on the device: upload, dispatch, read back.

use super::dispatch::Steps;
use super::gpu_io::{bind_group, read_back, real_bytes, real_size, real_values, storage};
use super::kernel::{lazy_kernel, motion_table, uniform, Params};
use super::shader::podium_source;
use super::Wgpu;
use crate::error::EnsembleError;
use crate::podium::{PodiumBackend, PodiumEnsemble, PodiumResult};
use seisfe_rocking::podium::slab_displacement;

/// Reals per podium in the parameter buffer, and in the state buffer.
const STRIDE: usize = 16;
const STATE: usize = 8;
const NO_MOTION: u32 = u32::MAX;

impl Wgpu {
    /// The podium kernel, compiled on first use.
    fn podium_kernel(&self) -> Result<&wgpu::ComputePipeline, EnsembleError> {
        lazy_kernel(
            &self.podium_kernel,
            &self.device,
            || podium_source(self.precision),
            "podium",
        )
    }
}

impl PodiumBackend for Wgpu {
    fn run_podiums(&self, e: &PodiumEnsemble) -> Result<Vec<PodiumResult>, EnsembleError> {
        let kernel = self.podium_kernel()?;
        let p = self.precision;
        let d = &self.device;
        let n = e.len();
        let mut sys_real = Vec::with_capacity(STRIDE * n);
        let mut sys_u32 = Vec::with_capacity(2 * n);
        for s in e.specs() {
            let c = e.consts(s);
            let (sa, ca) = c.p.alpha().sin_cos();
            sys_real.extend_from_slice(&[
                c.p.gamma,
                c.p.g,
                c.p.alpha(),
                sa,
                ca,
                c.p.p_hat_sq(),
                c.p.size(),
                c.band,
                c.omega_floor,
                c.ratio,
                c.threshold,
                c.overturn,
                s.scale,
                0.0,
                0.0,
                0.0,
            ]);
            sys_u32.push(s.x as u32);
            sys_u32.push(s.y.map_or(NO_MOTION, |m| m as u32));
        }
        let motions = e.motions();
        let (motion_index, accel) = motion_table(motions);
        let o = e.options();
        let params = uniform(d, "podium params", std::mem::size_of::<Params>());
        let dt = motions.dt();
        let globals = [dt, dt / f64::from(o.substeps), o.rest_velocity];
        let buffers = [
            storage(d, "globals", &real_bytes(&globals, p), false)?,
            storage(d, "podiums", &real_bytes(&sys_real, p), false)?,
            storage(d, "podium motions", bytemuck::cast_slice(&sys_u32), false)?,
            storage(
                d,
                "motion index",
                bytemuck::cast_slice(&motion_index),
                false,
            )?,
            storage(d, "accelerations", &real_bytes(&accel, p), false)?,
            storage(d, "state", &real_bytes(&vec![0.0; STATE * n], p), true)?,
            storage(d, "counts", &vec![0u8; 12 * n], true)?,
        ];
        let mut bound = vec![&params];
        bound.extend(buffers.iter());
        let group = bind_group(d, kernel, &bound);
        let iterations = e.consts(&e.specs()[0]).iterations;
        let steps = Steps {
            pipeline: kernel,
            group: &group,
            params: &params,
            n,
            n_steps: e.n_steps(),
            substeps: o.substeps,
        };
        self.dispatch_steps(&steps, |k0, k1, row| {
            let params = Params {
                n: n as u32,
                k0,
                k1,
                substeps: o.substeps,
                max_events: o.max_events_per_step,
                iterations,
                row,
                pad: 0,
            };
            bytemuck::bytes_of(&params).to_vec()
        })?;
        let size = (STATE * n) as u64 * real_size(p);
        let out = real_values(&read_back(d, &self.queue, &buffers[5], size)?, p);
        let counts: Vec<u32> =
            bytemuck::pod_collect_to_vec(&read_back(d, &self.queue, &buffers[6], 12 * n as u64)?);
        self.errors.take()?;
        Ok(e.specs()
            .iter()
            .zip(out.chunks_exact(STATE).zip(counts.chunks_exact(3)))
            .map(|(s, (v, c))| PodiumResult {
                peak_tilt: v[4],
                peak_time: v[5],
                peak_displacement: slab_displacement(&s.podium, v[4]),
                impacts: c[1],
                overturned: (c[2] != 0).then_some(v[6]),
            })
            .collect())
    }
}
