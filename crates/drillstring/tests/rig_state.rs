//! Rig state on a generated log with known states and noise.

use drillstring::interpret::rig_state::{classify, Channels, RigState, Thresholds};

/// A generated log (SI) and its true states.
#[derive(Default)]
struct Generated {
    time: Vec<f64>,
    bit: Vec<f64>,
    hole: Vec<f64>,
    hookload: Vec<f64>,
    rpm: Vec<f64>,
    flow: Vec<f64>,
    truth: Vec<RigState>,
}

/// A 1 Hz log through every state with its truth: 1 % hookload noise,
/// ±1 rpm, ±2 cm on depths, ±20 L/min on flow (seeded).
fn generated() -> Generated {
    use RigState::*;
    let plan: [(RigState, usize); 14] = [
        (InSlips, 60),
        (TrippingIn, 300),
        (InSlips, 60),
        (TrippingIn, 300),
        (Circulating, 120),
        (RotatingOffBottom, 120),
        (Reaming, 180),
        (RotaryDrilling, 600),
        (Sliding, 300),
        (BackReaming, 180),
        (Idle, 90),
        (TrippingOut, 300),
        (InSlips, 60),
        (TrippingOut, 300),
    ];
    let mut seed: u64 = 7;
    let mut noise = move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let (block, string) = (300e3, 900e3);
    let (mut t, mut bit, mut hole) = (0.0, 2000.0, 2600.0);
    let mut out = Generated::default();
    for (state, seconds) in plan {
        if matches!(state, Reaming) {
            // Ream down to bottom in this stand.
            bit = hole - 180.0 * 0.1 - 1.0;
        }
        for _ in 0..seconds {
            let (speed, rpm, flow, load) = match state {
                InSlips => (0.0, 0.0, 0.0, block),
                TrippingIn => (0.3, 0.0, 0.0, block + 0.85 * string),
                TrippingOut => (-0.3, 0.0, 0.0, block + 1.15 * string),
                Circulating => (0.0, 0.0, 2e-2, block + string),
                RotatingOffBottom => (0.0, 2.0, 2e-2, block + string),
                Reaming => (0.1, 1.5, 2e-2, block + 0.95 * string),
                RotaryDrilling => (0.01, 2.0, 2e-2, block + string - 100e3),
                Sliding => (0.005, 0.0, 2e-2, block + string - 60e3),
                BackReaming => (-0.1, 1.5, 2e-2, block + 1.05 * string),
                Idle | Unknown => (0.0, 0.0, 0.0, block + string),
            };
            bit += speed;
            if matches!(state, RotaryDrilling | Sliding) {
                hole = bit;
            }
            if matches!(state, BackReaming) && !out.time.is_empty() && hole - bit < 1.0 {
                // Pull off bottom first.
                bit = hole - 2.0;
            }
            out.time.push(t);
            out.bit.push(bit + 0.02 * noise());
            out.hole.push(hole);
            out.hookload.push(load * (1.0 + 0.01 * noise()));
            out.rpm.push((rpm + noise() / 60.0).max(0.0));
            out.flow.push((flow + 20.0 / 60_000.0 * noise()).max(0.0));
            out.truth.push(state);
            t += 1.0;
        }
    }
    out
}

#[test]
fn generated_log_states_are_right_on_95_percent() {
    // Thresholds for a 300 kN block (defaults); right on ≥ 95 % of samples
    // (what is lost: the 5 s each change waits before it is taken, and the
    // bit-speed window at the ends of movements); no state shorter than the
    // 5 s minimum, so the state changes as often as the truth does, or
    // nearly.
    let g = generated();
    let truth = &g.truth;
    let channels = Channels { time: &g.time, bit_depth: &g.bit, hole_depth: &g.hole, hookload: &g.hookload, rpm: &g.rpm, flow: &g.flow };
    let states = classify(&channels, &Thresholds::for_block_weight(300e3));
    let right = states.iter().zip(truth).filter(|(a, b)| a == b).count();
    let share = right as f64 / truth.len() as f64;
    assert!(share >= 0.95, "right on {:.1} % of samples", 100.0 * share);
    let changes = |s: &[RigState]| s.windows(2).filter(|w| w[0] != w[1]).count();
    let (got, want) = (changes(&states), changes(truth));
    assert!(got <= want + 3, "{got} state changes where the truth has {want}");
    // Every run lasts at least the minimum duration (except the first).
    let mut run = 0;
    for w in states.windows(2).skip(1) {
        run += 1;
        if w[0] != w[1] {
            assert!(run >= 5, "a run of {run} s of {:?}", w[0]);
            run = 0;
        }
    }
}
