//! The drillstring as a beam in the hole (issue 7, in progress): the lateral
//! statics of a stepped beam-column along the hole with wall contact and the
//! tangential friction of rotating pipe, on a banded system, coupled to the
//! axial force by the wall's friction — the tension moved by Newton's step
//! on both balances together (`coupled`), the lateral problem re-solved
//! under it — and the torque marched; solved directly (Newton, started from
//! a coarse beam or a neighbouring solution) or by damped dynamics in time
//! (`dynamic`), which the full transient model reuses
//! (`docs/stiff-string.md`).

pub mod banded;
pub mod buckled;
mod coupled;
pub mod dynamic;
pub mod lateral;
pub mod model;

pub use dynamic::{reference_frequency, DynamicOptions, DynamicReport, LateralStepper, StepReport, Tangential};
pub use lateral::{LateralElement, LateralOptions, LateralProblem, LateralSolution, NodeState, StageShortfall};
pub use model::{Route, SolverReport, StiffNode, StiffOptions, StiffResult, StiffStringModel, TensionUpdate, WallClimbing};
