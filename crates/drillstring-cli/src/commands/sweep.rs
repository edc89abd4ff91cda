//! `drillstring sweep CASE`: on-bottom drilling runs of the reduced
//! axial–torsional model (or, `--model full`, the full model slacked off
//! onto the bit from hanging still) at every pair of `--rpm` × `--wob`, in
//! parallel; writes the stability map (sweep.csv, sweep.json,
//! stability_map.png/svg) and prints it with the recommended RPM windows.

use super::drilling::{self as shared, set_points};
use super::{case_model_mesh, load_case, out_dir, without_nulls, write_file, write_streamed};
use crate::cli::{DynamicsModel, SweepArgs};
use crate::display::{cell, Display};
use crate::plot::{self, HeatMap};
use crate::units::Quantity;
use anyhow::Result;
use drillstring::dynamics::fatigue::SnCurve;
use drillstring::dynamics::full::FullControls;
use drillstring::dynamics::sweep::{map_stability, sweep, Class, SweepLimits};
use serde_json::json;
use std::io::Write;

pub fn run(a: &SweepArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    shared::check(&a.dynamics)?;
    if !(a.duration.is_finite() && a.duration > 0.0) {
        anyhow::bail!("--duration must be a positive number, got {}", a.duration);
    }
    if !(a.perturbation.is_finite() && (0.0..1.0).contains(&a.perturbation)) {
        anyhow::bail!("--perturbation must be at least 0 and below 1, got {}", a.perturbation);
    }
    for (v, name) in [(a.max_stick_slip, "max-stick-slip"), (a.max_wob_fluctuation, "max-wob-fluctuation")] {
        if !(v.is_finite() && v > 0.0) {
            anyhow::bail!("--{name} must be a positive number, got {v}");
        }
    }
    let rpms = set_points(&a.rpm, None, "rpm")?;
    let wobs = set_points(&a.wob, Some(Quantity::Force), "wob")?;
    case_model_mesh(&case)?;
    let mesh = shared::mesh(&case, &a.dynamics)?;
    // Each WOB's model: the soft string's wall forces drilling with it (at
    // the middle speed; the wall force hardly depends on the speed).
    let middle = rpms[rpms.len() / 2];
    let mut models = Vec::with_capacity(wobs.len());
    let mut torque: f64 = 0.0;
    for &w in &wobs {
        let (model, soft) = shared::drilling_at(&case, &mesh, w, middle, &a.dynamics, &a.bit)?;
        torque = torque.max(soft.surface_torque_n_m.abs());
        models.push((w, model));
    }
    let base = shared::controls(&case, &mesh, &a.dynamics, middle, wobs[0], a.perturbation, torque);
    let limits = SweepLimits { stick_slip: a.max_stick_slip, wob_fluctuation: a.max_wob_fluctuation };
    let started = std::time::Instant::now();
    let map = if a.model == DynamicsModel::Full {
        if !(a.lateral_step.is_finite() && a.lateral_step > 0.0 && a.lateral_step < 0.5 * a.duration) {
            anyhow::bail!("--lateral-step must be positive and below half the duration, got {} s", a.lateral_step);
        }
        // A sample at every lateral step, or every 10 ms.
        let output_step = a.lateral_step.max(FULL_OUTPUT_STEP);
        // Fatigue is not part of the map: the S–N curve is a placeholder.
        let full = super::simulate_full::model(&case, &mesh, &a.dynamics, a.lateral_step, SnCurve { m: 3.0, c: 1e30, endurance: 0.0 })?;
        let bottoms = wobs
            .iter()
            .map(|&w| Ok(super::simulate_full::on_bottom_at(&case, &mesh, &a.dynamics, &a.bit, w, middle, (a.slack_off_from_s, a.slack_off_s))?.0))
            .collect::<Result<Vec<_>>>()?;
        map_stability(&wobs, &rpms, &limits, |rpm, m| {
            let controls =
                FullControls { rpm, block: drillstring::dynamics::block::BlockProfile::STILL, top_drive: base.top_drive, on_bottom: Some(bottoms[m]) };
            Ok(full.run(&controls, a.duration, output_step, &mut |_| {})?.stats(0.5 * a.duration))
        })
    } else {
        sweep(&models, &rpms, &base, a.duration, &limits)
    }
    .map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let wall = started.elapsed().as_secs_f64();
    let class_name = |c: Class| match c {
        Class::Safe => "safe",
        Class::Warning => "warning",
        Class::Danger => "danger",
    };
    let fluctuation = |p: &drillstring::dynamics::sweep::SweepPoint| if p.stats.wob_mean > 0.0 { p.stats.wob_std / p.stats.wob_mean } else { f64::NAN };
    out_dir(&a.output.out)?;
    write_streamed(&a.output.out.join("sweep.csv"), |w| {
        writeln!(
            w,
            "rpm,wob_n,class,stick_slip_index,bit_rpm_min,bit_rpm_max,wob_mean_n,wob_std_n,wob_fluctuation,off_bottom_share,surface_torque_mean_n_m,friction_torque_mean_n_m,rop_mean_m_s"
        )?;
        for p in &map.points {
            let s = &p.stats;
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                p.rpm,
                cell(p.wob, 1),
                class_name(p.class),
                cell(s.stick_slip_index, 4),
                cell(s.bit_rpm_min, 2),
                cell(s.bit_rpm_max, 2),
                cell(s.wob_mean, 1),
                cell(s.wob_std, 1),
                cell(fluctuation(p), 4),
                cell(s.off_bottom_share, 4),
                cell(s.surface_torque_mean, 1),
                cell(s.friction_torque_mean, 1),
                cell(s.rop_mean, 6)
            )?;
        }
        Ok(())
    })?;
    let summary = json!({
        "case": case.title, "model": if a.model == DynamicsModel::Full { "full: the chains with the stiff string's lateral beam, slacked off onto the bit from hanging still" } else { "axial and torsional chains on bottom" }, "duration_s": a.duration, "pairs": map.points.len(), "wall_s": wall,
        "limits": {"stick_slip_index": limits.stick_slip, "wob_fluctuation": limits.wob_fluctuation},
        "points": map.points.iter().map(|p| json!({
            "rpm": p.rpm, "wob_n": p.wob, "class": class_name(p.class), "stick_slip_index": p.stats.stick_slip_index,
            "wob_fluctuation": fluctuation(p), "off_bottom_share": p.stats.off_bottom_share,
            "friction_torque_mean_n_m": p.stats.friction_torque_mean, "surface_torque_mean_n_m": p.stats.surface_torque_mean, "rop_mean_m_s": p.stats.rop_mean,
        })).collect::<Vec<_>>(),
        "windows": map.windows.iter().map(|w| json!({"wob_n": w.wob, "safe_rpm": w.ranges.iter().map(|r| [r.0, r.1]).collect::<Vec<_>>()})).collect::<Vec<_>>(),
    });
    write_file(&a.output.out.join("sweep.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    let d = Display::new(a.output.units);
    let index = |wob: f64, rpm: f64| map.points.iter().find(|p| p.wob == wob && p.rpm == rpm);
    if !a.output.no_plots {
        let heat = HeatMap {
            title: format!("Stability map: stick-slip index (WOB fluctuation), {} s runs", a.duration),
            x_label: "set speed, rpm".into(),
            y_label: format!("set WOB, {}", d.force.0),
            x: rpms.clone(),
            y: wobs.iter().map(|&w| (d.force(w) * 10.0).round() / 10.0).collect(),
            cells: wobs
                .iter()
                .map(|&w| {
                    rpms.iter()
                        .map(|&r| {
                            index(w, r)
                                .map_or((2, "–".into()), |p| (p.class as usize, format!("{:.2} ({:.0} %)", p.stats.stick_slip_index, 100.0 * fluctuation(p))))
                        })
                        .collect()
                })
                .collect(),
            legend: vec!["safe".into(), "warning: stick-slip or WOB fluctuation".into(), "danger: the bit stops or leaves bottom".into()],
        };
        plot::write_heat_map(&a.output.out.join("stability_map"), &heat).map_err(|e| anyhow::anyhow!(e))?;
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&without_nulls(summary))?);
        return Ok(());
    }
    outln!("{}: {} pairs of {} s in {wall:.1} s; stick-slip index (class) by set WOB and speed", case.title, map.points.len(), a.duration);
    let mut header = format!("{:>12}", format!("WOB {}", d.force.0));
    for r in &rpms {
        header.push_str(&format!("{:>11}", format!("{r} rpm")));
    }
    outln!("{header}");
    for (k, &w) in wobs.iter().enumerate() {
        let mut line = format!("{:>12}", cell(d.force(w), 1));
        for &r in &rpms {
            let text = index(w, r).map_or("–".into(), |p| format!("{:.2} {}", p.stats.stick_slip_index, &class_name(p.class)[..1]));
            line.push_str(&format!("{text:>11}"));
        }
        let window = &map.windows[k];
        let ranges: Vec<String> = window.ranges.iter().map(|r| if r.0 == r.1 { format!("{}", r.0) } else { format!("{}–{}", r.0, r.1) }).collect();
        outln!("{line}   safe: {}", if ranges.is_empty() { "none".into() } else { format!("{} rpm", ranges.join(", ")) });
    }
    Ok(())
}

/// The shortest output step of the full model's runs, s.
const FULL_OUTPUT_STEP: f64 = 0.01;
