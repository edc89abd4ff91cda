//! Pipe material.

use crate::error::ModelError;

/// Elastic and strength properties of the pipe steel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus, Pa (default 206.8 GPa = 30·10⁶ psi).
    pub youngs_modulus: f64,
    /// Shear modulus, Pa (default 79.3 GPa = 11.5·10⁶ psi).
    pub shear_modulus: f64,
    /// Density, kg/m³ (default 7850).
    pub density: f64,
    /// Minimum yield strength, Pa (default 517.1 MPa = 75 ksi, grade E-75,
    /// the lowest API drill-pipe grade, so that an unstated grade is conservative).
    pub yield_strength: f64,
}

impl Default for Material {
    fn default() -> Self {
        Material { youngs_modulus: 206.8e9, shear_modulus: 79.3e9, density: 7850.0, yield_strength: 75.0 * KSI }
    }
}

/// One ksi in Pa.
pub const KSI: f64 = 6.894_757_293e6;

impl Material {
    /// Steel of an API grade name (E-75, X-95, G-105, S-135, or a collar /
    /// HWDP grade such as "110 ksi" given as `DS-110`/`110`): the number is the
    /// minimum yield in ksi.
    pub fn steel_grade(grade: &str) -> Result<Material, ModelError> {
        let digits: String = grade.chars().filter(|c| c.is_ascii_digit()).collect();
        let ksi: f64 = digits.parse().map_err(|_| ModelError::Invalid {
            item: format!("grade '{grade}'"),
            message: "expected an API grade such as E-75, X-95, G-105, S-135 (yield in ksi)".into(),
        })?;
        if !(20.0..=200.0).contains(&ksi) {
            return Err(ModelError::Invalid { item: format!("grade '{grade}'"), message: format!("yield {ksi} ksi is outside 20..=200 ksi") });
        }
        Ok(Material { yield_strength: ksi * KSI, ..Material::default() })
    }

    /// Checks every property is positive and finite.
    pub fn validate(&self, item: &str) -> Result<(), ModelError> {
        for (field, value) in [
            ("Young's modulus", self.youngs_modulus),
            ("shear modulus", self.shear_modulus),
            ("density", self.density),
            ("yield strength", self.yield_strength),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ModelError::NotPositive { item: item.to_string(), field, value });
            }
        }
        Ok(())
    }
}
