//! `drillstring simulate CASE`: transient torsional dynamics of the case's
//! string rotating off bottom (issue 9, in progress): the top drive started
//! from rest to `--rpm` under its PI speed controller, wall friction from
//! the soft string's contact forces (static `--static-ratio` × the case's
//! rotational factor up to `--static-speed`, kinetic the case's above),
//! viscous fluid damping `--damping` a metre, on a mesh of `--element` m,
//! integrated explicitly at the stable step. Writes the time series, the
//! along-string torque envelope, a summary and plots.

use super::{case_model_mesh, load_case, out_dir, without_nulls, write_file, write_streamed};
use crate::cli::SimulateArgs;
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series, Style};
use anyhow::Result;
use drillstring::dynamics::line::{explicit_step, Friction, NodeLoads, State};
use drillstring::dynamics::string_chain::string_chains;
use drillstring::dynamics::top_drive::TopDrive;
use drillstring::soft_string::{LoadCase, SoftStringModel};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use std::io::{IsTerminal, Write};

pub fn run(a: &SimulateArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    for (v, name) in [(a.duration, "duration"), (a.rpm, "rpm"), (a.output_step, "output-step"), (a.static_ratio, "static-ratio")] {
        if !(v.is_finite() && v > 0.0) {
            anyhow::bail!("--{name} must be a positive number, got {v}");
        }
    }
    if a.static_ratio < 1.0 {
        anyhow::bail!("--static-ratio must be at least 1 (static friction is not below kinetic), got {}", a.static_ratio);
    }
    if !(a.element.is_finite() && a.element >= 0.5 && a.damping.is_finite() && a.damping >= 0.0) {
        anyhow::bail!("--element must be at least 0.5 m and --damping non-negative");
    }
    case_model_mesh(&case)?;
    // The dynamics' own mesh: elements of --element m, tool joints smeared
    // (a 0.5 m joint as its own element would set a 50 µs stable step).
    let options = drillstring::mesh::MeshOptions { step: a.element, joint_nodes: false };
    let mesh = drillstring::mesh::Mesh::build(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, case.bit_depth, &options)
        .map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let chains = string_chains(&mesh).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let model = SoftStringModel::new(&mesh, &case.soft).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let soft = model.solve(&LoadCase::rotate_off_bottom(a.rpm)).map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    let n = chains.torsion.len();
    let line = chains.torsion.clone().with_top_node(a.top_drive_inertia, 0.0);
    let static_speed = a.static_speed / 60.0 * std::f64::consts::TAU;
    let friction: Vec<Friction> = (0..n)
        .map(|i| {
            let kinetic = mesh.elements[i].mu_rotational * soft.nodes[i + 1].wall_force_node * chains.contact_radius[i];
            Friction { node: i + 2, static_limit: a.static_ratio * kinetic, kinetic, threshold: static_speed, decay: 0.0 }
        })
        .collect();
    let set = a.rpm / 60.0 * std::f64::consts::TAU;
    let limit = a.torque_limit.unwrap_or(3.0 * soft.nodes[0].torque.abs().max(1e3));
    let mut td = TopDrive::stiff(a.top_drive_inertia, a.bandwidth, limit);
    let dt = line.stable_step();
    let steps = (a.duration / dt).ceil() as u64;
    let every = ((a.output_step / dt).round() as u64).max(1);
    let bar = if std::io::stderr().is_terminal() && !a.output.json {
        let pb = ProgressBar::new(steps);
        pb.set_style(ProgressStyle::with_template("{bar:40} {msg} {eta}").expect("valid template"));
        Some(pb)
    } else {
        None
    };
    let mut s = State::at_rest(&line);
    let mut external = vec![0.0; n + 1];
    // Fluid damping a metre, lumped at the string's nodes (none on the top drive).
    let damping: Vec<f64> =
        std::iter::once(0.0).chain((0..n).map(|i| a.damping * 0.5 * (line.length[i + 1] + line.length.get(i + 2).copied().unwrap_or(0.0)))).collect();
    let mut work = Vec::new();
    let mut rows: Vec<[f64; 5]> = Vec::new();
    let (mut t_min, mut t_max, mut t_sum) = (vec![f64::INFINITY; n + 1], vec![f64::NEG_INFINITY; n + 1], vec![0.0; n + 1]);
    let mut samples = 0usize;
    let started = std::time::Instant::now();
    for k in 0..steps {
        external[0] = td.torque(set, s.v[0], dt);
        explicit_step(&line, &mut s, dt, 0.0, &NodeLoads { external: &external, damping: &damping, friction: &friction }, &mut work);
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
    write_streamed(&a.output.out.join("simulate.csv"), |w| {
        writeln!(w, "time_s,top_rpm,bit_rpm,surface_torque_n_m,motor_torque_n_m")?;
        for r in &rows {
            writeln!(w, "{},{},{},{},{}", cell(r[0], 4), cell(r[1], 3), cell(r[2], 3), cell(r[3], 1), cell(r[4], 1))?;
        }
        Ok(())
    })?;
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
        "case": case.title, "model": "torsional chain, rotating off bottom", "integrator": "explicit (semi-implicit Euler)",
        "elements": n, "step_s": dt, "duration_s": a.duration, "wall_s": wall, "real_time_factor": factor,
        "set_rpm": a.rpm, "soft_string_torque_n_m": soft.nodes[0].torque,
        "second_half": {"bit_rpm_min": bmin, "bit_rpm_max": bmax, "bit_rpm_mean": bmean, "stick_slip_index": index,
            "surface_torque_max_n_m": half.iter().map(|r| r[3]).fold(f64::NEG_INFINITY, f64::max),
            "surface_torque_min_n_m": half.iter().map(|r| r[3]).fold(f64::INFINITY, f64::min)},
    });
    write_file(&a.output.out.join("simulate.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    let d = Display::new(a.output.units);
    if !a.output.no_plots {
        let series = |col: usize, scale: &dyn Fn(f64) -> f64, label: &str, color: usize| Series {
            label: label.into(),
            points: rows.iter().map(|r| (r[0], scale(r[col]))).collect(),
            style: Style::Line,
            color,
        };
        let chart = |title: &str, y: String, s: Vec<Series>| Chart {
            title: title.into(),
            x_label: "time, s".into(),
            y_label: y,
            series: s,
            y_down: false,
            equal_axes: false,
        };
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
