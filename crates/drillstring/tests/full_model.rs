//! The full dynamic model (issue 9): the axial and torsional chains with
//! the stiff string's lateral beam in time, settling to the stiff string's
//! statics (docs/dynamics.md, "Full model").

mod common;
use common::*;
use drillstring::beam::{StiffOptions, StiffStringModel};
use drillstring::dynamics::bit_rock::BitLaw;
use drillstring::dynamics::block::BlockProfile;
use drillstring::dynamics::bottom::RockContact;
use drillstring::dynamics::fatigue::SnCurve;
use drillstring::dynamics::full::{FullControls, FullModel, FullOnBottom, FullParameters};

/// API RP 7G-like S–N curve for steel drill pipe in mud (m = 3, C = 10¹² MPa³ in Pa³), no endurance limit.
const SN: SnCurve = SnCurve { m: 3.0, c: 1e12 * 1e18, endurance: 0.0 };
use drillstring::dynamics::top_drive::TopDrive;
use drillstring::prelude::*;

/// The full model's settings of these tests: fluid damping 5 N·s/m² axial
/// and 0.2 N·m·s/m torsional, lateral damping half of critical for a 30 m
/// span, static = kinetic friction regularised below 5 cm/s, 10 ms lateral
/// steps, chain elements of at least 5 m.
const PARAMETERS: FullParameters = FullParameters {
    axial_damping: 5.0,
    torsional_damping: 0.2,
    lateral_damping_ratio: 0.5,
    lateral_rho_inf: drillstring::dynamics::full::LATERAL_RHO_INF,
    static_ratio: 1.0,
    static_speed: 0.05,
    lateral_step: 0.01,
    sn_curve: SN,
};

/// Rotates the string of `mesh` off bottom at 120 rpm from hanging still
/// (PI top drive of 1,000 kg·m², 5 rad/s, torque limit `limit` N·m) for
/// `duration` s, a sample every `output_step` s.
fn spin(traj: &dyn wellpath::Trajectory, mesh: &Mesh, limit: f64, duration: f64, output_step: f64) -> drillstring::dynamics::full::FullRun {
    let model = FullModel::new(traj, mesh, 5.0, &PARAMETERS).unwrap();
    let controls = FullControls { rpm: 120.0, block: BlockProfile::STILL, top_drive: TopDrive::stiff(1000.0, 5.0, limit), on_bottom: None };
    model.run(&controls, duration, output_step, &mut |_| {}).unwrap()
}

/// Picks the string of `mesh` up from hanging still, not rotating, the
/// block's speed ramped to `speed` m/s over 2 s, for `duration` s, a sample
/// every `output_step` s.
fn pick_up(traj: &dyn wellpath::Trajectory, mesh: &Mesh, speed: f64, duration: f64, output_step: f64) -> drillstring::dynamics::full::FullRun {
    let model = FullModel::new(traj, mesh, 5.0, &PARAMETERS).unwrap();
    let controls =
        FullControls { rpm: 0.0, block: BlockProfile::Ramp { speed: -speed, ramp: 2.0 }, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5), on_bottom: None };
    model.run(&controls, duration, output_step, &mut |_| {}).unwrap()
}

/// Mean surface torque (N·m) and hookload (N) of the samples from `from` s on.
fn tail_means(run: &drillstring::dynamics::full::FullRun, from: f64) -> (f64, f64) {
    tail_means_of(&run.samples.iter().filter(|s| s.time >= from).collect::<Vec<_>>())
}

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
    let started = std::time::Instant::now();
    let run = spin(&traj, &mesh, 1e5, 30.0, 0.05);
    let wall = started.elapsed().as_secs_f64();
    let (torque, hookload) = tail_means(&run, 25.0);
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::rotate_off_bottom(120.0), &StiffOptions::default()).unwrap();
    // The fluid damping adds c Ω L to the dynamic torque.
    let fluid_torque = 0.2 * 4.0 * std::f64::consts::PI * l;
    eprintln!(
        "full model: torque {torque:.0} N·m (stiff {:.0} + fluid {fluid_torque:.0}), hookload {hookload:.0} N (stiff {:.0}), bit {:.1} rpm, {} lateral iterations, {wall:.1} s for 30 s",
        stiff.surface_torque,
        stiff.hookload,
        run.samples.last().unwrap().bit_rpm,
        run.lateral_iterations
    );
    assert!(rel(torque, stiff.surface_torque + fluid_torque) < 0.02);
    assert!(rel(hookload, stiff.hookload) < 0.02);
}

#[test]
fn slow_pickup_settles_to_the_stiff_string_hookload() {
    // The same 1,900 m well and mesh, not rotating: the block picks up from
    // hanging still, its speed ramped to 0.1 m/s over 2 s (a driller
    // easing the brake off), static = kinetic friction 0.25. Every contact
    // slides up at 0.1 m/s; after 20 s the hookload (mean of the last 5 s:
    // the string's first axial mode, barely damped by the fluid, still
    // rings by ±0.6 %) within 2 % of the stiff string's pick-up at that
    // speed plus the fluid's drag c v L on the moving string, and the bit
    // moving up at the block's speed within 1 %.
    let (traj, string, hole, fluid) = jointed_test_well();
    let l = 1900.0;
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let speed = 0.1;
    let run = pick_up(&traj, &mesh, speed, 20.0, 0.05);
    let tail: Vec<_> = run.samples.iter().filter(|s| s.time >= 15.0).collect();
    let (_, hookload) = tail_means_of(&tail);
    let bit_speed = tail.iter().map(|s| s.bit_speed).sum::<f64>() / tail.len() as f64;
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::trip_out(speed), &StiffOptions::default()).unwrap();
    let fluid_drag = PARAMETERS.axial_damping * speed * l;
    eprintln!(
        "full model pick-up: hookload {hookload:.0} N (stiff {:.0} + fluid {fluid_drag:.0}), bit {bit_speed:.4} m/s, {} lateral iterations",
        stiff.hookload, run.lateral_iterations
    );
    assert!(rel(hookload, stiff.hookload + fluid_drag) < 0.02);
    assert!(rel(bit_speed, -speed) < 0.01);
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
    let run = spin(&traj, &mesh, 2e5, 40.0, 0.1);
    let (torque, hookload) = tail_means(&run, 35.0);
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::rotate_off_bottom(120.0), &StiffOptions::default()).unwrap();
    let fluid_torque = 0.2 * 4.0 * std::f64::consts::PI * mesh.nodes.last().unwrap().md;
    eprintln!(
        "ER full model: torque {torque:.0} N·m (stiff {:.0} + fluid {fluid_torque:.0}), hookload {hookload:.0} N (stiff {:.0})",
        stiff.surface_torque, stiff.hookload
    );
    assert!(rel(torque, stiff.surface_torque + fluid_torque) < 0.02);
    assert!(rel(hookload, stiff.hookload) < 0.02);
}

#[test]
fn slow_pickup_on_the_extended_reach_example_settles_to_the_stiff_string() {
    // The extended-reach example as above, not rotating: the block picks
    // up from hanging still at 0.1 m/s (ramped over 2 s). The string
    // stretches under the building drag for about 28 s before the bit
    // moves; over 40–50 s the hookload (mean) within 2 % of the stiff
    // string's pick-up at that speed plus the fluid's drag c v L.
    let (traj, string, hole, fluid) = er::er_well();
    let bit = 22_840.0 * wellpath::units::FT;
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let speed = 0.1;
    let run = pick_up(&traj, &mesh, speed, 50.0, 0.1);
    let (_, hookload) = tail_means(&run, 40.0);
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::trip_out(speed), &StiffOptions::default()).unwrap();
    let fluid_drag = PARAMETERS.axial_damping * speed * (bit - mesh.nodes[0].md);
    eprintln!("ER full model pick-up: hookload {hookload:.0} N (stiff {:.0} + fluid {fluid_drag:.0})", stiff.hookload);
    assert!(rel(hookload, stiff.hookload + fluid_drag) < 0.02);
}

#[test]
fn rotating_bending_fatigue_in_a_build_meets_the_closed_form() {
    // Plain 5-in pipe (no tool joints) through a 3°/30 m build (300–900 m,
    // to 60°) and a 2,100 m tangent, rotated at 120 rpm from rest for 40 s.
    // In the build the tangent's weight pulls the pipe onto the high side
    // (T κ ≈ 0.7 kN/m against w sin θ ≤ 0.2 kN/m) and it bends with the
    // hole: M = EI κ, so a point of its outer fibre sees σ = ±E κ r once a
    // revolution (rotating bending). Over the second half (20 s, 40
    // revolutions) Miner's damage at the build's middle nodes is
    // 40 (2 E κ r)³ / C within 5 % (the ends of the count add ±½ cycle),
    // and the hot spot lies in the build.
    let traj = wellpath::MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (300.0, 0.0, 0.0), (900.0, 60.0, 0.0), (3000.0, 60.0, 0.0)]));
    let (string, hole, fluid) = (dp_string(3000.0), open_hole(3000.0, 0.25), Fluid::uniform(1198.0));
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 3000.0, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let run = spin(&traj, &mesh, 1e5, 40.0, 0.1);
    let last = run.samples.iter().filter(|s| s.time >= 20.0).map(|s| s.bit_rpm).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let kappa = 3f64.to_radians() / 30.0;
    let range = 2.0 * 206.8e9 * kappa * 0.0635;
    let expected = 40.0 * range.powi(3) / SN.c;
    let middle: Vec<_> = run.fatigue.iter().filter(|f| (550.0..650.0).contains(&f.md)).collect();
    let hot = run.fatigue.iter().max_by(|a, b| a.damage.total_cmp(&b.damage)).unwrap();
    eprintln!(
        "bit {:.1}–{:.1} rpm in the second half; build range {:.2} MPa (closed form {:.2}), damage {:.3e}–{:.3e} (closed form {expected:.3e}); hot spot {:.0} m, life {:.0} h",
        last.0,
        last.1,
        middle[0].largest_range / 1e6,
        range / 1e6,
        middle.iter().map(|f| f.damage).fold(f64::INFINITY, f64::min),
        middle.iter().map(|f| f.damage).fold(0.0, f64::max),
        hot.md,
        hot.life / 3600.0
    );
    for f in &middle {
        assert!(rel(f.damage, expected) < 0.05, "{f:?} vs {expected}");
    }
    assert!((300.0..=900.0).contains(&hot.md), "{hot:?}");
}

#[test]
fn drilling_on_bottom_settles_to_the_stiff_string_and_the_bit_law() {
    // The two-route test's 1,900 m well with 90 m of 6.5-in collars under
    // its jointed 5-in pipe, 5 m mesh, hanging still: the top drive starts
    // to 120 rpm, and from 5 s the hook (20 t) is slacked off over 5 s
    // onto the bit to a set 40 kN; the depth-of-cut law (a 0.108 m, ε 150
    // MPa, ζ 0.6, wear flats 5 kN at μγ 0.5), rock 1 GN/m. Over the last
    // 5 s of 25 s: the hookload is the line's pull (weight less the set
    // WOB) plus the hook's weight within 0.5 % (the hook's balance); the
    // ROP and the torque on bit are the law's at the mean WOB within 1 %;
    // against the stiff string's direct solve for rotary drilling at that
    // WOB, bit torque and ROP: the surface torque within 2 % of its own
    // plus the fluid's c Ω L, the hookload within 2 % of its own plus the
    // hook's weight; the WOB within 1 % of the set one less the fluid's
    // drag and the wall's friction on the sinking string, Σ μ N v/√(v² +
    // (Ω r)²) over the beam's final wall forces (the stiff string's own
    // gives the same within 1 N).
    let (traj, _, hole, fluid) = jointed_test_well();
    let mut pipe = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, 1900.0, DP_WEIGHT);
    pipe.joint_length = Some(9.4);
    pipe.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    let string = DrillString::new(vec![ComponentSpec::pipe(ComponentKind::DrillCollar, "DC", 0.1651, 0.0714, 90.0, 1330.0), pipe]).unwrap();
    drills_like_the_stiff_string(&traj, &string, &hole, &fluid, 40e3);
}

#[test]
fn plain_pipe_drilling_on_bottom_settles_to_the_stiff_string() {
    // The same with the 1,900 m well's plain jointed pipe down to the bit
    // and 60 kN set: the lower pipe in compression at 60°, as the
    // collars' test otherwise (before the lateral step's ρ∞ went to 0 the
    // full model stalled here, every lateral step halved).
    let (traj, string, hole, fluid) = jointed_test_well();
    drills_like_the_stiff_string(&traj, &string, &hole, &fluid, 60e3);
}

/// The 1,900 m well's `string` drilling on bottom from hanging still to a
/// set `set` N, checked as `drilling_on_bottom_settles_to_the_stiff_string_and_the_bit_law` says.
fn drills_like_the_stiff_string(traj: &wellpath::MinCurve, string: &DrillString, hole: &Hole, fluid: &Fluid, set: f64) {
    let l = 1900.0;
    let mesh = Mesh::build(traj, string, hole, fluid, l, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let model = FullModel::new(traj, &mesh, 5.0, &PARAMETERS).unwrap();
    let law = BitLaw::DepthOfCut { radius: 0.108, energy: 150e6, zeta: 0.6, contact_weight: 5e3, contact_friction: 0.5 };
    let hook_mass = 20e3;
    let bottom = FullOnBottom { bit: law, wob: set, rock: RockContact::Spring(1e9), hook_mass, delay: 5.0, ramp: 5.0 };
    let controls = FullControls { rpm: 120.0, block: BlockProfile::STILL, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5), on_bottom: Some(bottom) };
    let run = model.run(&controls, 25.0, 0.05, &mut |_| {}).unwrap();
    let tail: Vec<_> = run.samples.iter().filter(|s| s.time >= 20.0).collect();
    let mean = |f: &dyn Fn(&drillstring::dynamics::full::FullSample) -> f64| tail.iter().map(|s| f(s)).sum::<f64>() / tail.len() as f64;
    let (wob, bit_torque) = (mean(&|s| s.wob), mean(&|s| s.bit_torque));
    let (first, last) = (tail[0], tail[tail.len() - 1]);
    let rop = (last.drilled - first.drilled) / (last.time - first.time);
    let omega = 4.0 * std::f64::consts::PI;
    let drag = PARAMETERS.axial_damping * l * law.rate_of_penetration(wob, omega);
    let (torque, hookload) = tail_means_of(&tail);
    let load = LoadCase::rotary_drilling(wob, law.torque(wob, omega), 120.0, law.rate_of_penetration(wob, omega));
    let stiff = StiffStringModel::new(traj, &mesh).unwrap().solve(&load, &StiffOptions::default()).unwrap();
    let fluid_torque = PARAMETERS.torsional_damping * omega * l;
    let hook_weight = hook_mass * drillstring::GRAVITY;
    let weight: f64 = model.chains.gravity.iter().sum::<f64>() + model.chains.top_weight;
    let radius = model.beam.node_contact_radius();
    let sliding = |n: f64, r: f64| 0.25 * n * rop / rop.hypot(omega * r);
    let wall_drag: f64 = run.wall_force.iter().zip(&radius).map(|(&(_, n), &r)| sliding(n, r)).sum();
    let stiff_drag: f64 = stiff.nodes.iter().zip(&radius).map(|(q, &r)| sliding(q.wall_force, r)).sum();
    eprintln!("wall drag {wall_drag:.0} N (stiff {stiff_drag:.0}); weight {weight:.0} N");
    eprintln!(
        "full model on bottom: WOB {wob:.0} N (set {set:.0} less fluid drag {drag:.0} and wall drag {wall_drag:.0}), ROP {rop:.5} m/s (law {:.5}), bit torque {bit_torque:.0} N·m (law {:.0}), surface torque {torque:.0} N·m (stiff {:.0} + fluid {fluid_torque:.0}), hookload {hookload:.0} N (stiff {:.0} + hook {hook_weight:.0})",
        law.rate_of_penetration(wob, omega),
        law.torque(wob, omega),
        stiff.surface_torque,
        stiff.hookload
    );
    assert!(rel(hookload, weight - set + hook_weight) < 0.005);
    assert!(rel(wob, set - drag - wall_drag) < 0.01);
    assert!(rel(rop, law.rate_of_penetration(wob, omega)) < 0.01);
    assert!(rel(bit_torque, law.torque(wob, omega)) < 0.01);
    assert!(rel(torque, stiff.surface_torque + fluid_torque) < 0.02);
    assert!(rel(hookload, stiff.hookload + hook_weight) < 0.02);
}

/// Mean surface torque (N·m) and hookload (N) of `samples`.
fn tail_means_of(samples: &[&drillstring::dynamics::full::FullSample]) -> (f64, f64) {
    let n = samples.len() as f64;
    (samples.iter().map(|s| s.surface_torque).sum::<f64>() / n, samples.iter().map(|s| s.hookload).sum::<f64>() / n)
}
