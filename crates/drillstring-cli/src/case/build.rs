//! Turning a parsed case file into validated library objects, with every
//! error naming the file and field.

use super::schema::*;
use super::InputError;
use crate::units::{parse, Quantity};
use drillstring::prelude::*;
use drillstring::soft_string::{BucklingClearance, BucklingCriteria, FrictionOverride};
use wellpath::builders::ProfileBuilder;
use wellpath::csv_survey::parse_survey_csv;
use wellpath::tortuosity::{self, Tortuosity, TortuosityKind};
use wellpath::{MinCurve, SplineTrajectory, Station, Survey, TieOn, Trajectory};

/// The trajectory model chosen by the case.
pub enum TrajectoryModel {
    /// Minimum curvature.
    MinCurve(MinCurve),
    /// The C² spline.
    Spline(SplineTrajectory),
}

impl TrajectoryModel {
    /// The model as a trajectory.
    pub fn as_dyn(&self) -> &dyn Trajectory {
        match self {
            Self::MinCurve(m) => m,
            Self::Spline(s) => s,
        }
    }
    /// Name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            Self::MinCurve(_) => "minimum curvature",
            Self::Spline(_) => "spline",
        }
    }
}

/// A measured point to overlay on the broomstick chart.
#[derive(Debug, Clone)]
pub struct MeasuredPoint {
    /// Bit depth, m.
    pub bit_depth: f64,
    /// Hookload, N.
    pub hookload: Option<f64>,
    /// Surface torque, N·m.
    pub torque: Option<f64>,
    /// Operation name, if given.
    pub operation: Option<String>,
}

/// Broomstick settings in SI.
pub struct Broomstick {
    /// The bit depths of the schedule, m (every step to the case's bit depth).
    pub depths: Vec<f64>,
    /// Friction pairs.
    pub friction: Vec<FrictionOverride>,
    /// Indices of the operations to run.
    pub operations: Vec<usize>,
    /// Measured points.
    pub measured: Vec<MeasuredPoint>,
}

/// A validated case.
pub struct Case {
    /// Title.
    pub title: String,
    /// File name for messages.
    pub file: String,
    /// The survey (after tortuosity).
    pub survey: Survey,
    /// Trajectory used by the mechanics.
    pub trajectory: TrajectoryModel,
    /// Vertical-section azimuth, rad.
    pub vs_azimuth: f64,
    /// The string.
    pub string: DrillString,
    /// The hole.
    pub hole: Hole,
    /// The fluid.
    pub fluid: Fluid,
    /// Mesh options.
    pub mesh: MeshOptions,
    /// Solver options.
    pub soft: SoftStringOptions,
    /// Bit depth of the operations, m.
    pub bit_depth: f64,
    /// Operations.
    pub operations: Vec<LoadCase>,
    /// Broomstick settings.
    pub broomstick: Option<Broomstick>,
    /// Warnings found while checking.
    pub warnings: Vec<String>,
}

struct Ctx<'a> {
    file: &'a str,
}

impl Ctx<'_> {
    fn err(&self, field: &str, msg: impl std::fmt::Display) -> InputError {
        InputError(format!("{}: {field}: {msg}", self.file))
    }
    fn q(&self, field: &str, text: &str, q: Quantity) -> Result<f64, InputError> {
        parse(text, q).map_err(|m| self.err(field, m))
    }
    fn opt(&self, field: &str, text: &Option<String>, q: Quantity) -> Result<Option<f64>, InputError> {
        text.as_ref().map(|t| self.q(field, t, q)).transpose()
    }
    fn positive(&self, field: &str, text: &str, q: Quantity) -> Result<f64, InputError> {
        let v = self.q(field, text, q)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(field, format!("'{text}' must be greater than zero")))
        }
    }
}

/// Builds a case; `read` resolves file names relative to the case.
pub fn build(file: CaseFile, name: &str, read: &dyn Fn(&str) -> Result<String, String>) -> Result<Case, InputError> {
    let c = Ctx { file: name };
    let mut warnings = Vec::new();
    let survey = survey(&c, &file.well, read)?;
    let model = file.well.model.as_deref().unwrap_or("minimum_curvature");
    let trajectory = match model.to_ascii_lowercase().replace(['-', ' '], "_").as_str() {
        "minimum_curvature" | "mcm" => TrajectoryModel::MinCurve(MinCurve::new(&survey)),
        "spline" | "asc" => TrajectoryModel::Spline(SplineTrajectory::new(&survey)),
        other => return Err(c.err("well.model", format!("'{other}' is not a trajectory model; expected minimum_curvature or spline"))),
    };
    let vs_azimuth = c.opt("well.vertical_section_azimuth", &file.well.vertical_section_azimuth, Quantity::Angle)?.unwrap_or(0.0);
    let hole = hole(&c, &file.hole)?;
    let fluid = fluid(&c, &file.fluid)?;
    let string = string(&c, &file.string)?;
    let s = &file.settings;
    let mesh = MeshOptions {
        step: c.opt("settings.mesh_step", &s.mesh_step, Quantity::Length)?.unwrap_or(1.0),
        joint_nodes: s.joint_nodes.unwrap_or(MeshOptions::default().joint_nodes),
    };
    if mesh.step <= 0.0 {
        return Err(c.err("settings.mesh_step", "must be greater than zero"));
    }
    let criteria = match s.helical_criterion.as_deref().map(|t| t.to_ascii_lowercase().replace(['-', ' '], "_")) {
        None => BucklingCriteria::ChenCheatham,
        Some(t) if t == "chen_cheatham" => BucklingCriteria::ChenCheatham,
        Some(t) if t == "wu_juvkam_wold" => BucklingCriteria::WuJuvkamWold,
        Some(t) => return Err(c.err("settings.helical_criterion", format!("'{t}' is not a criterion; expected chen_cheatham or wu_juvkam_wold"))),
    };
    let clearance = match s.buckling_clearance.as_deref().map(|t| t.trim().to_ascii_lowercase().replace(['-', ' '], "_")) {
        None => BucklingClearance::PipeBody,
        Some(t) if t == BucklingClearance::PipeBody.name() => BucklingClearance::PipeBody,
        Some(t) if t == BucklingClearance::ToolJoint.name() => BucklingClearance::ToolJoint,
        Some(t) => return Err(c.err("settings.buckling_clearance", format!("'{t}' is not a clearance; expected pipe_body or tool_joint"))),
    };
    let block_weight = c.opt("settings.block_weight", &s.block_weight, Quantity::Force)?.unwrap_or(0.0);
    if block_weight < 0.0 {
        return Err(c.err("settings.block_weight", "must not be negative"));
    }
    let soft = SoftStringOptions { buckling: s.buckling.unwrap_or(true), criteria, clearance, block_weight, ..SoftStringOptions::default() };
    let (_, traj_end) = trajectory.as_dyn().md_range();
    let bit_depth = c.opt("settings.bit_depth", &s.bit_depth, Quantity::Length)?.unwrap_or(hole.depth().min(traj_end));
    if bit_depth > hole.depth() + 1e-6 {
        return Err(c.err("settings.bit_depth", format!("{:.2} m is deeper than the hole ({:.2} m)", bit_depth, hole.depth())));
    }
    if bit_depth > traj_end + 1e-6 {
        return Err(c.err("settings.bit_depth", format!("{:.2} m is deeper than the survey ({:.2} m)", bit_depth, traj_end)));
    }
    if hole.depth() > traj_end + 1e-6 {
        warnings.push(format!("the hole ({}) is deeper than the survey ({})", m_ft(hole.depth()), m_ft(traj_end)));
    }
    if string.length() < bit_depth - 1e-6 {
        return Err(c.err("string", format!("the string ({:.2} m) is shorter than the bit depth ({:.2} m)", string.length(), bit_depth)));
    }
    if string.length() > hole.depth() + 1e-6 {
        warnings.push(format!(
            "the string ({}) is longer than the hole ({}); {} stays above the rotary table",
            m_ft(string.length()),
            m_ft(hole.depth()),
            m_ft(string.length() - bit_depth)
        ));
    } else if string.length() > bit_depth + 1e-6 {
        warnings.push(format!("{} of string stands above the rotary table at bit depth {}", m_ft(string.length() - bit_depth), m_ft(bit_depth)));
    }
    let operations = file.operations.iter().enumerate().map(|(i, o)| operation(&c, i, o)).collect::<Result<Vec<_>, _>>()?;
    let broomstick = file.broomstick.as_ref().map(|b| broomstick(&c, b, &operations, bit_depth, mesh.step, read)).transpose()?;
    Ok(Case {
        title: file.title,
        file: name.to_string(),
        survey,
        trajectory,
        vs_azimuth,
        string,
        hole,
        fluid,
        mesh,
        soft,
        bit_depth,
        operations,
        broomstick,
        warnings,
    })
}

fn survey(c: &Ctx, w: &WellSpec, read: &dyn Fn(&str) -> Result<String, String>) -> Result<Survey, InputError> {
    let tie_on = w
        .tie_on
        .as_ref()
        .map(|t| -> Result<TieOn, InputError> {
            Ok(TieOn {
                md: c.q("well.tie_on.md", &t.md, Quantity::Length)?,
                tvd: c.q("well.tie_on.tvd", &t.tvd, Quantity::Length)?,
                north: c.q("well.tie_on.north", &t.north, Quantity::Length)?,
                east: c.q("well.tie_on.east", &t.east, Quantity::Length)?,
            })
        })
        .transpose()?;
    let given = [w.survey_file.is_some(), w.stations.is_some(), w.profile.is_some()].iter().filter(|&&b| b).count();
    if given != 1 {
        return Err(c.err("well", "give exactly one of survey_file, stations or profile"));
    }
    if w.profile.is_some() && tie_on.is_some() {
        return Err(c.err("well.tie_on", "a profile starts vertical at MD 0 at the surface; tie_on applies to survey_file and stations only"));
    }
    if w.profile.is_none() && w.station_step.is_some() {
        return Err(c.err("well.station_step", "applies to a profile only"));
    }
    let geo = |field: &str, e: wellpath::SurveyError| c.err(field, e);
    let base = if let Some(f) = &w.survey_file {
        let text = read(f).map_err(|m| c.err("well.survey_file", m))?;
        parse_survey_csv(&text, f, tie_on).map_err(|e| InputError(e.to_string()))?
    } else if let Some(s) = &w.stations {
        let md = crate::units::units(Quantity::Length).iter().find(|u| u.0 == s.md_unit.trim().to_ascii_lowercase()).map(|u| u.1);
        let md =
            md.filter(|_| matches!(s.md_unit.trim(), "m" | "ft")).ok_or_else(|| c.err("well.stations.md_unit", format!("'{}' is not m or ft", s.md_unit)))?;
        let ang = match s.angle_unit.trim() {
            "deg" => 1f64.to_radians(),
            "rad" => 1.0,
            other => return Err(c.err("well.stations.angle_unit", format!("'{other}' is not deg or rad"))),
        };
        let st = s.rows.iter().map(|r| Station { md: r[0] * md, inc: r[1] * ang, azi: r[2] * ang }).collect();
        match tie_on {
            Some(t) => Survey::with_tie_on(st, t),
            None => Survey::new(st),
        }
        .map_err(|e| geo("well.stations", e))?
    } else {
        let sections = w.profile.as_ref().expect("one source is given");
        let step = c.opt("well.station_step", &w.station_step, Quantity::Length)?.unwrap_or(30.0);
        let mut b = ProfileBuilder::new(step).map_err(|e| geo("well.station_step", e))?;
        for (i, s) in sections.iter().enumerate() {
            let f = |name: &str| format!("well.profile[{}].{name}", i + 1);
            b = match s {
                ProfileSection::Hold { length } => b.hold(c.q(&f("length"), length, Quantity::Length)?),
                ProfileSection::HoldTo { md } => b.hold_to(c.q(&f("md"), md, Quantity::Length)?),
                ProfileSection::Curve { inc, azi, dls } => {
                    b.curve_to(c.q(&f("inc"), inc, Quantity::Angle)?, c.q(&f("azi"), azi, Quantity::Angle)?, c.q(&f("dls"), dls, Quantity::Dls)?)
                }
                ProfileSection::BuildTurn { length, build, turn } => {
                    b.build_turn(c.q(&f("length"), length, Quantity::Length)?, c.q(&f("build"), build, Quantity::Dls)?, c.q(&f("turn"), turn, Quantity::Dls)?)
                }
            }
            .map_err(|e| geo(&format!("well.profile[{}]", i + 1), e))?;
        }
        b.build().map_err(|e| geo("well.profile", e))?
    };
    let checked = |s: Survey| -> Result<Survey, InputError> {
        MinCurve::new(&s).check_below_surface().map_err(|e| geo("well", e))?;
        Ok(s)
    };
    if w.tortuosity.is_empty() {
        if w.tortuosity_step.is_some() {
            return Err(c.err("well.tortuosity_step", "applies only with tortuosity intervals"));
        }
        return checked(base);
    }
    let step = c.opt("well.tortuosity_step", &w.tortuosity_step, Quantity::Length)?.unwrap_or(10.0 * 0.3048);
    let mc = MinCurve::new(&base);
    let mut intervals = Vec::new();
    let mut keep = Vec::new();
    for (i, t) in w.tortuosity.iter().enumerate() {
        let f = |name: &str| format!("well.tortuosity[{}].{name}", i + 1);
        let iv = match t {
            TortuositySpec::Sinusoidal { top, bottom, amplitude, period } => Tortuosity {
                top: c.q(&f("top"), top, Quantity::Length)?,
                bottom: c.q(&f("bottom"), bottom, Quantity::Length)?,
                kind: TortuosityKind::Sinusoidal {
                    amplitude: c.q(&f("amplitude"), amplitude, Quantity::Angle)?,
                    period: c.positive(&f("period"), period, Quantity::Length)?,
                },
            },
            TortuositySpec::Random { top, bottom, amplitude, seed } => Tortuosity {
                top: c.q(&f("top"), top, Quantity::Length)?,
                bottom: c.q(&f("bottom"), bottom, Quantity::Length)?,
                kind: TortuosityKind::Random { amplitude: c.q(&f("amplitude"), amplitude, Quantity::Angle)?, seed: *seed },
            },
        };
        keep.extend([iv.top, iv.bottom]);
        intervals.push(iv);
    }
    let mds = mc.resample_mds(step, &keep).map_err(|e| geo("well.tortuosity_step", e))?;
    let dense = mc.resample(&mds).map_err(|e| geo("well.tortuosity", e))?;
    checked(tortuosity::apply(&dense, &intervals).map_err(|e| geo("well.tortuosity", e))?)
}

fn hole(c: &Ctx, h: &HoleSpec) -> Result<Hole, InputError> {
    let mut sections = Vec::new();
    for (i, s) in h.sections.iter().enumerate() {
        let f = |name: &str| format!("hole.sections[{}].{name}", i + 1);
        let kind = match s.kind.trim().to_ascii_lowercase().as_str() {
            "cased" | "casing" | "liner" => HoleKind::Cased,
            "open" | "open_hole" => HoleKind::Open,
            other => return Err(c.err(&f("type"), format!("'{other}' is not cased or open"))),
        };
        let mu_axial =
            s.friction_axial.or(s.friction).ok_or_else(|| c.err(&f("friction"), "missing: give friction, or friction_axial and friction_rotational"))?;
        let mu_rotational = s.friction_rotational.or(s.friction).ok_or_else(|| c.err(&f("friction_rotational"), "missing"))?;
        sections.push(HoleSection {
            kind,
            bottom_md: c.positive(&f("bottom"), &s.bottom, Quantity::Length)?,
            diameter: c.positive(&f("diameter"), &s.diameter, Quantity::Length)?,
            mu_axial,
            mu_rotational,
        });
    }
    Hole::new(sections).map_err(|e| c.err("hole", e))
}

fn fluid(c: &Ctx, f: &FluidSpec) -> Result<Fluid, InputError> {
    let both = c.opt("fluid.density", &f.density, Quantity::Density)?;
    let inside = c.opt("fluid.inside_density", &f.inside_density, Quantity::Density)?.or(both);
    let annulus = c.opt("fluid.annulus_density", &f.annulus_density, Quantity::Density)?.or(both);
    let (Some(inside_density), Some(annulus_density)) = (inside, annulus) else {
        return Err(c.err("fluid", "give density, or inside_density and annulus_density"));
    };
    let inside_surface_pressure = c.opt("fluid.inside_surface_pressure", &f.inside_surface_pressure, Quantity::Pressure)?.unwrap_or(0.0);
    let fluid = Fluid { inside_surface_pressure, ..Fluid::new(inside_density, annulus_density) };
    fluid.validate().map_err(|e| c.err("fluid", e))?;
    Ok(fluid)
}

fn string(c: &Ctx, entries: &[ComponentEntry]) -> Result<DrillString, InputError> {
    if entries.is_empty() {
        return Err(c.err("string", "no components: list them from the bit up as [[string]] tables"));
    }
    let mut specs = Vec::new();
    for (i, e) in entries.iter().enumerate() {
        let label = entry_label("string", i, &e.name);
        let f = |name: &str| format!("{label}.{name}");
        let kind = ComponentKind::parse(&e.kind)
            .ok_or_else(|| c.err(&f("kind"), format!("'{}' is not a component kind ({})", e.kind, names(ComponentKind::ALL.iter().map(|k| k.name())))))?;
        let joint_length = c.opt(&f("joint_length"), &e.joint_length, Quantity::Length)?;
        let length = match (c.opt(&f("length"), &e.length, Quantity::Length)?, joint_length, e.count) {
            (Some(l), None, None) => l,
            (None, Some(j), Some(n)) => j * n as f64,
            (Some(l), Some(_), None) => l,
            _ => return Err(c.err(&label, "give length, or joint_length and count")),
        };
        let mut material = match &e.grade {
            Some(g) => Material::steel_grade(g).map_err(|m| c.err(&f("grade"), m))?,
            None => Material::default(),
        };
        if let Some(m) = &e.material {
            if let Some(v) = c.opt(&f("material.youngs_modulus"), &m.youngs_modulus, Quantity::Stress)? {
                material.youngs_modulus = v;
            }
            if let Some(v) = c.opt(&f("material.shear_modulus"), &m.shear_modulus, Quantity::Stress)? {
                material.shear_modulus = v;
            }
            if let Some(v) = c.opt(&f("material.density"), &m.density, Quantity::Density)? {
                material.density = v;
            }
            if let Some(v) = c.opt(&f("material.yield_strength"), &m.yield_strength, Quantity::Stress)? {
                material.yield_strength = v;
            }
        }
        let tool_joint = e
            .tool_joint
            .as_ref()
            .map(|t| -> Result<ToolJoint, InputError> {
                Ok(ToolJoint {
                    od: c.q(&f("tool_joint.od"), &t.od, Quantity::Length)?,
                    id: c.q(&f("tool_joint.id"), &t.id, Quantity::Length)?,
                    length: c.q(&f("tool_joint.length"), &t.length, Quantity::Length)?,
                    make_up_torque: c.opt(&f("tool_joint.make_up_torque"), &t.make_up_torque, Quantity::Torque)?,
                    torsional_yield: c.opt(&f("tool_joint.torsional_yield"), &t.torsional_yield, Quantity::Torque)?,
                })
            })
            .transpose()?;
        specs.push(ComponentSpec {
            kind,
            name: e.name.clone().unwrap_or_else(|| kind.name().to_string()),
            od: c.q(&f("od"), &e.od, Quantity::Length)?,
            id: c.opt(&f("id"), &e.id, Quantity::Length)?.unwrap_or(0.0),
            length,
            joint_length,
            weight_per_length: c.opt(&f("weight"), &e.weight, Quantity::LinearWeight)?,
            tool_joint,
            blade_od: c.opt(&f("blade_od"), &e.blade_od, Quantity::Length)?,
            material,
        });
    }
    DrillString::new(specs).map_err(|e| c.err("string", e))
}

/// "a, b, c": the accepted names for a message.
fn names<'a>(list: impl Iterator<Item = &'a str>) -> String {
    list.collect::<Vec<_>>().join(", ")
}

/// A length for messages in both unit systems: "2.4 m (8.0 ft)".
fn m_ft(m: f64) -> String {
    format!("{m:.1} m ({:.1} ft)", m / 0.3048)
}

/// "string[3] (HWDP)": the field path of the `i`-th entry of a list.
fn entry_label(list: &str, i: usize, name: &Option<String>) -> String {
    format!("{list}[{}]{}", i + 1, name.as_ref().map(|n| format!(" ({n})")).unwrap_or_default())
}

fn operation(c: &Ctx, i: usize, o: &OperationSpec) -> Result<LoadCase, InputError> {
    let label = entry_label("operations", i, &o.name);
    let f = |name: &str| format!("{label}.{name}");
    let kind = OperationKind::parse(&o.kind)
        .ok_or_else(|| c.err(&f("kind"), format!("'{}' is not an operation ({})", o.kind, names(OperationKind::ALL.iter().map(|k| k.name())))))?;
    let need = |name: &str, v: &Option<String>, q: Quantity| -> Result<f64, InputError> {
        let t = v.as_ref().ok_or_else(|| c.err(&f(name), format!("missing: {} needs {name}", kind.name())))?;
        c.q(&f(name), t, q)
    };
    let or_zero = |name: &str, v: &Option<String>, q: Quantity| c.opt(&f(name), v, q).map(|x| x.unwrap_or(0.0));
    use OperationKind::*;
    let load = match kind {
        TripOut => LoadCase::trip_out(need("speed", &o.speed, Quantity::Speed)?),
        TripIn => LoadCase::trip_in(need("speed", &o.speed, Quantity::Speed)?),
        RotateOffBottom => LoadCase::rotate_off_bottom(need("rpm", &o.rpm, Quantity::Rotation)?),
        RotaryDrilling => LoadCase::rotary_drilling(
            need("wob", &o.wob, Quantity::Force)?,
            or_zero("bit_torque", &o.bit_torque, Quantity::Torque)?,
            need("rpm", &o.rpm, Quantity::Rotation)?,
            need("rop", &o.rop, Quantity::Speed)?,
        ),
        SlideDrilling => LoadCase::slide_drilling(
            need("wob", &o.wob, Quantity::Force)?,
            or_zero("bit_torque", &o.bit_torque, Quantity::Torque)?,
            need("rop", &o.rop, Quantity::Speed)?,
        ),
        Reaming => LoadCase::reaming(need("rpm", &o.rpm, Quantity::Rotation)?, need("speed", &o.speed, Quantity::Speed)?),
        BackReaming => LoadCase::back_reaming(need("rpm", &o.rpm, Quantity::Rotation)?, need("speed", &o.speed, Quantity::Speed)?),
        Static => LoadCase::static_case(),
    };
    let load = load.named(o.name.as_deref().unwrap_or(kind.name()));
    load.validate().map_err(|e| c.err(&label, e))?;
    Ok(load)
}

/// Element steps a trip schedule may march (depths × elements at each depth
/// × operations × friction pairs): about two minutes on one core at the
/// measured ≈ 15 ns a step, so that no schedule runs for hours unasked.
const MAX_SCHEDULE_STEPS: f64 = 1e10;

fn broomstick(
    c: &Ctx,
    b: &BroomstickSpec,
    ops: &[LoadCase],
    bit_depth: f64,
    mesh_step: f64,
    read: &dyn Fn(&str) -> Result<String, String>,
) -> Result<Broomstick, InputError> {
    let depth_step = match &b.depth_step {
        Some(t) => c.positive("broomstick.depth_step", t, Quantity::Length)?,
        None => 100.0 * 0.3048,
    };
    let depths = drillstring::schedule::depths(depth_step, bit_depth).map_err(|e| c.err("broomstick.depth_step", e))?;
    if b.friction.is_empty() {
        return Err(c.err("broomstick.friction", "give at least one [cased, open] friction pair"));
    }
    for (i, p) in b.friction.iter().enumerate() {
        if !p.iter().all(|m| m.is_finite() && (0.0..=2.0).contains(m)) {
            return Err(c.err(&format!("broomstick.friction[{}]", i + 1), "friction factors must lie in 0..=2"));
        }
    }
    let operations = match &b.operations {
        None => (0..ops.len()).collect(),
        Some(names) => names
            .iter()
            .map(|n| ops.iter().position(|o| &o.name == n).ok_or_else(|| c.err("broomstick.operations", format!("no operation named '{n}'"))))
            .collect::<Result<Vec<_>, _>>()?,
    };
    if operations.is_empty() {
        return Err(c.err("broomstick.operations", "no operations to run"));
    }
    // Each depth marches its own length of string: Σ depth / step elements.
    let steps = depths.iter().map(|d| d / mesh_step).sum::<f64>() * (operations.len() * b.friction.len()) as f64;
    if steps > MAX_SCHEDULE_STEPS {
        return Err(c.err(
            "broomstick.depth_step",
            format!(
                "{} depths × {} operations × {} friction pairs at a {mesh_step} m mesh would march {steps:.1e} element steps (at most {MAX_SCHEDULE_STEPS:.0e}, about two minutes); use a larger depth_step or mesh_step",
                depths.len(),
                operations.len(),
                b.friction.len()
            ),
        ));
    }
    let measured = match &b.measured {
        None => Vec::new(),
        Some(f) => {
            let text = read(f).map_err(|m| c.err("broomstick.measured", m))?;
            measured_points(&text, f)?
        }
    };
    Ok(Broomstick { depths, friction: b.friction.iter().map(|p| FrictionOverride { cased: p[0], open: p[1] }).collect(), operations, measured })
}

/// Reads measured points: columns `depth_<unit>` (or `bit_depth_<unit>`),
/// optional `hookload_<unit>`, `torque_<unit>` and `operation`.
pub fn measured_points(text: &str, file: &str) -> Result<Vec<MeasuredPoint>, InputError> {
    let err = |m: String| InputError(format!("{file}: {m}"));
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
    let headers = rdr.headers().map_err(|e| err(format!("cannot read the header: {e}")))?.clone();
    let mut depth = None;
    let mut hook = None;
    let mut torque = None;
    let mut op = None;
    for (i, h) in headers.iter().enumerate() {
        let lower = h.to_ascii_lowercase();
        let (name, unit) = lower.split_once('_').map(|(a, b)| (a.to_string(), b.to_string())).unwrap_or((lower.clone(), String::new()));
        let (name, unit) =
            if name == "bit" { unit.split_once('_').map(|(a, b)| (format!("bit_{a}"), b.to_string())).unwrap_or((name, unit)) } else { (name, unit) };
        let factor = |q: Quantity| parse(&format!("1 {unit}"), q).map_err(|m| err(format!("column '{h}': {m}")));
        match name.as_str() {
            "depth" | "bit_depth" | "md" => depth = Some((i, factor(Quantity::Length)?)),
            "hookload" => hook = Some((i, factor(Quantity::Force)?)),
            "torque" => torque = Some((i, factor(Quantity::Torque)?)),
            "operation" => op = Some(i),
            _ => {}
        }
    }
    let (di, dk) = depth.ok_or_else(|| err("header has no depth column (e.g. depth_ft)".into()))?;
    let mut out = Vec::new();
    for (r, rec) in rdr.records().enumerate() {
        let row = r + 2;
        let rec = rec.map_err(|e| err(format!("row {row}: {e}")))?;
        let num = |i: usize, k: f64| -> Result<f64, InputError> {
            let cell = rec.get(i).unwrap_or("");
            let v: f64 = cell.parse().map_err(|_| err(format!("row {row}, column '{}': '{cell}' is not a number", &headers[i])))?;
            if v.is_finite() {
                Ok(v * k)
            } else {
                Err(err(format!("row {row}, column '{}': not finite", &headers[i])))
            }
        };
        // An empty cell is a value that was not measured.
        let optional = |col: Option<(usize, f64)>| -> Result<Option<f64>, InputError> {
            match col {
                Some((i, k)) if !rec.get(i).unwrap_or("").is_empty() => num(i, k).map(Some),
                _ => Ok(None),
            }
        };
        out.push(MeasuredPoint {
            bit_depth: num(di, dk)?,
            hookload: optional(hook)?,
            torque: optional(torque)?,
            operation: op.and_then(|i| rec.get(i)).map(str::to_string),
        });
    }
    Ok(out)
}
