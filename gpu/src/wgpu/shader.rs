//! WGSL sources, assembled for a precision: `alias real = f64;` (or f32), the trig
//! functions, the bindings every kernel shares (`bindings.wgsl`), then the kernel (the
//! column and podium kernels after their shared `Params`, `steps.wgsl`).

use crate::backend::Precision;

const TRIG_F64: &str = include_str!("../shaders/trig_f64.wgsl");
const TRIG_BUILTIN: &str = include_str!("../shaders/trig_builtin.wgsl");
const TRIG_EVAL: &str = include_str!("../shaders/trig_eval.wgsl");
const ENSEMBLE: &str = include_str!("../shaders/ensemble.wgsl");
const COLUMN: &str = include_str!("../shaders/column.wgsl");
const PODIUM: &str = include_str!("../shaders/podium.wgsl");
/// The bindings 0-7 every kernel shares.
const BINDINGS: &str = include_str!("../shaders/bindings.wgsl");
/// The `Params` uniform of the column and podium kernels.
const STEPS: &str = include_str!("../shaders/steps.wgsl");

/// Which sin and cos a shader uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Trig {
    /// This crate's: in f64, argument reduction and polynomial kernels built from + - * only
    /// (`shaders/trig_f64.wgsl`); in f32, the builtins.
    Ours,
    /// The adapter's own `sin` and `cos` builtins in the shader's precision.
    Builtin,
}

/// The polynomial coefficients `values` (of [`crate::trig`], shared with the CPU backend) as
/// WGSL constants `NAME_first`, `NAME_first+1`, ...
fn poly_constants(name: &str, first: u32, values: &[f64]) -> String {
    values
        .iter()
        .zip(first..)
        .map(|(v, k)| format!("const {name}_{k}: f64 = {v:e};\n"))
        .collect()
}

fn header(precision: Precision, trig: Trig) -> String {
    match (precision, trig) {
        (Precision::F64, Trig::Ours) => format!(
            "alias real = f64;\n{}{}{TRIG_F64}\n",
            poly_constants("SIN", 1, &crate::trig::SIN),
            poly_constants("COS", 2, &crate::trig::COS)
        ),
        (Precision::F64, Trig::Builtin) => format!("alias real = f64;\n{TRIG_BUILTIN}\n"),
        (Precision::F32, _) => format!("alias real = f32;\n{TRIG_BUILTIN}\n"),
    }
}

/// The ensemble kernel (entry point `ensemble`).
pub(crate) fn ensemble_source(precision: Precision) -> String {
    header(precision, Trig::Ours) + BINDINGS + ENSEMBLE
}

/// The column-foundation kernel (entry point `column`).
pub(crate) fn column_source(precision: Precision) -> String {
    header(precision, Trig::Ours) + BINDINGS + STEPS + COLUMN
}

/// The podium kernel (entry point `podium`).
pub(crate) fn podium_source(precision: Precision) -> String {
    header(precision, Trig::Ours) + BINDINGS + STEPS + PODIUM
}

/// The trig evaluation kernel (entry point `trig`).
pub(crate) fn trig_source(precision: Precision, trig: Trig) -> String {
    header(precision, trig) + TRIG_EVAL
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shader_constants_are_the_cpu_coefficients_exactly() {
        let s = poly_constants("SIN", 1, &crate::trig::SIN);
        let parsed: Vec<f64> = s
            .lines()
            .map(|l| {
                l.trim_end_matches(';')
                    .rsplit(' ')
                    .next()
                    .unwrap()
                    .parse()
                    .unwrap()
            })
            .collect();
        assert_eq!(parsed, crate::trig::SIN);
        assert!(s.starts_with("const SIN_1: f64 = ") && s.contains("const SIN_6: f64 = "));
        let c = poly_constants("COS", 2, &crate::trig::COS);
        assert!(c.starts_with("const COS_2: f64 = ") && c.contains("const COS_7: f64 = "));
    }
}
