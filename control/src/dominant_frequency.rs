//! Dominant frequency `Omega` of a ground motion for Eq. 3.11: the frequency at which the
//! Fourier amplitude spectrum of the record, `|A(f)| = |sum_k a_k exp(-2 pi i f t_k)| dt`,
//! peaks within a frequency band. The spectrum is scanned on a grid eight times finer than
//! the record's resolution `1 / T` and the peak is refined by golden-section search on the
//! continuous transform (no zero padding needed).

use crate::error::ControlError;
use std::f64::consts::PI;

const OBJECT: &str = "dominant frequency";

/// Fourier amplitude `|A(f)|` of the samples `acc` (step `dt`) at frequency `f` (Hz).
pub fn fourier_amplitude(acc: &[f64], dt: f64, f: f64) -> f64 {
    // rotate the phasor e^{-i w t_k} by a fixed step instead of calling sin/cos per sample
    let (s, c) = (-2.0 * PI * f * dt).sin_cos();
    let (mut re, mut im) = (0.0, 0.0);
    let (mut pr, mut pi) = (1.0f64, 0.0f64);
    for (k, &a) in acc.iter().enumerate() {
        re += a * pr;
        im += a * pi;
        (pr, pi) = (pr * c - pi * s, pr * s + pi * c);
        // renormalise now and then against rounding drift
        if k % 256 == 255 {
            let m = pr.hypot(pi);
            pr /= m;
            pi /= m;
        }
    }
    re.hypot(im) * dt
}

/// `Omega = 2 pi f_peak` (rad/s), `f_peak` the maximum of [`fourier_amplitude`] in
/// `band = (f_min, f_max)` Hz (`0 < f_min < f_max`, `f_max` at most the Nyquist frequency).
pub fn dominant_frequency(acc: &[f64], dt: f64, band: (f64, f64)) -> Result<f64, ControlError> {
    let bad = |name, value, reason| ControlError::InvalidParameter {
        object: OBJECT,
        name,
        value,
        reason,
    };
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(bad("dt", dt, "must be positive and finite"));
    }
    if acc.len() < 2 {
        return Err(bad(
            "number of samples",
            acc.len() as f64,
            "needs at least 2",
        ));
    }
    if let Some(i) = acc.iter().position(|a| !a.is_finite()) {
        return Err(ControlError::NonFinite {
            object: OBJECT,
            what: "acceleration record",
            row: i,
            col: 0,
        });
    }
    let nyquist = 0.5 / dt;
    if !(band.0 > 0.0 && band.1 > band.0 && band.1 <= nyquist * (1.0 + 1e-12)) {
        return Err(bad(
            "f_max",
            band.1,
            "band must satisfy 0 < f_min < f_max <= Nyquist",
        ));
    }
    let df = 1.0 / (8.0 * acc.len() as f64 * dt);
    let n = ((band.1 - band.0) / df).ceil() as usize;
    let grid = |i: usize| (band.0 + i as f64 * df).min(band.1);
    let best = (0..=n)
        .map(|i| (i, fourier_amplitude(acc, dt, grid(i))))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |p| p.0);
    // golden section on [f_best - df, f_best + df] (inside the band)
    let (mut lo, mut hi) = ((grid(best) - df).max(band.0), (grid(best) + df).min(band.1));
    let g = 0.5 * (5.0f64.sqrt() - 1.0);
    let amp = |f| fourier_amplitude(acc, dt, f);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut a1, mut a2) = (amp(x1), amp(x2));
    for _ in 0..60 {
        if a1 > a2 {
            hi = x2;
            (x2, a2) = (x1, a1);
            x1 = hi - g * (hi - lo);
            a1 = amp(x1);
        } else {
            lo = x1;
            (x1, a1) = (x2, a2);
            x2 = lo + g * (hi - lo);
            a2 = amp(x2);
        }
        if hi - lo < 1e-10 * hi {
            break;
        }
    }
    Ok(2.0 * PI * 0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sine of 1.7 Hz on a weaker 6 Hz one: Omega = 2 pi 1.7 (the transform of a whole
    /// number of cycles peaks at the sine's frequency up to the leakage of its mirror image).
    #[test]
    fn finds_the_strong_harmonic() {
        let dt = 0.01;
        let acc: Vec<f64> = (0..2000)
            .map(|k| {
                let t = k as f64 * dt;
                (2.0 * PI * 1.7 * t).sin() + 0.4 * (2.0 * PI * 6.0 * t).sin()
            })
            .collect();
        let w = dominant_frequency(&acc, dt, (0.1, 25.0)).unwrap();
        assert!((w / (2.0 * PI) - 1.7).abs() < 2e-3, "{}", w / (2.0 * PI));
        // restricted to a band above 3 Hz it finds the 6 Hz component
        let w6 = dominant_frequency(&acc, dt, (3.0, 25.0)).unwrap();
        assert!((w6 / (2.0 * PI) - 6.0).abs() < 2e-3);
    }

    /// Closed form at one frequency: a constant record of value a over n samples has
    /// |A(0+)| -> n a dt, and a cosine of whole cycles has |A(f0)| = n dt / 2.
    #[test]
    fn amplitude_closed_form() {
        let dt = 0.02;
        let n = 500;
        let f0 = 2.0; // 20 whole cycles in 10 s
        let acc: Vec<f64> = (0..n)
            .map(|k| (2.0 * PI * f0 * k as f64 * dt).cos())
            .collect();
        let a = fourier_amplitude(&acc, dt, f0);
        assert!((a - n as f64 * dt / 2.0).abs() < 1e-9, "{a}");
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        assert!(dominant_frequency(&[1.0, 2.0], 0.0, (0.1, 1.0)).is_err());
        assert!(dominant_frequency(&[1.0, f64::NAN], 0.01, (0.1, 1.0)).is_err());
        assert!(dominant_frequency(&[1.0, 2.0, 3.0], 0.01, (0.1, 60.0)).is_err());
        assert!(dominant_frequency(&[1.0, 2.0, 3.0], 0.01, (2.0, 1.0)).is_err());
    }
}
