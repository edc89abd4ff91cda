//! The drillstring: components listed from the bit up.

use crate::component::{Component, ComponentSpec};
use crate::error::ModelError;
use crate::fluid::Fluid;

/// A validated string, components from the bit (index 0) up.
#[derive(Debug, Clone, PartialEq)]
pub struct DrillString {
    components: Vec<Component>,
    /// Distance from the bit to the bottom of each component, m.
    offsets: Vec<f64>,
}

impl DrillString {
    /// Validates the components (bit first).
    pub fn new(specs: Vec<ComponentSpec>) -> Result<Self, ModelError> {
        if specs.is_empty() {
            return Err(ModelError::Invalid { item: "string".into(), message: "needs at least one component".into() });
        }
        let components = specs.into_iter().map(Component::new).collect::<Result<Vec<_>, _>>()?;
        let mut offsets = Vec::with_capacity(components.len());
        let mut l = 0.0;
        for c in &components {
            offsets.push(l);
            l += c.spec.length;
        }
        Ok(DrillString { components, offsets })
    }

    /// Components from the bit up.
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// Distance from the bit to the bottom of component `i`, m.
    pub fn offset(&self, i: usize) -> f64 {
        self.offsets[i]
    }

    /// Total length, m.
    pub fn length(&self) -> f64 {
        let last = self.components.len() - 1;
        self.offsets[last] + self.components[last].spec.length
    }

    /// Index of the component at distance `d` m above the bit (the top
    /// component beyond the string's length).
    pub fn component_at(&self, d: f64) -> usize {
        self.offsets.partition_point(|&o| o <= d).saturating_sub(1)
    }

    /// Weight in air of the whole string, N.
    pub fn weight_in_air(&self) -> f64 {
        self.components.iter().map(|c| c.weight_per_length * c.spec.length).sum()
    }

    /// Buoyed weight of the whole string, N.
    pub fn buoyed_weight(&self, fluid: &Fluid) -> f64 {
        self.components.iter().map(|c| c.buoyed_weight_per_length(fluid.inside_density, fluid.annulus_density) * c.spec.length).sum()
    }
}
