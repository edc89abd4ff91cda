//! Interpretation of rig data (issue 8, in progress): what the rig is doing
//! at each sample. Not there yet: downhole WOB and torque on bit, friction
//! calibration, stick-slip, the downhole tool correction.

pub mod rig_state;
