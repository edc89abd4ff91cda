//! Hole sections from surface down: casing and open hole with their friction.

use crate::error::ModelError;

/// Cased or open hole.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HoleKind {
    /// Inside casing (the diameter is the casing ID).
    Cased,
    /// Open hole (the diameter is the bit/hole size).
    Open,
}

/// One hole section, from the previous section's bottom (or surface) to `bottom_md`.
#[derive(Debug, Clone, PartialEq)]
pub struct HoleSection {
    /// Cased or open.
    pub kind: HoleKind,
    /// MD of the bottom of the section (the shoe for casing), m.
    pub bottom_md: f64,
    /// Inner diameter: casing ID or hole diameter, m.
    pub diameter: f64,
    /// Axial friction factor (dimensionless).
    pub mu_axial: f64,
    /// Rotational friction factor (dimensionless).
    pub mu_rotational: f64,
}

impl HoleSection {
    /// A cased section with one friction factor for both directions.
    pub fn cased(shoe_md: f64, id: f64, mu: f64) -> Self {
        HoleSection { kind: HoleKind::Cased, bottom_md: shoe_md, diameter: id, mu_axial: mu, mu_rotational: mu }
    }
    /// An open-hole section with one friction factor for both directions.
    pub fn open(bottom_md: f64, diameter: f64, mu: f64) -> Self {
        HoleSection { kind: HoleKind::Open, bottom_md, diameter, mu_axial: mu, mu_rotational: mu }
    }
}

/// A validated list of sections, surface down.
#[derive(Debug, Clone, PartialEq)]
pub struct Hole {
    sections: Vec<HoleSection>,
}

impl Hole {
    /// Validates: at least one section, bottoms strictly increasing, positive
    /// diameters, friction factors in [0, 2].
    pub fn new(sections: Vec<HoleSection>) -> Result<Self, ModelError> {
        if sections.is_empty() {
            return Err(ModelError::Invalid { item: "hole".into(), message: "needs at least one section".into() });
        }
        let mut prev = 0.0;
        for (i, s) in sections.iter().enumerate() {
            let item = format!("hole section {}", i + 1);
            if !(s.bottom_md.is_finite() && s.bottom_md > prev) {
                return Err(ModelError::Invalid { item, message: format!("bottom MD {} m must be greater than the section above ({prev} m)", s.bottom_md) });
            }
            prev = s.bottom_md;
            if !(s.diameter.is_finite() && s.diameter > 0.0) {
                return Err(ModelError::NotPositive { item, field: "diameter", value: s.diameter });
            }
            for (field, mu) in [("axial friction factor", s.mu_axial), ("rotational friction factor", s.mu_rotational)] {
                if !(mu.is_finite() && (0.0..=2.0).contains(&mu)) {
                    return Err(ModelError::Invalid { item, message: format!("{field} {mu} is outside 0..=2") });
                }
            }
        }
        Ok(Hole { sections })
    }

    /// Checks that every component of `string` laid from the bit at
    /// `bit_depth` m fits through every section it has passed: its largest
    /// diameter (tool joint, blade, bit) must not exceed the smallest casing
    /// ID or hole diameter above its bottom.
    pub fn check_passage(&self, string: &crate::string::DrillString, bit_depth: f64) -> Result<(), ModelError> {
        for (i, c) in string.components().iter().enumerate() {
            let bottom = bit_depth - string.offset(i);
            if bottom <= 0.0 {
                break;
            }
            let mut top = 0.0;
            for (k, s) in self.sections.iter().enumerate() {
                if top >= bottom {
                    break;
                }
                if c.contact_od > s.diameter * (1.0 + 1e-9) {
                    return Err(ModelError::Invalid {
                        item: format!("component '{}'", c.spec.name),
                        message: format!(
                            "its largest diameter {:.3} in ({:.1} mm) cannot pass hole section {} ({} of {:.3} in, {:.1}–{:.1} m) on the way to {:.1} m",
                            c.contact_od / 0.0254,
                            c.contact_od * 1e3,
                            k + 1,
                            if s.kind == HoleKind::Cased { "casing ID" } else { "open hole" },
                            s.diameter / 0.0254,
                            top,
                            s.bottom_md,
                            bottom
                        ),
                    });
                }
                top = s.bottom_md;
            }
        }
        Ok(())
    }

    /// Sections, surface down.
    pub fn sections(&self) -> &[HoleSection] {
        &self.sections
    }

    /// MD of the bottom of the hole, m.
    pub fn depth(&self) -> f64 {
        self.sections[self.sections.len() - 1].bottom_md
    }

    /// Index of the section holding `md` (a boundary belongs to the section above).
    pub fn section_at(&self, md: f64) -> usize {
        self.sections.partition_point(|s| s.bottom_md < md).min(self.sections.len() - 1)
    }

    /// The same hole with friction factors replaced: `cased` in every cased
    /// section and `open` in every open one (axial and rotational alike).
    pub fn with_friction(&self, cased: f64, open: f64) -> Hole {
        let sections = self
            .sections
            .iter()
            .map(|s| {
                let mu = if s.kind == HoleKind::Cased { cased } else { open };
                HoleSection { mu_axial: mu, mu_rotational: mu, ..s.clone() }
            })
            .collect();
        Hole { sections }
    }
}
