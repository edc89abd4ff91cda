//! The spline stiff-string model in `td --model spline-stiff|all`: pipe in
//! continuous contact with the shear of its bending stiffness (seed 001).

use crate::case::Case;
use crate::display::Display;
use drillstring::error::ModelError;
use drillstring::mesh::Mesh;
use drillstring::soft_string::LoadCase;
use drillstring::spline_stiff::{self, SplineStiffResult};
use rayon::prelude::*;
use serde_json::{json, Value};

/// Every operation of the case on the spline stiff string, or why it failed.
pub fn solve(case: &Case, mesh: &Mesh) -> Vec<Result<SplineStiffResult, ModelError>> {
    case.operations.par_iter().map(|op| spline_stiff::solve(case.trajectory.as_dyn(), mesh, op, case.soft.block_weight)).collect()
}

/// JSON of one operation (SI, unit in every key).
pub fn operation_json(load: &LoadCase, r: &Result<SplineStiffResult, ModelError>) -> Value {
    let body = match r {
        Err(e) => super::failed_operation_json(e),
        Ok(r) => json!({
            "locked": false,
            "hookload_n": r.hookload,
            "surface_torque_n_m": r.surface_torque,
            // The bit is the last node: in continuous contact it takes the
            // lowest half-cell's contact and the bending shear from above.
            "bit_side_force_n": r.nodes.last().map_or(0.0, |n| n.wall_force.norm()),
            // The pipe lies on the wall by the model's assumption: nothing
            // penetrates it.
            "solver": {
                "method": "continuous contact marched from the bit, tension, torque and wall force solved together at each node",
                "iterations": r.iterations, "residual_n": r.residual, "max_penetration_m": 0.0, "converged": r.converged,
            },
            "profile": r.nodes.iter().map(|n| json!({
                "md_m": n.md, "wall_force_node_n": n.wall_force.norm(), "effective_tension_n": n.effective_tension,
                "torque_n_m": n.torque, "bending_moment_n_m": n.bending_moment,
            })).collect::<Vec<_>>(),
        }),
    };
    super::model_operation_json(load, "spline-stiff", body)
}

/// The table printed by `td`.
pub fn print_table(case: &Case, results: &[Result<SplineStiffResult, ModelError>], d: &Display) -> anyhow::Result<()> {
    let (f, t) = (d.force.0, d.torque.0);
    outln!("spline stiff string (continuous contact with bending shear, seed 001):");
    if case.trajectory.name() != "spline" {
        outln!(
            "  note: the trajectory is {}: its curvature jumps at stations act as concentrated forces EI Δκ/ds; use trajectory model \"spline\"",
            case.trajectory.name()
        );
    }
    outln!("{:<22} {:>10} {:>10} {:>16}", "operation", format!("HL {f}"), format!("ST {t}"), format!("max wall {f}"));
    for (op, r) in case.operations.iter().zip(results) {
        match r {
            Ok(r) => outln!(
                "{:<22} {:>10.1} {:>10.2} {:>16.2}",
                op.name,
                d.force(r.hookload),
                d.torque(r.surface_torque),
                d.force(r.nodes.iter().map(|n| n.wall_force.norm()).fold(0.0, f64::max))
            ),
            Err(e) => super::print_failed_operation(&op.name, e)?,
        }
    }
    Ok(())
}
