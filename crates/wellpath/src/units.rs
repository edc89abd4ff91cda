//! Unit conversion constants used at the edges (SI inside).

/// Metres per international foot.
pub const FT: f64 = 0.3048;
/// Metres per inch.
pub const INCH: f64 = 0.0254;
/// Radians per degree.
pub const DEG: f64 = std::f64::consts::PI / 180.0;
/// Converts a dogleg severity in rad/m to °/30 m.
pub fn dls_deg_per_30m(rad_per_m: f64) -> f64 {
    rad_per_m / DEG * 30.0
}
/// Converts a dogleg severity in rad/m to °/100 ft.
pub fn dls_deg_per_100ft(rad_per_m: f64) -> f64 {
    rad_per_m / DEG * 100.0 * FT
}
/// Converts a dogleg severity in °/100 ft to rad/m.
pub fn rad_per_m_from_deg_per_100ft(v: f64) -> f64 {
    v * DEG / (100.0 * FT)
}
/// Converts a dogleg severity in °/30 m to rad/m.
pub fn rad_per_m_from_deg_per_30m(v: f64) -> f64 {
    v * DEG / 30.0
}
