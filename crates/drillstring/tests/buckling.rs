//! Buckling onsets against Dawson–Paslay, Chen–Cheatham, Wu–Juvkam-Wold and
//! Lubinski on straight holes (0.1 %), Mitchell's helical wall force, and
//! lock-up reporting.

mod common;
use common::*;
use drillstring::prelude::*;
use drillstring::soft_string::{BucklingCriteria, BucklingState};
use wellpath::MinCurve;

fn straight(inc_deg: f64, l: f64) -> MinCurve {
    MinCurve::new(&survey(&[(0.0, inc_deg, 0.0), (l, inc_deg, 0.0)]))
}

#[test]
fn inclined_onsets_are_dawson_paslay_and_helical_factors() {
    let l = 2000.0;
    let traj = straight(60.0, l);
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let hole = open_hole(l, 0.3);
    let c = &string.components()[0];
    let w = c.buoyed_weight_per_length(1198.0, 1198.0);
    let r = (0.2159 - 0.127) / 2.0;
    let f_dp = 2.0 * (c.ei * w * 60f64.to_radians().sin() / r).sqrt();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    for (criteria, factor) in [(BucklingCriteria::ChenCheatham, 2f64.sqrt()), (BucklingCriteria::WuJuvkamWold, 2.0 * 2f64.sqrt() - 1.0)] {
        let opts = SoftStringOptions { criteria, ..SoftStringOptions::default() };
        let res = soft_string::solve(&mesh, &LoadCase::trip_out(0.1), &opts).unwrap();
        let n = &res.nodes[res.nodes.len() / 2];
        assert!(rel(n.limits.sinusoidal, f_dp) < 1e-3, "{criteria:?}: sinusoidal {} vs Dawson–Paslay {f_dp}", n.limits.sinusoidal);
        assert!(rel(n.limits.helical, factor * f_dp) < 1e-3, "{criteria:?}: helical {}", n.limits.helical);
    }
}

#[test]
fn vertical_onsets_are_lubinski_and_wu() {
    let l = 1500.0;
    let traj = straight(0.0, l);
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(&traj, &string, &open_hole(l, 0.3), &fluid, l, &MeshOptions::default()).unwrap();
    let c = &string.components()[0];
    let w = c.buoyed_weight_per_length(1198.0, 1198.0);
    let base = (c.ei * w * w).cbrt();
    for (criteria, sin, hel) in [(BucklingCriteria::ChenCheatham, 1.94, 5.55), (BucklingCriteria::WuJuvkamWold, 2.55, 5.55)] {
        let res = soft_string::solve(&mesh, &LoadCase::static_case(), &SoftStringOptions { criteria, ..SoftStringOptions::default() }).unwrap();
        let n = res.nodes.last().unwrap();
        assert!(rel(n.limits.sinusoidal, sin * base) < 1e-3, "{criteria:?} vertical sinusoidal");
        assert!(rel(n.limits.helical, hel * base) < 1e-3, "{criteria:?} vertical helical");
    }
}

#[test]
fn helical_wall_force_is_mitchell_plus_weight() {
    // Straight hole at 60°; 230 kN WOB while sliding exceeds the helical
    // onset (≈ 215 kN) near the bit: w_c = w sin θ + r F² / (4 EI).
    let l = 3000.0;
    let traj = straight(60.0, l);
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let hole = open_hole(l, 0.1);
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let res = soft_string::solve(&mesh, &LoadCase::slide_drilling(230e3, 0.0, 0.003), &SoftStringOptions::default()).unwrap();
    assert!(res.lockup.is_none());
    let c = &string.components()[0];
    let w = c.buoyed_weight_per_length(1198.0, 1198.0);
    let r = (0.2159 - 0.127) / 2.0;
    let n = &res.nodes[res.nodes.len() - 20];
    assert_eq!(n.buckling, BucklingState::Helical, "F = {} vs helical onset {}", n.effective_tension, n.limits.helical);
    let expect = w * 60f64.to_radians().sin() + r * n.effective_tension.powi(2) / (4.0 * c.ei);
    assert!(rel(n.wall_force_per_length, expect) < 1e-9, "{} vs {expect}", n.wall_force_per_length);
    assert!(res.buckled.iter().any(|b| b.state == BucklingState::Helical));
}

#[test]
fn slackoff_lock_up_is_reported_with_the_deliverable_wob() {
    let l = 5000.0;
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (2000.0, 0.0, 0.0), (2300.0, 90.0, 0.0), (l, 90.0, 0.0)]));
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let hole = open_hole(l, 0.25);
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let res = soft_string::solve(&mesh, &LoadCase::slide_drilling(400e3, 0.0, 0.003), &SoftStringOptions::default()).unwrap();
    let lock = res.lockup.as_ref().expect("400 kN cannot be pushed 2.7 km along a horizontal at μ = 0.25");
    assert!(lock.max_wob < lock.requested_wob && lock.max_wob > 0.0, "max WOB {}", lock.max_wob);
    assert!(lock.message.contains("lock-up") && lock.message.contains("m MD"), "{}", lock.message);
    // At the deliverable WOB the hookload is (to the bisection's 0.1 N) zero or
    // the run-away of the buckled compression sits just above it.
    assert!(res.hookload_n >= 0.0);
    assert!(rel(res.load.wob, lock.max_wob) < 1e-12);
    // A WOB the string can carry reports no lock-up.
    let ok = soft_string::solve(&mesh, &LoadCase::slide_drilling(lock.max_wob * 0.5, 0.0, 0.003), &SoftStringOptions::default()).unwrap();
    assert!(ok.lockup.is_none());
}

#[test]
fn stresses_in_a_vertical_well() {
    // Bottom of a vertical string, off bottom: true force = −(p_o A_o − p_i A_i),
    // axial stress = true force / A; top: true force = buoyed weight.
    let l = 2000.0;
    let traj = straight(0.0, l);
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(&traj, &string, &open_hole(l, 0.3), &fluid, l, &MeshOptions::default()).unwrap();
    let res = soft_string::solve(&mesh, &LoadCase::trip_out(0.5), &SoftStringOptions::default()).unwrap();
    let c = &string.components()[0];
    let p = fluid.annulus_pressure(l);
    let bottom = res.nodes.last().unwrap();
    let f_true = -(p * c.area_outer - p * c.area_inner);
    assert!(rel(bottom.true_tension, f_true) < 1e-9);
    assert!(rel(bottom.stress.axial, f_true / c.area_body) < 1e-9);
    let top = &res.nodes[0];
    assert!(rel(top.stress.axial, string.buoyed_weight(&fluid) / c.area_body) < 1e-6);
    assert!(rel(top.stress.safety_factor, c.spec.material.yield_strength / top.stress.von_mises) < 1e-12);
    assert!(res.worst.as_ref().unwrap().md == 0.0, "worst point at surface in a vertical pickup");
}
