//! The case-file schema (TOML, or the same structure as JSON). Every
//! dimensional value is a string carrying its unit. `docs/case-format.md`
//! documents every field.

use serde::{Deserialize, Serialize};

/// A whole case.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Title shown in reports.
    #[serde(default)]
    pub title: String,
    /// The well path.
    pub well: WellSpec,
    /// Hole sections from surface down.
    pub hole: HoleSpec,
    /// Fluid densities.
    pub fluid: FluidSpec,
    /// Components from the bit up.
    pub string: Vec<ComponentEntry>,
    /// Solver and rig settings.
    #[serde(default)]
    pub settings: SettingsSpec,
    /// Operations to run.
    #[serde(default)]
    pub operations: Vec<OperationSpec>,
    /// Broomstick / trip-schedule settings.
    #[serde(default)]
    pub broomstick: Option<BroomstickSpec>,
}

/// Where the well path comes from: exactly one of `survey_file`, `stations`, `profile`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WellSpec {
    /// CSV survey file, relative to the case file.
    pub survey_file: Option<String>,
    /// Inline stations.
    pub stations: Option<StationsSpec>,
    /// Synthetic profile sections.
    pub profile: Option<Vec<ProfileSection>>,
    /// Station spacing of a synthetic profile (default "30 m").
    pub station_step: Option<String>,
    /// Tie-on point.
    pub tie_on: Option<TieOnSpec>,
    /// Tortuosity intervals applied after resampling at `tortuosity_step`.
    #[serde(default)]
    pub tortuosity: Vec<TortuositySpec>,
    /// Resampling step before tortuosity is applied (default "10 ft").
    pub tortuosity_step: Option<String>,
    /// "minimum_curvature" (default) or "spline".
    pub model: Option<String>,
    /// Azimuth of the vertical section (default "0 deg").
    pub vertical_section_azimuth: Option<String>,
}

/// Inline survey stations with their units.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StationsSpec {
    /// Unit of the MD column ("m" or "ft").
    pub md_unit: String,
    /// Unit of inclination and azimuth ("deg" or "rad").
    pub angle_unit: String,
    /// Rows of [md, inclination, azimuth].
    pub rows: Vec<[f64; 3]>,
}

/// Tie-on position.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TieOnSpec {
    /// MD (must equal the first station's).
    pub md: String,
    /// TVD.
    pub tvd: String,
    /// North offset.
    pub north: String,
    /// East offset.
    pub east: String,
}

/// One section of a synthetic profile.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ProfileSection {
    /// Hold the direction for a length.
    Hold {
        /// Length.
        length: String,
    },
    /// Hold to an MD.
    HoldTo {
        /// MD to reach.
        md: String,
    },
    /// Circular arc to a direction at a DLS.
    Curve {
        /// Target inclination.
        inc: String,
        /// Target azimuth.
        azi: String,
        /// Dogleg severity.
        dls: String,
    },
    /// Build and turn rates over a length.
    BuildTurn {
        /// Length.
        length: String,
        /// Build rate (DLS units, signed).
        build: String,
        /// Turn rate (DLS units, signed).
        turn: String,
    },
}

/// A tortuosity interval.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum TortuositySpec {
    /// Corkscrew of amplitude and period.
    Sinusoidal {
        /// Top MD.
        top: String,
        /// Bottom MD.
        bottom: String,
        /// Amplitude (angle).
        amplitude: String,
        /// Period (length).
        period: String,
    },
    /// Seeded random perturbation.
    Random {
        /// Top MD.
        top: String,
        /// Bottom MD.
        bottom: String,
        /// Amplitude (angle).
        amplitude: String,
        /// Seed.
        seed: u64,
    },
}

/// Hole sections.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct HoleSpec {
    /// Sections from surface down.
    pub sections: Vec<HoleSectionSpec>,
}

/// One hole section.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct HoleSectionSpec {
    /// "cased" or "open".
    #[serde(rename = "type")]
    pub kind: String,
    /// Bottom MD (the shoe for casing).
    pub bottom: String,
    /// Casing ID or hole diameter.
    pub diameter: String,
    /// Friction factor for both directions.
    pub friction: Option<f64>,
    /// Axial friction factor.
    pub friction_axial: Option<f64>,
    /// Rotational friction factor.
    pub friction_rotational: Option<f64>,
}

/// Fluid densities: `density` for both, or `inside_density` and `annulus_density`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Density inside and outside.
    pub density: Option<String>,
    /// Density inside the string.
    pub inside_density: Option<String>,
    /// Density in the annulus.
    pub annulus_density: Option<String>,
    /// Pressure inside the string at surface (pumping, pressure test; default 0).
    pub inside_surface_pressure: Option<String>,
}

/// A component entry.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentEntry {
    /// Kind (bit, motor, mwd, drill_collar, stabilizer, jar, hwdp, drill_pipe, casing, liner, other).
    pub kind: String,
    /// Name (defaults to the kind).
    pub name: Option<String>,
    /// Body OD.
    pub od: String,
    /// Body ID (omit for a solid tool).
    pub id: Option<String>,
    /// Total length (or give `joint_length` and `count`).
    pub length: Option<String>,
    /// Length of one joint.
    pub joint_length: Option<String>,
    /// Number of joints.
    pub count: Option<u32>,
    /// Weight in air per length (computed from dimensions when omitted).
    pub weight: Option<String>,
    /// Tool joints.
    pub tool_joint: Option<ToolJointSpec>,
    /// Stabiliser blade OD.
    pub blade_od: Option<String>,
    /// Steel grade such as "S-135" (sets the yield).
    pub grade: Option<String>,
    /// Material overrides.
    pub material: Option<MaterialSpec>,
}

/// Tool-joint dimensions.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ToolJointSpec {
    /// OD.
    pub od: String,
    /// ID.
    pub id: String,
    /// Length of one tool joint.
    pub length: String,
    /// Make-up torque of the connection (default 60 % of its torsional yield).
    pub make_up_torque: Option<String>,
    /// Torsional yield of the connection (default 0.8 × the pipe body's).
    pub torsional_yield: Option<String>,
}

/// Material overrides.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Young's modulus.
    pub youngs_modulus: Option<String>,
    /// Shear modulus.
    pub shear_modulus: Option<String>,
    /// Density.
    pub density: Option<String>,
    /// Yield strength.
    pub yield_strength: Option<String>,
}

/// Settings.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SettingsSpec {
    /// Element length (default "1 m").
    pub mesh_step: Option<String>,
    /// Mesh nodes at every tool joint's ends (default true).
    pub joint_nodes: Option<bool>,
    /// Bit depth of the operations (default: hole TD).
    pub bit_depth: Option<String>,
    /// Travelling-block weight (default "0 N").
    pub block_weight: Option<String>,
    /// Buckling feedback (default true).
    pub buckling: Option<bool>,
    /// "chen_cheatham" (default) or "wu_juvkam_wold".
    pub helical_criterion: Option<String>,
    /// Clearance of tool-jointed pipe used for buckling: "pipe_body" (default) or "tool_joint".
    pub buckling_clearance: Option<String>,
}

/// One operation.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OperationSpec {
    /// Name (defaults to the kind).
    pub name: Option<String>,
    /// trip_out, trip_in, rotate_off_bottom, rotary_drilling, slide_drilling, reaming, back_reaming, static.
    pub kind: String,
    /// Trip speed (tripping, reaming).
    pub speed: Option<String>,
    /// Rate of penetration (drilling).
    pub rop: Option<String>,
    /// Rotary speed, e.g. "120 rpm".
    pub rpm: Option<String>,
    /// Weight on bit.
    pub wob: Option<String>,
    /// Torque at the bit.
    pub bit_torque: Option<String>,
}

/// Broomstick settings.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BroomstickSpec {
    /// Bit-depth step (default "100 ft").
    pub depth_step: Option<String>,
    /// Friction pairs [cased, open].
    pub friction: Vec<[f64; 2]>,
    /// Operation names to run (default: all operations).
    pub operations: Option<Vec<String>>,
    /// Measured points CSV to overlay, relative to the case file.
    pub measured: Option<String>,
}
