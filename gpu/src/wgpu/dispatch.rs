//! Dispatching a kernel over the motion steps in chunks, with progress and cancellation.

use super::gpu_io::workgroups;
use super::Wgpu;
use crate::control::Control;
use crate::error::EnsembleError;

/// Default system-substeps per dispatch: keeps each submission short (watchdogs of
/// desktop GPUs).
pub(super) const WORK_PER_DISPATCH: usize = 1 << 24;

/// One kernel's dispatches: its pipeline and bind group, the uniform buffer of its
/// parameters, the number of systems, motion steps and substeps.
pub(super) struct Steps<'a> {
    pub pipeline: &'a wgpu::ComputePipeline,
    pub group: &'a wgpu::BindGroup,
    pub params: &'a wgpu::Buffer,
    pub n: usize,
    pub n_steps: usize,
    pub substeps: u32,
}

impl Wgpu {
    /// Dispatches motion steps `k0..k1` chunk by chunk, writing `params(k0, k1, row)`
    /// (`row`: invocations per row of the 2D dispatch) to the uniform buffer before each.
    /// With a [`Control`], checks for cancellation before every dispatch and waits for
    /// each to finish to report progress.
    pub(super) fn dispatch_steps(
        &self,
        d: &Steps<'_>,
        params: impl Fn(u32, u32, u32) -> Vec<u8>,
    ) -> Result<(), EnsembleError> {
        let (x, y, row) = workgroups(d.n);
        let per_step = d.n * d.substeps as usize;
        let chunk = (self.work_per_dispatch / per_step.max(1)).max(1);
        let control = self.control.as_ref();
        if let Some(c) = control {
            c.start(d.n);
        }
        let mut k0 = 0;
        while k0 < d.n_steps {
            if control.is_some_and(Control::is_cancelled) {
                return Err(EnsembleError::Cancelled);
            }
            let k1 = (k0 + chunk).min(d.n_steps);
            self.queue
                .write_buffer(d.params, 0, &params(k0 as u32, k1 as u32, row));
            let mut encoder = self
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
            {
                let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
                pass.set_pipeline(d.pipeline);
                pass.set_bind_group(0, d.group, &[]);
                pass.dispatch_workgroups(x, y, 1);
            }
            self.queue.submit(Some(encoder.finish()));
            self.errors.take()?;
            if let Some(c) = control {
                self.device
                    .poll(wgpu::PollType::wait_indefinitely())
                    .map_err(|e| EnsembleError::Gpu(format!("waiting for the device: {e}")))?;
                c.set_done(d.n * k1 / d.n_steps);
            }
            k0 = k1;
        }
        if control.is_some_and(Control::is_cancelled) {
            return Err(EnsembleError::Cancelled);
        }
        Ok(())
    }
}
