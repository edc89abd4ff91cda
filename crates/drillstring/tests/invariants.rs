//! Invariants of the soft-string model (issue 3): frictionless operations
//! agree, rotating lies between pickup and slackoff, the velocity split tends
//! to its limits, mesh convergence, and rotation of the whole well.

mod common;
use common::*;
use drillstring::prelude::*;
use wellpath::units::DEG;
use wellpath::{builders, MinCurve, Survey};

/// A 3-D well: build and turn to 70°, hold, with a turn across north.
fn well() -> Survey {
    builders::ProfileBuilder::starting(30.0, 0.0, 340.0 * DEG)
        .unwrap()
        .hold(600.0)
        .unwrap()
        .curve_to(40.0 * DEG, 350.0 * DEG, 3.0 * DEG / 30.0)
        .unwrap()
        .build_turn(450.0, 2.0 * DEG / 30.0, 2.0 * DEG / 30.0)
        .unwrap()
        .hold(1500.0)
        .unwrap()
        .build()
        .unwrap()
}

fn setup() -> (MinCurve, DrillString, Hole, Fluid, f64) {
    let s = well();
    let td = s.md_range().1;
    let string = DrillString::new(vec![
        ComponentSpec::pipe(ComponentKind::DrillCollar, "DC", 0.1651, 0.0714, 150.0, 1330.0),
        ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.1086, td, DP_WEIGHT),
    ])
    .unwrap();
    let hole = Hole::new(vec![HoleSection::cased(1000.0, 0.2244, 0.2), HoleSection::open(td, 0.2159, 0.3)]).unwrap();
    (MinCurve::new(&s), string, hole, Fluid::uniform(1198.0), td)
}

#[test]
fn frictionless_operations_give_one_hookload() {
    let (traj, string, hole, fluid, td) = setup();
    let hole = hole.with_friction(0.0, 0.0);
    let base = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::static_case()).hookload_n;
    for load in
        [LoadCase::trip_out(0.5), LoadCase::trip_in(0.5), LoadCase::rotate_off_bottom(120.0), LoadCase::reaming(60.0, 0.1), LoadCase::back_reaming(60.0, 0.1)]
    {
        let h = run(&traj, &string, &hole, &fluid, td, 1.0, &load).hookload_n;
        assert!(rel(h, base) < 1e-12, "{}: {h} vs {base}", load.name);
    }
}

#[test]
fn rotating_lies_between_pickup_and_slackoff() {
    let (traj, string, hole, fluid, td) = setup();
    let pu = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::trip_out(0.5)).hookload_n;
    let so = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::trip_in(0.5)).hookload_n;
    let rob = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::rotate_off_bottom(120.0)).hookload_n;
    assert!(so < rob && rob < pu, "slackoff {so} < rotating {rob} < pickup {pu}");
}

#[test]
fn velocity_split_limits() {
    let (traj, string, hole, fluid, td) = setup();
    let pu = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::trip_out(0.5));
    let rob = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::rotate_off_bottom(120.0));
    // Fast trip, slow rotation (0.01 rpm at 0.5 m/s): axial share > 0.99999.
    let slow_rot = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::back_reaming(0.01, 0.5));
    assert!(rel(slow_rot.hookload_n, pu.hookload_n) < 1e-6, "{} vs {}", slow_rot.hookload_n, pu.hookload_n);
    // Fast rotation, slow trip (1 mm/h at 120 rpm).
    let slow_trip = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::back_reaming(120.0, 1e-3 / 3600.0));
    assert!(rel(slow_trip.hookload_n, rob.hookload_n) < 1e-6);
    assert!(rel(slow_trip.surface_torque_n_m, rob.surface_torque_n_m) < 1e-6);
    // Back-reaming at comparable speeds: less drag than pickup, less torque than rotating.
    let br = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::back_reaming(60.0, 0.4));
    assert!(br.hookload_n < pu.hookload_n && br.hookload_n > rob.hookload_n);
    assert!(br.surface_torque_n_m < rob.surface_torque_n_m && br.surface_torque_n_m > 0.0);
}

#[test]
fn mesh_convergence_one_metre_to_quarter_metre() {
    let (traj, string, hole, fluid, td) = setup();
    for load in [LoadCase::trip_out(0.5), LoadCase::trip_in(0.5), LoadCase::rotary_drilling(80e3, 5e3, 120.0, 0.005)] {
        let a = run(&traj, &string, &hole, &fluid, td, 1.0, &load);
        let b = run(&traj, &string, &hole, &fluid, td, 0.25, &load);
        println!(
            "mesh 1 m vs 0.25 m, {}: hookload {:.2e}, torque {:.2e}",
            load.name,
            rel(a.hookload_n, b.hookload_n),
            rel(a.surface_torque_n_m, b.surface_torque_n_m)
        );
        assert!(rel(a.hookload_n, b.hookload_n) < 2e-3, "{}: hookload {} vs {}", load.name, a.hookload_n, b.hookload_n);
        if b.surface_torque_n_m > 0.0 {
            assert!(rel(a.surface_torque_n_m, b.surface_torque_n_m) < 2e-3);
        }
    }
}

#[test]
fn azimuth_wrap_matches_rotated_well() {
    // `well()` turns from 340° through north; rotating it by 10° must change nothing.
    let (traj, string, hole, fluid, td) = setup();
    let rotated = MinCurve::new(&well().rotated(10.0 * DEG));
    assert!(
        well().stations().iter().any(|s| s.azi > 350.0 * DEG) && well().stations().iter().any(|s| s.azi < 10.0 * DEG && s.inc > 0.1),
        "the well crosses north"
    );
    for load in [LoadCase::trip_out(0.5), LoadCase::trip_in(0.5), LoadCase::rotate_off_bottom(100.0)] {
        let a = run(&traj, &string, &hole, &fluid, td, 1.0, &load);
        let b = run(&rotated, &string, &hole, &fluid, td, 1.0, &load);
        assert!(rel(a.hookload_n, b.hookload_n) < 1e-9, "{}", load.name);
        assert!((a.surface_torque_n_m - b.surface_torque_n_m).abs() <= 1e-9 * a.surface_torque_n_m.abs().max(1.0));
    }
}

#[test]
fn summaries_marched_together_equal_single_solves() {
    // The schedule marches many cases together; each must equal its own solve.
    let (traj, string, hole, fluid, td) = setup();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, td, &MeshOptions::default()).unwrap();
    let model = SoftStringModel::new(&mesh, &SoftStringOptions::default()).unwrap();
    let fr = drillstring::soft_string::FrictionOverride { cased: 0.15, open: 0.35 };
    let cases = vec![
        (LoadCase::trip_out(0.5), None),
        (LoadCase::trip_in(0.5), Some(fr)),
        (LoadCase::rotary_drilling(400e3, 5e3, 120.0, 0.005), Some(fr)),
        (LoadCase::rotate_off_bottom(90.0), None),
    ];
    let together = model.summaries(&cases).unwrap();
    for ((load, f), s) in cases.iter().zip(&together) {
        let opts = SoftStringOptions { friction: *f, ..SoftStringOptions::default() };
        let single = soft_string::solve(&mesh, load, &opts).unwrap();
        assert!(rel(s.hookload, single.hookload_n) < 1e-12, "{}: {} vs {}", load.name, s.hookload, single.hookload_n);
        assert!((s.surface_torque - single.surface_torque_n_m).abs() <= 1e-9 * single.surface_torque_n_m.abs().max(1.0));
        assert_eq!(s.locked, single.lockup.is_some());
        assert!(rel(s.wob, single.load.wob) < 1e-12 || s.wob == single.load.wob);
    }
}
