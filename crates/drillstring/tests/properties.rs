//! Property tests: random wells, strings and loads never panic the mesh or
//! the solvers (soft and stiff string), and the solvers keep their
//! invariants on them.

mod common;
use common::*;
use drillstring::beam::{StiffOptions, StiffStringModel};
use drillstring::prelude::*;
use proptest::prelude::*;
use wellpath::{MinCurve, Station, Survey};

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_wells_solve_without_panic(
        rows in prop::collection::vec((10.0f64..300.0, 0.0f64..120.0, 0.0f64..360.0), 2..12),
        mu in 0.0f64..0.6,
        wob in 0.0f64..300e3,
        rpm in 0.0f64..200.0,
        step in 0.3f64..5.0,
    ) {
        let mut md = 0.0;
        let st: Vec<Station> = std::iter::once(Station::from_degrees(0.0, 0.0, 0.0)).chain(rows.iter().map(|&(d, i, a)| { md += d; Station::from_degrees(md, i, a) })).collect();
        let traj = MinCurve::new(&Survey::new(st).unwrap());
        let string = dp_string(md + 10.0);
        let fluid = Fluid::uniform(1200.0);
        let hole = open_hole(md, mu);
        let mesh = Mesh::build(&traj, &string, &hole, &fluid, md, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
        let opts = SoftStringOptions::default();
        let pu = soft_string::solve(&mesh, &LoadCase::trip_out(0.3), &opts).unwrap();
        let rob = soft_string::solve(&mesh, &LoadCase::rotate_off_bottom(rpm.max(1.0)), &opts).unwrap();
        let so = soft_string::solve(&mesh, &LoadCase::trip_in(0.3), &opts).unwrap();
        prop_assert!(pu.hookload_n.is_finite() && rob.hookload_n.is_finite());
        prop_assert!(pu.hookload_n >= rob.hookload_n - 1e-6 * rob.hookload_n.abs());
        if so.lockup.is_none() {
            prop_assert!(so.hookload_n <= rob.hookload_n + 1e-6 * rob.hookload_n.abs());
        }
        let rd = soft_string::solve(&mesh, &LoadCase::rotary_drilling(wob, 1000.0, rpm.max(1.0), 0.003), &opts).unwrap();
        prop_assert!(rd.load.wob <= wob + 1e-9);
        prop_assert!(rd.surface_torque_n_m >= 1000.0 - 1e-6);
    }

    #[test]
    fn random_wells_never_panic_the_stiff_string(
        rows in prop::collection::vec((10.0f64..150.0, 0.0f64..110.0, 0.0f64..360.0), 2..8),
        mu in 0.0f64..0.5,
        wob_share in 0.0f64..0.5,
        rpm in 1.0f64..200.0,
        step in 0.5f64..5.0,
        jointed in any::<bool>(),
        collars in 0.0f64..60.0,
    ) {
        // Random 3-D wells up to about 1 km, plain or jointed pipe, with or
        // without collars above the bit, friction, WOB (up to half the
        // pipe's weight in air), speed and mesh step:
        // every operation either converges to a finite answer whose reported
        // penetration is its deepest node's, or says why not (locked, not
        // converged) — never a panic, a NaN or an unconverged answer
        // reported as converged.
        let mut md = 0.0;
        let st: Vec<Station> = std::iter::once(Station::from_degrees(0.0, 0.0, 0.0)).chain(rows.iter().map(|&(d, i, a)| { md += d; Station::from_degrees(md, i, a) })).collect();
        let traj = MinCurve::new(&Survey::new(st).unwrap());
        let mut pipe = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, md + 10.0, DP_WEIGHT);
        if jointed {
            pipe.joint_length = Some(9.4);
            pipe.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
        }
        let mut components = Vec::new();
        if collars > 1.0 {
            components.push(ComponentSpec::pipe(ComponentKind::DrillCollar, "DC", 0.1651, 0.0714, collars, 1300.0));
        }
        components.push(pipe);
        let string = DrillString::new(components).unwrap();
        let mesh = Mesh::build(&traj, &string, &open_hole(md, mu), &Fluid::uniform(1200.0), md, &MeshOptions { step, ..MeshOptions::default() }).unwrap();
        let model = StiffStringModel::new(&traj, &mesh).unwrap();
        let loads = [LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(rpm), LoadCase::rotary_drilling(wob_share * DP_WEIGHT * md, 1000.0, rpm, 0.003)];
        for load in &loads {
            match model.solve(load, &StiffOptions::default()) {
                Ok(r) => {
                    prop_assert!(r.solver.converged, "{}: an answer not converged", load.name);
                    prop_assert!(r.hookload.is_finite() && r.surface_torque.is_finite() && r.bit_side_force.is_finite(), "{}: {} N, {} N·m", load.name, r.hookload, r.surface_torque);
                    prop_assert!(r.nodes.iter().all(|n| n.wall_force.is_finite() && n.lateral_offset.is_finite() && n.bending_moment.is_finite()));
                    // The reported penetration is the deepest node's (the
                    // penalty's depth grows with the force: these wells'
                    // kinks press with meganewtons, so no bound is set).
                    let deepest = r.nodes.iter().map(|n| n.lateral_offset - n.clearance).fold(0.0, f64::max);
                    prop_assert!(r.solver.max_penetration.is_finite() && (deepest - r.solver.max_penetration).abs() <= 1e-9, "{}: penetration reported {} m, deepest node {} m", load.name, r.solver.max_penetration, deepest);
                }
                Err(ModelError::Locked { .. } | ModelError::NotConverged { .. }) => {}
                Err(e) => prop_assert!(false, "{}: {e}", load.name),
            }
        }
    }
}
