//! The integration from the bit to surface.
//!
//! With σ the distance up the string, each element solves
//! `dF/dσ = w (e_v·t) + μ_a w_c(F)` and `dM/dσ = μ_t r_c w_c(F)`, where
//! `w_c = |F κn + w (e_v − (e_v·t) t)| + w_buckled(F)`, by the trapezoidal
//! rule (second order, implicit in F, solved by fixed-point iteration and
//! halved where that does not converge).

use super::buckling::{self, BucklingLimits, BucklingState};
use super::operation::LoadCase;
use super::result::{BuckledInterval, JointForce, LockUp, LockUpCause, NodeResult, SoftStringResult, Summary, WorstPoint};
use super::stress::{self, Section};
use super::SoftStringOptions;
use crate::error::ModelError;
use crate::mesh::Mesh;
use wellpath::Vec3;

/// Compression beyond which the march is taken to have run away (lock-up), N.
const RUNAWAY_FORCE: f64 = 1.0e9;
/// Deepest halving of a step that does not converge.
const MAX_HALVINGS: u32 = 16;

/// Geometry and loads at one end of an element.
#[derive(Debug, Clone, Copy)]
struct End {
    /// e_v · t.
    cos_inc: f64,
    /// Curvature vector, 1/m.
    kappa: Vec3,
    /// Buoyed weight across the hole, w (e_v − (e_v·t) t), N/m.
    lateral: Vec3,
    limits: BucklingLimits,
}

impl End {
    fn lerp(a: &End, b: &End, s: f64) -> End {
        End {
            cos_inc: a.cos_inc + (b.cos_inc - a.cos_inc) * s,
            kappa: a.kappa + (b.kappa - a.kappa) * s,
            lateral: a.lateral + (b.lateral - a.lateral) * s,
            limits: BucklingLimits {
                sinusoidal: a.limits.sinusoidal + (b.limits.sinusoidal - a.limits.sinusoidal) * s,
                helical: a.limits.helical + (b.limits.helical - a.limits.helical) * s,
            },
        }
    }
}

/// Friction split of one element for one load case.
#[derive(Debug, Clone, Copy)]
struct Friction {
    /// Signed axial friction factor (positive when pulling out).
    axial: f64,
    /// Rotational friction factor times the contact radius, m.
    torque_arm: f64,
}

/// Tension, torque and wall forces along the mesh.
struct March {
    tension: Vec<f64>,
    torque: Vec<f64>,
    wall_top: Vec<f64>,
    wall_bottom: Vec<f64>,
    /// Element where the compression ran away.
    runaway: Option<usize>,
}

/// A mesh prepared for repeated soft-string solves.
pub struct SoftStringModel<'a> {
    mesh: &'a Mesh,
    options: SoftStringOptions,
    /// (top, bottom) ends per element.
    ends: Vec<(End, End)>,
    mu: Vec<(f64, f64)>,
}

impl<'a> SoftStringModel<'a> {
    /// Precomputes the geometry terms and buckling limits of every element.
    pub fn new(mesh: &'a Mesh, options: &SoftStringOptions) -> Result<Self, ModelError> {
        if !(options.tolerance.is_finite() && options.tolerance > 0.0) || options.max_iterations == 0 {
            return Err(ModelError::Invalid { item: "soft-string options".into(), message: "tolerance must be positive and iterations at least 1".into() });
        }
        if !options.block_weight.is_finite() {
            return Err(ModelError::Invalid { item: "block weight".into(), message: "must be a finite number".into() });
        }
        if let Some(f) = options.friction {
            if !(f.cased.is_finite() && f.open.is_finite() && f.cased >= 0.0 && f.open >= 0.0) {
                return Err(ModelError::Invalid { item: "friction factors".into(), message: "must be finite and non-negative".into() });
            }
        }
        let end = |i: usize, kappa: Vec3, e: &crate::mesh::Element| {
            let t = mesh.nodes[i].tangent;
            let cos_inc = Vec3::DOWN.dot(t);
            let limits = if options.buckling {
                buckling::limits(options.criteria, e.ei, e.clearance, e.w_buoyed, t, kappa)
            } else {
                BucklingLimits::NONE
            };
            End { cos_inc, kappa, lateral: Vec3::DOWN.reject(t) * e.w_buoyed, limits }
        };
        let ends = mesh
            .elements
            .iter()
            .enumerate()
            .map(|(i, e)| (end(i, mesh.nodes[i].curvature_below, e), end(i + 1, mesh.nodes[i + 1].curvature_above, e)))
            .collect();
        let mut model = SoftStringModel { mesh, options: *options, ends, mu: Vec::new() };
        model.set_friction(options.friction);
        Ok(model)
    }

    /// Replaces the friction factors (None: the hole's own) without
    /// recomputing geometry and buckling limits.
    pub fn set_friction(&mut self, friction: Option<super::FrictionOverride>) {
        self.options.friction = friction;
        self.mu = self
            .mesh
            .elements
            .iter()
            .map(|e| match friction {
                Some(f) => {
                    let m = if e.cased { f.cased } else { f.open };
                    (m, m)
                }
                None => (e.mu_axial, e.mu_rotational),
            })
            .collect();
    }

    /// Wall force per length and dF/dσ at an end under tension `f`.
    fn rates(&self, end: &End, f: f64, w: f64, ei: f64, clearance: f64, axial: f64) -> (f64, f64) {
        let mut wc = (end.kappa * f + end.lateral).norm();
        if self.options.buckling {
            wc += buckling::extra_wall_force(end.limits.state(f), f, ei, clearance);
        }
        (w * end.cos_inc + axial * wc, wc)
    }

    /// One trapezoidal step over `length` from `bottom` up to `top`; halves
    /// itself where the fixed point does not converge. Returns
    /// (F_top, ∫w_c dσ, w_c at bottom, w_c at top), or None on runaway.
    #[allow(clippy::too_many_arguments)]
    fn step(&self, f_b: f64, bottom: &End, top: &End, length: f64, w: f64, ei: f64, clearance: f64, axial: f64, depth: u32) -> Option<(f64, f64, f64, f64)> {
        let (d_b, wc_b) = self.rates(bottom, f_b, w, ei, clearance, axial);
        let mut f_t = f_b + length * d_b;
        let scale = f_b.abs() + w.abs() * length + 1.0;
        for _ in 0..self.options.max_iterations {
            let (d_t, wc_t) = self.rates(top, f_t, w, ei, clearance, axial);
            let next = f_b + 0.5 * length * (d_b + d_t);
            if !next.is_finite() || next.abs() > RUNAWAY_FORCE {
                break;
            }
            // The wall force at the top is taken at the last iterate, which
            // differs from the converged tension by less than the tolerance.
            if (next - f_t).abs() <= self.options.tolerance * scale {
                return Some((next, 0.5 * length * (wc_b + wc_t), wc_b, wc_t));
            }
            f_t = next;
        }
        if depth >= MAX_HALVINGS {
            return None;
        }
        let mid = End::lerp(bottom, top, 0.5);
        let (f_m, i1, wc_b, _) = self.step(f_b, bottom, &mid, length / 2.0, w, ei, clearance, axial, depth + 1)?;
        let (f_t, i2, _, wc_t) = self.step(f_m, &mid, top, length / 2.0, w, ei, clearance, axial, depth + 1)?;
        Some((f_t, i1 + i2, wc_b, wc_t))
    }

    /// Marches from the bit to surface, reporting each element to `record`
    /// as (element, tension at its top, torque at its top, w_c bottom, w_c top).
    /// Returns the top tension and torque, or the element where the
    /// compression ran away.
    fn march_with(&self, load: &LoadCase, wob: f64, mut record: impl FnMut(usize, f64, f64, f64, f64)) -> Result<(f64, f64), usize> {
        let omega = load.rpm * std::f64::consts::TAU / 60.0;
        let (mut f, mut torque) = (-wob, load.bit_torque);
        for i in (0..self.mesh.elements.len()).rev() {
            let e = &self.mesh.elements[i];
            let (top, bottom) = &self.ends[i];
            let (mu_a, mu_t) = self.mu[i];
            let v_t = omega * e.contact_radius;
            let v = load.axial_speed.hypot(v_t);
            let fr = if v == 0.0 { Friction { axial: 0.0, torque_arm: 0.0 } } else { Friction { axial: mu_a * load.axial_speed / v, torque_arm: mu_t * v_t / v * e.contact_radius } };
            let (f_t, wall_integral, wc_b, wc_t) = self.step(f, bottom, top, e.length, e.w_buoyed, e.ei, e.clearance, fr.axial, 0).ok_or(i)?;
            f = f_t;
            torque += fr.torque_arm * wall_integral;
            record(i, f, torque, wc_b, wc_t);
        }
        Ok((f, torque))
    }

    fn march(&self, load: &LoadCase, wob: f64) -> March {
        let n = self.mesh.nodes.len();
        let m = self.mesh.elements.len();
        let mut march = March { tension: vec![f64::NAN; n], torque: vec![f64::NAN; n], wall_top: vec![f64::NAN; m], wall_bottom: vec![f64::NAN; m], runaway: None };
        march.tension[n - 1] = -wob;
        march.torque[n - 1] = load.bit_torque;
        let result = self.march_with(load, wob, |i, f, t, wc_b, wc_t| {
            march.tension[i] = f;
            march.torque[i] = t;
            march.wall_bottom[i] = wc_b;
            march.wall_top[i] = wc_t;
        });
        march.runaway = result.err();
        march
    }

    /// Top tension + block weight, or None when the compression runs away.
    fn hookload_at(&self, load: &LoadCase, wob: f64) -> Option<f64> {
        self.march_with(load, wob, |_, _, _, _, _| {}).ok().map(|(f, _)| f + self.options.block_weight)
    }

    /// The WOB delivered: the requested one, or (on lock-up) the largest that
    /// keeps the hookload non-negative, found by the Illinois variant of
    /// false position (bisection where the march runs away) to 1 N.
    fn deliverable_wob(&self, load: &LoadCase) -> (f64, bool) {
        let locked = |h: Option<f64>| h.is_none_or(|h| h < 0.0);
        let h_hi = self.hookload_at(load, load.wob);
        if !locked(h_hi) {
            return (load.wob, false);
        }
        let Some(mut h_lo) = self.hookload_at(load, 0.0).filter(|h| *h >= 0.0) else {
            return (0.0, true);
        };
        let (mut lo, mut hi, mut h_hi) = (0.0, load.wob, h_hi);
        let mut side = 0i8;
        for _ in 0..200 {
            if hi - lo <= 1.0 {
                break;
            }
            let mid = match h_hi {
                Some(h) if h_lo > 0.0 => (lo + (hi - lo) * h_lo / (h_lo - h)).clamp(lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo)),
                _ => 0.5 * (lo + hi),
            };
            let h = self.hookload_at(load, mid);
            if locked(h) {
                hi = mid;
                h_hi = h;
                if side == -1 {
                    h_lo *= 0.5;
                }
                side = -1;
            } else {
                lo = mid;
                h_lo = h.unwrap_or(0.0);
                if side == 1 {
                    h_hi = h_hi.map(|v| v * 0.5);
                }
                side = 1;
            }
        }
        (lo, true)
    }

    /// Hookload, torque and WOB only (for trip schedules).
    pub fn summary(&self, load: &LoadCase) -> Result<Summary, ModelError> {
        load.validate()?;
        let (wob, locked) = self.deliverable_wob(load);
        let (top_tension, surface_torque) = self.march_with(load, wob, |_, _, _, _, _| {}).unwrap_or((f64::NAN, f64::NAN));
        Ok(Summary { top_tension, hookload: top_tension + self.options.block_weight, surface_torque, wob, locked })
    }

    /// Full solve with profiles, buckling, joints, stresses and lock-up.
    pub fn solve(&self, load: &LoadCase) -> Result<SoftStringResult, ModelError> {
        load.validate()?;
        let (wob, locked) = self.deliverable_wob(load);
        let march = self.march(load, wob);
        let nodes = self.node_results(&march);
        let lockup = locked.then(|| self.lockup(load, wob, &march, &nodes));
        let mut carried = load.clone();
        carried.wob = wob;
        Ok(SoftStringResult {
            load: carried,
            top_tension_n: march.tension[0],
            hookload_n: march.tension[0] + self.options.block_weight,
            surface_torque_n_m: march.torque[0],
            neutral_points_md: neutral_points(&nodes),
            buckled: buckled_intervals(&nodes),
            max_wall_force: nodes.iter().filter(|n| n.wall_force_per_length.is_finite()).fold((0.0, 0.0), |a, n| if n.wall_force_per_length > a.0 { (n.wall_force_per_length, n.md) } else { a }),
            joints: self.joint_forces(&march),
            lockup,
            worst: self.worst_point(&nodes),
            nodes,
        })
    }

    fn lockup(&self, load: &LoadCase, wob: f64, march: &March, nodes: &[NodeResult]) -> LockUp {
        let helical = nodes.iter().any(|n| n.buckling == BucklingState::Helical);
        let (md, cause) = match march.runaway {
            Some(i) => (self.mesh.nodes[i + 1].md, LockUpCause::Runaway),
            None => {
                let most_compressed = nodes.iter().filter(|n| n.effective_tension.is_finite()).fold((f64::INFINITY, 0.0), |a, n| if n.effective_tension < a.0 { (n.effective_tension, n.md) } else { a }).1;
                (most_compressed, if helical { LockUpCause::Friction } else { LockUpCause::StringWeight })
            }
        };
        let what = match cause {
            LockUpCause::Runaway => format!("the compression of helically buckled pipe runs away at {md:.1} m MD"),
            LockUpCause::Friction => format!("friction of the compressed, buckled string takes the weight; the string locks at {md:.1} m MD"),
            LockUpCause::StringWeight => format!("the string's weight is too small (most compressed at {md:.1} m MD)"),
        };
        let message = if load.wob > 0.0 {
            format!("lock-up: {} cannot deliver the requested WOB of {:.1} kN; at most {:.1} kN reaches the bit with the hookload at zero: {what}", load.name, load.wob / 1e3, wob / 1e3)
        } else {
            format!("lock-up: {} cannot move the string down: {what}", load.name)
        };
        LockUp { md, cause, requested_wob: load.wob, max_wob: wob, message }
    }

    fn node_results(&self, m: &March) -> Vec<NodeResult> {
        let mesh = self.mesh;
        let comps = &mesh.elements;
        (0..mesh.nodes.len())
            .map(|i| {
                let (ei_idx, end) = if i == 0 { (0, &self.ends[0].0) } else { (i - 1, &self.ends[i - 1].1) };
                let e = &comps[ei_idx];
                let node = &mesh.nodes[i];
                let tvd = node.position.tvd;
                let wall = if i == 0 { m.wall_top[0] } else { m.wall_bottom[i - 1] };
                let lumped = 0.5 * (if i > 0 { m.wall_bottom[i - 1] * comps[i - 1].length } else { 0.0 } + if i < comps.len() { m.wall_top[i] * comps[i].length } else { 0.0 });
                let f = m.tension[i];
                let f_true = f - (mesh.fluid.annulus_pressure(tvd) * e.area_outer - mesh.fluid.inside_pressure(tvd) * e.area_inner);
                let state = if self.options.buckling { end.limits.state(f) } else { BucklingState::None };
                let section = self.section(e);
                let helix = (state == BucklingState::Helical).then_some(e.clearance);
                NodeResult {
                    md: node.md,
                    tvd,
                    component: e.component,
                    effective_tension: f,
                    true_tension: f_true,
                    torque: m.torque[i],
                    wall_force_per_length: wall,
                    wall_force_node: lumped,
                    limits: end.limits,
                    buckling: state,
                    stress: stress::stresses(&section, f_true, f, m.torque[i], end.kappa.norm(), helix),
                }
            })
            .collect()
    }

    fn section(&self, e: &crate::mesh::Element) -> Section {
        let c = &self.component(e.component);
        Section {
            od: c.spec.od,
            area: c.area_body,
            inertia: c.inertia,
            youngs_modulus: c.spec.material.youngs_modulus,
            yield_strength: c.spec.material.yield_strength,
            half_span: c.spec.tool_joint.and(c.spec.joint_length).map(|l| l / 2.0),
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

    fn worst_point(&self, nodes: &[NodeResult]) -> Option<WorstPoint> {
        nodes
            .iter()
            .filter(|n| n.stress.safety_factor.is_finite())
            .min_by(|a, b| a.stress.safety_factor.total_cmp(&b.stress.safety_factor))
            .map(|n| WorstPoint {
                md: n.md,
                component: self.component(n.component).spec.name.clone(),
                safety_factor: n.stress.safety_factor,
                percent_yield: n.stress.percent_yield,
            })
    }
}

fn neutral_points(nodes: &[NodeResult]) -> Vec<f64> {
    nodes
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0].effective_tension, w[1].effective_tension);
            if a.is_finite() && b.is_finite() && ((a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0)) {
                Some(w[0].md + (w[1].md - w[0].md) * a / (a - b))
            } else {
                None
            }
        })
        .collect()
}

fn buckled_intervals(nodes: &[NodeResult]) -> Vec<BuckledInterval> {
    let mut out: Vec<BuckledInterval> = Vec::new();
    for n in nodes {
        if n.buckling == BucklingState::None {
            continue;
        }
        match out.last_mut() {
            Some(last) if last.state == n.buckling && last.bottom_md_is_previous(nodes, n.md) => last.bottom_md = n.md,
            _ => out.push(BuckledInterval { top_md: n.md, bottom_md: n.md, state: n.buckling }),
        }
    }
    out
}

impl BuckledInterval {
    /// True when `md` is the node right after this interval's bottom.
    fn bottom_md_is_previous(&self, nodes: &[NodeResult], md: f64) -> bool {
        let i = nodes.partition_point(|n| n.md < md);
        i > 0 && nodes[i - 1].md == self.bottom_md
    }
}
