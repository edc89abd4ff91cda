//! Interpretation of rig data (issue 8, in progress): what the rig is doing
//! at each sample, downhole WOB and torque on bit, the friction factor that
//! fits measured trips, and stick-slip. Not there yet: incremental friction
//! by depth interval, the downhole tool correction.

pub mod downhole;
pub mod rig_state;
pub mod stick_slip;
pub mod synthetic;

/// For each sample, the range (first, last) of the samples within ±`half`
/// of its time (`time` increasing; the sample itself always in).
pub(crate) fn centred_windows(time: &[f64], half: f64) -> Vec<(usize, usize)> {
    let n = time.len();
    let (mut lo, mut hi) = (0, 0);
    (0..n)
        .map(|i| {
            while time[i] - time[lo] > half {
                lo += 1;
            }
            hi = hi.max(i);
            while hi + 1 < n && time[hi + 1] - time[i] <= half {
                hi += 1;
            }
            (lo, hi)
        })
        .collect()
}
