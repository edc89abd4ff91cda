//! The drillstring as a beam in the hole (issue 7, in progress): the lateral
//! statics of a stepped beam-column along the hole with wall contact, on a
//! banded system, coupled to the axial force and torque by the wall's
//! friction. Not there yet: the direct Newton on all unknowns, the
//! time-integration route, the spline stiff-string model, tangential
//! friction and the CLI (`docs/stiff-string.md`).

pub mod banded;
pub mod dynamic;
pub mod lateral;
pub mod model;

pub use dynamic::{reference_frequency, DynamicOptions, DynamicReport, LateralStepper, StepReport, Tangential};
pub use lateral::{LateralElement, LateralOptions, LateralProblem, LateralSolution, NodeState};
pub use model::{Route, SolverReport, StiffNode, StiffOptions, StiffResult, StiffStringModel};
