//! Newton on the whole stiff-string system: each node's four lateral
//! unknowns (u₁, θ₁, u₂, θ₂) and its effective tension, the lateral
//! beam-column and the axial balance with the wall's friction linearised
//! together on one banded matrix.
//!
//! The axial balance of the element between nodes k and k + 1 is
//!
//! ```text
//! T_k = T_{k+1} + w Δz_k + μ_k N_k(u_k),     T_last = −WOB,
//! ```
//!
//! (μ_k the axial friction factor times the axial share of the sliding
//! velocity, signed with the motion; N_k the wall's push on node k), and the
//! lateral system depends on the tension through the geometric stiffness
//! and the pull round the bend. The torque adds nothing to either balance
//! (it is marched from the wall forces once they are known: its block of
//! the Newton matrix is triangular and uncoupled, so solving it with the
//! rest would give the same march).
//!
//! The step is taken from a converged lateral solution: there the lateral
//! residual vanishes and the coupled step's tension part is Newton's step
//! for the axial balance with the lateral unknowns eliminated (T − G(T) = 0,
//! G the march of the wall forces of the lateral solution under T): its
//! Jacobian I − G′ includes the lateral beam's response to the tension and
//! the friction's feedback, which the fixed point T ← G(T) leaves out. The
//! caller then solves the lateral problem under the new tension (with its
//! own globalisation, which finds the contacts that change): Newton on the
//! reduced system, the lateral unknowns eliminated by solving for them.
//! Derivation: `docs/stiff-string.md`.

use super::banded::Banded;
use super::lateral::{bend_load_per_tension, element_dofs, geometric_stiffness, LateralProblem, LateralSystem, Wall, DOF};

/// Unknowns per node: the lateral four, then the effective tension.
const NODE_DOF: usize = DOF + 1;

/// Sub-diagonals: the element couples a plane's (u, θ) at its two nodes,
/// 6 apart in this layout (u₂ of one node to θ₂ of the next).
const KL: usize = 6;

/// Super-diagonals: the lateral rows of a node depend on the tension of
/// the next node, up to 9 columns on (u₁ at node k to T at node k + 1).
const KU: usize = 9;

type Matrix = Banded<KL, KU>;

/// The axial balance along the beam.
pub(super) struct AxialBalance<'a> {
    /// Per element: its buoyed weight times the TVD it descends, N.
    pub(super) rise: &'a [f64],
    /// Per node: the axial friction factor times the axial share of the
    /// sliding velocity, signed with the motion (0 at the held ends).
    pub(super) friction: &'a [f64],
    /// Tension at the last node (the bit), N: −WOB.
    pub(super) bottom: f64,
}

/// The coupled Newton step from the lateral state `sys.x` (the system of
/// `problem`, the lateral problem under `tension`): the change of each
/// node's lateral state (u₁, θ₁, u₂, θ₂) and of its tension, N. None when
/// the matrix is singular or the step is not finite.
pub(super) fn newton_step(problem: &LateralProblem, sys: &LateralSystem, axial: &AxialBalance, tension: &[f64]) -> Option<(Vec<f64>, Vec<f64>)> {
    let n = tension.len();
    let held = problem.centred_ends();
    let wall = Wall { penalty: &sys.penalty, width: &sys.width };
    let (lateral, _) = problem.residual(&sys.k, &sys.f, &wall, &sys.x, &held);
    let pushes = problem.wall_pushes(&wall, &sys.x);
    let mut step = vec![0.0; n * NODE_DOF];
    for i in 0..n {
        step[i * NODE_DOF..i * NODE_DOF + DOF].copy_from_slice(&lateral[i * DOF..(i + 1) * DOF]);
        step[i * NODE_DOF + DOF] =
            if i + 1 < n { tension[i + 1] + axial.rise[i] + axial.friction[i] * pushes[i] - tension[i] } else { axial.bottom - tension[i] };
    }
    newton_matrix(problem, sys, &wall, &held, axial, n).factor()?.solve(&mut step);
    if !step.iter().all(|v| v.is_finite()) {
        return None;
    }
    let lateral_step = (0..n * DOF).map(|d| step[(d / DOF) * NODE_DOF + d % DOF]).collect();
    let tension_step = (0..n).map(|i| step[i * NODE_DOF + DOF]).collect();
    Some((lateral_step, tension_step))
}

/// The coupled Newton matrix at the state `sys.x` of `n` nodes: the
/// lateral tangent (stiffness, wall), the lateral rows' derivative by the
/// tension, the axial rows; the held offsets fixed.
fn newton_matrix(problem: &LateralProblem, sys: &LateralSystem, wall: &Wall, held: &[usize], axial: &AxialBalance, n: usize) -> Matrix {
    let at = |d: usize| (d / DOF) * NODE_DOF + d % DOF;
    let tension_of = |node: usize| node * NODE_DOF + DOF;
    let mut a = Matrix::zeros(n * NODE_DOF);
    let lateral = n * DOF;
    // The lateral stiffness, K(T) with its faint springs.
    for c in 0..lateral {
        for r in c.saturating_sub(DOF + 1)..(c + DOF + 2).min(lateral) {
            let v = sys.k.get(r, c);
            if v != 0.0 {
                add_in_band(&mut a, at(r), at(c), v);
            }
        }
    }
    // The wall's tangent on each node's offsets.
    for (i, tangent) in problem.wall_tangents(wall, &sys.x).iter().enumerate() {
        if let Some(w) = tangent {
            let (u1, u2) = (i * NODE_DOF, i * NODE_DOF + 2);
            a.add(u1, u1, w[0]);
            a.add(u1, u2, w[1]);
            a.add(u2, u1, w[2]);
            a.add(u2, u2, w[3]);
        }
    }
    // −∂r/∂T of the lateral rows: each element's mean tension is half its
    // nodes', and r = f(T) − K(T) x + f_wall.
    for (e_idx, e) in problem.elements.iter().enumerate() {
        let geometric = geometric_stiffness(e.length);
        for plane in 0..2 {
            let dofs = element_dofs(e_idx, plane);
            let bend = bend_load_per_tension(e.length, e.curvature[plane]);
            for r in 0..4 {
                let gx: f64 = (0..4).map(|c| geometric[r][c] * sys.x[dofs[c]]).sum();
                let v = 0.5 * (gx - bend[r]);
                a.add(at(dofs[r]), tension_of(e_idx), v);
                a.add(at(dofs[r]), tension_of(e_idx + 1), v);
            }
        }
    }
    // The axial rows: −∂/∂(x, T) of T_{k+1} + rise + μ N_k(u_k) − T_k.
    for k in 0..n {
        let row = tension_of(k);
        a.add(row, row, 1.0);
        if k + 1 < n {
            a.add(row, tension_of(k + 1), -1.0);
            if axial.friction[k] != 0.0 {
                if let Some(c) = problem.contact(wall, &sys.x, k) {
                    a.add(row, k * NODE_DOF, -axial.friction[k] * c.stiffness * c.normal[0]);
                    a.add(row, k * NODE_DOF + 2, -axial.friction[k] * c.stiffness * c.normal[1]);
                }
            }
        }
    }
    // The held offsets: their rows and columns cleared, the diagonal kept.
    for &d in held {
        let c = at(d);
        let kept = a.get(c, c).abs().max(1.0);
        for j in c.saturating_sub(KL.max(KU))..(c + KL.max(KU) + 1).min(n * NODE_DOF) {
            for (r, col) in [(c, j), (j, c)] {
                if Matrix::row_in_column(r, col).is_some() {
                    a.set(r, col, 0.0);
                }
            }
        }
        a.set(c, c, kept);
    }
    a
}

/// Adds `v` at (r, c) of `a`: a lateral stiffness entry, always inside the
/// coupled band (an element's entries lie 6 apart at most), checked.
fn add_in_band(a: &mut Matrix, r: usize, c: usize, v: f64) {
    assert!(Matrix::row_in_column(r, c).is_some(), "lateral entry ({r}, {c}) outside the coupled band");
    a.add(r, c, v);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::lateral::{LateralElement, LateralOptions};

    /// One-metre elements of 5-in pipe (EI 6.4 MN·m²) in an 8.5-in hole
    /// through a 3°/30 m build, weight 250 N/m across the hole, under the
    /// node tensions `t`.
    fn problem(t: &[f64]) -> LateralProblem {
        let elements = t
            .windows(2)
            .map(|w| LateralElement { length: 1.0, ei: 6.4e6, tension: 0.5 * (w[0] + w[1]), lateral_weight: [-250.0, 30.0], curvature: [1.745e-3, 0.0] })
            .collect();
        LateralProblem { elements, clearance: vec![0.04; t.len()], rotation_friction: Vec::new() }
    }

    #[test]
    fn coupled_matrix_is_the_jacobian_of_both_balances() {
        // Central differences of both residuals (lateral and axial) along
        // random directions against the coupled Newton matrix: the
        // matrix is −∂r/∂(x, T). The pipe lies on the wall along the build
        // (every node at least 10⁻⁹ m from the wall and from the end of
        // its smooth onset, the two kinks of the wall's law, so that a
        // difference step of 10⁻¹⁰ m crosses none); relative
        // error within 10⁻⁶ (measured 10⁻⁷, round-off).
        let n = 201;
        let tension: Vec<f64> = (0..n).map(|k| 80e3 + 1e3 * k as f64).collect();
        let p = problem(&tension);
        // A softer wall than the default (10² EI/m³): deeper contacts, the
        // same Jacobian.
        let options = LateralOptions { penalty_factor: 1e2, ..LateralOptions::default() };
        let sol = p.solve(None, &options);
        assert!(sol.converged);
        let sys = p.prepare(Some(&sol.states()), &options);
        let rise = vec![-40.0; n - 1];
        let friction: Vec<f64> = (0..n).map(|k| if k == 0 || k + 1 == n { 0.0 } else { -0.3 }).collect();
        let axial = AxialBalance { rise: &rise, friction: &friction, bottom: 0.0 };
        let held = p.centred_ends();
        let wall_penalty = sys.penalty.clone();
        let wall_width = sys.width.clone();
        let wall = Wall { penalty: &wall_penalty, width: &wall_width };
        let gaps: Vec<f64> = (1..n - 1).map(|i| sys.x[i * DOF].hypot(sys.x[i * DOF + 2]) - 0.04).collect();
        let touching = gaps.iter().filter(|&&g| g > 0.0).count();
        let clear_of_kinks = gaps.iter().zip(&wall_width[1..]).all(|(&g, &w)| g.abs() > 1e-9 && (g - w).abs() > 1e-9);
        let near_kinks: Vec<(f64, f64)> =
            gaps.iter().zip(&wall_width[1..]).filter(|(g, w)| g.abs() <= 1e-9 || (**g - **w).abs() <= 1e-9).map(|(g, w)| (*g, *w)).collect();
        assert!(touching >= 100 && clear_of_kinks, "{touching} nodes touch; (gap, onset) near a kink of the wall's law: {near_kinks:?}");
        let matrix = newton_matrix(&p, &sys, &wall, &held, &axial, n);
        let residual = |x: &[f64], t: &[f64]| -> Vec<f64> {
            let q = problem(t);
            let (k, f) = q.assemble();
            let (lateral, _) = q.residual(&k, &f, &wall, x, &held);
            let pushes = q.wall_pushes(&wall, x);
            let mut r = vec![0.0; n * NODE_DOF];
            for i in 0..n {
                r[i * NODE_DOF..i * NODE_DOF + DOF].copy_from_slice(&lateral[i * DOF..(i + 1) * DOF]);
                r[i * NODE_DOF + DOF] = if i + 1 < n { t[i + 1] + rise[i] + friction[i] * pushes[i] - t[i] } else { -t[i] };
            }
            r
        };
        let mut seed = 12345u64;
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut worst = 0.0f64;
        for _ in 0..3 {
            // A direction: 10⁻¹⁰ m and 10⁻¹⁰ rad on the lateral unknowns
            // (none on the held ones), 10⁻³ N on the tension.
            let v: Vec<f64> = (0..n * NODE_DOF)
                .map(|d| {
                    let lateral = d % NODE_DOF < DOF;
                    let held_offset = held.contains(&((d / NODE_DOF) * DOF + d % NODE_DOF)) && lateral;
                    if held_offset {
                        0.0
                    } else if lateral {
                        1e-10 * random()
                    } else {
                        1e-3 * random()
                    }
                })
                .collect();
            let shifted = |s: f64| {
                let x: Vec<f64> = (0..n * DOF).map(|d| sys.x[d] + s * v[(d / DOF) * NODE_DOF + d % DOF]).collect();
                let t: Vec<f64> = (0..n).map(|i| tension[i] + s * v[i * NODE_DOF + DOF]).collect();
                residual(&x, &t)
            };
            let (plus, minus) = (shifted(1.0), shifted(-1.0));
            let av = matrix.mul(&v);
            let scale = av.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            for (d, a) in av.iter().enumerate() {
                let fd = -(plus[d] - minus[d]) / 2.0;
                worst = worst.max((fd - a).abs() / scale);
                assert!((fd - a).abs() <= 1e-6 * scale, "row {d}: finite differences {fd} vs the matrix {a} (scale {scale})");
            }
        }
        eprintln!("{touching} nodes on the wall; largest relative difference {worst:.1e}");
    }
}
