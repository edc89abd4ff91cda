#![allow(missing_docs)]
use drillstring::dynamics::fatigue::SnCurve;
use drillstring::dynamics::full::{FullControls, FullModel, FullParameters};
use drillstring::dynamics::top_drive::TopDrive;
use drillstring::prelude::*;
const SN: SnCurve = SnCurve { m: 3.0, c: 1e12 * 1e18, endurance: 0.0 };
#[test]
fn tmp_4k() {
    let stations = [(0.0, 0.0, 0.0), (500.0, 0.0, 0.0), (1100.0, 60.0, 0.0), (4000.0, 60.0, 0.0)];
    let traj = wellpath::MinCurve::new(&wellpath::Survey::new(stations.iter().map(|&(m, i, a)| wellpath::Station::from_degrees(m, i, a)).collect()).unwrap());
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, 4000.0, 19.5 * 14.593_903);
    spec.joint_length = Some(9.4);
    spec.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    let string = DrillString::new(vec![spec]).unwrap();
    let hole = Hole::new(vec![HoleSection::open(4000.0, 0.2159, 0.25)]).unwrap();
    let mesh = Mesh::build(&traj, &string, &hole, &Fluid::uniform(1198.0), 4000.0, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let rho: f64 = std::env::var("RHO").map(|s| s.parse().unwrap()).unwrap_or(0.0);
    let parameters = FullParameters {
        axial_damping: 5.0,
        torsional_damping: 0.2,
        lateral_damping_ratio: 0.5,
        lateral_rho_inf: rho,
        static_ratio: 1.0,
        static_speed: 0.05,
        lateral_step: std::env::var("LSTEP").map(|s| s.parse().unwrap()).unwrap_or(0.005),
        sn_curve: SN,
    };
    let model = FullModel::new(&traj, &mesh, 5.0, &parameters).unwrap();
    let spin =
        FullControls { rpm: 120.0, block: drillstring::dynamics::block::BlockProfile::STILL, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5), on_bottom: None };
    let started = std::time::Instant::now();
    let run = model.run(&spin, 10.0, 0.5, &mut |t| eprintln!("t {t:.2} wall {:.2}", started.elapsed().as_secs_f64())).unwrap();
    for s in &run.samples {
        eprintln!("{:.2} torque {:.0} bit {:.1} wall {:.0}", s.time, s.surface_torque, s.bit_rpm, s.wall_force);
    }
    eprintln!("iters {}", run.lateral_iterations);
}
