//! The common interface of trajectory models (minimum curvature, spline).

use crate::error::SurveyError;
use crate::vec3::{Position, Vec3};

/// Which one-sided limit to take where the curvature jumps (minimum
/// curvature stations); continuous models ignore it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The limit from shallower MD.
    Above,
    /// The limit from deeper MD.
    Below,
}

/// Geometry of the well path at one measured depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectoryPoint {
    /// Measured depth, m.
    pub md: f64,
    /// Position, m.
    pub position: Position,
    /// Unit tangent, pointing to increasing MD.
    pub tangent: Vec3,
    /// Curvature vector dt/ds = κ n, 1/m.
    pub curvature: Vec3,
}

impl TrajectoryPoint {
    /// Inclination and azimuth, rad.
    pub fn inc_azi(&self) -> (f64, f64) {
        self.tangent.inc_azi()
    }
}

/// A well path that can be queried at any MD inside its range.
pub trait Trajectory: Sync {
    /// First and last MD, m.
    fn md_range(&self) -> (f64, f64);
    /// Position, tangent and curvature at `md`; `side` picks the one-sided
    /// limit where the curvature is discontinuous.
    fn point_at(&self, md: f64, side: Side) -> Result<TrajectoryPoint, SurveyError>;
    /// The MDs where the model's curvature may jump (survey stations for
    /// minimum curvature); a mesh puts nodes there.
    fn breakpoints(&self) -> Vec<f64>;
}

/// Checks that `md` lies in `[start, end]` (with a 1 µm tolerance), clamping it.
pub(crate) fn check_md(md: f64, start: f64, end: f64) -> Result<f64, SurveyError> {
    if !md.is_finite() || md < start - 1e-6 || md > end + 1e-6 {
        return Err(SurveyError::MdOutOfRange { md_m: md, start_m: start, end_m: end });
    }
    Ok(md.clamp(start, end))
}

/// Index `i` of the interval `[mds[i], mds[i+1]]` holding `md`; with
/// `Side::Above` a station MD belongs to the interval above it.
pub(crate) fn interval_index(mds: &[f64], md: f64, side: Side) -> usize {
    let n = mds.len();
    let i = match side {
        Side::Below => mds.partition_point(|&m| m <= md),
        Side::Above => mds.partition_point(|&m| m < md),
    };
    i.saturating_sub(1).min(n - 2)
}
