//! The effective-tension soft-string torque & drag model (Johancsik 1984,
//! Sheppard 1987, vector form of Mitchell & Samuel), integrated from the bit
//! to surface on the mesh, with velocity-split friction, buckling feedback,
//! lock-up detection and stresses. Derivation: `docs/soft-string.md`.

pub mod buckling;
mod march;
mod operation;
mod report;
mod result;
pub mod stress;

pub use buckling::{BucklingClearance, BucklingCriteria, BucklingLimits, BucklingState, Onset};
pub use march::{ModelBuffers, SoftStringModel};
pub use operation::{LoadCase, OperationKind};
pub use result::{BuckledInterval, ConnectionCheck, JointForce, LockUp, LockUpCause, NodeResult, SoftStringResult, Summary, WorstPoint};

use crate::error::ModelError;
use crate::mesh::Mesh;

/// Friction factors replacing the hole's own: one for cased sections and
/// one for open hole, axial and rotational alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionOverride {
    /// Friction factor inside casing.
    pub cased: f64,
    /// Friction factor in open hole.
    pub open: f64,
}

/// Settings of the soft-string solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoftStringOptions {
    /// Feed the extra wall force of helically buckled pipe back into
    /// friction (default true).
    pub buckling: bool,
    /// Onset criteria (default Chen–Cheatham / Dawson–Paslay / Lubinski).
    pub criteria: BucklingCriteria,
    /// Clearance of tool-jointed pipe used by the onset criteria and the
    /// helical wall force (default the pipe body's).
    pub clearance: BucklingClearance,
    /// Travelling-block weight added to the top tension to give the hookload, N (default 0).
    pub block_weight: f64,
    /// Relative tolerance of the implicit (trapezoidal) step (default 1e-10).
    pub tolerance: f64,
    /// Fixed-point iterations per step before the step is halved (default 30).
    pub max_iterations: usize,
    /// Friction factors overriding the hole's (default none).
    pub friction: Option<FrictionOverride>,
}

impl Default for SoftStringOptions {
    fn default() -> Self {
        SoftStringOptions {
            buckling: true,
            criteria: BucklingCriteria::default(),
            clearance: BucklingClearance::default(),
            block_weight: 0.0,
            tolerance: 1e-10,
            max_iterations: 30,
            friction: None,
        }
    }
}

/// Solves one load case on a mesh (prepares the model and runs it once).
pub fn solve(mesh: &Mesh, load: &LoadCase, options: &SoftStringOptions) -> Result<SoftStringResult, ModelError> {
    SoftStringModel::new(mesh, options)?.solve(load)
}
