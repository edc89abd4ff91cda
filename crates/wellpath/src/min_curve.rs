//! Minimum-curvature trajectory: station positions, dogleg, exact
//! interpolation on the circular arcs and resampling.

use crate::error::SurveyError;
use crate::survey::{Station, Survey};
use crate::trajectory::{check_md, interval_index, Side, Trajectory, TrajectoryPoint};
use crate::vec3::{Position, Vec3};

/// A computed survey station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationPoint {
    /// Measured depth, m.
    pub md: f64,
    /// Inclination, rad.
    pub inc: f64,
    /// Azimuth, rad, in [0, 2π).
    pub azi: f64,
    /// Position, m.
    pub position: Position,
    /// Dogleg of the arc ending at this station, rad (0 at the first station).
    pub dogleg: f64,
    /// Dogleg severity of the arc ending here, rad/m (0 at the first station).
    pub dls: f64,
}

impl StationPoint {
    /// Vertical section along azimuth `azi` (rad), m.
    pub fn vertical_section(&self, azi: f64) -> f64 {
        self.position.north * azi.cos() + self.position.east * azi.sin()
    }
    /// Closure distance (m) and azimuth (rad, [0, 2π)).
    pub fn closure(&self) -> (f64, f64) {
        let d = self.position.north.hypot(self.position.east);
        let a = self.position.east.atan2(self.position.north).rem_euclid(std::f64::consts::TAU);
        (d, a)
    }
}

/// One circular arc between consecutive stations.
#[derive(Debug, Clone, Copy)]
struct Arc {
    t1: Vec3,
    /// Unit normal at the start of the arc (zero on a straight interval).
    u: Vec3,
    dogleg: f64,
    length: f64,
}

/// sin(x)/x, accurate near zero.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// The minimum-curvature ratio factor tan(β/2)/(β/2), accurate near zero.
pub fn ratio_factor(dogleg: f64) -> f64 {
    if dogleg.abs() < 1e-4 {
        let b2 = dogleg * dogleg;
        1.0 + b2 / 12.0 + b2 * b2 / 120.0
    } else {
        (dogleg / 2.0).tan() / (dogleg / 2.0)
    }
}

/// Dogleg angle between two unit tangents, rad; stable for small angles.
pub fn dogleg_between(t1: Vec3, t2: Vec3) -> f64 {
    2.0 * ((t2 - t1).norm() / 2.0).min(1.0).asin()
}

/// Curvature vectors (1/m) at the two ends of the circular arc of `length`
/// m that joins unit tangents `t1` and `t2`: magnitude dogleg / length,
/// directed towards the turn at each end (zero without a turn). What an
/// element whose ends are all that is kept of a trajectory (survey
/// stations between them dropped) carries as its curvature: the same
/// total turn.
pub fn arc_end_curvatures(t1: Vec3, t2: Vec3, length: f64) -> (Vec3, Vec3) {
    let dogleg = dogleg_between(t1, t2);
    if dogleg <= 1e-12 || length <= 0.0 {
        return (Vec3::ZERO, Vec3::ZERO);
    }
    let kappa = dogleg / length;
    let c = t1.dot(t2);
    ((t2 - t1 * c).normalized() * kappa, (t2 * c - t1).normalized() * kappa)
}

impl Arc {
    /// The arc and its ratio factor, from one `asin`: with h = |t₂ − t₁|/2,
    /// β = 2 asin h, cos β = 1 − 2h², tan(β/2) = h/√(1 − h²).
    fn new(t1: Vec3, t2: Vec3, length: f64) -> (Self, f64) {
        let h = ((t2 - t1).norm() / 2.0).min(1.0);
        let dogleg = 2.0 * h.asin();
        let rf = if dogleg < 1e-4 {
            ratio_factor(dogleg)
        } else if h >= 1.0 {
            f64::INFINITY
        } else {
            2.0 * h / ((1.0 - h * h).sqrt() * dogleg)
        };
        let u = if dogleg < 1e-14 {
            Vec3::ZERO
        } else {
            let v = t2 - t1 * (1.0 - 2.0 * h * h);
            if v.norm() > 1e-12 {
                v.normalized()
            } else {
                // A 180° reversal: any direction perpendicular to t1 is an arc.
                let trial = if t1.d.abs() < 0.9 { Vec3::DOWN } else { Vec3::new(1.0, 0.0, 0.0) };
                trial.reject(t1).normalized()
            }
        };
        (Arc { t1, u, dogleg, length }, rf)
    }

    /// Offset from the start, tangent and curvature vector at distance `l`.
    fn eval(&self, l: f64) -> (Vec3, Vec3, Vec3) {
        let kappa = self.dogleg / self.length;
        let phi = kappa * l;
        let (s, c) = phi.sin_cos();
        let half = phi / 2.0;
        let offset = (self.t1 * sinc(phi) + self.u * (half.sin() * sinc(half))) * l;
        let tangent = self.t1 * c + self.u * s;
        let curvature = (self.u * c - self.t1 * s) * kappa;
        (offset, tangent, curvature)
    }
}

/// A minimum-curvature trajectory built from a validated survey.
#[derive(Debug, Clone)]
pub struct MinCurve {
    points: Vec<StationPoint>,
    mds: Vec<f64>,
    arcs: Vec<Arc>,
}

impl MinCurve {
    /// Computes positions, doglegs and arcs of every station.
    pub fn new(survey: &Survey) -> Self {
        let st = survey.stations();
        let tie = survey.tie_on();
        let mut points = Vec::with_capacity(st.len());
        let mut arcs = Vec::with_capacity(st.len() - 1);
        let mut pos = Vec3::new(tie.north, tie.east, tie.tvd);
        let mut t_prev = Vec3::from_inc_azi(st[0].inc, st[0].azi);
        points.push(StationPoint { md: st[0].md, inc: st[0].inc, azi: st[0].azi, position: pos.into(), dogleg: 0.0, dls: 0.0 });
        for s in &st[1..] {
            let prev_md = points[points.len() - 1].md;
            let length = s.md - prev_md;
            let t = Vec3::from_inc_azi(s.inc, s.azi);
            let (arc, rf) = Arc::new(t_prev, t, length);
            // A 180° reversal has an infinite ratio factor: the arc's end instead.
            pos += if rf.is_finite() { (t_prev + t) * (0.5 * length * rf) } else { arc.eval(length).0 };
            points.push(StationPoint { md: s.md, inc: s.inc, azi: s.azi, position: pos.into(), dogleg: arc.dogleg, dls: arc.dogleg / length });
            arcs.push(arc);
            t_prev = t;
        }
        let mds = points.iter().map(|p| p.md).collect();
        MinCurve { points, mds, arcs }
    }

    /// The shallowest point of the path: (TVD, MD), m. Between stations an
    /// arc that turns from going up to going down peaks where its tangent is
    /// horizontal; that point counts too.
    pub fn shallowest(&self) -> (f64, f64) {
        let mut best = (f64::INFINITY, 0.0);
        for (k, p) in self.points.iter().enumerate() {
            if p.position.tvd < best.0 {
                best = (p.position.tvd, p.md);
            }
            let Some(arc) = self.arcs.get(k) else { continue };
            let t2 = arc.eval(arc.length).1;
            if arc.t1.d < 0.0 && t2.d > 0.0 {
                // t·e_v = t1.d cos φ + u.d sin φ vanishes at the peak.
                let phi = (-arc.t1.d).atan2(arc.u.d).clamp(0.0, arc.dogleg);
                let l = phi / arc.dogleg * arc.length;
                let tvd = p.position.tvd + arc.eval(l).0.d;
                if tvd < best.0 {
                    best = (tvd, p.md + l);
                }
            }
        }
        best
    }

    /// Checks that the path never rises above the surface (TVD < 0 beyond
    /// 1 mm): a survey that does has a wrong inclination or tie-on.
    pub fn check_below_surface(&self) -> Result<(), SurveyError> {
        let (tvd, md) = self.shallowest();
        if tvd < -1e-3 {
            return Err(SurveyError::InvalidParameter(format!(
                "the well rises above the surface: TVD {tvd:.2} m at MD {md:.2} m (check inclinations above 90° and the tie-on)"
            )));
        }
        Ok(())
    }

    /// The computed stations.
    pub fn points(&self) -> &[StationPoint] {
        &self.points
    }

    /// Inclination and azimuth (rad) at `md`, exact on the arc.
    pub fn station_at(&self, md: f64) -> Result<Station, SurveyError> {
        let p = self.point_at(md, Side::Below)?;
        let (inc, azi) = p.tangent.inc_azi();
        // Keep the azimuth of a vertical tangent continuous with the survey.
        let azi = if p.tangent.n.hypot(p.tangent.e) < 1e-12 {
            let i = interval_index(&self.mds, md, Side::Below);
            self.points[i].azi
        } else {
            azi
        };
        Ok(Station { md: p.md, inc, azi })
    }

    /// MDs every `step` m from the first station to the last, with the last
    /// station and every MD of `keep` inside the range included, sorted and
    /// de-duplicated (points closer than 1 mm merge into the kept one).
    pub fn resample_mds(&self, step: f64, keep: &[f64]) -> Result<Vec<f64>, SurveyError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(SurveyError::InvalidParameter(format!("resampling step must be a positive length, got {step} m")));
        }
        let (start, end) = self.md_range();
        let n = ((end - start) / step).floor();
        if n > crate::MAX_POINTS as f64 {
            return Err(SurveyError::InvalidParameter(format!(
                "resampling {:.0} m every {step} m gives more than {} stations",
                end - start,
                crate::MAX_POINTS
            )));
        }
        let n = n as usize;
        let mut mds: Vec<f64> = (0..=n).map(|k| start + k as f64 * step).collect();
        let mut kept: Vec<f64> = keep.iter().copied().filter(|m| m.is_finite() && *m >= start && *m <= end).collect();
        kept.push(end);
        kept.sort_by(f64::total_cmp);
        mds.retain(|m| kept.iter().all(|k| (m - k).abs() >= 1e-3));
        mds.extend(kept);
        mds.sort_by(f64::total_cmp);
        mds.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        Ok(mds)
    }

    /// A new survey sampled at `mds` (see [`MinCurve::resample_mds`]); its
    /// tie-on is this trajectory's position at the first MD.
    pub fn resample(&self, mds: &[f64]) -> Result<Survey, SurveyError> {
        let stations = mds.iter().map(|&m| self.station_at(m)).collect::<Result<Vec<_>, _>>()?;
        let first = self.point_at(stations.first().map(|s| s.md).unwrap_or(0.0), Side::Below)?;
        Survey::with_tie_on(stations, crate::survey::TieOn { md: first.md, tvd: first.position.tvd, north: first.position.north, east: first.position.east })
    }
}

impl Trajectory for MinCurve {
    fn md_range(&self) -> (f64, f64) {
        (self.mds[0], self.mds[self.mds.len() - 1])
    }

    fn point_at(&self, md: f64, side: Side) -> Result<TrajectoryPoint, SurveyError> {
        let (start, end) = self.md_range();
        let md = check_md(md, start, end)?;
        let i = interval_index(&self.mds, md, side);
        let arc = &self.arcs[i];
        let (offset, tangent, curvature) = arc.eval(md - self.mds[i]);
        let position = (self.points[i].position.vec() + offset).into();
        Ok(TrajectoryPoint { md, position, tangent, curvature })
    }

    fn breakpoints(&self) -> Vec<f64> {
        self.mds.clone()
    }
}
