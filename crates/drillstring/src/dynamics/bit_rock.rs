//! Bit–rock laws: what the rock returns to a bit pressed on it with the
//! weight W and turned at Ω, and how fast the hole's bottom advances
//! (`docs/dynamics.md`, "On bottom").
//!
//! - **WOB/torque law**: the torque on bit is a friction torque
//!   T = μ(Ω) r_e W with an effective radius r_e (2/3 of the bit's radius
//!   for a flat face under uniform pressure) and a factor that falls from
//!   μ_s at rest to μ_k as the bit speeds up (a Stribeck decay
//!   μ_k + (μ_s − μ_k) e^(−Ω/ω_s)); the bottom deepens by a depth of cut
//!   per revolution proportional to the weight, d = k_d W.
//! - **Depth-of-cut law** (Detournay and Defourny 1992, as used by Richard,
//!   Germay and Detournay 2007): the cutters take a depth d per revolution
//!   with W_c = ζ ε a d and T_c = ½ ε a² d (ε the rock's intrinsic specific
//!   energy, a the bit's radius, ζ the cutters' force ratio), and the wear
//!   flats carry up to W_f with T_f = ½ μ γ a W_f. With W above W_f,
//!   d = (W − W_f)/(ζ ε a) and T = ½ a (W − W_f)/ζ + ½ μ γ a W_f: the torque
//!   grows with the weight, not with the speed. On a flat bottom the cut is
//!   taken from the present weight; the regenerative cut of Richard et al.
//!   (the depth from the surface the blade ahead left) is `bottom`'s, with
//!   the weight and torque of a cut from [`BitLaw::cutting`].

/// A bit–rock law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BitLaw {
    /// Torque by friction, T = μ(Ω) r_e W; depth of cut k_d W per revolution.
    Friction {
        /// Effective radius r_e, m.
        effective_radius: f64,
        /// Friction factor at rest.
        mu_static: f64,
        /// Friction factor sliding fast.
        mu_kinetic: f64,
        /// Decay speed ω_s of the Stribeck law, rad/s (0: μ_k at once).
        decay: f64,
        /// Depth of cut per revolution per newton of weight, m/N.
        drillability: f64,
    },
    /// Cutting and wear-flat contact (Detournay and Defourny).
    DepthOfCut {
        /// Bit radius a, m.
        radius: f64,
        /// Intrinsic specific energy ε, Pa.
        energy: f64,
        /// Cutter force ratio ζ.
        zeta: f64,
        /// Weight the wear flats carry, W_f, N.
        contact_weight: f64,
        /// The wear flats' friction μ γ.
        contact_friction: f64,
    },
}

impl BitLaw {
    /// The torque (N·m) that resists the bit turning at `speed` rad/s under
    /// the weight `wob` N (none without weight); at rest, the most it holds.
    pub fn torque(&self, wob: f64, speed: f64) -> f64 {
        let w = wob.max(0.0);
        match *self {
            BitLaw::Friction { effective_radius, mu_static, mu_kinetic, decay, .. } => {
                let v = speed.abs();
                let mu = if decay > 0.0 {
                    mu_kinetic + (mu_static - mu_kinetic) * (-v / decay).exp()
                } else if v == 0.0 {
                    mu_static
                } else {
                    mu_kinetic
                };
                mu * effective_radius * w
            }
            BitLaw::DepthOfCut { radius, zeta, contact_weight, contact_friction, .. } => {
                let cutting = (w - contact_weight).max(0.0);
                0.5 * radius * (cutting / zeta + contact_friction * w.min(contact_weight))
            }
        }
    }

    /// Depth of cut per revolution under the weight `wob`, m.
    pub fn depth_of_cut(&self, wob: f64) -> f64 {
        let w = wob.max(0.0);
        match *self {
            BitLaw::Friction { drillability, .. } => drillability * w,
            BitLaw::DepthOfCut { radius, energy, zeta, contact_weight, .. } => (w - contact_weight).max(0.0) / (zeta * energy * radius),
        }
    }

    /// Rate of penetration, m/s, of a bit turning at `speed` rad/s (forward
    /// only: a bit turning back cuts nothing) under `wob`.
    pub fn rate_of_penetration(&self, wob: f64, speed: f64) -> f64 {
        self.depth_of_cut(wob) * speed.max(0.0) / std::f64::consts::TAU
    }

    /// The weight (N) and torque (N·m) of a cut of `cut` m a revolution
    /// with the wear flats pressed to the share `flats` (0–1) of W_f, the
    /// bit turning at `speed` rad/s (the regenerative cut): the depth-of-cut
    /// law's W = ζ ε a d + W_f s, T = ½ ε a² d + ½ μγ a W_f s; the friction
    /// law's W = d / k_d, T = μ(Ω) r_e W.
    pub fn cutting(&self, cut: f64, flats: f64, speed: f64) -> (f64, f64) {
        let d = cut.max(0.0);
        match *self {
            BitLaw::Friction { drillability, .. } => {
                let wob = if drillability > 0.0 { d / drillability } else { 0.0 };
                (wob, self.torque(wob, speed))
            }
            BitLaw::DepthOfCut { radius, energy, zeta, contact_weight, contact_friction } => {
                let flat = contact_weight * flats.clamp(0.0, 1.0);
                (zeta * energy * radius * d + flat, 0.5 * energy * radius * radius * d + 0.5 * contact_friction * radius * flat)
            }
        }
    }

    /// The cut's weight per metre of depth a revolution, dW/dd, N/m
    /// (ζ ε a, or 1/k_d; infinite for a friction law that cuts nothing).
    pub fn cut_stiffness(&self) -> f64 {
        match *self {
            BitLaw::Friction { drillability, .. } => 1.0 / drillability,
            BitLaw::DepthOfCut { radius, energy, zeta, .. } => zeta * energy * radius,
        }
    }

    /// The weight the wear flats carry, N (none for the friction law).
    pub fn flat_weight(&self) -> f64 {
        match *self {
            BitLaw::Friction { .. } => 0.0,
            BitLaw::DepthOfCut { contact_weight, .. } => contact_weight,
        }
    }

    /// Checks the law's parameters: positive radius, energy and ratio,
    /// factors and weights non-negative, μ_s ≥ μ_k.
    pub fn validate(&self) -> Result<(), String> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        match *self {
            BitLaw::Friction { effective_radius, mu_static, mu_kinetic, decay, drillability } => {
                if !(ok(effective_radius) && effective_radius > 0.0 && ok(mu_kinetic) && ok(decay) && ok(drillability) && ok(mu_static)) {
                    return Err("the friction bit law needs a positive radius and non-negative factors, decay and drillability".into());
                }
                if mu_static < mu_kinetic {
                    return Err(format!("bit friction: static {mu_static} below kinetic {mu_kinetic}"));
                }
            }
            BitLaw::DepthOfCut { radius, energy, zeta, contact_weight, contact_friction } => {
                if !(ok(radius) && radius > 0.0 && ok(energy) && energy > 0.0 && ok(zeta) && zeta > 0.0 && ok(contact_weight) && ok(contact_friction)) {
                    return Err("the depth-of-cut law needs a positive radius, energy and ζ, and a non-negative wear-flat weight and friction".into());
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_of_cut_law_splits_cutting_and_contact() {
        // ε = 50 MPa, a = 0.108 m, ζ = 0.6, W_f = 20 kN, μγ = 0.5, W = 100 kN:
        // d = 80e3/(0.6 × 50e6 × 0.108) = 24.7 mm/rev, T = ½ a (80e3/0.6 + 0.5 × 20e3).
        let law = BitLaw::DepthOfCut { radius: 0.108, energy: 50e6, zeta: 0.6, contact_weight: 20e3, contact_friction: 0.5 };
        let d = 80e3 / (0.6 * 50e6 * 0.108);
        assert!((law.depth_of_cut(100e3) - d).abs() < 1e-15);
        assert!((law.torque(100e3, 1.0) - 0.5 * 0.108 * (80e3 / 0.6 + 0.5 * 20e3)).abs() < 1e-9);
        // 120 rpm: ROP = d × 2 rev/s.
        assert!((law.rate_of_penetration(100e3, 4.0 * std::f64::consts::PI) - 2.0 * d).abs() < 1e-15);
        // Below W_f nothing is cut and the torque is the flats' friction.
        assert_eq!(law.depth_of_cut(10e3), 0.0);
        assert!((law.torque(10e3, 1.0) - 0.5 * 0.108 * 0.5 * 10e3).abs() < 1e-9);
    }

    #[test]
    fn friction_law_decays_from_static_to_kinetic() {
        let law = BitLaw::Friction { effective_radius: 0.072, mu_static: 0.8, mu_kinetic: 0.5, decay: 1.0, drillability: 1e-7 };
        assert!((law.torque(1e5, 0.0) - 0.8 * 0.072 * 1e5).abs() < 1e-9);
        assert!((law.torque(1e5, 1.0) - (0.5 + 0.3 * (-1.0f64).exp()) * 0.072 * 1e5).abs() < 1e-9);
        assert!(law.torque(-5.0, 3.0) == 0.0 && law.rate_of_penetration(1e5, -1.0) == 0.0);
        assert!(BitLaw::Friction { effective_radius: 0.072, mu_static: 0.4, mu_kinetic: 0.5, decay: 1.0, drillability: 0.0 }.validate().is_err());
    }
}
