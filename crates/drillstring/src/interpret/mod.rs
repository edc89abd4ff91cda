//! Interpretation of rig data: what the rig is doing at each sample,
//! downhole WOB and torque on bit, the friction that fits measured trips
//! (wellbore and by depth interval, axial and rotational), stick-slip, the
//! downhole tool correction, and synthetic logs to test them on.

pub mod downhole;
pub mod friction;
pub mod model_grid;
pub mod pipeline;
pub mod rig_state;
pub mod stick_slip;
pub mod synthetic;

use crate::fluid::Fluid;
use crate::hole::Hole;
use crate::mesh::MeshOptions;
use crate::soft_string::SoftStringOptions;
use crate::string::DrillString;
use wellpath::Trajectory;

/// A well as the interpretation models it: trajectory, string, hole, fluid,
/// the mesh and the soft-string settings (the block weight among them: the
/// model's hookloads include it, as the rig's do).
#[derive(Clone, Copy)]
pub struct Well<'a> {
    /// The trajectory.
    pub trajectory: &'a dyn Trajectory,
    /// The string, bit first.
    pub string: &'a DrillString,
    /// The hole with its own friction factors.
    pub hole: &'a Hole,
    /// The fluid.
    pub fluid: &'a Fluid,
    /// Mesh settings.
    pub mesh: MeshOptions,
    /// Soft-string settings.
    pub options: SoftStringOptions,
}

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
