//! Where a stiff-string solution is buckled by its own shape, not by a
//! criterion: compressed pipe on the wall whose direction round the hole
//! swings about the side the lateral load presses it to (sinusoidal) or
//! winds round the hole (helical), judged over one pitch of the sinusoid
//! its compression would form (`docs/stiff-string.md`, "Buckling read from
//! the shape").

use crate::soft_string::{BuckledInterval, BucklingState};
use std::f64::consts::{PI, TAU};

/// Peak-to-peak swing of the pipe's direction round the hole, over one
/// pitch, from which compressed pipe on the wall counts as sinusoidally
/// buckled, rad (20°: the sinusoid's amplitude φ₀ = 10°, which its energy
/// puts at 1.02 × the Dawson–Paslay load).
pub const SINUSOIDAL_SWING: f64 = 20.0 * PI / 180.0;

/// Turn over one pitch from which the pipe counts as helically buckled,
/// rad (half a turn; a helix makes a whole one).
pub const HELICAL_TURN: f64 = PI;

/// Share of a mode's threshold down to which a node keeps the mode of the
/// node above it.
const KEEP: f64 = 0.75;

/// Longest half window, m: at light compression the pitch grows without
/// bound, but such pipe does not buckle.
const LONGEST_HALF_WINDOW: f64 = 30.0;

/// Least compression, as a share of Dawson–Paslay's load, at which the
/// shape is read: below it a straight hole's pipe has no buckled balance,
/// and the swing of pipe bridging a tortuous hole's doglegs is not buckling.
pub const LEAST_COMPRESSION: f64 = 0.5;

/// Share of the clearance from which a node's offset counts as on the wall.
const ON_WALL: f64 = 0.5;

/// One node of a solution, as the judgement needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeSample {
    /// Measured depth, m.
    pub md: f64,
    /// Offset of the pipe's centre in the hole's frame, m.
    pub offset: [f64; 2],
    /// Direction the lateral load presses the pipe to in the same frame
    /// (its weight across the hole and the tension's pull round the bend),
    /// any length; zero where there is none (a straight vertical hole).
    pub push: [f64; 2],
    /// Radial clearance, m (zero: the node cannot buckle).
    pub clearance: f64,
    /// Effective tension, N (negative in compression).
    pub tension: f64,
    /// Bending stiffness of the pipe there, N·m².
    pub ei: f64,
    /// Dawson–Paslay's sinusoidal load there, N.
    pub onset: f64,
}

/// The intervals, surface to bit, where the samples' own shape is buckled:
/// along a run of nodes compressed past [`LEAST_COMPRESSION`] of their
/// Dawson–Paslay load, a node is helically buckled where the direction of
/// the nodes on the wall round the hole turns by [`HELICAL_TURN`] or more
/// within one pitch p = 2π √(2EI/F) about it (Mitchell's helix; at most
/// 60 m; shifted inside the run at its ends), sinusoidally where it swings
/// by [`SINUSOIDAL_SWING`] or more. The
/// direction is measured from the push, so pipe that lies where it is
/// pressed (or climbs a constant angle from it, rotating) swings not at all.
pub fn buckled_runs(samples: &[ShapeSample]) -> Vec<BuckledInterval> {
    // Runs of nodes compressed enough to buckle; in each, the direction
    // from the push of every node on the wall, unwrapped along the run
    // (nodes off the wall — pipe bodies bridging between tool joints —
    // have none, and do not end the run).
    let compressed = |s: &ShapeSample| s.tension < 0.0 && s.clearance > 0.0 && -s.tension >= LEAST_COMPRESSION * s.onset;
    let mut angle = vec![f64::NAN; samples.len()];
    let mut run = vec![usize::MAX; samples.len()];
    let mut runs = 0;
    let mut last_angle = f64::NAN;
    for (k, s) in samples.iter().enumerate() {
        if !compressed(s) {
            continue;
        }
        if k > 0 && run[k - 1] != usize::MAX {
            run[k] = run[k - 1];
        } else {
            run[k] = runs;
            runs += 1;
            last_angle = f64::NAN;
        }
        if s.offset[0].hypot(s.offset[1]) < ON_WALL * s.clearance {
            continue;
        }
        let reference = if s.push[0] == 0.0 && s.push[1] == 0.0 { 0.0 } else { s.push[1].atan2(s.push[0]) };
        let a = s.offset[1].atan2(s.offset[0]) - reference;
        let before = if last_angle.is_nan() { 0.0 } else { last_angle };
        angle[k] = a - TAU * ((a - before) / TAU).round();
        last_angle = angle[k];
    }
    // Each run's first and last MD.
    let mut extent = vec![(f64::INFINITY, f64::NEG_INFINITY); runs];
    for (s, &r) in samples.iter().zip(&run) {
        if r != usize::MAX {
            extent[r] = (extent[r].0.min(s.md), extent[r].1.max(s.md));
        }
    }
    let mut state = vec![BucklingState::None; samples.len()];
    for (k, s) in samples.iter().enumerate() {
        if run[k] == usize::MAX {
            continue;
        }
        // A window of one pitch centred on the node, shifted inside the run
        // near its ends (so a run's end sees a whole pitch too).
        let half = (PI * (2.0 * s.ei / -s.tension).sqrt()).min(LONGEST_HALF_WINDOW);
        let (first, last) = extent[run[k]];
        let top = (s.md - half).min(last - 2.0 * half).max(first);
        let bottom = (s.md + half).max(first + 2.0 * half).min(last);
        // (min and max pass over the NaNs of nodes off the wall.)
        let (mut low, mut high) = (angle[k], angle[k]);
        for j in (0..k).rev().take_while(|&j| run[j] == run[k] && samples[j].md >= top) {
            (low, high) = (low.min(angle[j]), high.max(angle[j]));
        }
        for j in (k + 1..samples.len()).take_while(|&j| run[j] == run[k] && samples[j].md <= bottom) {
            (low, high) = (low.min(angle[j]), high.max(angle[j]));
        }
        if low.is_nan() {
            continue;
        }
        // With hysteresis along the run: a mode, once entered, holds down
        // to KEEP of its threshold (a swing hovering at one would flicker).
        let before = if k > 0 && run[k - 1] == run[k] { state[k - 1] } else { BucklingState::None };
        let (helical, sinusoidal) = match before {
            BucklingState::Helical => (KEEP * HELICAL_TURN, KEEP * SINUSOIDAL_SWING),
            BucklingState::Sinusoidal => (HELICAL_TURN, KEEP * SINUSOIDAL_SWING),
            BucklingState::None => (HELICAL_TURN, SINUSOIDAL_SWING),
        };
        let swing = high - low;
        state[k] = if swing >= helical {
            BucklingState::Helical
        } else if swing >= sinusoidal {
            BucklingState::Sinusoidal
        } else {
            BucklingState::None
        };
    }
    let mut intervals: Vec<BuckledInterval> = Vec::new();
    for (k, &st) in state.iter().enumerate() {
        if st == BucklingState::None {
            continue;
        }
        match intervals.last_mut() {
            Some(last) if state[k - 1] == st => last.bottom_md = samples[k].md,
            _ => intervals.push(BuckledInterval { top_md: samples[k].md, bottom_md: samples[k].md, state: st }),
        }
    }
    intervals
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 200 m of 5-in pipe (EI 1.16 MN·m²) under 200 kN on a 1 m mesh, the
    /// push to the low side (frame direction 0), on the wall of a 44 mm
    /// clearance, its direction round the hole `phi(s)`.
    fn samples(phi: impl Fn(f64) -> f64, tension: f64) -> Vec<ShapeSample> {
        (0..=200)
            .map(|i| {
                let s = i as f64;
                let r = 0.0445;
                ShapeSample { md: s, offset: [r * phi(s).cos(), r * phi(s).sin()], push: [3.0, 0.0], clearance: r, tension, ei: 1.16e6, onset: 100e3 }
            })
            .collect()
    }

    #[test]
    fn pipe_lying_where_it_is_pushed_is_not_buckled() {
        // On the low side, or a constant 17° up it (rotating pipe's climb).
        assert!(buckled_runs(&samples(|_| 0.0, -200e3)).is_empty());
        assert!(buckled_runs(&samples(|_| 0.3, -200e3)).is_empty());
    }

    #[test]
    fn a_sinusoid_and_a_helix_are_told_apart() {
        // Pitch at 200 kN: 2π √(2EI/F) = 21.4 m.
        let beta = (200e3f64 / (2.0 * 1.16e6)).sqrt();
        let snake = buckled_runs(&samples(|s| 0.5 * (beta * s).sin(), -200e3));
        assert_eq!(snake.len(), 1, "{snake:?}");
        assert_eq!(snake[0].state, BucklingState::Sinusoidal);
        assert_eq!((snake[0].top_md, snake[0].bottom_md), (0.0, 200.0));
        let helix = buckled_runs(&samples(|s| beta * s, -200e3));
        assert_eq!(helix.len(), 1, "{helix:?}");
        assert_eq!(helix[0].state, BucklingState::Helical);
        // A swing of 10° peak to peak is below the threshold; in tension
        // nothing is buckled whatever the shape.
        assert!(buckled_runs(&samples(|s| 0.087 * (beta * s).sin(), -200e3)).is_empty());
        assert!(buckled_runs(&samples(|s| beta * s, 200e3)).is_empty());
    }

    #[test]
    fn bodies_off_the_wall_bridge_and_tension_ends_a_run() {
        // The helix with 7 nodes off the wall (a pipe body between two
        // tool joints on it): still one helical interval. 21 nodes in
        // tension instead: two, either side of them.
        let beta = (200e3f64 / (2.0 * 1.16e6)).sqrt();
        let mut s = samples(|s| beta * s, -200e3);
        for node in &mut s[100..107] {
            node.offset = [0.01, 0.0];
        }
        let runs = buckled_runs(&s);
        assert_eq!(runs.len(), 1, "{runs:?}");
        assert_eq!((runs[0].top_md, runs[0].bottom_md, runs[0].state), (0.0, 200.0, BucklingState::Helical));
        let mut s = samples(|s| beta * s, -200e3);
        for node in &mut s[100..=120] {
            node.tension = 10e3;
        }
        let runs = buckled_runs(&s);
        assert_eq!(runs.len(), 2, "{runs:?}");
        assert_eq!((runs[0].bottom_md, runs[1].top_md), (99.0, 121.0));
    }
}
