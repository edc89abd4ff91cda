//! Pipe-body stresses at a node: axial (true force), bending (hole
//! curvature with the Lubinski / Paslay–Cernocky magnification for
//! tool-jointed pipe whose body stays off the wall, plus helical buckling),
//! torsional shear, Lamé hoop and radial stresses from the inside and
//! outside pressures, and von Mises at the worst fibre. See
//! `docs/soft-string.md`.

/// Inputs describing the pipe at the node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Body OD, m.
    pub od: f64,
    /// Body ID, m.
    pub id: f64,
    /// Second moment of area, m⁴.
    pub inertia: f64,
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Minimum yield, Pa.
    pub yield_strength: f64,
    /// For tool-jointed pipe: half the distance between tool joints (m) and
    /// the joints' standoff of the body from the wall, (OD_joint − OD_body)/2 (m).
    pub joints: Option<(f64, f64)>,
}

impl Section {
    /// Steel area of the body, m².
    pub fn area(&self) -> f64 {
        std::f64::consts::PI / 4.0 * (self.od * self.od - self.id * self.id)
    }

    /// True axial force (N) of the section under `effective_tension` (N)
    /// with `inside_pressure` and `outside_pressure` (Pa) on its own
    /// pressure areas: T − π/4 (p_o OD² − p_i ID²).
    pub fn true_force(&self, effective_tension: f64, inside_pressure: f64, outside_pressure: f64) -> f64 {
        effective_tension - std::f64::consts::FRAC_PI_4 * (outside_pressure * self.od * self.od - inside_pressure * self.id * self.id)
    }
}

/// Loads at a node.
#[derive(Debug, Clone, Copy, Default)]
pub struct NodeLoads {
    /// True axial force, N (tension positive).
    pub true_tension: f64,
    /// Effective tension, N.
    pub effective_tension: f64,
    /// Torque, N·m.
    pub torque: f64,
    /// Hole curvature, 1/m.
    pub curvature: f64,
    /// Lateral load per length pressing the unbuckled pipe to the wall, N/m.
    pub lateral_load: f64,
    /// Radial clearance of the helix when helically buckled, m.
    pub helix_clearance: Option<f64>,
    /// Pressure inside the pipe, Pa.
    pub inside_pressure: f64,
    /// Pressure outside the pipe, Pa.
    pub outside_pressure: f64,
}

/// Stresses at a node, Pa.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stresses {
    /// Axial stress from the true force, Pa (tension positive).
    pub axial: f64,
    /// Bending stress at the outer fibre, Pa.
    pub bending: f64,
    /// Bending-stress magnification factor applied (1 without joints, or
    /// where the body touches the wall between joints).
    pub magnification: f64,
    /// True where the pipe body touches the wall between tool joints (its
    /// mid-span deflection reaches the joints' standoff, or the compression
    /// between joints reaches the Euler load of the span).
    pub body_contact: bool,
    /// Torsional shear stress at the outer fibre, Pa.
    pub shear: f64,
    /// Hoop stress at the outer fibre, Pa.
    pub hoop: f64,
    /// Radial stress at the outer fibre (minus the outside pressure), Pa.
    pub radial: f64,
    /// Von Mises equivalent stress at the worst fibre, Pa.
    pub von_mises: f64,
    /// Von Mises as a percentage of yield.
    pub percent_yield: f64,
    /// Yield / von Mises.
    pub safety_factor: f64,
}

/// Below this K·L the span formulas use their series (relative error (KL)⁴).
const SERIES_KL: f64 = 1e-3;

/// Response of pipe between tool joints (half span `half_span` m, bending
/// stiffness `ei` N·m²) to effective tension `f` (N) and lateral load
/// `lateral_load` (N/m; the hole curvature's share F κ included), as a
/// clamped beam-column of span 2L with `K = √(|F|/EI)`:
///
/// - the mid-span deflection towards the wall the joints rest on,
///   `δ = Φ · lateral_load / |F|` with `Φ = L²/2 − (L/K) tanh(KL/2)` in
///   tension and `(L/K) tan(KL/2) − L²/2` in compression; `q L⁴ / (24 EI)`
///   without axial load;
/// - the bending-stress magnification in a hole of constant curvature:
///   Lubinski `KL / tanh KL` in tension, Paslay–Cernocky `KL / sin KL`
///   (mid-span) in compression.
///
/// Both are infinite when the compression reaches the span's Euler load
/// (KL ≥ π). Returns (δ m, magnification).
pub fn span_response(f: f64, ei: f64, half_span: f64, lateral_load: f64) -> (f64, f64) {
    let l = half_span;
    let kl = (f.abs() / ei).sqrt() * l;
    if kl < SERIES_KL {
        let base = lateral_load * l.powi(4) / (24.0 * ei);
        let x2 = kl * kl;
        return if f > 0.0 { (base * (1.0 - x2 / 10.0), 1.0 + x2 / 3.0) } else { (base * (1.0 + x2 / 10.0), 1.0 + x2 / 6.0) };
    }
    if f < 0.0 && kl >= std::f64::consts::PI {
        return (f64::INFINITY, f64::INFINITY);
    }
    let l_over_k = l * l / kl;
    // tanh KL = 2t/(1 + t²) with t = tanh(KL/2); sin KL = 2u/(1 + u²) with u = tan(KL/2).
    let (phi, half) = if f > 0.0 {
        let t = (kl / 2.0).tanh();
        (l * l / 2.0 - l_over_k * t, t)
    } else {
        let u = (kl / 2.0).tan();
        (l_over_k * u - l * l / 2.0, u)
    };
    (phi * lateral_load / f.abs(), kl * (1.0 + half * half) / (2.0 * half))
}

/// Mid-span deflection of pipe between tool joints, m (see [`span_response`]).
pub fn span_deflection(f: f64, ei: f64, half_span: f64, lateral_load: f64) -> f64 {
    span_response(f, ei, half_span, lateral_load).0
}

/// Bending-stress magnification between tool joints (see [`span_response`]).
pub fn magnification(effective_tension: f64, ei: f64, half_span: f64) -> f64 {
    span_response(effective_tension, ei, half_span, 0.0).1
}

/// Square of the von Mises stress of axial `z`, hoop `h`, radial `r` normal
/// stresses and shear `t` (torsion), Pa².
fn von_mises_squared(z: f64, h: f64, r: f64, t: f64) -> f64 {
    0.5 * ((z - h).powi(2) + (h - r).powi(2) + (r - z).powi(2)) + 3.0 * t * t
}

/// Stresses of the section under the node's loads.
pub fn stresses(s: &Section, loads: &NodeLoads) -> Stresses {
    let ei = s.youngs_modulus * s.inertia;
    let f_eff = loads.effective_tension;
    let (magnification, body_contact) = match s.joints {
        Some((half_span, standoff)) => {
            let (delta, factor) = span_response(f_eff, ei, half_span, loads.lateral_load);
            if delta >= standoff {
                (1.0, true)
            } else {
                (factor, false)
            }
        }
        None => (1.0, false),
    };
    let c = s.od / 2.0;
    let hole_bending = s.youngs_modulus * loads.curvature * c * magnification;
    // Helix of pitch p² = 8π² EI / F has curvature 4π² r / p² = r F / (2 EI).
    let helix_bending = loads.helix_clearance.map_or(0.0, |r| s.youngs_modulus * c * r * f_eff.abs() / (2.0 * ei));
    let axial = loads.true_tension / s.area();
    let bending = hole_bending + helix_bending;
    let shear = loads.torque.abs() * c / (2.0 * s.inertia);
    // Lamé, σ_θ(ρ) = (p_i a² − p_o b²)/(b² − a²) + (p_i − p_o) a² b² / ((b² − a²) ρ²),
    // at the outside (ρ = b) and at the bore (ρ = a).
    let (a2, b2) = ((s.id / 2.0).powi(2), c * c);
    let (pi, po) = (loads.inside_pressure, loads.outside_pressure);
    let inv = 1.0 / (b2 - a2);
    let outer = ((2.0 * pi * a2 - po * (a2 + b2)) * inv, -po, 1.0);
    // A solid section has no inner fibre to check.
    let fibres: &[(f64, f64, f64)] = if a2 > 0.0 { &[outer, ((pi * (a2 + b2) - 2.0 * po * b2) * inv, -pi, s.id / s.od)] } else { &[outer] };
    // The worst of the four fibres (outside and bore, both sides of the bend).
    let mut worst = 0.0f64;
    for &(h, r, scale) in fibres {
        for side in [1.0, -1.0] {
            let v = von_mises_squared(axial + side * bending * scale, h, r, shear * scale);
            if v > worst {
                worst = v;
            }
        }
    }
    let von_mises = worst.sqrt();
    Stresses {
        axial,
        bending,
        magnification,
        body_contact,
        shear,
        hoop: outer.0,
        radial: outer.1,
        von_mises,
        percent_yield: 100.0 * von_mises / s.yield_strength,
        safety_factor: s.yield_strength / von_mises,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magnification_limits() {
        // KL → 0: no magnification; tension KL = 2: 2/tanh 2 = 2.0746.
        assert!((magnification(1e-9, 1e6, 4.7) - 1.0).abs() < 1e-9);
        let ei = 1.0e6;
        let f = 4.0 * ei / (4.7 * 4.7);
        assert!((magnification(f, ei, 4.7) - 2.0 / 2f64.tanh()).abs() < 1e-12);
        assert!((magnification(-f * 0.25, ei, 4.7) - 1.0 / 1f64.sin()).abs() < 1e-12);
    }

    const DP: Section = Section { od: 0.127, id: 0.1086, inertia: 5.94e-6, youngs_modulus: 2.07e11, yield_strength: 9.31e8, joints: None };

    #[test]
    fn von_mises_of_pure_torsion() {
        let r = stresses(&DP, &NodeLoads { torque: 10_000.0, ..NodeLoads::default() });
        let tau = 10_000.0 * 0.0635 / (2.0 * DP.inertia);
        assert!((r.von_mises - 3f64.sqrt() * tau).abs() < 1e-9 * tau);
    }

    #[test]
    fn lame_hoop_stress_of_thick_pipe() {
        // Internal pressure only: hoop at the bore p (a² + b²)/(b² − a²), at
        // the outside 2 p a²/(b² − a²); with an equal outside pressure hoop =
        // radial = −p everywhere (hydrostatic), so von Mises (no axial load
        // beyond −p) vanishes.
        let p = 50e6;
        let (a2, b2) = (0.0543f64.powi(2), 0.0635f64.powi(2));
        let r = stresses(&DP, &NodeLoads { inside_pressure: p, ..NodeLoads::default() });
        assert!((r.hoop - 2.0 * p * a2 / (b2 - a2)).abs() < 1e-9 * p && r.radial == 0.0);
        let bore_hoop = p * (a2 + b2) / (b2 - a2);
        // Worst fibre is the bore: σ_θ, σ_r = −p, σ_z = 0.
        let expect = von_mises_squared(0.0, bore_hoop, -p, 0.0).sqrt();
        assert!((r.von_mises - expect).abs() < 1e-9 * expect);
        let axial_force = -p * DP.area();
        let hydro = stresses(&DP, &NodeLoads { inside_pressure: p, outside_pressure: p, true_tension: axial_force, ..NodeLoads::default() });
        assert!((hydro.hoop + p).abs() < 1e-6 * p && hydro.von_mises < 1e-6 * p, "{hydro:?}");
    }

    #[test]
    fn span_deflection_limits() {
        // No axial load: clamped span 2L under q, δ = q (2L)⁴ / (384 EI).
        let (ei, l, q): (f64, f64, f64) = (1.2e6, 4.6, 250.0);
        let fixed = q * (2.0 * l).powi(4) / (384.0 * ei);
        assert!((span_deflection(0.0, ei, l, q) - fixed).abs() < 1e-12 * fixed);
        // Series and closed form meet: KL just either side of the switch.
        for f in [1.0, -1.0] {
            let k_switch = SERIES_KL * SERIES_KL * ei / (l * l);
            let (a, b) = (span_deflection(0.999 * f * k_switch, ei, l, q), span_deflection(1.001 * f * k_switch, ei, l, q));
            assert!((a - b).abs() < 1e-5 * fixed, "{a} {b}");
        }
        // High tension in a curved hole (lateral load T κ): tanh(KL/2) = 1, so
        // δ = κ (L²/2 − L/K), tending to the chord's sagitta κ L²/2.
        let (t, kappa) = (1e9, 0.003);
        let k = (t / ei).sqrt();
        let expect = kappa * (l * l / 2.0 - l / k);
        assert!((span_deflection(t, ei, l, t * kappa) - expect).abs() < 1e-9 * expect);
        // Compression at the span's Euler load: unbounded, so body contact.
        let euler = std::f64::consts::PI.powi(2) * ei / (l * l);
        assert!(span_deflection(-euler, ei, l, 1.0).is_infinite());
        assert!(magnification(-0.999 * euler, ei, l) > 100.0 && magnification(-euler, ei, l).is_infinite());
    }

    #[test]
    fn body_contact_drops_magnification() {
        // 5-in pipe, 6.625-in joints, 9.1 m joints, 300 kN tension: body stays
        // off the wall at 1°/30 m; in a 30°/30 m dogleg the mid-span
        // deflection exceeds the 20.6 mm standoff.
        let s = Section { joints: Some((4.55, (0.168 - 0.127) / 2.0)), ..DP };
        let at = |kappa: f64| {
            let f = 300e3;
            stresses(&s, &NodeLoads { true_tension: f, effective_tension: f, curvature: kappa, lateral_load: f * kappa, ..NodeLoads::default() })
        };
        let gentle = at(1f64.to_radians() / 30.0);
        assert!(!gentle.body_contact && gentle.magnification > 1.0);
        let sharp = at(30f64.to_radians() / 30.0);
        assert!(sharp.body_contact && sharp.magnification == 1.0);
    }
}
