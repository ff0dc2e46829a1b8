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
/// diagonal, which holds `d_i`. With `g_ij = l_ij d_j`, the factorization is the row-wise
/// Crout recurrence `g_ij = a_ij - sum_{k<j} g_ik l_jk`, `l_ij = g_ij / d_j`,
/// `d_i = a_ii - sum_{j<i} g_ij l_ij`, and only the overlap of two rows' profiles enters
/// each sum.
#[derive(Debug)]
pub struct SkylineLdlt {
    rule: PivotRule,
    n: usize,
    /// First stored column of each row.
    first: Vec<usize>,
    /// Start of each row in `store`; the row ends with its diagonal.
    start: Vec<usize>,
    store: Vec<f64>,
    /// Destination in `store` of each stored value of the pattern (`usize::MAX`: upper
    /// triangle, not read).
    slot: Vec<usize>,
    nnz: usize,
    diag: Vec<f64>,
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
        self.slot = vec![usize::MAX; pattern.nnz()];
        for c in 0..n {
            for p in pattern.col_ptr[c]..pattern.col_ptr[c + 1] {
                let r = pattern.row_idx[p];
                if r >= c {
                    self.slot[p] = self.start[r] + (c - self.first[r]);
                }
            }
        }
        self.store = vec![0.0; len];
        self.diag = vec![0.0; n];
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
        for (&s, &v) in self.slot.iter().zip(values) {
            if s != usize::MAX {
                self.store[s] = v;
            }
        }
        for i in 0..self.n {
            self.diag[i] = self.store[self.start[i + 1] - 1].abs();
        }
        let fallback = self.diag.iter().fold(0.0, |m: f64, &d| m.max(d));
        for i in 0..self.n {
            let (fi, si) = (self.first[i], self.start[i]);
            let (done, rest) = self.store.split_at_mut(si);
            let row_i = &mut rest[..=i - fi];
            // g_ij = a_ij - sum_k g_ik l_jk over the overlap of the two profiles
            for j in fi..i {
                let (fj, sj) = (self.first[j], self.start[j]);
                let k0 = fi.max(fj);
                let row_j = &done[sj + (k0 - fj)..sj + (j - fj)];
                let gi = &row_i[k0 - fi..j - fi];
                let s: f64 = gi.iter().zip(row_j).map(|(g, l)| g * l).sum();
                row_i[j - fi] -= s;
            }
            // l_ij = g_ij / d_j and d_i = a_ii - sum_j g_ij l_ij
            let mut d = row_i[i - fi];
            for j in fi..i {
                let dj = done[self.start[j + 1] - 1];
                let g = row_i[j - fi];
                let l = g / dj;
                d -= g * l;
                row_i[j - fi] = l;
            }
            let scale = if self.diag[i] > 0.0 {
                self.diag[i]
            } else {
                fallback
            };
            self.rule.check(i, d, scale)?;
            row_i[i - fi] = d;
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
            let s: f64 = l.iter().zip(&b[fi..i]).map(|(l, y)| l * y).sum();
            b[i] -= s;
        }
        // D z = y
        for i in 0..self.n {
            b[i] /= self.store[self.start[i + 1] - 1];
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
