//! Transient dynamics, reduced axial–torsional chain: natural frequencies,
//! wave travel, stick-slip of a torsional pendulum and energy, against
//! closed forms derived in docs/dynamics.md.

#[path = "common/er.rs"]
mod er;

use drillstring::dynamics::line::{explicit_step, Friction, GeneralisedAlpha, ImplicitScheme, Line, LineSection, NodeLoads, State, WilsonTheta};
use drillstring::dynamics::string_chain::string_chains;
use drillstring::dynamics::top_drive::TopDrive;
use drillstring::prelude::*;
use er::er_well;
use std::f64::consts::{PI, TAU};
use wellpath::units::FT;

/// Steel, 5-in 19.5 lb/ft drill pipe body and 6¾ × 2¹³⁄₁₆-in collars.
const G: f64 = 79.3e9;
const E: f64 = 206.8e9;
const RHO: f64 = 7850.0;

fn polar(od: f64, id: f64) -> f64 {
    PI / 32.0 * (od.powi(4) - id.powi(4))
}

fn area(od: f64, id: f64) -> f64 {
    PI / 4.0 * (od * od - id * id)
}

/// Roots of f on (0, hi) by a fine scan and bisection.
fn roots(f: impl Fn(f64) -> f64, hi: f64, count: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let steps = 200_000;
    let mut x0 = hi / steps as f64;
    let mut f0 = f(x0);
    for k in 2..=steps {
        let x1 = hi * k as f64 / steps as f64;
        let f1 = f(x1);
        // A sign change without a pole (|f| small on both sides of a root).
        if f0.signum() != f1.signum() && (f0 - f1).abs() < 1e3 {
            let (mut a, mut b) = (x0, x1);
            for _ in 0..100 {
                let m = 0.5 * (a + b);
                if f(m).signum() == f0.signum() {
                    a = m;
                } else {
                    b = m;
                }
            }
            out.push(0.5 * (a + b));
            if out.len() == count {
                break;
            }
        }
        (x0, f0) = (x1, f1);
    }
    out
}

#[test]
fn natural_frequencies_meet_the_closed_forms() {
    // 4,000 m of 5-in pipe, 100 elements (40 m), top held, bottom free:
    // torsional and axial, the first three within 1 % of (2n − 1) c/(4L)
    // (c = √(G/ρ), √(E/ρ)). With a BHA inertia twice the pipe's: the roots
    // of βL tan βL = ρJL/J_b. 3,700 m of pipe over 300 m of collars
    // (60 + 15 elements): tan(ωL_p/c) tan(ωL_c/c) = Z_p/Z_c, Z = ρcJ.
    let (od, id, l) = (0.127, 0.108_61, 4000.0);
    let (j, a) = (polar(od, id), area(od, id));
    for (stiffness, inertia, c) in [(G * j, RHO * j, (G / RHO).sqrt()), (E * a, RHO * a, (E / RHO).sqrt())] {
        let line = Line::new(&[LineSection { length: l, stiffness, inertia, elements: 100 }], 0.0).unwrap();
        for (n, f) in line.natural_frequencies(3).iter().enumerate() {
            let exact = (2 * n + 1) as f64 * c / (4.0 * l);
            eprintln!("uniform mode {}: {f:.6} Hz vs {exact:.6} ({:+.2e})", n + 1, f / exact - 1.0);
            assert!((f / exact - 1.0).abs() < 0.01, "mode {}: {f} vs {exact}", n + 1);
        }
    }
    let c = (G / RHO).sqrt();
    let bha = 2.0 * RHO * j * l;
    let line = Line::new(&[LineSection { length: l, stiffness: G * j, inertia: RHO * j, elements: 100 }], bha).unwrap();
    let mu = RHO * j * l / bha;
    let exact = roots(|b| b * b.tan() - mu, 3.0 * PI, 3);
    for (f, beta) in line.natural_frequencies(3).iter().zip(&exact) {
        let fe = beta * c / (TAU * l);
        eprintln!("BHA: {f:.6} vs {fe:.6} ({:+.2e})", f / fe - 1.0);
        assert!((f / fe - 1.0).abs() < 0.01, "BHA: {f} vs {fe}");
    }
    let jc = polar(0.1715, 0.0714);
    let (lp, lc) = (3700.0, 300.0);
    let line = Line::new(
        &[
            LineSection { length: lp, stiffness: G * j, inertia: RHO * j, elements: 60 },
            LineSection { length: lc, stiffness: G * jc, inertia: RHO * jc, elements: 15 },
        ],
        0.0,
    )
    .unwrap();
    let exact = roots(|w| (w * lp / c).tan() * (w * lc / c).tan() - j / jc, 3.0 * PI * c / (lp + lc), 3);
    for (f, w) in line.natural_frequencies(3).iter().zip(&exact) {
        let fe = w / TAU;
        eprintln!("two sections: {f:.6} vs {fe:.6} ({:+.2e})", f / fe - 1.0);
        assert!((f / fe - 1.0).abs() < 0.01, "two sections: {f} vs {fe}");
    }
}

#[test]
fn a_step_at_the_top_reaches_the_bit_after_l_over_c() {
    // 4,000 m of pipe, 800 elements (5 m). The top starts turning (or
    // moving) at a constant speed at t = 0; the free bottom end doubles the
    // incident wave, so the bit's speed crosses the top's at the front's
    // middle: at L/c within 1 %, torsional and axial, explicit and implicit
    // (generalised-α, ρ∞ = 1, and Wilson-θ, θ = 1.4, at the explicit step).
    let (od, id, l) = (0.127, 0.108_61, 4000.0);
    let (j, a) = (polar(od, id), area(od, id));
    for (stiffness, inertia, c) in [(G * j, RHO * j, (G / RHO).sqrt()), (E * a, RHO * a, (E / RHO).sqrt())] {
        let line = Line::new(&[LineSection { length: l, stiffness, inertia, elements: 800 }], 0.0).unwrap();
        let dt = line.stable_step();
        let speed = 1.0;
        let arrival = l / c;
        for scheme in ["explicit", "generalised-α", "Wilson-θ"] {
            let mut s = State::at_rest(&line);
            let mut work = Vec::new();
            let mut gen = GeneralisedAlpha::new(&line, &s, 1.0);
            let mut wilson = WilsonTheta::new(&line, &s, 1.4);
            let mut crossed = None;
            while s.time < 1.5 * arrival {
                let top = speed * (s.time + dt);
                match scheme {
                    "explicit" => explicit_step(&line, &mut s, dt, top, &NodeLoads::default(), &mut work),
                    "generalised-α" => gen.step(&line, &mut s, dt, top, &NodeLoads::default()),
                    _ => wilson.step(&line, &mut s, dt, top, &NodeLoads::default()),
                }
                if crossed.is_none() && *s.v.last().unwrap() >= speed {
                    crossed = Some(s.time);
                }
            }
            let t = crossed.expect("the wave arrives");
            eprintln!("arrival ({scheme}): {t:.4} s vs L/c {arrival:.4} s ({:+.2e})", t / arrival - 1.0);
            assert!((t / arrival - 1.0).abs() < 0.01, "{scheme}: {t} s vs L/c = {arrival} s");
        }
    }
}

/// Closed form of the torsional pendulum's stick-slip limit cycle
/// (docs/dynamics.md): spring k, bit inertia I, static and kinetic torques,
/// top speed Ω. Returns (period s, peak bit speed rad/s, min and max torque N·m).
fn pendulum_cycle(k: f64, inertia: f64, t_s: f64, t_k: f64, omega: f64) -> (f64, f64, f64, f64) {
    let wn = (k / inertia).sqrt();
    let x0 = (t_s - t_k) / k;
    let amp = (x0 * x0 + (omega / wn).powi(2)).sqrt();
    let alpha = (omega / wn).atan2(x0);
    let period = 2.0 * (t_s - t_k) / (k * omega) + (PI + 2.0 * alpha) / wn;
    (period, omega + amp * wn, t_k - k * amp, t_k + k * amp)
}

#[test]
fn a_torsional_pendulum_sticks_and_slips_as_the_closed_form_says() {
    // A massless spring GJ/L (1,000 m of 5-in pipe, its own inertia 10⁻⁶
    // of the bit's), bit inertia 500 kg·m², static 12 kN·m and kinetic
    // 9 kN·m at the bit, the top at 60 rpm. After the first cycle: the
    // period and peak bit speed within 1 %, the spring torque's extremes
    // within 2 % of the closed form (explicit integrator, dt = period/10⁵).
    let j = polar(0.127, 0.108_61);
    let (l, inertia, t_s, t_k, omega) = (1000.0, 500.0, 12e3, 9e3, TAU);
    let k = G * j / l;
    let line = Line::new(&[LineSection { length: l, stiffness: G * j, inertia: 1e-6 * inertia / l, elements: 1 }], inertia).unwrap();
    let (period, peak, t_min, t_max) = pendulum_cycle(k, inertia, t_s, t_k, omega);
    let dt = period / 1e5;
    let friction = [Friction { node: 1, static_limit: t_s, kinetic: t_k, threshold: 0.0, decay: 0.0 }];
    let mut s = State::at_rest(&line);
    let mut work = Vec::new();
    let (mut starts, mut was_stuck) = (Vec::new(), false);
    let (mut v_max, mut tq_min, mut tq_max) = (0.0f64, f64::INFINITY, f64::NEG_INFINITY);
    while s.time < 6.0 * period {
        let top = omega * (s.time + dt);
        explicit_step(&line, &mut s, dt, top, &NodeLoads { friction: &friction, ..NodeLoads::default() }, &mut work);
        if was_stuck && !s.stuck[0] {
            starts.push(s.time);
        }
        was_stuck = s.stuck[0];
        if starts.len() >= 2 {
            v_max = v_max.max(s.v[0]);
            let tq = line.element_force(&s.u, s.top, 0);
            tq_min = tq_min.min(tq);
            tq_max = tq_max.max(tq);
        }
    }
    assert!(starts.len() >= 4, "{starts:?}");
    let measured = (starts[starts.len() - 1] - starts[1]) / (starts.len() - 2) as f64;
    eprintln!("pendulum: period {measured:.5} vs {period:.5}, peak {v_max:.4} vs {peak:.4} rad/s, torque {tq_min:.1}..{tq_max:.1} vs {t_min:.1}..{t_max:.1}");
    assert!((measured / period - 1.0).abs() < 0.01, "period {measured} vs {period}");
    assert!((v_max / peak - 1.0).abs() < 0.01, "peak {v_max} vs {peak}");
    assert!((tq_min - t_min).abs() < 0.02 * t_min.abs().max(t_max), "min torque {tq_min} vs {t_min}");
    assert!((tq_max / t_max - 1.0).abs() < 0.02, "max torque {tq_max} vs {t_max}");
}

#[test]
fn undamped_energy_over_a_hundred_periods() {
    // 4,000 m of pipe in torsion, 200 elements, top held, started in its
    // first mode's shape, no friction or damping, 100 periods of mode 1.
    // Stated (docs/dynamics.md): the explicit (symplectic) scheme's energy
    // oscillates without drift, within 0.5 % at its stable step; the
    // implicit one (ρ∞ = 1) at 50 steps a period conserves it to 0.1 %; at
    // ρ∞ = 0.9 it loses the high modes' share only (< 1 % from a first-mode
    // start); Wilson-θ (θ = 1.4) damps the first mode too.
    let j = polar(0.127, 0.108_61);
    let l = 4000.0;
    let line = Line::new(&[LineSection { length: l, stiffness: G * j, inertia: RHO * j, elements: 200 }], 0.0).unwrap();
    let period = 1.0 / line.natural_frequencies(1)[0];
    let start = || {
        let mut s = State::at_rest(&line);
        let mut x = 0.0;
        for (i, u) in s.u.iter_mut().enumerate() {
            x += line.length[i];
            *u = (PI / 2.0 * x / l).sin();
        }
        s
    };
    let e0 = line.energy(&start().u, &start().v, 0.0);
    // scheme: None explicit, Some(ρ∞) generalised-α, Some(θ > 1) Wilson-θ.
    let run = |implicit: Option<f64>, dt: f64| -> f64 {
        let mut s = start();
        let mut gen = GeneralisedAlpha::new(&line, &s, implicit.unwrap_or(1.0));
        let mut wilson = WilsonTheta::new(&line, &s, implicit.unwrap_or(1.4));
        let mut work = Vec::new();
        let mut worst = 0.0f64;
        while s.time < 100.0 * period {
            match implicit {
                Some(t) if t > 1.0 => wilson.step(&line, &mut s, dt, 0.0, &NodeLoads::default()),
                Some(_) => gen.step(&line, &mut s, dt, 0.0, &NodeLoads::default()),
                None => explicit_step(&line, &mut s, dt, 0.0, &NodeLoads::default(), &mut work),
            }
            worst = worst.max((line.energy(&s.u, &s.v, 0.0) / e0 - 1.0).abs());
        }
        worst
    };
    let explicit = run(None, line.stable_step());
    let implicit = run(Some(1.0), period / 50.0);
    let damped = run(Some(0.9), period / 50.0);
    let wilson = run(Some(1.4), period / 50.0);
    eprintln!("energy over 100 periods: explicit {explicit:.2e}, implicit ρ∞ = 1 {implicit:.2e}, ρ∞ = 0.9 {damped:.2e}, Wilson-θ 1.4 {wilson:.2e}");
    assert!(explicit < 0.005, "explicit {explicit}");
    assert!(implicit < 0.001, "implicit {implicit}");
    assert!(damped < 0.01, "ρ∞ 0.9: {damped}");
    // Wilson-θ damps even the first mode (its numerical damping at 50
    // steps a period): stated, bounded at 20 %.
    assert!(wilson > 1e-4 && wilson < 0.2, "Wilson-θ: {wilson}");
}

#[test]
fn off_bottom_stick_slip_meets_the_aarsnes_shor_bounds() {
    // 4,000 m of 5-in pipe lying on the low side of a horizontal hole
    // (w_c = 240 N/m buoyed, contact radius 63.5 mm), 400 elements, static
    // friction μ_s = 0.3 and kinetic μ_k = 0.21 (f_rat = 0.7) at every node,
    // the static limit holding up to 24 rpm (the velocity threshold above
    // the top's speed, so that the build-up creeps in the static regime as
    // the bound's derivation assumes), the bit off bottom, the top drive
    // stiff at 20 rpm from rest. Aarsnes
    // and Shor (reference/osdc/aarsnes.txt, eqs. 27 and 30): the break-off
    // torque τ_max = Σ μ_s w_c r_c Δx within 10 %; the surface torque at
    // stick onset (its minima once the cycle has formed) within 15 % of
    // τ_min = τ_max (1 − 2 (1 − f_rat)) within 15 % of τ_min, every cycle.
    // Without damping the stick-slip does not die out: cycles to the end
    // of the 240 s run.
    let j = polar(0.127, 0.108_61);
    let (l, n) = (4000.0, 400);
    let (wc, rc, mu_s, mu_k) = (240.0, 0.0635, 0.3, 0.21);
    let line = Line::new(&[LineSection { length: l, stiffness: G * j, inertia: RHO * j, elements: n }], 0.0).unwrap();
    let omega = 20.0 / 60.0 * TAU;
    // Node i carries the contact of the half elements on either side.
    let friction: Vec<Friction> = (0..n)
        .map(|i| {
            let dx = 0.5 * line.length[i] + if i + 1 < n { 0.5 * line.length[i + 1] } else { 0.0 };
            Friction { node: i + 1, static_limit: mu_s * wc * rc * dx, kinetic: mu_k * wc * rc * dx, threshold: 1.2 * omega, decay: 0.0 }
        })
        .collect();
    let tau_max: f64 = friction.iter().map(|f| f.static_limit).sum();
    let tau_min = tau_max * (1.0 - 2.0 * (1.0 - mu_k / mu_s));
    let dt = line.stable_step();
    let mut s = State::at_rest(&line);
    s.stuck.iter_mut().for_each(|x| *x = true);
    let mut work = Vec::new();
    let (mut torque, mut times) = (Vec::new(), Vec::new());
    while s.time < 240.0 {
        let top = omega * (s.time + dt);
        explicit_step(&line, &mut s, dt, top, &NodeLoads { friction: &friction, ..NodeLoads::default() }, &mut work);
        torque.push(line.element_force(&s.u, s.top, 0));
        times.push(s.time);
    }
    let peak = torque.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // The cycles: from one break-off (the torque up within 5 % of τ_max)
    // to the next; the torque's minimum in each is its stick onset.
    // (A break-off counts once the torque has fallen below 60 % since the last.)
    let mut high = Vec::new();
    let mut armed = true;
    for (k, &t) in torque.iter().enumerate() {
        if armed && t >= 0.95 * tau_max {
            high.push(k);
            armed = false;
        } else if t < 0.6 * tau_max {
            armed = true;
        }
    }
    let minima: Vec<(f64, f64)> = high
        .windows(2)
        .map(|w| {
            let k = (w[0]..w[1]).min_by(|&a, &b| torque[a].total_cmp(&torque[b])).unwrap();
            (times[k], torque[k])
        })
        .collect();
    eprintln!(
        "Aarsnes–Shor: break-off {peak:.0} vs τ_max {tau_max:.0} N·m; per-cycle minima {:?} vs τ_min {tau_min:.0}",
        minima.iter().map(|m| (m.0.round(), m.1.round())).collect::<Vec<_>>()
    );
    assert!((peak / tau_max - 1.0).abs() < 0.10, "break-off {peak} vs {tau_max}");
    assert!(minima.len() >= 5, "stick-slip cycles: {minima:?}");
    for m in &minima {
        assert!((m.1 - tau_min).abs() < 0.15 * tau_min, "minimum {m:?} vs τ_min {tau_min}");
    }
    let last = minima.last().unwrap();
    assert!(last.0 > 180.0, "without damping the cycle persists: {minima:?}");
}

/// The string of the Stribeck tests: 4,000 m of 5-in pipe on the low side
/// of a horizontal hole (w_c 240 N/m, r_c 63.5 mm), 400 elements, friction
/// decaying from μ_s 0.3 to μ_k 0.21 with ω_s = 1 rad/s, fluid damping
/// 0.2 N·m·s a metre: its chain, the string length each node stands for,
/// the friction at its nodes (numbered from `first`), and Ω_c.
struct StribeckString {
    line: Line,
    dx: Vec<f64>,
    friction: Vec<Friction>,
    critical: f64,
}

const STRIBECK_DAMPING: f64 = 0.2;

fn stribeck_string(first: usize) -> StribeckString {
    let j = polar(0.127, 0.108_61);
    let n = 400;
    let (wc, rc, mu_s, mu_k, omega_s) = (240.0, 0.0635, 0.3, 0.21, 1.0);
    let line = Line::new(&[LineSection { length: 4000.0, stiffness: G * j, inertia: RHO * j, elements: n }], 0.0).unwrap();
    let dx: Vec<f64> = (0..n).map(|i| 0.5 * line.length[i] + if i + 1 < n { 0.5 * line.length[i + 1] } else { 0.0 }).collect();
    let friction = (0..n)
        .map(|i| Friction { node: i + first, static_limit: mu_s * wc * rc * dx[i], kinetic: mu_k * wc * rc * dx[i], threshold: 0.0, decay: omega_s })
        .collect();
    let critical = omega_s * (rc * wc * (mu_s - mu_k) / (STRIBECK_DAMPING * omega_s)).ln();
    StribeckString { line, dx, friction, critical }
}

#[test]
fn stick_slip_stops_above_the_rpm_the_damping_and_friction_decay_predict() {
    // 4,000 m of 5-in pipe on the low side of a horizontal hole (w_c 240
    // N/m, r_c 63.5 mm), 400 elements; friction decaying from static μ_s 0.3
    // to kinetic μ_k 0.21 with the sliding speed (Stribeck, decay speed
    // ω_s = 1 rad/s: F(ω) = r w_c (μ_k + Δμ e^(−ω/ω_s)) a metre) and viscous
    // fluid damping c = 0.2 N·m·s a metre. Steady rotation at Ω is stable
    // where the net damping c + dF/dω is positive everywhere
    // (docs/dynamics.md): Ω > Ω_c = ω_s ln(r w_c Δμ / (c ω_s)) = 1.92 rad/s
    // (18.4 rpm). Started from the steady state with a 5 % velocity
    // perturbation: at 0.9 Ω_c it grows into stick-slip (the bit stops);
    // at 1.1 Ω_c it dies out (the bit's swing over the last 20 s below 1 %
    // of Ω); at 1.3 Ω_c without the damping it grows into stick-slip.
    let StribeckString { line, dx, friction, critical } = stribeck_string(1);
    let (l, n, c) = (4000.0, line.len(), STRIBECK_DAMPING);
    assert!((critical - 1.92).abs() < 0.01, "{critical}");
    let run = |omega: f64, damped: bool| -> (f64, f64) {
        let damping: Vec<f64> = dx.iter().map(|d| if damped { c * d } else { 0.0 }).collect();
        // The steady state: every node at Ω, twisted so that each element
        // carries the friction and damping of the nodes below it.
        let mut s = State::at_rest(&line);
        let per_node: Vec<f64> = (0..n).map(|i| friction[i].limit(omega) + damping[i] * omega).collect();
        let mut below: f64 = per_node.iter().sum();
        let (mut angle, mut x) = (0.0, 0.0);
        for (i, load) in per_node.iter().enumerate() {
            angle -= below / line.spring[i];
            below -= load;
            x += line.length[i];
            s.u[i] = angle;
            s.v[i] = omega * (1.0 + 0.05 * (PI / 2.0 * x / l).sin());
        }
        let dt = line.stable_step();
        let mut work = Vec::new();
        let (mut lo, mut hi, mut stopped) = (f64::INFINITY, f64::NEG_INFINITY, false);
        let loads = NodeLoads { damping: &damping, friction: &friction, ..NodeLoads::default() };
        while s.time < 80.0 {
            let top = omega * (s.time + dt);
            explicit_step(&line, &mut s, dt, top, &loads, &mut work);
            let bit = s.v[n - 1];
            stopped |= bit <= 0.0;
            if s.time > 60.0 {
                lo = lo.min(bit);
                hi = hi.max(bit);
            }
        }
        (if stopped { 0.0 } else { lo }, (hi - lo) / (2.0 * omega))
    };
    let (slow_min, _) = run(0.9 * critical, true);
    let (fast_min, fast_swing) = run(1.1 * critical, true);
    let (free_min, _) = run(1.3 * critical, false);
    eprintln!("Ω_c {critical:.3} rad/s: below, the bit's lowest speed {slow_min:.3}; above, {fast_min:.3} with swing {fast_swing:.2e} of Ω; undamped above, {free_min:.3}");
    assert!(slow_min <= 0.0, "below Ω_c the bit should stop: {slow_min}");
    assert!(fast_min > 0.0 && fast_swing < 0.01, "above Ω_c the perturbation should die out: swing {fast_swing}");
    assert!(free_min <= 0.0, "without damping the bit should stop: {free_min}");
}

#[test]
fn slow_pickup_and_rotation_settle_to_the_soft_string() {
    // The seed-001 extended-reach well (7,000 m, bit at 22,840 ft), meshed
    // at 10 m (no tool-joint nodes), as axial and torsional chains, the
    // wall forces at the nodes those of the soft string for the same
    // operation, Coulomb friction μN (static = kinetic: no stick-slip).
    // Rotating off bottom at 120 rpm from rest: the surface torque,
    // averaged over the last 20 s of 60, within 2 % of the soft string's.
    // Picking up at 0.3 m/s from the hanging equilibrium: the top tension,
    // averaged likewise, within 2 % of the soft string's.
    let (traj, string, hole, fluid) = er_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 22_840.0 * FT, &MeshOptions { step: 10.0, joint_nodes: false }).unwrap();
    let chains = string_chains(&mesh, 0.0).unwrap();
    let model = SoftStringModel::new(&mesh, &SoftStringOptions::default()).unwrap();
    let n = chains.torsion.len();
    let mu = |i: usize, rotational: bool| {
        let e = &mesh.elements[i];
        if rotational {
            e.mu_rotational
        } else {
            e.mu_axial
        }
    };
    // Rotating off bottom.
    let soft = model.solve(&LoadCase::rotate_off_bottom(120.0)).unwrap();
    let friction: Vec<Friction> = (0..n)
        .map(|i| {
            let t = mu(i, true) * soft.nodes[i + 1].wall_force_node * chains.contact_radius[i];
            Friction { node: i + 1, static_limit: t, kinetic: t, threshold: 0.0, decay: 0.0 }
        })
        .collect();
    let omega = 120.0 / 60.0 * std::f64::consts::TAU;
    let dt = chains.torsion.stable_step();
    let mut s = State::at_rest(&chains.torsion);
    let mut work = Vec::new();
    let (mut sum, mut count) = (0.0, 0);
    let loads = NodeLoads { friction: &friction, ..NodeLoads::default() };
    while s.time < 60.0 {
        let top = omega * (s.time + dt);
        explicit_step(&chains.torsion, &mut s, dt, top, &loads, &mut work);
        if s.time > 40.0 {
            sum += chains.torsion.element_force(&s.u, s.top, 0);
            count += 1;
        }
    }
    let torque = sum / count as f64;
    let expected = soft.nodes[0].torque;
    eprintln!("rotating off bottom: chain {torque:.0} N·m vs soft string {expected:.0} ({:+.2} %)", 100.0 * (torque / expected - 1.0));
    assert!((torque / expected - 1.0).abs() < 0.02, "{torque} vs {expected}");
    // Pickup.
    let soft = model.solve(&LoadCase::trip_out(0.3)).unwrap();
    let friction: Vec<Friction> = (0..n)
        .map(|i| {
            let f = mu(i, false) * soft.nodes[i + 1].wall_force_node;
            Friction { node: i + 1, static_limit: f, kinetic: f, threshold: 0.0, decay: 0.0 }
        })
        .collect();
    let line = &chains.axial;
    let mut s = State::hanging(line, &chains.gravity);
    let dt = line.stable_step();
    let (mut sum, mut count) = (0.0, 0);
    let loads = NodeLoads { external: &chains.gravity, friction: &friction, ..NodeLoads::default() };
    while s.time < 60.0 {
        let top = -0.3 * (s.time + dt);
        explicit_step(line, &mut s, dt, top, &loads, &mut work);
        if s.time > 40.0 {
            sum -= line.element_force(&s.u, s.top, 0);
            count += 1;
        }
    }
    let tension = sum / count as f64;
    let expected = soft.top_tension_n;
    eprintln!("pickup: chain {tension:.0} N vs soft string {expected:.0} ({:+.2} %)", 100.0 * (tension / expected - 1.0));
    assert!((tension / expected - 1.0).abs() < 0.02, "{tension} vs {expected}");
}

#[test]
fn a_top_drive_holds_its_speed_and_bounds_stick_slip_as_predicted() {
    // The 4,000 m string of the Stribeck test (400 elements, friction
    // decaying from μ_s 0.3 to μ_k 0.21 with ω_s = 1 rad/s, damping 0.2
    // N·m·s/m), now turned by a top drive of 1,000 kg·m² under a PI speed
    // controller (60 kN·m limit) instead of a prescribed speed. (1) Stiff
    // controller (bandwidth 5 rad/s), set to 1.3 Ω_c, from rest: after 60 s
    // the top drive's speed within 0.5 % of the set point and the motor
    // torque within 2 % of the string's steady torque (friction and damping
    // at that speed). (2) The Stribeck test's prediction with the stiff top
    // drive as the boundary: from the steady state with a 5 % perturbation,
    // stick-slip at 0.9 Ω_c (the bit stops), none at 1.1 Ω_c; the mean speed
    // held within 2 %. Soft torque (P gain = the pipe's torsional impedance
    // ρcJ, integral rate 0.5 /s) is run beside it and only its mean speed
    // checked: on this string (velocity weakening along all 4,000 m) it
    // does not cure the stick-slip (docs/dynamics.md).
    use drillstring::dynamics::top_drive::TopDrive;
    // Node 1 is the top drive; the string's nodes are 2..=n+1.
    let StribeckString { line: string, dx, friction, critical } = stribeck_string(2);
    let (l, n) = (4000.0, string.len());
    let j = polar(0.127, 0.108_61);
    let line = string.clone().with_top_node(1000.0, 0.0);
    let damping: Vec<f64> = std::iter::once(0.0).chain(dx.iter().map(|d| STRIBECK_DAMPING * d)).collect();
    let steady_torque = |omega: f64| -> f64 { (0..n).map(|i| friction[i].limit(omega) + damping[i + 1] * omega).sum() };
    let dt = line.stable_step();
    // Returns the top drive's final speed and, over the last 20 s, its mean
    // speed, the bit's lowest and highest speed and the mean motor torque.
    let simulate = |td: &mut TopDrive, set: f64, s: &mut State, until: f64| -> (f64, f64, f64, f64, f64) {
        let mut external = vec![0.0; n + 1];
        let mut work = Vec::new();
        let (mut bit_min, mut bit_max, mut torque_sum, mut speed_sum, mut count) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0, 0);
        while s.time < until {
            external[0] = td.torque(set, s.v[0], dt);
            let loads = NodeLoads { external: &external, damping: &damping, friction: &friction, springs: &[] };
            explicit_step(&line, s, dt, 0.0, &loads, &mut work);
            if s.time > until - 20.0 {
                bit_min = bit_min.min(s.v[n]);
                bit_max = bit_max.max(s.v[n]);
                torque_sum += external[0];
                speed_sum += s.v[0];
                count += 1;
            }
        }
        (s.v[0], speed_sum / count as f64, bit_min, bit_max, torque_sum / count as f64)
    };
    // (1) From rest.
    let set = 1.3 * critical;
    let mut td = TopDrive::stiff(1000.0, 5.0, 60e3);
    let mut s = State::at_rest(&line);
    let (speed, _, _, _, torque) = simulate(&mut td, set, &mut s, 60.0);
    eprintln!("top drive: {speed:.4} rad/s vs set {set:.4}; motor {torque:.0} vs steady {:.0} N·m", steady_torque(set));
    assert!((speed / set - 1.0).abs() < 0.005, "{speed} vs {set}");
    assert!((torque / steady_torque(set) - 1.0).abs() < 0.02, "{torque} vs {}", steady_torque(set));
    // (2) The Stribeck prediction with the top drive as the boundary, from
    // the steady state with a 5 % perturbation: stick-slip at 0.9 Ω_c, none
    // at 1.1 Ω_c.
    let impedance = RHO * (G / RHO).sqrt() * j;
    for (factor, expect_stick) in [(0.9, true), (1.1, false)] {
        let set = factor * critical;
        let start = || {
            let mut s = State::at_rest(&line);
            let per_node: Vec<f64> = (0..n).map(|i| friction[i].limit(set) + damping[i + 1] * set).collect();
            let (mut below, mut angle, mut x) = (per_node.iter().sum::<f64>(), 0.0, 0.0);
            s.v[0] = set;
            for (i, load) in per_node.iter().enumerate() {
                angle -= below / line.spring[i + 1];
                below -= load;
                x += string.length[i];
                s.u[i + 1] = angle;
                s.v[i + 1] = set * (1.0 + 0.05 * (PI / 2.0 * x / l).sin());
            }
            s
        };
        let controllers = [("stiff", TopDrive::stiff(1000.0, 5.0, 60e3)), ("soft torque", TopDrive::soft_torque(1000.0, impedance, 0.5, 60e3))];
        for (name, mut td) in controllers {
            let mut s = start();
            // The integral starts holding the steady torque.
            td.integral = steady_torque(set) / td.ki;
            let (_, mean, bit_min, bit_max, _) = simulate(&mut td, set, &mut s, 120.0);
            eprintln!(
                "{factor} Ω_c, {name}: over the last 20 s the top drive's mean speed {mean:.3} rad/s (set {set:.3}), the bit's {bit_min:.3}–{bit_max:.3}"
            );
            assert!((mean / set - 1.0).abs() < 0.02, "{name}: the mean speed {mean} should hold the set {set}");
            if name == "stiff" {
                if expect_stick {
                    assert!(bit_min <= 0.0, "the bit should stop below Ω_c: {bit_min}");
                } else {
                    assert!(bit_min > 0.9 * set, "the bit should keep turning above Ω_c: {bit_min}");
                }
            }
        }
    }
}

#[test]
fn steady_surge_and_swab_in_a_concentric_annulus() {
    // 5-in pipe in 8.5-in hole, 1.2 SG mud of 30 mPa·s. (1) Laminar: the
    // closed form (Couette + Lamb's annular Poiseuille flow) against a
    // finite-difference solution of μ (1/r)(r u′)′ = −G with u(r₁) = wall,
    // u(r₂) = 0 (4,000 cells), for a pressure gradient and a moving wall,
    // the flow within 10⁻⁵. (2) The narrow-slot limit (gap 1 % of the
    // radius): flow per gradient 2πr h³/(12μ) and clinging ½ within 1 %.
    // (3) Closed-end pipe run in at 0.3 m/s: laminar (Re < 2,100), the
    // surge gradient carries exactly the displaced flow, and swab at the
    // same speed is its negative. (4) At 3 m/s the flow is turbulent and
    // the gradient is the Blasius–Darcy–Weisbach closed form on the
    // hydraulic diameter with the effective speed (mean minus clinging
    // share of the wall's).
    use drillstring::dynamics::surge::Annulus;
    let ann = Annulus { inner: 0.127, outer: 0.2159, density: 1200.0, viscosity: 0.03 };
    let (r1, r2) = (0.5 * ann.inner, 0.5 * ann.outer);
    let numeric = |g: f64, wall: f64| -> f64 {
        // u on r_k = r1 + k h; (r u')' = −G r/μ, central differences.
        let m = 4000;
        let h = (r2 - r1) / m as f64;
        let r = |k: f64| r1 + k * h;
        let (mut a, mut b, mut c, mut d) = (vec![0.0; m + 1], vec![0.0; m + 1], vec![0.0; m + 1], vec![0.0; m + 1]);
        b[0] = 1.0;
        d[0] = wall;
        b[m] = 1.0;
        for k in 1..m {
            let (rm, rp) = (r(k as f64 - 0.5), r(k as f64 + 0.5));
            a[k] = rm;
            c[k] = rp;
            b[k] = -(rm + rp);
            d[k] = -g / ann.viscosity * r(k as f64) * h * h;
        }
        for k in 1..=m {
            let w = a[k] / b[k - 1];
            b[k] -= w * c[k - 1];
            d[k] -= w * d[k - 1];
        }
        let mut u = vec![0.0; m + 1];
        u[m] = d[m] / b[m];
        for k in (0..m).rev() {
            u[k] = (d[k] - c[k] * u[k + 1]) / b[k];
        }
        (0..m).map(|k| std::f64::consts::PI * (r(k as f64) * u[k] + r(k as f64 + 1.0) * u[k + 1]) * h).sum()
    };
    for (g, wall) in [(500.0, 0.0), (0.0, -0.5), (800.0, -0.3)] {
        let exact = ann.couette(wall) + g * ann.poiseuille();
        let fd = numeric(g, wall);
        assert!((fd - exact).abs() < 1e-5 * exact.abs().max(1e-6), "G {g}, wall {wall}: {fd} vs {exact}");
    }
    let slot = Annulus { inner: 0.2, outer: 0.202, ..ann };
    let gap: f64 = 0.001;
    let per_gradient = std::f64::consts::TAU * 0.1005 * gap.powi(3) / (12.0 * ann.viscosity);
    assert!((slot.poiseuille() / per_gradient - 1.0).abs() < 0.01, "{} vs {per_gradient}", slot.poiseuille());
    assert!((slot.clinging() - 0.5).abs() < 0.01, "{}", slot.clinging());
    let speed = 0.3;
    let displaced = speed * std::f64::consts::FRAC_PI_4 * ann.inner * ann.inner;
    let g = ann.closed_pipe_surge(speed, 1.0);
    assert!(ann.reynolds(displaced, -speed) < 2100.0);
    assert!((ann.couette(-speed) + g * ann.poiseuille() - displaced).abs() < 1e-12, "the gradient carries the displaced flow");
    assert!((ann.closed_pipe_surge(-speed, 1.0) + g).abs() < 1e-9 * g);
    let fast = 3.0;
    let q = fast * std::f64::consts::FRAC_PI_4 * ann.inner * ann.inner;
    let v = q / ann.area() + ann.clinging() * fast;
    let dh = ann.outer - ann.inner;
    let re = ann.density * v * dh / ann.viscosity;
    assert!(re > 2100.0, "Re {re}");
    let blasius = 0.316 * re.powf(-0.25) * ann.density * v * v / (2.0 * dh);
    let gt = ann.closed_pipe_surge(fast, 1.0);
    eprintln!("surge: 0.3 m/s {g:.1} Pa/m laminar; 3 m/s {gt:.1} Pa/m (Re {re:.0}, laminar would be {:.1})", ann.laminar_gradient(q, -fast));
    assert!((gt - blasius.max(ann.laminar_gradient(q, -fast))).abs() < 1e-9 * gt);
}

#[test]
fn rainflow_counts_the_astm_example_and_miner_sums_damage() {
    // ASTM E1049-85, § 5.4.4 and its figure 6: the history −2, 1, −3, 5,
    // −1, 3, −4, 4, −2 counts ranges 3 (½), 4 (1½), 6 (½), 8 (1) and 9 (½)
    // — 4 cycles. A sine of stress range S repeated n times gives n cycles
    // of S (½ + … + ½ at the ends), so Miner's damage is n S^m / C; below
    // the endurance limit none.
    use drillstring::dynamics::fatigue::{rainflow, SnCurve};
    let cycles = rainflow(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
    let count = |range: f64| cycles.iter().filter(|c| (c.range - range).abs() < 1e-12).map(|c| c.count).sum::<f64>();
    for (range, expected) in [(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5), (5.0, 0.0), (7.0, 0.0)] {
        assert_eq!(count(range), expected, "range {range}: {cycles:?}");
    }
    assert_eq!(cycles.iter().map(|c| c.count).sum::<f64>(), 4.0);
    let (s, n) = (200e6, 1000);
    let history: Vec<f64> = (0..=n * 20).map(|k| 0.5 * s * (TAU * k as f64 / 20.0).sin() + 50e6).collect();
    let cycles = rainflow(&history);
    let total: f64 = cycles.iter().filter(|c| (c.range - s).abs() < 1e-6 * s).map(|c| c.count).sum();
    assert!((total - n as f64).abs() <= 1.0, "{total} cycles of the full range");
    let sn = SnCurve { m: 3.0, c: 2e12 * 1e18, endurance: 0.0 };
    let d = sn.damage(&cycles);
    let expected = n as f64 * s.powi(3) / sn.c;
    assert!((d / expected - 1.0).abs() < 1e-3, "{d} vs {expected}");
    assert_eq!(SnCurve { endurance: 2.5e8, ..sn }.damage(&cycles), 0.0);
}

#[test]
fn heave_in_slips_drives_the_bit_as_the_continuous_bar_says() {
    // 3,000 m of 5-in pipe hanging in the slips of a heaving rig (seed 002):
    // the top moves H sin ωt with H = 1 m and a 4 s period; the bit is free
    // (off bottom). The continuous bar's steady response is
    // u(x) = H cos(k(L − x))/cos(kL), so the bit moves H/|cos kL|
    // (kL = ωL/c = 0.919: 1.65 m). The chain at 10 m elements with 2 %
    // damping of the first mode (to let the start's transient die), after
    // 200 s: the bit's amplitude within 2 %. Implicit generalised-α at 10 ms.
    let a = area(0.127, 0.108_61);
    let (l, h) = (3000.0, 1.0);
    let line = Line::new(&[LineSection { length: l, stiffness: E * a, inertia: RHO * a, elements: 300 }], 0.0).unwrap();
    let c = (E / RHO).sqrt();
    let omega = TAU / 4.0;
    let expected = h / (omega * l / c).cos().abs();
    let w1 = TAU * line.natural_frequencies(1)[0];
    let damping: Vec<f64> = line.mass.iter().map(|m| 2.0 * 0.02 * w1 * m).collect();
    let dt = 0.01;
    let mut s = State::at_rest(&line);
    let mut gen = GeneralisedAlpha::new(&line, &s, 0.9);
    let loads = NodeLoads { damping: &damping, ..NodeLoads::default() };
    let mut amplitude = 0.0f64;
    while s.time < 200.0 {
        let top = h * (omega * (s.time + dt)).sin();
        gen.step(&line, &mut s, dt, top, &loads);
        if s.time > 180.0 {
            amplitude = amplitude.max(s.u[line.len() - 1].abs());
        }
    }
    eprintln!("heave: bit amplitude {amplitude:.4} m vs H/|cos kL| {expected:.4} m");
    assert!((amplitude / expected - 1.0).abs() < 0.02, "{amplitude} vs {expected}");
}

#[test]
fn a_stand_pulled_on_a_hook_spring() {
    // 2,000 m of 5-in pipe (buoyed 240 N/m, no wall friction) hanging from
    // a hook and top drive of 30 t on a suspension of 5 MN/m below the
    // block. (1) Hanging still, from slack springs with damping: the hook
    // sinks W/k_h and the bit W/k_h + the string's stretch Σ T_e/k_e, W the
    // whole weight (hook included), within 0.1 %. (2) A stand of 27 m pulled
    // at 0.5 m/s with 0.25 m/s² ramps: the block travels 27 m exactly
    // (Simpson per step, steps at the corners), and after it the bit has
    // come up 27 m within 1 mm.
    use drillstring::dynamics::block::BlockProfile;
    let a = area(0.127, 0.108_61);
    let (l, n, hook, k_h, w) = (2000.0, 200, 30e3, 5e6, 240.0);
    let line = Line::new(&[LineSection { length: l, stiffness: E * a, inertia: RHO * a, elements: n }], 0.0).unwrap().with_top_node(hook, k_h);
    let g = 9.80665;
    let mut gravity: Vec<f64> =
        (0..=n).map(|i| if i == 0 { hook * g } else { w * 0.5 * (line.length[i] + line.length.get(i + 1).copied().unwrap_or(0.0)) }).collect();
    gravity[0] += w * 0.5 * line.length[1];
    let total: f64 = gravity.iter().sum();
    // Element i (from node i − 1 to node i) carries the weight of nodes i.. below it.
    let stretch: f64 = (1..=n).map(|i| gravity[i..].iter().sum::<f64>() / line.spring[i]).sum();
    let w1 = TAU * line.natural_frequencies(1)[0];
    let damping: Vec<f64> = line.mass.iter().map(|m| 2.0 * 0.2 * w1 * m).collect();
    let dt = 0.005;
    let mut s = State::at_rest(&line);
    let mut gen = GeneralisedAlpha::new(&line, &s, 0.9);
    let loads = NodeLoads { external: &gravity, damping: &damping, ..NodeLoads::default() };
    while s.time < 120.0 {
        gen.step(&line, &mut s, dt, 0.0, &loads);
    }
    let (hook_sink, bit_sink) = (s.u[0], s.u[n]);
    eprintln!("hook {hook_sink:.5} m vs {:.5}; bit {bit_sink:.5} m vs {:.5}", total / k_h, total / k_h + stretch);
    assert!((hook_sink / (total / k_h) - 1.0).abs() < 1e-3);
    assert!((bit_sink / (total / k_h + stretch) - 1.0).abs() < 1e-3);
    let stand = BlockProfile::Stand { length: 27.0, speed: -0.5, accel: 0.25, start: 1.0 };
    let (mut block, t0, bit0) = (0.0, s.time, s.u[n]);
    while s.time < t0 + 120.0 {
        let next = stand.advance(block, s.time - t0, dt);
        gen.step(&line, &mut s, dt, next, &loads);
        block = next;
    }
    eprintln!("block {block:.9} m; bit came up {:.5} m", bit0 - s.u[n]);
    assert!((block + 27.0).abs() < 1e-9, "{block}");
    assert!((bit0 - s.u[n] - 27.0).abs() < 1e-3, "{}", bit0 - s.u[n]);
}

#[test]
fn trip_pressure_splits_and_follows_the_moving_string() {
    // Seed 002's static surge model at every instant (docs/dynamics.md,
    // "Trip pressure"). 5-in pipe (bore 0.1086 m) in 8½-in hole, mud
    // 1,200 kg/m³ and 30 mPa·s, 2,000 m.
    // (1) Open end, laminar (0.2 m/s in): the annulus share f from the
    //     balance of the two paths' linear laws, (f Q_s − Q_w)/P_a =
    //     k_b ((1 − f) Q_s + v A_b), k_b = 128 μ/(π d⁴) — within 10⁻⁹; the
    //     closed end is `closed_pipe_surge` (10⁻¹²).
    // (2) Open end, turbulent (2 m/s, 3 mPa·s): both paths lose the same
    //     pressure (10⁻⁹ of it).
    // (3) A stand of 27 m pulled at 0.5 m/s (0.25 m/s² ramps) on the axial
    //     chain (200 elements, light damping), closed end: the swab at the
    //     bit from the nodes' own speeds equals the steady closed form at
    //     0.5 m/s during the cruise (1 %), is larger in size while the
    //     string's stretch changes (the bit overshoots the block), and goes
    //     to zero when the string stops.
    use drillstring::dynamics::block::BlockProfile;
    use drillstring::dynamics::surge::Annulus;
    use drillstring::dynamics::trip_pressure::{trip_pressure, PipeEnd, Segment};
    let (od, bore, hole, l) = (0.127, 0.1086, 0.2159, 2000.0);
    let annulus = Annulus { inner: od, outer: hole, density: 1200.0, viscosity: 0.03 };
    let one = [Segment { length: l, annulus, bore }];
    let v = 0.2;
    let (a_o, a_b) = (PI / 4.0 * od * od, PI / 4.0 * bore * bore);
    let q_s = v * (a_o - a_b);
    let k_b = 128.0 * annulus.viscosity / (PI * bore.powi(4));
    let (p_a, q_w) = (annulus.poiseuille(), annulus.couette(-v));
    let expected = (k_b * (q_s + v * a_b) + q_w / p_a) / (q_s * (1.0 / p_a + k_b));
    let open = trip_pressure(&one, &[v], PipeEnd::Open);
    eprintln!("laminar open end: annulus share {:.9} (closed form {expected:.9}), surge {:.0} Pa", open.annulus_share, open.surge);
    assert!((open.annulus_share - expected).abs() < 1e-9);
    assert!((open.surge - (expected * q_s - q_w) / p_a * l).abs() < 1e-9 * open.surge.abs());
    let closed = trip_pressure(&one, &[v], PipeEnd::Closed);
    assert!((closed.surge - annulus.closed_pipe_surge(v, l)).abs() < 1e-12 * closed.surge.abs());
    assert!(closed.surge > open.surge && open.surge > 0.0);
    let thin = [Segment { length: l, annulus: Annulus { viscosity: 0.003, ..annulus }, bore }];
    let fast = trip_pressure(&thin, &[2.0], PipeEnd::Open);
    let q = 2.0 * (a_o - a_b);
    let bore_loss = thin[0].bore_gradient((1.0 - fast.annulus_share) * q, 2.0) * l;
    eprintln!("turbulent open end: share {:.4}, annulus {:.0} Pa, bore {bore_loss:.0} Pa", fast.annulus_share, fast.surge);
    assert!((fast.surge - bore_loss).abs() < 1e-9 * fast.surge.abs());
    // (3) The stand on the axial chain.
    let n = 200;
    let a = area(od, bore);
    let line = Line::new(&[LineSection { length: l, stiffness: E * a, inertia: RHO * a, elements: n }], 0.0).unwrap();
    let w1 = TAU * line.natural_frequencies(1)[0];
    let damping: Vec<f64> = line.mass.iter().map(|m| 2.0 * 0.05 * w1 * m).collect();
    let segments: Vec<Segment> = (0..n).map(|_| Segment { length: l / n as f64, annulus, bore }).collect();
    let stand = BlockProfile::Stand { length: 27.0, speed: -0.5, accel: 0.25, start: 1.0 };
    let dt = line.stable_step();
    let mut s = State::at_rest(&line);
    let mut work = Vec::new();
    let (mut block, mut peak, mut cruise, mut last) = (0.0, 0.0f64, Vec::new(), 0.0);
    let loads = NodeLoads { damping: &damping, ..NodeLoads::default() };
    while s.time < 100.0 {
        let next = stand.advance(block, s.time, dt);
        explicit_step(&line, &mut s, dt, next, &loads, &mut work);
        block = next;
        // Each element moves at the mean of its nodes' speeds.
        let speeds: Vec<f64> = (0..n).map(|e| 0.5 * (if e == 0 { stand.speed(s.time) } else { s.v[e - 1] } + s.v[e])).collect();
        let swab = trip_pressure(&segments, &speeds, PipeEnd::Closed).surge;
        peak = peak.min(swab);
        // Cruise: 2 s after the ramp (at 3 s) until the slowing (at 55 s).
        if (20.0..50.0).contains(&s.time) {
            cruise.push(swab);
        }
        last = swab;
    }
    let steady = annulus.closed_pipe_surge(-0.5, l);
    let mean = cruise.iter().sum::<f64>() / cruise.len() as f64;
    eprintln!("stand: swab in cruise {mean:.0} Pa (steady {steady:.0}), peak {peak:.0} Pa, at rest {last:.2} Pa");
    assert!((mean / steady - 1.0).abs() < 0.01);
    assert!(peak < steady && last.abs() < 1e-3 * steady.abs());
}

#[test]
fn a_top_drive_reflects_torsional_waves_as_its_impedance_predicts() {
    // A wave packet of 1 Hz torsional waves (Gaussian envelope, σ = 1.5
    // wavelengths) runs up 5-in pipe (10 m elements) into a top drive held
    // at zero speed by its controller. At a station 2 km down the up- and
    // down-going waves are split by the characteristics, v ∓ T/Z (T = −GJ
    // θ′, tension positive; the torque taken at the step's middle, where
    // semi-implicit Euler's velocities are), and the reflected share of
    // the energy is compared with the closed form ∫ |r(ω)|² S(ω) dω /
    // ∫ S(ω) dω, r = (Z − Z_td)/(Z + Z_td), Z_td = k_p + i(ωJ − k_i/ω), S
    // the packet's Gaussian spectrum (docs/dynamics.md, "Top drive"): within
    // 0.002 of the incident energy (measured: 4·10⁻⁴ at most) for a
    // 1,000 kg·m² top drive under the stiff controller (|r(ω₀)| = 0.945),
    // soft torque with a slow integral (0.995: the inertia still reflects)
    // and soft torque tuned to 1 Hz (k_i = J ω₀², r(ω₀) = 0: half the
    // packet's energy, its spectrum's wings, still comes back), and for
    // the limits of a light top (1 kg·m²) that is free (r = 1), a matched
    // damper (k_p = Z) and half of one (r = 1/3). The incident energy is
    // the packet's (1 %).
    let (od, id) = (0.127f64, 0.108_61f64);
    let j = PI / 32.0 * (od.powi(4) - id.powi(4));
    let (c, z) = ((G / RHO).sqrt(), j * (G * RHO).sqrt());
    let omega0 = TAU;
    let k0 = omega0 / c;
    let sigma = 1.5 * TAU / k0;
    // The station above the packet, the packet 4σ below it; the run lasts
    // until the reflected packet's tail has passed the station and 25 s
    // more (the tuned top drive is a resonator, J against k_i, that rings
    // down over 2J/(k_p + Z) = 3.4 s), and the string reaches far enough
    // below the packet (4.5σ and 40 km) that nothing comes back up from
    // its bottom within the run.
    let (h, station, ring_down) = (10.0, 2_000.0, 25.0);
    let x0 = station + 4.0 * sigma;
    let elements = ((x0 + 4.5 * sigma + 40_000.0) / h).ceil() as usize;
    let length = elements as f64 * h;
    let packet = |x: f64| (-(x - x0).powi(2) / (2.0 * sigma * sigma)).exp() * (k0 * (x - x0)).cos();
    let inertia = 1000.0;
    let controllers = [
        ("stiff", TopDrive::stiff(inertia, 5.0, 1e9)),
        ("soft torque", TopDrive::soft_torque(inertia, z, 0.5, 1e9)),
        ("soft torque tuned to 1 Hz", TopDrive::soft_torque_tuned(inertia, z, omega0, 1e9)),
        ("free light", TopDrive { inertia: 1.0, kp: 0.0, ki: 0.0, torque_limit: 1e9, integral: 0.0 }),
        ("matched light", TopDrive { inertia: 1.0, kp: z, ki: 0.0, torque_limit: 1e9, integral: 0.0 }),
        ("half light", TopDrive { inertia: 1.0, kp: 0.5 * z, ki: 0.0, torque_limit: 1e9, integral: 0.0 }),
    ];
    for (name, mut td) in controllers {
        let line = Line::new(&[LineSection { length, stiffness: G * j, inertia: RHO * j, elements }], 0.0).unwrap().with_top_node(td.inertia, 0.0);
        let mut s = State::at_rest(&line);
        // Up-going, θ = f(x + ct): v = c f′ = packet, θ = ∫ packet / c from the bottom.
        let mut angle = 0.0;
        for i in (1..line.len()).rev() {
            let x = i as f64 * h;
            s.v[i] = packet(x);
            angle -= packet(x) * h / c;
            s.u[i] = angle;
        }
        let launched: f64 = s.v.iter().map(|v| v * v * h / c).sum();
        let m = (station / h) as usize;
        let dt = 0.9 * line.stable_step();
        let steps = (((x0 + station + 4.0 * sigma) / c + ring_down) / dt) as usize;
        let (mut up, mut down) = (0.0, 0.0);
        let mut external = vec![0.0; line.len()];
        let mut work = Vec::new();
        // The step's velocities are at its middle (semi-implicit Euler): the
        // torque there is the mean of the torques before and after it.
        let mut before = line.element_force(&s.u, s.top, m + 1);
        for _ in 0..steps {
            external[0] = td.torque(0.0, s.v[0], dt);
            explicit_step(&line, &mut s, dt, 0.0, &NodeLoads { external: &external, ..NodeLoads::default() }, &mut work);
            let v = 0.5 * (s.v[m] + s.v[m + 1]);
            let after = line.element_force(&s.u, s.top, m + 1);
            let t = 0.5 * (before + after);
            before = after;
            up += (0.5 * (v - t / z)).powi(2) * dt;
            down += (0.5 * (v + t / z)).powi(2) * dt;
        }
        // The packet's spectrum in ω: Gaussian about ω₀ of width c/σ.
        let width = c / sigma;
        let (mut num, mut den) = (0.0, 0.0);
        let count = 4000;
        for q in 0..=count {
            let w = omega0 + width * (-6.0 + 12.0 * q as f64 / count as f64);
            let weight = (-(w - omega0).powi(2) / (width * width)).exp();
            num += weight * td.reflection(z, w).powi(2);
            den += weight;
        }
        let expected = num / den;
        eprintln!(
            "{name}: incident {up:.4e} (launched {launched:.4e}), reflected share {:.5} vs {expected:.5}, |r(ω₀)| {:.4}",
            down / up,
            td.reflection(z, omega0)
        );
        assert!((up / launched - 1.0).abs() < 0.01, "{name}: incident {up} vs launched {launched}");
        assert!((down / up - expected).abs() < 0.002, "{name}: reflected share {} vs {expected}", down / up);
    }
}
