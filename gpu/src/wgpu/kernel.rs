//! What the column and podium kernels share on the host side: compilation on first use,
//! their 8-word `Params` uniform, and the motion table upload.

use super::gpu_io::pipeline;
use crate::error::EnsembleError;
use crate::motions::MotionSet;
use std::sync::OnceLock;

/// Mirrors the `Params` of `shaders/steps.wgsl`, shared by the column and podium kernels
/// (8 u32, 32 bytes).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct Params {
    pub n: u32,
    pub k0: u32,
    pub k1: u32,
    pub substeps: u32,
    pub max_events: u32,
    pub iterations: u32,
    pub row: u32,
    pub pad: u32,
}

/// The kernel held in `cell`, compiled from `source()` (entry point `entry`) on first use.
pub(super) fn lazy_kernel<'a>(
    cell: &'a OnceLock<wgpu::ComputePipeline>,
    device: &wgpu::Device,
    source: impl FnOnce() -> String,
    entry: &str,
) -> Result<&'a wgpu::ComputePipeline, EnsembleError> {
    if let Some(k) = cell.get() {
        return Ok(k);
    }
    let k = pipeline(device, &source(), entry)?;
    Ok(cell.get_or_init(|| k))
}

/// The motions as the shaders read them: per motion its first sample and sample count
/// into the concatenated accelerations, then the accelerations.
pub(super) fn motion_table(motions: &MotionSet) -> (Vec<u32>, Vec<f64>) {
    let mut motion_index = Vec::with_capacity(2 * motions.len());
    let mut accel = Vec::new();
    for m in 0..motions.len() {
        let samples = motions.samples(m).unwrap_or(&[]);
        motion_index.push(accel.len() as u32);
        motion_index.push(samples.len() as u32);
        accel.extend_from_slice(samples);
    }
    (motion_index, accel)
}

/// An uninitialised uniform buffer of `size` bytes that the host writes per dispatch.
pub(super) fn uniform(device: &wgpu::Device, label: &str, size: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
