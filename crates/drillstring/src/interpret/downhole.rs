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
