//! `drillstring broomstick CASE`: trip schedules over bit depth for every
//! friction pair, with measured points overlaid.

use super::{load_case, out_dir, without_nulls, write_file};
use crate::case::measured_points;
use crate::cli::{BroomstickArgs, BroomstickModel};
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series, Style};
use anyhow::Result;
use drillstring::schedule::{self, Schedule};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use std::fmt::Write;
use std::io::IsTerminal;

/// "0.10/0.15 to 0.30/0.35 (cased/open)": the friction pairs drawn, first to last.
fn friction_span(f: &[drillstring::soft_string::FrictionOverride]) -> String {
    match (f.first(), f.last()) {
        (Some(a), Some(b)) if f.len() > 1 => format!("{:.2}/{:.2} to {:.2}/{:.2} (cased/open)", a.cased, a.open, b.cased, b.open),
        (Some(a), _) => format!("{:.2}/{:.2} (cased/open)", a.cased, a.open),
        _ => String::new(),
    }
}

pub fn run(a: &BroomstickArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    let Some(b) = case.broomstick.as_ref() else {
        anyhow::bail!("{}: broomstick: the case has no [broomstick] table (depth_step, friction pairs, operations)", case.file);
    };
    let mut measured = b.measured.clone();
    if let Some(p) = &a.measured {
        let name = p.display().to_string();
        let text = std::fs::read_to_string(p).map_err(|e| anyhow::anyhow!("{name}: cannot read: {e}"))?;
        measured.extend(measured_points(&text, &name)?);
    }
    let ops: Vec<_> = b.operations.iter().map(|&i| case.operations[i].clone()).collect();
    let sched = Schedule { bit_depths: b.depths.clone(), friction: b.friction.clone(), operations: ops.clone() };
    let stiff = a.model == BroomstickModel::Stiff;
    // Ticks: one per depth (soft), one per solve (stiff).
    let ticks = sched.bit_depths.len() * if stiff { ops.len() * sched.friction.len().max(1) } else { 1 };
    let bar = if !a.output.json && std::io::stderr().is_terminal() && ticks > 20 {
        let pb = ProgressBar::new(ticks as u64);
        pb.set_style(
            ProgressStyle::with_template(if stiff { "{bar:40} {pos}/{len} solves {eta}" } else { "{bar:40} {pos}/{len} depths {eta}" })
                .expect("valid template"),
        );
        Some(pb)
    } else {
        None
    };
    let tick = || {
        if let Some(pb) = &bar {
            pb.inc(1);
        }
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads.map_or(0, usize::from)).build()?;
    let (points, failures, reduced_climb) = pool
        .install(|| {
            if stiff {
                schedule::run_stiff(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, &case.mesh, case.soft.block_weight, &sched, &tick)
                    .map(|s| (s.points, s.failures, s.reduced_climb))
            } else {
                schedule::run(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, &case.mesh, &case.soft, &sched, &tick)
                    .map(|p| (p, Vec::new(), Vec::new()))
            }
        })
        .map_err(|e| anyhow::anyhow!("{}: broomstick: {e}", case.file))?;
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let mut warnings = case.warnings.clone();
    let pair = |fi: usize| sched.friction.get(fi).map_or(String::new(), |p| format!(", friction {:.2}/{:.2}", p.cased, p.open));
    for (depth, fi, o, message) in &failures {
        warnings.push(format!("stiff string at bit depth {depth:.1} m, {}{}: not solved ({message}); point left out", ops[*o].name, pair(*fi)));
    }
    let asked = drillstring::beam::StiffOptions::default().wall_climbing.name();
    for (depth, fi, o, climb) in &reduced_climb {
        let pair = pair(*fi);
        warnings.push(format!(
            "stiff string at bit depth {depth:.1} m, {}{pair}: no static balance with the climb up the wall {asked}; solved with it {}",
            ops[*o].name,
            climb.name()
        ));
    }
    for w in &warnings[case.warnings.len()..] {
        eprintln!("warning: {}: {w}", case.file);
    }
    let d = Display::new(a.output.units);
    let (l, f, t) = (d.length.0, d.force.0, d.torque.0);
    let doc = without_nulls(json!({
        "title": case.title,
        "buckling_clearance": case.soft.clearance.name(),
        "model": if stiff { "stiff" } else { "soft" },
        "warnings": warnings,
        "points": points.iter().map(|p| json!({
            "bit_depth_m": p.bit_depth, "operation": ops[p.operation].name, "kind": ops[p.operation].kind.name(),
            "friction_cased": b.friction[p.friction].cased, "friction_open": b.friction[p.friction].open,
            "hookload_n": p.summary.hookload, "surface_torque_n_m": p.summary.surface_torque, "wob_n": p.summary.wob, "locked": p.summary.locked,
        })).collect::<Vec<_>>(),
    }));
    out_dir(&a.output.out)?;
    write_file(&a.output.out.join("broomstick.json"), &serde_json::to_string(&doc)?)?;
    let mut csv = format!("bit_depth_{l},operation,friction_cased,friction_open,hookload_{f},surface_torque_{t},wob_{f},locked\n");
    for p in &points {
        let fr = b.friction[p.friction];
        writeln!(
            csv,
            "{},{},{},{},{},{},{},{}",
            cell(d.len(p.bit_depth), 2),
            ops[p.operation].name,
            fr.cased,
            fr.open,
            cell(d.force(p.summary.hookload), 4),
            cell(d.torque(p.summary.surface_torque), 4),
            cell(d.force(p.summary.wob), 4),
            p.summary.locked
        )?;
    }
    write_file(&a.output.out.join("broomstick.csv"), &csv)?;
    if !a.output.no_plots {
        let mut hook = Vec::new();
        let mut torque = Vec::new();
        for (oi, op) in ops.iter().enumerate() {
            for fi in 0..b.friction.len() {
                // Runs that cannot carry their load (negative or no hookload) are not drawn.
                let pts: Vec<_> = points.iter().filter(|p| p.operation == oi && p.friction == fi && p.summary.hookload >= 0.0).collect();
                let label = if fi == 0 { op.name.clone() } else { String::new() };
                let style = if fi % 2 == 0 { Style::Line } else { Style::Dashed };
                hook.push(Series {
                    label: label.clone(),
                    points: pts.iter().map(|p| (d.force(p.summary.hookload), d.len(p.bit_depth))).collect(),
                    style,
                    color: oi,
                });
                if op.rpm > 0.0 {
                    torque.push(Series {
                        label,
                        points: pts.iter().map(|p| (d.torque(p.summary.surface_torque), d.len(p.bit_depth))).collect(),
                        style,
                        color: oi,
                    });
                }
            }
        }
        let mut groups: Vec<Option<String>> = measured.iter().map(|m| m.operation.clone()).collect();
        groups.sort();
        groups.dedup();
        for g in groups {
            let hk: Vec<_> = measured.iter().filter(|m| m.operation == g).filter_map(|m| m.hookload.map(|h| (d.force(h), d.len(m.bit_depth)))).collect();
            if !hk.is_empty() {
                let color = g.as_ref().and_then(|name| ops.iter().position(|o| &o.name == name)).unwrap_or(plot::BLACK_INDEX);
                hook.push(Series { label: format!("measured {}", g.as_deref().unwrap_or("")).trim_end().to_string(), points: hk, style: Style::Points, color });
            }
        }
        let tq: Vec<_> = measured.iter().filter_map(|m| m.torque.map(|h| (d.torque(h), d.len(m.bit_depth)))).collect();
        if !tq.is_empty() {
            torque.push(Series { label: "measured".into(), points: tq, style: Style::Points, color: plot::BLACK_INDEX });
        }
        plot::write(
            &a.output.out.join("broomstick_hookload"),
            &Chart::depth(format!("Hookload vs bit depth, μ {}", friction_span(&b.friction)), format!("Hookload ({f})"), format!("Bit depth ({l})"), hook),
        )
        .map_err(anyhow::Error::msg)?;
        if !torque.is_empty() {
            plot::write(
                &a.output.out.join("broomstick_torque"),
                &Chart::depth(
                    format!("Surface torque vs bit depth, μ {}", friction_span(&b.friction)),
                    format!("Surface torque ({t})"),
                    format!("Bit depth ({l})"),
                    torque,
                ),
            )
            .map_err(anyhow::Error::msg)?;
        }
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&doc)?);
        return Ok(());
    }
    outln!(
        "broomstick: {} depths × {} friction pairs × {} operations = {} runs; buckling on the {} clearance",
        sched.bit_depths.len(),
        b.friction.len(),
        ops.len(),
        points.len(),
        case.soft.clearance.name().replace('_', " ")
    );
    // Hookload vs bit depth per operation, one column per friction pair, at
    // about 12 depths (every depth is in broomstick.csv).
    let stride = (sched.bit_depths.len() / 12).max(1);
    for (oi, op) in ops.iter().enumerate() {
        outln!("{} — hookload ({f}) by friction pair (cased/open):", op.name);
        let header: Vec<String> = b.friction.iter().map(|fr| format!("{:.2}/{:.2}", fr.cased, fr.open)).collect();
        outln!("{:>12} {}", format!("depth {l}"), header.iter().map(|h| format!("{h:>11}")).collect::<String>());
        for (k, &depth) in sched.bit_depths.iter().enumerate() {
            if k % stride != 0 && k + 1 != sched.bit_depths.len() {
                continue;
            }
            let cells: String = (0..b.friction.len())
                .map(|fi| {
                    // A stiff solve that did not converge has no point.
                    let Some(p) = points.iter().find(|p| p.operation == oi && p.friction == fi && p.bit_depth == depth) else {
                        return format!("{:>11}", "-");
                    };
                    let v = d.force(p.summary.hookload);
                    // A locked run with no (or a negative) hookload cannot be read on the rig.
                    let cell = if !(v.is_finite() && v >= 0.0) {
                        "locked".to_string()
                    } else if p.summary.locked {
                        format!("{v:.1}*")
                    } else {
                        format!("{v:.1}")
                    };
                    format!("{cell:>11}")
                })
                .collect();
            outln!("{:>12.0} {cells}", d.len(depth));
        }
    }
    outln!("(* = the requested load is not carried: lock-up or a string too light for the WOB; - = not solved)");
    outln!("at bit depth {:.1} {l}:", d.len(case.bit_depth));
    outln!("{:<22} {:>12} {:>12} {:>12} {:>8}", "operation", "μ cased/open", format!("HL {f}"), format!("ST {t}"), "limited");
    for p in points.iter().filter(|p| (p.bit_depth - case.bit_depth).abs() < 1e-6) {
        let fr = b.friction[p.friction];
        let num = |v: f64, decimals: usize| if v.is_finite() && !(p.summary.locked && v < 0.0) { format!("{v:.decimals$}") } else { "locked".into() };
        outln!(
            "{:<22} {:>12} {:>12} {:>12} {:>8}",
            ops[p.operation].name,
            format!("{:.2}/{:.2}", fr.cased, fr.open),
            num(d.force(p.summary.hookload), 1),
            num(d.torque(p.summary.surface_torque), 2),
            if p.summary.locked { "yes" } else { "" }
        );
    }
    let locked: Vec<_> = points.iter().filter(|p| p.summary.locked).collect();
    if let Some(first) = locked.iter().min_by(|a, b| a.bit_depth.total_cmp(&b.bit_depth)) {
        outln!(
            "{} of {} runs cannot carry the requested load (lock-up, or a string too light for the WOB); the shallowest: {} at μ {:.2}/{:.2}, bit depth {:.0} {l}",
            locked.len(),
            points.len(),
            ops[first.operation].name,
            b.friction[first.friction].cased,
            b.friction[first.friction].open,
            d.len(first.bit_depth)
        );
    }
    if !measured.is_empty() {
        outln!("{} measured points overlaid", measured.len());
    }
    outln!("CSV, JSON and charts in {}", a.output.out.display());
    Ok(())
}
