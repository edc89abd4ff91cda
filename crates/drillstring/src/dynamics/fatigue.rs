//! Fatigue from a stress history (seed 004): rainflow counting (the
//! three-point rule of ASTM E1049-85, § 5.4.4), an S–N curve σ^m N = C on
//! the stress range, and Miner's rule for the damage.

/// One counted cycle: its stress range and mean (the history's unit) and
/// its count (1 for a full cycle, ½ for a half cycle left in the residue).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycle {
    /// Range (peak to valley).
    pub range: f64,
    /// Mean of the peak and the valley.
    pub mean: f64,
    /// 1 or ½.
    pub count: f64,
}

/// The turning points of `history` (NaNs skipped, plateaus merged).
fn turning_points(history: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for &x in history.iter().filter(|x| x.is_finite()) {
        match out.len() {
            0 => out.push(x),
            1 => {
                if x != out[0] {
                    out.push(x);
                }
            }
            _ => {
                let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
                if (b - a) * (x - b) > 0.0 {
                    // Still rising or falling: the last point is not a turn.
                    *out.last_mut().expect("two points") = x;
                } else if x != b {
                    out.push(x);
                }
            }
        }
    }
    out
}

/// Rainflow cycles of `history`: ASTM E1049-85's three-point rule on the
/// turning points (X the latest range, Y the one before; Y ≤ X counts Y —
/// as half a cycle when it holds the start, else a full one), the residue
/// counted as half cycles.
pub fn rainflow(history: &[f64]) -> Vec<Cycle> {
    let mut cycles = Vec::new();
    let mut stack: Vec<f64> = Vec::new();
    let cycle = |a: f64, b: f64, count: f64| Cycle { range: (a - b).abs(), mean: 0.5 * (a + b), count };
    for p in turning_points(history) {
        stack.push(p);
        while stack.len() >= 3 {
            let k = stack.len();
            let x = (stack[k - 1] - stack[k - 2]).abs();
            let y = (stack[k - 2] - stack[k - 3]).abs();
            if x < y {
                break;
            }
            if k == 3 {
                // Y holds the starting point (always the stack's first):
                // half a cycle; the start moves to Y's second point.
                cycles.push(cycle(stack[0], stack[1], 0.5));
                stack.remove(0);
            } else {
                cycles.push(cycle(stack[k - 3], stack[k - 2], 1.0));
                stack.drain(k - 3..k - 1);
            }
        }
    }
    cycles.extend(stack.windows(2).map(|w| cycle(w[0], w[1], 0.5)));
    cycles
}

/// An S–N curve σ^m N = C on the stress range σ (Pa): N cycles to failure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SnCurve {
    /// Exponent m.
    pub m: f64,
    /// Constant C, Pa^m.
    pub c: f64,
    /// Ranges below this do no damage (endurance limit, Pa; 0 for none).
    pub endurance: f64,
}

impl SnCurve {
    /// Cycles to failure at stress range `range` Pa (infinite below the endurance limit).
    pub fn cycles(&self, range: f64) -> f64 {
        if range <= self.endurance || range <= 0.0 {
            f64::INFINITY
        } else {
            self.c / range.powf(self.m)
        }
    }

    /// Miner's damage Σ nᵢ/Nᵢ of `cycles`.
    pub fn damage(&self, cycles: &[Cycle]) -> f64 {
        cycles.iter().map(|c| c.count / self.cycles(c.range)).sum()
    }
}
