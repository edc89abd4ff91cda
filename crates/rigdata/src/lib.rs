//! Rig data ingest: LAS 2.0, WITSML 1.4.1.1 logs (with the wellbore's
//! trajectory, tubular and wbGeometry objects) and CSV logs, the drilling
//! channels their mnemonics stand for, units to SI, ISO-8601 times to UTC,
//! time alignment of two sources, and the embedded database they (and the
//! interpretation's derived channels) are stored in. Parsing and storage
//! only, no physics: the interpretation is `drillstring::interpret`.

#![deny(missing_docs)]

pub mod align;
pub mod channels;
pub mod csv_log;
pub mod las;
pub mod log;
pub mod store;
pub mod time;
pub mod units;
pub mod witsml;

pub use channels::{Channel, ChannelMap};
pub use log::{Log, LogChannel};
pub use units::{Quantity, Unit};

/// What can go wrong reading rig data.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigDataError {
    /// A file does not follow its format; `line` is 1-based (0: the whole file).
    #[error("{file}:{line}: {message}")]
    Format {
        /// The file.
        file: String,
        /// The line.
        line: usize,
        /// What was expected.
        message: String,
    },
}
