//! Unit strings of rig logs to SI: the quantity and the affine map
//! `si = value × scale + offset`. Names are matched without case, spaces,
//! dots or dashes (`kN.m`, `KN-M` and `kn m` are one unit), so that the
//! spellings of WITS, WITSML, LAS headers and vendor exports all land.
//! The traps of `drilling-channels.md` are kept apart: `kkgf` is a
//! tonne-force, `kDaN` ten kilonewtons, WITSML's `c/s` revolutions a second.

/// What a unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// m.
    Length,
    /// N.
    Force,
    /// N·m.
    Torque,
    /// rev/s (rotation speed; SI here is revolutions per second).
    RotationSpeed,
    /// m/s.
    Speed,
    /// Pa.
    Pressure,
    /// m³/s.
    FlowRate,
    /// kg/m³.
    Density,
    /// s.
    Time,
    /// No unit (codes, counts, ratios).
    Dimensionless,
}

impl Quantity {
    /// The SI unit's symbol.
    pub fn si_symbol(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Force => "N",
            Quantity::Torque => "N.m",
            Quantity::RotationSpeed => "rev/s",
            Quantity::Speed => "m/s",
            Quantity::Pressure => "Pa",
            Quantity::FlowRate => "m3/s",
            Quantity::Density => "kg/m3",
            Quantity::Time => "s",
            Quantity::Dimensionless => "",
        }
    }
}

/// A unit: what it measures and how to reach SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// The quantity.
    pub quantity: Quantity,
    /// SI value = value × scale + offset.
    pub scale: f64,
    /// Offset, SI units (zero except for temperatures, not read yet).
    pub offset: f64,
}

impl Unit {
    /// A value in this unit, in SI.
    pub fn to_si(&self, v: f64) -> f64 {
        v * self.scale + self.offset
    }
}

const G: f64 = 9.806_65;
const LBF: f64 = 4.448_221_615_260_5;
const FT: f64 = 0.3048;
const INCH: f64 = 0.0254;
const PSI: f64 = 6_894.757_293_168;
const US_GAL: f64 = 3.785_411_784e-3;
const LBM: f64 = 0.453_592_37;

/// Every accepted spelling (normalised: lower case, no spaces, dots, dashes,
/// underscores) with its quantity and scale to SI.
const UNITS: &[(&str, Quantity, f64)] = &[
    // Length.
    ("m", Quantity::Length, 1.0),
    ("meter", Quantity::Length, 1.0),
    ("metre", Quantity::Length, 1.0),
    ("meters", Quantity::Length, 1.0),
    ("metres", Quantity::Length, 1.0),
    ("cm", Quantity::Length, 0.01),
    ("mm", Quantity::Length, 1e-3),
    ("ft", Quantity::Length, FT),
    ("f", Quantity::Length, FT),
    ("feet", Quantity::Length, FT),
    ("usft", Quantity::Length, 1200.0 / 3937.0),
    ("in", Quantity::Length, INCH),
    ("inch", Quantity::Length, INCH),
    // Force.
    ("n", Quantity::Force, 1.0),
    ("kn", Quantity::Force, 1e3),
    ("dan", Quantity::Force, 10.0),
    ("kdan", Quantity::Force, 1e4),
    ("kdn", Quantity::Force, 1e4),
    ("lbf", Quantity::Force, LBF),
    ("lb", Quantity::Force, LBF),
    ("lbs", Quantity::Force, LBF),
    ("klbf", Quantity::Force, 1e3 * LBF),
    ("klb", Quantity::Force, 1e3 * LBF),
    ("klbs", Quantity::Force, 1e3 * LBF),
    ("kip", Quantity::Force, 1e3 * LBF),
    ("kips", Quantity::Force, 1e3 * LBF),
    ("kgf", Quantity::Force, G),
    ("kkgf", Quantity::Force, 1e3 * G),
    ("tf", Quantity::Force, 1e3 * G),
    ("tonf", Quantity::Force, 1e3 * G),
    ("tonnef", Quantity::Force, 1e3 * G),
    // Torque.
    ("nm", Quantity::Torque, 1.0),
    ("knm", Quantity::Torque, 1e3),
    ("dannm", Quantity::Torque, 10.0),
    ("ftlbf", Quantity::Torque, FT * LBF),
    ("ftlb", Quantity::Torque, FT * LBF),
    ("ftlbs", Quantity::Torque, FT * LBF),
    ("lbfft", Quantity::Torque, FT * LBF),
    ("kftlbf", Quantity::Torque, 1e3 * FT * LBF),
    ("kftlb", Quantity::Torque, 1e3 * FT * LBF),
    ("kftlbs", Quantity::Torque, 1e3 * FT * LBF),
    ("klbfft", Quantity::Torque, 1e3 * FT * LBF),
    ("kgfm", Quantity::Torque, G),
    // Rotation speed.
    ("rpm", Quantity::RotationSpeed, 1.0 / 60.0),
    ("rev/min", Quantity::RotationSpeed, 1.0 / 60.0),
    ("r/min", Quantity::RotationSpeed, 1.0 / 60.0),
    ("c/min", Quantity::RotationSpeed, 1.0 / 60.0),
    ("rev/s", Quantity::RotationSpeed, 1.0),
    ("c/s", Quantity::RotationSpeed, 1.0),
    ("rps", Quantity::RotationSpeed, 1.0),
    ("rad/s", Quantity::RotationSpeed, 1.0 / std::f64::consts::TAU),
    // Speed (ROP, block speed).
    ("m/s", Quantity::Speed, 1.0),
    ("m/h", Quantity::Speed, 1.0 / 3600.0),
    ("m/hr", Quantity::Speed, 1.0 / 3600.0),
    ("m/min", Quantity::Speed, 1.0 / 60.0),
    ("ft/h", Quantity::Speed, FT / 3600.0),
    ("ft/hr", Quantity::Speed, FT / 3600.0),
    ("ft/min", Quantity::Speed, FT / 60.0),
    ("ft/s", Quantity::Speed, FT),
    // Pressure.
    ("pa", Quantity::Pressure, 1.0),
    ("kpa", Quantity::Pressure, 1e3),
    ("mpa", Quantity::Pressure, 1e6),
    ("bar", Quantity::Pressure, 1e5),
    ("psi", Quantity::Pressure, PSI),
    ("psig", Quantity::Pressure, PSI),
    ("kpsi", Quantity::Pressure, 1e3 * PSI),
    // Flow rate.
    ("m3/s", Quantity::FlowRate, 1.0),
    ("m3/min", Quantity::FlowRate, 1.0 / 60.0),
    ("m3/h", Quantity::FlowRate, 1.0 / 3600.0),
    ("l/min", Quantity::FlowRate, 1e-3 / 60.0),
    ("lpm", Quantity::FlowRate, 1e-3 / 60.0),
    ("l/s", Quantity::FlowRate, 1e-3),
    ("gpm", Quantity::FlowRate, US_GAL / 60.0),
    ("galus/min", Quantity::FlowRate, US_GAL / 60.0),
    ("usgal/min", Quantity::FlowRate, US_GAL / 60.0),
    ("bbl/min", Quantity::FlowRate, 0.158_987_294_928 / 60.0),
    // Density.
    ("kg/m3", Quantity::Density, 1.0),
    ("g/cm3", Quantity::Density, 1e3),
    ("g/cc", Quantity::Density, 1e3),
    ("sg", Quantity::Density, 1e3),
    ("ppg", Quantity::Density, LBM / US_GAL),
    ("lbm/gal", Quantity::Density, LBM / US_GAL),
    ("lb/gal", Quantity::Density, LBM / US_GAL),
    // Time.
    ("s", Quantity::Time, 1.0),
    ("sec", Quantity::Time, 1.0),
    ("ms", Quantity::Time, 1e-3),
    ("min", Quantity::Time, 60.0),
    ("h", Quantity::Time, 3600.0),
    ("hr", Quantity::Time, 3600.0),
    ("d", Quantity::Time, 86_400.0),
    // No unit.
    ("", Quantity::Dimensionless, 1.0),
    ("unitless", Quantity::Dimensionless, 1.0),
    ("none", Quantity::Dimensionless, 1.0),
    ("%", Quantity::Dimensionless, 0.01),
];

/// Lower case without spaces, dots, dashes, underscores or a leading/trailing
/// bracket: the key the table is matched on.
pub fn normalise(unit: &str) -> String {
    unit.trim()
        .trim_start_matches(['[', '('])
        .trim_end_matches([']', ')'])
        .chars()
        .filter(|c| !matches!(c, ' ' | '.' | '-' | '_' | '·' | '*'))
        .flat_map(char::to_lowercase)
        .map(|c| if c == '³' { '3' } else { c })
        .collect()
}

/// The unit spelled `unit`, or None when it is not known.
pub fn parse(unit: &str) -> Option<Unit> {
    let key = normalise(unit);
    UNITS.iter().find(|(name, _, _)| *name == key).map(|&(_, quantity, scale)| Unit { quantity, scale, offset: 0.0 })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_traps_are_kept_apart() {
        // drilling-channels.md: kkgf is a tonne-force (9806.65 N), not a
        // kilonewton; WITS KDN is 10 kN; WITSML c/s is rev/s; spellings of
        // one unit land on it.
        let si = |u: &str| parse(u).map(|u| u.to_si(1.0));
        assert_eq!(si("kkgf"), Some(9_806.65));
        assert_eq!(si("kN"), Some(1e3));
        assert_eq!(si("KDN"), Some(1e4));
        assert_eq!(si("kDaN"), Some(1e4));
        assert_eq!(si("c/s"), Some(1.0));
        assert_eq!(si("rpm"), Some(1.0 / 60.0));
        for torque in ["kN.m", "KN-M", "kn m", "kN·m"] {
            assert_eq!(si(torque), Some(1e3), "{torque}");
        }
        assert_eq!(parse("ft.lbf").unwrap().quantity, Quantity::Torque);
        assert_eq!(parse("[klbf]").unwrap().quantity, Quantity::Force);
        assert!(parse("furlong").is_none());
    }
}
