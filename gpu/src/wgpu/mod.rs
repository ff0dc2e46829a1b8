//! The wgpu backend: the scheme of [`crate::Ensemble`] as a WGSL compute shader, one
//! invocation per system, f64 where the adapter has [`wgpu::Features::SHADER_F64`].

mod column;
mod dispatch;
mod gpu_io;
mod kernel;
mod podium;
mod run;
mod selftest;
mod shader;
mod trig;

pub use shader::Trig;

use crate::backend::Precision;
use crate::control::Control;
use crate::error::EnsembleError;
use gpu_io::ErrorSink;
use std::sync::OnceLock;

/// Which precision to ask of an adapter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PrecisionRequest {
    /// f64 where the adapter has `SHADER_F64`, else f32.
    #[default]
    Auto,
    /// f64 or fail.
    F64,
    /// f32 even where f64 is available.
    F32,
}

/// A wgpu device ready to run ensembles: adapter, device, queue and the compiled kernel.
/// Building one runs a self-test against the CPU (our trig functions at sample points and
/// a small ensemble, see [`Wgpu::from_adapter`]); a device that fails it is rejected.
pub struct Wgpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    precision: Precision,
    kernel: wgpu::ComputePipeline,
    /// The column-foundation kernel, compiled on first use.
    column_kernel: OnceLock<wgpu::ComputePipeline>,
    /// The podium kernel, compiled on first use.
    podium_kernel: OnceLock<wgpu::ComputePipeline>,
    errors: ErrorSink,
    control: Option<Control>,
    /// System-substeps per dispatch.
    work_per_dispatch: usize,
}

impl std::fmt::Debug for Wgpu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Wgpu")
            .field("adapter", &self.info.name)
            .field("backend", &self.info.backend)
            .field("precision", &self.precision)
            .finish()
    }
}

/// Whether an adapter is a software rasterizer (llvmpipe / lavapipe, WARP, SwiftShader).
pub fn is_software(info: &wgpu::AdapterInfo) -> bool {
    info.device_type == wgpu::DeviceType::Cpu
}

impl Wgpu {
    /// All adapters of the native backends, hardware ones first, then software ones.
    pub fn adapters() -> Vec<wgpu::Adapter> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::PRIMARY,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let mut adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::PRIMARY));
        adapters.sort_by_key(|a| is_software(&a.get_info()));
        adapters
    }

    /// The first adapter that opens and passes the self-test, hardware preferred, with
    /// [`PrecisionRequest::Auto`].
    pub fn new() -> Result<Self, EnsembleError> {
        let mut why = Vec::new();
        for adapter in Self::adapters() {
            match Self::from_adapter(&adapter, PrecisionRequest::Auto) {
                Ok(w) => return Ok(w),
                Err(e) => why.push(e.to_string()),
            }
        }
        if why.is_empty() {
            why.push("no Vulkan/Metal/DX12 adapter found (for software Vulkan install mesa-vulkan-drivers and libvulkan1)".into());
        }
        Err(EnsembleError::NoAdapter(why.join("; ")))
    }

    /// Opens `adapter` with the precision asked for, compiles the kernel and runs the
    /// self-test: our sin and cos at 200 points of [-1e3, 1e3] against the host's
    /// (absolute error at most 1e-14 in f64, 1e-4 in f32 at the f32-rounded points) and 16 blocks under a pulse
    /// against the [`crate::Cpu`] backend (peak rotation to 1e-9 relative in f64, 1e-2 in
    /// f32). Failing either rejects the device ([`EnsembleError::DeviceRejected`]).
    pub fn from_adapter(
        adapter: &wgpu::Adapter,
        request: PrecisionRequest,
    ) -> Result<Self, EnsembleError> {
        let info = adapter.get_info();
        let has_f64 = adapter.features().contains(wgpu::Features::SHADER_F64);
        let precision = match (request, has_f64) {
            (PrecisionRequest::F32, _) | (PrecisionRequest::Auto, false) => Precision::F32,
            (_, true) => Precision::F64,
            (PrecisionRequest::F64, false) => {
                return Err(EnsembleError::DeviceRejected {
                    adapter: info.name,
                    reason: "f64 requested but the adapter lacks SHADER_F64".into(),
                })
            }
        };
        let required_features = if precision == Precision::F64 {
            wgpu::Features::SHADER_F64
        } else {
            wgpu::Features::empty()
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("seisfe-gpu"),
            required_features,
            required_limits: adapter.limits(),
            ..Default::default()
        }))
        .map_err(|e| EnsembleError::DeviceRejected {
            adapter: info.name.clone(),
            reason: format!("device request failed: {e}"),
        })?;
        let errors = ErrorSink::install(&device);
        let kernel = gpu_io::pipeline(&device, &shader::ensemble_source(precision), "ensemble")
            .map_err(|e| EnsembleError::DeviceRejected {
                adapter: info.name.clone(),
                reason: e.to_string(),
            })?;
        let w = Self {
            device,
            queue,
            info,
            precision,
            kernel,
            column_kernel: OnceLock::new(),
            podium_kernel: OnceLock::new(),
            errors,
            control: None,
            work_per_dispatch: dispatch::WORK_PER_DISPATCH,
        };
        w.self_test().map_err(|e| EnsembleError::DeviceRejected {
            adapter: w.info.name.clone(),
            reason: e.to_string(),
        })?;
        Ok(w)
    }

    /// The same device reporting progress to, and stopping at the request of, `control`
    /// (checked before every dispatch; progress advances by dispatch, counting every
    /// system as done in proportion to the motion steps dispatched).
    pub fn with_control(mut self, control: Control) -> Self {
        self.control = Some(control);
        self
    }

    /// The same device dispatching at most `system_substeps` (at least 1; default 2^24)
    /// system-substeps per submission: smaller keeps each submission under the watchdog
    /// of a desktop GPU and makes cancellation and progress finer, at some cost in
    /// throughput.
    pub fn with_dispatch_work(mut self, system_substeps: usize) -> Self {
        self.work_per_dispatch = system_substeps.max(1);
        self
    }

    /// The adapter's description.
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.info
    }

    /// Whether the adapter is a software rasterizer.
    pub fn is_software(&self) -> bool {
        is_software(&self.info)
    }
}
