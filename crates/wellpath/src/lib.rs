//! Well trajectory geometry: survey stations, minimum curvature, a C² spline
//! with curvature, torsion and frames, interpolation, resampling, synthetic
//! profiles and tortuosity.
//!
//! Angles are radians and lengths metres inside this crate; conversions live at
//! the edges ([`units`]). Positions are (north, east, TVD) with TVD positive down.
//!
//! ```
//! use wellpath::{Station, Survey, MinCurve};
//! let survey = Survey::new(vec![
//!     Station::from_degrees(0.0, 0.0, 0.0),
//!     Station::from_degrees(1000.0, 0.0, 0.0),
//!     Station::from_degrees(1300.0, 30.0, 90.0),
//! ]).unwrap();
//! let mc = MinCurve::new(&survey);
//! let last = mc.points().last().unwrap();
//! assert!(last.position.tvd > 1000.0 && last.position.east > 0.0);
//! ```
#![deny(missing_docs)]

pub mod builders;
pub mod csv_survey;
pub mod error;
pub mod frame;
pub mod min_curve;
pub mod spline;
pub mod survey;
pub mod tortuosity;
pub mod trajectory;
pub mod units;
pub mod vec3;

pub use error::SurveyError;

/// Largest number of stations a builder or a resampling may create (guards
/// memory against a step typed in the wrong unit).
pub const MAX_POINTS: usize = 20_000_000;
pub use min_curve::{MinCurve, StationPoint};
pub use spline::{SplineSample, SplineTrajectory};
pub use survey::{Station, Survey, TieOn};
pub use trajectory::{Trajectory, TrajectoryPoint};
pub use vec3::{Position, Vec3};
