//! The drillstring as a beam in the hole (issue 7, in progress): the lateral
//! statics of a stepped beam-column along the hole with wall contact and the
//! tangential friction of rotating pipe, on a banded system, coupled to the
//! axial force and torque by the wall's friction (a fixed point outside the
//! lateral Newton); solved directly (Newton, started from a coarse beam or a
//! neighbouring solution) or by damped dynamics in time (`dynamic`), which
//! the full transient model reuses. Not there yet: the Newton on all six
//! unknowns a node (`docs/stiff-string.md`).

pub mod banded;
mod coupled;
pub mod dynamic;
pub mod lateral;
pub mod model;

pub use dynamic::{reference_frequency, DynamicOptions, DynamicReport, LateralStepper, StepReport, Tangential};
pub use lateral::{LateralElement, LateralOptions, LateralProblem, LateralSolution, NodeState};
pub use model::{Route, SolverReport, StiffNode, StiffOptions, StiffResult, StiffStringModel, TensionUpdate, WallClimbing};
