//! Trip schedules and broomstick charts: every operation over a range of
//! bit depths, for several friction-factor pairs, in parallel.

use crate::error::ModelError;
use crate::fluid::Fluid;
use crate::hole::Hole;
use crate::mesh::{Mesh, MeshOptions, NodeCache};
use crate::soft_string::{FrictionOverride, LoadCase, ModelBuffers, SoftStringModel, SoftStringOptions, Summary};
use crate::string::DrillString;
use rayon::prelude::*;
use wellpath::Trajectory;

/// What to run.
#[derive(Debug, Clone)]
pub struct Schedule {
    /// Bit depths, m.
    pub bit_depths: Vec<f64>,
    /// Friction pairs (cased, open); an empty list uses the hole's own.
    pub friction: Vec<FrictionOverride>,
    /// Operations.
    pub operations: Vec<LoadCase>,
}

/// One computed point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchedulePoint {
    /// Bit depth, m.
    pub bit_depth: f64,
    /// Index into [`Schedule::friction`] (0 when the hole's own is used).
    pub friction: usize,
    /// Index into [`Schedule::operations`].
    pub operation: usize,
    /// Hookload, torque, WOB, lock-up flag.
    pub summary: Summary,
}

/// Largest number of bit depths in a schedule (guards a step in the wrong unit).
pub const MAX_DEPTHS: usize = 100_000;

/// Bit depths every `step` m from `step` to `td`, with `td` included.
pub fn depths(step: f64, td: f64) -> Result<Vec<f64>, ModelError> {
    if !(step.is_finite() && step > 0.0 && td.is_finite() && td > 0.0) {
        return Err(ModelError::Invalid { item: "trip schedule".into(), message: format!("depth step {step} m and TD {td} m must be positive") });
    }
    let n = (td / step).floor();
    if n > MAX_DEPTHS as f64 {
        return Err(ModelError::Invalid {
            item: "trip schedule".into(),
            message: format!("a depth step of {step} m to {td} m gives more than {MAX_DEPTHS} depths"),
        });
    }
    let n = n as usize;
    let mut v: Vec<f64> = (1..=n).map(|k| k as f64 * step).collect();
    if v.last().is_none_or(|&d| td - d > 1e-6) {
        v.push(td);
    }
    Ok(v)
}

/// Runs every operation at every depth for every friction pair. `progress`
/// is called once per finished depth (from worker threads).
#[allow(clippy::too_many_arguments)]
pub fn run(
    traj: &dyn Trajectory,
    string: &DrillString,
    hole: &Hole,
    fluid: &Fluid,
    mesh_options: &MeshOptions,
    options: &SoftStringOptions,
    schedule: &Schedule,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SchedulePoint>, ModelError> {
    for op in &schedule.operations {
        op.validate()?;
    }
    let frictions: Vec<Option<FrictionOverride>> = if schedule.friction.is_empty() { vec![None] } else { schedule.friction.iter().map(|f| Some(*f)).collect() };
    let cache = NodeCache::new(traj, mesh_options.step)?;
    let cases: Vec<(LoadCase, Option<FrictionOverride>)> =
        frictions.iter().flat_map(|fr| schedule.operations.iter().map(move |op| (op.clone(), *fr))).collect();
    let n_ops = schedule.operations.len();
    // Each worker keeps one mesh and one model's storage and rebuilds them per depth.
    let per_depth = |work: &mut (Option<Mesh>, ModelBuffers), &d: &f64| -> Result<Vec<SchedulePoint>, ModelError> {
        let mesh = match &mut work.0 {
            Some(m) => m,
            slot => slot.insert(Mesh::build(traj, string, hole, fluid, d, mesh_options)?),
        };
        mesh.rebuild(traj, string, hole, fluid, d, mesh_options, Some(&cache))?;
        let model = SoftStringModel::with_buffers(mesh, options, std::mem::take(&mut work.1))?;
        let summaries = model.summaries(&cases);
        work.1 = model.into_buffers();
        progress();
        Ok(summaries?.into_iter().enumerate().map(|(k, summary)| SchedulePoint { bit_depth: d, friction: k / n_ops, operation: k % n_ops, summary }).collect())
    };
    let chunks: Vec<Vec<SchedulePoint>> = schedule.bit_depths.par_iter().map_init(|| (None, ModelBuffers::default()), per_depth).collect::<Result<_, _>>()?;
    Ok(chunks.into_iter().flatten().collect())
}
