//! `drillstring simulate CASE --trip`: a stand pulled or run on the axial
//! chain (the block's stand profile at the top, the buoyed weight, the
//! wall's Coulomb friction from the soft string's trip wall forces, fluid
//! damping), with the surge or swab at the bit from every element's own
//! speed and the bottom-hole pressure (seed 002's static model at every
//! instant; `dynamics::trip_pressure`).

use super::drilling as shared;
use super::series::TimeSeries;
use super::simulate::progress_bar;
use super::{out_dir, without_nulls, write_file};
use crate::case::Case;
use crate::cli::SimulateArgs;
use crate::display::{cell, Display};
use crate::plot::{self, Chart, Series};
use crate::units::{parse, Quantity};
use anyhow::Result;
use drillstring::dynamics::block::BlockProfile;
use drillstring::dynamics::line::{explicit_step, Friction, NodeLoads, State};
use drillstring::dynamics::string_chain::string_chains;
use drillstring::dynamics::surge::Annulus;
use drillstring::dynamics::trip_pressure::{trip_pressure, PipeEnd, Segment};
use drillstring::mesh::Mesh;
use drillstring::soft_string::{LoadCase, SoftStringModel};
use serde_json::json;

/// The stand of the arguments (`--stand`, `--trip-speed`, `--trip-accel`)
/// as the block's profile, starting 1 s in; its length (m) and speed (m/s).
pub fn stand_profile(a: &SimulateArgs) -> Result<(BlockProfile, f64, f64)> {
    let stand = parse(&a.stand, Quantity::Length).map_err(|m| anyhow::anyhow!("--stand: {m}"))?;
    let speed = parse(&a.trip_speed, Quantity::Speed).map_err(|m| anyhow::anyhow!("--trip-speed: {m}"))?;
    if stand.is_nan() || stand <= 0.0 || speed.is_nan() || speed == 0.0 || a.trip_accel.is_nan() || a.trip_accel <= 0.0 {
        anyhow::bail!("--stand and --trip-accel must be positive and --trip-speed not zero");
    }
    Ok((BlockProfile::Stand { length: stand, speed, accel: a.trip_accel, start: 1.0 }, stand, speed))
}

pub fn run(a: &SimulateArgs, case: &Case, mesh: &Mesh) -> Result<()> {
    let (profile, stand, speed) = stand_profile(a)?;
    if a.viscosity_mpa_s.is_nan() || a.viscosity_mpa_s <= 0.0 {
        anyhow::bail!("--viscosity-mpa-s must be positive, got {}", a.viscosity_mpa_s);
    }
    let named = |e: drillstring::error::ModelError| anyhow::anyhow!("{}: {e}", case.file);
    let d_args = &a.dynamics;
    let chains = string_chains(mesh, shared::chain_length(d_args)).map_err(named)?;
    let load = if speed < 0.0 { LoadCase::trip_out(-speed) } else { LoadCase::trip_in(speed) };
    let soft = SoftStringModel::new(mesh, &case.soft).map_err(named)?.solve(&load).map_err(named)?;
    let n = chains.axial.len();
    let line = &chains.axial;
    let wall = chains.lumped(&soft.nodes.iter().map(|n| n.wall_force_node).collect::<Vec<_>>());
    let friction: Vec<Friction> = (0..n)
        .filter(|&i| wall[i] > 0.0)
        .map(|i| {
            let kinetic = mesh.elements[chains.mesh_node[i] - 1].mu_axial * wall[i];
            Friction { node: i + 1, static_limit: d_args.static_ratio * kinetic, kinetic, threshold: 0.0, decay: 0.0 }
        })
        .collect();
    // The annulus of each chain element (its first mesh element's pipe body
    // and hole; tool joints smeared, as seed 002 neglects them).
    let viscosity = a.viscosity_mpa_s * 1e-3;
    let mut first = 0;
    let segments: Vec<Segment> = chains
        .mesh_node
        .iter()
        .zip(&line.length)
        .map(|(&last, &length)| {
            let e = &mesh.elements[first];
            first = last;
            let od = (4.0 * e.area_outer / std::f64::consts::PI).sqrt();
            let bore = (4.0 * e.area_inner / std::f64::consts::PI).sqrt();
            Segment {
                length,
                annulus: Annulus { inner: od, outer: od + 2.0 * e.body_clearance.max(1e-3), density: case.fluid.annulus_density, viscosity },
                bore,
            }
        })
        .collect();
    let end = if a.open_end { PipeEnd::Open } else { PipeEnd::Closed };
    let mut s = State::hanging(line, &chains.gravity);
    let damping: Vec<f64> = (0..n).map(|i| d_args.axial_damping * 0.5 * (line.length[i] + line.length.get(i + 1).copied().unwrap_or(0.0))).collect();
    let dt = line.stable_step();
    let steps = (a.duration / dt).ceil() as u64;
    let every = ((a.output_step / dt).round() as u64).max(1);
    let bar = progress_bar(steps, a.output.json);
    let bit_tvd = mesh.nodes.last().map_or(0.0, |n| n.position.tvd);
    let hydrostatic = case.fluid.annulus_pressure(bit_tvd);
    let (mut block, mut work, mut rows) = (0.0, Vec::new(), Vec::<[f64; 6]>::new());
    let mut speeds = vec![0.0; n];
    let loads = NodeLoads { external: &chains.gravity, damping: &damping, friction: &friction, springs: &[] };
    let started = std::time::Instant::now();
    for k in 0..steps {
        let next = profile.advance(block, s.time, dt);
        explicit_step(line, &mut s, dt, next, &loads, &mut work);
        block = next;
        if k % every == 0 || k + 1 == steps {
            // Each element moves at the mean of its ends' speeds.
            for (e, v) in speeds.iter_mut().enumerate() {
                *v = 0.5 * (if e == 0 { profile.speed(s.time) } else { s.v[e - 1] } + s.v[e]);
            }
            let surge = trip_pressure(&segments, &speeds, end).surge;
            let hookload = -line.element_force(&s.u, s.top, 0) + chains.top_weight + case.soft.block_weight;
            rows.push([s.time, profile.speed(s.time), s.v[n - 1], hookload, surge, hydrostatic + surge]);
            if let Some(pb) = &bar {
                pb.set_position(k);
                pb.set_message(format!("{:.1} s simulated, {:.0}× real time", s.time, s.time / started.elapsed().as_secs_f64().max(1e-9)));
            }
        }
    }
    if let Some(pb) = bar {
        pb.finish_and_clear();
    }
    let wall_s = started.elapsed().as_secs_f64();
    let steady = trip_pressure(&segments, &vec![speed; n], end);
    out_dir(&a.output.out)?;
    let mut series = TimeSeries::new(&[("time_s", 4), ("block_speed_m_s", 5), ("bit_speed_m_s", 5), ("hookload_n", 1), ("surge_pa", 1), ("bhp_pa", 1)]);
    rows.iter().for_each(|r| series.push(r));
    series.write(&a.output.out, "simulate", a.arrow)?;
    let extreme = |col: usize, f: fn(f64, f64) -> f64, start: f64| rows.iter().map(|r| r[col]).fold(start, f);
    let emw = |p: f64| if bit_tvd > 0.0 { p / (drillstring::GRAVITY * bit_tvd) } else { f64::NAN };
    let (bhp_min, bhp_max) = (extreme(5, f64::min, f64::INFINITY), extreme(5, f64::max, f64::NEG_INFINITY));
    let summary = json!({
        "case": case.title, "model": "axial chain tripping a stand", "integrator": "explicit (semi-implicit Euler)",
        "elements": n, "step_s": dt, "duration_s": a.duration, "wall_s": wall_s, "real_time_factor": a.duration / wall_s.max(1e-9),
        "stand_m": stand, "trip_speed_m_s": speed, "pipe_end": if a.open_end { "open" } else { "closed" },
        "hydrostatic_bhp_pa": hydrostatic, "steady_surge_pa": steady.surge, "steady_annulus_share": steady.annulus_share,
        "surge_max_pa": extreme(4, f64::max, f64::NEG_INFINITY), "surge_min_pa": extreme(4, f64::min, f64::INFINITY),
        "bhp_min_pa": bhp_min, "bhp_max_pa": bhp_max, "emw_min_kg_m3": emw(bhp_min), "emw_max_kg_m3": emw(bhp_max),
        "hookload_min_n": extreme(3, f64::min, f64::INFINITY), "hookload_max_n": extreme(3, f64::max, f64::NEG_INFINITY),
    });
    write_file(&a.output.out.join("simulate.json"), &serde_json::to_string_pretty(&without_nulls(summary.clone()))?)?;
    let d = Display::new(a.output.units);
    if !a.output.no_plots {
        let series = |col: usize, scale: &dyn Fn(f64) -> f64, label: &str, color: usize| Series::line(&rows, |r| r[0], |r| scale(r[col]), label, color);
        let chart = Chart::time;
        let id = |v: f64| v;
        let kpa = |v: f64| v / 1e3;
        let force = |v: f64| d.force(v);
        plot::write_panels(
            &a.output.out.join("simulate_time"),
            &[
                chart("Block and bit speed", "speed, m/s (down-hole positive)".into(), vec![series(1, &id, "block", 0), series(2, &id, "bit", 1)]),
                chart("Hookload", format!("hookload, {}", d.force.0), vec![series(3, &force, "hookload", 2)]),
                chart("Bottom-hole pressure", "BHP, kPa".into(), vec![series(5, &kpa, "BHP", 3)]),
            ],
        )
        .map_err(|e| anyhow::anyhow!(e))?;
    }
    if a.output.json {
        outln!("{}", serde_json::to_string_pretty(&without_nulls(summary))?);
    } else {
        outln!(
            "{}: axial chain of {n} elements, a {} m stand at {} m/s ({} end), {} s simulated in {wall_s:.2} s",
            case.title,
            cell(stand, 2),
            cell(speed, 3),
            if a.open_end { "open" } else { "closed" },
            a.duration
        );
        outln!(
            "  steady surge {} kPa; surge {}…{} kPa; BHP {}…{} kPa (hydrostatic {}), EMW {}…{} kg/m³",
            cell(steady.surge / 1e3, 1),
            cell(extreme(4, f64::min, f64::INFINITY) / 1e3, 1),
            cell(extreme(4, f64::max, f64::NEG_INFINITY) / 1e3, 1),
            cell(bhp_min / 1e3, 1),
            cell(bhp_max / 1e3, 1),
            cell(hydrostatic / 1e3, 1),
            cell(emw(bhp_min), 1),
            cell(emw(bhp_max), 1)
        );
    }
    Ok(())
}
