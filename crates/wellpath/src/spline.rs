//! A C² trajectory through the surveyed directions: the unit tangents of the
//! survey are interpolated by a cubic spline in MD (C² tangent) and the
//! position is its exact integral, so the curve is C³ and carries curvature,
//! torsion and dκ/ds. See `docs/spline.md` for the construction, its end
//! conditions and why positions are integrated rather than forced through the
//! minimum-curvature points.

use crate::error::SurveyError;
use crate::frame::Frame;
use crate::min_curve::MinCurve;
use crate::survey::Survey;
use crate::trajectory::{check_md, interval_index, Side, Trajectory, TrajectoryPoint};
use crate::vec3::{Position, Vec3};

/// Sub-steps per survey interval used to carry the rotation-minimising frame.
const FRAME_SUBSTEPS: usize = 8;

/// Everything the spline gives at one MD except the rotation-minimising
/// frame (see [`SplineTrajectory::rmf`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplineSample {
    /// Measured depth, m.
    pub md: f64,
    /// Position, m.
    pub position: Position,
    /// Unit tangent.
    pub tangent: Vec3,
    /// Curvature κ, 1/m.
    pub curvature: f64,
    /// Curvature vector κ n, 1/m.
    pub curvature_vector: Vec3,
    /// Torsion τ, 1/m (0 where κ vanishes).
    pub torsion: f64,
    /// Rate of change of curvature dκ/ds, 1/m².
    pub dkappa_ds: f64,
    /// Frenet normal and binormal where κ > 1e-9 1/m.
    pub frenet: Option<(Vec3, Vec3)>,
}

/// The spline trajectory.
#[derive(Debug, Clone)]
pub struct SplineTrajectory {
    mds: Vec<f64>,
    tangents: Vec<Vec3>,
    /// dT/ds at the stations (the spline's curvature vectors there), 1/m.
    slopes: Vec<Vec3>,
    positions: Vec<Vec3>,
    frames: Vec<Frame>,
}

/// Solves the tridiagonal system `sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = rhs[i]`.
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &mut [Vec3]) {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut b = diag[0];
    c[0] = sup[0] / b;
    rhs[0] = rhs[0] * (1.0 / b);
    for i in 1..n {
        b = diag[i] - sub[i] * c[i - 1];
        c[i] = sup[i] / b;
        rhs[i] = (rhs[i] - rhs[i - 1] * sub[i]) * (1.0 / b);
    }
    for i in (0..n - 1).rev() {
        rhs[i] = rhs[i] - rhs[i + 1] * c[i];
    }
}

/// Cubic Hermite data of the tangent on one interval, evaluated at `u`.
struct Local {
    a: Vec3,
    b: Vec3,
    c: Vec3,
    offset: Vec3,
}

impl SplineTrajectory {
    /// Builds the spline from a survey. End conditions: the tangent's slope at
    /// the first and last station equals the curvature vector of the adjacent
    /// minimum-curvature arc (clamped spline).
    pub fn new(survey: &Survey) -> Self {
        let mc = MinCurve::new(survey);
        let st = survey.stations();
        let n = st.len();
        let mds: Vec<f64> = st.iter().map(|s| s.md).collect();
        let tangents: Vec<Vec3> = st.iter().map(|s| Vec3::from_inc_azi(s.inc, s.azi)).collect();
        let (mut sub, mut diag, mut sup) = (vec![0.0; n], vec![1.0; n], vec![0.0; n]);
        let mut rhs = vec![Vec3::ZERO; n];
        let first = mc.point_at(mds[0], Side::Below).expect("first station is in range");
        let last = mc.point_at(mds[n - 1], Side::Above).expect("last station is in range");
        rhs[0] = first.curvature;
        rhs[n - 1] = last.curvature;
        for j in 1..n - 1 {
            let hl = mds[j] - mds[j - 1];
            let hr = mds[j + 1] - mds[j];
            sub[j] = 1.0 / hl;
            sup[j] = 1.0 / hr;
            diag[j] = 2.0 * (1.0 / hl + 1.0 / hr);
            rhs[j] = (tangents[j + 1] - tangents[j]) * (3.0 / (hr * hr)) + (tangents[j] - tangents[j - 1]) * (3.0 / (hl * hl));
        }
        solve_tridiagonal(&sub, &diag, &sup, &mut rhs);
        let slopes = rhs;
        let tie = survey.tie_on();
        let mut positions = Vec::with_capacity(n);
        positions.push(Vec3::new(tie.north, tie.east, tie.tvd));
        for j in 0..n - 1 {
            let h = mds[j + 1] - mds[j];
            let step = (tangents[j] + tangents[j + 1]) * (h / 2.0) + (slopes[j] - slopes[j + 1]) * (h * h / 12.0);
            positions.push(positions[j] + step);
        }
        let mut spline = SplineTrajectory { mds, tangents, slopes, positions, frames: Vec::with_capacity(n) };
        let mut frame = Frame::high_side(spline.tangents[0]);
        spline.frames.push(frame);
        for j in 0..n - 1 {
            frame = spline.transport(frame, j, spline.mds[j + 1]);
            spline.frames.push(frame);
        }
        spline
    }

    /// Tangent derivatives and position offset on interval `j` at MD `md`.
    fn local(&self, j: usize, md: f64) -> Local {
        let h = self.mds[j + 1] - self.mds[j];
        let u = (md - self.mds[j]) / h;
        let (t0, t1, a0, a1) = (self.tangents[j], self.tangents[j + 1], self.slopes[j] * h, self.slopes[j + 1] * h);
        let (u2, u3) = (u * u, u * u * u);
        let a = t0 * (2.0 * u3 - 3.0 * u2 + 1.0) + a0 * (u3 - 2.0 * u2 + u) + t1 * (-2.0 * u3 + 3.0 * u2) + a1 * (u3 - u2);
        let b = (t0 * (6.0 * u2 - 6.0 * u) + a0 * (3.0 * u2 - 4.0 * u + 1.0) + t1 * (-6.0 * u2 + 6.0 * u) + a1 * (3.0 * u2 - 2.0 * u)) * (1.0 / h);
        let c = (t0 * (12.0 * u - 6.0) + a0 * (6.0 * u - 4.0) + t1 * (-12.0 * u + 6.0) + a1 * (6.0 * u - 2.0)) * (1.0 / (h * h));
        let u4 = u2 * u2;
        let offset = (t0 * (u4 / 2.0 - u3 + u) + a0 * (u4 / 4.0 - 2.0 * u3 / 3.0 + u2 / 2.0) + t1 * (-u4 / 2.0 + u3) + a1 * (u4 / 4.0 - u3 / 3.0)) * h;
        Local { a, b, c, offset }
    }

    /// Carries `frame` from station `j` to `md` inside interval `j`.
    fn transport(&self, mut frame: Frame, j: usize, md: f64) -> Frame {
        let start = self.mds[j];
        let mut x0 = self.positions[j];
        for k in 1..=FRAME_SUBSTEPS {
            let m = start + (md - start) * k as f64 / FRAME_SUBSTEPS as f64;
            let l = self.local(j, m);
            let x1 = self.positions[j] + l.offset;
            frame = frame.transport(x0, x1, l.a.normalized());
            x0 = x1;
        }
        frame
    }

    /// Station MDs, m.
    pub fn mds(&self) -> &[f64] {
        &self.mds
    }

    /// Positions of the spline at the stations, m.
    pub fn station_positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Full geometry at `md`.
    pub fn sample(&self, md: f64) -> Result<SplineSample, SurveyError> {
        let (start, end) = (self.mds[0], self.mds[self.mds.len() - 1]);
        let md = check_md(md, start, end)?;
        let j = interval_index(&self.mds, md, Side::Below);
        let Local { a, b, c, offset } = self.local(j, md);
        let speed = a.norm();
        let t = a * (1.0 / speed);
        let axb = a.cross(b);
        let axb_norm = axb.norm();
        let v3 = speed * speed * speed;
        let curvature = axb_norm / v3;
        let curvature_vector = b.reject(t) * (1.0 / (speed * speed));
        let (torsion, dkappa_ds, frenet) = if curvature > 1e-9 {
            let tau = axb.dot(c) / (axb_norm * axb_norm);
            let dk = (axb.dot(a.cross(c)) / (axb_norm * v3) - 3.0 * axb_norm * a.dot(b) / (v3 * speed * speed)) / speed;
            let n = curvature_vector.normalized();
            (tau, dk, Some((n, t.cross(n))))
        } else {
            let dk = a.cross(c).norm() / (v3 * speed);
            (0.0, dk, None)
        };
        Ok(SplineSample { md, position: (self.positions[j] + offset).into(), tangent: t, curvature, curvature_vector, torsion, dkappa_ds, frenet })
    }

    /// The rotation-minimising frame at `md`, started on the high side at the
    /// top and carried by parallel transport (8 double reflections per
    /// survey interval).
    pub fn rmf(&self, md: f64) -> Result<Frame, SurveyError> {
        let (start, end) = (self.mds[0], self.mds[self.mds.len() - 1]);
        let md = check_md(md, start, end)?;
        let j = interval_index(&self.mds, md, Side::Below);
        Ok(self.transport(self.frames[j], j, md))
    }
}

impl Trajectory for SplineTrajectory {
    fn md_range(&self) -> (f64, f64) {
        (self.mds[0], self.mds[self.mds.len() - 1])
    }

    fn point_at(&self, md: f64, _side: Side) -> Result<TrajectoryPoint, SurveyError> {
        let (start, end) = self.md_range();
        let md = check_md(md, start, end)?;
        let j = interval_index(&self.mds, md, Side::Below);
        let l = self.local(j, md);
        let speed = l.a.norm();
        let t = l.a * (1.0 / speed);
        Ok(TrajectoryPoint { md, position: (self.positions[j] + l.offset).into(), tangent: t, curvature: l.b.reject(t) * (1.0 / (speed * speed)) })
    }

    fn breakpoints(&self) -> Vec<f64> {
        Vec::new()
    }
}
