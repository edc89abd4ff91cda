//! CSV logs with the unit in each header cell: `Hookload [klbf]`,
//! `HKLD (kN)`, `Bit Depth m` (a last word that is a known unit), or no unit.
//! Cells are numbers, empty (missing), or ISO-8601 time stamps (read as UTC
//! seconds, unit s). Errors name the line and column.

use crate::time::parse_iso8601;
use crate::units;
use crate::RigDataError;

/// A CSV column: its name, unit as written, values (NaN where empty).
#[derive(Debug, Clone, PartialEq)]
pub struct CsvColumn {
    /// Name without the unit.
    pub name: String,
    /// Unit as written (`s` for a column of time stamps; empty when none).
    pub unit: String,
    /// Values.
    pub values: Vec<f64>,
}

/// Splits a header cell into name and unit.
pub fn split_header(cell: &str) -> (String, String) {
    let cell = cell.trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(a), true) = (cell.rfind(open), cell.ends_with(close)) {
            return (cell[..a].trim().to_string(), cell[a + 1..cell.len() - 1].trim().to_string());
        }
    }
    if let Some((name, last)) = cell.rsplit_once(char::is_whitespace) {
        if !name.trim().is_empty() && !last.is_empty() && units::parse(last).is_some() {
            return (name.trim().to_string(), last.to_string());
        }
    }
    (cell.to_string(), String::new())
}

/// Largest number of columns accepted.
pub const MAX_COLUMNS: usize = 10_000;

/// Reads CSV text with a header row; `source` names the file in errors.
pub fn read(text: &str, source: &str) -> Result<Vec<CsvColumn>, RigDataError> {
    let err = |line: usize, message: String| RigDataError::Format { file: source.to_string(), line, message };
    let mut reader = csv::ReaderBuilder::new().has_headers(true).flexible(true).trim(csv::Trim::All).from_reader(text.as_bytes());
    let header = reader.headers().map_err(|e| err(1, format!("cannot read the header: {e}")))?.clone();
    if header.is_empty() || header.iter().all(str::is_empty) {
        return Err(err(1, "the header row is empty".into()));
    }
    if header.len() > MAX_COLUMNS {
        return Err(err(1, format!("more than {MAX_COLUMNS} columns")));
    }
    let mut columns: Vec<CsvColumn> = header
        .iter()
        .map(|h| {
            let (name, unit) = split_header(h);
            CsvColumn { name, unit, values: Vec::new() }
        })
        .collect();
    // Per column: does it hold time stamps (decided by its first non-empty cell)?
    let mut is_time: Vec<Option<bool>> = vec![None; columns.len()];
    for record in reader.records() {
        let record = record.map_err(|e| err(e.position().map_or(0, |p| p.line() as usize), format!("{e}")))?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        if record.len() != columns.len() {
            return Err(err(line, format!("{} cells where the header has {} columns", record.len(), columns.len())));
        }
        for (k, cell) in record.iter().enumerate() {
            let column = &mut columns[k];
            if cell.is_empty() {
                column.values.push(f64::NAN);
                continue;
            }
            let time = *is_time[k].get_or_insert_with(|| cell.parse::<f64>().is_err() && parse_iso8601(cell).is_some());
            let v = if time {
                parse_iso8601(cell).ok_or_else(|| err(line, format!("column '{}': '{cell}' is not an ISO-8601 time", column.name)))?
            } else {
                cell.parse::<f64>().map_err(|_| err(line, format!("column '{}': '{cell}' is not a number", column.name)))?
            };
            column.values.push(if v.is_finite() { v } else { f64::NAN });
        }
    }
    for (column, time) in columns.iter_mut().zip(is_time) {
        if time == Some(true) {
            column.unit = "s".into();
        }
    }
    Ok(columns)
}
