//! Benchmarks of issues 3 and 6 on the seed-001 extended-reach well
//! (7,010 m): one operation at 1 m mesh, the mesh from a survey of 10⁶
//! stations, and a broomstick of 4 operations × 5 friction pairs × a bit
//! depth every 10 m on one core.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{criterion_group, criterion_main, Criterion};
use drillstring::prelude::*;
use drillstring::schedule::{self, Schedule};
use drillstring::soft_string::FrictionOverride;
use wellpath::builders::ProfileBuilder;
use wellpath::units::{rad_per_m_from_deg_per_100ft, DEG, FT, INCH};
use wellpath::MinCurve;

const LB_PER_FT: f64 = 14.593_903;

/// The well's plan with stations every `step` m.
fn er_plan(step: f64) -> MinCurve {
    let survey = ProfileBuilder::new(step)
        .unwrap()
        .hold(1600.0 * FT)
        .unwrap()
        .curve_to(8.0 * DEG, 0.0, rad_per_m_from_deg_per_100ft(0.151))
        .unwrap()
        .curve_to(90.0 * DEG, 0.0, rad_per_m_from_deg_per_100ft(6.31))
        .unwrap()
        .hold_to(23_000.0 * FT)
        .unwrap()
        .build()
        .unwrap();
    MinCurve::new(&survey)
}

fn er_well() -> (MinCurve, DrillString, Hole, Fluid) {
    let pipe = |kind, name: &str, od: f64, id: f64, len_ft: f64, w: f64| ComponentSpec::pipe(kind, name, od * INCH, id * INCH, len_ft * FT, w * LB_PER_FT);
    let mut dp = pipe(ComponentKind::DrillPipe, "DP", 5.0, 4.276, 695.0 * 30.917, 19.5);
    dp.joint_length = Some(30.917 * FT);
    dp.tool_joint = Some(ToolJoint::new(6.625 * INCH, 2.75 * INCH, 1.75 * FT));
    let mut hw = pipe(ComponentKind::Hwdp, "HWDP", 5.0, 3.0, 40.0 * 29.9, 59.0);
    hw.joint_length = Some(29.9 * FT);
    hw.tool_joint = Some(ToolJoint::new(6.5 * INCH, 3.0 * INCH, 2.5 * FT));
    let string = DrillString::new(vec![
        pipe(ComponentKind::Motor, "motor", 6.75, 0.0, 30.0, 86.8),
        pipe(ComponentKind::DrillCollar, "DC", 6.25, 2.25, 30.0, 91.0),
        pipe(ComponentKind::MwdLwd, "MWD", 6.75, 2.0, 44.0, 130.0),
        pipe(ComponentKind::DrillCollar, "DC", 6.25, 2.25, 60.0, 91.0),
        hw,
        dp,
    ])
    .unwrap();
    let hole = Hole::new(vec![HoleSection::cased(8200.0 * FT, 8.835 * INCH, 0.2), HoleSection::open(23_000.0 * FT, 8.5 * INCH, 0.25)]).unwrap();
    (er_plan(100.0 * FT), string, hole, Fluid::uniform(1198.26))
}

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
    // Issue 7 (in progress): the stiff string, one operation, 1 m mesh plus
    // tool-joint segments.
    let stiff = drillstring::beam::StiffStringModel::new(&traj, &mesh).unwrap();
    let mut g = c.benchmark_group("stiff");
    g.sample_size(10);
    g.bench_function("stiff_string_rotating_off_bottom_7000m", |b| b.iter(|| stiff.solve(&rob, &drillstring::beam::StiffOptions::default()).unwrap()));
    g.finish();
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
