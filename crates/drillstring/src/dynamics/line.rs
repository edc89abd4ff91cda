//! A one-dimensional lumped chain along the string: the axial or the
//! torsional degree of freedom of each node (seed 003's spring–mass
//! string). Node 0 is the top, driven (a prescribed angle or position:
//! the top drive's or the block's); nodes 1..=n are free, each with its
//! lumped mass (or rotary inertia) and springs EA/L (or GJ/L) between
//! neighbours; the last node carries the BHA's lumped mass (or inertia).
//! Natural frequencies by Sturm-sequence bisection of the (tridiagonal)
//! eigenproblem; time integration explicit (semi-implicit Euler, which is
//! symplectic) or implicit (generalised-α on the tridiagonal system), with
//! Coulomb friction at nodes, static above kinetic, held by a stick rule.

use crate::error::ModelError;

/// One uniform section of the chain, top to bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineSection {
    /// Length, m.
    pub length: f64,
    /// Stiffness per unit strain: EA (N) axially, GJ (N·m²) in torsion.
    pub stiffness: f64,
    /// Inertia per length: ρA (kg/m) axially, ρJ (kg·m) in torsion.
    pub inertia: f64,
    /// Elements in it (at least 1).
    pub elements: usize,
}

/// Coulomb friction at a node: static and kinetic limits (N or N·m). At
/// speeds up to `threshold` the friction is "static": it holds the node up
/// to `static_limit` and slides it against that limit beyond; faster, the
/// kinetic force acts against the motion (Aarsnes and Shor's inclusion
/// with a velocity threshold; 0 gives Karnopp's stick at rest only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// The node (1..=n).
    pub node: usize,
    /// Largest force the friction holds at rest.
    pub static_limit: f64,
    /// Force against sliding.
    pub kinetic: f64,
    /// Speed (m/s or rad/s) up to which the static limit applies.
    pub threshold: f64,
    /// Decay speed v_s of a Stribeck law (0: none): sliding at speed v the
    /// friction is F_k + (F_s − F_k) e^(−v/v_s), falling from the static
    /// to the kinetic force as the node speeds up.
    pub decay: f64,
}

impl Friction {
    /// The limit of the friction force at speed `v`.
    pub fn limit(&self, v: f64) -> f64 {
        let v = v.abs();
        if v <= self.threshold {
            self.static_limit
        } else if self.decay > 0.0 {
            self.kinetic + (self.static_limit - self.kinetic) * (-v / self.decay).exp()
        } else {
            self.kinetic
        }
    }
}

/// The chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Lumped mass (or rotary inertia) of nodes 1..=n (index 0 is node 1).
    pub mass: Vec<f64>,
    /// Spring of element e between nodes e and e + 1 (element 0 ties the top to node 1).
    pub spring: Vec<f64>,
    /// Length of each element, m.
    pub length: Vec<f64>,
}

impl Line {
    /// A chain of `sections` (top to bottom) with `bottom_mass` added at the
    /// last node (the BHA's lumped mass or inertia; 0 for none).
    pub fn new(sections: &[LineSection], bottom_mass: f64) -> Result<Line, ModelError> {
        let bad = |m: String| Err(ModelError::Invalid { item: "dynamics chain".into(), message: m });
        if sections.is_empty() {
            return bad("needs at least one section".into());
        }
        let (mut spring, mut length) = (Vec::new(), Vec::new());
        for (k, s) in sections.iter().enumerate() {
            if !(s.length > 0.0
                && s.stiffness > 0.0
                && s.inertia >= 0.0
                && s.elements > 0
                && s.length.is_finite()
                && s.stiffness.is_finite()
                && s.inertia.is_finite())
            {
                return bad(format!("section {}: length, stiffness and elements must be positive, inertia non-negative", k + 1));
            }
            let h = s.length / s.elements as f64;
            spring.extend(std::iter::repeat_n(s.stiffness / h, s.elements));
            length.extend(std::iter::repeat_n(h, s.elements));
        }
        // Node i (below element i) has half of element i and half of element i + 1.
        let half = |e: usize| 0.5 * inertia_of(sections, e) * length[e];
        let mut mass: Vec<f64> = (0..length.len()).map(|e| half(e) + if e + 1 < length.len() { half(e + 1) } else { 0.0 }).collect();
        let last = mass.len() - 1;
        mass[last] += bottom_mass.max(0.0);
        if mass.iter().any(|&m| m <= 0.0) {
            return bad("every node needs a positive mass (give the pipe inertia or a bottom mass)".into());
        }
        Ok(Line { mass, spring, length })
    }

    /// The same chain with a free node on top of mass (or rotary inertia)
    /// `mass`, tied to the prescribed top by a spring `stiffness` (N/m or
    /// N·m/rad) and to the old node 1 by the first element: with stiffness
    /// 0 the top drive, driven by a torque instead of a prescribed angle;
    /// with the hook's suspension stiffness, the hook and top drive hanging
    /// from a block that moves as prescribed.
    pub fn with_top_node(mut self, mass: f64, stiffness: f64) -> Line {
        self.mass.insert(0, mass.max(f64::MIN_POSITIVE));
        self.spring.insert(0, stiffness.max(0.0));
        self.length.insert(0, 0.0);
        self
    }

    /// Number of free nodes.
    pub fn len(&self) -> usize {
        self.mass.len()
    }

    /// True without nodes (never, once built).
    pub fn is_empty(&self) -> bool {
        self.mass.is_empty()
    }

    /// The first `count` natural frequencies (Hz) with the top held: the
    /// eigenvalues of M^-½ K M^-½ (tridiagonal) by Sturm-sequence bisection
    /// to 10⁻¹² relative.
    pub fn natural_frequencies(&self, count: usize) -> Vec<f64> {
        let n = self.len();
        let k = &self.spring;
        let diag: Vec<f64> = (0..n).map(|i| (k[i] + if i + 1 < n { k[i + 1] } else { 0.0 }) / self.mass[i]).collect();
        let off: Vec<f64> = (0..n.saturating_sub(1)).map(|i| -k[i + 1] / (self.mass[i] * self.mass[i + 1]).sqrt()).collect();
        // Number of eigenvalues below x (Sturm count of the LDLᵀ pivots).
        let below = |x: f64| -> usize {
            let mut count = 0;
            let mut d = 1.0;
            for i in 0..n {
                let o2 = if i > 0 { off[i - 1] * off[i - 1] } else { 0.0 };
                d = diag[i] - x - if i > 0 { o2 / d } else { 0.0 };
                if d == 0.0 {
                    d = -1e-300;
                }
                if d < 0.0 {
                    count += 1;
                }
            }
            count
        };
        // Gershgorin: every eigenvalue below max(d_i + |e_{i−1}| + |e_i|).
        let upper = (0..n).map(|i| diag[i] + off.get(i).map_or(0.0, |o| o.abs()) + if i > 0 { off[i - 1].abs() } else { 0.0 }).fold(0.0, f64::max);
        (0..count.min(n))
            .map(|j| {
                let (mut lo, mut hi) = (0.0, upper);
                while hi - lo > 1e-12 * hi {
                    let mid = 0.5 * (lo + hi);
                    if below(mid) > j {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                (0.5 * (lo + hi)).sqrt() / std::f64::consts::TAU
            })
            .collect()
    }

    /// The largest stable step of the explicit integrator, s: 2/ω_max with
    /// ω_max bounded by Gershgorin (each node's springs over its mass),
    /// times 0.9.
    pub fn stable_step(&self) -> f64 {
        let n = self.len();
        let omega2 = (0..n).map(|i| 2.0 * (self.spring[i] + if i + 1 < n { self.spring[i + 1] } else { 0.0 }) / self.mass[i]).fold(0.0, f64::max);
        0.9 * 2.0 / omega2.sqrt()
    }

    /// Spring forces on every node for positions `u` with the top at `top`,
    /// into `f` (N or N·m).
    fn spring_forces(&self, u: &[f64], top: f64, f: &mut [f64]) {
        let n = self.len();
        // Element e's tension k_e (u_{e−1} − u_e) pulls node e−1 down and node e up.
        let mut above = top;
        for e in 0..n {
            let t = self.spring[e] * (above - u[e]);
            f[e] = t;
            if e > 0 {
                f[e - 1] -= t;
            }
            above = u[e];
        }
    }

    /// The elastic and kinetic energy (J) of state (u, v) with the top at `top`.
    pub fn energy(&self, u: &[f64], v: &[f64], top: f64) -> f64 {
        let n = self.len();
        let mut e = 0.0;
        for i in 0..n {
            let above = if i == 0 { top } else { u[i - 1] };
            e += 0.5 * self.spring[i] * (u[i] - above).powi(2) + 0.5 * self.mass[i] * v[i] * v[i];
        }
        e
    }

    /// The force (N or N·m) in element `e` (tension positive: the node below
    /// pulled towards the one above) for positions `u`, top at `top`.
    pub fn element_force(&self, u: &[f64], top: f64, e: usize) -> f64 {
        let above = if e == 0 { top } else { u[e - 1] };
        self.spring[e] * (above - u[e])
    }
}

fn inertia_of(sections: &[LineSection], element: usize) -> f64 {
    let mut k = element;
    for s in sections {
        if k < s.elements {
            return s.inertia;
        }
        k -= s.elements;
    }
    sections.last().map_or(0.0, |s| s.inertia)
}

/// What acts on the nodes besides the springs: extra forces (N or N·m),
/// linear viscous damping per node (N·s/m or N·m·s), Coulomb friction,
/// springs to fixed points. Empty slices for none.
#[derive(Debug, Clone, Copy, Default)]
pub struct NodeLoads<'a> {
    /// Extra force on each node.
    pub external: &'a [f64],
    /// Viscous damping coefficient of each node.
    pub damping: &'a [f64],
    /// Friction at nodes.
    pub friction: &'a [Friction],
    /// Springs from nodes to fixed points (the rock under the bit).
    pub springs: &'a [NodeSpring],
}

/// A spring from a node to a point moving at a steady rate: the force
/// −k (u − r(t)) on the node, r(t) = rest + rate (t − t_n) over a step
/// from t_n (in the implicit schemes' matrix, so a stiff one does not bound
/// their step; each scheme takes r at the time its equation holds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeSpring {
    /// The node (1..=n).
    pub node: usize,
    /// Stiffness k, N/m or N·m/rad.
    pub stiffness: f64,
    /// Where the spring is slack at the step's start, m or rad.
    pub rest: f64,
    /// How fast that point moves, m/s or rad/s (the bottom deepening).
    pub rate: f64,
}

/// Adds the springs' forces at positions `u`, `after` s into the step, to `f`.
fn add_spring_forces(springs: &[NodeSpring], u: &[f64], after: f64, f: &mut [f64]) {
    for s in springs {
        f[s.node - 1] -= s.stiffness * (u[s.node - 1] - s.rest - s.rate * after);
    }
}

/// Adds the friction of the implicit schemes, lagged — kinetic, against
/// the last velocity `v` of each node (none at rest) — to `f`.
fn add_lagged_friction(friction: &[Friction], v: &[f64], f: &mut [f64]) {
    for fr in friction {
        let i = fr.node - 1;
        if v[i] != 0.0 {
            f[i] -= fr.limit(v[i]) * v[i].signum();
        }
    }
}

/// Storage the implicit schemes reuse from step to step (no allocation in
/// the loop): predictors, forces, the tridiagonal system.
#[derive(Debug, Clone, Default)]
struct Scratch {
    /// Predicted positions ũ.
    ut: Vec<f64>,
    /// Predicted velocities ṽ.
    vt: Vec<f64>,
    /// Positions where the forces are taken.
    at: Vec<f64>,
    /// Forces, then the right-hand side and the solution.
    rhs: Vec<f64>,
    /// The system's diagonal.
    diag: Vec<f64>,
    /// Its off-diagonal.
    off: Vec<f64>,
    /// The factorised system's diagonal and off-diagonal (reused while the
    /// system is the same: a fixed step, damping and node springs).
    factored: (Vec<f64>, Vec<f64>),
    /// The elimination's multipliers c_i = e_i / p_i.
    factor: Vec<f64>,
    /// The reciprocal pivots 1 / p_i.
    inverse_pivot: Vec<f64>,
}

impl Scratch {
    fn sized(n: usize) -> Scratch {
        let v = vec![0.0; n];
        Scratch {
            ut: v.clone(),
            vt: v.clone(),
            at: v.clone(),
            rhs: v.clone(),
            diag: v.clone(),
            off: v.clone(),
            factored: (Vec::new(), Vec::new()),
            factor: v.clone(),
            inverse_pivot: v,
        }
    }
}

/// The state of a chain: positions and velocities of nodes 1..=n.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Time, s.
    pub time: f64,
    /// Top position (angle rad, or axial m; positive down-hole / clockwise).
    pub top: f64,
    /// Node positions.
    pub u: Vec<f64>,
    /// Node velocities.
    pub v: Vec<f64>,
    /// Nodes stuck by their friction.
    pub stuck: Vec<bool>,
}

impl State {
    /// At rest with every spring slack, at time 0.
    pub fn at_rest(line: &Line) -> State {
        let n = line.len();
        State { time: 0.0, top: 0.0, u: vec![0.0; n], v: vec![0.0; n], stuck: vec![false; n] }
    }

    /// At rest hanging from the top (at 0) under the node forces `gravity`
    /// (N, down-hole positive): each element stretched by the force of the
    /// nodes below it.
    pub fn hanging(line: &Line, gravity: &[f64]) -> State {
        let mut s = State::at_rest(line);
        let (mut below, mut u) = (gravity.iter().take(line.len()).sum::<f64>(), 0.0);
        for (i, g) in gravity.iter().enumerate().take(line.len()) {
            u += below / line.spring[i];
            s.u[i] = u;
            below -= g;
        }
        s
    }
}

/// Explicit step (semi-implicit Euler: velocities from the forces at the
/// old positions, then positions from the new velocities; symplectic, so
/// the energy of the undamped chain oscillates without drift) of `dt` s,
/// the top moving to `top_next`, under `loads`; `work` is scratch storage.
pub fn explicit_step(line: &Line, s: &mut State, dt: f64, top_next: f64, loads: &NodeLoads, work: &mut Vec<f64>) {
    let NodeLoads { external, damping, friction, springs } = *loads;
    let n = line.len();
    work.resize(n, 0.0);
    line.spring_forces(&s.u, s.top, work);
    add_spring_forces(springs, &s.u, 0.0, work);
    for (w, e) in work.iter_mut().zip(external) {
        *w += e;
    }
    for ((w, c), v) in work.iter_mut().zip(damping).zip(&s.v) {
        *w -= c * v;
    }
    // Coulomb friction: the force that would bring the node to rest in
    // this step, limited by the static limit (at or below the threshold
    // speed) or the kinetic force (above it); a node whose needed force is
    // within the limit stops, exactly, and stays stuck (Aarsnes and Shor's
    // eq. 22 in lumped form).
    let inverse_dt = 1.0 / dt;
    for f in friction {
        let i = f.node - 1;
        let momentum_rate = line.mass[i] * s.v[i] * inverse_dt;
        let needed = work[i] + momentum_rate;
        let limit = f.limit(s.v[i]);
        s.stuck[i] = needed.abs() <= limit;
        work[i] = if s.stuck[i] {
            // Exactly at rest after the update (v + dt·(others − needed)/m = 0).
            -momentum_rate
        } else {
            work[i] - needed.clamp(-limit, limit)
        };
    }
    for (((u, v), w), m) in s.u.iter_mut().zip(s.v.iter_mut()).zip(work.iter()).zip(&line.mass) {
        *v += dt * w / m;
        *u += dt * *v;
    }
    s.top = top_next;
    s.time += dt;
}

/// An implicit scheme stepping a chain (generalised-α, Wilson-θ).
pub trait ImplicitScheme {
    /// One step of `dt` s with the top moving to `top_next` under `loads`.
    fn step(&mut self, line: &Line, s: &mut State, dt: f64, top_next: f64, loads: &NodeLoads);

    /// Takes `a` as the state's accelerations (zero in a steady state),
    /// instead of those of the springs alone.
    fn start_from(&mut self, a: &[f64]);
}

/// Generalised-α (Chung–Hulbert) for the linear chain with spectral radius
/// `rho_inf` at infinite frequency (1: the trapezoidal rule, energy
/// conserving; below 1: high modes damped), its tridiagonal system solved
/// by the Thomas algorithm each step. Nodal forces (external, damping and
/// friction lagged from the last step's velocity, kinetic only) enter at
/// the α-point.
pub struct GeneralisedAlpha {
    alpha_m: f64,
    alpha_f: f64,
    beta: f64,
    gamma: f64,
    /// Accelerations of the last step.
    a: Vec<f64>,
    scratch: Scratch,
}

impl GeneralisedAlpha {
    /// The scheme for `rho_inf` in [0, 1], started from the state's
    /// equilibrium of forces (accelerations from the springs at rest).
    pub fn new(line: &Line, s: &State, rho_inf: f64) -> GeneralisedAlpha {
        let r = rho_inf.clamp(0.0, 1.0);
        let alpha_m = (2.0 * r - 1.0) / (r + 1.0);
        let alpha_f = r / (r + 1.0);
        let gamma = 0.5 - alpha_m + alpha_f;
        let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);
        let n = line.len();
        let mut f = vec![0.0; n];
        line.spring_forces(&s.u, s.top, &mut f);
        let a = (0..n).map(|i| f[i] / line.mass[i]).collect();
        GeneralisedAlpha { alpha_m, alpha_f, beta, gamma, a, scratch: Scratch::sized(n) }
    }
}

impl ImplicitScheme for GeneralisedAlpha {
    /// One step (friction kinetic, against the last velocity).
    fn step(&mut self, line: &Line, s: &mut State, dt: f64, top_next: f64, loads: &NodeLoads) {
        let NodeLoads { external, damping, friction, springs } = *loads;
        let n = line.len();
        let (am, af, b, g) = (self.alpha_m, self.alpha_f, self.beta, self.gamma);
        // Unknown a_{n+1}; u_{n+1} = ũ + β dt² a, v_{n+1} = ṽ + γ dt a.
        let Scratch { ut, vt, at: mixed, rhs, .. } = &mut self.scratch;
        for i in 0..n {
            ut[i] = s.u[i] + dt * s.v[i] + dt * dt * (0.5 - b) * self.a[i];
            vt[i] = s.v[i] + dt * (1.0 - g) * self.a[i];
            mixed[i] = (1.0 - af) * ut[i] + af * s.u[i];
        }
        let top_af = (1.0 - af) * top_next + af * s.top;
        // Residual at a = 0: M α_m a_n + C(...) + K((1−α_f) ũ + α_f u_n) − f = −rhs.
        line.spring_forces(mixed, top_af, rhs);
        add_spring_forces(springs, mixed, (1.0 - af) * dt, rhs);
        add_lagged_friction(friction, &s.v, rhs);
        for i in 0..n {
            let c = damping.get(i).copied().unwrap_or(0.0);
            rhs[i] += external.get(i).copied().unwrap_or(0.0) - am * line.mass[i] * self.a[i] - c * ((1.0 - af) * vt[i] + af * s.v[i]);
        }
        // Matrix: M(1−α_m) + C(1−α_f)γ dt + K(1−α_f)β dt².
        line.solve_shifted(1.0 - am, (1.0 - af) * g * dt, (1.0 - af) * b * dt * dt, damping, springs, &mut self.scratch);
        let Scratch { ut, vt, rhs, .. } = &self.scratch;
        for i in 0..n {
            let a = rhs[i];
            s.u[i] = ut[i] + b * dt * dt * a;
            s.v[i] = vt[i] + g * dt * a;
            self.a[i] = a;
        }
        s.top = top_next;
        s.time += dt;
    }

    fn start_from(&mut self, a: &[f64]) {
        self.a.copy_from_slice(a);
    }
}

impl Line {
    /// Solves (m_c M + c_c C + k_c K) x = b in place of the scratch's
    /// right-hand side, C the nodal viscous `damping` (diagonal), K the
    /// springs with the top held and the node `springs`: the tridiagonal
    /// system of the implicit schemes.
    fn solve_shifted(&self, m_c: f64, c_c: f64, k_c: f64, damping: &[f64], springs: &[NodeSpring], scratch: &mut Scratch) {
        let n = self.len();
        let Scratch { rhs, diag, off, factored, factor, inverse_pivot, .. } = scratch;
        for i in 0..n {
            diag[i] =
                m_c * self.mass[i] + c_c * damping.get(i).copied().unwrap_or(0.0) + k_c * (self.spring[i] + if i + 1 < n { self.spring[i + 1] } else { 0.0 });
            if i + 1 < n {
                off[i] = -k_c * self.spring[i + 1];
            }
        }
        for s in springs {
            diag[s.node - 1] += k_c * s.stiffness;
        }
        if factored.0 != *diag || factored.1 != *off {
            factor_tridiagonal(diag, off, factor, inverse_pivot);
            factored.0.clone_from(diag);
            factored.1.clone_from(off);
        }
        solve_tridiagonal(off, factor, inverse_pivot, rhs);
    }
}

/// Wilson-θ (seed 004): the accelerations vary linearly over an extended
/// step θΔt (θ = 1.4, unconditionally stable for θ ≥ 1.37, dissipating the
/// high modes); the equation of motion is met at t + θΔt with the top and
/// the loads extrapolated there, then the step is interpolated back to
/// t + Δt. Friction enters lagged (kinetic, against the last velocity).
pub struct WilsonTheta {
    theta: f64,
    a: Vec<f64>,
    scratch: Scratch,
}

impl WilsonTheta {
    /// The scheme with θ = `theta` (≥ 1.37 for unconditional stability),
    /// started from the state's spring forces.
    pub fn new(line: &Line, s: &State, theta: f64) -> WilsonTheta {
        let n = line.len();
        let mut f = vec![0.0; n];
        line.spring_forces(&s.u, s.top, &mut f);
        WilsonTheta { theta, a: (0..n).map(|i| f[i] / line.mass[i]).collect(), scratch: Scratch::sized(n) }
    }
}

impl ImplicitScheme for WilsonTheta {
    /// One step (friction kinetic, against the last velocity).
    fn step(&mut self, line: &Line, s: &mut State, dt: f64, top_next: f64, loads: &NodeLoads) {
        let NodeLoads { external, damping, friction, springs } = *loads;
        let tau = self.theta * dt;
        let (a0, a1) = (6.0 / (tau * tau), 3.0 / tau);
        // (K + a0 M + a1 C) Δu = R_θ − K u + M(6/τ v + 2a) + C(2v + τ/2 a)
        // for the increment Δu over τ (Bathe's form), the top extrapolated
        // to t + τ inside the spring forces.
        let top_theta = s.top + self.theta * (top_next - s.top);
        let rhs = &mut self.scratch.rhs;
        line.spring_forces(&s.u, top_theta, rhs);
        add_spring_forces(springs, &s.u, tau, rhs);
        add_lagged_friction(friction, &s.v, rhs);
        for (i, r) in rhs.iter_mut().enumerate() {
            let c = damping.get(i).copied().unwrap_or(0.0);
            *r += external.get(i).copied().unwrap_or(0.0) + line.mass[i] * (6.0 / tau * s.v[i] + 2.0 * self.a[i]) + c * (2.0 * s.v[i] + 0.5 * tau * self.a[i]);
        }
        line.solve_shifted(a0, a1, 1.0, damping, springs, &mut self.scratch);
        let rhs = &self.scratch.rhs;
        for (i, &du) in rhs.iter().enumerate() {
            let a_theta = a0 * du - 6.0 / tau * s.v[i] - 2.0 * self.a[i];
            let a_new = self.a[i] + (a_theta - self.a[i]) / self.theta;
            s.u[i] += dt * s.v[i] + dt * dt / 6.0 * (a_new + 2.0 * self.a[i]);
            s.v[i] += 0.5 * dt * (a_new + self.a[i]);
            self.a[i] = a_new;
        }
        s.top = top_next;
        s.time += dt;
    }

    fn start_from(&mut self, a: &[f64]) {
        self.a.copy_from_slice(a);
    }
}

/// Factorises the symmetric tridiagonal matrix (diagonal `d`,
/// off-diagonal `e`) by the Thomas algorithm: the multipliers c_i = e_i/p_i
/// and the reciprocal pivots 1/p_i.
fn factor_tridiagonal(d: &[f64], e: &[f64], c: &mut [f64], inverse_pivot: &mut [f64]) {
    let n = d.len();
    let mut previous = 0.0;
    for i in 0..n {
        let piv = d[i] - if i > 0 { e[i - 1] * previous } else { 0.0 };
        inverse_pivot[i] = 1.0 / piv;
        previous = if i + 1 < n { e[i] / piv } else { 0.0 };
        c[i] = previous;
    }
}

/// Solves the factorised tridiagonal system (off-diagonal `e`, from
/// [`factor_tridiagonal`]) in place of `b`.
fn solve_tridiagonal(e: &[f64], c: &[f64], inverse_pivot: &[f64], b: &mut [f64]) {
    let n = b.len();
    if n == 0 {
        return;
    }
    b[0] *= inverse_pivot[0];
    for i in 1..n {
        b[i] = (b[i] - e[i - 1] * b[i - 1]) * inverse_pivot[i];
    }
    for i in (0..n - 1).rev() {
        b[i] -= c[i] * b[i + 1];
    }
}
