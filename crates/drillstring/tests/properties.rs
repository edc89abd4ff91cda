//! Property tests: random wells, strings and loads never panic the mesh or
//! the solver, and the solver keeps its invariants on them.

mod common;
use common::*;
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
}
