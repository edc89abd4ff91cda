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

/// A number for a CSV cell with `decimals` places; empty where the value
/// does not apply (NaN or infinite).
pub fn cell(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        String::new()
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
