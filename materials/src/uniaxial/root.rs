//! Safeguarded Newton iteration for the scalar implicit updates of hysteretic models.

/// Root of an increasing function `g` inside the bracket `[lo, hi]` (`g(lo) <= 0 <= g(hi)`),
/// starting at `start`: Newton steps `z - g/g'` while they stay inside the bracket, bisection
/// otherwise, the bracket shrinking with the sign of `g` at every iterate (so it cannot
/// diverge however stiff `g` is, e.g. Bouc-Wen with n = 20). `g` returns `(g(z), g'(z))`.
/// Converged when `|g| <= 1e-14 scale` or the bracket is narrower than `1e-15 scale`.
///
/// Returns the root, or `Err(last iterate)` after `max_iter` iterations.
pub fn bracketed_newton(
    mut g: impl FnMut(f64) -> (f64, f64),
    bracket: (f64, f64),
    start: f64,
    scale: f64,
    max_iter: usize,
) -> Result<f64, f64> {
    let (mut lo, mut hi) = bracket;
    let mut z = start.clamp(lo, hi);
    for _ in 0..max_iter {
        let (r, dr) = g(z);
        if r.abs() <= 1e-14 * scale {
            return Ok(z);
        }
        if r < 0.0 {
            lo = z;
        } else {
            hi = z;
        }
        let newton = z - r / dr;
        z = if dr > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if hi - lo <= 1e-15 * scale {
            return Ok(z);
        }
    }
    Err(z)
}

#[cfg(test)]
mod tests {
    use super::bracketed_newton;

    /// z^21 + z - 1 = 0 (a stiff increasing function): the root satisfies the equation.
    #[test]
    fn finds_the_root_of_a_stiff_increasing_function() {
        let g = |z: f64| (z.powi(21) + z - 1.0, 21.0 * z.powi(20) + 1.0);
        let z = bracketed_newton(g, (-2.0, 2.0), 2.0, 1.0, 200).unwrap();
        assert!((z.powi(21) + z - 1.0).abs() < 1e-13, "z = {z}");
    }

    /// Too few iterations: the last iterate comes back as the error.
    #[test]
    fn reports_the_last_iterate_when_out_of_iterations() {
        let g = |z: f64| (z - 0.3, 1e-30);
        assert!(bracketed_newton(g, (-1.0, 1.0), 1.0, 1.0, 3).is_err());
    }
}
