//! A surface log interpreted from end to end: rig state, the friction
//! calibrated on the trips it finds, the model's hookload for every sample,
//! downhole WOB and torque on bit while drilling beside the surface WOB,
//! the friction in effect at the bit, and stick-slip with its frequency
//! beside the string's first torsional natural frequency
//! (`docs/rig-data.md`).

use super::friction::{calibrate, Calibration, CalibrationOptions, Factors, PointKind, TripPoint};
use super::model_grid::{ratio_bin, ModelGrid, Need};
use super::rig_state::{bit_speed, classify, Channels, RigState, Thresholds};
use super::stick_slip::{dominant_frequency, surface_index, torsional_frequencies, TorsionalSection};
use super::Well;
use crate::error::ModelError;

/// A log's channels on one time base, SI (NaN where missing).
#[derive(Debug, Clone, Copy)]
pub struct Samples<'a> {
    /// Time, s (increasing).
    pub time: &'a [f64],
    /// Bit depth, m.
    pub bit_depth: &'a [f64],
    /// Hole depth, m.
    pub hole_depth: &'a [f64],
    /// Hookload, N.
    pub hookload: &'a [f64],
    /// Surface torque, N·m.
    pub torque: &'a [f64],
    /// Surface rotation, rev/s.
    pub rpm: &'a [f64],
    /// Flow in, m³/s (empty: none logged).
    pub flow: &'a [f64],
    /// Rate of penetration, m/s (empty: from the hole depth's rise).
    pub rop: &'a [f64],
    /// A downhole sub's true axial force, N, tension positive (empty: none).
    pub downhole_tension: &'a [f64],
    /// Bit rotation, rev/s (empty: none).
    pub bit_rpm: &'a [f64],
}

/// How the log is interpreted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Rig-state thresholds.
    pub thresholds: Thresholds,
    /// Friction calibration (its depth step is also the model grid's).
    pub calibration: CalibrationOptions,
    /// Calibrate at all (false: the case's friction).
    pub calibrate: bool,
    /// A trip or rotating segment shorter than this gives no calibration
    /// point, s; one longer is cut into pieces of at most 4× it.
    pub min_segment: f64,
    /// Trailing window of the surface stick-slip index, s.
    pub stick_slip_window: f64,
    /// Index above which a rotating stretch counts as stick-slip.
    pub stick_slip_threshold: f64,
    /// Shortest stick-slip stretch reported, s.
    pub stick_slip_min: f64,
    /// Height of the downhole sub above the bit, m (its reading corrected to WOB).
    pub sub_height: Option<f64>,
}

impl Settings {
    /// Defaults for a rig whose block weighs `block_weight` N: 10 m grid,
    /// 20 s segments, wellbore and 300 m incremental factors, a 10 s
    /// stick-slip window with threshold 0.3 and stretches of 30 s or more.
    pub fn for_block_weight(block_weight: f64) -> Self {
        Settings {
            thresholds: Thresholds::for_block_weight(block_weight),
            calibration: CalibrationOptions { interval: Some(300.0), hold_cased: false, depth_step: 10.0 },
            calibrate: true,
            min_segment: 20.0,
            stick_slip_window: 10.0,
            stick_slip_threshold: 0.3,
            stick_slip_min: 30.0,
            sub_height: None,
        }
    }
}

/// A stretch of stick-slip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StickSlipStretch {
    /// First and last sample time, s.
    pub start: f64,
    /// Last sample time, s.
    pub end: f64,
    /// Largest surface index in it.
    pub peak_index: f64,
    /// Dominant frequency of the surface RPM in it, Hz (None: too short or gappy).
    pub frequency: Option<f64>,
    /// The string's first torsional natural frequency at the stretch's bit depth, Hz.
    pub first_torsional: Option<f64>,
    /// Bit depth at its start, m.
    pub bit_depth: f64,
}

/// Per-sample results (NaN where they do not apply) and the calibration.
#[derive(Debug, Clone, Default)]
pub struct Interpretation {
    /// Rig state.
    pub state: Vec<RigState>,
    /// Model hookload for the state (drilling: at the downhole WOB), N.
    pub model_hookload: Vec<f64>,
    /// Model surface torque (drilling: with the torque on bit), N·m.
    pub model_torque: Vec<f64>,
    /// Surface WOB: the off-bottom reference hookload minus the hookload, N.
    pub surface_wob: Vec<f64>,
    /// Downhole WOB from the model, N.
    pub downhole_wob: Vec<f64>,
    /// Torque on bit from the model, N·m.
    pub bit_torque: Vec<f64>,
    /// The WOB inversion hit lock-up.
    pub locked: Vec<bool>,
    /// Axial friction factor in effect at the bit.
    pub friction_axial: Vec<f64>,
    /// Rotational friction factor in effect at the bit.
    pub friction_rotational: Vec<f64>,
    /// Surface stick-slip index (causal).
    pub stick_slip_index: Vec<f64>,
    /// Downhole stick-slip index from the bit RPM (where logged).
    pub downhole_index: Vec<f64>,
    /// WOB from the downhole sub's reading, corrected (where logged), N.
    pub sub_wob: Vec<f64>,
    /// The calibration.
    pub calibration: Calibration,
    /// Stick-slip stretches.
    pub stick_slip: Vec<StickSlipStretch>,
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Runs of one state: (state, first, last) sample.
fn runs(state: &[RigState]) -> Vec<(RigState, usize, usize)> {
    let mut out: Vec<(RigState, usize, usize)> = Vec::new();
    for (i, &s) in state.iter().enumerate() {
        match out.last_mut() {
            Some(r) if r.0 == s => r.2 = i,
            _ => out.push((s, i, i)),
        }
    }
    out
}

/// Calibration points from the trip and rotating segments: each segment
/// (cut into pieces of at most 4 × `min_segment` s) longer than
/// `min_segment` gives the medians of its middle half (seed 003: the start
/// and end of a stand carry acceleration).
fn trip_points(s: &Samples, state: &[RigState], speed: &[f64], min_segment: f64) -> Vec<TripPoint> {
    let mut points = Vec::new();
    for (st, first, last) in runs(state) {
        let kind = match st {
            RigState::TrippingOut => PointKind::Pickup,
            RigState::TrippingIn => PointKind::Slackoff,
            RigState::RotatingOffBottom => PointKind::RotatingOffBottom,
            _ => continue,
        };
        let duration = s.time[last] - s.time[first];
        if duration.is_nan() || duration < min_segment {
            continue;
        }
        let pieces = (duration / (4.0 * min_segment)).ceil().max(1.0) as usize;
        let per = (last - first + 1) / pieces;
        for p in 0..pieces {
            let (a, b) = (first + p * per, if p + 1 == pieces { last } else { first + (p + 1) * per - 1 });
            let (m0, m1) = (a + (b - a) / 4, b - (b - a) / 4);
            let pick = |x: &[f64]| median(&mut x[m0..=m1].iter().copied().filter(|v| v.is_finite()).collect::<Vec<_>>());
            let value = if kind == PointKind::RotatingOffBottom { pick(s.torque) } else { pick(s.hookload) };
            let depth = pick(s.bit_depth);
            if value.is_finite() && depth.is_finite() {
                points.push(TripPoint { depth, kind, speed: pick(speed).abs(), rpm: 60.0 * pick(s.rpm), value, time: s.time[(m0 + m1) / 2] });
            }
        }
    }
    points
}

/// The rate of penetration at each sample: the channel where logged, else
/// the hole depth's rise over the trailing 60 s.
fn rop(s: &Samples) -> Vec<f64> {
    if !s.rop.is_empty() {
        return s.rop.to_vec();
    }
    let mut lo = 0;
    (0..s.time.len())
        .map(|i| {
            while s.time[i] - s.time[lo] > 60.0 {
                lo += 1;
            }
            let dt = s.time[i] - s.time[lo];
            let dh = s.hole_depth[i] - s.hole_depth[lo];
            if dt > 0.0 && dh.is_finite() {
                (dh / dt).max(0.0)
            } else {
                0.0
            }
        })
        .collect()
}

/// What the model must give for a sample in `state`.
fn need(state: RigState, speed: f64, rpm: f64, rop: f64) -> Option<Need> {
    Some(match state {
        RigState::TrippingOut => Need::Pickup,
        RigState::TrippingIn => Need::Slackoff,
        RigState::RotatingOffBottom => Need::RotatingOffBottom,
        RigState::Reaming => Need::Reaming(ratio_bin(speed, 60.0 * rpm)),
        RigState::BackReaming => Need::BackReaming(ratio_bin(speed, 60.0 * rpm)),
        RigState::Circulating | RigState::Idle => Need::Static,
        RigState::RotaryDrilling => Need::RotaryDrilling(ratio_bin(rop.max(1e-6), 60.0 * rpm)),
        RigState::Sliding => Need::Sliding,
        RigState::InSlips | RigState::Unknown => return None,
    })
}

/// The string's torsional sections at bit depth `depth` (top to bottom).
fn torsional_sections(well: &Well, depth: f64) -> Vec<TorsionalSection> {
    let mut left = depth;
    let mut out = Vec::new();
    for c in well.string.components() {
        if left <= 0.0 {
            break;
        }
        let length = c.spec.length.min(left);
        left -= length;
        out.push(TorsionalSection { length, shear_modulus: c.spec.material.shear_modulus, density: c.spec.material.density, polar_moment: c.polar_inertia });
    }
    out.reverse();
    out
}

/// Interprets the log `s` of `well` (its model's block weight in the
/// hookloads), calibrating the friction on its trips unless `prior` gives
/// a calibration to use (a live log after its history) or the settings
/// say not to; `progress(stage, done, total)` as it goes.
pub fn interpret(
    well: &Well,
    s: &Samples,
    settings: &Settings,
    prior: Option<&Calibration>,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<Interpretation, ModelError> {
    let n = s.time.len();
    for (name, len) in
        [("bit depth", s.bit_depth.len()), ("hole depth", s.hole_depth.len()), ("hookload", s.hookload.len()), ("torque", s.torque.len()), ("rpm", s.rpm.len())]
    {
        if len != n {
            return Err(ModelError::Invalid { item: "log".into(), message: format!("{name} has {len} samples, time {n}") });
        }
    }
    progress("rig state", 0, 1);
    let state = classify(
        &Channels { time: s.time, bit_depth: s.bit_depth, hole_depth: s.hole_depth, hookload: s.hookload, rpm: s.rpm, flow: s.flow },
        &settings.thresholds,
    );
    let speed = bit_speed(s.time, s.bit_depth, settings.thresholds.velocity_window);
    let rop = rop(s);
    progress("friction", 0, 1);
    let calibration = match prior {
        Some(c) => c.clone(),
        None if settings.calibrate => calibrate(well, &trip_points(s, &state, &speed, settings.min_segment), &settings.calibration)?,
        None => Calibration::default(),
    };
    let mut grid = ModelGrid::new(well, calibration.profile.clone(), settings.calibration.depth_step)?
        .with_sub(settings.sub_height.filter(|_| !s.downhole_tension.is_empty()));
    let needs: Vec<Option<Need>> = (0..n).map(|i| need(state[i], speed[i], s.rpm[i], rop[i])).collect();
    grid.prepare((0..n).filter_map(|i| needs[i].map(|nd| (s.bit_depth[i], nd, s.hookload[i]))), &|d, t| progress("model", d, t))?;
    let mut out = Interpretation {
        model_hookload: vec![f64::NAN; n],
        model_torque: vec![f64::NAN; n],
        surface_wob: vec![f64::NAN; n],
        downhole_wob: vec![f64::NAN; n],
        bit_torque: vec![f64::NAN; n],
        locked: vec![false; n],
        friction_axial: vec![f64::NAN; n],
        friction_rotational: vec![f64::NAN; n],
        sub_wob: vec![f64::NAN; n],
        ..Default::default()
    };
    // The surface WOB's reference: the hookload of the last 30 s off bottom,
    // rotating or circulating (where drillers zero the WOB).
    let mut reference: Vec<f64> = Vec::new();
    let mut reference_times: std::collections::VecDeque<(f64, f64)> = Default::default();
    let hole_depth = well.hole.depth();
    for i in 0..n {
        let st = state[i];
        if matches!(st, RigState::RotatingOffBottom | RigState::Circulating) && s.hookload[i].is_finite() {
            reference_times.push_back((s.time[i], s.hookload[i]));
            while reference_times.front().is_some_and(|&(t, _)| s.time[i] - t > 30.0) {
                reference_times.pop_front();
            }
        }
        let Some(nd) = needs[i] else { continue };
        let d = s.bit_depth[i];
        if !d.is_finite() {
            continue;
        }
        if matches!(nd, Need::RotaryDrilling(_) | Need::Sliding) {
            if !reference_times.is_empty() {
                reference.clear();
                reference.extend(reference_times.iter().map(|r| r.1));
                out.surface_wob[i] = median(&mut reference) - s.hookload[i];
            }
            if s.hookload[i].is_finite() {
                if let Some(&f) = s.downhole_tension.get(i) {
                    out.sub_wob[i] = grid.sub_wob(d, f).unwrap_or(f64::NAN);
                }
                if let Some(e) = grid.downhole(d, nd, s.hookload[i], s.torque[i]) {
                    out.downhole_wob[i] = e.wob;
                    out.bit_torque[i] = e.bit_torque;
                    out.locked[i] = e.locked;
                    out.model_hookload[i] = s.hookload[i] + e.hookload_residual;
                    out.model_torque[i] = s.torque[i];
                }
            }
        } else if let Some((h, t)) = grid.operation(d, nd) {
            out.model_hookload[i] = h;
            out.model_torque[i] = t;
        }
        // The friction in effect at the bit (the hole's own where not fitted).
        let md = (d - 0.5).clamp(0.0, hole_depth);
        let section = &well.hole.sections()[well.hole.section_at(md)];
        let own = Factors { axial: section.mu_axial, rotational: section.mu_rotational };
        let f = calibration.profile.at(md, section.kind == crate::hole::HoleKind::Cased, own);
        out.friction_axial[i] = f.axial;
        out.friction_rotational[i] = f.rotational;
    }
    progress("stick-slip", 0, 1);
    let rotating = |st: RigState| matches!(st, RigState::RotaryDrilling | RigState::RotatingOffBottom | RigState::Reaming | RigState::BackReaming);
    // The index where the string has rotated for a whole window (a
    // start-up ramp or a stop is not stick-slip).
    let index = surface_index(s.time, s.rpm, settings.stick_slip_window);
    let mut since = f64::NAN;
    out.stick_slip_index = (0..n)
        .map(|i| {
            // (An unlogged RPM leaves the run as it was.)
            let turning = rotating(state[i]) && (s.rpm[i].is_nan() || s.rpm[i] > settings.thresholds.rotating.1);
            if !turning {
                since = f64::NAN;
                return f64::NAN;
            }
            if since.is_nan() {
                since = s.time[i];
            }
            if s.time[i] - since >= settings.stick_slip_window {
                index[i]
            } else {
                f64::NAN
            }
        })
        .collect();
    out.stick_slip = stretches(well, s, &out.stick_slip_index, settings);
    out.downhole_index = if s.bit_rpm.len() == n {
        super::stick_slip::downhole_index(s.time, s.bit_rpm, settings.stick_slip_window)
            .into_iter()
            .zip(&state)
            .map(|(v, &st)| if rotating(st) { v } else { f64::NAN })
            .collect()
    } else {
        Vec::new()
    };
    out.state = state;
    out.calibration = calibration;
    progress("done", 1, 1);
    Ok(out)
}

/// Stick-slip stretches: runs of samples whose index is above the
/// threshold, at least `stick_slip_min` s long, with the RPM's dominant
/// frequency and the string's first torsional frequency.
fn stretches(well: &Well, s: &Samples, index: &[f64], settings: &Settings) -> Vec<StickSlipStretch> {
    let mut out = Vec::new();
    let mut i = 0;
    let n = index.len();
    while i < n {
        if index[i].is_nan() || index[i] <= settings.stick_slip_threshold {
            i += 1;
            continue;
        }
        let first = i;
        while i < n && index[i] > settings.stick_slip_threshold {
            i += 1;
        }
        let last = i - 1;
        if s.time[last] - s.time[first] < settings.stick_slip_min {
            continue;
        }
        let dt = (s.time[last] - s.time[first]) / (last - first) as f64;
        let depth = s.bit_depth[first..=last].iter().copied().find(|d| d.is_finite()).unwrap_or(f64::NAN);
        let first_torsional = if depth.is_finite() { torsional_frequencies(&torsional_sections(well, depth), 0.0, 1).first().copied() } else { None };
        out.push(StickSlipStretch {
            start: s.time[first],
            end: s.time[last],
            peak_index: index[first..=last].iter().copied().fold(f64::NEG_INFINITY, f64::max),
            frequency: dominant_frequency(&filled(&s.rpm[first..=last]), dt),
            first_torsional,
            bit_depth: depth,
        });
    }
    out
}

/// `x` with each gap (NaN) given the last finite value before it (the
/// first finite value at the start).
fn filled(x: &[f64]) -> Vec<f64> {
    let mut last = x.iter().copied().find(|v| v.is_finite()).unwrap_or(0.0);
    x.iter()
        .map(|&v| {
            if v.is_finite() {
                last = v;
            }
            last
        })
        .collect()
}
