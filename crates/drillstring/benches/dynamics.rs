//! Benchmarks of issue 9: the reduced axial–torsional chain of a 4,000 m
//! string of 5-in pipe at 5 m elements (800 nodes a degree of freedom),
//! 10 s simulated, axial and torsional together, each integrator at its
//! step: the explicit one at its stable step (0.9 × 2/ω_max, set by the
//! axial wave), the implicit generalised-α (ρ∞ = 0.9) and Wilson-θ (θ = 1.4)
//! at 10 ms. Real-time
//! factor = 10 s / the time measured.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{criterion_group, criterion_main, Criterion};
use drillstring::dynamics::line::{explicit_step, Friction, GeneralisedAlpha, ImplicitScheme, Line, LineSection, NodeLoads, State, WilsonTheta};
use std::f64::consts::PI;

fn chains() -> (Line, Line) {
    let (od, id, l) = (0.127f64, 0.108_61f64, 4000.0);
    let j = PI / 32.0 * (od.powi(4) - id.powi(4));
    let a = PI / 4.0 * (od * od - id * id);
    let torsion = Line::new(&[LineSection { length: l, stiffness: 79.3e9 * j, inertia: 7850.0 * j, elements: 800 }], 0.0).unwrap();
    let axial = Line::new(&[LineSection { length: l, stiffness: 206.8e9 * a, inertia: 7850.0 * a, elements: 800 }], 0.0).unwrap();
    (torsion, axial)
}

fn bench(c: &mut Criterion) {
    let (torsion, axial) = chains();
    let friction: Vec<Friction> = (1..=800).map(|i| Friction { node: i, static_limit: 23.0, kinetic: 16.0, threshold: 0.5, decay: 0.0 }).collect();
    let mut g = c.benchmark_group("dynamics_4000m_5m_10s_simulated");
    g.sample_size(10);
    g.bench_function("explicit_axial_and_torsional_with_friction", |b| {
        let dt = torsion.stable_step().min(axial.stable_step());
        b.iter(|| {
            let (mut st, mut sa) = (State::at_rest(&torsion), State::at_rest(&axial));
            let mut work = Vec::new();
            while st.time < 10.0 {
                let t = st.time + dt;
                explicit_step(&torsion, &mut st, dt, 2.0 * t, &NodeLoads { friction: &friction, ..NodeLoads::default() }, &mut work);
                explicit_step(&axial, &mut sa, dt, 0.0, &NodeLoads::default(), &mut work);
            }
            (st.u[799], sa.u[799])
        })
    });
    // The implicit schemes at 10 ms, built by `make` for each chain.
    fn implicit<S: ImplicitScheme>(torsion: &Line, axial: &Line, make: impl Fn(&Line, &State) -> S) -> (f64, f64) {
        let dt = 0.01;
        let (mut st, mut sa) = (State::at_rest(torsion), State::at_rest(axial));
        let (mut it, mut ia) = (make(torsion, &st), make(axial, &sa));
        while st.time < 10.0 {
            let t = st.time + dt;
            it.step(torsion, &mut st, dt, 2.0 * t, &NodeLoads::default());
            ia.step(axial, &mut sa, dt, 0.0, &NodeLoads::default());
        }
        (st.u[799], sa.u[799])
    }
    g.bench_function("implicit_generalised_alpha_axial_and_torsional_10ms", |b| b.iter(|| implicit(&torsion, &axial, |l, s| GeneralisedAlpha::new(l, s, 0.9))));
    g.bench_function("implicit_wilson_theta_axial_and_torsional_10ms", |b| b.iter(|| implicit(&torsion, &axial, |l, s| WilsonTheta::new(l, s, 1.4))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
