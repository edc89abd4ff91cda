//! The time-integration route to the lateral steady state (seed 000's):
//! the beam given mass and damping, released from the starting guess at
//! rest and integrated in time until its kinetic energy falls below a
//! threshold. Implicit generalised-α (Chung & Hulbert 1993) with the
//! high-frequency dissipation ρ∞, Newton's method on the banded system
//! within each step, mass-proportional damping. The reference the direct
//! Newton route is checked against (`docs/stiff-string.md`).

use super::lateral::{LateralOptions, LateralProblem, LateralSolution, Wall, DOF};

/// Settings of the time integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicOptions {
    /// The wall and the residual tolerance of the steps' Newton solves
    /// (relative to the largest nodal load).
    pub lateral: LateralOptions,
    /// Kinetic energy below which the beam is at rest, J (default 10⁻⁴ J;
    /// seed 000's 0.01 J stops a rotating string's climb up the wall early).
    pub kinetic_energy_threshold: f64,
    /// Spectral radius at infinite frequency of generalised-α (0 to 1; 0.5
    /// damps the wall's contact chatter within a few steps, keeps the
    /// span modes).
    pub rho_infinity: f64,
    /// Steps allowed.
    pub max_steps: usize,
}

impl Default for DynamicOptions {
    fn default() -> Self {
        DynamicOptions {
            lateral: LateralOptions { tolerance: 1e-7, ..LateralOptions::default() },
            kinetic_energy_threshold: 1e-4,
            rho_infinity: 0.5,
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

/// Newton iterations allowed within a step.
const STEP_ITERATIONS: usize = 30;

impl LateralProblem {
    /// Releases the beam at rest from `start` (or the guess) with mass
    /// `mass_per_length` (kg/m, per element) and integrates until its
    /// kinetic energy is below the threshold. The damping is twice the
    /// first bending frequency of a REFERENCE_SPAN span of the median
    /// section (critical for it), the step a quarter of that frequency's
    /// period over 2π. The solution's residual is the static one at the end.
    pub fn settle(&self, start: Option<&[[f64; 2]]>, mass_per_length: &[f64], options: &DynamicOptions) -> (LateralSolution, DynamicReport) {
        let nodes = self.nodes();
        let n = nodes * DOF;
        let mut sys = self.prepare(start, &options.lateral);
        let held = self.centred_ends();
        // Lumped mass: half of each element's mass on its nodes, and a
        // rotary inertia m h³/24 on the slopes.
        let mut mass = vec![0.0; n];
        for (e_idx, (e, &m)) in self.elements.iter().zip(mass_per_length).enumerate() {
            for node in [e_idx, e_idx + 1] {
                for plane in 0..2 {
                    mass[node * DOF + 2 * plane] += 0.5 * m * e.length;
                    mass[node * DOF + 2 * plane + 1] += m * e.length.powi(3) / 24.0;
                }
            }
        }
        let mut ratios: Vec<f64> = self.elements.iter().zip(mass_per_length).map(|(e, &m)| e.ei / m.max(f64::MIN_POSITIVE)).collect();
        ratios.sort_by(f64::total_cmp);
        let omega = (std::f64::consts::PI / REFERENCE_SPAN).powi(2) * ratios[ratios.len() / 2].sqrt();
        let damping = 2.0 * omega;
        let dt = 0.25 / omega;
        // Generalised-α parameters from ρ∞.
        let rho = options.rho_infinity.clamp(0.0, 1.0);
        let (am, af) = ((2.0 * rho - 1.0) / (rho + 1.0), rho / (rho + 1.0));
        let gamma = 0.5 - am + af;
        let beta = 0.25 * (1.0 - am + af).powi(2);
        let wall = Wall { penalty: &sys.penalty, width: &sys.width };
        let norm_inf = |r: &[f64]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut x = sys.x.clone();
        let mut v = vec![0.0; n];
        // Consistent start: M a = r at rest.
        let (r0, _) = self.residual(&sys.k, &sys.f, &wall, &x, &held);
        let mut a: Vec<f64> = r0.iter().zip(&mass).map(|(r, m)| if *m > 0.0 { r / m } else { 0.0 }).collect();
        let mut iterations = 0;
        let mut report = DynamicReport { steps: 0, time_step: dt, time: 0.0, kinetic_energy: f64::INFINITY, damping };
        while report.steps < options.max_steps {
            report.steps += 1;
            let mut x1 = x.clone();
            let (mut a1, mut v1) = (a.clone(), v.clone());
            for _ in 0..STEP_ITERATIONS {
                for d in 0..n {
                    a1[d] = (x1[d] - x[d] - dt * v[d]) / (beta * dt * dt) - (0.5 / beta - 1.0) * a[d];
                    v1[d] = v[d] + dt * ((1.0 - gamma) * a[d] + gamma * a1[d]);
                }
                let xm: Vec<f64> = x1.iter().zip(&x).map(|(p, q)| (1.0 - af) * p + af * q).collect();
                let (mut r, _) = self.residual(&sys.k, &sys.f, &wall, &xm, &held);
                for d in 0..n {
                    let am_d = (1.0 - am) * a1[d] + am * a[d];
                    let vm_d = (1.0 - af) * v1[d] + af * v[d];
                    r[d] -= mass[d] * (am_d + damping * vm_d);
                }
                for &d in &held {
                    r[d] = 0.0;
                }
                if norm_inf(&r) <= sys.tol {
                    break;
                }
                iterations += 1;
                let mut jac = sys.k.clone();
                self.add_wall_tangent(&wall, &xm, &mut jac);
                jac.scale(1.0 - af);
                let inertia = (1.0 - am) / (beta * dt * dt) + damping * (1.0 - af) * gamma / (beta * dt);
                for (d, m) in mass.iter().enumerate() {
                    jac.add(d, d, m * inertia);
                }
                for &d in &held {
                    let diagonal = jac.get(d, d).abs().max(1.0);
                    jac.fix(d, diagonal);
                }
                let Some(lu) = jac.factor() else { break };
                lu.solve(&mut r);
                for (p, dx) in x1.iter_mut().zip(&r) {
                    *p += dx;
                }
            }
            for d in 0..n {
                a1[d] = (x1[d] - x[d] - dt * v[d]) / (beta * dt * dt) - (0.5 / beta - 1.0) * a[d];
                v1[d] = v[d] + dt * ((1.0 - gamma) * a[d] + gamma * a1[d]);
            }
            (x, v, a) = (x1, v1, a1);
            report.time += dt;
            report.kinetic_energy = 0.5 * v.iter().zip(&mass).map(|(v, m)| m * v * v).sum::<f64>();
            if report.kinetic_energy < options.kinetic_energy_threshold && report.steps > 1 {
                break;
            }
        }
        sys.x = x;
        let (r, _) = self.residual(&sys.k, &sys.f, &wall, &sys.x, &held);
        let mut solution = self.finish(&sys, iterations, norm_inf(&r));
        solution.converged = report.kinetic_energy < options.kinetic_energy_threshold;
        (solution, report)
    }
}
