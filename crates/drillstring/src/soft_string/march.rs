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

use super::buckling::{self, BucklingState, Onset};
use super::operation::LoadCase;
use super::result::Summary;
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
pub(super) struct End {
    /// With k = κn (1/m) and g = w (e_v − (e_v·t) t) (N/m), the unbuckled wall
    /// force is |F k + g| = √(F² k·k + 2F k·g + |g|²): these are k·k, 2 k·g, |g|.
    pub(super) kk: f64,
    pub(super) kg2: f64,
    pub(super) g: f64,
    /// Helical onset, N, with its stable window (drop sections).
    pub(super) helical: Onset,
}

impl End {
    /// Unbuckled wall force per length under tension `f`, N/m.
    #[inline]
    pub(super) fn wall(&self, f: f64) -> f64 {
        (f * (f * self.kk + self.kg2) + self.g * self.g).max(0.0).sqrt()
    }

    fn lerp(a: &End, b: &End, s: f64) -> End {
        let l = |x: f64, y: f64| x + (y - x) * s;
        End {
            kk: l(a.kk, b.kk),
            kg2: l(a.kg2, b.kg2),
            g: l(a.g, b.g),
            helical: Onset {
                load: l(a.helical.load, b.helical.load),
                stable: (l(a.helical.stable.0, b.helical.stable.0), l(a.helical.stable.1, b.helical.stable.1)),
            },
        }
    }
}

/// What only the reports need at an end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct EndReport {
    /// Node index and curvature vector of the end (for the sinusoidal onset,
    /// computed only when results are reported).
    pub(super) node: usize,
    pub(super) kappa: Vec3,
    pub(super) curvature: f64,
}

/// The constants of one element the march needs, packed together (128 B).
#[derive(Debug, Clone, Copy)]
pub(super) struct Prep {
    pub(super) top: End,
    pub(super) bottom: End,
    pub(super) length: f64,
    pub(super) w: f64,
    /// ΔTVD / length: the weight term integrates exactly on any element
    /// (on minimum-curvature arcs the node positions are exact).
    pub(super) cos_mean: f64,
    /// Bending stiffness, N·m², and the clearance used for buckling, m.
    pub(super) ei: f64,
    pub(super) buckling_clearance: f64,
    pub(super) contact_radius: f64,
    /// The hole's own friction factors here.
    pub(super) mu_axial: f64,
    pub(super) mu_rotational: f64,
    /// Inside casing (which factor of a friction override applies).
    pub(super) cased: bool,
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
pub(super) struct March {
    pub(super) tension: Vec<f64>,
    pub(super) torque: Vec<f64>,
    pub(super) wall_top: Vec<f64>,
    pub(super) wall_bottom: Vec<f64>,
    /// Element where the compression ran away.
    pub(super) runaway: Option<usize>,
}

/// One load case climbing from the bit: its tension, torque and friction split.
struct Climb<'l> {
    f: f64,
    torque: f64,
    load: &'l LoadCase,
    friction: Option<FrictionOverride>,
    /// Velocity split, cached for the contact radius it was computed for.
    radius: f64,
    axial_share: f64,
    torque_share: f64,
}

impl<'l> Climb<'l> {
    fn new(load: &'l LoadCase, wob: f64, friction: Option<FrictionOverride>) -> Self {
        Climb { f: -wob, torque: load.bit_torque, load, friction, radius: f64::NAN, axial_share: 0.0, torque_share: 0.0 }
    }

    /// Steps over element `p`; returns (w_c bottom, w_c top), or None on run-away.
    #[inline]
    fn advance(&mut self, model: &SoftStringModel<'_>, p: &Prep) -> Option<(f64, f64)> {
        if p.contact_radius != self.radius {
            self.radius = p.contact_radius;
            (self.axial_share, self.torque_share) = self.load.friction_split(self.radius);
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
    pub(super) mesh: &'a Mesh,
    pub(super) options: SoftStringOptions,
    /// Per-element constants, in element order.
    pub(super) prep: Vec<Prep>,
    /// (top, bottom) report data per element.
    pub(super) report: Vec<(EndReport, EndReport)>,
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
        if mesh.elements.is_empty() {
            return Err(ModelError::Invalid { item: "mesh".into(), message: "has no elements".into() });
        }
        if !options.block_weight.is_finite() {
            return Err(ModelError::Invalid { item: "block weight".into(), message: "must be a finite number".into() });
        }
        if let Some(f) = options.friction {
            if !(f.cased.is_finite() && f.open.is_finite() && f.cased >= 0.0 && f.open >= 0.0) {
                return Err(ModelError::Invalid { item: "friction factors".into(), message: "must be finite and non-negative".into() });
            }
        }
        let mut sections = buckling::SectionCache::default();
        let mut end = |i: usize, kappa: Vec3, e: &crate::mesh::Element| {
            let t = mesh.nodes[i].tangent;
            let sec = sections.get(e.component, e.ei, e.buckling_clearance(options.clearance), e.w_buoyed);
            let helical = if options.buckling { sec.onset_window(options.criteria, BucklingState::Helical, t, kappa) } else { Onset::NEVER };
            let g = Vec3::DOWN.reject(t) * e.w_buoyed;
            let hot = End { kk: kappa.dot(kappa), kg2: 2.0 * kappa.dot(g), g: g.norm(), helical };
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
                cos_mean: (mesh.nodes[i + 1].position.tvd - node.position.tvd) / e.length,
                ei: e.ei,
                buckling_clearance: e.buckling_clearance(options.clearance),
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

    /// Sets the friction factors element by element (replacing the hole's
    /// own and any override): `factors(md_top, md_bottom, cased)` gives the
    /// (axial, rotational) pair of the element between those depths, m.
    /// For friction that varies along the hole (calibrated by depth
    /// interval) without rebuilding the model.
    pub fn set_element_friction(&mut self, mut factors: impl FnMut(f64, f64, bool) -> (f64, f64)) {
        self.options.friction = None;
        for (i, p) in self.prep.iter_mut().enumerate() {
            (p.mu_axial, p.mu_rotational) = factors(self.mesh.nodes[i].md, self.mesh.nodes[i + 1].md, p.cased);
        }
    }

    /// Wall force per length and dF/dσ at an end of element `p` under
    /// tension `f`: the unbuckled force, or where helically buckled the
    /// force averaged over a pitch of the helix.
    #[inline]
    fn rates(&self, end: &End, f: f64, p: &Prep, axial: f64) -> (f64, f64) {
        let wc = if self.options.buckling && end.helical.buckled(-f) {
            buckling::helical_wall_force(p.ei, p.buckling_clearance, f, end.kk.sqrt())
        } else {
            end.wall(f)
        };
        (p.w * p.cos_mean + axial * wc, wc)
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
            let f_t = f_b + p.length * p.w * p.cos_mean + axial * wall;
            if !buckling || (f_b >= -p.bottom.helical.load && f_t >= -p.top.helical.load) {
                return Some((f_t, wall, wc_b, wc_t));
            }
        }
        let (d_b, wc_b) = self.rates(&p.bottom, f_b, p, axial);
        let f_pred = f_b + p.length * d_b;
        if !buckling || (f_b >= -p.bottom.helical.load && f_pred >= -p.top.helical.load) {
            let (d_t, wc_t) = self.rates(&p.top, f_pred, p, axial);
            let f_t = f_b + 0.5 * p.length * (d_b + d_t);
            if !buckling || f_t >= -p.top.helical.load {
                return Some((f_t, 0.5 * p.length * (wc_b + wc_t), wc_b, wc_t));
            }
        }
        self.step(f_b, &p.bottom, &p.top, p.length, p, axial, 0)
    }

    /// One trapezoidal step over `length` from `bottom` up to `top`; halves
    /// itself where the fixed point does not converge. Returns
    /// (F_top, ∫w_c dσ, w_c at bottom, w_c at top), or None on runaway.
    #[allow(clippy::too_many_arguments)]
    fn step(&self, f_b: f64, bottom: &End, top: &End, length: f64, p: &Prep, axial: f64, depth: u32) -> Option<(f64, f64, f64, f64)> {
        let (d_b, wc_b) = self.rates(bottom, f_b, p, axial);
        let mut f_t = f_b + length * d_b;
        let scale = f_b.abs() + p.w.abs() * length + 1.0;
        for _ in 0..self.options.max_iterations {
            let (d_t, wc_t) = self.rates(top, f_t, p, axial);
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
        let (f_m, i1, wc_b, _) = self.step(f_b, bottom, &mid, length / 2.0, p, axial, depth + 1)?;
        let (f_t, i2, _, wc_t) = self.step(f_m, &mid, top, length / 2.0, p, axial, depth + 1)?;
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

    pub(super) fn march(&self, load: &LoadCase, wob: f64) -> March {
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
    pub(super) fn deliverable_wob(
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
}
