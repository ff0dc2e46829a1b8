// The bindings shared by the ensemble, column and podium kernels (prepended by the host
// before the kernel). Each kernel declares its own `Params` and documents its layout of
// globals, sys_real, sys_u32, state and counts.

@group(0) @binding(0) var<uniform> P: Params;
@group(0) @binding(1) var<storage, read> globals: array<real>;
@group(0) @binding(2) var<storage, read> sys_real: array<real>;
@group(0) @binding(3) var<storage, read> sys_u32: array<u32>;
@group(0) @binding(4) var<storage, read> motion_index: array<u32>;
@group(0) @binding(5) var<storage, read> accel: array<real>;
@group(0) @binding(6) var<storage, read_write> state: array<real>;
@group(0) @binding(7) var<storage, read_write> counts: array<u32>;
