// sin and cos in f64 from + - * and round only (the f64 builtins of some drivers, llvmpipe
// among them, are computed in f32 or not at all).
//
// Argument reduction (Cody-Waite): k = round(x 2/pi), r = x - k pi/2 with pi/2 split into
// PIO2_1 + PIO2_2 + PIO2_3, the first two with 33 significant bits so that k * PIO2_i is
// exact for |k| < 2^20 (|x| < 1.6e6); r lies in [-pi/4, pi/4] (to rounding).
// Kernels: polynomials of sin (to r^13) and cos (to r^14), Chebyshev fits in z = r^2 on
// [0, (pi/4)^2] with errors under 0.1 ulp; the coefficients SIN_1..SIN_6, COS_2..COS_7 are
// written by the host from seisfe_gpu's trig.rs, which evaluates the same kernels on the CPU.

const TWO_OVER_PI: f64 = 0.6366197723675814;
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;

fn sin_kernel(r: f64) -> f64 {
    let z = r * r;
    let p = SIN_1 + z * (SIN_2 + z * (SIN_3 + z * (SIN_4 + z * (SIN_5 + z * SIN_6))));
    return r + r * z * p;
}

fn cos_kernel(r: f64) -> f64 {
    let z = r * r;
    let p = COS_2 + z * (COS_3 + z * (COS_4 + z * (COS_5 + z * (COS_6 + z * COS_7))));
    return (1.0 - 0.5 * z) + z * z * p;
}

struct Reduced {
    r: f64,
    q: i32,
}

fn reduce(x: f64) -> Reduced {
    let k = round(x * TWO_OVER_PI);
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    return Reduced(r, i32(k) & 3);
}

fn rsin(x: f64) -> f64 {
    let a = reduce(x);
    switch a.q {
        case 0: { return sin_kernel(a.r); }
        case 1: { return cos_kernel(a.r); }
        case 2: { return -sin_kernel(a.r); }
        default: { return -cos_kernel(a.r); }
    }
}

fn rcos(x: f64) -> f64 {
    let a = reduce(x);
    switch a.q {
        case 0: { return cos_kernel(a.r); }
        case 1: { return -sin_kernel(a.r); }
        case 2: { return -cos_kernel(a.r); }
        default: { return sin_kernel(a.r); }
    }
}
