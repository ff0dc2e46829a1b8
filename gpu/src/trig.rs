//! sin and cos in f64 from + - * fma and bit operations only: the algorithm of the shader's
//! `shaders/trig_f64.wgsl` (Cody-Waite reduction by π/2, polynomial kernels to r^13 and
//! r^14), written branch-free so that LLVM vectorises it across the lanes of
//! [`crate::backend`]'s CPU chunks. Both backends evaluate Eq. 4.3 with it, so they differ
//! only by which `a * b + c` are fused: here the polynomial steps always are (`mul_add`,
//! one `vfmadd` where the CPU has FMA, which the CPU backend's dispatch selects; a correctly
//! rounded library call elsewhere), on the device as its compiler contracts.

/// 2/π, rounded (the shader's `TWO_OVER_PI`).
const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// π/2 split in three: the first two with 33 significant bits, so `k PIO2_i` is exact for
/// `|k| < 2^20` (|x| < 1.6e6).
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_795_950_6e-21;
/// 1.5 · 2^52: adding it rounds to an integer (ties to even, as WGSL's `round`), whose low
/// bits then hold `k mod 4` in two's complement.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// Coefficients of r^3, r^5, ..., r^13 of sin (`SIN_1..SIN_6` in the shader): the
/// Chebyshev fit (mpmath `chebyfit`, 40 digits) of `(sin r - r) / r³` as a quintic in
/// `z = r²` over `[0, (π/4)²]`, fit error 2.0e-17 (0.1 ulp of sin after the factor `z`).
pub(crate) const SIN: [f64; 6] = [
    -0.166_666_666_666_666_66,
    0.008_333_333_333_330_948,
    -0.000_198_412_698_367_585_74,
    2.755_731_610_255_244e-6,
    -2.505_113_184_500_362_4e-8,
    1.591_812_929_486_660_8e-10,
];
/// Coefficients of r^4, r^6, ..., r^14 of cos (`COS_2..COS_7` in the shader): the same fit
/// of `(cos r - 1 + r²/2) / r⁴`, fit error 1.3e-18.
pub(crate) const COS: [f64; 6] = [
    0.041_666_666_666_666_664,
    -0.001_388_888_888_888_739_8,
    2.480_158_729_876_569e-5,
    -2.755_731_727_172_979_3e-7,
    2.087_614_626_840_32e-9,
    -1.138_263_242_552_171_7e-11,
];

/// `c[0] + z (c[1] + z (... + z c[5]))`, Horner from the innermost term as the shader,
/// each step one fused multiply-add.
#[inline(always)]
fn horner(c: &[f64; 6], z: f64) -> f64 {
    let mut p = c[5];
    let mut i = 5;
    while i > 0 {
        i -= 1;
        p = z.mul_add(p, c[i]);
    }
    p
}

/// The polynomial kernels on the reduced argument `r` (|r| <= π/4): `(sin r, cos r)`.
#[inline(always)]
fn kernels(r: f64) -> (f64, f64) {
    let z = r * r;
    let s = (r * z).mul_add(horner(&SIN, z), r);
    let c = (z * z).mul_add(horner(&COS, z), 1.0 - 0.5 * z);
    (s, c)
}

/// Largest |x| for which [`sin_cos_reduced`] is [`sin_cos`]: there `x · 2/π` rounds to
/// `k = 0`, the reduction leaves `r = x` exactly and the quadrant is 0.
pub(crate) const REDUCED_RANGE: f64 = std::f64::consts::FRAC_PI_4;

/// `(sin x, cos x)` for |x| <= [`REDUCED_RANGE`], bit for bit what [`sin_cos`] gives there
/// (no argument reduction, no quadrant selection).
#[inline(always)]
pub(crate) fn sin_cos_reduced(x: f64) -> (f64, f64) {
    kernels(x)
}

/// `(sin x, cos x)`: [`sin_cos_reduced`] where |x| <= [`REDUCED_RANGE`], else
/// [`sin_cos`] (the same numbers, one branch; for the scalar scheme).
#[inline(always)]
pub(crate) fn sin_cos_branching(x: f64) -> (f64, f64) {
    if x.abs() <= REDUCED_RANGE {
        sin_cos_reduced(x)
    } else {
        sin_cos(x)
    }
}

/// `(sin x, cos x)`, to about 1 ulp for |x| up to 1e3 (tests/trig.rs), branch-free.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    let shifted = x * TWO_OVER_PI + ROUND;
    let k = shifted - ROUND;
    let q = shifted.to_bits();
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let (s, c) = kernels(r);
    // quadrant q: sin x = s, c, -s, -c and cos x = c, -s, -c, s
    let swap = 0u64.wrapping_sub(q & 1);
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let sin = (sb & !swap) | (cb & swap);
    let cos = (cb & !swap) | (sb & swap);
    (
        f64::from_bits(sin ^ ((q & 2) << 62)),
        f64::from_bits(cos ^ ((q.wrapping_add(1) & 2) << 62)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_are_close_to_the_taylor_series() {
        // (-1)^k / (2k+1)! and (-1)^k / (2k)!: the fit departs from them only in the
        // highest terms, where it absorbs the truncated tail
        let taylor = |n: u32| (1..=n).map(f64::from).product::<f64>().recip();
        for k in 0..6 {
            let sign = if k % 2 == 0 { -1.0 } else { 1.0 };
            let rel = [1e-15, 1e-12, 1e-9, 1e-6, 1e-4, 2e-2][k];
            assert!((SIN[k] - sign * taylor(2 * k as u32 + 3)).abs() <= rel * SIN[k].abs());
            assert!((COS[k] + sign * taylor(2 * k as u32 + 4)).abs() <= rel * COS[k].abs());
        }
    }

    #[test]
    fn matches_libm_to_rounding_over_minus_1e3_to_1e3() {
        let mut worst: f64 = 0.0;
        for i in 0..200_001 {
            let x = -1e3 + i as f64 * 0.009_999_87;
            let (s, c) = sin_cos(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        }
        // quadrant boundaries and their neighbours
        for k in -636..=636 {
            let x = k as f64 * std::f64::consts::FRAC_PI_2;
            for y in [
                x,
                x.next_up(),
                x.next_down(),
                x + std::f64::consts::FRAC_PI_4,
            ] {
                let (s, c) = sin_cos(y);
                worst = worst.max((s - y.sin()).abs()).max((c - y.cos()).abs());
            }
        }
        assert!(worst <= 2.3e-16, "{worst:e}");
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn the_reduced_form_is_bit_identical_inside_its_range() {
        let edge = REDUCED_RANGE;
        let mut xs: Vec<f64> = (0..=100_000)
            .map(|i| -edge + 2.0 * edge * f64::from(i) / 100_000.0)
            .collect();
        xs.extend([
            edge,
            -edge,
            edge.next_down(),
            -edge.next_down(),
            0.0,
            -0.0,
            1e-300,
        ]);
        for x in xs {
            let (a, b) = (sin_cos(x), sin_cos_reduced(x));
            assert_eq!(a.0.to_bits(), b.0.to_bits(), "sin {x:e}");
            assert_eq!(a.1.to_bits(), b.1.to_bits(), "cos {x:e}");
        }
    }
}
