//! The stiff-string statics (issue 7, in progress) against the soft string
//! in their common limit.

mod common;
use common::*;
use drillstring::beam::{DynamicOptions, LateralOptions, Route, StiffOptions, StiffResult, StiffStringModel, WallClimbing};
use drillstring::prelude::*;
use drillstring::schedule::{self, Schedule};
use drillstring::soft_string::{BuckledInterval, BucklingState, FrictionOverride};
use wellpath::MinCurve;

/// Checks the limp-pipe limit on `traj`: hookload within 1 % of the soft
/// string's for pickup, slackoff and rotating, and the rotating torque the
/// soft string's over √(1 + μ²) within 1 %.
fn check_limp_limit(traj: &dyn wellpath::Trajectory, l: f64, label: &str) {
    let loads = [LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(100.0)];
    check_limp_limit_for(traj, l, label, &loads, 1e-3, &StiffOptions::default());
}

/// [`check_limp_limit`] for the operations `loads`, with `clearance` m of
/// radial clearance, solved with `options`.
fn check_limp_limit_for(traj: &dyn wellpath::Trajectory, l: f64, label: &str, loads: &[LoadCase], clearance: f64, options: &StiffOptions) {
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT);
    spec.material.youngs_modulus *= 1e-5;
    let string = DrillString::new(vec![spec]).unwrap();
    let hole = Hole::new(vec![HoleSection::open(l, 0.127 + 2.0 * clearance, 0.25)]).unwrap();
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let stiff = StiffStringModel::new(traj, &mesh).unwrap();
    let soft_opts = SoftStringOptions { buckling: false, ..SoftStringOptions::default() };
    for load in loads {
        let soft = soft_string::solve(&mesh, load, &soft_opts).unwrap();
        let r = stiff.solve(load, options).unwrap();
        assert!(r.solver.converged);
        assert!(rel(r.hookload, soft.hookload_n) < 0.01, "{label} {}: stiff {} vs soft {}", load.name, r.hookload, soft.hookload_n);
        if soft.surface_torque_n_m > 1.0 {
            let climbing = soft.surface_torque_n_m / (1.0f64 + 0.25 * 0.25).sqrt();
            // Off bottom nothing is buckled: the climb asked for (the
            // default's, where unbuckled) is the climb everywhere, no fallback.
            assert_eq!(r.solver.wall_climbing, options.wall_climbing);
            assert!(rel(r.surface_torque, climbing) < 0.01, "{label} {}: torque {} vs {climbing}", load.name, r.surface_torque);
            // Without the climb the normal force is the whole lateral load:
            // the soft string's torque.
            let plain = stiff.solve(load, &StiffOptions { wall_climbing: WallClimbing::Nowhere, ..*options }).unwrap();
            assert_eq!(plain.solver.wall_climbing, WallClimbing::Nowhere);
            assert!(
                rel(plain.surface_torque, soft.surface_torque_n_m) < 0.01,
                "{label} {}: torque without the climb {} vs soft {}",
                load.name,
                plain.surface_torque,
                soft.surface_torque_n_m
            );
        }
    }
}

#[test]
fn limp_pipe_follows_the_soft_string_on_random_3d_wells() {
    // Five random 3-D wells (seeded: kick-off 200–600 m, then four legs of
    // 300–500 m with inclination 0–70° and any azimuth, doglegs as they
    // fall, up to about 20°/30 m), the limp-pipe limit of the test below on
    // each.
    let mut seed: u64 = 0x5eed_2026;
    let mut next = move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for well in 0..5 {
        let mut rows = vec![(0.0, 0.0, 0.0)];
        let mut md = 200.0 + 400.0 * next();
        rows.push((md, 0.0, 0.0));
        for _ in 0..4 {
            md += 300.0 + 200.0 * next();
            rows.push((md, 70.0 * next(), 360.0 * next()));
        }
        let traj = MinCurve::new(&survey(&rows));
        check_limp_limit(&traj, md, &format!("well {well}"));
    }
}

#[test]
fn limp_pipe_follows_the_soft_string_on_the_extended_reach_wells() {
    // The limp-pipe limit, bit at 23,000 ft, pick-up and rotating off
    // bottom, on the seed-001 plan (1 mm of clearance, as above) and on the
    // embedded example's tortuous well. There the random tortuosity turns
    // the hole by about 0.4° every 10 ft: arcs whose sagitta is about
    // 2.5 mm, so pipe with 1 mm of room cuts their corners (pick-up
    // 18 % below the soft string, which follows the centreline); the limit
    // needs the clearance, and the wall's penetration, far below that
    // sagitta: 1 µm and a penalty 10⁶ times the default (penetration
    // 3·10⁻⁸ m) — measured 0.78 % on pick-up (docs/stiff-string.md).
    // Slackoff is not this limit here: sliding down a 4,300 m lateral
    // compresses the pipe up to about μ w L ≈ 250 kN, and a buckled limp
    // pipe presses with r F²/(4 EI) (Chen–Cheatham), about 10³ times its
    // weight at E × 10⁻⁵ and 1 mm; the short random wells' slackoff meets
    // r F²/(4 EI) ≪ w, this one would not at any clearance the wall resolves.
    let l = 23_000.0 * 0.3048;
    let loads = [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(100.0)];
    check_limp_limit_for(&er::er_plan(100.0 * 0.3048), l, "seed-001 plan", &loads, 1e-3, &StiffOptions::default());
    let stiff_wall = StiffOptions { lateral: LateralOptions { penalty_factor: 1e10, ..LateralOptions::default() }, ..StiffOptions::default() };
    check_limp_limit_for(&er::er_example_well(), l, "embedded example", &loads, 1e-6, &stiff_wall);
}

#[test]
fn limp_pipe_in_a_tight_hole_is_the_soft_string() {
    // A 3-D well (build, turn, drop); 5-in pipe with E scaled by 10⁻⁵ (so EI
    // no longer matters) in a hole 2 mm wider than the pipe: the beam lies on
    // the wall with the hole's curvature and its wall forces are the soft
    // string's. Hookload (pickup, slackoff, rotating) within 1 %. Rotating,
    // the beam climbs the wall until friction balances the lateral load L:
    // N + μN (tangential) = L gives N = L / √(1 + μ²), so the torque is the
    // soft string's (which takes N = L) over √(1 + μ²), within 1 %
    // (docs/stiff-string.md).
    let traj =
        MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (400.0, 0.0, 0.0), (900.0, 40.0, 30.0), (1400.0, 55.0, 80.0), (1800.0, 45.0, 100.0), (2200.0, 45.0, 100.0)]));
    check_limp_limit(&traj, 2200.0, "3-D well");
}

#[test]
fn the_beam_turns_with_a_tortuous_hole() {
    // A tortuous 600 m of hole (stations every 10 ft, inclination 30° and
    // azimuth 0° each perturbed by up to ±0.4° at every station, seeded)
    // and jointed pipe (tool joints 0.5 m long every 9.4 m). The beam keeps
    // every survey station as a node but those within 5 cm of a tool
    // joint's end (a closer node of the even division or a joint's centre
    // gives way to the station), and its
    // elements turn with the hole: Σ |κ_e| L_e is the survey's total
    // dogleg within 5·10⁻⁴. An element over a dropped station takes the arc
    // joining its end tangents (∫ κ ds = t₂ − t₁: the element's whole
    // turn); measured 2.1·10⁻⁴ (the turn a chord cuts off at each dropped
    // station). With the mean of the two arcs' end curvatures instead it
    // was 6.7·10⁻⁴, and 1.2 % when stations next to mesh nodes were dropped.
    let mut seed: u64 = 0x7047_2026;
    let mut wiggle = move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        0.8 * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
    };
    let mut rows = vec![(0.0, 30.0, 0.0)];
    while rows.len() < 197 {
        let md = rows.len() as f64 * 3.048;
        rows.push((md, 30.0 + wiggle(), wiggle()));
    }
    let traj = MinCurve::new(&survey(&rows));
    let stations = wellpath::Trajectory::breakpoints(&traj);
    let l = stations[stations.len() - 1];
    let turn: f64 = rows
        .windows(2)
        .map(|w| {
            let t = |&(_, i, a): &(f64, f64, f64)| wellpath::Vec3::from_inc_azi(i.to_radians(), a.to_radians());
            wellpath::min_curve::dogleg_between(t(&w[0]), t(&w[1]))
        })
        .sum();
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT);
    spec.joint_length = Some(9.4);
    spec.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    let string = DrillString::new(vec![spec]).unwrap();
    let mesh = Mesh::build(&traj, &string, &open_hole(l, 0.25), &Fluid::uniform(1198.0), l, &MeshOptions::default()).unwrap();
    let model = StiffStringModel::new(&traj, &mesh).unwrap();
    let n = model.node_md().len();
    let problem = model.lateral_problem(&vec![0.0; n], &vec![0.0; n]);
    let mds = model.node_md();
    let dropped: Vec<f64> = stations.iter().copied().filter(|&s| mds.iter().all(|&m| (m - s).abs() > 1e-9)).collect();
    assert!(dropped.len() >= 3, "{} stations without a node: the test needs some", dropped.len());
    let connections: Vec<f64> = mesh.elements.windows(2).zip(&mesh.nodes[1..]).filter(|(p, _)| p[0].joint != p[1].joint).map(|(_, n)| n.md).collect();
    for s in &dropped {
        assert!(
            connections.iter().any(|c| ((s - c).abs() - 0.25).abs() < 0.05 || (s - c).abs() < 0.05),
            "station at {s} m dropped away from any tool joint's ends and centre"
        );
    }
    let dropped = dropped.len();
    let beam_turn: f64 = problem.elements.iter().map(|e| e.curvature[0].hypot(e.curvature[1]) * e.length).sum();
    assert!(rel(beam_turn, turn) < 5e-4, "beam turns {beam_turn} rad, the hole {turn} rad ({dropped} stations dropped)");
}

#[test]
fn per_joint_wall_force_converges_with_the_mesh() {
    // Jointed 5-in pipe (6.625-in tool joints) picked up through a 3°/30 m
    // build to 60° and a 1,000 m tangent: the wall force on each tool joint
    // (its two end nodes) changes by less than 2 % between a 1 m and a 0.5 m
    // mesh.
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (500.0, 0.0, 0.0), (1100.0, 60.0, 0.0), (2100.0, 60.0, 0.0)]));
    let l = 2100.0;
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT);
    spec.joint_length = Some(9.4);
    spec.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    let string = DrillString::new(vec![spec]).unwrap();
    let (hole, fluid) = (open_hole(l, 0.25), Fluid::uniform(1198.0));
    let per_joint = |step: f64| -> Vec<(f64, f64)> {
        let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
        let r = StiffStringModel::new(&traj, &mesh).unwrap().solve(&LoadCase::trip_out(0.3), &StiffOptions::default()).unwrap();
        assert!(r.solver.converged);
        // Connections: where the joint number changes.
        let connections: Vec<f64> = mesh.elements.windows(2).zip(&mesh.nodes[1..]).filter(|(p, _)| p[0].joint != p[1].joint).map(|(_, n)| n.md).collect();
        connections.iter().map(|&c| (c, r.nodes.iter().filter(|n| (n.md - c).abs() <= 0.26).map(|n| n.wall_force).sum())).collect()
    };
    let (coarse, fine) = (per_joint(1.0), per_joint(0.5));
    assert_eq!(coarse.len(), fine.len());
    let largest = coarse.iter().map(|j| j.1).fold(0.0, f64::max);
    let (mut compared, mut worst) = (0, 0.0f64);
    for (a, b) in coarse.iter().zip(&fine) {
        assert!((a.0 - b.0).abs() < 1e-6);
        // Joints carrying a real load (the vertical part carries next to none).
        if a.1 > 0.05 * largest {
            assert!((a.1 - b.1).abs() < 0.02 * a.1, "joint at {:.1} m: {} N (1 m) vs {} N (0.5 m)", a.0, a.1, b.1);
            worst = worst.max((a.1 - b.1).abs() / a.1);
            compared += 1;
        }
    }
    eprintln!("{compared} joints compared, largest change {worst:.2e}");
    assert!(compared > 100, "{compared} joints compared");
}

#[test]
fn time_integration_and_direct_newton_agree() {
    // Seed 000's route (damped dynamics from rest until the kinetic energy is
    // below 10⁻⁸ J; seed 000's own 0.01 J stops the rotating pipe's climb
    // early, 8 % off on torque here) and the direct Newton route on one discretisation:
    // jointed 5-in pipe (6.625-in tool joints) through a 3°/30 m build to
    // 60°, a 600 m tangent and a 2°/30 m drop-turn, picked up, rotated off
    // bottom and drilled with 100 kN WOB. Hookload and torque within 0.1 %
    // (the issue asks 1 %), per-joint wall force (sum over the tool joint's
    // nodes) within 1 % (the issue: 5 %) on every joint carrying more than
    // 1 % of the largest (measured: hookload 5·10⁻⁶, torque < 10⁻⁵, joints
    // 0.02, 0.13, 0.01 %; at 10⁻⁴ J they were 1.2, 3.6, 1.6 %).
    let (traj, string, hole, fluid) = jointed_test_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 1900.0, &MeshOptions::default()).unwrap();
    let loads = [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(120.0), LoadCase::rotary_drilling(100e3, 5e3, 120.0, 0.005)];
    routes_agree(&traj, &mesh, &loads, 150);
}

#[path = "common/er.rs"]
mod er;

#[test]
fn time_integration_and_direct_newton_agree_on_the_extended_reach_well() {
    // The same on the seed-001 extended-reach well (bit at 22,840 ft, its
    // planned trajectory and Table 1 string, 1 m mesh: 7,000 m, about
    // 8,000 nodes), picked up, rotated off bottom and drilled with 100 kN
    // (slacking off, the string locks at that depth). Same tolerances
    // (measured: hookload 1.1·10⁻⁵, torque < 10⁻⁵, joints 0.05, 0.02,
    // 0.04 % over 194, 93 and 62 joints). The mesh without extra nodes at
    // the joints' ends (the next test has them).
    let (traj, string, hole, fluid) = er::er_well();
    let bit = 22_840.0 * wellpath::units::FT;
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions { step: 1.0, joint_nodes: false }).unwrap();
    let loads = [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(120.0), LoadCase::rotary_drilling(100e3, 10e3, 120.0, 0.005)];
    routes_agree(&traj, &mesh, &loads, 60);
}

#[test]
fn time_integration_and_direct_newton_agree_on_the_tortuous_example() {
    // The embedded example's well (`examples/er-well.toml`: the seed-001
    // plan with random 10-ft tortuosity from 5,000 to 8,000 ft and 10,000
    // to 12,000 ft), the Table 1 string, bit at 22,840 ft, the case's 1 m
    // mesh with nodes at the tool joints' ends: picked up and rotated off
    // bottom. Same tolerances (measured: hookload 1.3·10⁻⁵ and < 10⁻⁶,
    // torque < 10⁻⁵, joints within 0.17 and 0.01 % on the 164 and 100
    // joints above 1 % of the largest; 583 and 679 time steps). Until the
    // steps' Newton solves backtracked, no step settled here (two tool
    // joints traded contact at every iteration).
    let (_, string, hole, fluid) = er::er_well();
    let traj = er::er_example_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 22_840.0 * wellpath::units::FT, &MeshOptions::default()).unwrap();
    let loads = [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(120.0)];
    routes_agree(&traj, &mesh, &loads, 100);
}

/// The tool joints of `mesh`: each connection's MD (where the joint number
/// changes inside a component with tool joints) and the joint's
/// half-length, m.
fn tool_joints(mesh: &Mesh) -> Vec<(f64, f64)> {
    mesh.elements
        .windows(2)
        .zip(&mesh.nodes[1..])
        .filter(|(p, _)| p[0].component == p[1].component && p[0].joint != p[1].joint)
        .filter_map(|(p, n)| mesh.components[p[0].component].spec.tool_joint.map(|tj| (n.md, tj.length / 2.0)))
        .collect()
}

/// Both routes on `mesh` for each of `loads`: hookload and torque within
/// 0.1 %, per-joint wall force (the sum over the tool joint's nodes: those
/// within its half-length and 1 cm of its connection) within 1 % on every
/// joint carrying more than 1 % of the largest, at least `joints` such
/// joints. (Until 2026-12-24 the window was 0.26 m, the test well's tool
/// joints' half-length: on the Table 1 string's 0.53 m joints it held only
/// the joint's centre node.)
fn routes_agree(traj: &MinCurve, mesh: &Mesh, loads: &[LoadCase], joints: usize) {
    let model = StiffStringModel::new(traj, mesh).unwrap();
    // Each joint's nodes: within its half-length (and 1 cm).
    let connections: Vec<(f64, f64)> = tool_joints(mesh).into_iter().map(|(c, half)| (c, half + 0.01)).collect();
    let per_joint = |r: &StiffResult| -> Vec<f64> {
        connections.iter().map(|&(c, half)| r.nodes.iter().filter(|n| (n.md - c).abs() <= half).map(|n| n.wall_force).sum()).collect()
    };
    for load in loads {
        let direct = model.solve(load, &StiffOptions::default()).unwrap();
        // The outer fixed point to 10⁻⁴ of the string's weight: the dynamic
        // route stops at rest (10⁻⁸ J), not at a residual.
        let timed =
            model.solve_by(load, &StiffOptions { tolerance: 1e-4, ..StiffOptions::default() }, Route::TimeIntegration(DynamicOptions::default())).unwrap();
        assert!(timed.solver.time_steps > 0);
        eprintln!(
            "{}: hookload {:.0} (time, {} steps) vs {:.0} (Newton), torque {:.0} vs {:.0}",
            load.name, timed.hookload, timed.solver.time_steps, direct.hookload, timed.surface_torque, direct.surface_torque
        );
        assert!(rel(timed.hookload, direct.hookload) < 1e-3, "{}: hookload {} (time) vs {} (Newton)", load.name, timed.hookload, direct.hookload);
        if direct.surface_torque > 1.0 {
            assert!(rel(timed.surface_torque, direct.surface_torque) < 1e-3, "{}: torque {} vs {}", load.name, timed.surface_torque, direct.surface_torque);
        }
        let (a, b) = (per_joint(&direct), per_joint(&timed));
        let largest = a.iter().copied().fold(0.0, f64::max);
        let mut compared = 0;
        let mut worst = 0.0f64;
        for (((c, _), fa), fb) in connections.iter().zip(&a).zip(&b) {
            if *fa > 0.01 * largest {
                assert!((fa - fb).abs() < 0.01 * fa, "{}: joint at {c:.1} m: {fa} N (Newton) vs {fb} N (time)", load.name);
                worst = worst.max((fa - fb).abs() / fa);
                compared += 1;
            }
        }
        eprintln!("{}: {compared} joints compared, largest difference {:.2} %", load.name, 100.0 * worst);
        assert!(compared >= joints, "{}: {compared} joints compared", load.name);
    }
}

/// The whole-model BHA tests' case: a frictionless 8.5-in hole turning
/// horizontal at 900 m to 1,200 m (the bit's depth), mud of 1,198 kg/m³,
/// 6.5 × 2.8125-in collars and 5-in pipe, mesh 0.1 m.
struct HorizontalBha {
    traj: MinCurve,
    hole: Hole,
    fluid: Fluid,
    /// Bit depth, m.
    l: f64,
    /// The collars' radial clearance, m.
    c: f64,
}

impl HorizontalBha {
    fn new() -> Self {
        let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (600.0, 0.0, 0.0), (900.0, 90.0, 0.0), (1200.0, 90.0, 0.0)]));
        let hole = Hole::new(vec![HoleSection::open(1200.0, 8.5 * 0.0254, 0.0)]).unwrap();
        HorizontalBha { traj, hole, fluid: Fluid::uniform(1198.0), l: 1200.0, c: (8.5 - 6.5) * 0.0254 / 2.0 }
    }
    fn collar(&self, kind: ComponentKind, length: f64) -> ComponentSpec {
        ComponentSpec::pipe(kind, "DC", 6.5 * 0.0254, 2.8125 * 0.0254, length, 1500.0)
    }
    fn pipe(&self) -> ComponentSpec {
        ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, 1000.0, DP_WEIGHT)
    }
    fn mesh(&self, components: Vec<ComponentSpec>) -> Mesh {
        let string = DrillString::new(components).unwrap();
        Mesh::build(&self.traj, &string, &self.hole, &self.fluid, self.l, &MeshOptions { step: 0.1, ..MeshOptions::default() }).unwrap()
    }
}

#[test]
fn whole_model_bha_follows_the_beam_closed_forms() {
    // The case path (components → mesh → beam): a horizontal hole, 8.5 in,
    // frictionless (so the compression is the WOB all along the horizontal
    // BHA), 6.5 × 2.8125-in collars above the bit, 5-in pipe above them,
    // mesh 0.1 m. (1) Slick: the bit's side force and the tangency length
    // follow Lubinski–Woods with q the collar's buoyed weight, WOB 0–100 kN,
    // within 2 % (measured: side force 2·10⁻⁵, tangency 1.1 %, the mesh's
    // 0.1 m), below a 0.3 m gauge bit built as a component: the bit
    // touches at its face, so it stays a moment-free pin (with its body's
    // nodes at the gauge clearance it clamped the collar: the first contact
    // 0.1 m above the bit instead of at the tangency). A gauge stabiliser:
    // the next test.
    let bha = HorizontalBha::new();
    let (traj, c) = (&bha.traj, bha.c);
    let bit = ComponentSpec::pipe(ComponentKind::Bit, "gauge bit", 8.5 * 0.0254, 2.8125 * 0.0254, 0.3, 1500.0);
    let mesh = bha.mesh(vec![bit, bha.collar(ComponentKind::DrillCollar, 199.7), bha.pipe()]);
    // The collar's section (the last element is the bit's).
    let collar = mesh.elements.iter().rev().find(|e| mesh.components[e.component].spec.kind == ComponentKind::DrillCollar).unwrap();
    let (ei, q) = (collar.ei, collar.w_buoyed);
    let model = StiffStringModel::new(traj, &mesh).unwrap();
    for wob in [0.0, 50e3, 100e3] {
        let load = LoadCase::rotary_drilling(wob, 0.0, 60.0, 0.001);
        let r = model.solve(&load, &StiffOptions::default()).unwrap();
        let (l_ref, r_ref) = common::bha::lubinski_woods(ei, q, c, wob);
        // Tangency: the deepest node on the wall above the bit.
        let bit = r.nodes.last().unwrap().md;
        let touching = r.nodes.iter().rev().skip(1).find(|n| n.in_contact).unwrap();
        assert!(rel(bit - touching.md, l_ref) < 0.02, "WOB {wob}: tangency {} m vs {l_ref} m", bit - touching.md);
        assert!(rel(r.bit_side_force, r_ref) < 0.02, "WOB {wob}: bit side force {} N vs {r_ref} N", r.bit_side_force);
    }
}

#[test]
fn whole_model_gauge_stabiliser_follows_the_two_span_beam() {
    // The case path again, the same frictionless horizontal hole and
    // collars (so the compression is the WOB all along the BHA), WOB 0, 75
    // and 150 kN, with a gauge stabiliser built as a component (1.5 m, the
    // collar's section, 8.5-in blades) centred 3 m and 9 m above the bit.
    // Its blades pin the collar at their centre (`StiffStringModel::new`):
    // bit and stabiliser side forces within 3 % of the two-span
    // beam-column (`common::bha::stabilised_collar`, derived in
    // `stiff-string.md`; measured ≤ 3·10⁻⁵ at every WOB). The WOB moves the
    // stabiliser's force by −2.9 % (3 m) and −2.7 % (9 m) at 150 kN.
    // Blades at zero clearance along their length clamped the collar
    // instead (±M/0.1 m, 195 kN each way, on the blades' two nodes).
    let bha = HorizontalBha::new();
    let (l, c) = (bha.l, bha.c);
    let stabiliser = ComponentSpec { blade_od: Some(8.5 * 0.0254), ..bha.collar(ComponentKind::Stabilizer, 1.5) };
    for a in [3.0, 9.0] {
        let mesh =
            bha.mesh(vec![bha.collar(ComponentKind::DrillCollar, a - 0.75), stabiliser.clone(), bha.collar(ComponentKind::DrillCollar, 200.0), bha.pipe()]);
        let (ei, q) = (mesh.elements.last().unwrap().ei, mesh.elements.last().unwrap().w_buoyed);
        let model = StiffStringModel::new(&bha.traj, &mesh).unwrap();
        for wob in [0.0, 75e3, 150e3] {
            let r = model.solve(&LoadCase::rotary_drilling(wob, 0.0, 60.0, 0.001), &StiffOptions::default()).unwrap();
            let (bit_ref, stabiliser_ref) = common::bha::stabilised_collar(ei, q, c, a, wob);
            let centre = r.nodes.iter().min_by(|x, y| (x.md - (l - a)).abs().total_cmp(&(y.md - (l - a)).abs())).unwrap();
            assert!((centre.md - (l - a)).abs() < 1e-9, "a node at the blades' centre: nearest {} m", centre.md);
            let blades: f64 = r.nodes.iter().filter(|n| (n.md - (l - a)).abs() <= 0.75).map(|n| n.wall_force).sum();
            eprintln!(
                "stabiliser {a} m above the bit, WOB {wob} N: bit {:.1} N vs {bit_ref:.1}, stabiliser {:.1} N (blades {blades:.1}) vs {stabiliser_ref:.1}",
                r.bit_side_force, centre.wall_force
            );
            assert!(rel(r.bit_side_force, bit_ref.abs()) < 0.03, "stabiliser at {a} m, WOB {wob} N: bit {} N vs {bit_ref} N", r.bit_side_force);
            assert!(
                rel(centre.wall_force, stabiliser_ref.abs()) < 0.03,
                "stabiliser at {a} m, WOB {wob} N: stabiliser {} N vs {stabiliser_ref} N",
                centre.wall_force
            );
            assert!(
                rel(blades, centre.wall_force) < 1e-6,
                "the blades touch at their centre only: {blades} N over the blades, {} N at the centre",
                centre.wall_force
            );
        }
    }
}

#[test]
fn buckled_rotating_pipe_without_a_static_climb_is_solved_without_it() {
    // A near-vertical 1,000 m hole (1° at the bottom), 5-in pipe over 60 m
    // of 6.5-in collars (about 72 kN buoyed), drilling with 150 kN WOB at
    // 120 rpm: the lowest 80 kN of compression sits in the pipe, ten times
    // its buckling load in a vertical hole, and it buckles. Its wall force
    // is its own bending's and turns with it, so the tangential friction of
    // rotating pipe has nothing fixed to balance (the pipe would whirl): no
    // static balance with the climb. The solve falls back to the lateral
    // balance with the climb only where the pipe is not buckled, or without
    // it, and says which; the answer is the one asked for with that choice
    // (to 10⁻⁹ on hookload and torque), and the pipe is buckled (more than
    // ten of its nodes on the wall).
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (300.0, 0.0, 0.0), (1000.0, 1.0, 45.0)]));
    let collar = ComponentSpec::pipe(ComponentKind::DrillCollar, "DC", 0.1651, 0.0714, 60.0, 1428.0);
    let pipe = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, 940.0, DP_WEIGHT);
    let string = DrillString::new(vec![collar, pipe]).unwrap();
    let mesh = Mesh::build(&traj, &string, &open_hole(1000.0, 0.25), &Fluid::uniform(1198.0), 1000.0, &MeshOptions::default()).unwrap();
    let model = StiffStringModel::new(&traj, &mesh).unwrap();
    let load = LoadCase::rotary_drilling(150e3, 3e3, 120.0, 0.005);
    // Asked for the climb everywhere (the default asks for it where
    // unbuckled at once), the solve falls back.
    let everywhere = StiffOptions { wall_climbing: WallClimbing::Everywhere, ..StiffOptions::default() };
    let r = model.solve(&load, &everywhere).unwrap();
    assert!(r.solver.converged && r.solver.wall_climbing != WallClimbing::Everywhere, "{:?}", r.solver);
    let asked = model.solve(&load, &StiffOptions { wall_climbing: r.solver.wall_climbing, ..StiffOptions::default() }).unwrap();
    assert!(rel(r.hookload, asked.hookload) < 1e-9, "{} vs {}", r.hookload, asked.hookload);
    assert!(rel(r.surface_torque, asked.surface_torque) < 1e-9, "{} vs {}", r.surface_torque, asked.surface_torque);
    let touching = r.nodes.iter().filter(|n| n.in_contact && n.md < 800.0).count();
    assert!(touching > 10, "{touching} nodes of the pipe touch the wall");
}

#[test]
fn newton_on_both_balances_meets_the_fixed_point_in_fewer_outer_iterations() {
    // The direct route's two tension updates on one case: Newton on the
    // lateral and axial balances together and the fixed point (march of
    // the last lateral solution's wall forces), both to 10⁻¹⁰ of the
    // string's weight, on the jointed test well (1,900 m, build, tangent,
    // drop-turn) picked up, rotated off bottom, slacked off and drilled.
    // The same hookload and torque within 10⁻⁶ (the lateral solves' own
    // tolerance, 10⁻⁹ of the largest nodal load, leaves each wall force
    // uncertain by about a millinewton: measured up to 5·10⁻⁷); Newton in
    // at most 4 outer iterations and never more than the fixed point.
    use drillstring::beam::TensionUpdate;
    let (traj, string, hole, fluid) = jointed_test_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 1900.0, &MeshOptions::default()).unwrap();
    let model = StiffStringModel::new(&traj, &mesh).unwrap();
    let loads = [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(120.0), LoadCase::trip_in(0.3), LoadCase::rotary_drilling(100e3, 5e3, 120.0, 0.005)];
    for load in &loads {
        let options = |tension_update| StiffOptions { tolerance: 1e-10, tension_update, ..StiffOptions::default() };
        let newton = model.solve(load, &options(TensionUpdate::Newton)).unwrap();
        let fixed = model.solve(load, &options(TensionUpdate::FixedPoint)).unwrap();
        eprintln!(
            "{}: hookload {:.3} vs {:.3} N, torque {:.4} vs {:.4} N·m, outer iterations {} ({} Newton steps) vs {}",
            load.name,
            newton.hookload,
            fixed.hookload,
            newton.surface_torque,
            fixed.surface_torque,
            newton.solver.outer_iterations,
            newton.solver.newton_steps,
            fixed.solver.outer_iterations
        );
        assert!(rel(newton.hookload, fixed.hookload) < 1e-6, "{}: hookload {} vs {}", load.name, newton.hookload, fixed.hookload);
        assert!((newton.surface_torque - fixed.surface_torque).abs() <= 1e-6 * fixed.surface_torque.abs().max(1.0), "{}: torque", load.name);
        assert!(newton.solver.outer_iterations <= 4, "{}: {} outer iterations", load.name, newton.solver.outer_iterations);
        assert!(newton.solver.outer_iterations <= fixed.solver.outer_iterations, "{}", load.name);
        assert_eq!(fixed.solver.newton_steps, 0);
    }
}

#[test]
fn heavy_rotary_drilling_on_the_extended_reach_plan_finds_its_balance() {
    // Seed 001's drilling case on its planned well: 222 kN (50 klbf) WOB,
    // 120 rpm, bit at 22,840 ft. The soft string has the drill pipe
    // buckled over kilometres of the lateral; the direct route found no
    // balance before the non-monotone test of rotating pipe's steps
    // (2026-12-20: with the climb up the wall where the pipe is not
    // buckled, 5 s release). Converged, the hookload within 1 % of the soft
    // string's (rotating pipe drags little: it is the weight less the WOB;
    // measured −0.2 %; the torque 44.4 kN·m against the soft 41.4, the
    // buckled pipe pressing harder).
    let (traj, string, hole, fluid) = er::er_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 22_840.0 * 0.3048, &MeshOptions::default()).unwrap();
    let load = LoadCase::rotary_drilling(222e3, 6.8e3, 120.0, 0.005);
    let soft = soft_string::solve(&mesh, &load, &SoftStringOptions::default()).unwrap();
    let r = StiffStringModel::new(&traj, &mesh).unwrap().solve(&load, &StiffOptions::default()).unwrap();
    assert!(r.solver.converged);
    assert!(rel(r.hookload, soft.hookload_n) < 0.01, "stiff {} vs soft {}", r.hookload, soft.hookload_n);
    assert!(r.surface_torque.is_finite() && r.surface_torque > 0.0, "torque {}", r.surface_torque);
}

#[test]
fn stiff_solution_reports_where_its_own_shape_is_buckled() {
    // The embedded example (its tortuous well, the Table 1 string, bit at
    // 22,840 ft, the case's mesh). Rotary drilling with 50 klbf compresses
    // the lateral past Dawson–Paslay's load (about −222 kN against 172 kN):
    // the beam's own shape is buckled there (`beam::buckled`: the pipe's
    // direction round the hole swings about its load's side by 20° or more
    // over a pitch), over at least 3,000 m, and it covers at least 95 % of
    // the length the soft string's criteria call buckled under the same
    // load (measured: 4,867 m, 99.3 % of the soft string's 3,668 m; the
    // stiff string's extra length is in the tortuous zone and the drop
    // above the lateral). Rotating off bottom nothing is buckled (the
    // pipe's mild compression in the tortuous zones is below half the
    // onset: bridging doglegs is not buckling).
    let (_, string, hole, fluid) = er::er_well();
    let traj = er::er_example_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 22_840.0 * wellpath::units::FT, &MeshOptions::default()).unwrap();
    let model = StiffStringModel::new(&traj, &mesh).unwrap();
    let rotating = model.solve(&LoadCase::rotate_off_bottom(120.0), &StiffOptions::default()).unwrap();
    assert!(rotating.buckled.is_empty(), "{:?}", rotating.buckled);
    let drilling = LoadCase::rotary_drilling(50.0 * 4_448.221_615_260_5, 0.0, 120.0, 0.005);
    let stiff = model.solve(&drilling, &StiffOptions::default()).unwrap();
    let soft = soft_string::solve(&mesh, &drilling, &SoftStringOptions::default()).unwrap();
    let length = |runs: &[BuckledInterval]| runs.iter().map(|b| b.bottom_md - b.top_md).sum::<f64>();
    let covered: f64 =
        soft.buckled.iter().map(|s| stiff.buckled.iter().map(|b| (s.bottom_md.min(b.bottom_md) - s.top_md.max(b.top_md)).max(0.0)).sum::<f64>()).sum();
    eprintln!(
        "buckled: stiff {:.0} m in {} intervals, soft {:.0} m, covered {:.0} m",
        length(&stiff.buckled),
        stiff.buckled.len(),
        length(&soft.buckled),
        covered
    );
    assert!(length(&stiff.buckled) >= 3000.0, "{:.0} m", length(&stiff.buckled));
    assert!(covered >= 0.95 * length(&soft.buckled), "{covered:.0} of {:.0} m", length(&soft.buckled));
}

/// `l` m of plain 5-in drill pipe in a straight vertical 8.5-in open hole
/// with friction `mu`, mud 1,198 kg/m³, the bit at the bottom: its stiff
/// model, its EI (N·m²) and Lubinski's critical load 1.94 (EI w²)^⅓ (N) of
/// its buoyed weight w.
fn plain_pipe_in_a_vertical_hole(l: f64, mu: f64) -> (StiffStringModel, f64, f64) {
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (l, 0.0, 0.0)]));
    let string = DrillString::new(vec![ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT)]).unwrap();
    let mesh = Mesh::build(&traj, &string, &open_hole(l, mu), &Fluid::uniform(1198.0), l, &MeshOptions::default()).unwrap();
    let (ei, w) = (mesh.elements[0].ei, mesh.elements[0].w_buoyed);
    (StiffStringModel::new(&traj, &mesh).unwrap(), ei, 1.94 * (ei * w * w).cbrt())
}

#[test]
fn pipe_in_a_vertical_hole_buckles_from_lubinskis_load() {
    // A straight vertical hole has no load across it: compressed pipe on
    // the axis is a balance, unstable past Lubinski's critical load
    // 1.94 (EI w²)^⅓ (seed 003, Eq. 34) — the beam must leave it through
    // its seeded imperfection (the guess winds unloaded compressed pipe
    // round the wall). 1,000 m of plain 5-in pipe, 8.5-in frictionless
    // hole, sliding on bottom. (1) 0.9 of that load: the pipe keeps to
    // the axis; 1.1 of it: it touches the wall (buckling begins within
    // 10 %; measured between 1.00 and 1.05). (2) 10 and 20 times it: the
    // lower pipe is helical by its own shape, and its mean wall force over
    // 40–140 m above the bit follows Mitchell's r F²/(4EI) within 5 %
    // (measured 0.990 of it at both), its contact angle, read from north
    // where there is no high side, round every quadrant.
    let l = 1000.0;
    let (model, ei, lubinski) = plain_pipe_in_a_vertical_hole(l, 0.0);
    let r = (0.2159 - 0.127) / 2.0;
    let solve = |share: f64| model.solve(&LoadCase::slide_drilling(share * lubinski, 0.0, 0.001), &StiffOptions::default()).unwrap();
    let contacts = |res: &StiffResult| res.nodes.iter().filter(|n| n.in_contact).count();
    assert_eq!(contacts(&solve(0.9)), 0, "below Lubinski's load the pipe keeps to the axis");
    assert!(contacts(&solve(1.1)) > 0, "past Lubinski's load the pipe buckles onto the wall");
    for share in [10.0, 20.0] {
        let res = solve(share);
        let bottom = res.buckled.last().unwrap();
        assert!(bottom.state == BucklingState::Helical && bottom.bottom_md > l - 40.0 && bottom.top_md < l - 140.0, "{:?}", res.buckled);
        let window: Vec<_> = res.nodes.iter().filter(|n| n.md > l - 140.0 && n.md < l - 40.0).collect();
        let mean_force = window.iter().map(|n| n.wall_force).sum::<f64>() / 100.0;
        let mitchell = window.iter().map(|n| r * n.effective_tension.powi(2) / (4.0 * ei)).sum::<f64>() / window.len() as f64;
        // No high side here: the contact angle is read from north, and
        // the helix passes through every quadrant of it.
        let quadrants: std::collections::BTreeSet<i64> = window.iter().filter(|n| n.in_contact).map(|n| (n.contact_angle_deg / 90.0).floor() as i64).collect();
        assert_eq!(quadrants.into_iter().collect::<Vec<_>>(), vec![0, 1, 2, 3], "{share} × Lubinski: contact angles");
        assert!(rel(mean_force, mitchell) < 0.05, "{share} × Lubinski: mean wall force {mean_force} N/m vs r F²/(4EI) {mitchell} N/m");
    }
}

#[test]
fn rotating_pipe_buckled_in_a_vertical_hole_has_nothing_to_climb_against() {
    // Rotating pipe climbs the wall until the friction's tangential push
    // μ F balances the load across the hole that holds it to one side. A
    // straight vertical hole has none (no weight across it, no bend): the
    // helically buckled pipe presses by its own bending, which turns with
    // the contact, so a climb there has nothing fixed to balance it and no
    // static balance exists with it. 1,000 m of plain 5-in pipe, vertical
    // 8.5-in hole, friction 0.25, rotary drilling at 10 × Lubinski's load:
    // the solve goes through at its first attempt (the climb asked for
    // everywhere, no fallback: 25 Newton steps and 40 on the coarse beam;
    // until 2026-12-22 the climb was kept in the vertical hole, that
    // attempt failed after 1,200 steps and the one with the climb where
    // unbuckled went through, 1,252 steps in all), the pipe on the wall,
    // and its answer is the one without the climb to 10⁻⁹ (the same
    // balance).
    let (model, _, lubinski) = plain_pipe_in_a_vertical_hole(1000.0, 0.25);
    let load = LoadCase::rotary_drilling(10.0 * lubinski, 2000.0, 100.0, 0.005);
    let everywhere = StiffOptions { wall_climbing: WallClimbing::Everywhere, ..StiffOptions::default() };
    let climbing = model.solve(&load, &everywhere).unwrap();
    assert_eq!(climbing.solver.wall_climbing, WallClimbing::Everywhere, "{:?}", climbing.solver);
    assert!(climbing.nodes.iter().filter(|n| n.in_contact).count() > 50, "the buckled pipe lies on the wall");
    assert!(climbing.surface_torque > 2000.0 * 1.01, "the wall's friction adds torque: {} N·m", climbing.surface_torque);
    let plain = model.solve(&load, &StiffOptions { wall_climbing: WallClimbing::Nowhere, ..StiffOptions::default() }).unwrap();
    assert!(rel(climbing.hookload, plain.hookload) < 1e-9, "hookload {} vs {} N", climbing.hookload, plain.hookload);
    assert!(rel(climbing.surface_torque, plain.surface_torque) < 1e-9, "torque {} vs {} N·m", climbing.surface_torque, plain.surface_torque);
}

#[test]
fn stiff_stresses_come_from_the_beams_own_bending() {
    // Plain 5-in pipe (no tool joints) picked up through a 3°/30 m build
    // (300–900 m, then a 60° tangent to 1,500 m), mud 1,198 kg/m³, friction
    // 0.25, mesh 1 m. In the build's middle (500–700 m) the pipe lies on
    // the wall with the hole's curvature, so the beam's own bending stress
    // is E κ OD/2 (within 1.5 %; measured 0.93 % at worst: the nodes carry
    // the contact, and a node's moment keeps the q h²/12 of its 1 m
    // elements' load, q = T κ − w sin θ, beside EI κ); the true force is
    // the effective tension less the pressure-area term
    // π/4 (p_o OD² − p_i ID²) (10⁻⁹: the same closed form); the wall force
    // per length is the soft string's |T κ − w sin θ| (2 %; measured
    // 0.75 %) and von Mises the soft string's at the same MD (2 %; measured
    // 0.14 %: the soft string's pipe has no joints to magnify its bending).
    let l = 1500.0;
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (300.0, 0.0, 0.0), (900.0, 60.0, 0.0), (l, 60.0, 0.0)]));
    let string = DrillString::new(vec![ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT)]).unwrap();
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(&traj, &string, &open_hole(l, 0.25), &fluid, l, &MeshOptions::default()).unwrap();
    let load = LoadCase::trip_out(0.3);
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap().solve(&load, &StiffOptions::default()).unwrap();
    let soft = soft_string::solve(&mesh, &load, &SoftStringOptions { buckling: false, ..SoftStringOptions::default() }).unwrap();
    let (od, id) = (0.127, 0.108_61);
    let e_modulus = string.components()[0].spec.material.youngs_modulus;
    let kappa = 3f64.to_radians() / 30.0;
    let mut checked = 0;
    for n in stiff.nodes.iter().filter(|n| n.md > 500.0 && n.md < 700.0) {
        let k = soft.nodes.partition_point(|s| s.md < n.md - 1e-9);
        let s = &soft.nodes[k];
        assert!((s.md - n.md).abs() < 1e-6, "the soft string's node at {} m", n.md);
        assert!(rel(n.stress.bending, e_modulus * kappa * od / 2.0) < 0.015, "{} m: bending {} Pa", n.md, n.stress.bending);
        let tvd = wellpath::Trajectory::point_at(&traj, n.md, wellpath::trajectory::Side::Below).unwrap().position.tvd;
        let (p_i, p_o) = (fluid.inside_pressure(tvd), fluid.annulus_pressure(tvd));
        let expected_true = n.effective_tension - std::f64::consts::FRAC_PI_4 * (p_o * od * od - p_i * id * id);
        assert!((n.true_tension - expected_true).abs() < 1e-9 * n.effective_tension.abs(), "{} m: true force {} N", n.md, n.true_tension);
        assert!(
            rel(n.wall_force_per_length, s.wall_force_per_length) < 0.02,
            "{} m: wall force {} vs soft {} N/m",
            n.md,
            n.wall_force_per_length,
            s.wall_force_per_length
        );
        assert!(rel(n.stress.von_mises, s.stress.von_mises) < 0.02, "{} m: von Mises {} vs soft {} Pa", n.md, n.stress.von_mises, s.stress.von_mises);
        assert!(rel(n.stress.safety_factor, string.components()[0].spec.material.yield_strength / n.stress.von_mises) < 1e-12);
        checked += 1;
    }
    assert!(checked > 150, "{checked} nodes checked");
}

#[test]
fn the_beams_nodes_keep_the_tool_joints_and_stations_and_divide_the_rest_evenly() {
    // The embedded example's beam at 22,840 ft on meshes of 1 m and 0.3 m:
    // each tool joint's ends and centre are nodes, so are the survey
    // stations the mesh keeps where the hole's curvature changes (but those
    // within 5 cm of a tool joint's end), and no element is shorter than 5 cm or longer than the step
    // by more than 5 cm (where a station took a division node's place).
    let (_, string, hole, fluid) = er::er_well();
    let traj = er::er_example_well();
    for step in [1.0, 0.3] {
        let mesh = Mesh::build(&traj, &string, &hole, &fluid, 22_840.0 * 0.3048, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
        let mds = StiffStringModel::new(&traj, &mesh).unwrap().node_md();
        let is_node = |m: f64| mds.iter().any(|&x| (x - m).abs() < 1e-9);
        let longest = mds.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let shortest = mds.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        assert!(shortest >= 0.05 - 1e-9 && longest <= step + 0.05 + 1e-9, "step {step}: elements {shortest}–{longest} m");
        let joints = tool_joints(&mesh);
        assert!(joints.len() > 700, "{} tool joints", joints.len());
        for &(c, half) in &joints {
            assert!(is_node(c - half) && is_node(c + half), "step {step}: the tool joint at {c} m lacks an end node");
        }
        let centres = joints.iter().filter(|&&(c, _)| is_node(c)).count();
        // Stations where the hole's curvature changes (those inside one arc
        // of the plan need no node).
        let bends = |b: f64| {
            let side = |s| wellpath::Trajectory::point_at(&traj, b, s).unwrap().curvature;
            (side(wellpath::trajectory::Side::Above) - side(wellpath::trajectory::Side::Below)).norm() > 1e-9
        };
        let all: Vec<f64> = wellpath::Trajectory::breakpoints(&traj).into_iter().filter(|&b| mesh.nodes.iter().any(|n| n.md == b)).collect();
        let stations: Vec<f64> = all.iter().copied().filter(|&b| bends(b)).collect();
        assert!(stations.len() > 400 && all.len() > 2000, "{} of {} stations bend the hole", stations.len(), all.len());
        let near_a_joint_end = |b: f64| joints.iter().any(|&(c, half)| ((b - c).abs() - half).abs() < 0.05);
        let lost: Vec<f64> = stations.iter().copied().filter(|&b| !is_node(b) && !near_a_joint_end(b)).collect();
        assert!(lost.is_empty(), "step {step}: stations without a node: {lost:?}");
        // A station within 5 cm of a tool joint's centre takes its place.
        let taken = joints.iter().filter(|&&(c, _)| !is_node(c) && stations.iter().any(|&b| (b - c).abs() < 0.05)).count();
        assert_eq!(centres + taken, joints.len(), "step {step}: {centres} of {} tool joints' centres are nodes", joints.len());
        eprintln!(
            "step {step}: {} elements, {shortest:.3}–{longest:.3} m; {} of {} stations bend the hole; {} of {} joint centres",
            mds.len() - 1,
            stations.len(),
            all.len(),
            centres,
            joints.len()
        );
    }
}

#[test]
fn per_joint_wall_force_converges_with_the_mesh_on_the_extended_reach_example() {
    // The mesh check on the case it is about: the embedded example's
    // tortuous well and string (`common::er`), bit at 22,840 ft, pick-up
    // and rotating off bottom: each tool joint's wall force (its end nodes)
    // between a 1 m and a 0.5 m mesh, for the joints carrying more than 5 %
    // of the largest.
    let (_, string, hole, fluid) = er::er_well();
    let traj = er::er_example_well();
    let bit = 22_840.0 * 0.3048;
    for load in [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(100.0)] {
        let per_joint = |step: f64| -> Vec<(f64, f64)> {
            let mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
            let r = StiffStringModel::new(&traj, &mesh).unwrap().solve(&load, &StiffOptions::default()).unwrap();
            assert!(r.solver.converged);
            let connections: Vec<(f64, f64)> = tool_joints(&mesh).into_iter().map(|(c, half)| (c, half + 0.01)).collect();
            connections.iter().map(|&(c, half)| (c, r.nodes.iter().filter(|n| (n.md - c).abs() <= half).map(|n| n.wall_force).sum())).collect()
        };
        let (coarse, fine) = (per_joint(1.0), per_joint(0.5));
        assert_eq!(coarse.len(), fine.len());
        let largest = coarse.iter().map(|j| j.1).fold(0.0, f64::max);
        let (mut compared, mut worst) = (0, 0.0f64);
        for (a, b) in coarse.iter().zip(&fine) {
            assert!((a.0 - b.0).abs() < 1e-6);
            if a.1 > 0.05 * largest {
                worst = worst.max((a.1 - b.1).abs() / a.1);
                compared += 1;
            }
        }
        eprintln!("{}: {compared} joints compared, largest change {worst:.2e}", load.name);
        assert!(worst < 0.02, "{}: a joint's wall force changes by {worst:.3} between 1 m and 0.5 m", load.name);
    }
}

#[test]
fn rotary_drilling_torque_is_smooth_in_bit_depth_on_the_extended_reach_example() {
    // The embedded example's tortuous well and string (`common::er`), rotary
    // drilling at 50 klbf and 120 rpm, the bit every 100 ft from 14,500 to
    // 15,000 ft (the lateral's pipe above the BHA buckled), run as its
    // broomstick runs it: friction 0.25/0.30 (cased/open), then 0.30/0.35
    // started from it, each depth's first pair started from the last
    // depth's (one depth chain, `schedule::STIFF_DEPTH_CHAIN`). Buckled pipe's climb up the wall has no static
    // balance; while the default asked for the climb everywhere, whether a
    // point kept it (its solve converged from the warm start) or fell back
    // to the climb where unbuckled was the solver's luck, and the torque
    // at 0.30/0.35 zig-zagged by 4–6 % from one depth to the next (here
    // 35.72, 37.94, 38.16, 38.35, 36.57, 38.94 kN·m: second differences up
    // to 5.3 %). The default now leaves the climb out of buckled pipe at
    // once, and a warm start that fails with the climb is tried again cold
    // before less climb (the first point here had fallen back to no climb
    // at all, 38.17 kN·m): no fallback, and the torque follows the depth
    // (37.59, 37.83, 38.16, 38.33, 38.66, 38.94 kN·m with each depth's
    // first pair cold; 37.59, 37.94, 38.24, 38.46, 38.69, 38.91 chained).
    // Tolerance: each second difference within 1 % of the torque
    // (measured at most 0.19 %, 0.43 % with the first pairs cold); and no
    // point falls back from the default's climb.
    let (_, string, hole, fluid) = er::er_well();
    let traj = er::er_example_well();
    let load = LoadCase::rotary_drilling(50.0 * 4448.22, 5000.0 * 1.355_82, 120.0, 60.0 * 0.3048 / 3600.0);
    let sched = Schedule {
        bit_depths: (0..6).map(|i| (14_500.0 + 100.0 * i as f64) * 0.3048).collect(),
        friction: vec![FrictionOverride { cased: 0.25, open: 0.30 }, FrictionOverride { cased: 0.30, open: 0.35 }],
        operations: vec![load],
    };
    let result = schedule::run_stiff(&traj, &string, &hole, &fluid, &MeshOptions::default(), 0.0, &sched, &|| {}).unwrap();
    assert!(result.failures.is_empty(), "{:?}", result.failures);
    let torques: Vec<f64> = result.points.iter().filter(|p| p.friction == 1).map(|p| p.summary.surface_torque).collect();
    assert_eq!(torques.len(), 6);
    eprintln!("surface torque at 0.30/0.35, kN·m: {:?}", torques.iter().map(|t| t / 1e3).collect::<Vec<_>>());
    for w in torques.windows(3) {
        let second = (w[2] - 2.0 * w[1] + w[0]).abs() / w[1];
        assert!(second < 0.01, "torque {w:?} N·m: second difference {second:.4}");
    }
    assert!(result.reduced_climb.is_empty(), "{:?}", result.reduced_climb);
}

/// The jointed test well's pick-up solved with the bit at 1,800 m, the
/// beam (and its mesh) with the bit 7.3 m deeper, and that shift, m.
fn a_pick_up_and_the_beam_7_3_m_deeper() -> (StiffResult, StiffStringModel, Mesh, f64) {
    let (traj, string, hole, fluid) = jointed_test_well();
    let mo = MeshOptions::default();
    let (shallow, deep) = (1800.0, 1807.3);
    let shallow_mesh = Mesh::build(&traj, &string, &hole, &fluid, shallow, &mo).unwrap();
    let deep_mesh = Mesh::build(&traj, &string, &hole, &fluid, deep, &mo).unwrap();
    let first = StiffStringModel::new(&traj, &shallow_mesh).unwrap().solve(&LoadCase::trip_out(0.3), &StiffOptions::default()).unwrap();
    let model = StiffStringModel::new(&traj, &deep_mesh).unwrap();
    (first, model, deep_mesh, deep - shallow)
}

#[test]
fn another_depths_wall_forces_carried_along_the_string_land_on_its_tool_joints() {
    // The two-route test well's jointed pipe picked up at 1,800 m, its wall
    // forces carried to the beam with the bit 7.3 m deeper (not a whole
    // joint: along the hole the tool joints move by 7.3 m, along the
    // string not at all). Each tool joint of the deeper beam that the
    // shallower string also had at its distance from the bit must carry
    // that joint's force, summed over its nodes: within 1 % on at least
    // 95 % of the joints carrying more than 1 % of the largest (of 148,
    // two are off: those beside the survey stations at 400 and 1,600 m,
    // where the two beams' elements differ, so the force per length is
    // spread over other shares of length). Taken at the same MD instead,
    // the forces would land on pipe bodies.
    let (first, model, deep_mesh, shift) = a_pick_up_and_the_beam_7_3_m_deeper();
    let carried = model.wall_forces_along_the_string(&first);
    let mds = model.node_md();
    assert_eq!(carried.len(), mds.len());
    let largest = first.joints.iter().map(|j| j.1).fold(0.0, f64::max);
    let (mut compared, mut within) = (0, 0);
    for &(c, half) in &tool_joints(&deep_mesh) {
        let Some(&(_, before)) = first.joints.iter().find(|j| (j.0 - (c - shift)).abs() < 1e-6) else { continue };
        if before < 0.01 * largest {
            continue;
        }
        let now: f64 = mds.iter().zip(&carried).filter(|(m, _)| (**m - c).abs() <= half + 0.01).map(|(_, f)| f).sum();
        within += usize::from(rel(now, before) < 0.01);
        compared += 1;
    }
    assert!(compared >= 120, "{compared} joints compared");
    assert!(within as f64 >= 0.95 * compared as f64, "{within} of {compared} joints within 1 %");
    eprintln!("{within} of {compared} joints carry their force at the shallower depth within 1 %");
}

#[test]
fn another_depths_tension_carried_along_the_string_adds_the_pipe_above_without_friction() {
    // The pick-up at 1,800 m above, its tension carried to the beam with
    // the bit 7.3 m deeper (`tension_along_the_string`, the start a
    // lock-up's last iterate gives the next depth): at every node the
    // shallower string also had at its distance from the bit, its tension
    // there (to 10⁻⁹ of the top tension: linear interpolation between
    // nodes that coincide); above, along the 7.3 m added at surface
    // (vertical there), the tension at the first node it reaches plus the
    // weight of the pipe above that node — the
    // rise of the deeper string's own frictionless tension over it (a
    // pick-up with no friction: the buoyed weight below each node), to
    // 10⁻⁹.
    let (first, model, mut deep_mesh, shift) = a_pick_up_and_the_beam_7_3_m_deeper();
    let carried = model.tension_along_the_string(&first);
    let mds = model.node_md();
    assert_eq!(carried.len(), mds.len());
    let top = first.nodes[0].effective_tension;
    let mut matched = 0;
    for (md, t) in mds.iter().zip(&carried) {
        if let Some(q) = first.nodes.iter().find(|q| (q.md - (md - shift)).abs() < 1e-9) {
            assert!((t - q.effective_tension).abs() < 1e-9 * top, "MD {md}: {t} against {} N", q.effective_tension);
            matched += 1;
        }
    }
    assert!(matched as f64 > 0.9 * first.nodes.len() as f64, "{matched} of {} nodes coincide", first.nodes.len());
    for e in &mut deep_mesh.elements {
        (e.mu_axial, e.mu_rotational) = (0.0, 0.0);
    }
    let frictionless = StiffStringModel::new(&jointed_test_well().0, &deep_mesh).unwrap().solve(&LoadCase::trip_out(0.3), &StiffOptions::default()).unwrap();
    // The first node the shallower string reaches, and the pipe above it.
    let reached = mds.partition_point(|&md| md < shift - 1e-9);
    assert!(mds[reached] - shift < 1.0, "a node within a metre below the shallower string's top");
    let added = frictionless.nodes[0].effective_tension - frictionless.nodes[reached].effective_tension;
    assert!(added > 7.0 * 200.0, "the weight of 7.3 m of pipe or more, {added} N");
    assert!((carried[0] - (carried[reached] + added)).abs() < 1e-9 * top, "{} against {} N", carried[0], carried[reached] + added);
}

#[test]
fn a_beam_given_other_friction_factors_is_the_beam_built_with_them() {
    // The jointed test well at 1,800 m, its beam built under 0.2 cased /
    // 0.3 open, then given 0.35 / 0.15 (`with_friction_of`, a schedule's
    // next friction pair on the same geometry): the same nodes' factors as
    // a beam built under 0.35 / 0.15, and the same slackoff and rotating
    // answers, every output of every node to the last bit. Another bit
    // depth's mesh is refused.
    let (traj, string, hole, fluid) = jointed_test_well();
    let mo = MeshOptions::default();
    let mesh_with = |cased: f64, open: f64, bit: f64| {
        let mut mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &mo).unwrap();
        for e in &mut mesh.elements {
            let m = if e.cased { cased } else { open };
            (e.mu_axial, e.mu_rotational) = (m, m);
        }
        mesh
    };
    let first = StiffStringModel::new(&traj, &mesh_with(0.2, 0.3, 1800.0)).unwrap();
    let other = mesh_with(0.35, 0.15, 1800.0);
    let given = first.with_friction_of(&other).unwrap();
    let built = StiffStringModel::new(&traj, &other).unwrap();
    assert_eq!(given.node_mu_rotational(), built.node_mu_rotational());
    assert_ne!(given.node_mu_rotational(), first.node_mu_rotational());
    let options = StiffOptions::default();
    for load in [LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(60.0)] {
        // (Printed, as the end nodes' contact angles are NaN: none.)
        let (a, b) = (given.solve(&load, &options).unwrap(), built.solve(&load, &options).unwrap());
        assert!(format!("{a:?}") == format!("{b:?}"), "{:?}: {} against {} N", load.kind, a.hookload, b.hookload);
    }
    assert!(matches!(first.with_friction_of(&mesh_with(0.35, 0.15, 1500.0)), Err(ModelError::Invalid { .. })));
}
