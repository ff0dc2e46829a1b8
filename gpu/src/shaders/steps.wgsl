// The uniform of the column and podium kernels (prepended by the host, after
// bindings.wgsl). Mirrors wgpu/kernel.rs `Params`.

struct Params {
    n: u32,          // number of systems
    k0: u32,         // first motion step of this dispatch
    k1: u32,         // one past the last
    substeps: u32,
    max_events: u32,
    iterations: u32, // Illinois iterations per event
    row: u32,        // invocations per row of the 2D dispatch
    pad0: u32,
}
