//! `drillstring simulate CASE`: transient dynamics of the case's string
//! with the reduced axial–torsional model (issue 9), integrated explicitly
//! at the stable step on a mesh of `--element` m.
//!
//! - Off bottom (default): the torsional chain, the top drive started from
//!   rest to `--rpm` under its PI speed controller, wall friction from the
//!   soft string's contact forces (static `--static-ratio` × the case's
//!   rotational factor up to `--static-speed`, kinetic the case's above),
//!   viscous fluid damping `--damping` a metre.
//! - On bottom (`--on-bottom`): the axial and torsional chains coupled by
//!   the wall's friction and the bit–rock law, the hook holding the
//!   string's weight less `--wob`, started from the steady state with the
//!   bit `--perturbation` slow.
//!
//! Writes the time series, the along-string envelope, a summary and plots.

use super::drilling as shared;
use super::series::TimeSeries;
use super::{case_model_mesh, load_case, out_dir, without_nulls, write_file, write_streamed};
use crate::case::Case;
use crate::cli::{DynamicsModel, Integrator, SimulateArgs};
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series, Style};
use crate::units::Quantity;
use anyhow::Result;
use drillstring::dynamics::drilling::{Controls, Stepping};
use drillstring::dynamics::line::{explicit_step, Friction, GeneralisedAlpha, ImplicitScheme, NodeLoads, State, WilsonTheta};
use drillstring::dynamics::string_chain::string_chains;
use drillstring::mesh::Mesh;
use drillstring::soft_string::{LoadCase, SoftStringModel};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use std::io::{IsTerminal, Write};

pub fn run(a: &SimulateArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    for (v, name) in [(a.duration, "duration"), (a.rpm, "rpm"), (a.output_step, "output-step")] {
        if !(v.is_finite() && v > 0.0) {
            anyhow::bail!("--{name} must be a positive number, got {v}");
        }
    }
    shared::check(&a.dynamics)?;
    case_model_mesh(&case)?;
    let mesh = shared::mesh(&case, &a.dynamics)?;
    if a.on_bottom && a.model != DynamicsModel::Full {
        return on_bottom(a, &case, &mesh);
    }
    if a.trip && a.model != DynamicsModel::Full {
        return super::simulate_trip::run(a, &case, &mesh);
    }
    if a.model == DynamicsModel::Full {
        return super::simulate_full::run(a, &case, &mesh);
    }
    let a_d = &a.dynamics;
    let chains = string_chains(&mesh, shared::chain_length(a_d)).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let model = SoftStringModel::new(&mesh, &case.soft).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let soft = model.solve(&LoadCase::rotate_off_bottom(a.rpm)).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let n = chains.torsion.len();
    let line = chains.torsion.clone().with_top_node(a_d.top_drive_inertia, 0.0);
    let static_speed = a_d.static_speed / 60.0 * std::f64::consts::TAU;
    let wall = chains.lumped(&soft.nodes.iter().map(|n| n.wall_force_node).collect::<Vec<_>>());
    let friction: Vec<Friction> = (0..n)
        .map(|i| {
            let kinetic = mesh.elements[chains.mesh_node[i] - 1].mu_rotational * wall[i] * chains.contact_radius[i];
            Friction { node: i + 2, static_limit: a_d.static_ratio * kinetic, kinetic, threshold: static_speed, decay: 0.0 }
        })
        .collect();
    let set = a.rpm / 60.0 * std::f64::consts::TAU;
    let mut td = shared::top_drive(a_d, &mesh, soft.nodes[0].torque);
    let mut s = State::at_rest(&line);
    let (dt, mut implicit): (f64, Option<Box<dyn ImplicitScheme>>) = match a.integrator {
        Integrator::Explicit => (line.stable_step(), None),
        Integrator::GeneralisedAlpha => (a.step, Some(Box::new(GeneralisedAlpha::new(&line, &s, 0.9)))),
        Integrator::WilsonTheta => (a.step, Some(Box::new(WilsonTheta::new(&line, &s, 1.4)))),
    };
    if !(dt.is_finite() && dt > 0.0 && dt <= a.output_step) {
        anyhow::bail!("--step must be positive and not above --output-step, got {dt}");
    }
    let steps = (a.duration / dt).ceil() as u64;
    let every = ((a.output_step / dt).round() as u64).max(1);
    let bar = progress_bar(steps, a.output.json);
    let mut external = vec![0.0; n + 1];
    // Fluid damping a metre, lumped at the string's nodes (none on the top drive).
    let damping: Vec<f64> =
        std::iter::once(0.0).chain((0..n).map(|i| a_d.damping * 0.5 * (line.length[i + 1] + line.length.get(i + 2).copied().unwrap_or(0.0)))).collect();
    let mut work = Vec::new();
    let mut rows: Vec<[f64; 5]> = Vec::new();
    let (mut t_min, mut t_max, mut t_sum) = (vec![f64::INFINITY; n + 1], vec![f64::NEG_INFINITY; n + 1], vec![0.0; n + 1]);
    let mut samples = 0usize;
    let started = std::time::Instant::now();
    for k in 0..steps {
        external[0] = td.torque(set, s.v[0], dt);
        let loads = NodeLoads { external: &external, damping: &damping, friction: &friction, springs: &[] };
        match implicit.as_mut() {
            Some(scheme) => scheme.step(&line, &mut s, dt, 0.0, &loads),
            None => explicit_step(&line, &mut s, dt, 0.0, &loads, &mut work),
        }
        if k % every == 0 || k + 1 == steps {
            let surface = line.element_force(&s.u, 0.0, 1);
            rows.push([s.time, s.v[0] * 60.0 / std::f64::consts::TAU, s.v[n] * 60.0 / std::f64::consts::TAU, surface, external[0]]);
            // The envelope over the second half of the run.
            if s.time >= 0.5 * a.duration {
                for e in 0..n {
                    let t = line.element_force(&s.u, 0.0, e + 1);
                    t_min[e] = t_min[e].min(t);
                    t_max[e] = t_max[e].max(t);
                    t_sum[e] += t;
                }
                samples += 1;
            }
            if let Some(pb) = &bar {
                pb.set_position(k);
                let wall = started.elapsed().as_secs_f64();
                pb.set_message(format!("{:.1} s simulated, {:.0}× real time", s.time, s.time / wall.max(1e-9)));
            }
        }
    }
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let wall = started.elapsed().as_secs_f64();
    let factor = a.duration / wall.max(1e-9);
    out_dir(&a.output.out)?;
    let mut series = TimeSeries::new(&[("time_s", 4), ("top_rpm", 3), ("bit_rpm", 3), ("surface_torque_n_m", 1), ("motor_torque_n_m", 1)]);
    rows.iter().for_each(|r| series.push(r));
    series.write(&a.output.out, "simulate", a.arrow)?;
    let md: Vec<f64> = std::iter::once(0.0).chain(chains.md.iter().copied()).collect();
    write_streamed(&a.output.out.join("simulate_envelope.csv"), |w| {
        writeln!(w, "md_m,torque_min_n_m,torque_max_n_m,torque_mean_n_m")?;
        for e in 0..n {
            writeln!(w, "{},{},{},{}", cell(md[e], 2), cell(t_min[e], 1), cell(t_max[e], 1), cell(t_sum[e] / samples.max(1) as f64, 1))?;
        }
        Ok(())
    })?;
    // Stick-slip over the second half: the bit's (max − min)/(2 mean).
    let half: Vec<&[f64; 5]> = rows.iter().filter(|r| r[0] >= 0.5 * a.duration).collect();
    let (bmin, bmax, bmean) =
        half.iter().fold((f64::INFINITY, f64::NEG_INFINITY, 0.0), |acc, r| (acc.0.min(r[2]), acc.1.max(r[2]), acc.2 + r[2] / half.len() as f64));
    let index = if bmean > 0.0 { (bmax - bmin) / (2.0 * bmean) } else { f64::NAN };
    let summary = json!({
        "case": case.title, "model": "torsional chain, rotating off bottom", "integrator": integrator_name(a.integrator),
        "elements": n, "step_s": dt, "duration_s": a.duration, "wall_s": wall, "real_time_factor": factor,
        "set_rpm": a.rpm, "soft_string_torque_n_m": soft.nodes[0].torque,
        "second_half": {"bit_rpm_min": bmin, "bit_rpm_max": bmax, "bit_rpm_mean": bmean, "stick_slip_index": index,
            "surface_torque_max_n_m": half.iter().map(|r| r[3]).fold(f64::NEG_INFINITY, f64::max),
            "surface_torque_min_n_m": half.iter().map(|r| r[3]).fold(f64::INFINITY, f64::min)},
    });
    write_file(&a.output.out.join("simulate.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    let d = Display::new(a.output.units);
    if !a.output.no_plots {
        let series = |col: usize, scale: &dyn Fn(f64) -> f64, label: &str, color: usize| Series::line(&rows, |r| r[0], |r| scale(r[col]), label, color);
        let chart = Chart::time;
        let id = |v: f64| v;
        let torque = |v: f64| d.torque(v);
        plot::write_panels(
            &a.output.out.join("simulate_time"),
            &[
                chart("Top and bit speed", "rpm".into(), vec![series(1, &id, "top drive", 0), series(2, &id, "bit", 1)]),
                chart("Torque", format!("torque, {}", d.torque.0), vec![series(3, &torque, "surface (string)", 0), series(4, &torque, "motor", 1)]),
            ],
        )
        .map_err(|e| anyhow::anyhow!(e))?;
        let env = |v: &[f64], label: &str, color: usize, style: Style| Series {
            label: label.into(),
            points: (0..n).map(|e| (d.torque(v[e]), d.len(md[e]))).collect(),
            style,
            color,
        };
        let mean: Vec<f64> = t_sum.iter().map(|v| v / samples.max(1) as f64).collect();
        plot::write(
            &a.output.out.join("simulate_envelope"),
            &Chart::depth(
                "Torque along the string (second half of the run)".into(),
                format!("torque, {}", d.torque.0),
                format!("MD, {}", d.length.0),
                vec![env(&t_min, "min", 0, Style::Dashed), env(&t_max, "max", 1, Style::Dashed), env(&mean, "mean", 2, Style::Line)],
            ),
        )
        .map_err(|e| anyhow::anyhow!(e))?;
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&without_nulls(summary))?);
    } else {
        outln!(
            "{}: torsional chain of {n} elements, rotating off bottom at {} rpm, {} s simulated in {wall:.2} s ({factor:.0}× real time, step {:.2} ms)",
            case.title,
            a.rpm,
            a.duration,
            1e3 * dt
        );
        outln!(
            "  soft-string torque {} {t}; second half: bit {:.1}–{:.1} rpm (mean {:.1}), stick-slip index {:.2}",
            cell(d.torque(soft.nodes[0].torque), 2),
            bmin,
            bmax,
            bmean,
            index,
            t = d.torque.0
        );
    }
    Ok(())
}

/// The integrator's name in the summary.
fn integrator_name(i: Integrator) -> &'static str {
    match i {
        Integrator::Explicit => "explicit (semi-implicit Euler)",
        Integrator::GeneralisedAlpha => "implicit generalised-α (ρ∞ 0.9), friction lagged and kinetic",
        Integrator::WilsonTheta => "implicit Wilson-θ (θ 1.4), friction lagged and kinetic",
    }
}

/// The on-bottom model's stepping for `--integrator` and `--step` (the
/// same schemes and parameters as off bottom).
fn stepping(a: &SimulateArgs) -> Stepping {
    match a.integrator {
        Integrator::Explicit => Stepping::Explicit,
        Integrator::GeneralisedAlpha => Stepping::GeneralisedAlpha { step: a.step, rho_inf: 0.9 },
        Integrator::WilsonTheta => Stepping::WilsonTheta { step: a.step, theta: 1.4 },
    }
}

/// A progress bar of `len` steps on a terminal, none under `--json` or
/// when standard error is not a terminal.
pub(super) fn progress_bar(len: u64, json: bool) -> Option<ProgressBar> {
    (std::io::stderr().is_terminal() && !json).then(|| {
        let pb = ProgressBar::new(len);
        pb.set_style(ProgressStyle::with_template("{bar:40} {msg} {eta}").expect("valid template"));
        pb
    })
}

/// `simulate --on-bottom`: drilling with the bit–rock law.
fn on_bottom(a: &SimulateArgs, case: &Case, mesh: &Mesh) -> Result<()> {
    let wob = crate::units::parse(&a.wob, Quantity::Force).map_err(|m| anyhow::anyhow!("--wob: {m}"))?;
    if wob.is_nan() || wob <= 0.0 {
        anyhow::bail!("--wob must be positive, got '{}'", a.wob);
    }
    if !(a.perturbation.is_finite() && (0.0..1.0).contains(&a.perturbation)) {
        anyhow::bail!("--perturbation must be at least 0 and below 1, got {}", a.perturbation);
    }
    let (model, soft) = shared::drilling_at(case, mesh, wob, a.rpm, &a.dynamics, &a.bit)?;
    let controls = Controls { stepping: stepping(a), ..shared::controls(case, mesh, &a.dynamics, a.rpm, wob, a.perturbation, soft.surface_torque_n_m) };
    let bar = progress_bar((a.duration * 1e3).ceil() as u64, a.output.json);
    let started = std::time::Instant::now();
    let mut tick = |t: f64| {
        if let Some(pb) = &bar {
            pb.set_position((t * 1e3) as u64);
            pb.set_message(format!("{t:.1} s simulated, {:.0}× real time", t / started.elapsed().as_secs_f64().max(1e-9)));
        }
    };
    let run = model.run(&controls, a.duration, a.output_step, &mut tick).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let wall = started.elapsed().as_secs_f64();
    let factor = a.duration / wall.max(1e-9);
    out_dir(&a.output.out)?;
    let mut series = TimeSeries::new(&[
        ("time_s", 4),
        ("hookload_n", 1),
        ("surface_torque_n_m", 1),
        ("wob_n", 1),
        ("bit_torque_n_m", 1),
        ("top_rpm", 3),
        ("bit_rpm", 3),
        ("bit_axial_speed_m_s", 6),
        ("bit_axial_displacement_m", 5),
        ("drilled_m", 5),
    ]);
    for r in &run.samples {
        series.push(&[r.time, r.hookload, r.surface_torque, r.wob, r.bit_torque, r.top_rpm, r.bit_rpm, r.bit_speed, r.bit_displacement, r.drilled]);
    }
    series.write(&a.output.out, "simulate", a.arrow)?;
    let env = &run.envelope;
    write_streamed(&a.output.out.join("simulate_envelope.csv"), |w| {
        writeln!(w, "md_m,tension_min_n,tension_max_n,tension_mean_n,torque_min_n_m,torque_max_n_m,torque_mean_n_m")?;
        for i in 0..env.md.len() {
            writeln!(
                w,
                "{},{},{},{},{},{},{}",
                cell(env.md[i], 2),
                cell(env.tension_min[i], 1),
                cell(env.tension_max[i], 1),
                cell(env.tension_mean[i], 1),
                cell(env.torque_min[i], 1),
                cell(env.torque_max[i], 1),
                cell(env.torque_mean[i], 1)
            )?;
        }
        Ok(())
    })?;
    let st = &run.stats;
    let summary = json!({
        "case": case.title, "model": "axial and torsional chains on bottom", "integrator": integrator_name(a.integrator),
        "bit_law": format!("{:?}", model.bit), "rock": format!("{:?}", model.parameters.rock), "elements": model.chains.torsion.len(), "step_s": run.step, "duration_s": a.duration,
        "wall_s": wall, "real_time_factor": factor, "set_rpm": a.rpm, "set_wob_n": wob,
        "soft_string": {"hookload_n": soft.hookload_n, "surface_torque_n_m": soft.surface_torque_n_m},
        "second_half": {"stick_slip_index": st.stick_slip_index, "bit_rpm_min": st.bit_rpm_min, "bit_rpm_max": st.bit_rpm_max,
            "wob_mean_n": st.wob_mean, "wob_std_n": st.wob_std, "wob_min_n": st.wob_min, "wob_max_n": st.wob_max,
            "wob_fluctuation": if st.wob_mean > 0.0 { st.wob_std / st.wob_mean } else { f64::NAN },
            "off_bottom_share": st.off_bottom_share, "surface_torque_mean_n_m": st.surface_torque_mean, "hookload_mean_n": st.hookload_mean,
            "friction_torque_mean_n_m": st.friction_torque_mean, "rop_mean_m_s": st.rop_mean},
    });
    write_file(&a.output.out.join("simulate.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    let d = Display::new(a.output.units);
    if !a.output.no_plots {
        let series =
            |f: &dyn Fn(&drillstring::dynamics::drilling::Sample) -> f64, label: &str, color: usize| Series::line(&run.samples, |r| r.time, f, label, color);
        let chart = Chart::time;
        plot::write_panels(
            &a.output.out.join("simulate_time"),
            &[
                chart("Top and bit speed", "rpm".into(), vec![series(&|r| r.top_rpm, "top drive", 0), series(&|r| r.bit_rpm, "bit", 1)]),
                chart(
                    "Torque",
                    format!("torque, {}", d.torque.0),
                    vec![series(&|r| d.torque(r.surface_torque), "surface", 0), series(&|r| d.torque(r.bit_torque), "on bit", 1)],
                ),
                chart("Weight on bit", format!("WOB, {}", d.force.0), vec![series(&|r| d.force(r.wob), "WOB", 2)]),
                chart("Hookload (string's top tension)", format!("hookload, {}", d.force.0), vec![series(&|r| d.force(r.hookload), "hookload", 3)]),
            ],
        )
        .map_err(|e| anyhow::anyhow!(e))?;
        let depth = |v: &[f64], scale: &dyn Fn(f64) -> f64, label: &str, color: usize, style: Style| Series {
            label: label.into(),
            points: (0..env.md.len()).map(|i| (scale(v[i]), d.len(env.md[i]))).collect(),
            style,
            color,
        };
        let torque = |v: f64| d.torque(v);
        let force = |v: f64| d.force(v);
        for (name, title, unit, scale, (lo, hi, mean)) in [
            (
                "simulate_envelope",
                "Torque along the string (second half)",
                d.torque.0,
                &torque as &dyn Fn(f64) -> f64,
                (&env.torque_min, &env.torque_max, &env.torque_mean),
            ),
            ("simulate_tension_envelope", "Tension along the string (second half)", d.force.0, &force, (&env.tension_min, &env.tension_max, &env.tension_mean)),
        ] {
            plot::write(
                &a.output.out.join(name),
                &Chart::depth(
                    title.into(),
                    unit.to_string(),
                    format!("MD, {}", d.length.0),
                    vec![depth(lo, scale, "min", 0, Style::Dashed), depth(hi, scale, "max", 1, Style::Dashed), depth(mean, scale, "mean", 2, Style::Line)],
                ),
            )
            .map_err(|e| anyhow::anyhow!(e))?;
        }
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&without_nulls(summary))?);
    } else {
        outln!(
            "{}: axial and torsional chains of {} elements drilling at {} rpm with {} {f}, {} s simulated in {wall:.2} s ({factor:.0}× real time, step {:.2} ms)",
            case.title,
            model.chains.torsion.len(),
            a.rpm,
            cell(d.force(wob), 1),
            a.duration,
            1e3 * run.step,
            f = d.force.0
        );
        outln!(
            "  second half: bit {:.1}–{:.1} rpm, stick-slip index {:.2}; WOB {} ± {} {f} ({:.1} %), off bottom {:.1} %; surface torque {} {t}, friction torque {} {t}; ROP {:.1} m/h",
            st.bit_rpm_min,
            st.bit_rpm_max,
            st.stick_slip_index,
            cell(d.force(st.wob_mean), 1),
            cell(d.force(st.wob_std), 2),
            100.0 * st.wob_std / st.wob_mean.max(f64::MIN_POSITIVE),
            100.0 * st.off_bottom_share,
            cell(d.torque(st.surface_torque_mean), 2),
            cell(d.torque(st.friction_torque_mean), 2),
            st.rop_mean * 3600.0,
            f = d.force.0,
            t = d.torque.0
        );
    }
    Ok(())
}
