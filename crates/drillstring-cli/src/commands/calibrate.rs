//! `drillstring calibrate --case CASE --points FILE`: friction factors fitted
//! to a stand table (measured pickup, slackoff and rotating-off-bottom
//! points), the model beside the measured and any reference values.

use super::interpret::{broomstick_plots, calibration_options, load_rig_case, well_of, Reference};
use super::{out_dir, without_nulls, write_file};
use crate::case::measured_points;
use crate::cli::CalibrateArgs;
use crate::display::{cell, Display};
use anyhow::Result;
use drillstring::interpret::friction::{calibrate, Fit, PointKind, TripPoint};
use serde_json::json;

/// The fit kind an operation label names, if it is one.
fn kind_of(label: &str) -> Option<PointKind> {
    match label.trim().to_ascii_lowercase().replace([' ', '-'], "_").as_str() {
        "pickup" | "pick_up" | "trip_out" | "tripping_out" | "pooh" => Some(PointKind::Pickup),
        "slackoff" | "slack_off" | "trip_in" | "tripping_in" | "rih" => Some(PointKind::Slackoff),
        "rotating" | "rotating_off_bottom" | "rotate_off_bottom" | "rob" => Some(PointKind::RotatingOffBottom),
        _ => None,
    }
}

pub fn run(a: &CalibrateArgs) -> Result<()> {
    let (case, block) = load_rig_case(&a.rig)?;
    let well = well_of(&case, block)?;
    let options = calibration_options(&a.friction)?;
    let name = a.points.display().to_string();
    let text = std::fs::read_to_string(&a.points).map_err(|e| anyhow::anyhow!("{name}: cannot read: {e}"))?;
    let rows = measured_points(&text, &name)?;
    let mut points = Vec::new();
    let mut references: Vec<Reference> = Vec::new();
    for (k, r) in rows.iter().enumerate() {
        let label = r.operation.clone().unwrap_or_default();
        let kind = kind_of(&label);
        let value = match kind {
            Some(PointKind::RotatingOffBottom) => r.torque,
            Some(_) => r.hookload,
            None => r.hookload.or(r.torque),
        };
        let Some(value) = value else {
            anyhow::bail!(
                "{name}: row {}: operation '{label}' needs a {} value",
                k + 2,
                if kind == Some(PointKind::RotatingOffBottom) { "torque" } else { "hookload" }
            );
        };
        match kind {
            Some(kind) => points.push(TripPoint { depth: r.bit_depth, kind, speed: 0.3, rpm: 60.0, value, time: k as f64 }),
            None => {
                let torque = r.hookload.is_none();
                match references.iter_mut().find(|x| x.label == label && x.torque == torque) {
                    Some(x) => x.points.push((r.bit_depth, value)),
                    None => references.push(Reference { label, torque, points: vec![(r.bit_depth, value)] }),
                }
            }
        }
    }
    if points.is_empty() {
        anyhow::bail!("{name}: no pickup, slackoff or rotating points to fit (operation column)");
    }
    let c = calibrate(&well, &points, &options).map_err(|e| anyhow::anyhow!("{}: calibrate: {e}", case.file))?;
    let d = Display::new(a.output.units);
    // The reference value at a point's depth (same label kind, within 0.5 m).
    let reference_at = |p: &TripPoint| -> Vec<Option<f64>> {
        references
            .iter()
            .map(|r| r.points.iter().find(|(z, _)| (z - p.depth).abs() <= 0.5).map(|v| v.1).filter(|_| r.torque == (p.kind == PointKind::RotatingOffBottom)))
            .collect()
    };
    let fit_json = |f: &Fit| {
        json!({"scope": f.scope, "component": f.component.name(), "top_md_m": f.top, "bottom_md_m": f.bottom, "factor": f.factor,
               "points": f.points, "rms": f.rms, "sensitivity": f.sensitivity, "warnings": f.warnings})
    };
    let rms = |pred: &dyn Fn(&drillstring::interpret::friction::PointFit) -> Option<f64>| {
        let v: Vec<f64> = c.points.iter().filter_map(|p| pred(p).map(|x| ((x - p.point.value) / p.point.value).powi(2))).collect();
        (!v.is_empty()).then(|| (v.iter().sum::<f64>() / v.len() as f64).sqrt())
    };
    let model_rms = rms(&|p| Some(p.model).filter(|m| m.is_finite()));
    let reference_rms: Vec<Option<f64>> = (0..references.len()).map(|k| rms(&|p| reference_at(&p.point)[k])).collect();
    let summary = json!({
        "case": case.title, "points_file": name,
        "wellbore": c.wellbore.iter().map(fit_json).collect::<Vec<_>>(),
        "intervals": c.intervals.iter().map(fit_json).collect::<Vec<_>>(),
        "model_rms_relative": model_rms,
        "references": references.iter().zip(&reference_rms).map(|(r, e)| json!({"label": r.label, "rms_relative_to_measured": e})).collect::<Vec<_>>(),
        "points": c.points.iter().map(|p| json!({
            "bit_depth_m": p.point.depth, "kind": p.point.kind.name(), "measured": p.point.value, "model": p.model,
            "apparent_factor": p.apparent, "references": reference_at(&p.point),
            "unit": if p.point.kind == PointKind::RotatingOffBottom { "N.m" } else { "N" }})).collect::<Vec<_>>(),
    });
    out_dir(&a.output.out)?;
    write_file(&a.output.out.join("calibrate.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    if !a.output.no_plots {
        broomstick_plots(&a.output.out, "calibrate", &d, &well, &c, options.depth_step, &references)?;
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&without_nulls(summary))?);
        return Ok(());
    }
    for f in c.wellbore.iter().chain(&c.intervals) {
        outln!(
            "{:<8} {:<10} {:>8}–{:<8} {}  μ {:.3}  ({} points, RMS {:.3e})",
            f.scope,
            f.component.name(),
            cell(d.len(f.top), 0),
            cell(d.len(f.bottom), 0),
            d.length.0,
            f.factor,
            f.points,
            f.rms
        );
        for w in &f.warnings {
            outln!("  warning: {w}");
        }
    }
    let refs_header: String = references.iter().map(|r| format!(" {:>16}", r.label)).collect();
    outln!("{:>10} {:<20} {:>10} {:>10} {:>9}{refs_header}", format!("depth {}", d.length.0), "kind", "measured", "model", "apparent");
    for p in &c.points {
        let torque = p.point.kind == PointKind::RotatingOffBottom;
        let show = |v: f64| if torque { cell(d.torque(v), 2) } else { cell(d.force(v), 1) };
        let refs: String = reference_at(&p.point).iter().map(|v| format!(" {:>16}", v.map_or(String::new(), |x| show(x).to_string()))).collect();
        outln!(
            "{:>10} {:<20} {:>10} {:>10} {:>9}{refs}",
            cell(d.len(p.point.depth), 1),
            p.point.kind.name(),
            show(p.point.value),
            show(p.model),
            p.apparent.map_or(String::new(), |m| format!("{m:.3}"))
        );
    }
    let pct = |v: Option<f64>| v.map_or("-".into(), |x| format!("{:.2} %", 100.0 * x));
    outln!(
        "RMS vs measured: model {}{}",
        pct(model_rms),
        references.iter().zip(&reference_rms).map(|(r, e)| format!(", {} {}", r.label, pct(*e))).collect::<String>()
    );
    Ok(())
}
