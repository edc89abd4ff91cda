//! The full dynamic model (issue 9): the axial and torsional chains with
//! the stiff string's lateral beam in time, settling to the stiff string's
//! statics (docs/dynamics.md, "Full model").

mod common;
use common::*;
use drillstring::beam::{StiffOptions, StiffStringModel};
use drillstring::dynamics::full::{FullControls, FullModel, FullParameters};
use drillstring::dynamics::top_drive::TopDrive;
use drillstring::prelude::*;

#[test]
fn rotating_off_bottom_settles_to_the_stiff_string() {
    // Jointed 5-in pipe (6.625-in tool joints, 9.4 m joints) through a
    // 3°/30 m build to 60°, a 600 m tangent and a drop-turn (1,900 m, the
    // two-route test's well), 5 m mesh: rotated off bottom at 120 rpm from
    // hanging still, static = kinetic friction 0.25, the PI top drive from
    // rest. After 30 s the surface torque (mean of the last 5 s) and the
    // hookload within 2 % of the stiff string's direct solve for the same
    // operation on the same beam (the pipe has climbed the wall).
    let (traj, string, hole, fluid) = jointed_test_well();
    let l = 1900.0;
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let parameters =
        FullParameters { axial_damping: 5.0, torsional_damping: 0.2, lateral_damping_ratio: 0.5, static_ratio: 1.0, static_speed: 0.05, lateral_step: 0.005 };
    let model = FullModel::new(&traj, &mesh, 5.0, &parameters).unwrap();
    let controls = FullControls { rpm: 120.0, block_speed: 0.0, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5) };
    let started = std::time::Instant::now();
    let run = model.run(&controls, 30.0, 0.05, &mut |_| {}).unwrap();
    let wall = started.elapsed().as_secs_f64();
    let tail: Vec<_> = run.samples.iter().filter(|s| s.time >= 25.0).collect();
    let mean = |f: &dyn Fn(&drillstring::dynamics::full::FullSample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / tail.len() as f64;
    let (torque, hookload) = (mean(&|s| s.surface_torque), mean(&|s| s.hookload));
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::rotate_off_bottom(120.0), &StiffOptions::default()).unwrap();
    // The fluid damping adds c Ω L to the dynamic torque.
    let fluid_torque = 0.2 * 4.0 * std::f64::consts::PI * l;
    eprintln!(
        "full model: torque {torque:.0} N·m (stiff {:.0} + fluid {fluid_torque:.0}), hookload {hookload:.0} N (stiff {:.0}), bit {:.1} rpm, {} lateral iterations, {wall:.1} s for 30 s",
        stiff.surface_torque,
        stiff.hookload,
        tail.last().unwrap().bit_rpm,
        run.lateral_iterations
    );
    assert!(rel(torque, stiff.surface_torque + fluid_torque) < 0.02);
    assert!(rel(hookload, stiff.hookload) < 0.02);
}

#[path = "common/er.rs"]
mod er;

#[test]
fn rotating_off_bottom_on_the_extended_reach_example_settles_to_the_stiff_string() {
    // The seed-001 extended-reach well (bit at 22,840 ft, its planned
    // trajectory and string), 5 m mesh with tool-joint segments: rotated
    // off bottom at 120 rpm from hanging still (the start-up sticks and
    // slips for 18 s). After 40 s the surface torque (mean of the last 5 s)
    // within 2 % of the stiff string's plus the fluid's c Ω L, the hookload
    // within 2 % of the stiff string's.
    let (traj, string, hole, fluid) = er::er_well();
    let bit = 22_840.0 * wellpath::units::FT;
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let parameters =
        FullParameters { axial_damping: 5.0, torsional_damping: 0.2, lateral_damping_ratio: 0.5, static_ratio: 1.0, static_speed: 0.05, lateral_step: 0.005 };
    let model = FullModel::new(&traj, &mesh, 5.0, &parameters).unwrap();
    let controls = FullControls { rpm: 120.0, block_speed: 0.0, top_drive: TopDrive::stiff(1000.0, 5.0, 2e5) };
    let run = model.run(&controls, 40.0, 0.1, &mut |_| {}).unwrap();
    let tail: Vec<_> = run.samples.iter().filter(|s| s.time >= 35.0).collect();
    let mean = |f: &dyn Fn(&drillstring::dynamics::full::FullSample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / tail.len() as f64;
    let (torque, hookload) = (mean(&|s| s.surface_torque), mean(&|s| s.hookload));
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::rotate_off_bottom(120.0), &StiffOptions::default()).unwrap();
    let fluid_torque = 0.2 * 4.0 * std::f64::consts::PI * mesh.nodes.last().unwrap().md;
    eprintln!(
        "ER full model: torque {torque:.0} N·m (stiff {:.0} + fluid {fluid_torque:.0}), hookload {hookload:.0} N (stiff {:.0})",
        stiff.surface_torque, stiff.hookload
    );
    assert!(rel(torque, stiff.surface_torque + fluid_torque) < 0.02);
    assert!(rel(hookload, stiff.hookload) < 0.02);
}
