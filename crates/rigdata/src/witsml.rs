//! WITSML 1.4.1.1 `log` objects: `logCurveInfo` (mnemonic, unit, null),
//! `logData` (`mnemonicList`, `unitList`, comma-separated `data` rows),
//! date-time or depth index, the log's and each curve's null value. A file
//! may hold several logs; a long log comes in numbered chunks, each a file.

use crate::time::parse_iso8601;
use crate::RigDataError;
use quick_xml::events::Event;
use quick_xml::Reader;

/// One curve of a WITSML log.
#[derive(Debug, Clone, PartialEq)]
pub struct WitsmlCurve {
    /// Mnemonic.
    pub mnemonic: String,
    /// Unit as written.
    pub unit: String,
    /// Values (the index as seconds since 1970 UTC for a date-time log;
    /// nulls and empty cells as NaN).
    pub values: Vec<f64>,
}

/// A WITSML log.
#[derive(Debug, Clone, PartialEq)]
pub struct WitsmlLog {
    /// The log's name (`GenTime`, `TripConn`, …).
    pub name: String,
    /// True for a date-time index, false for measured depth.
    pub time_indexed: bool,
    /// Curves in `mnemonicList` order, the index first.
    pub curves: Vec<WitsmlCurve>,
    /// Mnemonics declared in `logCurveInfo` but absent from the data.
    pub declared_only: Vec<String>,
}

#[derive(Default)]
struct Building {
    name: String,
    index_type: String,
    null: Option<f64>,
    /// logCurveInfo: (mnemonic, unit, null).
    info: Vec<(String, String, Option<f64>)>,
    mnemonics: Vec<String>,
    units: Vec<String>,
    rows: Vec<(String, usize)>,
}

/// Line of byte `pos` in `text` (1-based).
fn line_of(text: &str, pos: usize) -> usize {
    text.as_bytes()[..pos.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

/// Reads every `log` in WITSML text; `source` names the file in errors.
pub fn read_logs(text: &str, source: &str) -> Result<Vec<WitsmlLog>, RigDataError> {
    let err = |pos: usize, message: String| RigDataError::Format { file: source.to_string(), line: line_of(text, pos), message };
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut path: Vec<String> = Vec::new();
    let mut logs = Vec::new();
    let mut current: Option<Building> = None;
    let mut curve: Option<(String, String, Option<f64>)> = None;
    loop {
        let pos = reader.buffer_position() as usize;
        let event = reader.read_event().map_err(|e| err(pos, format!("not well-formed XML: {e}")))?;
        match event {
            Event::Start(e) => {
                let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                match name.as_str() {
                    "log" => current = Some(Building::default()),
                    "logCurveInfo" => curve = Some(Default::default()),
                    _ => {}
                }
                path.push(name);
            }
            Event::End(_) => {
                let name = path.pop().unwrap_or_default();
                match name.as_str() {
                    "logCurveInfo" => {
                        if let (Some(c), Some(b)) = (curve.take(), current.as_mut()) {
                            b.info.push(c);
                        }
                    }
                    "log" => {
                        if let Some(b) = current.take() {
                            logs.push(finish(b, text, source)?);
                        }
                    }
                    _ => {}
                }
            }
            Event::Text(t) => {
                let value = t.unescape().map_err(|e| err(pos, format!("bad text: {e}")))?.into_owned();
                let (Some(b), Some(tag)) = (current.as_mut(), path.last()) else { continue };
                let parent = path.len().checked_sub(2).and_then(|i| path.get(i)).map(String::as_str);
                match (parent, tag.as_str()) {
                    (Some("log"), "name") => b.name = value,
                    (Some("log"), "indexType") => b.index_type = value,
                    (Some("log"), "nullValue") => b.null = value.trim().parse().ok(),
                    (Some("logCurveInfo"), "mnemonic") => {
                        if let Some(c) = curve.as_mut() {
                            c.0 = value
                        }
                    }
                    (Some("logCurveInfo"), "unit") => {
                        if let Some(c) = curve.as_mut() {
                            c.1 = value
                        }
                    }
                    (Some("logCurveInfo"), "nullValue") => {
                        if let Some(c) = curve.as_mut() {
                            c.2 = value.trim().parse().ok()
                        }
                    }
                    (Some("logData"), "mnemonicList") => b.mnemonics = value.split(',').map(|s| s.trim().to_string()).collect(),
                    (Some("logData"), "unitList") => b.units = value.split(',').map(|s| s.trim().to_string()).collect(),
                    (Some("logData"), "data") => b.rows.push((value, line_of(text, pos))),
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if current.is_some() {
        return Err(err(text.len(), "the file ends inside a <log>".into()));
    }
    Ok(logs)
}

fn finish(b: Building, text: &str, source: &str) -> Result<WitsmlLog, RigDataError> {
    let _ = text;
    let err = |line: usize, message: String| RigDataError::Format { file: source.to_string(), line, message };
    let first_row = b.rows.first().map_or(0, |r| r.1);
    if b.mnemonics.is_empty() {
        return Err(err(first_row, format!("log '{}' has no logData/mnemonicList", b.name)));
    }
    if !b.units.is_empty() && b.units.len() != b.mnemonics.len() {
        return Err(err(first_row, format!("log '{}': {} units for {} mnemonics", b.name, b.units.len(), b.mnemonics.len())));
    }
    let time_indexed = b.index_type.to_ascii_lowercase().contains("time");
    let n = b.mnemonics.len();
    // Per column: its unit (unitList, else logCurveInfo) and null value.
    let columns: Vec<(String, String, Option<f64>)> = b
        .mnemonics
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let info = b.info.iter().find(|i| &i.0 == m);
            let unit = b.units.get(k).cloned().or_else(|| info.map(|i| i.1.clone())).unwrap_or_default();
            (m.clone(), unit, info.and_then(|i| i.2).or(b.null))
        })
        .collect();
    let mut values = vec![Vec::with_capacity(b.rows.len()); n];
    for (row, line) in &b.rows {
        let cells: Vec<&str> = row.split(',').collect();
        if cells.len() != n {
            return Err(err(*line, format!("log '{}': a data row has {} values for {n} mnemonics", b.name, cells.len())));
        }
        for (k, (cell, column)) in cells.iter().zip(&columns).enumerate() {
            let cell = cell.trim();
            let v = if cell.is_empty() {
                f64::NAN
            } else if k == 0 && time_indexed {
                parse_iso8601(cell).ok_or_else(|| err(*line, format!("log '{}': '{cell}' is not an ISO-8601 time", b.name)))?
            } else {
                let v: f64 = cell.parse().map_err(|_| err(*line, format!("log '{}', {}: '{cell}' is not a number", b.name, column.0)))?;
                if column.2 == Some(v) || !v.is_finite() {
                    f64::NAN
                } else {
                    v
                }
            };
            values[k].push(v);
        }
    }
    let declared_only = b.info.iter().filter(|i| !b.mnemonics.contains(&i.0)).map(|i| i.0.clone()).collect();
    let curves = columns
        .into_iter()
        .zip(values)
        .enumerate()
        .map(|(k, ((mnemonic, unit, _), values))| WitsmlCurve { unit: if k == 0 && time_indexed { "s".into() } else { unit }, mnemonic, values })
        .collect();
    Ok(WitsmlLog { name: b.name, time_indexed, curves, declared_only })
}
