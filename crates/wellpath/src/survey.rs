//! Survey stations and their validation.

use crate::error::SurveyError;
use crate::units::DEG;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// One survey station: measured depth (m), inclination and azimuth (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Station {
    /// Measured depth along the hole, m.
    pub md: f64,
    /// Inclination from vertical, rad, in [0, π].
    pub inc: f64,
    /// Azimuth clockwise from north, rad, normalised to [0, 2π) by [`Survey::new`].
    pub azi: f64,
}

impl Station {
    /// A station from MD in metres and angles in degrees.
    pub fn from_degrees(md_m: f64, inc_deg: f64, azi_deg: f64) -> Self {
        Station { md: md_m, inc: inc_deg * DEG, azi: azi_deg * DEG }
    }
}

/// The tie-on point: the position of the first station.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TieOn {
    /// MD of the tie-on, m (must equal the first station's MD when given).
    pub md: f64,
    /// TVD of the tie-on, m.
    pub tvd: f64,
    /// North offset, m.
    pub north: f64,
    /// East offset, m.
    pub east: f64,
}

/// A validated survey: at least two stations with finite values, strictly
/// increasing MD, inclination in [0, π] and azimuth in [0, 2π).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Survey {
    stations: Vec<Station>,
    tie_on: TieOn,
}

/// The signed azimuth change from `a0` to `a1` taken the short way round,
/// in (−π, π].
pub fn azimuth_change(a0: f64, a1: f64) -> f64 {
    let d = (a1 - a0).rem_euclid(TAU);
    if d > PI {
        d - TAU
    } else {
        d
    }
}

impl Survey {
    /// Validates stations. Without a tie-on the first station is placed on the
    /// wellhead's vertical: north = east = 0 and TVD = its MD.
    pub fn new(stations: Vec<Station>) -> Result<Self, SurveyError> {
        let first_md = stations.first().map(|s| s.md).unwrap_or(0.0);
        Self::with_tie_on(stations, TieOn { md: first_md, tvd: first_md, north: 0.0, east: 0.0 })
    }

    /// Validates stations with an explicit tie-on position for the first station.
    pub fn with_tie_on(mut stations: Vec<Station>, tie_on: TieOn) -> Result<Self, SurveyError> {
        if stations.len() < 2 {
            return Err(SurveyError::TooFewStations(stations.len()));
        }
        for (name, v) in [("tie-on MD", tie_on.md), ("tie-on TVD", tie_on.tvd), ("tie-on north", tie_on.north), ("tie-on east", tie_on.east)] {
            if !v.is_finite() {
                return Err(SurveyError::NotFinite { row: 0, field: name });
            }
        }
        let mut prev = f64::NEG_INFINITY;
        for (i, s) in stations.iter_mut().enumerate() {
            let row = i + 1;
            for (field, v) in [("measured depth", s.md), ("inclination", s.inc), ("azimuth", s.azi)] {
                if !v.is_finite() {
                    return Err(SurveyError::NotFinite { row, field });
                }
            }
            if s.md <= prev {
                return Err(SurveyError::NonIncreasingMd { row, md_m: s.md, prev_m: prev });
            }
            prev = s.md;
            if !(0.0..=PI + 1e-12).contains(&s.inc) {
                return Err(SurveyError::InclinationRange { row, inc_deg: s.inc / DEG });
            }
            s.inc = s.inc.min(PI);
            s.azi = s.azi.rem_euclid(TAU);
            if s.azi >= TAU {
                s.azi = 0.0;
            }
        }
        if (tie_on.md - stations[0].md).abs() > 1e-9 {
            return Err(SurveyError::InvalidParameter(format!("tie-on MD {} m differs from the first station's MD {} m", tie_on.md, stations[0].md)));
        }
        Ok(Survey { stations, tie_on })
    }

    /// The stations, in order of MD.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// The tie-on point.
    pub fn tie_on(&self) -> TieOn {
        self.tie_on
    }

    /// First and last MD, m.
    pub fn md_range(&self) -> (f64, f64) {
        (self.stations[0].md, self.stations[self.stations.len() - 1].md)
    }

    /// The same survey with every azimuth turned by `delta` radians (the
    /// tie-on's horizontal offset turned with it).
    pub fn rotated(&self, delta: f64) -> Survey {
        let (s, c) = delta.sin_cos();
        let t = self.tie_on;
        let stations = self.stations.iter().map(|st| Station { azi: (st.azi + delta).rem_euclid(TAU), ..*st }).collect();
        Survey { stations, tie_on: TieOn { north: t.north * c - t.east * s, east: t.north * s + t.east * c, ..t } }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn azimuth_wraps_short_way() {
        assert!((azimuth_change(358.0 * DEG, 2.0 * DEG) - 4.0 * DEG).abs() < 1e-12);
        assert!((azimuth_change(2.0 * DEG, 358.0 * DEG) + 4.0 * DEG).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_stations() {
        let ok = Station::from_degrees(0.0, 0.0, 0.0);
        let e = Survey::new(vec![ok, Station::from_degrees(0.0, 1.0, 0.0)]).unwrap_err();
        assert!(matches!(e, SurveyError::NonIncreasingMd { row: 2, .. }), "{e}");
        let e = Survey::new(vec![ok, Station::from_degrees(10.0, 181.0, 0.0)]).unwrap_err();
        assert!(matches!(e, SurveyError::InclinationRange { row: 2, .. }), "{e}");
        let e = Survey::new(vec![ok, Station::from_degrees(f64::NAN, 1.0, 0.0)]).unwrap_err();
        assert!(matches!(e, SurveyError::NotFinite { row: 2, .. }), "{e}");
        assert!(matches!(Survey::new(vec![ok]), Err(SurveyError::TooFewStations(1))));
    }

    #[test]
    fn normalises_azimuth() {
        let s = Survey::new(vec![Station::from_degrees(0.0, 0.0, -10.0), Station::from_degrees(1.0, 0.0, 370.0)]).unwrap();
        assert!((s.stations()[0].azi - 350.0 * DEG).abs() < 1e-12);
        assert!((s.stations()[1].azi - 10.0 * DEG).abs() < 1e-12);
    }
}
