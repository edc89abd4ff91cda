//! Rotation-minimising (parallel-transport) frames by the double-reflection
//! method of Wang, Jüttler, Zheng and Liu (2008).

use crate::vec3::Vec3;

/// An orthonormal frame carried along the curve: the tangent and two
/// normal vectors with `r1 × r2 = t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Unit tangent.
    pub t: Vec3,
    /// First normal.
    pub r1: Vec3,
    /// Second normal, `t × r1`.
    pub r2: Vec3,
}

impl Frame {
    /// The frame whose first normal points to the high side of the hole
    /// (opposite gravity, across the tangent); north for a vertical tangent.
    pub fn high_side(t: Vec3) -> Frame {
        let up = (-Vec3::DOWN).reject(t);
        let r1 = if up.norm() > 1e-9 { up.normalized() } else { Vec3::new(1.0, 0.0, 0.0).reject(t).normalized() };
        Frame { t, r1, r2: t.cross(r1) }
    }

    /// Transports the frame from point `x0` to point `x1` with tangent `t1`
    /// by two reflections (fourth-order accurate in the step).
    pub fn transport(&self, x0: Vec3, x1: Vec3, t1: Vec3) -> Frame {
        let v1 = x1 - x0;
        let c1 = v1.dot(v1);
        if c1 < 1e-30 {
            return Frame { t: t1, r1: self.r1.reject(t1).normalized(), r2: t1.cross(self.r1.reject(t1).normalized()) };
        }
        let r_l = self.r1 - v1 * (2.0 / c1 * v1.dot(self.r1));
        let t_l = self.t - v1 * (2.0 / c1 * v1.dot(self.t));
        let v2 = t1 - t_l;
        let c2 = v2.dot(v2);
        let r1 = if c2 < 1e-30 { r_l } else { r_l - v2 * (2.0 / c2 * v2.dot(r_l)) };
        let r1 = r1.reject(t1).normalized();
        Frame { t: t1, r1, r2: t1.cross(r1) }
    }
}
