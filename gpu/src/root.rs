//! The Illinois (modified regula falsi) root finder that locates events on re-integration
//! from a piece's start, shared by the podium and the column-foundation schemes (and
//! mirrored by `shaders/column.wgsl`).

/// The root in `(lo, hi]` of `f` with `f(lo) > 0 >= f(hi)`, by at most `iterations`
/// Illinois steps (a secant step on the bracket; the value kept twice in a row is halved).
/// Returns the bracket end with the smaller |f| when the iterations run out.
pub(crate) fn illinois(f: impl Fn(f64) -> f64, lo: f64, hi: f64, iterations: u32) -> f64 {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, mut fb) = (f(a), f(b));
    let mut side = 0;
    for _ in 0..iterations {
        if fa == fb {
            break;
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = f(c);
        if fc * fb > 0.0 {
            (b, fb) = (c, fc);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else if fc * fa > 0.0 {
            (a, fa) = (c, fc);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            return c;
        }
    }
    if fb.abs() < fa.abs() {
        b
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::illinois;

    #[test]
    fn finds_the_root_of_cos_minus_x() {
        // Dottie number, the fixed point of cos (OEIS A003957)
        let r = illinois(|x| x.cos() - x, 0.0, 1.0, 30);
        assert!((r - 0.739_085_133_215_160_6).abs() < 1e-15, "{r}");
    }
}
