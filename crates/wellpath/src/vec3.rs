//! A small 3-vector in the (north, east, down) frame.

use serde::{Deserialize, Serialize};
use std::ops::{Add, AddAssign, Mul, Neg, Sub};

/// A vector in the (north, east, down) frame; components in metres for
/// positions, dimensionless for directions.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vec3 {
    /// North component.
    pub n: f64,
    /// East component.
    pub e: f64,
    /// Down (true vertical depth) component.
    pub d: f64,
}

/// A position along the well: north, east and TVD (positive down), metres.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Position {
    /// North offset from the wellhead, m.
    pub north: f64,
    /// East offset from the wellhead, m.
    pub east: f64,
    /// True vertical depth below the reference, m.
    pub tvd: f64,
}

impl Position {
    /// The position as a vector.
    pub fn vec(self) -> Vec3 {
        Vec3::new(self.north, self.east, self.tvd)
    }
}

impl From<Vec3> for Position {
    fn from(v: Vec3) -> Self {
        Position { north: v.n, east: v.e, tvd: v.d }
    }
}

impl Vec3 {
    /// A vector from its components.
    pub const fn new(n: f64, e: f64, d: f64) -> Self {
        Vec3 { n, e, d }
    }
    /// The downward vertical unit vector.
    pub const DOWN: Vec3 = Vec3::new(0.0, 0.0, 1.0);
    /// The zero vector.
    pub const ZERO: Vec3 = Vec3::new(0.0, 0.0, 0.0);
    /// Unit tangent of inclination `inc` and azimuth `azi` (radians).
    pub fn from_inc_azi(inc: f64, azi: f64) -> Self {
        let (si, ci) = inc.sin_cos();
        let (sa, ca) = azi.sin_cos();
        Vec3::new(si * ca, si * sa, ci)
    }
    /// Inclination and azimuth (radians, azimuth in [0, 2π)) of a direction.
    /// The azimuth of a vertical direction is 0.
    pub fn inc_azi(self) -> (f64, f64) {
        let h = self.n.hypot(self.e);
        let inc = h.atan2(self.d);
        let azi = if h < 1e-15 { 0.0 } else { self.e.atan2(self.n).rem_euclid(std::f64::consts::TAU) };
        (inc, azi)
    }
    /// Dot product.
    pub fn dot(self, o: Vec3) -> f64 {
        self.n * o.n + self.e * o.e + self.d * o.d
    }
    /// Cross product.
    pub fn cross(self, o: Vec3) -> Vec3 {
        Vec3::new(self.e * o.d - self.d * o.e, self.d * o.n - self.n * o.d, self.n * o.e - self.e * o.n)
    }
    /// Euclidean norm.
    pub fn norm(self) -> f64 {
        self.dot(self).sqrt()
    }
    /// The vector scaled to unit length (the zero vector stays zero).
    pub fn normalized(self) -> Vec3 {
        let n = self.norm();
        if n > 0.0 {
            self * (1.0 / n)
        } else {
            self
        }
    }
    /// The part of `self` perpendicular to the unit vector `t`.
    pub fn reject(self, t: Vec3) -> Vec3 {
        self - t * self.dot(t)
    }
    /// True when every component is finite.
    pub fn is_finite(self) -> bool {
        self.n.is_finite() && self.e.is_finite() && self.d.is_finite()
    }
}

impl Add for Vec3 {
    type Output = Vec3;
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.n + o.n, self.e + o.e, self.d + o.d)
    }
}
impl AddAssign for Vec3 {
    fn add_assign(&mut self, o: Vec3) {
        *self = *self + o;
    }
}
impl Sub for Vec3 {
    type Output = Vec3;
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.n - o.n, self.e - o.e, self.d - o.d)
    }
}
impl Mul<f64> for Vec3 {
    type Output = Vec3;
    fn mul(self, k: f64) -> Vec3 {
        Vec3::new(self.n * k, self.e * k, self.d * k)
    }
}
impl Neg for Vec3 {
    type Output = Vec3;
    fn neg(self) -> Vec3 {
        Vec3::new(-self.n, -self.e, -self.d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn inc_azi_round_trip() {
        for &(i, a) in &[(0.3, 1.0), (1.2, 5.9), (2.9, 0.1)] {
            let (i2, a2) = Vec3::from_inc_azi(i, a).inc_azi();
            assert!((i - i2).abs() < 1e-14 && (a - a2).abs() < 1e-14, "{i} {a} -> {i2} {a2}");
        }
    }
}
