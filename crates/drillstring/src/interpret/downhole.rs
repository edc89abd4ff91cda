//! Downhole weight and torque on bit from surface measurements (seed 001
//! steps 1–3, seed 003), and the friction factor that fits measured trips.
//! Both invert the soft-string model of the string at the sample's bit
//! depth: build one `SoftStringModel` per depth and share it across the
//! samples there.

use crate::error::ModelError;
use crate::soft_string::{FrictionOverride, LoadCase, SoftStringModel};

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

/// A measured point for friction calibration: the model of the string at
/// its bit depth, the operation, the measured hookload (N) or, when
/// `torque` is true, surface torque (N·m).
pub struct Measured<'m, 'a> {
    /// The model at the point's bit depth.
    pub model: &'m SoftStringModel<'a>,
    /// The operation (pickup, slackoff, rotating off bottom…).
    pub load: LoadCase,
    /// The measured value.
    pub value: f64,
    /// Fit the torque (rotational friction) instead of the hookload.
    pub torque: bool,
}

/// Which friction factor a fit finds, and the other one's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionTarget {
    /// The open-hole factor, the cased one held at this value.
    Open {
        /// The cased-hole factor.
        cased: f64,
    },
    /// The cased-hole factor, the open one held at this value.
    Cased {
        /// The open-hole factor.
        open: f64,
    },
}

impl FrictionTarget {
    fn pair(self, mu: f64) -> FrictionOverride {
        match self {
            FrictionTarget::Open { cased } => FrictionOverride { cased, open: mu },
            FrictionTarget::Cased { open } => FrictionOverride { cased: mu, open },
        }
    }
}

/// A friction fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionFit {
    /// The fitted factor.
    pub factor: f64,
    /// Root-mean-square of model − measured at the fit, in the measured unit.
    pub rms: f64,
    /// How much the RMS rises when the factor moves by ±0.05 (the data's
    /// grip on it), in the measured unit.
    pub sensitivity: f64,
    /// Said when the fit is poor or the data cannot pin the factor.
    pub warnings: Vec<String>,
}

/// The friction factor `target` names (the other held) that minimises the
/// squared misfit over `points`, by golden-section search on [0, 0.8] to
/// 10⁻⁶. Warns when the data hardly constrain it (the misfit rises by less
/// than the RMS itself for ±0.05) or the fit is poor (RMS above 5 % of the
/// mean measured value).
pub fn calibrate(points: &[Measured], target: FrictionTarget) -> Result<FrictionFit, ModelError> {
    let rms_at = |points: &[Measured], mu: f64| -> Result<f64, ModelError> {
        let mut sum = 0.0;
        for p in points {
            let s = p.model.summaries(&[(p.load.clone(), Some(target.pair(mu)))])?.remove(0);
            let model = if p.torque { s.surface_torque } else { s.hookload };
            sum += (model - p.value).powi(2);
        }
        Ok((sum / points.len().max(1) as f64).sqrt())
    };
    let (mut a, mut b) = (0.0f64, 0.8f64);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (rms_at(points, c)?, rms_at(points, d)?);
    while b - a > 1e-6 {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = rms_at(points, c)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = rms_at(points, d)?;
        }
    }
    let open = 0.5 * (a + b);
    let rms = rms_at(points, open)?;
    let sensitivity = (rms_at(points, (open - 0.05).max(0.0))? + rms_at(points, open + 0.05)?) / 2.0 - rms;
    let mean = points.iter().map(|p| p.value.abs()).sum::<f64>() / points.len().max(1) as f64;
    let mut warnings = Vec::new();
    if sensitivity < rms {
        warnings.push(format!("the data hardly pin the friction factor: ±0.05 raises the misfit by {sensitivity:.3e}, less than the misfit {rms:.3e} itself"));
    }
    if rms > 0.05 * mean {
        warnings.push(format!("poor fit: RMS misfit {rms:.3e} is {:.1} % of the mean measured value", 100.0 * rms / mean));
    }
    if !(1e-4..=0.8 - 1e-4).contains(&open) {
        warnings.push(format!("the fit sits at the end of the search range (μ = {open:.4})"));
    }
    Ok(FrictionFit { factor: open, rms, sensitivity, warnings })
}
