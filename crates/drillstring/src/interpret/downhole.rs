//! Downhole weight and torque on bit from surface measurements (seed 001
//! steps 1–3, seed 003) for one sample, by inverting the soft-string model
//! of the string at its bit depth to a stated tolerance: the exact
//! reference that the tabulated inversion of a long log
//! (`model_grid`) is tested against.

use crate::error::ModelError;
use crate::soft_string::{LoadCase, SoftStringModel};

/// A downhole estimate for one drilling sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DownholeEstimate {
    /// Weight on bit, N.
    pub wob: f64,
    /// Torque on bit, N·m.
    pub bit_torque: f64,
    /// Model hookload minus the measured one at that WOB, N.
    pub hookload_residual: f64,
    /// The requested load locks the string (no WOB reproduces the hookload).
    pub locked: bool,
}

/// Secant / bisection steps allowed.
const MAX_STEPS: usize = 100;

/// The WOB that makes the model's hookload equal `hookload` (within
/// `tolerance` of it, relative) while rotary drilling at `rpm` and `rop`
/// m/s, and the bit torque that makes its surface torque equal `torque`
/// (the string's torque is the bit's plus the wall's friction, which does
/// not depend on the bit torque: exact). A hookload at or above the
/// off-bottom one gives no WOB.
pub fn estimate(model: &SoftStringModel, rpm: f64, rop: f64, hookload: f64, torque: f64, tolerance: f64) -> Result<DownholeEstimate, ModelError> {
    let at = |wob: f64| model.summary(&LoadCase::rotary_drilling(wob, 0.0, rpm, rop));
    let off = at(0.0)?;
    let tol = tolerance * hookload.abs().max(1.0);
    if hookload >= off.hookload - tol {
        return Ok(DownholeEstimate { wob: 0.0, bit_torque: torque - off.surface_torque, hookload_residual: off.hookload - hookload, locked: false });
    }
    // Bracket: hookload falls as WOB rises (about one for one near vertical).
    let (mut lo, mut h_lo) = (0.0, off.hookload);
    let mut hi = (off.hookload - hookload).max(1e3);
    let mut s_hi = at(hi)?;
    let mut steps = 0;
    while s_hi.hookload > hookload && !s_hi.locked && steps < MAX_STEPS {
        (lo, h_lo) = (hi, s_hi.hookload);
        hi *= 2.0;
        s_hi = at(hi)?;
        steps += 1;
    }
    if s_hi.locked && s_hi.hookload > hookload {
        return Ok(DownholeEstimate { wob: s_hi.wob, bit_torque: torque - s_hi.surface_torque, hookload_residual: s_hi.hookload - hookload, locked: true });
    }
    // Regula falsi (Illinois) between lo (above the target) and hi (below).
    let (mut h_hi, mut side) = (s_hi.hookload, 0i8);
    let mut best = s_hi;
    for _ in 0..MAX_STEPS {
        let wob = hi - (h_hi - hookload) * (hi - lo) / (h_hi - h_lo);
        let s = at(wob)?;
        best = s;
        let r = s.hookload - hookload;
        if r.abs() <= tol || s.locked {
            break;
        }
        if r > 0.0 {
            (lo, h_lo) = (wob, s.hookload);
            if side == 1 {
                h_hi = hookload + 0.5 * (h_hi - hookload);
            }
            side = 1;
        } else {
            (hi, h_hi) = (wob, s.hookload);
            if side == -1 {
                h_lo = hookload + 0.5 * (h_lo - hookload);
            }
            side = -1;
        }
    }
    Ok(DownholeEstimate { wob: best.wob, bit_torque: torque - best.surface_torque, hookload_residual: best.hookload - hookload, locked: best.locked })
}

/// Weight on bit from a downhole sub's measured true axial force (seed
/// 003's correction, `docs/rig-data.md`): the sub sits `height` m above the
/// bit on `mesh` (the string at its bit depth) and reads `true_tension` N
/// (tension positive) in its body. Below the sub the effective force grows
/// from −WOB at the bit by the buoyed weight's along-hole component (no
/// friction over the short segment), and the true force is the effective
/// one minus p_o A_o plus p_i A_i of the sub's body (its OD and ID) at
/// its depth (hydrostatic pressures, no flow losses):
/// WOB = Σ w_b Δz − F_true − p_o A_o + p_i A_i. None when the sub is not on
/// the string.
pub fn sub_to_wob(mesh: &crate::mesh::Mesh, height: f64, true_tension: f64) -> Option<f64> {
    let bit = mesh.nodes.last()?.md;
    let at = bit - height;
    if !(height.is_finite() && height >= 0.0 && at >= mesh.nodes.first()?.md) {
        return None;
    }
    let (mut weight, mut body) = (0.0, None);
    for (i, e) in mesh.elements.iter().enumerate().rev() {
        let (top, bottom) = (&mesh.nodes[i], &mesh.nodes[i + 1]);
        if bottom.md <= at {
            break;
        }
        // The part of the element below the sub.
        let share = ((bottom.md - at.max(top.md)) / (bottom.md - top.md)).clamp(0.0, 1.0);
        weight += e.w_buoyed * share * (bottom.position.tvd - top.position.tvd);
        if top.md <= at {
            let tvd = top.position.tvd + (1.0 - share) * (bottom.position.tvd - top.position.tvd);
            let spec = &mesh.components[e.component].spec;
            body = Some((spec.od, spec.id, tvd));
        }
    }
    let (od, id, tvd) = body.unwrap_or_else(|| {
        let spec = &mesh.components[mesh.elements[mesh.elements.len() - 1].component].spec;
        (spec.od, spec.id, mesh.nodes[mesh.nodes.len() - 1].position.tvd)
    });
    let quarter_pi = std::f64::consts::FRAC_PI_4;
    Some(weight - true_tension - quarter_pi * (mesh.fluid.annulus_pressure(tvd) * od * od - mesh.fluid.inside_pressure(tvd) * id * id))
}
