//! Benchmarks of issue 2: minimum curvature and 1-ft resampling of a
//! 30,000 ft / 300-station survey, 10⁵ spline evaluations with κ, τ, dκ/ds,
//! and minimum curvature of 10⁶ stations.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use wellpath::units::FT;
use wellpath::{MinCurve, SplineTrajectory, Station, Survey};

/// A 3-D well of `n` stations over `length` m with smoothly varying direction.
fn survey(n: usize, length: f64) -> Survey {
    let st = (0..n)
        .map(|k| {
            let s = k as f64 / (n - 1) as f64;
            Station { md: s * length, inc: (s * 3.0).min(1.0) * 1.5 + 0.05 * (40.0 * s).sin(), azi: 0.3 + 0.8 * s + 0.02 * (70.0 * s).cos() }
        })
        .collect();
    Survey::new(st).unwrap()
}

fn benches(c: &mut Criterion) {
    let s300 = survey(300, 30_000.0 * FT);
    c.bench_function("min_curve_300_stations_30000ft", |b| b.iter(|| MinCurve::new(black_box(&s300))));
    let mc = MinCurve::new(&s300);
    c.bench_function("resample_1ft_30000ft", |b| {
        b.iter(|| {
            let mds = mc.resample_mds(FT, &[]).unwrap();
            MinCurve::new(&mc.resample(black_box(&mds)).unwrap())
        })
    });
    let sp = SplineTrajectory::new(&s300);
    let (a, z) = (0.0, 30_000.0 * FT);
    c.bench_function("spline_1e5_evaluations", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for k in 0..100_000 {
                let s = sp.sample(a + (z - a) * k as f64 / 100_000.0).unwrap();
                acc += s.curvature + s.torsion + s.dkappa_ds;
            }
            acc
        })
    });
    let s1m = survey(1_000_000, 1.0e6);
    let mut g = c.benchmark_group("large");
    g.sample_size(10);
    g.bench_function("min_curve_1e6_stations", |b| b.iter(|| MinCurve::new(black_box(&s1m))));
    g.finish();
}

criterion_group!(trajectory, benches);
criterion_main!(trajectory);
