//! The block's motion (the top of the axial chain): velocity profiles —
//! a ramp to a speed, or a stand pulled or run (accelerate, travel,
//! decelerate, stop) — and the hook's suspension, a spring of stiffness
//! k_h between the block and the string's top (the top node then free,
//! with the hook's and top drive's mass).

/// A block velocity profile (m/s, positive down-hole) against time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BlockProfile {
    /// From rest to `speed` over `ramp` s, then steady.
    Ramp {
        /// Final speed, m/s.
        speed: f64,
        /// Ramp time, s.
        ramp: f64,
    },
    /// A stand of `length` m at `speed` (its sign the direction) with
    /// constant acceleration and deceleration `accel` m/s², starting at
    /// `start` s, then at rest.
    Stand {
        /// Stand length, m.
        length: f64,
        /// Travel speed, m/s (negative pulls out).
        speed: f64,
        /// Acceleration and deceleration, m/s².
        accel: f64,
        /// Start time, s.
        start: f64,
    },
}

impl BlockProfile {
    /// The block held still.
    pub const STILL: BlockProfile = BlockProfile::Ramp { speed: 0.0, ramp: 0.0 };

    /// The block's speed at time `t` s.
    pub fn speed(&self, t: f64) -> f64 {
        match *self {
            BlockProfile::Ramp { speed, ramp } => {
                if ramp <= 0.0 {
                    speed
                } else {
                    speed * (t / ramp).clamp(0.0, 1.0)
                }
            }
            BlockProfile::Stand { length, speed, accel, start } => {
                let (v, a) = (speed.abs(), accel.abs().max(1e-9));
                // Accelerating for t_a = v/a covers v²/(2a); a short stand never reaches v.
                let top = v.min((a * length.abs()).sqrt());
                let ta = top / a;
                let cruise = ((length.abs() - top * ta) / top.max(1e-12)).max(0.0);
                let tt = t - start;
                let s = if tt <= 0.0 {
                    0.0
                } else if tt < ta {
                    a * tt
                } else if tt < ta + cruise {
                    top
                } else if tt < 2.0 * ta + cruise {
                    top - a * (tt - ta - cruise)
                } else {
                    0.0
                };
                s * speed.signum()
            }
        }
    }

    /// The block's position after a step of `dt` s from `position` at time
    /// `t` (Simpson's rule on the speed: exact within a step where the
    /// piecewise-linear speed has no corner).
    pub fn advance(&self, position: f64, t: f64, dt: f64) -> f64 {
        position + dt / 6.0 * (self.speed(t) + 4.0 * self.speed(t + 0.5 * dt) + self.speed(t + dt))
    }
}
