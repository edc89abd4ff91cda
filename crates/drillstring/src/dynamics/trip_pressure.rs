//! Surge and swab along a moving string and the bottom-hole pressure
//! during a trip (seed 002's static model taken at every instant): each
//! segment of the string moves at its own speed (from the axial chain), the
//! mud it displaces flows up the annulus — all of it with the pipe's end
//! closed (a float, a plugged bit), or split between the annulus and the
//! bore with it open so that both paths from the bit to surface lose the
//! same pressure — and each segment's frictional loss is that of steady
//! flow at its speed (`surge::Annulus`: laminar exact, turbulent
//! Darcy–Weisbach with the clinging speed; Hagen–Poiseuille or Blasius
//! inside, on the speed relative to the pipe). BHP = ρ g TVD + Σ losses
//! (`docs/dynamics.md`, "Trip pressure"). Fluid inertia and compressibility
//! are left out, as in seed 002.

use super::surge::{Annulus, TRANSITION_RE};

/// One segment of the string in the hole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Length, m.
    pub length: f64,
    /// The annulus around it (pipe OD, hole ID, the mud).
    pub annulus: Annulus,
    /// The pipe's bore, m.
    pub bore: f64,
}

/// The pipe's lower end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PipeEnd {
    /// Closed: all the displaced mud goes up the annulus.
    Closed,
    /// Open: the displaced steel volume splits between annulus and bore.
    Open,
}

/// The surge (positive running in) or swab (negative pulling out) of a
/// trip at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TripPressure {
    /// Frictional pressure change at the bit, Pa.
    pub surge: f64,
    /// Share of the displaced mud that goes up the annulus (1 closed).
    pub annulus_share: f64,
}

impl Segment {
    fn area(d: f64) -> f64 {
        std::f64::consts::FRAC_PI_4 * d * d
    }

    /// Upward frictional gradient (Pa/m) of upward flow `flow` m³/s in the
    /// bore of pipe moving down at `speed` m/s: on the flow relative to the
    /// pipe, laminar 128 μ Q/(π d⁴), turbulent Blasius, the larger above
    /// Re 2,100.
    pub fn bore_gradient(&self, flow: f64, speed: f64) -> f64 {
        let (mu, rho, d) = (self.annulus.viscosity, self.annulus.density, self.bore);
        if d <= 0.0 {
            return 0.0;
        }
        let relative = flow + speed * Self::area(d);
        let laminar = 128.0 * mu * relative / (std::f64::consts::PI * d.powi(4));
        let v = relative / Self::area(d);
        let re = rho * v.abs() * d / mu;
        if re < TRANSITION_RE {
            return laminar;
        }
        let turbulent = 0.316 * re.powf(-0.25) * rho * v * v.abs() / (2.0 * d);
        if turbulent.abs() > laminar.abs() {
            turbulent
        } else {
            laminar
        }
    }
}

/// The surge at the bit of `segments` (bit last) moving down at `speeds`
/// m/s (one a segment; negative pulling out) with `end`.
pub fn trip_pressure(segments: &[Segment], speeds: &[f64], end: PipeEnd) -> TripPressure {
    let annulus_loss = |share: f64| -> f64 {
        segments
            .iter()
            .zip(speeds)
            .map(|(s, &v)| {
                let displaced = match end {
                    PipeEnd::Closed => v * Segment::area(s.annulus.inner),
                    PipeEnd::Open => v * (Segment::area(s.annulus.inner) - Segment::area(s.bore)),
                };
                s.annulus.gradient(share * displaced, -v) * s.length
            })
            .sum()
    };
    if end == PipeEnd::Closed {
        return TripPressure { surge: annulus_loss(1.0), annulus_share: 1.0 };
    }
    let bore_loss = |share: f64| -> f64 {
        segments
            .iter()
            .zip(speeds)
            .map(|(s, &v)| s.bore_gradient((1.0 - share) * v * (Segment::area(s.annulus.inner) - Segment::area(s.bore)), v) * s.length)
            .sum()
    };
    // Both paths lose the same pressure: annulus(f) − bore(f) is monotonic
    // in the annulus share f. The bore's flow relative to the pipe vanishes
    // at f = A_o/A_steel (the bore's mud carried with the pipe: the closed
    // pipe's share) and the annulus's flow at a share below 1 (the mud the
    // pipe drags), so the root lies within ±(1 + the largest A_o/A_steel).
    let mismatch = |f: f64| annulus_loss(f) - bore_loss(f);
    let closed_share = segments.iter().map(|s| Segment::area(s.annulus.inner) / (Segment::area(s.annulus.inner) - Segment::area(s.bore))).fold(1.0, f64::max);
    let (mut lo, mut hi) = (-1.0 - closed_share, 1.0 + closed_share);
    if speeds.iter().all(|v| *v == 0.0) {
        return TripPressure { surge: 0.0, annulus_share: 1.0 };
    }
    let rising = mismatch(hi) >= mismatch(lo);
    for _ in 0..SPLIT_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if (mismatch(mid) > 0.0) == rising {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let share = 0.5 * (lo + hi);
    TripPressure { surge: annulus_loss(share), annulus_share: share }
}

/// Bisections of the open pipe's split (to 3 × 2⁻⁶⁰ of the bracket).
const SPLIT_BISECTIONS: usize = 60;
