//! The stiff-string statics (issue 7, in progress) against the soft string
//! in their common limit.

mod common;
use common::*;
use drillstring::beam::{StiffOptions, StiffStringModel};
use drillstring::prelude::*;
use wellpath::MinCurve;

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
    let l = 2200.0;
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT);
    spec.material.youngs_modulus *= 1e-5;
    let string = DrillString::new(vec![spec]).unwrap();
    let hole = Hole::new(vec![HoleSection::open(l, 0.127 + 0.002, 0.25)]).unwrap();
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap();
    let soft_opts = SoftStringOptions { buckling: false, ..SoftStringOptions::default() };
    for load in [LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(100.0)] {
        let soft = soft_string::solve(&mesh, &load, &soft_opts).unwrap();
        let r = stiff.solve(&load, &StiffOptions::default()).unwrap();
        assert!(r.solver.converged);
        assert!(rel(r.hookload, soft.hookload_n) < 0.01, "{}: stiff {} vs soft {}", load.name, r.hookload, soft.hookload_n);
        if soft.surface_torque_n_m > 1.0 {
            let climbing = soft.surface_torque_n_m / (1.0f64 + 0.25 * 0.25).sqrt();
            assert!(rel(r.surface_torque, climbing) < 0.01, "{}: torque {} vs {climbing}", load.name, r.surface_torque);
        }
    }
}
