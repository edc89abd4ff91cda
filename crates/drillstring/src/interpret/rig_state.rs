//! Rig state per sample from bit and hole depth, block movement, RPM,
//! hookload and flow (`docs/rig-data.md`). Each condition (in slips, on
//! bottom, rotating, pumping, moving in or out) is a Schmitt trigger with
//! separate thresholds to enter and to leave, so noise about a threshold
//! does not toggle it; the state they give must then hold for a minimum
//! time before it is taken, so that states do not flicker.

/// What the rig is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RigState {
    /// String hanging in the slips (hookload about the block's weight).
    InSlips,
    /// Moving in, not rotating, off bottom.
    TrippingIn,
    /// Moving out, not rotating.
    TrippingOut,
    /// Rotating off bottom, not moving.
    RotatingOffBottom,
    /// On bottom, rotating.
    RotaryDrilling,
    /// On bottom, pumping, not rotating.
    Sliding,
    /// Moving in while rotating, off bottom.
    Reaming,
    /// Moving out while rotating.
    BackReaming,
    /// Pumping off bottom, not moving or rotating.
    Circulating,
    /// Nothing of the above.
    Idle,
    /// A channel needed is missing at this sample (before any state).
    Unknown,
}

impl RigState {
    /// Every state, in the order of their codes.
    pub const ALL: [RigState; 11] = [
        RigState::InSlips,
        RigState::TrippingIn,
        RigState::TrippingOut,
        RigState::RotatingOffBottom,
        RigState::RotaryDrilling,
        RigState::Sliding,
        RigState::Reaming,
        RigState::BackReaming,
        RigState::Circulating,
        RigState::Idle,
        RigState::Unknown,
    ];

    /// Number in stored channels and plots: the index in [`RigState::ALL`].
    pub fn code(self) -> usize {
        RigState::ALL.iter().position(|&s| s == self).unwrap_or(RigState::ALL.len() - 1)
    }

    /// Name in outputs.
    pub fn name(self) -> &'static str {
        match self {
            RigState::InSlips => "in_slips",
            RigState::TrippingIn => "tripping_in",
            RigState::TrippingOut => "tripping_out",
            RigState::RotatingOffBottom => "rotating_off_bottom",
            RigState::RotaryDrilling => "rotary_drilling",
            RigState::Sliding => "sliding",
            RigState::Reaming => "reaming",
            RigState::BackReaming => "back_reaming",
            RigState::Circulating => "circulating",
            RigState::Idle => "idle",
            RigState::Unknown => "unknown",
        }
    }
}

/// Thresholds (SI), each with the value that enters the condition and the
/// one that leaves it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thresholds {
    /// In slips below `slips_hookload.0`, out above `.1`, N (set from the
    /// travelling block's weight: about 1.1× and 1.3× it).
    pub slips_hookload: (f64, f64),
    /// On bottom when hole depth − bit depth is below `.0`, off above `.1`, m.
    pub on_bottom: (f64, f64),
    /// Rotating above `.0`, stopped below `.1`, rev/s (default 10 and 5 rpm).
    pub rotating: (f64, f64),
    /// Pumping above `.0`, stopped below `.1`, m³/s (default 100 and 50 L/min).
    pub pumping: (f64, f64),
    /// Moving when the bit's speed is above `.0`, stopped below `.1`, m/s
    /// (default 0.05 and 0.02 m/s; the speed is the bit depth's slope over
    /// `velocity_window`).
    pub moving: (f64, f64),
    /// Window of the bit-speed estimate, s.
    pub velocity_window: f64,
    /// Time a new state must hold before it is taken, s.
    pub min_duration: f64,
}

impl Thresholds {
    /// Defaults for a rig whose travelling block, top drive and hook weigh
    /// `block_weight` N.
    pub fn for_block_weight(block_weight: f64) -> Self {
        Thresholds {
            slips_hookload: (1.1 * block_weight, 1.3 * block_weight),
            on_bottom: (0.3, 0.6),
            rotating: (10.0 / 60.0, 5.0 / 60.0),
            pumping: (100.0 / 60_000.0, 50.0 / 60_000.0),
            moving: (0.05, 0.02),
            velocity_window: 10.0,
            min_duration: 5.0,
        }
    }
}

/// The channels at each sample (SI; NaN where missing). Flow may be empty
/// (taken as no flow).
#[derive(Debug, Clone, Copy)]
pub struct Channels<'a> {
    /// Time, s (increasing).
    pub time: &'a [f64],
    /// Bit depth, m.
    pub bit_depth: &'a [f64],
    /// Hole depth, m.
    pub hole_depth: &'a [f64],
    /// Hookload, N.
    pub hookload: &'a [f64],
    /// Surface rotation, rev/s.
    pub rpm: &'a [f64],
    /// Flow in, m³/s (or empty).
    pub flow: &'a [f64],
}

/// A condition with hysteresis: for an "above" condition on above `enter`
/// and off below `leave`; for a "below" one (in slips, on bottom) on below
/// `enter` and off above `leave`. A missing value (NaN) keeps it as it was.
#[derive(Clone, Copy)]
struct Trigger {
    on: bool,
    below: bool,
}

impl Trigger {
    fn above() -> Self {
        Trigger { on: false, below: false }
    }

    fn below() -> Self {
        Trigger { on: false, below: true }
    }

    fn update(&mut self, v: f64, (enter, leave): (f64, f64)) -> bool {
        if v.is_nan() {
            return self.on;
        }
        self.on = match (self.on, self.below) {
            (true, false) => v >= leave,
            (true, true) => v <= leave,
            (false, false) => v > enter,
            (false, true) => v < enter,
        };
        self.on
    }
}

/// The bit's speed at each sample (m/s, positive going in): the slope of
/// bit depth over the samples within ±window/2 (least squares).
pub(crate) fn bit_speed(time: &[f64], depth: &[f64], window: f64) -> Vec<f64> {
    super::centred_windows(time, window / 2.0)
        .into_iter()
        .enumerate()
        .map(|(i, (lo, hi))| {
            let pts: Vec<(f64, f64)> = (lo..=hi).filter(|&k| depth[k].is_finite()).map(|k| (time[k] - time[i], depth[k])).collect();
            if pts.len() < 2 {
                return f64::NAN;
            }
            let m = pts.len() as f64;
            let (st, sd) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
            let (mt, md) = (st / m, sd / m);
            let (num, den) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + (p.0 - mt) * (p.1 - md), a.1 + (p.0 - mt).powi(2)));
            if den > 0.0 {
                num / den
            } else {
                0.0
            }
        })
        .collect()
}

/// The rig state at every sample.
pub fn classify(c: &Channels, t: &Thresholds) -> Vec<RigState> {
    let n = c.time.len();
    let speed = bit_speed(c.time, c.bit_depth, t.velocity_window);
    let (mut slips, mut bottom, mut rotating, mut pumping, mut moving) =
        (Trigger::below(), Trigger::below(), Trigger::above(), Trigger::above(), Trigger::above());
    let mut state = RigState::Unknown;
    let mut candidate = (RigState::Unknown, f64::NEG_INFINITY);
    let mut out = Vec::with_capacity(n);
    for (i, &v) in speed.iter().enumerate() {
        let in_slips = slips.update(c.hookload[i], (t.slips_hookload.0, t.slips_hookload.1));
        let off = c.hole_depth[i] - c.bit_depth[i];
        let on_bottom = bottom.update(off, (t.on_bottom.0, t.on_bottom.1));
        let turning = rotating.update(c.rpm[i], t.rotating);
        let flowing = pumping.update(c.flow.get(i).copied().unwrap_or(0.0), t.pumping);
        let moves = moving.update(v.abs(), t.moving);
        let raw = if c.hookload[i].is_nan() || c.bit_depth[i].is_nan() {
            RigState::Unknown
        } else if in_slips {
            RigState::InSlips
        } else if on_bottom && (turning || flowing) {
            if turning {
                RigState::RotaryDrilling
            } else {
                RigState::Sliding
            }
        } else if moves {
            match (v > 0.0, turning) {
                (true, true) => RigState::Reaming,
                (true, false) => RigState::TrippingIn,
                (false, true) => RigState::BackReaming,
                (false, false) => RigState::TrippingOut,
            }
        } else if turning {
            RigState::RotatingOffBottom
        } else if flowing {
            RigState::Circulating
        } else {
            RigState::Idle
        };
        // Debounce: a new state is taken once it has held min_duration.
        if raw != candidate.0 {
            candidate = (raw, c.time[i]);
        }
        if raw != state && (state == RigState::Unknown || c.time[i] - candidate.1 >= t.min_duration) {
            state = raw;
        }
        out.push(state);
    }
    out
}
