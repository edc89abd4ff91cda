//! Synthetic well profiles built the way planners state them: holds, curves
//! at a dogleg severity to a target direction, and build-and-turn sections.
//!
//! Rates are rad/m, lengths m; convert field units with [`crate::units`].

use crate::error::SurveyError;
use crate::min_curve::dogleg_between;
use crate::survey::{Station, Survey};
use crate::vec3::Vec3;

/// Assembles a survey section by section, with a station every `step` m
/// and at every section end.
#[derive(Debug, Clone)]
pub struct ProfileBuilder {
    step: f64,
    stations: Vec<Station>,
}

fn positive(name: &str, v: f64) -> Result<f64, SurveyError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(SurveyError::InvalidParameter(format!("{name} must be a positive finite number, got {v}")))
    }
}

impl ProfileBuilder {
    /// Starts vertical at MD 0 with stations every `step` m.
    pub fn new(step: f64) -> Result<Self, SurveyError> {
        Ok(ProfileBuilder { step: positive("station step", step)?, stations: vec![Station { md: 0.0, inc: 0.0, azi: 0.0 }] })
    }

    /// Starts at MD 0 in direction (`inc`, `azi`) rad with stations every `step` m.
    pub fn starting(step: f64, inc: f64, azi: f64) -> Result<Self, SurveyError> {
        let mut b = Self::new(step)?;
        b.stations[0] = Station { md: 0.0, inc, azi };
        Ok(b)
    }

    fn last(&self) -> Station {
        self.stations[self.stations.len() - 1]
    }

    /// Sub-divides a section of `length` m, calling `at(l)` for the
    /// direction `l` m into it.
    fn section(&mut self, length: f64, at: impl Fn(f64) -> (f64, f64)) -> Result<(), SurveyError> {
        let start = self.last().md;
        let n = (length / self.step - 1e-9).ceil().max(1.0);
        if n + self.stations.len() as f64 > crate::MAX_POINTS as f64 {
            return Err(SurveyError::InvalidParameter(format!("a {length} m section every {} m exceeds {} stations", self.step, crate::MAX_POINTS)));
        }
        let n = n as usize;
        for k in 1..=n {
            let l = (k as f64 * self.step).min(length);
            let (inc, azi) = at(l);
            self.stations.push(Station { md: start + l, inc, azi });
        }
        Ok(())
    }

    /// Holds the current direction for `length` m.
    pub fn hold(mut self, length: f64) -> Result<Self, SurveyError> {
        let last = self.last();
        self.section(positive("hold length", length)?, |_| (last.inc, last.azi))?;
        Ok(self)
    }

    /// Holds until MD `md` m (no-op if already there; an MD above the
    /// current end is an error, a profile never goes back up in MD).
    pub fn hold_to(self, md: f64) -> Result<Self, SurveyError> {
        let l = md - self.last().md;
        if !l.is_finite() || l < -1e-9 {
            return Err(SurveyError::InvalidParameter(format!("hold to MD {md} m is above the end of the profile so far ({} m)", self.last().md)));
        }
        if l > 1e-9 {
            self.hold(l)
        } else {
            Ok(self)
        }
    }

    /// Curves on a circular arc at dogleg severity `dls` (rad/m) to
    /// inclination `inc` and azimuth `azi` (rad).
    pub fn curve_to(mut self, inc: f64, azi: f64, dls: f64) -> Result<Self, SurveyError> {
        let dls = positive("dogleg severity", dls)?;
        let last = self.last();
        let t0 = Vec3::from_inc_azi(last.inc, last.azi);
        let t1 = Vec3::from_inc_azi(inc, azi);
        let beta = dogleg_between(t0, t1);
        if beta < 1e-12 {
            return Ok(self);
        }
        let u = (t1 - t0 * beta.cos()).normalized();
        let length = beta / dls;
        self.section(length, |l| {
            let phi = l * dls;
            let (i, a) = (t0 * phi.cos() + u * phi.sin()).inc_azi();
            if (phi - beta).abs() < 1e-12 {
                (inc, azi)
            } else if i < 1e-12 {
                (i, last.azi)
            } else {
                (i, a)
            }
        })?;
        Ok(self)
    }

    /// Changes inclination at `build` and azimuth at `turn` (rad/m, signed)
    /// linearly with MD over `length` m.
    pub fn build_turn(mut self, length: f64, build: f64, turn: f64) -> Result<Self, SurveyError> {
        let last = self.last();
        if !(build.is_finite() && turn.is_finite()) {
            return Err(SurveyError::InvalidParameter("build and turn rates must be finite".into()));
        }
        let end_inc = last.inc + build * length;
        if !(0.0..=std::f64::consts::PI).contains(&end_inc) {
            return Err(SurveyError::InvalidParameter(format!("build section ends at inclination {:.2}°, outside 0..=180°", end_inc.to_degrees())));
        }
        self.section(positive("build length", length)?, |l| (last.inc + build * l, last.azi + turn * l))?;
        Ok(self)
    }

    /// The survey built so far.
    pub fn build(self) -> Result<Survey, SurveyError> {
        Survey::new(self.stations)
    }
}

/// A vertical well to `td` m.
pub fn vertical(td: f64, step: f64) -> Result<Survey, SurveyError> {
    ProfileBuilder::new(step)?.hold(td)?.build()
}

/// Vertical to `kop`, build at `dls` to `inc` along `azi`, hold to `td`.
pub fn build_hold(kop: f64, dls: f64, inc: f64, azi: f64, td: f64, step: f64) -> Result<Survey, SurveyError> {
    ProfileBuilder::new(step)?.hold(kop)?.curve_to(inc, azi, dls)?.hold_to(td)?.build()
}

/// Parameters of an S-shaped (build, hold, drop) well; lengths m, rates rad/m,
/// angles rad.
#[derive(Debug, Clone, Copy)]
pub struct SShape {
    /// Kick-off point MD.
    pub kop: f64,
    /// Build dogleg severity.
    pub build_dls: f64,
    /// Tangent inclination.
    pub hold_inc: f64,
    /// Tangent length.
    pub hold_length: f64,
    /// Drop dogleg severity.
    pub drop_dls: f64,
    /// Final inclination after the drop.
    pub final_inc: f64,
    /// Azimuth of the well plane.
    pub azi: f64,
    /// Total depth (MD).
    pub td: f64,
}

/// An S-shaped well.
pub fn s_shape(p: &SShape, step: f64) -> Result<Survey, SurveyError> {
    ProfileBuilder::new(step)?
        .hold(p.kop)?
        .curve_to(p.hold_inc, p.azi, p.build_dls)?
        .hold(p.hold_length)?
        .curve_to(p.final_inc, p.azi, p.drop_dls)?
        .hold_to(p.td)?
        .build()
}

/// A horizontal well: vertical to `kop`, then inclination built at `build`
/// and azimuth turned at `turn` (rad/m) from `azi` until 90°, then held to `td`.
pub fn horizontal(kop: f64, build: f64, turn: f64, azi: f64, td: f64, step: f64) -> Result<Survey, SurveyError> {
    let build = positive("build rate", build)?;
    let length = std::f64::consts::FRAC_PI_2 / build;
    let mut b = ProfileBuilder::new(step)?.hold(kop)?;
    b.stations.last_mut().expect("builder holds a station").azi = azi;
    b.build_turn(length, build, turn)?.hold_to(td)?.build()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{rad_per_m_from_deg_per_30m, DEG};
    use crate::MinCurve;

    #[test]
    fn build_hold_reaches_target() {
        let s = build_hold(500.0, rad_per_m_from_deg_per_30m(3.0), 45.0 * DEG, 30.0 * DEG, 2000.0, 30.0).unwrap();
        let mc = MinCurve::new(&s);
        let last = mc.points().last().unwrap();
        assert!((last.md - 2000.0).abs() < 1e-9);
        assert!((last.inc - 45.0 * DEG).abs() < 1e-12);
        // The build is 450 m long at 3°/30 m: DLS of every arc in it equals 3°/30 m.
        let dls_max = mc.points().iter().map(|p| p.dls).fold(0.0, f64::max);
        assert!((dls_max - rad_per_m_from_deg_per_30m(3.0)).abs() < 1e-9);
    }

    #[test]
    fn horizontal_lands_at_90() {
        let s = horizontal(1000.0, rad_per_m_from_deg_per_30m(3.0), rad_per_m_from_deg_per_30m(1.0), 0.0, 3000.0, 10.0).unwrap();
        let last = s.stations().last().unwrap();
        assert!((last.inc - 90.0 * DEG).abs() < 1e-9);
        assert!((last.azi - 30.0 * DEG).abs() < 1e-9, "turn of 1°/30 m over 900 m = 30°");
    }
}
