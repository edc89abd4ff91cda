//! Turning a march into the full report of a load case: node profiles,
//! buckling states and limits, stresses, per-joint wall forces, neutral
//! points, buckled intervals and lock-up statements.

use super::buckling::{self, BucklingLimits, BucklingState};
use super::march::{March, SoftStringModel};
use super::operation::LoadCase;
use super::result::{BuckledInterval, ConnectionCheck, JointForce, LockUp, LockUpCause, NodeResult, SoftStringResult, WorstPoint};
use super::stress::{self, NodeLoads, Section};
use crate::error::ModelError;
use wellpath::Vec3;

impl SoftStringModel<'_> {
    /// Full solve with profiles, buckling, joints, stresses and lock-up.
    pub fn solve(&self, load: &LoadCase) -> Result<SoftStringResult, ModelError> {
        load.validate()?;
        // March at the requested WOB first: when it is carried (the usual
        // case) that march is the result and no search is needed.
        let first = self.march(load, load.wob);
        let top = first.runaway.is_none().then(|| (first.tension[0], first.torque[0]));
        let (wob, locked, _) = self.deliverable_wob(load, self.options.friction, Some(top));
        let march = if wob == load.wob { first } else { self.march(load, wob) };
        let nodes = self.node_results(&march);
        let lockup = locked.then(|| self.lockup(load, wob, &march, &nodes));
        let mut carried = load.clone();
        carried.wob = wob;
        // A march that ran away is no equilibrium: its profile is kept (up to
        // the run-away) for inspection, but no maxima or stresses are claimed.
        let valid = march.runaway.is_none();
        Ok(SoftStringResult {
            valid,
            load: carried,
            top_tension_n: march.tension[0],
            hookload_n: march.tension[0] + self.options.block_weight,
            surface_torque_n_m: march.torque[0],
            neutral_points_md: neutral_points(&nodes),
            buckled: buckled_intervals(&nodes),
            lifted_off: runs(&nodes, |n| n.lifted_off.then_some(())).into_iter().map(|(top, bottom, ())| (top, bottom)).collect(),
            max_wall_force: nodes.iter().filter(|n| valid && n.wall_force_per_length.is_finite()).fold((0.0, 0.0), |a, n| {
                if n.wall_force_per_length > a.0 {
                    (n.wall_force_per_length, n.md)
                } else {
                    a
                }
            }),
            joints: self.joint_forces(&march),
            lockup,
            worst: if valid { self.worst_point(&nodes) } else { None },
            connection: if valid { self.connection_check(&nodes) } else { None },
            nodes,
        })
    }

    fn lockup(&self, load: &LoadCase, wob: f64, march: &March, nodes: &[NodeResult]) -> LockUp {
        let helical = nodes.iter().any(|n| n.buckling == BucklingState::Helical);
        let (md, cause) = match march.runaway {
            Some(i) => (self.mesh.nodes[i + 1].md, LockUpCause::Runaway),
            None => {
                let most_compressed = nodes
                    .iter()
                    .filter(|n| n.effective_tension.is_finite())
                    .fold((f64::INFINITY, 0.0), |a, n| if n.effective_tension < a.0 { (n.effective_tension, n.md) } else { a })
                    .1;
                (most_compressed, if helical { LockUpCause::Friction } else { LockUpCause::StringWeight })
            }
        };
        let what = match cause {
            LockUpCause::Runaway => format!("the compression of helically buckled pipe runs away at {md:.1} m MD"),
            LockUpCause::Friction => format!("friction of the compressed, buckled string takes the weight; the string locks at {md:.1} m MD"),
            LockUpCause::StringWeight => format!("the string's weight is too small (most compressed at {md:.1} m MD)"),
        };
        let hookload = march.tension[0] + self.options.block_weight;
        let push_n = (hookload.is_finite() && hookload < 0.0).then_some(-hookload);
        let push = push_n.map_or(String::new(), |p| format!("; the top would have to be pushed with {:.1} kN", p / 1e3));
        let message = if load.wob > 0.0 && wob > 0.0 {
            format!(
                "lock-up: {} cannot deliver the requested WOB of {:.1} kN; at most {:.1} kN reaches the bit with the hookload at zero: {what}",
                load.name,
                load.wob / 1e3,
                wob / 1e3
            )
        } else if load.wob > 0.0 {
            format!("lock-up: {} cannot deliver any of the requested {:.1} kN WOB, not even move the string down: {what}{push}", load.name, load.wob / 1e3)
        } else {
            format!("lock-up: {} cannot move the string down: {what}{push}", load.name)
        };
        LockUp { md, cause, requested_wob: load.wob, max_wob: wob, push: push_n, message }
    }

    fn node_results(&self, m: &March) -> Vec<NodeResult> {
        let mesh = self.mesh;
        let comps = &mesh.elements;
        let mut last_onset: Option<((usize, f64, Vec3, Vec3), buckling::Onset)> = None;
        let mut sections = buckling::SectionCache::default();
        (0..mesh.nodes.len())
            .map(|i| {
                let (ei_idx, end) = if i == 0 { (0, &self.report[0].0) } else { (i - 1, &self.report[i - 1].1) };
                let e = &comps[ei_idx];
                let node = &mesh.nodes[i];
                let tvd = node.position.tvd;
                let wall = if i == 0 { m.wall_top[0] } else { m.wall_bottom[i - 1] };
                let lumped = 0.5
                    * (if i > 0 { m.wall_bottom[i - 1] * comps[i - 1].length } else { 0.0 }
                        + if i < comps.len() { m.wall_top[i] * comps[i].length } else { 0.0 });
                let f = m.tension[i];
                let section = self.section(e);
                let (p_in, p_out) = (mesh.fluid.inside_pressure(tvd), mesh.fluid.annulus_pressure(tvd));
                // True force from the body's own pressure areas at the node.
                let f_true = section.true_force(f, p_in, p_out);
                let hot = if i == 0 { &self.prep[0].top } else { &self.prep[i - 1].bottom };
                let clearance = e.buckling_clearance(self.options.clearance);
                let t = mesh.nodes[end.node].tangent;
                let limits = if self.options.buckling {
                    // Along a straight run of one component the onset repeats.
                    let key = (e.component, clearance, t, end.kappa);
                    let sinusoidal = match last_onset {
                        Some((k, v)) if k == key => v,
                        _ => {
                            sections.get(e.component, e.ei, clearance, e.w_buoyed).onset_window(self.options.criteria, BucklingState::Sinusoidal, t, end.kappa)
                        }
                    };
                    last_onset = Some((key, sinusoidal));
                    let g = Vec3::DOWN.reject(t) * e.w_buoyed.max(0.0);
                    BucklingLimits {
                        sinusoidal: sinusoidal.load,
                        helical: hot.helical.load,
                        stable_window: sinusoidal.stable,
                        helical_stable_window: hot.helical.stable,
                        lift_off: buckling::lift_off(g, end.kappa),
                    }
                } else {
                    BucklingLimits::NONE
                };
                let state = if self.options.buckling { limits.state(f) } else { BucklingState::None };
                let loads = NodeLoads {
                    true_tension: f_true,
                    effective_tension: f,
                    torque: m.torque[i],
                    curvature: end.curvature,
                    lateral_load: hot.wall(f),
                    helix_clearance: (state == BucklingState::Helical).then_some(clearance),
                    inside_pressure: p_in,
                    outside_pressure: p_out,
                };
                NodeResult {
                    md: node.md,
                    tvd,
                    component: e.component,
                    effective_tension: f,
                    true_tension: f_true,
                    torque: m.torque[i],
                    wall_force_per_length: wall,
                    wall_force_node: lumped,
                    limits,
                    buckling: state,
                    lifted_off: -f > limits.lift_off,
                    stress: stress::stresses(&section, &loads),
                }
            })
            .collect()
    }

    fn section(&self, e: &crate::mesh::Element) -> Section {
        let c = &self.component(e.component);
        let standoff = c.spec.tool_joint.map(|tj| (tj.od - c.spec.od) / 2.0);
        Section {
            od: c.spec.od,
            id: c.spec.id,
            inertia: c.inertia,
            youngs_modulus: c.spec.material.youngs_modulus,
            yield_strength: c.spec.material.yield_strength,
            joints: standoff.zip(c.spec.joint_length).map(|(s, l)| (l / 2.0, s)),
        }
    }

    fn component(&self, i: usize) -> &crate::component::Component {
        &self.mesh.components[i]
    }

    fn joint_forces(&self, m: &March) -> Vec<JointForce> {
        let mut out: Vec<JointForce> = Vec::new();
        for (i, e) in self.mesh.elements.iter().enumerate() {
            let Some(j) = e.joint else { continue };
            let f = 0.5 * (m.wall_top[i] + m.wall_bottom[i]) * e.length;
            let (top, bottom) = (self.mesh.nodes[i].md, self.mesh.nodes[i + 1].md);
            match out.last_mut() {
                Some(last) if last.component == e.component && last.joint == j => {
                    last.wall_force += f;
                    last.bottom_md = bottom;
                }
                _ => out.push(JointForce { component: e.component, joint: j, top_md: top, bottom_md: bottom, wall_force: f }),
            }
        }
        out
    }

    fn connection_check(&self, nodes: &[NodeResult]) -> Option<ConnectionCheck> {
        // The most loaded node of each component with connections, then the
        // component whose make-up torque is the least margin over it.
        let mut worst: Vec<Option<&NodeResult>> = vec![None; self.mesh.components.len()];
        for n in nodes {
            let slot = &mut worst[n.component];
            if slot.is_none_or(|w| n.torque.abs() > w.torque.abs()) {
                *slot = Some(n);
            }
        }
        worst
            .into_iter()
            .enumerate()
            .filter_map(|(i, n)| Some((n?, self.component(i).connection?)))
            .min_by(|(a, ca), (b, cb)| (ca.make_up_torque / a.torque.abs()).total_cmp(&(cb.make_up_torque / b.torque.abs())))
            .map(|(n, c)| ConnectionCheck {
                md: n.md,
                component: self.component(n.component).spec.name.clone(),
                torque: n.torque.abs(),
                make_up_torque: c.make_up_torque,
                torsional_yield: c.torsional_yield,
                defaulted: c.defaulted,
            })
    }

    fn worst_point(&self, nodes: &[NodeResult]) -> Option<WorstPoint> {
        nodes.iter().filter(|n| n.stress.safety_factor.is_finite()).min_by(|a, b| a.stress.safety_factor.total_cmp(&b.stress.safety_factor)).map(|n| {
            WorstPoint {
                md: n.md,
                component: self.component(n.component).spec.name.clone(),
                safety_factor: n.stress.safety_factor,
                percent_yield: n.stress.percent_yield,
            }
        })
    }
}

/// Tension below which the string counts as neutral (round-off of an
/// unloaded horizontal section), N.
const NEUTRAL_BAND: f64 = 1.0;

/// MDs where the effective tension changes sign between values outside
/// ±[`NEUTRAL_BAND`]; a long near-zero stretch (rotating in a horizontal)
/// gives one point, where it is left.
fn neutral_points(nodes: &[NodeResult]) -> Vec<f64> {
    let mut out = Vec::new();
    let mut last: Option<(f64, f64)> = None;
    for n in nodes.iter().filter(|n| n.effective_tension.is_finite() && n.effective_tension.abs() > NEUTRAL_BAND) {
        let (md, f) = (n.md, n.effective_tension);
        if let Some((m0, f0)) = last {
            if f0.signum() != f.signum() {
                out.push(m0 + (md - m0) * f0 / (f0 - f));
            }
        }
        last = Some((md, f));
    }
    out
}

/// Runs of consecutive nodes with the same `Some(key)`: (top MD, bottom MD, key).
fn runs<K: PartialEq + Copy>(nodes: &[NodeResult], key: impl Fn(&NodeResult) -> Option<K>) -> Vec<(f64, f64, K)> {
    let mut out: Vec<(f64, f64, K)> = Vec::new();
    let mut open = false;
    for n in nodes {
        let k = key(n);
        match (k, out.last_mut()) {
            (Some(k), Some(last)) if open && last.2 == k => last.1 = n.md,
            (Some(k), _) => out.push((n.md, n.md, k)),
            (None, _) => {}
        }
        open = k.is_some();
    }
    out
}

fn buckled_intervals(nodes: &[NodeResult]) -> Vec<BuckledInterval> {
    runs(nodes, |n| (n.buckling != BucklingState::None).then_some(n.buckling))
        .into_iter()
        .map(|(top_md, bottom_md, state)| BuckledInterval { top_md, bottom_md, state })
        .collect()
}
