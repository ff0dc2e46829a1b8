// The uniform and the bindings shared by the column and podium kernels (prepended by the
// host before the kernel; each kernel documents its layout of sys_real, sys_u32, state and
// counts). Mirrors wgpu/kernel.rs `Params`.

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

@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read> globals: array<real>;
@group(0) @binding(2) var<storage, read> sys_real: array<real>;
@group(0) @binding(3) var<storage, read> sys_u32: array<u32>;
@group(0) @binding(4) var<storage, read> motion_index: array<u32>;
@group(0) @binding(5) var<storage, read> accel: array<real>;
@group(0) @binding(6) var<storage, read_write> state: array<real>;
@group(0) @binding(7) var<storage, read_write> counts: array<u32>;

