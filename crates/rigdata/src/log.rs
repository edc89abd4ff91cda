//! A log in SI: its channels with their mnemonic, unit, the drilling
//! channel they map to, and values converted.

use crate::channels::{Channel, ChannelMap};
use crate::las::LasFile;
use crate::units::{self, Unit};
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
}

impl Log {
    /// The LAS file's curves in SI, mapped by `map`. A curve that maps to a
    /// drilling channel must carry a known unit of that channel's quantity
    /// (e.g. hookload in N, kN, klbf, kkgf, kDaN): otherwise an error names
    /// the curve's line. Other curves keep their values as written when
    /// their unit is unknown.
    pub fn from_las(file: &LasFile, map: &ChannelMap, source: &str) -> Result<Log, RigDataError> {
        let channels = file
            .curves
            .iter()
            .zip(&file.data)
            .map(|(curve, values)| {
                let channel = map.channel(&curve.mnemonic);
                let unit = units::parse(&curve.unit);
                if let Some(c) = channel {
                    match unit {
                        Some(u) if u.quantity == c.quantity() => {}
                        Some(u) => {
                            return Err(RigDataError::Format {
                                file: source.to_string(),
                                line: curve.line,
                                message: format!(
                                    "curve {} maps to {} ({}) but its unit '{}' measures {:?}",
                                    curve.mnemonic,
                                    c.name(),
                                    c.quantity().si_symbol(),
                                    curve.unit,
                                    u.quantity
                                ),
                            })
                        }
                        None => {
                            return Err(RigDataError::Format {
                                file: source.to_string(),
                                line: curve.line,
                                message: format!("curve {} maps to {} but its unit '{}' is not known", curve.mnemonic, c.name(), curve.unit),
                            })
                        }
                    }
                }
                let values = match unit {
                    Some(u) => values.iter().map(|&v| u.to_si(v)).collect(),
                    None => values.clone(),
                };
                Ok(LogChannel { mnemonic: curve.mnemonic.clone(), unit_text: curve.unit.clone(), unit, channel, values })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Log { channels })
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
