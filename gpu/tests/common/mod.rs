//! Shared helpers of the integration tests.
#![allow(dead_code)]

pub mod cases;
pub mod columns;

#[cfg(feature = "wgpu")]
use seisfe_gpu::{EnsembleBackend, Precision, Wgpu};
#[cfg(feature = "wgpu")]
use std::sync::OnceLock;

/// The software-or-hardware f64 device, opened once per test binary; `None` (with a note
/// printed) when the machine has no adapter at all.
#[cfg(feature = "wgpu")]
pub fn device() -> Option<&'static Wgpu> {
    static DEVICE: OnceLock<Option<Wgpu>> = OnceLock::new();
    DEVICE
        .get_or_init(|| match Wgpu::new() {
            Ok(w) => Some(w),
            Err(e) => {
                eprintln!(
                    "SKIPPED: no usable GPU adapter ({e}); install mesa-vulkan-drivers libvulkan1"
                );
                None
            }
        })
        .as_ref()
}

/// The first adapter opened in f32 (checked to be f32); `None` (with a note printed) when
/// the machine has no adapter.
#[cfg(feature = "wgpu")]
pub fn f32_device() -> Option<Wgpu> {
    let Some(adapter) = Wgpu::adapters().into_iter().next() else {
        eprintln!("SKIPPED: no GPU adapter");
        return None;
    };
    let gpu = Wgpu::from_adapter(&adapter, seisfe_gpu::wgpu::PrecisionRequest::F32).unwrap();
    assert_eq!(gpu.precision(), Precision::F32);
    Some(gpu)
}

/// How an f32 run `g` departs from the f64 run `c`: the systems `clear(i)` that neither
/// overturned, the worst relative peak difference over them, and the number of systems
/// whose overturn flags differ.
pub fn single_precision_gap(
    peak: (&[f64], &[f64]),
    overturned: (&[bool], &[bool]),
    clear: impl Fn(usize) -> bool,
) -> (Vec<usize>, f64, usize) {
    let (c, g) = overturned;
    let n = c.len();
    let survivors: Vec<usize> = (0..n).filter(|&i| !c[i] && !g[i] && clear(i)).collect();
    let worst = survivors
        .iter()
        .map(|&i| (peak.0[i] - peak.1[i]).abs() / peak.0[i])
        .fold(0.0, f64::max);
    let flags = (0..n).filter(|&i| c[i] != g[i]).count();
    (survivors, worst, flags)
}

/// SplitMix64: a small deterministic generator for random parameters.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}
