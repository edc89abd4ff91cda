//! The beam module's lateral statics (issue 7, in progress) against closed
//! forms: jointed pipe lying in a horizontal hole, and plain pipe on the wall
//! of a constant-curvature section in tension.

mod common;
use common::bha::{lubinski_woods, stabilised_collar};
use drillstring::beam::{LateralElement, LateralOptions, LateralProblem, NodeState};
use std::f64::consts::PI;

const E: f64 = 206.8e9;
const INCH: f64 = 0.0254;

fn inertia(od: f64, id: f64) -> f64 {
    PI / 64.0 * (od.powi(4) - id.powi(4))
}

#[test]
fn jointed_pipe_in_a_horizontal_hole_rests_on_its_tool_joints() {
    // 5-in 19.5 lb/ft pipe, 6.625 × 2.75-in tool joints 0.5 m long, 30-ft
    // joints, in 8.5-in hole, no axial load, 20 joints; e₁ points up.
    let (joint, l_tj) = (30.0 * 0.3048, 0.5);
    let (ei_b, ei_t) = (E * inertia(5.0 * INCH, 4.276 * INCH), E * inertia(6.625 * INCH, 2.75 * INCH));
    let w = 19.5 * 14.593_903 * (1.0 - 1198.0 / 7850.0);
    let (c_b, c_t) = ((8.5 - 5.0) * INCH / 2.0, (8.5 - 6.625) * INCH / 2.0);
    let body_elements = 10;
    let a = joint - l_tj;
    let mut elements = Vec::new();
    let mut clearance = Vec::new();
    let joints = 20;
    for _ in 0..joints {
        clearance.push(c_t);
        elements.push(LateralElement { length: l_tj, ei: ei_t, tension: 0.0, lateral_weight: [-w, 0.0], curvature: [0.0, 0.0] });
        clearance.push(c_t);
        for k in 0..body_elements {
            elements.push(LateralElement { length: a / body_elements as f64, ei: ei_b, tension: 0.0, lateral_weight: [-w, 0.0], curvature: [0.0, 0.0] });
            if k + 1 < body_elements {
                clearance.push(c_b);
            }
        }
    }
    clearance.push(c_t);
    let problem = LateralProblem { elements, clearance, rotation_friction: Vec::new() };
    let sol = problem.solve(None, &LateralOptions::default());
    assert!(sol.converged, "residual {} after {} iterations", sol.residual, sol.iterations);
    assert!(sol.max_penetration < 1e-5, "penetration {}", sol.max_penetration);
    let per_joint = body_elements + 1;
    // Periodic stepped beam on supports at both ends of every tool joint
    // (derivation in docs/stiff-string.md): each support carries half a
    // joint's weight; the support moment M, the mid-span moment q a²/8 − M
    // and the body's mid-span sag δ.
    let m = w / 12.0 * (a.powi(3) / ei_b + l_tj.powi(3) / ei_t) / (a / ei_b + l_tj / ei_t);
    let sag = 5.0 * w * a.powi(4) / (384.0 * ei_b) - m * a * a / (8.0 * ei_b);
    for j in 5..15 {
        let (start, end) = (j * per_joint, j * per_joint + 1);
        let carried = sol.wall_force[start][0] + sol.wall_force[end][0];
        assert!((carried - w * joint).abs() < 0.01 * w * joint, "joint {j}: tool joint carries {carried} N, one joint weighs {}", w * joint);
        // No contact on the body.
        for i in end + 1..start + per_joint {
            assert_eq!(sol.wall_force[i], [0.0, 0.0], "body node {i} touches the wall");
        }
        let mid = end + body_elements / 2;
        let fem = sol.offset[end][0] - sol.offset[mid][0];
        assert!((fem - sag).abs() < 0.02 * sag, "joint {j}: sag {fem} m vs stepped beam {sag} m");
        assert!(sol.offset[end][0] < -c_t + 1e-5 && sol.offset[end][0] > -c_t - 1e-5);
        // Bending moment: M at the supports, q a²/8 − M at mid-span (1 %).
        assert!((sol.bending_moment[end] - m).abs() < 0.01 * m, "joint {j}: support moment {} vs {m}", sol.bending_moment[end]);
        let mid_moment = w * a * a / 8.0 - m;
        assert!((sol.bending_moment[mid] - mid_moment).abs() < 0.01 * mid_moment, "joint {j}: mid-span moment {} vs {mid_moment}", sol.bending_moment[mid]);
    }
}

#[test]
fn plain_pipe_on_the_wall_of_a_curved_hole_carries_the_soft_string_load() {
    // 5-in pipe (no joints) in tension through a 3°/30 m bend from 40° to 60°:
    // in a build (curvature to the high side, e₁) it presses on the high side
    // with T κ − w sin θ per length, in a drop on the low side with
    // T κ + w sin θ (the pipe lies on the wall with the hole's curvature,
    // so bending adds nothing away from the ends).
    let ei = E * inertia(5.0 * INCH, 4.276 * INCH);
    let w = 250.0;
    let kappa = 3f64.to_radians() / 30.0;
    let (h, length, tension) = (1.0, 200.0, 200e3);
    let c = (8.5 - 5.0) * INCH / 2.0;
    let n = (length / h) as usize;
    let inc_at = |s: f64| 40f64.to_radians() + kappa * s;
    for (what, sign) in [("build", 1.0), ("drop", -1.0)] {
        let elements = (0..n)
            .map(|k| LateralElement { length: h, ei, tension, lateral_weight: [-w * inc_at((k as f64 + 0.5) * h).sin(), 0.0], curvature: [sign * kappa, 0.0] })
            .collect();
        let problem = LateralProblem { elements, clearance: vec![c; n + 1], rotation_friction: Vec::new() };
        let sol = problem.solve(None, &LateralOptions::default());
        assert!(sol.converged, "{what}: residual {}", sol.residual);
        for i in 30..n - 30 {
            let expect = (tension * kappa - sign * w * inc_at(i as f64 * h).sin()).abs();
            let got = sol.wall_force[i][0].hypot(sol.wall_force[i][1]) / h;
            assert!((got - expect).abs() < 0.02 * expect, "{what} at node {i}: {got} N/m vs {expect} N/m");
            assert!(sol.wall_force[i][0] * sign < 0.0, "{what}: pushed from the {} side", if sign > 0.0 { "high" } else { "low" });
        }
    }
}

#[test]
fn jointed_pipe_in_tension_through_a_turn_presses_its_joints_by_t_kappa_l_and_the_weight() {
    // The same pipe, horizontal, 100 kN through a 2°/30 m turn to the right
    // (curvature along e₂, weight along −e₁): each tool joint carries the
    // tension's pull T κ L and the weight w L of one joint, |F| =
    // √((T κ L)² + (w L)²), at the angle atan(T κ / w) from the low side.
    let (joint, l_tj) = (30.0 * 0.3048, 0.5);
    let (ei_b, ei_t) = (E * inertia(5.0 * INCH, 4.276 * INCH), E * inertia(6.625 * INCH, 2.75 * INCH));
    let w = 19.5 * 14.593_903 * (1.0 - 1198.0 / 7850.0);
    let (c_b, c_t) = ((8.5 - 5.0) * INCH / 2.0, (8.5 - 6.625) * INCH / 2.0);
    let (tension, kappa) = (100e3, 2f64.to_radians() / 30.0);
    let body_elements = 10;
    let a = joint - l_tj;
    let element = |length: f64, ei: f64| LateralElement { length, ei, tension, lateral_weight: [-w, 0.0], curvature: [0.0, kappa] };
    let (mut elements, mut clearance) = (Vec::new(), Vec::new());
    for _ in 0..20 {
        clearance.extend([c_t, c_t]);
        elements.push(element(l_tj, ei_t));
        for k in 0..body_elements {
            elements.push(element(a / body_elements as f64, ei_b));
            if k + 1 < body_elements {
                clearance.push(c_b);
            }
        }
    }
    clearance.push(c_t);
    let sol = LateralProblem { elements, clearance, rotation_friction: Vec::new() }.solve(None, &LateralOptions::default());
    assert!(sol.converged, "residual {}", sol.residual);
    let per_joint = body_elements + 1;
    let expect = [w * joint, -tension * kappa * joint];
    for j in 5..15 {
        let (start, end) = (j * per_joint, j * per_joint + 1);
        let f = [sol.wall_force[start][0] + sol.wall_force[end][0], sol.wall_force[start][1] + sol.wall_force[end][1]];
        let (got, want) = (f[0].hypot(f[1]), expect[0].hypot(expect[1]));
        assert!((got - want).abs() < 0.01 * want, "joint {j}: {got} N vs {want} N");
        let angle = |v: [f64; 2]| v[1].atan2(v[0]).to_degrees();
        assert!((angle(f) - angle(expect)).abs() < 0.5, "joint {j}: wall force at {}° vs {}°", angle(f), angle(expect));
        assert!((end + 1..start + per_joint).all(|i| sol.wall_force[i] == [0.0, 0.0]), "the body stays off the wall");
    }
}

#[test]
fn rotating_pipe_climbs_the_wall_until_friction_balances_its_weight() {
    // Plain pipe on the low side of a straight horizontal hole, turning
    // clockwise looking down-hole with tangential friction μ = 0.3: like a
    // wheel it rolls to the right-hand side (the wall's friction −μN (t × n)
    // with n = −e₁ points along t × e₁ = e₂) and climbs to the angle atan μ
    // from the low side, where the wall presses with w h / √(1 + μ²) per node.
    let ei = E * inertia(5.0 * INCH, 4.276 * INCH);
    let (w, mu, h, n) = (250.0, 0.3, 1.0, 100);
    let c = (8.5 - 5.0) * INCH / 2.0;
    let elements = (0..n).map(|_| LateralElement { length: h, ei, tension: 0.0, lateral_weight: [-w, 0.0], curvature: [0.0, 0.0] }).collect();
    let sol = LateralProblem { elements, clearance: vec![c; n + 1], rotation_friction: vec![mu; n + 1] }.solve(None, &LateralOptions::default());
    assert!(sol.converged, "residual {}", sol.residual);
    for i in 30..70 {
        let u = sol.offset[i];
        let from_low_side = u[1].atan2(-u[0]);
        assert!((from_low_side - mu.atan()).abs() < 1e-3, "node {i}: {}° vs {}°", from_low_side.to_degrees(), mu.atan().to_degrees());
        let f = sol.wall_force[i];
        // The wall's whole force (normal + friction) carries the weight;
        // the normal part is w h / √(1 + μ²).
        let normal = -(f[0] * u[0] + f[1] * u[1]) / u[0].hypot(u[1]);
        assert!((normal - w * h / (1.0 + mu * mu).sqrt()).abs() < 1e-3 * w * h, "node {i}: normal {normal} N");
    }
}

#[test]
fn slick_collar_tangency_and_bit_side_force_follow_lubinski_woods() {
    // 6.5 × 2.8125-in collar, 1,300 N/m buoyed, in 8.5-in hole at 30°; the
    // bit centred and moment-free at node 0; WOB 0–150 kN held constant along
    // the collar; 0.05 m elements. Tangency (the first node on the wall) and
    // the bit's side force within 2 %.
    let ei = E * inertia(6.5 * INCH, 2.8125 * INCH);
    let (w, inc) = (1300.0, 30f64.to_radians());
    let q = w * inc.sin();
    let c = (8.5 - 6.5) * INCH / 2.0;
    let (h, n) = (0.05, 1200);
    for wob in [0.0, 50e3, 100e3, 150e3] {
        let elements = (0..n).map(|_| LateralElement { length: h, ei, tension: -wob, lateral_weight: [-q, 0.0], curvature: [0.0, 0.0] }).collect();
        let sol = LateralProblem { elements, clearance: vec![c; n + 1], rotation_friction: Vec::new() }.solve(None, &LateralOptions::default());
        assert!(sol.converged, "WOB {wob}: residual {}", sol.residual);
        let (l_ref, r_ref) = lubinski_woods(ei, q, c, wob);
        let first = (1..n).find(|&i| sol.wall_force[i] != [0.0, 0.0]).expect("the collar reaches the wall");
        let l_fem = first as f64 * h;
        assert!((l_fem - l_ref).abs() < 0.02 * l_ref, "WOB {wob}: tangency {l_fem} m vs {l_ref} m");
        let r_fem = sol.end_reactions[0][0];
        assert!((r_fem - r_ref).abs() < 0.02 * r_ref.abs(), "WOB {wob}: bit side force {r_fem} N vs {r_ref} N");
    }
}

/// The pipe of the emergent-buckling tests: 300 m of plain 5-in pipe
/// (250 N/m) in a straight 60° hole, 8.5 in, 0.5 m elements, with a seeded
/// imperfection (a sideways load of about ±1 % of the weight across the hole).
struct InclinedPipe {
    ei: f64,
    q: f64,
    clearance: f64,
    h: f64,
    n: usize,
    /// Dawson–Paslay load 2 √(EI q / r), N.
    f_dp: f64,
}

impl InclinedPipe {
    fn new() -> Self {
        let ei = E * inertia(5.0 * INCH, 4.276 * INCH);
        let q = 250.0 * 60f64.to_radians().sin();
        let clearance = (8.5 - 5.0) * INCH / 2.0;
        InclinedPipe { ei, q, clearance, h: 0.5, n: 600, f_dp: 2.0 * (ei * q / clearance).sqrt() }
    }

    /// The lateral problem under compression `p` N.
    fn problem(&self, p: f64) -> LateralProblem {
        let elements = (0..self.n)
            .map(|k| {
                let side = 0.01 * self.q * ((k as f64 * 0.7).sin() + (k as f64 * 0.13).cos());
                LateralElement { length: self.h, ei: self.ei, tension: -p, lateral_weight: [-self.q, side], curvature: [0.0, 0.0] }
            })
            .collect();
        LateralProblem { elements, clearance: vec![self.clearance; self.n + 1], rotation_friction: Vec::new() }
    }
}

#[test]
fn compressed_pipe_buckles_laterally_near_dawson_paslay() {
    // 300 m of plain 5-in pipe in a straight 60° hole, 8.5 in, with a seeded
    // imperfection (a sideways load of about ±1 % of the weight across the
    // hole), under a compression raised from zero in steps of 5 % of the
    // Dawson–Paslay load F = 2 √(EI w sin θ / r) from 0.6 F, each solve
    // started from the last. Below the onset the pipe lies on the low side
    // (sideways offset a few per cent of the clearance); lateral buckling —
    // the sideways offset passing 10 % of the clearance — begins within 10 %
    // of F.
    let pipe = InclinedPipe::new();
    let (c, f_dp) = (pipe.clearance, pipe.f_dp);
    let mut start: Option<Vec<NodeState>> = None;
    let mut onset = None;
    // From no compression, then every 5 % from 0.6 F.
    let loads = [0.0, 0.3].into_iter().chain((0..15).map(|k| 0.6 + 0.05 * k as f64));
    for fraction in loads {
        let p = f_dp * fraction;
        let sol = pipe.problem(p).solve(start.as_deref(), &LateralOptions::default());
        assert!(sol.converged, "P = {:.2} F: residual {}", p / f_dp, sol.residual);
        // Away from the held ends.
        let side = sol.offset[100..500].iter().map(|u| u[1].abs()).fold(0.0, f64::max);
        if onset.is_none() && side > 0.1 * c {
            onset = Some(p);
        }
        start = Some(sol.states());
    }
    let onset = onset.expect("the pipe buckles below 1.3 F");
    assert!((onset / f_dp - 1.0).abs() <= 0.1, "lateral buckling at {:.2} × Dawson–Paslay", onset / f_dp);
}

#[test]
fn gauge_stabiliser_and_bit_forces_follow_the_two_span_beam() {
    // 6.5 × 2.8125-in collar in 8.5-in hole at 30°, a gauge stabiliser 3 m
    // and 9 m above the bit (a node with no clearance), WOB 0, 75 and
    // 150 kN held constant along the collar: bit and stabiliser side forces
    // within 3 % of the two-span beam-column (`common::bha`, derived in
    // docs/stiff-string.md; measured within 4·10⁻⁵). The WOB moves the
    // stabiliser's force by −3.7 % (3 m) and −4.8 % (9 m) at 150 kN, so a
    // closed form without it would fail. The closed form's own checks: at no
    // WOB it is the plain two-span beam (bit −2.93 kN, stabiliser 9.57 kN at
    // 3 m), and 10 N of compression moves it by under 10⁻³ of the stabiliser's
    // force (the sin/cos basis meets the polynomial one).
    let ei = E * inertia(6.5 * INCH, 2.8125 * INCH);
    let q = 1300.0 * 30f64.to_radians().sin();
    let c = (8.5 - 6.5) * INCH / 2.0;
    let (h, n) = (0.05, 1200);
    for a in [3.0f64, 9.0] {
        let (bit_plain, stab_plain) = stabilised_collar(ei, q, c, a, 0.0);
        let (bit_faint, stab_faint) = stabilised_collar(ei, q, c, a, 10.0);
        eprintln!("closed form at {a} m: P = 0 {bit_plain:.3} / {stab_plain:.3} N, P = 10 N {bit_faint:.3} / {stab_faint:.3} N");
        assert!((bit_faint - bit_plain).abs() < 1e-3 * stab_plain.abs() && (stab_faint - stab_plain).abs() < 1e-3 * stab_plain.abs());
        if a == 3.0 {
            assert!((bit_plain + 2930.0).abs() < 10.0 && (stab_plain - 9570.0).abs() < 10.0, "two-span beam at 3 m: {bit_plain} N, {stab_plain} N");
        }
        for p in [0.0, 75e3, 150e3] {
            let stab = (a / h).round() as usize;
            let mut clearance = vec![c; n + 1];
            clearance[stab] = 0.0;
            let elements = (0..n).map(|_| LateralElement { length: h, ei, tension: -p, lateral_weight: [-q, 0.0], curvature: [0.0, 0.0] }).collect();
            let sol = LateralProblem { elements, clearance, rotation_friction: Vec::new() }.solve(None, &LateralOptions::default());
            assert!(sol.converged, "stabiliser at {a} m, WOB {p} N: residual {}", sol.residual);
            let (bit_ref, stab_ref) = stabilised_collar(ei, q, c, a, p);
            let (bit, stab_force) = (sol.end_reactions[0][0], sol.wall_force[stab][0]);
            eprintln!("stabiliser {a} m, WOB {p} N: bit {bit:.1} vs {bit_ref:.1} N, stabiliser {stab_force:.1} vs {stab_ref:.1} N");
            assert!((bit - bit_ref).abs() < 0.03 * bit_ref.abs(), "stabiliser at {a} m, WOB {p} N: bit {bit} N vs {bit_ref} N");
            assert!((stab_force - stab_ref).abs() < 0.03 * stab_ref.abs(), "stabiliser at {a} m, WOB {p} N: stabiliser {stab_force} N vs {stab_ref} N");
        }
    }
}

#[test]
fn helical_range_mean_wall_force_follows_r_f2_over_4ei() {
    // The pipe of the Dawson–Paslay test (300 m of 5-in pipe, 60°, 8.5-in
    // hole, seeded imperfection), compression raised past the helical range:
    // 0, 1, 2, 3 F_dp stay sinusoidal (each solve from the last: the pipe
    // snakes on the low side; its mean wall force is about half of the
    // helix's), and at 5 and 6 F_dp the pipe winds round the hole (more than
    // 5 turns over the middle 200 m) with a mean wall force per length there
    // within 1 % of Mitchell's r F²/(4EI) (seed 003; docs/soft-string.md; the
    // issue asks 10 %): measured 1.0003 and 1.0001 of it, 17.6 and 19.3 turns
    // where Mitchell's pitch makes 18.0 and 19.7.
    // The helical solves start from a helix on the wall of Mitchell's pitch,
    // β = √(F/(2EI)) (u = r (−cos βs, sin βs)), not from the sinusoid: the
    // way from the one branch to the other through the transition (about
    // 4 F_dp) does not settle, and an answer reached through it depended on
    // the iteration cap and on round-off (0.89–0.93 of the helix's force).
    let pipe = InclinedPipe::new();
    let (c, h, n, f_dp) = (pipe.clearance, pipe.h, pipe.n, pipe.f_dp);
    let mut start: Option<Vec<NodeState>> = None;
    let options = LateralOptions::default();
    for fraction in [0.0, 1.0, 2.0, 3.0, 5.0, 6.0] {
        let p = f_dp * fraction;
        if fraction >= 5.0 {
            let beta = (p / (2.0 * pipe.ei)).sqrt();
            start = Some(
                (0..=n)
                    .map(|k| {
                        let (sin, cos) = (beta * k as f64 * h).sin_cos();
                        [-c * cos, c * beta * sin, c * sin, c * beta * cos]
                    })
                    .collect(),
            );
        }
        let sol = pipe.problem(p).solve(start.as_deref(), &options);
        assert!(sol.converged, "P = {fraction} F_dp: residual {}", sol.residual);
        let (a, b) = (n / 6, 5 * n / 6);
        let mean = sol.wall_force[a..b].iter().map(|f| f[0].hypot(f[1])).sum::<f64>() / ((b - a) as f64 * h);
        let helix = c * p * p / (4.0 * pipe.ei);
        // Net turns of the offset round the hole's axis.
        let turns = sol.offset[a..b]
            .windows(2)
            .map(|u| (u[1][1].atan2(u[1][0]) - u[0][1].atan2(u[0][0]) + 3.0 * std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI)
            .sum::<f64>()
            .abs()
            / std::f64::consts::TAU;
        eprintln!("P = {fraction} F_dp: {turns:.1} turns, mean wall force {mean:.1} N/m = {:.4} r F²/(4EI)", mean / helix);
        if fraction >= 5.0 {
            assert!(turns > 5.0, "P = {fraction} F_dp: {turns:.1} turns");
            assert!((mean / helix - 1.0).abs() < 0.01, "P = {fraction} F_dp: mean wall force {mean:.0} N/m vs r F²/(4EI) = {helix:.0}");
        } else if fraction >= 2.0 {
            assert!(turns < 1.0 && mean < 0.7 * helix, "P = {fraction} F_dp: {turns:.1} turns, {mean:.0} vs {helix:.0} N/m");
        }
        start = Some(sol.states());
    }
}

#[test]
fn rotating_pipe_restarted_from_a_neighbouring_friction_ends_where_a_cold_solve_does() {
    // The climbing pipe above in tension, with a gauge stabiliser (no
    // clearance) 20 m from the bit end: solved cold at μ = 0.25, then at
    // μ = 0.30 from that answer (as a stiff broomstick's next friction pair
    // is). Every contact moves round the wall (atan 0.30 − atan 0.25 =
    // 2.7°, 2 mm) and the contacts stay the same; the warm solve must end
    // where a cold one does, to 10⁻⁶ of the clearance. (It is no quicker
    // here, 36 Newton steps to 23: a 2 mm move along a 44 mm wall reaches
    // 40 µm into it on the linear step, and the line search cuts it; see
    // docs/stiff-string.md.)
    let ei = E * inertia(5.0 * INCH, 4.276 * INCH);
    let (w, h, n) = (250.0, 1.0, 100);
    let c = (8.5 - 5.0) * INCH / 2.0;
    let mut clearance = vec![c; n + 1];
    clearance[n - 20] = 0.0;
    let problem = |mu: f64| LateralProblem {
        elements: (0..n).map(|_| LateralElement { length: h, ei, tension: 1e4, lateral_weight: [-w, 0.0], curvature: [0.0, 0.0] }).collect(),
        clearance: clearance.clone(),
        rotation_friction: vec![mu; n + 1],
    };
    let options = LateralOptions::default();
    let first = problem(0.25).solve(None, &options);
    assert!(first.converged, "cold μ = 0.25: residual {}", first.residual);
    let warm = problem(0.30).solve(Some(&first.states()), &options);
    let cold = problem(0.30).solve(None, &options);
    assert!(warm.converged && cold.converged, "μ = 0.30: residuals {} (warm), {} (cold)", warm.residual, cold.residual);
    for (i, (a, b)) in warm.offset.iter().zip(&cold.offset).enumerate() {
        assert!((a[0] - b[0]).hypot(a[1] - b[1]) < 1e-6 * c, "node {i}: warm {a:?} vs cold {b:?}");
    }
}
