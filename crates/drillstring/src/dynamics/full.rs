//! The full model: the reduced axial and torsional chains together with
//! the lateral beam of the stiff string in time (`docs/dynamics.md`, "Full
//! model"). Every lateral step (implicit generalised-α on the banded
//! system, the beam module's `LateralStepper`: two offsets and two slopes a
//! node in the hole's rotation-minimising frame, bending and geometric
//! stiffness, the penalty wall, the tangential friction of rotating pipe)
//! runs under the chains' present tension and each node's rotation share of
//! its sliding velocity; between lateral steps the chains run explicitly at
//! their stable step with the wall's normal forces of the last lateral step
//! as the Coulomb friction's load, split between axial and rotation by each
//! node's own velocity (static above kinetic below a sliding speed).
//! Off bottom: the block still or moving at a set speed, the top drive
//! under its PI controller from rest. On bottom: the hook, a mass on the
//! string's top, slacked off from the hanging weight to that less the set
//! WOB and held there, the bit on a rock spring with a bit–rock law, the
//! bottom deepening at the law's rate of penetration.

use super::bit_rock::BitLaw;
use super::block::BlockProfile;
use super::bottom::{Bottom, RockContact};
use super::drilling::{split_friction, RunStats, Sample};
use super::fatigue::{rainflow, SnCurve};
use super::line::{explicit_step, Friction, NodeLoads, State};
use super::string_chain::{string_chains, StringChains};
use super::top_drive::TopDrive;
use crate::beam::{reference_frequency, LateralOptions, LateralProblem, LateralStepper, StiffStringModel, Tangential};
use crate::error::ModelError;
use crate::mesh::Mesh;
use std::f64::consts::TAU;

/// Damping, friction and steps of the full model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullParameters {
    /// Viscous damping of axial motion per metre of string, N·s/m².
    pub axial_damping: f64,
    /// Viscous damping of rotation per metre of string, N·m·s/m.
    pub torsional_damping: f64,
    /// Mass-proportional damping of the lateral motion, as a share of
    /// critical for the first bending mode of a 30 m span.
    pub lateral_damping_ratio: f64,
    /// Spectral radius ρ∞ of the lateral generalised-α at infinite
    /// frequency (0 annihilates the wall's stiff contact modes in one
    /// step; 1 keeps them undamped). [`LATERAL_RHO_INF`] is the default.
    pub lateral_rho_inf: f64,
    /// Static over kinetic wall friction.
    pub static_ratio: f64,
    /// Sliding speed up to which the static friction holds, m/s.
    pub static_speed: f64,
    /// Step of the lateral integration, s.
    pub lateral_step: f64,
    /// The S–N curve of the pipe's fatigue (on the bending stress range).
    pub sn_curve: SnCurve,
}

/// The lateral integration's ρ∞: 0. The wall's penalty makes a node on
/// it ring at ω ≈ √(k/m), 10⁴–10⁵ rad/s, ω Δt ≫ 1 at 5 ms; with ρ∞ = 0.5
/// half of each such ringing survived a step and a node creeping onto the
/// wall rang on it at MN (pipe moving axially: a pick-up stalled on step
/// halvings). ρ∞ = 0 damps those in a step and keeps second order for the
/// bending modes of interest (ω Δt ≪ 1); docs/dynamics.md.
pub const LATERAL_RHO_INF: f64 = 0.0;

/// Residual tolerance of a lateral step's Newton solve, relative to the
/// largest nodal load (10⁻⁶: a step's force error far below any friction
/// or wall force; 10⁻⁷ cost a tenth more iterations for the same runs to
/// 10⁻⁵).
pub const LATERAL_STEP_TOLERANCE: f64 = 1e-6;

/// Fatigue of a beam element over the second half of a run: the bending
/// stress at a point of the pipe's outer fibre turning with it,
/// σ = (M₁ cos φ + M₂ sin φ)/Z (φ the pipe's rotation, Z = I/c),
/// rainflow-counted, Miner's damage on the S–N curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeFatigue {
    /// MD of the element's middle, m.
    pub md: f64,
    /// Largest stress range counted, Pa.
    pub largest_range: f64,
    /// Miner's damage over the counted time.
    pub damage: f64,
    /// Life at that damage rate, s (infinite without damage).
    pub life: f64,
}

/// A node's stress history reduced to its reversals (peaks and valleys)
/// as it comes.
struct Reversals {
    points: Vec<f64>,
    last: f64,
    direction: f64,
}

impl Reversals {
    fn new() -> Reversals {
        Reversals { points: Vec::new(), last: f64::NAN, direction: 0.0 }
    }

    fn push(&mut self, v: f64) {
        if self.last.is_nan() {
            self.points.push(v);
        } else {
            let step = v - self.last;
            if step != 0.0 {
                if self.direction * step < 0.0 {
                    self.points.push(self.last);
                }
                self.direction = step.signum();
            }
        }
        self.last = v;
    }

    fn finish(mut self) -> Vec<f64> {
        if !self.last.is_nan() {
            self.points.push(self.last);
        }
        self.points
    }
}

/// The set points of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullControls {
    /// Top-drive set speed, rev/min.
    pub rpm: f64,
    /// The block's motion from the start (off bottom only; a zero speed
    /// holds it still).
    pub block: BlockProfile,
    /// The top drive.
    pub top_drive: TopDrive,
    /// The bit on bottom, or None for off bottom.
    pub on_bottom: Option<FullOnBottom>,
}

/// The bit on bottom: the hook (a mass on the string's top, free to move
/// along the hole) held by a line whose pull falls from the hanging
/// string's weight, from `delay` s on (the string rotating off bottom
/// first), to that weight less the set WOB over `ramp` s and stays there (a driller on the brake holding the weight, an autodriller
/// in WOB mode); the bit on a rock spring; the bottom, at first where the
/// hanging bit is, deepens at the law's rate of penetration while the bit
/// presses on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullOnBottom {
    /// The bit–rock law.
    pub bit: BitLaw,
    /// Set weight on bit, N.
    pub wob: f64,
    /// How the bit meets the rock: a rock spring, or the regenerative cut.
    pub rock: RockContact,
    /// Mass of the hook and top drive, kg.
    pub hook_mass: f64,
    /// Time from the start to the slack-off, s.
    pub delay: f64,
    /// Time over which the line's pull falls to its set value, s.
    pub ramp: f64,
}

impl FullOnBottom {
    fn validate(&self) -> Result<(), String> {
        self.bit.validate()?;
        self.rock.validate(&self.bit)?;
        let positive = |v: f64| v.is_finite() && v > 0.0;
        let time = |v: f64| v.is_finite() && v >= 0.0;
        if !(positive(self.wob) && positive(self.hook_mass) && time(self.ramp) && time(self.delay)) {
            return Err(format!(
                "WOB and hook mass must be positive, the delay and the ramp non-negative, got {} N, {} kg, {} s, {} s",
                self.wob, self.hook_mass, self.delay, self.ramp
            ));
        }
        Ok(())
    }
}

/// One written sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FullSample {
    /// Time, s.
    pub time: f64,
    /// Tension at the surface (the first chain element's and the weight
    /// lumped at the held top node), N; on bottom with the hook's weight
    /// (as the rig reads it).
    pub hookload: f64,
    /// Torque at the top of the string, N·m.
    pub surface_torque: f64,
    /// Top-drive and bit speeds, rev/min.
    pub top_rpm: f64,
    /// Bit speed, rev/min.
    pub bit_rpm: f64,
    /// Sum of the wall's normal forces, N.
    pub wall_force: f64,
    /// Weight on bit, N (0 off bottom).
    pub wob: f64,
    /// Torque on bit, N·m (0 off bottom).
    pub bit_torque: f64,
    /// Hole drilled since the start, m.
    pub drilled: f64,
    /// Bit axial speed, m/s (down-hole positive).
    pub bit_speed: f64,
    /// Largest offset of the pipe from the hole's axis over its clearance.
    pub largest_offset: f64,
    /// The bit's axial displacement since the start, m (down-hole positive).
    pub bit_displacement: f64,
    /// The lateral displacement from the hole's axis of the beam node next
    /// above the bit (the bit itself is held centred), m.
    pub near_bit_offset: f64,
}

/// A run's samples, the final wall forces and its cost.
#[derive(Debug, Clone, PartialEq)]
pub struct FullRun {
    /// Written samples.
    pub samples: Vec<FullSample>,
    /// MD of each beam node, m, and the wall's normal force there at the end, N.
    pub wall_force: Vec<(f64, f64)>,
    /// Chain step, s.
    pub chain_step: f64,
    /// Newton iterations of all lateral steps.
    pub lateral_iterations: usize,
    /// Fatigue of each beam element over the second half of the run.
    pub fatigue: Vec<NodeFatigue>,
}

impl FullRun {
    /// The drilling statistics (stick-slip index, WOB fluctuation, means)
    /// of the samples from `from` s on, as the reduced on-bottom model's.
    pub fn stats(&self, from: f64) -> RunStats {
        let samples: Vec<Sample> = self
            .samples
            .iter()
            .map(|s| Sample {
                time: s.time,
                hookload: s.hookload,
                surface_torque: s.surface_torque,
                wob: s.wob,
                bit_torque: s.bit_torque,
                top_rpm: s.top_rpm,
                bit_rpm: s.bit_rpm,
                bit_speed: s.bit_speed,
                drilled: s.drilled,
                bit_displacement: s.bit_displacement,
            })
            .collect();
        RunStats::of(&samples, from)
    }
}

/// The full model of a meshed string.
pub struct FullModel {
    /// The chains (elements of at least the given length).
    pub chains: StringChains,
    /// The beam ([`StiffStringModel::new`]'s nodes: the tool joints', the
    /// sections' boundaries, the stations and the even division between).
    pub beam: StiffStringModel,
    /// Axial and rotational friction factors at each chain node.
    pub mu: Vec<(f64, f64)>,
    /// Damping, friction and steps.
    pub parameters: FullParameters,
    /// Per beam node: the chain element it lies in (its tension) and the
    /// chain node nearest (its velocities, where its wall force goes).
    element_of: Vec<usize>,
    nearest: Vec<Option<usize>>,
    /// Rotational friction factor at each beam node.
    beam_mu_rotational: Vec<f64>,
}

/// Halvings of a lateral step whose Newton solve does not converge.
const STEP_HALVINGS: usize = 6;

/// Advances the lateral beam by `dt` s: one step, or, when its Newton
/// solve does not converge, two of half the length (down to
/// 2⁻STEP_HALVINGS of the step, which is then taken as it is). Returns the
/// Newton iterations.
fn advance(lateral: &mut LateralStepper, problem: &LateralProblem, dt: f64, tangential: &[Tangential], depth: usize) -> usize {
    let saved = lateral.state();
    let report = lateral.step(problem, dt, tangential);
    if report.converged || depth >= STEP_HALVINGS {
        return report.iterations;
    }
    lateral.restore(saved);
    advance(lateral, problem, 0.5 * dt, tangential, depth + 1) + advance(lateral, problem, 0.5 * dt, tangential, depth + 1)
}

impl FullModel {
    /// The full model of `mesh` laid on `traj`, chain elements at least
    /// `min_length` m.
    pub fn new(traj: &dyn wellpath::Trajectory, mesh: &Mesh, min_length: f64, parameters: &FullParameters) -> Result<FullModel, ModelError> {
        let chains = string_chains(mesh, min_length)?;
        let beam = StiffStringModel::new(traj, mesh)?;
        let top_md = mesh.nodes[0].md;
        let md = &chains.md;
        let (element_of, nearest) = beam
            .node_md()
            .iter()
            .map(|&m| {
                let e = md.partition_point(|&c| c < m).min(md.len() - 1);
                let above = if e == 0 { top_md } else { md[e - 1] };
                let near = if (md[e] - m).abs() <= (m - above).abs() { Some(e) } else { e.checked_sub(1) };
                (e, near)
            })
            .unzip();
        let mu = chains.mesh_node.iter().map(|&m| (mesh.elements[m - 1].mu_axial, mesh.elements[m - 1].mu_rotational)).collect();
        let beam_mu_rotational = beam.node_mu_rotational();
        Ok(FullModel { chains, beam, mu, parameters: *parameters, element_of, nearest, beam_mu_rotational })
    }

    /// Runs `duration` s from the string hanging still (the lateral beam in
    /// its static state under the hanging tension), writing a sample every
    /// `output_step` s.
    pub fn run(&self, controls: &FullControls, duration: f64, output_step: f64, progress: &mut dyn FnMut(f64)) -> Result<FullRun, ModelError> {
        self.run_observed(controls, duration, output_step, progress, &mut |_, _| {})
    }

    /// [`FullModel::run`], showing `observe` at every sample the time (s)
    /// and the axial speed of every chain node (m/s, down-hole positive;
    /// node 0 below the top) — what the surge and swab along the string
    /// are computed from.
    pub fn run_observed(
        &self,
        controls: &FullControls,
        duration: f64,
        output_step: f64,
        progress: &mut dyn FnMut(f64),
        observe: &mut dyn FnMut(f64, &[f64]),
    ) -> Result<FullRun, ModelError> {
        let p = &self.parameters;
        let bad = |m: String| Err(ModelError::Invalid { item: "full dynamics".into(), message: m });
        if !(duration > 0.0 && output_step > 0.0 && p.lateral_step > 0.0 && duration.is_finite() && p.lateral_step.is_finite()) {
            return bad("duration, output step and lateral step must be positive".into());
        }
        if !(0.0..=1.0).contains(&p.lateral_rho_inf) {
            return bad(format!("the lateral integration's spectral radius must be within 0 to 1, got {}", p.lateral_rho_inf));
        }
        if let Some(Err(m)) = controls.on_bottom.map(|b| b.validate()) {
            return bad(m);
        }
        let n = self.chains.axial.len();
        let axial = &self.chains.axial;
        let torsion = self.chains.torsion.clone().with_top_node(controls.top_drive.inertia, 0.0);
        let mut td = controls.top_drive;
        let omega = controls.rpm / 60.0 * TAU;
        let mut a = State::hanging(axial, &self.chains.gravity);
        let mut t = State::at_rest(&torsion);
        let tension_at_beam = |a: &State| -> Vec<f64> { self.element_of.iter().map(|&e| -axial.element_force(&a.u, a.top, e)).collect() };
        let radius = self.beam.node_contact_radius();
        let mass = self.beam.element_mass();
        let options = LateralOptions { tolerance: LATERAL_STEP_TOLERANCE, ..LateralOptions::default() };
        let still = vec![0.0; radius.len()];
        let hanging = self.beam.lateral_problem(&tension_at_beam(&a), &still);
        let rest = hanging.solve(None, &options);
        if !rest.converged {
            return bad(format!("the hanging string's lateral statics did not converge (residual {:.3e} N)", rest.residual));
        }
        let damping = 2.0 * p.lateral_damping_ratio * reference_frequency(&hanging, &mass);
        let mut lateral = LateralStepper::at_rest_in(&hanging, &rest, &mass, damping, p.lateral_rho_inf, &options).with_modified_newton();
        let mut wall_beam = lateral.wall_forces(&hanging);
        let last = n - 1;
        // On bottom the hook's mass on the top spring and the rock spring
        // under the bit's mass bound the explicit step too.
        let bottom_step = controls.on_bottom.map_or(f64::INFINITY, |b| {
            let hook = 2.0 / (axial.spring[0] / b.hook_mass).sqrt();
            (0.9 * hook).min(b.rock.stable_step(&b.bit, axial.spring[last], axial.mass[last]))
        });
        let dt = axial.stable_step().min(torsion.stable_step()).min(bottom_step);
        let substeps = ((p.lateral_step / dt).ceil() as usize).max(1);
        let dt = p.lateral_step / substeps as f64;
        let lateral_steps = (duration / p.lateral_step).ceil() as usize;
        let every = ((output_step / p.lateral_step).round() as usize).max(1);
        let tributary = |i: usize, l: &[f64]| 0.5 * (l[i] + l.get(i + 1).copied().unwrap_or(0.0));
        let axial_damping: Vec<f64> = (0..n).map(|i| p.axial_damping * tributary(i, &axial.length)).collect();
        let torsional_damping: Vec<f64> = (0..=n).map(|i| if i == 0 { 0.0 } else { p.torsional_damping * tributary(i, &torsion.length) }).collect();
        let mut axial_friction: Vec<Friction> = (0..n).map(|i| Friction { node: i + 1, static_limit: 0.0, kinetic: 0.0, threshold: 0.0, decay: 0.0 }).collect();
        let mut torsion_friction: Vec<Friction> = (0..n).map(|i| Friction { node: i + 2, ..axial_friction[i] }).collect();
        let mut torsion_external = vec![0.0; n + 1];
        let (mut work_a, mut work_t) = (Vec::new(), Vec::new());
        let mut samples = Vec::new();
        let mut iterations = 0;
        let (mut block, mut normal) = (0.0, vec![0.0; n]);
        // On bottom: the hook's speed, the line's pull at the start (the
        // hanging weight), the bottom under the hanging bit, the WOB.
        let weight: f64 = self.chains.gravity.iter().sum::<f64>() + self.chains.top_weight;
        let mut hook_speed = 0.0;
        let mut bottom = controls.on_bottom.map(|b| Bottom::start(b.rock, a.u[last], t.u[n], 0.0, 0.0));
        let start_bottom = a.u[last];
        let start_bit = a.u[last];
        let mut external = self.chains.gravity.clone();
        let (mut wob, mut bit_torque) = (0.0, 0.0);
        let bit_radius = self.chains.contact_radius[last].max(1e-3);
        let clearance: Vec<f64> = hanging.clearance.clone();
        let section = self.beam.element_section_modulus();
        // Each element turns with the chain node nearest its middle.
        let turning: Vec<Option<usize>> = (0..section.len()).map(|e| self.nearest[e].or(self.nearest[e + 1])).collect();
        let mut reversals: Vec<Reversals> = (0..section.len()).map(|_| Reversals::new()).collect();
        let counted_from = 0.5 * duration;
        for step in 0..lateral_steps {
            // The wall's normal forces of the last lateral step, at the chain nodes.
            normal.iter_mut().for_each(|v| *v = 0.0);
            for (j, f) in wall_beam.iter().enumerate() {
                if let Some(k) = self.nearest[j] {
                    normal[k] += f;
                }
            }
            for _ in 0..substeps {
                for i in 0..n {
                    let (mu_a, mu_r) = self.mu[i];
                    let r = self.chains.contact_radius[i];
                    let (fa, ft) = split_friction(mu_a * normal[i], mu_r * normal[i] * r, a.v[i], t.v[i + 1] * r, p.static_speed, p.static_ratio);
                    (axial_friction[i].static_limit, axial_friction[i].kinetic) = (fa, fa);
                    (torsion_friction[i].static_limit, torsion_friction[i].kinetic) = (ft, ft);
                }
                let bit_speed = t.v[n];
                match &controls.on_bottom {
                    None => block = controls.block.advance(block, a.time, dt),
                    Some(b) => {
                        // The hook: the string's pull down (with the weight
                        // lumped at the string's top node), the line's up.
                        let slacked = t.time - b.delay;
                        let share = if slacked < 0.0 {
                            0.0
                        } else if b.ramp > 0.0 {
                            (slacked / b.ramp).min(1.0)
                        } else {
                            1.0
                        };
                        let pull = weight - b.wob * share;
                        hook_speed += dt * (-axial.element_force(&a.u, a.top, 0) + self.chains.top_weight - pull) / b.hook_mass;
                        block += dt * hook_speed;
                        // The bit: the rock's push, and the law's torque on
                        // top of the wall's at the bit node (static up to
                        // the static sliding speed at the bit's radius).
                        let rock = bottom.as_ref().map_or_else(Default::default, |r| r.reaction(&b.bit, a.u[last], a.v[last], t.u[n], bit_speed));
                        wob = rock.wob;
                        external[last] = self.chains.gravity[last] - wob;
                        let f = &mut torsion_friction[last];
                        f.static_limit += rock.torque_static;
                        f.kinetic += rock.torque_kinetic;
                        f.threshold = p.static_speed / bit_radius;
                        bit_torque = if bit_speed == 0.0 { torsion.element_force(&t.u, 0.0, n).clamp(0.0, rock.torque_static) } else { rock.torque_kinetic };
                    }
                }
                explicit_step(
                    axial,
                    &mut a,
                    dt,
                    block,
                    &NodeLoads { external: &external, damping: &axial_damping, friction: &axial_friction, springs: &[] },
                    &mut work_a,
                );
                torsion_external[0] = td.torque(omega, t.v[0], dt);
                explicit_step(
                    &torsion,
                    &mut t,
                    dt,
                    0.0,
                    &NodeLoads { external: &torsion_external, damping: &torsional_damping, friction: &torsion_friction, springs: &[] },
                    &mut work_t,
                );
                if let (Some(b), Some(r)) = (&controls.on_bottom, bottom.as_mut()) {
                    r.advance(&b.bit, wob, a.u[last], t.u[n], bit_speed, dt);
                }
            }
            // The lateral step under the present tension, with the tangential
            // friction of rotating pipe against the contact's slip (implicit
            // in the step: the pipe rolling back round the wall does not slip).
            let tangential: Vec<Tangential> = self
                .nearest
                .iter()
                .zip(&radius)
                .zip(&self.beam_mu_rotational)
                .map(|((k, &r), &mu)| {
                    k.map_or(Tangential { mu: 0.0, surface_speed: 0.0, axial_speed: 0.0, static_speed: p.static_speed }, |k| Tangential {
                        mu,
                        surface_speed: t.v[k + 1] * r,
                        axial_speed: a.v[k],
                        static_speed: p.static_speed,
                    })
                })
                .collect();
            let problem = self.beam.lateral_problem(&tension_at_beam(&a), &still);
            iterations += advance(&mut lateral, &problem, p.lateral_step, &tangential, 0);
            wall_beam = lateral.wall_forces(&problem);
            if t.time >= counted_from {
                for (j, (m, z)) in lateral.moments(&problem).iter().zip(&section).enumerate() {
                    let phi = turning[j].map_or(0.0, |k| t.u[k + 1]);
                    reversals[j].push((m[0] * phi.cos() + m[1] * phi.sin()) / z);
                }
            }
            if step % every == 0 || step + 1 == lateral_steps {
                let offsets = lateral.offsets();
                let largest = offsets.iter().zip(&clearance).map(|(o, c)| if *c > 0.0 { o[0].hypot(o[1]) / c } else { 0.0 }).fold(0.0, f64::max);
                samples.push(FullSample {
                    time: t.time,
                    hookload: -axial.element_force(&a.u, a.top, 0) + self.chains.top_weight + controls.on_bottom.map_or(0.0, |b| b.hook_mass * crate::GRAVITY),
                    surface_torque: torsion.element_force(&t.u, 0.0, 1),
                    top_rpm: t.v[0] * 60.0 / TAU,
                    bit_rpm: t.v[n] * 60.0 / TAU,
                    wall_force: wall_beam.iter().sum(),
                    wob,
                    bit_torque,
                    drilled: bottom.as_ref().map_or(0.0, |r| r.depth() - start_bottom),
                    bit_speed: a.v[last],
                    largest_offset: largest,
                    bit_displacement: a.u[last] - start_bit,
                    near_bit_offset: offsets.len().checked_sub(2).map_or(0.0, |k| offsets[k][0].hypot(offsets[k][1])),
                });
                observe(t.time, &a.v);
                progress(t.time);
            }
            if !(a.u[n - 1].is_finite() && t.u[n].is_finite() && wall_beam.iter().all(|f| f.is_finite())) {
                return bad(format!("the integration blew up at {:.3} s", t.time));
            }
        }
        let counted = t.time - counted_from;
        let fatigue = self
            .beam
            .element_md()
            .into_iter()
            .zip(reversals)
            .map(|(md, r)| {
                let cycles = rainflow(&r.finish());
                let damage = p.sn_curve.damage(&cycles);
                let largest_range = cycles.iter().map(|c| c.range).fold(0.0, f64::max);
                NodeFatigue { md, largest_range, damage, life: if damage > 0.0 { counted / damage } else { f64::INFINITY } }
            })
            .collect();
        Ok(FullRun { samples, wall_force: self.beam.node_md().into_iter().zip(wall_beam).collect(), chain_step: dt, lateral_iterations: iterations, fatigue })
    }
}
