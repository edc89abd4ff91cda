//! The model at every bit depth of a long log, shared across samples: the
//! string is solved at grid depths `step` m apart and each sample's value
//! is interpolated linearly between the two grid depths around its bit
//! (hookload and torque change smoothly with bit depth: by the weight and
//! drag of the pipe added at the top). At each grid depth, the operations
//! the samples there need, and for drilling a table of hookload and surface
//! torque against WOB, refined until linear interpolation in it is within
//! 10⁻⁴ of the off-bottom hookload; WOB is then found in the table (exact
//! given the table: false position to 10⁻⁹ of the hookload). Rotary speed enters
//! the soft string only through the ratio of axial speed to rotation speed
//! (the velocity split), so rotating operations are keyed by that ratio in
//! 25 % bins (while drilling the axial share of friction is about 1 %, so
//! a ratio off by 12 % moves the hookload by about 10⁻⁴ of itself).

use super::friction::{own_factors, FrictionProfile};
use super::Well;
use crate::error::ModelError;
use crate::mesh::Mesh;
use crate::soft_string::{LoadCase, SoftStringModel};
use rayon::prelude::*;
use std::collections::{BTreeMap, HashMap};

/// What the samples at a depth need from the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Need {
    /// Picking up (tripping out, not rotating).
    Pickup,
    /// Slacking off (tripping in, not rotating).
    Slackoff,
    /// Rotating off bottom, not moving.
    RotatingOffBottom,
    /// Reaming in at the axial-to-rotation speed ratio bin.
    Reaming(i32),
    /// Back-reaming out at the ratio bin.
    BackReaming(i32),
    /// Hanging still (circulating, idle).
    Static,
    /// Rotary drilling at the ratio bin (a WOB table).
    RotaryDrilling(i32),
    /// Sliding (a WOB table).
    Sliding,
}

/// Width of a speed-ratio bin (ratio of axial speed m/s to rotation rev/s).
const RATIO_BIN: f64 = 1.25;

/// Ratios below this share one bin, m/rev: the axial share of friction is
/// about ratio / (2π r), under 0.3 % for pipe of 5-in OD or larger, so a
/// slower axial speed than 1 mm a turn (7 m/h at 120 rpm, or the start of a
/// drilling stretch) moves the hookload by less than 10⁻⁴ of itself.
const RATIO_FLOOR: f64 = 1e-3;

/// The ratio bin of axial speed `speed` m/s (either sign) at `rpm` rev/min.
pub fn ratio_bin(speed: f64, rpm: f64) -> i32 {
    let r = (speed.abs() / (rpm / 60.0).max(1e-9)).clamp(RATIO_FLOOR, 1e3);
    (r.ln() / RATIO_BIN.ln()).round() as i32
}

fn bin_ratio(bin: i32) -> f64 {
    RATIO_BIN.powi(bin)
}

/// Rotation used for rotating operations: 60 rev/min (1 rev/s), so the
/// axial speed is the bin's ratio.
const RPM: f64 = 60.0;

impl Need {
    fn load(self, wob: f64) -> LoadCase {
        match self {
            Need::Pickup => LoadCase::trip_out(0.3),
            Need::Slackoff => LoadCase::trip_in(0.3),
            Need::RotatingOffBottom => LoadCase::rotate_off_bottom(RPM),
            Need::Reaming(b) => LoadCase::reaming(RPM, bin_ratio(b)),
            Need::BackReaming(b) => LoadCase::back_reaming(RPM, bin_ratio(b)),
            Need::Static => LoadCase::static_case(),
            Need::RotaryDrilling(b) => LoadCase::rotary_drilling(wob, 0.0, RPM, bin_ratio(b)),
            Need::Sliding => LoadCase::slide_drilling(wob, 0.0, 0.005),
        }
    }

    fn drilling(self) -> bool {
        matches!(self, Need::RotaryDrilling(_) | Need::Sliding)
    }
}

/// Hookload (N) and surface torque at zero bit torque (N·m) against WOB
/// (N), ascending; `locked` when the table ends because the next WOB
/// would lock the string.
#[derive(Debug, Clone, Default, PartialEq)]
struct Table {
    wob: Vec<f64>,
    hookload: Vec<f64>,
    torque: Vec<f64>,
    locked: bool,
}

/// Linear interpolation in ascending `x`, clamped at the ends.
fn lerp(x: &[f64], y: &[f64], v: f64) -> f64 {
    let k = x.partition_point(|&a| a <= v);
    if k == 0 {
        return y[0];
    }
    if k == x.len() {
        return y[x.len() - 1];
    }
    let s = (v - x[k - 1]) / (x[k] - x[k - 1]);
    y[k - 1] + s * (y[k] - y[k - 1])
}

/// Levels of halving a table interval may take.
const REFINE_LEVELS: usize = 6;

impl Table {
    /// The table from WOB 0 to where the hookload falls below `lowest` N
    /// (the lowest hookload the samples need), the string locks, or the
    /// WOB reaches the off-bottom tension.
    fn build(model: &SoftStringModel, need: Need, block_weight: f64, lowest: f64) -> Result<Table, ModelError> {
        let at = |w: f64| model.summary(&need.load(w));
        let off = at(0.0)?;
        let top = (off.hookload - block_weight).max(1e3);
        let tol_h = 1e-4 * off.hookload.abs().max(1e3);
        let tol_t = 1e-4 * off.surface_torque.abs().max(1e2);
        let mut t = Table { wob: vec![0.0], hookload: vec![off.hookload], torque: vec![off.surface_torque], locked: off.locked };
        if off.locked {
            return Ok(t);
        }
        // The range: about one newton of WOB per newton of hookload lost,
        // widened until the lowest hookload is inside it.
        let mut reach = (1.2 * (off.hookload - lowest)).clamp(1e3, top);
        while reach < top {
            let s = at(reach)?;
            if s.locked || s.hookload < lowest {
                break;
            }
            reach = (1.5 * reach).min(top);
        }
        // Coarse pass: 8 intervals, stopping at lock-up.
        let mut coarse = vec![(0.0, off)];
        for k in 1..=8 {
            let w = reach * k as f64 / 8.0;
            let s = at(w)?;
            if s.locked {
                t.locked = true;
                break;
            }
            coarse.push((w, s));
        }
        // Refine each interval by halving until its midpoint is on the chord.
        for pair in coarse.windows(2) {
            let mut stack = vec![(pair[0], pair[1], 0usize)];
            let mut done = Vec::new();
            while let Some(((w0, s0), (w1, s1), level)) = stack.pop() {
                let wm = 0.5 * (w0 + w1);
                let sm = at(wm)?;
                let off_chord = (sm.hookload - 0.5 * (s0.hookload + s1.hookload)).abs() > tol_h
                    || (sm.surface_torque - 0.5 * (s0.surface_torque + s1.surface_torque)).abs() > tol_t;
                if off_chord && level < REFINE_LEVELS && !sm.locked {
                    stack.push(((wm, sm), (w1, s1), level + 1));
                    stack.push(((w0, s0), (wm, sm), level + 1));
                } else {
                    if !sm.locked {
                        done.push((wm, sm));
                    }
                    done.push((w1, s1));
                }
            }
            for (w, s) in done {
                t.wob.push(w);
                t.hookload.push(s.hookload);
                t.torque.push(s.surface_torque);
            }
        }
        Ok(t)
    }
}

/// What a grid depth holds.
#[derive(Debug, Clone, Default)]
struct NodeResults {
    /// Hookload and surface torque of each non-drilling need.
    operations: HashMap<Need, (f64, f64)>,
    /// WOB tables of the drilling needs.
    tables: HashMap<Need, Table>,
    /// A downhole sub's WOB is this minus its true tension, N.
    sub_offset: Option<f64>,
}

/// A downhole estimate for one drilling sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Downhole {
    /// Weight on bit, N.
    pub wob: f64,
    /// Torque on bit, N·m (measured surface torque minus the string's friction torque at that WOB).
    pub bit_torque: f64,
    /// Model hookload at that WOB minus the measured one, N.
    pub hookload_residual: f64,
    /// No WOB the model can carry reproduces the hookload (the string locks first).
    pub locked: bool,
}

/// Bit depths `step` m apart down to the hole's bottom; node g at
/// min(g · step, bottom), node 0 (the surface) never used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthGrid {
    /// Spacing, m.
    pub step: f64,
    /// The hole's bottom, m.
    pub bottom: f64,
}

impl DepthGrid {
    /// The depth of node `g`, m.
    pub fn depth(&self, g: i64) -> f64 {
        (g as f64 * self.step).min(self.bottom)
    }

    /// The two nodes around `depth` with their linear weights (above the
    /// first node: that node alone).
    pub fn around(&self, depth: f64) -> [(i64, f64); 2] {
        let depth = depth.clamp(0.0, self.bottom);
        let b = (depth / self.step).floor() as i64;
        if b == 0 {
            return [(1, 1.0), (1, 0.0)];
        }
        let (d0, d1) = (self.depth(b), self.depth(b + 1));
        let s = if d1 > d0 { ((depth - d0) / (d1 - d0)).clamp(0.0, 1.0) } else { 0.0 };
        [(b, 1.0 - s), (b + 1, s)]
    }
}

/// The model on a grid of bit depths.
pub struct ModelGrid<'w> {
    well: &'w Well<'w>,
    profile: FrictionProfile,
    depths: DepthGrid,
    nodes: HashMap<i64, NodeResults>,
    sub_height: Option<f64>,
}

impl<'w> ModelGrid<'w> {
    /// A grid `step` m apart (positive) with friction `profile`.
    pub fn new(well: &'w Well<'w>, profile: FrictionProfile, step: f64) -> Result<Self, ModelError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(ModelError::Invalid { item: "model grid".into(), message: format!("depth step must be positive, got {step} m") });
        }
        Ok(ModelGrid { well, profile, depths: DepthGrid { step, bottom: well.hole.depth() }, nodes: HashMap::new(), sub_height: None })
    }

    /// Also prepare the correction of a downhole sub `height` m above the
    /// bit (see [`super::downhole::sub_to_wob`]) at every grid depth solved.
    pub fn with_sub(mut self, height: Option<f64>) -> Self {
        self.sub_height = height;
        self
    }

    /// The WOB a downhole sub reading `true_tension` N gives at bit depth
    /// `depth`; None without a sub or where not prepared.
    pub fn sub_wob(&self, depth: f64, true_tension: f64) -> Option<f64> {
        let mut out = 0.0;
        for (g, s) in self.around(depth) {
            if s > 0.0 {
                out += s * self.nodes.get(&g)?.sub_offset?;
            }
        }
        Some(out - true_tension)
    }

    fn around(&self, depth: f64) -> [(i64, f64); 2] {
        self.depths.around(depth)
    }

    /// Solves what `requests` (bit depth m, need) require and the grid does
    /// not hold yet: each grid depth's model built once, in parallel over
    /// depths; `progress(done, total)` after each depth.
    /// Each request is (bit depth m, need, hookload N): for a drilling
    /// need, the table reaches that hookload (NaN: the off-bottom one only).
    pub fn prepare(&mut self, requests: impl IntoIterator<Item = (f64, Need, f64)>, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<(), ModelError> {
        let mut wanted: BTreeMap<i64, BTreeMap<Need, f64>> = BTreeMap::new();
        for (depth, need, hookload) in requests {
            if !depth.is_finite() {
                continue;
            }
            for (g, _) in self.around(depth) {
                let have = self.nodes.get(&g).is_some_and(|n| n.operations.contains_key(&need) || n.tables.contains_key(&need));
                if !have {
                    let lowest = wanted.entry(g).or_default().entry(need).or_insert(f64::INFINITY);
                    *lowest = lowest.min(if hookload.is_nan() { f64::INFINITY } else { hookload });
                }
            }
        }
        let total = wanted.len();
        let done = std::sync::atomic::AtomicUsize::new(0);
        let solved: Vec<(i64, NodeResults)> = wanted
            .into_par_iter()
            .map(|(g, needs)| {
                let r = self.solve_node(g, &needs);
                progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, total);
                r.map(|r| (g, r))
            })
            .collect::<Result<_, _>>()?;
        for (g, r) in solved {
            let node = self.nodes.entry(g).or_default();
            node.operations.extend(r.operations);
            node.tables.extend(r.tables);
            node.sub_offset = node.sub_offset.or(r.sub_offset);
        }
        Ok(())
    }

    fn solve_node(&self, g: i64, needs: &BTreeMap<Need, f64>) -> Result<NodeResults, ModelError> {
        let w = self.well;
        let mesh = Mesh::build(w.trajectory, w.string, w.hole, w.fluid, self.depths.depth(g), &w.mesh)?;
        let own = own_factors(&mesh);
        let mut model = SoftStringModel::new(&mesh, &w.options)?;
        self.profile.apply(&mut model, &own);
        let mut r = NodeResults { sub_offset: self.sub_height.and_then(|h| super::downhole::sub_to_wob(&mesh, h, 0.0)), ..NodeResults::default() };
        let plain: Vec<Need> = needs.keys().copied().filter(|n| !n.drilling()).collect();
        let cases: Vec<_> = plain.iter().map(|n| (n.load(0.0), None)).collect();
        for (n, s) in plain.iter().zip(model.summaries(&cases)?) {
            r.operations.insert(*n, (s.hookload, s.surface_torque));
        }
        for (&n, &lowest) in needs.iter().filter(|n| n.0.drilling()) {
            r.tables.insert(n, Table::build(&model, n, w.options.block_weight, lowest)?);
        }
        Ok(r)
    }

    /// Hookload and surface torque of `need` (not a drilling one) at bit
    /// depth `depth`, interpolated; None when not prepared.
    pub fn operation(&self, depth: f64, need: Need) -> Option<(f64, f64)> {
        let mut out = (0.0, 0.0);
        for (g, s) in self.around(depth) {
            if s == 0.0 {
                continue;
            }
            let &(h, t) = self.nodes.get(&g)?.operations.get(&need)?;
            out = (out.0 + s * h, out.1 + s * t);
        }
        Some(out)
    }

    /// The WOB at bit depth `depth` drilling as `need` that makes the
    /// model's hookload equal `hookload` N, and the torque on bit from the
    /// surface `torque` N·m; None when not prepared. At or above the
    /// off-bottom hookload the WOB is 0.
    pub fn downhole(&self, depth: f64, need: Need, hookload: f64, torque: f64) -> Option<Downhole> {
        let [(g0, s0), (g1, s1)] = self.around(depth);
        let t0 = self.nodes.get(&g0)?.tables.get(&need)?;
        let t1 = if s1 > 0.0 { self.nodes.get(&g1)?.tables.get(&need)? } else { t0 };
        let at = |w: f64| {
            (s0 * lerp(&t0.wob, &t0.hookload, w) + s1 * lerp(&t1.wob, &t1.hookload, w), s0 * lerp(&t0.wob, &t0.torque, w) + s1 * lerp(&t1.wob, &t1.torque, w))
        };
        let top = t0.wob.last().copied().unwrap_or(0.0).min(t1.wob.last().copied().unwrap_or(0.0));
        let (h0, _) = at(0.0);
        let (h_top, _) = at(top);
        let (wob, locked) = if hookload >= h0 {
            (0.0, false)
        } else if hookload <= h_top {
            (top, true)
        } else {
            // Illinois false position on the (near-linear) blended table.
            let (mut lo, mut hi, mut f_lo, mut f_hi) = (0.0, top, h0 - hookload, h_top - hookload);
            let mut side = 0i8;
            let mut w = 0.0;
            for _ in 0..100 {
                w = (lo - f_lo * (hi - lo) / (f_hi - f_lo)).clamp(lo, hi);
                let f = at(w).0 - hookload;
                if f.abs() <= 1e-9 * hookload.abs() || hi - lo <= 1e-9 * top {
                    break;
                }
                if f > 0.0 {
                    (lo, f_lo) = (w, f);
                    if side == 1 {
                        f_hi *= 0.5;
                    }
                    side = 1;
                } else {
                    (hi, f_hi) = (w, f);
                    if side == -1 {
                        f_lo *= 0.5;
                    }
                    side = -1;
                }
            }
            (w, false)
        };
        let (h, t) = at(wob);
        Some(Downhole { wob, bit_torque: torque - t, hookload_residual: h - hookload, locked: locked && (t0.locked || t1.locked) })
    }
}
