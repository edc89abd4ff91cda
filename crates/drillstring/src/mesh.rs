//! The string laid along the trajectory from the bit at a given depth and cut
//! into elements, each knowing its component, hole section, clearance,
//! friction, weights and geometry.

use crate::error::ModelError;
use crate::fluid::Fluid;
use crate::hole::Hole;
use crate::soft_string::BucklingClearance;
use crate::string::DrillString;
use wellpath::trajectory::Side;
use wellpath::{Position, Trajectory, Vec3};

/// Largest mesh accepted, elements (guards memory against a step or a joint
/// length in the wrong unit: at 1 m it is 1,000 km of hole; a full report
/// of seven operations on it takes about 1.5 GB).
pub const MAX_ELEMENTS: usize = 1_000_000;

/// Options of the discretisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshOptions {
    /// Element length, m (default 1 m). Nodes also sit at component,
    /// tool-joint, hole-section and survey-station boundaries.
    pub step: f64,
    /// Put a node at every tool joint of jointed pipe (default true); needed
    /// for the per-joint wall-force report.
    pub joint_nodes: bool,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions { step: 1.0, joint_nodes: true }
    }
}

/// Geometry of the trajectory at a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    /// Measured depth, m.
    pub md: f64,
    /// Position, m.
    pub position: Position,
    /// Unit tangent (towards the bit).
    pub tangent: Vec3,
    /// Curvature vector κn from the shallower side, 1/m.
    pub curvature_above: Vec3,
    /// Curvature vector κn from the deeper side, 1/m.
    pub curvature_below: Vec3,
}

/// One element between node `i` (top) and node `i + 1` (bottom).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Element {
    /// Index of the component in the string (bit = 0).
    pub component: usize,
    /// Joint number inside the component, counted from its bottom, for
    /// jointed pipe.
    pub joint: Option<usize>,
    /// Index of the hole section.
    pub section: usize,
    /// Length, m.
    pub length: f64,
    /// Weight in air per length, N/m.
    pub w_air: f64,
    /// Buoyed weight per length, N/m.
    pub w_buoyed: f64,
    /// Bending stiffness, N·m².
    pub ei: f64,
    /// Steel area of the body, m².
    pub area_body: f64,
    /// Outer (displacement) area, m².
    pub area_outer: f64,
    /// Bore area, m².
    pub area_inner: f64,
    /// Radius at which the string touches the wall (tool joint, blade or body), m.
    pub contact_radius: f64,
    /// Radial clearance between the contact diameter and the wall, m
    /// (zero or negative means the component fills the hole).
    pub clearance: f64,
    /// Radial clearance between the pipe body and the wall, m.
    pub body_clearance: f64,
    /// Axial friction factor.
    pub mu_axial: f64,
    /// Rotational friction factor.
    pub mu_rotational: f64,
    /// True inside casing.
    pub cased: bool,
}

/// The discretised string in the hole, nodes ordered from the top of the
/// string (surface) to the bit.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Nodes, top to bit.
    pub nodes: Vec<Node>,
    /// Elements, `elements[i]` between `nodes[i]` and `nodes[i + 1]`.
    pub elements: Vec<Element>,
    /// Bit depth, m.
    pub bit_depth: f64,
    /// The fluid.
    pub fluid: Fluid,
    /// Length of string above the top of the trajectory (on the rig floor), m.
    pub string_above_surface: f64,
    /// The string's components (elements refer to them by index).
    pub components: Vec<crate::component::Component>,
    /// The element length it was built with (`MeshOptions::step`), m: the
    /// longest element of the stiff string's beam too.
    pub step: f64,
}

fn sorted_unique(mut v: Vec<f64>, tol: f64) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() < tol);
    v
}

/// Trajectory nodes at the grid MDs `k · step`, computed once and shared by
/// the meshes of a trip schedule (the grid does not move with the bit).
pub struct NodeCache {
    step: f64,
    nodes: Vec<Node>,
}

/// Geometry of a node at `md`, both one-sided curvatures where the
/// trajectory has a breakpoint.
fn node_at(traj: &dyn Trajectory, breakpoints: &[f64], md: f64) -> Result<Node, ModelError> {
    let below = traj.point_at(md, Side::Below)?;
    let is_break = breakpoints.binary_search_by(|b| b.total_cmp(&md)).is_ok();
    let above_curv = if is_break { traj.point_at(md, Side::Above)?.curvature } else { below.curvature };
    Ok(Node { md, position: below.position, tangent: below.tangent, curvature_above: above_curv, curvature_below: below.curvature })
}

/// Splits the trajectory's breakpoints into nodes and the rest. A
/// breakpoint at least half a step from its neighbours is a node. Among
/// closer ones (a survey denser than the mesh), those where the curvature
/// changes markedly (by more than a tenth of its size: a kick-off, the end
/// of a build) are nodes too, the largest changes first, at most one per half
/// step; the rest are spanned by equivalent arcs.
fn split_breakpoints(traj: &dyn Trajectory, breakpoints: &[f64], step: f64) -> Result<(Vec<f64>, Vec<f64>), ModelError> {
    let half = 0.5 * step;
    let isolated = |k: usize| {
        let gap_above = if k > 0 { breakpoints[k] - breakpoints[k - 1] } else { f64::INFINITY };
        let gap_below = breakpoints.get(k + 1).map_or(f64::INFINITY, |&n| n - breakpoints[k]);
        gap_above.min(gap_below) >= half
    };
    let mut keep: Vec<bool> = (0..breakpoints.len()).map(isolated).collect();
    let mut candidates = Vec::new();
    for (k, &b) in breakpoints.iter().enumerate() {
        if keep[k] {
            continue;
        }
        let (above, below) = (traj.point_at(b, Side::Above)?.curvature, traj.point_at(b, Side::Below)?.curvature);
        let jump = (below - above).norm();
        if jump > 0.1 * above.norm().max(below.norm()) && jump > 1e-9 {
            candidates.push((jump, k));
        }
    }
    candidates.sort_by(|a, b| b.0.total_cmp(&a.0));
    // MDs as integers that sort like the numbers (sign-aware bit patterns).
    let key = |x: f64| {
        let bits = x.to_bits();
        if bits >> 63 == 1 {
            !bits
        } else {
            bits | 1 << 63
        }
    };
    let mut taken: std::collections::BTreeSet<u64> = breakpoints.iter().zip(&keep).filter(|(_, &k)| k).map(|(&b, _)| key(b)).collect();
    for (_, k) in candidates {
        let b = breakpoints[k];
        if taken.range(key(b - half)..=key(b + half)).next().is_none() {
            keep[k] = true;
            taken.insert(key(b));
        }
    }
    let (mut kept, mut dropped) = (Vec::new(), Vec::new());
    for (&b, k) in breakpoints.iter().zip(keep) {
        if k {
            kept.push(b);
        } else {
            dropped.push(b);
        }
    }
    Ok((kept, dropped))
}

/// Where an element spans breakpoints that are not nodes, its curvature is
/// that of the circular arc joining its end tangents (the dogleg between
/// them over its length), at both ends.
fn equivalent_arcs_over(nodes: &mut [Node], dropped: &[f64]) {
    if dropped.is_empty() {
        return;
    }
    let mut next = 0;
    for i in 0..nodes.len().saturating_sub(1) {
        let (top, bottom) = (nodes[i].md, nodes[i + 1].md);
        while next < dropped.len() && dropped[next] <= top + 1e-9 {
            next += 1;
        }
        if next >= dropped.len() {
            break;
        }
        if dropped[next] >= bottom - 1e-9 {
            continue;
        }
        let (at_top, at_bottom) = wellpath::min_curve::arc_end_curvatures(nodes[i].tangent, nodes[i + 1].tangent, bottom - top);
        nodes[i].curvature_below = at_top;
        nodes[i + 1].curvature_above = at_bottom;
    }
}

impl NodeCache {
    /// Nodes at every multiple of `step` inside the trajectory.
    pub fn new(traj: &dyn Trajectory, step: f64) -> Result<Self, ModelError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(ModelError::NotPositive { item: "mesh".into(), field: "step", value: step });
        }
        let (start, end) = traj.md_range();
        if (end / step) > MAX_ELEMENTS as f64 {
            return Err(ModelError::Invalid { item: "mesh".into(), message: format!("a step of {step} m gives more than {MAX_ELEMENTS} nodes") });
        }
        let breakpoints = traj.breakpoints();
        let n = (end / step).floor() as usize;
        let nodes = (0..=n).map(|k| k as f64 * step).filter(|&m| m >= start).map(|m| node_at(traj, &breakpoints, m)).collect::<Result<Vec<_>, _>>()?;
        Ok(NodeCache { step, nodes })
    }

    fn get(&self, md: f64) -> Option<Node> {
        let first = self.nodes.first()?.md;
        let k = ((md - first) / self.step).round();
        if k < 0.0 {
            return None;
        }
        self.nodes.get(k as usize).filter(|n| n.md == md).copied()
    }
}

impl Element {
    /// The radial clearance the buckling criteria use, m.
    pub fn buckling_clearance(&self, choice: BucklingClearance) -> f64 {
        match choice {
            BucklingClearance::PipeBody => self.body_clearance,
            BucklingClearance::ToolJoint => self.clearance,
        }
    }
}

impl Mesh {
    /// Lays `string` from the bit at `bit_depth` m up to the top of the
    /// trajectory (string above it is cut off and reported).
    pub fn build(traj: &dyn Trajectory, string: &DrillString, hole: &Hole, fluid: &Fluid, bit_depth: f64, options: &MeshOptions) -> Result<Mesh, ModelError> {
        let mut mesh =
            Mesh { nodes: Vec::new(), elements: Vec::new(), bit_depth, fluid: *fluid, string_above_surface: 0.0, components: Vec::new(), step: options.step };
        mesh.rebuild(traj, string, hole, fluid, bit_depth, options, None)?;
        Ok(mesh)
    }

    /// Rebuilds this mesh in place for a new layout, reusing its storage and
    /// taking grid nodes from `cache` when given (built with the same step);
    /// a trip schedule rebuilds one mesh per depth on each worker.
    #[allow(clippy::too_many_arguments)]
    pub fn rebuild(
        &mut self,
        traj: &dyn Trajectory,
        string: &DrillString,
        hole: &Hole,
        fluid: &Fluid,
        bit_depth: f64,
        options: &MeshOptions,
        cache: Option<&NodeCache>,
    ) -> Result<(), ModelError> {
        fluid.validate()?;
        if !(options.step.is_finite() && options.step > 0.0) {
            return Err(ModelError::NotPositive { item: "mesh".into(), field: "step", value: options.step });
        }
        let (start, end) = traj.md_range();
        if !bit_depth.is_finite() || bit_depth <= start {
            return Err(ModelError::Invalid {
                item: "bit depth".into(),
                message: format!("{bit_depth} m must be below the top of the trajectory ({start} m)"),
            });
        }
        if bit_depth > end + 1e-6 {
            return Err(ModelError::DeeperThanHole { bit_m: bit_depth, what: "trajectory", limit_m: end });
        }
        if bit_depth > hole.depth() + 1e-6 {
            return Err(ModelError::DeeperThanHole { bit_m: bit_depth, what: "hole", limit_m: hole.depth() });
        }
        let top_of_string = bit_depth - string.length();
        if top_of_string > start + 1e-6 {
            return Err(ModelError::StringTooShort { string_m: string.length(), bit_m: bit_depth });
        }
        hole.check_passage(string, bit_depth)?;
        for c in string.components() {
            let w = c.buoyed_weight_per_length(fluid.inside_density, fluid.annulus_density);
            if w < 0.0 {
                return Err(ModelError::Invalid {
                    item: format!("component '{}'", c.spec.name),
                    message: format!("floats in this fluid (buoyed weight {w:.1} N/m): the soft-string model needs pipe heavier than the fluid it displaces"),
                });
            }
        }
        let top = start;
        if (bit_depth - top) / options.step > MAX_ELEMENTS as f64 {
            return Err(ModelError::Invalid {
                item: "mesh".into(),
                message: format!("a step of {} m over {:.0} m gives more than {MAX_ELEMENTS} elements", options.step, bit_depth - top),
            });
        }
        // Nodes closer than 1 µm merge: the bit must lie deeper than that.
        if bit_depth - top < 1e-3 {
            return Err(ModelError::Invalid {
                item: "bit depth".into(),
                message: format!("{bit_depth} m is within 1 mm of the top of the trajectory ({top} m): there is no string in the hole"),
            });
        }
        let inside = |m: f64| m > top && m < bit_depth;

        // Boundaries that must be nodes.
        let mut hard = vec![top, bit_depth];
        for (i, c) in string.components().iter().enumerate() {
            let bottom = bit_depth - string.offset(i);
            hard.push(bottom);
            if let (true, Some(jl)) = (options.joint_nodes, c.spec.joint_length) {
                // Only the joints inside the hole (a long string's top stays on the rig).
                let n = (c.spec.length.min(bottom - top) / jl).floor().max(0.0);
                if n + hard.len() as f64 > MAX_ELEMENTS as f64 {
                    return Err(ModelError::Invalid {
                        item: format!("component '{}'", c.spec.name),
                        message: format!("{n:.0} joints of {jl} m would give more than {MAX_ELEMENTS} elements (is the joint length in the wrong unit?)"),
                    });
                }
                hard.extend((1..=n as usize).map(|k| bottom - k as f64 * jl));
            }
        }
        hard.extend(hole.sections().iter().map(|s| s.bottom_md));
        let breakpoints = traj.breakpoints();
        // Stations closer than half a step to a neighbour are not nodes (a
        // survey denser than the mesh would otherwise set the mesh): the
        // elements over them take the equivalent arc between their end
        // tangents, with exact node positions.
        let (kept, dropped) = split_breakpoints(traj, &breakpoints, options.step)?;
        hard.extend(kept.iter().copied());
        hard.retain(|&m| m == top || m == bit_depth || inside(m));
        let hard = sorted_unique(hard, 1e-6);
        // Grid points every `step` from MD 0, dropped where a boundary is close.
        let mut mds = Vec::with_capacity(((bit_depth - top) / options.step) as usize + hard.len() + 2);
        let first_k = (top / options.step).floor() as i64 + 1;
        let mut h = 0;
        let mut k = first_k;
        loop {
            let g = k as f64 * options.step;
            if g >= bit_depth {
                break;
            }
            while h < hard.len() && hard[h] <= g {
                mds.push(hard[h]);
                h += 1;
            }
            let near = |x: f64| (x - g).abs() < 1e-3 * options.step;
            let prev_close = mds.last().is_some_and(|&m| near(m));
            let next_close = hard.get(h).is_some_and(|&m| near(m));
            if !prev_close && !next_close {
                mds.push(g);
            }
            k += 1;
        }
        mds.extend_from_slice(&hard[h..]);

        let cache = cache.filter(|c| c.step == options.step);
        let nodes = &mut self.nodes;
        nodes.clear();
        nodes.reserve(mds.len());
        for &md in &mds {
            match cache.and_then(|c| c.get(md)) {
                Some(n) => nodes.push(n),
                None => nodes.push(node_at(traj, &breakpoints, md)?),
            }
        }

        equivalent_arcs_over(nodes, &dropped);

        let elements = &mut self.elements;
        elements.clear();
        elements.reserve(nodes.len().saturating_sub(1));
        for w in nodes.windows(2) {
            let mid = 0.5 * (w[0].md + w[1].md);
            let above_bit = bit_depth - mid;
            let ci = string.component_at(above_bit);
            let c = &string.components()[ci];
            let si = hole.section_at(mid);
            let s = &hole.sections()[si];
            let joint = c.spec.joint_length.map(|jl| ((above_bit - string.offset(ci)) / jl).floor().max(0.0) as usize);
            elements.push(Element {
                component: ci,
                joint,
                section: si,
                length: w[1].md - w[0].md,
                w_air: c.weight_per_length,
                w_buoyed: c.buoyed_weight_per_length(fluid.inside_density, fluid.annulus_density),
                ei: c.ei,
                area_body: c.area_body,
                area_outer: c.area_outer,
                area_inner: c.area_inner,
                contact_radius: c.contact_od / 2.0,
                clearance: (s.diameter - c.contact_od) / 2.0,
                body_clearance: (s.diameter - c.spec.od) / 2.0,
                mu_axial: s.mu_axial,
                mu_rotational: s.mu_rotational,
                cased: s.kind == crate::hole::HoleKind::Cased,
            });
        }
        self.bit_depth = bit_depth;
        self.step = options.step;
        self.fluid = *fluid;
        self.string_above_surface = (start - top_of_string).max(0.0);
        if self.components.as_slice() != string.components() {
            self.components = string.components().to_vec();
        }
        Ok(())
    }

    /// Number of elements.
    pub fn len(&self) -> usize {
        self.elements.len()
    }

    /// True when the mesh has no elements.
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::component::{ComponentKind, ComponentSpec};
    use crate::hole::HoleSection;
    use wellpath::{builders, MinCurve};

    fn setup() -> (MinCurve, DrillString, Hole) {
        let traj = MinCurve::new(&builders::build_hold(500.0, 3f64.to_radians() / 30.0, 0.8, 0.0, 2000.0, 30.0).unwrap());
        let string = DrillString::new(vec![
            ComponentSpec::pipe(ComponentKind::DrillCollar, "dc", 0.165, 0.057, 100.5, 1300.0),
            ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", 0.127, 0.1086, 2000.0, 284.6),
        ])
        .unwrap();
        let hole = Hole::new(vec![HoleSection::cased(800.25, 0.2244, 0.2), HoleSection::open(2000.0, 0.2159, 0.3)]).unwrap();
        (traj, string, hole)
    }

    #[test]
    fn nodes_at_every_boundary_and_string_cut_at_surface() {
        let (traj, string, hole) = setup();
        let mesh = Mesh::build(&traj, &string, &hole, &Fluid::uniform(1200.0), 1900.0, &MeshOptions::default()).unwrap();
        let has = |m: f64| mesh.nodes.iter().any(|n| (n.md - m).abs() < 1e-9);
        assert!(has(0.0) && has(1900.0) && has(1900.0 - 100.5) && has(800.25) && has(510.0));
        assert!(mesh.elements.iter().all(|e| e.length > 0.0 && e.length <= 1.0 + 1e-9));
        assert!((mesh.string_above_surface - (2100.5 - 1900.0)).abs() < 1e-9);
        let total: f64 = mesh.elements.iter().map(|e| e.length).sum();
        assert!((total - 1900.0).abs() < 1e-9);
        let e = mesh.elements.last().unwrap();
        assert_eq!(e.component, 0);
        assert!((e.clearance - (0.2159 - 0.165) / 2.0).abs() < 1e-12 && e.mu_axial == 0.3);
    }

    #[test]
    fn cached_mesh_equals_direct_mesh() {
        let (traj, string, hole) = setup();
        let f = Fluid::uniform(1200.0);
        let o = MeshOptions::default();
        let cache = NodeCache::new(&traj, o.step).unwrap();
        for bit in [700.3, 1500.0, 1999.99] {
            let a = Mesh::build(&traj, &string, &hole, &f, bit, &o).unwrap();
            let mut b = Mesh::build(&traj, &string, &hole, &f, 100.0, &o).unwrap();
            b.rebuild(&traj, &string, &hole, &f, bit, &o, Some(&cache)).unwrap();
            assert_eq!(a.nodes, b.nodes);
            assert_eq!(a.elements, b.elements);
        }
    }

    #[test]
    fn rejects_impossible_layouts() {
        let (traj, string, hole) = setup();
        let f = Fluid::uniform(1200.0);
        let o = MeshOptions::default();
        assert!(matches!(Mesh::build(&traj, &string, &hole, &f, 2100.0, &o), Err(ModelError::DeeperThanHole { .. })));
        let short = DrillString::new(vec![ComponentSpec::pipe(ComponentKind::DrillPipe, "dp", 0.127, 0.1086, 100.0, 284.6)]).unwrap();
        assert!(matches!(Mesh::build(&traj, &short, &hole, &f, 1500.0, &o), Err(ModelError::StringTooShort { .. })));
        assert!(Mesh::build(&traj, &string, &hole, &f, 1500.0, &MeshOptions { step: 0.0, ..o }).is_err());
    }
}
