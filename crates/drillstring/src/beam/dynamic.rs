//! The time-integration route to the lateral steady state (seed 000's):
//! the beam given mass and damping, released from the starting guess at
//! rest and integrated in time until its kinetic energy falls below a
//! threshold. Implicit generalised-α (Chung & Hulbert 1993) with the
//! high-frequency dissipation ρ∞, Newton's method on the banded system
//! within each step, mass-proportional damping. The reference the direct
//! Newton route is checked against (`docs/stiff-string.md`).

use super::lateral::{Factors, LateralOptions, LateralProblem, LateralSolution, LateralSystem, Matrix, NewtonMatrix, NodeState, NodeTangent, Wall, DOF};

/// Settings of the time integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicOptions {
    /// The wall and the residual tolerance of the steps' Newton solves
    /// (relative to the largest nodal load).
    pub lateral: LateralOptions,
    /// Kinetic energy below which the beam is at rest, J (default 10⁻⁸ J:
    /// at 10⁻⁴ J the extended-reach example's light contacts in its
    /// tortuous zone were still moving, some joints' wall force 20–500 %
    /// off Newton's; seed 000's 0.01 J stops a rotating string's climb up
    /// the wall early).
    pub kinetic_energy_threshold: f64,
    /// Spectral radius at infinite frequency of generalised-α (0 to 1;
    /// default 0: the wall's stiff contact modes, ω Δt ≫ 1, damped in one
    /// step — at 0.5 half of each ringing survived a step and the route
    /// took twice the steps' Newton work; the bending modes, ω Δt ≲ 1,
    /// barely touched).
    pub rho_infinity: f64,
    /// Steps allowed.
    pub max_steps: usize,
}

impl Default for DynamicOptions {
    fn default() -> Self {
        DynamicOptions {
            lateral: LateralOptions { tolerance: 1e-7, ..LateralOptions::default() },
            kinetic_energy_threshold: 1e-8,
            rho_infinity: 0.0,
            max_steps: 20_000,
        }
    }
}

/// How a time integration went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicReport {
    /// Time steps taken.
    pub steps: usize,
    /// Step, s.
    pub time_step: f64,
    /// Simulated time, s.
    pub time: f64,
    /// Kinetic energy at the end, J.
    pub kinetic_energy: f64,
    /// Mass-proportional damping, 1/s.
    pub damping: f64,
}

/// Span over which the reference frequency of the damping and the step is
/// taken, m (about three joints of pipe: critical damping there settles the
/// long, slow modes of pipe hanging between contacts in a few hundred steps,
/// where a one-joint span over-damps them into thousands).
const REFERENCE_SPAN: f64 = 30.0;

/// Newton iterations allowed within a step (each trial of a halved step
/// counts as one).
const STEP_ITERATIONS: usize = 30;

/// Smallest share of a Newton step the step's backtracking tries (then
/// takes it whatever its residual).
const SMALLEST_STEP_SHARE: f64 = 1.0 / 256.0;

/// The lateral beam in time: lumped mass (half of each element's mass on
/// its nodes, rotary inertia m h³/24 on the slopes), mass-proportional
/// damping, implicit generalised-α with Newton's method on the banded
/// system within each step. The problem may change from step to step (its
/// tension and rotating friction), its nodes and wall not.
pub struct LateralStepper {
    x: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    mass: Vec<f64>,
    damping: f64,
    /// Generalised-α's α_m, α_f, β, γ.
    alpha_m: f64,
    alpha_f: f64,
    beta: f64,
    gamma: f64,
    penalty: Vec<f64>,
    width: Vec<f64>,
    tol: f64,
    /// The last factorised tangent, kept for modified Newton.
    factored: Option<Factors>,
    /// Keep the factorisation between iterations and steps (modified
    /// Newton) instead of factorising at every iteration.
    modified_newton: bool,
    /// Full Newton steps that raise the residual are halved (see
    /// [`LateralStepper::with_backtracking`]).
    backtracking: bool,
}

/// Residual contraction an iteration below which a kept factorisation is
/// used again.
const STALE_CONTRACTION: f64 = 0.25;

/// The tangential friction of rotating pipe at a node, taken with the
/// lateral motion (the slip at the contact is the pipe's surface speed
/// plus its centre's speed round the wall): μ N s / max(√(v_a² + s²), v_s)
/// against the slip s, implicit in the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tangential {
    /// Rotational friction factor.
    pub mu: f64,
    /// Surface speed ω r of the pipe at the contact, m/s (clockwise looking down-hole positive).
    pub surface_speed: f64,
    /// Axial sliding speed, m/s.
    pub axial_speed: f64,
    /// Regularising speed v_s, m/s.
    pub static_speed: f64,
}

/// A step's Newton solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Newton iterations.
    pub iterations: usize,
    /// Factorisations of the tangent (modified Newton keeps the last).
    pub factorisations: usize,
    /// Largest dynamic residual at the end, N.
    pub residual: f64,
    /// The residual reached the tolerance.
    pub converged: bool,
}

impl LateralStepper {
    /// The beam of `problem` at rest at `start` (or the guess) with mass
    /// `mass_per_length` kg/m per element, damping `damping` 1/s (times the
    /// mass), high-frequency dissipation `rho_inf`, the wall and tolerance
    /// of `options`; the accelerations consistent with the forces there.
    pub fn new(problem: &LateralProblem, start: Option<&[NodeState]>, mass_per_length: &[f64], damping: f64, rho_inf: f64, options: &LateralOptions) -> Self {
        let n = problem.nodes() * DOF;
        let sys = problem.prepare(start, options);
        let mut mass = vec![0.0; n];
        for (e_idx, (e, &m)) in problem.elements.iter().zip(mass_per_length).enumerate() {
            for node in [e_idx, e_idx + 1] {
                for plane in 0..2 {
                    mass[node * DOF + 2 * plane] += 0.5 * m * e.length;
                    mass[node * DOF + 2 * plane + 1] += m * e.length.powi(3) / 24.0;
                }
            }
        }
        let rho = rho_inf.clamp(0.0, 1.0);
        let (alpha_m, alpha_f) = ((2.0 * rho - 1.0) / (rho + 1.0), rho / (rho + 1.0));
        let gamma = 0.5 - alpha_m + alpha_f;
        let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);
        let wall = Wall { penalty: &sys.penalty, width: &sys.width };
        let (r0, _) = problem.residual(&sys.k, &sys.f, &wall, &sys.x, &problem.centred_ends());
        let a = r0.iter().zip(&mass).map(|(r, m)| if *m > 0.0 { r / m } else { 0.0 }).collect();
        LateralStepper {
            v: vec![0.0; n],
            a,
            mass,
            damping,
            alpha_m,
            alpha_f,
            beta,
            gamma,
            penalty: sys.penalty,
            width: sys.width,
            tol: sys.tol,
            x: sys.x,
            factored: None,
            modified_newton: false,
            backtracking: false,
        }
    }

    /// The beam of `problem` at rest in the static `solution` (offsets and
    /// slopes), as [`LateralStepper::new`] otherwise.
    pub fn at_rest_in(
        problem: &LateralProblem,
        solution: &LateralSolution,
        mass_per_length: &[f64],
        damping: f64,
        rho_inf: f64,
        options: &LateralOptions,
    ) -> Self {
        LateralStepper::new(problem, Some(&solution.states()), mass_per_length, damping, rho_inf, options)
    }

    /// One step of `dt` s under `problem` (same nodes and wall as at the
    /// start), with the tangential friction `tangential` at each node (empty:
    /// the problem's own, from its rotating friction factors, as statics
    /// take it). Newton on the step's dynamic balance, backtracked if
    /// [`LateralStepper::with_backtracking`].
    pub fn step(&mut self, problem: &LateralProblem, dt: f64, tangential: &[Tangential]) -> StepReport {
        let n = self.x.len();
        let (k, f) = problem.assemble();
        let held = problem.centred_ends();
        let wall = Wall { penalty: &self.penalty, width: &self.width };
        let (am, af, beta, gamma, damping) = (self.alpha_m, self.alpha_f, self.beta, self.gamma, self.damping);
        let (x, v, a) = (&self.x, &self.v, &self.a);
        let mut local = problem.clone();
        if !tangential.is_empty() {
            local.rotation_friction = vec![0.0; problem.nodes()];
        }
        let norm_inf = |r: &[f64]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut x1 = x.clone();
        let (mut a1, mut v1) = (a.clone(), v.clone());
        let (inverse_beta_dt2, a_share) = (1.0 / (beta * dt * dt), 0.5 / beta - 1.0);
        let kinematics = |x1: &[f64], a1: &mut [f64], v1: &mut [f64]| {
            for d in 0..n {
                a1[d] = (x1[d] - x[d] - dt * v[d]) * inverse_beta_dt2 - a_share * a[d];
                v1[d] = v[d] + dt * ((1.0 - gamma) * a[d] + gamma * a1[d]);
            }
        };
        let mut report = StepReport { iterations: 0, factorisations: 0, residual: f64::INFINITY, converged: false };
        let mut xm = vec![0.0; n];
        // The last full Newton step: where it started, the step, the
        // residual's square there, the share of it now tried.
        let mut backtrack: Option<(Vec<f64>, Vec<f64>, f64, f64)> = None;
        for _ in 0..STEP_ITERATIONS {
            kinematics(&x1, &mut a1, &mut v1);
            for ((m, p), q) in xm.iter_mut().zip(&x1).zip(x) {
                *m = (1.0 - af) * p + af * q;
            }
            // Tangential friction along τ = (n₂, −n₁) = −(t × n), against the
            // slip s = ω r + (t × n)·v at the α-point: the problem's rotating
            // friction factor becomes μ φ(s) (its force and its tangent in
            // the offsets are the statics'), and φ's dependence on the
            // velocity adds the damping-like tangent c τ τᵀ.
            let mut friction_tangent = Vec::new();
            if !tangential.is_empty() {
                let rate = (1.0 - af) * gamma / (beta * dt);
                for (i, tf) in tangential.iter().enumerate() {
                    let (u1, u2) = (xm[i * DOF], xm[i * DOF + 2]);
                    let norm = (u1 * u1 + u2 * u2).sqrt();
                    if norm <= 0.0 || tf.mu == 0.0 {
                        local.rotation_friction[i] = 0.0;
                        continue;
                    }
                    let (n1, n2) = (u1 / norm, u2 / norm);
                    let (w1, w2) = ((1.0 - af) * v1[i * DOF] + af * v[i * DOF], (1.0 - af) * v1[i * DOF + 2] + af * v[i * DOF + 2]);
                    let slip = tf.surface_speed - n2 * w1 + n1 * w2;
                    let speed = (tf.axial_speed * tf.axial_speed + slip * slip).sqrt();
                    let (phi, slope) = if speed > tf.static_speed {
                        (slip / speed, tf.axial_speed * tf.axial_speed / speed.powi(3))
                    } else {
                        (slip / tf.static_speed, 1.0 / tf.static_speed)
                    };
                    local.rotation_friction[i] = tf.mu * phi;
                    friction_tangent.push((i, n1, n2, tf.mu * slope * rate));
                }
            }
            let (mut r, _) = local.residual(&k, &f, &wall, &xm, &held);
            for d in 0..n {
                let am_d = (1.0 - am) * a1[d] + am * a[d];
                let vm_d = (1.0 - af) * v1[d] + af * v[d];
                r[d] -= self.mass[d] * (am_d + damping * vm_d);
            }
            for &d in &held {
                r[d] = 0.0;
            }
            let previous = report.residual;
            report.residual = norm_inf(&r);
            if report.residual <= self.tol {
                report.converged = true;
                break;
            }
            report.iterations += 1;
            // The last full Newton step raised the residual: halve it.
            let merit: f64 = r.iter().map(|v| v * v).sum();
            if let Some((base, dx, m0, share)) = backtrack.as_mut() {
                if merit > *m0 && *share > SMALLEST_STEP_SHARE {
                    *share *= 0.5;
                    for ((p, b), d) in x1.iter_mut().zip(base.iter()).zip(dx.iter()) {
                        *p = b + *share * d;
                    }
                    continue;
                }
            }
            backtrack = None;
            // Modified Newton: the last factorisation (of this step or an
            // earlier one) is kept while it cuts the residual fourfold an
            // iteration; otherwise the tangent is factorised afresh.
            if let Some(lu) = self.factored.as_ref().filter(|_| self.modified_newton && report.residual <= STALE_CONTRACTION * previous) {
                lu.solve(&mut r);
                for (p, dx) in x1.iter_mut().zip(&r) {
                    *p += dx;
                }
                continue;
            }
            // The tangent (1 − α_f)(K + W) plus the slip's damping-like
            // friction tangent and the inertia, written into the elimination.
            let mut tangents: Vec<NodeTangent> = local.wall_tangents(&wall, &xm).into_iter().map(|t| t.map(|t| t.map(|v| v * (1.0 - af)))).collect();
            let pushes = if friction_tangent.is_empty() { Vec::new() } else { local.wall_pushes(&wall, &xm) };
            for &(i, n1, n2, c) in &friction_tangent {
                let c = c * pushes[i];
                let t = tangents[i].get_or_insert([0.0; 4]);
                t[0] += c * n2 * n2;
                t[1] -= c * n2 * n1;
                t[2] -= c * n1 * n2;
                t[3] += c * n1 * n1;
            }
            let inertia = (1.0 - am) / (beta * dt * dt) + damping * (1.0 - af) * gamma / (beta * dt);
            let storage = self.factored.take().map_or_else(|| Matrix::zeros(n), Factors::into_storage);
            let newton = NewtonMatrix::new(&k, 1.0 - af, &tangents, Some((&self.mass, inertia)), &held);
            let Some(lu) = newton.solve(storage, &mut r) else { break };
            if self.backtracking {
                backtrack = Some((x1.clone(), r.clone(), merit, 1.0));
            }
            for (p, dx) in x1.iter_mut().zip(&r) {
                *p += dx;
            }
            self.factored = Some(lu);
            report.factorisations += 1;
        }
        kinematics(&x1, &mut a1, &mut v1);
        (self.x, self.v, self.a) = (x1, v1, a1);
        report
    }

    /// Keeps the tangent's factorisation while it cuts the residual fourfold
    /// an iteration, across steps too (modified Newton: fewer factorisations
    /// when the state changes slowly, more iterations when it does not).
    pub fn with_modified_newton(mut self) -> Self {
        self.modified_newton = true;
        self
    }

    /// Halves a full Newton step that raises the residual's square until it
    /// does not (down to SMALLEST_STEP_SHARE of it, then takes it). A node
    /// just off the stiff wall is linearised without it and sent deep into
    /// it, then thrown back out: without the backtracking, two tool joints
    /// of the example's tortuous zone traded contact at every iteration and
    /// no step of the settling beam converged. The transient full model
    /// does without (its rotating pipe's velocity-dependent friction raises
    /// the residual on the way to converging: backtracked, its benchmark
    /// ran 3× slower).
    pub fn with_backtracking(mut self) -> Self {
        self.backtracking = true;
        self
    }

    /// The state (offsets and slopes, their velocities and accelerations), to
    /// go back to with [`LateralStepper::restore`].
    pub fn state(&self) -> [Vec<f64>; 3] {
        [self.x.clone(), self.v.clone(), self.a.clone()]
    }

    /// Goes back to a saved state.
    pub fn restore(&mut self, state: [Vec<f64>; 3]) {
        [self.x, self.v, self.a] = state;
    }

    /// Kinetic energy, J.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.v.iter().zip(&self.mass).map(|(v, m)| m * v * v).sum::<f64>()
    }

    /// The wall's normal force on each node, N.
    pub fn wall_forces(&self, problem: &LateralProblem) -> Vec<f64> {
        problem.wall_pushes(&Wall { penalty: &self.penalty, width: &self.width }, &self.x)
    }

    /// Bending moment vector of every element (averaged along it) in the
    /// hole's frame, N·m.
    pub fn moments(&self, problem: &LateralProblem) -> Vec<[f64; 2]> {
        problem.element_moments(&self.x)
    }

    /// Velocities of the nodes' offsets in the hole's frame, m/s.
    pub fn velocities(&self) -> Vec<[f64; 2]> {
        self.v.chunks(DOF).map(|c| [c[0], c[2]]).collect()
    }

    /// Offsets of the nodes in the hole's frame, m.
    pub fn offsets(&self) -> Vec<[f64; 2]> {
        self.x.chunks(DOF).map(|c| [c[0], c[2]]).collect()
    }

    /// The solution at the present state under `problem` (static residual).
    pub fn solution(&self, problem: &LateralProblem, iterations: usize) -> LateralSolution {
        let (k, f) = problem.assemble();
        let sys = LateralSystem { k, f, penalty: self.penalty.clone(), width: self.width.clone(), tol: self.tol, x: self.x.clone() };
        let wall = Wall { penalty: &sys.penalty, width: &sys.width };
        let (r, _) = problem.residual(&sys.k, &sys.f, &wall, &sys.x, &problem.centred_ends());
        problem.finish(&sys, iterations, r.iter().fold(0.0f64, |m, v| m.max(v.abs())))
    }
}

impl LateralProblem {
    /// Releases the beam at rest from `start` (or the guess) with mass
    /// `mass_per_length` (kg/m, per element) and integrates until its
    /// kinetic energy is below the threshold. The damping is twice the
    /// first bending frequency of a REFERENCE_SPAN span of the median
    /// section (critical for it), the step a quarter of that frequency's
    /// period over 2π. The solution's residual is the static one at the end.
    pub fn settle(&self, start: Option<&[NodeState]>, mass_per_length: &[f64], options: &DynamicOptions) -> (LateralSolution, DynamicReport) {
        let omega = reference_frequency(self, mass_per_length);
        let damping = 2.0 * omega;
        let dt = 0.25 / omega;
        let mut stepper = LateralStepper::new(self, start, mass_per_length, damping, options.rho_infinity, &options.lateral).with_backtracking();
        let mut iterations = 0;
        let mut report = DynamicReport { steps: 0, time_step: dt, time: 0.0, kinetic_energy: f64::INFINITY, damping };
        while report.steps < options.max_steps {
            report.steps += 1;
            iterations += stepper.step(self, dt, &[]).iterations;
            report.time += dt;
            report.kinetic_energy = stepper.kinetic_energy();
            if report.kinetic_energy < options.kinetic_energy_threshold && report.steps > 1 {
                break;
            }
        }
        let mut solution = stepper.solution(self, iterations);
        solution.converged = report.kinetic_energy < options.kinetic_energy_threshold;
        (solution, report)
    }
}

/// The first bending frequency (rad/s) of a REFERENCE_SPAN span of the
/// problem's median section, pinned at both ends: (π/L)² √(EI/m).
pub fn reference_frequency(problem: &LateralProblem, mass_per_length: &[f64]) -> f64 {
    let mut ratios: Vec<f64> = problem.elements.iter().zip(mass_per_length).map(|(e, &m)| e.ei / m.max(f64::MIN_POSITIVE)).collect();
    ratios.sort_by(f64::total_cmp);
    (std::f64::consts::PI / REFERENCE_SPAN).powi(2) * ratios[ratios.len() / 2].sqrt()
}
