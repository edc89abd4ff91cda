//! Buckling onset loads and the extra wall force of buckled pipe.
//!
//! Derivations and sources in `docs/soft-string.md`: Dawson–Paslay
//! sinusoidal onset, Chen–Cheatham and Wu–Juvkam-Wold helical factors,
//! Lubinski and Wu vertical-hole loads, the curved-hole generalisation
//! (onset solved with the wall load of the unbuckled pipe, which includes the
//! compression's curvature term), and Mitchell's helical contact force.

use wellpath::Vec3;

/// Which published set of onset criteria to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BucklingCriteria {
    /// Dawson–Paslay sinusoidal, Chen–Cheatham helical (√2 × sinusoidal),
    /// Lubinski vertical sinusoidal 1.94 (EI w²)^⅓, helical 5.55 (EI w²)^⅓.
    #[default]
    ChenCheatham,
    /// Dawson–Paslay sinusoidal, Wu–Juvkam-Wold helical ((2√2 − 1) ×
    /// sinusoidal), Wu vertical 2.55 and 5.55 (EI w²)^⅓.
    WuJuvkamWold,
}

impl BucklingCriteria {
    /// Factor between helical and sinusoidal onset in an inclined hole.
    pub fn helical_factor(self) -> f64 {
        match self {
            Self::ChenCheatham => std::f64::consts::SQRT_2,
            Self::WuJuvkamWold => 2.0 * std::f64::consts::SQRT_2 - 1.0,
        }
    }
    /// Coefficients of (EI w²)^⅓ for vertical sinusoidal and helical onset.
    pub fn vertical_coefficients(self) -> (f64, f64) {
        match self {
            Self::ChenCheatham => (1.94, 5.55),
            Self::WuJuvkamWold => (2.55, 5.55),
        }
    }
}

/// The buckled state of the pipe at a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum BucklingState {
    /// Not buckled.
    None,
    /// Sinusoidal (lateral) buckling.
    Sinusoidal,
    /// Helical buckling.
    Helical,
}

/// Sinusoidal and helical onset compressions, N (positive numbers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BucklingLimits {
    /// Sinusoidal onset, N.
    pub sinusoidal: f64,
    /// Helical onset, N.
    pub helical: f64,
}

impl BucklingLimits {
    /// No buckling possible (no clearance).
    pub const NONE: BucklingLimits = BucklingLimits { sinusoidal: f64::INFINITY, helical: f64::INFINITY };

    /// The state under effective tension `f` (N, negative in compression).
    pub fn state(&self, f: f64) -> BucklingState {
        if -f > self.helical {
            BucklingState::Helical
        } else if -f > self.sinusoidal {
            BucklingState::Sinusoidal
        } else {
            BucklingState::None
        }
    }
}

/// Compression P solving `P = factor · 2 √(EI |g − P b| / r)`: the onset in a
/// hole whose unbuckled pipe carries the lateral load `g` (buoyed weight
/// across the hole, N/m) and `−P b` from compression around the curvature
/// vector `b` (1/m). For `b = 0` this is `factor` × Dawson–Paslay.
pub fn curved_onset(ei: f64, clearance: f64, g: Vec3, b: Vec3, factor: f64) -> f64 {
    let c = clearance / (4.0 * factor * factor * ei);
    let (gn, bn) = (g.norm(), b.norm());
    if bn == 0.0 {
        // Straight hole: factor × Dawson–Paslay in closed form.
        return (gn / c).sqrt();
    }
    // Start right of the root: c P² = |g| + P |b| bounds |g − P b| from above.
    let mut p = (bn + (bn * bn + 4.0 * c * gn).sqrt()) / (2.0 * c);
    if p <= 0.0 || !p.is_finite() {
        return 0.0;
    }
    // Planar build (compression pushes the pipe the way gravity does, b
    // antiparallel to g): |g − P b| = |g| + P |b| and the start is the root.
    if g.dot(b) <= 0.0 && g.cross(b).norm() <= 1e-12 * gn * bn {
        return p;
    }
    // h(P) = c P² − |g − P b| is convex with h(0) ≤ 0: Newton from the right
    // converges monotonically.
    for _ in 0..60 {
        let v = g - b * p;
        let vn = v.norm();
        let h = c * p * p - vn;
        let dh = 2.0 * c * p + if vn > 0.0 { v.dot(b) / vn } else { bn };
        if dh <= 0.0 {
            break;
        }
        let next = p - h / dh;
        if (next - p).abs() <= 1e-13 * p {
            return next;
        }
        p = next.max(0.0);
    }
    p
}

/// The onset compression (N) of `mode` (Sinusoidal or Helical) for a pipe of
/// bending stiffness `ei` (N·m²), radial clearance `clearance` (m) and buoyed
/// weight `w` (N/m) at a point of unit tangent `t` and curvature vector
/// `kappa` (1/m): the larger of the inclined/curved and the vertical forms,
/// so each reduces to its published formula in its limit. Infinite without
/// clearance or for `BucklingState::None`.
pub fn onset(criteria: BucklingCriteria, mode: BucklingState, ei: f64, clearance: f64, w: f64, t: Vec3, kappa: Vec3) -> f64 {
    if clearance <= 0.0 {
        return f64::INFINITY;
    }
    let w = w.max(0.0);
    let g = Vec3::DOWN.reject(t) * w;
    let (v_sin, v_hel) = criteria.vertical_coefficients();
    let (factor, vertical) = match mode {
        BucklingState::Sinusoidal => (1.0, v_sin),
        BucklingState::Helical => (criteria.helical_factor(), v_hel),
        BucklingState::None => return f64::INFINITY,
    };
    curved_onset(ei, clearance, g, kappa, factor).max(vertical * (ei * w * w).cbrt())
}

/// Mitchell's helical wall force is `r F² / (4 EI)`: this returns the
/// coefficient `r / (4 EI)`, 1/(N·m), so the extra force per length is `coef · F²`.
/// Sinusoidal buckling adds none (see `docs/soft-string.md`).
pub fn helical_wall_coefficient(ei: f64, clearance: f64) -> f64 {
    clearance.max(0.0) / (4.0 * ei)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn build_section_closed_form() {
        // Planar build, compression pushes to the low side: w_n = w sinθ + Pκ,
        // so P = (2EIκ/r)(1 + √(1 + r w sinθ/(EI κ²))).
        let (ei, r, w, inc, kappa) = (1.0e6, 0.04, 300.0, 1.0f64, 0.002);
        let t = Vec3::from_inc_azi(inc, 0.0);
        let up_normal = (-Vec3::DOWN).reject(t).normalized();
        let p = curved_onset(ei, r, Vec3::DOWN.reject(t) * w, up_normal * kappa, 1.0);
        let expect = 2.0 * ei * kappa / r * (1.0 + (1.0 + r * w * inc.sin() / (ei * kappa * kappa)).sqrt());
        assert!((p - expect).abs() < 1e-9 * expect, "{p} vs {expect}");
    }
}
