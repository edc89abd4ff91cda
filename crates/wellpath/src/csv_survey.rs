//! Reading surveys from CSV files whose header names each column and its unit.
//!
//! Accepted headers (case and spacing ignored): `md_ft`, `md_m`, `MD (ft)`,
//! `MD [m]`, `Measured Depth (ft)`; `inc_deg`, `Inc (deg)`, `Inclination (rad)`;
//! `azi_deg`, `Azi (deg)`, `Azimuth (deg)`, `az_deg`. Other columns are ignored.

use crate::error::SurveyError;
use crate::survey::{Station, Survey, TieOn};
use crate::units::{DEG, FT};

#[derive(Clone, Copy, PartialEq)]
enum Quantity {
    Md,
    Inc,
    Azi,
}

/// Splits a header cell into a normalised name and unit.
fn split_header(cell: &str) -> (String, Option<String>) {
    let c = cell.trim().to_ascii_lowercase();
    for (open, close) in [('(', ')'), ('[', ']')] {
        if let (Some(a), Some(b)) = (c.find(open), c.rfind(close)) {
            if b > a {
                return (c[..a].trim().to_string(), Some(c[a + 1..b].trim().to_string()));
            }
        }
    }
    match c.rsplit_once('_') {
        Some((name, unit)) => (name.trim().to_string(), Some(unit.trim().to_string())),
        None => (c, None),
    }
}

fn quantity(name: &str) -> Option<Quantity> {
    match name.replace([' ', '_', '.'], "").as_str() {
        "md" | "measureddepth" | "depth" | "mdepth" => Some(Quantity::Md),
        "inc" | "incl" | "inclination" => Some(Quantity::Inc),
        "azi" | "az" | "azm" | "azimuth" => Some(Quantity::Azi),
        _ => None,
    }
}

fn scale(q: Quantity, unit: &str) -> Option<f64> {
    match (q, unit) {
        (Quantity::Md, "m" | "meter" | "meters" | "metre" | "metres") => Some(1.0),
        (Quantity::Md, "ft" | "feet" | "foot" | "usft") => Some(FT),
        (Quantity::Inc | Quantity::Azi, "deg" | "degree" | "degrees" | "°") => Some(DEG),
        (Quantity::Inc | Quantity::Azi, "rad" | "radian" | "radians") => Some(1.0),
        _ => None,
    }
}

fn err(file: &str, msg: String) -> SurveyError {
    SurveyError::Csv(format!("{file}: {msg}"))
}

/// Parses a survey from CSV text. `file` names the source in messages.
pub fn parse_survey_csv(text: &str, file: &str, tie_on: Option<TieOn>) -> Result<Survey, SurveyError> {
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).flexible(false).from_reader(text.as_bytes());
    let headers = reader.headers().map_err(|e| err(file, format!("cannot read the header: {e}")))?.clone();
    let mut cols: [Option<(usize, f64)>; 3] = [None; 3];
    for (i, cell) in headers.iter().enumerate() {
        let (name, unit) = split_header(cell);
        let Some(q) = quantity(&name) else { continue };
        let label = ["measured depth", "inclination", "azimuth"][q as usize];
        let unit = unit.ok_or_else(|| err(file, format!("column '{cell}' ({label}) has no unit; write it as e.g. 'md_ft' or 'MD (m)'")))?;
        let k = scale(q, &unit).ok_or_else(|| {
            let expect = if q == Quantity::Md { "m or ft" } else { "deg or rad" };
            err(file, format!("column '{cell}': unknown unit '{unit}' for {label}, expected {expect}"))
        })?;
        if cols[q as usize].is_some() {
            return Err(err(file, format!("column '{cell}': {label} appears twice")));
        }
        cols[q as usize] = Some((i, k));
    }
    let names = ["measured depth (md_ft / md_m)", "inclination (inc_deg)", "azimuth (azi_deg)"];
    let mut idx = [(0usize, 0f64); 3];
    for q in 0..3 {
        idx[q] = cols[q].ok_or_else(|| err(file, format!("header has no {} column", names[q])))?;
    }
    let mut stations = Vec::with_capacity(text.len() / 16);
    let mut record = csv::StringRecord::new();
    for row in 2.. {
        if !reader.read_record(&mut record).map_err(|e| err(file, format!("row {row}: {e}")))? {
            break;
        }
        let mut v = [0.0; 3];
        for q in 0..3 {
            let (c, k) = idx[q];
            let cell = record.get(c).unwrap_or("");
            let x: f64 = cell.parse().map_err(|_| err(file, format!("row {row}, column '{}': '{cell}' is not a number", &headers[c])))?;
            if !x.is_finite() {
                return Err(err(file, format!("row {row}, column '{}': '{cell}' is not a finite number", &headers[c])));
            }
            v[q] = x * k;
        }
        stations.push(Station { md: v[0], inc: v[1], azi: v[2] });
    }
    let result = match tie_on {
        Some(t) => Survey::with_tie_on(stations, t),
        None => Survey::new(stations),
    };
    result.map_err(|e| match e {
        SurveyError::NonIncreasingMd { row, md_m, prev_m } => {
            err(file, format!("row {}: measured depth {md_m} m is not greater than the previous {prev_m} m", row + 1))
        }
        SurveyError::InclinationRange { row, inc_deg } => err(file, format!("row {}: inclination {inc_deg}° is outside 0..=180°", row + 1)),
        other => err(file, other.to_string()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_both_header_styles() {
        let a = parse_survey_csv("md_ft,inc_deg,azi_deg\n0,0,0\n1000,10,45\n", "a.csv", None).unwrap();
        let b = parse_survey_csv("MD (ft),Inc (deg),Azi (deg)\n0,0,0\n1000,10,45\n", "b.csv", None).unwrap();
        assert_eq!(a, b);
        assert!((a.stations()[1].md - 304.8).abs() < 1e-12);
        let c = parse_survey_csv("Measured Depth [m],Inclination (rad),Azimuth (deg),TVD (m)\n0,0,0,0\n10,0.1,5,9.9\n", "c.csv", None).unwrap();
        assert!((c.stations()[1].inc - 0.1).abs() < 1e-15);
    }

    #[test]
    fn messages_name_row_and_column() {
        let e = parse_survey_csv("md,inc_deg,azi_deg\n0,0,0\n", "s.csv", None).unwrap_err().to_string();
        assert!(e.contains("s.csv") && e.contains("no unit"), "{e}");
        let e = parse_survey_csv("md_yd,inc_deg,azi_deg\n0,0,0\n", "s.csv", None).unwrap_err().to_string();
        assert!(e.contains("unknown unit 'yd'"), "{e}");
        let e = parse_survey_csv("md_m,inc_deg,azi_deg\n0,0,0\n10,x,0\n", "s.csv", None).unwrap_err().to_string();
        assert!(e.contains("row 3") && e.contains("inc_deg"), "{e}");
        let e = parse_survey_csv("md_m,inc_deg,azi_deg\n0,0,0\n10,1,0\n10,2,0\n", "s.csv", None).unwrap_err().to_string();
        assert!(e.contains("row 4") && e.contains("not greater"), "{e}");
        let e = parse_survey_csv("md_m,inc_deg\n0,0\n", "s.csv", None).unwrap_err().to_string();
        assert!(e.contains("no azimuth"), "{e}");
        let e = parse_survey_csv("md_m,inc_deg,azi_deg\n0,0,0\n10,NaN,0\n", "s.csv", None).unwrap_err().to_string();
        assert!(e.contains("not a finite"), "{e}");
    }
}
