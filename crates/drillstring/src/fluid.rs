//! Drilling fluid.

use crate::error::ModelError;
use crate::GRAVITY;

/// Densest fluid accepted, kg/m³: heavier than any weighted mud or brine
/// (about 2,600 kg/m³, 22 ppg) with margin; steel is 7,850.
pub const MAX_DENSITY: f64 = 3000.0;

/// Fluid densities inside the string and in the annulus (static columns)
/// and the pressure applied inside the string at surface (pumping or a
/// pressure test; zero by default).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fluid {
    /// Density inside the string, kg/m³.
    pub inside_density: f64,
    /// Density in the annulus, kg/m³.
    pub annulus_density: f64,
    /// Pressure inside the string at surface, Pa (gauge; the annulus is open
    /// to the atmosphere). It adds to the inside pressure along the string
    /// for the stresses; the buoyed weight depends only on the densities.
    pub inside_surface_pressure: f64,
}

impl Fluid {
    /// The same fluid inside and outside.
    pub fn uniform(density: f64) -> Self {
        Fluid { inside_density: density, annulus_density: density, inside_surface_pressure: 0.0 }
    }
    /// Densities of two fluids, no surface pressure.
    pub fn new(inside_density: f64, annulus_density: f64) -> Self {
        Fluid { inside_density, annulus_density, inside_surface_pressure: 0.0 }
    }
    /// Checks both densities are finite, non-negative (0 = air) and below
    /// [`MAX_DENSITY`], and the surface pressure finite and non-negative.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (field, value) in [("inside density", self.inside_density), ("annulus density", self.annulus_density)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ModelError::NotPositive { item: "fluid".into(), field, value });
            }
            if value > MAX_DENSITY {
                return Err(ModelError::Invalid {
                    item: "fluid".into(),
                    message: format!("{field} {value:.0} kg/m³ is above {MAX_DENSITY:.0} kg/m³, denser than any drilling fluid"),
                });
            }
        }
        if !(self.inside_surface_pressure.is_finite() && self.inside_surface_pressure >= 0.0) {
            return Err(ModelError::NotPositive { item: "fluid".into(), field: "inside surface pressure", value: self.inside_surface_pressure });
        }
        Ok(())
    }
    /// Hydrostatic pressure inside the string at `tvd` m, Pa.
    pub fn inside_pressure(&self, tvd: f64) -> f64 {
        self.inside_surface_pressure + self.inside_density * GRAVITY * tvd
    }
    /// Hydrostatic pressure in the annulus at `tvd` m, Pa.
    pub fn annulus_pressure(&self, tvd: f64) -> f64 {
        self.annulus_density * GRAVITY * tvd
    }
}
