//! `drillstring synth CASE`: synthetic rig data from the case's model, for
//! tests and demos, with the truth beside it.

use super::{load_case, out_dir, write_file};
use crate::cli::SynthArgs;
use anyhow::Result;
use drillstring::interpret::rig_state::RigState;
use drillstring::interpret::synthetic::{generate, Step, SynthOptions};
use rigdata::las::{self, HeaderItem, LasFile};
use std::fmt::Write;

/// The plan: stands tripped in to the case's bit depth with slips between,
/// circulating, rotating off bottom, reaming down, 30 min of rotary drilling
/// (stick-slip from minute 12 to 16), 5 of sliding, back-reaming, idle, and
/// stands tripped out.
fn plan() -> Vec<Step> {
    use RigState::*;
    let mut plan = vec![Step { state: InSlips, seconds: 60.0 }];
    for _ in 0..4 {
        plan.extend([Step { state: TrippingIn, seconds: 90.0 }, Step { state: InSlips, seconds: 60.0 }]);
    }
    plan.extend([
        Step { state: Circulating, seconds: 120.0 },
        Step { state: RotatingOffBottom, seconds: 120.0 },
        Step { state: Reaming, seconds: 240.0 },
        Step { state: RotaryDrilling, seconds: 1800.0 },
        Step { state: Sliding, seconds: 300.0 },
        Step { state: BackReaming, seconds: 240.0 },
        Step { state: Idle, seconds: 60.0 },
    ]);
    for _ in 0..4 {
        plan.extend([Step { state: TrippingOut, seconds: 90.0 }, Step { state: InSlips, seconds: 60.0 }]);
    }
    plan
}

/// Height of the synthetic downhole sub above the bit, m.
const SUB_HEIGHT: f64 = 15.0;

/// Stand length tripped at 0.3 m/s in 90 s, m.
const STAND: f64 = 27.0;

/// `runs` bit runs for long logs (benchmarks, demos), from the bit at
/// `start` m with the hole's bottom at `bottom` m: each trips in by stands
/// to bottom, circulates, rotates off bottom, reams down, drills
/// `per_run` m in stands (20 m/h: 81 min a stand) with a connection
/// between stands (back-reaming, slips, rotating off bottom, reaming
/// down), and trips out by stands to surface.
fn bit_runs(start: f64, bottom: f64, runs: usize, per_run: f64) -> Vec<Step> {
    use RigState::*;
    let mut plan = vec![Step { state: InSlips, seconds: 60.0 }];
    let (mut bit, mut bottom) = (start, bottom);
    let stands = |from: f64, to: f64| ((to - from).abs() / STAND).ceil() as usize;
    for _ in 0..runs {
        for _ in 0..stands(bit, bottom) {
            plan.extend([Step { state: TrippingIn, seconds: 90.0 }, Step { state: InSlips, seconds: 60.0 }]);
        }
        plan.extend([Step { state: Circulating, seconds: 120.0 }, Step { state: RotatingOffBottom, seconds: 120.0 }, Step { state: Reaming, seconds: 120.0 }]);
        let drilled = (per_run / STAND).ceil() as usize;
        for k in 0..drilled {
            plan.push(Step { state: RotaryDrilling, seconds: STAND / (20.0 / 3600.0) });
            if k + 1 < drilled {
                plan.extend([
                    Step { state: BackReaming, seconds: 90.0 },
                    Step { state: InSlips, seconds: 120.0 },
                    Step { state: RotatingOffBottom, seconds: 60.0 },
                    Step { state: Reaming, seconds: 100.0 },
                ]);
            }
        }
        bottom += drilled as f64 * STAND;
        for _ in 0..stands(0.0, bottom) {
            plan.extend([Step { state: TrippingOut, seconds: 90.0 }, Step { state: InSlips, seconds: 60.0 }]);
        }
        bit = 0.0;
    }
    plan
}

pub fn run(a: &SynthArgs) -> Result<()> {
    let case = load_case(&a.source)?;
    if !(a.noise.is_finite() && (0.0..0.5).contains(&a.noise)) {
        anyhow::bail!("--noise must be a share between 0 and 0.5, got {}", a.noise);
    }
    let block = case.soft.block_weight.max(300e3);
    let options = drillstring::soft_string::SoftStringOptions { block_weight: 0.0, ..case.soft };
    let o = SynthOptions {
        dt: 1.0,
        block_weight: block,
        trip_speed: 0.3,
        rop: 20.0 / 3600.0,
        rpm: 120.0,
        flow: 2e-2,
        wob: (120e3, 40e3),
        bit_torque: 5e3,
        noise: a.noise,
        gaps: 0.005,
        stick_slip: Some((2000.0, 2240.0, 0.2)),
        seed: a.seed,
        sub_height: Some(SUB_HEIGHT),
    };
    let (start, reach, steps) = if a.runs > 0 {
        // Bit runs drilling the case's last 40 % to its bit depth.
        let per_run = 0.4 * case.bit_depth / a.runs as f64;
        (1.0, 0.6 * case.bit_depth, bit_runs(1.0, 0.6 * case.bit_depth, a.runs, per_run))
    } else {
        // Start where four stands in at 27 m each and the reaming reach the bit depth.
        ((case.bit_depth - 4.0 * STAND - 30.0).max(1.0), case.bit_depth - 10.0, plan())
    };
    let s = generate(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, &options, start, reach, &steps, &o)
        .map_err(|e| anyhow::anyhow!("{}: synth: {e}", case.file))?;
    let curve = |m: &str, unit: &str, d: &str| HeaderItem { mnemonic: m.into(), unit: unit.into(), value: String::new(), description: d.into(), line: 0 };
    let (klbf, kftlbf, ft, gpm) = (4_448.221_615_260_5, 1_355.817_948_331_400_4, 0.3048, 3.785_411_784e-3 / 60.0);
    let item = |m: &str, v: &str, d: &str| HeaderItem { mnemonic: m.into(), unit: String::new(), value: v.into(), description: d.into(), line: 0 };
    let file = LasFile {
        version: "2.0".into(),
        wrap: false,
        well: vec![item("WELL", &case.title, "synthetic data from drillstring synth"), item("SRVC", "drillstring", "the model, with noise")],
        curves: vec![
            curve("TIME", "s", "elapsed time"),
            curve("BITDEP", "ft", "bit depth"),
            curve("DMEA", "ft", "hole depth"),
            curve("HKLD", "klbf", "hookload"),
            curve("TQA", "kft.lbf", "surface torque"),
            curve("RPMA", "rpm", "surface rotary speed"),
            curve("MFIA", "gpm", "flow in"),
            curve("DHTENS", "klbf", "downhole sub true tension, 15 m above the bit, while drilling"),
        ],
        parameters: Vec::new(),
        null: Some(-999.25),
        data: vec![
            s.time.clone(),
            s.bit_depth.iter().map(|v| v / ft).collect(),
            s.hole_depth.iter().map(|v| v / ft).collect(),
            s.hookload.iter().map(|v| v / klbf).collect(),
            s.torque.iter().map(|v| v / kftlbf).collect(),
            s.rpm.iter().map(|v| v * 60.0).collect(),
            s.flow.iter().map(|v| v / gpm).collect(),
            s.sub_tension.iter().map(|v| v / klbf).collect(),
        ],
    };
    out_dir(&a.out)?;
    write_file(&a.out.join("synthetic.las"), &las::write(&file))?;
    let mut truth = String::from("time_s,state,wob_n,stick_slip\n");
    for k in 0..s.time.len() {
        let _ = writeln!(truth, "{},{},{},{}", s.time[k], s.state[k].name(), s.wob[k], s.stick_slip[k]);
    }
    write_file(&a.out.join("truth.csv"), &truth)?;
    outln!("{} samples ({:.0} min) in {}: synthetic.las and truth.csv", s.time.len(), s.time.len() as f64 / 60.0, a.out.display());
    Ok(())
}
