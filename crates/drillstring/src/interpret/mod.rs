//! Interpretation of rig data (issue 8, in progress): what the rig is doing
//! at each sample, downhole WOB and torque on bit, the friction factor that
//! fits measured trips, and stick-slip. Not there yet: incremental friction
//! by depth interval, the downhole tool correction.

pub mod downhole;
pub mod rig_state;
pub mod stick_slip;
pub mod synthetic;
