//! What a soft-string run reports.

use super::buckling::{BucklingLimits, BucklingState};
use super::operation::LoadCase;
use super::stress::Stresses;

/// Results at one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeResult {
    /// Measured depth, m.
    pub md: f64,
    /// True vertical depth, m.
    pub tvd: f64,
    /// Index of the component at the node.
    pub component: usize,
    /// Effective tension, N (negative in compression).
    pub effective_tension: f64,
    /// True axial force, N: effective − (p_o A_o − p_i A_i).
    pub true_tension: f64,
    /// Torque, N·m.
    pub torque: f64,
    /// Wall force per length, N/m (includes buckling's extra force).
    pub wall_force_per_length: f64,
    /// Wall force lumped on the node (half of each adjacent element), N.
    pub wall_force_node: f64,
    /// Onset loads, N.
    pub limits: BucklingLimits,
    /// Buckled state.
    pub buckling: BucklingState,
    /// The compression exceeds the lift-off load: the unbuckled pipe rests on
    /// the upper half of the hole (drop sections).
    pub lifted_off: bool,
    /// Stresses.
    pub stress: Stresses,
}

/// Wall force summed over one joint of jointed pipe (as seed 000 reports it).
#[derive(Debug, Clone, PartialEq)]
pub struct JointForce {
    /// Component index.
    pub component: usize,
    /// Joint number counted from the component's bottom.
    pub joint: usize,
    /// Top MD of the joint's part inside the hole, m.
    pub top_md: f64,
    /// Bottom MD, m.
    pub bottom_md: f64,
    /// Total wall force on the joint, N.
    pub wall_force: f64,
}

/// An interval of buckled pipe.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BuckledInterval {
    /// Top MD, m.
    pub top_md: f64,
    /// Bottom MD, m.
    pub bottom_md: f64,
    /// Mode.
    pub state: BucklingState,
}

/// Why the requested load could not be carried.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LockUpCause {
    /// The compression of helically buckled pipe grows without bound (the
    /// march from the bit cannot continue).
    Runaway,
    /// Friction of buckled pipe takes the weight: the hookload would have to
    /// be negative.
    Friction,
    /// No buckling, but the string is too light for the WOB asked for.
    StringWeight,
}

/// The requested load could not be carried.
#[derive(Debug, Clone, PartialEq)]
pub struct LockUp {
    /// MD where the string locks (most compressed point, or where the
    /// buckled compression runs away), m.
    pub md: f64,
    /// Why.
    pub cause: LockUpCause,
    /// The WOB asked for, N.
    pub requested_wob: f64,
    /// The largest WOB this operation can deliver, N (the results are for it).
    pub max_wob: f64,
    /// How hard the top would have to be pushed down to move the string
    /// (hookload below zero), N; None where the march ran away.
    pub push: Option<f64>,
    /// Plain statement of what happened.
    pub message: String,
}

/// The node with the lowest safety factor.
#[derive(Debug, Clone, PartialEq)]
pub struct WorstPoint {
    /// MD, m.
    pub md: f64,
    /// Component name.
    pub component: String,
    /// Safety factor (yield / von Mises).
    pub safety_factor: f64,
    /// Von Mises as percent of yield.
    pub percent_yield: f64,
}

/// The most loaded tool joint of a run: torque against the connection's
/// make-up torque and torsional yield.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectionCheck {
    /// MD, m.
    pub md: f64,
    /// Component name.
    pub component: String,
    /// |Torque| there, N·m.
    pub torque: f64,
    /// Make-up torque of the connection, N·m.
    pub make_up_torque: f64,
    /// Torsional yield of the connection, N·m.
    pub torsional_yield: f64,
    /// True when the limits are the defaults (none given in the case).
    pub defaulted: bool,
}

impl ConnectionCheck {
    /// Make-up torque / |torque|: below 1 the connection makes up further
    /// downhole (infinite without torque).
    pub fn make_up_margin(&self) -> f64 {
        self.make_up_torque / self.torque
    }
    /// Torsional yield / |torque|.
    pub fn yield_margin(&self) -> f64 {
        self.torsional_yield / self.torque
    }
}

/// Headline numbers of a run (what a trip schedule keeps).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Effective tension at the top of the string, N.
    pub top_tension: f64,
    /// Hookload = top tension + block weight, N.
    pub hookload: f64,
    /// Surface torque, N·m.
    pub surface_torque: f64,
    /// WOB carried, N.
    pub wob: f64,
    /// True when the requested load locked the string up.
    pub locked: bool,
}

/// Everything one load case gives.
#[derive(Debug, Clone, PartialEq)]
pub struct SoftStringResult {
    /// False when even the lightest load ran away (lock-up with no
    /// equilibrium): the profile then stops where the march did.
    pub valid: bool,
    /// The load case solved (with the WOB actually carried).
    pub load: LoadCase,
    /// Effective tension at the top of the string, N.
    pub top_tension_n: f64,
    /// Hookload, N.
    pub hookload_n: f64,
    /// Surface torque, N·m.
    pub surface_torque_n_m: f64,
    /// Nodes from surface to bit.
    pub nodes: Vec<NodeResult>,
    /// MDs where the effective tension changes sign, m.
    pub neutral_points_md: Vec<f64>,
    /// Buckled intervals.
    pub buckled: Vec<BuckledInterval>,
    /// Intervals (top, bottom MD, m) where compression lifts the pipe off the
    /// low side of a drop section.
    pub lifted_off: Vec<(f64, f64)>,
    /// Largest wall force per length (N/m) and its MD (m).
    pub max_wall_force: (f64, f64),
    /// Wall force per joint of jointed pipe.
    pub joints: Vec<JointForce>,
    /// Lock-up, if the requested WOB could not be delivered.
    pub lockup: Option<LockUp>,
    /// The lowest safety factor.
    pub worst: Option<WorstPoint>,
    /// The tool joint with the smallest make-up-torque margin.
    pub connection: Option<ConnectionCheck>,
}
