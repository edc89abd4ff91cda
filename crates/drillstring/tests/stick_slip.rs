//! Stick-slip index and frequency on generated RPM, and the torsional
//! natural frequency against its limits.

use drillstring::interpret::stick_slip::{dominant_frequency, downhole_index, surface_index, torsional_frequencies, TorsionalSection};

/// 10 Hz samples of 30 minutes: steady 120 rpm with ±2 rpm noise,
/// then 10 minutes of stick-slip at 0.2 Hz (bit RPM a stick phase at 0 and
/// a slip to 3× the mean; the surface sees ±25 % of it), then steady again.
fn generated() -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>) {
    let (dt, f) = (0.1, 0.2);
    let mut seed: u64 = 11;
    let mut noise = move || {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let (mut time, mut surface, mut bit, mut truth) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for k in 0..18_000 {
        let t = k as f64 * dt;
        let slipping = (600.0..1200.0).contains(&t);
        let phase = (t * f).fract();
        // Stick for the first 60 % of the period, then a half-sine slip whose mean over the period is 120 rpm.
        let b = if !slipping {
            120.0
        } else if phase < 0.6 {
            0.0
        } else {
            120.0 * std::f64::consts::PI / 0.8 * ((phase - 0.6) / 0.4 * std::f64::consts::PI).sin()
        };
        let s = if slipping { 120.0 + 30.0 * (std::f64::consts::TAU * f * t).sin() } else { 120.0 };
        time.push(t);
        surface.push(s + 2.0 * noise());
        bit.push((b + 2.0 * noise()).max(0.0));
        truth.push(slipping);
    }
    (time, surface, bit, truth)
}

#[test]
fn index_is_high_in_stick_slip_and_low_elsewhere() {
    // Surface index over 10 s trailing windows: above 0.3 inside the
    // stick-slip stretch (after its first window) and below 0.1 outside (a
    // window away from its ends; ±2 rpm noise gives ≈ 0.03); downhole index
    // (10 s centred) above 0.8 inside, below 0.05 outside. Frequency of the
    // surface RPM in the stretch within 10 % of 0.2 Hz (measured: < 1 %).
    let (time, surface, bit, truth) = generated();
    let s = surface_index(&time, &surface, 10.0);
    let d = downhole_index(&time, &bit, 10.0);
    for (k, &t) in time.iter().enumerate() {
        let near_edge = [600.0, 1200.0].iter().any(|e| (t - e).abs() < 12.0);
        if near_edge {
            continue;
        }
        if truth[k] {
            assert!(s[k] > 0.3 && d[k] > 0.8, "t = {t}: surface {} downhole {}", s[k], d[k]);
        } else {
            assert!(s[k] < 0.1 && d[k] < 0.05, "t = {t}: surface {} downhole {}", s[k], d[k]);
        }
    }
    let stretch: Vec<f64> = surface[6000..12000].to_vec();
    let f = dominant_frequency(&stretch, 0.1).unwrap();
    assert!((f - 0.2).abs() < 0.1 * 0.2, "{f} Hz");
    let fb = dominant_frequency(&bit[6000..12000], 0.1).unwrap();
    assert!((fb - 0.2).abs() < 0.1 * 0.2, "bit: {fb} Hz");
}

#[test]
fn torsional_frequencies_meet_their_closed_forms() {
    // 5,000 m of 5-in pipe (J = π(OD⁴ − ID⁴)/32), steel G = 79.3 GPa,
    // ρ = 7850 kg/m³. Closed forms (docs/rig-data.md): no BHA, the first
    // three (2n − 1) c/(4L) to 10⁻⁹; a BHA 10⁶ times the pipe's inertia,
    // the pendulum √(GJ/(L I))/(2π) to 10⁻⁶; a BHA of twice the pipe's
    // inertia, β tan β = ρJL/I to 10⁻⁹; 4,700 m of pipe over 300 m of
    // 6¾ × 2¹³⁄₁₆-in collars, tan(ωL_p/c) tan(ωL_c/c) = Z_p/Z_c (Z = ρcJ)
    // to 10⁻⁹ for the first three.
    use std::f64::consts::{PI, TAU};
    let (l, g, rho): (f64, f64, f64) = (5000.0, 79.3e9, 7850.0);
    let j = PI / 32.0 * (0.127f64.powi(4) - 0.108_61f64.powi(4));
    let c = (g / rho).sqrt();
    let pipe = |length: f64, j: f64| TorsionalSection { length, shear_modulus: g, density: rho, polar_moment: j };
    let free = torsional_frequencies(&[pipe(l, j)], 0.0, 3);
    assert_eq!(free.len(), 3);
    for (n, f) in free.iter().enumerate() {
        let exact = (2 * n + 1) as f64 * c / (4.0 * l);
        assert!((f / exact - 1.0).abs() < 1e-9, "mode {}: {f} vs {exact}", n + 1);
    }
    let heavy = 1e6 * rho * j * l;
    let pendulum = (g * j / (l * heavy)).sqrt() / TAU;
    let f = torsional_frequencies(&[pipe(l, j)], heavy, 1)[0];
    assert!((f / pendulum - 1.0).abs() < 1e-6, "{f} vs {pendulum}");
    let bha = 2.0 * rho * j * l;
    let beta = torsional_frequencies(&[pipe(l, j)], bha, 1)[0] * TAU * l / c;
    assert!((beta * beta.tan() - rho * j * l / bha).abs() < 1e-9);
    let jc = PI / 32.0 * (0.1715f64.powi(4) - 0.0714f64.powi(4));
    let (lp, lc) = (4700.0, 300.0);
    let two = torsional_frequencies(&[pipe(lp, j), pipe(lc, jc)], 0.0, 3);
    assert_eq!(two.len(), 3);
    for f in two {
        let w = TAU * f;
        let residual = (w * lp / c).tan() * (w * lc / c).tan() - j / jc;
        assert!(residual.abs() < 1e-9 * (1.0 + (w * lp / c).tan().abs()), "{f} Hz: residual {residual}");
    }
    assert!(torsional_frequencies(&[], 0.0, 1).is_empty() && torsional_frequencies(&[pipe(-1.0, j)], 0.0, 1).is_empty());
}
