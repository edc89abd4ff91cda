//! Shared set-ups for the physics tests.
#![allow(dead_code)]

pub mod bha;

use drillstring::prelude::*;
use wellpath::{MinCurve, Station, Survey};

/// 5-in 19.5 lb/ft drill pipe weight in air, N/m (19.5 lbf/ft × 14.5939).
pub const DP_WEIGHT: f64 = 19.5 * 14.593_903;

/// A survey from (md m, inc °, azi °) rows.
pub fn survey(rows: &[(f64, f64, f64)]) -> Survey {
    Survey::new(rows.iter().map(|&(m, i, a)| Station::from_degrees(m, i, a)).collect()).unwrap()
}

/// A plain 5-in drill pipe string of `length` m.
pub fn dp_string(length: f64) -> DrillString {
    DrillString::new(vec![ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, length, DP_WEIGHT)]).unwrap()
}

/// One open-hole section to `td` m, 8.5 in, friction `mu`.
pub fn open_hole(td: f64, mu: f64) -> Hole {
    Hole::new(vec![HoleSection::open(td, 0.2159, mu)]).unwrap()
}

/// The two-route test's well: jointed 5-in pipe (6⅝ × 2¾-in tool joints
/// 0.5 m long, 9.4 m joints) through a 3°/30 m build to 60°, a 600 m
/// tangent and a 2°/30 m drop-turn, 1,900 m, open 8½-in hole with friction
/// 0.25, mud 1,198 kg/m³.
pub fn jointed_test_well() -> (MinCurve, DrillString, Hole, Fluid) {
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (400.0, 0.0, 0.0), (1000.0, 60.0, 0.0), (1600.0, 60.0, 0.0), (1900.0, 45.0, 15.0)]));
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, 1900.0, DP_WEIGHT);
    spec.joint_length = Some(9.4);
    spec.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    (traj, DrillString::new(vec![spec]).unwrap(), open_hole(1900.0, 0.25), Fluid::uniform(1198.0))
}

/// Runs one load case on a minimum-curvature well.
pub fn run(traj: &MinCurve, string: &DrillString, hole: &Hole, fluid: &Fluid, bit: f64, step: f64, load: &LoadCase) -> SoftStringResult {
    let mesh = Mesh::build(traj, string, hole, fluid, bit, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
    soft_string::solve(&mesh, load, &SoftStringOptions::default()).unwrap()
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-30)
}
