//! Transient drillstring dynamics (issue 9; `docs/dynamics.md`): the
//! reduced axial–torsional model — each degree of freedom a lumped chain
//! along the string (`line`) with natural frequencies, explicit and
//! implicit integrators and Coulomb friction with static above kinetic —
//! the chains of a meshed string (`string_chain`), the top drive with its
//! PI speed controller (`top_drive`), the block's velocity profiles and hook
//! suspension (`block`), bit–rock laws (`bit_rock`) on a flat bottom or a
//! regenerative cut (`bottom`), drilling on bottom with both chains coupled
//! by the wall's friction split (`drilling`), RPM × WOB sweeps and
//! stability maps (`sweep`), steady surge and swab in an annulus (`surge`)
//! and along a moving string, open or closed end (`trip_pressure`), rainflow
//! fatigue with an S–N curve and Miner's rule (`fatigue`), and the full
//! model: the chains with the stiff string's lateral beam in time, wall
//! contact, fatigue from its bending stress (`full`).

pub mod bit_rock;
pub mod block;
pub mod bottom;
pub mod drilling;
pub mod fatigue;
pub mod full;
pub mod line;
pub mod string_chain;
pub mod surge;
pub mod sweep;
pub mod top_drive;
pub mod trip_pressure;
