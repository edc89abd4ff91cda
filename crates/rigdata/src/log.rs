//! A log in SI: its channels with their mnemonic, unit, the drilling
//! channel they map to, and values converted.

use crate::channels::{Channel, ChannelMap};
use crate::las::LasFile;
use crate::units::{self, Quantity, Unit};
use crate::witsml::WitsmlLog;
use crate::RigDataError;

/// One channel of a log.
#[derive(Debug, Clone, PartialEq)]
pub struct LogChannel {
    /// Mnemonic as written.
    pub mnemonic: String,
    /// Unit as written.
    pub unit_text: String,
    /// The unit, when known.
    pub unit: Option<Unit>,
    /// The drilling channel it stands for, if any.
    pub channel: Option<Channel>,
    /// Values in SI (NaN where missing); as written when the unit is unknown.
    pub values: Vec<f64>,
}

/// A log: equally long channels, the index first.
#[derive(Debug, Clone, PartialEq)]
pub struct Log {
    /// Channels in file order.
    pub channels: Vec<LogChannel>,
    /// What was read but not used, and why.
    pub warnings: Vec<String>,
}

/// One column as read from a file, for [`Log::from_columns`].
#[derive(Debug, Clone, Copy)]
pub struct Column<'a> {
    /// Mnemonic.
    pub mnemonic: &'a str,
    /// Unit as written.
    pub unit: &'a str,
    /// Line that declares it (0 when unknown).
    pub line: usize,
    /// Values as written (NaN where missing).
    pub values: &'a [f64],
}

impl Log {
    /// The columns in SI, mapped by `map`. A column that maps to a drilling
    /// channel must carry a known unit of that channel's quantity (e.g.
    /// hookload in N, kN, klbf, kkgf, kDaN): otherwise an error names the
    /// column and its line. One declared without a unit (`unitless`) is not
    /// used as the channel, with a warning. Other columns keep their values
    /// as written when their unit is unknown.
    pub fn from_columns<'a>(columns: impl IntoIterator<Item = Column<'a>>, map: &ChannelMap, source: &str) -> Result<Log, RigDataError> {
        let mut warnings = Vec::new();
        let channels = columns
            .into_iter()
            .map(|col| {
                let mut channel = map.channel(col.mnemonic);
                let unit = units::parse(col.unit);
                // Declared without a unit: not used as that channel, said so.
                if let (Some(c), Some(u)) = (channel, unit) {
                    if u.quantity == Quantity::Dimensionless && c.quantity() != Quantity::Dimensionless {
                        warnings.push(format!("{source}: curve {} looks like {} but is declared '{}' (no unit): not used", col.mnemonic, c.name(), col.unit));
                        channel = None;
                    }
                }
                if let Some(c) = channel {
                    let message = match unit {
                        Some(u) if u.quantity == c.quantity() => None,
                        Some(u) => Some(format!(
                            "curve {} maps to {} ({}) but its unit '{}' measures {:?}",
                            col.mnemonic,
                            c.name(),
                            c.quantity().si_symbol(),
                            col.unit,
                            u.quantity
                        )),
                        None => Some(format!("curve {} maps to {} but its unit '{}' is not known", col.mnemonic, c.name(), col.unit)),
                    };
                    if let Some(message) = message {
                        return Err(RigDataError::Format { file: source.to_string(), line: col.line, message });
                    }
                }
                let values = match unit {
                    Some(u) => col.values.iter().map(|&v| u.to_si(v)).collect(),
                    None => col.values.to_vec(),
                };
                Ok(LogChannel { mnemonic: col.mnemonic.to_string(), unit_text: col.unit.to_string(), unit, channel, values })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Log { channels, warnings })
    }

    /// A LAS file's curves in SI (see [`Log::from_columns`]).
    pub fn from_las(file: &LasFile, map: &ChannelMap, source: &str) -> Result<Log, RigDataError> {
        let columns = file.curves.iter().zip(&file.data).map(|(c, v)| Column { mnemonic: &c.mnemonic, unit: &c.unit, line: c.line, values: v });
        Log::from_columns(columns, map, source)
    }

    /// A WITSML log's curves in SI (see [`Log::from_columns`]); the
    /// date-time index is in seconds since 1970 UTC.
    pub fn from_witsml(log: &WitsmlLog, map: &ChannelMap, source: &str) -> Result<Log, RigDataError> {
        let columns = log.curves.iter().map(|c| Column { mnemonic: &c.mnemonic, unit: &c.unit, line: 0, values: &c.values });
        Log::from_columns(columns, map, source)
    }

    /// A CSV file's columns in SI (see [`Log::from_columns`]).
    pub fn from_csv(columns: &[crate::csv_log::CsvColumn], map: &ChannelMap, source: &str) -> Result<Log, RigDataError> {
        Log::from_columns(columns.iter().map(|c| Column { mnemonic: &c.name, unit: &c.unit, line: 1, values: &c.values }), map, source)
    }

    /// The first channel mapped to `channel`.
    pub fn get(&self, channel: Channel) -> Option<&LogChannel> {
        self.channels.iter().find(|c| c.channel == Some(channel))
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.channels.first().map_or(0, |c| c.values.len())
    }

    /// True without samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
