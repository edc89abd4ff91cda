//! Benchmarks of issue 9: the reduced axial–torsional chain of a 4,000 m
//! string of 5-in pipe at 5 m elements (800 nodes a degree of freedom),
//! 10 s simulated, axial and torsional together, each integrator at its
//! step: the explicit one at its stable step (0.9 × 2/ω_max, set by the
//! axial wave), the implicit generalised-α (ρ∞ = 0.9) and Wilson-θ (θ = 1.4)
//! at 10 ms; and the on-bottom drilling model (`dynamics::drilling`: both
//! chains coupled at every node by the wall's friction split by the
//! node's velocity, a bit–rock law, the rock spring, the PI top drive) on
//! the same string with 500 N of wall force at every node. Real-time
//! factor = 10 s / the time measured. And the full model
//! (`dynamics::full`: the chains with the stiff string's lateral beam in
//! time, 10 ms lateral steps) on a 4,000 m build-and-hold well of jointed
//! 5-in pipe (tool joints as beam segments) at 5 m, rotating off bottom.
#![allow(missing_docs)] // criterion_group! generates undocumented functions.

use criterion::{criterion_group, criterion_main, Criterion};
use drillstring::dynamics::bit_rock::BitLaw;
use drillstring::dynamics::bottom::RockContact;
use drillstring::dynamics::drilling::{Controls, Drilling, DrillingParameters, NodeContact, Stepping};
use drillstring::dynamics::fatigue::SnCurve;
use drillstring::dynamics::full::{FullControls, FullModel, FullParameters};

/// API RP 7G-like S–N curve for steel drill pipe in mud (m = 3, C = 10¹² MPa³ in Pa³), no endurance limit.
const SN: SnCurve = SnCurve { m: 3.0, c: 1e12 * 1e18, endurance: 0.0 };
use drillstring::dynamics::line::{explicit_step, Friction, GeneralisedAlpha, ImplicitScheme, Line, LineSection, NodeLoads, State, WilsonTheta};
use drillstring::dynamics::string_chain::StringChains;
use drillstring::dynamics::top_drive::TopDrive;
use std::f64::consts::PI;

fn chains() -> (Line, Line) {
    let (od, id, l) = (0.127f64, 0.108_61f64, 4000.0);
    let j = PI / 32.0 * (od.powi(4) - id.powi(4));
    let a = PI / 4.0 * (od * od - id * id);
    let torsion = Line::new(&[LineSection { length: l, stiffness: 79.3e9 * j, inertia: 7850.0 * j, elements: 800 }], 0.0).unwrap();
    let axial = Line::new(&[LineSection { length: l, stiffness: 206.8e9 * a, inertia: 7850.0 * a, elements: 800 }], 0.0).unwrap();
    (torsion, axial)
}

/// 4,000 m: vertical to 500 m, built at 3°/30 m to 60°, held; jointed
/// 5-in pipe (6⅝-in tool joints 0.5 m, 9.4 m joints) in 8½-in hole, μ 0.25.
/// The full model of the 4,000 m well, lateral steps of `lateral_step` s.
fn full_model(lateral_step: f64) -> FullModel {
    use drillstring::prelude::*;
    let stations = [(0.0, 0.0, 0.0), (500.0, 0.0, 0.0), (1100.0, 60.0, 0.0), (4000.0, 60.0, 0.0)];
    let traj = wellpath::MinCurve::new(&wellpath::Survey::new(stations.iter().map(|&(m, i, a)| wellpath::Station::from_degrees(m, i, a)).collect()).unwrap());
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, 4000.0, 19.5 * 14.593_903);
    spec.joint_length = Some(9.4);
    spec.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    let string = DrillString::new(vec![spec]).unwrap();
    let hole = Hole::new(vec![HoleSection::open(4000.0, 0.2159, 0.25)]).unwrap();
    let mesh = Mesh::build(&traj, &string, &hole, &Fluid::uniform(1198.0), 4000.0, &MeshOptions { step: 5.0, joint_nodes: false }).unwrap();
    let parameters = FullParameters {
        axial_damping: 5.0,
        torsional_damping: 0.2,
        lateral_damping_ratio: 0.5,
        lateral_rho_inf: drillstring::dynamics::full::LATERAL_RHO_INF,
        static_ratio: 1.0,
        static_speed: 0.05,
        lateral_step,
        sn_curve: SN,
    };
    FullModel::new(&traj, &mesh, 5.0, &parameters).unwrap()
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
    let drilling = Drilling {
        chains: StringChains {
            gravity: vec![0.9 * 7850.0 * 9.81 * PI / 4.0 * (0.127f64.powi(2) - 0.108_61f64.powi(2)) * 5.0; 800],
            top_weight: 0.45 * 7850.0 * 9.81 * PI / 4.0 * (0.127f64.powi(2) - 0.108_61f64.powi(2)) * 5.0,
            contact_radius: vec![0.0635; 800],
            md: (1..=800).map(|i| 5.0 * i as f64).collect(),
            mesh_node: (1..=800).collect(),
            axial: axial.clone(),
            torsion: torsion.clone(),
        },
        contacts: vec![NodeContact { normal: 500.0, mu_axial: 0.25, mu_rotational: 0.25, radius: 0.0635 }; 800],
        bit: BitLaw::Friction { effective_radius: 0.072, mu_static: 0.8, mu_kinetic: 0.5, decay: 2.0, drillability: 5e-8 },
        parameters: DrillingParameters { rock: RockContact::Spring(1e8), axial_damping: 5.0, torsional_damping: 0.2, static_ratio: 1.2, static_speed: 0.01 },
    };
    let controls =
        Controls { rpm: 120.0, wob: 100e3, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5), hook_mass: 20e3, perturbation: 0.1, stepping: Stepping::Explicit };
    g.bench_function("on_bottom_drilling_coupled_explicit", |b| b.iter(|| drilling.run(&controls, 10.0, 0.05, &mut |_| {}).unwrap().stats.wob_mean));
    let implicit_controls = Controls { stepping: Stepping::GeneralisedAlpha { step: 0.01, rho_inf: 0.9 }, ..controls };
    g.bench_function("on_bottom_drilling_coupled_generalised_alpha_10ms", |b| {
        b.iter(|| drilling.run(&implicit_controls, 10.0, 0.05, &mut |_| {}).unwrap().stats.wob_mean)
    });
    let full = full_model(0.01);
    let full_20ms = full_model(0.02);
    let spin =
        FullControls { rpm: 120.0, block: drillstring::dynamics::block::BlockProfile::STILL, top_drive: TopDrive::stiff(1000.0, 5.0, 1e5), on_bottom: None };
    g.bench_function("full_model_with_lateral_contact_rotating_4000m", |b| b.iter(|| full.run(&spin, 10.0, 0.05, &mut |_| {}).unwrap().lateral_iterations));
    g.bench_function("full_model_with_lateral_contact_rotating_4000m_20ms", |b| {
        b.iter(|| full_20ms.run(&spin, 10.0, 0.05, &mut |_| {}).unwrap().lateral_iterations)
    });
    g.bench_function("implicit_generalised_alpha_axial_and_torsional_10ms", |b| b.iter(|| implicit(&torsion, &axial, |l, s| GeneralisedAlpha::new(l, s, 0.9))));
    g.bench_function("implicit_wilson_theta_axial_and_torsional_10ms", |b| b.iter(|| implicit(&torsion, &axial, |l, s| WilsonTheta::new(l, s, 1.4))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
