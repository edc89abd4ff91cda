//! Transient drillstring dynamics (issue 9, in progress): the reduced
//! axial–torsional model — each degree of freedom a lumped chain along the
//! string (`line`) with natural frequencies, explicit and implicit
//! integrators and Coulomb friction with static above kinetic
//! (`docs/dynamics.md`), the chains of a meshed string (`string_chain`)
//! the top drive with its PI speed controller (`top_drive`), and steady
//! surge and swab in a concentric annulus (`surge`), and rainflow
//! fatigue with an S–N curve and Miner's rule (`fatigue`), and the block's
//! velocity profiles and hook suspension (`block`). Not built yet: the lateral model with wall
//! contact, bit–rock laws, transient surge and bottom-hole pressure
//! during a trip, fatigue along the string from the lateral model's
//! bending stress,
//! sweeps and the `simulate` / `sweep` commands.

pub mod bit_rock;
pub mod block;
pub mod drilling;
pub mod fatigue;
pub mod line;
pub mod string_chain;
pub mod surge;
pub mod sweep;
pub mod top_drive;
