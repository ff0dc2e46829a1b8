//! Small dense row-major matrices (`n <= 6`) in fixed arrays: the section and element
//! flexibilities and stiffnesses of the beam-columns, without allocation.

/// Row-major storage of a matrix of order at most 6.
pub(crate) type Mat6 = [f64; 36];

/// `y = a x` for the `rows x cols` row-major `a`.
pub(crate) fn mul_vec(a: &[f64], rows: usize, cols: usize, x: &[f64], y: &mut [f64]) {
    for i in 0..rows {
        y[i] = (0..cols).map(|j| a[i * cols + j] * x[j]).sum();
    }
}

/// `y = a^T x` for the `rows x cols` row-major `a` (`y` has `cols` entries).
pub(crate) fn mul_transpose_vec(a: &[f64], rows: usize, cols: usize, x: &[f64], y: &mut [f64]) {
    for j in 0..cols {
        y[j] = (0..rows).map(|i| a[i * cols + j] * x[i]).sum();
    }
}

/// `out += s b^T m b` with `b` row-major `rows x cols` and `m` row-major `rows x rows`;
/// `out` is `cols x cols`.
pub(crate) fn add_congruent(
    out: &mut [f64],
    b: &[f64],
    m: &[f64],
    rows: usize,
    cols: usize,
    s: f64,
) {
    add_triple(out, b, m, b, rows, cols, s);
}

/// Inverse of the `n x n` row-major `a` by Gauss-Jordan elimination with partial pivoting;
/// `None` if a pivot vanishes or the result is not finite.
pub(crate) fn invert(a: &[f64], n: usize) -> Option<Mat6> {
    let mut m: Mat6 = [0.0; 36];
    m[..n * n].copy_from_slice(&a[..n * n]);
    let mut inv: Mat6 = [0.0; 36];
    for i in 0..n {
        inv[i * n + i] = 1.0;
    }
    for col in 0..n {
        let piv =
            (col..n).max_by(|&r, &s| m[r * n + col].abs().total_cmp(&m[s * n + col].abs()))?;
        let p = m[piv * n + col];
        if p == 0.0 || !p.is_finite() {
            return None;
        }
        if piv != col {
            for j in 0..n {
                m.swap(piv * n + j, col * n + j);
                inv.swap(piv * n + j, col * n + j);
            }
        }
        for j in 0..n {
            m[col * n + j] /= p;
            inv[col * n + j] /= p;
        }
        for r in 0..n {
            let f = m[r * n + col];
            if r == col || f == 0.0 {
                continue;
            }
            for j in 0..n {
                m[r * n + j] -= f * m[col * n + j];
                inv[r * n + j] -= f * inv[col * n + j];
            }
        }
    }
    inv[..n * n].iter().all(|v| v.is_finite()).then_some(inv)
}

/// Dot product of the first `n` entries.
pub(crate) fn dot(a: &[f64], b: &[f64], n: usize) -> f64 {
    (0..n).map(|i| a[i] * b[i]).sum()
}

/// `out += s a^T m c` with `a`, `c` row-major `rows x cols` and `m` row-major `rows x rows`;
/// `out` is `cols x cols` ([`add_congruent`] is the case `a = c`).
pub(crate) fn add_triple(
    out: &mut [f64],
    a: &[f64],
    m: &[f64],
    c: &[f64],
    rows: usize,
    cols: usize,
    s: f64,
) {
    for r in 0..rows {
        for k in 0..rows {
            let mrk = s * m[r * rows + k];
            if mrk == 0.0 {
                continue;
            }
            for i in 0..cols {
                let ari = a[r * cols + i] * mrk;
                if ari == 0.0 {
                    continue;
                }
                for j in 0..cols {
                    out[i * cols + j] += ari * c[k * cols + j];
                }
            }
        }
    }
}

/// Solves `a x = b` in place for the `n x n` row-major `a` (overwritten by its
/// factorization) and `nrhs` right-hand sides (row-major `n x nrhs` in `b`, overwritten by
/// `x`), by Gaussian elimination with partial pivoting (as LAPACK `dgesv`, which OpenSees's
/// `Matrix::Solve` calls). Any size; `false` if a pivot vanishes or the result is not finite.
pub(crate) fn solve_in_place(a: &mut [f64], n: usize, b: &mut [f64], nrhs: usize) -> bool {
    for col in 0..n {
        let Some(piv) =
            (col..n).max_by(|&r, &s| a[r * n + col].abs().total_cmp(&a[s * n + col].abs()))
        else {
            return false;
        };
        let p = a[piv * n + col];
        if p == 0.0 || !p.is_finite() {
            return false;
        }
        if piv != col {
            for j in 0..n {
                a.swap(piv * n + j, col * n + j);
            }
            for j in 0..nrhs {
                b.swap(piv * nrhs + j, col * nrhs + j);
            }
        }
        for r in col + 1..n {
            let f = a[r * n + col] / p;
            if f == 0.0 {
                continue;
            }
            for j in col..n {
                a[r * n + j] -= f * a[col * n + j];
            }
            for j in 0..nrhs {
                b[r * nrhs + j] -= f * b[col * nrhs + j];
            }
        }
    }
    for col in (0..n).rev() {
        let p = a[col * n + col];
        for j in 0..nrhs {
            let mut x = b[col * nrhs + j];
            for k in col + 1..n {
                x -= a[col * n + k] * b[k * nrhs + j];
            }
            b[col * nrhs + j] = x / p;
        }
    }
    b[..n * nrhs].iter().all(|v| v.is_finite())
}
