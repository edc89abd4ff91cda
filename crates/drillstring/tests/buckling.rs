//! Buckling onsets against Dawson–Paslay, Chen–Cheatham, Wu–Juvkam-Wold and
//! Lubinski on straight holes (0.1 %), Mitchell's helical wall force, and
//! lock-up reporting.

mod common;
use common::*;
use drillstring::prelude::*;
use drillstring::soft_string::{BucklingCriteria, BucklingLimits, BucklingState};
use wellpath::{MinCurve, Vec3};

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
fn helical_wall_force_is_mitchells_averaged_force() {
    // Straight hole at 60°; 230 kN WOB while sliding exceeds the helical
    // onset (≈ 175 kN with the pipe-body clearance) near the bit. Averaged
    // over a pitch the weight term (weighted by cos θ) vanishes: w_c = r F²/(4EI)
    // (seed 003 eq. 43 with R → ∞; derivation in docs/soft-string.md).
    let l = 3000.0;
    let traj = straight(60.0, l);
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let hole = open_hole(l, 0.1);
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let res = soft_string::solve(&mesh, &LoadCase::slide_drilling(230e3, 0.0, 0.003), &SoftStringOptions::default()).unwrap();
    assert!(res.lockup.is_none());
    let c = &string.components()[0];
    let r = (0.2159 - 0.127) / 2.0;
    let n = &res.nodes[res.nodes.len() - 20];
    assert_eq!(n.buckling, BucklingState::Helical, "F = {} vs helical onset {}", n.effective_tension, n.limits.helical);
    let expect = r * n.effective_tension.powi(2) / (4.0 * c.ei);
    assert!(rel(n.wall_force_per_length, expect) < 1e-9, "{} vs {expect}", n.wall_force_per_length);
    assert!(res.buckled.iter().any(|b| b.state == BucklingState::Helical));
}

#[test]
fn helical_wall_force_at_onset_is_twice_the_weight() {
    // At the Chen–Cheatham onset F² = 8 EI w sin θ / r, so r F²/(4EI) = 2 w sin θ:
    // the buckled pipe presses twice as hard as straight pipe, not three times.
    let (ei, r, w, inc) = (1.23e6, 0.0445, 250.0, 88f64.to_radians());
    let f_h = 2f64.sqrt() * 2.0 * (ei * w * inc.sin() / r).sqrt();
    let wc = drillstring::soft_string::buckling::helical_wall_force(ei, r, f_h, 0.0);
    assert!(rel(wc, 2.0 * w * inc.sin()) < 1e-12, "{wc}");
    // Above onset the force grows with F²: at 1.5 × onset, 4.5 w sin θ.
    let wc = drillstring::soft_string::buckling::helical_wall_force(ei, r, 1.5 * f_h, 0.0);
    assert!(rel(wc, 4.5 * w * inc.sin()) < 1e-12);
}

#[test]
fn helical_wall_force_in_a_curved_hole_keeps_the_curvature_term() {
    // A 2°/30 m build to 85° below 3 km of vertical hole, 600 kN WOB while
    // sliding with no friction: where helically buckled on the arc,
    // w_c = r P²/(4EI) + r P κ²/2.
    let kop = 3000.0;
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (kop, 0.0, 0.0), (kop + 85.0 * 15.0, 85.0, 0.0), (kop + 2000.0, 85.0, 0.0)]));
    let l = kop + 2000.0;
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(&traj, &string, &open_hole(l, 0.0), &fluid, l, &MeshOptions::default()).unwrap();
    let res = soft_string::solve(&mesh, &LoadCase::slide_drilling(600e3, 0.0, 0.003), &SoftStringOptions::default()).unwrap();
    let c = &string.components()[0];
    let r = (0.2159 - 0.127) / 2.0;
    let kappa = 2f64.to_radians() / 30.0;
    assert!(res.lockup.is_none() && res.load.wob == 600e3);
    let on_arc: Vec<_> = res.nodes.iter().filter(|n| n.md > kop + 1.0 && n.md < kop + 1274.0 && n.buckling == BucklingState::Helical).collect();
    assert!(on_arc.len() > 500, "{} helical nodes on the arc", on_arc.len());
    for n in on_arc {
        let p = -n.effective_tension;
        let expect = r * p * p / (4.0 * c.ei) + 0.5 * r * p * kappa * kappa;
        assert!(rel(n.wall_force_per_length, expect) < 1e-9, "at {} m: {} vs {expect}", n.md, n.wall_force_per_length);
    }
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
    // The pressure acts on the body's own areas, π/4 (OD² − ID²), not on
    // the displacement area smeared over the joints.
    let f_true = -p * c.area_body;
    assert!(rel(bottom.true_tension, f_true) < 1e-9);
    assert!(rel(bottom.stress.axial, f_true / c.area_body) < 1e-9);
    let top = &res.nodes[0];
    assert!(rel(top.stress.axial, string.buoyed_weight(&fluid) / c.area_body) < 1e-6);
    assert!(rel(top.stress.safety_factor, c.spec.material.yield_strength / top.stress.von_mises) < 1e-12);
    assert!(res.worst.as_ref().unwrap().md == 0.0, "worst point at surface in a vertical pickup");
}

/// The positive roots of `c P² − |g − P b|` by a fine scan from P = 0
/// (10⁶ steps up to the bound where every root lies) and bisection.
fn scanned_roots(ei: f64, r: f64, g: Vec3, b: Vec3, factor: f64) -> Vec<f64> {
    let c = r / (4.0 * factor * factor * ei);
    let h = |p: f64| c * p * p - (g - b * p).norm();
    // Every root lies at or below the root of c P² = |g| + P |b|; scan a little beyond.
    let p_max = 1.01 * (b.norm() + (b.norm().powi(2) + 4.0 * c * g.norm()).sqrt()) / (2.0 * c);
    let n = 1_000_000;
    let mut roots = Vec::new();
    let (mut lo, mut neg) = (0.0, true);
    for k in 1..=n {
        let hi = p_max * k as f64 / n as f64;
        let neg_hi = h(hi) < 0.0;
        if neg_hi != neg {
            let (mut a, mut z) = (lo, hi);
            for _ in 0..100 {
                let m = 0.5 * (a + z);
                if (h(m) < 0.0) == neg {
                    a = m
                } else {
                    z = m
                }
            }
            roots.push(0.5 * (a + z));
        }
        (lo, neg) = (hi, neg_hi);
    }
    roots
}

#[test]
fn curved_onset_is_the_smallest_root_in_drops_builds_and_turns() {
    // 5-in pipe body in 8.5-in hole, 250 N/m buoyed, at 80° and 60°: drops of
    // 1–6°/30 m (where the onset function can have three roots), builds, turns
    // and a 3-D build-and-turn, against the brute-force scan (10⁻⁹).
    let (ei, r, w) = (1.23e6, 0.04445, 250.0);
    let mut windows = 0;
    for inc in [80f64, 60.0] {
        let t = Vec3::from_inc_azi(inc.to_radians(), 0.0);
        let g = Vec3::DOWN.reject(t) * w;
        let high = (-Vec3::DOWN).reject(t).normalized();
        let right = t.cross(high).normalized();
        let mut cases = Vec::new();
        for dls in 1..=6 {
            let k = (dls as f64).to_radians() / 30.0;
            cases.push(("drop", -high * k));
            cases.push(("build", high * k));
            cases.push(("turn", right * k));
            cases.push(("build-turn", (high * 0.6 + right * 0.8) * k));
            cases.push(("drop-turn", (-high * 0.8 + right * 0.6) * k));
        }
        for (what, b) in cases {
            for factor in [1.0, 2f64.sqrt()] {
                let (first, window) = drillstring::soft_string::buckling::curved_roots(ei, r, g, b, factor);
                let want = scanned_roots(ei, r, g, b, factor);
                assert!(rel(first, want[0]) < 1e-9, "{what} at {inc}°, |κ| = {:.2e}, factor {factor}: {first} vs scan {}", b.norm(), want[0]);
                match window {
                    Some((from, to)) => {
                        assert!(want.len() == 3, "{what}: a window but the scan finds {want:?}");
                        assert!(rel(from, want[1]) < 1e-9 && rel(to, want[2]) < 1e-9, "{what}: window {from}–{to} vs {want:?}");
                        windows += 1;
                    }
                    None => assert_eq!(want.len(), 1, "{what} at {inc}°, |κ| = {:.2e}: scan finds {want:?}", b.norm()),
                }
            }
        }
    }
    // Sharp drops (5–6°/30 m here) have the three-root case.
    assert!(windows >= 2, "{windows} windows");
}

#[test]
fn pipe_pressed_on_the_high_side_of_a_sharp_drop_is_not_buckled() {
    // 6°/30 m planar drop at 80°, 5-in pipe body in 8.5-in hole: the
    // sinusoidal function has roots P₁ < P_L < P₂ < P₃; between P₂ and P₃ the
    // pipe lies on the high side, stable.
    use drillstring::soft_string::buckling::{BucklingCriteria, OnsetSection};
    let (ei, r, w) = (1.23e6, 0.04445, 250.0);
    let t = Vec3::from_inc_azi(80f64.to_radians(), 0.0);
    let kappa = (-Vec3::DOWN).reject(t).normalized() * -(6f64.to_radians() / 30.0);
    let sec = OnsetSection::new(ei, r, w);
    let on = sec.onset_window(BucklingCriteria::ChenCheatham, BucklingState::Sinusoidal, t, kappa);
    let (p2, p3) = on.stable;
    assert!(on.load < p2 && p2 < p3 && p3.is_finite(), "{on:?}");
    let lift = drillstring::soft_string::buckling::lift_off(Vec3::DOWN.reject(t) * w, kappa);
    assert!(on.load < lift && lift < p2, "P₁ {} < P_L {lift} < P₂ {p2}", on.load);
    assert!(on.buckled(0.5 * (on.load + p2)) && !on.buckled(0.5 * (p2 + p3)) && on.buckled(1.1 * p3));
    let limits = BucklingLimits {
        sinusoidal: on.load,
        helical: f64::INFINITY,
        stable_window: on.stable,
        helical_stable_window: (f64::INFINITY, f64::INFINITY),
        lift_off: lift,
    };
    assert_eq!(limits.state(-0.5 * (p2 + p3)), BucklingState::None);
    assert_eq!(limits.state(-0.5 * (on.load + p2)), BucklingState::Sinusoidal);
}

#[test]
fn drop_section_onsets_keep_the_helical_ratio_and_flag_lift_off() {
    // The reviewed case: an 80° tangent with a 3°/30 m drop. The onsets are
    // the smallest roots of c P² + P κ − w sin θ = 0 (c = r / (4 f² EI)), below
    // the lift-off load, so helical / sinusoidal lies between 1 and √2 (the
    // curvature term pulls both towards lift-off; it was 3.3 with the largest root).
    let kop = 2000.0;
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (kop, 0.0, 0.0), (kop + 800.0, 80.0, 0.0), (kop + 1300.0, 80.0, 0.0), (kop + 1500.0, 60.0, 0.0)]));
    let l = kop + 1500.0;
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let mesh = Mesh::build(&traj, &string, &open_hole(l, 0.0), &fluid, l, &MeshOptions::default()).unwrap();
    let res = soft_string::solve(&mesh, &LoadCase::slide_drilling(400e3, 0.0, 0.003), &SoftStringOptions::default()).unwrap();
    let n = res.nodes.iter().find(|n| n.md > kop + 1400.0).unwrap();
    let c = &string.components()[0];
    let w = c.buoyed_weight_per_length(1198.0, 1198.0);
    let kappa = 3f64.to_radians() / 30.0;
    let inc = (80.0 - 20.0 * (n.md - kop - 1300.0) / 200.0f64).to_radians();
    let r = (0.2159 - 0.127) / 2.0;
    let root = |f: f64| {
        let c2 = r / (4.0 * f * f * c.ei);
        (-kappa + (kappa * kappa + 4.0 * c2 * w * inc.sin()).sqrt()) / (2.0 * c2)
    };
    assert!(rel(n.limits.sinusoidal, root(1.0)) < 1e-6, "{} vs {}", n.limits.sinusoidal, root(1.0));
    assert!(rel(n.limits.helical, root(2f64.sqrt())) < 1e-6, "{} vs {}", n.limits.helical, root(2f64.sqrt()));
    let ratio = n.limits.helical / n.limits.sinusoidal;
    assert!(ratio > 1.0 && ratio < 2f64.sqrt(), "{ratio}");
    // Lift-off compression in a planar drop: w sin θ / κ.
    assert!(rel(n.limits.lift_off, w * inc.sin() / kappa) < 1e-3, "{} vs {}", n.limits.lift_off, w * inc.sin() / kappa);
    assert!(n.lifted_off == (-n.effective_tension > n.limits.lift_off));
    assert!(!res.lifted_off.is_empty(), "400 kN lifts the pipe in the drop: {:?}", res.nodes.last().map(|n| (n.effective_tension, n.limits.lift_off)));
    // No lift-off outside the drop.
    assert!(res.nodes.iter().filter(|n| n.md < kop + 1300.0).all(|n| !n.lifted_off && n.limits.lift_off.is_infinite()));
}
