//! Stick-slip from rotation speed (seed 003): the surface index (envelope
//! height over the running mean, causal: each sample sees only its past),
//! the downhole index ((max − min) / (2 · mean) of bit RPM over a centred
//! window), the frequency of the oscillation (spectral peak), and the
//! string's first torsional natural frequency to set it beside
//! (`docs/rig-data.md`).

use rustfft::{num_complex::Complex, FftPlanner};

/// Trailing (max, min, mean) of `x` over the samples within `window`
/// (same units as `time`) before and at each sample; NaNs skipped.
fn trailing(time: &[f64], x: &[f64], window: f64) -> Vec<(f64, f64, f64)> {
    let mut lo = 0;
    (0..x.len())
        .map(|i| {
            while time[i] - time[lo] > window {
                lo += 1;
            }
            let vals = x[lo..=i].iter().filter(|v| v.is_finite());
            let (mut mx, mut mn, mut sum, mut n) = (f64::NEG_INFINITY, f64::INFINITY, 0.0, 0usize);
            for &v in vals {
                mx = mx.max(v);
                mn = mn.min(v);
                sum += v;
                n += 1;
            }
            if n == 0 {
                (f64::NAN, f64::NAN, f64::NAN)
            } else {
                (mx, mn, sum / n as f64)
            }
        })
        .collect()
}

/// Surface stick-slip index at each sample: (max − min) / mean of the
/// surface RPM over the trailing `window` s — the envelope's height over
/// the running mean, from past samples only (usable live). NaN where the
/// mean is not positive.
pub fn surface_index(time: &[f64], rpm: &[f64], window: f64) -> Vec<f64> {
    trailing(time, rpm, window).into_iter().map(|(mx, mn, mean)| if mean > 0.0 { (mx - mn) / mean } else { f64::NAN }).collect()
}

/// Downhole stick-slip index at each sample: (max − min) / (2 · mean) of
/// the bit RPM over a window of `window` s centred on the sample (about 1
/// in full stick-slip, where the bit stops and spins to twice the mean).
pub fn downhole_index(time: &[f64], bit_rpm: &[f64], window: f64) -> Vec<f64> {
    super::centred_windows(time, window / 2.0)
        .into_iter()
        .map(|(lo, hi)| {
            let vals: Vec<f64> = bit_rpm[lo..=hi].iter().copied().filter(|v| v.is_finite()).collect();
            let mean = vals.iter().sum::<f64>() / vals.len().max(1) as f64;
            let (mx, mn) = vals.iter().fold((f64::NEG_INFINITY, f64::INFINITY), |a, &v| (a.0.max(v), a.1.min(v)));
            if mean > 0.0 {
                (mx - mn) / (2.0 * mean)
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// The dominant frequency (Hz) of `x` sampled every `dt` s: the peak of the
/// Hann-windowed spectrum of the detrended signal, refined by a parabola
/// through the peak bin and its neighbours. None for fewer than 8 samples,
/// a non-finite sample or a flat signal.
pub fn dominant_frequency(x: &[f64], dt: f64) -> Option<f64> {
    let n = x.len();
    if n < 8 || dt.is_nan() || dt <= 0.0 || x.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> =
        x.iter().enumerate().map(|(k, &v)| Complex::new((v - mean) * 0.5 * (1.0 - (std::f64::consts::TAU * k as f64 / (n - 1) as f64).cos()), 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let power: Vec<f64> = buf[..n / 2].iter().map(|c| c.norm_sqr()).collect();
    let (peak, &top) = power.iter().enumerate().skip(1).max_by(|a, b| a.1.total_cmp(b.1))?;
    if top <= 0.0 {
        return None;
    }
    let shift = if peak + 1 < power.len() {
        let (a, b, c) = (power[peak - 1].sqrt(), top.sqrt(), power[peak + 1].sqrt());
        let d = a - 2.0 * b + c;
        if d != 0.0 {
            0.5 * (a - c) / d
        } else {
            0.0
        }
    } else {
        0.0
    };
    Some((peak as f64 + shift) / (n as f64 * dt))
}

/// One section of a string for its torsional natural frequencies: uniform
/// over `length` m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorsionalSection {
    /// Length, m.
    pub length: f64,
    /// Shear modulus, Pa.
    pub shear_modulus: f64,
    /// Density, kg/m³.
    pub density: f64,
    /// Polar moment of area J, m⁴ (the body's; tool joints stiffen little).
    pub polar_moment: f64,
}

/// Angle at the top per unit angle at the bottom of a string vibrating at
/// `omega` rad/s with a BHA of rotary inertia `bha_inertia` kg·m² at the
/// bottom (free there when 0): the transfer matrix of each section, marched
/// up from the bit. Zero at the natural frequencies of the string held at
/// the top.
fn top_angle(sections: &[TorsionalSection], bha_inertia: f64, omega: f64) -> f64 {
    // State (θ, T) with T = GJ ∂θ/∂x, x down-hole; the BHA's inertia
    // gives T = I ω² θ at the bit.
    let (mut theta, mut torque) = (1.0, bha_inertia * omega * omega);
    for s in sections.iter().rev() {
        let c = (s.shear_modulus / s.density).sqrt();
        let k = omega / c;
        let gjk = s.shear_modulus * s.polar_moment * k;
        let (sin, cos) = (k * s.length).sin_cos();
        (theta, torque) = (theta * cos - torque / gjk * sin, gjk * theta * sin + torque * cos);
    }
    theta
}

/// The first `count` torsional natural frequencies (Hz) of a string of
/// `sections` (top to bottom) held at the top (the top drive's speed
/// control) with a BHA of rotary inertia `bha_inertia` kg·m² at the bit:
/// the roots of the transfer-matrix frequency equation, bracketed on a
/// geometric scan of ω (steps of 0.1 %) from far below the rigid-body
/// pendulum and refined by bisection to 10⁻¹² relative. Closed forms it
/// meets (`docs/rig-data.md`): a uniform pipe without BHA, (2n − 1) c/(4L);
/// with a BHA, β tan β = ρ J L / I; pipe over collars, tan(ωL_p/c)
/// tan(ωL_c/c) = Z_p/Z_c. Empty for no sections or non-positive values.
pub fn torsional_frequencies(sections: &[TorsionalSection], bha_inertia: f64, count: usize) -> Vec<f64> {
    let valid = |v: f64| v.is_finite() && v > 0.0;
    if sections.is_empty()
        || !(bha_inertia.is_finite() && bha_inertia >= 0.0)
        || !sections.iter().all(|s| valid(s.length) && valid(s.shear_modulus) && valid(s.density) && valid(s.polar_moment))
    {
        return Vec::new();
    }
    // The lowest root is above a millionth of the shortest travel time's
    // frequency bound: start there.
    let travel: f64 = sections.iter().map(|s| s.length / (s.shear_modulus / s.density).sqrt()).sum();
    let stiffness = 1.0 / sections.iter().map(|s| s.length / (s.shear_modulus * s.polar_moment)).sum::<f64>();
    let inertia = bha_inertia + sections.iter().map(|s| s.density * s.polar_moment * s.length).sum::<f64>();
    let mut omega = 1e-3 * (stiffness / inertia).sqrt().min(1.0 / travel);
    let mut f = top_angle(sections, bha_inertia, omega);
    let mut roots = Vec::with_capacity(count);
    while roots.len() < count && omega < 1e9 {
        let next = omega * 1.001;
        let g = top_angle(sections, bha_inertia, next);
        if f == 0.0 || f.signum() != g.signum() {
            let (mut lo, mut hi, mut f_lo) = (omega, next, f);
            while hi - lo > 1e-12 * hi {
                let mid = 0.5 * (lo + hi);
                let f_mid = top_angle(sections, bha_inertia, mid);
                if f_mid.signum() == f_lo.signum() && f_mid != 0.0 {
                    (lo, f_lo) = (mid, f_mid);
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi) / std::f64::consts::TAU);
        }
        (omega, f) = (next, g);
    }
    roots
}
