//! String components and their derived section properties.

use crate::error::ModelError;
use crate::material::Material;
use crate::GRAVITY;
use std::f64::consts::PI;

/// What a component is; decides defaults and how it is reported.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ComponentKind {
    /// Drill bit.
    Bit,
    /// Mud motor.
    Motor,
    /// Measurement/logging while drilling tool.
    MwdLwd,
    /// Drill collar.
    DrillCollar,
    /// Stabiliser.
    Stabilizer,
    /// Drilling jar.
    Jar,
    /// Heavy-weight drill pipe.
    Hwdp,
    /// Drill pipe.
    DrillPipe,
    /// Casing.
    Casing,
    /// Liner.
    Liner,
    /// Anything else (subs, crossovers).
    Other,
}

impl ComponentKind {
    /// All kinds, from the bit up in their usual order.
    pub const ALL: [ComponentKind; 11] = [
        Self::Bit,
        Self::Motor,
        Self::MwdLwd,
        Self::DrillCollar,
        Self::Stabilizer,
        Self::Jar,
        Self::Hwdp,
        Self::DrillPipe,
        Self::Casing,
        Self::Liner,
        Self::Other,
    ];

    /// Parses the names used in case files (case-insensitive).
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s.trim().to_ascii_lowercase().replace(['-', '_', ' ', '/'], "").as_str() {
            "bit" => Self::Bit,
            "motor" | "mudmotor" => Self::Motor,
            "mwd" | "lwd" | "mwdlwd" => Self::MwdLwd,
            "dc" | "drillcollar" | "collar" => Self::DrillCollar,
            "stabilizer" | "stabiliser" | "stab" => Self::Stabilizer,
            "jar" => Self::Jar,
            "hwdp" | "heavyweight" | "heavyweightdrillpipe" => Self::Hwdp,
            "dp" | "drillpipe" => Self::DrillPipe,
            "casing" => Self::Casing,
            "liner" => Self::Liner,
            "other" | "sub" | "crossover" => Self::Other,
            _ => return None,
        })
    }
    /// The case-file name of the kind.
    pub fn name(self) -> &'static str {
        match self {
            Self::Bit => "bit",
            Self::Motor => "motor",
            Self::MwdLwd => "mwd",
            Self::DrillCollar => "drill_collar",
            Self::Stabilizer => "stabilizer",
            Self::Jar => "jar",
            Self::Hwdp => "hwdp",
            Self::DrillPipe => "drill_pipe",
            Self::Casing => "casing",
            Self::Liner => "liner",
            Self::Other => "other",
        }
    }
}

/// Tool-joint dimensions of jointed pipe, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolJoint {
    /// Outer diameter, m.
    pub od: f64,
    /// Inner diameter, m.
    pub id: f64,
    /// Length of one tool joint (box + pin), m.
    pub length: f64,
    /// Make-up torque of the connection, N·m (default
    /// [`DEFAULT_MAKE_UP_FRACTION`] of the torsional yield).
    pub make_up_torque: Option<f64>,
    /// Torsional yield of the connection, N·m (default
    /// [`DEFAULT_CONNECTION_RATIO`] × the pipe body's torsional yield).
    pub torsional_yield: Option<f64>,
}

impl ToolJoint {
    /// A tool joint of the given dimensions (m) with the default torque limits.
    pub fn new(od: f64, id: f64, length: f64) -> Self {
        ToolJoint { od, id, length, make_up_torque: None, torsional_yield: None }
    }
}

/// Connection torsional yield over the pipe body's when none is given: the
/// smallest tool-joint-to-tube torsional ratio API RP 7G recommends (0.8).
pub const DEFAULT_CONNECTION_RATIO: f64 = 0.8;
/// Make-up torque as a fraction of the connection's torsional yield when
/// none is given (API RP 7G: make-up to 60 % of the torsional yield).
pub const DEFAULT_MAKE_UP_FRACTION: f64 = 0.6;

/// Torque limits of a component's connections, N·m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConnectionLimits {
    /// Make-up torque, N·m: operating torque above it makes the connection
    /// up further downhole.
    pub make_up_torque: f64,
    /// Torsional yield of the connection, N·m.
    pub torsional_yield: f64,
    /// True when either value is the default rather than given.
    pub defaulted: bool,
}

/// A component as described by the user (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentSpec {
    /// Kind.
    pub kind: ComponentKind,
    /// Name shown in reports.
    pub name: String,
    /// Body outer diameter, m.
    pub od: f64,
    /// Body inner diameter, m (0 for a solid or bore-less tool).
    pub id: f64,
    /// Total length, m.
    pub length: f64,
    /// Length of one joint for jointed pipe, m.
    pub joint_length: Option<f64>,
    /// Weight in air per length, N/m; computed from the dimensions when `None`.
    pub weight_per_length: Option<f64>,
    /// Tool joints of jointed pipe.
    pub tool_joint: Option<ToolJoint>,
    /// Stabiliser blade diameter, m.
    pub blade_od: Option<f64>,
    /// Material.
    pub material: Material,
}

impl ComponentSpec {
    /// A plain pipe of `length` m with the given weight in air (N/m).
    pub fn pipe(kind: ComponentKind, name: &str, od: f64, id: f64, length: f64, weight_per_length: f64) -> Self {
        ComponentSpec {
            kind,
            name: name.to_string(),
            od,
            id,
            length,
            joint_length: None,
            weight_per_length: Some(weight_per_length),
            tool_joint: None,
            blade_od: None,
            material: Material::default(),
        }
    }
}

/// A validated component with derived section properties (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// The user's description.
    pub spec: ComponentSpec,
    /// Steel area of the body, m².
    pub area_body: f64,
    /// Area of the bore, m².
    pub area_inner: f64,
    /// Outer area displacing the annulus fluid, m²: bore + steel volume per
    /// length (so joints and upsets included in the weight are displaced too).
    pub area_outer: f64,
    /// Second moment of area of the body, m⁴.
    pub inertia: f64,
    /// Polar moment of area of the body, m⁴.
    pub polar_inertia: f64,
    /// Bending stiffness EI, N·m².
    pub ei: f64,
    /// Torsional stiffness GJ, N·m².
    pub gj: f64,
    /// Weight in air per length, N/m.
    pub weight_per_length: f64,
    /// Largest diameter, the one that touches the wall (tool joint or blade), m.
    pub contact_od: f64,
    /// Torsional yield of the body, N·m: `τ_y J / (OD/2)` with the von Mises
    /// shear yield `τ_y = Y / √3`.
    pub torsional_yield: f64,
    /// Torque limits of the tool joints, for jointed pipe with tool joints.
    pub connection: Option<ConnectionLimits>,
}

fn positive(item: &str, field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::NotPositive { item: item.to_string(), field, value })
    }
}

fn circle(d: f64) -> f64 {
    PI * d * d / 4.0
}

impl Component {
    /// Validates a spec and derives its properties. The weight computed from
    /// dimensions is the body's steel weight plus, for jointed pipe, the extra
    /// steel of one tool joint spread over the joint length.
    pub fn new(spec: ComponentSpec) -> Result<Self, ModelError> {
        let item = format!("component '{}'", spec.name);
        positive(&item, "outer diameter", spec.od)?;
        positive(&item, "length", spec.length)?;
        if !(spec.id.is_finite() && spec.id >= 0.0) {
            return Err(ModelError::NotPositive { item, field: "inner diameter", value: spec.id });
        }
        if spec.id >= spec.od {
            return Err(ModelError::IdNotBelowOd { item, id_m: spec.id, od_m: spec.od });
        }
        spec.material.validate(&item)?;
        let m = spec.material;
        let area_body = circle(spec.od) - circle(spec.id);
        let mut extra = 0.0;
        if let Some(tj) = spec.tool_joint {
            let jl = positive(&item, "joint length", spec.joint_length.unwrap_or(f64::NAN))?;
            positive(&item, "tool-joint outer diameter", tj.od)?;
            positive(&item, "tool-joint length", tj.length)?;
            if !(tj.id.is_finite() && tj.id >= 0.0 && tj.id < tj.od) {
                return Err(ModelError::IdNotBelowOd { item, id_m: tj.id, od_m: tj.od });
            }
            if tj.length >= jl {
                return Err(ModelError::Invalid { item, message: format!("tool-joint length {} m is not shorter than the joint length {jl} m", tj.length) });
            }
            if tj.od < spec.od {
                return Err(ModelError::Invalid { item, message: format!("tool-joint OD {:.4} m is smaller than the body OD {:.4} m", tj.od, spec.od) });
            }
            for (field, v) in [("tool-joint make-up torque", tj.make_up_torque), ("tool-joint torsional yield", tj.torsional_yield)] {
                if let Some(v) = v {
                    positive(&item, field, v)?;
                }
            }
            extra = (circle(tj.od) - circle(tj.id) - area_body) * tj.length / jl;
        } else if let Some(jl) = spec.joint_length {
            positive(&item, "joint length", jl)?;
        }
        if let Some(b) = spec.blade_od {
            positive(&item, "blade diameter", b)?;
        }
        let weight_per_length = match spec.weight_per_length {
            Some(w) => positive(&item, "weight per length", w)?,
            None => (area_body + extra) * m.density * GRAVITY,
        };
        let area_inner = circle(spec.id);
        let area_outer = area_inner + weight_per_length / (GRAVITY * m.density);
        let inertia = PI / 64.0 * (spec.od.powi(4) - spec.id.powi(4));
        let polar_inertia = 2.0 * inertia;
        let contact_od = spec.od.max(spec.tool_joint.map_or(0.0, |t| t.od)).max(spec.blade_od.unwrap_or(0.0));
        let torsional_yield = m.yield_strength / 3f64.sqrt() * polar_inertia / (spec.od / 2.0);
        let connection = spec.tool_joint.map(|tj| {
            let yield_torque = tj.torsional_yield.unwrap_or(DEFAULT_CONNECTION_RATIO * torsional_yield);
            ConnectionLimits {
                make_up_torque: tj.make_up_torque.unwrap_or(DEFAULT_MAKE_UP_FRACTION * yield_torque),
                torsional_yield: yield_torque,
                defaulted: tj.make_up_torque.is_none() || tj.torsional_yield.is_none(),
            }
        });
        if let Some(c) = connection {
            if c.make_up_torque > c.torsional_yield {
                return Err(ModelError::Invalid {
                    item,
                    message: format!("tool-joint make-up torque {:.0} N·m exceeds its torsional yield {:.0} N·m", c.make_up_torque, c.torsional_yield),
                });
            }
        }
        Ok(Component {
            torsional_yield,
            connection,
            area_body,
            area_inner,
            area_outer,
            inertia,
            polar_inertia,
            ei: m.youngs_modulus * inertia,
            gj: m.shear_modulus * polar_inertia,
            weight_per_length,
            contact_od,
            spec,
        })
    }

    /// Buoyed weight per length by the pressure-area method, N/m:
    /// `w_b = w_air − g (ρ_o A_o − ρ_i A_i)` (see `docs/string-model.md`).
    pub fn buoyed_weight_per_length(&self, rho_inside: f64, rho_annulus: f64) -> f64 {
        self.weight_per_length - GRAVITY * (rho_annulus * self.area_outer - rho_inside * self.area_inner)
    }

    /// Number of joints (length / joint length), if jointed.
    pub fn joint_count(&self) -> Option<f64> {
        self.spec.joint_length.map(|j| self.spec.length / j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buoyancy_factor_for_equal_densities() {
        // Equal inside/outside densities: w_b = w (1 − ρ_m/ρ_s), the buoyancy factor.
        let c = Component::new(ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", 0.127, 0.1086, 100.0, 284.6)).unwrap();
        let wb = c.buoyed_weight_per_length(1198.0, 1198.0);
        assert!((wb - 284.6 * (1.0 - 1198.0 / 7850.0)).abs() < 1e-9);
    }

    #[test]
    fn computed_weight_includes_joints() {
        let mut s = ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", 0.127, 0.1086, 100.0, 1.0);
        s.weight_per_length = None;
        let body = Component::new(s.clone()).unwrap().weight_per_length;
        assert!((body - (circle(0.127) - circle(0.1086)) * 7850.0 * GRAVITY).abs() < 1e-9);
        s.joint_length = Some(9.4);
        s.tool_joint = Some(ToolJoint::new(0.168, 0.0826, 0.5));
        let jointed = Component::new(s).unwrap();
        assert!(jointed.weight_per_length > body && jointed.contact_od == 0.168);
    }

    #[test]
    fn rejects_bad_dimensions() {
        let s = ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", 0.1, 0.1, 100.0, 100.0);
        assert!(matches!(Component::new(s), Err(ModelError::IdNotBelowOd { .. })));
        let s = ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", -0.1, 0.0, 100.0, 100.0);
        assert!(matches!(Component::new(s), Err(ModelError::NotPositive { field: "outer diameter", .. })));
        let s = ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", 0.1, 0.05, f64::NAN, 100.0);
        assert!(Component::new(s).is_err());
    }
}
