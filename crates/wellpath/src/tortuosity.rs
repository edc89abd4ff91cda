//! Tortuosity injection: perturbs the inclination and azimuth of a smooth plan
//! over MD intervals, as planners do to make a plan realistic.

use crate::error::SurveyError;
use crate::survey::{Station, Survey};
use crate::Vec3;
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

/// Steepest dogleg severity a tortuosity interval may imply, rad/m
/// (30°/30 m: beyond anything a drilled hole carries).
pub const MAX_TORTUOSITY_DLS: f64 = std::f64::consts::PI / 180.0;

/// Applies the tortuosity intervals to the survey's stations. Stations must be
/// dense enough to carry the perturbation: at least four per period of a
/// sinusoid. Each station's tangent is tilted by the perturbation's angles
/// towards the high side and to the right (so a vertical hole is perturbed
/// like any other, without clamping the inclination). Amplitudes must be
/// non-negative and imply at most [`MAX_TORTUOSITY_DLS`].
pub fn apply(survey: &Survey, intervals: &[Tortuosity]) -> Result<Survey, SurveyError> {
    let mut stations: Vec<Station> = survey.stations().to_vec();
    for t in intervals {
        if !(t.top.is_finite() && t.bottom.is_finite() && t.bottom > t.top) {
            return Err(SurveyError::InvalidParameter(format!("tortuosity interval {}..{} m is empty or not finite", t.top, t.bottom)));
        }
        let inside: Vec<usize> = (0..stations.len()).filter(|&i| stations[i].md >= t.top && stations[i].md <= t.bottom).collect();
        let spacing = inside.windows(2).map(|w| stations[w[1]].md - stations[w[0]].md).fold(0.0, f64::max);
        let dls_of = |rate: f64| format!("{:.1}°/30 m", rate.to_degrees() * 30.0);
        let (amplitude, implied_dls) = match t.kind {
            TortuosityKind::Sinusoidal { amplitude, period } => {
                if !(period.is_finite() && period > 0.0) {
                    return Err(SurveyError::InvalidParameter("sinusoidal tortuosity needs a positive period".into()));
                }
                if spacing > period / 4.0 {
                    return Err(SurveyError::InvalidParameter(format!(
                        "a tortuosity period of {period} m needs stations at most {:.2} m apart; they are {spacing:.2} m apart (lower the tortuosity step)",
                        period / 4.0
                    )));
                }
                // A corkscrew of amplitude A and period P turns at 2πA/P.
                (amplitude, std::f64::consts::TAU * amplitude / period)
            }
            // Neighbours differ by up to 2A in each of two directions.
            TortuosityKind::Random { amplitude, .. } => (amplitude, if spacing > 0.0 { 2.0 * std::f64::consts::SQRT_2 * amplitude / spacing } else { 0.0 }),
        };
        if !(amplitude.is_finite() && amplitude >= 0.0) {
            return Err(SurveyError::InvalidParameter(format!("tortuosity amplitude {amplitude} rad must be a non-negative angle")));
        }
        if implied_dls > MAX_TORTUOSITY_DLS {
            return Err(SurveyError::InvalidParameter(format!(
                "tortuosity of amplitude {:.2}° over {t_top}..{t_bottom} m implies a dogleg severity of {}, above the {} a hole can have",
                amplitude.to_degrees(),
                dls_of(implied_dls),
                dls_of(MAX_TORTUOSITY_DLS),
                t_top = t.top,
                t_bottom = t.bottom
            )));
        }
        let mut rng = match t.kind {
            TortuosityKind::Random { seed, .. } => Some(ChaCha8Rng::seed_from_u64(seed)),
            TortuosityKind::Sinusoidal { .. } => None,
        };
        for &i in &inside {
            let s = &mut stations[i];
            let (d_high, d_right) = match t.kind {
                TortuosityKind::Sinusoidal { amplitude, period } => {
                    let phase = std::f64::consts::TAU * (s.md - t.top) / period;
                    (amplitude * phase.sin(), amplitude * phase.cos() - amplitude)
                }
                TortuosityKind::Random { amplitude, .. } => {
                    let r = rng.as_mut().expect("random kind has a generator");
                    (amplitude * r.gen_range(-1.0..=1.0), amplitude * r.gen_range(-1.0..=1.0))
                }
            };
            // High-side and right-hand unit vectors of the tangent (defined by
            // the station's azimuth even where the hole is vertical).
            let (si, ci) = s.inc.sin_cos();
            let (sa, ca) = s.azi.sin_cos();
            let t0 = Vec3::new(si * ca, si * sa, ci);
            let high = Vec3::new(ci * ca, ci * sa, -si);
            let right = Vec3::new(-sa, ca, 0.0);
            let tilted = t0 * (d_high.cos() * d_right.cos()) + high * d_high.sin() + right * d_right.sin();
            let (inc, azi) = tilted.normalized().inc_azi();
            // A vertical result keeps the station's azimuth.
            (s.inc, s.azi) = (inc, if inc < 1e-12 { s.azi } else { azi });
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

    #[test]
    fn vertical_holes_are_perturbed_without_clamping() {
        // Random tortuosity on a vertical hole: tilting the tangent (rather
        // than adding to the inclination, clamped at 0) gives doglegs of the
        // amplitude's size in every direction.
        let plan = crate::builders::vertical(1000.0, 3.0).unwrap();
        let t = apply(&plan, &[Tortuosity { top: 0.0, bottom: 1000.0, kind: TortuosityKind::Random { amplitude: 0.2 * DEG, seed: 3 } }]).unwrap();
        let incs: Vec<f64> = t.stations().iter().map(|s| s.inc).collect();
        assert!(incs.iter().all(|&i| (0.0..=0.3 * DEG).contains(&i)), "inclinations within √2 A");
        let mean = incs.iter().sum::<f64>() / incs.len() as f64;
        assert!(mean > 0.05 * DEG, "mean inclination {} °: not clamped to the vertical", mean / DEG);
    }

    #[test]
    fn impossible_tortuosity_is_rejected() {
        let plan = build_hold(300.0, 3.0 * DEG / 30.0, 60.0 * DEG, 0.0, 2000.0, 5.0).unwrap();
        let sin = |amplitude: f64, period: f64| Tortuosity { top: 500.0, bottom: 1500.0, kind: TortuosityKind::Sinusoidal { amplitude, period } };
        // 2π · 10° / 30 m = 62.8°/30 m: steeper than any hole.
        let e = apply(&plan, &[sin(10.0 * DEG, 30.0)]).unwrap_err().to_string();
        assert!(e.contains("dogleg severity"), "{e}");
        // A period shorter than four stations aliases.
        assert!(apply(&plan, &[sin(0.1 * DEG, 12.0)]).unwrap_err().to_string().contains("stations at most"));
        assert!(apply(&plan, &[sin(-DEG, 100.0)]).is_err());
        let random = Tortuosity { top: 500.0, bottom: 1500.0, kind: TortuosityKind::Random { amplitude: 5.0 * DEG, seed: 1 } };
        assert!(apply(&plan, &[random]).unwrap_err().to_string().contains("dogleg severity"));
    }
}
