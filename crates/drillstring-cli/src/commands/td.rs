//! `drillstring td CASE`: every operation of the case at its bit depth.

use super::{case_model_mesh, load_case, out_dir, without_nulls, write_streamed};
use crate::case::Case;
use crate::cli::{ModelChoice, TdArgs};
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series, Style};
use anyhow::Result;
use drillstring::prelude::*;
use drillstring::soft_string::{BuckledInterval, BucklingState};
use rayon::prelude::*;
use serde::Serialize;
use serde_json::{json, Value};
use std::io::Write;

fn state_name(s: BucklingState) -> &'static str {
    match s {
        BucklingState::None => "none",
        BucklingState::Sinusoidal => "sinusoidal",
        BucklingState::Helical => "helical",
    }
}

/// JSON of one result (SI, unit in every key).
pub fn result_json(case: &Case, r: &SoftStringResult) -> Value {
    let comp = |i: usize| case.string.components()[i].spec.name.clone();
    let equilibrium = r.valid;
    // A locked run whose top would have to be pushed has no hookload the rig
    // could read: the push is reported instead.
    let readable = equilibrium && !(r.lockup.is_some() && r.hookload_n < 0.0);
    without_nulls(json!({
        "name": r.load.name,
        "model": "soft",
        "valid": r.valid,
        // The soft string is no iterative solve: a march from the bit (a
        // fixed-point iteration within an element only where the pipe may be
        // helically buckled); it has no bending, so no point force at the
        // bit (its wall contact is per length).
        "solver": {"method": "axial force and torque marched element by element from the bit", "converged": r.valid},
        "locked": r.lockup.is_some(),
        "kind": r.load.kind.name(),
        "hookload_n": readable.then_some(r.hookload_n),
        "top_tension_n": equilibrium.then_some(r.top_tension_n),
        "surface_torque_n_m": equilibrium.then_some(r.surface_torque_n_m),
        "wob_n": r.load.wob,
        "bit_torque_n_m": r.load.bit_torque,
        "rpm": r.load.rpm,
        "axial_speed_m_per_s": r.load.axial_speed,
        "neutral_points_md_m": r.neutral_points_md,
        "max_wall_force_n_per_m": equilibrium.then_some(r.max_wall_force.0),
        "max_wall_force_md_m": equilibrium.then_some(r.max_wall_force.1),
        "buckled": buckled_json(&r.buckled),
        "lifted_off": r.lifted_off.iter().map(|&(top, bottom)| json!({"top_md_m": top, "bottom_md_m": bottom})).collect::<Vec<_>>(),
        "lowest_safety_factor": r.worst.as_ref().map(|w| w.safety_factor),
        "lowest_safety_factor_md_m": r.worst.as_ref().map(|w| w.md),
        "lowest_safety_factor_component": r.worst.as_ref().map(|w| w.component.clone()),
        "max_percent_yield": r.worst.as_ref().map(|w| w.percent_yield),
        "tool_joint_torque": r.connection.as_ref().map(|c| json!({
            "md_m": c.md, "component": c.component, "torque_n_m": c.torque, "make_up_torque_n_m": c.make_up_torque,
            "torsional_yield_n_m": c.torsional_yield, "make_up_margin": c.make_up_margin(), "yield_margin": c.yield_margin(),
            "limits_defaulted": c.defaulted,
        })),
        "lockup": r.lockup.as_ref().map(|l| json!({"md_m": l.md, "cause": format!("{:?}", l.cause).to_lowercase(), "requested_wob_n": l.requested_wob, "max_wob_n": l.max_wob, "push_needed_n": l.push, "message": l.message})),
        "joints": r.joints.iter().filter(|j| j.wall_force.is_finite()).map(|j| json!({"component": comp(j.component), "joint": j.joint + 1, "top_md_m": j.top_md, "bottom_md_m": j.bottom_md, "wall_force_n": j.wall_force})).collect::<Vec<_>>(),
    }))
}

/// A number that applies, or None (the key is then left out).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// One node of a profile in `td.json` (SI, unit in every key; a limit that
/// does not apply, such as the onset where the pipe cannot buckle, is absent).
#[derive(Serialize)]
struct ProfileRow<'a> {
    md_m: f64,
    tvd_m: f64,
    component: &'a str,
    effective_tension_n: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    true_tension_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    torque_n_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wall_force_n_per_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wall_force_node_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sinusoidal_onset_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    helical_onset_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stable_from_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stable_to_n: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    lift_off_n: Option<f64>,
    buckling: &'static str,
    lifted_off: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    axial_stress_pa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    bending_stress_pa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    bending_magnification: Option<f64>,
    body_contact: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    hoop_stress_pa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    radial_stress_pa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shear_stress_pa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    von_mises_pa: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    percent_yield: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    safety_factor: Option<f64>,
}

/// A result's profile, serialised node by node (a profile of 10⁶ nodes
/// never exists as a JSON tree in memory); nodes above a lock-up's run-away
/// (no tension) are left out.
struct Profile<'a> {
    case: &'a Case,
    nodes: &'a [NodeResult],
}

impl Serialize for Profile<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let comps = self.case.string.components();
        let mut seq = serializer.serialize_seq(None)?;
        for n in self.nodes.iter().filter(|n| n.effective_tension.is_finite()) {
            seq.serialize_element(&ProfileRow {
                md_m: n.md,
                tvd_m: n.tvd,
                component: &comps[n.component].spec.name,
                effective_tension_n: n.effective_tension,
                true_tension_n: finite(n.true_tension),
                torque_n_m: finite(n.torque),
                wall_force_n_per_m: finite(n.wall_force_per_length),
                wall_force_node_n: finite(n.wall_force_node),
                sinusoidal_onset_n: finite(n.limits.sinusoidal),
                helical_onset_n: finite(n.limits.helical),
                stable_from_n: finite(n.limits.stable_window.0),
                stable_to_n: finite(n.limits.stable_window.1),
                lift_off_n: finite(n.limits.lift_off),
                buckling: state_name(n.buckling),
                lifted_off: n.lifted_off,
                axial_stress_pa: finite(n.stress.axial),
                bending_stress_pa: finite(n.stress.bending),
                bending_magnification: finite(n.stress.magnification),
                body_contact: n.stress.body_contact,
                hoop_stress_pa: finite(n.stress.hoop),
                radial_stress_pa: finite(n.stress.radial),
                shear_stress_pa: finite(n.stress.shear),
                von_mises_pa: finite(n.stress.von_mises),
                percent_yield: finite(n.stress.percent_yield),
                safety_factor: finite(n.stress.safety_factor),
            })?;
        }
        seq.end()
    }
}

/// One operation in `td.json`: its summary, then its profile.
#[derive(Serialize)]
struct OperationDoc<'a> {
    #[serde(flatten)]
    summary: Value,
    profile: Profile<'a>,
}

/// One entry of `td.json`'s `operations`: the soft string's (its profile
/// streamed from the results) or a model's beside it (built whole).
#[derive(Serialize)]
#[serde(untagged)]
enum OperationEntry<'a> {
    Soft(OperationDoc<'a>),
    Beside(Value),
}

/// The whole `td.json` document.
#[derive(Serialize)]
struct TdDoc<'a> {
    #[serde(flatten)]
    head: Value,
    /// Every model's operations, each with its `model` ("soft", "stiff",
    /// "spline-stiff"): the soft string's first, in the case's order, then
    /// the stiff string's, then the spline stiff string's.
    operations: Vec<OperationEntry<'a>>,
}

/// JSON of buckled intervals (MDs in m, the mode by name).
pub(crate) fn buckled_json(buckled: &[BuckledInterval]) -> Value {
    buckled.iter().map(|b| json!({"top_md_m": b.top_md, "bottom_md_m": b.bottom_md, "mode": state_name(b.state)})).collect()
}

/// The first three buckled intervals for a table cell ("sin 2306–7000; …").
pub(crate) fn intervals(buckled: &[BuckledInterval], d: &Display) -> String {
    if buckled.is_empty() {
        return "none".into();
    }
    let mut parts: Vec<String> =
        buckled.iter().take(3).map(|b| format!("{} {:.0}–{:.0}", &state_name(b.state)[..3], d.len(b.top_md), d.len(b.bottom_md))).collect();
    if buckled.len() > 3 {
        parts.push(format!("+{} more", buckled.len() - 3));
    }
    parts.join("; ")
}

fn slug(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' }).collect()
}

pub fn run(a: &TdArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    if case.operations.is_empty() {
        anyhow::bail!("{}: operations: the case lists no operations; add [[operations]] tables", case.file);
    }
    let mesh = case_model_mesh(&case)?;
    let model = SoftStringModel::new(&mesh, &case.soft)?;
    let with_soft = matches!(a.model, ModelChoice::Soft | ModelChoice::All);
    let results: Vec<SoftStringResult> = if with_soft { case.operations.par_iter().map(|op| model.solve(op)).collect::<Result<_, _>>()? } else { Vec::new() };
    let stiff_results = if matches!(a.model, ModelChoice::Stiff | ModelChoice::All) { super::stiff::solve(&case, &mesh, a.stiff_route)? } else { Vec::new() };
    let spline_results = if matches!(a.model, ModelChoice::SplineStiff | ModelChoice::All) { super::spline_stiff::solve(&case, &mesh) } else { Vec::new() };
    let d = Display::new(a.output.units);
    let (l, f, t, lf) = (d.length.0, d.force.0, d.torque.0, d.line_force.0);
    let doc = TdDoc {
        head: json!({
            "title": case.title, "bit_depth_m": case.bit_depth, "trajectory_model": case.trajectory.name(),
            "block_weight_n": case.soft.block_weight, "elements": mesh.len(),
            "buckling_clearance": case.soft.clearance.name(),
            "warnings": case.warnings,
        }),
        operations: results
            .iter()
            .map(|r| OperationEntry::Soft(OperationDoc { summary: result_json(&case, r), profile: Profile { case: &case, nodes: &r.nodes } }))
            .chain(case.operations.iter().zip(&stiff_results).map(|(op, r)| OperationEntry::Beside(super::stiff::operation_json(op, r))))
            .chain(case.operations.iter().zip(&spline_results).map(|(op, r)| OperationEntry::Beside(super::spline_stiff::operation_json(op, r))))
            .collect(),
    };
    out_dir(&a.output.out)?;
    write_streamed(&a.output.out.join("td.json"), |w| serde_json::to_writer(w, &doc).map_err(std::io::Error::other))?;
    for r in &results {
        write_streamed(&a.output.out.join(format!("profile_{}.csv", slug(&r.load.name))), |w| {
            writeln!(
                w,
                "md_{l},tvd_{l},effective_tension_{f},true_tension_{f},torque_{t},wall_force_{lf},sinusoidal_onset_{f},helical_onset_{f},lift_off_{f},buckling,lifted_off,body_contact,bending_magnification,von_mises_{s},percent_yield,safety_factor",
                lf = lf.replace('/', "_per_"),
                s = d.stress.0
            )?;
            for n in r.nodes.iter().filter(|n| n.effective_tension.is_finite()) {
                // A limit that does not apply (no buckling possible) is an empty cell.
                writeln!(
                    w,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    cell(d.len(n.md), 3),
                    cell(d.len(n.tvd), 3),
                    cell(d.force(n.effective_tension), 4),
                    cell(d.force(n.true_tension), 4),
                    cell(d.torque(n.torque), 4),
                    cell(d.line(n.wall_force_per_length), 4),
                    cell(d.force(n.limits.sinusoidal), 4),
                    cell(d.force(n.limits.helical), 4),
                    cell(d.force(n.limits.lift_off), 4),
                    state_name(n.buckling),
                    n.lifted_off,
                    n.stress.body_contact,
                    cell(n.stress.magnification, 4),
                    cell(d.stress(n.stress.von_mises), 4),
                    cell(n.stress.percent_yield, 3),
                    cell(n.stress.safety_factor, 4),
                )?;
            }
            Ok(())
        })?;
    }
    if !a.output.no_plots && with_soft {
        plots(&case, &results, &d, &a.output.out)?;
    }
    if !a.output.no_plots && !stiff_results.is_empty() {
        super::stiff::plots(&case, &results, &stiff_results, &d, &a.output.out)?;
    }
    if a.output.json {
        let mut w = std::io::BufWriter::new(std::io::stdout().lock());
        serde_json::to_writer_pretty(&mut w, &doc)
            .map_err(std::io::Error::other)
            .and_then(|_| std::io::Write::write_all(&mut w, b"\n"))
            .and_then(|_| std::io::Write::flush(&mut w))
            .map_err(|e| anyhow::anyhow!("cannot write to standard output: {e}"))?;
        return Ok(());
    }
    outln!(
        "{} — bit at {:.1} {l} MD, {} elements, {} trajectory, buckling on the {} clearance",
        if case.title.is_empty() { &case.file } else { &case.title },
        d.len(case.bit_depth),
        mesh.len(),
        case.trajectory.name(),
        case.soft.clearance.name().replace('_', " ")
    );
    if with_soft {
        outln!(
            "{:<22} {:>10} {:>10} {:>9} {:>14} {:>18} {:>24} {:>16} {:>10}",
            "operation",
            format!("HL {f}"),
            format!("ST {t}"),
            format!("WOB {f}"),
            format!("neutral {l}"),
            format!("max wall {lf} @{l}"),
            "buckled",
            "min SF @",
            "TJ/MUT"
        );
        for r in &results {
            let np =
                r.neutral_points_md.first().map_or("-".to_string(), |m| format!("{:.0}{}", d.len(*m), if r.neutral_points_md.len() > 1 { "+" } else { "" }));
            let worst = r.worst.as_ref().map_or("-".into(), |w| format!("{:.2} @{:.0}", w.safety_factor, d.len(w.md)));
            // A locked operation has no hookload the rig could read: the string
            // does not move, or only if its top were pushed (stated below).
            let no_hookload = r.lockup.is_some() && !(r.valid && r.hookload_n >= 0.0);
            let num = |v: f64, decimals: usize, shown: bool| if shown { format!("{v:.decimals$}") } else { "locked".into() };
            let max_wall = if r.valid { format!("{:.0} @{:.0}", d.line(r.max_wall_force.0), d.len(r.max_wall_force.1)) } else { "-".into() };
            let tj = r.connection.as_ref().filter(|c| c.torque > 0.0).map_or("-".into(), |c| format!("{:.0}%", 100.0 / c.make_up_margin()));
            outln!(
                "{:<22} {:>10} {:>10} {:>9.1} {:>14} {:>18} {:>24} {:>16} {:>10}",
                r.load.name,
                num(d.force(r.hookload_n), 1, !no_hookload),
                num(d.torque(r.surface_torque_n_m), 2, r.valid),
                d.force(r.load.wob),
                np,
                max_wall,
                intervals(&r.buckled, &d),
                worst,
                tj
            );
            if let Some(lock) = &r.lockup {
                outln!("  {}", lock.message);
            }
            if let Some(w) = &r.worst {
                if w.safety_factor < 1.0 {
                    outln!("  warning: {} exceeds yield at {:.0} {l} ({} , {:.0}% of yield)", r.load.name, d.len(w.md), w.component, w.percent_yield);
                }
            }
            if let Some(c) = &r.connection {
                let at = format!("{} at {:.0} {l} ({})", r.load.name, d.len(c.md), c.component);
                if c.yield_margin() < 1.0 {
                    outln!(
                        "  warning: {at}: torque {:.1} {t} exceeds the connection's torsional yield {:.1} {t}",
                        d.torque(c.torque),
                        d.torque(c.torsional_yield)
                    );
                } else if c.make_up_margin() < 1.0 {
                    outln!(
                        "  warning: {at}: torque {:.1} {t} exceeds the make-up torque {:.1} {t}; the joint makes up downhole",
                        d.torque(c.torque),
                        d.torque(c.make_up_torque)
                    );
                }
            }
            let contact = r.nodes.iter().filter(|n| n.stress.body_contact && n.effective_tension.is_finite()).count();
            if contact > 0 {
                outln!("  {}: the pipe body touches the wall between tool joints at {contact} nodes (no bending magnification there)", r.load.name);
            }
            if !r.lifted_off.is_empty() {
                let (top, bottom) = (r.lifted_off[0].0, r.lifted_off[r.lifted_off.len() - 1].1);
                let total: f64 = r.lifted_off.iter().map(|(a, b)| b - a).sum();
                let span = if r.lifted_off.len() == 1 {
                    format!("from {:.0} to {:.0} {l}", d.len(top), d.len(bottom))
                } else {
                    format!("over {:.0} {l} in {} intervals between {:.0} and {:.0} {l}", d.len(total), r.lifted_off.len(), d.len(top), d.len(bottom))
                };
                outln!("  {}: compression lifts the pipe off the low side of drop sections {span}", r.load.name);
            }
        }
        if results.iter().any(|r| r.connection.as_ref().is_some_and(|c| c.defaulted)) {
            outln!(
                "note: TJ/MUT is the largest torque over the tool joints' make-up torque; limits not given in the case are 60 % / 80 % defaults (API RP 7G)"
            );
        }
    }
    if !spline_results.is_empty() {
        super::spline_stiff::print_table(&case, &spline_results, &d)?;
    }
    if !stiff_results.is_empty() {
        super::stiff::print_table(&case, &stiff_results, &d)?;
    }
    if !results.is_empty() && !spline_results.is_empty() && !stiff_results.is_empty() {
        print_side_by_side(&case, &results, &spline_results, &stiff_results, &d)?;
    }
    for w in &case.warnings {
        outln!("warning: {w}");
    }
    outln!("profiles, JSON and plots in {}", a.output.out.display());
    Ok(())
}

/// `td --model all`: each operation's hookload and surface torque by the
/// three models in one table (seed 000's model comparison); "locked" where
/// a model finds the string held, "-" where it did not solve.
fn print_side_by_side(
    case: &Case,
    soft: &[SoftStringResult],
    spline: &[Result<drillstring::spline_stiff::SplineStiffResult, ModelError>],
    stiff: &[Result<drillstring::beam::StiffResult, ModelError>],
    d: &Display,
) -> Result<()> {
    let (f, t) = (d.force.0, d.torque.0);
    let shown = |v: Option<f64>, decimals: usize, locked: bool| match v {
        Some(v) => format!("{v:.decimals$}"),
        None if locked => "locked".into(),
        None => "-".into(),
    };
    let other = |r: Result<(f64, f64), &ModelError>| -> [String; 2] {
        let locked = matches!(r, Err(ModelError::Locked { .. }));
        let r = r.ok();
        [shown(r.map(|v| d.force(v.0)), 1, locked), shown(r.map(|v| d.torque(v.1)), 2, locked)]
    };
    outln!("models side by side:");
    outln!("{:<22} {:>30} {:>30}", "", format!("HL {f}"), format!("ST {t}"));
    let models = format!("{:>9} {:>9} {:>9}", "soft", "spline", "stiff");
    outln!("{:<22} {:>30} {:>30}", "operation", models, models);
    for (((op, s), p), b) in case.operations.iter().zip(soft).zip(spline).zip(stiff) {
        let no_hookload = s.lockup.is_some() && !(s.valid && s.hookload_n >= 0.0);
        let soft_cells = [
            shown((!no_hookload).then(|| d.force(s.hookload_n)), 1, s.lockup.is_some()),
            shown(s.valid.then(|| d.torque(s.surface_torque_n_m)), 2, s.lockup.is_some()),
        ];
        let spline_cells = other(p.as_ref().map(|r| (r.hookload, r.surface_torque)));
        let stiff_cells = other(b.as_ref().map(|r| (r.hookload, r.surface_torque)));
        let column = |i: usize| format!("{:>9} {:>9} {:>9}", soft_cells[i], spline_cells[i], stiff_cells[i]);
        outln!("{:<22} {:>30} {:>30}", op.name, column(0), column(1));
    }
    Ok(())
}

/// The nodes of a result worth plotting: all of them, or for a march that ran
/// away those below the point where its compression left any physical
/// scale (twice the string's weight in air plus the WOB).
fn plotted<'r>(case: &Case, r: &'r SoftStringResult) -> &'r [NodeResult] {
    if r.valid {
        return &r.nodes;
    }
    let scale = 2.0 * case.string.weight_in_air() + r.load.wob;
    let first = r.nodes.iter().rposition(|n| !(n.effective_tension.is_finite() && n.effective_tension.abs() <= scale)).map_or(0, |k| k + 1);
    &r.nodes[first.min(r.nodes.len())..]
}

fn plots(case: &Case, results: &[SoftStringResult], d: &Display, out: &std::path::Path) -> Result<()> {
    let l = d.length.0;
    // The tension chart draws every run, a locked one up to its lock point;
    // the other charts only runs in equilibrium (a run-away march's wall
    // forces and stresses describe no state of the string).
    let runs = |all: bool, map: &dyn Fn(&NodeResult) -> f64| -> Vec<Series> {
        results
            .iter()
            .enumerate()
            .filter(|(_, r)| all || r.valid)
            .map(|(i, r)| Series {
                label: r.load.name.clone(),
                points: plotted(case, r).iter().map(|n| (map(n), d.len(n.md))).filter(|p| p.0.is_finite()).collect(),
                style: Style::Line,
                color: i,
            })
            .collect()
    };
    let by_op = |map: &dyn Fn(&NodeResult) -> f64| runs(false, map);
    let mut tension = runs(true, &|n| d.force(n.effective_tension));
    // Lock points, marked on the tension chart: where a run-away march left
    // the chart, or the most compressed point.
    for (i, r) in results.iter().enumerate() {
        if let Some(lock) = &r.lockup {
            let nodes = plotted(case, r);
            let at = if r.valid { nodes.iter().find(|n| n.md >= lock.md) } else { nodes.first() };
            if let Some(n) = at {
                tension.push(Series {
                    label: format!("{} locks", r.load.name),
                    points: vec![(d.force(n.effective_tension), d.len(n.md))],
                    style: Style::Points,
                    color: i,
                });
            }
        }
    }
    if let Some(r) = results.first() {
        tension.push(Series {
            label: "sinusoidal onset".into(),
            points: r.nodes.iter().map(|x| (-d.force(x.limits.sinusoidal.min(1e12)), d.len(x.md))).filter(|p| p.0 > -1e6).collect(),
            style: Style::Dashed,
            color: plot::GREY_INDEX,
        });
        tension.push(Series {
            label: "helical onset".into(),
            points: r.nodes.iter().map(|x| (-d.force(x.limits.helical.min(1e12)), d.len(x.md))).filter(|p| p.0 > -1e6).collect(),
            style: Style::Dashed,
            color: plot::BLACK_INDEX,
        });
    }
    let title = |s: &str| format!("{s} — {}", if case.title.is_empty() { &case.file } else { &case.title });
    let charts = [
        ("tension", Chart::depth(title("Effective tension"), format!("Effective tension ({})", d.force.0), format!("MD ({l})"), tension)),
        ("torque", Chart::depth(title("Torque"), format!("Torque ({})", d.torque.0), format!("MD ({l})"), by_op(&|n| d.torque(n.torque)))),
        (
            "wall_force",
            Chart::depth(
                title("Wall force per length"),
                format!("Wall force ({})", d.line_force.0),
                format!("MD ({l})"),
                by_op(&|n| d.line(n.wall_force_per_length)),
            ),
        ),
        ("stress", Chart::depth(title("Von Mises stress"), "% of yield".into(), format!("MD ({l})"), by_op(&|n| n.stress.percent_yield))),
        (
            "wall_force_per_node",
            Chart::depth(
                title("Wall force lumped on nodes"),
                format!("Wall force per node ({})", if d.field { "lbf" } else { "N" }),
                format!("MD ({l})"),
                by_op(&|n| n.wall_force_node / if d.field { 4.448_221_615_260_5 } else { 1.0 }),
            ),
        ),
        (
            "wall_force_per_joint",
            Chart::depth(
                title("Wall force per joint"),
                format!("Wall force per joint ({})", if d.field { "lbf" } else { "N" }),
                format!("MD ({l})"),
                results
                    .iter()
                    .enumerate()
                    .map(|(i, r)| Series {
                        label: r.load.name.clone(),
                        points: r
                            .joints
                            .iter()
                            .filter(|j| j.wall_force.is_finite())
                            .map(|j| (j.wall_force / if d.field { 4.448_221_615_260_5 } else { 1.0 }, d.len(0.5 * (j.top_md + j.bottom_md))))
                            .collect(),
                        style: Style::Points,
                        color: i,
                    })
                    .collect(),
            ),
        ),
    ];
    for (name, chart) in charts {
        plot::write(&out.join(name), &chart).map_err(anyhow::Error::msg)?;
    }
    Ok(())
}
