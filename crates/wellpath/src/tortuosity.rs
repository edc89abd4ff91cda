//! Tortuosity injection: perturbs the inclination and azimuth of a smooth plan
//! over MD intervals, as planners do to make a plan realistic.

use crate::error::SurveyError;
use crate::survey::{Station, Survey};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The shape of the perturbation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TortuosityKind {
    /// δinc = A sin(2π (md − top)/P), δazi = A cos(2π (md − top)/P):
    /// a helical corkscrew of amplitude `amplitude` rad and period `period` m.
    Sinusoidal {
        /// Amplitude, rad.
        amplitude: f64,
        /// Period along MD, m.
        period: f64,
    },
    /// Independent uniform perturbations in [−A, A] of inclination and
    /// azimuth at every station, from a seeded generator (reproducible).
    Random {
        /// Amplitude, rad.
        amplitude: f64,
        /// Seed of the generator.
        seed: u64,
    },
}

/// Tortuosity applied between two MDs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tortuosity {
    /// Top of the interval, m.
    pub top: f64,
    /// Bottom of the interval, m.
    pub bottom: f64,
    /// The perturbation.
    pub kind: TortuosityKind,
}

/// Applies the tortuosity intervals to the survey's stations. Stations must be
/// dense enough to carry the perturbation (resample first: at most a quarter
/// of the sinusoid's period). The azimuth change is divided by sin(inc) (where
/// inc > 1°) so that the lateral dogleg has the same amplitude as the vertical.
pub fn apply(survey: &Survey, intervals: &[Tortuosity]) -> Result<Survey, SurveyError> {
    let mut stations: Vec<Station> = survey.stations().to_vec();
    for t in intervals {
        if !(t.top.is_finite() && t.bottom.is_finite() && t.bottom > t.top) {
            return Err(SurveyError::InvalidParameter(format!("tortuosity interval {}..{} m is empty or not finite", t.top, t.bottom)));
        }
        let mut rng = match t.kind {
            TortuosityKind::Random { seed, .. } => Some(ChaCha8Rng::seed_from_u64(seed)),
            TortuosityKind::Sinusoidal { .. } => None,
        };
        for s in stations.iter_mut().filter(|s| s.md >= t.top && s.md <= t.bottom) {
            let (d_inc, d_lat) = match t.kind {
                TortuosityKind::Sinusoidal { amplitude, period } => {
                    if !(period.is_finite() && period > 0.0 && amplitude.is_finite()) {
                        return Err(SurveyError::InvalidParameter("sinusoidal tortuosity needs a finite amplitude and a positive period".into()));
                    }
                    let phase = std::f64::consts::TAU * (s.md - t.top) / period;
                    (amplitude * phase.sin(), amplitude * phase.cos() - amplitude)
                }
                TortuosityKind::Random { amplitude, .. } => {
                    let r = rng.as_mut().expect("random kind has a generator");
                    (amplitude * r.gen_range(-1.0..=1.0), amplitude * r.gen_range(-1.0..=1.0))
                }
            };
            let sin_inc = s.inc.sin().max(1f64.to_radians().sin());
            s.inc = (s.inc + d_inc).clamp(0.0, std::f64::consts::PI);
            s.azi += d_lat / sin_inc;
        }
    }
    Survey::with_tie_on(stations, survey.tie_on())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builders::build_hold;
    use crate::units::DEG;
    use crate::MinCurve;

    #[test]
    fn sinusoidal_raises_dogleg_and_is_reproducible() {
        let plan = build_hold(300.0, 3.0 * DEG / 30.0, 60.0 * DEG, 0.0, 2000.0, 5.0).unwrap();
        let iv = [Tortuosity { top: 1000.0, bottom: 1500.0, kind: TortuosityKind::Sinusoidal { amplitude: 1.0 * DEG, period: 100.0 } }];
        let a = apply(&plan, &iv).unwrap();
        let max_dls = |s: &Survey| MinCurve::new(s).points().iter().filter(|p| p.md > 1000.0).map(|p| p.dls).fold(0.0, f64::max);
        // Corkscrew of amplitude A, period P: dogleg rate ≈ 2πA/P = 1.885°/30 m.
        let expect = std::f64::consts::TAU * 1.0 * DEG / 100.0;
        assert!((max_dls(&a) - expect).abs() < 0.05 * expect, "{} vs {}", max_dls(&a), expect);
        let r1 = apply(&plan, &[Tortuosity { top: 0.0, bottom: 2000.0, kind: TortuosityKind::Random { amplitude: 0.5 * DEG, seed: 7 } }]).unwrap();
        let r2 = apply(&plan, &[Tortuosity { top: 0.0, bottom: 2000.0, kind: TortuosityKind::Random { amplitude: 0.5 * DEG, seed: 7 } }]).unwrap();
        assert_eq!(r1, r2);
    }
}
