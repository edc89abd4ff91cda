//! `drillstring simulate CASE --model full`: the full model
//! (`dynamics::full`: the axial and torsional chains with the stiff
//! string's lateral beam in time, wall contact, the tangential friction of
//! rotating pipe), the string hanging still and the top drive started from
//! rest to `--rpm`; with `--on-bottom` the hook slacked off onto the bit
//! (the bit–rock law) to `--wob` from `--slack-off-from-s` over
//! `--slack-off-s`; with `--trip` a stand pulled or run (the block's
//! stand profile, not rotating). Writes the time
//! series, the wall force along the string at the end, a summary and plots.

use super::drilling as shared;
use super::series::TimeSeries;
use super::simulate::progress_bar;
use super::{out_dir, without_nulls, write_file, write_streamed};
use crate::case::Case;
use crate::cli::{BitArgs, DynamicsArgs, SimulateArgs};
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series, Style};
use crate::units::Quantity;
use anyhow::Result;
use drillstring::dynamics::block::BlockProfile;
use drillstring::dynamics::fatigue::SnCurve;
use drillstring::dynamics::full::{FullControls, FullModel, FullOnBottom, FullParameters, FullSample};
use drillstring::mesh::Mesh;
use drillstring::soft_string::{LoadCase, SoftStringModel};
use serde_json::json;
use std::io::Write;

pub fn run(a: &SimulateArgs, case: &Case, mesh: &Mesh) -> Result<()> {
    if !(a.lateral_step.is_finite() && a.lateral_step > 0.0 && a.lateral_step <= a.output_step) {
        anyhow::bail!("--lateral-step must be positive and not above --output-step, got {}", a.lateral_step);
    }
    let d_args = &a.dynamics;
    let sn_curve = sn_curve(a)?;
    let named = |e: drillstring::error::ModelError| anyhow::anyhow!("{}: {e}", case.file);
    let model = model(case, mesh, d_args, a.lateral_step, sn_curve)?;
    // The motor's limit by default three times the soft string's torque
    // (drilling, on bottom).
    let (on_bottom, torque) = if a.on_bottom {
        let wob = crate::units::parse(&a.wob, Quantity::Force).map_err(|m| anyhow::anyhow!("--wob: {m}"))?;
        if wob.is_nan() || wob <= 0.0 {
            anyhow::bail!("--wob must be positive, got '{}'", a.wob);
        }
        let (bit, torque) = on_bottom_at(case, mesh, d_args, &a.bit, wob, a.rpm, (a.slack_off_from_s, a.slack_off_s))?;
        (Some(bit), torque)
    } else {
        (None, SoftStringModel::new(mesh, &case.soft).map_err(named)?.solve(&LoadCase::rotate_off_bottom(a.rpm)).map_err(named)?.surface_torque_n_m)
    };
    // Tripping: the stand's profile at the block, not rotating; the soft
    // string's tension at the surface at the stand's speed (with the
    // fluid's drag on the moving string) to compare the cruise with.
    let trip = if a.trip {
        let (profile, stand, speed) = super::simulate_trip::stand_profile(a)?;
        let load = if speed < 0.0 { LoadCase::trip_out(-speed) } else { LoadCase::trip_in(speed) };
        let soft = SoftStringModel::new(mesh, &case.soft).map_err(named)?.solve(&load).map_err(named)?;
        let length = mesh.nodes.last().map_or(0.0, |n| n.md) - mesh.nodes[0].md;
        Some(Trip { profile, stand, speed, steady: soft.top_tension_n - d_args.axial_damping * speed * length })
    } else {
        None
    };
    let controls = FullControls {
        rpm: if trip.is_some() { 0.0 } else { a.rpm },
        block: trip.as_ref().map_or(BlockProfile::STILL, |t| t.profile),
        top_drive: shared::top_drive(d_args, mesh, torque),
        on_bottom,
    };
    let bar = progress_bar((a.duration * 1e3).ceil() as u64, a.output.json);
    let started = std::time::Instant::now();
    let mut tick = |t: f64| {
        if let Some(pb) = &bar {
            pb.set_position((t * 1e3) as u64);
            pb.set_message(format!("{t:.1} s simulated, {:.1}× real time", t / started.elapsed().as_secs_f64().max(1e-9)));
        }
    };
    // Tripping: the surge and swab at the bit from every chain node's speed
    // at each sample, as the reduced trip computes them.
    let mut hydraulics = if a.trip { Some(super::simulate_trip::TripHydraulics::new(a, case, mesh, &model.chains)?) } else { None };
    let mut surges = Vec::new();
    let mut observe = |time: f64, speeds: &[f64]| {
        if let (Some(h), Some(t)) = (hydraulics.as_mut(), trip.as_ref()) {
            surges.push(h.surge(t.profile.speed(time), speeds));
        }
    };
    let run = model.run_observed(&controls, a.duration, a.output_step, &mut tick, &mut observe).map_err(named)?;
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let wall_s = started.elapsed().as_secs_f64();
    out_dir(&a.output.out)?;
    let mut columns = vec![
        ("time_s", 4),
        ("hookload_n", 1),
        ("surface_torque_n_m", 1),
        ("top_rpm", 3),
        ("bit_rpm", 3),
        ("wall_force_n", 1),
        ("largest_offset_share", 4),
        ("bit_axial_displacement_m", 5),
        ("near_bit_lateral_offset_m", 5),
    ];
    if on_bottom.is_some() {
        columns.extend([("wob_n", 1), ("bit_torque_n_m", 1), ("drilled_m", 5)]);
    }
    if trip.is_some() {
        columns.extend([("block_speed_m_s", 5), ("bit_speed_m_s", 5), ("surge_pa", 1), ("bhp_pa", 1)]);
    }
    let mut series = TimeSeries::new(&columns);
    for (k, r) in run.samples.iter().enumerate() {
        let mut row = vec![r.time, r.hookload, r.surface_torque, r.top_rpm, r.bit_rpm, r.wall_force, r.largest_offset, r.bit_displacement, r.near_bit_offset];
        if on_bottom.is_some() {
            row.extend([r.wob, r.bit_torque, r.drilled]);
        }
        if let (Some(t), Some(h)) = (&trip, &hydraulics) {
            let surge = surges.get(k).copied().unwrap_or(f64::NAN);
            row.extend([t.profile.speed(r.time), r.bit_speed, surge, h.hydrostatic + surge]);
        }
        series.push(&row);
    }
    series.write(&a.output.out, "simulate", a.arrow)?;
    write_streamed(&a.output.out.join("simulate_wall_force.csv"), |w| {
        writeln!(w, "md_m,wall_force_n")?;
        for (md, f) in &run.wall_force {
            writeln!(w, "{},{}", cell(*md, 2), cell(*f, 1))?;
        }
        Ok(())
    })?;
    write_streamed(&a.output.out.join("simulate_fatigue.csv"), |w| {
        writeln!(w, "md_m,largest_stress_range_pa,damage,life_h")?;
        for f in &run.fatigue {
            writeln!(w, "{},{},{},{}", cell(f.md, 2), cell(f.largest_range, 0), f.damage, cell(f.life / 3600.0, 1))?;
        }
        Ok(())
    })?;
    let mut hot: Vec<_> = run.fatigue.iter().filter(|f| f.damage > 0.0).collect();
    hot.sort_by(|a, b| b.damage.total_cmp(&a.damage));
    let hot_spots: Vec<_> = hot
        .iter()
        .take(HOT_SPOTS)
        .map(|f| json!({"md_m": f.md, "largest_stress_range_pa": f.largest_range, "damage": f.damage, "life_h": f.life / 3600.0}))
        .collect();
    let half: Vec<_> = run.samples.iter().filter(|s| s.time >= 0.5 * a.duration).collect();
    let mean = |f: &dyn Fn(&FullSample) -> f64| half.iter().map(|s| f(s)).sum::<f64>() / half.len().max(1) as f64;
    let (bit_min, bit_max) = half.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| (lo.min(s.bit_rpm), hi.max(s.bit_rpm)));
    let bit_mean = mean(&|s| s.bit_rpm);
    let span = half.last().zip(half.first()).map_or(0.0, |(l, f)| l.time - f.time);
    let wob_mean = mean(&|s| s.wob);
    let drilling = on_bottom.map(|b| {
        json!({"set_wob_n": b.wob, "bit_law": format!("{:?}", b.bit), "rock": format!("{:?}", b.rock), "slack_off_from_s": b.delay, "slack_off_s": b.ramp, "wob_mean_n": wob_mean, "wob_std_n": mean(&|s| (s.wob - wob_mean).powi(2)).sqrt(),
            "bit_torque_mean_n_m": mean(&|s| s.bit_torque),
            "rop_mean_m_s": if span > 0.0 { half.last().zip(half.first()).map_or(0.0, |(l, f)| (l.drilled - f.drilled) / span) } else { 0.0 }})
    });
    let tripping = trip.as_ref().zip(hydraulics.as_ref()).map(|(t, h)| {
        let cruise = t.cruise(&run.samples);
        let n = cruise.len().max(1) as f64;
        let mut fields = json!({"stand_m": t.stand, "trip_speed_m_s": t.speed, "cruise_samples": cruise.len(),
            "cruise_hookload_mean_n": cruise.iter().map(|s| s.hookload).sum::<f64>() / n,
            "cruise_bit_speed_mean_m_s": cruise.iter().map(|s| s.bit_speed).sum::<f64>() / n,
            "steady_soft_string_hookload_n": t.steady});
        super::simulate_trip::merge(&mut fields, &h.summary(t.speed, surges.iter().copied()));
        fields
    });
    let summary = json!({
        "case": case.title, "model": "full: axial and torsional chains with the stiff string's lateral beam in time",
        "integrator": "chains explicit, lateral implicit generalised-α", "chain_elements": model.chains.torsion.len(),
        "chain_step_s": run.chain_step, "lateral_step_s": a.lateral_step, "lateral_iterations": run.lateral_iterations,
        "duration_s": a.duration, "wall_s": wall_s, "real_time_factor": a.duration / wall_s.max(1e-9), "set_rpm": controls.rpm, "on_bottom": drilling, "trip": tripping,
        "second_half": {"surface_torque_mean_n_m": mean(&|s| s.surface_torque), "hookload_mean_n": mean(&|s| s.hookload),
            "wall_force_mean_n": mean(&|s| s.wall_force), "bit_rpm_min": bit_min, "bit_rpm_max": bit_max, "bit_rpm_mean": bit_mean,
            "stick_slip_index": if bit_mean > 0.0 { (bit_max - bit_min) / (2.0 * bit_mean) } else { f64::NAN }},
        "fatigue": {"sn_curve": {"m": sn_curve.m, "c_pa_m": sn_curve.c, "endurance_pa": sn_curve.endurance}, "counted_s": 0.5 * a.duration, "hot_spots": hot_spots},
    });
    write_file(&a.output.out.join("simulate.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    let d = Display::new(a.output.units);
    if !a.output.no_plots {
        let series = |f: &dyn Fn(&FullSample) -> f64, label: &str, color: usize| Series::line(&run.samples, |r| r.time, f, label, color);
        let chart = Chart::time;
        plot::write_panels(
            &a.output.out.join("simulate_time"),
            &[
                chart("Top and bit speed", "rpm".into(), vec![series(&|r| r.top_rpm, "top drive", 0), series(&|r| r.bit_rpm, "bit", 1)]),
                chart("Surface torque", format!("torque, {}", d.torque.0), vec![series(&|r| d.torque(r.surface_torque), "surface", 0)]),
                chart("Wall force, whole string", format!("force, {}", d.force.0), vec![series(&|r| d.force(r.wall_force), "sum of normal forces", 2)]),
            ],
        )
        .map_err(|e| anyhow::anyhow!(e))?;
        plot::write(
            &a.output.out.join("simulate_wall_force"),
            &Chart::depth(
                "Wall force per node at the end".into(),
                format!("wall force, {}", d.force.0),
                format!("MD, {}", d.length.0),
                vec![Series {
                    label: "full model".into(),
                    points: run.wall_force.iter().map(|(m, f)| (d.force(*f), d.len(*m))).collect(),
                    style: Style::Line,
                    color: 0,
                }],
            ),
        )
        .map_err(|e| anyhow::anyhow!(e))?;
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&without_nulls(summary))?);
    } else {
        outln!(
            "{}: full model ({} chain elements, lateral beam {} nodes), {} at {} rpm, {} s simulated in {wall_s:.1} s ({:.1}× real time)",
            case.title,
            model.chains.torsion.len(),
            run.wall_force.len(),
            if on_bottom.is_some() {
                "drilling"
            } else if trip.is_some() {
                "tripping a stand"
            } else {
                "rotating off bottom"
            },
            controls.rpm,
            a.duration,
            a.duration / wall_s.max(1e-9)
        );
        outln!(
            "  second half: surface torque {} {t}, hookload {} {f}, bit {:.1}–{:.1} rpm",
            cell(d.torque(mean(&|s| s.surface_torque)), 2),
            cell(d.force(mean(&|s| s.hookload)), 1),
            bit_min,
            bit_max,
            t = d.torque.0,
            f = d.force.0
        );
        if let Some(v) = &tripping {
            outln!(
                "  cruise: hookload {} {f} (soft string at that speed with the fluid's drag {}), bit {} m/s",
                cell(d.force(v["cruise_hookload_mean_n"].as_f64().unwrap_or(f64::NAN)), 1),
                cell(d.force(v["steady_soft_string_hookload_n"].as_f64().unwrap_or(f64::NAN)), 1),
                cell(v["cruise_bit_speed_mean_m_s"].as_f64().unwrap_or(f64::NAN), 4),
                f = d.force.0
            );
            outln!("  {}", super::simulate_trip::TripHydraulics::line(v));
        }
        if on_bottom.is_some() {
            outln!(
                "  on bottom: WOB {} {f}, torque on bit {} {t}",
                cell(d.force(wob_mean), 1),
                cell(d.torque(mean(&|s| s.bit_torque)), 2),
                t = d.torque.0,
                f = d.force.0
            );
        }
    }
    Ok(())
}

/// A stand pulled or run by the full model.
struct Trip {
    profile: BlockProfile,
    /// Stand length, m.
    stand: f64,
    /// Travel speed, m/s (negative pulls out).
    speed: f64,
    /// The soft string's tension at the surface at that speed with the
    /// fluid's drag on the moving string, N.
    steady: f64,
}

impl Trip {
    /// The samples of the second half of the stand's cruise (the block at
    /// its travel speed).
    fn cruise<'a>(&self, samples: &'a [FullSample]) -> Vec<&'a FullSample> {
        let cruising: Vec<&FullSample> = samples.iter().filter(|s| self.profile.speed(s.time) == self.speed).collect();
        cruising[cruising.len() / 2..].to_vec()
    }
}

/// The S–N curve of the arguments, σᵐ N = C on the stress range (by
/// default σ³ N = 10¹² MPa³ and no endurance limit: a steel curve of the
/// form DNV-RP-C203 uses, an assumption to replace with the pipe's own), in Pa.
fn sn_curve(a: &SimulateArgs) -> Result<SnCurve> {
    if !(a.sn_m.is_finite() && a.sn_m > 0.0) {
        anyhow::bail!("--sn-m must be a positive number, got {}", a.sn_m);
    }
    if !(a.sn_c_mpa.is_finite() && a.sn_c_mpa > 0.0) {
        anyhow::bail!("--sn-c-mpa must be a positive number, got {}", a.sn_c_mpa);
    }
    if !(a.endurance_mpa.is_finite() && a.endurance_mpa >= 0.0) {
        anyhow::bail!("--endurance-mpa must be a non-negative number, got {}", a.endurance_mpa);
    }
    let c = a.sn_c_mpa * 1e6f64.powf(a.sn_m);
    if !c.is_finite() {
        anyhow::bail!("--sn-c-mpa {} with --sn-m {} overflows in Pa", a.sn_c_mpa, a.sn_m);
    }
    Ok(SnCurve { m: a.sn_m, c, endurance: a.endurance_mpa * 1e6 })
}

/// The full model of `mesh` with the dynamics arguments' damping and
/// friction, lateral steps of `lateral_step` s and `sn_curve` for fatigue.
pub fn model(case: &Case, mesh: &Mesh, d: &DynamicsArgs, lateral_step: f64, sn_curve: SnCurve) -> Result<FullModel> {
    let parameters = FullParameters {
        axial_damping: d.axial_damping,
        torsional_damping: d.damping,
        lateral_damping_ratio: LATERAL_DAMPING_RATIO,
        lateral_rho_inf: drillstring::dynamics::full::LATERAL_RHO_INF,
        static_ratio: d.static_ratio,
        static_speed: d.static_speed / 60.0 * std::f64::consts::TAU * mean_contact_radius(mesh),
        lateral_step,
        sn_curve,
    };
    FullModel::new(case.trajectory.as_dyn(), mesh, shared::chain_length(d), &parameters).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))
}

/// The bit on bottom at `wob` N and `rpm` with the bit arguments' law and
/// rock, the case's hook, slacked off from `from` s over `over` s; and the
/// soft string's surface torque drilling so (N·m, for the motor's limit).
pub fn on_bottom_at(case: &Case, mesh: &Mesh, d: &DynamicsArgs, b: &BitArgs, wob: f64, rpm: f64, (from, over): (f64, f64)) -> Result<(FullOnBottom, f64)> {
    for (v, name) in [(from, "slack-off-from-s"), (over, "slack-off-s")] {
        if !(v.is_finite() && v >= 0.0) {
            anyhow::bail!("--{name} must be a non-negative number, got {v}");
        }
    }
    let (drilling, soft) = shared::drilling_at(case, mesh, wob, rpm, d, b)?;
    let hook_mass = shared::controls(case, mesh, d, rpm, wob, 0.0, soft.surface_torque_n_m).hook_mass;
    let bit = FullOnBottom { bit: drilling.bit, wob, rock: drilling.parameters.rock, hook_mass, delay: from, ramp: over };
    Ok((bit, soft.surface_torque_n_m))
}

/// Hot spots listed in the summary.
const HOT_SPOTS: usize = 5;

/// Lateral damping, share of critical for the first bending mode of a 30 m span.
const LATERAL_DAMPING_RATIO: f64 = 0.5;

fn mean_contact_radius(mesh: &Mesh) -> f64 {
    mesh.elements.iter().map(|e| e.contact_radius).sum::<f64>() / mesh.elements.len().max(1) as f64
}
