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

/// Runs one load case on a minimum-curvature well.
pub fn run(traj: &MinCurve, string: &DrillString, hole: &Hole, fluid: &Fluid, bit: f64, step: f64, load: &LoadCase) -> SoftStringResult {
    let mesh = Mesh::build(traj, string, hole, fluid, bit, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
    soft_string::solve(&mesh, load, &SoftStringOptions::default()).unwrap()
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-30)
}
