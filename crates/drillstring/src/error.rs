//! Errors of the string model, the mesh and the solvers.

use thiserror::Error;

use crate::beam::StiffResult;

/// Why a model could not be built or solved.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelError {
    /// A dimension or property is missing, non-finite, zero or negative.
    #[error("{item}: {field} must be a positive finite number, got {value}")]
    NotPositive {
        /// The component, section or setting concerned.
        item: String,
        /// The field.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// Inner diameter not smaller than outer.
    #[error("{item}: inner diameter {id_m} m is not smaller than outer diameter {od_m} m")]
    IdNotBelowOd {
        /// The component.
        item: String,
        /// ID, m.
        id_m: f64,
        /// OD, m.
        od_m: f64,
    },
    /// A value outside its allowed range.
    #[error("{item}: {message}")]
    Invalid {
        /// The component, section or setting concerned.
        item: String,
        /// What was expected.
        message: String,
    },
    /// The string cannot move as asked: the wall's friction holds it.
    #[error("{item}: locked: {message}")]
    Locked {
        /// The solve.
        item: String,
        /// How it locked.
        message: String,
        /// The stiff string's last converged lateral solution, under the
        /// tension whose next iterate proved the lock-up (not a balance:
        /// `solver.converged` is false), for a neighbouring case to start
        /// from; None from the other models.
        last_iterate: Option<Box<StiffResult>>,
    },
    /// A solver stopped without converging; the message carries its report
    /// (iterations, residual, penetration).
    #[error("{item}: {message}")]
    NotConverged {
        /// The solve.
        item: String,
        /// Its report.
        message: String,
        /// Iterations it took (all of its inner solves), for the caller's report.
        iterations: usize,
    },
    /// The string does not reach from the bit to surface.
    #[error("string of length {string_m:.2} m cannot reach from bit depth {bit_m:.2} m to surface")]
    StringTooShort {
        /// Total string length, m.
        string_m: f64,
        /// Bit depth, m.
        bit_m: f64,
    },
    /// The bit is below the bottom of the hole or of the trajectory.
    #[error("bit depth {bit_m:.2} m is deeper than the {what} ({limit_m:.2} m)")]
    DeeperThanHole {
        /// Bit depth, m.
        bit_m: f64,
        /// "hole" or "trajectory".
        what: &'static str,
        /// The limit, m.
        limit_m: f64,
    },
    /// A geometry query failed.
    #[error("trajectory: {0}")]
    Geometry(#[from] wellpath::SurveyError),
}
