//! Tests of the FE rocking models against OpenSees (`reference/rock_sm`, `reference/rock_drb`),
//! the analytical Housner block and the impact model's ODE.

#[path = "../../../tests/common/mod.rs"]
mod common;
mod drb;
mod impact;
mod pier;
mod sm;
mod wall;

/// Largest |a_i - b_i| over the common length.
fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Largest |x|.
fn peak(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m, x| m.max(x.abs()))
}
