//! A banded matrix and its LU factorisation with threshold partial
//! pivoting (the layout of LAPACK's `gbtrf`: room for the fill-in that row
//! exchanges add above the band). The beam's systems have a half-bandwidth
//! of a few unknowns over tens of thousands of rows; a dense matrix is out.
//! The bandwidths are type parameters, so that the short runs of the inner
//! loops have lengths the compiler knows and unrolls.

/// An n × n matrix with `KL` sub- and `KU` super-diagonals.
#[derive(Debug, Clone)]
pub struct Banded<const KL: usize, const KU: usize> {
    n: usize,
    /// Column-major band storage: entry (i, j) at `j * LD + (KL + KU + i − j)`.
    data: Vec<f64>,
}

impl<const KL: usize, const KU: usize> Banded<KL, KU> {
    /// Diagonals of U with room for fill-in.
    const KV: usize = KL + KU;
    /// Row stride of the storage (the extra `KL` for fill-in).
    const LD: usize = 2 * KL + KU + 1;

    /// A zero matrix.
    pub fn zeros(n: usize) -> Self {
        Banded { n, data: vec![0.0; Self::LD * n] }
    }

    /// This storage as an n × n matrix, its allocation kept: the entries
    /// are left as they were (zero where it grows), for a factorisation
    /// whose `fill` writes every column whole.
    pub fn resized(mut self, n: usize) -> Self {
        self.data.resize(Self::LD * n, 0.0);
        self.n = n;
        self
    }

    /// Size.
    pub fn n(&self) -> usize {
        self.n
    }

    #[inline]
    fn index(i: usize, j: usize) -> usize {
        j * Self::LD + (Self::KV + i - j)
    }

    #[inline]
    fn in_band(i: usize, j: usize) -> bool {
        i + KU >= j && j + KL >= i
    }

    /// Adds `v` to entry (i, j), which must lie inside the band.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(Self::in_band(i, j), "({i}, {j}) outside the band");
        self.data[Self::index(i, j)] += v;
    }

    /// Sets entry (i, j), which must lie inside the band.
    #[inline]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(Self::in_band(i, j), "({i}, {j}) outside the band");
        self.data[Self::index(i, j)] = v;
    }

    /// Entry (i, j) (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if Self::in_band(i, j) {
            self.data[Self::index(i, j)]
        } else {
            0.0
        }
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64]) -> Vec<f64> {
        // Column by column: each column's band is contiguous in the storage.
        let n = self.n;
        let mut y = vec![0.0; n];
        for (j, &xj) in x.iter().enumerate().take(n) {
            // Above the diagonal, the diagonal, below it.
            let first = j.saturating_sub(KU);
            let last = (j + KL).min(n - 1);
            let diagonal = j * Self::LD + Self::KV;
            subtract_scaled::<KU>(&mut y[first..j], &self.data[diagonal - (j - first)..diagonal], -xj);
            y[j] += self.data[diagonal] * xj;
            subtract_scaled::<KL>(&mut y[j + 1..=last], &self.data[diagonal + 1..diagonal + 1 + last - j], -xj);
        }
        y
    }

    /// Factorises in place with threshold partial pivoting: the diagonal
    /// is kept as the pivot while it is at least [`PIVOT_THRESHOLD`] of the
    /// column's largest entry below it (the beam's systems are nearly
    /// symmetric with strong diagonals, so rows are seldom exchanged and
    /// the fill-in above the band, with its work, seldom appears); None
    /// when a pivot vanishes (the matrix is singular to working precision).
    pub fn factor(self) -> Option<BandedLu<KL, KU>> {
        self.factor_columns(|_, _| {})
    }

    /// Column `c`'s storage: `LD` entries, row i at [`Banded::row_in_column`]
    /// (the rows above the band, room for fill-in, are zero).
    pub fn column(&self, c: usize) -> &[f64] {
        &self.data[c * Self::LD..(c + 1) * Self::LD]
    }

    /// Where row `i` of column `c` sits in the column's storage, if inside the band.
    pub fn row_in_column(i: usize, c: usize) -> Option<usize> {
        Self::in_band(i, c).then(|| Self::KV + i - c)
    }

    /// Factorises as [`Banded::factor`] does the matrix whose column c
    /// `fill(c, storage)` writes (its whole storage, as [`Banded::column`]
    /// lays it out), using this matrix's storage: each column is written
    /// just before the elimination first reaches it, so that the matrix
    /// is read once, not copied and then read (the systems are larger
    /// than the cache; their factorisation is bound by memory).
    pub fn factor_columns(self, fill: impl FnMut(usize, &mut [f64])) -> Option<BandedLu<KL, KU>> {
        self.eliminate(fill, None)
    }

    /// Factorises as [`Banded::factor_columns`] does and solves A x = b
    /// in place: the forward half of the solve (the row exchanges and L)
    /// done on `b` as each column is eliminated, while its multipliers are
    /// at hand, instead of in a second pass over the factors (which are
    /// larger than the cache); then the back substitution. The same
    /// operations in the same order as the factorisation followed by
    /// [`BandedLu::solve`]: the same x to the last bit.
    pub fn factor_columns_solving(self, fill: impl FnMut(usize, &mut [f64]), b: &mut [f64]) -> Option<BandedLu<KL, KU>> {
        let lu = self.eliminate(fill, Some(&mut *b))?;
        lu.back_substitute(b);
        Some(lu)
    }

    /// The elimination of [`Banded::factor_columns`], with the forward
    /// half of a solve on `rhs` when given.
    fn eliminate(mut self, mut fill: impl FnMut(usize, &mut [f64]), mut rhs: Option<&mut [f64]>) -> Option<BandedLu<KL, KU>> {
        let n = self.n;
        let mut filled = 0;
        let (ld, kv) = (Self::LD, Self::KV);
        let mut pivots = Vec::with_capacity(n);
        let mut inverse_pivots = Vec::with_capacity(n);
        // The last column each row reaches: its band, widened by exchanges.
        let mut reach: Vec<usize> = (0..n).map(|i| (i + KU).min(n - 1)).collect();
        let mut upper = KU.min(n.saturating_sub(1));
        // Singularity is judged against the largest pivot so far.
        let mut scale = f64::MIN_POSITIVE;
        // Rows below this one may reach past their band (fill-in from a
        // row exchange above): up to KL rows below the last exchange.
        let mut fill_horizon = 0;
        for j in 0..n {
            // Every column a step may touch (its band, widened by exchanges).
            while filled < n && filled <= j + KL + KU {
                fill(filled, &mut self.data[filled * ld..(filled + 1) * ld]);
                filled += 1;
            }
            // The common column: inside the band's interior, past any
            // fill-in, its diagonal kept as the pivot. The same steps as
            // below without their bookkeeping (which is a no-op here).
            if j >= fill_horizon && j + KL.max(KU) < n {
                let (left, right_part) = self.data.split_at_mut((j + 1) * ld);
                let column = &mut left[j * ld..];
                let diagonal = column[kv];
                let best = column[kv + 1..kv + 1 + KL].iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if diagonal.abs() >= PIVOT_THRESHOLD * best && diagonal.abs() > 1e-14 * scale {
                    pivots.push(j);
                    scale = scale.max(diagonal.abs());
                    let inverse = 1.0 / diagonal;
                    inverse_pivots.push(inverse);
                    let mut multipliers = [0.0; KL];
                    for (m, l) in multipliers.iter_mut().zip(&mut column[kv + 1..kv + 1 + KL]) {
                        *l *= inverse;
                        *m = *l;
                    }
                    if let Some(b) = rhs.as_deref_mut() {
                        let bj = b[j];
                        subtract_scaled::<KL>(&mut b[j + 1..j + 1 + KL], &multipliers, bj);
                    }
                    for (d, c) in right_part.chunks_exact_mut(ld).take(KU).enumerate() {
                        let u = c[kv - d - 1];
                        for (a, m) in c[kv - d..kv - d + KL].iter_mut().zip(&multipliers) {
                            *a -= u * m;
                        }
                    }
                    continue;
                }
            }
            let last = (j + KL).min(n - 1);
            let rows = last - j;
            let below = j * ld + kv + 1;
            // Largest entry of column j below the diagonal.
            let diagonal = self.data[below - 1].abs();
            let (mut p, mut best) = (j, 0.0f64);
            for (r, v) in self.data[below..below + rows].iter().enumerate() {
                if v.abs() > best {
                    best = v.abs();
                    p = j + 1 + r;
                }
            }
            if diagonal >= PIVOT_THRESHOLD * best {
                p = j;
            }
            pivots.push(p);
            let pivot = if p == j { diagonal } else { best };
            // A vanishing (or NaN) pivot: singular to working precision.
            if pivot.is_nan() || pivot <= 1e-14 * scale {
                return None;
            }
            scale = scale.max(pivot);
            if p != j {
                fill_horizon = fill_horizon.max(j + KL + 1);
                reach.swap(j, p);
                let right = reach[j].max(reach[p]);
                for c in j..=right {
                    self.data.swap(Self::index(j, c), Self::index(p, c));
                }
            }
            let right = reach[j];
            upper = upper.max(right - j);
            let inverse = 1.0 / self.data[below - 1];
            inverse_pivots.push(inverse);
            self.data[below..below + rows].iter_mut().for_each(|l| *l *= inverse);
            if let Some(b) = rhs.as_deref_mut() {
                if p != j {
                    b.swap(j, p);
                }
                let bj = b[j];
                subtract_scaled::<KL>(&mut b[j + 1..j + 1 + rows], &self.data[below..below + rows], bj);
            }
            // Row j's reach passes to the rows it updates (a no-op without exchanges).
            for r in &mut reach[j + 1..=last] {
                *r = (*r).max(right);
            }
            // Column j's multipliers (rows j + 1 … last) update each column
            // c to its right: contiguous runs in the storage.
            if rows > 0 {
                let (left, right_part) = self.data.split_at_mut((j + 1) * ld);
                let multipliers = &left[below..below + rows];
                for c in j + 1..=right {
                    let base = (c - j - 1) * ld + kv + j - c;
                    let u = right_part[base];
                    subtract_scaled::<KL>(&mut right_part[base + 1..base + 1 + rows], multipliers, u);
                }
            }
        }
        Some(BandedLu { a: self, pivots, inverse_pivots, upper })
    }
}

/// Share of a column's largest entry below the diagonal that the diagonal
/// must reach to stay the pivot (threshold partial pivoting: the growth of
/// the factors stays bounded by 1 + 1/threshold a column).
const PIVOT_THRESHOLD: f64 = 0.1;

/// y −= s x over the shorter of the two: the inner loop of the
/// factorisation, the solves and the product. Runs of `R` (a bandwidth:
/// the length of the band's runs everywhere but at its ends) take a path
/// with the length known, which the compiler unrolls.
#[inline(always)]
fn subtract_scaled<const R: usize>(y: &mut [f64], x: &[f64], s: f64) {
    match (<&mut [f64; R]>::try_from(&mut *y), <&[f64; R]>::try_from(x)) {
        (Ok(y), Ok(x)) => {
            for (a, b) in y.iter_mut().zip(x) {
                *a -= b * s;
            }
        }
        _ => {
            for (a, b) in y.iter_mut().zip(x) {
                *a -= b * s;
            }
        }
    }
}

/// The LU factors of a banded matrix.
#[derive(Debug, Clone)]
pub struct BandedLu<const KL: usize, const KU: usize> {
    a: Banded<KL, KU>,
    pivots: Vec<usize>,
    /// 1 / U's diagonal (the back substitution multiplies).
    inverse_pivots: Vec<f64>,
    /// Super-diagonals of U in use (the band's, plus any fill-in).
    upper: usize,
}

impl<const KL: usize, const KU: usize> BandedLu<KL, KU> {
    /// The factors' storage, as a matrix to fill again (its entries are the
    /// factors'): saves allocating the next one of the same size.
    pub fn into_storage(self) -> Banded<KL, KU> {
        self.a
    }

    /// Solves A x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        let (n, ld, kv) = (self.a.n, Banded::<KL, KU>::LD, Banded::<KL, KU>::KV);
        let data = &self.a.data;
        // L: the multipliers of column j sit contiguously below its diagonal.
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                b.swap(j, p);
            }
            let rows = (j + KL).min(n - 1) - j;
            let bj = b[j];
            let start = j * ld + kv + 1;
            subtract_scaled::<KL>(&mut b[j + 1..j + 1 + rows], &data[start..start + rows], bj);
        }
        self.back_substitute(b);
    }

    /// Solves U x = b in place (the second half of [`BandedLu::solve`]).
    fn back_substitute(&self, b: &mut [f64]) {
        let (n, ld, kv, upper) = (self.a.n, Banded::<KL, KU>::LD, Banded::<KL, KU>::KV, self.upper);
        let data = &self.a.data;
        // Without fill-in (no row exchanged): by rows of U, x_j = (b_j −
        // Σᵢ U(j, j + i) x_{j+i}) / U(j, j), the KU unknowns below j kept at
        // hand (nearest first); the sum over all but the nearest, and the
        // nearest's coefficient over the pivot, do not wait on it, so that
        // each unknown waits on one product and one subtraction, not on a
        // store and reload of b (the column form below).
        if upper == KU && KU > 0 {
            let mut later = [0.0f64; KU];
            for j in (0..n).rev() {
                let inverse = self.inverse_pivots[j];
                // U(j, j + 1 + i) sits in column j + 1 + i at row KV − 1 − i
                // of its storage (past n: none).
                let row: [f64; KU] = std::array::from_fn(|i| data.get((j + i + 1) * ld + kv - i - 1).copied().unwrap_or(0.0));
                let farther: f64 = row.iter().zip(&later).skip(1).map(|(u, x)| u * x).sum();
                let xj = (b[j] - farther) * inverse - (row[0] * inverse) * later[0];
                b[j] = xj;
                later.copy_within(0..KU - 1, 1);
                later[0] = xj;
            }
            return;
        }
        // U: column j's entries above the diagonal, also contiguous.
        for j in (0..n).rev() {
            b[j] *= self.inverse_pivots[j];
            let first = j.saturating_sub(upper);
            let bj = b[j];
            let start = j * ld + kv + first - j;
            subtract_scaled::<KU>(&mut b[first..j], &data[start..start + (j - first)], bj);
        }
    }
}

/// The factors L D Lᵀ (L unit lower triangular, D diagonal: Cholesky's
/// without its square roots, D allowed negative entries) of a symmetric
/// banded matrix with `KL` sub-diagonals whose elimination needs no row
/// exchange: only the lower band is kept, `KL + 1` entries a column
/// against the `2 KL + KU + 1` of the LU's storage, and no pivots — about
/// half the work and a third of the memory traffic of
/// [`Banded::factor_columns_solving`] (the factorisations are bound by
/// memory). A pivot is taken where the LU's threshold test would keep the
/// diagonal ([`PIVOT_THRESHOLD`]): there the LU without the exchange is
/// this factorisation (U = D Lᵀ), its multipliers bounded in the same way,
/// so that a compressed beam's indefinite tangent is factorised as stably
/// as by the LU, at the symmetric cost.
#[derive(Debug, Clone)]
pub struct BandedCholesky<const KL: usize> {
    n: usize,
    /// Column-major: L(i, j) at `j * (KL + 1) + (i − j)` below the
    /// diagonal, 1 / D(j) in its place; rows past n zero.
    data: Vec<f64>,
}

impl<const KL: usize> BandedCholesky<KL> {
    /// Entries a column.
    const LD: usize = KL + 1;

    /// Storage for an n × n factor.
    pub fn zeros(n: usize) -> Self {
        BandedCholesky { n, data: vec![0.0; Self::LD * n] }
    }

    /// Makes this storage an n × n factor's, its allocation kept (every
    /// column is written whole by the next factorisation's `fill`).
    pub fn resize(&mut self, n: usize) {
        self.data.resize(Self::LD * n, 0.0);
        self.n = n;
    }

    /// Factorises, into this storage, the symmetric matrix A whose column
    /// c `fill(c, lower)` writes from its diagonal down (`KL + 1` entries,
    /// row c + i at `lower[i]`, zero past n), and solves A x = b in place,
    /// the forward half done as each column is factorised. False, with `b`
    /// and the storage left partly worked, when a pivot fails the LU's
    /// threshold test (below [`PIVOT_THRESHOLD`] of the largest entry
    /// under it: the LU would exchange rows there) or vanishes (under
    /// 10⁻¹⁴ of the largest pivot before it in magnitude, or NaN): the
    /// caller falls back to LU.
    pub fn factor_columns_solving(&mut self, mut fill: impl FnMut(usize, &mut [f64]), b: &mut [f64]) -> bool {
        let (n, ld) = (self.n, Self::LD);
        let mut scale = f64::MIN_POSITIVE;
        // Columns are read in as the update window reaches them.
        let mut filled = 0;
        for j in 0..n {
            while filled < n && filled <= j + KL {
                fill(filled, &mut self.data[filled * ld..(filled + 1) * ld]);
                filled += 1;
            }
            let (left, right) = self.data.split_at_mut((j + 1) * ld);
            let col = &mut left[j * ld..];
            let pivot = col[0];
            // The LU's threshold test on the matrix scaled symmetrically
            // to a unit diagonal (the beam's unknowns mix offsets and
            // slopes, whose rows differ in scale): a²ᵢⱼ τ² ≤ |dⱼ aᵢᵢ|, with
            // aᵢᵢ the diagonals of the trailing block.
            // (Every row tested: the test has no branch to predict; in
            // the interior, on runs of known length.)
            let rows = (n - 1 - j).min(KL);
            let passes = |a: f64, d: f64| (PIVOT_THRESHOLD * a).powi(2) <= (pivot * d).abs();
            let stable = if rows == KL {
                let trailing = &right[..KL * ld];
                col[1..=KL].iter().enumerate().fold(true, |stable, (i, &a)| stable & passes(a, trailing[i * ld]))
            } else {
                (0..rows).fold(true, |stable, i| stable & passes(col[1 + i], right[i * ld]))
            };
            // (NaN refused as well.)
            if !(stable && pivot.abs() > 1e-14 * scale) {
                return false;
            }
            scale = scale.max(pivot.abs());
            let inverse = 1.0 / pivot;
            // A = L D Lᵀ: column j's entries below the diagonal u, its
            // multipliers u / d; the diagonal's place keeps 1 / d.
            col[0] = inverse;
            let mut u = [0.0; KL];
            let mut l = [0.0; KL];
            for ((ui, li), v) in u.iter_mut().zip(&mut l).zip(&mut col[1..]) {
                *ui = *v;
                *li = *v * inverse;
                *v = *li;
            }
            let bj = b[j];
            subtract_scaled::<KL>(&mut b[j + 1..j + 1 + rows], &l[..rows], bj);
            b[j] = bj * inverse;
            // The trailing block's lower triangle: column j + 1 + k, rows
            // j + 1 + k … j + KL, at offsets 0 … KL − 1 − k of its storage
            // (rows past n are zero, so the interior's lengths serve).
            if rows == KL {
                let window = &mut right[..KL * ld];
                for k in 0..KL {
                    let uk = u[k];
                    for i in k..KL {
                        window[k * ld + i - k] -= l[i] * uk;
                    }
                }
            } else {
                for (k, c) in right.chunks_exact_mut(ld).take(rows).enumerate() {
                    let uk = u[k];
                    for (a, li) in c[..KL - k].iter_mut().zip(&l[k..]) {
                        *a -= li * uk;
                    }
                }
            }
        }
        // Lᵀ x = D⁻¹ y (already scaled): x_j = y_j − Σᵢ L(j + i, j) x_{j+i},
        // column j of L contiguous, the KL unknowns below j kept at hand
        // (nearest first). The sum over all but the nearest does not wait
        // on it, so that each unknown waits on one product and one
        // subtraction, not on a sum of KL or a store and reload of b.
        let mut later = [0.0f64; KL];
        for j in (0..n).rev() {
            let below: &[f64; KL] = self.data[j * ld + 1..j * ld + 1 + KL].try_into().expect("a column holds KL entries below its diagonal");
            let farther: f64 = below.iter().zip(&later).skip(1).map(|(l, x)| l * x).sum();
            let xj = (b[j] - farther) - below[0] * later[0];
            b[j] = xj;
            later.copy_within(0..KL - 1, 1);
            later[0] = xj;
        }
        true
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// Reproducible numbers in [−½, ½) from `seed` (a linear congruential
    /// generator: the tests' matrices are the same at every run).
    pub(in crate::beam) fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    #[test]
    fn solves_a_banded_system_that_needs_pivoting() {
        // A random banded matrix with a zero diagonal entry (pivoting needed)
        // against its own product: x → A x → solve → x.
        let (n, kl, ku) = (40, 3, 2);
        let mut a = Banded::<3, 2>::zeros(n);
        let mut rnd = uniform(7);
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                a.add(i, j, rnd());
            }
        }
        let d = a.get(5, 5);
        a.add(5, 5, -d);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut b = a.mul(&x);
        a.factor().expect("non-singular").solve(&mut b);
        let err = x.iter().zip(&b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
        assert!(err < 1e-10, "max error {err}");
    }

    #[test]
    fn solves_with_many_row_exchanges_and_with_none() {
        // Weak diagonals force exchanges (and fill-in above the band) at
        // most columns; strong ones none. Both against x → A x → solve → x.
        for diagonal in [0.01, 10.0] {
            let (n, kl, ku) = (300, 5, 4);
            let mut a = Banded::<5, 4>::zeros(n);
            let mut rnd = uniform(11);
            for i in 0..n {
                for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                    let v = rnd();
                    a.add(i, j, if i == j { diagonal * (1.0 + v) } else { v });
                }
            }
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos()).collect();
            let mut b = a.mul(&x);
            // The solve fused into the elimination: the same x to the bit.
            let mut fused = b.clone();
            a.clone().factor_columns_solving(|_, _| {}, &mut fused).expect("non-singular");
            let lu = a.factor().expect("non-singular");
            let exchanges = lu.pivots.iter().enumerate().filter(|(j, p)| *j != **p).count();
            assert_eq!(exchanges == 0, diagonal > 1.0, "{exchanges} exchanges at diagonal {diagonal}");
            lu.solve(&mut b);
            let err = x.iter().zip(&b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
            assert!(err < 1e-9, "max error {err} at diagonal {diagonal}");
            assert!(fused.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()), "the fused solve differs at diagonal {diagonal}");
        }
    }

    #[test]
    fn factorising_columns_as_they_are_written_is_factorising_the_matrix() {
        // A matrix that needs exchanges, factorised in place and from its
        // columns written into other storage (holding stale entries): the
        // same factors, to the bit.
        let n = 60;
        let mut a = Banded::<5, 5>::zeros(n);
        for i in 0..n {
            for j in i.saturating_sub(5)..=(i + 5).min(n - 1) {
                a.add(i, j, ((i * 7 + j * 3) % 11) as f64 - 5.0 + if i == j && i % 3 == 0 { 0.0 } else { 0.5 });
            }
        }
        let mut stale = Banded::<5, 5>::zeros(n);
        stale.data.iter_mut().enumerate().for_each(|(k, v)| *v = k as f64);
        let from_columns = stale.factor_columns(|c, column| column.copy_from_slice(a.column(c))).expect("non-singular");
        let direct = a.clone().factor().expect("non-singular");
        assert!(direct.pivots.iter().enumerate().any(|(j, p)| j != *p), "the case should exchange rows");
        assert_eq!(from_columns.pivots, direct.pivots);
        assert_eq!(from_columns.a.data, direct.a.data);
    }

    #[test]
    fn ldlt_solves_definite_and_indefinite_systems_and_refuses_where_lu_exchanges_rows() {
        // A symmetric, diagonally dominant banded matrix: x → A x → L D Lᵀ
        // solve → x, against the LU's x; then with every tenth diagonal
        // made negative (indefinite, still dominant: the LU keeps every
        // diagonal, and so does L D Lᵀ); then with a weak diagonal beside
        // a strong off-diagonal entry, where the LU exchanges rows: refused.
        let n = 200;
        let lower_of = |a: &Banded<5, 5>, c: usize, lower: &mut [f64]| {
            for (i, v) in lower.iter_mut().enumerate() {
                *v = a.get(c + i, c);
            }
        };
        let mut a = Banded::<5, 5>::zeros(n);
        let mut rnd = uniform(3);
        for i in 0..n {
            for j in i + 1..=(i + 5).min(n - 1) {
                let v = rnd();
                a.add(i, j, v);
                a.add(j, i, v);
            }
            a.add(i, i, 6.0 + rnd());
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos()).collect();
        let mut chol = BandedCholesky::<5>::zeros(n);
        let solves_as_lu = |a: &Banded<5, 5>, chol: &mut BandedCholesky<5>| {
            let mut b = a.mul(&x);
            let mut by_lu = b.clone();
            assert!(chol.factor_columns_solving(|c, lower| lower_of(a, c, lower), &mut b));
            let lu = a.clone().factor().expect("non-singular");
            assert!(lu.pivots.iter().enumerate().all(|(j, p)| j == *p), "the LU should keep its diagonal");
            lu.solve(&mut by_lu);
            let err = x.iter().zip(&b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
            let apart = by_lu.iter().zip(&b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
            assert!(err < 1e-12 && apart < 1e-12, "max error {err}, {apart} from LU");
        };
        solves_as_lu(&a, &mut chol);
        for i in (5..n).step_by(10) {
            let d = a.get(i, i);
            a.add(i, i, -2.0 * d);
        }
        solves_as_lu(&a, &mut chol);
        assert!((0..n).any(|j| chol.data[j * 6] < 0.0), "D should have negative entries");
        a.add(100, 100, 1e-3 - a.get(100, 100));
        a.add(101, 100, 40.0);
        a.add(100, 101, 40.0);
        let lu = a.clone().factor().expect("non-singular");
        assert!(lu.pivots.iter().enumerate().any(|(j, p)| j != *p), "the LU should exchange rows");
        let mut b = a.mul(&x);
        assert!(!chol.factor_columns_solving(|c, lower| lower_of(&a, c, lower), &mut b));
    }

    #[test]
    fn singular_matrix_is_refused() {
        let mut a = Banded::<1, 1>::zeros(3);
        a.add(0, 0, 1.0);
        a.add(1, 1, 0.0);
        a.add(2, 2, 1.0);
        assert!(a.factor().is_none());
    }
}
