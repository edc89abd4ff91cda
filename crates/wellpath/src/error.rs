//! Errors of survey validation and geometry queries.

use thiserror::Error;

/// Why a survey, a survey file or a geometry query was rejected. Rows are
/// 1-based station numbers (file rows for [`SurveyError::Csv`]).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SurveyError {
    /// A survey needs at least two stations.
    #[error("a survey needs at least 2 stations, got {0}")]
    TooFewStations(usize),
    /// A value is NaN or infinite.
    #[error("station {row}: {field} is not a finite number")]
    NotFinite {
        /// Station number (1-based).
        row: usize,
        /// Field name.
        field: &'static str,
    },
    /// MD not strictly increasing.
    #[error("station {row}: measured depth {md_m} m is not greater than the previous {prev_m} m")]
    NonIncreasingMd {
        /// Station number (1-based).
        row: usize,
        /// This station's MD, m.
        md_m: f64,
        /// The previous station's MD, m.
        prev_m: f64,
    },
    /// Inclination outside [0°, 180°].
    #[error("station {row}: inclination {inc_deg}° is outside 0..=180°")]
    InclinationRange {
        /// Station number (1-based).
        row: usize,
        /// The inclination, degrees.
        inc_deg: f64,
    },
    /// A measured depth outside the trajectory was requested.
    #[error("measured depth {md_m} m is outside the trajectory ({start_m} m to {end_m} m)")]
    MdOutOfRange {
        /// Requested MD, m.
        md_m: f64,
        /// First MD, m.
        start_m: f64,
        /// Last MD, m.
        end_m: f64,
    },
    /// A survey file could not be read.
    #[error("{0}")]
    Csv(String),
    /// An invalid builder or tortuosity parameter.
    #[error("{0}")]
    InvalidParameter(String),
}
