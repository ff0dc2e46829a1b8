//! Shared helpers of the integration tests.
#![allow(dead_code)]

pub mod cases;
pub mod columns;

use seisfe_gpu::Wgpu;
use std::sync::OnceLock;

/// The software-or-hardware f64 device, opened once per test binary; `None` (with a note
/// printed) when the machine has no adapter at all.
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
