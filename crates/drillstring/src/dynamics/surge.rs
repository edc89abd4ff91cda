//! Surge and swab (seed 002): the pressure gradient that drives the mud
//! displaced by pipe moving in a concentric annulus, Newtonian mud,
//! steady flow (`docs/dynamics.md`).
//!
//! Laminar: the exact Couette–Poiseuille solution of the annulus with the
//! inner wall moving, u(r) = −G r²/(4μ) + A ln r + B with u(r₁) = wall
//! speed, u(r₂) = 0, so the upward flow is Q = Q_w + G Q_p (both closed
//! form). Turbulent: Darcy–Weisbach with the Blasius factor on the
//! hydraulic diameter d₂ − d₁, the velocity the mean annular velocity plus
//! the pipe's speed times the laminar solution's clinging share (the
//! fraction of the wall speed the fluid is dragged with at no pressure
//! gradient). The larger gradient of the two regimes is taken above
//! Re = 2,100 on the hydraulic diameter.

/// A concentric annulus and its fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Annulus {
    /// Pipe OD, m.
    pub inner: f64,
    /// Hole or casing ID, m.
    pub outer: f64,
    /// Mud density, kg/m³.
    pub density: f64,
    /// Mud (Newtonian) viscosity, Pa·s.
    pub viscosity: f64,
}

/// Reynolds number above which the flow is taken as turbulent.
pub const TRANSITION_RE: f64 = 2100.0;

impl Annulus {
    fn radii(&self) -> (f64, f64) {
        (0.5 * self.inner, 0.5 * self.outer)
    }

    /// Flow area, m².
    pub fn area(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.outer * self.outer - self.inner * self.inner)
    }

    /// Upward flow (m³/s) per unit upward pressure gradient G = −dp/dz − ρg
    /// (Pa/m) with the pipe still: Lamb's annular Poiseuille flow,
    /// π/(8μ) [r₂⁴ − r₁⁴ − (r₂² − r₁²)² / ln(r₂/r₁)].
    pub fn poiseuille(&self) -> f64 {
        let (a, b) = self.radii();
        std::f64::consts::PI / (8.0 * self.viscosity) * (b.powi(4) - a.powi(4) - (b * b - a * a).powi(2) / (b / a).ln())
    }

    /// Upward flow (m³/s) dragged by the pipe moving upward at `wall` m/s
    /// with no pressure gradient (annular Couette flow, u = wall ·
    /// ln(r/r₂)/ln(r₁/r₂)): 2π wall [r₁²/2 − (r₂² − r₁²)/(4 ln(r₂/r₁))].
    pub fn couette(&self, wall: f64) -> f64 {
        let (a, b) = self.radii();
        std::f64::consts::TAU * wall * ((b * b - a * a) / (4.0 * (b / a).ln()) - 0.5 * a * a)
    }

    /// The laminar (exact) upward pressure gradient G (Pa/m, frictional
    /// part: add ρg for the static one) that carries upward flow `flow`
    /// m³/s with the pipe moving upward at `wall` m/s.
    pub fn laminar_gradient(&self, flow: f64, wall: f64) -> f64 {
        (flow - self.couette(wall)) / self.poiseuille()
    }

    /// Reynolds number of the flow on the hydraulic diameter (mean speed
    /// relative to the wall's drag, see [`Annulus::turbulent_gradient`]).
    pub fn reynolds(&self, flow: f64, wall: f64) -> f64 {
        self.density * self.effective_speed(flow, wall).abs() * (self.outer - self.inner) / self.viscosity
    }

    /// The share of the wall's speed the laminar profile carries at no
    /// pressure gradient: Q_w / (wall · area).
    pub fn clinging(&self) -> f64 {
        self.couette(1.0) / self.area()
    }

    fn effective_speed(&self, flow: f64, wall: f64) -> f64 {
        flow / self.area() - self.clinging() * wall
    }

    /// The turbulent upward gradient (Pa/m): Darcy–Weisbach, Blasius
    /// f = 0.316 Re^(−1/4), on the effective speed (mean minus the wall's
    /// dragged share), signed with it.
    pub fn turbulent_gradient(&self, flow: f64, wall: f64) -> f64 {
        let v = self.effective_speed(flow, wall);
        let re = self.reynolds(flow, wall);
        if re == 0.0 {
            return 0.0;
        }
        let f = 0.316 * re.powf(-0.25);
        f * self.density * v * v.abs() / (2.0 * (self.outer - self.inner))
    }

    /// The frictional upward gradient (Pa/m): laminar below Re 2,100,
    /// above it the larger in size of the laminar and turbulent ones.
    pub fn gradient(&self, flow: f64, wall: f64) -> f64 {
        let lam = self.laminar_gradient(flow, wall);
        if self.reynolds(flow, wall) < TRANSITION_RE {
            return lam;
        }
        let turb = self.turbulent_gradient(flow, wall);
        if turb.abs() > lam.abs() {
            turb
        } else {
            lam
        }
    }

    /// Surge (running in at `speed` m/s, positive) or swab (pulling out,
    /// negative) pressure change over `length` m of annulus, Pa: closed-end
    /// pipe, all the displaced mud (speed × π d₁²/4) flows up the annulus.
    pub fn closed_pipe_surge(&self, speed: f64, length: f64) -> f64 {
        let displaced = speed * std::f64::consts::FRAC_PI_4 * self.inner * self.inner;
        // The pipe moves down at `speed`: its upward speed is −speed.
        self.gradient(displaced, -speed) * length
    }
}
