//! The stiff string in `td --model stiff|all` (issue 7, in progress):
//! hookload, torque and the solver's report per operation, and per node the
//! pipe's offset and contact angle in the hole.

use crate::case::Case;
use crate::display::Display;
use drillstring::beam::{StiffOptions, StiffResult, StiffStringModel};
use drillstring::mesh::Mesh;
use drillstring::soft_string::LoadCase;
use rayon::prelude::*;
use serde_json::{json, Value};

/// Every operation of the case on the stiff string: the result, or why the
/// solve failed (it says so, with its residual, rather than answer).
pub fn solve(case: &Case, mesh: &Mesh) -> anyhow::Result<Vec<Result<StiffResult, String>>> {
    let model = StiffStringModel::new(case.trajectory.as_dyn(), mesh).map_err(|e| anyhow::anyhow!("{}: stiff string: {e}", case.file))?;
    let options = StiffOptions { block_weight: case.soft.block_weight, ..StiffOptions::default() };
    Ok(case.operations.par_iter().map(|op| model.solve(op, &options).map_err(|e| e.to_string())).collect())
}

/// JSON of one stiff-string operation (SI, unit in every key; a contact
/// angle that does not apply, on the axis or in a vertical hole, is absent).
pub fn operation_json(load: &LoadCase, r: &Result<StiffResult, String>) -> Value {
    let body = match r {
        Err(message) => json!({"solver": {"converged": false, "message": message}}),
        Ok(r) => json!({
            "hookload_n": r.hookload,
            "surface_torque_n_m": r.surface_torque,
            "bit_side_force_n": r.bit_side_force,
            "solver": {
                "method": "Newton on the banded lateral beam-column, axial force and torque iterated to a fixed point",
                "iterations": r.solver.outer_iterations,
                "lateral_iterations": r.solver.lateral_iterations,
                "residual_n": r.solver.residual,
                "axial_change_n": r.solver.axial_change,
                "max_penetration_m": r.solver.max_penetration,
                "converged": r.solver.converged,
            },
            "profile": r.nodes.iter().map(|n| json!({
                "md_m": n.md, "lateral_offset_m": n.lateral_offset, "contact_angle_deg": n.contact_angle_deg,
                "in_contact": n.in_contact, "wall_force_node_n": n.wall_force,
                "effective_tension_n": n.effective_tension, "torque_n_m": n.torque, "bending_moment_n_m": n.bending_moment,
            })).collect::<Vec<_>>(),
        }),
    };
    let mut v = json!({"name": load.name, "kind": load.kind.name(), "model": "stiff"});
    if let (Value::Object(head), Value::Object(rest)) = (&mut v, body) {
        head.extend(rest);
    }
    super::without_nulls(v)
}

/// The stiff-string table printed by `td`.
pub fn print_table(case: &Case, results: &[Result<StiffResult, String>], d: &Display) -> anyhow::Result<()> {
    let (f, t) = (d.force.0, d.torque.0);
    outln!("stiff string (beam in the hole with wall contact and climbing friction; in progress: no lock-up search, compression may not converge):");
    outln!("{:<22} {:>10} {:>10} {:>14} {:>16} {:>12}", "operation", format!("HL {f}"), format!("ST {t}"), "contact nodes", "outer/Newton it", "residual N");
    for (op, r) in case.operations.iter().zip(results) {
        match r {
            Ok(r) => outln!(
                "{:<22} {:>10.1} {:>10.2} {:>14} {:>16} {:>12.2e}",
                op.name,
                d.force(r.hookload),
                d.torque(r.surface_torque),
                r.nodes.iter().filter(|n| n.in_contact).count(),
                format!("{}/{}", r.solver.outer_iterations, r.solver.lateral_iterations),
                r.solver.residual
            ),
            Err(m) => outln!("{:<22} not solved: {m}", op.name),
        }
    }
    Ok(())
}
