//! Values with units, as written in case files: `"8.5 in"`, `"10 ppg"`,
//! `"19.5 lb/ft"`, `"2500 m"`. Each quantity accepts a fixed list of units
//! and converts to SI; a bare number or an unknown unit is an error.

use std::fmt;

/// Physical quantities read from case files.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Length, m.
    Length,
    /// Density, kg/m³.
    Density,
    /// Weight per length, N/m.
    LinearWeight,
    /// Force, N.
    Force,
    /// Torque, N·m.
    Torque,
    /// Angle, rad.
    Angle,
    /// Dogleg severity, rad/m.
    Dls,
    /// Axial speed, m/s.
    Speed,
    /// Rotary speed, rev/min.
    Rotation,
    /// Stress or modulus, Pa.
    Stress,
    /// Pressure, Pa.
    Pressure,
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Quantity::Length => "a length",
            Quantity::Density => "a density",
            Quantity::LinearWeight => "a weight per length",
            Quantity::Force => "a force",
            Quantity::Torque => "a torque",
            Quantity::Angle => "an angle",
            Quantity::Dls => "a dogleg severity",
            Quantity::Speed => "a speed",
            Quantity::Rotation => "a rotary speed",
            Quantity::Stress => "a stress",
            Quantity::Pressure => "a pressure",
        })
    }
}

const LBF: f64 = 4.448_221_615_260_5;
const FT: f64 = 0.3048;
const INCH: f64 = 0.0254;
const LB: f64 = 0.453_592_37;
const G: f64 = 9.80665;
const GALLON: f64 = 3.785_411_784e-3;
const PSI: f64 = 6_894.757_293_168;

/// Units accepted for a quantity, with their factor to SI.
pub fn units(q: Quantity) -> &'static [(&'static str, f64)] {
    match q {
        Quantity::Length => &[("m", 1.0), ("ft", FT), ("in", INCH), ("mm", 1e-3), ("cm", 1e-2), ("km", 1e3)],
        Quantity::Density => &[("kg/m3", 1.0), ("ppg", LB / GALLON), ("sg", 1000.0), ("g/cm3", 1000.0), ("lb/ft3", LB / (FT * FT * FT))],
        Quantity::LinearWeight => &[("n/m", 1.0), ("lb/ft", LB * G / FT), ("lbf/ft", LBF / FT), ("kg/m", G), ("ppf", LB * G / FT)],
        Quantity::Force => &[("n", 1.0), ("kn", 1e3), ("lbf", LBF), ("klbf", 1e3 * LBF), ("kip", 1e3 * LBF), ("tonf", 1e3 * G), ("kgf", G)],
        Quantity::Torque => &[
            ("n.m", 1.0),
            ("nm", 1.0),
            ("kn.m", 1e3),
            ("knm", 1e3),
            ("ft.lbf", FT * LBF),
            ("ft.lb", FT * LBF),
            ("lbf.ft", FT * LBF),
            ("kft.lbf", 1e3 * FT * LBF),
            ("klbf.ft", 1e3 * FT * LBF),
        ],
        Quantity::Angle => &[("deg", std::f64::consts::PI / 180.0), ("rad", 1.0)],
        Quantity::Dls => &[("deg/30m", std::f64::consts::PI / 180.0 / 30.0), ("deg/100ft", std::f64::consts::PI / 180.0 / (100.0 * FT)), ("rad/m", 1.0)],
        Quantity::Speed => &[
            ("m/s", 1.0),
            ("m/min", 1.0 / 60.0),
            ("m/h", 1.0 / 3600.0),
            ("m/hr", 1.0 / 3600.0),
            ("ft/s", FT),
            ("ft/min", FT / 60.0),
            ("ft/h", FT / 3600.0),
            ("ft/hr", FT / 3600.0),
        ],
        Quantity::Rotation => &[("rpm", 1.0)],
        Quantity::Stress => &[("pa", 1.0), ("kpa", 1e3), ("mpa", 1e6), ("gpa", 1e9), ("psi", PSI), ("ksi", 1e3 * PSI)],
        Quantity::Pressure => &[("pa", 1.0), ("kpa", 1e3), ("mpa", 1e6), ("bar", 1e5), ("psi", PSI)],
    }
}

/// Largest magnitude (SI) of each quantity a case can hold: far beyond any
/// well or string, so that only a wrong unit or a typo trips it, and every
/// product the models form stays finite.
pub fn limit(q: Quantity) -> f64 {
    match q {
        Quantity::Length => 1e6,
        Quantity::Density => 1e5,
        Quantity::LinearWeight => 1e6,
        Quantity::Force => 1e9,
        Quantity::Torque => 1e8,
        Quantity::Angle => 100.0,
        Quantity::Dls => 1.0,
        Quantity::Speed => 100.0,
        Quantity::Rotation => 1e4,
        Quantity::Stress => 1e13,
        Quantity::Pressure => 1e10,
    }
}

/// Normalises a unit spelling: lower case, no spaces, `·`/`-`/`*` → `.`, `³` → 3, `°` → deg.
fn normalise(unit: &str) -> String {
    unit.trim()
        .to_lowercase()
        .replace(' ', "")
        .replace(['·', '-', '*'], ".")
        .replace('³', "3")
        .replace('°', "deg")
        .replace("degrees", "deg")
        .replace("lbm", "lb")
        .replace("m^3", "m3")
        .replace("ft^3", "ft3")
        .replace("cm^3", "cm3")
}

/// Parses `"<number> <unit>"` as `q`, returning the SI value.
pub fn parse(text: &str, q: Quantity) -> Result<f64, String> {
    let t = text.trim();
    let split = t.find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))).unwrap_or(t.len());
    // "1e3 m": the exponent's 'e' is part of the number only when a digit follows.
    let (num, unit) = t.split_at(split);
    let accepted = || units(q).iter().map(|u| u.0).collect::<Vec<_>>().join(", ");
    if unit.trim().is_empty() {
        return Err(format!("'{t}' has no unit; expected {q} in one of: {}", accepted()));
    }
    let value: f64 = num.trim().parse().map_err(|_| format!("'{t}' does not start with a number"))?;
    if !value.is_finite() {
        return Err(format!("'{t}' is not a finite number"));
    }
    let u = normalise(unit);
    let factor = units(q)
        .iter()
        .find(|(name, _)| *name == u)
        .map(|u| u.1)
        .ok_or_else(|| format!("'{t}': unknown unit '{}' for {q}; expected one of: {}", unit.trim(), accepted()))?;
    let si = value * factor;
    if si.abs() > limit(q) {
        return Err(format!("'{t}' is larger than a case can hold for {q} (its magnitude at most {:e} in SI units)", limit(q)));
    }
    Ok(si)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_field_and_si_units() {
        assert!((parse("8.5 in", Quantity::Length).unwrap() - 0.2159).abs() < 1e-12);
        assert!((parse("2500 m", Quantity::Length).unwrap() - 2500.0).abs() < 1e-12);
        assert!((parse("10 ppg", Quantity::Density).unwrap() - 1198.264).abs() < 1e-3);
        assert!((parse("19.5 lb/ft", Quantity::LinearWeight).unwrap() - 284.58).abs() < 1e-2);
        assert!((parse("50 klbf", Quantity::Force).unwrap() - 222_411.08).abs() < 1e-1);
        assert!((parse("10 kft·lbf", Quantity::Torque).unwrap() - 13_558.18).abs() < 1e-1);
        assert!((parse("3 °/30m", Quantity::Dls).unwrap() - 3f64.to_radians() / 30.0).abs() < 1e-15);
        assert!((parse("1e3 m", Quantity::Length).unwrap() - 1000.0).abs() < 1e-12);
        assert!((parse("-2 deg", Quantity::Angle).unwrap() + 2f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn rejects_missing_and_unknown_units() {
        assert!(parse("8.5", Quantity::Length).unwrap_err().contains("no unit"));
        assert!(parse("8.5 furlong", Quantity::Length).unwrap_err().contains("unknown unit"));
        assert!(parse("ppg", Quantity::Density).unwrap_err().contains("number"));
        assert!(parse("NaN m", Quantity::Length).is_err());
        assert!(parse("1e300 lb/ft", Quantity::LinearWeight).unwrap_err().contains("larger than a case can hold for a weight per length"));
    }
}
