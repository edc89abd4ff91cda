//! Interpretation of rig data (issue 8, in progress): what the rig is doing
//! at each sample, and stick-slip. Not there yet: downhole WOB and torque on
//! bit, friction calibration, the downhole tool correction.

pub mod rig_state;
pub mod stick_slip;
