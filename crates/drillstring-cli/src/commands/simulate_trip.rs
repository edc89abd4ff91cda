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
use drillstring::dynamics::string_chain::{string_chains, StringChains};
use drillstring::dynamics::surge::Annulus;
use drillstring::dynamics::trip_pressure::{trip_pressure, PipeEnd, Segment, TripPressure};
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
    let mut hydraulics = TripHydraulics::new(a, case, mesh, &chains)?;
    let mut s = State::hanging(line, &chains.gravity);
    let damping: Vec<f64> = (0..n).map(|i| d_args.axial_damping * 0.5 * (line.length[i] + line.length.get(i + 1).copied().unwrap_or(0.0))).collect();
    let dt = line.stable_step();
    let steps = (a.duration / dt).ceil() as u64;
    let every = ((a.output_step / dt).round() as u64).max(1);
    let bar = progress_bar(steps, a.output.json);
    let (mut block, mut work, mut rows) = (0.0, Vec::new(), Vec::<[f64; 6]>::new());
    let loads = NodeLoads { external: &chains.gravity, damping: &damping, friction: &friction, springs: &[] };
    let started = std::time::Instant::now();
    for k in 0..steps {
        let next = profile.advance(block, s.time, dt);
        explicit_step(line, &mut s, dt, next, &loads, &mut work);
        block = next;
        if k % every == 0 || k + 1 == steps {
            let surge = hydraulics.surge(profile.speed(s.time), &s.v);
            let hookload = -line.element_force(&s.u, s.top, 0) + chains.top_weight + case.soft.block_weight;
            rows.push([s.time, profile.speed(s.time), s.v[n - 1], hookload, surge, hydraulics.hydrostatic + surge]);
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
    out_dir(&a.output.out)?;
    let mut series = TimeSeries::new(&[("time_s", 4), ("block_speed_m_s", 5), ("bit_speed_m_s", 5), ("hookload_n", 1), ("surge_pa", 1), ("bhp_pa", 1)]);
    rows.iter().for_each(|r| series.push(r));
    series.write(&a.output.out, "simulate", a.arrow)?;
    let extreme = |col: usize, f: fn(f64, f64) -> f64, start: f64| rows.iter().map(|r| r[col]).fold(start, f);
    let pressure = hydraulics.summary(speed, rows.iter().map(|r| r[4]));
    let mut summary = json!({
        "case": case.title, "model": "axial chain tripping a stand", "integrator": "explicit (semi-implicit Euler)",
        "elements": n, "step_s": dt, "duration_s": a.duration, "wall_s": wall_s, "real_time_factor": a.duration / wall_s.max(1e-9),
        "stand_m": stand, "trip_speed_m_s": speed,
        "hookload_min_n": extreme(3, f64::min, f64::INFINITY), "hookload_max_n": extreme(3, f64::max, f64::NEG_INFINITY),
    });
    merge(&mut summary, &pressure);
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
        outln!("  {}", TripHydraulics::line(&pressure));
    }
    Ok(())
}

/// The surge and swab of a moving string (seed 002's static model at every
/// instant, `dynamics::trip_pressure`): each chain element's annulus — its
/// first mesh element's pipe body in the hole, tool joints smeared as seed
/// 002 neglects them — the pipe's end, and the hydrostatic pressure at the
/// bit.
pub(super) struct TripHydraulics {
    segments: Vec<Segment>,
    end: PipeEnd,
    /// Hydrostatic pressure of the annulus at the bit, Pa.
    pub hydrostatic: f64,
    /// True vertical depth of the bit, m.
    bit_tvd: f64,
    /// Each element's speed, m/s (scratch).
    speeds: Vec<f64>,
}

impl TripHydraulics {
    /// The hydraulics of `chains` on `mesh` with the arguments' viscosity
    /// and pipe end.
    pub fn new(a: &SimulateArgs, case: &Case, mesh: &Mesh, chains: &StringChains) -> Result<TripHydraulics> {
        if a.viscosity_mpa_s.is_nan() || a.viscosity_mpa_s <= 0.0 {
            anyhow::bail!("--viscosity-mpa-s must be positive, got {}", a.viscosity_mpa_s);
        }
        let viscosity = a.viscosity_mpa_s * 1e-3;
        let mut first = 0;
        let segments: Vec<Segment> = chains
            .mesh_node
            .iter()
            .zip(&chains.axial.length)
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
        let bit_tvd = mesh.nodes.last().map_or(0.0, |n| n.position.tvd);
        Ok(TripHydraulics {
            speeds: vec![0.0; segments.len()],
            segments,
            end: if a.open_end { PipeEnd::Open } else { PipeEnd::Closed },
            hydrostatic: case.fluid.annulus_pressure(bit_tvd),
            bit_tvd,
        })
    }

    /// The surge at the bit (Pa; negative: swab) with the top at
    /// `top_speed` and the chain's nodes at `node_speeds` (m/s, down-hole
    /// positive): each element at the mean of its ends' speeds.
    pub fn surge(&mut self, top_speed: f64, node_speeds: &[f64]) -> f64 {
        for (e, v) in self.speeds.iter_mut().enumerate() {
            *v = 0.5 * (if e == 0 { top_speed } else { node_speeds[e - 1] } + node_speeds[e]);
        }
        trip_pressure(&self.segments, &self.speeds, self.end).surge
    }

    /// The steady surge of the whole string moving at `speed` m/s.
    pub fn steady(&self, speed: f64) -> TripPressure {
        trip_pressure(&self.segments, &vec![speed; self.segments.len()], self.end)
    }

    /// The JSON fields of a trip at `speed` m/s whose surges (Pa) were
    /// `surges`: pipe end, hydrostatic and steady surge, the extremes of
    /// surge, bottom-hole pressure and its equivalent mud weight.
    pub fn summary(&self, speed: f64, surges: impl Iterator<Item = f64>) -> serde_json::Value {
        let (low, high) = surges.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p), hi.max(p)));
        let steady = self.steady(speed);
        let (bhp_min, bhp_max) = (self.hydrostatic + low, self.hydrostatic + high);
        let emw = |p: f64| if self.bit_tvd > 0.0 { p / (drillstring::GRAVITY * self.bit_tvd) } else { f64::NAN };
        json!({
            "pipe_end": match self.end { PipeEnd::Open => "open", PipeEnd::Closed => "closed" },
            "hydrostatic_bhp_pa": self.hydrostatic, "steady_surge_pa": steady.surge, "steady_annulus_share": steady.annulus_share,
            "surge_max_pa": high, "surge_min_pa": low,
            "bhp_min_pa": bhp_min, "bhp_max_pa": bhp_max, "emw_min_kg_m3": emw(bhp_min), "emw_max_kg_m3": emw(bhp_max),
        })
    }

    /// The summary's pressures as one line of text.
    pub fn line(summary: &serde_json::Value) -> String {
        let kpa = |k: &str| cell(summary[k].as_f64().unwrap_or(f64::NAN) / 1e3, 1);
        let emw = |k: &str| cell(summary[k].as_f64().unwrap_or(f64::NAN), 1);
        format!(
            "steady surge {} kPa; surge {}…{} kPa; BHP {}…{} kPa (hydrostatic {}), EMW {}…{} kg/m³",
            kpa("steady_surge_pa"),
            kpa("surge_min_pa"),
            kpa("surge_max_pa"),
            kpa("bhp_min_pa"),
            kpa("bhp_max_pa"),
            kpa("hydrostatic_bhp_pa"),
            emw("emw_min_kg_m3"),
            emw("emw_max_kg_m3")
        )
    }
}

/// Adds the fields of the object `extra` to the object `into`.
pub(super) fn merge(into: &mut serde_json::Value, extra: &serde_json::Value) {
    if let (Some(into), Some(extra)) = (into.as_object_mut(), extra.as_object()) {
        into.extend(extra.iter().map(|(k, v)| (k.clone(), v.clone())));
    }
}
