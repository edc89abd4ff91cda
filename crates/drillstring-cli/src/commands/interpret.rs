//! `drillstring interpret --case CASE --db WELL.sqlite`: the well's
//! time-indexed surface log read from its database, interpreted (rig
//! state, friction, model hookload, surface and downhole WOB, torque on
//! bit, stick-slip), written per sample (CSV and JSON), summarised, drawn,
//! and stored back as derived channels; `--follow FILE` then interprets a
//! growing log live.

use super::{load_case, out_dir, write_file, write_streamed};
use crate::cli::{CaseSource, FrictionArgs, InterpretArgs, RigCaseArgs};
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series, Style};
use anyhow::{Context, Result};
use drillstring::interpret::friction::{Calibration, CalibrationOptions, PointKind};
use drillstring::interpret::model_grid::{ModelGrid, Need};
use drillstring::interpret::pipeline::{interpret, Interpretation, Samples, Settings};
use drillstring::interpret::rig_state::RigState;
use drillstring::interpret::Well;
use indicatif::{ProgressBar, ProgressStyle};
use rigdata::store::Store;
use rigdata::Channel;
use serde_json::json;
use std::io::{IsTerminal, Write};

mod follow;

/// A log's channels on the hookload's time base, SI.
#[derive(Debug, Clone, Default)]
pub struct Aligned {
    pub time: Vec<f64>,
    pub bit_depth: Vec<f64>,
    pub hole_depth: Vec<f64>,
    pub hookload: Vec<f64>,
    pub torque: Vec<f64>,
    pub rpm: Vec<f64>,
    pub flow: Vec<f64>,
    pub rop: Vec<f64>,
    pub downhole_tension: Vec<f64>,
    pub bit_rpm: Vec<f64>,
}

impl Aligned {
    pub fn samples(&self) -> Samples<'_> {
        Samples {
            time: &self.time,
            bit_depth: &self.bit_depth,
            hole_depth: &self.hole_depth,
            hookload: &self.hookload,
            torque: &self.torque,
            rpm: &self.rpm,
            flow: &self.flow,
            rop: &self.rop,
            downhole_tension: &self.downhole_tension,
            bit_rpm: &self.bit_rpm,
        }
    }
}

/// `series` (time-sorted) at the times `at`: the sample at the same time
/// when there is one (a logged null stays a null), else linear between the
/// finite neighbours when they are at most `max_gap` s apart, else NaN.
pub fn resample(series: &[(f64, f64)], at: &[f64], max_gap: f64) -> Vec<f64> {
    let finite: Vec<(f64, f64)> = series.iter().copied().filter(|p| p.1.is_finite()).collect();
    at.iter()
        .map(|&t| {
            let k = series.partition_point(|p| p.0 < t);
            if series.get(k).is_some_and(|p| p.0 == t) {
                return series[k].1;
            }
            let j = finite.partition_point(|p| p.0 < t);
            match (j.checked_sub(1).map(|i| finite[i]), finite.get(j)) {
                (Some(a), Some(b)) if b.0 - a.0 <= max_gap => a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0),
                _ => f64::NAN,
            }
        })
        .collect()
}

/// Reads the well's time-indexed channels from the database onto the
/// hookload's time base (duplicate times from overlapping sources kept once).
fn read_log(store: &Store, well: &str, db: &str) -> Result<Aligned> {
    let get = |c: Channel| store.time_samples(well, c.name(), f64::NEG_INFINITY, f64::INFINITY);
    let mut master = get(Channel::Hookload)?;
    master.dedup_by(|a, b| a.0 == b.0);
    if master.is_empty() {
        anyhow::bail!("{db}: well '{well}' has no time-indexed hookload channel (ingest a time log first: drillstring ingest FILE --db {db})");
    }
    let time: Vec<f64> = master.iter().map(|p| p.0).collect();
    let mut steps: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let max_gap = 3.0 * steps.get(steps.len() / 2).copied().unwrap_or(1.0).max(1e-3);
    let need = |c: Channel, what: &str| -> Result<Vec<f64>> {
        let s = get(c)?;
        if s.is_empty() {
            anyhow::bail!("{db}: well '{well}' has no time-indexed {} channel ({what})", c.name());
        }
        Ok(resample(&s, &time, max_gap))
    };
    let optional = |c: Channel| -> Result<Vec<f64>> {
        let s = get(c)?;
        Ok(if s.is_empty() { Vec::new() } else { resample(&s, &time, max_gap) })
    };
    Ok(Aligned {
        bit_depth: need(Channel::BitDepth, "needed for the rig state and the model")?,
        hole_depth: need(Channel::HoleDepth, "needed for on-bottom detection")?,
        torque: need(Channel::SurfaceTorque, "needed for torque on bit and rotational friction")?,
        rpm: need(Channel::SurfaceRpm, "needed for the rig state and stick-slip")?,
        flow: optional(Channel::FlowIn)?,
        rop: optional(Channel::Rop)?,
        downhole_tension: optional(Channel::DownholeTension)?,
        bit_rpm: optional(Channel::BitRpm)?,
        hookload: master.iter().map(|p| p.1).collect(),
        time,
    })
}

/// The case's well, with its block weight (or the given one).
pub fn well_of<'c>(case: &'c crate::case::Case, block_weight: Option<f64>) -> Result<Well<'c>> {
    let mut options = case.soft;
    if let Some(b) = block_weight {
        options.block_weight = b;
    }
    if options.block_weight.is_nan() || options.block_weight <= 0.0 {
        anyhow::bail!(
            "{}: interpret needs the weight of the travelling block and top drive (settings.block_weight in the case, or --block-weight): the rig's hookload includes it and the slips are found by it",
            case.file
        );
    }
    Ok(Well { trajectory: case.trajectory.as_dyn(), string: &case.string, hole: &case.hole, fluid: &case.fluid, mesh: case.mesh, options })
}

/// The calibration options from the arguments.
pub fn calibration_options(a: &FrictionArgs) -> Result<CalibrationOptions> {
    let positive = |v: f64, what: &str| if v.is_finite() && v > 0.0 { Ok(v) } else { Err(anyhow::anyhow!("--{what} must be a positive number, got {v}")) };
    Ok(CalibrationOptions {
        interval: if a.interval == 0.0 { None } else { Some(positive(a.interval, "interval")?) },
        hold_cased: a.hold_cased,
        depth_step: positive(a.depth_step, "depth-step")?,
    })
}

/// The interpretation settings from the arguments.
fn settings(a: &InterpretArgs, block_weight: f64) -> Result<Settings> {
    let mut s = Settings::for_block_weight(block_weight);
    s.calibration = calibration_options(&a.friction)?;
    s.calibrate = !a.no_calibrate;
    if !(a.stick_slip_window.is_finite() && a.stick_slip_window > 0.0) {
        anyhow::bail!("--stick-slip-window must be a positive number, got {}", a.stick_slip_window);
    }
    s.stick_slip_window = a.stick_slip_window;
    s.sub_height = match a.sub_height {
        Some(h) if h.is_finite() && h >= 0.0 => Some(h),
        Some(h) => anyhow::bail!("--sub-height must be a non-negative number of metres, got {h}"),
        None => None,
    };
    if let Some(path) = &a.thresholds {
        s.thresholds = thresholds_file(path, s.thresholds)?;
    }
    Ok(s)
}

/// Rig-state thresholds read from a TOML file (SI, the unit in every key;
/// a key left out keeps its default).
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ThresholdsFile {
    slips_enter_n: Option<f64>,
    slips_leave_n: Option<f64>,
    on_bottom_enter_m: Option<f64>,
    on_bottom_leave_m: Option<f64>,
    rotating_enter_rpm: Option<f64>,
    rotating_leave_rpm: Option<f64>,
    pumping_enter_m3_per_s: Option<f64>,
    pumping_leave_m3_per_s: Option<f64>,
    moving_enter_m_per_s: Option<f64>,
    moving_leave_m_per_s: Option<f64>,
    velocity_window_s: Option<f64>,
    min_duration_s: Option<f64>,
}

fn thresholds_file(path: &std::path::Path, mut t: drillstring::interpret::rig_state::Thresholds) -> Result<drillstring::interpret::rig_state::Thresholds> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).with_context(|| format!("{name}: cannot read"))?;
    let f: ThresholdsFile = toml::from_str(&text).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let set = |slot: &mut f64, v: Option<f64>, key: &str, scale: f64| -> Result<()> {
        match v {
            Some(x) if x.is_finite() && x >= 0.0 => {
                *slot = x * scale;
                Ok(())
            }
            Some(x) => anyhow::bail!("{name}: {key} = {x}: expected a non-negative number"),
            None => Ok(()),
        }
    };
    set(&mut t.slips_hookload.0, f.slips_enter_n, "slips_enter_n", 1.0)?;
    set(&mut t.slips_hookload.1, f.slips_leave_n, "slips_leave_n", 1.0)?;
    set(&mut t.on_bottom.0, f.on_bottom_enter_m, "on_bottom_enter_m", 1.0)?;
    set(&mut t.on_bottom.1, f.on_bottom_leave_m, "on_bottom_leave_m", 1.0)?;
    set(&mut t.rotating.0, f.rotating_enter_rpm, "rotating_enter_rpm", 1.0 / 60.0)?;
    set(&mut t.rotating.1, f.rotating_leave_rpm, "rotating_leave_rpm", 1.0 / 60.0)?;
    set(&mut t.pumping.0, f.pumping_enter_m3_per_s, "pumping_enter_m3_per_s", 1.0)?;
    set(&mut t.pumping.1, f.pumping_leave_m3_per_s, "pumping_leave_m3_per_s", 1.0)?;
    set(&mut t.moving.0, f.moving_enter_m_per_s, "moving_enter_m_per_s", 1.0)?;
    set(&mut t.moving.1, f.moving_leave_m_per_s, "moving_leave_m_per_s", 1.0)?;
    set(&mut t.velocity_window, f.velocity_window_s, "velocity_window_s", 1.0)?;
    set(&mut t.min_duration, f.min_duration_s, "min_duration_s", 1.0)?;
    Ok(t)
}

/// The case and its well model from the arguments.
pub fn load_rig_case(a: &RigCaseArgs) -> Result<(crate::case::Case, Option<f64>)> {
    let case = load_case(&CaseSource { case: a.case.clone(), example: a.example })?;
    let block = match &a.block_weight {
        Some(t) => Some(crate::units::parse(t, crate::units::Quantity::Force).map_err(|m| anyhow::anyhow!("--block-weight: {m}"))?),
        None => None,
    };
    Ok((case, block))
}

/// A progress bar on a terminal's stderr for long logs.
fn progress_bar(samples: usize, quiet: bool) -> Option<ProgressBar> {
    if quiet || samples < 10_000 || !std::io::stderr().is_terminal() {
        return None;
    }
    let pb = ProgressBar::new(1);
    pb.set_style(ProgressStyle::with_template("{msg:12} {bar:40} {pos}/{len} {eta}").expect("valid template"));
    Some(pb)
}

pub fn run(a: &InterpretArgs) -> Result<()> {
    let (case, block) = load_rig_case(&a.rig)?;
    let well = well_of(&case, block)?;
    let settings = settings(a, well.options.block_weight)?;
    let db = a.db.display().to_string();
    let well_name = a.well.clone().unwrap_or_else(|| a.db.file_stem().map_or("well".into(), |s| s.to_string_lossy().into_owned()));
    if !a.db.exists() {
        anyhow::bail!("{db}: no such database (create it with drillstring ingest FILE --db {db})");
    }
    let mut store = Store::open(&a.db)?;
    let log = read_log(&store, &well_name, &db)?;
    let bar = progress_bar(log.time.len(), a.output.json);
    let started = std::time::Instant::now();
    let result = interpret(&well, &log.samples(), &settings, None, &|stage, done, total| {
        if let Some(pb) = &bar {
            pb.set_message(stage.to_string());
            pb.set_length(total as u64);
            pb.set_position(done as u64);
        }
    })
    .map_err(|e| anyhow::anyhow!("{}: interpret: {e}", case.file))?;
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let seconds = started.elapsed().as_secs_f64();
    out_dir(&a.output.out)?;
    write_csv(&a.output.out.join("interpret.csv"), &log, &result)?;
    let summary = summary_json(&case.title, &well_name, &log, &result, seconds);
    let mut full = summary.clone();
    full["samples"] = samples_json(&log, &result);
    write_file(&a.output.out.join("interpret.json"), &serde_json::to_string(&super::without_nulls(full))?)?;
    store_results(&mut store, &well_name, &log, &result)?;
    if !a.output.no_plots {
        plots(&a.output.out, &Display::new(a.output.units), &well, &settings, &log, &result)?;
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&super::without_nulls(summary))?);
    } else {
        print_summary(&Display::new(a.output.units), &well_name, &log, &result, seconds)?;
    }
    if let Some(file) = &a.follow {
        follow::run(&well, &settings, &result, file, a.follow_idle, &Display::new(a.output.units))?;
    }
    Ok(())
}

/// Per-sample CSV (SI, unit in every column name).
fn write_csv(path: &std::path::Path, log: &Aligned, r: &Interpretation) -> Result<()> {
    write_streamed(path, |w| {
        writeln!(
            w,
            "time_s,bit_depth_m,state,hookload_n,model_hookload_n,surface_wob_n,downhole_wob_n,sub_wob_n,torque_n_m,bit_torque_n_m,friction_axial,friction_rotational,stick_slip_index,downhole_stick_slip_index,locked"
        )?;
        for i in 0..log.time.len() {
            writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                cell(log.time[i], 3),
                cell(log.bit_depth[i], 3),
                r.state[i].name(),
                cell(log.hookload[i], 1),
                cell(r.model_hookload[i], 1),
                cell(r.surface_wob[i], 1),
                cell(r.downhole_wob[i], 1),
                cell(r.sub_wob[i], 1),
                cell(log.torque[i], 1),
                cell(r.bit_torque[i], 1),
                cell(r.friction_axial[i], 4),
                cell(r.friction_rotational[i], 4),
                cell(r.stick_slip_index[i], 4),
                cell(r.downhole_index.get(i).copied().unwrap_or(f64::NAN), 4),
                r.locked[i]
            )?;
        }
        Ok(())
    })
}

/// Per-sample columns for the JSON (null where a value does not apply).
fn samples_json(log: &Aligned, r: &Interpretation) -> serde_json::Value {
    json!({
        "time_s": log.time, "bit_depth_m": log.bit_depth, "state": r.state.iter().map(|s| s.name()).collect::<Vec<_>>(),
        "hookload_n": log.hookload, "model_hookload_n": r.model_hookload, "surface_wob_n": r.surface_wob,
        "downhole_wob_n": r.downhole_wob, "torque_n_m": log.torque, "bit_torque_n_m": r.bit_torque,
        "friction_axial": r.friction_axial, "friction_rotational": r.friction_rotational,
        "stick_slip_index": r.stick_slip_index, "downhole_stick_slip_index": r.downhole_index, "sub_wob_n": r.sub_wob, "locked": r.locked,
    })
}

/// Share of samples in each state, in a fixed order.
fn state_counts(r: &Interpretation) -> Vec<(RigState, usize)> {
    RigState::ALL.into_iter().map(|s| (s, r.state.iter().filter(|&&x| x == s).count())).filter(|c| c.1 > 0).collect()
}

fn summary_json(title: &str, well: &str, log: &Aligned, r: &Interpretation, seconds: f64) -> serde_json::Value {
    let fit = |f: &drillstring::interpret::friction::Fit| {
        json!({"scope": f.scope, "component": f.component.name(), "top_md_m": f.top, "bottom_md_m": f.bottom, "factor": f.factor,
               "points": f.points, "rms": f.rms, "sensitivity": f.sensitivity, "warnings": f.warnings})
    };
    json!({
        "case": title, "well": well, "samples": log.time.len(), "seconds": seconds,
        "states": state_counts(r).into_iter().map(|(s, n)| (s.name().to_string(), json!(n))).collect::<serde_json::Map<_, _>>(),
        "calibration": {
            "wellbore": r.calibration.wellbore.iter().map(fit).collect::<Vec<_>>(),
            "intervals": r.calibration.intervals.iter().map(fit).collect::<Vec<_>>(),
            "points": r.calibration.points.iter().map(|p| json!({
                "time_s": p.point.time, "bit_depth_m": p.point.depth, "kind": p.point.kind.name(),
                "measured": p.point.value, "model": p.model, "apparent_factor": p.apparent,
                "unit": if p.point.kind == PointKind::RotatingOffBottom { "N.m" } else { "N" }})).collect::<Vec<_>>(),
        },
        "stick_slip": r.stick_slip.iter().map(|s| json!({"start_s": s.start, "end_s": s.end, "bit_depth_m": s.bit_depth,
            "peak_index": s.peak_index, "frequency_hz": s.frequency, "first_torsional_hz": s.first_torsional})).collect::<Vec<_>>(),
    })
}

fn print_summary(d: &Display, well: &str, log: &Aligned, r: &Interpretation, seconds: f64) -> Result<()> {
    let n = log.time.len();
    outln!("well '{well}': {n} samples over {:.1} h interpreted in {seconds:.2} s", (log.time[n - 1] - log.time[0]) / 3600.0);
    for (s, c) in state_counts(r) {
        outln!("  {:<20} {:>9} samples  {:>5.1} %", s.name(), c, 100.0 * c as f64 / n as f64);
    }
    outln!("friction (wellbore):");
    for f in &r.calibration.wellbore {
        outln!("  {:<6} {:<10} μ {:.3}  from {} points, RMS {:.3e}", f.scope, f.component.name(), f.factor, f.points, f.rms);
    }
    if !r.calibration.intervals.is_empty() {
        outln!("friction by interval ({}):", d.length.0);
        for f in &r.calibration.intervals {
            outln!("  {:>8}–{:<8} {:<10} μ {:.3}  ({} points)", cell(d.len(f.top), 0), cell(d.len(f.bottom), 0), f.component.name(), f.factor, f.points);
        }
    }
    for w in r.calibration.wellbore.iter().chain(&r.calibration.intervals).flat_map(|f| &f.warnings) {
        outln!("  warning: {w}");
    }
    let drilling: Vec<usize> = (0..n).filter(|&i| r.downhole_wob[i].is_finite()).collect();
    if !drilling.is_empty() {
        let mean = |v: &[f64]| drilling.iter().map(|&i| v[i]).filter(|x| x.is_finite()).sum::<f64>() / drilling.len() as f64;
        outln!(
            "drilling: {} samples, mean downhole WOB {} {f}, surface WOB {} {f}, torque on bit {} {t}",
            drilling.len(),
            cell(d.force(mean(&r.downhole_wob)), 1),
            cell(d.force(mean(&r.surface_wob)), 1),
            cell(d.torque(mean(&r.bit_torque)), 2),
            f = d.force.0,
            t = d.torque.0
        );
    }
    for s in &r.stick_slip {
        outln!(
            "stick-slip {:.0}–{:.0} s: peak index {:.2}, {} Hz (first torsional mode {} Hz)",
            s.start,
            s.end,
            s.peak_index,
            s.frequency.map_or("-".into(), |f| format!("{f:.3}")),
            s.first_torsional.map_or("-".into(), |f| format!("{f:.3}"))
        );
    }
    Ok(())
}

/// Derived channels back into the database (replacing an earlier interpretation's).
fn store_results(store: &mut Store, well: &str, log: &Aligned, r: &Interpretation) -> Result<()> {
    let code: Vec<f64> = r.state.iter().map(|s| s.code() as f64).collect();
    let columns: [(&str, &str, &[f64]); 10] = [
        ("time", "s", &log.time),
        ("rig_state_code", "", &code),
        ("model_hookload", "N", &r.model_hookload),
        ("surface_wob", "N", &r.surface_wob),
        ("downhole_wob", "N", &r.downhole_wob),
        ("sub_wob", "N", &r.sub_wob),
        ("bit_torque", "N.m", &r.bit_torque),
        ("friction_axial", "", &r.friction_axial),
        ("friction_rotational", "", &r.friction_rotational),
        ("stick_slip_index", "", &r.stick_slip_index),
    ];
    store.replace_derived(well, "interpret", &columns).context("storing the interpretation")?;
    Ok(())
}

/// Time-based and depth-based plots.
fn plots(dir: &std::path::Path, d: &Display, well: &Well, settings: &Settings, log: &Aligned, r: &Interpretation) -> Result<()> {
    let t0 = log.time[0];
    let hours = |i: usize| (log.time[i] - t0) / 3600.0;
    let n = log.time.len();
    let line = |label: &str, v: &[f64], scale: f64, color: usize, style: Style| Series {
        label: label.into(),
        points: (0..n).map(|i| (hours(i), v[i] * scale)).collect(),
        style,
        color,
    };
    let time_chart = |title: &str, y: String, series: Vec<Series>| Chart {
        title: title.into(),
        x_label: "time, h".into(),
        y_label: y,
        series,
        y_down: false,
        equal_axes: false,
    };
    let hookload = time_chart(
        "Hookload: measured and model",
        format!("hookload, {}", d.force.0),
        vec![line("measured", &log.hookload, 1.0 / d.force.1, 0, Style::Line), line("model", &r.model_hookload, 1.0 / d.force.1, 1, Style::Line)],
    );
    let wob = time_chart(
        "WOB: surface and downhole (model)",
        format!("WOB, {}", d.force.0),
        vec![
            line("surface", &r.surface_wob, 1.0 / d.force.1, 0, Style::Line),
            line("downhole (model)", &r.downhole_wob, 1.0 / d.force.1, 1, Style::Line),
            line("downhole sub (corrected)", &r.sub_wob, 1.0 / d.force.1, 2, Style::Line),
        ],
    );
    let states = time_chart(
        "Rig state",
        "state".into(),
        state_counts(r)
            .into_iter()
            .enumerate()
            .map(|(k, (s, _))| Series {
                label: s.name().into(),
                // A band: the state's code where it holds, broken elsewhere.
                points: (0..n).map(|i| (hours(i), if r.state[i] == s { s.code() as f64 } else { f64::NAN })).collect(),
                style: Style::Band,
                color: k,
            })
            .collect(),
    );
    let index = time_chart(
        "Stick-slip index (surface RPM)",
        "index".into(),
        vec![
            line("index", &r.stick_slip_index, 1.0, 0, Style::Line),
            Series {
                label: "threshold".into(),
                points: vec![(0.0, settings.stick_slip_threshold), (hours(n - 1), settings.stick_slip_threshold)],
                style: Style::Dashed,
                color: plot::BLACK_INDEX,
            },
        ],
    );
    plot::write_panels(&dir.join("interpret_time"), &[hookload, wob, states, index]).map_err(|e| anyhow::anyhow!(e))?;
    // Depth-based: friction vs depth, broomsticks with the measured points.
    let points = &r.calibration.points;
    let depth_of = |p: &drillstring::interpret::friction::PointFit| d.len(p.point.depth);
    let mut friction = vec![];
    for (k, kind) in [PointKind::Pickup, PointKind::Slackoff, PointKind::RotatingOffBottom].into_iter().enumerate() {
        friction.push(Series {
            label: format!("{} (apparent)", kind.name()),
            points: points.iter().filter(|p| p.point.kind == kind).filter_map(|p| p.apparent.map(|a| (a, depth_of(p)))).collect(),
            style: Style::Points,
            color: k,
        });
    }
    for (k, comp) in [drillstring::interpret::friction::Component::Axial, drillstring::interpret::friction::Component::Rotational].into_iter().enumerate() {
        let steps: Vec<(f64, f64)> =
            r.calibration.intervals.iter().filter(|f| f.component == comp).flat_map(|f| [(f.factor, d.len(f.top)), (f.factor, d.len(f.bottom))]).collect();
        friction.push(Series { label: format!("{} by interval", comp.name()), points: steps, style: Style::Line, color: 4 + k });
    }
    plot::write(
        &dir.join("interpret_friction"),
        &Chart::depth("Friction factor vs depth".into(), "friction factor".into(), format!("bit depth, {}", d.length.0), friction),
    )
    .map_err(|e| anyhow::anyhow!(e))?;
    broomstick_plots(dir, "interpret", d, well, &r.calibration, settings.calibration.depth_step, &[])
}

/// A labelled reference series beside the measured points (e.g. a service
/// company's predicted hookload): (label, bit depth m, value N or N·m, is a torque).
pub struct Reference {
    pub label: String,
    pub torque: bool,
    pub points: Vec<(f64, f64)>,
}

/// Hookload and torque broomsticks over the calibration points' depths:
/// the calibrated model's pickup, slackoff and rotating-off-bottom lines,
/// the case's own friction dashed, the measured points and `references`;
/// `<prefix>_broomstick_hookload` and `_torque` (PNG and SVG).
pub fn broomstick_plots(
    dir: &std::path::Path,
    prefix: &str,
    d: &Display,
    well: &Well,
    calibration: &Calibration,
    step: f64,
    references: &[Reference],
) -> Result<()> {
    let points = &calibration.points;
    let (lo, hi) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.point.depth), a.1.max(p.point.depth)));
    if !lo.is_finite() {
        return Ok(());
    }
    let spacing = ((hi - lo) / 100.0).max(step);
    let depths: Vec<f64> = (0..=((hi - lo) / spacing).ceil() as usize).map(|k| (lo + k as f64 * spacing).min(hi)).collect();
    let needs = [Need::Pickup, Need::Slackoff, Need::RotatingOffBottom];
    let mut grids = Vec::new();
    for profile in [calibration.profile.clone(), Default::default()] {
        let mut grid = ModelGrid::new(well, profile, step)?;
        grid.prepare(depths.iter().flat_map(|&z| needs.iter().map(move |&nd| (z, nd, f64::NAN))), &|_, _| {})?;
        grids.push(grid);
    }
    let scale = |torque: bool, v: f64| if torque { d.torque(v) } else { d.force(v) };
    let model_line = |grid: &ModelGrid, need: Need, torque: bool, color: usize, label: String, style: Style| Series {
        label,
        points: depths.iter().filter_map(|&z| grid.operation(z, need).map(|(h, t)| (scale(torque, if torque { t } else { h }), d.len(z)))).collect(),
        style,
        color,
    };
    let measured = |kind: PointKind, torque: bool, color: usize| Series {
        label: format!("{} measured", kind.name()),
        points: points.iter().filter(|p| p.point.kind == kind).map(|p| (scale(torque, p.point.value), d.len(p.point.depth))).collect(),
        style: Style::Points,
        color,
    };
    for (torque, name, title, axis) in [
        (false, "hookload", "Hookload broomstick: calibrated model and measured", format!("hookload, {}", d.force.0)),
        (true, "torque", "Torque broomstick: calibrated model and measured", format!("surface torque, {}", d.torque.0)),
    ] {
        let kinds: &[(Need, PointKind, usize)] = if torque {
            &[(Need::RotatingOffBottom, PointKind::RotatingOffBottom, 2)]
        } else {
            &[(Need::Pickup, PointKind::Pickup, 0), (Need::Slackoff, PointKind::Slackoff, 1)]
        };
        if torque && !points.iter().any(|p| p.point.kind == PointKind::RotatingOffBottom) && !references.iter().any(|r| r.torque) {
            continue;
        }
        let mut series = Vec::new();
        for &(need, kind, color) in kinds {
            series.push(model_line(&grids[0], need, torque, color, format!("{} model (calibrated)", kind.name()), Style::Line));
            series.push(model_line(&grids[1], need, torque, color, format!("{} model (case friction)", kind.name()), Style::Dashed));
            series.push(measured(kind, torque, color));
        }
        for (k, r) in references.iter().filter(|r| r.torque == torque).enumerate() {
            series.push(Series {
                label: r.label.clone(),
                points: r.points.iter().map(|&(z, v)| (scale(torque, v), d.len(z))).collect(),
                style: Style::Points,
                color: 4 + k,
            });
        }
        plot::write(&dir.join(format!("{prefix}_broomstick_{name}")), &Chart::depth(title.into(), axis, format!("bit depth, {}", d.length.0), series))
            .map_err(|e| anyhow::anyhow!(e))?;
    }
    Ok(())
}
