//! Regression tests, one per bug found.

mod common;
use common::*;
use drillstring::prelude::*;
use wellpath::{builders, MinCurve, SplineTrajectory};

/// Bug: a string hanging off bottom has F = 0 exactly at the bit, and the
/// sign test `a < 0 && b >= 0` reported a neutral point at the bit for every
/// slackoff; a rotating horizontal section (F ≈ ±10⁻¹⁰ N) reported hundreds.
/// Neutral points now need a sign change between values outside ±1 N.
#[test]
fn no_neutral_point_at_the_bit_or_in_round_off() {
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (500.0, 0.0, 0.0), (800.0, 90.0, 0.0), (2500.0, 90.0, 0.0)]));
    let string = dp_string(2500.0);
    let hole = open_hole(2500.0, 0.2);
    let fluid = Fluid::uniform(1200.0);
    for load in [LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(100.0)] {
        let r = run(&traj, &string, &hole, &fluid, 2500.0, 1.0, &load);
        assert!(r.neutral_points_md.is_empty(), "{}: {:?}", load.name, r.neutral_points_md);
    }
    // A real sign change is still found: drilling with WOB has one neutral point.
    let r = run(&traj, &string, &hole, &fluid, 2500.0, 1.0, &LoadCase::rotary_drilling(50e3, 0.0, 100.0, 0.003));
    assert_eq!(r.neutral_points_md.len(), 1, "{:?}", r.neutral_points_md);
}

/// Bug: `ProfileBuilder` divided a section by the step with `ceil`, and a
/// length that is a multiple of the step up to round-off (1100 m / 10 m =
/// 110.000…01) produced two stations at the same MD, which the survey then
/// rejected as non-increasing.
#[test]
fn builder_sections_at_exact_multiples_of_the_step() {
    let r = 30.0 / 3f64.to_radians();
    let arc = r * std::f64::consts::FRAC_PI_2;
    let s = builders::ProfileBuilder::starting(10.0, std::f64::consts::FRAC_PI_2, 0.0)
        .unwrap()
        .hold(100.0)
        .unwrap()
        .curve_to(0.0, 0.0, 1.0 / r)
        .unwrap()
        .hold_to(100.0 + arc + 200.0)
        .unwrap()
        .build();
    assert!(s.is_ok(), "{s:?}");
}

/// Cross-model agreement: on a smooth build-and-hold well the spline and
/// minimum-curvature trajectories give the same hookloads within 0.5 % and
/// torque within 1 % (the spline rounds the curvature jumps at kick-off and
/// at the end of the build, where F κ enters the wall force: measured 0.55 %).
#[test]
fn spline_and_minimum_curvature_agree_on_a_smooth_well() {
    let survey = builders::build_hold(600.0, 2f64.to_radians() / 30.0, 1.0, 0.7, 3500.0, 30.0).unwrap();
    let (mc, sp) = (MinCurve::new(&survey), SplineTrajectory::new(&survey));
    let string = dp_string(3500.0);
    let hole = open_hole(3500.0, 0.25);
    let fluid = Fluid::uniform(1200.0);
    for load in [LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(100.0)] {
        let a = run(&mc, &string, &hole, &fluid, 3500.0, 1.0, &load);
        let mesh = Mesh::build(&sp, &string, &hole, &fluid, 3500.0, &MeshOptions::default()).unwrap();
        let b = soft_string::solve(&mesh, &load, &SoftStringOptions::default()).unwrap();
        assert!(rel(a.hookload_n, b.hookload_n) < 5e-3, "{}: {} vs {}", load.name, a.hookload_n, b.hookload_n);
        if a.surface_torque_n_m > 0.0 {
            assert!(rel(a.surface_torque_n_m, b.surface_torque_n_m) < 1e-2, "torque {} vs {}", a.surface_torque_n_m, b.surface_torque_n_m);
        }
    }
}

/// Bug: tool-joint nodes were generated for the whole component before the
/// ones above surface were dropped, so a drill-pipe count typed with extra
/// digits (10⁹ joints) allocated gigabytes. Only joints in the hole are made.
#[test]
fn huge_joint_count_does_not_allocate_per_joint() {
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (1000.0, 0.0, 0.0)]));
    let mut dp = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.1086, 9.4 * 1.0e9, DP_WEIGHT);
    dp.joint_length = Some(9.4);
    dp.tool_joint = Some(ToolJoint::new(0.168, 0.07, 0.5));
    let string = DrillString::new(vec![dp]).unwrap();
    let mesh = Mesh::build(&traj, &string, &open_hole(1000.0, 0.2), &Fluid::uniform(1200.0), 1000.0, &MeshOptions::default()).unwrap();
    assert!(mesh.nodes.len() < 1200, "{} nodes", mesh.nodes.len());
    assert!(drillstring::schedule::depths(1e-9, 1000.0).is_err());
}

/// Bug: every survey station was a mesh node, so a survey of 10⁶ stations
/// (a gyro run every few centimetres) made a mesh of 10⁶ elements whatever
/// the step, and `td` did not finish. Stations closer than half a step are
/// no longer nodes: elements over them take the equivalent arc between their
/// end tangents. On an arc surveyed every 0.05 m the results equal those of
/// the same arc surveyed at its ends (10⁻⁹) with the same number of elements.
#[test]
fn dense_surveys_are_resampled_to_the_mesh() {
    let sparse = MinCurve::new(&builders::build_hold(500.0, 3f64.to_radians() / 30.0, 1.4, 0.7, 3000.0, 30.0).unwrap());
    let dense = MinCurve::new(&builders::build_hold(500.0, 3f64.to_radians() / 30.0, 1.4, 0.7, 3000.0, 0.05).unwrap());
    let string = dp_string(3000.0);
    let hole = open_hole(3000.0, 0.25);
    let fluid = Fluid::uniform(1200.0);
    let mesh_of = |t: &MinCurve| Mesh::build(t, &string, &hole, &fluid, 3000.0, &MeshOptions::default()).unwrap();
    let (ms, md) = (mesh_of(&sparse), mesh_of(&dense));
    assert!(md.len() <= ms.len() + 2, "dense survey: {} elements vs {}", md.len(), ms.len());
    for load in [LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(120.0)] {
        let a = soft_string::solve(&ms, &load, &SoftStringOptions::default()).unwrap();
        let b = soft_string::solve(&md, &load, &SoftStringOptions::default()).unwrap();
        assert!(rel(b.hookload_n, a.hookload_n) < 1e-9, "{}: {} vs {}", load.name, b.hookload_n, a.hookload_n);
        assert!((b.surface_torque_n_m - a.surface_torque_n_m).abs() <= 1e-9 * a.surface_torque_n_m.abs().max(1.0));
    }
}
