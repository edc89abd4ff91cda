//! Drilling fluid.

use crate::error::ModelError;
use crate::GRAVITY;

/// Fluid densities inside the string and in the annulus (static columns,
/// zero surface pressure).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fluid {
    /// Density inside the string, kg/m³.
    pub inside_density: f64,
    /// Density in the annulus, kg/m³.
    pub annulus_density: f64,
}

impl Fluid {
    /// The same fluid inside and outside.
    pub fn uniform(density: f64) -> Self {
        Fluid { inside_density: density, annulus_density: density }
    }
    /// Checks both densities are finite and non-negative (0 = air).
    pub fn validate(&self) -> Result<(), ModelError> {
        for (field, value) in [("inside density", self.inside_density), ("annulus density", self.annulus_density)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ModelError::NotPositive { item: "fluid".into(), field, value });
            }
        }
        Ok(())
    }
    /// Hydrostatic pressure inside the string at `tvd` m, Pa.
    pub fn inside_pressure(&self, tvd: f64) -> f64 {
        self.inside_density * GRAVITY * tvd
    }
    /// Hydrostatic pressure in the annulus at `tvd` m, Pa.
    pub fn annulus_pressure(&self, tvd: f64) -> f64 {
        self.annulus_density * GRAVITY * tvd
    }
}
