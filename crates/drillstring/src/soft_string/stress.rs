//! Pipe-body stresses at a node: axial, bending (hole curvature with the
//! Lubinski / Paslay–Cernocky magnification for tool-jointed pipe, plus
//! helical buckling), torsional shear and von Mises. See `docs/soft-string.md`.

/// Inputs describing the pipe at the node.
#[derive(Debug, Clone, Copy)]
pub struct Section {
    /// Body OD, m.
    pub od: f64,
    /// Steel area, m².
    pub area: f64,
    /// Second moment of area, m⁴.
    pub inertia: f64,
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Minimum yield, Pa.
    pub yield_strength: f64,
    /// Half the distance between tool joints for jointed pipe, m.
    pub half_span: Option<f64>,
}

/// Stresses at a node, Pa.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stresses {
    /// Axial stress from the true force, Pa (tension positive).
    pub axial: f64,
    /// Bending stress at the outer fibre, Pa.
    pub bending: f64,
    /// Bending-stress magnification factor applied (1 without joints).
    pub magnification: f64,
    /// Torsional shear stress at the outer fibre, Pa.
    pub shear: f64,
    /// Von Mises equivalent stress at the worst outer fibre, Pa.
    pub von_mises: f64,
    /// Von Mises as a percentage of yield.
    pub percent_yield: f64,
    /// Yield / von Mises.
    pub safety_factor: f64,
}

/// Largest K·L for the compression magnification KL / sin KL: beyond it the
/// pipe body between joints meets the wall and the factor is held there.
pub const MAX_COMPRESSION_KL: f64 = std::f64::consts::FRAC_PI_2;

/// Bending-stress magnification of pipe between tool joints in a hole of
/// constant curvature: Lubinski `KL / tanh KL` in tension, Paslay–Cernocky
/// `KL / sin KL` (mid-span) in compression, with `K = √(|F| / EI)`.
pub fn magnification(effective_tension: f64, ei: f64, half_span: f64) -> f64 {
    let kl = (effective_tension.abs() / ei).sqrt() * half_span;
    if kl < 1e-6 {
        return 1.0;
    }
    if effective_tension > 0.0 {
        kl / kl.tanh()
    } else {
        let kl = kl.min(MAX_COMPRESSION_KL);
        kl / kl.sin()
    }
}

/// Stresses from the true force `f_true` (N), effective tension `f_eff` (N),
/// torque (N·m), hole curvature (1/m) and, when helically buckled, the pipe's
/// radial clearance `helix_clearance` (m) and compression.
pub fn stresses(s: &Section, f_true: f64, f_eff: f64, torque: f64, curvature: f64, helix_clearance: Option<f64>) -> Stresses {
    let ei = s.youngs_modulus * s.inertia;
    let magnification = s.half_span.map_or(1.0, |l| magnification(f_eff, ei, l));
    let c = s.od / 2.0;
    let hole_bending = s.youngs_modulus * curvature * c * magnification;
    // Helix of pitch p² = 8π² EI / F has curvature 4π² r / p² = r F / (2 EI).
    let helix_bending = helix_clearance.map_or(0.0, |r| s.youngs_modulus * c * r * f_eff.abs() / (2.0 * ei));
    let axial = f_true / s.area;
    let bending = hole_bending + helix_bending;
    let polar = 2.0 * s.inertia;
    let shear = torque.abs() * c / polar;
    let von_mises = ((axial.abs() + bending).powi(2) + 3.0 * shear * shear).sqrt();
    Stresses {
        axial,
        bending,
        magnification,
        shear,
        von_mises,
        percent_yield: 100.0 * von_mises / s.yield_strength,
        safety_factor: if von_mises > 0.0 { s.yield_strength / von_mises } else { f64::INFINITY },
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

    #[test]
    fn von_mises_of_pure_torsion() {
        let s = Section { od: 0.127, area: 0.003, inertia: 4.0e-6, youngs_modulus: 2.0e11, yield_strength: 5.0e8, half_span: None };
        let r = stresses(&s, 0.0, 0.0, 10_000.0, 0.0, None);
        let tau = 10_000.0 * 0.0635 / 8.0e-6;
        assert!((r.von_mises - 3f64.sqrt() * tau).abs() < 1e-6 * tau);
    }
}
