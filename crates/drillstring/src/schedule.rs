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

/// A stiff-string trip schedule: its points, and the solves that failed
/// (bit depth m, friction index, operation index, why) — left out of the
/// points rather than answered.
#[derive(Debug, Clone, Default)]
pub struct StiffSchedule {
    /// Converged or locked points.
    pub points: Vec<SchedulePoint>,
    /// Solves that did not converge.
    pub failures: Vec<(f64, usize, usize, String)>,
    /// Rotating solves that fell back to less of the climb up the wall
    /// than asked for (bit depth, friction pair, operation, where it climbed).
    pub reduced_climb: Vec<(f64, usize, usize, crate::beam::WallClimbing)>,
}

/// A stiff-string point found locked.
const LOCKED: Summary = Summary { top_tension: f64::NAN, hookload: f64::NAN, surface_torque: f64::NAN, wob: 0.0, locked: true };

/// Bit depths in one run of a stiff schedule's depth chain: each run is a
/// task of its own (the runs go in parallel), and within it each depth's
/// first friction pair starts from the last depth's solution.
pub const STIFF_DEPTH_CHAIN: usize = 8;

/// Runs every operation at every depth for every friction pair on the stiff
/// string (direct route), `block_weight` N added to hookloads. Each
/// operation over a run of [`STIFF_DEPTH_CHAIN`] consecutive depths is one
/// task, run in parallel: at the run's first depth the first friction pair
/// is solved cold (from the coarse beam); at each further depth it starts
/// from the last depth's first pair's solution (a rough start: another
/// beam, interpolated along the hole); each further pair starts from the
/// last pair's solution on the same beam (same hole, same string: only the
/// friction differs, so the contacts barely move); a rotating solve that
/// falls back from it to less of the climb up the wall is tried again from
/// the same pair's solution at the last depth, and keeps the climb if that
/// one does (buckled pipe's balances with the climb are reached from some
/// starts and missed from others); a started solve that does not converge
/// is tried once more cold; a pair found locked starts the next depth
/// from its lock-up's last iterate. Moving down (trip in,
/// reaming, drilling), a pair with no lower factors than one found locked
/// at the same depth is locked without a solve (the drag grows with the
/// friction). `progress` is called once per finished point.
#[allow(clippy::too_many_arguments)]
pub fn run_stiff(
    traj: &dyn Trajectory,
    string: &DrillString,
    hole: &Hole,
    fluid: &Fluid,
    mesh_options: &MeshOptions,
    block_weight: f64,
    schedule: &Schedule,
    progress: &(dyn Fn() + Sync),
) -> Result<StiffSchedule, ModelError> {
    use crate::beam::{Route, StiffOptions, StiffResult, StiffStringModel};
    for op in &schedule.operations {
        op.validate()?;
    }
    let frictions: Vec<Option<FrictionOverride>> = if schedule.friction.is_empty() { vec![None] } else { schedule.friction.iter().map(|f| Some(*f)).collect() };
    let tasks: Vec<(usize, &[f64])> =
        schedule.bit_depths.chunks(STIFF_DEPTH_CHAIN).flat_map(|run| (0..schedule.operations.len()).map(move |o| (o, run))).collect();
    let options = StiffOptions { block_weight, ..StiffOptions::default() };
    // One depth of one operation, every friction pair; `last_depth` holds
    // each pair's latest solution at the depths before (updated here).
    let depth_points = |d: f64, o: usize, load: &LoadCase, last_depth: &mut [Option<StiffResult>], out: &mut StiffSchedule| -> Result<(), ModelError> {
        let mut previous: Option<(StiffResult, Option<FrictionOverride>)> = None;
        let mut mesh = Mesh::build(traj, string, hole, fluid, d, mesh_options)?;
        // The beam's geometry, built once a depth; each pair sets its friction on it.
        let mut beam: Option<StiffStringModel> = None;
        // Moving down, the drag grows with the friction: a string locked
        // under one pair is locked under every pair with no lower factor.
        let mut locked_at: Option<FrictionOverride> = None;
        for (f, friction) in frictions.iter().enumerate() {
            if let (Some(lock), Some(fr)) = (locked_at, friction) {
                if load.axial_speed < 0.0 && fr.cased >= lock.cased && fr.open >= lock.open {
                    out.points.push(SchedulePoint { bit_depth: d, friction: f, operation: o, summary: LOCKED });
                    progress();
                    continue;
                }
            }
            if let Some(fr) = friction {
                for e in &mut mesh.elements {
                    let m = if e.cased { fr.cased } else { fr.open };
                    (e.mu_axial, e.mu_rotational) = (m, m);
                }
            }
            let model = match &beam {
                Some(b) => b.with_friction_of(&mesh)?,
                None => StiffStringModel::new(traj, &mesh)?,
            };
            if beam.is_none() {
                beam = Some(model.clone());
            }
            // A converged pair with no higher factors may prove this one
            // locked at once (`StiffStringModel::locked_beyond`).
            let raised = |p: &Option<FrictionOverride>| matches!((p, friction), (Some(p), Some(fr)) if fr.cased >= p.cased && fr.open >= p.open);
            if previous.as_ref().is_some_and(|(p, pf)| raised(pf) && model.locked_beyond(load, &options, p).is_some()) {
                locked_at = *friction;
                out.points.push(SchedulePoint { bit_depth: d, friction: f, operation: o, summary: LOCKED });
                progress();
                continue;
            }
            // Pipe that does not rotate: from this pair at the last depth,
            // whose friction, and so compression, is this one's (the
            // example's slackoff chart every 100 ft: 159,620 → 110,814
            // full-beam steps, with the tension below). Rotating pipe, and
            // a pair without one: from the last pair at this depth (rotary
            // drilling took 38 % more steps from the last depth).
            let own_last = last_depth[f].as_ref().filter(|_| load.rpm == 0.0);
            let from_last_depth = previous.is_none() || own_last.is_some();
            let start = own_last.or(previous.as_ref().map(|(p, _)| p)).or(last_depth[f].as_ref());
            let mut result = model.solve_from(load, &options, Route::Direct, start);
            // Rotating pipe that fell back to less of the climb from the
            // last pair's solution: the same pair's at the last depth is
            // another start (the climb of buckled pipe has balances that
            // one start reaches and another misses).
            if let (Ok(r), Some(other), false) = (&result, last_depth[f].as_ref(), from_last_depth) {
                if r.solver.wall_climbing != options.wall_climbing {
                    if let Ok(again) = model.solve_from(load, &options, Route::Direct, Some(other)) {
                        if again.solver.wall_climbing == options.wall_climbing {
                            result = Ok(again);
                        }
                    }
                }
            }
            // A started solve that does not converge is tried once more
            // cold, from the coarse beam: near lock-up which start a solve
            // converges from is the solver's path (the example's slackoff at
            // 6,065.5 m, μ 0.20/0.25: 30 outer iterations from its neighbour
            // without converging, 37 from the coarse beam to 20.5 kN).
            if matches!(result, Err(ModelError::NotConverged { .. })) && start.is_some() {
                result = model.solve_from(load, &options, Route::Direct, None);
            }
            let summary = match result {
                Ok(r) => {
                    last_depth[f] = Some(r.clone());
                    if r.solver.wall_climbing != options.wall_climbing {
                        out.reduced_climb.push((d, f, o, r.solver.wall_climbing));
                    }
                    let s = Summary {
                        top_tension: r.hookload - block_weight,
                        hookload: r.hookload,
                        surface_torque: r.surface_torque,
                        wob: load.wob,
                        locked: false,
                    };
                    previous = Some((r, *friction));
                    Some(s)
                }
                Err(ModelError::Locked { last_iterate, .. }) => {
                    locked_at = *friction;
                    // The next depth's lock-up is proved from the last
                    // iterate of this one (its tension carried along the
                    // string), not cold again: the example's slackoff
                    // chart every 100 ft, the same verdicts and hookloads,
                    // 10–14 % less time (docs/stiff-string.md).
                    if let Some(iterate) = last_iterate {
                        last_depth[f] = Some(*iterate);
                    }
                    Some(LOCKED)
                }
                Err(ModelError::NotConverged { message, .. }) => {
                    out.failures.push((d, f, o, message));
                    None
                }
                Err(e) => return Err(e),
            };
            if let Some(summary) = summary {
                out.points.push(SchedulePoint { bit_depth: d, friction: f, operation: o, summary });
            }
            progress();
        }
        Ok(())
    };
    let task = |&(o, run): &(usize, &[f64])| -> Result<StiffSchedule, ModelError> {
        let load = &schedule.operations[o];
        let mut out = StiffSchedule::default();
        // Each friction pair's solution at the last depth where it had one,
        // or the last iterate of its lock-up there.
        let mut last_depth: Vec<Option<StiffResult>> = vec![None; frictions.len()];
        for &d in run {
            depth_points(d, o, load, &mut last_depth, &mut out)?;
        }
        Ok(out)
    };
    // The deepest runs first: they take the longest (buckled pipe near
    // lock-up, the longest beam), and the shallow ones then fill the cores
    // to the end instead of one deep run left on one core.
    let mut results: Vec<StiffSchedule> = tasks.par_iter().rev().map(task).collect::<Result<_, _>>()?;
    results.reverse();
    let mut all = StiffSchedule::default();
    for r in results {
        all.points.extend(r.points);
        all.failures.extend(r.failures);
        all.reduced_climb.extend(r.reduced_climb);
    }
    all.points.sort_by(|a, b| a.bit_depth.total_cmp(&b.bit_depth).then(a.friction.cmp(&b.friction)).then(a.operation.cmp(&b.operation)));
    Ok(all)
}
