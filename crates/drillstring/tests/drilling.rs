//! On-bottom drilling with the reduced axial–torsional model (issue 9):
//! steady drilling against the bit–rock law's closed forms, and the RPM
//! above which a velocity-weakening bit stops stick-slip, from the modal
//! energy balance derived in docs/dynamics.md ("On bottom").

use drillstring::dynamics::bit_rock::BitLaw;
use drillstring::dynamics::bottom::RockContact;
use drillstring::dynamics::drilling::{Controls, Drilling, DrillingParameters, NodeContact, Stepping};
use drillstring::dynamics::line::{Line, LineSection};
use drillstring::dynamics::string_chain::StringChains;
use drillstring::dynamics::sweep::{sweep, SweepLimits};
use drillstring::dynamics::top_drive::TopDrive;
use std::f64::consts::{PI, TAU};

const LENGTH: f64 = 2000.0;
const ELEMENTS: usize = 400;
/// Torsional damping of the stability map's runs, N·m·s per metre of string.
const DAMPING: f64 = 0.04;
/// Torsional damping of the steady drilling run, N·m·s per metre (enough
/// to hold the depth-of-cut law's axial–torsional loop stable).
const STEADY_DAMPING: f64 = 0.5;

/// 2,000 m of 5-in pipe (0.127 × 0.1086 m, steel) hanging in a vertical
/// hole (no wall contact) in 400 elements, with `bit` at its end and
/// `damping` N·m·s per metre on the rotation.
fn vertical_pipe(bit: BitLaw, damping: f64) -> Drilling {
    let (od, id): (f64, f64) = (0.127, 0.1086);
    let area = PI / 4.0 * (od * od - id * id);
    let polar = PI / 32.0 * (od.powi(4) - id.powi(4));
    let (e, g, rho) = (207e9, 79.3e9, 7850.0);
    let section = |stiffness: f64, inertia: f64| LineSection { length: LENGTH, stiffness, inertia, elements: ELEMENTS };
    let h = LENGTH / ELEMENTS as f64;
    let w = rho * area * 9.80665;
    let gravity = (0..ELEMENTS).map(|i| if i + 1 < ELEMENTS { w * h } else { 0.5 * w * h }).collect();
    let chains = StringChains {
        axial: Line::new(&[section(e * area, rho * area)], 0.0).unwrap(),
        torsion: Line::new(&[section(g * polar, rho * polar)], 0.0).unwrap(),
        gravity,
        top_weight: 0.5 * w * h,
        contact_radius: vec![od / 2.0; ELEMENTS],
        md: (1..=ELEMENTS).map(|i| i as f64 * h).collect(),
        mesh_node: (1..=ELEMENTS).collect(),
    };
    Drilling {
        contacts: vec![NodeContact { normal: 0.0, mu_axial: 0.25, mu_rotational: 0.25, radius: od / 2.0 }; ELEMENTS],
        chains,
        bit,
        parameters: DrillingParameters {
            rock: RockContact::Spring(1e8),
            axial_damping: 5.0,
            torsional_damping: damping,
            static_ratio: 1.0,
            static_speed: 0.01,
        },
    }
}

fn controls(rpm: f64, wob: f64) -> Controls {
    Controls { rpm, wob, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5), hook_mass: 20e3, perturbation: 0.1, stepping: Stepping::Explicit }
}

#[test]
fn steady_drilling_meets_the_depth_of_cut_law() {
    steady_drilling_with(Stepping::Explicit);
}

#[test]
fn steady_drilling_meets_the_depth_of_cut_law_stepped_implicitly() {
    // The same run by generalised-α (ρ∞ 0.9) and Wilson-θ (θ 1.4) at 5 ms,
    // 6.6 × the explicit step: the rock's push linearised into the
    // tridiagonal system, the wall's and the bit's friction lagged (the
    // bit keeps turning here, so lagged kinetic friction is the law).
    steady_drilling_with(Stepping::GeneralisedAlpha { step: 5e-3, rho_inf: 0.9 });
    steady_drilling_with(Stepping::WilsonTheta { step: 5e-3, theta: 1.4 });
}

/// The steady drilling run stepped by `stepping`, checked against the law.
fn steady_drilling_with(stepping: Stepping) {
    // Detournay–Defourny law (ε 150 MPa, a 0.108 m, ζ 0.6, W_f 20 kN,
    // μγ 0.5), 100 kN set at 120 rpm, the bit started 30 % slow (the
    // disturbance runs through the axial–torsional loop of the law's
    // ROP): over the second half of 30 s the mean
    // WOB is the set weight less the axial damping's drag c_a L ROP, the
    // ROP d Ω/2π with d = (W − W_f)/(ζ ε a), the surface torque the law's
    // ½ a ((W − W_f)/ζ + μγ W_f) plus the fluid's c L Ω (tolerance 1 %).
    let law = BitLaw::DepthOfCut { radius: 0.108, energy: 150e6, zeta: 0.6, contact_weight: 20e3, contact_friction: 0.5 };
    let model = vertical_pipe(law, STEADY_DAMPING);
    let run = model.run(&Controls { perturbation: 0.3, stepping, ..controls(120.0, 100e3) }, 30.0, 0.01, &mut |_| {}).unwrap();
    let st = run.stats;
    let omega = 4.0 * PI;
    // The steady state's own WOB: set less the damping's drag at its ROP
    // (a fixed point: the ROP depends on the WOB).
    let mut wob = 100e3;
    for _ in 0..20 {
        wob = 100e3 - model.parameters.axial_damping * LENGTH * law.rate_of_penetration(wob, omega);
    }
    let rop = law.rate_of_penetration(wob, omega);
    let torque = law.torque(wob, omega) + STEADY_DAMPING * LENGTH * omega;
    eprintln!(
        "{stepping:?} at {:.2e} s: WOB {:.0} N (expected {wob:.0}), ROP {:.3} m/h ({:.3}), surface torque {:.0} N·m ({torque:.0}), WOB std {:.1} N, SSI {:.2e}",
        run.step,
        st.wob_mean,
        st.rop_mean * 3600.0,
        rop * 3600.0,
        st.surface_torque_mean,
        st.wob_std,
        st.stick_slip_index
    );
    assert!((st.wob_mean / wob - 1.0).abs() < 0.01);
    assert!((st.rop_mean / rop - 1.0).abs() < 0.01);
    assert!((st.surface_torque_mean / torque - 1.0).abs() < 0.01);
    assert!(st.stick_slip_index < 0.01 && st.off_bottom_share == 0.0);
}

/// Ω_c = ω_s ln(2 W r_e Δμ / (c L ω_s)), rad/s: above it the fluid's
/// modal damping c L/2 exceeds the bit's negative damping −dT/dΩ.
fn critical_speed(wob: f64, law: &BitLaw) -> f64 {
    let BitLaw::Friction { effective_radius, mu_static, mu_kinetic, decay, .. } = *law else { unreachable!() };
    decay * (2.0 * wob * effective_radius * (mu_static - mu_kinetic) / (DAMPING * LENGTH * decay)).ln()
}

#[test]
fn the_stability_map_shows_stick_slip_below_the_critical_rpm() {
    // A velocity-weakening bit (μ_s 0.7 → μ_k 0.5, ω_s 2 rad/s, r_e
    // 0.072 m; no penetration, so the WOB holds) on a lightly damped string
    // (c L/2 = 40 N·m·s, well below the pipe's impedance ρ c J ≈ 300, as
    // the modal balance assumes): Ω_c is 55.2 rpm at 100 kN and 76.2 rpm
    // at 300 kN. The sweep over 40, 75, 120 rpm × 100, 300 kN, 40 s each
    // from the perturbed steady state: below 0.8 Ω_c the bit stops
    // (stick-slip), above 1.25 Ω_c the perturbation dies out (stick-slip
    // index < 0.05); 75 rpm at 300 kN (0.98 Ω_c) is not judged. The
    // recommended window starts at 75 rpm for 100 kN and leaves out
    // 40 rpm and takes in 120 rpm for 300 kN.
    let law = BitLaw::Friction { effective_radius: 0.072, mu_static: 0.7, mu_kinetic: 0.5, decay: 2.0, drillability: 0.0 };
    let model = vertical_pipe(law, DAMPING);
    let rpms = [40.0, 75.0, 120.0];
    let wobs = [100e3, 300e3];
    let map = sweep(&[(wobs[0], model.clone()), (wobs[1], model)], &rpms, &controls(1.0, 1.0), 40.0, &SweepLimits::default()).unwrap();
    for p in &map.points {
        let critical = critical_speed(p.wob, &law) * 60.0 / TAU;
        eprintln!(
            "{:.0} rpm, {:.0} kN (Ω_c {critical:.1} rpm): SSI {:.3}, bit {:.1}–{:.1} rpm, {:?}",
            p.rpm,
            p.wob / 1e3,
            p.stats.stick_slip_index,
            p.stats.bit_rpm_min,
            p.stats.bit_rpm_max,
            p.class
        );
        if p.rpm < 0.8 * critical {
            assert!(p.stats.bit_rpm_min <= 0.0, "below Ω_c the bit should stop: {p:?}");
        } else if p.rpm > 1.25 * critical {
            assert!(p.stats.stick_slip_index < 0.05, "above Ω_c the perturbation should die out: {p:?}");
        }
    }
    let ranges = |w: usize| map.windows[w].ranges.clone();
    assert_eq!(ranges(0).first().map(|r| r.0), Some(75.0), "{:?}", map.windows);
    let safe = |w: usize, rpm: f64| ranges(w).iter().any(|r| r.0 <= rpm && rpm <= r.1);
    assert!(!safe(1, 40.0) && safe(1, 120.0), "{:?}", map.windows);
}

#[test]
fn regenerative_drilling_starts_steady_and_then_the_delay_destabilises_it() {
    // The same string and law, the cut regenerative (4 blades, flats
    // regularised over 2 mm/s), 100 kN at 120 rpm,
    // started unperturbed: the steady state is the flat bottom's (the same
    // WOB fixed point and torque: RockContact::steady_cut with the flats
    // full) and the run holds it for its first 0.3 s — WOB within 1 %, the
    // bit's speed within 1 % of the set speed; then the delay's instability
    // grows (Richard, Germay and Detournay 2007: the regenerative cut
    // destabilises the coupled axial–torsional motion): over the second
    // half of 10 s the WOB swings by more than 2 % (standard deviation) and
    // the bit's speed by more than 10 % (stick-slip index; on to bit bounce
    // by 20 s), while the flat bottom drills on steadily (WOB std < 0.1 %).
    let law = BitLaw::DepthOfCut { radius: 0.108, energy: 150e6, zeta: 0.6, contact_weight: 20e3, contact_friction: 0.5 };
    let with_rock = |rock: RockContact| Drilling {
        parameters: DrillingParameters { rock, ..vertical_pipe(law, STEADY_DAMPING).parameters },
        ..vertical_pipe(law, STEADY_DAMPING)
    };
    const DURATION: f64 = 10.0;
    let control = Controls { perturbation: 0.0, ..controls(120.0, 100e3) };
    let regenerative = with_rock(RockContact::Regenerative { blades: 4, flat_speed: 2e-3 }).run(&control, DURATION, 0.01, &mut |_| {}).unwrap();
    let flat = with_rock(RockContact::Spring(1e8)).run(&control, DURATION, 0.01, &mut |_| {}).unwrap();
    let steady = flat.samples[0].wob;
    for s in regenerative.samples.iter().take_while(|s| s.time <= 0.3) {
        assert!((s.wob / steady - 1.0).abs() < 0.01, "{} s: WOB {} N against {steady} N", s.time, s.wob);
        assert!((s.bit_rpm / 120.0 - 1.0).abs() < 0.01, "{} s: bit at {} rpm", s.time, s.bit_rpm);
    }
    eprintln!(
        "flat: WOB {:.0} ± {:.0} N, off bottom {:.3}; regenerative: WOB {:.0} ± {:.0} N, off bottom {:.3}, SSI {:.2}",
        flat.stats.wob_mean,
        flat.stats.wob_std,
        flat.stats.off_bottom_share,
        regenerative.stats.wob_mean,
        regenerative.stats.wob_std,
        regenerative.stats.off_bottom_share,
        regenerative.stats.stick_slip_index
    );
    assert!(flat.stats.wob_std < 1e-3 * steady && flat.stats.off_bottom_share == 0.0);
    assert!(regenerative.stats.wob_std > 0.02 * steady && regenerative.stats.stick_slip_index > 0.1);
}
#[test]
fn implicit_stepping_refuses_stick_slip() {
    // The stability map's velocity-weakening bit at 40 rpm sticks and
    // slips (explicitly: the bit at rest, then up to ~180 rpm); the
    // implicit schemes lag the friction and cannot hold it, so the run
    // stops with an error that says so rather than return the wrong cycle.
    let law = BitLaw::Friction { effective_radius: 0.072, mu_static: 0.7, mu_kinetic: 0.5, decay: 2.0, drillability: 0.0 };
    let model = vertical_pipe(law, DAMPING);
    let explicit = model.run(&controls(40.0, 100e3), 40.0, 0.01, &mut |_| {}).unwrap();
    assert!(explicit.stats.stick_slip_index > 1.0);
    let implicit = model.run(&Controls { stepping: Stepping::GeneralisedAlpha { step: 5e-3, rho_inf: 0.9 }, ..controls(40.0, 100e3) }, 40.0, 0.01, &mut |_| {});
    let message = implicit.unwrap_err().to_string();
    assert!(message.contains("stick-slip") && message.contains("explicitly"), "{message}");
}
