//! The top drive as an actuator: a rotary inertia turned by a motor whose
//! torque a PI controller sets from the speed error, limited to the
//! motor's torque (`docs/dynamics.md`). With stiff gains it holds the set
//! speed (the prescribed-speed boundary); "soft torque" (Kyllingstad and
//! Halsey) sets the proportional gain to the string's torsional impedance
//! Z = ρ c J, so that a torsional wave arriving at the top is absorbed
//! instead of reflected, and keeps the integral gain low.

/// A PI speed controller with a torque limit and anti-windup.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TopDrive {
    /// Rotary inertia of the motor, gearbox and quill, kg·m².
    pub inertia: f64,
    /// Proportional gain, N·m·s/rad.
    pub kp: f64,
    /// Integral gain, N·m/rad.
    pub ki: f64,
    /// Largest motor torque, N·m.
    pub torque_limit: f64,
    /// The controller's integral of the speed error, rad.
    pub integral: f64,
}

impl TopDrive {
    /// A stiff controller: bandwidth `bandwidth` rad/s on the top drive's
    /// own inertia (kp = 2 ζ ω_b J, ki = ω_b² J with ζ = 1).
    pub fn stiff(inertia: f64, bandwidth: f64, torque_limit: f64) -> TopDrive {
        TopDrive { inertia, kp: 2.0 * bandwidth * inertia, ki: bandwidth * bandwidth * inertia, torque_limit, integral: 0.0 }
    }

    /// Soft torque: kp = the string's torsional impedance `impedance`
    /// (ρ c J, N·m·s), ki = kp × `integral_rate` (1/s, well below the
    /// string's first torsional frequency).
    pub fn soft_torque(inertia: f64, impedance: f64, integral_rate: f64, torque_limit: f64) -> TopDrive {
        TopDrive { inertia, kp: impedance, ki: impedance * integral_rate, torque_limit, integral: 0.0 }
    }

    /// Soft torque tuned to the frequency `frequency` (rad/s, the string's
    /// stick-slip mode): kp = `impedance` as in [`TopDrive::soft_torque`]
    /// and ki = J ω₀², so that the integral's stiffness cancels the top
    /// drive's inertia at ω₀ — the top's impedance k_p + i(ωJ − k_i/ω) is
    /// then the string's own, real Z, and a torsional wave at ω₀ arriving
    /// at the top is absorbed, not reflected (reflection coefficient
    /// (Z − Z_td)/(Z + Z_td) = 0; derivation in `docs/dynamics.md`).
    pub fn soft_torque_tuned(inertia: f64, impedance: f64, frequency: f64, torque_limit: f64) -> TopDrive {
        TopDrive { inertia, kp: impedance, ki: inertia * frequency * frequency, torque_limit, integral: 0.0 }
    }

    /// The reflection coefficient of a torsional wave of frequency `omega`
    /// (rad/s) arriving at this top drive along pipe of impedance
    /// `impedance` (N·m·s): |Z − Z_td| / |Z + Z_td| with Z_td = k_p +
    /// i(ωJ − k_i/ω) (the torque per unit speed the top drive opposes to a
    /// small harmonic motion about its set speed).
    pub fn reflection(&self, impedance: f64, omega: f64) -> f64 {
        let reactance = omega * self.inertia - self.ki / omega;
        ((impedance - self.kp).powi(2) + reactance * reactance).sqrt() / ((impedance + self.kp).powi(2) + reactance * reactance).sqrt()
    }

    /// The motor torque for set speed `set` and top-drive speed `speed`
    /// (rad/s) over a step of `dt` s; the integral is frozen while the
    /// torque is limited (anti-windup).
    pub fn torque(&mut self, set: f64, speed: f64, dt: f64) -> f64 {
        let error = set - speed;
        let trial = self.kp * error + self.ki * (self.integral + error * dt);
        if trial.abs() <= self.torque_limit {
            self.integral += error * dt;
            trial
        } else {
            trial.clamp(-self.torque_limit, self.torque_limit)
        }
    }
}
