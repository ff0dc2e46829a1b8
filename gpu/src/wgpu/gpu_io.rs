//! Small helpers around wgpu: buffers from host data, read-back, error capture.

use crate::backend::Precision;
use crate::error::EnsembleError;
use std::sync::{Arc, Mutex};
use wgpu::util::DeviceExt;

/// Host values as the bytes of the shader's `real` type.
pub(crate) fn real_bytes(values: &[f64], precision: Precision) -> Vec<u8> {
    match precision {
        Precision::F64 => bytemuck::cast_slice(values).to_vec(),
        Precision::F32 => {
            let v: Vec<f32> = values.iter().map(|&x| x as f32).collect();
            bytemuck::cast_slice(&v).to_vec()
        }
    }
}

/// Bytes of the shader's `real` type as host values.
pub(crate) fn real_values(bytes: &[u8], precision: Precision) -> Vec<f64> {
    match precision {
        Precision::F64 => bytemuck::pod_collect_to_vec::<u8, f64>(bytes),
        Precision::F32 => bytemuck::pod_collect_to_vec::<u8, f32>(bytes)
            .into_iter()
            .map(f64::from)
            .collect(),
    }
}

/// Bytes per `real`.
pub(crate) fn real_size(precision: Precision) -> u64 {
    match precision {
        Precision::F64 => 8,
        Precision::F32 => 4,
    }
}

/// A storage buffer holding `bytes` (padded to at least 16 bytes: empty bindings are
/// not allowed), checked against the device's limits.
pub(crate) fn storage(
    device: &wgpu::Device,
    label: &'static str,
    bytes: &[u8],
    copy_src: bool,
) -> Result<wgpu::Buffer, EnsembleError> {
    let limits = device.limits();
    let limit = limits
        .max_storage_buffer_binding_size
        .min(limits.max_buffer_size);
    if bytes.len() as u64 > limit {
        return Err(EnsembleError::TooLarge {
            buffer: label,
            bytes: bytes.len() as u64,
            limit,
        });
    }
    let mut padded;
    let contents = if bytes.len() < 16 {
        padded = bytes.to_vec();
        padded.resize(16, 0);
        &padded[..]
    } else {
        bytes
    };
    let mut usage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST;
    if copy_src {
        usage |= wgpu::BufferUsages::COPY_SRC;
    }
    Ok(
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents,
            usage,
        }),
    )
}

/// Copies `size` bytes of `buffer` back to the host.
pub(crate) fn read_back(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
    size: u64,
) -> Result<Vec<u8>, EnsembleError> {
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("read-back"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
    queue.submit(Some(encoder.finish()));
    let slice = staging.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| EnsembleError::Gpu(format!("waiting for the device: {e}")))?;
    rx.recv()
        .map_err(|e| EnsembleError::Gpu(format!("read-back never completed: {e}")))?
        .map_err(|e| EnsembleError::Gpu(format!("mapping the read-back buffer: {e}")))?;
    let bytes = slice.get_mapped_range().to_vec();
    staging.unmap();
    Ok(bytes)
}

/// Errors the device reported outside an error scope.
#[derive(Debug, Clone, Default)]
pub(crate) struct ErrorSink(Arc<Mutex<Vec<String>>>);

impl ErrorSink {
    /// Installs the sink as the device's handler of uncaptured errors (instead of a panic).
    pub fn install(device: &wgpu::Device) -> Self {
        let sink = Self::default();
        let store = sink.0.clone();
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut v) = store.lock() {
                v.push(e.to_string());
            }
        }));
        sink
    }

    /// The first error reported since the last call, if any.
    pub fn take(&self) -> Result<(), EnsembleError> {
        let mut v = self
            .0
            .lock()
            .map_err(|_| EnsembleError::Gpu("error sink poisoned".into()))?;
        let first = v.drain(..).next();
        match first {
            Some(e) => Err(EnsembleError::Gpu(e)),
            None => Ok(()),
        }
    }
}

/// Compiles `source` and builds the compute pipeline of `entry`, with validation errors
/// (WGSL that naga rejects, e.g. an f64 builtin it cannot lower) returned, not panicking.
pub(crate) fn pipeline(
    device: &wgpu::Device,
    source: &str,
    entry: &str,
) -> Result<wgpu::ComputePipeline, EnsembleError> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(entry),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(entry),
        layout: None,
        module: &module,
        entry_point: Some(entry),
        compilation_options: wgpu::PipelineCompilationOptions::default(),
        cache: None,
    });
    match pollster::block_on(scope.pop()) {
        Some(e) => Err(EnsembleError::Gpu(format!("shader `{entry}`: {e}"))),
        None => Ok(pipeline),
    }
}

/// A bind group of `buffers` at bindings 0, 1, ... of group 0 of `pipeline`.
pub(crate) fn bind_group(
    device: &wgpu::Device,
    pipeline: &wgpu::ComputePipeline,
    buffers: &[&wgpu::Buffer],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry<'_>> = buffers
        .iter()
        .enumerate()
        .map(|(i, b)| wgpu::BindGroupEntry {
            binding: i as u32,
            resource: b.as_entire_binding(),
        })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries,
    })
}

/// Workgroups (x, y) of size 64 covering `n` invocations, and invocations per row.
pub(crate) fn workgroups(n: usize) -> (u32, u32, u32) {
    let groups = n.div_ceil(64).max(1);
    let x = groups.min(65_535);
    let y = groups.div_ceil(x);
    (x as u32, y as u32, (x * 64) as u32)
}
