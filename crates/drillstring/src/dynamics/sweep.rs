//! RPM × WOB sweeps of on-bottom drilling runs, in parallel: a stability
//! map (stick-slip index, WOB fluctuation, friction torque at every pair),
//! each pair classed safe, warning or danger, and the recommended RPM
//! windows at each WOB (seed 004's reasonable speed ranges).

use super::drilling::{Controls, Drilling, RunStats};
use crate::error::ModelError;
use rayon::prelude::*;

/// Where a pair stops being safe.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepLimits {
    /// Largest stick-slip index of a safe pair.
    pub stick_slip: f64,
    /// Largest WOB fluctuation (standard deviation over mean) of a safe pair.
    pub wob_fluctuation: f64,
}

impl Default for SweepLimits {
    /// Stick-slip index 0.3 (the interpretation's threshold) and WOB
    /// fluctuation 15 %.
    fn default() -> Self {
        SweepLimits { stick_slip: 0.3, wob_fluctuation: 0.15 }
    }
}

/// A pair's class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Class {
    /// Within both limits.
    Safe,
    /// Beyond a limit, the bit still turning and on bottom.
    Warning,
    /// The bit stops (full stick-slip) or leaves the bottom (bit bounce).
    Danger,
}

/// One pair of the map.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// Set speed, rev/min.
    pub rpm: f64,
    /// Set WOB, N.
    pub wob: f64,
    /// The run's statistics (second half).
    pub stats: RunStats,
    /// Its class.
    pub class: Class,
}

/// The safe RPM ranges at one WOB.
#[derive(Debug, Clone, PartialEq)]
pub struct Window {
    /// Set WOB, N.
    pub wob: f64,
    /// Runs of consecutive safe speeds, (first, last) rev/min.
    pub ranges: Vec<(f64, f64)>,
}

/// The sweep's result.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityMap {
    /// Every pair, WOB by WOB, speeds ascending.
    pub points: Vec<SweepPoint>,
    /// Recommended windows, one per WOB.
    pub windows: Vec<Window>,
}

/// Output step of the sweep's runs, s (fine enough for the bit's lowest speed).
const SWEEP_OUTPUT_STEP: f64 = 0.01;

/// Runs every pair of `rpms` (rev/min) with each WOB's model in `models`
/// ((WOB N, the string with its wall forces at that WOB)) for `duration`
/// s, the rest of the set-up from `base`, in parallel.
pub fn sweep(models: &[(f64, Drilling)], rpms: &[f64], base: &Controls, duration: f64, limits: &SweepLimits) -> Result<StabilityMap, ModelError> {
    let wobs: Vec<f64> = models.iter().map(|(w, _)| *w).collect();
    map_stability(&wobs, rpms, limits, |rpm, m| {
        let (wob, model) = &models[m];
        Ok(model.run(&Controls { rpm, wob: *wob, ..*base }, duration, SWEEP_OUTPUT_STEP, &mut |_| {})?.stats)
    })
}

/// The stability map of every pair of `rpms` (rev/min) × `wobs` (N), each
/// pair's second-half statistics from `run(rpm, index of its WOB)` (any
/// on-bottom model), in parallel.
pub fn map_stability(
    wobs: &[f64],
    rpms: &[f64],
    limits: &SweepLimits,
    run: impl Fn(f64, usize) -> Result<RunStats, ModelError> + Sync,
) -> Result<StabilityMap, ModelError> {
    let mut rpms = rpms.to_vec();
    rpms.sort_by(f64::total_cmp);
    let pairs: Vec<(usize, f64)> = (0..wobs.len()).flat_map(|m| rpms.iter().map(move |&r| (m, r))).collect();
    let points = pairs
        .par_iter()
        .map(|&(m, rpm)| {
            let stats = run(rpm, m)?;
            Ok(SweepPoint { rpm, wob: wobs[m], class: classify(&stats, limits), stats })
        })
        .collect::<Result<Vec<_>, ModelError>>()?;
    let windows = wobs
        .iter()
        .map(|wob| {
            let mut ranges: Vec<(f64, f64)> = Vec::new();
            let mut open = false;
            for p in points.iter().filter(|p| p.wob == *wob) {
                match (p.class == Class::Safe, open, ranges.last_mut()) {
                    (true, true, Some(last)) => last.1 = p.rpm,
                    (true, _, _) => ranges.push((p.rpm, p.rpm)),
                    _ => {}
                }
                open = p.class == Class::Safe;
            }
            Window { wob: *wob, ranges }
        })
        .collect();
    Ok(StabilityMap { points, windows })
}

/// The class of a run's statistics.
pub fn classify(stats: &RunStats, limits: &SweepLimits) -> Class {
    let fluctuation = if stats.wob_mean > 0.0 { stats.wob_std / stats.wob_mean } else { f64::INFINITY };
    if stats.bit_rpm_min <= 0.0 || stats.off_bottom_share > 0.0 || !stats.stick_slip_index.is_finite() {
        Class::Danger
    } else if stats.stick_slip_index > limits.stick_slip || fluctuation > limits.wob_fluctuation {
        Class::Warning
    } else {
        Class::Safe
    }
}
