//! The integration from the bit to surface.
//!
//! With σ the distance up the string, each element solves
//! `dF/dσ = w (e_v·t) + μ_a w_c(F)` and `dM/dσ = μ_t r_c w_c(F)`, where
//! `w_c = |F κn + w (e_v − (e_v·t) t)| + w_buckled(F)`. Straight unbuckled
//! elements take the exact closed form; curved unbuckled ones Heun's
//! predictor–corrector (second order); elements where the pipe may be
//! helically buckled the trapezoidal rule solved by fixed-point iteration to
//! the tolerance, halved where that does not converge. Within an element the
//! geometry terms vary linearly between its ends.

use super::buckling::{self, BucklingLimits, BucklingState};
use super::operation::LoadCase;
use super::result::{BuckledInterval, JointForce, LockUp, LockUpCause, NodeResult, SoftStringResult, Summary, WorstPoint};
use super::stress::{self, Section};
use super::{FrictionOverride, SoftStringOptions};
use crate::error::ModelError;
use crate::mesh::Mesh;
use wellpath::Vec3;

/// Compression beyond which the march is taken to have run away (lock-up), N.
const RUNAWAY_FORCE: f64 = 1.0e9;
/// Deepest halving of a step that does not converge.
const MAX_HALVINGS: u32 = 8;

/// Geometry and loads at one end of an element: what the march reads.
#[derive(Debug, Clone, Copy)]
struct End {
    /// e_v · t.
    cos_inc: f64,
    /// With k = κn (1/m) and g = w (e_v − (e_v·t) t) (N/m), the unbuckled wall
    /// force is |F k + g| = √(F² k·k + 2F k·g + |g|²): these are k·k, 2 k·g, |g|.
    kk: f64,
    kg2: f64,
    g: f64,
    /// Helical onset compression, N.
    helical: f64,
}

impl End {
    /// Unbuckled wall force per length under tension `f`, N/m.
    #[inline]
    fn wall(&self, f: f64) -> f64 {
        (f * (f * self.kk + self.kg2) + self.g * self.g).max(0.0).sqrt()
    }

    fn lerp(a: &End, b: &End, s: f64) -> End {
        let l = |x: f64, y: f64| x + (y - x) * s;
        End { cos_inc: l(a.cos_inc, b.cos_inc), kk: l(a.kk, b.kk), kg2: l(a.kg2, b.kg2), g: l(a.g, b.g), helical: l(a.helical, b.helical) }
    }
}

/// What only the reports need at an end.
#[derive(Debug, Clone, Copy, PartialEq)]
struct EndReport {
    /// Node index and curvature vector of the end (for the sinusoidal onset,
    /// computed only when results are reported).
    node: usize,
    kappa: Vec3,
    curvature: f64,
}

/// The constants of one element the march needs, packed together (128 B).
#[derive(Debug, Clone, Copy)]
struct Prep {
    top: End,
    bottom: End,
    length: f64,
    w: f64,
    /// Clearance / (4 EI): helical wall force = coef · F², 1/(N·m).
    helix_coef: f64,
    contact_radius: f64,
    /// The hole's own friction factors here.
    mu_axial: f64,
    mu_rotational: f64,
    /// Inside casing (which factor of a friction override applies).
    cased: bool,
}

impl Prep {
    /// No curvature at either end: the unbuckled wall force does not depend
    /// on the tension and the step is exact.
    #[inline]
    fn straight(&self) -> bool {
        self.top.kk == 0.0 && self.bottom.kk == 0.0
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

/// One load case climbing from the bit: its tension, torque and friction split.
struct Climb {
    f: f64,
    torque: f64,
    omega: f64,
    v_a: f64,
    friction: Option<FrictionOverride>,
    /// Velocity split, cached for the contact radius it was computed for.
    radius: f64,
    axial_share: f64,
    torque_share: f64,
}

impl Climb {
    fn new(load: &LoadCase, wob: f64, friction: Option<FrictionOverride>) -> Self {
        Climb {
            f: -wob,
            torque: load.bit_torque,
            omega: load.rpm * std::f64::consts::TAU / 60.0,
            v_a: load.axial_speed,
            friction,
            radius: f64::NAN,
            axial_share: 0.0,
            torque_share: 0.0,
        }
    }

    /// Steps over element `p`; returns (w_c bottom, w_c top), or None on run-away.
    #[inline]
    fn advance(&mut self, model: &SoftStringModel<'_>, p: &Prep) -> Option<(f64, f64)> {
        if p.contact_radius != self.radius {
            self.radius = p.contact_radius;
            let v_t = self.omega * self.radius;
            let v = (self.v_a * self.v_a + v_t * v_t).sqrt();
            (self.axial_share, self.torque_share) = if v == 0.0 { (0.0, 0.0) } else { (self.v_a / v, v_t / v * self.radius) };
        }
        let (mu_a, mu_t) = match self.friction {
            Some(fr) => {
                let m = if p.cased { fr.cased } else { fr.open };
                (m, m)
            }
            None => (p.mu_axial, p.mu_rotational),
        };
        let fr = Friction { axial: mu_a * self.axial_share, torque_arm: mu_t * self.torque_share };
        let (f_t, wall_integral, wc_b, wc_t) = model.element(p, self.f, fr.axial)?;
        self.f = f_t;
        self.torque += fr.torque_arm * wall_integral;
        Some((wc_b, wc_t))
    }
}

/// Storage of a model, kept between models of a trip schedule so that each
/// depth does not allocate afresh.
#[derive(Default)]
pub struct ModelBuffers {
    prep: Vec<Prep>,
    report: Vec<(EndReport, EndReport)>,
}

/// A mesh prepared for repeated soft-string solves.
pub struct SoftStringModel<'a> {
    mesh: &'a Mesh,
    options: SoftStringOptions,
    /// Per-element constants, in element order.
    prep: Vec<Prep>,
    /// (top, bottom) report data per element.
    report: Vec<(EndReport, EndReport)>,
}

impl<'a> SoftStringModel<'a> {
    /// Precomputes the geometry terms and buckling limits of every element.
    pub fn new(mesh: &'a Mesh, options: &SoftStringOptions) -> Result<Self, ModelError> {
        Self::with_buffers(mesh, options, ModelBuffers::default())
    }

    /// As [`SoftStringModel::new`], reusing the storage of an earlier model
    /// (see [`SoftStringModel::into_buffers`]).
    pub fn with_buffers(mesh: &'a Mesh, options: &SoftStringOptions, buffers: ModelBuffers) -> Result<Self, ModelError> {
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
            let helical = if options.buckling {
                buckling::onset(options.criteria, BucklingState::Helical, e.ei, e.clearance, e.w_buoyed, t, kappa)
            } else {
                f64::INFINITY
            };
            let g = Vec3::DOWN.reject(t) * e.w_buoyed;
            let hot = End { cos_inc: Vec3::DOWN.dot(t), kk: kappa.dot(kappa), kg2: 2.0 * kappa.dot(g), g: g.norm(), helical };
            (hot, EndReport { node: i, kappa, curvature: kappa.norm() })
        };
        let ModelBuffers { mut prep, mut report } = buffers;
        prep.clear();
        report.clear();
        // The top end of an element is the bottom end of the one above when
        // the pipe and the curvature are the same on both sides of the node.
        let mut above: Option<(&crate::mesh::Element, End, EndReport)> = None;
        for (i, e) in mesh.elements.iter().enumerate() {
            let node = &mesh.nodes[i];
            let shared = above.filter(|(a, _, _)| a.component == e.component && a.clearance == e.clearance && node.curvature_above == node.curvature_below);
            let (top, top_r) = match shared {
                Some((_, end, report)) => (end, report),
                None => end(i, node.curvature_below, e),
            };
            let (bottom, bottom_r) = end(i + 1, mesh.nodes[i + 1].curvature_above, e);
            above = Some((e, bottom, bottom_r));
            prep.push(Prep {
                top,
                bottom,
                length: e.length,
                w: e.w_buoyed,
                helix_coef: buckling::helical_wall_coefficient(e.ei, e.clearance),
                contact_radius: e.contact_radius,
                mu_axial: e.mu_axial,
                mu_rotational: e.mu_rotational,
                cased: e.cased,
            });
            report.push((top_r, bottom_r));
        }
        Ok(SoftStringModel { mesh, options: *options, prep, report })
    }

    /// Gives back the model's storage for reuse.
    pub fn into_buffers(self) -> ModelBuffers {
        ModelBuffers { prep: self.prep, report: self.report }
    }

    /// Replaces the friction factors (None: the hole's own) without
    /// recomputing geometry and buckling limits.
    pub fn set_friction(&mut self, friction: Option<FrictionOverride>) {
        self.options.friction = friction;
    }

    /// Wall force per length and dF/dσ at an end under tension `f`: the
    /// unbuckled force plus, where helically buckled, Mitchell's r F²/(4EI).
    #[inline]
    fn rates(&self, end: &End, f: f64, w: f64, helix_coef: f64, axial: f64) -> (f64, f64) {
        let mut wc = end.wall(f);
        if self.options.buckling && f < -end.helical {
            wc += helix_coef * f * f;
        }
        (w * end.cos_inc + axial * wc, wc)
    }

    /// One element from its bottom tension `f_b`: the closed form on a
    /// straight unbuckled element, Heun on a curved unbuckled one, the
    /// iterated trapezoidal step where the pipe may be helically buckled.
    #[inline]
    fn element(&self, p: &Prep, f_b: f64, axial: f64) -> Option<(f64, f64, f64, f64)> {
        let buckling = self.options.buckling;
        if p.straight() {
            let (wc_b, wc_t) = (p.bottom.g, p.top.g);
            let wall = 0.5 * p.length * (wc_b + wc_t);
            let f_t = f_b + 0.5 * p.length * p.w * (p.top.cos_inc + p.bottom.cos_inc) + axial * wall;
            if !buckling || (f_b >= -p.bottom.helical && f_t >= -p.top.helical) {
                return Some((f_t, wall, wc_b, wc_t));
            }
        }
        let (d_b, wc_b) = self.rates(&p.bottom, f_b, p.w, p.helix_coef, axial);
        let f_pred = f_b + p.length * d_b;
        if !buckling || (f_b >= -p.bottom.helical && f_pred >= -p.top.helical) {
            let (d_t, wc_t) = self.rates(&p.top, f_pred, p.w, p.helix_coef, axial);
            let f_t = f_b + 0.5 * p.length * (d_b + d_t);
            if !buckling || f_t >= -p.top.helical {
                return Some((f_t, 0.5 * p.length * (wc_b + wc_t), wc_b, wc_t));
            }
        }
        self.step(f_b, &p.bottom, &p.top, p.length, p.w, p.helix_coef, axial, 0)
    }

    /// One trapezoidal step over `length` from `bottom` up to `top`; halves
    /// itself where the fixed point does not converge. Returns
    /// (F_top, ∫w_c dσ, w_c at bottom, w_c at top), or None on runaway.
    #[allow(clippy::too_many_arguments)]
    fn step(&self, f_b: f64, bottom: &End, top: &End, length: f64, w: f64, helix_coef: f64, axial: f64, depth: u32) -> Option<(f64, f64, f64, f64)> {
        let (d_b, wc_b) = self.rates(bottom, f_b, w, helix_coef, axial);
        let mut f_t = f_b + length * d_b;
        let scale = f_b.abs() + w.abs() * length + 1.0;
        for _ in 0..self.options.max_iterations {
            let (d_t, wc_t) = self.rates(top, f_t, w, helix_coef, axial);
            let next = f_b + 0.5 * length * (d_b + d_t);
            if !next.is_finite() || next.abs() > RUNAWAY_FORCE {
                // The compression runs away: a smaller step cannot help.
                return None;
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
        let (f_m, i1, wc_b, _) = self.step(f_b, bottom, &mid, length / 2.0, w, helix_coef, axial, depth + 1)?;
        let (f_t, i2, _, wc_t) = self.step(f_m, &mid, top, length / 2.0, w, helix_coef, axial, depth + 1)?;
        Some((f_t, i1 + i2, wc_b, wc_t))
    }

    /// Marches from the bit to surface, reporting each element to `record`
    /// as (element, tension at its top, torque at its top, w_c bottom, w_c top).
    /// Returns the top tension and torque, or the element where the
    /// compression ran away.
    fn march_with(
        &self,
        load: &LoadCase,
        wob: f64,
        friction: Option<FrictionOverride>,
        mut record: impl FnMut(usize, f64, f64, f64, f64),
    ) -> Result<(f64, f64), usize> {
        let mut climb = Climb::new(load, wob, friction);
        for (i, p) in self.prep.iter().enumerate().rev() {
            let (wc_b, wc_t) = climb.advance(self, p).ok_or(i)?;
            record(i, climb.f, climb.torque, wc_b, wc_t);
        }
        Ok((climb.f, climb.torque))
    }

    /// Marches several cases up the string together (their chains are
    /// independent, so the processor overlaps them); None where a case ran away.
    fn march_together(&self, cases: &[(&LoadCase, f64, Option<FrictionOverride>)]) -> Vec<Option<(f64, f64)>> {
        let mut climbs: Vec<Option<Climb>> = cases.iter().map(|&(load, wob, fr)| Some(Climb::new(load, wob, fr))).collect();
        for p in self.prep.iter().rev() {
            for slot in climbs.iter_mut() {
                if let Some(c) = slot {
                    if c.advance(self, p).is_none() {
                        *slot = None;
                    }
                }
            }
        }
        climbs.into_iter().map(|c| c.map(|c| (c.f, c.torque))).collect()
    }

    fn march(&self, load: &LoadCase, wob: f64) -> March {
        let n = self.mesh.nodes.len();
        let m = self.mesh.elements.len();
        let mut march =
            March { tension: vec![f64::NAN; n], torque: vec![f64::NAN; n], wall_top: vec![f64::NAN; m], wall_bottom: vec![f64::NAN; m], runaway: None };
        march.tension[n - 1] = -wob;
        march.torque[n - 1] = load.bit_torque;
        let result = self.march_with(load, wob, self.options.friction, |i, f, t, wc_b, wc_t| {
            march.tension[i] = f;
            march.torque[i] = t;
            march.wall_bottom[i] = wc_b;
            march.wall_top[i] = wc_t;
        });
        march.runaway = result.err();
        march
    }

    /// Top tension and torque, or None when the compression runs away.
    fn top_at(&self, load: &LoadCase, wob: f64, friction: Option<FrictionOverride>) -> Option<(f64, f64)> {
        self.march_with(load, wob, friction, |_, _, _, _, _| {}).ok()
    }

    /// The WOB delivered with the top tension and torque it gives: the
    /// requested WOB, or (on lock-up) the largest that keeps the hookload
    /// non-negative, found by the Illinois variant of false position
    /// (bisection where the march runs away) to 1 N.
    /// `at_requested` is the march at the requested WOB when already done.
    fn deliverable_wob(
        &self,
        load: &LoadCase,
        friction: Option<FrictionOverride>,
        at_requested: Option<Option<(f64, f64)>>,
    ) -> (f64, bool, Option<(f64, f64)>) {
        let block = self.options.block_weight;
        let locked = |top: Option<(f64, f64)>| top.is_none_or(|(f, _)| f + block < 0.0);
        let top_hi = at_requested.unwrap_or_else(|| self.top_at(load, load.wob, friction));
        if !locked(top_hi) {
            return (load.wob, false, top_hi);
        }
        let top_lo = self.top_at(load, 0.0, friction);
        if locked(top_lo) || load.wob == 0.0 {
            return (0.0, true, top_lo);
        }
        let hook = |t: Option<(f64, f64)>| t.map(|(f, _)| f + block);
        let (mut lo, mut hi, mut best) = (0.0, load.wob, top_lo);
        let (mut h_lo, mut h_hi) = (hook(top_lo).unwrap_or(0.0), hook(top_hi));
        let mut side = 0i8;
        for _ in 0..200 {
            if hi - lo <= 1.0 {
                break;
            }
            let mid = match h_hi {
                Some(h) if h_lo > 0.0 => (lo + (hi - lo) * h_lo / (h_lo - h)).clamp(lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo)),
                _ => 0.5 * (lo + hi),
            };
            let top = self.top_at(load, mid, friction);
            if locked(top) {
                hi = mid;
                h_hi = hook(top);
                if side == -1 {
                    h_lo *= 0.5;
                }
                side = -1;
            } else {
                lo = mid;
                best = top;
                h_lo = hook(top).unwrap_or(0.0);
                if side == 1 {
                    h_hi = h_hi.map(|v| v * 0.5);
                }
                side = 1;
            }
        }
        (lo, true, best)
    }

    /// Hookload, torque and WOB only (for trip schedules).
    pub fn summary(&self, load: &LoadCase) -> Result<Summary, ModelError> {
        Ok(self.summaries(&[(load.clone(), self.options.friction)])?.remove(0))
    }

    /// Summaries of several load cases, each with its own friction factors,
    /// marched together.
    pub fn summaries(&self, cases: &[(LoadCase, Option<FrictionOverride>)]) -> Result<Vec<Summary>, ModelError> {
        for (load, fr) in cases {
            load.validate()?;
            if let Some(f) = fr {
                if !(f.cased.is_finite() && f.open.is_finite() && f.cased >= 0.0 && f.open >= 0.0) {
                    return Err(ModelError::Invalid { item: "friction factors".into(), message: "must be finite and non-negative".into() });
                }
            }
        }
        let first = self.march_together(&cases.iter().map(|(l, fr)| (l, l.wob, *fr)).collect::<Vec<_>>());
        Ok(cases
            .iter()
            .zip(first)
            .map(|((load, fr), top)| {
                let (wob, locked, top) = self.deliverable_wob(load, *fr, Some(top));
                let (top_tension, surface_torque) = top.unwrap_or((f64::NAN, f64::NAN));
                Summary { top_tension, hookload: top_tension + self.options.block_weight, surface_torque, wob, locked }
            })
            .collect())
    }

    /// Full solve with profiles, buckling, joints, stresses and lock-up.
    pub fn solve(&self, load: &LoadCase) -> Result<SoftStringResult, ModelError> {
        load.validate()?;
        let (wob, locked, _) = self.deliverable_wob(load, self.options.friction, None);
        let march = self.march(load, wob);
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
        let push =
            if hookload.is_finite() && hookload < 0.0 { format!("; the top would have to be pushed with {:.1} kN", -hookload / 1e3) } else { String::new() };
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
        LockUp { md, cause, requested_wob: load.wob, max_wob: wob, message }
    }

    fn node_results(&self, m: &March) -> Vec<NodeResult> {
        let mesh = self.mesh;
        let comps = &mesh.elements;
        let mut last_onset: Option<((usize, f64, Vec3, Vec3), f64)> = None;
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
                let f_true = f - (mesh.fluid.annulus_pressure(tvd) * e.area_outer - mesh.fluid.inside_pressure(tvd) * e.area_inner);
                let hot = if i == 0 { &self.prep[0].top } else { &self.prep[i - 1].bottom };
                let limits = if self.options.buckling {
                    let t = mesh.nodes[end.node].tangent;
                    // Along a straight run of one component the onset repeats.
                    let key = (e.component, e.clearance, t, end.kappa);
                    let sinusoidal = match last_onset {
                        Some((k, v)) if k == key => v,
                        _ => buckling::onset(self.options.criteria, BucklingState::Sinusoidal, e.ei, e.clearance, e.w_buoyed, t, end.kappa),
                    };
                    last_onset = Some((key, sinusoidal));
                    BucklingLimits { sinusoidal, helical: hot.helical }
                } else {
                    BucklingLimits::NONE
                };
                let state = if self.options.buckling { limits.state(f) } else { BucklingState::None };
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
                    limits,
                    buckling: state,
                    stress: stress::stresses(&section, f_true, f, m.torque[i], end.curvature, helix),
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
