//! Drilling on bottom with the reduced axial–torsional model
//! (`docs/dynamics.md`, "On bottom"): the string's axial and torsional
//! chains coupled at every node by the wall's Coulomb friction, split
//! between sliding and rotation by the node's own velocity, and at the bit
//! by a bit–rock law on a flat bottom or a regenerative cut (`bottom`).
//! The hook holds a constant tension (the string's
//! buoyed weight less the set WOB: a driller on the brake, or an
//! autodriller in WOB mode) and the top drive turns under its PI speed
//! controller. Integrated explicitly (semi-implicit Euler) at the stable
//! step of both chains and the rock, or implicitly (generalised-α,
//! Wilson-θ) at a set step with the rock's push linearised into the
//! tridiagonal system and the friction lagged (`Stepping`).

use super::bit_rock::BitLaw;
use super::bottom::{check_contact, Bottom, RockContact};
use super::line::{explicit_step, Friction, GeneralisedAlpha, ImplicitScheme, Line, NodeLoads, NodeSpring, State, WilsonTheta};
use super::string_chain::{string_chains, StringChains};
use super::top_drive::TopDrive;
use crate::error::ModelError;
use crate::mesh::Mesh;
use crate::soft_string::SoftStringResult;
use std::f64::consts::TAU;

/// Sweeps of the steady WOB's fixed point (the drag's share is small).
const STEADY_SWEEPS: usize = 20;

/// The wall's contact at a string node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeContact {
    /// Normal force, N (the soft string's, for the operation).
    pub normal: f64,
    /// Axial and rotational friction factors.
    pub mu_axial: f64,
    /// Rotational friction factor.
    pub mu_rotational: f64,
    /// Contact radius, m.
    pub radius: f64,
}

/// The string, its contacts, the bit and the damping of a drilling run.
#[derive(Debug, Clone, PartialEq)]
pub struct Drilling {
    /// The string's chains (node 0 below the surface, the bit last).
    pub chains: StringChains,
    /// The wall's contact at each chain node.
    pub contacts: Vec<NodeContact>,
    /// The bit–rock law.
    pub bit: BitLaw,
    /// Rock stiffness, damping and wall friction.
    pub parameters: DrillingParameters,
}

/// The rig's set points and actuators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controls {
    /// Top-drive set speed, rev/min.
    pub rpm: f64,
    /// Set weight on bit, N: the hook holds the string's buoyed weight less this.
    pub wob: f64,
    /// The top drive (inertia, controller, torque limit).
    pub top_drive: TopDrive,
    /// Mass of the hook and top drive moving with the string, kg (its
    /// weight is read in the hookload; the hook holds the string itself).
    pub hook_mass: f64,
    /// The bit's speed at the start, as a share of the set speed below it
    /// (the perturbation of the steady state that shows whether it is
    /// stable; 0 for none).
    pub perturbation: f64,
    /// How the run steps in time.
    pub stepping: Stepping,
}

/// How an on-bottom run steps in time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stepping {
    /// Semi-implicit Euler at the stable step of the chains and the rock.
    Explicit,
    /// Generalised-α with spectral radius `rho_inf` at `step` s.
    GeneralisedAlpha {
        /// Time step, s.
        step: f64,
        /// Spectral radius at infinite frequency, 0–1.
        rho_inf: f64,
    },
    /// Wilson-θ at `step` s.
    WilsonTheta {
        /// Time step, s.
        step: f64,
        /// θ (≥ 1.37 for unconditional stability).
        theta: f64,
    },
}

impl Stepping {
    /// The schemes for the axial and the torsional chain (None: explicit),
    /// started from zero accelerations (the steady state), and the step.
    fn schemes(&self, axial: (&Line, &State), torsion: (&Line, &State), stable: f64) -> (f64, Option<[Box<dyn ImplicitScheme>; 2]>) {
        let still = |line: &Line| vec![0.0; line.len()];
        let started = |mut s: Box<dyn ImplicitScheme>, line: &Line| {
            s.start_from(&still(line));
            s
        };
        match *self {
            Stepping::Explicit => (stable, None),
            Stepping::GeneralisedAlpha { step, rho_inf } => (
                step,
                Some([
                    started(Box::new(GeneralisedAlpha::new(axial.0, axial.1, rho_inf)), axial.0),
                    started(Box::new(GeneralisedAlpha::new(torsion.0, torsion.1, rho_inf)), torsion.0),
                ]),
            ),
            Stepping::WilsonTheta { step, theta } => (
                step,
                Some([
                    started(Box::new(WilsonTheta::new(axial.0, axial.1, theta)), axial.0),
                    started(Box::new(WilsonTheta::new(torsion.0, torsion.1, theta)), torsion.0),
                ]),
            ),
        }
    }
}

/// One written sample of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub time: f64,
    /// Hookload as the rig reads it: the tension at the top of the string
    /// plus the hook's weight, N.
    pub hookload: f64,
    /// Torque at the top of the string, N·m.
    pub surface_torque: f64,
    /// Weight on bit, N.
    pub wob: f64,
    /// Torque on bit, N·m.
    pub bit_torque: f64,
    /// Top-drive speed, rev/min.
    pub top_rpm: f64,
    /// Bit speed, rev/min.
    pub bit_rpm: f64,
    /// Bit axial speed, m/s (down-hole positive).
    pub bit_speed: f64,
    /// Hole drilled since the start, m.
    pub drilled: f64,
    /// The bit's axial displacement since the start, m (down-hole positive).
    pub bit_displacement: f64,
}

/// Statistics of the second half of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunStats {
    /// Stick-slip index (max − min)/(2 mean) of the bit's speed.
    pub stick_slip_index: f64,
    /// Lowest and highest bit speed, rev/min.
    pub bit_rpm_min: f64,
    /// Highest bit speed, rev/min.
    pub bit_rpm_max: f64,
    /// Mean, standard deviation, lowest and highest WOB, N.
    pub wob_mean: f64,
    /// Standard deviation of WOB, N.
    pub wob_std: f64,
    /// Lowest WOB, N.
    pub wob_min: f64,
    /// Highest WOB, N.
    pub wob_max: f64,
    /// Share of the samples with the bit off the bottom (bit bounce).
    pub off_bottom_share: f64,
    /// Mean surface torque, N·m.
    pub surface_torque_mean: f64,
    /// Mean hookload (with the hook's weight), N.
    pub hookload_mean: f64,
    /// Mean friction torque (surface less bit torque, seed 004's), N·m.
    pub friction_torque_mean: f64,
    /// Mean rate of penetration, m/s.
    pub rop_mean: f64,
}

/// Along-string extremes and means over the second half of a run, at the
/// written samples: per chain node, the tension (N) and torque (N·m) in the
/// element above it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Envelope {
    /// MD of each node, m.
    pub md: Vec<f64>,
    /// Lowest, highest and mean tension, N.
    pub tension_min: Vec<f64>,
    /// Highest tension, N.
    pub tension_max: Vec<f64>,
    /// Mean tension, N.
    pub tension_mean: Vec<f64>,
    /// Lowest torque, N·m.
    pub torque_min: Vec<f64>,
    /// Highest torque, N·m.
    pub torque_max: Vec<f64>,
    /// Mean torque, N·m.
    pub torque_mean: Vec<f64>,
}

impl Envelope {
    fn new(md: &[f64]) -> Envelope {
        let n = md.len();
        Envelope {
            md: md.to_vec(),
            tension_min: vec![f64::INFINITY; n],
            tension_max: vec![f64::NEG_INFINITY; n],
            tension_mean: vec![0.0; n],
            torque_min: vec![f64::INFINITY; n],
            torque_max: vec![f64::NEG_INFINITY; n],
            torque_mean: vec![0.0; n],
        }
    }

    /// Adds one state (axial and torsional chains with their top nodes).
    fn add(&mut self, axial: &Line, a: &State, torsion: &Line, t: &State) {
        for i in 0..self.md.len() {
            let (f, m) = (-axial.element_force(&a.u, 0.0, i + 1), torsion.element_force(&t.u, 0.0, i + 1));
            self.tension_min[i] = self.tension_min[i].min(f);
            self.tension_max[i] = self.tension_max[i].max(f);
            self.tension_mean[i] += f;
            self.torque_min[i] = self.torque_min[i].min(m);
            self.torque_max[i] = self.torque_max[i].max(m);
            self.torque_mean[i] += m;
        }
    }

    /// Turns the sums of `count` states into means.
    fn finish(&mut self, count: usize) {
        let c = count.max(1) as f64;
        self.tension_mean.iter_mut().chain(self.torque_mean.iter_mut()).for_each(|v| *v /= c);
    }
}

/// A run's samples, statistics and cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Written samples.
    pub samples: Vec<Sample>,
    /// Along-string envelope over the second half.
    pub envelope: Envelope,
    /// Statistics over the second half.
    pub stats: RunStats,
    /// Integration step, s.
    pub step: f64,
}

/// The on-bottom model's parameters besides the string and the bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrillingParameters {
    /// How the bit meets the rock: a rock spring, or the regenerative cut.
    pub rock: RockContact,
    /// Viscous damping of axial motion per metre of string, N·s/m².
    pub axial_damping: f64,
    /// Viscous damping of rotation per metre of string, N·m·s/m.
    pub torsional_damping: f64,
    /// Static over kinetic friction at the wall.
    pub static_ratio: f64,
    /// Sliding speed up to which the wall's static friction holds, m/s.
    pub static_speed: f64,
}

impl Drilling {
    /// The string of `mesh` drilling with `bit`, in chain elements of at
    /// least `min_length` m: the wall's normal force at each node the soft
    /// string's `soft` (solved on the same mesh for the same operation)
    /// summed over the mesh nodes lumped into it, friction factors of the
    /// hole there.
    pub fn on_mesh(mesh: &Mesh, soft: &SoftStringResult, bit: BitLaw, parameters: &DrillingParameters, min_length: f64) -> Result<Drilling, ModelError> {
        let chains = string_chains(mesh, min_length)?;
        if soft.nodes.len() != mesh.nodes.len() {
            return Err(ModelError::Invalid {
                item: "drilling dynamics".into(),
                message: format!("the soft-string result has {} nodes, the mesh {}", soft.nodes.len(), mesh.nodes.len()),
            });
        }
        let wall: Vec<f64> = soft.nodes.iter().map(|n| n.wall_force_node).collect();
        // Friction factors of the mesh element above each chain node.
        let contacts = chains
            .lumped(&wall)
            .into_iter()
            .zip(&chains.mesh_node)
            .zip(&chains.contact_radius)
            .map(|((normal, &m), &radius)| {
                let e = &mesh.elements[m - 1];
                NodeContact { normal, mu_axial: e.mu_axial, mu_rotational: e.mu_rotational, radius }
            })
            .collect();
        Ok(Drilling { chains, contacts, bit, parameters: *parameters })
    }

    /// Checks the model's parameters.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |m: String| Err(ModelError::Invalid { item: "drilling dynamics".into(), message: m });
        self.bit.validate().or_else(bad)?;
        if self.contacts.len() != self.chains.torsion.len() {
            return bad(format!("{} contacts for {} nodes", self.contacts.len(), self.chains.torsion.len()));
        }
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        check_contact(&self.parameters.rock, &self.bit, "drilling dynamics")?;
        if !(ok(self.parameters.axial_damping) && ok(self.parameters.torsional_damping) && ok(self.parameters.static_speed)) {
            return bad("damping and static speed must be non-negative".into());
        }
        if !(self.parameters.static_ratio.is_finite() && self.parameters.static_ratio >= 1.0) {
            return bad(format!("static over kinetic wall friction must be at least 1, got {}", self.parameters.static_ratio));
        }
        if self.contacts.iter().any(|c| !(ok(c.normal) && ok(c.mu_axial) && ok(c.mu_rotational) && ok(c.radius))) {
            return bad("wall forces, friction factors and radii must be non-negative".into());
        }
        Ok(())
    }

    /// Integrates `duration` s from the steady state under `controls`,
    /// writing a sample every `output_step` s; `progress` is told the
    /// simulated time now and then.
    pub fn run(&self, controls: &Controls, duration: f64, output_step: f64, progress: &mut dyn FnMut(f64)) -> Result<Run, ModelError> {
        self.validate()?;
        let bad = |m: String| Err(ModelError::Invalid { item: "drilling run".into(), message: m });
        if !(duration.is_finite() && duration > 0.0 && output_step.is_finite() && output_step > 0.0) {
            return bad("duration and output step must be positive".into());
        }
        if !(controls.rpm.is_finite() && controls.rpm > 0.0 && controls.wob.is_finite() && controls.wob > 0.0) {
            return bad(format!("set speed and WOB must be positive, got {} rpm and {} N", controls.rpm, controls.wob));
        }
        let n = self.chains.torsion.len();
        let axial = self.chains.axial.clone().with_top_node(controls.hook_mass, 0.0);
        let torsion = self.chains.torsion.clone().with_top_node(controls.top_drive.inertia, 0.0);
        let omega = controls.rpm / 60.0 * TAU;
        let weight: f64 = self.chains.gravity.iter().sum();
        let hook_tension = weight - controls.wob;
        let mut a = State::at_rest(&axial);
        let mut t = State::at_rest(&torsion);
        let mut td = controls.top_drive;
        let tributary = |i: usize, line: &Line| 0.5 * (line.length[i] + line.length.get(i + 1).copied().unwrap_or(0.0));
        let axial_damping: Vec<f64> = (0..=n).map(|i| if i == 0 { 0.0 } else { self.parameters.axial_damping * tributary(i, &axial) }).collect();
        let torsional_damping: Vec<f64> = (0..=n).map(|i| if i == 0 { 0.0 } else { self.parameters.torsional_damping * tributary(i, &torsion) }).collect();
        // The steady state: every node turning at Ω and sinking at the ROP,
        // the string twisted by the bit torque, the wall's and the fluid's
        // below, and stretched by the weight below less the WOB and the
        // fluid's drag; the WOB is the set one less the whole drag (a fixed
        // point: the ROP depends on it).
        let drag: f64 = axial_damping.iter().sum();
        let rock = self.parameters.rock;
        let rate = |wob: f64| rock.steady_cut(&self.bit, wob, omega) * omega / TAU;
        let mut wob = controls.wob;
        for _ in 0..STEADY_SWEEPS {
            wob = (controls.wob - drag * rate(wob)).max(0.0);
        }
        let cut = rock.steady_cut(&self.bit, wob, omega);
        let rop = cut * omega / TAU;
        let wall_torque = |i: usize| self.contacts[i].mu_rotational * self.contacts[i].normal * self.contacts[i].radius;
        let surface_torque = rock.steady_torque(&self.bit, wob, omega) + (0..n).map(|i| wall_torque(i) + torsional_damping[i + 1] * omega).sum::<f64>();
        let (mut below_force, mut below_torque) = (weight - wob - drag * rop, surface_torque);
        for e in 1..=n {
            a.u[e] = a.u[e - 1] + below_force / axial.spring[e];
            t.u[e] = t.u[e - 1] - below_torque / torsion.spring[e];
            below_force -= self.chains.gravity[e - 1] - axial_damping[e] * rop;
            below_torque -= wall_torque(e - 1) + torsional_damping[e] * omega;
        }
        t.v.iter_mut().for_each(|v| *v = omega);
        t.v[n] = omega * (1.0 - controls.perturbation);
        a.v.iter_mut().for_each(|v| *v = rop);
        td.integral = surface_torque / td.ki.max(f64::MIN_POSITIVE);
        let mut bottom = Bottom::start(rock, a.u[n], t.u[n], cut, wob);
        let start_bottom = bottom.depth();
        let start_bit = a.u[n];
        let stable = axial.stable_step().min(torsion.stable_step()).min(rock.stable_step(&self.bit, axial.spring[n], axial.mass[n]));
        let (dt, mut implicit) = controls.stepping.schemes((&axial, &a), (&torsion, &t), stable);
        if !(dt.is_finite() && dt > 0.0) {
            return bad(format!("the time step must be positive, got {dt} s"));
        }
        let steps = (duration / dt).ceil() as u64;
        let every = ((output_step / dt).round() as u64).max(1);
        let mut axial_external: Vec<f64> = std::iter::once(-hook_tension).chain(self.chains.gravity.iter().copied()).collect();
        let mut torsion_external = vec![0.0; n + 1];
        // Friction acts at the nodes touching the wall, and at the bit (last).
        let still = Friction { node: 0, static_limit: 0.0, kinetic: 0.0, threshold: 0.0, decay: 0.0 };
        let mut touching: Vec<usize> = (0..n - 1).filter(|&i| self.contacts[i].normal > 0.0).collect();
        touching.push(n - 1);
        let axial_limit: Vec<f64> = touching.iter().map(|&i| self.contacts[i].mu_axial * self.contacts[i].normal).collect();
        let torque_limit: Vec<f64> = touching.iter().map(|&i| wall_torque(i)).collect();
        let radius: Vec<f64> = touching.iter().map(|&i| self.contacts[i].radius).collect();
        let mut axial_friction: Vec<Friction> = touching.iter().map(|&i| Friction { node: i + 2, ..still }).collect();
        let mut torsion_friction = axial_friction.clone();
        let bit_entry = touching.len() - 1;
        let ratio = self.parameters.static_ratio;
        let (mut work_a, mut work_t) = (Vec::new(), Vec::new());
        let mut axial_damping_now = axial_damping.clone();
        let mut samples = Vec::with_capacity((steps / every + 2) as usize);
        let gravity_bit = self.chains.gravity[n - 1];
        let hook_weight = controls.hook_mass * crate::GRAVITY;
        let mut envelope = Envelope::new(&self.chains.md);
        let mut enveloped = 0;
        for k in 0..steps {
            let rock = bottom.reaction(&self.bit, a.u[n], a.v[n], t.u[n], t.v[n]);
            let wob = rock.wob;
            // Explicitly the rock's push is a force at the old position;
            // implicitly a spring and a damper about it (W ≈ W₀ + k (u − u₀)
            // + c (v − v₀)), in the tridiagonal system.
            let lin = if implicit.is_some() { bottom.linearised(&self.bit, wob, a.u[n], a.v[n], t.u[n], t.v[n]) } else { Default::default() };
            let (stiffness, flats) = (lin.stiffness, lin.damping);
            let rock_spring = [NodeSpring { node: n + 1, stiffness, rest: a.u[n] - (wob - flats * a.v[n]) / stiffness.max(f64::MIN_POSITIVE), rate: lin.rate }];
            let springs: &[NodeSpring] = if stiffness > 0.0 { &rock_spring } else { &[] };
            axial_external[n] = gravity_bit - if stiffness > 0.0 { 0.0 } else { wob };
            axial_damping_now[n] = axial_damping[n] + if stiffness > 0.0 { flats } else { 0.0 };
            // The wall's friction, split by each node's sliding velocity.
            for (k, &i) in touching.iter().enumerate() {
                let (fa, ft) = split_friction(axial_limit[k], torque_limit[k], a.v[i + 1], t.v[i + 1] * radius[k], self.parameters.static_speed, ratio);
                axial_friction[k].static_limit = fa;
                axial_friction[k].kinetic = fa;
                torsion_friction[k].static_limit = ft;
                torsion_friction[k].kinetic = ft;
            }
            // The bit: its law's torque at the present weight, on top of the
            // wall's at the bit node (static up to the static sliding speed
            // at the bit's contact radius).
            let bit = &mut torsion_friction[bit_entry];
            bit.static_limit += rock.torque_static;
            bit.kinetic += rock.torque_kinetic;
            bit.threshold = self.parameters.static_speed / radius[bit_entry].max(1e-3);
            torsion_external[0] = td.torque(omega, t.v[0], dt);
            let bit_speed = t.v[n];
            let axial_loads = NodeLoads { external: &axial_external, damping: &axial_damping_now, friction: &axial_friction, springs };
            let torsion_loads = NodeLoads { external: &torsion_external, damping: &torsional_damping, friction: &torsion_friction, springs: &[] };
            match implicit.as_mut() {
                Some([sa, st]) => {
                    sa.step(&axial, &mut a, dt, 0.0, &axial_loads);
                    st.step(&torsion, &mut t, dt, 0.0, &torsion_loads);
                }
                None => {
                    explicit_step(&axial, &mut a, dt, 0.0, &axial_loads, &mut work_a);
                    explicit_step(&torsion, &mut t, dt, 0.0, &torsion_loads, &mut work_t);
                }
            }
            bottom.advance(&self.bit, wob, a.u[n], t.u[n], bit_speed, dt);
            if k % every == 0 || k + 1 == steps {
                let to_rpm = 60.0 / TAU;
                samples.push(Sample {
                    time: t.time,
                    hookload: -axial.element_force(&a.u, 0.0, 1) + self.chains.top_weight + hook_weight,
                    surface_torque: torsion.element_force(&t.u, 0.0, 1),
                    wob,
                    bit_torque: if t.v[n] == 0.0 { torsion.element_force(&t.u, 0.0, n).clamp(0.0, rock.torque_static) } else { rock.torque_kinetic },
                    top_rpm: t.v[0] * to_rpm,
                    bit_rpm: t.v[n] * to_rpm,
                    bit_speed: a.v[n],
                    drilled: bottom.depth() - start_bottom,
                    bit_displacement: a.u[n] - start_bit,
                });
                if t.time >= 0.5 * duration {
                    envelope.add(&axial, &a, &torsion, &t);
                    enveloped += 1;
                }
                progress(t.time);
            }
            if !(a.u[n].is_finite() && t.u[n].is_finite()) {
                return bad(format!("the integration blew up at {:.3} s (step {dt:.2e} s)", t.time));
            }
            // The implicit schemes lag the friction (kinetic, against the
            // last velocity), so they cannot hold a node at rest: a string
            // node turning back means stick-slip they do not represent.
            if implicit.is_some() {
                if let Some(i) = t.v.iter().position(|&v| v < 0.0) {
                    return bad(format!(
                        "at {:.3} s the string turned back at chain node {i} ({:.1} rpm): stick-slip, which the implicit schemes (friction lagged) do not represent; step it explicitly",
                        t.time,
                        t.v[i] * 60.0 / TAU
                    ));
                }
            }
        }
        let stats = RunStats::of(&samples, 0.5 * duration);
        envelope.finish(enveloped);
        Ok(Run { samples, envelope, stats, step: dt })
    }
}

/// The wall's friction at a node split by its sliding velocity: the axial
/// force and the torque (limits `axial` N and `torque` N·m at full share)
/// for axial speed `va` m/s and surface speed `vr` m/s; at or below
/// `static_speed` both at `ratio` × their full limits (static).
#[inline]
pub fn split_friction(axial: f64, torque: f64, va: f64, vr: f64, static_speed: f64, ratio: f64) -> (f64, f64) {
    let speed2 = va * va + vr * vr;
    if speed2 <= static_speed * static_speed {
        (ratio * axial, ratio * torque)
    } else {
        let inverse = 1.0 / speed2.sqrt();
        (axial * va.abs() * inverse, torque * vr.abs() * inverse)
    }
}

impl RunStats {
    /// The statistics of the samples from `from` s on.
    pub fn of(samples: &[Sample], from: f64) -> RunStats {
        let tail: Vec<&Sample> = samples.iter().filter(|s| s.time >= from).collect();
        let count = tail.len().max(1) as f64;
        let mean = |f: &dyn Fn(&Sample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / count;
        let (bit_rpm_min, bit_rpm_max) = tail.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| (lo.min(s.bit_rpm), hi.max(s.bit_rpm)));
        let bit_mean = mean(&|s| s.bit_rpm);
        let wob_mean = mean(&|s| s.wob);
        let wob_std = mean(&|s| (s.wob - wob_mean).powi(2)).sqrt();
        let (wob_min, wob_max) = tail.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| (lo.min(s.wob), hi.max(s.wob)));
        let span = tail.last().zip(tail.first()).map_or(0.0, |(l, f)| l.time - f.time);
        RunStats {
            stick_slip_index: if bit_mean > 0.0 { (bit_rpm_max - bit_rpm_min) / (2.0 * bit_mean) } else { f64::NAN },
            bit_rpm_min,
            bit_rpm_max,
            wob_mean,
            wob_std,
            wob_min,
            wob_max,
            off_bottom_share: tail.iter().filter(|s| s.wob <= 0.0).count() as f64 / count,
            surface_torque_mean: mean(&|s| s.surface_torque),
            hookload_mean: mean(&|s| s.hookload),
            friction_torque_mean: mean(&|s| s.surface_torque - s.bit_torque),
            rop_mean: if span > 0.0 { tail.last().zip(tail.first()).map_or(0.0, |(l, f)| (l.drilled - f.drilled) / span) } else { 0.0 },
        }
    }
}
