//! The lognormal collapse fragility fitted by maximum likelihood to (intensity, collapsed)
//! observations: `P(collapse | IM = x) = Phi(ln(x / theta) / beta)`, with the binomial
//! likelihood `L = prod Phi_i^z_i (1 - Phi_i)^(1 - z_i)` (Baker 2015, "Efficient analytical
//! fragility function fitting using dynamic structural analysis", Eq. 11 with one
//! observation per case).
//!
//! In the probit form `Phi(a + b ln x)`, `a = -ln(theta) / beta`, `b = 1 / beta`, the
//! log-likelihood is concave in `(a, b)`, so Newton's method with step halving finds the
//! maximum from any start; the maximum exists unless the data are separable (every
//! collapse above every survivor, or no collapse or no survivor at all).

/// A fitted fragility.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragility {
    /// Median collapse intensity (the IM at 50 % probability).
    pub theta: f64,
    /// Logarithmic standard deviation.
    pub beta: f64,
    /// The log-likelihood at the fit.
    pub log_likelihood: f64,
}

/// The standard normal CDF, `erfc(-x / sqrt 2) / 2`, accurate in both tails.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

fn normal_pdf(x: f64) -> f64 {
    (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt()
}

/// `ln Phi(x)` and `phi(x) / Phi(x)` (the inverse Mills ratio of `-x`), without underflow
/// for large negative `x`.
fn log_cdf_and_ratio(x: f64) -> (f64, f64) {
    if x > -30.0 {
        let p = normal_cdf(x);
        (p.ln(), normal_pdf(x) / p)
    } else {
        // asymptotic: Phi(x) ~ phi(x) / -x (1 - 1/x^2 + 3/x^4)
        let x2 = x * x;
        let series = 1.0 - 1.0 / x2 + 3.0 / (x2 * x2);
        let ratio = -x / series;
        (
            -0.5 * x2 - (2.0 * std::f64::consts::PI).sqrt().ln() - (-x).ln() + series.ln(),
            ratio,
        )
    }
}

/// Log-likelihood, gradient and Hessian in `(a, b)` of `data` = (ln IM, collapsed).
fn derivatives(data: &[(f64, bool)], a: f64, b: f64) -> (f64, [f64; 2], [[f64; 2]; 2]) {
    let (mut l, mut g, mut h) = (0.0, [0.0; 2], [[0.0; 2]; 2]);
    for &(x, z) in data {
        let eta = a + b * x;
        // for a survivor the term is ln(1 - Phi(eta)) = ln Phi(-eta): the same with -eta
        let s = if z { 1.0 } else { -1.0 };
        let (log_p, ratio) = log_cdf_and_ratio(s * eta);
        l += log_p;
        // d/d eta ln Phi(s eta) = s r; d^2 = -r (s eta + r)
        let d1 = s * ratio;
        let d2 = -ratio * (s * eta + ratio);
        g[0] += d1;
        g[1] += d1 * x;
        h[0][0] += d2;
        h[0][1] += d2 * x;
        h[1][1] += d2 * x * x;
    }
    h[1][0] = h[0][1];
    (l, g, h)
}

/// The log-likelihood of `theta`, `beta` for `(im, collapsed)` observations.
pub fn log_likelihood(data: &[(f64, bool)], theta: f64, beta: f64) -> f64 {
    let logs: Vec<(f64, bool)> = data.iter().map(|&(x, z)| (x.ln(), z)).collect();
    derivatives(&logs, -theta.ln() / beta, 1.0 / beta).0
}

/// The maximum-likelihood fragility of `(im, collapsed)` observations.
pub fn fit(data: &[(f64, bool)]) -> Result<Fragility, String> {
    if let Some(&(x, _)) = data.iter().find(|(x, _)| !(x.is_finite() && *x > 0.0)) {
        return Err(format!("intensity {x} is not positive"));
    }
    let collapses = data.iter().filter(|d| d.1).count();
    if collapses == 0 || collapses == data.len() {
        return Err(format!(
            "{collapses} collapses in {} cases: a fit needs both collapses and survivors",
            data.len()
        ));
    }
    let lowest_collapse = data
        .iter()
        .filter(|d| d.1)
        .map(|d| d.0)
        .fold(f64::INFINITY, f64::min);
    let highest_survivor = data
        .iter()
        .filter(|d| !d.1)
        .map(|d| d.0)
        .fold(0.0, f64::max);
    if highest_survivor <= lowest_collapse {
        return Err(format!(
            "the likelihood has no maximum: every collapse (from IM {lowest_collapse}) is at or \
             above every survivor (up to IM {highest_survivor}), so beta -> 0; more cases near \
             the collapse intensities are needed"
        ));
    }
    let logs: Vec<(f64, bool)> = data.iter().map(|&(x, z)| (x.ln(), z)).collect();
    // start: the median at the mean log intensity, beta from the spread of the intensities
    let n = logs.len() as f64;
    let mean = logs.iter().map(|d| d.0).sum::<f64>() / n;
    let spread = (logs.iter().map(|d| (d.0 - mean).powi(2)).sum::<f64>() / n)
        .sqrt()
        .max(0.1);
    let (mut a, mut b) = (-mean / spread, 1.0 / spread);
    let (mut l, mut g, mut h) = derivatives(&logs, a, b);
    for _ in 0..200 {
        let det = h[0][0] * h[1][1] - h[0][1] * h[1][0];
        if !(det.is_finite() && det > 0.0) {
            break;
        }
        // Newton step: -H^-1 g (H negative definite)
        let da = -(h[1][1] * g[0] - h[0][1] * g[1]) / det;
        let db = -(h[0][0] * g[1] - h[1][0] * g[0]) / det;
        let mut t = 1.0;
        let mut improved = false;
        while t > 1e-12 {
            let (na, nb) = (a + t * da, b + t * db);
            let (nl, ng, nh) = derivatives(&logs, na, nb);
            if nl.is_finite() && nl >= l {
                (a, b, l, g, h) = (na, nb, nl, ng, nh);
                improved = true;
                break;
            }
            t *= 0.5;
        }
        let step = (t * da).abs().max((t * db).abs());
        if !improved || step < 1e-12 * (1.0 + a.abs().max(b.abs())) {
            break;
        }
    }
    if !(b.is_finite() && b > 0.0) || g[0].abs().max(g[1].abs()) > 1e-6 * n {
        return Err(format!(
            "no lognormal fragility fits: the fit ends at a = {a}, b = {b} (b = 1 / beta must \
             be positive: collapses must become more frequent with intensity)"
        ));
    }
    Ok(Fragility {
        theta: (-a / b).exp(),
        beta: 1.0 / b,
        log_likelihood: l,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The standard normal CDF by Simpson's rule on the density from -12 (independent of
    /// `libm::erfc`).
    fn cdf_by_quadrature(x: f64) -> f64 {
        let (lo, n) = (-12.0, 20_000);
        let h = (x - lo) / n as f64;
        let f = |t: f64| (-0.5 * t * t).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let mut s = f(lo) + f(x);
        for i in 1..n {
            s += f(lo + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    fn quantile_by_bisection(p: f64) -> f64 {
        let (mut lo, mut hi) = (-8.0, 8.0);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if cdf_by_quadrature(mid) < p {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    fn stripes(levels: &[(f64, usize, usize)]) -> Vec<(f64, bool)> {
        levels
            .iter()
            .flat_map(|&(x, n, c)| (0..n).map(move |i| (x, i < c)))
            .collect()
    }

    #[test]
    fn two_stripes_match_the_closed_form() {
        // two intensities, 3/10 and 8/10 collapses: two parameters for two groups, so the
        // MLE reproduces both fractions, ln x_k = ln theta + beta Phi^-1(p_k)
        let data = stripes(&[(0.5, 10, 3), (1.0, 10, 8)]);
        let f = fit(&data).unwrap();
        let (z1, z2) = (quantile_by_bisection(0.3), quantile_by_bisection(0.8));
        let beta = (1.0f64.ln() - 0.5f64.ln()) / (z2 - z1);
        let theta = (0.5f64.ln() - beta * z1).exp();
        assert!((f.beta - beta).abs() < 1e-7 * beta, "{} vs {beta}", f.beta);
        assert!(
            (f.theta - theta).abs() < 1e-7 * theta,
            "{} vs {theta}",
            f.theta
        );
    }

    #[test]
    fn gradient_vanishes_at_the_fit() {
        // five stripes; the log-likelihood written out with the quadrature CDF, its
        // central differences in (theta, beta) at the fit are zero and it is a maximum
        let data = stripes(&[
            (0.2, 9, 0),
            (0.4, 9, 1),
            (0.6, 9, 4),
            (0.9, 9, 6),
            (1.3, 9, 9),
        ]);
        let f = fit(&data).unwrap();
        let ll = |theta: f64, beta: f64| -> f64 {
            data.iter()
                .map(|&(x, z)| {
                    let p = cdf_by_quadrature((x / theta).ln() / beta);
                    if z {
                        p.ln()
                    } else {
                        (1.0 - p).ln()
                    }
                })
                .sum()
        };
        let (t, b) = (f.theta, f.beta);
        let (ht, hb) = (1e-5 * t, 1e-5 * b);
        let dt = (ll(t + ht, b) - ll(t - ht, b)) / (2.0 * ht);
        let db = (ll(t, b + hb) - ll(t, b - hb)) / (2.0 * hb);
        assert!(dt.abs() < 1e-4 && db.abs() < 1e-4, "gradient ({dt}, {db})");
        let best = ll(t, b);
        assert!((best - f.log_likelihood).abs() < 1e-8 * best.abs());
        for (st, sb) in [(1.05, 1.0), (0.95, 1.0), (1.0, 1.1), (1.0, 0.9)] {
            assert!(ll(t * st, b * sb) < best);
        }
    }

    #[test]
    fn recovers_the_generating_fragility() {
        // expected collapse counts of theta 0.8, beta 0.4 at 12 stripes of 2000 cases
        let (theta, beta) = (0.8, 0.4);
        let levels: Vec<(f64, usize, usize)> = (1..=12)
            .map(|k| {
                let x = 0.15 * k as f64;
                let p = cdf_by_quadrature((x / theta).ln() / beta);
                (x, 2000, (p * 2000.0).round() as usize)
            })
            .collect();
        let f = fit(&stripes(&levels)).unwrap();
        assert!((f.theta / theta - 1.0).abs() < 2e-3, "theta {}", f.theta);
        assert!((f.beta / beta - 1.0).abs() < 1e-2, "beta {}", f.beta);
    }

    #[test]
    fn separated_or_one_sided_data_have_no_fit() {
        assert!(fit(&stripes(&[(0.5, 5, 0), (1.0, 5, 5)])).is_err());
        assert!(fit(&stripes(&[(0.5, 5, 0), (1.0, 5, 0)])).is_err());
        assert!(fit(&[(0.0, true), (1.0, false)]).is_err());
    }

    #[test]
    fn tail_cdf_matches_quadrature() {
        for x in [-8.0, -3.0, -0.5, 0.0, 1.0, 4.0] {
            let (lp, _) = log_cdf_and_ratio(x);
            assert!((lp.exp() - cdf_by_quadrature(x)).abs() < 1e-12 + 1e-9 * lp.exp());
        }
        // the asymptotic branch against erfc where both hold
        let (lp, r) = log_cdf_and_ratio(-31.0);
        let exact = normal_cdf(-31.0);
        assert!((lp - exact.ln()).abs() < 1e-6, "{lp} vs {}", exact.ln());
        assert!((r - normal_pdf(-31.0) / exact).abs() < 1e-6 * r);
    }
}
