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
//! stiffness. Newton's method with a backtracking line search on the
//! residual solves the system; each solve reports its iterations, residual,
//! largest penetration and whether it converged. Derivation:
//! `docs/stiff-string.md`.

use super::banded::Banded;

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
}

/// Settings of the lateral solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralOptions {
    /// Penalty stiffness of the wall as a multiple of EI / h³ of the
    /// stiffest element next to the node (default 10⁴).
    pub penalty_factor: f64,
    /// Residual tolerance, relative to the largest nodal load (default 10⁻⁹).
    pub tolerance: f64,
    /// Newton iterations allowed (default 200).
    pub max_iterations: usize,
}

impl Default for LateralOptions {
    fn default() -> Self {
        LateralOptions { penalty_factor: 1e4, tolerance: 1e-9, max_iterations: 200 }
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
    /// Newton iterations used.
    pub iterations: usize,
    /// Largest nodal residual, N.
    pub residual: f64,
    /// Largest penetration of the wall, m.
    pub max_penetration: f64,
    /// True when the residual met the tolerance.
    pub converged: bool,
}

/// Degrees of freedom per node: u₁, θ₁, u₂, θ₂.
const DOF: usize = 4;

/// Steps by which the wall is stiffened to its final penalty (×10 each).
const STIFFENING_STAGES: usize = 4;

impl LateralProblem {
    fn nodes(&self) -> usize {
        self.elements.len() + 1
    }

    /// Per node: the penalty stiffness, N/m.
    fn penalties(&self, options: &LateralOptions) -> Vec<f64> {
        (0..self.nodes())
            .map(|i| {
                let side = |e: Option<&LateralElement>| e.map_or(0.0, |e| e.ei / e.length.powi(3));
                options.penalty_factor * side(i.checked_sub(1).and_then(|k| self.elements.get(k))).max(side(self.elements.get(i)))
            })
            .collect()
    }

    /// Stiffness (bending + geometric) and the load vector, without the wall.
    /// The two end nodes are held on the hole's axis (moment-free).
    fn assemble(&self) -> (Banded, Vec<f64>) {
        let n = self.nodes() * DOF;
        let mut k = Banded::zeros(n, 2 * DOF - 1, 2 * DOF - 1);
        let mut f = vec![0.0; n];
        for (e_idx, e) in self.elements.iter().enumerate() {
            let h = e.length;
            let b = e.ei / h.powi(3);
            let bending = [
                [12.0, 6.0 * h, -12.0, 6.0 * h],
                [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
                [-12.0, -6.0 * h, 12.0, -6.0 * h],
                [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
            ];
            let g = e.tension / (30.0 * h);
            let geometric = [
                [36.0, 3.0 * h, -36.0, 3.0 * h],
                [3.0 * h, 4.0 * h * h, -3.0 * h, -h * h],
                [-36.0, -3.0 * h, 36.0, -3.0 * h],
                [3.0 * h, -h * h, -3.0 * h, 4.0 * h * h],
            ];
            for plane in 0..2 {
                let dofs = [e_idx * DOF + 2 * plane, e_idx * DOF + 2 * plane + 1, (e_idx + 1) * DOF + 2 * plane, (e_idx + 1) * DOF + 2 * plane + 1];
                for r in 0..4 {
                    for c in 0..4 {
                        k.add(dofs[r], dofs[c], b * bending[r][c] + g * geometric[r][c]);
                    }
                }
                // Uniform load (weight and the tension's pull round the bend).
                let q = e.lateral_weight[plane] + e.tension * e.curvature[plane];
                let uniform = [q * h / 2.0, q * h * h / 12.0, q * h / 2.0, -q * h * h / 12.0];
                // The hole's curvature bends the pipe: end moments ±EI κ.
                let m = e.ei * e.curvature[plane];
                let moments = [0.0, m, 0.0, -m];
                for r in 0..4 {
                    f[dofs[r]] += uniform[r] + moments[r];
                }
            }
        }
        // Ends on the axis: a stiff spring on u₁, u₂ of the first and last nodes.
        let scale = (0..n).map(|i| k.get(i, i).abs()).fold(0.0, f64::max).max(1.0);
        for node in [0, self.nodes() - 1] {
            for plane in 0..2 {
                k.add(node * DOF + 2 * plane, node * DOF + 2 * plane, 1e8 * scale);
            }
        }
        (k, f)
    }

    /// Solves for the offsets, starting from `start` (m per node) or, when
    /// None, from every node at the wall on the side the soft-string load
    /// (weight plus the tension's pull) presses it to.
    pub fn solve(&self, start: Option<&[[f64; 2]]>, options: &LateralOptions) -> LateralSolution {
        let nodes = self.nodes();
        let n = nodes * DOF;
        let (k, f) = self.assemble();
        let penalty = self.penalties(options);
        let mut x = vec![0.0; n];
        for i in 0..nodes {
            let u = match start {
                Some(s) => s[i],
                None => {
                    // The soft-string load at the node, from its elements.
                    let mut load = [0.0; 2];
                    for e in [i.checked_sub(1).and_then(|j| self.elements.get(j)), self.elements.get(i)].into_iter().flatten() {
                        for (p, l) in load.iter_mut().enumerate() {
                            *l += e.lateral_weight[p] + e.tension * e.curvature[p];
                        }
                    }
                    let norm = load[0].hypot(load[1]);
                    if norm > 0.0 && i > 0 && i + 1 < nodes {
                        [self.clearance[i] * load[0] / norm, self.clearance[i] * load[1] / norm]
                    } else {
                        [0.0, 0.0]
                    }
                }
            };
            x[i * DOF] = u[0];
            x[i * DOF + 2] = u[1];
        }
        let load_scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
        // The wall force k (|u| − c) cannot be resolved finer than the
        // round-off of |u| − c times k: the tolerance never goes below it.
        let round_off = 100.0 * f64::EPSILON * penalty.iter().zip(&self.clearance).fold(0.0f64, |m, (&k, &c)| m.max(k * c.abs()));
        let tol = (options.tolerance * load_scale).max(round_off);
        // Residual r = f + f_wall(x) − K x and the wall's tangent.
        let residual = |x: &[f64], penalty: &[f64], tangent: Option<&mut Banded>| -> Vec<f64> {
            let kx = k.mul(x);
            let mut r: Vec<f64> = f.iter().zip(&kx).map(|(a, b)| a - b).collect();
            let mut tangent = tangent;
            for i in 0..nodes {
                let (u1, u2) = (x[i * DOF], x[i * DOF + 2]);
                let norm = u1.hypot(u2);
                let gap = norm - self.clearance[i];
                if gap > 0.0 && norm > 0.0 {
                    let (n1, n2) = (u1 / norm, u2 / norm);
                    let kp = penalty[i];
                    r[i * DOF] -= kp * gap * n1;
                    r[i * DOF + 2] -= kp * gap * n2;
                    if let Some(t) = tangent.as_deref_mut() {
                        // d(k g n)/du = k (n nᵀ + g/|u| (I − n nᵀ)).
                        let s = gap / norm;
                        let (a, b, c) = (n1 * n1 + s * (1.0 - n1 * n1), n1 * n2 * (1.0 - s), n2 * n2 + s * (1.0 - n2 * n2));
                        t.add(i * DOF, i * DOF, kp * a);
                        t.add(i * DOF, i * DOF + 2, kp * b);
                        t.add(i * DOF + 2, i * DOF, kp * b);
                        t.add(i * DOF + 2, i * DOF + 2, kp * c);
                    }
                }
            }
            r
        };
        let norm_inf = |r: &[f64]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // A faint spring to the axis keeps a node without contact from
        // leaving the system singular before the wall takes hold.
        let faint = 1e-9 * penalty.iter().fold(0.0f64, |m, &p| m.max(p));
        let mut iterations = 0;
        let mut res = f64::INFINITY;
        // The wall is stiffened in steps (10⁻⁴, 10⁻³, … of its final
        // stiffness), each solved from the last: a soft wall lets the pipe
        // find which nodes touch before the stiff one pins them.
        for stage in (0..=STIFFENING_STAGES).rev() {
            let soft = 10f64.powi(-(stage as i32));
            let stage_penalty: Vec<f64> = penalty.iter().map(|p| p * soft).collect();
            let stage_tol = if stage == 0 { tol } else { tol.max(1e-6 * load_scale) };
            let mut r = residual(&x, &stage_penalty, None);
            res = norm_inf(&r);
            while res > stage_tol && iterations < options.max_iterations {
                iterations += 1;
                let mut jac = k.clone();
                for i in 0..nodes {
                    jac.add(i * DOF, i * DOF, faint);
                    jac.add(i * DOF + 2, i * DOF + 2, faint);
                }
                let _ = residual(&x, &stage_penalty, Some(&mut jac));
                let Some(lu) = jac.factor() else { break };
                let mut dx = r.clone();
                lu.solve(&mut dx);
                // Backtracking: halve the step until the residual falls.
                let mut step = 1.0;
                loop {
                    let trial: Vec<f64> = x.iter().zip(&dx).map(|(a, d)| a + step * d).collect();
                    let r_trial = residual(&trial, &stage_penalty, None);
                    let res_trial = norm_inf(&r_trial);
                    if res_trial < res || step < 1e-6 {
                        x = trial;
                        r = r_trial;
                        res = res_trial;
                        break;
                    }
                    step *= 0.5;
                }
            }
        }
        let mut offset = Vec::with_capacity(nodes);
        let mut slope = Vec::with_capacity(nodes);
        let mut wall_force = Vec::with_capacity(nodes);
        let mut max_penetration = 0.0f64;
        for i in 0..nodes {
            let u = [x[i * DOF], x[i * DOF + 2]];
            let norm = u[0].hypot(u[1]);
            let gap = norm - self.clearance[i];
            let push = if gap > 0.0 && norm > 0.0 { [-penalty[i] * gap * u[0] / norm, -penalty[i] * gap * u[1] / norm] } else { [0.0, 0.0] };
            max_penetration = max_penetration.max(gap);
            offset.push(u);
            slope.push([x[i * DOF + 1], x[i * DOF + 3]]);
            wall_force.push(push);
        }
        LateralSolution { offset, slope, wall_force, iterations, residual: res, max_penetration, converged: res <= tol }
    }
}
