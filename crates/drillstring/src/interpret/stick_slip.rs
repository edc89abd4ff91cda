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

/// The first torsional natural frequency (Hz) of a uniform pipe of length
/// `length` m, shear modulus `g` Pa, density `rho` kg/m³, held at the top
/// (the top drive's speed control) with a BHA of rotary inertia
/// `bha_inertia` kg·m² at the bottom, per unit of the pipe's polar moment
/// J: the root β ∈ (0, π/2) of β tan β = ρ J L / I_BHA, f = β c / (2π L)
/// with c = √(G/ρ). Without a BHA it is c/(4L); with a heavy one,
/// √(GJ/(L I_BHA))/(2π).
pub fn first_torsional_frequency(length: f64, g: f64, rho: f64, polar_moment: f64, bha_inertia: f64) -> f64 {
    let c = (g / rho).sqrt();
    if bha_inertia <= 0.0 {
        return c / (4.0 * length);
    }
    let mu = rho * polar_moment * length / bha_inertia;
    // β tan β rises from 0 to ∞ over (0, π/2): bisect.
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid * mid.tan() < mu {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi) * c / (std::f64::consts::TAU * length)
}
