//! Trip schedules: parallel and serial runs agree exactly, and every point
//! equals a direct solve at its depth (the schedule reuses meshes, node
//! caches and model storage between depths).

mod common;
use common::*;
use drillstring::prelude::*;
use drillstring::schedule::{self, Schedule};
use drillstring::soft_string::FrictionOverride;
use wellpath::{builders, MinCurve};

#[test]
fn schedule_is_deterministic_and_equals_direct_solves() {
    let survey = builders::build_hold(400.0, 3f64.to_radians() / 30.0, 1.2, 0.5, 2500.0, 30.0).unwrap();
    let traj = MinCurve::new(&survey);
    let string = DrillString::new(vec![
        ComponentSpec::pipe(ComponentKind::DrillCollar, "DC", 0.1651, 0.0714, 120.0, 1330.0),
        ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.1086, 2600.0, DP_WEIGHT),
    ])
    .unwrap();
    let hole = Hole::new(vec![HoleSection::cased(900.0, 0.2244, 0.2), HoleSection::open(2500.0, 0.2159, 0.3)]).unwrap();
    let fluid = Fluid::uniform(1150.0);
    let sched = Schedule {
        bit_depths: schedule::depths(97.0, 2500.0).unwrap(),
        friction: vec![FrictionOverride { cased: 0.1, open: 0.2 }, FrictionOverride { cased: 0.3, open: 0.45 }],
        operations: vec![LoadCase::trip_out(0.5), LoadCase::trip_in(0.5), LoadCase::rotary_drilling(120e3, 4e3, 100.0, 0.004)],
    };
    let opts = SoftStringOptions::default();
    let mo = MeshOptions::default();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| schedule::run(&traj, &string, &hole, &fluid, &mo, &opts, &sched, &|| {}).unwrap())
    };
    let serial = run(1);
    let parallel = run(2);
    assert_eq!(serial, parallel, "parallel and serial schedules differ");
    assert_eq!(serial.len(), sched.bit_depths.len() * 2 * 3);
    for p in serial.iter().step_by(7) {
        let mesh = Mesh::build(&traj, &string, &hole, &fluid, p.bit_depth, &mo).unwrap();
        let o = SoftStringOptions { friction: Some(sched.friction[p.friction]), ..opts };
        let direct = soft_string::solve(&mesh, &sched.operations[p.operation], &o).unwrap();
        assert!(rel(p.summary.hookload, direct.hookload_n) < 1e-12, "depth {} op {}", p.bit_depth, p.operation);
        assert_eq!(p.summary.locked, direct.lockup.is_some());
    }
}

#[test]
fn stiff_schedule_takes_a_lock_up_to_every_higher_friction_pair() {
    // Plain 5-in pipe through a 5°/30 m build to horizontal at 500 m, then
    // 1,500 m of lateral; tripped in at 0.3 m/s with friction 0.10/0.10,
    // 0.50/0.60 and 0.60/0.70. The lowest pair moves (a hookload), the
    // middle one locks (drag about 0.6 × 250 N/m × 1,500 m against 130 kN
    // of vertical weight), and the highest is then taken as locked without
    // a solve: a direct solve of it locks too (the premise, that the drag
    // grows with the friction, checked here).
    use drillstring::beam::{Route, StiffOptions, StiffStringModel};
    let survey = builders::build_hold(500.0, 5f64.to_radians() / 30.0, std::f64::consts::FRAC_PI_2, 0.0, 2540.0, 30.0).unwrap();
    let traj = MinCurve::new(&survey);
    let string = dp_string(2540.0);
    let hole = open_hole(2540.0, 0.3);
    let fluid = Fluid::uniform(1150.0);
    let pairs = vec![FrictionOverride { cased: 0.1, open: 0.1 }, FrictionOverride { cased: 0.5, open: 0.6 }, FrictionOverride { cased: 0.6, open: 0.7 }];
    let sched = Schedule { bit_depths: vec![2500.0], friction: pairs.clone(), operations: vec![LoadCase::trip_in(0.3)] };
    let mo = MeshOptions::default();
    let result = schedule::run_stiff(&traj, &string, &hole, &fluid, &mo, 0.0, &sched, &|| {}).unwrap();
    assert!(result.failures.is_empty(), "{:?}", result.failures);
    let locked: Vec<bool> = result.points.iter().map(|p| p.summary.locked).collect();
    assert_eq!(locked, [false, true, true]);
    assert!(result.points[0].summary.hookload > 0.0);
    let mut mesh = Mesh::build(&traj, &string, &hole, &fluid, 2500.0, &mo).unwrap();
    for e in &mut mesh.elements {
        (e.mu_axial, e.mu_rotational) = (0.7, 0.7);
    }
    let model = StiffStringModel::new(&traj, &mesh).unwrap();
    let direct = model.solve_from(&LoadCase::trip_in(0.3), &StiffOptions::default(), Route::Direct, None);
    assert!(matches!(direct, Err(ModelError::Locked { .. })), "{direct:?}");
}

/// The beam of plain 5-in pipe in the build-and-lateral well of the tests
/// below (kicked off at 500 m, 5°/30 m to horizontal, open hole to
/// 2,540 m), the bit at `bit` m, under friction `cased` / `open`.
fn lateral_well_beam(bit: f64, cased: f64, open: f64) -> drillstring::beam::StiffStringModel {
    let survey = builders::build_hold(500.0, 5f64.to_radians() / 30.0, std::f64::consts::FRAC_PI_2, 0.0, 2540.0, 30.0).unwrap();
    let traj = MinCurve::new(&survey);
    let (string, hole, fluid) = (dp_string(2540.0), open_hole(2540.0, 0.3), Fluid::uniform(1150.0));
    let mut mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions::default()).unwrap();
    for e in &mut mesh.elements {
        let m = if e.cased { cased } else { open };
        (e.mu_axial, e.mu_rotational) = (m, m);
    }
    drillstring::beam::StiffStringModel::new(&traj, &mesh).unwrap()
}

#[test]
fn a_balance_under_less_friction_proves_a_lock_up_the_direct_solve_finds() {
    // The well and pipe above, tripped in. The balance under 0.1/0.1 is
    // the neighbour (`StiffStringModel::locked_beyond`): one Newton step
    // for the tension from it, under 0.5/0.6, needs the surface to push —
    // locked, as the direct solve finds; under 0.15/0.15, which moves, the
    // step proves nothing (no false lock-up); rotating pipe's lateral
    // balance holds its friction, so no proof is drawn for it.
    use drillstring::beam::{Route, StiffOptions};
    let model_at = |cased: f64, open: f64| lateral_well_beam(2500.0, cased, open);
    let options = StiffOptions::default();
    let trip_in = LoadCase::trip_in(0.3);
    let neighbour = model_at(0.1, 0.1).solve(&trip_in, &options).unwrap();
    assert!(neighbour.hookload > 0.0);
    let high = model_at(0.5, 0.6);
    let proof = high.locked_beyond(&trip_in, &options, &neighbour);
    assert!(proof.is_some_and(|h| h < 0.0), "{proof:?}");
    let direct = high.solve_from(&trip_in, &options, Route::Direct, None);
    assert!(matches!(direct, Err(ModelError::Locked { .. })), "{direct:?}");
    let low = model_at(0.15, 0.15);
    assert_eq!(low.locked_beyond(&trip_in, &options, &neighbour), None);
    assert!(low.solve(&trip_in, &options).unwrap().hookload > 0.0);
    let rotating = LoadCase::reaming(60.0, 0.3);
    let spun = model_at(0.1, 0.1).solve(&rotating, &options).unwrap();
    assert_eq!(high.locked_beyond(&rotating, &options, &spun), None);
}

#[test]
fn stiff_schedule_chained_depth_to_depth_gives_the_cold_solves_answers() {
    // Plain 5-in pipe, kicked off at 500 m with a 5°/30 m build to
    // horizontal, then the lateral; picked up and rotated off bottom at four bit depths 30 m
    // apart, one chain (each depth's solve started from the last depth's
    // solution, `schedule::STIFF_DEPTH_CHAIN`), under two friction pairs:
    // the second pair's pick-up starts from its own solution at the last
    // depth (its wall forces carried along the string to start the
    // tension), its rotation from the first pair's at the same depth. Pipe
    // in tension has one balance, so every chained point must be the cold
    // solve at its depth (each from the coarse beam, no neighbour) to the
    // outer iteration's tolerance: 10⁻⁶ relative on hookload and torque.
    use drillstring::beam::{Route, StiffOptions, StiffStringModel};
    let survey = builders::build_hold(500.0, 5f64.to_radians() / 30.0, std::f64::consts::FRAC_PI_2, 0.0, 1700.0, 30.0).unwrap();
    let traj = MinCurve::new(&survey);
    let (string, hole, fluid) = (dp_string(1700.0), open_hole(1700.0, 0.3), Fluid::uniform(1150.0));
    let depths = vec![1540.0, 1570.0, 1600.0, 1630.0];
    assert!(depths.len() <= schedule::STIFF_DEPTH_CHAIN, "the depths make one chain");
    let operations = vec![LoadCase::trip_out(0.3), LoadCase::rotate_off_bottom(120.0)];
    let friction = vec![FrictionOverride { cased: 0.2, open: 0.2 }, FrictionOverride { cased: 0.35, open: 0.35 }];
    let sched = Schedule { bit_depths: depths.clone(), friction: friction.clone(), operations: operations.clone() };
    let mo = MeshOptions::default();
    let chained = schedule::run_stiff(&traj, &string, &hole, &fluid, &mo, 0.0, &sched, &|| {}).unwrap();
    assert!(chained.failures.is_empty() && chained.reduced_climb.is_empty(), "{:?} {:?}", chained.failures, chained.reduced_climb);
    assert_eq!(chained.points.len(), depths.len() * operations.len() * friction.len());
    let mut largest = 0.0f64;
    for p in &chained.points {
        let mut mesh = Mesh::build(&traj, &string, &hole, &fluid, p.bit_depth, &mo).unwrap();
        for e in &mut mesh.elements {
            let mu = if e.cased { friction[p.friction].cased } else { friction[p.friction].open };
            (e.mu_axial, e.mu_rotational) = (mu, mu);
        }
        let model = StiffStringModel::new(&traj, &mesh).unwrap();
        let cold = model.solve_from(&operations[p.operation], &StiffOptions::default(), Route::Direct, None).unwrap();
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
        assert!(
            rel(p.summary.hookload, cold.hookload) < 1e-6,
            "{} m op {} pair {}: {} vs cold {}",
            p.bit_depth,
            p.operation,
            p.friction,
            p.summary.hookload,
            cold.hookload
        );
        assert!(
            rel(p.summary.surface_torque, cold.surface_torque) < 1e-6,
            "{} m op {}: {} vs cold {}",
            p.bit_depth,
            p.operation,
            p.summary.surface_torque,
            cold.surface_torque
        );
        largest = largest.max(rel(p.summary.hookload, cold.hookload)).max(rel(p.summary.surface_torque, cold.surface_torque));
    }
    eprintln!("largest relative difference, chained vs cold: {largest:.2e}");
}

#[test]
fn a_lock_ups_last_iterate_starts_a_neighbouring_depth() {
    // The well and pipe above, tripped in under 0.5/0.6: locked at 2,500 m
    // (drag about 0.6 × 250 N/m × 1,500 m against 130 kN of vertical
    // weight). The lock-up carries the last converged lateral solution it
    // was proved from (not a balance: `solver.converged` false). Started
    // from it, the bit 30 m deeper is locked too, as its cold solve finds,
    // in fewer lateral steps (the schedule's use: measured 211 against
    // 678); the bit 1,100 m shallower, the nearest of every 100 m that
    // moves, reaches the cold solve's hookload from it within 10⁻⁶ of the
    // string's weight (its lateral start the iterate's; the tension, which
    // would be on the compressed side of a shallower case, the soft
    // string's).
    use drillstring::beam::{Route, StiffOptions, StiffResult};
    let model_at = |bit: f64| lateral_well_beam(bit, 0.5, 0.6);
    let (options, trip_in) = (StiffOptions::default(), LoadCase::trip_in(0.3));
    let model = model_at(2500.0);
    let Err(ModelError::Locked { last_iterate: Some(iterate), .. }) = model.solve(&trip_in, &options) else { panic!("2,500 m should lock") };
    assert!(!iterate.solver.converged);
    assert_eq!(iterate.nodes.len(), model.len() + 1);
    let deeper = model_at(2530.0);
    let steps = |r: Result<StiffResult, ModelError>| match r {
        Err(ModelError::Locked { last_iterate: Some(i), .. }) => i.solver.lateral_iterations + i.solver.coarse_iterations,
        other => panic!("should lock, got {:?}", other.map(|r| r.hookload)),
    };
    let cold_steps = steps(deeper.solve(&trip_in, &options));
    let started_steps = steps(deeper.solve_from(&trip_in, &options, Route::Direct, Some(&iterate)));
    eprintln!("the lock-up 30 m deeper: {cold_steps} lateral steps cold, {started_steps} from the last iterate");
    assert!(started_steps < cold_steps);
    let shallower = model_at(1400.0);
    let cold = shallower.solve(&trip_in, &options).unwrap();
    let from_iterate = shallower.solve_from(&trip_in, &options, Route::Direct, Some(&iterate)).unwrap();
    assert!(cold.hookload > 0.0);
    let weight: f64 = shallower.element_mass().iter().sum::<f64>() * 9.81;
    assert!((from_iterate.hookload - cold.hookload).abs() < 1e-6 * weight, "{} against {} N", from_iterate.hookload, cold.hookload);
}

#[test]
fn rotating_pipe_started_from_another_friction_pairs_balance_reaches_the_cold_solves() {
    // The build-and-lateral well above at 2,000 m, rotated off bottom and
    // rotary drilled at 60 kN, solved under 0.2/0.25 from the balance under
    // 0.1/0.15 on the same beam (a broomstick's next pair: the first
    // lateral solve stiffens the wall from 10⁻² of it, `SAME_BEAM_STAGES`,
    // not 10⁻⁴) and cold: the same hookload and surface torque within
    // 10⁻⁶ (the outer iteration's and the lateral solve's tolerances).
    use drillstring::beam::{Route, StiffOptions};
    let model_at = |cased: f64, open: f64| lateral_well_beam(2000.0, cased, open);
    let options = StiffOptions::default();
    let (low, high) = (model_at(0.1, 0.15), model_at(0.2, 0.25));
    for load in [LoadCase::rotate_off_bottom(80.0), LoadCase::rotary_drilling(60e3, 3e3, 80.0, 0.005)] {
        let neighbour = low.solve(&load, &options).unwrap();
        let started = high.solve_from(&load, &options, Route::Direct, Some(&neighbour)).unwrap();
        let cold = high.solve(&load, &options).unwrap();
        assert_eq!(started.solver.wall_climbing, cold.solver.wall_climbing);
        assert!(rel(started.hookload, cold.hookload) < 1e-6, "{:?}: {} against {} N", load.kind, started.hookload, cold.hookload);
        assert!(rel(started.surface_torque, cold.surface_torque) < 1e-6, "{:?}: {} against {} N·m", load.kind, started.surface_torque, cold.surface_torque);
        assert!(started.surface_torque > neighbour.surface_torque);
    }
}
