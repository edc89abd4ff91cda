//! The spline stiff-string model (seed 001): pipe in continuous contact
//! with the wall, following the hole's centreline, with the shear that its
//! bending stiffness carries. From the rod's moment balance the internal
//! force across the hole is
//!
//! ```text
//! n⊥ = −EI (κ² t + t″) + M_t t × t′
//! ```
//!
//! (t the tangent, t′ = κ n the curvature vector, M_t the torque), which in
//! the Frenet frame is −EI κ′ n + (M_t κ − EI κ τ) b. The force balance of
//! each node's cell (midpoint to midpoint) gives the wall force
//! N = −[n(above) − n(below) + weight]⊥ and the axial force; friction follows
//! the soft string's velocity split. The march runs from the bit; at every
//! node the tension, torque and wall force are solved together to round-off
//! (seed 001 iterates to 1 %). With EI = 0 it is the soft string; on an arc
//! of constant curvature the stiffness terms vanish. Derivation:
//! `docs/stiff-string.md`. Meaningful on a trajectory with continuous
//! curvature (the spline): minimum curvature's jumps in κ at stations are
//! concentrated forces EI Δκ / ds here.
//! A balance that would need the surface to push (hookload below zero) is
//! reported as a lock-up, [`ModelError::Locked`].

use crate::error::ModelError;
use crate::mesh::Mesh;
use crate::soft_string::LoadCase;
use wellpath::trajectory::Side;
use wellpath::{Trajectory, Vec3};

/// Results at one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplineStiffNode {
    /// Measured depth, m.
    pub md: f64,
    /// Force of the wall on the pipe at the node (over its cell), N (vector in north, east, TVD).
    pub wall_force: Vec3,
    /// Effective tension, N.
    pub effective_tension: f64,
    /// Torque, N·m.
    pub torque: f64,
    /// Bending moment EI κ, N·m.
    pub bending_moment: f64,
}

/// A spline stiff-string result.
#[derive(Debug, Clone, PartialEq)]
pub struct SplineStiffResult {
    /// Nodes from surface to bit.
    pub nodes: Vec<SplineStiffNode>,
    /// Hookload (plus the block weight), N.
    pub hookload: f64,
    /// Surface torque, N·m.
    pub surface_torque: f64,
    /// Largest change of the axial force in the last local iteration over all nodes, N.
    pub residual: f64,
    /// Most local iterations any node took.
    pub iterations: usize,
    /// Every node's local iteration met its tolerance (10⁻¹² of its
    /// tension) within its budget.
    pub converged: bool,
}

/// Local iterations allowed at a node.
const NODE_ITERATIONS: usize = 50;

/// Solves `load` on `mesh` (laid on `traj`), adding `block_weight` (N) to the hookload.
pub fn solve(traj: &dyn Trajectory, mesh: &Mesh, load: &LoadCase, block_weight: f64) -> Result<SplineStiffResult, ModelError> {
    load.validate()?;
    let nodes = &mesh.nodes;
    let n = nodes.len();
    if n < 2 {
        return Err(ModelError::Invalid { item: "mesh".into(), message: "has no elements".into() });
    }
    // Element midpoints: tangent, curvature vector, its derivative, EI.
    struct Mid {
        t: Vec3,
        k: Vec3,
        k_prime: Vec3,
        ei: f64,
    }
    let mut mids = Vec::with_capacity(n - 1);
    for (i, e) in mesh.elements.iter().enumerate() {
        let (a, b) = (nodes[i].md, nodes[i + 1].md);
        let p = traj.point_at(0.5 * (a + b), Side::Below)?;
        let k_top = traj.point_at(a, Side::Below)?.curvature;
        let k_bottom = traj.point_at(b, Side::Above)?.curvature;
        mids.push(Mid { t: p.tangent, k: p.curvature, k_prime: (k_bottom - k_top) * (1.0 / (b - a)), ei: e.ei });
    }
    // n⊥ at a midpoint under torque m: −EI (κ² t + t″) + m t × t′.
    let shear = |mid: &Mid, m: f64| mid.t * (-mid.ei * mid.k.dot(mid.k)) - mid.k_prime * mid.ei + mid.t.cross(mid.k) * m;
    let (mut out, mut residual, mut iterations, mut converged) = (vec![None; n], 0.0f64, 0, true);
    // Internal force and torque below the current cell: at the bit, the WOB
    // along the axis (no shear) and the bit torque.
    let zero = Vec3::new(0.0, 0.0, 0.0);
    let (mut tension_below, mut shear_below, mut torque_below) = (-load.wob, zero, load.bit_torque);
    for i in (0..n).rev() {
        let t = nodes[i].tangent;
        // The cell: half of each adjacent element.
        let (above, below) = (i.checked_sub(1).map(|k| &mesh.elements[k]), mesh.elements.get(i));
        let (h_up, h_down) = (above.map_or(0.0, |e| 0.5 * e.length), below.map_or(0.0, |e| 0.5 * e.length));
        let cell = [above, below].into_iter().flatten();
        let lateral_weight = cell.clone().map(|e| Vec3::DOWN * (0.5 * e.w_buoyed * e.length)).fold(zero, |a, b| a + b).reject(t);
        let radius = cell.clone().map(|e| e.contact_radius).fold(0.0, f64::max);
        let (mu_a, mu_r) = cell.fold((0.0f64, 0.0f64), |m, e| (m.0.max(e.mu_axial), m.1.max(e.mu_rotational)));
        let (axial, arm) = load.friction_split(radius);
        // Along the pipe the weight does w ΔTVD (exact on any trajectory
        // model, as in the soft string).
        let axial_weight: f64 = [(above, i.wrapping_sub(1)), (below, i)]
            .into_iter()
            .filter_map(|(e, k)| e.map(|e| 0.5 * e.w_buoyed * (nodes[k + 1].position.tvd - nodes[k].position.tvd)))
            .sum();
        // The tangents at the cell's ends differ from the node's by ∓κ h/2
        // across it: the tensions' pull is −κ (T_above h_up + T_below h_down).
        let kappa = (nodes[i].curvature_above + nodes[i].curvature_below) * 0.5;
        // The shear above (none at surface: the string leaves along the axis).
        let shear_above = |m: f64| i.checked_sub(1).map_or(zero, |k| shear(&mids[k], m));
        let (mut tension, mut torque, mut wall) = (tension_below + axial_weight, torque_below, zero);
        let (mut change, mut met) = (f64::INFINITY, false);
        for iteration in 1..=NODE_ITERATIONS {
            iterations = iterations.max(iteration);
            let s = shear_above(torque);
            wall = kappa * (-(tension * h_up + tension_below * h_down)) + (s - shear_below).reject(t) - lateral_weight;
            let f = wall.norm();
            let new_tension = tension_below + axial_weight + (shear_below - s).dot(t) + mu_a * axial * f;
            torque = torque_below + mu_r * arm * f;
            change = (new_tension - tension).abs();
            tension = new_tension;
            if change <= 1e-12 * tension.abs().max(1.0) {
                met = true;
                break;
            }
        }
        residual = residual.max(change);
        converged &= met;
        // At the node: between the cell's ends (the ends themselves at the string's ends).
        let node_tension = match (i == 0, i + 1 == n) {
            (true, _) => tension,
            (_, true) => tension_below,
            _ => 0.5 * (tension + tension_below),
        };
        let node_torque = if i == 0 { torque } else { 0.5 * (torque + torque_below) };
        (tension_below, shear_below, torque_below) = (tension, shear_above(torque), torque);
        let ei = [above, below].into_iter().flatten().map(|e| e.ei).fold(0.0, f64::max);
        out[i] = Some(SplineStiffNode {
            md: nodes[i].md,
            wall_force: wall,
            effective_tension: node_tension,
            torque: node_torque,
            bending_moment: ei * kappa.norm(),
        });
    }
    let nodes: Vec<SplineStiffNode> = out.into_iter().flatten().collect();
    let hookload = nodes[0].effective_tension + block_weight;
    // The derrick only pulls: a balance that needs the surface to push the
    // string down is a lock-up (moving down or on bottom, the wall's
    // friction holds more than the string's weight), as in the other models.
    if hookload < 0.0 {
        return Err(ModelError::Locked {
            item: "spline stiff-string solve".into(),
            message: format!("the wall's friction holds the string (the hookload would be {:.1} kN: the surface would have to push)", hookload / 1e3),
            last_iterate: None,
        });
    }
    Ok(SplineStiffResult { hookload, surface_torque: nodes[0].torque, nodes, residual, iterations, converged })
}
