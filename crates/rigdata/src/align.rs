//! Aligning two sources in time (seed 003): the shift of one log's clock
//! against another's that best lines up a channel they share, by the
//! normalised cross-correlation over a range of shifts.

/// `x` at time `t` by linear interpolation in the samples (`time`
/// increasing); NaN outside them or next to a missing value.
fn at(time: &[f64], x: &[f64], t: f64) -> f64 {
    let k = time.partition_point(|&s| s <= t);
    if k == 0 || k >= time.len() {
        return f64::NAN;
    }
    let (t0, t1) = (time[k - 1], time[k]);
    let s = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    x[k - 1] + s * (x[k] - x[k - 1])
}

/// The shift `s` (s) such that source B's channel at `t + s` best matches
/// source A's at `t` — subtract `s` from B's times to put them on A's clock —
/// searched over [−max_shift, max_shift] in steps of `step`, then on a grid
/// of step/50 about the best step. Both series are
/// sampled on A's times; a shift needs at least 10 overlapping samples.
/// Returns (shift s, correlation at it), or None without such a shift.
pub fn estimate_shift(time_a: &[f64], a: &[f64], time_b: &[f64], b: &[f64], max_shift: f64, step: f64) -> Option<(f64, f64)> {
    if !(step > 0.0 && max_shift >= 0.0) || time_a.len() != a.len() || time_b.len() != b.len() {
        return None;
    }
    let steps = (max_shift / step).floor() as i64;
    let correlation = |shift: f64| -> Option<f64> {
        let pairs: Vec<(f64, f64)> =
            time_a.iter().zip(a).map(|(&t, &va)| (va, at(time_b, b, t + shift))).filter(|(x, y)| x.is_finite() && y.is_finite()).collect();
        if pairs.len() < 10 {
            return None;
        }
        let n = pairs.len() as f64;
        let (ma, mb) = pairs.iter().fold((0.0, 0.0), |m, p| (m.0 + p.0 / n, m.1 + p.1 / n));
        let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
        for (x, y) in &pairs {
            sab += (x - ma) * (y - mb);
            saa += (x - ma).powi(2);
            sbb += (y - mb).powi(2);
        }
        (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
    };
    let scores: Vec<(i64, f64)> = (-steps..=steps).filter_map(|k| correlation(k as f64 * step).map(|c| (k, c))).collect();
    let &(best, _) = scores.iter().max_by(|x, y| x.1.total_cmp(&y.1))?;
    // Refine on a grid of step/50 over the best step's neighbourhood.
    let centre = best as f64 * step;
    let fine: Vec<(f64, f64)> = (-50..=50)
        .filter_map(|j| {
            let s = centre + j as f64 * step / 50.0;
            correlation(s).map(|c| (s, c))
        })
        .collect();
    let &(shift, top) = fine.iter().max_by(|x, y| x.1.total_cmp(&y.1))?;
    Some((shift, top))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_known_shift() {
        // A hookload-like signal at 1 Hz; B is A's signal 37.4 s late on its
        // clock, resampled every 0.7 s, with 1 % noise: the shift within
        // 0.2 s, and its sign puts B on A's clock.
        // Slips every 300 s for 60 s, the hookload falling and rising over
        // a few seconds (tanh ramps), on a slow wander.
        let signal = |t: f64| {
            let p = t.rem_euclid(300.0);
            1.0e6 + 2e5 * (t / 45.0).sin() + 1e5 * (t / 13.0).cos() - 1.5e5 * (((p - 5.0) / 2.0).tanh() - ((p - 65.0) / 2.0).tanh())
        };
        let time_a: Vec<f64> = (0..1800).map(f64::from).collect();
        let a: Vec<f64> = time_a.iter().map(|&t| signal(t)).collect();
        let mut seed = 3u64;
        let time_b: Vec<f64> = (0..2700).map(|k| k as f64 * 0.7).collect();
        let b: Vec<f64> = time_b
            .iter()
            .map(|&t| {
                seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
                let n = (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                signal(t - 37.4) * (1.0 + 0.01 * n)
            })
            .collect();
        let (shift, r) = estimate_shift(&time_a, &a, &time_b, &b, 120.0, 1.0).unwrap();
        assert!((shift - 37.4).abs() < 0.2, "shift {shift}");
        assert!(r > 0.9);
        assert!(estimate_shift(&time_a, &a, &time_b, &b, 120.0, 0.0).is_none());
    }
}
