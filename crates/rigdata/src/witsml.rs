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

/// One element's simple children: (tag, text, uom).
type Fields = Vec<(String, String, String)>;

/// Every `item` element (e.g. `trajectoryStation`) in `text` with its simple
/// children's text and `uom`, plus the line it starts on.
fn items(text: &str, item: &str, source: &str) -> Result<Vec<(Fields, usize)>, RigDataError> {
    let err = |pos: usize, message: String| RigDataError::Format { file: source.to_string(), line: line_of(text, pos), message };
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut out = Vec::new();
    let mut current: Option<(Fields, usize)> = None;
    let mut depth_in_item = 0usize;
    let mut tag = (String::new(), String::new());
    loop {
        let pos = reader.buffer_position() as usize;
        match reader.read_event().map_err(|e| err(pos, format!("not well-formed XML: {e}")))? {
            Event::Start(e) => {
                let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                if name == item && current.is_none() {
                    current = Some((Vec::new(), line_of(text, pos)));
                    depth_in_item = 0;
                } else if current.is_some() {
                    depth_in_item += 1;
                    let uom = e
                        .attributes()
                        .flatten()
                        .find(|a| a.key.local_name().as_ref() == b"uom")
                        .map(|a| String::from_utf8_lossy(&a.value).into_owned())
                        .unwrap_or_default();
                    tag = (name, uom);
                }
            }
            Event::Text(t) => {
                if let Some((fields, _)) = current.as_mut() {
                    if depth_in_item == 1 {
                        let v = t.unescape().map_err(|e| err(pos, format!("bad text: {e}")))?.into_owned();
                        fields.push((tag.0.clone(), v, tag.1.clone()));
                    }
                }
            }
            Event::End(e) if current.is_some() => {
                if depth_in_item == 0 && e.local_name().as_ref() == item.as_bytes() {
                    out.extend(current.take());
                } else {
                    depth_in_item = depth_in_item.saturating_sub(1);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(out)
}

/// The SI factor of a WITSML `uom` for lengths and angles.
fn uom_factor(uom: &str) -> Option<f64> {
    match uom {
        "m" => Some(1.0),
        "ft" => Some(0.3048),
        "in" => Some(0.0254),
        "rad" => Some(1.0),
        "dega" | "deg" => Some(std::f64::consts::PI / 180.0),
        _ => None,
    }
}

/// Field `name` of an item as a measure in SI.
fn measure(fields: &Fields, name: &str, line: usize, source: &str) -> Result<Option<f64>, RigDataError> {
    let Some((_, text, uom)) = fields.iter().find(|f| f.0 == name) else { return Ok(None) };
    let err = |message: String| RigDataError::Format { file: source.to_string(), line, message };
    let v: f64 = text.trim().parse().map_err(|_| err(format!("{name}: '{text}' is not a number")))?;
    let k = uom_factor(uom).ok_or_else(|| err(format!("{name}: unit '{uom}' is not read (m, ft, in, rad, dega)")))?;
    Ok(Some(v * k))
}

/// A trajectory station: MD m, inclination and azimuth rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// MD, m.
    pub md: f64,
    /// Inclination, rad.
    pub inc: f64,
    /// Azimuth, rad.
    pub azi: f64,
}

/// The stations of every `trajectory` in the text, sorted by MD.
pub fn read_trajectory(text: &str, source: &str) -> Result<Vec<Station>, RigDataError> {
    let mut out = Vec::new();
    for (f, line) in items(text, "trajectoryStation", source)? {
        let get = |n: &str| -> Result<f64, RigDataError> {
            measure(&f, n, line, source)?.ok_or_else(|| RigDataError::Format {
                file: source.to_string(),
                line,
                message: format!("trajectoryStation without {n}"),
            })
        };
        out.push(Station { md: get("md")?, inc: get("incl")?, azi: get("azi")? });
    }
    out.sort_by(|a, b| a.md.total_cmp(&b.md));
    Ok(out)
}

/// A tubular component: its WITSML type, sequence (1 at the bit), OD, ID
/// and length, m.
#[derive(Debug, Clone, PartialEq)]
pub struct TubularComponent {
    /// `typeTubularComp`.
    pub kind: String,
    /// `sequence`.
    pub sequence: i64,
    /// OD, m.
    pub od: f64,
    /// ID, m (0 when not given).
    pub id: f64,
    /// Length, m.
    pub length: f64,
}

/// The components of each `tubular` in the text: (its name, components in
/// sequence order).
pub fn read_tubulars(text: &str, source: &str) -> Result<Vec<(String, Vec<TubularComponent>)>, RigDataError> {
    // Tubular names and their spans: components are read per tubular by
    // splitting the text at each <tubular ...> start (one per file in Volve).
    let mut out = Vec::new();
    for piece in text.split("<tubular ").skip(1) {
        let body = piece.split("</tubular>").next().unwrap_or(piece);
        let chunk = format!("<tubular {body}</tubular>");
        let chunk = chunk.as_str();
        let name = chunk.split("<name>").nth(1).and_then(|s| s.split("</name>").next()).unwrap_or("tubular").to_string();
        let mut comps = Vec::new();
        for (f, line) in items(chunk, "tubularComponent", source)? {
            let err = |m: String| RigDataError::Format { file: source.to_string(), line, message: m };
            let text_of = |n: &str| f.iter().find(|x| x.0 == n).map(|x| x.1.trim().to_string());
            let len = measure(&f, "len", line, source)?.ok_or_else(|| err("tubularComponent without len".into()))?;
            comps.push(TubularComponent {
                kind: text_of("typeTubularComp").unwrap_or_else(|| "other".into()),
                sequence: text_of("sequence").and_then(|s| s.parse().ok()).unwrap_or(0),
                od: measure(&f, "od", line, source)?.ok_or_else(|| err("tubularComponent without od".into()))?,
                id: measure(&f, "id", line, source)?.unwrap_or(0.0),
                length: len,
            });
        }
        comps.sort_by_key(|c| c.sequence);
        out.push((name, comps));
    }
    Ok(out)
}

/// A wellbore geometry section: `typeHoleCasing`, MD top and bottom, ID, m.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometrySection {
    /// `typeHoleCasing` (casing, riser, liner, open hole, …).
    pub kind: String,
    /// Top MD, m.
    pub md_top: f64,
    /// Bottom MD, m.
    pub md_bottom: f64,
    /// Inner diameter, m.
    pub id: f64,
}

/// The sections of every `wbGeometry` in the text, by bottom MD.
pub fn read_geometry(text: &str, source: &str) -> Result<Vec<GeometrySection>, RigDataError> {
    let mut out = Vec::new();
    for (f, line) in items(text, "wbGeometrySection", source)? {
        let err = |m: String| RigDataError::Format { file: source.to_string(), line, message: m };
        out.push(GeometrySection {
            kind: f.iter().find(|x| x.0 == "typeHoleCasing").map_or("open hole".into(), |x| x.1.trim().to_string()),
            md_top: measure(&f, "mdTop", line, source)?.ok_or_else(|| err("wbGeometrySection without mdTop".into()))?,
            md_bottom: measure(&f, "mdBottom", line, source)?.ok_or_else(|| err("wbGeometrySection without mdBottom".into()))?,
            id: measure(&f, "idSection", line, source)?.ok_or_else(|| err("wbGeometrySection without idSection".into()))?,
        });
    }
    out.sort_by(|a, b| a.md_bottom.total_cmp(&b.md_bottom));
    Ok(out)
}
