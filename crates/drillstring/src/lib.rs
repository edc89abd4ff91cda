//! Drillstring mechanics: the string, hole and fluid model, the mesh along
//! measured depth, and the soft-string torque & drag model with buckling,
//! lock-up and stresses, over single load cases and whole trip schedules.
//!
//! SI units throughout: m, N, N·m, Pa, kg/m³, rad, s.
//!
//! ```
//! use drillstring::prelude::*;
//! use wellpath::{builders, MinCurve};
//!
//! let survey = builders::vertical(1000.0, 30.0).unwrap();
//! let traj = MinCurve::new(&survey);
//! let pipe = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.1086, 1000.0, 284.6);
//! let string = DrillString::new(vec![pipe]).unwrap();
//! let hole = Hole::new(vec![HoleSection::open(1000.0, 0.2159, 0.25)]).unwrap();
//! let fluid = Fluid::uniform(1198.0);
//! let mesh = Mesh::build(&traj, &string, &hole, &fluid, 1000.0, &MeshOptions::default()).unwrap();
//! let r = soft_string::solve(&mesh, &LoadCase::trip_out(0.5), &SoftStringOptions::default()).unwrap();
//! // Vertical well: hookload = buoyed weight.
//! let buoyed = string.buoyed_weight(&fluid);
//! assert!((r.top_tension_n - buoyed).abs() < 1e-6 * buoyed);
//! ```
#![deny(missing_docs)]

pub mod beam;
pub mod component;
pub mod dynamics;
pub mod error;
pub mod fluid;
pub mod hole;
pub mod interpret;
pub mod material;
pub mod mesh;
pub mod schedule;
pub mod soft_string;
pub mod spline_stiff;
pub mod string;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// The types most programs need.
pub mod prelude {
    pub use crate::component::{Component, ComponentKind, ComponentSpec, ToolJoint};
    pub use crate::error::ModelError;
    pub use crate::fluid::Fluid;
    pub use crate::hole::{Hole, HoleKind, HoleSection};
    pub use crate::material::Material;
    pub use crate::mesh::{Mesh, MeshOptions};
    pub use crate::soft_string::{self, LoadCase, NodeResult, OperationKind, SoftStringModel, SoftStringOptions, SoftStringResult};
    pub use crate::string::DrillString;
}
