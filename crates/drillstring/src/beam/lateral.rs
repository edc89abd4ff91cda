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

/// Stiffness of the faint spring holding every node to the axis, as a
/// fraction of the wall's (its force at the wall is about 10⁻¹² × penalty ×
/// clearance, a fraction of a newton).
const FAINT: f64 = 1e-12;

/// Length over which the wall's penalty matches the pipe's bending
/// stiffness, m: k = factor × EI / L³ of the stiffer adjacent section.
const PENALTY_LENGTH: f64 = 1.0;

/// The unknowns (u, θ at both nodes) of element `e_idx` in `plane`.
fn element_dofs(e_idx: usize, plane: usize) -> [usize; 4] {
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
    let g = e.tension / (30.0 * h);
    let geometric = [
        [36.0, 3.0 * h, -36.0, 3.0 * h],
        [3.0 * h, 4.0 * h * h, -3.0 * h, -h * h],
        [-36.0, -3.0 * h, 36.0, -3.0 * h],
        [3.0 * h, -h * h, -3.0 * h, 4.0 * h * h],
    ];
    let mut ke = [[0.0; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            ke[r][c] = b * bending[r][c] + g * geometric[r][c];
        }
    }
    // Uniform load (weight and the tension's pull round the bend).
    let q = e.lateral_weight[plane] + e.tension * e.curvature[plane];
    // The hole's curvature bends the pipe: end moments ±EI κ.
    let m = e.ei * e.curvature[plane];
    (ke, [q * h / 2.0, q * h * h / 12.0 + m, q * h / 2.0, -q * h * h / 12.0 - m])
}

/// A held end's row of the system before it was eliminated: what gives its
/// support reaction.
struct SupportRow {
    dof: usize,
    /// (column, entry) of the stiffness row.
    cols: Vec<(usize, f64)>,
    load: f64,
}

/// Degrees of freedom per node: u₁, θ₁, u₂, θ₂.
const DOF: usize = 4;

/// Steps by which the wall is stiffened to its final penalty (×10 each).
const STIFFENING_STAGES: usize = 4;

/// Half-width of the window over which the starting guess takes the
/// smallest clearance, m (about a joint of pipe).
const GUESS_SPAN: f64 = 6.0;

impl LateralProblem {
    fn nodes(&self) -> usize {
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

    /// The prescribed offsets: u₁, u₂ of the two end nodes.
    fn fixed(&self) -> [usize; 4] {
        let last = (self.nodes() - 1) * DOF;
        [0, 2, last, last + 2]
    }

    /// Stiffness (bending + geometric) and the load vector, without the wall.
    /// The two end nodes are held on the hole's axis (moment-free).
    fn assemble(&self) -> (Banded, Vec<f64>, Vec<SupportRow>) {
        let n = self.nodes() * DOF;
        let mut k = Banded::zeros(n, 2 * DOF - 1, 2 * DOF - 1);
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
        // Ends on the axis: u₁ = u₂ = 0 at the first and last nodes,
        // eliminated from the system (their loads go to the supports). Their
        // rows are kept to give the support reactions afterwards.
        let rows = self
            .fixed()
            .iter()
            .map(|&dof| {
                let cols = (dof.saturating_sub(2 * DOF - 1)..(dof + 2 * DOF).min(n)).map(|j| (j, k.get(dof, j))).collect();
                SupportRow { dof, cols, load: f[dof] }
            })
            .collect();
        for dof in self.fixed() {
            let d = k.get(dof, dof).abs().max(1.0);
            k.fix(dof, d);
            f[dof] = 0.0;
        }
        (k, f, rows)
    }

    /// Solves for the offsets, starting from `start` (m per node) or, when
    /// None, from every node at the wall on the side the soft-string load
    /// (weight plus the tension's pull) presses it to.
    pub fn solve(&self, start: Option<&[[f64; 2]]>, options: &LateralOptions) -> LateralSolution {
        let nodes = self.nodes();
        let n = nodes * DOF;
        let (k, f, support_rows) = self.assemble();
        let penalty = self.penalties(options);
        // The guess lays the pipe straight on its largest diameters: at each
        // node the smallest clearance within GUESS_SPAN (tool joints hold the
        // body off the wall).
        let mut s_at = Vec::with_capacity(nodes);
        s_at.push(0.0);
        for e in &self.elements {
            s_at.push(s_at[s_at.len() - 1] + e.length);
        }
        let mut reach = vec![0.0; nodes];
        let mut lo = 0;
        for i in 0..nodes {
            while s_at[i] - s_at[lo] > GUESS_SPAN {
                lo += 1;
            }
            let mut m = f64::INFINITY;
            let mut j = lo;
            while j < nodes && s_at[j] - s_at[i] <= GUESS_SPAN {
                m = m.min(self.clearance[j]);
                j += 1;
            }
            reach[i] = m;
        }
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
                        [reach[i] * load[0] / norm, reach[i] * load[1] / norm]
                    } else {
                        [0.0, 0.0]
                    }
                }
            };
            x[i * DOF] = u[0];
            x[i * DOF + 2] = u[1];
        }
        let load_scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1.0);
        // The wall's smoothing width: where the push is 10⁻³ of the largest
        // nodal load, per node (a narrow, smooth onset that Newton can follow).
        let width: Vec<f64> = penalty.iter().map(|&k| 1e-3 * load_scale / k).collect();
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
                let (push, stiff) = wall_law(gap, penalty[i], width[i]);
                if push > 0.0 && norm > 0.0 {
                    let (n1, n2) = (u1 / norm, u2 / norm);
                    // Friction of rotating pipe: μ F along −(t × n) = (n₂, −n₁).
                    let mu = self.rotation_friction.get(i).copied().unwrap_or(0.0);
                    r[i * DOF] += -push * n1 + mu * push * n2;
                    r[i * DOF + 2] += -push * n2 - mu * push * n1;
                    if let Some(t) = tangent.as_deref_mut() {
                        // d(F(g) n)/du = F′ n nᵀ + F/|u| (I − n nᵀ) = [a b; b c];
                        // the friction's is μ R times it, R = [0 1; −1 0].
                        let s = push / norm;
                        let (a, b, c) = (stiff * n1 * n1 + s * (1.0 - n1 * n1), n1 * n2 * (stiff - s), stiff * n2 * n2 + s * (1.0 - n2 * n2));
                        t.add(i * DOF, i * DOF, a - mu * b);
                        t.add(i * DOF, i * DOF + 2, b - mu * c);
                        t.add(i * DOF + 2, i * DOF, b + mu * a);
                        t.add(i * DOF + 2, i * DOF + 2, c + mu * b);
                    }
                }
            }
            r
        };
        let norm_inf = |r: &[f64]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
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
            let stage_start = iterations;
            while res > stage_tol && iterations - stage_start < options.max_iterations {
                iterations += 1;
                let mut jac = k.clone();
                let _ = residual(&x, &stage_penalty, Some(&mut jac));
                for dof in self.fixed() {
                    let d = jac.get(dof, dof);
                    jac.fix(dof, d);
                }
                let Some(lu) = jac.factor() else { break };
                let mut dx = r.clone();
                lu.solve(&mut dx);
                // Backtracking on the sum of squared residuals (the Newton
                // direction descends it; the largest residual alone may rise
                // while the rest falls): halve the step until it falls.
                let merit = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
                let m0 = merit(&r);
                let mut step = 1.0;
                loop {
                    let trial: Vec<f64> = x.iter().zip(&dx).map(|(a, d)| a + step * d).collect();
                    let r_trial = residual(&trial, &stage_penalty, None);
                    if merit(&r_trial) < m0 || step < 1e-6 {
                        x = trial;
                        res = norm_inf(&r_trial);
                        r = r_trial;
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
        for (e_idx, e) in self.elements.iter().enumerate() {
            // Per plane: the moments at the element's start and end.
            let ends = [0, 1].map(|plane| {
                let dofs = element_dofs(e_idx, plane);
                let (ke, fe) = element_system(e, plane);
                let m: Vec<f64> = (0..4).map(|r| (0..4).map(|c| ke[r][c] * x[dofs[c]]).sum::<f64>() - fe[r]).collect();
                (-m[1], m[3])
            });
            bending_moment[e_idx] = bending_moment[e_idx].max(ends[0].0.hypot(ends[1].0));
            bending_moment[e_idx + 1] = bending_moment[e_idx + 1].max(ends[0].1.hypot(ends[1].1));
        }
        // Support reactions: what the held ends must supply, K x − f on their rows.
        let mut end_reactions = [[0.0; 2]; 2];
        for row in &support_rows {
            let reaction: f64 = row.cols.iter().map(|&(j, v)| v * x[j]).sum::<f64>() - row.load;
            let (end, plane) = (usize::from(row.dof >= DOF), (row.dof % DOF) / 2);
            end_reactions[end][plane] = reaction;
        }
        LateralSolution { offset, slope, wall_force, bending_moment, end_reactions, iterations, residual: res, max_penetration, converged: res <= tol }
    }
}
