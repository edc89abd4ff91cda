//! Closed forms of a collar above a centred bit, shared by the lateral
//! solver's tests and the whole model's.

use std::f64::consts::PI;

/// Tangency length (m) and bit side force (N, towards the high side) of a
/// slick collar above a centred, moment-free bit in a straight hole, under a
/// uniform lateral load q (N/m, to the low side) and a constant compression
/// P (N): the beam-column EI u⁗ + P u″ = −q from u(0) = u″(0) = 0 to the
/// tangency point, where u = −c, u′ = u″ = 0 (Lubinski & Woods' problem with
/// the axial force held constant over the tangency length). With k² = P/EI,
/// u = A sin kx + B cos kx + C x − B − q x²/(2P), B = −q/(P k²),
/// A = −(q/(P k²)) tan(kL/2) and C from u′(L) = 0; L solves u(L) = −c
/// (bisection). Moments about the tangency point give the side force
/// R = q L/2 − P c/L. At P = 0: L⁴ = 24 EI c/q, R = q L/2.
pub fn lubinski_woods(ei: f64, q: f64, c: f64, p: f64) -> (f64, f64) {
    let u_at = |l: f64| -> f64 {
        if p == 0.0 {
            return -q * l.powi(4) / (24.0 * ei);
        }
        let k = (p / ei).sqrt();
        let b = -q / (p * k * k);
        let a = b * (k * l / 2.0).tan();
        let cc = q * l / p - a * k * (k * l).cos() + b * k * (k * l).sin();
        a * (k * l).sin() + b * (k * l).cos() + cc * l - b - q * l * l / (2.0 * p)
    };
    // u(L) falls from 0 as L grows (until kL = π): bisect for u(L) = −c.
    let l_max = if p > 0.0 { 0.999 * PI / (p / ei).sqrt() } else { 1e3 };
    let (mut lo, mut hi) = (1e-6, l_max);
    assert!(u_at(hi) < -c, "the collar buckles before it reaches the wall");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if u_at(mid) > -c {
            lo = mid
        } else {
            hi = mid
        }
    }
    let l = 0.5 * (lo + hi);
    (l, q * l / 2.0 - p * c / l)
}

/// Bit and stabiliser forces (N, towards the high side) of a collar with a
/// gauge stabiliser `a` m above a centred, moment-free bit, under a uniform
/// lateral load q (N/m, to the low side) and a constant compression P (N,
/// the WOB; 0 for none): the two-span beam-column (bit to stabiliser pinned
/// at both ends; stabiliser to the tangency point, where u = −c,
/// u′ = u″ = 0), EI u⁗ + P u″ = −q in each span, with slope and moment
/// continuous at the stabiliser. Each span is a particular solution plus
/// four homogeneous ones — with k² = P/EI, 1, x, sin kx, cos kx and
/// −q x²/(2P); at P = 0, 1, x, x², x³ and −q x⁴/(24EI). For a span-2 length
/// b the eight coefficients solve eight linear conditions (u(0) = u″(0) = 0
/// and u(a) = 0 in span 1; u(0) = 0 and u′, u″ continuous at the
/// stabiliser; u′(b) = u″(b) = 0), and b is the first root of u(b) = −c
/// (scan, then bisection). The shear V = EI u‴ + P u′ (moments about a
/// section of the deflected beam, the WOB along the hole axis) gives
/// R_bit = V(0) and R_stab = V(a⁺) − V(a⁻).
pub fn stabilised_collar(ei: f64, q: f64, c: f64, a: f64, p: f64) -> (f64, f64) {
    let k = (p / ei).sqrt();
    // Value and first three derivatives of the four homogeneous solutions
    // and of the particular one at x.
    let basis = |x: f64| -> [[f64; 4]; 5] {
        if p == 0.0 {
            [[1.0, 0.0, 0.0, 0.0], [x, 1.0, 0.0, 0.0], [x * x, 2.0 * x, 2.0, 0.0], [x.powi(3), 3.0 * x * x, 6.0 * x, 6.0], {
                let s = -q / (24.0 * ei);
                [s * x.powi(4), 4.0 * s * x.powi(3), 12.0 * s * x * x, 24.0 * s * x]
            }]
        } else {
            let (sn, cs) = (k * x).sin_cos();
            [
                [1.0, 0.0, 0.0, 0.0],
                [x, 1.0, 0.0, 0.0],
                [sn, k * cs, -k * k * sn, -k.powi(3) * cs],
                [cs, -k * sn, -k * k * cs, k.powi(3) * sn],
                [-q * x * x / (2.0 * p), -q * x / p, -q / p, 0.0],
            ]
        }
    };
    // Derivative `d` of a span's u at x for coefficients `w` (row of the
    // linear system: the four coefficients' factors, and the particular
    // solution's part).
    let row = |x: f64, d: usize| -> ([f64; 4], f64) {
        let b = basis(x);
        ([b[0][d], b[1][d], b[2][d], b[3][d]], b[4][d])
    };
    // The eight coefficients (span 1, then span 2 in ξ = x − a) for a span-2
    // length b.
    let coefficients = |b: f64| -> [f64; 8] {
        let mut m = [[0.0; 9]; 8];
        let mut put = |r: usize, span1: Option<(f64, usize, f64)>, span2: Option<(f64, usize, f64)>| {
            let mut rhs = 0.0;
            for (offset, part) in [(0, span1), (4, span2)] {
                if let Some((x, d, sign)) = part {
                    let (f, particular) = row(x, d);
                    for (j, v) in f.iter().enumerate() {
                        m[r][offset + j] += sign * v;
                    }
                    rhs -= sign * particular;
                }
            }
            m[r][8] = rhs;
        };
        put(0, Some((0.0, 0, 1.0)), None);
        put(1, Some((0.0, 2, 1.0)), None);
        put(2, Some((a, 0, 1.0)), None);
        put(3, None, Some((0.0, 0, 1.0)));
        put(4, Some((a, 1, -1.0)), Some((0.0, 1, 1.0)));
        put(5, Some((a, 2, -1.0)), Some((0.0, 2, 1.0)));
        put(6, None, Some((b, 1, 1.0)));
        put(7, None, Some((b, 2, 1.0)));
        gauss(m)
    };
    let value = |w: &[f64], x: f64, d: usize| -> f64 {
        let (f, particular) = row(x, d);
        f.iter().zip(w).map(|(a, b)| a * b).sum::<f64>() + particular
    };
    let gap = |b: f64| value(&coefficients(b)[4..], b, 0) + c;
    // The first b at which span 2 reaches the wall.
    let (mut lo, mut hi) = (1e-2, 1e-2);
    while gap(hi) > 0.0 {
        lo = hi;
        hi += 0.01;
        assert!(hi < 200.0, "no tangency within 200 m");
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if gap(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let w = coefficients(0.5 * (lo + hi));
    // The solution holds while span 1 stays off the wall.
    assert!((1..100).all(|i| value(&w[..4], a * i as f64 / 100.0, 0).abs() < c), "the collar touches the wall between the bit and the stabiliser");
    let shear = |w: &[f64], x: f64| ei * value(w, x, 3) + p * value(w, x, 1);
    (shear(&w[..4], 0.0), shear(&w[4..], 0.0) - shear(&w[..4], a))
}

/// Solves the 8 × 8 system in `m` (its ninth column the right-hand side) by
/// Gaussian elimination with partial pivoting.
fn gauss(mut m: [[f64; 9]; 8]) -> [f64; 8] {
    for col in 0..8 {
        let pivot = (col..8).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs())).unwrap();
        m.swap(col, pivot);
        let (top, below) = m.split_at_mut(col + 1);
        let pivot_row = &top[col];
        for row in below {
            let f = row[col] / pivot_row[col];
            for (v, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *v -= f * p;
            }
        }
    }
    let mut x = [0.0; 8];
    for r in (0..8).rev() {
        let s: f64 = (r + 1..8).map(|j| m[r][j] * x[j]).sum();
        x[r] = (m[r][8] - s) / m[r][r];
    }
    x
}
