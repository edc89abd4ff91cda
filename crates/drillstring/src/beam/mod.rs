//! The drillstring as a beam in the hole (issue 7, in progress): the lateral
//! statics of a stepped beam-column along the hole with wall contact, on a
//! banded system. What exists so far is the solver for the lateral problem
//! under a given axial force; the coupling to axial and torsional friction,
//! the build from a case and the CLI are not there yet (`docs/stiff-string.md`).

pub mod banded;
pub mod lateral;

pub use lateral::{LateralElement, LateralOptions, LateralProblem, LateralSolution};
