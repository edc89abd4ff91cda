//! Benchmarks of issue 7 on the seed-001 extended-reach well (7,010 m at a
//! 1 m mesh plus tool-joint segments, about 11,500 beam nodes): the banded
//! factorisation and solve at the lateral system's size, and one
//! stiff-string solve of each kind of operation (rotating off bottom, pick
//! up, rotary drilling), by the direct route and (rotating, pick-up) by
//! seed 000's damped dynamics.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{criterion_group, criterion_main, Criterion};
use drillstring::beam::banded::{Banded, BandedCholesky};
use drillstring::beam::{DynamicOptions, Route, StiffOptions, StiffStringModel};
use drillstring::prelude::*;
use wellpath::units::FT;

#[path = "../tests/common/er.rs"]
mod er;
use er::er_well;

/// A matrix with the lateral system's band (half-bandwidth 5) and a strong
/// diagonal, n unknowns.
fn beam_like(n: usize) -> Banded<5, 5> {
    let mut a = Banded::<5, 5>::zeros(n);
    for i in 0..n {
        for j in i.saturating_sub(5)..=(i + 5).min(n - 1) {
            let v = ((i * 31 + j * 17) % 13) as f64 - 6.0;
            a.add(i, j, if i == j { 100.0 + v } else { v });
        }
    }
    a
}

/// (A + Aᵀ)/2 of a banded matrix.
fn symmetrised(a: &Banded<5, 5>) -> Banded<5, 5> {
    let n = a.n();
    let mut s = Banded::<5, 5>::zeros(n);
    for i in 0..n {
        for j in i.saturating_sub(5)..=(i + 5).min(n - 1) {
            s.add(i, j, 0.5 * (a.get(i, j) + a.get(j, i)));
        }
    }
    s
}

fn benches(c: &mut Criterion) {
    let n = 46_000;
    let a = beam_like(n);
    let b: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
    let lu = a.clone().factor().unwrap();
    let mut g = c.benchmark_group("banded");
    g.bench_function("factor_46000_half_bandwidth_5", |bench| bench.iter(|| a.clone().factor().unwrap()));
    // As the lateral solve factorises: each column written into reused
    // storage as the elimination reaches it (no copy of the matrix first).
    let mut storage = Some(Banded::<5, 5>::zeros(n));
    g.bench_function("factor_columns_46000_half_bandwidth_5", |bench| {
        bench.iter(|| {
            let lu = storage.take().unwrap().factor_columns(|c, column| column.copy_from_slice(a.column(c))).unwrap();
            storage = Some(lu.into_storage());
        })
    });
    // The Newton step's path since 2026-12-20: the same, with the solve's
    // forward half done during the elimination and the back substitution
    // after (against factor_columns + solve).
    g.bench_function("factor_columns_solving_46000_half_bandwidth_5", |bench| {
        bench.iter(|| {
            let mut x = b.clone();
            let lu = storage.take().unwrap().factor_columns_solving(|c, column| column.copy_from_slice(a.column(c)), &mut x).unwrap();
            storage = Some(lu.into_storage());
            x
        })
    });
    // Pipe that does not rotate (a symmetric tangent): Cholesky of the
    // same matrix symmetrised, as the lateral solve factorises it.
    let symmetric = symmetrised(&a);
    let mut cholesky = BandedCholesky::<5>::zeros(n);
    g.bench_function("cholesky_columns_solving_46000_half_bandwidth_5", |bench| {
        bench.iter(|| {
            let mut x = b.clone();
            let lower_of = |c: usize, lower: &mut [f64]| {
                for (i, v) in lower.iter_mut().enumerate() {
                    *v = if c + i < n { symmetric.column(c)[10 + i] } else { 0.0 };
                }
            };
            assert!(cholesky.factor_columns_solving(lower_of, &mut x));
            x
        })
    });
    g.bench_function("solve_46000_half_bandwidth_5", |bench| {
        bench.iter(|| {
            let mut x = b.clone();
            lu.solve(&mut x);
            x
        })
    });
    g.bench_function("multiply_46000_half_bandwidth_5", |bench| bench.iter(|| a.mul(&b)));
    g.finish();

    let (traj, string, hole, fluid) = er_well();
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 22_840.0 * FT, &MeshOptions::default()).unwrap();
    let stiff = StiffStringModel::new(&traj, &mesh).unwrap();
    let options = StiffOptions::default();
    let mut g = c.benchmark_group("stiff");
    g.sample_size(10);
    for (name, load) in [
        ("rotating_off_bottom_7000m", LoadCase::rotate_off_bottom(120.0)),
        ("pick_up_7000m", LoadCase::trip_out(0.3)),
        ("rotary_drilling_100kn_7000m", LoadCase::rotary_drilling(100e3, 6.8e3, 120.0, 0.005)),
        // Seed 001's 50 klbf: the buckled drill pipe's balance is found
        // with the climb only where the pipe is not buckled, after the
        // attempt with it everywhere fails (docs/stiff-string.md).
        ("rotary_drilling_222kn_7000m", LoadCase::rotary_drilling(222e3, 6.8e3, 120.0, 0.005)),
    ] {
        g.bench_function(name, |bench| bench.iter(|| stiff.solve(&load, &options).unwrap().hookload));
    }
    // Seed 000's route on the same beam, the reference (its outer
    // iteration to 10⁻⁴ of the string's weight, as the tests take it).
    let timed = StiffOptions { tolerance: 1e-4, ..StiffOptions::default() };
    for (name, load) in [("time_route_rotating_off_bottom_7000m", LoadCase::rotate_off_bottom(120.0)), ("time_route_pick_up_7000m", LoadCase::trip_out(0.3))] {
        g.bench_function(name, |bench| bench.iter(|| stiff.solve_by(&load, &timed, Route::TimeIntegration(DynamicOptions::default())).unwrap().hookload));
    }
    g.finish();
}

criterion_group!(stiff_string, benches);
criterion_main!(stiff_string);
