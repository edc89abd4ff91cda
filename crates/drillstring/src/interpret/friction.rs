//! Friction calibration from measured trips (seed 003): the wellbore
//! ("pseudo") factor that fits every point at once, and incremental factors
//! by depth interval, fitted from the shallowest interval down with the
//! ones above held; axial factors from pickup and slackoff hookloads,
//! rotational ones from rotating-off-bottom torques, inside casing and in
//! open hole separately (`docs/rig-data.md`).
//!
//! Each point's model (the string at its bit depth) is built once: its
//! response to the factor being fitted is sampled at Chebyshev nodes on
//! [0, MU_MAX] and interpolated (barycentric), so a fit over thousands of
//! points costs a few marches a point and holds no meshes.

use super::model_grid::DepthGrid;
use super::Well;
use crate::error::ModelError;
use crate::hole::{Hole, HoleKind};
use crate::soft_string::{LoadCase, SoftStringModel};
use std::collections::HashMap;

/// Friction factors are searched on [0, MU_MAX].
pub const MU_MAX: f64 = 0.8;

/// Chebyshev nodes per response curve.
const NODES: usize = 9;

/// Which measurement a point carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PointKind {
    /// Hookload picking up (tripping out), N.
    Pickup,
    /// Hookload slacking off (tripping in), N.
    Slackoff,
    /// Surface torque rotating off bottom, N·m.
    RotatingOffBottom,
}

impl PointKind {
    /// Name in outputs.
    pub fn name(self) -> &'static str {
        match self {
            PointKind::Pickup => "pickup",
            PointKind::Slackoff => "slackoff",
            PointKind::RotatingOffBottom => "rotating_off_bottom",
        }
    }

    /// The factor the point measures.
    pub fn component(self) -> Component {
        match self {
            PointKind::Pickup | PointKind::Slackoff => Component::Axial,
            PointKind::RotatingOffBottom => Component::Rotational,
        }
    }
}

/// A factor's direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Component {
    /// Against axial sliding (drag).
    Axial,
    /// Against rotation (torque).
    Rotational,
}

impl Component {
    /// Name in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Component::Axial => "axial",
            Component::Rotational => "rotational",
        }
    }
}

/// A measured point: the bit's depth, what was measured and how the string
/// moved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TripPoint {
    /// Bit depth, m.
    pub depth: f64,
    /// The measurement.
    pub kind: PointKind,
    /// Trip speed, m/s (positive; ignored rotating off bottom).
    pub speed: f64,
    /// Surface rotation, rev/min (rotating off bottom).
    pub rpm: f64,
    /// Measured hookload (N) or surface torque (N·m).
    pub value: f64,
    /// Time of the point, s (for outputs).
    pub time: f64,
}

impl TripPoint {
    fn load(&self) -> LoadCase {
        match self.kind {
            PointKind::Pickup => LoadCase::trip_out(self.speed.max(1e-3)),
            PointKind::Slackoff => LoadCase::trip_in(self.speed.max(1e-3)),
            PointKind::RotatingOffBottom => LoadCase::rotate_off_bottom(self.rpm.max(1.0)),
        }
    }
}

/// An axial and a rotational factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Factors {
    /// Axial friction factor.
    pub axial: f64,
    /// Rotational friction factor.
    pub rotational: f64,
}

impl Factors {
    fn set(&mut self, c: Component, v: f64) {
        match c {
            Component::Axial => self.axial = v,
            Component::Rotational => self.rotational = v,
        }
    }
}

/// Friction along the hole: the hole's own factors replaced by fitted ones
/// where there are any: in casing and in open hole (wellbore factors), and
/// by MD interval (incremental factors, which win where both apply).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrictionProfile {
    /// Fitted wellbore factors inside casing, by component (None: the hole's own).
    pub cased: [Option<f64>; 2],
    /// Fitted wellbore factors in open hole, by component.
    pub open: [Option<f64>; 2],
    /// Incremental factors: (top MD m, bottom MD m, component, factor).
    pub intervals: Vec<(f64, f64, Component, f64)>,
}

fn slot(c: Component) -> usize {
    match c {
        Component::Axial => 0,
        Component::Rotational => 1,
    }
}

impl FrictionProfile {
    /// The factors of an element centred at `md` m, in casing or not,
    /// whose own factors are `own`.
    pub fn at(&self, md: f64, cased: bool, own: Factors) -> Factors {
        let mut f = own;
        for c in [Component::Axial, Component::Rotational] {
            if let Some(v) = if cased { self.cased } else { self.open }[slot(c)] {
                f.set(c, v);
            }
        }
        for &(top, bottom, c, v) in &self.intervals {
            if md >= top && md < bottom {
                f.set(c, v);
            }
        }
        f
    }

    /// Puts the profile on `model` (built on the hole's own factors `own`
    /// per element).
    pub fn apply(&self, model: &mut SoftStringModel, own: &[Factors]) {
        let mut k = 0;
        model.set_element_friction(|top, bottom, cased| {
            let f = self.at(0.5 * (top + bottom), cased, own[k]);
            k += 1;
            (f.axial, f.rotational)
        });
    }
}

/// The hole's own factors of every element of `model`'s mesh.
pub fn own_factors(mesh: &crate::mesh::Mesh) -> Vec<Factors> {
    mesh.elements.iter().map(|e| Factors { axial: e.mu_axial, rotational: e.mu_rotational }).collect()
}

/// A response sampled at the Chebyshev nodes of [0, MU_MAX].
#[derive(Debug, Clone)]
struct Curve([f64; NODES]);

fn chebyshev_node(k: usize) -> f64 {
    0.5 * MU_MAX * (1.0 - ((2 * k + 1) as f64 * std::f64::consts::PI / (2 * NODES) as f64).cos())
}

impl Curve {
    /// The interpolating polynomial at `mu` (barycentric form for
    /// Chebyshev points of the first kind).
    fn at(&self, mu: f64) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for k in 0..NODES {
            let x = chebyshev_node(k);
            if mu == x {
                return self.0[k];
            }
            let theta = (2 * k + 1) as f64 * std::f64::consts::PI / (2 * NODES) as f64;
            let w = if k % 2 == 0 { 1.0 } else { -1.0 } * theta.sin() / (mu - x);
            num += w * self.0[k];
            den += w;
        }
        num / den
    }
}

/// The response of `point` on `model` (profile `base`, factors `own`) with
/// the factor `component` set to μ on the elements `trial(md, cased)` picks.
fn response(
    model: &mut SoftStringModel,
    own: &[Factors],
    base: &FrictionProfile,
    point: &TripPoint,
    trial: impl Fn(f64, bool) -> bool,
) -> Result<Curve, ModelError> {
    let component = point.kind.component();
    let load = point.load();
    // Each element's factors over `base`, and whether the trial sets it.
    let mut i = 0;
    let mut elements: Vec<(Factors, bool)> = Vec::with_capacity(own.len());
    model.set_element_friction(|top, bottom, cased| {
        let md = 0.5 * (top + bottom);
        let f = base.at(md, cased, own[i]);
        i += 1;
        elements.push((f, trial(md, cased)));
        (f.axial, f.rotational)
    });
    let mut values = [0.0; NODES];
    for (k, v) in values.iter_mut().enumerate() {
        let mu = chebyshev_node(k);
        let mut e = elements.iter();
        model.set_element_friction(|_, _, _| {
            let (mut f, set) = e.next().copied().unwrap_or((Factors { axial: 0.0, rotational: 0.0 }, false));
            if set {
                f.set(component, mu);
            }
            (f.axial, f.rotational)
        });
        let s = model.summary(&load)?;
        *v = if point.kind == PointKind::RotatingOffBottom { s.surface_torque } else { s.hookload };
    }
    Ok(Curve(values))
}

/// One fitted factor.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// What was fitted: "cased", "open" or "interval".
    pub scope: &'static str,
    /// The component.
    pub component: Component,
    /// MD range the factor applies to, m (the hole's cased or open part for
    /// a wellbore factor).
    pub top: f64,
    /// Bottom of the range, m.
    pub bottom: f64,
    /// The factor.
    pub factor: f64,
    /// Points fitted.
    pub points: usize,
    /// RMS of model − measured at the fit, N or N·m.
    pub rms: f64,
    /// How much the RMS rises when the factor moves by ±0.05.
    pub sensitivity: f64,
    /// Said when the fit is poor or the data cannot pin the factor.
    pub warnings: Vec<String>,
}

/// A point's own ("apparent") factor: the one that alone reproduces it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointFit {
    /// The point.
    pub point: TripPoint,
    /// Its apparent factor (wellbore-style: the whole cased or open part),
    /// None when no factor in [0, MU_MAX] reproduces it.
    pub apparent: Option<f64>,
    /// The calibrated profile's model value at the point, N or N·m.
    pub model: f64,
}

/// Settings of a calibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationOptions {
    /// Incremental intervals this long, m (None: wellbore factors only);
    /// split at casing shoes.
    pub interval: Option<f64>,
    /// Keep the casing's own factors (fit open hole only).
    pub hold_cased: bool,
    /// Grid of model bit depths, m.
    pub depth_step: f64,
}

/// A calibration: the fits, each point's apparent factor and the profile
/// the fits make.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Calibration {
    /// Wellbore factors (cased and open, axial and rotational, where data allow).
    pub wellbore: Vec<Fit>,
    /// Incremental factors, shallow to deep.
    pub intervals: Vec<Fit>,
    /// The points with their apparent factor and the model at the profile.
    pub points: Vec<PointFit>,
    /// The profile: incremental factors where fitted, wellbore factors elsewhere.
    pub profile: FrictionProfile,
}

/// Golden-section minimum of `f` on [0, MU_MAX] to 10⁻⁶.
fn golden(f: impl Fn(f64) -> f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (0.0f64, MU_MAX);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    while b - a > 1e-6 {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = f(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}

/// Fits one factor to `(curve, measured)` pairs, with its warnings.
fn fit(scope: &'static str, component: Component, range: (f64, f64), data: &[(&Curve, f64)]) -> Fit {
    let rms = |mu: f64| (data.iter().map(|(c, v)| (c.at(mu) - v).powi(2)).sum::<f64>() / data.len().max(1) as f64).sqrt();
    let factor = golden(rms);
    let at = rms(factor);
    let sensitivity = (rms((factor - 0.05).max(0.0)) + rms((factor + 0.05).min(MU_MAX))) / 2.0 - at;
    let mean = data.iter().map(|(_, v)| v.abs()).sum::<f64>() / data.len().max(1) as f64;
    let mut warnings = Vec::new();
    let what = format!("{scope} {} factor over {:.0}–{:.0} m", component.name(), range.0, range.1);
    if data.len() < 3 {
        warnings.push(format!("{what}: only {} point(s)", data.len()));
    }
    if sensitivity < at {
        warnings.push(format!("{what}: the data hardly pin it (±0.05 raises the misfit by {sensitivity:.3e}, less than the misfit {at:.3e})"));
    }
    if at > 0.05 * mean {
        warnings.push(format!("{what}: poor fit, RMS misfit {at:.3e} is {:.1} % of the mean measured value", 100.0 * at / mean));
    }
    if !(1e-4..=MU_MAX - 1e-4).contains(&factor) {
        warnings.push(format!("{what}: the fit sits at the end of the search range (μ = {factor:.4})"));
    }
    Fit { scope, component, top: range.0, bottom: range.1, factor, points: data.len(), rms: at, sensitivity, warnings }
}

/// The deepest casing shoe, m (0 when none).
fn deepest_shoe(hole: &Hole) -> f64 {
    hole.sections().iter().filter(|s| s.kind == HoleKind::Cased).map(|s| s.bottom_md).fold(0.0, f64::max)
}

/// True when the bit at `md` is inside casing.
fn in_casing(hole: &Hole, md: f64) -> bool {
    hole.sections()[hole.section_at(md)].kind == HoleKind::Cased
}

/// Where a curve's trial factor applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Trial {
    /// Every cased element (wellbore cased factor).
    Casing,
    /// Every open-hole element (wellbore open factor).
    OpenHole,
    /// Every element below this MD (its bits), m: an incremental interval.
    Below(u64),
}

impl Trial {
    fn applies(self, md: f64, cased: bool) -> bool {
        match self {
            Trial::Casing => cased,
            Trial::OpenHole => !cased,
            Trial::Below(top) => md >= f64::from_bits(top),
        }
    }
}

/// Response curves at grid nodes: each node's model built once for all the
/// kinds of points that use it, per trial; a point's curve is the linear
/// blend of its two nodes' curves in depth.
struct NodeCurves<'w> {
    well: &'w Well<'w>,
    grid: DepthGrid,
    /// Kinds of the points that use each node.
    kinds: HashMap<i64, Vec<PointKind>>,
    curves: HashMap<(i64, Trial, PointKind), Curve>,
}

impl NodeCurves<'_> {
    /// The curve of a `kind` point at `depth` for `trial` over `base`.
    fn at(&mut self, depth: f64, kind: PointKind, trial: Trial, base: &FrictionProfile) -> Result<Curve, ModelError> {
        let mut out = [0.0; NODES];
        for (g, w) in self.grid.around(depth) {
            if w == 0.0 {
                continue;
            }
            if !self.curves.contains_key(&(g, trial, kind)) {
                let mesh =
                    crate::mesh::Mesh::build(self.well.trajectory, self.well.string, self.well.hole, self.well.fluid, self.grid.depth(g), &self.well.mesh)?;
                let own = own_factors(&mesh);
                let mut model = SoftStringModel::new(&mesh, &self.well.options)?;
                for &k in self.kinds.get(&g).map_or(&[kind][..], |v| v.as_slice()) {
                    let probe = TripPoint { depth: self.grid.depth(g), kind: k, speed: 0.3, rpm: 60.0, value: 0.0, time: 0.0 };
                    let c = response(&mut model, &own, base, &probe, |md, cased| trial.applies(md, cased))?;
                    self.curves.insert((g, trial, k), c);
                }
            }
            for (o, v) in out.iter_mut().zip(&self.curves[&(g, trial, kind)].0) {
                *o += w * v;
            }
        }
        Ok(Curve(out))
    }
}

/// Calibrates the well's friction on `points` (any order) with the model
/// on a grid of bit depths `options.depth_step` apart (each point's model
/// response interpolated linearly in depth between its two grid depths).
/// First the wellbore factors: in casing from the points with the bit in
/// casing (unless held), in open hole from the others with the casing at
/// its fit. Then, with `options.interval`, incremental factors from the
/// shallowest interval down, each from the points whose bit is in it with
/// the factors above held (the wellbore ones above the first interval with
/// points). Points with a non-finite value or depth are left out.
pub fn calibrate(well: &Well, points: &[TripPoint], options: &CalibrationOptions) -> Result<Calibration, ModelError> {
    if !(options.depth_step.is_finite() && options.depth_step > 0.0) {
        return Err(ModelError::Invalid { item: "calibration".into(), message: format!("depth step must be positive, got {} m", options.depth_step) });
    }
    let mut points: Vec<TripPoint> = points.iter().copied().filter(|p| p.value.is_finite() && p.depth.is_finite() && p.depth > 0.0).collect();
    points.sort_by(|a, b| a.depth.total_cmp(&b.depth));
    let hole = well.hole;
    let depth_total = hole.depth();
    let grid = DepthGrid { step: options.depth_step, bottom: depth_total };
    let mut kinds: HashMap<i64, Vec<PointKind>> = HashMap::new();
    for p in &points {
        for (g, _) in grid.around(p.depth) {
            let v = kinds.entry(g).or_default();
            if !v.contains(&p.kind) {
                v.push(p.kind);
            }
        }
    }
    let mut nodes = NodeCurves { well, grid, kinds, curves: HashMap::new() };
    let mut calibration = Calibration::default();
    // Wellbore factors: casing first, then open hole with the casing's fit.
    let mut profile = FrictionProfile::default();
    // Each point's wellbore curve (its apparent factor) and the curve its
    // model value comes from (the wellbore one, or its interval's).
    let mut wellbore_of: Vec<Option<Curve>> = vec![None; points.len()];
    let mut model_curves: Vec<Option<(Curve, Trial)>> = vec![None; points.len()];
    for cased in [true, false] {
        if cased && options.hold_cased {
            continue;
        }
        let trial = if cased { Trial::Casing } else { Trial::OpenHole };
        let mut data: Vec<(Component, Curve, f64)> = Vec::new();
        for (i, p) in points.iter().enumerate().filter(|(_, p)| in_casing(hole, p.depth) == cased) {
            let c = nodes.at(p.depth, p.kind, trial, &profile)?;
            wellbore_of[i] = Some(c.clone());
            model_curves[i] = Some((c.clone(), trial));
            data.push((p.kind.component(), c, p.value));
        }
        for c in [Component::Axial, Component::Rotational] {
            let fit_data: Vec<(&Curve, f64)> = data.iter().filter(|d| d.0 == c).map(|d| (&d.1, d.2)).collect();
            if fit_data.is_empty() {
                continue;
            }
            let range = if cased { (0.0, deepest_shoe(hole)) } else { (deepest_shoe(hole), depth_total) };
            let f = fit(if cased { "cased" } else { "open" }, c, range, &fit_data);
            if cased {
                profile.cased[slot(c)] = Some(f.factor);
            } else {
                profile.open[slot(c)] = Some(f.factor);
            }
            calibration.wellbore.push(f);
        }
    }
    // Incremental factors, interval by interval from the top.
    if let Some(step) = options.interval.filter(|s| s.is_finite() && *s > 0.0) {
        let mut bounds: Vec<f64> = (1..).map(|k| k as f64 * step).take_while(|&d| d < depth_total).take(100_000).collect();
        bounds.extend(hole.sections().iter().filter(|s| s.kind == HoleKind::Cased).map(|s| s.bottom_md));
        bounds.sort_by(f64::total_cmp);
        bounds.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
        let interval_of = |md: f64| -> (f64, f64) {
            let k = bounds.partition_point(|&b| b < md);
            (if k == 0 { 0.0 } else { bounds[k - 1] }, bounds.get(k).copied().unwrap_or(depth_total))
        };
        let mut incremental = profile.clone();
        let mut start = 0;
        while start < points.len() {
            let range = interval_of(points[start].depth);
            let end = start + points[start..].iter().take_while(|p| interval_of(p.depth) == range).count();
            let trial = Trial::Below(range.0.to_bits());
            let mut data: Vec<(Component, Curve, f64, usize)> = Vec::new();
            for (i, p) in points.iter().enumerate().take(end).skip(start) {
                data.push((p.kind.component(), nodes.at(p.depth, p.kind, trial, &incremental)?, p.value, i));
            }
            for c in [Component::Axial, Component::Rotational] {
                let fit_data: Vec<(&Curve, f64)> = data.iter().filter(|d| d.0 == c).map(|d| (&d.1, d.2)).collect();
                if fit_data.is_empty() {
                    continue;
                }
                let f = fit("interval", c, range, &fit_data);
                incremental.intervals.push((range.0, f64::INFINITY, c, f.factor));
                calibration.intervals.push(f);
            }
            for d in data {
                model_curves[d.3] = Some((d.1, trial));
            }
            start = end;
        }
        // Close each interval at the next one's top (same component).
        let open_ended = std::mem::take(&mut incremental.intervals);
        for (k, &(top, _, c, v)) in open_ended.iter().enumerate() {
            let bottom = open_ended[k + 1..].iter().find(|i| i.2 == c).map_or(depth_total, |i| i.0);
            incremental.intervals.push((top, bottom, c, v));
        }
        for (f, &(_, bottom, _, _)) in calibration.intervals.iter_mut().zip(&incremental.intervals) {
            f.bottom = bottom;
        }
        profile = incremental;
    }
    // Each point: its apparent (wellbore-style) factor, and the model at the
    // calibrated profile (its curve at the factor fitted where its bit is:
    // the string above the bit sees exactly the fitted factors).
    let factor_of = |trial: Trial, c: Component, md: f64| -> Option<f64> {
        match trial {
            Trial::Casing => profile.cased[slot(c)],
            Trial::OpenHole => profile.open[slot(c)],
            Trial::Below(_) => profile.intervals.iter().rev().find(|i| i.2 == c && md >= i.0).map(|i| i.3),
        }
    };
    calibration.points = points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let apparent = wellbore_of[i].as_ref().and_then(|c| apparent(c, p.value));
            let model =
                model_curves[i].as_ref().and_then(|(curve, trial)| factor_of(*trial, p.kind.component(), p.depth).map(|mu| curve.at(mu))).unwrap_or(f64::NAN);
            PointFit { point: *p, apparent, model }
        })
        .collect();
    calibration.profile = profile;
    Ok(calibration)
}

/// The factor at which `curve` meets `value` (the response rises with μ
/// picking up and rotating, falls slacking off: either way one crossing),
/// to 10⁻⁶; None when it does not on [0, MU_MAX].
fn apparent(curve: &Curve, value: f64) -> Option<f64> {
    let (mut lo, mut hi) = (0.0, MU_MAX);
    let (f_lo, f_hi) = (curve.at(lo) - value, curve.at(hi) - value);
    if f_lo.signum() == f_hi.signum() {
        return None;
    }
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if (curve.at(mid) - value).signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}
