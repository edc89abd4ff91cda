//! LAS 2.0 (CWLS) well logs: `~V ~W ~C ~P ~O ~A` sections, header lines
//! `MNEM.UNIT  VALUE : DESCRIPTION`, wrapped and unwrapped data, the NULL
//! value. Every error names the line.

use crate::RigDataError;

/// One header line.
#[derive(Debug, Clone, PartialEq)]
pub struct HeaderItem {
    /// Mnemonic.
    pub mnemonic: String,
    /// Unit as written (empty when none).
    pub unit: String,
    /// Value as written.
    pub value: String,
    /// Description.
    pub description: String,
    /// Line number (1-based).
    pub line: usize,
}

/// A LAS file as read.
#[derive(Debug, Clone, PartialEq)]
pub struct LasFile {
    /// `~V` VERS.
    pub version: String,
    /// `~V` WRAP.
    pub wrap: bool,
    /// `~W` items (STRT, STOP, STEP, NULL, WELL, …).
    pub well: Vec<HeaderItem>,
    /// `~C` curves, the index first.
    pub curves: Vec<HeaderItem>,
    /// `~P` parameters.
    pub parameters: Vec<HeaderItem>,
    /// The NULL value, if given.
    pub null: Option<f64>,
    /// Values per curve (NULL as NaN), in file order.
    pub data: Vec<Vec<f64>>,
}

impl LasFile {
    /// The `~W` item `mnemonic` (case-insensitive).
    pub fn well_item(&self, mnemonic: &str) -> Option<&HeaderItem> {
        self.well.iter().find(|i| i.mnemonic.eq_ignore_ascii_case(mnemonic))
    }
}

/// Largest number of curves accepted (guards a garbled `~C`).
pub const MAX_CURVES: usize = 10_000;

#[derive(Clone, Copy, PartialEq)]
enum Section {
    None,
    Version,
    Well,
    Curves,
    Parameters,
    Other,
    Data,
}

fn parse_header_line(text: &str, line: usize, source: &str) -> Result<HeaderItem, RigDataError> {
    let err = |message: String| RigDataError::Format { file: source.to_string(), line, message };
    let Some(dot) = text.find('.') else {
        return Err(err(format!("expected 'MNEM.UNIT VALUE : DESCRIPTION', found no '.' in '{}'", text.trim())));
    };
    let mnemonic = text[..dot].trim().to_string();
    if mnemonic.is_empty() {
        return Err(err("the mnemonic before '.' is empty".into()));
    }
    let rest = &text[dot + 1..];
    // The unit runs from the dot to the first space.
    let unit_end = rest.find(char::is_whitespace).unwrap_or(rest.len());
    let (unit, rest) = rest.split_at(unit_end);
    // The description follows the last colon.
    let (value, description) = match rest.rfind(':') {
        Some(c) => (rest[..c].trim(), rest[c + 1..].trim()),
        None => (rest.trim(), ""),
    };
    Ok(HeaderItem { mnemonic, unit: unit.trim().to_string(), value: value.to_string(), description: description.to_string(), line })
}

fn number(token: &str, line: usize, source: &str, null: Option<f64>) -> Result<f64, RigDataError> {
    let v: f64 = token.parse().map_err(|_| RigDataError::Format { file: source.to_string(), line, message: format!("'{token}' is not a number") })?;
    Ok(if null.is_some_and(|n| v == n) || !v.is_finite() { f64::NAN } else { v })
}

/// Reads LAS 2.0 text; `source` names the file in errors.
pub fn read(text: &str, source: &str) -> Result<LasFile, RigDataError> {
    let err = |line: usize, message: String| RigDataError::Format { file: source.to_string(), line, message };
    let mut file = LasFile { version: String::new(), wrap: false, well: Vec::new(), curves: Vec::new(), parameters: Vec::new(), null: None, data: Vec::new() };
    let mut section = Section::None;
    let mut seen_version = false;
    // Wrapped data: values carried across lines until a row is complete.
    let mut pending: Vec<f64> = Vec::new();
    let mut row_start = 0;
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || (trimmed.starts_with('#') && section != Section::Data) {
            continue;
        }
        if let Some(name) = trimmed.strip_prefix('~') {
            if section == Section::Data {
                return Err(err(line, "the ~A section must be the last".into()));
            }
            section = match name.chars().next().map(|c| c.to_ascii_uppercase()) {
                Some('V') => Section::Version,
                Some('W') => Section::Well,
                Some('C') => Section::Curves,
                Some('P') => Section::Parameters,
                Some('O') => Section::Other,
                Some('A') => {
                    if !seen_version {
                        return Err(err(line, "no ~V section before ~A".into()));
                    }
                    if file.curves.is_empty() {
                        return Err(err(line, "no curves in ~C before ~A".into()));
                    }
                    file.data = vec![Vec::new(); file.curves.len()];
                    Section::Data
                }
                _ => return Err(err(line, format!("unknown section '~{name}'; expected ~V, ~W, ~C, ~P, ~O or ~A"))),
            };
            if section == Section::Version {
                seen_version = true;
            }
            continue;
        }
        match section {
            Section::None => return Err(err(line, "data before the first section (a LAS file starts with ~V)".into())),
            Section::Other => {}
            Section::Version => {
                let item = parse_header_line(raw, line, source)?;
                match item.mnemonic.to_ascii_uppercase().as_str() {
                    "VERS" => {
                        if !item.value.starts_with('2') && !item.value.starts_with('1') {
                            return Err(err(line, format!("LAS version '{}' is not read (2.0 and 1.2 are)", item.value)));
                        }
                        file.version = item.value;
                    }
                    "WRAP" => {
                        file.wrap = match item.value.to_ascii_uppercase().as_str() {
                            "YES" => true,
                            "NO" => false,
                            other => return Err(err(line, format!("WRAP must be YES or NO, got '{other}'"))),
                        }
                    }
                    _ => {}
                }
            }
            Section::Well => {
                let item = parse_header_line(raw, line, source)?;
                if item.mnemonic.eq_ignore_ascii_case("NULL") {
                    file.null = Some(item.value.parse().map_err(|_| err(line, format!("NULL value '{}' is not a number", item.value)))?);
                }
                file.well.push(item);
            }
            Section::Curves => {
                if file.curves.len() >= MAX_CURVES {
                    return Err(err(line, format!("more than {MAX_CURVES} curves")));
                }
                file.curves.push(parse_header_line(raw, line, source)?);
            }
            Section::Parameters => file.parameters.push(parse_header_line(raw, line, source)?),
            Section::Data => {
                let n = file.curves.len();
                let tokens = trimmed.split(|c: char| c.is_whitespace() || c == ',').filter(|t| !t.is_empty());
                if file.wrap {
                    if pending.is_empty() {
                        row_start = line;
                    }
                    for t in tokens {
                        pending.push(number(t, line, source, file.null)?);
                        if pending.len() > n {
                            return Err(err(line, format!("a wrapped row holds more than the {n} curves")));
                        }
                    }
                    if pending.len() == n {
                        for (column, v) in file.data.iter_mut().zip(pending.drain(..)) {
                            column.push(v);
                        }
                    }
                } else {
                    let values = tokens.map(|t| number(t, line, source, file.null)).collect::<Result<Vec<f64>, _>>()?;
                    if values.len() != n {
                        return Err(err(line, format!("{} values where the ~C section declares {n} curves", values.len())));
                    }
                    for (column, v) in file.data.iter_mut().zip(values) {
                        column.push(v);
                    }
                }
            }
        }
    }
    if !pending.is_empty() {
        return Err(err(row_start, format!("the last wrapped row has {} of {} values", pending.len(), file.curves.len())));
    }
    if !seen_version {
        return Err(err(1, "no ~V section".into()));
    }
    if section != Section::Data {
        return Err(err(text.lines().count().max(1), "no ~A section".into()));
    }
    Ok(file)
}

/// Writes LAS 2.0 text (unwrapped): the inverse of [`read`] for the
/// curves and values (NaN as the NULL value, −999.25 when none is given).
pub fn write(file: &LasFile) -> String {
    use std::fmt::Write;
    let null = file.null.unwrap_or(-999.25);
    let mut out = String::new();
    let _ = writeln!(out, "~VERSION INFORMATION\n VERS.   2.0 : CWLS LAS 2.0\n WRAP.   NO  : one line per depth step");
    let _ = writeln!(out, "~WELL INFORMATION");
    for i in &file.well {
        if !i.mnemonic.eq_ignore_ascii_case("NULL") {
            let _ = writeln!(out, " {}.{} {} : {}", i.mnemonic, i.unit, i.value, i.description);
        }
    }
    let _ = writeln!(out, " NULL. {null} : null value");
    let _ = writeln!(out, "~CURVE INFORMATION");
    for c in &file.curves {
        let _ = writeln!(out, " {}.{} {} : {}", c.mnemonic, c.unit, c.value, c.description);
    }
    if !file.parameters.is_empty() {
        let _ = writeln!(out, "~PARAMETER INFORMATION");
        for p in &file.parameters {
            let _ = writeln!(out, " {}.{} {} : {}", p.mnemonic, p.unit, p.value, p.description);
        }
    }
    let _ = writeln!(out, "~A");
    let rows = file.data.first().map_or(0, Vec::len);
    for r in 0..rows {
        let cells: Vec<String> = file.data.iter().map(|c| if c[r].is_nan() { format!("{null}") } else { format!("{:?}", c[r]) }).collect();
        let _ = writeln!(out, "{}", cells.join(" "));
    }
    out
}
