//! Units used in tables and plots (field or SI), chosen by `--units`.

use clap::ValueEnum;

/// The unit system of tables and plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum UnitSystem {
    /// ft, klbf, kft·lbf, lbf/ft, °/100 ft, ksi.
    #[default]
    Field,
    /// m, kN, kN·m, N/m, °/30 m, MPa.
    Si,
}

/// Converters from SI for display, with their labels.
#[derive(Debug, Clone, Copy)]
pub struct Display {
    /// Length unit.
    pub length: (&'static str, f64),
    /// Force unit.
    pub force: (&'static str, f64),
    /// Torque unit.
    pub torque: (&'static str, f64),
    /// Wall force per length unit.
    pub line_force: (&'static str, f64),
    /// Stress unit.
    pub stress: (&'static str, f64),
    /// Weight per length (same as line force).
    pub dls_label: &'static str,
    /// True for field units.
    pub field: bool,
}

/// A number with a fixed count of decimals, formatted without the cost of
/// std's exact decimal expansion (10⁶-row tables are written in a fraction
/// of a second); empty where the value does not apply (NaN or infinite).
/// Honours width and alignment (`{:>10}`).
#[derive(Debug, Clone, Copy)]
pub struct Fixed(pub f64, pub usize);

/// `Fixed(v, decimals)`: a CSV cell or table number.
pub fn cell(v: f64, decimals: usize) -> Fixed {
    Fixed(v, decimals)
}

impl std::fmt::Display for Fixed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Fixed(v, decimals) = *self;
        if !v.is_finite() {
            return f.pad("");
        }
        let decimals = decimals.min(9);
        let scale = 10u64.pow(decimals as u32);
        let scaled = (v.abs() * scale as f64).round_ties_even();
        if scaled >= 9.0e15 {
            return f.pad(&format!("{v:.decimals$}"));
        }
        let n = scaled as u64;
        let mut buf = [0u8; 48];
        let mut end = buf.len();
        let mut push = |b: u8| {
            end -= 1;
            buf[end] = b;
        };
        let (mut int, mut frac) = (n / scale, n % scale);
        for _ in 0..decimals {
            push(b'0' + (frac % 10) as u8);
            frac /= 10;
        }
        if decimals > 0 {
            push(b'.');
        }
        loop {
            push(b'0' + (int % 10) as u8);
            int /= 10;
            if int == 0 {
                break;
            }
        }
        if v < 0.0 && n > 0 {
            push(b'-');
        }
        f.pad(std::str::from_utf8(&buf[end..]).expect("ASCII digits"))
    }
}

const LBF: f64 = 4.448_221_615_260_5;
const FT: f64 = 0.3048;

impl Display {
    /// Converters for a unit system.
    pub fn new(u: UnitSystem) -> Self {
        match u {
            UnitSystem::Field => Display {
                length: ("ft", FT),
                force: ("klbf", 1e3 * LBF),
                torque: ("kft·lbf", 1e3 * LBF * FT),
                line_force: ("lbf/ft", LBF / FT),
                stress: ("ksi", 6.894_757_293e6),
                dls_label: "°/100ft",
                field: true,
            },
            UnitSystem::Si => Display {
                length: ("m", 1.0),
                force: ("kN", 1e3),
                torque: ("kN·m", 1e3),
                line_force: ("N/m", 1.0),
                stress: ("MPa", 1e6),
                dls_label: "°/30m",
                field: false,
            },
        }
    }
    /// Length in display units.
    pub fn len(&self, m: f64) -> f64 {
        m / self.length.1
    }
    /// Force in display units.
    pub fn force(&self, n: f64) -> f64 {
        n / self.force.1
    }
    /// Torque in display units.
    pub fn torque(&self, nm: f64) -> f64 {
        nm / self.torque.1
    }
    /// Wall force per length in display units.
    pub fn line(&self, n_per_m: f64) -> f64 {
        n_per_m / self.line_force.1
    }
    /// Stress in display units.
    pub fn stress(&self, pa: f64) -> f64 {
        pa / self.stress.1
    }
    /// DLS (rad/m) in display units.
    pub fn dls(&self, rad_per_m: f64) -> f64 {
        if self.field {
            wellpath::units::dls_deg_per_100ft(rad_per_m)
        } else {
            wellpath::units::dls_deg_per_30m(rad_per_m)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_matches_std_formatting() {
        for &v in &[0.0, 1.0, -1.0, 0.5, 123.456_789, -0.000_04, 9_999.999_96, 1e14 + 0.25, 3.0e-7, -2.5e6] {
            for d in [0, 2, 4] {
                let ours = format!("{}", Fixed(v, d));
                let std = format!("{v:.d$}");
                let std = if std.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { std.trim_start_matches('-').to_string() } else { std };
                assert_eq!(ours, std, "{v} to {d} places");
            }
        }
        assert_eq!(format!("{:>8}", Fixed(-1.5, 1)), "    -1.5");
        assert_eq!(format!("{}", Fixed(f64::NAN, 2)), "");
    }
}
