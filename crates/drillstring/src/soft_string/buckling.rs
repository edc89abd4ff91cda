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

/// Which radial clearance the onset criteria use for tool-jointed pipe.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BucklingClearance {
    /// Between the pipe body and the wall (default, conservative): the
    /// experiments of Duman, Miska & Kuru (SPE 72278) found tool joints do not
    /// change the sinusoidal onset measurably.
    #[default]
    PipeBody,
    /// Between the tool joints and the wall (raises the Dawson–Paslay load by
    /// √(r_body / r_joint)).
    ToolJoint,
}

impl BucklingClearance {
    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            Self::PipeBody => "pipe_body",
            Self::ToolJoint => "tool_joint",
        }
    }
}

/// An onset with, where the onset function has three roots (drop
/// sections), the compression window above it in which the pipe is stable
/// again (pressed against the high side), N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    /// Onset compression, N (infinite where the pipe cannot buckle).
    pub load: f64,
    /// (from, to): compressions above the onset at which the pipe is stable
    /// again; empty (∞, ∞) where there is none.
    pub stable: (f64, f64),
}

impl Onset {
    /// Never buckles.
    pub const NEVER: Onset = Onset { load: f64::INFINITY, stable: (f64::INFINITY, f64::INFINITY) };

    /// True when compression `p` (N) buckles the pipe in this mode.
    #[inline]
    pub fn buckled(&self, p: f64) -> bool {
        p > self.load && !(p > self.stable.0 && p < self.stable.1)
    }
}

/// Sinusoidal and helical onset compressions, N (positive numbers), their
/// stable windows in drop sections, and the compression at which the
/// unbuckled pipe lifts off the low side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BucklingLimits {
    /// Sinusoidal onset, N.
    pub sinusoidal: f64,
    /// Helical onset, N.
    pub helical: f64,
    /// Compressions above the sinusoidal onset at which the pipe, lifted off
    /// the low side of a drop and pressed against the high side, is stable
    /// again, N; (∞, ∞) where there are none.
    pub stable_window: (f64, f64),
    /// The same window for helical buckling, N.
    pub helical_stable_window: (f64, f64),
    /// Compression beyond which the unbuckled pipe rests on the upper half
    /// of the hole (a drop section pushes compressed pipe up), N; infinite
    /// where the curvature does not lift the pipe.
    pub lift_off: f64,
}

impl BucklingLimits {
    /// No buckling possible (no clearance).
    pub const NONE: BucklingLimits = BucklingLimits {
        sinusoidal: f64::INFINITY,
        helical: f64::INFINITY,
        stable_window: (f64::INFINITY, f64::INFINITY),
        helical_stable_window: (f64::INFINITY, f64::INFINITY),
        lift_off: f64::INFINITY,
    };

    /// The state under effective tension `f` (N, negative in compression).
    pub fn state(&self, f: f64) -> BucklingState {
        let (sin, hel) = (Onset { load: self.sinusoidal, stable: self.stable_window }, Onset { load: self.helical, stable: self.helical_stable_window });
        if hel.buckled(-f) {
            BucklingState::Helical
        } else if sin.buckled(-f) {
            BucklingState::Sinusoidal
        } else {
            BucklingState::None
        }
    }
}

/// Compression at which the lateral load `|g − P b|` of unbuckled pipe is
/// smallest, when compression reduces it (`g·b > 0`, a drop section), N.
pub fn lift_off(g: Vec3, b: Vec3) -> f64 {
    let gb = g.dot(b);
    let bb = b.dot(b);
    if gb > 0.0 && bb > 0.0 {
        gb / bb
    } else {
        f64::INFINITY
    }
}

/// Real roots of the depressed cubic `x³ + p x + q = 0` with `p ≤ 0`.
fn depressed_cubic_roots(p: f64, q: f64) -> Vec<f64> {
    let disc = q * q / 4.0 + p * p * p / 27.0;
    if disc > 0.0 || p == 0.0 {
        let s = disc.max(0.0).sqrt();
        return vec![(-q / 2.0 + s).cbrt() + (-q / 2.0 - s).cbrt()];
    }
    let m = 2.0 * (-p / 3.0).sqrt();
    let arg = (3.0 * q / (p * m)).clamp(-1.0, 1.0);
    let phi = arg.acos() / 3.0;
    (0..3).map(|k| m * (phi - std::f64::consts::TAU * k as f64 / 3.0).cos()).collect()
}

/// The smallest positive compression P solving `P = factor · 2 √(EI |g − P b| / r)`:
/// the onset in a hole whose unbuckled pipe carries the lateral load `g`
/// (buoyed weight across the hole, N/m) and `−P b` from compression around
/// the curvature vector `b` (1/m). For `b = 0` this is `factor` ×
/// Dawson–Paslay.
///
/// The roots are those of `h(P) = c P² − |g − P b|` (c = r / (4 factor² EI)),
/// which has the sign of the quartic `c² P⁴ − |g − P b|²`. That quartic's
/// derivative is a depressed cubic, solved in closed form; its roots cut
/// `(0, P_max]` into pieces on which h is monotone, and the first piece whose
/// right end has `h ≥ 0` brackets the smallest root. In a drop section h
/// can have three roots (the pipe lifts off the low side, rests on the high
/// side, then buckles again): the smallest is the onset.
pub fn curved_onset(ei: f64, clearance: f64, g: Vec3, b: Vec3, factor: f64) -> f64 {
    curved_roots(ei, clearance, g, b, factor).0
}

/// The positive roots of the onset function `h(P) = c P² − |g − P b|`: the
/// smallest (the onset, as [`curved_onset`]) and, where h falls below zero
/// again after it, the interval `(P₂, P₃)` between the second and third
/// roots. Only a drop section has one: compressed pipe, lifted off the low
/// side and pressed against the high side hard enough, is stable again there
/// (the criterion's lateral load |g − P b| grows faster than c P²), and
/// buckles once more beyond P₃.
pub fn curved_roots(ei: f64, clearance: f64, g: Vec3, b: Vec3, factor: f64) -> (f64, Option<(f64, f64)>) {
    let c = clearance / (4.0 * factor * factor * ei);
    let (gn, bn) = (g.norm(), b.norm());
    if bn == 0.0 {
        // Straight hole: factor × Dawson–Paslay in closed form.
        return ((gn / c).sqrt(), None);
    }
    // c P² = |g| + P |b| bounds |g − P b| from above, so h(p_max) ≥ 0, and h
    // has no root beyond it.
    let p_max = (bn + (bn * bn + 4.0 * c * gn).sqrt()) / (2.0 * c);
    if !(p_max.is_finite() && p_max > 0.0) {
        return (0.0, None);
    }
    // Planar bends (the curvature in the plane of the weight's lateral
    // component) have closed forms. In a build |g − P b| = |g| + P |b|, whose
    // root is p_max. In a drop |g| − P |b| until lift-off, whose root
    // (−|b| + √(|b|² + 4c|g|)) / (2c) always lies before lift-off (there
    // c P_L² > 0), so it is the smallest; beyond lift-off h = c P² − P|b| + |g|
    // is negative between its roots (|b| ∓ √(|b|² − 4c|g|)) / (2c) when they exist.
    if g.cross(b).norm() <= 1e-12 * gn * bn {
        if g.dot(b) <= 0.0 {
            return (p_max, None);
        }
        let first = 2.0 * gn / (bn + (bn * bn + 4.0 * c * gn).sqrt());
        let disc = bn * bn - 4.0 * c * gn;
        let window = (disc > 0.0).then(|| {
            let root = disc.sqrt();
            (2.0 * gn / (bn + root), (bn + root) / (2.0 * c))
        });
        return (first, window);
    }
    let h = |p: f64| c * p * p - (g - b * p).norm();
    let cc = 2.0 * c * c;
    let mut ends: Vec<f64> = depressed_cubic_roots(-b.dot(b) / cc, g.dot(b) / cc).into_iter().filter(|&x| x > 0.0 && x < p_max).collect();
    ends.sort_by(f64::total_cmp);
    ends.push(p_max);
    // h is monotone between consecutive ends: each sign change is one root.
    let mut roots = Vec::with_capacity(3);
    // h(0) = −|g| ≤ 0 and h < 0 just above P = 0 even when g = 0.
    let (mut lo, mut h_lo) = (0.0, -1.0);
    for hi in ends {
        let h_hi = h(hi);
        if (h_lo < 0.0) != (h_hi < 0.0) {
            roots.push(if h_lo < 0.0 { bracketed_root(h, lo, hi) } else { bracketed_root(|p| -h(p), lo, hi) });
        }
        (lo, h_lo) = (hi, h_hi);
    }
    match roots.as_slice() {
        [] => (p_max, None),
        [first] => (*first, None),
        [first, second, third, ..] => (*first, Some((*second, *third))),
        [first, _] => (*first, None),
    }
}

/// Root of `h` in `[lo, hi]` with `h(lo) ≤ 0 ≤ h(hi)` and h monotone there,
/// by the Illinois variant of false position to 10⁻¹³ relative.
fn bracketed_root(h: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let (mut h_lo, mut h_hi) = (h(lo), h(hi));
    if h_hi == 0.0 {
        return hi;
    }
    let mut side = 0i8;
    for _ in 0..200 {
        let x = if h_hi != h_lo { (lo * h_hi - hi * h_lo) / (h_hi - h_lo) } else { 0.5 * (lo + hi) };
        let x = if x > lo && x < hi { x } else { 0.5 * (lo + hi) };
        let hx = h(x);
        if hx == 0.0 || (hi - lo) <= 1e-13 * hi {
            return x;
        }
        if hx < 0.0 {
            lo = x;
            h_lo = hx;
            if side == -1 {
                h_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            h_hi = hx;
            if side == 1 {
                h_lo *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (lo + hi)
}

/// The onset compression (N) of `mode` (Sinusoidal or Helical) for a pipe of
/// bending stiffness `ei` (N·m²), radial clearance `clearance` (m) and buoyed
/// weight `w` (N/m) at a point of unit tangent `t` and curvature vector
/// `kappa` (1/m): the larger of the inclined/curved and the vertical forms,
/// so each reduces to its published formula in its limit. Infinite without
/// clearance or for `BucklingState::None`.
pub fn onset(criteria: BucklingCriteria, mode: BucklingState, ei: f64, clearance: f64, w: f64, t: Vec3, kappa: Vec3) -> f64 {
    OnsetSection::new(ei, clearance, w).onset(criteria, mode, t, kappa)
}

/// A pipe section's constants for repeated onset evaluations along it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnsetSection {
    ei: f64,
    clearance: f64,
    w: f64,
    /// (EI w²)^⅓, N.
    vertical_base: f64,
}

impl OnsetSection {
    /// A section of bending stiffness `ei` (N·m²), radial clearance
    /// `clearance` (m) and buoyed weight `w` (N/m).
    pub fn new(ei: f64, clearance: f64, w: f64) -> Self {
        let w = w.max(0.0);
        OnsetSection { ei, clearance, w, vertical_base: (ei * w * w).cbrt() }
    }

    /// The onset of `mode` at a point of tangent `t` and curvature vector
    /// `kappa`, as [`onset`].
    pub fn onset(&self, criteria: BucklingCriteria, mode: BucklingState, t: Vec3, kappa: Vec3) -> f64 {
        self.onset_window(criteria, mode, t, kappa).load
    }

    /// The onset of `mode` with its stable window (drop sections): the
    /// larger of the curved/inclined and the vertical onsets; the window is
    /// kept only where it lies above that onset.
    pub fn onset_window(&self, criteria: BucklingCriteria, mode: BucklingState, t: Vec3, kappa: Vec3) -> Onset {
        if self.clearance <= 0.0 {
            return Onset::NEVER;
        }
        let g = Vec3::DOWN.reject(t) * self.w;
        let (v_sin, v_hel) = criteria.vertical_coefficients();
        let (factor, vertical) = match mode {
            BucklingState::Sinusoidal => (1.0, v_sin),
            BucklingState::Helical => (criteria.helical_factor(), v_hel),
            BucklingState::None => return Onset::NEVER,
        };
        let (first, window) = curved_roots(self.ei, self.clearance, g, kappa, factor);
        let load = first.max(vertical * self.vertical_base);
        let stable = match window {
            Some((from, to)) if to > load => (from.max(load), to),
            _ => (f64::INFINITY, f64::INFINITY),
        };
        Onset { load, stable }
    }
}

/// Averaged wall force per length of helically buckled pipe under
/// compression `p` (N) in a hole of curvature `curvature` (1/m), N/m:
/// `r P² / (4 EI) + r P κ² / 2` (seed 003 eq. 43 averaged over a pitch of
/// The last component's [`OnsetSection`], kept while walking the mesh
/// (consecutive elements mostly share a component).
#[derive(Debug, Default)]
pub(super) struct SectionCache(Option<(usize, f64, OnsetSection)>);

impl SectionCache {
    /// The section of component `component` with clearance `clearance`.
    pub(super) fn get(&mut self, component: usize, ei: f64, clearance: f64, w: f64) -> OnsetSection {
        match self.0 {
            Some((c, r, s)) if c == component && r == clearance => s,
            _ => {
                let s = OnsetSection::new(ei, clearance, w);
                self.0 = Some((component, clearance, s));
                s
            }
        }
    }
}

/// Mitchell's helix; the weight and curvature terms weighted by cos θ
/// average to zero, see `docs/soft-string.md`).
pub fn helical_wall_force(ei: f64, clearance: f64, p: f64, curvature: f64) -> f64 {
    let r = clearance.max(0.0);
    r * p * p / (4.0 * ei) + 0.5 * r * p.abs() * curvature * curvature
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
