//! The stiff string in `td --model stiff|all` (issue 7, in progress):
//! hookload, torque and the solver's report per operation, and per node the
//! pipe's offset and contact angle in the hole.

use crate::case::Case;
use crate::cli::StiffRoute;
use crate::display::Display;
use crate::plot::{self, Chart, Series, Style};
use drillstring::beam::{DynamicOptions, Route, StiffOptions, StiffResult, StiffStringModel};
use drillstring::error::ModelError;
use drillstring::mesh::Mesh;
use drillstring::soft_string::LoadCase;
use drillstring::soft_string::SoftStringResult;
use rayon::prelude::*;
use serde_json::{json, Value};

/// Every operation of the case on the stiff string: the result, or why the
/// solve failed (it says so, with its residual, rather than answer).
pub fn solve(case: &Case, mesh: &Mesh, route: StiffRoute) -> anyhow::Result<Vec<Result<StiffResult, ModelError>>> {
    let model = StiffStringModel::new(case.trajectory.as_dyn(), mesh).map_err(|e| anyhow::anyhow!("{}: stiff string: {e}", case.file))?;
    let (route, tolerance) = match route {
        StiffRoute::Direct => (Route::Direct, StiffOptions::default().tolerance),
        // At rest is not at a residual: the axial fixed point to 10⁻⁴ of the weight.
        StiffRoute::TimeIntegration => (Route::TimeIntegration(DynamicOptions::default()), 1e-4),
    };
    let options = StiffOptions { block_weight: case.soft.block_weight, tolerance, ..StiffOptions::default() };
    Ok(case.operations.par_iter().map(|op| model.solve_by(op, &options, route)).collect())
}

/// JSON of one stiff-string operation (SI, unit in every key; a contact
/// angle that does not apply, on the axis, is absent; in a vertical hole
/// it is read from north).
pub fn operation_json(load: &LoadCase, r: &Result<StiffResult, ModelError>) -> Value {
    let body = match r {
        Err(e) => super::failed_operation_json(e),
        Ok(r) => json!({
            "locked": false,
            "hookload_n": r.hookload,
            "surface_torque_n_m": r.surface_torque,
            "bit_side_force_n": r.bit_side_force,
            "solver": {
                "method": if r.solver.time_steps > 0 {
                    "damped dynamics of the lateral beam-column (generalised-α) until at rest, axial force and torque iterated to a fixed point"
                } else {
                    "Newton on the banded lateral beam-column; the tension by Newton on the lateral and axial balances together (the lateral unknowns eliminated by solving for them), the torque marched"
                },
                "time_steps": r.solver.time_steps,
                "iterations": r.solver.outer_iterations,
                "lateral_iterations": r.solver.lateral_iterations,
                "coarse_iterations": r.solver.coarse_iterations,
                "newton_steps": r.solver.newton_steps,
                "wob_continuation_steps": r.solver.wob_steps,
                "wall_climbing": r.solver.wall_climbing.name(),
                "residual_n": r.solver.residual,
                "axial_change_n": r.solver.axial_change,
                "max_penetration_m": r.solver.max_penetration,
                "converged": r.solver.converged,
            },
            "buckled": super::td::buckled_json(&r.buckled),
            "joints": r.joints.iter().map(|&(md, f)| json!({"md_m": md, "wall_force_n": f})).collect::<Vec<_>>(),
            "profile": r.nodes.iter().map(|n| json!({
                "md_m": n.md, "lateral_offset_m": n.lateral_offset, "contact_angle_deg": n.contact_angle_deg, "clearance_m": n.clearance,
                "in_contact": n.in_contact, "wall_force_node_n": n.wall_force,
                "wall_force_n_per_m": n.wall_force_per_length,
                "effective_tension_n": n.effective_tension, "true_tension_n": n.true_tension, "torque_n_m": n.torque, "bending_moment_n_m": n.bending_moment,
                "axial_stress_pa": n.stress.axial, "bending_stress_pa": n.stress.bending, "shear_stress_pa": n.stress.shear,
                "hoop_stress_pa": n.stress.hoop, "radial_stress_pa": n.stress.radial, "von_mises_pa": n.stress.von_mises,
                "percent_yield": n.stress.percent_yield, "safety_factor": n.stress.safety_factor,
            })).collect::<Vec<_>>(),
        }),
    };
    super::model_operation_json(load, "stiff", body)
}

/// The stiff-string table printed by `td`.
pub fn print_table(case: &Case, results: &[Result<StiffResult, ModelError>], d: &Display) -> anyhow::Result<()> {
    let (f, t) = (d.force.0, d.torque.0);
    outln!("stiff string (beam in the hole with wall contact and climbing friction):");
    outln!(
        "{:<22} {:>10} {:>10} {:>14} {:>16} {:>12} {:>14}  {}",
        "operation",
        format!("HL {f}"),
        format!("ST {t}"),
        "contact nodes",
        "outer/Newton it",
        "residual N",
        format!("min SF @{}", d.length.0),
        format!("buckled by its shape ({})", d.length.0)
    );
    for (op, r) in case.operations.iter().zip(results) {
        match r {
            Ok(r) => {
                // The least safety factor (von Mises against yield) along the string.
                let worst =
                    r.nodes.iter().filter(|n| n.stress.safety_factor.is_finite()).min_by(|a, b| a.stress.safety_factor.total_cmp(&b.stress.safety_factor));
                outln!(
                    "{:<22} {:>10.1} {:>10.2} {:>14} {:>16} {:>12.2e} {:>14}  {}",
                    op.name,
                    d.force(r.hookload),
                    d.torque(r.surface_torque),
                    r.nodes.iter().filter(|n| n.in_contact).count(),
                    format!("{}/{}", r.solver.outer_iterations, r.solver.lateral_iterations),
                    r.solver.residual,
                    worst.map_or("-".into(), |n| format!("{:.2} @{:.0}", n.stress.safety_factor, d.len(n.md))),
                    super::td::intervals(&r.buckled, d)
                );
                if let Some(n) = worst.filter(|n| n.stress.safety_factor < 1.0) {
                    outln!("  warning: {} exceeds yield at {:.0} {} ({:.0}% of yield)", op.name, d.len(n.md), d.length.0, n.stress.percent_yield);
                }
            }
            Err(e) => super::print_failed_operation(&op.name, e)?,
        }
    }
    Ok(())
}

/// Half-width of the window over which the side and top views take the
/// pipe body's clearance, m (about half a joint).
const BODY_WINDOW: f64 = 5.0;

/// Plots of the stiff string: the pipe's offset from the hole's axis along
/// MD (its position in the hole, in units of length), and the wall force
/// per node of both models (soft where it ran, dashed) side by side.
pub fn plots(case: &Case, soft: &[SoftStringResult], stiff: &[Result<StiffResult, ModelError>], d: &Display, out: &std::path::Path) -> anyhow::Result<()> {
    let l = d.length.0;
    let title = |s: &str| format!("{s} — {}", if case.title.is_empty() { &case.file } else { &case.title });
    let solved: Vec<(usize, &LoadCase, &StiffResult)> =
        case.operations.iter().zip(stiff).enumerate().filter_map(|(i, (op, r))| r.as_ref().ok().map(|r| (i, op, r))).collect();
    // Offsets in inches or millimetres.
    let small = |m: f64| m / d.length.1 * if d.field { 12.0 } else { 1000.0 };
    let offset = solved
        .iter()
        .map(|&(i, op, r)| Series {
            label: op.name.clone(),
            points: r.nodes.iter().map(|n| (small(n.lateral_offset), d.len(n.md))).collect(),
            style: Style::Line,
            color: i,
        })
        .collect();
    let unit = if d.field { "lbf" } else { "N" };
    let to_unit = |f: f64| f / if d.field { 4.448_221_615_260_5 } else { 1.0 };
    let mut wall: Vec<Series> = solved
        .iter()
        .map(|&(i, op, r)| Series {
            label: format!("{} (stiff)", op.name),
            points: r.nodes.iter().filter(|n| n.in_contact).map(|n| (to_unit(n.wall_force), d.len(n.md))).collect(),
            style: Style::Points,
            color: i,
        })
        .collect();
    for (i, r) in soft.iter().enumerate().filter(|(_, r)| r.valid) {
        wall.push(Series {
            label: format!("{} (soft)", r.load.name),
            points: r.nodes.iter().map(|n| (to_unit(n.wall_force_node), d.len(n.md))).collect(),
            style: Style::Dashed,
            color: i,
        });
    }
    for &(i, op, r) in &solved {
        wall.push(Series {
            label: format!("{} (stiff, per tool joint)", op.name),
            points: r.joints.iter().map(|&(md, f)| (to_unit(f), d.len(md))).collect(),
            style: Style::Line,
            color: i,
        });
    }
    // Side and top views: the offset's components towards the high side
    // and towards the right looking down-hole, inside the clearance (in a
    // vertical hole towards north and east).
    let view = |component: fn(f64, f64) -> f64| -> Vec<Series> {
        let mut series: Vec<Series> = solved
            .iter()
            .map(|&(i, op, r)| Series {
                label: op.name.clone(),
                points: r
                    .nodes
                    .iter()
                    .filter(|n| n.contact_angle_deg.is_finite())
                    .map(|n| (small(component(n.lateral_offset, n.contact_angle_deg.to_radians())), d.len(n.md)))
                    .collect(),
                style: Style::Line,
                color: i,
            })
            .collect();
        // The wall for the pipe body: the largest node clearance within a
        // joint's length (tool joints' smaller ones stay off the line).
        if let Some(&(_, _, r)) = solved.first() {
            let body: Vec<(f64, f64)> = r
                .nodes
                .iter()
                .map(|n| {
                    let (lo, hi) = (r.nodes.partition_point(|m| m.md < n.md - BODY_WINDOW), r.nodes.partition_point(|m| m.md <= n.md + BODY_WINDOW));
                    (n.md, r.nodes[lo..hi].iter().map(|m| m.clearance).fold(0.0, f64::max))
                })
                .collect();
            for sign in [1.0, -1.0] {
                series.push(Series {
                    label: if sign > 0.0 { "wall (pipe body clearance)".into() } else { String::new() },
                    points: body.iter().map(|&(md, c)| (small(sign * c), d.len(md))).collect(),
                    style: Style::Dashed,
                    color: 9,
                });
            }
        }
        series
    };
    let length_unit = if d.field { "in" } else { "mm" };
    let charts = [
        (
            "stiff_offset",
            Chart::depth(title("Pipe offset from the hole's axis (stiff string)"), format!("Offset ({length_unit})"), format!("MD ({l})"), offset),
        ),
        (
            "stiff_side_view",
            Chart::depth(
                title("Side view: pipe towards the high side (north where vertical) (stiff string)"),
                format!("Offset to the high side ({length_unit})"),
                format!("MD ({l})"),
                view(|u, angle| u * angle.cos()),
            ),
        ),
        (
            "stiff_top_view",
            Chart::depth(
                title("Top view: pipe towards the right, looking down-hole (east where vertical) (stiff string)"),
                format!("Offset to the right ({length_unit})"),
                format!("MD ({l})"),
                view(|u, angle| u * angle.sin()),
            ),
        ),
        (
            "stiff_wall_force",
            Chart::depth(title("Wall force per node and per tool joint, stiff vs soft"), format!("Wall force ({unit})"), format!("MD ({l})"), wall),
        ),
    ];
    for (name, chart) in charts {
        plot::write(&out.join(name), &chart).map_err(anyhow::Error::msg)?;
    }
    Ok(())
}
