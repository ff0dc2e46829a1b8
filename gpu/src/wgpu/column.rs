//! The column-foundation ensemble on the device: upload, dispatch, read back.

use super::dispatch::Steps;
use super::gpu_io::{bind_group, read_back, real_bytes, real_size, real_values, storage};
use super::kernel::{lazy_kernel, motion_table, uniform, Params};
use super::shader::column_source;
use super::Wgpu;
use crate::backend::EnsembleBackend;
use crate::column::scheme::ColumnState;
use crate::column::{ColumnBackend, ColumnEnsemble, ColumnResult};
use crate::error::EnsembleError;
use seisfe_rocking::flexible::ImpactMechanism;

/// Reals per system in the parameter buffer, and in the state buffer.
const SYS: usize = 12;
const STRIDE: usize = 10;

impl Wgpu {
    /// The column kernel, compiled on first use.
    fn column_kernel(&self) -> Result<&wgpu::ComputePipeline, EnsembleError> {
        lazy_kernel(
            &self.column_kernel,
            &self.device,
            || column_source(self.precision),
            "column",
        )
    }
}

impl ColumnBackend for Wgpu {
    fn run_columns(&self, e: &ColumnEnsemble) -> Result<ColumnResult, EnsembleError> {
        let kernel = self.column_kernel()?;
        let p = self.precision;
        let d = &self.device;
        let n = e.len();
        let mut sys_real = Vec::with_capacity(SYS * n);
        let mut state = Vec::with_capacity(STRIDE * n);
        for (i, s) in e.specs().iter().enumerate() {
            let c = &s.column;
            let k = e.consts(i);
            sys_real.extend_from_slice(&[
                c.m,
                c.m_b,
                c.i_bc,
                c.height,
                c.b,
                c.wn,
                c.xi,
                c.g,
                k.overturn,
                s.scale,
                match s.mechanism {
                    ImpactMechanism::FullContact => 0.0,
                    ImpactMechanism::CheckUplift => 1.0,
                },
                0.0,
            ]);
            let st = ColumnState::initial(c, s.initial);
            state.extend_from_slice(&st.y);
            state.extend_from_slice(&[
                st.side,
                st.peak_theta,
                st.peak_theta_time,
                st.peak_drift,
                st.peak_drift_time,
                st.overturn_time,
            ]);
        }
        let sys_u32: Vec<u32> = e.specs().iter().map(|s| s.motion as u32).collect();
        let (motion_index, accel) = motion_table(e.motions());
        let params = uniform(d, "column params", std::mem::size_of::<Params>());
        let globals = [e.motions().dt(), e.step(), e.options().rest_velocity];
        let buffers = [
            storage(d, "globals", &real_bytes(&globals, p), false)?,
            storage(d, "systems", &real_bytes(&sys_real, p), false)?,
            storage(d, "system motions", bytemuck::cast_slice(&sys_u32), false)?,
            storage(
                d,
                "motion index",
                bytemuck::cast_slice(&motion_index),
                false,
            )?,
            storage(d, "accelerations", &real_bytes(&accel, p), false)?,
            storage(d, "state", &real_bytes(&state, p), true)?,
            storage(d, "counts", &vec![0u8; 8 * n], true)?,
        ];
        let mut bound = vec![&params];
        bound.extend(buffers.iter());
        let group = bind_group(d, kernel, &bound);
        let o = e.options();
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
                iterations: e.iterations(),
                row,
                pad: 0,
            };
            bytemuck::bytes_of(&params).to_vec()
        })?;
        let size = (STRIDE * n) as u64 * real_size(p);
        let out = real_values(&read_back(d, &self.queue, &buffers[5], size)?, p);
        let counts: Vec<u32> =
            bytemuck::pod_collect_to_vec(&read_back(d, &self.queue, &buffers[6], 8 * n as u64)?);
        self.errors.take()?;
        let states: Vec<ColumnState> = out
            .chunks_exact(STRIDE)
            .zip(counts.chunks_exact(2))
            .map(|(v, c)| ColumnState {
                y: [v[0], v[1], v[2], v[3]],
                side: v[4],
                peak_theta: v[5],
                peak_theta_time: v[6],
                peak_drift: v[7],
                peak_drift_time: v[8],
                overturn_time: v[9],
                impacts: c[0],
                overturned: c[1] != 0,
            })
            .collect();
        Ok(e.result(&states, self.describe(), p))
    }
}
