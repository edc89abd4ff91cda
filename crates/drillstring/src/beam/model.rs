//! The string of a mesh as a beam in the hole: tool-joint segments carved
//! out of jointed pipe, a rotation-minimising frame along the nodes, and the
//! stiff-string statics — the lateral beam-column solve coupled to the axial
//! force and torque by the wall's friction, the tension moved by Newton's
//! step on both balances (or the fixed point's march) until it balances.

use super::buckled::{self, ShapeSample};
use super::coupled::{self, AxialBalance};
use super::dynamic::DynamicOptions;
use super::lateral::{LateralElement, LateralOptions, LateralProblem, LateralSolution, NodeState, StageShortfall, UNLOADED_SHARE};
use crate::component::ComponentKind;
use crate::error::ModelError;
use crate::mesh::Mesh;
use crate::soft_string::stress::{self, NodeLoads, Section, Stresses};
use crate::soft_string::{BuckledInterval, LoadCase};
use wellpath::trajectory::Side;
use wellpath::{Trajectory, Vec3};

/// Shortest beam element, m: a survey station or a section's boundary
/// closer than this to a tool joint's end gives its node up.
const MIN_ELEMENT: f64 = 0.05;

/// Change of the hole's curvature vector across a survey station, 1/m,
/// below which the station is inside one arc and gets no node of its own
/// (rounding leaves about 10⁻¹⁸; the example's tortuous stations change it
/// by 10⁻⁴–10⁻³).
const SMOOTH_STATION: f64 = 1e-9;

/// One node of the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BeamNode {
    md: f64,
    /// Position (north, east, TVD), m.
    position: Vec3,
    tvd: f64,
    tangent: Vec3,
    /// Rotation-minimising frame normal to the tangent.
    e1: Vec3,
    e2: Vec3,
    /// Radial clearance of the largest diameter at the node, m.
    clearance: f64,
    /// Radius at which the node touches the wall (torque arm), m.
    contact_radius: f64,
    /// Friction factors of the hole at the node.
    mu_axial: f64,
    mu_rotational: f64,
    /// Pressure inside the pipe and in the annulus at the node, Pa.
    inside_pressure: f64,
    outside_pressure: f64,
}

/// One element of the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BeamElement {
    length: f64,
    ei: f64,
    /// Buoyed weight per length, N/m.
    w: f64,
    /// Mass per length of the steel, kg/m.
    mass: f64,
    /// The steel section (the tool joint's over a tool joint), for stresses
    /// and the section modulus.
    section: Section,
    /// Hole curvature vector over the element, 1/m.
    curvature: Vec3,
    tool_joint: bool,
}

/// Smallest share of an outer iteration's change of the axial force tried
/// when the lateral solve fails under it.
const MIN_LOAD_SHARE: f64 = 1.0 / 64.0;

/// Share of an outer iteration's change of the tension at or below which
/// a lateral solve that fails from its near start is tried once more from
/// it, with [`LONGER_STAGE_FACTOR`] times the iterations a stage — once a
/// solve. Near a lock-up the buckled string's softest stage can need more
/// than its budget to settle, and the halvings of the change that follow
/// only repeat that: the example's slackoff at 16,900 ft, μ 0.25/0.30, ran
/// out of halvings at 26 kN and was left out of the broomstick; with this
/// solve (542 steps, 472 of them in the softest stage) it converges, to
/// 5.6 kN, in 39 outer iterations.
const LONGER_SOLVE_SHARE: f64 = 0.125;

/// Multiple of a stage's iterations allowed to the longer lateral solve of
/// [`LONGER_SOLVE_SHARE`]; a stage past the softest that runs out ends it.
const LONGER_STAGE_FACTOR: usize = 5;

/// Reach either side of a node over which its buckling onset is the
/// smallest, m (half a joint: the pipe body's, at a tool joint).
const BODY_REACH: f64 = 5.0;

/// Stages of the wall's stiffening (from 10⁻² of it, against the default
/// 10⁻⁴) for the first lateral solve of a staged solve started from this
/// beam's own solution of another friction pair — rotating pipe's, whose
/// climb differs from pair to pair, and pipe in tension's: the contacts
/// are nearly that solution's, and the softest stages, which let the pipe
/// sink into the wall to find them, only cost steps. The example's rotary
/// drilling every 100 ft: 37.2 → 30.6 s of CPU at 3 stages, 25.9 s at 2
/// (at 1, the chart every 1,000 ft 3.8 → 4.4 s); its one point that fell
/// back to no climb (4,968 m, μ 0.25/0.30) now keeps it.
const SAME_BEAM_STAGES: usize = 2;

/// Largest node spacing of the coarse model that starts a cold solve, m
/// (about three nodes a joint of pipe: the tool joints' ends and one
/// between).
const COARSE_SPACING: f64 = 4.0;

/// Newton iterations a stage of the coarse model's lateral solve may take
/// (it saves time only when it goes through at once).
const COARSE_STAGE_BUDGET: usize = 60;

/// Newton iterations a stage of the coarse model's first lateral solve on
/// bottom may take, its softest stage allowed to run out (from the guess,
/// where a compressed lateral's buckled shape forms). The example's rotary
/// drilling, with the climb where unbuckled: its coarse start goes through
/// in 238 steps, the stage after the softest taking over 100, and the full
/// beam then needs 113 steps; with 100 a stage the coarse start failed and
/// the full beam took 377 from the guess (0.65 s against 1.2 s). Its
/// broomstick every 3,000 ft is as fast either way.
const COARSE_COLD_BUDGET: usize = 150;

/// Axial tolerance of the coarse model's outer iteration, relative to the
/// string's weight (the full solve's is 10⁻⁸ by default): the example's
/// rotating trips' coarse starts 305 → 211 and 491 → 392 steps, the
/// answers the same to 10⁻⁸.
const COARSE_TOLERANCE: f64 = 1e-3;

/// Share of the smallest change of the tension whose lateral solve failed
/// that a later step of the outer iteration may reach.
const FAILED_CHANGE_SHARE: f64 = 0.9;

/// Sweeps of the soft-string march that give the first tension.
const SOFT_START_SWEEPS: usize = 3;

/// Settings of the stiff-string solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffOptions {
    /// The lateral solver's settings.
    pub lateral: LateralOptions,
    /// Convergence of the axial force between outer iterations, relative to
    /// the string's buoyed weight (default 10⁻⁸).
    pub tolerance: f64,
    /// Outer iterations (lateral solve, then axial march) allowed (default 100).
    pub max_iterations: usize,
    /// Travelling-block weight added to the hookload, N.
    pub block_weight: f64,
    /// Where the rotating pipe's tangential wall friction, which makes it
    /// climb the wall, is in the lateral balance (default where the pipe is
    /// not buckled: buckled pipe's climb has no static balance, and keeping
    /// it where a solve happens to converge made the answer depend on the
    /// solver's path — `docs/stiff-string.md`, "Where the climb has no
    /// static balance").
    pub wall_climbing: WallClimbing,
    /// How the direct route moves the tension between outer iterations
    /// (default Newton).
    pub tension_update: TensionUpdate,
}

/// How the direct route moves the tension from one outer iteration (a
/// lateral solve under the tension) to the next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TensionUpdate {
    /// Newton's step on the lateral and axial balances together (see
    /// `coupled`): converges as Newton does; a target whose hookload needs
    /// the surface to push, moving down, is a lock-up.
    Newton,
    /// The march of the last lateral solution's wall forces (a fixed
    /// point, converging linearly), as the time-integration route does.
    FixedPoint,
}

/// Where rotating pipe climbs the wall in the lateral balance. Without the
/// climb the wall's normal force carries the whole lateral load (the soft
/// string's assumption); friction acts on the axial force and torque
/// either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WallClimbing {
    /// At every contact.
    Everywhere,
    /// Where the pipe is not buckled (its compression below the sinusoidal
    /// load of Dawson–Paslay): buckled pipe presses with its own bending,
    /// which turns with it, and the friction of that push has no static balance.
    WhereUnbuckled,
    /// Nowhere.
    Nowhere,
}

impl WallClimbing {
    /// The name used in reports.
    pub fn name(self) -> &'static str {
        match self {
            WallClimbing::Everywhere => "everywhere",
            WallClimbing::WhereUnbuckled => "where unbuckled",
            WallClimbing::Nowhere => "nowhere",
        }
    }
}

/// How [`StiffStringModel::solve_from`] makes one of its attempts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Attempt {
    /// From the coarse beam, not from the neighbouring solution.
    Cold,
    /// From the neighbouring solution, if any.
    Started,
    /// By continuation in the weight on bit.
    WobContinued,
}

impl Default for StiffOptions {
    fn default() -> Self {
        StiffOptions {
            lateral: LateralOptions::default(),
            tolerance: 1e-8,
            max_iterations: 100,
            block_weight: 0.0,
            wall_climbing: WallClimbing::WhereUnbuckled,
            tension_update: TensionUpdate::Newton,
        }
    }
}

/// Results at one node of the stiff string.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffNode {
    /// Measured depth, m.
    pub md: f64,
    /// Offset of the pipe's centre from the hole's, m.
    pub lateral_offset: f64,
    /// Direction of the offset from the high side, clockwise looking
    /// down-hole, degrees; in a vertical hole, which has no high side, from
    /// north (towards east at 90°); NaN on the axis.
    pub contact_angle_deg: f64,
    /// The wall touches the pipe here.
    pub in_contact: bool,
    /// Radial clearance of the largest diameter at the node, m.
    pub clearance: f64,
    /// The offset in the hole's rotation-minimising frame (as the lateral
    /// solve has it), m: with the slope, what a neighbouring solve starts from.
    pub frame_offset: [f64; 2],
    /// The slope of that offset along the hole.
    pub frame_slope: [f64; 2],
    /// Force of the wall on the node, N.
    pub wall_force: f64,
    /// Effective tension, N.
    pub effective_tension: f64,
    /// Torque, N·m.
    pub torque: f64,
    /// Bending moment, N·m (magnitude).
    pub bending_moment: f64,
    /// True axial force, N (tension positive): the effective tension less
    /// the pressures on the section of the element above the node,
    /// T − π/4 (p_o OD² − p_i ID²).
    pub true_tension: f64,
    /// Wall force per length over the node's share of its elements, N/m.
    pub wall_force_per_length: f64,
    /// Stresses from the true force, the beam's own bending moment (no
    /// magnification: the beam's curvature is its own), the torque and the
    /// pressures: of whichever section next to the node (pipe body or tool
    /// joint) has the higher von Mises.
    pub stress: Stresses,
}

/// How a stiff-string solve went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverReport {
    /// Outer iterations (lateral solve + axial march).
    pub outer_iterations: usize,
    /// Newton iterations of all lateral solves.
    pub lateral_iterations: usize,
    /// Largest lateral residual of the last solve, N.
    pub residual: f64,
    /// Change of the axial force in the last outer iteration, N.
    pub axial_change: f64,
    /// Largest penetration of the wall, m.
    pub max_penetration: f64,
    /// Both the lateral solve and the axial balance converged.
    pub converged: bool,
    /// Time steps of all lateral solves (time-integration route; 0 for the direct one).
    pub time_steps: usize,
    /// Newton iterations (or time steps) of the coarse model's solve, which
    /// gives the start when it converges (0 when a neighbouring solution
    /// gave it, or there is no coarse model).
    pub coarse_iterations: usize,
    /// Solves of the continuation in the weight on bit (0 when the full
    /// WOB was solved at once); the iterations of all of them, and of the
    /// first attempt, are in `lateral_iterations`.
    pub wob_steps: usize,
    /// Where the rotating pipe's climb up the wall was in the lateral
    /// balance (less than asked for after a solve with it failed).
    pub wall_climbing: WallClimbing,
    /// Outer iterations whose tension came from the coupled Newton step
    /// (the lateral and axial balances linearised together); the others
    /// took the fixed point's (the time-integration route always does).
    pub newton_steps: usize,
}

/// How the lateral statics are solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Route {
    /// Newton on the banded system (pseudo-transient continuation, wall stiffened in steps).
    Direct,
    /// Damped dynamics integrated in time until at rest (seed 000's route).
    TimeIntegration(DynamicOptions),
}

/// A stiff-string result.
#[derive(Debug, Clone, PartialEq)]
pub struct StiffResult {
    /// Nodes from surface to bit.
    pub nodes: Vec<StiffNode>,
    /// Hookload, N.
    pub hookload: f64,
    /// Surface torque, N·m.
    pub surface_torque: f64,
    /// Side force of the centred bit on the pipe, N (magnitude).
    pub bit_side_force: f64,
    /// Wall force on each tool joint (the sum over its nodes), from surface
    /// to bit: (connection MD m, force N).
    pub joints: Vec<(f64, f64)>,
    /// Where the solution's own shape is buckled, surface to bit: pipe in
    /// compression on the wall swinging about, or winding round, the side
    /// its load presses it to ([`buckled::buckled_runs`]).
    pub buckled: Vec<BuckledInterval>,
    /// The solver's report.
    pub solver: SolverReport,
}

/// A mesh's string as a beam, ready for stiff-string solves.
#[derive(Debug, Clone)]
pub struct StiffStringModel {
    /// Tool joints: (connection MD, half length), m.
    connections: Vec<(f64, f64)>,
    nodes: Vec<BeamNode>,
    elements: Vec<BeamElement>,
    /// The same beam on fewer nodes, whose solution starts a cold solve
    /// (see [`StiffStringModel::coarsened`]).
    coarse: Option<Box<StiffStringModel>>,
    /// Each node's friction source: the mesh elements under the beam
    /// elements beside it (one twice at the string's ends), and the mesh's
    /// element count (see [`StiffStringModel::with_friction_of`]).
    friction_sources: (Vec<[usize; 2]>, usize),
}

/// A node's friction factors (axial, rotational): the larger of its two
/// `sources`' (mesh elements beside it).
fn node_friction(mesh: &Mesh, sources: [usize; 2]) -> (f64, f64) {
    let (a, b) = (&mesh.elements[sources[0]], &mesh.elements[sources[1]]);
    (a.mu_axial.max(b.mu_axial), a.mu_rotational.max(b.mu_rotational))
}

/// Where the stabilisers' blades touch the wall: (MD, blade OD), m, one
/// point at the centre of each bladed component in the hole. A stabiliser
/// is a point contact, as in the Lubinski–Woods BHA models and MADSim: its
/// blades pin the collar at their centre and let it turn there; blades put
/// at zero clearance along their whole length would clamp it instead.
fn blade_centres(mesh: &Mesh) -> Vec<(f64, f64)> {
    let mut centres = Vec::new();
    let mut start = 0;
    for k in 0..mesh.elements.len() {
        let component = mesh.elements[k].component;
        if mesh.elements.get(k + 1).is_some_and(|next| next.component == component) {
            continue;
        }
        if let Some(blade) = mesh.components[component].spec.blade_od {
            centres.push((0.5 * (mesh.nodes[start].md + mesh.nodes[k + 1].md), blade));
        }
        start = k + 1;
    }
    centres
}

/// `fixed` (m, ascending) with each gap between two of them divided evenly
/// into the fewest elements no longer than `step` (m).
fn even_nodes(fixed: &[f64], step: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(fixed.len() * 2);
    for w in fixed.windows(2) {
        let gap = w[1] - w[0];
        // (The tolerance keeps a gap of exactly `step` one element.)
        let parts = (gap / step * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        out.extend((0..parts).map(|j| w[0] + gap * j as f64 / parts as f64));
    }
    out.extend(fixed.last());
    out
}

impl StiffStringModel {
    /// Builds the beam of `mesh` (laid on `traj`): nodes at the two ends and
    /// the centre of every tool joint (centred on the joint's connection,
    /// its two elements with the tool joint's OD, bore and stiffness), at
    /// the centre of every stabiliser's blades (the one node with the
    /// blades' clearance) and at the mesh's nodes where the component or
    /// the hole section changes; each gap between those divided evenly
    /// into elements no longer than the mesh's step; and the mesh's survey
    /// stations where the hole's curvature changes. The mesh's grid marks,
    /// fixed in the hole, are not used: beside a tool joint they left
    /// elements of 5 cm to a few decimetres, whose bending stiffness
    /// 12 EI/L³ (10³–10⁴ times a metre element's) slowed every solve
    /// (`docs/stiff-string.md`).
    pub fn new(traj: &dyn Trajectory, mesh: &Mesh) -> Result<Self, ModelError> {
        if mesh.elements.is_empty() {
            return Err(ModelError::Invalid { item: "mesh".into(), message: "has no elements".into() });
        }
        let mds: Vec<f64> = mesh.nodes.iter().map(|n| n.md).collect();
        // Connections: nodes where the joint number changes inside a component with tool joints.
        let mut connections = Vec::new();
        for (pair, &md) in mesh.elements.windows(2).zip(&mds[1..]) {
            let (a, b) = (&pair[0], &pair[1]);
            if let (true, Some(tj)) = (a.component == b.component && a.joint != b.joint, mesh.components[a.component].spec.tool_joint) {
                connections.push((md, tj.length / 2.0));
            }
        }
        // Nodes. Fixed: the string's ends, both ends and the centre of every
        // tool joint, every stabiliser's blade centre, and the mesh's nodes
        // where the component or the hole section changes. Each gap between
        // those is divided evenly into elements no longer than the mesh's
        // step (`even_nodes`), and the survey stations where the hole's
        // curvature changes are added. Of two nodes closer than MIN_ELEMENT
        // a tool joint's end (or the string's, or a blade centre) stays,
        // else the station (an element over a station mixes two arcs'
        // curvatures, below), else the fixed node.
        let (top, bottom) = (mds[0], mds[mds.len() - 1]);
        let blade_centres = blade_centres(mesh);
        let mut firm_ends: Vec<f64> = connections
            .iter()
            .flat_map(|&(c, half)| [c - half, c + half])
            .chain(blade_centres.iter().map(|&(c, _)| c))
            .filter(|&m| m > top && m < bottom)
            .collect();
        firm_ends.extend([top, bottom]);
        firm_ends.sort_by(f64::total_cmp);
        let mut firm: Vec<f64> = firm_ends.iter().copied().chain(connections.iter().map(|&(c, _)| c).filter(|&m| m > top && m < bottom)).collect();
        firm.sort_by(f64::total_cmp);
        let breakpoints = traj.breakpoints();
        let found = |list: &[f64], m: f64| list.binary_search_by(|b| b.total_cmp(&m)).is_ok();
        // Sorted `mds` with each run closer than MIN_ELEMENT merged into its
        // node of highest `rank` (the first of equals).
        let merged = |mut mds: Vec<f64>, rank: &dyn Fn(f64) -> u8| {
            mds.sort_by(f64::total_cmp);
            let mut out: Vec<f64> = Vec::with_capacity(mds.len());
            for m in mds {
                match out.last_mut() {
                    Some(last) if m - *last < MIN_ELEMENT => {
                        if rank(m) > rank(*last) {
                            *last = m;
                        }
                    }
                    _ => out.push(m),
                }
            }
            out
        };
        let interior = || mds.iter().enumerate().take(mds.len() - 1).skip(1);
        let boundaries = interior()
            .filter(|&(k, _)| mesh.elements[k - 1].component != mesh.elements[k].component || mesh.elements[k - 1].section != mesh.elements[k].section);
        let fixed = merged(firm.iter().copied().chain(boundaries.map(|(_, &m)| m)).collect(), &|m| u8::from(found(&firm, m)));
        // A station inside one arc of the plan (the curvature the same on
        // both sides, as at the example's 10-ft stations outside its
        // tortuous zones) is no break of the beam's load: the element over
        // it takes that arc whole, and its node would only add an element.
        let curvature_changes = |m: f64| match (traj.point_at(m, Side::Above), traj.point_at(m, Side::Below)) {
            (Ok(a), Ok(b)) => (a.curvature - b.curvature).norm() > SMOOTH_STATION,
            _ => true,
        };
        let stations = interior().map(|(_, &m)| m).filter(|&m| found(&breakpoints, m) && curvature_changes(m));
        let beam_mds = merged(even_nodes(&fixed, mesh.step).into_iter().chain(stations).collect(), &|m| {
            if found(&firm_ends, m) {
                3
            } else if found(&breakpoints, m) {
                2
            } else {
                u8::from(found(&fixed, m))
            }
        });
        // Each stabiliser touches at the node nearest its blades' centre
        // (the centre itself, unless a tool joint's end is that close).
        let blade_nodes: Vec<(usize, f64)> = blade_centres
            .iter()
            .filter(|&&(c, _)| c > top && c < bottom)
            .map(|&(c, blade)| {
                let k = beam_mds.partition_point(|&m| m < c).clamp(1, beam_mds.len() - 1);
                (if c - beam_mds[k - 1] < beam_mds[k] - c { k - 1 } else { k }, blade)
            })
            .collect();
        // The connections run down the string in order: the two about `md`
        // are the only ones whose tool joint can hold it.
        debug_assert!(connections.windows(2).all(|w| w[0].0 <= w[1].0), "connections in MD order");
        let in_tool_joint = |md: f64| {
            let k = connections.partition_point(|&(c, _)| c < md);
            [k.checked_sub(1), Some(k)].into_iter().flatten().filter_map(|j| connections.get(j)).any(|&(c, half)| (md - c).abs() < half)
        };
        let mesh_element = |md: f64| mds.partition_point(|&m| m <= md).saturating_sub(1).min(mesh.elements.len() - 1);
        let mut elements = Vec::with_capacity(beam_mds.len() - 1);
        for w in beam_mds.windows(2) {
            let mid = 0.5 * (w[0] + w[1]);
            let e = &mesh.elements[mesh_element(mid)];
            let c = &mesh.components[e.component];
            let tool_joint = in_tool_joint(mid) && c.spec.tool_joint.is_some();
            let ei = match (tool_joint, c.spec.tool_joint) {
                (true, Some(tj)) => c.spec.material.youngs_modulus * std::f64::consts::PI / 64.0 * (tj.od.powi(4) - tj.id.powi(4)),
                _ => c.ei,
            };
            let (od, id) = match (tool_joint, c.spec.tool_joint) {
                (true, Some(tj)) => (tj.od, tj.id),
                _ => (c.spec.od, c.spec.id),
            };
            let section = Section {
                od,
                id,
                inertia: ei / c.spec.material.youngs_modulus,
                youngs_modulus: c.spec.material.youngs_modulus,
                yield_strength: c.spec.material.yield_strength,
                joints: None,
            };
            let (top, bottom) = (traj.point_at(w[0], Side::Below)?, traj.point_at(w[1], Side::Above)?);
            // An element over a breakpoint of the trajectory (a survey
            // station whose node gave way to a tool joint's end) takes the
            // arc joining its end tangents — its whole turn, ∫ κ ds =
            // t₂ − t₁ — not the mean of the two arcs' end curvatures,
            // which weighs them alike whatever their lengths.
            let (top, bottom) = if breakpoints[breakpoints.partition_point(|&b| b <= w[0] + 1e-9)..].first().is_some_and(|&b| b < w[1] - 1e-9) {
                wellpath::min_curve::arc_end_curvatures(top.tangent, bottom.tangent, w[1] - w[0])
            } else {
                (top.curvature, bottom.curvature)
            };
            elements.push(BeamElement {
                length: w[1] - w[0],
                ei,
                w: e.w_buoyed,
                mass: e.w_air / crate::GRAVITY,
                section,
                curvature: (top + bottom) * 0.5,
                tool_joint,
            });
        }
        // Nodes: geometry, the rotation-minimising frame carried from node
        // to node by double reflection (Wang et al. 2008), and the clearance
        // of the largest diameter touching there.
        let bit_shank = mesh.elements.iter().rposition(|e| mesh.components[e.component].spec.kind != ComponentKind::Bit);
        let mut nodes: Vec<BeamNode> = Vec::with_capacity(beam_mds.len());
        let mut friction_sources: Vec<[usize; 2]> = Vec::with_capacity(beam_mds.len());
        for (i, &md) in beam_mds.iter().enumerate() {
            let p = traj.point_at(md, Side::Below)?;
            let t = p.tangent;
            let (e1, e2) = match nodes.last() {
                None => {
                    // Any normal to start with: the high side, or north in a vertical hole.
                    let up = (-Vec3::DOWN).reject(t);
                    let e1 = if up.norm() > 1e-9 { up.normalized() } else { Vec3::new(1.0, 0.0, 0.0).reject(t).normalized() };
                    (e1, t.cross(e1))
                }
                Some(prev) => {
                    let v1 = p.position.vec() - prev.position;
                    let c1 = v1.dot(v1);
                    let (r_l, t_l) = if c1 > 0.0 {
                        (prev.e1 - v1 * (2.0 / c1 * v1.dot(prev.e1)), prev.tangent - v1 * (2.0 / c1 * v1.dot(prev.tangent)))
                    } else {
                        (prev.e1, prev.tangent)
                    };
                    let v2 = t - t_l;
                    let c2 = v2.dot(v2);
                    let e1 = if c2 > 0.0 { r_l - v2 * (2.0 / c2 * v2.dot(r_l)) } else { r_l };
                    let e1 = e1.reject(t).normalized();
                    (e1, t.cross(e1))
                }
            };
            let mid_of = |k: usize| 0.5 * (beam_mds[k] + beam_mds[k + 1]);
            let adjacent: Vec<usize> = [i.checked_sub(1), (i + 1 < beam_mds.len()).then_some(i)].into_iter().flatten().collect();
            let (mut clearance, mut radius) = (f64::INFINITY, 0.0f64);
            let mut sources = [0usize; 2];
            for (source, &k) in sources.iter_mut().zip(&adjacent) {
                // The bit touches the wall at its face, the held end (a
                // centred, moment-free gauge bit): its body's elements take
                // the clearance of the component above it, or a gauge bit
                // would clamp the string over its length.
                let j = mesh_element(mid_of(k));
                *source = if mesh.components[mesh.elements[j].component].spec.kind == ComponentKind::Bit { bit_shank.unwrap_or(j) } else { j };
                let e = &mesh.elements[*source];
                let c = &mesh.components[e.component];
                let od = if elements[k].tool_joint { c.spec.tool_joint.map_or(c.spec.od, |tj| tj.od) } else { c.spec.od };
                let hole = 2.0 * e.clearance + c.contact_od;
                let od = blade_nodes.iter().find(|&&(j, _)| j == i).map_or(od, |&(_, blade)| od.max(blade));
                clearance = clearance.min((hole - od) / 2.0);
                radius = radius.max(od / 2.0);
            }
            if adjacent.len() == 1 {
                sources[1] = sources[0];
            }
            let (mu_axial, mu_rotational) = node_friction(mesh, sources);
            friction_sources.push(sources);
            nodes.push(BeamNode {
                md,
                position: p.position.vec(),
                tvd: p.position.tvd,
                tangent: t,
                e1,
                e2,
                clearance: clearance.max(0.0),
                contact_radius: radius,
                mu_axial,
                mu_rotational,
                inside_pressure: mesh.fluid.inside_pressure(p.position.tvd),
                outside_pressure: mesh.fluid.annulus_pressure(p.position.tvd),
            });
        }
        let mut model = StiffStringModel { connections, nodes, elements, coarse: None, friction_sources: (friction_sources, mesh.elements.len()) };
        model.coarse = model.coarsened(COARSE_SPACING).map(Box::new);
        Ok(model)
    }

    /// This beam under the friction factors of `mesh`: the mesh it was
    /// built from with other factors (its elements' `mu_axial` and
    /// `mu_rotational`; nothing else of it is read). Each node's factors
    /// are set again as [`StiffStringModel::new`] sets them and the coarse
    /// beam is made again; the geometry, the hardest part to build (the
    /// trajectory queried at every node), is kept — a trip schedule's
    /// friction pairs at one bit depth share it.
    pub fn with_friction_of(&self, mesh: &Mesh) -> Result<StiffStringModel, ModelError> {
        let (sources, elements) = &self.friction_sources;
        if mesh.elements.len() != *elements {
            return Err(ModelError::Invalid {
                item: "mesh".into(),
                message: format!("has {} elements, the beam was built from {elements}: not the same mesh", mesh.elements.len()),
            });
        }
        let mut model = self.clone_without_coarse();
        for (node, &source) in model.nodes.iter_mut().zip(sources) {
            (node.mu_axial, node.mu_rotational) = node_friction(mesh, source);
        }
        model.coarse = model.coarsened(COARSE_SPACING).map(Box::new);
        Ok(model)
    }

    /// A copy of this beam without its coarse beam.
    fn clone_without_coarse(&self) -> StiffStringModel {
        StiffStringModel {
            connections: self.connections.clone(),
            nodes: self.nodes.clone(),
            elements: self.elements.clone(),
            coarse: None,
            friction_sources: self.friction_sources.clone(),
        }
    }

    /// The beam on a subset of its nodes, for a first solve that starts the
    /// full one (nested iteration: the cold solve's many globalised Newton
    /// steps are taken on the small system, the full system starts near its
    /// answer and takes a few). Kept: the ends, every node where the
    /// section, the weight or the tool-joint flag of the elements changes
    /// (so the coarse beam has the tool joints with their length and
    /// stiffness), every node where the clearance or friction changes, and
    /// along a uniform run nodes at most `spacing` (m) apart. Each coarse
    /// element takes its run's properties and the length-weighted mean of
    /// its hole curvature. None when that would not halve the nodes.
    fn coarsened(&self, spacing: f64) -> Option<StiffStringModel> {
        let n = self.nodes.len();
        let mut keep = vec![0usize];
        for i in 1..n - 1 {
            let (a, b) = (&self.elements[i - 1], &self.elements[i]);
            let section = a.ei != b.ei || a.w != b.w || a.mass != b.mass || a.tool_joint != b.tool_joint || a.section != b.section;
            let (before, node, after) = (&self.nodes[i - 1], &self.nodes[i], &self.nodes[i + 1]);
            let hole = |p: &BeamNode| (p.clearance, p.contact_radius, p.mu_axial, p.mu_rotational);
            let wall = hole(before) != hole(node) || hole(after) != hole(node);
            let last = &self.nodes[keep[keep.len() - 1]];
            if section || wall || after.md - last.md > spacing {
                keep.push(i);
            }
        }
        keep.push(n - 1);
        if 2 * keep.len() > n {
            return None;
        }
        let elements = keep
            .windows(2)
            .map(|w| {
                let run = &self.elements[w[0]..w[1]];
                let length: f64 = run.iter().map(|e| e.length).sum();
                let curvature = run.iter().fold(Vec3::new(0.0, 0.0, 0.0), |c, e| c + e.curvature * e.length) * (1.0 / length);
                BeamElement { length, curvature, ..run[0] }
            })
            .collect();
        let nodes = keep.iter().map(|&i| self.nodes[i]).collect();
        let sources = keep.iter().map(|&i| self.friction_sources.0[i]).collect();
        Some(StiffStringModel { connections: self.connections.clone(), nodes, elements, coarse: None, friction_sources: (sources, self.friction_sources.1) })
    }

    /// `previous`'s offsets and slopes in the hole's frame at this model's
    /// nodes: between two of its nodes the cubic (Hermite) those determine,
    /// which is the shape of its beam element there; zero beyond its ends;
    /// at this model's two held ends the offsets are zero and the slopes
    /// kept (the ends are free to turn).
    fn interpolated_states(&self, previous: &StiffResult) -> Vec<NodeState> {
        let p = &previous.nodes;
        let last = self.nodes.len() - 1;
        self.nodes
            .iter()
            .enumerate()
            .map(|(i, node)| {
                let k = p.partition_point(|q| q.md <= node.md);
                if k == 0 || k >= p.len() {
                    // Beyond its span; its bottom node itself (with its slope) when on it.
                    return match p.last() {
                        Some(a) if k == p.len() && a.md >= node.md - 1e-9 => [0.0, a.frame_slope[0], 0.0, a.frame_slope[1]],
                        _ => [0.0; 4],
                    };
                }
                let (a, b) = (&p[k - 1], &p[k]);
                let h = b.md - a.md;
                if h <= 0.0 {
                    return [a.frame_offset[0], a.frame_slope[0], a.frame_offset[1], a.frame_slope[1]];
                }
                let t = (node.md - a.md) / h;
                let (t2, t3) = (t * t, t * t * t);
                // Hermite shape functions and their derivatives in t.
                let value = [2.0 * t3 - 3.0 * t2 + 1.0, (t3 - 2.0 * t2 + t) * h, 3.0 * t2 - 2.0 * t3, (t3 - t2) * h];
                let slope = [(6.0 * t2 - 6.0 * t) / h, 3.0 * t2 - 4.0 * t + 1.0, (6.0 * t - 6.0 * t2) / h, 3.0 * t2 - 2.0 * t];
                let plane = |q: usize| {
                    let ends = [a.frame_offset[q], a.frame_slope[q], b.frame_offset[q], b.frame_slope[q]];
                    (ends.iter().zip(&value).map(|(e, n)| e * n).sum::<f64>(), ends.iter().zip(&slope).map(|(e, n)| e * n).sum::<f64>())
                };
                let ((u1, t1), (u2, t2)) = (plane(0), plane(1));
                // The held ends stay on the axis, free to turn.
                let held = i == 0 || i == last;
                [if held { 0.0 } else { u1 }, t1, if held { 0.0 } else { u2 }, t2]
            })
            .collect()
    }

    /// Number of beam elements.
    pub fn len(&self) -> usize {
        self.elements.len()
    }

    /// True without elements (never, for a model that was built).
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }

    /// Per node: the soft string's load across the hole under the node
    /// tensions `tension` (N), |w⊥ + T κ| over the node's share of its two
    /// elements, N.
    fn loads_across_the_hole(&self, tension: &[f64]) -> Vec<f64> {
        (0..self.nodes.len())
            .map(|k| {
                let share = |e: Option<&BeamElement>| {
                    e.map_or(Vec3::new(0.0, 0.0, 0.0), |e| ((Vec3::DOWN * e.w).reject(self.nodes[k].tangent) + e.curvature * tension[k]) * (0.5 * e.length))
                };
                (share(k.checked_sub(1).map(|j| &self.elements[j])) + share(self.elements.get(k))).norm()
            })
            .collect()
    }

    /// The lateral problem of `load` under the node tensions `tension`,
    /// with the rotating pipe's climb up the wall where `climbing` keeps it
    /// and the hole gives it something to climb against: a node with no
    /// load across the hole (a straight vertical hole's: no weight across
    /// it, no bend) touches the wall only by the pipe's own bending, which
    /// turns with the contact, so the climb's friction would have nothing
    /// fixed to balance it (`docs/stiff-string.md`).
    fn lateral(&self, load: &LoadCase, tension: &[f64], climbing: WallClimbing) -> LateralProblem {
        let buckled = self.sinusoidally_buckled(tension);
        let across = self.loads_across_the_hole(tension);
        // Loads below a share of an element's weight are round-off.
        let unloaded = UNLOADED_SHARE * self.elements.iter().fold(0.0f64, |m, e| m.max(e.w.abs() * e.length));
        // Rotating pipe: the rotational friction's share of the sliding velocity.
        let share: Vec<f64> = self
            .nodes
            .iter()
            .zip(buckled.iter().zip(&across))
            .map(|(n, (&b, &q))| {
                let climbs = match climbing {
                    WallClimbing::Everywhere => true,
                    WallClimbing::WhereUnbuckled => !b,
                    WallClimbing::Nowhere => false,
                };
                if climbs && q > unloaded && n.contact_radius > 0.0 {
                    load.friction_split(n.contact_radius).1 / n.contact_radius
                } else {
                    0.0
                }
            })
            .collect();
        self.lateral_problem(tension, &share)
    }

    /// Whether each node's compression under `tension` (N) exceeds the
    /// sinusoidal buckling load 2 √(EI w sin θ / r) (Dawson–Paslay) of
    /// either element next to it, r the larger radial clearance of the
    /// element's nodes (a node without clearance never buckles).
    fn sinusoidally_buckled(&self, tension: &[f64]) -> Vec<bool> {
        self.dawson_paslay_loads().iter().zip(tension).map(|(&load, &t)| -t > load).collect()
    }

    /// Each node's sinusoidal buckling load 2 √(EI w sin θ / r)
    /// (Dawson–Paslay), N: the smaller of its two elements', r the larger
    /// radial clearance of the element's nodes (infinite where there is
    /// none).
    fn dawson_paslay_loads(&self) -> Vec<f64> {
        let critical: Vec<f64> = self
            .elements
            .iter()
            .enumerate()
            .map(|(k, e)| {
                let (a, b) = (&self.nodes[k], &self.nodes[k + 1]);
                let r = a.clearance.max(b.clearance);
                let sin_inc = 0.5 * (Vec3::DOWN.reject(a.tangent).norm() + Vec3::DOWN.reject(b.tangent).norm());
                if r > 0.0 {
                    2.0 * (e.ei * e.w.max(0.0) * sin_inc / r).sqrt()
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        (0..self.nodes.len())
            .map(|k| [k.checked_sub(1).map(|j| critical[j]), critical.get(k).copied()].into_iter().flatten().fold(f64::INFINITY, f64::min))
            .collect()
    }

    /// The lateral problem under the node tensions `tension` (N) with the
    /// rotation's share of each node's sliding velocity `rotation_share`
    /// (0 to 1: the tangential friction of rotating pipe is the rotational
    /// factor times it).
    pub fn lateral_problem(&self, tension: &[f64], rotation_share: &[f64]) -> LateralProblem {
        let elements = self
            .elements
            .iter()
            .enumerate()
            .map(|(k, e)| {
                let (a, b) = (&self.nodes[k], &self.nodes[k + 1]);
                // The element's frame: the mean of its nodes' (they differ by the small turn across it).
                let (e1, e2) = ((a.e1 + b.e1).normalized(), (a.e2 + b.e2).normalized());
                let g = Vec3::DOWN * e.w;
                LateralElement {
                    length: e.length,
                    ei: e.ei,
                    tension: 0.5 * (tension[k] + tension[k + 1]),
                    lateral_weight: [g.dot(e1), g.dot(e2)],
                    curvature: [e.curvature.dot(e1), e.curvature.dot(e2)],
                }
            })
            .collect();
        let rotation_friction = self.nodes.iter().zip(rotation_share).map(|(n, s)| n.mu_rotational * s).collect();
        LateralProblem { elements, clearance: self.nodes.iter().map(|n| n.clearance).collect(), rotation_friction }
    }

    /// MD of each beam node, m.
    pub fn node_md(&self) -> Vec<f64> {
        self.nodes.iter().map(|n| n.md).collect()
    }

    /// Contact radius of each beam node, m.
    pub fn node_contact_radius(&self) -> Vec<f64> {
        self.nodes.iter().map(|n| n.contact_radius).collect()
    }

    /// Rotational friction factor at each beam node.
    pub fn node_mu_rotational(&self) -> Vec<f64> {
        self.nodes.iter().map(|n| n.mu_rotational).collect()
    }

    /// Section modulus I/c of each beam element's outer fibre, m³.
    pub fn element_section_modulus(&self) -> Vec<f64> {
        self.elements.iter().map(|e| e.section.inertia / (0.5 * e.section.od)).collect()
    }

    /// MD of each beam element's middle, m.
    pub fn element_md(&self) -> Vec<f64> {
        self.nodes.windows(2).map(|w| 0.5 * (w[0].md + w[1].md)).collect()
    }

    /// Steel mass per length of each beam element, kg/m.
    pub fn element_mass(&self) -> Vec<f64> {
        self.elements.iter().map(|e| e.mass).collect()
    }

    /// Solves one load case: the lateral beam-column under the axial force,
    /// then the axial force and torque marched from the bit with the wall's
    /// friction (split by the sliding velocity as in the soft string), the
    /// tension moved by [`StiffOptions::tension_update`], until the march
    /// gives back the tension it started from. Fails with its report rather
    /// than return an unconverged answer.
    pub fn solve(&self, load: &LoadCase, options: &StiffOptions) -> Result<StiffResult, ModelError> {
        self.solve_by(load, options, Route::Direct)
    }

    /// Solves one load case as [`StiffStringModel::solve`] does, with every
    /// lateral solve by `route`.
    pub fn solve_by(&self, load: &LoadCase, options: &StiffOptions, route: Route) -> Result<StiffResult, ModelError> {
        self.solve_from(load, options, route, None)
    }

    /// Solves as [`StiffStringModel::solve_by`] does, the lateral solve
    /// started from `previous` (a solution of a neighbouring case, e.g. the
    /// last bit depth of a trip schedule): its offsets in the hole's frame,
    /// interpolated by MD; nodes outside its span start from the guess's
    /// held ends on the axis.
    ///
    /// A direct solve that does not converge is tried again: for rotating
    /// pipe started from `previous`, first cold (from the coarse beam) with
    /// the same climb; for rotating pipe asked to climb everywhere, with the climb up the wall kept only
    /// where the pipe is not buckled (the default asks for that at once),
    /// then without it (buckled pipe presses on the wall with its
    /// own bending, which turns with it: the tangential friction of that
    /// push has nothing fixed to balance it — the pipe would whirl — and a
    /// static balance with it need not exist); on bottom, if that fails
    /// too, by [`StiffStringModel::solve_wob_continued`]. Attempts with the
    /// climb stop at their first failing lateral solve. The report says
    /// which (`wall_climbing`, `wob_steps`), and counts the iterations of
    /// every attempt.
    pub fn solve_from(&self, load: &LoadCase, options: &StiffOptions, route: Route, previous: Option<&StiffResult>) -> Result<StiffResult, ModelError> {
        let rotating = load.rpm != 0.0 && route == Route::Direct;
        let climbs = |o: &StiffOptions| rotating && o.wall_climbing != WallClimbing::Nowhere;
        let (mut messages, mut spent) = match self.solve_started(load, options, route, previous, climbs(options), None) {
            Err(ModelError::NotConverged { message, iterations, .. }) if route == Route::Direct => (vec![message], iterations),
            other => return other,
        };
        let mut attempts: Vec<(StiffOptions, Attempt)> = Vec::new();
        // A warm start that fails with the climb is tried again cold, with
        // the same climb, before less of it: which start a solve fails from
        // is the solver's path, and each fallback to less climb raises the
        // torque by up to the climb's √(1 + μ²) — a point of a schedule
        // that fell back stood a few per cent off its neighbours.
        if previous.is_some() && climbs(options) {
            attempts.push((*options, Attempt::Cold));
        }
        if rotating && options.wall_climbing == WallClimbing::Everywhere {
            attempts.push((StiffOptions { wall_climbing: WallClimbing::WhereUnbuckled, ..*options }, Attempt::Started));
        }
        let plain = StiffOptions { wall_climbing: if rotating { WallClimbing::Nowhere } else { options.wall_climbing }, ..*options };
        if plain != *options {
            attempts.push((plain, Attempt::Started));
        }
        if load.wob > 0.0 {
            attempts.push((plain, Attempt::WobContinued));
        }
        for (attempt_options, kind) in attempts {
            let attempt = match kind {
                Attempt::Cold => self.solve_started(load, &attempt_options, route, None, true, None),
                Attempt::Started => self.solve_started(load, &attempt_options, route, previous, climbs(&attempt_options), None),
                Attempt::WobContinued => self.solve_wob_continued(load, &attempt_options, previous),
            };
            match attempt {
                Ok(mut r) => {
                    r.solver.lateral_iterations += spent;
                    return Ok(r);
                }
                Err(ModelError::NotConverged { message, iterations, .. }) => {
                    spent += iterations;
                    messages.push(message);
                }
                Err(e) => return Err(e),
            }
        }
        Err(ModelError::NotConverged { item: "stiff-string solve".into(), message: messages.join("; then "), iterations: spent })
    }

    /// Solves an on-bottom case (direct route) by continuation in the
    /// weight on bit: the WOB (and the bit torque with it) raised from half
    /// of itself in steps, each solve started from the last. Pipe in the
    /// lateral buckles under the WOB; the jump from a start without it to
    /// the buckled shape is what a direct solve can fail on. A step whose
    /// solve fails (its first lateral solve, without the halving of the
    /// axial change) is halved, down to 1/64 of the WOB; a step that goes
    /// through is doubled.
    pub fn solve_wob_continued(&self, load: &LoadCase, options: &StiffOptions, previous: Option<&StiffResult>) -> Result<StiffResult, ModelError> {
        let mut reached: Option<StiffResult> = None;
        let (mut share, mut step, mut steps, mut spent) = (0.0f64, 0.5f64, 0, 0);
        while step >= MIN_LOAD_SHARE {
            let next = (share + step).min(1.0);
            let partial = LoadCase { wob: load.wob * next, bit_torque: load.bit_torque * next, ..load.clone() };
            steps += 1;
            match self.solve_started(&partial, options, Route::Direct, reached.as_ref().or(previous), true, None) {
                Ok(mut r) if next >= 1.0 => {
                    r.solver.wob_steps = steps;
                    r.solver.lateral_iterations += spent;
                    return Ok(r);
                }
                Ok(r) => {
                    spent += r.solver.lateral_iterations + r.solver.coarse_iterations;
                    (share, reached) = (next, Some(r));
                    step *= 2.0;
                }
                Err(ModelError::NotConverged { iterations, .. }) => {
                    spent += iterations;
                    step *= 0.5;
                }
                Err(e) => return Err(e),
            }
        }
        Err(ModelError::NotConverged {
            iterations: spent,
            item: "stiff-string solve".into(),
            message: format!("the continuation in the weight on bit reached {:.0} % of it in {steps} solves", 100.0 * share),
        })
    }

    /// Whether `neighbour`, this beam's converged solution of the same
    /// operation under friction factors nowhere higher than this model's,
    /// already proves this case locked, without a solve of its own: Some
    /// with Newton's target hookload (N, below zero) when it does. Only for
    /// pipe moving down without rotating, whose lateral balance holds no
    /// friction: the neighbour's lateral solution is then this case's under
    /// the neighbour's tension, and that tension is on the less compressed
    /// side of this case's balance (less friction, less drag). From that
    /// side Newton's step for the tension stops short of the balance (the
    /// axial residual is concave in the compression, `docs/stiff-string.md`),
    /// so a target the surface would have to push to hold is a lock-up — the
    /// rule the outer iteration applies to its own iterates.
    pub fn locked_beyond(&self, load: &LoadCase, options: &StiffOptions, neighbour: &StiffResult) -> Option<f64> {
        let same_beam = neighbour.nodes.len() == self.nodes.len() && neighbour.nodes.iter().zip(&self.nodes).all(|(a, b)| a.md == b.md);
        if load.axial_speed >= 0.0 || load.rpm != 0.0 || !neighbour.solver.converged || !same_beam {
            return None;
        }
        let tension: Vec<f64> = neighbour.nodes.iter().map(|q| q.effective_tension).collect();
        let sol = self.lateral(load, &tension, options.wall_climbing).solve(Some(&self.interpolated_states(neighbour)), &options.lateral);
        if !sol.converged {
            return None;
        }
        let (_, target) = self.newton_step(load, options, &tension, &sol)?;
        let hookload = target[0] + options.block_weight;
        (hookload < 0.0).then_some(hookload)
    }

    /// The tension Newton's method on the lateral and axial balances
    /// together (`coupled`) moves to from the lateral solution `sol` under
    /// `tension` (N); None when its matrix is singular.
    fn newton_step(&self, load: &LoadCase, options: &StiffOptions, tension: &[f64], sol: &LateralSolution) -> Option<(Vec<f64>, Vec<f64>)> {
        let n = self.nodes.len();
        let rise: Vec<f64> = (0..n - 1).map(|k| self.elements[k].w * (self.nodes[k + 1].tvd - self.nodes[k].tvd)).collect();
        let friction: Vec<f64> = self
            .nodes
            .iter()
            .enumerate()
            .map(|(k, node)| if k == 0 || k + 1 == n { 0.0 } else { node.mu_axial * load.friction_split(node.contact_radius).0 })
            .collect();
        let axial = AxialBalance { rise: &rise, friction: &friction, bottom: -load.wob };
        let problem = self.lateral(load, tension, options.wall_climbing);
        let sys = problem.prepare(Some(&sol.states()), &options.lateral);
        let (lateral_step, step) = coupled::newton_step(&problem, &sys, &axial, tension)?;
        Some((lateral_step, tension.iter().zip(&step).map(|(t, d)| t + d).collect()))
    }

    /// [`StiffStringModel::solve_from`]; with `first_failure_ends`, the
    /// first lateral solve that fails ends it (no continuation in the axial
    /// load: the coarse model's attempt, which only saves time when it
    /// goes through at once). `first_lateral`, when given, are the settings
    /// of the first lateral solve instead of `options.lateral`.
    fn solve_started(
        &self,
        load: &LoadCase,
        options: &StiffOptions,
        route: Route,
        previous: Option<&StiffResult>,
        first_failure_ends: bool,
        first_lateral: Option<&LateralOptions>,
    ) -> Result<StiffResult, ModelError> {
        load.validate()?;
        // Without a neighbouring solution, the coarse model's (when it
        // solves) starts a direct solve (the time-integration route, the
        // reference, starts from the guess at rest).
        let (coarse, coarse_failure) = match (previous, &self.coarse, route) {
            (None, Some(coarse), Route::Direct) => {
                let quick = StiffOptions {
                    // On bottom the coarse attempt's lateral solves after
                    // the first (warm, under a more compressed tension,
                    // where they mostly fail on the buckling lateral: 300
                    // wasted steps on the example's rotary drilling) give up
                    // at their first stage that does not converge; off
                    // bottom a stage that runs out is often followed by
                    // ones that converge (the rotating trips' coarse starts)
                    // — for pipe moving down without rotating only when it
                    // ran out nearer a balance than the stage before: the
                    // example's slackoff at 14,000, 20,000 and 22,840 ft
                    // then ends its failing coarse attempt after 196 or 240
                    // steps instead of 376 or 420, the same answers (at
                    // 18,000 ft it ran out at 761 N, then at 143 N, then
                    // went through).
                    lateral: LateralOptions {
                        max_iterations: options.lateral.max_iterations.min(COARSE_STAGE_BUDGET),
                        stage_shortfall: if load.wob > 0.0 {
                            StageShortfall::GiveUp
                        } else if load.axial_speed < 0.0 && load.rpm == 0.0 {
                            StageShortfall::GiveUpWhenWorse
                        } else {
                            StageShortfall::Continue
                        },
                        ..options.lateral
                    },
                    // Only a start: its outer iteration need not reach
                    // the full solve's tolerance, which that one's own
                    // (warm, a few steps each) outer iterations reach.
                    tolerance: options.tolerance.max(COARSE_TOLERANCE),
                    ..*options
                };
                // On bottom its first lateral solve, from the guess, has a
                // larger budget and lets its softest stage run out: the
                // buckled lateral's shape forms there (COARSE_COLD_BUDGET).
                let cold = LateralOptions {
                    max_iterations: options.lateral.max_iterations.min(COARSE_COLD_BUDGET),
                    stage_shortfall: StageShortfall::GiveUpPastTheSoftest,
                    ..options.lateral
                };
                match coarse.solve_started(load, &quick, route, None, true, (load.wob > 0.0).then_some(&cold)) {
                    Ok(r) => (Some(r), None),
                    Err(ModelError::NotConverged { iterations, .. }) => (None, Some(iterations)),
                    Err(_) => (None, None),
                }
            }
            _ => (None, None),
        };
        // The coarse attempt's steps count whether it went through or not.
        let coarse_iterations = coarse.as_ref().map_or(0, |c| c.solver.lateral_iterations + c.solver.coarse_iterations) + coarse_failure.unwrap_or(0);
        let previous = previous.or(coarse.as_ref());
        let mass: Vec<f64> = self.elements.iter().map(|e| e.mass).collect();
        let n = self.nodes.len();
        // Frictionless start: the weight below each node.
        let mut tension = vec![0.0; n];
        let mut torque = vec![0.0; n];
        let march = |wall: &[f64], tension: &mut [f64], torque: &mut [f64]| {
            tension[n - 1] = -load.wob;
            torque[n - 1] = load.bit_torque;
            for k in (0..n - 1).rev() {
                let e = &self.elements[k];
                let node = &self.nodes[k];
                let (axial, arm) = load.friction_split(node.contact_radius);
                // The end nodes are held on the axis: their reaction is no wall contact.
                let f_wall = if k == 0 { 0.0 } else { wall[k] };
                tension[k] = tension[k + 1] + e.w * (self.nodes[k + 1].tvd - node.tvd) + node.mu_axial * axial * f_wall;
                torque[k] = torque[k + 1] + node.mu_rotational * arm * f_wall;
            }
        };
        // Off bottom, start from the soft string's tension: the wall force at
        // each node the weight across the hole and the tension's pull round
        // the bend, |w⊥ + T κ| over the node's share of length, marched to a
        // fixed point (a few sweeps; the beam then corrects it). On bottom
        // the first solve under that estimate of the compressed part failed
        // more often than under the frictionless tension: start from that.
        march(&vec![0.0; n], &mut tension, &mut torque);
        let frictionless = tension.clone();
        let sweeps = if load.wob > 0.0 { 0 } else { SOFT_START_SWEEPS };
        for _ in 0..sweeps {
            let wall = self.loads_across_the_hole(&tension);
            march(&wall, &mut tension, &mut torque);
        }
        // The coarse solution's tension, where there is one, is nearer.
        if let Some(coarse) = &coarse {
            let c = &coarse.nodes;
            for (t, node) in tension.iter_mut().zip(&self.nodes) {
                let k = c.partition_point(|q| q.md <= node.md).clamp(1, c.len() - 1);
                let (a, b) = (&c[k - 1], &c[k]);
                let s = if b.md > a.md { ((node.md - a.md) / (b.md - a.md)).clamp(0.0, 1.0) } else { 0.0 };
                *t = a.effective_tension + s * (b.effective_tension - a.effective_tension);
            }
        }
        // A solution on this same beam (another friction factor, say) is
        // nearer still: its wall forces marched with this case's friction.
        let same_beam = previous.filter(|p| p.nodes.len() == n && p.nodes.iter().zip(&self.nodes).all(|(a, b)| a.md == b.md));
        if let Some(p) = same_beam {
            let wall: Vec<f64> = p.nodes.iter().map(|q| q.wall_force).collect();
            march(&wall, &mut tension, &mut torque);
        } else if let Some(p) = previous.filter(|_| coarse.is_none()) {
            // Another bit depth's solution: its wall forces along the
            // string, marched with this case's friction (the soft string's
            // tension leaves out what the beam's contacts add, buckled
            // pipe's above all).
            // A lock-up's last iterate (not a balance) at a shallower bit:
            // its tension, carried along the string, is on the less
            // compressed side of this deeper case's iterates (the drag
            // grows as the string goes deeper), and starts them; from a
            // deeper bit it would be on the compressed side, and the
            // soft string's tension stays.
            let shallower = self.nodes.last().zip(p.nodes.last()).is_some_and(|(a, b)| b.md <= a.md);
            if p.solver.converged {
                march(&self.wall_forces_along_the_string(p), &mut tension, &mut torque);
            } else if shallower {
                tension = self.tension_along_the_string(p);
            }
        }
        // A start interpolated from another beam (the coarse one's, or
        // another bit depth's) is rough: its contacts are not this beam's.
        // So is one from this beam where the load compresses no pipe (off
        // bottom, not moving down): its one balance is reached sooner by
        // the staged solve from it at once than by Newton with the final
        // wall first (the example's broomstick every 3,000 ft: pick-up
        // 4.2 → 2.6 s, rotating off bottom 4.3 → 2.2 s, the same answers
        // to 10⁻⁶). Compressed pipe that does not rotate keeps the near
        // start: its balances are several, and the staged solve from it
        // moved 26 of 151 points to others (up to 7 %) for 7 % less time.
        // Rotating pipe does not: from another friction pair's balance,
        // whose climb is another, Newton with the final wall had its first
        // steps refused down to a pseudo-time of 10³ and failed in its 15
        // steps where the staged solve from the same start went through in
        // 40 full steps (the example's rotary-drilling chart every 100 ft:
        // 110,540 → 95,944 full-beam steps, 146.6 → 115.7 s of CPU, every
        // torque within 0.33 %, the median 10⁻¹³; reaming every 500 ft
        // 11,727 → 8,511 steps, the same answers to 10⁻⁸).
        let compressing = load.wob > 0.0 || load.axial_speed < 0.0;
        let mut start_is_near = same_beam.is_some() && compressing && load.rpm == 0.0;
        // A staged solve from this beam's own solution (another friction
        // pair's) need not find which nodes touch: its first lateral solve
        // stiffens the wall from SAME_BEAM_STAGES.
        let from_this_beam = same_beam.is_some();
        let scale = self.elements.iter().map(|e| e.w.abs() * e.length).sum::<f64>().max(1.0);
        let mut start: Option<Vec<NodeState>> = previous.map(|p| self.interpolated_states(p));
        let mut report = SolverReport {
            outer_iterations: 0,
            lateral_iterations: 0,
            residual: 0.0,
            axial_change: f64::INFINITY,
            max_penetration: 0.0,
            converged: false,
            time_steps: 0,
            coarse_iterations,
            wob_steps: 0,
            wall_climbing: options.wall_climbing,
            newton_steps: 0,
        };
        let mut solution = None;
        // The tension of the last converged lateral solve (at first the
        // frictionless one), and the share of the change taken towards the
        // next: halved when the lateral solve fails under the new
        // compression, doubled back after a success (a continuation in the
        // axial load) — but only after two successes in a row, and never
        // again to a change of the tension as large as one that failed
        // (moving down, the string grows more compressed with every
        // iterate while they run to a lock-up: a full step that failed
        // once fails again, each time at the cost of a whole staged solve).
        let mut base = frictionless;
        let mut share = 1.0;
        let mut failed_change = f64::INFINITY;
        let mut successes_in_a_row = 0;
        let newton = options.tension_update == TensionUpdate::Newton;
        let largest_change = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
        // Moving down, a coarse attempt that failed says the start's
        // compression (the soft string's) is more than a lateral solve
        // follows at once: the first outer iteration goes half-way, and
        // no later one to a change as large, as after a failure of the
        // full beam's own — which is spared (the example's locked
        // slackoff: a 1,000-step failure) — but the share is not held at
        // ½ after it (a slackoff that then converges keeps Newton's pace).
        // On bottom the start is the frictionless tension itself, and the
        // first change of compression is the first Newton step's: for pipe
        // that does not rotate (whose lateral balance has no friction, so a
        // failed coarse attempt can only be the compression's) that step
        // goes half-way in the same way (the example's locked sliding: the
        // full step's lateral solve failed after 1,015 steps).
        let mut lateral_failed = false;
        // Whether the longer lateral solve (LONGER_SOLVE_SHARE) was tried.
        let mut longer_tried = false;
        let first_change = largest_change(&tension, &base);
        let halve_first_change = coarse_failure.is_some() && load.axial_speed < 0.0;
        let mut halve_first_newton = halve_first_change && first_change == 0.0 && load.rpm == 0.0;
        if halve_first_change && first_change > 0.0 {
            share = 0.5;
            failed_change = first_change;
            for (t, b) in tension.iter_mut().zip(&base) {
                *t = b + 0.5 * (*t - b);
            }
        }
        let locked = |hookload: f64, outer: usize, last_iterate: StiffResult| ModelError::Locked {
            item: "stiff-string solve".into(),
            message: format!(
                "the wall's friction holds the string (the hookload would fall to {:.1} kN after {outer} outer iterations: the surface would have to push)",
                hookload / 1e3
            ),
            last_iterate: Some(Box::new(last_iterate)),
        };
        while report.outer_iterations < options.max_iterations {
            report.outer_iterations += 1;
            let problem = self.lateral(load, &tension, options.wall_climbing);
            let lateral = first_lateral.filter(|_| report.outer_iterations == 1).unwrap_or(&options.lateral);
            let sol = match route {
                Route::Direct => match start.as_deref() {
                    Some(rough) if !start_is_near && from_this_beam && report.outer_iterations == 1 => {
                        problem.solve_from_rough(rough, &LateralOptions { stiffening_stages: SAME_BEAM_STAGES, ..*lateral })
                    }
                    Some(rough) if !start_is_near => problem.solve_from_rough(rough, lateral),
                    near => problem.solve(near, lateral),
                },
                Route::TimeIntegration(dynamic) => {
                    let (sol, step) = problem.settle(start.as_deref(), &mass, &dynamic);
                    report.time_steps += step.steps;
                    sol
                }
            };
            let longer_due = !sol.converged && share <= LONGER_SOLVE_SHARE && start_is_near && !first_failure_ends && !longer_tried;
            let sol = match (route, start.as_deref()) {
                (Route::Direct, Some(near)) if longer_due => {
                    longer_tried = true;
                    report.lateral_iterations += sol.iterations;
                    let longer = LateralOptions {
                        max_iterations: lateral.max_iterations.saturating_mul(LONGER_STAGE_FACTOR),
                        stage_shortfall: StageShortfall::GiveUpPastTheSoftest,
                        ..*lateral
                    };
                    problem.solve(Some(near), &longer)
                }
                _ => sol,
            };
            report.lateral_iterations += sol.iterations;
            report.residual = sol.residual;
            report.max_penetration = sol.max_penetration;
            if !sol.converged {
                if share < MIN_LOAD_SHARE || first_failure_ends {
                    solution = Some(sol);
                    break;
                }
                failed_change = failed_change.min(largest_change(&tension, &base));
                lateral_failed = true;
                successes_in_a_row = 0;
                share *= 0.5;
                for (t, b) in tension.iter_mut().zip(&base) {
                    *t = b + 0.5 * (*t - b);
                }
                continue;
            }
            let wall: Vec<f64> = sol.wall_force.iter().map(|f| f[0].hypot(f[1])).collect();
            let (mut t_new, mut m_new) = (vec![0.0; n], vec![0.0; n]);
            march(&wall, &mut t_new, &mut m_new);
            // Moving down, compression raises the wall force and the wall's
            // friction raises compression: the iterates only grow. Once the
            // string would have to be pushed from surface, it is locked.
            // Newton's iterates keep to that side too: the drag grows
            // with the compression at an increasing rate (buckled pipe
            // presses harder the more it is pushed), so the axial
            // balance's residual is concave in the compression and each
            // Newton step stops short of the balance (docs/stiff-string.md).
            if load.axial_speed < 0.0 && t_new[0] + options.block_weight < 0.0 {
                return Err(locked(t_new[0] + options.block_weight, report.outer_iterations, self.result(&sol, &tension, &m_new, report, options)));
            }
            report.axial_change = t_new.iter().zip(&tension).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            torque = m_new;
            start = Some(sol.states());
            start_is_near = true;
            let done = report.axial_change <= options.tolerance * scale;
            if done {
                tension = t_new;
                report.converged = true;
                solution = Some(sol);
                break;
            }
            base.clone_from(&tension);
            successes_in_a_row += 1;
            // Moving down, a failure says the full change overshoots what
            // the lateral solve can follow: the share stays at most half.
            let ceiling = if load.axial_speed < 0.0 && lateral_failed { 0.5 } else { 1.0 };
            if successes_in_a_row >= 2 || failed_change.is_infinite() {
                share = (2.0 * share).min(ceiling);
            }
            // Newton's step for the tension (direct route): the coupled
            // step from this lateral solution; else the fixed point's.
            let (target, lateral_step) = match route {
                Route::Direct if newton => match self.newton_step(load, options, &base, &sol) {
                    Some((lateral_step, target)) => {
                        report.newton_steps += 1;
                        (target, Some(lateral_step))
                    }
                    None => (t_new, None),
                },
                _ => (t_new, None),
            };
            // Newton's target is on that side too: moving down, a target
            // that needs the surface to push is a lock-up.
            if load.axial_speed < 0.0 && target[0] + options.block_weight < 0.0 {
                return Err(locked(target[0] + options.block_weight, report.outer_iterations, self.result(&sol, &base, &torque, report, options)));
            }
            let change = largest_change(&target, &base);
            if std::mem::take(&mut halve_first_newton) {
                failed_change = failed_change.min(change);
            }
            while share * change >= FAILED_CHANGE_SHARE * failed_change && share > MIN_LOAD_SHARE {
                share *= 0.5;
            }
            for ((t, b), target) in tension.iter_mut().zip(&base).zip(&target) {
                *t = b + share * (target - b);
            }
            // The lateral solve under the new tension starts from the
            // coupled step's prediction of the lateral state.
            if let (Some(step), Some(states)) = (lateral_step, start.as_mut()) {
                for (state, d) in states.iter_mut().zip(step.chunks_exact(4)) {
                    for (v, dv) in state.iter_mut().zip(d) {
                        *v += share * dv;
                    }
                }
            }
            solution = Some(sol);
        }
        let sol = solution.expect("at least one outer iteration runs");
        if !report.converged {
            return Err(ModelError::NotConverged {
                iterations: report.lateral_iterations + report.coarse_iterations,
                item: "stiff-string solve".into(),
                message: format!(
                    "did not converge after {} outer and {} lateral iterations: lateral residual {:.3e} N, axial change {:.3e} N, penetration {:.3e} m",
                    report.outer_iterations, report.lateral_iterations, report.residual, report.axial_change, report.max_penetration
                ),
            });
        }
        Ok(self.result(&sol, &tension, &torque, report, options))
    }

    /// The outputs of the lateral solution `sol` under `tension` (N) and
    /// `torque` (N·m) at every node, with the solver's `report`.
    fn result(&self, sol: &LateralSolution, tension: &[f64], torque: &[f64], report: SolverReport, options: &StiffOptions) -> StiffResult {
        let nodes: Vec<StiffNode> = self
            .nodes
            .iter()
            .enumerate()
            .map(|(k, node)| {
                let u = node.e1 * sol.offset[k][0] + node.e2 * sol.offset[k][1];
                // From the high side; in a vertical hole, which has none,
                // from north (as a magnetic toolface is read there).
                let high = (-Vec3::DOWN).reject(node.tangent);
                let reference = if high.norm() > 1e-9 { high } else { Vec3::new(1.0, 0.0, 0.0).reject(node.tangent) };
                let angle = if reference.norm() > 1e-9 && u.norm() > 0.0 {
                    let reference = reference.normalized();
                    let right = node.tangent.cross(reference);
                    u.dot(right).atan2(u.dot(reference)).to_degrees().rem_euclid(360.0)
                } else {
                    f64::NAN
                };
                let f = sol.wall_force[k][0].hypot(sol.wall_force[k][1]);
                let (true_tension, stress) = self.node_stresses(k, tension[k], torque[k], sol.bending_moment[k]);
                StiffNode {
                    md: node.md,
                    lateral_offset: u.norm(),
                    contact_angle_deg: angle,
                    in_contact: f > 0.0,
                    clearance: node.clearance,
                    frame_offset: sol.offset[k],
                    frame_slope: sol.slope[k],
                    wall_force: f,
                    effective_tension: tension[k],
                    torque: torque[k],
                    bending_moment: sol.bending_moment[k],
                    true_tension,
                    wall_force_per_length: f / self.tributary_length(k),
                    stress,
                }
            })
            .collect();
        let bit = sol.end_reactions[1];
        let joints = self
            .connections
            .iter()
            .map(|&(c, half)| {
                let (lo, hi) = (nodes.partition_point(|n: &StiffNode| n.md < c - half - 1e-9), nodes.partition_point(|n: &StiffNode| n.md <= c + half + 1e-9));
                (c, nodes[lo..hi].iter().map(|n| n.wall_force).sum())
            })
            .collect();
        let buckled = self.buckled_runs(sol, tension);
        StiffResult {
            nodes,
            hookload: tension[0] + options.block_weight,
            surface_torque: torque[0],
            bit_side_force: bit[0].hypot(bit[1]),
            joints,
            buckled,
            solver: report,
        }
    }

    /// `other`'s wall force at each of this beam's nodes, N: its force per
    /// length at the same distance from the bit (between its nodes, linear
    /// in MD) over the node's share of length; zero where `other` does not
    /// reach. Another bit depth's string is this one moved along the hole,
    /// so its tool joints, which carry most of the contact, fall on this
    /// beam's; taken at the same MD they would
    /// fall on pipe bodies (the example's slackoff over eight depths from
    /// 17,700 ft, each pair started from its own last depth: 197 full-beam
    /// steps a solve by the distance from the bit, 484 at the same MD, 243
    /// from the soft string's tension; its pick-up chart every 100 ft,
    /// each pair from the last: 41,148 steps against 46,641).
    pub fn wall_forces_along_the_string(&self, other: &StiffResult) -> Vec<f64> {
        self.along_the_string(other, |q| q.wall_force_per_length)
            .into_iter()
            .enumerate()
            .map(|(k, per_length)| per_length.map_or(0.0, |f| f * self.tributary_length(k)))
            .collect()
    }

    /// `other`'s effective tension at each of this beam's nodes, N: at the
    /// same distance from the bit (between its nodes, linear in MD); above
    /// `other`'s top, where this string is longer, its top tension and the
    /// weight of the pipe added above it, without friction.
    pub fn tension_along_the_string(&self, other: &StiffResult) -> Vec<f64> {
        let carried = self.along_the_string(other, |q| q.effective_tension);
        let mut tension = vec![other.nodes.last().map_or(0.0, |q| q.effective_tension); self.nodes.len()];
        for k in (0..self.nodes.len()).rev() {
            tension[k] = match (carried[k], tension.get(k + 1)) {
                (Some(t), _) => t,
                (None, Some(&below)) => below + self.elements[k].w * (self.nodes[k + 1].tvd - self.nodes[k].tvd),
                (None, None) => tension[k],
            };
        }
        tension
    }

    /// `value` of `other`'s nodes at each of this beam's nodes, at the same
    /// distance from the bit, linear in MD between `other`'s nodes; None
    /// where `other` does not reach (above its top, or below its bit).
    fn along_the_string(&self, other: &StiffResult, value: impl Fn(&StiffNode) -> f64) -> Vec<Option<f64>> {
        let q = &other.nodes;
        let (Some(bit), Some(other_bit)) = (self.nodes.last(), q.last()) else { return vec![None; self.nodes.len()] };
        let shift = bit.md - other_bit.md;
        self.nodes
            .iter()
            .map(|node| {
                let md = node.md - shift;
                let j = q.partition_point(|a| a.md <= md);
                if j == 0 || j >= q.len() {
                    return (j == q.len() && (md - other_bit.md).abs() < 1e-9).then(|| value(other_bit));
                }
                let (a, b) = (&q[j - 1], &q[j]);
                let s = if b.md > a.md { (md - a.md) / (b.md - a.md) } else { 0.0 };
                Some(value(a) + s * (value(b) - value(a)))
            })
            .collect()
    }

    /// Half the length of the elements next to node `k`, m: the share of
    /// the string its wall force acts on.
    fn tributary_length(&self, k: usize) -> f64 {
        let side = |e: Option<&BeamElement>| e.map_or(0.0, |e| 0.5 * e.length);
        side(k.checked_sub(1).and_then(|j| self.elements.get(j))) + side(self.elements.get(k))
    }

    /// The true axial force (N) at node `k` under effective `tension` (N),
    /// and the stresses there with `torque` (N·m) and the beam's own
    /// `bending_moment` (N·m): the true force from the pressures on the
    /// section of the element above (the soft string's convention), the
    /// stresses of whichever adjacent section (pipe body or tool joint)
    /// has the higher von Mises, each with its own true force.
    fn node_stresses(&self, k: usize, tension: f64, torque: f64, bending_moment: f64) -> (f64, Stresses) {
        let node = &self.nodes[k];
        let true_force = |s: &Section| s.true_force(tension, node.inside_pressure, node.outside_pressure);
        let at = |s: &Section| {
            let loads = NodeLoads {
                true_tension: true_force(s),
                effective_tension: tension,
                torque,
                // The hole's bending term E κ c of a section without joints
                // is the beam's own M c / I with κ = M / (EI).
                curvature: bending_moment / (s.youngs_modulus * s.inertia),
                inside_pressure: node.inside_pressure,
                outside_pressure: node.outside_pressure,
                ..NodeLoads::default()
            };
            stress::stresses(s, &loads)
        };
        let above = &self.elements[k.saturating_sub(1).min(self.elements.len() - 1)].section;
        let stress = [k.checked_sub(1), (k < self.elements.len()).then_some(k)]
            .into_iter()
            .flatten()
            .map(|j| at(&self.elements[j].section))
            .fold(None, |worst: Option<Stresses>, s| match worst {
                Some(w) if w.von_mises >= s.von_mises => Some(w),
                _ => Some(s),
            })
            .unwrap_or_else(|| at(above));
        (true_force(above), stress)
    }

    /// Where the lateral solution `sol` under `tension` (N) is buckled by
    /// its own shape ([`buckled::buckled_runs`]): each node's push is its
    /// elements' mean weight across the hole plus the tension's pull round
    /// the bend, T κ, the side the soft string presses it to.
    fn buckled_runs(&self, sol: &LateralSolution, tension: &[f64]) -> Vec<BuckledInterval> {
        // The body's onset about each node (a tool joint's own is higher:
        // the soft string too buckles on the body's clearance).
        let loads = self.dawson_paslay_loads();
        let onsets: Vec<f64> = self
            .nodes
            .iter()
            .map(|node| {
                let (lo, hi) = (self.nodes.partition_point(|n| n.md < node.md - BODY_REACH), self.nodes.partition_point(|n| n.md <= node.md + BODY_REACH));
                loads[lo..hi].iter().copied().fold(f64::INFINITY, f64::min)
            })
            .collect();
        // Each element's push (per length) across the hole, then each
        // node's as the length-weighted mean over BODY_REACH either side: the
        // side a stiff pipe is pressed to, which does not follow doglegs
        // shorter than its bending length.
        let pushes: Vec<Vec3> = self
            .elements
            .iter()
            .enumerate()
            .map(|(k, e)| (Vec3::DOWN * e.w).reject(self.nodes[k].tangent) + e.curvature * (0.5 * (tension[k] + tension[k + 1])))
            .collect();
        let samples: Vec<ShapeSample> = self
            .nodes
            .iter()
            .enumerate()
            .map(|(k, node)| {
                let adjacent: Vec<&BeamElement> =
                    [k.checked_sub(1), (k < self.elements.len()).then_some(k)].into_iter().flatten().map(|j| &self.elements[j]).collect();
                let (lo, hi) = (self.nodes.partition_point(|n| n.md < node.md - BODY_REACH), self.nodes.partition_point(|n| n.md <= node.md + BODY_REACH));
                let push = (lo..hi.max(lo + 1).min(self.elements.len())).fold(Vec3::new(0.0, 0.0, 0.0), |p, j| p + pushes[j] * self.elements[j].length);
                ShapeSample {
                    md: node.md,
                    offset: sol.offset[k],
                    push: [push.dot(node.e1), push.dot(node.e2)],
                    clearance: node.clearance,
                    tension: tension[k],
                    ei: adjacent.iter().map(|e| e.ei).fold(f64::INFINITY, f64::min),
                    onset: onsets[k],
                }
            })
            .collect();
        buckled::buckled_runs(&samples)
    }
}
