//! Axis ticks as a reader expects them: steps of 1, 2 or 5 times a power of ten, values
//! computed as integer multiples of the step (so the tick at zero is exactly `0`, never
//! `-1.4e-17`), labels with the decimals the step needs and no more.

/// Ticks of an axis over `lo..=hi`: the step and the tick values.
#[derive(Clone, Debug, PartialEq)]
pub struct Ticks {
    /// The step between ticks.
    pub step: f64,
    /// The tick values, ascending, inside `lo..=hi`.
    pub values: Vec<f64>,
}

/// A "nice" step (1, 2, 2.5 or 5 x 10^k) for about `target` intervals over `span`.
fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw * (1.0 - 1e-9))
        .unwrap_or(10.0 * mag)
}

/// About `target` (at least 2) nice ticks over `lo..=hi` (`lo < hi`, finite).
pub fn ticks(lo: f64, hi: f64, target: usize) -> Ticks {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) {
        return Ticks {
            step: 1.0,
            values: vec![lo],
        };
    }
    let step = nice_step(span, target);
    let eps = 1e-9 * span;
    let first = ((lo - eps) / step).ceil() as i64;
    let last = ((hi + eps) / step).floor() as i64;
    let values = (first..=last).map(|k| k as f64 * step).collect();
    Ticks { step, values }
}

/// The label of the tick `v` of an axis with step `step`: zero as `0`, decimals as the
/// step needs (`0.25` has two), scientific notation for very large or small steps.
pub fn label(v: f64, step: f64) -> String {
    if v.abs() < 1e-9 * step.abs() {
        return "0".into();
    }
    let mag = step.abs().log10();
    if !(-4.0..6.0).contains(&mag) {
        // one significant figure of the step beyond the leading one
        let digits = decimals(step / 10f64.powf(v.abs().log10().floor()));
        return format!("{v:.digits$e}");
    }
    format!("{v:.*}", decimals(step))
}

/// Decimals needed to write every multiple of `step` exactly.
fn decimals(step: f64) -> usize {
    (0..=8)
        .find(|&d| {
            let scaled = step.abs() * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
        })
        .unwrap_or(8)
}

/// The axis range to show for data in `lo..=hi`: widened by `pad` of the span on both sides
/// (a constant gets a unit span around it).
pub fn padded(lo: f64, hi: f64, pad: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - d, hi + d);
    }
    (lo - pad * span, hi + pad * span)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice_multiples_and_zero_is_exact() {
        let t = ticks(-0.7, 0.7, 6);
        assert_eq!(t.step, 0.25);
        assert_eq!(t.values, vec![-0.5, -0.25, 0.0, 0.25, 0.5]);
        // 0.1 * 3 - 0.3 style round-off would give -5.6e-17; multiples of the step do not
        let t = ticks(-0.31, 0.61, 5);
        assert!(t.values.contains(&0.0), "{:?}", t.values);
        let labels: Vec<String> = t.values.iter().map(|&v| label(v, t.step)).collect();
        assert_eq!(labels, ["-0.2", "0", "0.2", "0.4", "0.6"]);
    }

    #[test]
    fn labels_have_the_decimals_of_the_step() {
        assert_eq!(label(-1.4e-17, 0.5), "0");
        assert_eq!(label(2.5, 2.5), "2.5");
        assert_eq!(label(20.0, 10.0), "20");
        assert_eq!(label(0.004, 0.002), "0.004");
        assert_eq!(label(3.0e-6, 1.0e-6), "3e-6");
        assert_eq!(label(2.0e7, 5.0e6), "2.0e7");
    }

    #[test]
    fn ticks_cover_the_range_with_about_the_target_count() {
        for (lo, hi) in [
            (0.0, 1.0),
            (-3.3, 17.9),
            (1e-5, 9e-5),
            (-1e6, 4e6),
            (0.3, 0.31),
        ] {
            let t = ticks(lo, hi, 6);
            assert!(
                (3..=9).contains(&t.values.len()),
                "{lo} {hi}: {:?}",
                t.values
            );
            assert!(t.values.iter().all(|v| *v >= lo - 1e-9 && *v <= hi + 1e-9));
        }
    }
}
