//! The hole's bottom under the bit (`docs/dynamics.md`, "The bottom and the
//! regenerative cut"): what the rock pushes back with and how it deepens.
//!
//! - **Rock spring on a flat bottom**: W = k_r (u − b)⁺, the bottom b
//!   deepening at the bit law's rate of penetration while the bit presses.
//! - **Regenerative cut** (Richard, Germay and Detournay 2007): a bit of N
//!   identical blades; the blade now at the angle φ meets the rock the blade
//!   ahead of it left at φ − 2π/N, so the depth of cut per revolution is
//!   d = N (u(t) − s(φ − 2π/N))⁺ with s the surface left behind the blades
//!   (u(t) − u(t − t_N) while the bit turns forward: the delay t_N of a
//!   1/N revolution). The cut's weight and torque are the law's for d
//!   (`BitLaw::cutting`); the depth-of-cut law's wear flats press with W_f
//!   while the bit cuts and moves down, the step in the axial speed
//!   regularised linearly over a speed v_f. A bit that leaves the rock or
//!   turns back cuts nothing new; the surface keeps what was cut.

use super::bit_rock::BitLaw;
use crate::error::ModelError;
use std::collections::VecDeque;
use std::f64::consts::TAU;

/// Surface points kept per blade sector (the record's angular resolution).
const POINTS_PER_SECTOR: f64 = 4096.0;

/// How the bit meets the rock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RockContact {
    /// A rock spring (N/m) on a flat bottom deepened at the law's rate of
    /// penetration.
    Spring(f64),
    /// The regenerative cut of `blades` blades; the wear flats' push
    /// regularised over `flat_speed` m/s of the bit's axial speed.
    Regenerative {
        /// Number of identical blades N.
        blades: u32,
        /// Axial speed over which the wear flats' push rises from 0 to W_f, m/s.
        flat_speed: f64,
    },
}

impl RockContact {
    /// Checks the contact against `law`: a positive stiffness, or at least
    /// one blade, a positive flat speed and a law that can cut.
    pub fn validate(&self, law: &BitLaw) -> Result<(), String> {
        match *self {
            RockContact::Spring(k) if !(k.is_finite() && k > 0.0) => Err(format!("the rock stiffness must be positive, got {k} N/m")),
            RockContact::Regenerative { blades, flat_speed } => {
                if blades == 0 || !(flat_speed.is_finite() && flat_speed > 0.0) {
                    return Err(format!("the regenerative cut needs at least one blade and a positive flat speed, got {blades} and {flat_speed} m/s"));
                }
                if !(law.cut_stiffness().is_finite() && law.cut_stiffness() > 0.0) {
                    return Err("the regenerative cut needs a law that cuts (the friction law's drillability must be positive)".into());
                }
                Ok(())
            }
            RockContact::Spring(_) => Ok(()),
        }
    }

    /// The steady depth of cut per revolution, m, of the bit turning at
    /// `speed` rad/s under `wob` N: the law's; with the wear flats
    /// regularised, the depth d at which the cut and the flats at the speed
    /// d Ω / 2π carry `wob` (bisection to 10⁻¹² of the law's depth).
    pub fn steady_cut(&self, law: &BitLaw, wob: f64, speed: f64) -> f64 {
        let law_cut = law.depth_of_cut(wob);
        let RockContact::Regenerative { flat_speed, .. } = *self else { return law_cut };
        let weight = |d: f64| law.cutting(d, flat_share(d * speed.max(0.0) / TAU, flat_speed), speed).0;
        // The flats carry at most their full share: the depth lies between
        // the law's (flats full) and the cut alone's.
        let (mut lo, mut hi) = (law_cut, law_cut.max(wob.max(0.0) / law.cut_stiffness()));
        if weight(lo) >= wob {
            return lo;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if weight(mid) < wob {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-12 * hi.max(f64::MIN_POSITIVE) {
                break;
            }
        }
        0.5 * (lo + hi)
    }

    /// The torque on the bit (N·m) in the steady state under `wob` N at
    /// `speed` rad/s: the law's, or the cut's with the flats' share at the
    /// steady rate of penetration.
    pub fn steady_torque(&self, law: &BitLaw, wob: f64, speed: f64) -> f64 {
        match *self {
            RockContact::Spring(_) => law.torque(wob, speed),
            RockContact::Regenerative { flat_speed, .. } => {
                let cut = self.steady_cut(law, wob, speed);
                law.cutting(cut, flat_share(cut * speed.max(0.0) / TAU, flat_speed), speed).1
            }
        }
    }

    /// The explicit step (s) the bit's node of `mass` kg on a chain spring
    /// `spring` N/m allows against the rock: 0.9 of 2/√((2k + k_r)/m) and
    /// of 2m/c for the flats' damping c.
    pub fn stable_step(&self, law: &BitLaw, spring: f64, mass: f64) -> f64 {
        let (k, c) = self.stiffness_and_damping(law);
        let stiff = 2.0 / ((2.0 * spring + k) / mass).sqrt();
        let damped = if c > 0.0 { 2.0 * mass / c } else { f64::INFINITY };
        0.9 * stiff.min(damped)
    }

    /// The largest stiffness (N/m) the bit meets, and the largest damping
    /// (N·s/m): the rock spring, or the cut's N dW/dd and the flats' W_f/v_f
    /// (bounds of the explicit step).
    fn stiffness_and_damping(&self, law: &BitLaw) -> (f64, f64) {
        match *self {
            RockContact::Spring(k) => (k, 0.0),
            RockContact::Regenerative { blades, flat_speed } => (blades as f64 * law.cut_stiffness(), law.flat_weight() / flat_speed),
        }
    }
}

/// The share of the wear flats' weight pressed at the axial speed `speed`
/// m/s: rising linearly from 0 at rest to 1 at `flat_speed`.
fn flat_share(speed: f64, flat_speed: f64) -> f64 {
    (speed / flat_speed).clamp(0.0, 1.0)
}

/// The rock's push linearised about the bit's state (see
/// [`Bottom::linearised`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Linearised {
    /// dW/du, N/m.
    pub stiffness: f64,
    /// dW/dv, N·s/m.
    pub damping: f64,
    /// Speed of the rock's face under the bit, m/s.
    pub rate: f64,
}

/// What the rock returns to the bit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BitReaction {
    /// Weight on bit, N.
    pub wob: f64,
    /// The most torque the bit holds at rest, N·m.
    pub torque_static: f64,
    /// The torque resisting the bit turning at its present speed, N·m.
    pub torque_kinetic: f64,
}

/// The bottom as a run goes: a flat bottom, or the surface the blades cut.
#[derive(Debug, Clone, PartialEq)]
pub enum Bottom {
    /// A flat bottom at `depth` m on a rock spring of `stiffness` N/m.
    Flat {
        /// Rock stiffness, N/m.
        stiffness: f64,
        /// Position of the bottom along the hole, m (the bit's coordinate).
        depth: f64,
    },
    /// The cut surface and the flats' regularising speed, m/s.
    Cut {
        /// The surface left behind the blades.
        surface: CutSurface,
        /// Axial speed over which the flats' push rises, m/s.
        flat_speed: f64,
    },
}

impl Bottom {
    /// The bottom of `contact` under a bit at `position` m and angle `angle`
    /// rad, cut steadily so far with `cut` m a revolution (0: a bit set
    /// down on a fresh bottom), pressed with `wob` N on the rock spring.
    pub fn start(contact: RockContact, position: f64, angle: f64, cut: f64, wob: f64) -> Bottom {
        match contact {
            RockContact::Spring(stiffness) => Bottom::Flat { stiffness, depth: position - wob / stiffness },
            RockContact::Regenerative { blades, flat_speed } => Bottom::Cut { surface: CutSurface::steady(blades, angle, position, cut), flat_speed },
        }
    }

    /// What the rock returns to the bit of `law` at `position` m moving at
    /// `speed` m/s, at the angle `angle` rad turning at `spin` rad/s.
    pub fn reaction(&self, law: &BitLaw, position: f64, speed: f64, angle: f64, spin: f64) -> BitReaction {
        match self {
            Bottom::Flat { stiffness, depth } => {
                let wob = (stiffness * (position - depth)).max(0.0);
                BitReaction { wob, torque_static: law.torque(wob, 0.0), torque_kinetic: law.torque(wob, spin) }
            }
            Bottom::Cut { surface, flat_speed } => {
                let cut = surface.cut(position, angle);
                let flats = if cut > 0.0 { flat_share(speed, *flat_speed) } else { 0.0 };
                let (wob, torque_static) = law.cutting(cut, flats, 0.0);
                BitReaction { wob, torque_static, torque_kinetic: law.cutting(cut, flats, spin).1 }
            }
        }
    }

    /// The rock's push linearised at the bit's state for the implicit
    /// schemes, W ≈ W₀ + k (u − u₀ − r (t − t₀)) + c (v − v₀): the stiffness
    /// k (N/m: the rock spring in contact, or the cut's N dW/dd while it
    /// cuts), the damping c (N·s/m: the flats' W_f/v_f while they rise) and
    /// the rate r (m/s) at which the rock the bit presses on moves away
    /// (the flat bottom deepening at the law's rate of penetration; the
    /// surface under the blade ahead passing at its slope × the spin).
    pub fn linearised(&self, law: &BitLaw, wob: f64, position: f64, speed: f64, angle: f64, spin: f64) -> Linearised {
        match self {
            Bottom::Flat { stiffness, depth } => {
                let touching = position > *depth;
                Linearised {
                    stiffness: if touching { *stiffness } else { 0.0 },
                    damping: 0.0,
                    rate: if touching { law.rate_of_penetration(wob, spin) } else { 0.0 },
                }
            }
            Bottom::Cut { surface, flat_speed } => {
                if surface.cut(position, angle) <= 0.0 {
                    return Linearised::default();
                }
                let flats = if speed > 0.0 && speed < *flat_speed { law.flat_weight() / flat_speed } else { 0.0 };
                Linearised { stiffness: surface.blades * law.cut_stiffness(), damping: flats, rate: surface.slope(angle - surface.sector) * spin.max(0.0) }
            }
        }
    }

    /// Advances the bottom over `dt` s under the bit (after the step) at
    /// `position` m, angle `angle` rad, turning at `spin` rad/s, having
    /// pressed with `wob` N.
    pub fn advance(&mut self, law: &BitLaw, wob: f64, position: f64, angle: f64, spin: f64, dt: f64) {
        match self {
            Bottom::Flat { depth, .. } => {
                if wob > 0.0 {
                    *depth += law.rate_of_penetration(wob, spin) * dt;
                }
            }
            Bottom::Cut { surface, .. } => surface.record(position, angle),
        }
    }

    /// The bottom's position under the bit, m: the flat bottom, or the
    /// surface the blades left at the bit's last angle.
    pub fn depth(&self) -> f64 {
        match self {
            Bottom::Flat { depth, .. } => *depth,
            Bottom::Cut { surface, .. } => surface.latest(),
        }
    }
}

/// The rock's surface left behind the blades, as a function of the bit's
/// angle: the deepest position of the bit at each angle it turned through,
/// kept over the last two blade sectors (2 × 2π/N).
#[derive(Debug, Clone, PartialEq)]
pub struct CutSurface {
    blades: f64,
    sector: f64,
    angle: VecDeque<f64>,
    depth: VecDeque<f64>,
}

impl CutSurface {
    /// The surface of a bit of `blades` blades (≥ 1) now at `angle` rad and
    /// `position` m that has cut `cut` m a revolution so far: a helix, the
    /// surface at φ the bit's position when it was there,
    /// position − cut (angle − φ)/2π.
    pub fn steady(blades: u32, angle: f64, position: f64, cut: f64) -> CutSurface {
        let blades = blades.max(1) as f64;
        let sector = TAU / blades;
        let points = 2 * POINTS_PER_SECTOR as usize;
        let back = |k: usize| 2.0 * sector * (points - k) as f64 / points as f64;
        CutSurface {
            blades,
            sector,
            angle: (0..=points).map(|k| angle - back(k)).collect(),
            depth: (0..=points).map(|k| position - cut * back(k) / TAU).collect(),
        }
    }

    /// The surface at the angle `at` rad, linear between recorded angles,
    /// the first or last recorded depth outside them.
    fn at(&self, at: f64) -> f64 {
        let k = self.angle.partition_point(|&a| a <= at);
        if k == 0 {
            return self.depth[0];
        }
        if k == self.angle.len() {
            return self.depth[k - 1];
        }
        let (a0, a1) = (self.angle[k - 1], self.angle[k]);
        let w = (at - a0) / (a1 - a0);
        self.depth[k - 1] + w * (self.depth[k] - self.depth[k - 1])
    }

    /// The surface's slope ds/dφ at the angle `at` rad, m/rad (of the
    /// recorded segment there; 0 outside the record).
    fn slope(&self, at: f64) -> f64 {
        let k = self.angle.partition_point(|&a| a <= at);
        if k == 0 || k == self.angle.len() {
            return 0.0;
        }
        (self.depth[k] - self.depth[k - 1]) / (self.angle[k] - self.angle[k - 1])
    }

    /// Depth of cut per revolution, m, of the bit at `position` m and
    /// `angle` rad: N (position − s(angle − 2π/N))⁺.
    pub fn cut(&self, position: f64, angle: f64) -> f64 {
        self.blades * (position - self.at(angle - self.sector)).max(0.0)
    }

    /// Records the bit at `position` m and `angle` rad: where it turned
    /// past its furthest angle, the surface there is the deeper of the bit
    /// and the rock the blade ahead left; a bit held still deepens its last
    /// point; a bit turned back records nothing.
    pub fn record(&mut self, position: f64, angle: f64) {
        let furthest = *self.angle.back().expect("a surface has points");
        let left = position.max(self.at(angle - self.sector));
        if angle >= furthest + self.sector / POINTS_PER_SECTOR {
            self.angle.push_back(angle);
            self.depth.push_back(left);
            while self.angle.len() > 2 && self.angle[1] < angle - 2.0 * self.sector {
                self.angle.pop_front();
                self.depth.pop_front();
            }
        } else if angle >= furthest {
            let last = self.depth.back_mut().expect("a surface has points");
            *last = last.max(left);
        }
    }

    /// The surface left at the furthest angle the bit turned to, m.
    pub fn latest(&self) -> f64 {
        *self.depth.back().expect("a surface has points")
    }
}

/// The error of a rock contact that does not suit the law, for `item`.
pub fn check_contact(contact: &RockContact, law: &BitLaw, item: &str) -> Result<(), ModelError> {
    contact.validate(law).map_err(|message| ModelError::Invalid { item: item.into(), message })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const LAW: BitLaw = BitLaw::DepthOfCut { radius: 0.108, energy: 50e6, zeta: 0.6, contact_weight: 20e3, contact_friction: 0.5 };

    #[test]
    fn a_steady_helix_is_cut_at_its_pitch() {
        // Four blades, 2 mm a revolution: each blade takes 0.5 mm; N × 0.5 = 2 mm.
        let mut s = CutSurface::steady(4, 10.0, 3.0, 2e-3);
        assert!((s.cut(3.0, 10.0) - 2e-3).abs() < 1e-15);
        // Turning on at the same pitch keeps the cut (the record's
        // interpolation is exact on a helix).
        let mut u = 3.0;
        for k in 1..20_000 {
            let phi = 10.0 + k as f64 * 1e-3;
            u = 3.0 + 2e-3 * (phi - 10.0) / TAU;
            assert!((s.cut(u, phi) - 2e-3).abs() < 1e-12);
            s.record(u, phi);
        }
        assert!((s.latest() - u).abs() < 1e-15);
    }

    #[test]
    fn a_bit_lifted_off_the_rock_cuts_nothing_and_leaves_the_rock_as_it_was() {
        let mut s = CutSurface::steady(2, 0.0, 1.0, 4e-3);
        // Lift the bit 10 mm and turn a full revolution: no cut, and the
        // surface stays where the blades left it.
        let (lifted, mut phi) = (1.0 - 0.01, 0.0);
        while phi < TAU {
            phi += 1e-3;
            assert_eq!(s.cut(lifted, phi), 0.0);
            s.record(lifted, phi);
        }
        // The rock keeps the helix's sawtooth: at x, 1 − 4 mm (π − x mod π)/2π
        // (each blade's 2 mm step at the sector's ends), to the record's
        // interpolation (10⁻³ rad steps × 4 mm / 2π ≈ 6·10⁻⁷ m).
        let helix = |x: f64| 1.0 - 4e-3 * (PI - x.rem_euclid(PI)) / TAU;
        for k in 1..100 {
            let x = phi - PI * k as f64 / 100.0;
            assert!((s.at(x) - helix(x)).abs() < 1e-6);
        }
        // A bit set 1 mm below the surface's top cuts from the helix.
        assert!((s.cut(1.001, phi - 0.5) - 2.0 * (1.001 - helix(phi - 0.5 - PI))).abs() < 2e-6);
    }

    #[test]
    fn a_bit_held_still_keeps_its_delay_and_a_bit_turned_back_records_nothing() {
        let mut s = CutSurface::steady(3, 5.0, 2.0, 3e-3);
        // Held at the angle, pushed 1 mm deeper: the cut grows by N × 1 mm.
        let before = s.cut(2.0, 5.0);
        assert!((s.cut(2.001, 5.0) - before - 3e-3).abs() < 1e-12);
        s.record(2.001, 5.0);
        assert!((s.latest() - 2.001).abs() < 1e-15);
        // Turned back: the record is unchanged.
        let copy = s.clone();
        s.record(2.5, 4.0);
        assert_eq!(s, copy);
    }

    #[test]
    fn the_steady_cut_with_regularised_flats_carries_the_weight() {
        // Fast enough that the flats carry their all: the law's depth.
        let contact = RockContact::Regenerative { blades: 4, flat_speed: 1e-4 };
        let omega = TAU * 2.0;
        let d = contact.steady_cut(&LAW, 100e3, omega);
        assert!((d - LAW.depth_of_cut(100e3)).abs() < 1e-15);
        // Slow enough that the flats carry only a share: the weight still
        // balanced, the cut deeper than the law's.
        let slow = RockContact::Regenerative { blades: 4, flat_speed: 1.0 };
        let d = slow.steady_cut(&LAW, 100e3, omega);
        let share = d * omega / TAU / 1.0;
        assert!(share < 1.0 && d > LAW.depth_of_cut(100e3));
        assert!((LAW.cutting(d, share, omega).0 - 100e3).abs() < 1e-6);
        assert!(RockContact::Regenerative { blades: 0, flat_speed: 1.0 }.validate(&LAW).is_err());
        assert!(RockContact::Spring(-1.0).validate(&LAW).is_err());
    }
}

#[cfg(test)]
mod delay_tests {
    use super::*;

    /// The amplitude growth over a run of a mass `mass` kg pushed down by a
    /// constant force on a bit of `blades` blades with the friction law
    /// (W = d / k_d, no flats) turning at `spin` rad/s, damped by `damping`
    /// N·s/m: the largest |u̇ − ROP| over the last tenth of the run
    /// over that of the first tenth, of the speed's departure from the ROP
    /// (a shift of the whole motion is neutral: the cut sees only u(t) − u(t − τ)).
    fn growth(mass: f64, damping: f64, blades: u32, drillability: f64, spin: f64, duration: f64) -> f64 {
        let law = BitLaw::Friction { effective_radius: 0.07, mu_static: 0.5, mu_kinetic: 0.5, decay: 0.0, drillability };
        let rop = 5e-3;
        let cut = rop * TAU / spin;
        // The steady state: the cut's weight and the damper's drag carry the push.
        let push = law.cutting(cut, 0.0, spin).0 + damping * rop;
        let mut surface = CutSurface::steady(blades, 0.0, 0.0, cut);
        let period = TAU / blades as f64 / spin;
        let dt = period / 4000.0;
        let steps = (duration / dt) as usize;
        let (mut u, mut v) = (0.0, rop * 1.001);
        let (mut early, mut late) = (0.0f64, 0.0f64);
        for k in 0..steps {
            let t = k as f64 * dt;
            let w = law.cutting(surface.cut(u, spin * t), 0.0, spin).0;
            v += dt * (push - w - damping * v) / mass;
            u += dt * v;
            surface.record(u, spin * (t + dt));
            let off = (v - rop).abs();
            if k < steps / 10 {
                early = early.max(off);
            } else if k >= steps - steps / 10 {
                late = late.max(off);
            }
        }
        late / early
    }

    #[test]
    fn regenerative_chatter_sets_in_at_the_closed_form_delay() {
        // M ü + c u̇ + K (u − u(t − τ)) = F: at s = iω on the stability
        // boundary, −Mω² + K(1 − cos ωτ) = 0 and cω + K sin ωτ = 0, so
        // ω² = (2KM − c²)/M², cos ωτ = 1 − Mω²/K, sin ωτ = −cω/K: the first
        // crossing τ₀ = x/ω with x in (π, 2π); shorter delays are stable
        // (τ → 0 adds the damping Kτ). K = N/k_d. 2 t, 2 blades, k_d 10⁻⁷ m/N,
        // c 0.3 √(2KM), 60 periods of the crossing: at 0.95 τ₀ the speed's
        // departure falls (< 0.1 of the first tenth's), at 1.05 τ₀ it grows
        // (> 10×) — the boundary within 5 %.
        let (mass, blades, kd) = (2000.0, 2u32, 1e-7);
        let k = blades as f64 / kd;
        let damping = 0.3 * (2.0 * k * mass).sqrt();
        let omega = ((2.0 * k * mass - damping * damping) / (mass * mass)).sqrt();
        let x = (-damping * omega / k).atan2(1.0 - mass * omega * omega / k).rem_euclid(TAU);
        let tau0 = x / omega;
        let spin = |tau: f64| TAU / blades as f64 / tau;
        let periods = 60.0 * TAU / omega;
        let stable = growth(mass, damping, blades, kd, spin(0.95 * tau0), periods);
        let unstable = growth(mass, damping, blades, kd, spin(1.05 * tau0), periods);
        eprintln!("τ₀ {tau0:.4} s (ω {omega:.1} rad/s): growth at 0.95 τ₀ {stable:.3e}, at 1.05 τ₀ {unstable:.3e}");
        assert!(stable < 0.1 && unstable > 10.0);
    }
}
