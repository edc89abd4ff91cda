//! Synthetic rig data for tests and demos: surface channels from the
//! soft-string model along a plan of rig states, with a known true WOB and
//! friction, noise, gaps and stick-slip stretches, and the truth beside them.

use super::rig_state::RigState;
use crate::error::ModelError;
use crate::fluid::Fluid;
use crate::hole::Hole;
use crate::mesh::{Mesh, MeshOptions};
use crate::soft_string::{LoadCase, SoftStringModel, SoftStringOptions};
use crate::string::DrillString;
use std::collections::HashMap;
use wellpath::Trajectory;

/// One step of the plan: a state held for a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// The state.
    pub state: RigState,
    /// How long, s.
    pub seconds: f64,
}

/// How the data are made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynthOptions {
    /// Sample interval, s.
    pub dt: f64,
    /// Travelling block, top drive and hook, N.
    pub block_weight: f64,
    /// Trip speed, m/s; reaming speed is a third of it.
    pub trip_speed: f64,
    /// Rate of penetration while drilling, m/s.
    pub rop: f64,
    /// Surface rotation while rotating, rev/min.
    pub rpm: f64,
    /// Flow while pumping, m³/s.
    pub flow: f64,
    /// True WOB while drilling: the mean and the amplitude of a slow swing (period 10 min), N.
    pub wob: (f64, f64),
    /// True torque on bit while rotary drilling, N·m.
    pub bit_torque: f64,
    /// Relative noise on hookload and torque (1 % = 0.01).
    pub noise: f64,
    /// Share of samples left empty (gaps).
    pub gaps: f64,
    /// Stick-slip while rotary drilling in [start, end) s: frequency Hz; the
    /// surface RPM swings ±25 % at it.
    pub stick_slip: Option<(f64, f64, f64)>,
    /// Seed of the noise.
    pub seed: u64,
    /// A downhole sub this far above the bit, m: its true tension while
    /// drilling is logged (the soft string's own true force there).
    pub sub_height: Option<f64>,
}

/// Channels (SI, NaN in gaps) and the truth, per sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Synthetic {
    /// Time, s.
    pub time: Vec<f64>,
    /// Bit depth, m.
    pub bit_depth: Vec<f64>,
    /// Hole depth, m.
    pub hole_depth: Vec<f64>,
    /// Hookload, N.
    pub hookload: Vec<f64>,
    /// Surface torque, N·m.
    pub torque: Vec<f64>,
    /// Surface rotation, rev/s.
    pub rpm: Vec<f64>,
    /// Flow in, m³/s.
    pub flow: Vec<f64>,
    /// True state.
    pub state: Vec<RigState>,
    /// True WOB, N (0 off bottom).
    pub wob: Vec<f64>,
    /// True stick-slip (the stretch's samples).
    pub stick_slip: Vec<bool>,
    /// The downhole sub's true tension while drilling, N (NaN elsewhere;
    /// empty without a sub).
    pub sub_tension: Vec<f64>,
}

/// Bit depths are modelled on a grid of this step, m (one model per step).
const DEPTH_GRID: f64 = 1.0;

/// Generates the plan's log from `bit_depth` m (the hole's bottom at
/// `hole_depth` m), with the model's friction (`options.friction` or the
/// hole's). Two passes: the kinematics of every sample (depths, speeds,
/// true WOB), then the model at each bit-depth key (1 m) once for all the
/// samples there.
#[allow(clippy::too_many_arguments)]
pub fn generate(
    traj: &dyn Trajectory,
    string: &DrillString,
    hole: &Hole,
    fluid: &Fluid,
    options: &SoftStringOptions,
    mut bit_depth: f64,
    mut hole_depth: f64,
    plan: &[Step],
    o: &SynthOptions,
) -> Result<Synthetic, ModelError> {
    let mut seed = o.seed;
    let mut uniform = move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = Synthetic::default();
    let mut t = 0.0;
    let rps = o.rpm / 60.0;
    let mut exact_depth = Vec::new();
    for step in plan {
        let n = (step.seconds / o.dt).round() as usize;
        for _ in 0..n {
            use RigState::*;
            let (speed, turning, pumping) = motion(step.state, o);
            bit_depth = (bit_depth + speed * o.dt).min(hole_depth).max(0.0);
            let drilling = matches!(step.state, RotaryDrilling | Sliding);
            if drilling {
                hole_depth = hole_depth.max(bit_depth + speed * o.dt);
                bit_depth = hole_depth;
            }
            let wob = if drilling { o.wob.0 + o.wob.1 * (std::f64::consts::TAU * t / 600.0).sin() } else { 0.0 };
            let slipping = drilling && turning && o.stick_slip.is_some_and(|(a, b, _)| (a..b).contains(&t));
            let rpm = if !turning {
                0.0
            } else if let (true, Some((_, _, f))) = (slipping, o.stick_slip) {
                rps * (1.0 + 0.25 * (std::f64::consts::TAU * f * t).sin())
            } else {
                rps
            };
            out.time.push(t);
            exact_depth.push(bit_depth);
            out.hole_depth.push(hole_depth);
            out.rpm.push(rpm);
            out.flow.push(if pumping { o.flow } else { 0.0 });
            out.state.push(step.state);
            out.wob.push(wob);
            out.stick_slip.push(slipping);
            t += o.dt;
        }
    }
    // The model, one bit-depth key at a time (its samples in time order).
    let n = out.time.len();
    let (mut hookload, mut torque) = (vec![0.0; n], vec![0.0; n]);
    let mut sub = vec![f64::NAN; if o.sub_height.is_some() { n } else { 0 }];
    let mut by_key: std::collections::BTreeMap<i64, Vec<usize>> = Default::default();
    for (k, &d) in exact_depth.iter().enumerate() {
        if out.state[k] == RigState::InSlips {
            hookload[k] = o.block_weight;
        } else {
            by_key.entry((d / DEPTH_GRID).round() as i64).or_default().push(k);
        }
    }
    for (key, samples) in by_key {
        let depth = (key as f64 * DEPTH_GRID).clamp(DEPTH_GRID, hole.depth());
        let mesh = Mesh::build(traj, string, hole, fluid, depth, &MeshOptions::default())?;
        let model = SoftStringModel::new(&mesh, options)?;
        let mut steady: HashMap<u8, (f64, f64)> = HashMap::new();
        // The sub's true force is linear in WOB over the short segment
        // below it: the model's own at two WOBs, per drilling state.
        let mut sub_line: HashMap<u8, (f64, f64)> = HashMap::new();
        for k in samples {
            let state = out.state[k];
            let drilling = matches!(state, RigState::RotaryDrilling | RigState::Sliding);
            let code = state.code() as u8;
            let v = match steady.get(&code) {
                Some(&v) if !drilling => v,
                _ => {
                    let s = model.summary(&load(state, out.wob[k], o))?;
                    let v = (s.hookload + o.block_weight, s.surface_torque);
                    if !drilling {
                        steady.insert(code, v);
                    }
                    v
                }
            };
            (hookload[k], torque[k]) = v;
            if let (Some(h), true) = (o.sub_height, drilling) {
                let line = match sub_line.get(&code) {
                    Some(&l) => l,
                    None => {
                        let at = |wob: f64| -> Result<f64, ModelError> { Ok(true_force_at(&model.solve(&load(state, wob, o))?, h)) };
                        let (f0, f1) = (at(0.0)?, at(200e3)?);
                        let l = (f0, (f1 - f0) / 200e3);
                        sub_line.insert(code, l);
                        l
                    }
                };
                sub[k] = line.0 + line.1 * out.wob[k];
            }
        }
    }
    out.sub_tension = sub;
    for k in 0..n {
        let gap = uniform() < o.gaps;
        let noisy = |v: f64, u: f64| if gap { f64::NAN } else { v * (1.0 + o.noise * (2.0 * u - 1.0)) };
        out.bit_depth.push(if gap { f64::NAN } else { exact_depth[k] });
        let (u1, u2) = (uniform(), uniform());
        out.hookload.push(noisy(hookload[k], u1));
        out.torque.push(noisy(torque[k], u2));
    }
    Ok(out)
}

/// (axial speed m/s, rotating, pumping) of a state.
fn motion(state: RigState, o: &SynthOptions) -> (f64, bool, bool) {
    use RigState::*;
    match state {
        TrippingIn => (o.trip_speed, false, false),
        TrippingOut => (-o.trip_speed, false, false),
        Reaming => (o.trip_speed / 3.0, true, true),
        BackReaming => (-o.trip_speed / 3.0, true, true),
        RotaryDrilling => (o.rop, true, true),
        Sliding => (o.rop, false, true),
        RotatingOffBottom => (0.0, true, true),
        Circulating => (0.0, false, true),
        InSlips | Idle | Unknown => (0.0, false, false),
    }
}

/// The model's operation for a sample in `state` with true WOB `wob` N.
fn load(state: RigState, wob: f64, o: &SynthOptions) -> LoadCase {
    use RigState::*;
    match state {
        TrippingIn => LoadCase::trip_in(o.trip_speed),
        TrippingOut => LoadCase::trip_out(o.trip_speed),
        Reaming => LoadCase::reaming(o.rpm, o.trip_speed / 3.0),
        BackReaming => LoadCase::back_reaming(o.rpm, o.trip_speed / 3.0),
        RotaryDrilling => LoadCase::rotary_drilling(wob, o.bit_torque, o.rpm, o.rop),
        Sliding => LoadCase::slide_drilling(wob, o.bit_torque, o.rop),
        RotatingOffBottom => LoadCase::rotate_off_bottom(o.rpm),
        _ => LoadCase::static_case(),
    }
}

/// The true axial force `height` m above the bit in a solved string,
/// interpolated between the nodes around it.
fn true_force_at(r: &crate::soft_string::SoftStringResult, height: f64) -> f64 {
    let bit = r.nodes.last().map_or(0.0, |n| n.md);
    let at = bit - height;
    let k = r.nodes.partition_point(|n| n.md < at).clamp(1, r.nodes.len().max(2) - 1);
    let (a, b) = (&r.nodes[k - 1], &r.nodes[k]);
    let s = if b.md > a.md { ((at - a.md) / (b.md - a.md)).clamp(0.0, 1.0) } else { 0.0 };
    a.true_tension + s * (b.true_tension - a.true_tension)
}
