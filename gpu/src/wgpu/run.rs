//! Running an ensemble on the device: upload in structure-of-arrays buffers, dispatch in
//! chunks of motion steps, read the state back.

use super::dispatch::Steps;
use super::gpu_io::{bind_group, read_back, real_bytes, real_size, real_values, storage};
use super::kernel::{motion_table, uniform};
use super::Wgpu;
use crate::backend::{EnsembleBackend, Precision};
use crate::ensemble::Ensemble;
use crate::error::EnsembleError;
use crate::result::{EnsembleResult, History};
use crate::scheme::SysState;

const NO_HISTORY: u32 = u32::MAX;

/// Mirrors the shader's `Params` (12 u32, 48 bytes).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    n: u32,
    k0: u32,
    k1: u32,
    substeps: u32,
    hist_every: u32,
    hist_len: u32,
    max_events: u32,
    newton: u32,
    row: u32,
    pad: [u32; 3],
}

struct Uploaded {
    params: wgpu::Buffer,
    buffers: Vec<wgpu::Buffer>,
}

impl Wgpu {
    fn upload(&self, e: &Ensemble) -> Result<Uploaded, EnsembleError> {
        let p = self.precision;
        let d = &self.device;
        let n = e.len();
        let gl = e.globals();
        let globals = [gl.dt, gl.h, gl.g, gl.rest_velocity];
        let mut sys_real = Vec::with_capacity(8 * n);
        let mut sys_u32 = Vec::with_capacity(2 * n);
        let mut state = Vec::with_capacity(8 * n);
        for i in 0..n {
            let b = e.block(i);
            sys_real.extend_from_slice(&[b.p, b.alpha, b.r, b.uplift, b.overturn, 0.0, 0.0, 0.0]);
            sys_u32.push(e.motion[i] as u32);
            sys_u32.push(e.history_slot[i].map_or(NO_HISTORY, |s| s as u32));
            let s = SysState::initial(e.theta0[i], e.omega0[i]);
            state.extend_from_slice(&[s.y.th, s.y.om, s.side, s.peak, s.peak_time, 0.0, 0.0, 0.0]);
        }
        let (motion_index, accel) = motion_table(&e.motions);
        let slots = e.options.history.as_ref().map_or(0, |h| h.systems.len());
        let hist = vec![0u8; (2 * slots * e.history_len()) * real_size(p) as usize];
        let params = uniform(d, "params", std::mem::size_of::<Params>());
        let buffers = vec![
            storage(d, "globals", &real_bytes(&globals, p), false)?,
            storage(d, "systems", &real_bytes(&sys_real, p), false)?,
            storage(d, "system indices", bytemuck::cast_slice(&sys_u32), false)?,
            storage(
                d,
                "motion index",
                bytemuck::cast_slice(&motion_index),
                false,
            )?,
            storage(d, "accelerations", &real_bytes(&accel, p), false)?,
            storage(d, "state", &real_bytes(&state, p), true)?,
            storage(d, "counts", &vec![0u8; 8 * n], true)?,
            storage(d, "histories", &hist, true)?,
        ];
        Ok(Uploaded { params, buffers })
    }

    fn dispatch(&self, e: &Ensemble, up: &Uploaded) -> Result<(), EnsembleError> {
        let mut bound = vec![&up.params];
        bound.extend(up.buffers.iter());
        let group = bind_group(&self.device, &self.kernel, &bound);
        let hist = e.options.history.as_ref();
        let steps = Steps {
            pipeline: &self.kernel,
            group: &group,
            params: &up.params,
            n: e.len(),
            n_steps: e.n_steps,
            substeps: e.options.substeps,
        };
        self.dispatch_steps(&steps, |k0, k1, row| {
            let params = Params {
                n: e.len() as u32,
                k0,
                k1,
                substeps: e.options.substeps,
                hist_every: hist.map_or(1, |h| h.every as u32),
                hist_len: e.history_len() as u32,
                max_events: e.options.max_events_per_step,
                newton: e.options.newton_iterations,
                row,
                pad: [0; 3],
            };
            bytemuck::bytes_of(&params).to_vec()
        })
    }

    fn collect(&self, e: &Ensemble, up: &Uploaded) -> Result<EnsembleResult, EnsembleError> {
        let p = self.precision;
        let n = e.len();
        let read = |b: &wgpu::Buffer, size: u64| read_back(&self.device, &self.queue, b, size);
        let state = real_values(&read(&up.buffers[5], 8 * n as u64 * real_size(p))?, p);
        let counts: Vec<u32> = bytemuck::pod_collect_to_vec(&read(&up.buffers[6], 8 * n as u64)?);
        let len = e.history_len();
        let histories = match &e.options.history {
            Some(h) if !h.systems.is_empty() => {
                let size = (2 * h.systems.len() * len) as u64 * real_size(p);
                let v = real_values(&read(&up.buffers[7], size)?, p);
                h.systems
                    .iter()
                    .enumerate()
                    .map(|(slot, &system)| {
                        let s = &v[2 * slot * len..2 * (slot + 1) * len];
                        History {
                            system,
                            t: (0..len)
                                .map(|i| (i * h.every) as f64 * e.motions.dt())
                                .collect(),
                            theta: s.iter().step_by(2).copied().collect(),
                            omega: s.iter().skip(1).step_by(2).copied().collect(),
                        }
                    })
                    .collect()
            }
            _ => Vec::new(),
        };
        self.errors.take()?;
        let field = |k: usize| {
            state
                .iter()
                .skip(k)
                .step_by(8)
                .copied()
                .collect::<Vec<f64>>()
        };
        Ok(EnsembleResult {
            final_theta: field(0),
            final_omega: field(1),
            final_at_rest: field(2).iter().map(|&s| s == 0.0).collect(),
            peak: field(3),
            peak_time: field(4),
            overturn_time: field(5),
            impacts: counts.iter().step_by(2).copied().collect(),
            overturned: counts.iter().skip(1).step_by(2).map(|&c| c != 0).collect(),
            alpha: e.alpha.clone(),
            histories,
            backend: self.describe(),
            precision: p,
        })
    }
}

impl EnsembleBackend for Wgpu {
    fn describe(&self) -> String {
        format!(
            "wgpu ({}, {:?}, {}, {})",
            self.info.name,
            self.info.backend,
            if self.is_software() {
                "software"
            } else {
                "hardware"
            },
            match self.precision {
                Precision::F64 => "f64",
                Precision::F32 => "f32",
            }
        )
    }

    fn precision(&self) -> Precision {
        self.precision
    }

    fn run(&self, ensemble: &Ensemble) -> Result<EnsembleResult, EnsembleError> {
        let up = self.upload(ensemble)?;
        if ensemble.n_steps > 0 {
            self.dispatch(ensemble, &up)?;
        }
        self.collect(ensemble, &up)
    }
}
