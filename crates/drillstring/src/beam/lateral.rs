//! Lateral statics of a stepped beam-column in a hole, with a penalty wall.
//!
//! The hole's centreline carries a frame (e₁, e₂) at every node; the pipe's
//! centre is offset from it by u = (u₁, u₂) with slopes θ = u′. Linearised
//! about the centreline, each plane obeys
//!
//! ```text
//! EI u⁗ − T u″ = q + T κ − EI κ″ + f_wall
//! ```
//!
//! (q the weight across the hole, κ the hole's curvature components, T the
//! effective tension), discretised with cubic Hermite beam-column elements:
//! bending stiffness, consistent geometric stiffness from T, consistent
//! loads for q and T κ, and the end moments ±EI κ of the hole's curvature
//! (they cancel where κ is continuous and leave the moment of a curvature
//! jump). The wall acts at nodes: where |u| exceeds the node's radial
//! clearance c it pushes back with `k (|u| − c)` along u/|u|, k the penalty
//! stiffness. Newton's method, globalised by pseudo-transient continuation
//! and a line search on the energy and the residual, solves the system, the
//! wall stiffened in steps; each solve reports its iterations, residual,
//! largest penetration and whether it converged. Derivation:
//! `docs/stiff-string.md`.

use super::banded::{Banded, BandedCholesky, BandedLu};
use std::ops::Range;

/// One element between nodes i and i + 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralElement {
    /// Length, m.
    pub length: f64,
    /// Bending stiffness, N·m².
    pub ei: f64,
    /// Effective tension, N (negative in compression).
    pub tension: f64,
    /// Weight across the hole per length in the frame (e₁, e₂), N/m.
    pub lateral_weight: [f64; 2],
    /// Curvature of the hole in the frame (e₁, e₂), 1/m.
    pub curvature: [f64; 2],
}

/// The beam, its wall and its ends.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralProblem {
    /// Elements, in order.
    pub elements: Vec<LateralElement>,
    /// Radial clearance at each node (elements + 1), m.
    pub clearance: Vec<f64>,
    /// Tangential friction factor at each node for rotating pipe (the
    /// rotational factor times the rotation's share of the sliding
    /// velocity), or empty for none. Pipe turning clockwise looking
    /// down-hole (right-handed about the tangent e₁ × e₂) is pushed by the
    /// wall's friction along −(t × n), so it climbs the wall.
    pub rotation_friction: Vec<f64>,
}

/// Settings of the lateral solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralOptions {
    /// Penalty stiffness of the wall as a multiple of EI / (1 m)³ of the
    /// stiffer section next to the node (default 10⁴).
    pub penalty_factor: f64,
    /// Residual tolerance, relative to the largest nodal load (default 10⁻⁹).
    pub tolerance: f64,
    /// Newton iterations allowed a stage of the wall's stiffening (default 200).
    pub max_iterations: usize,
    /// What a stage of the wall's stiffening does when it does not
    /// converge within its iterations (default: the next, stiffer stage
    /// takes over from where it stands).
    pub stage_shortfall: StageShortfall,
    /// Stages by which a staged solve stiffens the wall, ×10 each, to its
    /// final penalty (default 4: from 10⁻⁴ of it, soft enough for a start
    /// far from the balance to find which nodes touch).
    pub stiffening_stages: usize,
}

/// What a lateral solve does when a stage of the wall's stiffening runs out
/// of iterations without converging.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StageShortfall {
    /// The next, stiffer stage takes over from where it stands.
    Continue,
    /// The solve gives up: for an attempt that only pays when it goes
    /// through at once (the coarse beam's warm solves on bottom).
    GiveUp,
    /// The solve gives up at any stage but the softest, which only finds
    /// which nodes touch: a compressed lateral's buckled shape forms there
    /// from a straight start and may settle only in the next stage (the
    /// coarse beam's cold start on bottom).
    GiveUpPastTheSoftest,
    /// The solve gives up at a stage past the softest that ends with a
    /// larger residual than the stage before it ended with (the stiffer
    /// wall only pushed it further from a balance); one that ran out
    /// nearer to it is followed by the next (the coarse beam's cold start
    /// of pipe moving down without rotating).
    GiveUpWhenWorse,
}

impl Default for LateralOptions {
    fn default() -> Self {
        LateralOptions {
            penalty_factor: 1e4,
            tolerance: 1e-9,
            max_iterations: 200,
            stage_shortfall: StageShortfall::Continue,
            stiffening_stages: STIFFENING_STAGES,
        }
    }
}

/// What a lateral solve found.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralSolution {
    /// Offset of the pipe's centre from the hole's at each node, m.
    pub offset: Vec<[f64; 2]>,
    /// Slope of the offset at each node.
    pub slope: Vec<[f64; 2]>,
    /// Force of the wall on the pipe at each node, N.
    pub wall_force: Vec<[f64; 2]>,
    /// Bending moment of the pipe at each node, N·m (magnitude).
    pub bending_moment: Vec<f64>,
    /// Forces the two held ends (first node, last node) exert on the pipe
    /// to keep it on the hole's axis, N: the bit's side force at a centred bit.
    pub end_reactions: [[f64; 2]; 2],
    /// Newton iterations used.
    pub iterations: usize,
    /// Largest nodal residual, N.
    pub residual: f64,
    /// Largest penetration of the wall, m.
    pub max_penetration: f64,
    /// True when the residual met the tolerance.
    pub converged: bool,
}

impl LateralSolution {
    /// Each node's state (offsets and slopes): a start for a neighbouring solve.
    pub fn states(&self) -> Vec<NodeState> {
        self.offset.iter().zip(&self.slope).map(|(u, t)| [u[0], t[0], u[1], t[1]]).collect()
    }
}

/// The wall's push (N) and its derivative (N/m) at penetration `gap` (m):
/// `k (g − δ/2)` beyond δ, `k g² / (2δ)` over 0 < g < δ, nothing before — a
/// penalty whose stiffness grows smoothly from zero, so that Newton does not
/// chatter on nodes at the edge of contact.
#[inline]
fn wall_law(gap: f64, k: f64, delta: f64) -> (f64, f64) {
    if gap <= 0.0 {
        (0.0, 0.0)
    } else if gap < delta {
        (k * gap * gap / (2.0 * delta), k * gap / delta)
    } else {
        (k * (gap - 0.5 * delta), k)
    }
}

/// The energy stored by [`wall_law`] at penetration `gap`, J.
#[inline]
fn wall_energy(gap: f64, k: f64, delta: f64) -> f64 {
    if gap <= 0.0 {
        0.0
    } else if gap < delta {
        k * gap.powi(3) / (6.0 * delta)
    } else {
        k * delta * delta / 6.0 + 0.5 * k * ((gap - 0.5 * delta).powi(2) - 0.25 * delta * delta)
    }
}

/// Stiffness of the faint spring holding every node to the axis, as a
/// fraction of the wall's (its force at the wall is about 10⁻¹² × penalty ×
/// clearance, a fraction of a newton).
const FAINT: f64 = 1e-12;

/// Length over which the wall's penalty matches the pipe's bending
/// stiffness, m: k = factor × EI / L³ of the stiffer adjacent section.
const PENALTY_LENGTH: f64 = 1.0;

/// The unknowns (u, θ at both nodes) of element `e_idx` in `plane`.
pub(super) fn element_dofs(e_idx: usize, plane: usize) -> [usize; 4] {
    [e_idx * DOF + 2 * plane, e_idx * DOF + 2 * plane + 1, (e_idx + 1) * DOF + 2 * plane, (e_idx + 1) * DOF + 2 * plane + 1]
}

/// One plane of an element: its stiffness (bending and geometric) and its
/// loads (the uniform weight and tension's pull, the curvature's end moments).
fn element_system(e: &LateralElement, plane: usize) -> ([[f64; 4]; 4], [f64; 4]) {
    let h = e.length;
    let b = e.ei / h.powi(3);
    let bending = [
        [12.0, 6.0 * h, -12.0, 6.0 * h],
        [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
        [-12.0, -6.0 * h, 12.0, -6.0 * h],
        [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
    ];
    let geometric = geometric_stiffness(h);
    let mut ke = [[0.0; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            ke[r][c] = b * bending[r][c] + e.tension * geometric[r][c];
        }
    }
    // Uniform load (weight and the tension's pull round the bend).
    let q = e.lateral_weight[plane] + e.tension * e.curvature[plane];
    // The hole's curvature bends the pipe: end moments ±EI κ.
    let m = e.ei * e.curvature[plane];
    (ke, [q * h / 2.0, q * h * h / 12.0 + m, q * h / 2.0, -q * h * h / 12.0 - m])
}

/// The consistent geometric stiffness of a Hermite element of length `h`
/// (m) per newton of tension: ∂K_e/∂T, 1/m.
pub(super) fn geometric_stiffness(h: f64) -> [[f64; 4]; 4] {
    let g = 1.0 / (30.0 * h);
    [
        [36.0 * g, 3.0 * h * g, -36.0 * g, 3.0 * h * g],
        [3.0 * h * g, 4.0 * h * h * g, -3.0 * h * g, -h * h * g],
        [-36.0 * g, -3.0 * h * g, 36.0 * g, -3.0 * h * g],
        [3.0 * h * g, -h * h * g, -3.0 * h * g, 4.0 * h * h * g],
    ]
}

/// The consistent load of the tension's pull round the bend per newton of
/// tension, on one plane of an element of length `h` (m) and hole
/// curvature `kappa` (1/m) in that plane: ∂f_e/∂T.
pub(super) fn bend_load_per_tension(h: f64, kappa: f64) -> [f64; 4] {
    [kappa * h / 2.0, kappa * h * h / 12.0, kappa * h / 2.0, -kappa * h * h / 12.0]
}

/// Degrees of freedom per node: u₁, θ₁, u₂, θ₂.
pub(super) const DOF: usize = 4;

/// One node's unknowns (u₁ m, θ₁, u₂ m, θ₂): what a solve may start from.
pub type NodeState = [f64; DOF];

/// Half-bandwidth of the system: an element couples a plane's (u, θ) at
/// its two nodes, DOF + 1 apart at most (u₁ at the first node to θ₁ at the
/// second); the wall couples u₁ and u₂ of a node, 2 apart.
const HALF_BANDWIDTH: usize = DOF + 1;

/// The lateral system's matrix.
pub(super) type Matrix = Banded<HALF_BANDWIDTH, HALF_BANDWIDTH>;

/// The LU factors of a [`Matrix`].
pub(super) type Factors = BandedLu<HALF_BANDWIDTH, HALF_BANDWIDTH>;

/// The L D Lᵀ factors of a symmetric [`Matrix`] (D of either sign).
pub(super) type SymmetricFactors = BandedCholesky<HALF_BANDWIDTH>;

/// Steps by which the wall is stiffened to its final penalty (×10 each),
/// by default ([`LateralOptions::stiffening_stages`]).
const STIFFENING_STAGES: usize = 4;

/// Multiple of a stage's iterations that the softest stage of a staged
/// solve of pipe that does not rotate may take. Buckled slackoff's softest
/// stage often needs 300–450 steps to settle; cut off at 200, the stiffer
/// stages ran out after it as well (the example's locked sliding: 200,
/// 200, 200, 62 and 6 steps; with 600 allowed, 434, 27, 11, 6, 6). The
/// example's slackoff chart every 1,000 ft: 40.1–42.9 → 28.9–31.0 s of CPU,
/// 10 of 115 points on other buckled balances near lock-up (≤ 0.56 %);
/// twice the budget gave 35.5 s, five times 30.0 s. Rotating pipe keeps
/// the budget: its rotary-drilling chart every 3,000 ft took 7–16 % longer.
const SOFTEST_STAGE_FACTOR: usize = 3;

/// First pseudo-time step (dimensionless: the pseudo-inertia is the
/// stiffness diagonal, so Δt = 1 doubles the diagonal).
const PSEUDO_TIME_START: f64 = 1.0;

/// First pseudo-time step of the staged solve from a rough start (a
/// coarser beam's solution): the pipe already lies near its contacts, so
/// the first steps need not be the short ones of a start from the guess.
const ROUGH_PSEUDO_TIME_START: f64 = 1e6;

/// The wall's smooth onset spans the penetration at which its push
/// reaches this share of the largest nodal load (a share of a micrometre:
/// the penetration it adds is nothing beside a clearance).
const WALL_ONSET: f64 = 1e-3;

/// Deepest a start may reach into the wall, as the penetration at which
/// the wall pushes with this many of the largest nodal loads.
const START_PENETRATION: f64 = 10.0;

/// Residual, relative to the largest nodal load, to which the stages of a
/// softer wall are solved (they only find which nodes touch).
const STAGE_TOLERANCE: f64 = 1e-6;

/// Newton steps tried with the final wall from a given start before the
/// staged solve takes over.
const WARM_ATTEMPT: usize = 15;

/// Growth of the squared residual allowed to a step that lowers the energy
/// of rotating pipe (whose friction the energy leaves out).
const RESIDUAL_GROWTH: f64 = 4.0;

/// Accepted steps of rotating pipe whose largest merit a step's trial must
/// fall below (0: the monotone test). With 5 the example's rotary drilling
/// solves with the climb everywhere (367 Newton steps) where the monotone
/// test stalled (the pseudo-time step cut to nothing) and fell back twice
/// (976 steps, the climb nowhere); its broomstick every 3,000 ft fell back
/// on 10 points instead of 18.
const NONMONOTONE_WINDOW: usize = 5;

/// Relative difference within which a merit (the squared residual) met
/// again among the last NONMONOTONE_WINDOW is taken for a cycle of the
/// non-monotone iterates. On the example's broomstick, rotating off bottom
/// at 14,400 ft with friction 0.20/0.25, the iterates cycled with period
/// three between residuals of 10³ and 10⁵ N (a tool joint's nodes stepping
/// on and off the wall) until the stage ran out, from any start, and the
/// solve fell back to no climb (+3 % torque); with the cycle broken it
/// converges with the climb in 38 steps.
const CYCLE_MATCH: f64 = 1e-4;

/// Halvings of a step before the pseudo-time step is cut instead.
const LINE_SEARCH_HALVINGS: usize = 8;

/// Pseudo-time step below which a stage gives up (every step was cut:
/// no progress is left to make from here).
const PSEUDO_TIME_FLOOR: f64 = 1e-8;

/// Pseudo-time step beyond which the step is plain Newton.
const PSEUDO_TIME_NEWTON: f64 = 1e12;

/// Share of a compressed run's Euler load from which the guess winds its
/// unloaded pipe round the wall. Lubinski's critical load of a vertical
/// string compressed by its own weight w from the bit, 1.94 (EI w²)^⅓,
/// is 0.74 of the Euler load of the run it compresses, L = F / w
/// (`docs/stiff-string.md`): from 0.7 the seed covers it.
const SEEDED_EULER_SHARE: f64 = 0.7;

/// A node whose load across the hole is below this share of the largest
/// node's is taken to have none (a vertical hole's round-off) by the guess.
pub(super) const UNLOADED_SHARE: f64 = 1e-9;

/// Half-width of the window over which the starting guess takes the
/// smallest clearance, m (about a joint of pipe).
const GUESS_SPAN: f64 = 6.0;

/// Share of a stage's tolerance above which a node's residual takes part
/// in a Newton step ([`active_windows`]).
const ACTIVE_SHARE: f64 = 0.1;

/// Nodes on either side of a node with a residual that move with it in a
/// Newton step ([`active_windows`]).
const ACTIVE_MARGIN: usize = 50;

/// Share of the string above which a Newton step is taken on the whole of
/// it ([`active_windows`]).
const ACTIVE_COVER: f64 = 0.7;

/// Nodes either side of each node with a residual in the wider windows of
/// the step after one that crept ([`ACTIVE_PROGRESS`]).
const WIDE_MARGIN: usize = 4 * ACTIVE_MARGIN;

/// The share of the largest residual a step on windows must leave for the
/// next to be taken on windows of the same margin again: one that lowers
/// it by less (it creeps: the correction is longer than the windows) is
/// followed by one on windows of [`WIDE_MARGIN`], and if that creeps too,
/// by one on the whole string. One that raises it is not: contacts are
/// switching, and a step on the whole string does no better there.
const ACTIVE_PROGRESS: f64 = 0.5;

impl LateralProblem {
    pub(super) fn nodes(&self) -> usize {
        self.elements.len() + 1
    }

    /// Per node: the penalty stiffness, N/m.
    fn penalties(&self, options: &LateralOptions) -> Vec<f64> {
        (0..self.nodes())
            .map(|i| {
                let side = |e: Option<&LateralElement>| e.map_or(0.0, |e| e.ei / PENALTY_LENGTH.powi(3));
                options.penalty_factor * side(i.checked_sub(1).and_then(|k| self.elements.get(k))).max(side(self.elements.get(i)))
            })
            .collect()
    }

    /// Stiffness (bending, geometric, and a faint spring to the axis at
    /// every node) and the load vector, without the wall or the supports.
    pub(super) fn assemble(&self) -> (Matrix, Vec<f64>) {
        let n = self.nodes() * DOF;
        let mut k = Matrix::zeros(n);
        let mut f = vec![0.0; n];
        for (e_idx, e) in self.elements.iter().enumerate() {
            for plane in 0..2 {
                let dofs = element_dofs(e_idx, plane);
                let (ke, fe) = element_system(e, plane);
                for r in 0..4 {
                    for c in 0..4 {
                        k.add(dofs[r], dofs[c], ke[r][c]);
                    }
                    f[dofs[r]] += fe[r];
                }
            }
        }
        // A faint spring to the axis at every node (FAINT of the wall's
        // stiffness there) keeps a node without contact from leaving the system
        // singular before the wall takes hold.
        for (i, p) in self.penalties(&LateralOptions::default()).iter().enumerate() {
            k.add(i * DOF, i * DOF, FAINT * p);
            k.add(i * DOF + 2, i * DOF + 2, FAINT * p);
        }
        (k, f)
    }

    /// The starting offsets: every node at the wall on the side the
    /// soft-string load (weight plus the tension's pull) presses it to, the
    /// pipe laid straight on its largest diameters (at each node the
    /// smallest clearance within GUESS_SPAN: tool joints hold the body off
    /// the wall); the ends on the axis. Where nothing presses the pipe
    /// across the hole (a straight vertical hole), pipe in a compressed run
    /// past SEEDED_EULER_SHARE of its Euler load ([`LateralProblem::may_buckle`]) starts wound
    /// round the wall with Mitchell's pitch for its compression F, the
    /// turn's rate β = √(F / (2 EI)): the seeded imperfection without which
    /// it would keep to the axis, an unstable balance once F passes its
    /// buckling load; below it the solve returns the pipe to the axis.
    fn guess(&self) -> Vec<NodeState> {
        let nodes = self.nodes();
        let mut s_at = Vec::with_capacity(nodes);
        s_at.push(0.0);
        for e in &self.elements {
            s_at.push(s_at[s_at.len() - 1] + e.length);
        }
        let loads: Vec<[f64; 2]> = (0..nodes)
            .map(|i| {
                let mut load = [0.0; 2];
                for e in [i.checked_sub(1).and_then(|j| self.elements.get(j)), self.elements.get(i)].into_iter().flatten() {
                    for (p, l) in load.iter_mut().enumerate() {
                        *l += e.lateral_weight[p] + e.tension * e.curvature[p];
                    }
                }
                load
            })
            .collect();
        let largest = loads.iter().fold(0.0f64, |m, l| m.max(l[0].hypot(l[1])));
        let buckling = self.may_buckle(SEEDED_EULER_SHARE);
        let mut lo = 0;
        let mut turn = 0.0;
        (0..nodes)
            .map(|i| {
                while s_at[i] - s_at[lo] > GUESS_SPAN {
                    lo += 1;
                }
                let mut reach = f64::INFINITY;
                let mut j = lo;
                while j < nodes && s_at[j] - s_at[i] <= GUESS_SPAN {
                    reach = reach.min(self.clearance[j]);
                    j += 1;
                }
                if let Some(e) = i.checked_sub(1).map(|k| &self.elements[k]) {
                    if e.tension < 0.0 && e.ei > 0.0 {
                        turn += (-e.tension / (2.0 * e.ei)).sqrt() * e.length;
                    }
                }
                let load = loads[i];
                let norm = load[0].hypot(load[1]);
                let compressed = [i.checked_sub(1), Some(i)].into_iter().flatten().any(|k| buckling.get(k).copied().unwrap_or(false));
                if i == 0 || i + 1 == nodes {
                    [0.0; DOF]
                } else if norm > UNLOADED_SHARE * largest {
                    [reach * load[0] / norm, 0.0, reach * load[1] / norm, 0.0]
                } else if compressed {
                    [reach * turn.cos(), 0.0, reach * turn.sin(), 0.0]
                } else {
                    [0.0; DOF]
                }
            })
            .collect()
    }

    /// Solves for the offsets, starting from `start` (each node's state) or, when
    /// None, from [`LateralProblem::guess`]. The two end nodes are held on the
    /// hole's axis, moment-free. See [`LateralProblem::relax`] for the
    /// method; a given start is taken to be near: Newton with the final wall
    /// from it first (a few steps when its contacts are right), the staged
    /// solve from the same start if that does not converge.
    pub fn solve(&self, start: Option<&[NodeState]>, options: &LateralOptions) -> LateralSolution {
        self.solve_with(start, start.is_some(), options)
    }

    /// Solves as [`LateralProblem::solve`] does from a rough `start` (a
    /// coarser beam's solution interpolated onto this one, say): its tool
    /// joints and contacts are not this beam's, so Newton with the final
    /// wall from it is not tried; the staged solve starts from it at once.
    pub fn solve_from_rough(&self, start: &[NodeState], options: &LateralOptions) -> LateralSolution {
        self.solve_with(Some(start), false, options)
    }

    /// [`LateralProblem::solve`], the warm attempt (Newton with the final
    /// wall from the start) first when `near`.
    fn solve_with(&self, start: Option<&[NodeState]>, near: bool, options: &LateralOptions) -> LateralSolution {
        let mut sys = self.prepare(start, options);
        let held = self.centred_ends();
        let wall = Wall { penalty: &sys.penalty, width: &sys.width };
        let mut iterations = 0;
        // A start near the answer: the final wall at once, Newton's step
        // first; the staged solve from the same start if that fails.
        let warm: &[(usize, f64, usize)] = if near { &[(0, PSEUDO_TIME_NEWTON, WARM_ATTEMPT)] } else { &[] };
        let x0 = sys.x.clone();
        // A rough start is no rest state: its pseudo-time starts longer.
        let first_dt = if start.is_some() && !near { ROUGH_PSEUDO_TIME_START } else { PSEUDO_TIME_START };
        let staged = options.stiffening_stages;
        for &(stages, dt, budget) in warm.iter().chain(&[(staged, first_dt, usize::MAX)]) {
            sys.x.clone_from(&x0);
            let (its, res) =
                self.relax(&sys.k, &sys.f, &wall, &held, &mut sys.x, stages, dt, sys.tol, options.max_iterations.min(budget), options.stage_shortfall);
            iterations += its;
            if res <= sys.tol || stages == staged {
                return self.finish(&sys, iterations, res);
            }
        }
        unreachable!("the staged solve ends the attempts")
    }

    /// The unknowns held at the ends: the offsets of the first and last nodes.
    pub(super) fn centred_ends(&self) -> [usize; 4] {
        let last = (self.nodes() - 1) * DOF;
        [0, 2, last, last + 2]
    }

    /// The system (stiffness, loads, wall) and the starting state.
    pub(super) fn prepare(&self, start: Option<&[NodeState]>, options: &LateralOptions) -> LateralSystem {
        let nodes = self.nodes();
        let (k, f) = self.assemble();
        let penalty = self.penalties(options);
        let guess;
        let start = match start {
            Some(s) => s,
            None => {
                guess = self.guess();
                &guess
            }
        };
        let mut x = vec![0.0; nodes * DOF];
        for (state, given) in x.chunks_exact_mut(DOF).zip(start) {
            state.copy_from_slice(given);
        }
        let load_scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
        // A start from another model may reach into the wall (an
        // interpolated curve cutting a bend): there the stiff wall would
        // push with the penalty times a millimetre. Such nodes start at
        // the depth at which the wall pushes with a few nodal loads.
        for (i, state) in x.chunks_exact_mut(DOF).enumerate() {
            let norm = state[0].hypot(state[2]);
            let deepest = self.clearance[i] + START_PENETRATION * load_scale / penalty[i];
            if norm > deepest {
                state[0] *= deepest / norm;
                state[2] *= deepest / norm;
            }
        }
        // The wall's smoothing width, per node (see WALL_ONSET).
        // A node without clearance — a gauge bit or stabiliser — is
        // centred by the wall: a linear spring k u, without the onset
        // (width 0), whose direction cannot flip about the axis as the
        // push k (|u| − δ/2) along u/|u| would.
        let width: Vec<f64> = penalty.iter().zip(&self.clearance).map(|(&k, &c)| if c <= 0.0 { 0.0 } else { WALL_ONSET * load_scale / k }).collect();
        // A nodal force of about (K_ii + k) c cannot be resolved finer than
        // its round-off: the tolerance never goes below 1000 ε times the
        // largest (short, stiff elements under compression reach it).
        let round_off = 1e3 * f64::EPSILON * (0..nodes).map(|i| (k.get(i * DOF, i * DOF).abs() + penalty[i]) * self.clearance[i].abs()).fold(0.0f64, f64::max);
        let tol = (options.tolerance * load_scale).max(round_off);
        LateralSystem { k, f, penalty, width, tol, x }
    }

    /// The solution at the state `sys.x`: offsets, wall forces, moments and
    /// the end reactions.
    pub(super) fn finish(&self, sys: &LateralSystem, iterations: usize, res: f64) -> LateralSolution {
        let nodes = self.nodes();
        let (x, penalty, width) = (&sys.x, &sys.penalty, &sys.width);
        let wall = Wall { penalty, width };
        // Support reactions: what the held ends supply, −r on their rows.
        let (r_full, _) = self.residual(&sys.k, &sys.f, &wall, x, &[]);
        let mut end_reactions = [[0.0; 2]; 2];
        for (end, node) in [0, nodes - 1].into_iter().enumerate() {
            end_reactions[end] = [-r_full[node * DOF], -r_full[node * DOF + 2]];
        }
        let mut offset = Vec::with_capacity(nodes);
        let mut slope = Vec::with_capacity(nodes);
        let mut wall_force = Vec::with_capacity(nodes);
        let mut max_penetration = 0.0f64;
        for i in 0..nodes {
            let u = [x[i * DOF], x[i * DOF + 2]];
            let norm = u[0].hypot(u[1]);
            let gap = norm - self.clearance[i];
            let f = wall_law(gap, penalty[i], width[i]).0;
            let push = if f > 0.0 && norm > 0.0 { [-f * u[0] / norm, -f * u[1] / norm] } else { [0.0, 0.0] };
            max_penetration = max_penetration.max(gap);
            offset.push(u);
            slope.push([x[i * DOF + 1], x[i * DOF + 3]]);
            wall_force.push(push);
        }
        // Bending moment EI (κ + u″) at each node from the elements' end
        // moments (K_e u_e − f_e: exact at the nodes of Hermite elements),
        // the larger of the two elements meeting there.
        let mut bending_moment = vec![0.0f64; nodes];
        for e_idx in 0..self.elements.len() {
            let [start, end] = self.element_end_moments(e_idx, x);
            bending_moment[e_idx] = bending_moment[e_idx].max(start[0].hypot(start[1]));
            bending_moment[e_idx + 1] = bending_moment[e_idx + 1].max(end[0].hypot(end[1]));
        }
        LateralSolution { offset, slope, wall_force, bending_moment, end_reactions, iterations, residual: res, max_penetration, converged: res <= sys.tol }
    }

    /// Bending moment EI (κ + u″) at the start and the end of element
    /// `e_idx` for state `x`, per plane, N·m (K_e u_e − f_e: exact at the
    /// nodes of Hermite elements).
    fn element_end_moments(&self, e_idx: usize, x: &[f64]) -> [[f64; 2]; 2] {
        let e = &self.elements[e_idx];
        let per_plane = [0, 1].map(|plane| {
            let dofs = element_dofs(e_idx, plane);
            let (ke, fe) = element_system(e, plane);
            let m: Vec<f64> = (0..4).map(|r| (0..4).map(|c| ke[r][c] * x[dofs[c]]).sum::<f64>() - fe[r]).collect();
            (-m[1], m[3])
        });
        [[per_plane[0].0, per_plane[1].0], [per_plane[0].1, per_plane[1].1]]
    }

    /// Bending moment vector of every element of state `x` in the hole's
    /// frame averaged along it, N·m: EI (κ + (θ₂ − θ₁)/h), the mean of
    /// EI (κ + u″) over the element (exact for the cubic). Unlike the end
    /// moments it carries no q h²/12 of the element's load between nodal
    /// supports, so pipe lying on the wall with the hole's curvature has
    /// EI κ whatever the element length.
    pub(super) fn element_moments(&self, x: &[f64]) -> Vec<[f64; 2]> {
        self.elements
            .iter()
            .enumerate()
            .map(|(k, e)| [0, 1].map(|plane| e.ei * (e.curvature[plane] + (x[(k + 1) * DOF + 2 * plane + 1] - x[k * DOF + 2 * plane + 1]) / e.length)))
            .collect()
    }

    /// The wall's push on every node of state `x` (magnitude, N; the
    /// normal force, without the rotating pipe's friction).
    pub(super) fn wall_pushes(&self, wall: &Wall, x: &[f64]) -> Vec<f64> {
        (0..self.nodes()).map(|i| self.contact(wall, x, i).map_or(0.0, |c| c.push)).collect()
    }

    /// The wall's contact at node `i` of state `x`, if it touches.
    pub(super) fn contact(&self, wall: &Wall, x: &[f64], i: usize) -> Option<Contact> {
        let (u1, u2) = (x[i * DOF], x[i * DOF + 2]);
        // Offsets are millimetres to metres: no overflow to guard against.
        let norm_squared = u1 * u1 + u2 * u2;
        let clearance = self.clearance[i];
        // Within the clearance the wall is not reached, and no root need be
        // taken: |u|² ≤ c² (rounded) gives √ ≤ c, as √(c²) rounds to c.
        if clearance > 0.0 && norm_squared <= clearance * clearance {
            return None;
        }
        let norm = norm_squared.sqrt();
        let (push, stiffness) = wall_law(norm - clearance, wall.penalty[i], wall.width[i]);
        let centring = wall.width[i] == 0.0 && clearance <= 0.0;
        (centring || (push > 0.0 && norm > 0.0)).then(|| Contact {
            push,
            stiffness: if centring { wall.penalty[i] } else { stiffness },
            normal: if norm > 0.0 { [u1 / norm, u2 / norm] } else { [1.0, 0.0] },
            offset: norm,
            friction: self.rotation_friction.get(i).copied().unwrap_or(0.0),
        })
    }

    /// r = f + f_wall(x) − K x, zero on the `held` rows, and the potential
    /// energy of the conservative part, J: ½ xᵀK x − fᵀx plus the wall's
    /// stored energy (the rotating pipe's friction is left out).
    pub(super) fn residual(&self, k: &Matrix, f: &[f64], wall: &Wall, x: &[f64], held: &[usize]) -> (Vec<f64>, f64) {
        self.residual_with(&k.mul(x), f, wall, x, held)
    }

    /// [`LateralProblem::residual`] with K x given.
    pub(super) fn residual_with(&self, kx: &[f64], f: &[f64], wall: &Wall, x: &[f64], held: &[usize]) -> (Vec<f64>, f64) {
        let mut r = vec![0.0; x.len()];
        let energy = self.residual_on(0..self.nodes(), kx, f, wall, x, held, &mut r);
        (r, energy)
    }

    /// The rows of [`LateralProblem::residual`] of the `nodes` alone
    /// written into `r` (the others left as they are), and their share of
    /// the energy, J.
    #[allow(clippy::too_many_arguments)]
    fn residual_on(&self, nodes: Range<usize>, kx: &[f64], f: &[f64], wall: &Wall, x: &[f64], held: &[usize], r: &mut [f64]) -> f64 {
        let rows = nodes.start * DOF..nodes.end * DOF;
        let mut energy = 0.0;
        for (((ri, fi), kxi), xi) in r[rows.clone()].iter_mut().zip(&f[rows.clone()]).zip(&kx[rows.clone()]).zip(&x[rows.clone()]) {
            energy += 0.5 * xi * kxi - fi * xi;
            *ri = fi - kxi;
        }
        for i in nodes {
            // A node off the wall stores nothing in it.
            if let Some(c) = self.contact(wall, x, i) {
                energy += wall_energy(c.offset - self.clearance[i], wall.penalty[i], wall.width[i]);
                // Friction of rotating pipe: μ F along −(t × n) = (n₂, −n₁).
                let ([n1, n2], mu, push) = (c.normal, c.friction, c.push);
                r[i * DOF] += -push * n1 + mu * push * n2;
                r[i * DOF + 2] += -push * n2 - mu * push * n1;
            }
        }
        for &d in held.iter().filter(|d| rows.contains(d)) {
            r[d] = 0.0;
        }
        energy
    }

    /// The wall's tangent W = −∂f_wall/∂x at `x` per node: the normal
    /// push's (see `Contact::normal_tangent`) and, for rotating pipe, its
    /// friction's μ R times it.
    pub(super) fn wall_tangents(&self, wall: &Wall, x: &[f64]) -> Vec<NodeTangent> {
        self.wall_tangents_on(std::slice::from_ref(&(0..self.nodes())), wall, x)
    }

    /// [`LateralProblem::wall_tangents`] on the `runs` of nodes alone, None
    /// elsewhere.
    fn wall_tangents_on(&self, runs: &[Range<usize>], wall: &Wall, x: &[f64]) -> Vec<NodeTangent> {
        let mut tangents = vec![None; self.nodes()];
        for i in runs.iter().flat_map(|run| run.clone()) {
            tangents[i] = self.contact(wall, x, i).map(|c| {
                let (a, b, d) = c.normal_tangent();
                let mu = c.friction;
                [a - mu * b, b - mu * d, b + mu * a, d + mu * b]
            });
        }
        tangents
    }

    /// Per element: whether it lies in a run of compressed elements that
    /// carries at least `share` of the Euler load π² EI / L² of the whole
    /// run (L its length, EI its softest section's). A run below the whole
    /// of it cannot buckle, whatever the wall.
    fn may_buckle(&self, share: f64) -> Vec<bool> {
        let mut out = vec![false; self.elements.len()];
        let mut start = 0;
        while start < self.elements.len() {
            let end = start + self.elements[start..].iter().take_while(|e| e.tension < 0.0).count();
            if end > start {
                let run = &self.elements[start..end];
                let length: f64 = run.iter().map(|e| e.length).sum();
                let load = run.iter().fold(0.0f64, |m, e| m.max(-e.tension));
                let ei = run.iter().fold(f64::INFINITY, |m, e| m.min(e.ei));
                let buckles = load >= share * std::f64::consts::PI.powi(2) * ei / (length * length);
                out[start..end].fill(buckles);
            }
            start = end + 1;
        }
        out
    }

    /// True when no run of compressed elements reaches its Euler load
    /// ([`LateralProblem::may_buckle`]): the conservative tangent then
    /// stays positive definite.
    fn compression_below_euler(&self) -> bool {
        !self.may_buckle(1.0).contains(&true)
    }

    /// Δxᵀ J_f Δx of the rotating pipe's friction tangent J_f = −μ R M at
    /// `x` (M the normal push's tangent, R = [0 1; −1 0]), N·m.
    /// Only the `runs` of nodes are summed (Δx is zero elsewhere).
    fn friction_form(&self, wall: &Wall, x: &[f64], dx: &[f64], runs: &[Range<usize>]) -> f64 {
        runs.iter()
            .flat_map(|run| run.clone())
            .filter_map(|i| self.contact(wall, x, i).filter(|c| c.friction != 0.0).map(|c| (i, c)))
            .map(|(i, c)| {
                let (a, b, d) = c.normal_tangent();
                let (v1, v2) = (dx[i * DOF], dx[i * DOF + 2]);
                -c.friction * (b * v1 * v1 + (d - a) * v1 * v2 - b * v2 * v2)
            })
            .sum()
    }

    /// Newton's method from `x` with the `held` unknowns kept as they are,
    /// the wall stiffened over `stages` steps (10⁻ˢᵗᵃᵍᵉˢ, …, 1 of its
    /// stiffness, each solved from the last: a soft wall lets the pipe find
    /// which nodes touch before the stiff one pins them). Globalised by
    /// pseudo-transient continuation: each step solves (J + D/Δt) Δx = r,
    /// an implicit step of the flow D ẋ = r with D the stiffness diagonal;
    /// Δt starts at `dt_start`, grows tenfold after a full step and shrinks
    /// after a cut one, until the step is Newton's; it carries over from one
    /// stage to the next. Where compression makes the tangent indefinite,
    /// a small Δt keeps the step a descent of the energy. Returns the
    /// iterations and the final residual (N).
    #[allow(clippy::too_many_arguments)]
    fn relax(
        &self,
        k: &Matrix,
        f: &[f64],
        wall: &Wall,
        held: &[usize],
        x: &mut Vec<f64>,
        stages: usize,
        dt_start: f64,
        tol: f64,
        max_iterations: usize,
        shortfall: StageShortfall,
    ) -> (usize, f64) {
        let n = x.len();
        let load_scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
        let inertia: Vec<f64> = (0..n).map(|d| k.get(d, d).abs()).collect();
        let norm_inf = largest_magnitude;
        let merit = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
        let mut iterations = 0;
        let mut res = f64::INFINITY;
        let mut dt = dt_start;
        let stable_column = self.compression_below_euler();
        // Without the rotating pipe's friction the residual is the
        // energy's gradient, r = −∇Π, and the energy alone judges a step.
        let conservative = self.rotation_friction.iter().all(|&m| m == 0.0);
        // Merits of the stage's accepted steps, for the non-monotone test.
        let mut recent_merits: Vec<f64> = Vec::new();
        // The last factors' storage (LU's, L D Lᵀ's), filled again at the
        // next step.
        let mut spare: Option<Matrix> = None;
        // A windowed step's trial points, written where it reaches.
        let mut mirror = TrialMirror::default();
        let mut symmetric_spare: Option<SymmetricFactors> = None;
        // The residual the last stage ended with (GiveUpWhenWorse).
        let mut last_stage_res = f64::INFINITY;
        for stage in (0..=stages).rev() {
            let soft = 10f64.powi(-(stage as i32));
            let stage_penalty: Vec<f64> = wall.penalty.iter().map(|p| p * soft).collect();
            let stage_wall = Wall { penalty: &stage_penalty, width: wall.width };
            let stage_tol = if stage == 0 { tol } else { tol.max(STAGE_TOLERANCE * load_scale) };
            let mut kx = k.mul(x);
            mirror.stale = true;
            let (mut r, mut e0) = self.residual_with(&kx, f, &stage_wall, x, held);
            res = norm_inf(&r);
            // Σ r², carried from step to step.
            let mut m_r = merit(&r);
            let stage_start = iterations;
            recent_merits.clear();
            // Rotating pipe: the non-monotone test, until the iterates cycle.
            let mut monotone = false;
            let mut best_merit = f64::INFINITY;
            // A step on windows that lowered the residual by less than
            // half: the next is taken on wider windows, and after a wide
            // one that did the same, or a refused one, on the whole string
            // (ACTIVE_PROGRESS).
            let mut whole_next = false;
            let mut wide_next = false;
            // Pipe that does not rotate: the softest stage of a staged solve
            // may take longer (SOFTEST_STAGE_FACTOR).
            let stage_budget = if conservative && stage == stages && stages > 0 { max_iterations.saturating_mul(SOFTEST_STAGE_FACTOR) } else { max_iterations };
            while res > stage_tol && iterations - stage_start < stage_budget && dt > PSEUDO_TIME_FLOOR {
                iterations += 1;
                // The non-monotone test lets a step raise the residual, and
                // with the friction's unsymmetric tangent the iterates can
                // then cycle: where no compressed run could buckle, a merit
                // met again within the window (no new low since) is a
                // cycle, and the stage keeps to the monotone test until it
                // reaches a new low. Compressed pipe's solves pass through
                // such near-repeats on their way (the plan's 222 kN rotary
                // drilling no longer converged with the rule there).
                if !conservative && stable_column {
                    let m_now = m_r;
                    if m_now < best_merit {
                        best_merit = m_now;
                        monotone = false;
                    } else if recent_merits.iter().rev().skip(1).take(NONMONOTONE_WINDOW).any(|&m| (m - m_now).abs() <= CYCLE_MATCH * m_now) {
                        monotone = true;
                    }
                }
                let pseudo_inertia = (dt < PSEUDO_TIME_NEWTON).then(|| (inertia.as_slice(), 1.0 / dt));
                // The step is taken where the residual is (ACTIVE_SHARE),
                // the rest of the string held: the tangents, the residual
                // and the energy are worked out again only where it moves
                // the string, and K's band beside it.
                let wide = std::mem::take(&mut wide_next);
                let windows = match (whole_next, wide) {
                    (true, false) => std::iter::once(0..n).collect(),
                    (_, true) => active_windows(&r, ACTIVE_SHARE * stage_tol, WIDE_MARGIN),
                    (false, false) => active_windows(&r, ACTIVE_SHARE * stage_tol, ACTIVE_MARGIN),
                };
                let windowed = windows.len() != 1 || windows[0] != (0..n);
                whole_next = windowed;
                let moved: Vec<Range<usize>> = windows.iter().map(|w| w.start / DOF..w.end / DOF).collect();
                let reached = reached_nodes(&moved, n / DOF);
                let tangents = self.wall_tangents_on(&moved, &stage_wall, x);
                let newton = NewtonMatrix::new(k, 1.0, &tangents, pseudo_inertia, held);
                let mut dx = if windowed { vec![0.0; n] } else { r.clone() };
                let mut singular = false;
                for w in &windows {
                    dx[w.clone()].copy_from_slice(&r[w.clone()]);
                    // Pipe that does not rotate has a symmetric tangent:
                    // L D Lᵀ, indefinite under compression as well, where
                    // its pivots pass the LU's threshold test; where one
                    // does not (a buckling mode's near-singular pivot),
                    // this step's LU with its row exchanges. The example's
                    // locked slackoff: 41 of about 1,800 factorisations
                    // (before, the first indefinite pivot sent the rest of
                    // the stage to LU: 1,530 of them).
                    let by_ldlt = conservative
                        && newton.solve_symmetric_within(w.clone(), symmetric_spare.get_or_insert_with(|| SymmetricFactors::zeros(n)), &mut dx[w.clone()]);
                    if !by_ldlt {
                        if conservative {
                            dx[w.clone()].copy_from_slice(&r[w.clone()]);
                        }
                        let storage = spare.take().unwrap_or_else(|| Matrix::zeros(n));
                        let Some(lu) = newton.solve_within(w.clone(), storage, &mut dx[w.clone()]) else {
                            singular = true;
                            break;
                        };
                        spare = Some(lu.into_storage());
                    }
                }
                if singular {
                    dt *= 0.1;
                    continue;
                }
                // The step must descend the energy (r = −∇Π): a tangent
                // made indefinite by compression is regularised further.
                // The curvature judged is the conservative part's,
                // ΔxᵀJΔx = rᵀΔx less the rotating pipe's friction tangent:
                // that one alone (its symmetric part μ k/2 off the diagonal
                // outweighs the wall's circumferential stiffness F/|u|)
                // would turn a good step of pipe in tension away. Only
                // where no compressed run could buckle: elsewhere the
                // whole rᵀΔx is kept (that was found the better guide
                // where compression and friction mix, on bottom).

                // (Δx is zero outside the windows.)
                let descent: f64 = windows.iter().flat_map(|w| w.clone()).map(|i| r[i] * dx[i]).sum::<f64>()
                    - if stable_column && !conservative { self.friction_form(&stage_wall, x, &dx, &moved) } else { 0.0 };
                if descent.is_nan() {
                    dt *= 0.1;
                    continue;
                }
                // A step that does not descend the energy (the friction's
                // tangent is not symmetric, so near a balance Newton's own
                // step can have rᵀΔx < 0) is still taken whole where it
                // lowers the residual; it is not cut.
                let descends = descent > 0.0;
                // Backtracking: the residual falls, or the energy falls by
                // a share of its slope (Armijo) — for rotating pipe only
                // while the residual grows within bounds (the energy
                // leaves out its friction, so it alone is no guide). A
                // conservative step may raise the residual as it crosses
                // contacts that switch: capping that growth there cut
                // steps and cost the example's locked slackoff's lateral
                // solves about twice the steps (docs/stiff-string.md).
                let m0 = m_r;
                // On windows, Σ r² of the rows a step leaves as they are.
                let unreached_merit: f64 = if windowed {
                    let bounds: Vec<usize> =
                        std::iter::once(0).chain(reached.iter().flat_map(|run| [run.start * DOF, run.end * DOF])).chain(std::iter::once(n)).collect();
                    bounds.chunks_exact(2).map(|gap| merit(&r[gap[0]..gap[1]])).sum()
                } else {
                    0.0
                };
                // Rotating pipe: the residual is judged against the largest
                // of the stage's last few (non-monotone, Grippo,
                // Lampariello & Lucidi 1986), so that a step may pass
                // through a rise of the residual that the friction's
                // unsymmetric tangent leads into.
                let m_ref = if conservative || monotone { m0 } else { recent_merits.iter().rev().take(NONMONOTONE_WINDOW).fold(m0, |a, &b| a.max(b)) };
                let kdx = stiffness_times_step(k, &r, &dx, &tangents, pseudo_inertia, held, &windows);
                // The energy of the nodes a step reaches, at x (their rows
                // of r written again, to the same values).
                let reached_energy: f64 =
                    if windowed { reached.iter().map(|run| self.residual_on(run.clone(), &kx, f, &stage_wall, x, held, &mut r)).sum() } else { e0 };
                // The rows a windowed step's trial points differ from x, K x
                // and r in.
                let reached_rows = || reached.iter().map(|run| run.start * DOF..run.end * DOF);
                if windowed {
                    mirror.sync(x, &kx, &r);
                }
                // x + s Δx, K x and r there, and the energy: on the whole
                // string new vectors; on windows into the mirror, where
                // they reach.
                let trial_at = |step: f64, mirror: &mut TrialMirror| {
                    if !windowed {
                        let trial: Vec<f64> = x.iter().zip(&dx).map(|(a, d)| a + step * d).collect();
                        let kx_trial: Vec<f64> = kx.iter().zip(&kdx).map(|(a, d)| a + step * d).collect();
                        let (r_trial, e1) = self.residual_with(&kx_trial, f, &stage_wall, &trial, held);
                        (mirror.x, mirror.kx, mirror.r) = (trial, kx_trial, r_trial);
                        return (e1, merit(&mirror.r));
                    }
                    for i in windows.iter().flat_map(|w| w.clone()) {
                        mirror.x[i] = x[i] + step * dx[i];
                    }
                    for i in reached_rows().flatten() {
                        mirror.kx[i] = kx[i] + step * kdx[i];
                    }
                    let energy: f64 = reached.iter().map(|run| self.residual_on(run.clone(), &mirror.kx, f, &stage_wall, &mirror.x, held, &mut mirror.r)).sum();
                    (e0 - reached_energy + energy, unreached_merit + reached_rows().map(|rows| merit(&mirror.r[rows])).sum::<f64>())
                };
                let mut step = 1.0;
                let mut accepted = None;
                for _ in 0..if descends { LINE_SEARCH_HALVINGS } else { 1 } {
                    let (e1, m1) = trial_at(step, &mut mirror);
                    if m1.is_finite() && (m1 < m_ref || (descends && (conservative || m1 < RESIDUAL_GROWTH * m0) && e1 <= e0 - 1e-4 * step * descent)) {
                        accepted = Some((e1, m1));
                        break;
                    }
                    step *= 0.5;
                }
                let Some((e1, m1)) = accepted else {
                    if windowed {
                        mirror.restore(x, &kx, &r, reached_rows());
                    } else {
                        mirror.stale = true;
                    }
                    dt *= 0.1;
                    continue;
                };
                dt = if step == 1.0 { (dt * 10.0).min(PSEUDO_TIME_NEWTON) } else { dt * step.max(0.1) };
                std::mem::swap(x, &mut mirror.x);
                std::mem::swap(&mut kx, &mut mirror.kx);
                std::mem::swap(&mut r, &mut mirror.r);
                if windowed {
                    mirror.restore(x, &kx, &r, reached_rows());
                } else {
                    mirror.stale = true;
                }
                recent_merits.push(m0);
                let res_before = res;
                res = norm_inf(&r);
                whole_next = windowed && res > ACTIVE_PROGRESS * res_before && res <= res_before;
                wide_next = whole_next && !wide;
                e0 = e1;
                m_r = m1;
            }
            let gives_up = match shortfall {
                StageShortfall::Continue => false,
                StageShortfall::GiveUp => true,
                StageShortfall::GiveUpPastTheSoftest => stage < stages,
                StageShortfall::GiveUpWhenWorse => stage < stages && res > last_stage_res,
            };
            if gives_up && res > stage_tol {
                break;
            }
            last_stage_res = res;
        }
        (iterations, res)
    }
}

/// Copies of a lateral solve's x, K x and r that the line search of a
/// step on windows writes its trial points into: equal to them outside
/// the rows the step reaches, so that a trial is written, and undone, on
/// those rows alone (a copy of the whole string a trial cost as much as
/// the windowed factorisation).
#[derive(Default)]
struct TrialMirror {
    x: Vec<f64>,
    kx: Vec<f64>,
    r: Vec<f64>,
    /// Whether x, K x or r changed elsewhere since the mirror was last
    /// made equal to them.
    stale: bool,
}

impl TrialMirror {
    /// Made equal to `x`, `kx` and `r` if it is stale.
    fn sync(&mut self, x: &[f64], kx: &[f64], r: &[f64]) {
        if std::mem::take(&mut self.stale) || self.x.len() != x.len() {
            for (copy, of) in [(&mut self.x, x), (&mut self.kx, kx), (&mut self.r, r)] {
                copy.clear();
                copy.extend_from_slice(of);
            }
        }
    }

    /// Made equal to `x`, `kx` and `r` again on the `rows` a trial wrote.
    fn restore(&mut self, x: &[f64], kx: &[f64], r: &[f64], rows: impl Iterator<Item = Range<usize>>) {
        for rows in rows {
            self.x[rows.clone()].copy_from_slice(&x[rows.clone()]);
            self.kx[rows.clone()].copy_from_slice(&kx[rows.clone()]);
            self.r[rows.clone()].copy_from_slice(&r[rows]);
        }
    }
}

/// The runs of nodes where a Newton step is taken: each node with a
/// residual above `threshold` (N or N·m) and `margin` nodes on either side
/// ([`ACTIVE_MARGIN`], [`WIDE_MARGIN`]), two runs fewer than twice the
/// margin apart joined (a short held run between two moving ones pins the
/// beam there), as ranges of unknowns; the whole string when they cover
/// more than [`ACTIVE_COVER`] of it (or nothing passes), where the one
/// factorisation costs less than the bookkeeping saves. The beam's
/// influence falls off within a few spans of pipe on either side of a
/// load (over a few metres between contacts; at most a joint or two in
/// free buckled runs), so that the string beyond the margin, where the
/// balance already holds, barely moves with the step.
fn active_windows(r: &[f64], threshold: f64, margin: usize) -> Vec<Range<usize>> {
    let nodes = r.len() / DOF;
    let mut runs: Vec<Range<usize>> = Vec::new();
    for (i, node) in r.chunks_exact(DOF).enumerate() {
        if node.iter().any(|v| v.abs() > threshold) {
            let (from, to) = (i.saturating_sub(margin), (i + margin + 1).min(nodes));
            match runs.last_mut() {
                Some(last) if from <= last.end + 2 * margin => last.end = to,
                _ => runs.push(from..to),
            }
        }
    }
    let covered: usize = runs.iter().map(|w| w.len()).sum();
    if runs.is_empty() || covered as f64 > ACTIVE_COVER * nodes as f64 {
        return std::iter::once(0..r.len()).collect();
    }
    runs.into_iter().map(|w| w.start * DOF..w.end * DOF).collect()
}

/// max |vᵢ| (the order of a maximum does not change it: four running at
/// once, for the vector units).
fn largest_magnitude(v: &[f64]) -> f64 {
    let mut lanes = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let tail = chunks.remainder().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for chunk in chunks {
        for (lane, x) in lanes.iter_mut().zip(chunk) {
            *lane = lane.max(x.abs());
        }
    }
    lanes.iter().fold(tail, |m, &l| m.max(l))
}

/// The nodes whose residual a step on the `moved` runs of nodes changes:
/// each run and the two nodes beside it (K's band, [`HALF_BANDWIDTH`]
/// unknowns), merged where they meet, within the string's `nodes`.
fn reached_nodes(moved: &[Range<usize>], nodes: usize) -> Vec<Range<usize>> {
    let beside = HALF_BANDWIDTH.div_ceil(DOF);
    let mut reached: Vec<Range<usize>> = Vec::new();
    for run in moved {
        let (from, to) = (run.start.saturating_sub(beside), (run.end + beside).min(nodes));
        match reached.last_mut() {
            Some(last) if from <= last.end => last.end = last.end.max(to),
            _ => reached.push(from..to),
        }
    }
    reached
}

/// The wall's penalty stiffness (N/m) and smoothing width (m) per node.
pub(super) struct Wall<'a> {
    pub(super) penalty: &'a [f64],
    pub(super) width: &'a [f64],
}

/// A 2×2 tangent at a node in contact, on its two offsets:
/// (u₁u₁, u₁u₂, u₂u₁, u₂u₂), N/m; None where there is none.
pub(super) type NodeTangent = Option<[f64; 4]>;

/// The Newton matrix s_K K plus the 2×2 `tangents` on each node's offsets
/// plus s·m on the diagonal when `diagonal` gives (m, s), the `held`
/// unknowns fixed (row and column cleared, the diagonal kept at its
/// magnitude, at least 1): what those steps on a copy of K would give, one
/// column at a time (column `c` into `column`, laid out as
/// [`Banded::column`]), for a factorisation to read as it reaches it.
pub(super) struct NewtonMatrix<'a> {
    k: &'a Matrix,
    k_scale: f64,
    tangents: &'a [NodeTangent],
    diagonal: Option<(&'a [f64], f64)>,
    held: &'a [usize],
    /// The columns strictly between these two reach no held unknown
    /// (the held are the ends': the rest of the string skips them).
    free_columns: (usize, usize),
}

impl<'a> NewtonMatrix<'a> {
    /// The matrix `k_scale` K + the `tangents` + s·m on the diagonal when
    /// `diagonal` gives (m, s), the `held` unknowns fixed.
    pub(super) fn new(k: &'a Matrix, k_scale: f64, tangents: &'a [NodeTangent], diagonal: Option<(&'a [f64], f64)>, held: &'a [usize]) -> Self {
        let middle = k.n() / 2;
        let low = held.iter().filter(|&&d| d < middle).map(|&d| d + HALF_BANDWIDTH).max().unwrap_or(0);
        let high = held.iter().filter(|&&d| d >= middle).map(|&d| d.saturating_sub(HALF_BANDWIDTH)).min().unwrap_or(usize::MAX);
        NewtonMatrix { k, k_scale, tangents, diagonal, held, free_columns: (low, high) }
    }

    /// Writes column `c`: all of its band, laid out as [`Banded::column`].
    fn column(&self, c: usize, column: &mut [f64]) {
        column.copy_from_slice(self.k.column(c));
        self.complete(c, column, |i| Matrix::row_in_column(i, c));
    }

    /// Writes the diagonal and the entries below it of column `c`, row
    /// c + i at `column[i]` (zero past the matrix): all that a symmetric
    /// factorisation reads.
    #[inline(always)]
    fn lower_column(&self, c: usize, column: &mut [f64]) {
        let diagonal = Matrix::row_in_column(c, c).expect("the diagonal is in the band");
        let rows = column.len().min(self.k.n() - c);
        let band = &self.k.column(c)[diagonal..];
        // The interior's column whole, its length known (no call to copy).
        match (<&mut [f64; HALF_BANDWIDTH + 1]>::try_from(&mut *column), <&[f64; HALF_BANDWIDTH + 1]>::try_from(&band[..band.len().min(HALF_BANDWIDTH + 1)])) {
            (Ok(to), Ok(from)) if rows == HALF_BANDWIDTH + 1 => *to = *from,
            _ => {
                column[..rows].copy_from_slice(&band[..rows]);
                column[rows..].fill(0.0);
            }
        }
        self.complete(c, column, |i| (i >= c && i - c < rows).then(|| i - c));
    }

    /// Adds the tangents and the diagonal to column `c` of K, already in
    /// `column` (row i at `at(i)`, None outside it), and holds the `held`
    /// unknowns.
    #[inline(always)]
    fn complete(&self, c: usize, column: &mut [f64], at: impl Fn(usize) -> Option<usize>) {
        if self.k_scale != 1.0 {
            column.iter_mut().for_each(|v| *v *= self.k_scale);
        }
        let mut add = |i: usize, v: f64| {
            if let Some(r) = at(i) {
                column[r] += v;
            }
        };
        // Only the offsets' columns carry a wall tangent.
        match c % DOF {
            0 => {
                if let Some(t) = self.tangents[c / DOF] {
                    add(c, t[0]);
                    add(c + 2, t[2]);
                }
            }
            2 => {
                if let Some(t) = self.tangents[c / DOF] {
                    add(c - 2, t[1]);
                    add(c, t[3]);
                }
            }
            _ => {}
        }
        if let Some((m, s)) = self.diagonal {
            add(c, m[c] * s);
        }
        if c > self.free_columns.0 && c < self.free_columns.1 {
            return;
        }
        let diagonal = at(c).expect("the diagonal is in the column");
        // A held unknown (the ends') reaches only the columns of its band.
        for &d in self.held.iter().filter(|&&d| d.abs_diff(c) <= HALF_BANDWIDTH) {
            if d == c {
                let kept = column[diagonal].abs().max(1.0);
                column.fill(0.0);
                column[diagonal] = kept;
            } else if let Some(r) = at(d) {
                column[r] = 0.0;
            }
        }
    }

    /// Factorises the matrix into `storage` by LU and solves it for `rhs`
    /// in place, the forward half done in the same pass
    /// (`Banded::factor_columns_solving`: the matrix is read once, not
    /// copied and then read). The factors are returned for further solves.
    pub(super) fn solve(&self, storage: Matrix, rhs: &mut [f64]) -> Option<Factors> {
        self.solve_within(0..self.k.n(), storage, rhs)
    }

    /// [`NewtonMatrix::solve`] on the unknowns `range` alone, the others'
    /// step held at zero: the block of the matrix on `range` into
    /// `storage` (resized to it), `rhs` that block's right-hand side.
    pub(super) fn solve_within(&self, range: Range<usize>, storage: Matrix, rhs: &mut [f64]) -> Option<Factors> {
        let (start, end) = (range.start, range.end);
        storage.resized(end - start).factor_columns_solving(
            |c, column| {
                let c = c + start;
                self.column(c, column);
                // Rows outside the range: only within the band of its ends.
                if c < start + HALF_BANDWIDTH || c + HALF_BANDWIDTH >= end {
                    for (i, v) in column.iter_mut().enumerate() {
                        let row = (c + i).checked_sub(2 * HALF_BANDWIDTH);
                        if row.is_none_or(|row| row < start || row >= end) {
                            *v = 0.0;
                        }
                    }
                }
            },
            rhs,
        )
    }

    /// Solves it for `rhs` in place by L D Lᵀ into `storage`, when the
    /// matrix is symmetric (no rotating pipe's friction in the tangents):
    /// false where the elimination would need a row exchange
    /// ([`BandedCholesky::factor_columns_solving`]; `rhs` is then spoilt).
    /// On the unknowns `range` alone, as [`NewtonMatrix::solve_within`].
    pub(super) fn solve_symmetric_within(&self, range: Range<usize>, storage: &mut SymmetricFactors, rhs: &mut [f64]) -> bool {
        let (start, end) = (range.start, range.end);
        storage.resize(end - start);
        storage.factor_columns_solving(
            |c, column| {
                self.lower_column(c + start, column);
                let inside = (end - start - c).min(column.len());
                column[inside..].fill(0.0);
            },
            rhs,
        )
    }
}

/// K Δx for the Newton step Δx just solved from (K + T + s m) Δx = r on
/// the unknowns `windows` (the matrix of [`NewtonMatrix`] at k_scale 1;
/// Δx zero elsewhere): inside them r − T Δx − s m Δx, the banded product's
/// work saved; on the held unknowns (their rows replaced in the Newton
/// matrix) and on the rows next to a window K's row times Δx; zero further
/// out.
fn stiffness_times_step(
    k: &Matrix,
    r: &[f64],
    dx: &[f64],
    tangents: &[NodeTangent],
    diagonal: Option<(&[f64], f64)>,
    held: &[usize],
    windows: &[Range<usize>],
) -> Vec<f64> {
    let n = dx.len();
    let mut kdx = vec![0.0; n];
    for w in windows {
        kdx[w.clone()].copy_from_slice(&r[w.clone()]);
    }
    for (i, t) in tangents.iter().enumerate() {
        if let Some(t) = t {
            let (a, b) = (i * DOF, i * DOF + 2);
            kdx[a] -= t[0] * dx[a] + t[1] * dx[b];
            kdx[b] -= t[2] * dx[a] + t[3] * dx[b];
        }
    }
    if let Some((m, s)) = diagonal {
        for ((v, m), d) in kdx.iter_mut().zip(m).zip(dx) {
            *v -= m * s * d;
        }
    }
    let row_times_step = |d: usize| -> f64 { (d.saturating_sub(HALF_BANDWIDTH)..(d + HALF_BANDWIDTH + 1).min(n)).map(|j| k.get(d, j) * dx[j]).sum() };
    for &d in held {
        kdx[d] = row_times_step(d);
    }
    // The rows beside a window: outside it (Δx zero there, so that only
    // its own Δx reaches them), or inside the next one (which solved its
    // rows without this window's Δx).
    for w in windows {
        for d in (w.start.saturating_sub(HALF_BANDWIDTH)..w.start).chain(w.end..(w.end + HALF_BANDWIDTH).min(n)) {
            if !held.contains(&d) {
                kdx[d] +=
                    (d.saturating_sub(HALF_BANDWIDTH)..(d + HALF_BANDWIDTH + 1).min(n)).filter(|j| w.contains(j)).map(|j| k.get(d, j) * dx[j]).sum::<f64>();
            }
        }
    }
    kdx
}

/// The wall touching a node.
pub(super) struct Contact {
    /// Its push, N, and stiffness, N/m.
    pub(super) push: f64,
    pub(super) stiffness: f64,
    /// Unit direction of the offset in the frame.
    pub(super) normal: [f64; 2],
    /// The offset's length, m.
    offset: f64,
    /// Tangential friction factor of rotating pipe.
    friction: f64,
}

impl Contact {
    /// d(F(g) n)/du = F′ n nᵀ + F/|u| (I − n nᵀ) = [a b; b d], N/m; the
    /// friction's tangent is μ R times it, R = [0 1; −1 0].
    fn normal_tangent(&self) -> (f64, f64, f64) {
        let [n1, n2] = self.normal;
        // On the axis of a centring node F/|u| is its spring.
        let s = if self.offset > 0.0 { self.push / self.offset } else { self.stiffness };
        (self.stiffness * n1 * n1 + s * (1.0 - n1 * n1), n1 * n2 * (self.stiffness - s), self.stiffness * n2 * n2 + s * (1.0 - n2 * n2))
    }
}

/// A lateral problem set up for solving: stiffness and loads without the
/// wall, the wall's penalty and smoothing per node, the residual tolerance
/// (N) and the state (u₁, θ₁, u₂, θ₂ per node).
pub(super) struct LateralSystem {
    pub(super) k: Matrix,
    pub(super) f: Vec<f64>,
    pub(super) penalty: Vec<f64>,
    pub(super) width: Vec<f64>,
    pub(super) tol: f64,
    pub(super) x: Vec<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::banded::tests::uniform;

    #[test]
    fn active_windows_cover_the_residual_with_its_margins() {
        let (nodes, m) = (1000, ACTIVE_MARGIN);
        let mut r = vec![0.0; nodes * DOF];
        // Nodes 100 and 130 (closer than two margins: one run), 600 alone,
        // 700 under the threshold.
        r[100 * DOF + 1] = 2.0;
        r[130 * DOF] = -2.0;
        r[600 * DOF + 3] = 5.0;
        r[700 * DOF] = 0.5;
        assert_eq!(active_windows(&r, 1.0, m), vec![(100 - m) * DOF..(131 + m) * DOF, (600 - m) * DOF..(601 + m) * DOF]);
        // Nothing above the threshold, or most of the string: all of it.
        assert_eq!(active_windows(&r, 10.0, m), std::iter::once(0..nodes * DOF).collect::<Vec<_>>());
        assert_eq!(active_windows(&vec![2.0; nodes * DOF], 1.0, m), std::iter::once(0..nodes * DOF).collect::<Vec<_>>());
        // At the ends the margins stop at the string's.
        let mut ends = vec![0.0; nodes * DOF];
        ends[0] = 2.0;
        ends[(nodes - 1) * DOF] = 2.0;
        assert_eq!(active_windows(&ends, 1.0, m), vec![0..(m + 1) * DOF, (nodes - 1 - m) * DOF..nodes * DOF]);
        // Two runs whose margins leave at most twice the margin held
        // between them are one; one node more apart, two.
        let apart = |gap: usize| {
            let mut r = vec![0.0; nodes * DOF];
            let second = 200 + 2 * m + 1 + gap;
            r[200 * DOF] = 2.0;
            r[second * DOF] = 2.0;
            (active_windows(&r, 1.0, m), second)
        };
        let (joined, second) = apart(2 * m);
        assert_eq!(joined, vec![(200 - m) * DOF..(second + m + 1) * DOF]);
        let (split, second) = apart(2 * m + 1);
        assert_eq!(split, vec![(200 - m) * DOF..(201 + m) * DOF, (second - m) * DOF..(second + m + 1) * DOF]);
        // The wider windows: one spike, WIDE_MARGIN either side; the first
        // case's spikes then cover more than ACTIVE_COVER: the whole string.
        let mut spike = vec![0.0; nodes * DOF];
        spike[500 * DOF] = 2.0;
        assert_eq!(active_windows(&spike, 1.0, WIDE_MARGIN), vec![(500 - WIDE_MARGIN) * DOF..(501 + WIDE_MARGIN) * DOF]);
        assert_eq!(active_windows(&r, 1.0, WIDE_MARGIN), std::iter::once(0..nodes * DOF).collect::<Vec<_>>());
    }

    #[test]
    fn a_windowed_step_reaches_two_nodes_beside_its_windows_and_the_largest_residual_is_any_orders() {
        // K's band (5 unknowns) reaches into the second node beside a run.
        assert_eq!(HALF_BANDWIDTH.div_ceil(DOF), 2);
        assert_eq!(reached_nodes(&[0..10, 40..50, 53..60, 98..100], 100), vec![0..12, 38..62, 96..100]);
        assert_eq!(reached_nodes(std::slice::from_ref(&(0..100)), 100), std::iter::once(0..100).collect::<Vec<_>>());
        // Against the plain fold, on lengths with and without a tail, with
        // the largest entry at every place.
        for len in [0, 1, 3, 4, 5, 17, 64] {
            for at in 0..len {
                let mut v: Vec<f64> = (0..len).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
                v[at] = -100.0 - at as f64;
                assert_eq!(largest_magnitude(&v), v.iter().fold(0.0f64, |m, x| m.max(x.abs())));
            }
        }
        assert_eq!(largest_magnitude(&[]), 0.0);
    }

    /// A step on windows of the unknowns solves the Newton matrix's block on
    /// each (LU and L D Lᵀ alike, to 10⁻¹²), and the K Δx worked out from it
    /// is K's product with that step everywhere (10⁻¹² of its largest
    /// entry), the rows beside each window and between two windows closer
    /// than the band included.
    #[test]
    fn a_step_within_windows_solves_their_blocks_and_knows_its_stiffness_product() {
        let nodes = 300;
        let n = nodes * DOF;
        let mut rnd = uniform(3);
        // Symmetric, diagonally dominant, with the lateral system's band.
        let mut k = Matrix::zeros(n);
        for i in 0..n {
            for j in i..(i + HALF_BANDWIDTH + 1).min(n) {
                let v = if i == j { 20.0 + rnd() } else { rnd() };
                k.add(i, j, v);
                if i != j {
                    k.add(j, i, v);
                }
            }
        }
        // Wall tangents (symmetric, positive) at every third node, a pseudo-time diagonal, the ends held.
        let tangents: Vec<NodeTangent> = (0..nodes)
            .map(|i| {
                let b = 0.5 * rnd();
                (i % 3 == 0).then(|| [3.0 + rnd(), b, b, 3.0 + rnd()])
            })
            .collect();
        let inertia: Vec<f64> = (0..n).map(|_| 1.0 + rnd()).collect();
        let held = [0, 2, n - DOF, n - DOF + 2];
        let newton = NewtonMatrix::new(&k, 1.0, &tangents, Some((&inertia, 0.5)), &held);
        let mut r: Vec<f64> = (0..n).map(|_| rnd()).collect();
        for &d in &held {
            r[d] = 0.0;
        }
        // The first window holds the top's held unknowns; the last two are one node apart.
        let windows = [0..40 * DOF, 120 * DOF..180 * DOF, 181 * DOF..240 * DOF];
        let entry = |i: usize, c: usize| {
            let mut column = vec![0.0; 3 * HALF_BANDWIDTH + 1];
            newton.column(c, &mut column);
            Matrix::row_in_column(i, c).map_or(0.0, |at| column[at])
        };
        let mut dx = vec![0.0; n];
        for w in &windows {
            let mut by_lu = r[w.clone()].to_vec();
            assert!(newton.solve_within(w.clone(), Matrix::zeros(1), &mut by_lu).is_some());
            let mut by_ldlt = r[w.clone()].to_vec();
            assert!(newton.solve_symmetric_within(w.clone(), &mut SymmetricFactors::zeros(1), &mut by_ldlt));
            for (a, b) in by_lu.iter().zip(&by_ldlt) {
                assert!((a - b).abs() <= 1e-12 * a.abs().max(1e-3), "LU {a} against L D Lᵀ {b}");
            }
            for i in w.clone() {
                let row: f64 = w.clone().filter(|&j| j.abs_diff(i) <= HALF_BANDWIDTH).map(|j| entry(i, j) * by_lu[j - w.start]).sum();
                assert!((row - r[i]).abs() < 1e-12, "row {i} of the block: {row} against {}", r[i]);
            }
            dx[w.clone()].copy_from_slice(&by_lu);
        }
        let kdx = stiffness_times_step(&k, &r, &dx, &tangents, Some((&inertia, 0.5)), &held, &windows);
        let product = k.mul(&dx);
        let scale = product.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, (a, b)) in kdx.iter().zip(&product).enumerate() {
            assert!((a - b).abs() <= 1e-12 * scale, "row {i}: {a} against K Δx {b}");
        }
    }
}
