//! Profile (skyline) `L D L^T` factorization of a symmetric matrix, the analogue of
//! OpenSees's `system ProfileSPD`: only the entries between each row's first non-zero and
//! the diagonal are stored, so a model numbered by RCM (a narrow profile) is factored in
//! `sum_i h_i^2` operations (`h_i` the row heights) instead of `n^3 / 6`.

use seisfe_kernel::{LinearSolver, SolveError, SparsityPattern};

use super::csc;
use super::pivot::{Definiteness, PivotRule, DEFAULT_PIVOT_TOLERANCE};

/// Symmetric `A = L D L^T` in profile storage, no pivoting, pivots of either sign accepted
/// (softening tangents) but each tested: `|d_i| <= tol |a_ii|` gives
/// [`SolveError::Singular`] at equation `i`. Reads only the lower triangle of the values.
///
/// Row `i` of `L` is stored from column `first[i]` (its first structural non-zero) to the
/// diagonal, which holds `d_i`. With `g_ij = l_ij d_j`, the factorization eliminates one
/// column at a time (right-looking): at step `k`, `d_k` is final, and every row `i > k` whose
/// profile reaches column `k` takes `l_ik = g_ik / d_k` and updates its entries of the
/// columns `k < j <= i`, `a_ij -= l_ik g_jk` (the same sums as the row-wise Crout recurrence
/// `g_ij = a_ij - sum_{k<j} g_ik l_jk`, each row's update a contiguous `axpy`). The
/// envelope holds all fill, so nothing outside the profile is ever written.
#[derive(Debug)]
pub struct SkylineLdlt {
    rule: PivotRule,
    n: usize,
    /// First stored column of each row.
    first: Vec<usize>,
    /// Start of each row in `store`; the row ends with its diagonal.
    start: Vec<usize>,
    store: Vec<f64>,
    /// (position in the values, destination in `store`) of each lower-triangle entry of
    /// the pattern (the upper triangle is not read).
    slot: Vec<(u32, u32)>,
    nnz: usize,
    diag: Vec<f64>,
    /// `1 / d_i` of the factors (products instead of divisions in the factorization and
    /// the solves).
    inv_d: Vec<f64>,
    /// Last row with an entry in each column (the column itself when none).
    last: Vec<usize>,
    /// Column `k` of `L D` below the diagonal during the factorization.
    column: Vec<f64>,
    analyzed: bool,
    factored: bool,
}

impl Default for SkylineLdlt {
    fn default() -> Self {
        Self::new()
    }
}

impl SkylineLdlt {
    /// A profile solver accepting pivots of either sign.
    pub fn new() -> Self {
        Self {
            rule: PivotRule {
                tol: DEFAULT_PIVOT_TOLERANCE,
                definiteness: Definiteness::Indefinite,
            },
            n: 0,
            first: Vec::new(),
            start: Vec::new(),
            store: Vec::new(),
            slot: Vec::new(),
            nnz: 0,
            diag: Vec::new(),
            inv_d: Vec::new(),
            last: Vec::new(),
            column: Vec::new(),
            analyzed: false,
            factored: false,
        }
    }

    /// Number of stored entries of the profile (the diagonal included) of `pattern`.
    pub fn profile_size(pattern: &SparsityPattern) -> usize {
        let first = first_columns(pattern);
        first.iter().enumerate().map(|(i, &f)| i - f + 1).sum()
    }
}

/// `sum_k a_k b_k` in four interleaved partial sums (`k mod 4`), added pairwise at the
/// end: independent additions the processor overlaps, where one running sum waits for each
/// previous addition (the profile's dot products are most of the factorization's time).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (mut s0, mut s1, mut s2, mut s3) = (0.0, 0.0, 0.0, 0.0);
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a4.zip(b4) {
        s0 += x[0] * y[0];
        s1 += x[1] * y[1];
        s2 += x[2] * y[2];
        s3 += x[3] * y[3];
    }
    (s0 + s1) + (s2 + s3) + tail
}

/// First column of each row's lower-triangle entries (the row itself when it has none).
fn first_columns(pattern: &SparsityPattern) -> Vec<usize> {
    let mut first: Vec<usize> = (0..pattern.n).collect();
    for c in 0..pattern.n {
        for &r in &pattern.row_idx[pattern.col_ptr[c]..pattern.col_ptr[c + 1]] {
            if r >= c {
                first[r] = first[r].min(c);
            }
        }
    }
    first
}

impl LinearSolver for SkylineLdlt {
    fn name(&self) -> &'static str {
        "SkylineLdlt"
    }

    fn analyze(&mut self, pattern: &SparsityPattern) -> Result<(), SolveError> {
        csc::validate(pattern)?;
        let n = pattern.n;
        self.first = first_columns(pattern);
        self.start = Vec::with_capacity(n + 1);
        let mut len = 0;
        for (i, &f) in self.first.iter().enumerate() {
            self.start.push(len);
            len += i - f + 1;
        }
        self.start.push(len);
        let index = |i: usize| {
            u32::try_from(i).map_err(|_| {
                SolveError::Usage(format!(
                    "SkylineLdlt: {len} profile entries are more than it indexes (2^32)"
                ))
            })
        };
        self.slot.clear();
        for c in 0..n {
            for p in pattern.col_ptr[c]..pattern.col_ptr[c + 1] {
                let r = pattern.row_idx[p];
                if r >= c {
                    let dest = self.start[r] + (c - self.first[r]);
                    self.slot.push((index(p)?, index(dest)?));
                }
            }
        }
        self.store = vec![0.0; len];
        self.diag = vec![0.0; n];
        self.inv_d = vec![0.0; n];
        self.last = (0..n).collect();
        for (i, &f) in self.first.iter().enumerate() {
            for c in f..i {
                self.last[c] = self.last[c].max(i);
            }
        }
        let height = self.last.iter().enumerate().map(|(c, &l)| l - c).max();
        self.column = vec![0.0; height.unwrap_or(0)];
        self.n = n;
        self.nnz = pattern.nnz();
        self.analyzed = true;
        self.factored = false;
        Ok(())
    }

    fn factor(&mut self, values: &[f64]) -> Result<(), SolveError> {
        csc::check_values(self.name(), self.analyzed.then_some(self.nnz), values)?;
        self.factored = false;
        self.store.iter_mut().for_each(|x| *x = 0.0);
        for &(p, dest) in &self.slot {
            self.store[dest as usize] = values[p as usize];
        }
        for i in 0..self.n {
            self.diag[i] = self.store[self.start[i + 1] - 1].abs();
        }
        let fallback = self.diag.iter().fold(0.0, |m: f64, &d| m.max(d));
        // right-looking: at step k, d_k is final; the rows below with an entry in column k
        // (first[i] <= k) take l_ik = g_ik / d_k and update their entries of columns
        // k+1..=i, a_ij -= l_ik g_jk: one contiguous `axpy` per row
        for k in 0..self.n {
            let d = self.store[self.start[k + 1] - 1];
            let scale = if self.diag[k] > 0.0 {
                self.diag[k]
            } else {
                fallback
            };
            self.rule.check(k, d, scale)?;
            let inv_d = 1.0 / d;
            self.inv_d[k] = inv_d;
            let last = self.last[k];
            if last == k {
                continue;
            }
            // g_jk of the rows k+1..=last (zero where a row starts after column k)
            let g = &mut self.column[..last - k];
            for (gj, j) in g.iter_mut().zip(k + 1..) {
                *gj = if self.first[j] <= k {
                    self.store[self.start[j] + (k - self.first[j])]
                } else {
                    0.0
                };
            }
            for (i, &gik) in (k + 1..=last).zip(g.iter()) {
                if self.first[i] > k {
                    continue;
                }
                let l = gik * inv_d;
                let row = &mut self.store[self.start[i] + (k - self.first[i])..self.start[i + 1]];
                row[0] = l;
                // row[1..] holds columns k+1..=i; g[..i-k] the g_jk of j = k+1..=i
                for (a, &gj) in row[1..].iter_mut().zip(&g[..i - k]) {
                    *a -= l * gj;
                }
            }
        }
        self.factored = true;
        Ok(())
    }

    fn solve(&mut self, b: &mut [f64]) -> Result<(), SolveError> {
        if !self.factored {
            return Err(SolveError::Usage(
                "SkylineLdlt: solve called without a successful factor".into(),
            ));
        }
        csc::check_rhs(self.name(), self.n, b)?;
        // L y = b
        for i in 0..self.n {
            let (fi, si) = (self.first[i], self.start[i]);
            let l = &self.store[si..si + (i - fi)];
            b[i] -= dot(l, &b[fi..i]);
        }
        // D z = y
        for (x, inv_d) in b.iter_mut().zip(&self.inv_d) {
            *x *= inv_d;
        }
        // L^T x = z, column by column of L^T (row by row of L)
        for i in (0..self.n).rev() {
            let (fi, si) = (self.first[i], self.start[i]);
            let xi = b[i];
            let l = &self.store[si..si + (i - fi)];
            for (x, l) in b[fi..i].iter_mut().zip(l) {
                *x -= l * xi;
            }
        }
        csc::check_solution(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::random::SplitMix64;

    /// A random symmetric banded matrix with a dominant diagonal of random sign (an
    /// indefinite but well-conditioned matrix), both triangles stored.
    fn banded(n: usize, band: usize, seed: u64) -> (SparsityPattern, Vec<f64>) {
        let mut rng = SplitMix64::new(seed);
        let mut dense = vec![vec![0.0; n]; n];
        for i in 0..n {
            for j in i.saturating_sub(band)..i {
                let v = rng.next_signed();
                dense[i][j] = v;
                dense[j][i] = v;
            }
            let sign = if rng.next_signed() < 0.0 { -1.0 } else { 1.0 };
            dense[i][i] = sign * (2.0 * band as f64 + 1.0 + rng.next_signed().abs());
        }
        let entries = (0..n)
            .flat_map(|c| (c.saturating_sub(band)..(c + band + 1).min(n)).map(move |r| (r, c)));
        let p = SparsityPattern::from_entries(n, entries);
        let mut v = vec![0.0; p.nnz()];
        for c in 0..n {
            for s in p.col_ptr[c]..p.col_ptr[c + 1] {
                v[s] = dense[p.row_idx[s]][c];
            }
        }
        (p, v)
    }

    #[test]
    fn solves_an_indefinite_banded_system_to_rounding() {
        let (n, band) = (120, 7);
        let (p, v) = banded(n, band, 7);
        assert_eq!(
            SkylineLdlt::profile_size(&p),
            (0..n).map(|i| i.min(band) + 1).sum::<usize>()
        );
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut b = vec![0.0; n];
        p.mul_vec(&v, &x, &mut b);
        let mut s = SkylineLdlt::new();
        s.analyze(&p).unwrap();
        s.factor(&v).unwrap();
        s.solve(&mut b).unwrap();
        for (xi, bi) in x.iter().zip(&b) {
            assert!((xi - bi).abs() < 1e-13, "{xi} vs {bi}");
        }
    }

    #[test]
    fn an_irregular_profile_is_solved_to_rounding() {
        // rows whose profiles start anywhere (not monotone), with holes inside them: the
        // elimination must fill exactly the envelope
        let n = 60;
        let mut rng = SplitMix64::new(11);
        let mut dense = vec![vec![0.0; n]; n];
        for i in 0..n {
            let reach = ((rng.next_signed().abs() * 12.0) as usize).min(i);
            for j in i - reach..i {
                if j == i - reach || rng.next_signed() > 0.3 {
                    let v = rng.next_signed();
                    dense[i][j] = v;
                    dense[j][i] = v;
                }
            }
            dense[i][i] = 30.0 + rng.next_signed();
        }
        let entries: Vec<(usize, usize)> = (0..n)
            .flat_map(|c| (0..n).map(move |r| (r, c)))
            .filter(|&(r, c)| dense[r][c] != 0.0)
            .collect();
        let p = SparsityPattern::from_entries(n, entries);
        let mut v = vec![0.0; p.nnz()];
        for c in 0..n {
            for s in p.col_ptr[c]..p.col_ptr[c + 1] {
                v[s] = dense[p.row_idx[s]][c];
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.71).cos()).collect();
        let mut b = vec![0.0; n];
        p.mul_vec(&v, &x, &mut b);
        let mut s = SkylineLdlt::new();
        s.analyze(&p).unwrap();
        s.factor(&v).unwrap();
        s.solve(&mut b).unwrap();
        for (xi, bi) in x.iter().zip(&b) {
            assert!((xi - bi).abs() < 1e-13, "{xi} vs {bi}");
        }
    }

    #[test]
    fn a_singular_matrix_is_reported_at_its_equation() {
        // rows 1 and 2 equal: the second pivot of the pair vanishes
        let p = SparsityPattern::from_entries(3, (0..3).flat_map(|c| (0..3).map(move |r| (r, c))));
        let a = [[4.0, 1.0, 1.0], [1.0, 2.0, 2.0], [1.0, 2.0, 2.0]];
        let mut v = vec![0.0; p.nnz()];
        for c in 0..3 {
            for s in p.col_ptr[c]..p.col_ptr[c + 1] {
                v[s] = a[p.row_idx[s]][c];
            }
        }
        let mut s = SkylineLdlt::new();
        s.analyze(&p).unwrap();
        assert!(matches!(
            s.factor(&v),
            Err(SolveError::Singular { equation: 2, .. })
        ));
    }
}
