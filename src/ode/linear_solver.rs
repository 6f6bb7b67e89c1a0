//! The Newton matrix `M = I - h gamma J` of the implicit stages and its LU factorisation:
//! dense LU with partial pivoting for `Sparsity::Dense`, band LU with partial pivoting for
//! `Sparsity::Banded`, so that a tridiagonal model of 1000 states costs linear time per solve.
//!
//! The band storage follows LAPACK's `dgbtrf` (Golub & Van Loan, "Matrix Computations", 4th ed.,
//! section 4.3.5): row interchanges can push U's upper bandwidth from `ku` to `kl + ku`, so every
//! row keeps `kl` extra superdiagonals for the fill. L is kept as the multipliers of each column,
//! not in permuted form; the solve applies the interchanges in the order they were made.
//! Nothing here allocates after construction.

use crate::model::{Model, Sparsity};

/// A zero or non-finite pivot met while factoring.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Singular;

/// Partial pivoting: the position of the first entry of largest magnitude in a column's
/// candidates, or `Singular` when that magnitude is zero or not finite.
fn pivot(candidates: impl Iterator<Item = f64>) -> Result<usize, Singular> {
    let mut candidates = candidates.enumerate();
    let Some((_, first)) = candidates.next() else { return Err(Singular) };
    let (mut p, mut largest) = (0, first.abs());
    for (i, v) in candidates {
        if v.abs() > largest {
            largest = v.abs();
            p = i;
        }
    }
    // `!(x > 0)` also catches NaN (a NaN diagonal wins no comparison and stays), which `x == 0`
    // would let through.
    if !(largest > 0.0) || !largest.is_finite() {
        return Err(Singular);
    }
    Ok(p)
}

/// Factors the row-major `n x n` matrix `a` in place (L unit lower, U upper) with partial
/// pivoting; `pivots[k]` is the row swapped with row k at step k. U's diagonal is stored as its
/// reciprocals: the solves, many per factorisation, then multiply instead of divide.
pub fn dense_lu_factor(a: &mut [f64], n: usize, pivots: &mut [usize]) -> Result<(), Singular> {
    for k in 0..n {
        let p = k + pivot((k..n).map(|i| a[i * n + k]))?;
        pivots[k] = p;
        if p != k {
            for j in 0..n {
                a.swap(k * n + j, p * n + j);
            }
        }
        let inverse = 1.0 / a[k * n + k];
        a[k * n + k] = inverse;
        for i in k + 1..n {
            let l = a[i * n + k] * inverse;
            a[i * n + k] = l;
            if l != 0.0 {
                for j in k + 1..n {
                    a[i * n + j] -= l * a[k * n + j];
                }
            }
        }
    }
    Ok(())
}

/// Solves `A x = b` in place from the factors of [`dense_lu_factor`].
pub fn dense_lu_solve(lu: &[f64], n: usize, pivots: &[usize], b: &mut [f64]) {
    let (lu, b) = (&lu[..n * n], &mut b[..n]);
    for (k, &p) in pivots[..n].iter().enumerate() {
        b.swap(k, p);
    }
    for i in 1..n {
        let dot: f64 = (0..i).map(|j| lu[i * n + j] * b[j]).sum();
        b[i] -= dot;
    }
    for i in (0..n).rev() {
        let dot: f64 = (i + 1..n).map(|j| lu[i * n + j] * b[j]).sum();
        b[i] = (b[i] - dot) * lu[i * n + i];
    }
}

/// Solves `A X = B` in place for the blocks of n of `b` (one right-hand side each) from the
/// factors of [`dense_lu_factor`]. One block's forward and back substitution is a chain of n^2
/// dependent multiply-adds, whose latency, not their number, is its cost: here the blocks go
/// through in groups of [`GROUP`], each row of the group a fixed-length array, so that every
/// step of the substitution works on the group's right-hand sides side by side.
pub fn dense_lu_solve_many(lu: &[f64], n: usize, pivots: &[usize], b: &mut [f64]) {
    if n == 0 {
        return;
    }
    if n > GROUPED_MAX {
        for block in b.chunks_exact_mut(n) {
            dense_lu_solve(lu, n, pivots, block);
        }
        return;
    }
    let lu = &lu[..n * n];
    let mut x = [[0.0f64; GROUP]; GROUPED_MAX];
    let x = &mut x[..n];
    for group in b.chunks_mut(GROUP * n) {
        let blocks = group.len() / n;
        for (r, block) in group.chunks_exact(n).enumerate() {
            for (row, &v) in x.iter_mut().zip(block) {
                row[r] = v;
            }
        }
        for (k, &p) in pivots[..n].iter().enumerate() {
            x.swap(k, p);
        }
        for i in 1..n {
            let mut acc = x[i];
            for (row, &l) in x[..i].iter().zip(&lu[i * n..i * n + i]) {
                for (a, v) in acc.iter_mut().zip(row) {
                    *a -= l * v;
                }
            }
            x[i] = acc;
        }
        for i in (0..n).rev() {
            let mut acc = x[i];
            for (row, &u) in x[i + 1..].iter().zip(&lu[i * n + i + 1..(i + 1) * n]) {
                for (a, v) in acc.iter_mut().zip(row) {
                    *a -= u * v;
                }
            }
            let inverse = lu[i * n + i];
            x[i] = acc.map(|a| a * inverse);
        }
        for (r, block) in group.chunks_exact_mut(n).enumerate().take(blocks) {
            for (v, row) in block.iter_mut().zip(x.iter()) {
                *v = row[r];
            }
        }
    }
}

/// Right-hand sides substituted side by side in [`dense_lu_solve_many`], and the largest order
/// it groups them for (its work array is on the stack).
const GROUP: usize = 4;
const GROUPED_MAX: usize = 64;

/// Row-major band storage with room for the fill of partial pivoting: row i holds columns
/// `i - kl ..= i + ku + kl` at offsets `0 ..= 2 kl + ku`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BandShape {
    pub n: usize,
    pub kl: usize,
    pub ku: usize,
}

impl BandShape {
    pub fn width(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    pub fn storage_len(&self) -> usize {
        self.n * self.width()
    }

    /// Index of entry (i, j); `j` must lie in `i - kl ..= i + ku + kl`.
    #[inline]
    pub fn index(&self, i: usize, j: usize) -> usize {
        i * self.width() + (j + self.kl - i)
    }

    /// Whether (i, j) lies inside the original band (before fill).
    pub fn in_band(&self, i: usize, j: usize) -> bool {
        i < self.n && j < self.n && j + self.kl >= i && j <= i + self.ku
    }
}

/// Band LU with partial pivoting in place (LAPACK `dgbtf2`'s algorithm on row-major storage),
/// U's diagonal stored as reciprocals like the dense LU.
pub fn band_lu_factor(ab: &mut [f64], shape: BandShape, pivots: &mut [usize]) -> Result<(), Singular> {
    let BandShape { n, kl, ku } = shape;
    for k in 0..n {
        let last_row = (k + kl).min(n - 1);
        let last_col = (k + ku + kl).min(n - 1);
        let p = k + pivot((k..=last_row).map(|i| ab[shape.index(i, k)]))?;
        pivots[k] = p;
        if p != k {
            // Row p (p <= k + kl) has storage for columns up to p + ku + kl >= last_col, and down
            // to p - kl <= k, so the swap stays inside both rows' storage.
            for j in k..=last_col {
                ab.swap(shape.index(k, j), shape.index(p, j));
            }
        }
        let kk = shape.index(k, k);
        let inverse = 1.0 / ab[kk];
        // Stored inverted, as in the dense LU.
        ab[kk] = inverse;
        for i in k + 1..=last_row {
            let ik = shape.index(i, k);
            let l = ab[ik] * inverse;
            ab[ik] = l;
            if l != 0.0 {
                for j in k + 1..=last_col {
                    let kj = ab[shape.index(k, j)];
                    ab[shape.index(i, j)] -= l * kj;
                }
            }
        }
    }
    Ok(())
}

/// Solves `A x = b` in place from the factors of [`band_lu_factor`].
pub fn band_lu_solve(ab: &[f64], shape: BandShape, pivots: &[usize], b: &mut [f64]) {
    let BandShape { n, kl, ku } = shape;
    for k in 0..n {
        b.swap(k, pivots[k]);
        let bk = b[k];
        if bk != 0.0 {
            for i in k + 1..=(k + kl).min(n - 1) {
                b[i] -= ab[shape.index(i, k)] * bk;
            }
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for j in k + 1..=(k + ku + kl).min(n - 1) {
            s -= ab[shape.index(k, j)] * b[j];
        }
        b[k] = s * ab[shape.index(k, k)];
    }
}

/// The state Jacobian J of a model, stored densely or in its band, and the LU factors of
/// `M = I - h gamma J`. J and the factors are kept apart so that a new step size needs only a
/// new factorisation, not a new Jacobian (Hairer & Wanner, "Solving ODEs II", section IV.8).
pub struct NewtonMatrix {
    n: usize,
    layout: Layout,
    jacobian: Vec<f64>,
    lu: Vec<f64>,
    pivots: Vec<usize>,
    /// The largest absolute row sum of the loaded J, computed once per Jacobian.
    jacobian_norm: f64,
    /// For a small dense M, M^-1 itself, column-major with columns padded to `SMALL_INVERSE`
    /// entries (zeros beyond n): the product is then a sum of n scaled columns of fixed length,
    /// independent lanes the compiler vectorises, with no horizontal sum per row.
    inverse: Vec<f64>,
}

/// Up to this many states a dense M is inverted explicitly after its LU factorisation. A step
/// solves with M some twenty times (Newton iterations, sensitivity stages, error filter), and
/// forward and back substitution is a chain of dependent operations while a matrix-vector product
/// is not: at n = 5 the product is several times faster. Its forward error, about
/// cond(M) eps |x|, is the same order as the substitutions'.
const SMALL_INVERSE: usize = 8;

#[derive(Clone, Copy)]
enum Layout {
    Dense,
    /// J in a band of `kl + ku + 1` per row (no fill), the factors in `lu_shape`.
    Band { kl: usize, ku: usize, lu_shape: BandShape },
}

impl NewtonMatrix {
    /// Storage for a model of `n` states with the given Jacobian structure. A band as wide as
    /// the matrix is stored densely (the band LU would only add bookkeeping).
    pub fn new(n: usize, sparsity: Sparsity) -> NewtonMatrix {
        let layout = match sparsity {
            Sparsity::Banded { lower, upper } if lower.saturating_add(upper).saturating_add(1) < n => {
                Layout::Band { kl: lower, ku: upper, lu_shape: BandShape { n, kl: lower, ku: upper } }
            }
            _ => Layout::Dense,
        };
        let (jac_len, lu_len) = match &layout {
            Layout::Dense => (n * n, n * n),
            Layout::Band { kl, ku, lu_shape } => (n * (kl + ku + 1), lu_shape.storage_len()),
        };
        let inverse =
            if matches!(layout, Layout::Dense) && n <= SMALL_INVERSE { vec![0.0; n * SMALL_INVERSE] } else { Vec::new() };
        NewtonMatrix {
            n,
            layout,
            jacobian: vec![0.0; jac_len],
            jacobian_norm: 0.0,
            lu: vec![0.0; lu_len],
            pivots: vec![0; n],
            inverse,
        }
    }

    /// The order n of M.
    pub fn dim(&self) -> usize {
        self.n
    }

    pub fn is_banded(&self) -> bool {
        matches!(self.layout, Layout::Band { .. })
    }

    /// Evaluates J = f_x(t, x, p) from the model. Entries the model reports outside its declared
    /// structure or outside the matrix are ignored (a model defined at run time could report
    /// them; they must not corrupt memory or panic). Returns false if an entry is not finite.
    pub fn load_jacobian(&mut self, model: &dyn Model, t: f64, x: &[f64], p: &[f64]) -> bool {
        self.load(model, t, x, p, false, None)
    }

    /// Loads J and, with it, f, J's entries `(row, column, value)` into `jx` (those inside the
    /// matrix and its structure) and f_p's `(row, parameter, value)` into `fp`
    /// (`Model::jacobians`: one set of sweeps for both where the model colours them together).
    /// Returns false if an entry of J is not finite; those of f_p are the caller's to judge (a
    /// parameter no direction moves may have a derivative that is not finite, and no effect).
    #[allow(clippy::too_many_arguments)]
    pub fn load_jacobians(
        &mut self,
        model: &dyn Model,
        t: f64,
        x: &[f64],
        p: &[f64],
        f: &mut [f64],
        jx: &mut Vec<(usize, usize, f64)>,
        fp: &mut Vec<(usize, usize, f64)>,
    ) -> bool {
        jx.clear();
        fp.clear();
        self.load(model, t, x, p, false, Some((f, jx, fp)))
    }

    /// Loads J^T instead of J, for the transposed stage systems of the adjoint: the matrix must
    /// have been made with the transposed structure (`Sparsity::transposed`).
    pub fn load_transposed_jacobian(&mut self, model: &dyn Model, t: f64, x: &[f64], p: &[f64]) -> bool {
        self.load(model, t, x, p, true, None)
    }

    /// The loaded matrix's stored entries (dense rows or band rows), to tell whether a newly
    /// loaded one differs from an earlier one.
    pub fn jacobian_entries(&self) -> &[f64] {
        &self.jacobian
    }

    fn load(
        &mut self,
        model: &dyn Model,
        t: f64,
        x: &[f64],
        p: &[f64],
        transpose: bool,
        parameters: Option<(&mut [f64], &mut Vec<(usize, usize, f64)>, &mut Vec<(usize, usize, f64)>)>,
    ) -> bool {
        self.jacobian.iter_mut().for_each(|v| *v = 0.0);
        let n = self.n;
        let mut finite = true;
        let layout = self.layout;
        let jac = &mut self.jacobian;
        let mut set = |i: usize, j: usize, v: f64| {
            let (i, j) = if transpose { (j, i) } else { (i, j) };
            let at = match layout {
                Layout::Dense => (i < n && j < n).then(|| i * n + j),
                Layout::Band { kl, ku, .. } => (i < n && j < n && j + kl >= i && j <= i + ku).then(|| i * (kl + ku + 1) + (j + kl - i)),
            };
            if let Some(at) = at {
                jac[at] = v;
                finite &= v.is_finite();
            }
            at.is_some()
        };
        match parameters {
            Some((f, jx, fp)) => {
                let mut set_x = |i, j, v| {
                    if set(i, j, v) {
                        jx.push((i, j, v));
                    }
                };
                model.jacobians(t, x, p, f, &mut set_x, &mut |i, k, v| fp.push((i, k, v)))
            }
            None => model.jacobian_x(t, x, p, &mut |i, j, v| {
                set(i, j, v);
            }),
        }
        let row = match self.layout {
            Layout::Dense => n,
            Layout::Band { kl, ku, .. } => kl + ku + 1,
        };
        self.jacobian_norm = if row == 0 {
            0.0
        } else {
            self.jacobian.chunks(row).map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max)
        };
        finite
    }

    /// The largest absolute row sum of the loaded J: a bound on its spectral radius.
    pub fn jacobian_norm(&self) -> f64 {
        self.jacobian_norm
    }

    /// Forms and factors `M = I - hgamma J`.
    pub fn factor(&mut self, hgamma: f64) -> Result<(), Singular> {
        let n = self.n;
        match self.layout {
            Layout::Dense => {
                for (m, &j) in self.lu.iter_mut().zip(&self.jacobian) {
                    *m = -hgamma * j;
                }
                for i in 0..n {
                    self.lu[i * n + i] += 1.0;
                }
                if self.inverse.is_empty() {
                    dense_lu_factor(&mut self.lu, n, &mut self.pivots)
                } else {
                    small_inverse(&self.lu, n, &mut self.inverse)
                }
            }
            Layout::Band { kl, ku, lu_shape } => {
                self.lu.iter_mut().for_each(|v| *v = 0.0);
                let width = kl + ku + 1;
                for i in 0..n {
                    for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                        let diag = if i == j { 1.0 } else { 0.0 };
                        self.lu[lu_shape.index(i, j)] = diag - hgamma * self.jacobian[i * width + (j + kl - i)];
                    }
                }
                band_lu_factor(&mut self.lu, lu_shape, &mut self.pivots)
            }
        }
    }

    /// Solves `M x = b` in place for every block of n of `b` (several right-hand sides, as the
    /// sensitivity directions are), with the last factorisation.
    pub fn solve_many(&self, b: &mut [f64]) {
        match self.layout {
            Layout::Dense if self.inverse.is_empty() && b.len() > self.n => dense_lu_solve_many(&self.lu, self.n, &self.pivots, b),
            _ => {
                for block in b.chunks_exact_mut(self.n.max(1)) {
                    self.solve(block);
                }
            }
        }
    }

    /// Solves `M x = b` in place with the last factorisation.
    pub fn solve(&self, b: &mut [f64]) {
        match self.layout {
            Layout::Dense if !self.inverse.is_empty() => {
                let n = self.n;
                let mut x = [0.0; SMALL_INVERSE];
                let (columns, _) = self.inverse.as_chunks::<SMALL_INVERSE>();
                for (&bj, column) in b[..n].iter().zip(columns) {
                    for (xi, ci) in x.iter_mut().zip(column) {
                        *xi += ci * bj;
                    }
                }
                // A fixed-length loop of conditional stores, not `copy_from_slice`: a copy of
                // unknown length n becomes a call to memcpy, which at n = 5 costs more than the
                // product itself.
                let b = &mut b[..n];
                for (i, &xi) in x.iter().enumerate() {
                    if let Some(bi) = b.get_mut(i) {
                        *bi = xi;
                    }
                }
            }
            Layout::Dense => dense_lu_solve(&self.lu, self.n, &self.pivots, b),
            Layout::Band { lu_shape, .. } => band_lu_solve(&self.lu, lu_shape, &self.pivots, b),
        }
    }
}

/// `M^-1` of a dense `n x n` matrix (row-major, n <= SMALL_INVERSE) by Gauss-Jordan elimination
/// with partial pivoting on `[M | I]`, into `inverse` column-major with columns padded to
/// `SMALL_INVERSE` (the layout `NewtonMatrix::solve` reads). The rows of `[M | I]` have a fixed
/// length, so each elimination is a loop the compiler vectorises; for such small matrices that
/// is cheaper than an LU followed by n solves. Partial pivoting makes it as stable as inverting
/// through the LU factors (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed.,
/// section 14.4).
fn small_inverse(m: &[f64], n: usize, inverse: &mut [f64]) -> Result<(), Singular> {
    const W: usize = 2 * SMALL_INVERSE;
    let mut a = [[0.0f64; W]; SMALL_INVERSE];
    for (i, row) in a.iter_mut().enumerate().take(n) {
        row[..n].copy_from_slice(&m[i * n..(i + 1) * n]);
        row[SMALL_INVERSE + i] = 1.0;
    }
    for k in 0..n {
        let p = k + pivot(a[k..n].iter().map(|row| row[k]))?;
        a.swap(k, p);
        let scale = 1.0 / a[k][k];
        a[k].iter_mut().for_each(|v| *v *= scale);
        let pivot = a[k];
        for (i, row) in a.iter_mut().enumerate().take(n) {
            let f = row[k];
            if i != k && f != 0.0 {
                for (v, pv) in row.iter_mut().zip(&pivot) {
                    *v -= f * pv;
                }
            }
        }
    }
    for j in 0..n {
        for (i, row) in a.iter().enumerate().take(n) {
            inverse[j * SMALL_INVERSE + i] = row[SMALL_INVERSE + j];
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::sequence;

    fn mat_vec(a: &[f64], n: usize, x: &[f64]) -> Vec<f64> {
        (0..n).map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum()).collect()
    }

    #[test]
    fn dense_lu_solves_a_system_that_needs_pivoting() {
        // a[0][0] = 0 forces a row interchange at the first step.
        let n = 3;
        let a = vec![0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 4.0, -1.0, 3.0];
        let x_true = [1.0, -2.0, 0.5];
        let mut b = mat_vec(&a, n, &x_true);
        let mut lu = a.clone();
        let mut piv = vec![0; n];
        dense_lu_factor(&mut lu, n, &mut piv).unwrap();
        dense_lu_solve(&lu, n, &piv, &mut b);
        for (x, t) in b.iter().zip(&x_true) {
            // A 3x3 system with condition number about 10: a few ulps.
            assert!((x - t).abs() < 1e-14, "{x} vs {t}");
        }
    }

    /// Several right-hand sides at once against one at a time, on matrices that need row
    /// interchanges (a weak diagonal) and on one with exact zeros in its factors: the same
    /// operations on each block in another order of the subtractions, so equal to roundoff of
    /// the substitutions, 1e-12 relative to |A^-1| |b| (the solutions' size, condition up to
    /// about 1e3 here); and M's `solve_many` on a matrix larger than the explicit inverse's.
    #[test]
    fn several_right_hand_sides_solve_as_one_at_a_time() {
        let mut next = sequence(23);
        for n in [1usize, 2, 5, 9, 14] {
            for blocks in [1usize, 2, 7] {
                let mut a: Vec<f64> = (0..n * n).map(|k| if k % (n + 1) == 0 { 0.2 * next() + 0.5 } else { next() }).collect();
                if n > 2 {
                    a[n] = 0.0;
                    a[2 * n + 1] = 0.0;
                }
                let b: Vec<f64> = (0..n * blocks).map(|_| next()).collect();
                let mut lu = a.clone();
                let mut piv = vec![0; n];
                dense_lu_factor(&mut lu, n, &mut piv).unwrap();
                let mut many = b.clone();
                dense_lu_solve_many(&lu, n, &piv, &mut many);
                for (r, block) in b.chunks_exact(n).enumerate() {
                    let mut one = block.to_vec();
                    dense_lu_solve(&lu, n, &piv, &mut one);
                    let size = one.iter().fold(0.0f64, |s, v| s.max(v.abs()));
                    for i in 0..n {
                        assert!((many[r * n + i] - one[i]).abs() <= 1e-12 * size, "n={n} blocks={blocks} block {r} row {i}");
                    }
                    let residual = mat_vec(&a, n, &many[r * n..(r + 1) * n]);
                    for i in 0..n {
                        assert!((residual[i] - block[i]).abs() <= 1e-12 * (1.0 + size), "n={n} residual");
                    }
                }
            }
        }
        let n = SMALL_INVERSE + 3;
        let mut m = NewtonMatrix::new(n, Sparsity::Dense);
        m.jacobian = (0..n * n).map(|_| next()).collect();
        m.factor(0.1).unwrap();
        let b: Vec<f64> = (0..3 * n).map(|_| next()).collect();
        let mut many = b.clone();
        m.solve_many(&mut many);
        for (r, block) in b.chunks_exact(n).enumerate() {
            let mut one = block.to_vec();
            m.solve(&mut one);
            for i in 0..n {
                assert!((many[r * n + i] - one[i]).abs() <= 1e-13 * (1.0 + one[i].abs()), "M: block {r} row {i}");
            }
        }
    }

    #[test]
    fn dense_lu_reports_a_singular_matrix() {
        let mut a = vec![1.0, 2.0, 2.0, 4.0];
        let mut piv = vec![0; 2];
        assert_eq!(dense_lu_factor(&mut a, 2, &mut piv), Err(Singular));
        let mut nan = vec![f64::NAN, 1.0, 1.0, 1.0];
        assert_eq!(dense_lu_factor(&mut nan, 2, &mut piv), Err(Singular));
    }

    /// Band LU against the exact solution and against a dense LU, for band shapes where
    /// pivoting happens (a weak diagonal forces row interchanges and fill) and for asymmetric
    /// bands. Random matrices with a weak diagonal can be badly conditioned, so for those the
    /// test is backward stability: the residual `|A x - b|` at roundoff relative to
    /// `|A| |x| + |b|`, which partial pivoting guarantees whatever the conditioning. With a
    /// dominant diagonal (condition number below 10) the solution itself must match.
    #[test]
    fn band_lu_matches_dense_lu() {
        let mut next = sequence(7);
        for &(n, kl, ku) in &[(1, 0, 0), (5, 1, 1), (12, 2, 1), (12, 1, 3), (20, 3, 2), (9, 0, 2), (9, 2, 0)] {
            for dominant in [false, true] {
                let shape = BandShape { n, kl, ku };
                let mut dense = vec![0.0; n * n];
                let mut ab = vec![0.0; shape.storage_len()];
                for i in 0..n {
                    for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                        let v = match (i == j, dominant) {
                            (true, true) => 2.0 * (kl + ku + 1) as f64 * (1.5 + next()),
                            (true, false) => 0.1 * next(),
                            _ => next(),
                        };
                        dense[i * n + j] = v;
                        ab[shape.index(i, j)] = v;
                    }
                }
                let x_true: Vec<f64> = (0..n).map(|_| next()).collect();
                let b = mat_vec(&dense, n, &x_true);
                let mut piv = vec![0; n];
                let mut x_band = b.clone();
                band_lu_factor(&mut ab, shape, &mut piv).unwrap();
                band_lu_solve(&ab, shape, &piv, &mut x_band);
                let mut lu = dense.clone();
                let mut x_dense = b.clone();
                dense_lu_factor(&mut lu, n, &mut piv).unwrap();
                dense_lu_solve(&lu, n, &piv, &mut x_dense);
                for x in [&x_band, &x_dense] {
                    let r = mat_vec(&dense, n, x);
                    for i in 0..n {
                        let size: f64 = (0..n).map(|j| (dense[i * n + j] * x[j]).abs()).sum::<f64>() + b[i].abs();
                        // Growth of partial pivoting on these small bands is modest: 1e-13.
                        assert!((r[i] - b[i]).abs() <= 1e-13 * size, "n={n} kl={kl} ku={ku} residual");
                    }
                }
                if dominant {
                    for i in 0..n {
                        assert!((x_band[i] - x_true[i]).abs() < 1e-13, "n={n} kl={kl} ku={ku}");
                        assert!((x_band[i] - x_dense[i]).abs() < 1e-13);
                    }
                }
            }
        }
    }

    /// The Gauss-Jordan inverse against its definition, M X = I, for every size it serves, on
    /// matrices with a weak diagonal (so that rows are interchanged) and on one whose first
    /// pivot is exactly zero. Backward stability is the test, as for the band LU: the residual
    /// of each column at roundoff relative to |M| |x| + 1.
    #[test]
    fn small_inverse_inverts_with_pivoting_and_reports_singular_matrices() {
        let mut next = sequence(11);
        let mut cases: Vec<(usize, Vec<f64>)> = (1..=SMALL_INVERSE)
            .map(|n| (n, (0..n * n).map(|k| if k % (n + 1) == 0 { 0.1 * next() } else { next() }).collect()))
            .collect();
        cases.push((3, vec![0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 4.0, -1.0, 3.0]));
        for (n, m) in &cases {
            let n = *n;
            let mut inverse = vec![0.0; n * SMALL_INVERSE];
            small_inverse(m, n, &mut inverse).unwrap();
            for j in 0..n {
                let x = &inverse[j * SMALL_INVERSE..j * SMALL_INVERSE + n];
                let r = mat_vec(m, n, x);
                for i in 0..n {
                    let size: f64 = (0..n).map(|k| (m[i * n + k] * x[k]).abs()).sum::<f64>() + 1.0;
                    let e = if i == j { 1.0 } else { 0.0 };
                    assert!((r[i] - e).abs() <= 1e-13 * size, "n={n} column {j} row {i}: {}", r[i]);
                }
            }
        }
        let mut inverse = vec![0.0; 2 * SMALL_INVERSE];
        assert_eq!(small_inverse(&[1.0, 2.0, 2.0, 4.0], 2, &mut inverse), Err(Singular));
        assert_eq!(small_inverse(&[f64::NAN, 1.0, 1.0, 1.0], 2, &mut inverse), Err(Singular));
    }

    #[test]
    fn band_lu_reports_a_singular_matrix() {
        let shape = BandShape { n: 3, kl: 1, ku: 1 };
        let mut ab = vec![0.0; shape.storage_len()];
        // Rows 0 and 1 equal on the first two columns, row 2 zero: singular.
        for (i, j, v) in [(0, 0, 1.0), (0, 1, 1.0), (1, 0, 1.0), (1, 1, 1.0)] {
            ab[shape.index(i, j)] = v;
        }
        let mut piv = vec![0; 3];
        assert_eq!(band_lu_factor(&mut ab, shape, &mut piv), Err(Singular));
    }
}
