//! The seed-001 extended-reach well (field case 1: Table 1 string, 8.5-in
//! hole cased to 8,200 ft, 10 ppg mud, landing at 90°) for benchmarks and
//! tests; shared by `benches/` through `#[path]`.
#![allow(dead_code)]

use drillstring::prelude::*;
use wellpath::builders::ProfileBuilder;
use wellpath::tortuosity::{self, Tortuosity, TortuosityKind};
use wellpath::units::{rad_per_m_from_deg_per_100ft, DEG, FT, INCH};
use wellpath::{MinCurve, Survey};

const LB_PER_FT: f64 = 14.593_903;

/// Vertical to 1,600 ft, a build to 8° at `first` °/100 ft, a second build
/// to horizontal at `second` °/100 ft, horizontal to 23,000 ft; stations
/// every `step` m.
fn plan(step: f64, first: f64, second: f64) -> Survey {
    ProfileBuilder::new(step)
        .unwrap()
        .hold(1600.0 * FT)
        .unwrap()
        .curve_to(8.0 * DEG, 0.0, rad_per_m_from_deg_per_100ft(first))
        .unwrap()
        .curve_to(90.0 * DEG, 0.0, rad_per_m_from_deg_per_100ft(second))
        .unwrap()
        .hold_to(23_000.0 * FT)
        .unwrap()
        .build()
        .unwrap()
}

/// The well's plan with stations every `step` m.
pub fn er_plan(step: f64) -> MinCurve {
    MinCurve::new(&plan(step, 0.151, 6.31))
}

/// The embedded example's well (`examples/er-well.toml`, its `[well]`
/// table rebuilt here): the plan with stations every 100 ft (the second
/// build at 3.744°/100 ft), resampled every 10 ft, with its two seeded
/// random tortuosity intervals.
pub fn er_example_well() -> MinCurve {
    let plan = plan(100.0 * FT, 0.150_943, 3.744);
    let random = |top: f64, bottom: f64, amplitude: f64, seed: u64| Tortuosity {
        top: top * FT,
        bottom: bottom * FT,
        kind: TortuosityKind::Random { amplitude: amplitude * DEG, seed },
    };
    let intervals = [random(5000.0, 8000.0, 0.38, 1), random(10_000.0, 12_000.0, 0.18, 2)];
    let mc = MinCurve::new(&plan);
    let keep: Vec<f64> = intervals.iter().flat_map(|t| [t.top, t.bottom]).collect();
    let dense = mc.resample(&mc.resample_mds(10.0 * FT, &keep).unwrap()).unwrap();
    MinCurve::new(&tortuosity::apply(&dense, &intervals).unwrap())
}

pub fn er_well() -> (MinCurve, DrillString, Hole, Fluid) {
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
