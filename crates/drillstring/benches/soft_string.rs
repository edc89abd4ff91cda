//! Benchmarks of issues 3 and 6 on the seed-001 extended-reach well
//! (7,010 m): one operation at 1 m mesh, the mesh from a survey of 10⁶
//! stations, and a broomstick of 4 operations × 5 friction pairs × a bit
//! depth every 10 m on one core.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{criterion_group, criterion_main, Criterion};
use drillstring::prelude::*;
use drillstring::schedule::{self, Schedule};
use drillstring::soft_string::FrictionOverride;
use wellpath::units::FT;

#[path = "../tests/common/er.rs"]
mod er;
use er::{er_plan, er_well};

fn benches(c: &mut Criterion) {
    let (traj, string, hole, fluid) = er_well();
    let bit = 22_840.0 * FT;
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions::default()).unwrap();
    let opts = SoftStringOptions::default();
    let model = SoftStringModel::new(&mesh, &opts).unwrap();
    let rob = LoadCase::rotate_off_bottom(120.0);
    c.bench_function("soft_string_one_operation_7000m_summary", |b| b.iter(|| model.summary(&rob).unwrap()));
    c.bench_function("soft_string_one_operation_7000m_full_result", |b| b.iter(|| model.solve(&rob).unwrap()));
    c.bench_function("mesh_7000m_1m", |b| b.iter(|| Mesh::build(&traj, &string, &hole, &fluid, bit, &MeshOptions::default()).unwrap()));
    // Scale (issue 6): the same well surveyed every 7 mm (10⁶ stations); the
    // mesh follows the 1 m step, not the survey.
    let dense = er_plan(0.007);
    let mut large = c.benchmark_group("large");
    large.sample_size(10);
    large.bench_function("mesh_7000m_1m_from_1e6_stations", |b| b.iter(|| Mesh::build(&dense, &string, &hole, &fluid, bit, &MeshOptions::default()).unwrap()));
    large.finish();
    let sched = Schedule {
        bit_depths: schedule::depths(10.0, bit).unwrap(),
        friction: [0.1, 0.15, 0.2, 0.25, 0.3].iter().map(|&m| FrictionOverride { cased: m, open: m + 0.05 }).collect(),
        operations: vec![LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), rob.clone(), LoadCase::rotary_drilling(222e3, 6.8e3, 120.0, 0.005)],
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let mut g = c.benchmark_group("broomstick");
    g.sample_size(10);
    g.bench_function("broomstick_4ops_5ff_every_10m_one_core", |b| {
        b.iter(|| pool.install(|| schedule::run(&traj, &string, &hole, &fluid, &MeshOptions::default(), &opts, &sched, &|| {}).unwrap()))
    });
    g.finish();
}

criterion_group!(soft_string, benches);
criterion_main!(soft_string);
