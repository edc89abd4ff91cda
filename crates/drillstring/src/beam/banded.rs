//! A banded matrix and its LU factorisation with partial pivoting (the
//! layout of LAPACK's `gbtrf`: room for the fill-in that row exchanges add
//! above the band). The beam's systems have a half-bandwidth of a few
//! unknowns over hundreds of thousands of rows; a dense matrix is out.

/// An n × n matrix with `kl` sub- and `ku` super-diagonals.
#[derive(Debug, Clone)]
pub struct Banded {
    n: usize,
    kl: usize,
    ku: usize,
    /// Row stride of the storage: `2 kl + ku + 1` (the extra `kl` for fill-in).
    ld: usize,
    /// Column-major band storage: entry (i, j) at `j * ld + (kl + ku + i − j)`.
    data: Vec<f64>,
}

impl Banded {
    /// A zero matrix.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> Self {
        let ld = 2 * kl + ku + 1;
        Banded { n, kl, ku, ld, data: vec![0.0; ld * n] }
    }

    /// Size.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Sets every entry to zero, keeping the storage.
    pub fn clear(&mut self) {
        self.data.iter_mut().for_each(|x| *x = 0.0);
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        j * self.ld + (self.kl + self.ku + i - j)
    }

    /// Adds `v` to entry (i, j), which must lie inside the band.
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(i + self.ku >= j && j + self.kl >= i, "({i}, {j}) outside the band");
        let k = self.index(i, j);
        self.data[k] += v;
    }

    /// Entry (i, j) (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if i + self.ku >= j && j + self.kl >= i {
            self.data[self.index(i, j)]
        } else {
            0.0
        }
    }

    /// Makes unknown `i` a prescribed zero: clears its row and column and
    /// puts `diagonal` on the diagonal (so a right-hand side of zero keeps it zero).
    pub fn fix(&mut self, i: usize, diagonal: f64) {
        let lo = i.saturating_sub(self.kl.max(self.ku));
        let hi = (i + self.kl.max(self.ku)).min(self.n - 1);
        for j in lo..=hi {
            if i + self.ku >= j && j + self.kl >= i {
                let k = self.index(i, j);
                self.data[k] = 0.0;
            }
            if j + self.ku >= i && i + self.kl >= j {
                let k = self.index(j, i);
                self.data[k] = 0.0;
            }
        }
        let k = self.index(i, i);
        self.data[k] = diagonal;
    }

    /// Multiplies every entry by `factor`.
    pub fn scale(&mut self, factor: f64) {
        self.data.iter_mut().for_each(|x| *x *= factor);
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64]) -> Vec<f64> {
        // Column by column: each column's band is contiguous in the storage.
        let (n, kl, ku, kv) = (self.n, self.kl, self.ku, self.kl + self.ku);
        let mut y = vec![0.0; n];
        for (j, &xj) in x.iter().enumerate().take(n) {
            if xj == 0.0 {
                continue;
            }
            let first = j.saturating_sub(ku);
            let last = (j + kl).min(n - 1);
            let start = j * self.ld + kv + first - j;
            let column = &self.data[start..start + (last - first + 1)];
            for (yi, a) in y[first..=last].iter_mut().zip(column) {
                *yi += a * xj;
            }
        }
        y
    }

    /// Factorises in place (partial pivoting); None when a pivot vanishes
    /// (the matrix is singular to working precision).
    pub fn factor(mut self) -> Option<BandedLu> {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let kv = kl + ku;
        let mut pivots = Vec::with_capacity(n);
        let scale = self.data.iter().fold(0.0f64, |m, &x| m.max(x.abs())).max(f64::MIN_POSITIVE);
        for j in 0..n {
            // Largest entry of column j on and below the diagonal.
            let last = (j + kl).min(n - 1);
            let mut p = j;
            let mut best = self.data[self.index(j, j)].abs();
            for i in j + 1..=last {
                let v = self.data[self.index(i, j)].abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            pivots.push(p);
            // A vanishing (or NaN) pivot: singular to working precision.
            if best.is_nan() || best <= 1e-14 * scale {
                return None;
            }
            // Fill-in reaches column j + kv at most.
            let right = (j + kv).min(n - 1);
            if p != j {
                for c in j..=right {
                    let (a, b) = (self.index(j, c), self.index(p, c));
                    self.data.swap(a, b);
                }
            }
            let d = self.data[self.index(j, j)];
            for i in j + 1..=last {
                let k = self.index(i, j);
                self.data[k] /= d;
            }
            // Column j's multipliers (rows j + 1 … last) update each column
            // c to its right: contiguous runs in the storage.
            let rows = last - j;
            if rows > 0 {
                let (left, right_part) = self.data.split_at_mut((j + 1) * self.ld);
                let multipliers = &left[j * self.ld + kv + 1..j * self.ld + kv + 1 + rows];
                for c in j + 1..=right {
                    let base = (c - j - 1) * self.ld;
                    let u = right_part[base + kv + j - c];
                    if u != 0.0 {
                        let start = base + kv + j + 1 - c;
                        for (a, l) in right_part[start..start + rows].iter_mut().zip(multipliers) {
                            *a -= l * u;
                        }
                    }
                }
            }
        }
        Some(BandedLu { a: self, pivots })
    }
}

/// The LU factors of a banded matrix.
#[derive(Debug, Clone)]
pub struct BandedLu {
    a: Banded,
    pivots: Vec<usize>,
}

impl BandedLu {
    /// Solves A x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        let a = &self.a;
        let (n, kl, kv, ld) = (a.n, a.kl, a.kl + a.ku, a.ld);
        // L: the multipliers of column j sit contiguously below its diagonal.
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                b.swap(j, p);
            }
            let rows = (j + kl).min(n - 1) - j;
            let bj = b[j];
            if rows > 0 && bj != 0.0 {
                let start = j * ld + kv + 1;
                for (bi, l) in b[j + 1..=j + rows].iter_mut().zip(&a.data[start..start + rows]) {
                    *bi -= l * bj;
                }
            }
        }
        // U: column j's entries above the diagonal, also contiguous.
        for j in (0..n).rev() {
            b[j] /= a.data[j * ld + kv];
            let first = j.saturating_sub(kv);
            let bj = b[j];
            if bj != 0.0 && first < j {
                let start = j * ld + kv + first - j;
                for (bi, u) in b[first..j].iter_mut().zip(&a.data[start..start + (j - first)]) {
                    *bi -= u * bj;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_banded_system_that_needs_pivoting() {
        // A random banded matrix with a zero diagonal entry (pivoting needed)
        // against its own product: x → A x → solve → x.
        let (n, kl, ku) = (40, 3, 2);
        let mut a = Banded::zeros(n, kl, ku);
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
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
    fn singular_matrix_is_refused() {
        let mut a = Banded::zeros(3, 1, 1);
        a.add(0, 0, 1.0);
        a.add(1, 1, 0.0);
        a.add(2, 2, 1.0);
        assert!(a.factor().is_none());
    }
}
