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
/// lateral load q (N/m, to the low side), no axial load: the two-span beam
/// (bit to stabiliser pinned at both ends; stabiliser to the tangency point,
/// where u = −c, u′ = u″ = 0), EI u⁗ = −q in each span, with slope and moment
/// continuous at the stabiliser. Span 1: u = −q x⁴/(24EI) + A₁ x³ + C₁ x with
/// C₁ = q a³/(24EI) − A₁ a²; span 2 (ξ = x − a): u = −q ξ⁴/(24EI) + A₂ ξ³ +
/// B₂ ξ² + C₂ ξ with C₂, 2B₂ the slope and curvature of span 1 at a, A₂ from
/// u″(b) = 0, A₁ from u′(b) = 0 (linear), and b from u(b) = −c (bisection).
/// The shear V = EI u‴ gives R_bit = 6 EI A₁ and R_stab = V(a⁺) − V(a⁻).
pub fn stabilised_collar(ei: f64, q: f64, c: f64, a: f64) -> (f64, f64) {
    // For a span-2 length b: A₁ from u₂′(b) = 0, then u₂(b) + c.
    let solve = |b: f64| -> (f64, f64, f64) {
        // u₂′(b) = −q b³/(6EI) + 3A₂b² + 2B₂b + C₂ with every term linear in A₁:
        // evaluate at A₁ = 0 and 1 and solve.
        let terms = |a1: f64| {
            let c1 = q * a.powi(3) / (24.0 * ei) - a1 * a * a;
            let c2 = -q * a.powi(3) / (6.0 * ei) + 3.0 * a1 * a * a + c1;
            let b2 = 0.5 * (-q * a * a / (2.0 * ei) + 6.0 * a1 * a);
            let a2 = (q * b * b / (2.0 * ei) - 2.0 * b2) / (6.0 * b);
            let slope = -q * b.powi(3) / (6.0 * ei) + 3.0 * a2 * b * b + 2.0 * b2 * b + c2;
            let u = -q * b.powi(4) / (24.0 * ei) + a2 * b.powi(3) + b2 * b * b + c2 * b;
            (slope, u, a2)
        };
        let (s0, _, _) = terms(0.0);
        let (s1, _, _) = terms(1.0);
        let a1 = -s0 / (s1 - s0);
        let (_, u, a2) = terms(a1);
        (a1, a2, u + c)
    };
    let (mut lo, mut hi) = (1e-3, 200.0);
    assert!(solve(lo).2 > 0.0 && solve(hi).2 < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if solve(mid).2 > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let (a1, a2, _) = solve(0.5 * (lo + hi));
    (6.0 * ei * a1, 6.0 * ei * a2 + q * a - 6.0 * ei * a1)
}
