//! Soft-string results against closed forms (DESIGN.md physics notes and the
//! build-arc solution derived in docs/soft-string.md), 1 m mesh, 0.1 %.

mod common;
use common::*;
use drillstring::prelude::*;
use wellpath::MinCurve;

const TOL: f64 = 1e-3;

#[test]
fn straight_inclined_section() {
    // Straight hole at θ = 60° from surface, L = 3000 m: ΔF = wL(cos θ ± μ sin θ).
    let (theta, l, mu) = (60f64.to_radians(), 3000.0, 0.3);
    let traj = MinCurve::new(&survey(&[(0.0, 60.0, 30.0), (l, 60.0, 30.0)]));
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let hole = open_hole(l, mu);
    let w = string.components()[0].buoyed_weight_per_length(1198.0, 1198.0);
    let pu = run(&traj, &string, &hole, &fluid, l, 1.0, &LoadCase::trip_out(0.3));
    let so = run(&traj, &string, &hole, &fluid, l, 1.0, &LoadCase::trip_in(0.3));
    let rob = run(&traj, &string, &hole, &fluid, l, 1.0, &LoadCase::rotate_off_bottom(120.0));
    println!(
        "straight: pickup rel. error {:.2e}, slackoff {:.2e}, rotating {:.2e}, torque {:.2e}",
        rel(pu.hookload_n, w * l * (theta.cos() + mu * theta.sin())),
        rel(so.hookload_n, w * l * (theta.cos() - mu * theta.sin())),
        rel(rob.hookload_n, w * l * theta.cos()),
        rel(rob.surface_torque_n_m, mu * w * l * theta.sin() * 0.0635)
    );
    assert!(rel(pu.hookload_n, w * l * (theta.cos() + mu * theta.sin())) < TOL, "pickup {}", pu.hookload_n);
    assert!(rel(so.hookload_n, w * l * (theta.cos() - mu * theta.sin())) < TOL, "slackoff {}", so.hookload_n);
    assert!(rel(rob.hookload_n, w * l * theta.cos()) < TOL, "rotating {}", rob.hookload_n);
    // Torque μ w L sin θ r_c with r_c the pipe's contact radius (plain pipe: OD/2).
    assert!(rel(rob.surface_torque_n_m, mu * w * l * theta.sin() * 0.0635) < TOL, "torque {}", rob.surface_torque_n_m);
    assert!(pu.surface_torque_n_m.abs() < 1e-9 && rob.nodes[0].wall_force_per_length > 0.0);
}

#[test]
fn weightless_arc_is_the_capstan() {
    // Horizontal at surface, a 90° drop arc to vertical (R = 30/(3° in rad)),
    // then a vertical collar hanging below. The pipe is neutrally buoyant
    // (material density = mud density), so F_top = W_collar e^{μ π/2}.
    let mu = 0.25;
    let r_arc = 30.0 / 3f64.to_radians();
    let arc_end = 100.0 + r_arc * std::f64::consts::FRAC_PI_2;
    let td = arc_end + 200.0;
    let traj = MinCurve::new(
        &wellpath::builders::ProfileBuilder::starting(10.0, std::f64::consts::FRAC_PI_2, 0.0)
            .unwrap()
            .hold(100.0)
            .unwrap()
            .curve_to(0.0, 0.0, 1.0 / r_arc)
            .unwrap()
            .hold_to(td)
            .unwrap()
            .build()
            .unwrap(),
    );
    let fluid = Fluid::uniform(1500.0);
    let mut pipe = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.1086, arc_end + 50.0, DP_WEIGHT);
    pipe.material.density = 1500.0;
    let collar = ComponentSpec::pipe(ComponentKind::DrillCollar, "DC", 0.165, 0.0714, td - arc_end - 50.0, 1300.0);
    let string = DrillString::new(vec![collar, pipe]).unwrap();
    let collar_w = string.components()[0].buoyed_weight_per_length(1500.0, 1500.0) * string.components()[0].spec.length;
    let hole = open_hole(td, mu);
    let pu = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::trip_out(0.3));
    let expect = collar_w * (mu * std::f64::consts::FRAC_PI_2).exp();
    println!("capstan: pickup rel. error {:.2e}", rel(pu.hookload_n, expect));
    assert!(rel(pu.hookload_n, expect) < TOL, "capstan {} vs {}", pu.hookload_n, expect);
    let so = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::trip_in(0.3));
    assert!(rel(so.hookload_n, collar_w * (-mu * std::f64::consts::FRAC_PI_2).exp()) < TOL, "slackoff capstan");
    // Rotating: constant tension W around the arc, torque μ r W β.
    let rob = run(&traj, &string, &hole, &fluid, td, 1.0, &LoadCase::rotate_off_bottom(60.0));
    assert!(rel(rob.surface_torque_n_m, mu * 0.0635 * collar_w * std::f64::consts::FRAC_PI_2) < TOL);
}

#[test]
fn vertical_well_is_buoyed_weight() {
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (3000.0, 0.0, 0.0)]));
    let string = dp_string(3000.0);
    let fluid = Fluid::new(1100.0, 1300.0);
    let hole = open_hole(3000.0, 0.4);
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, 3000.0, &MeshOptions::default()).unwrap();
    let block = 350e3;
    let opts = SoftStringOptions { block_weight: block, ..SoftStringOptions::default() };
    let expect = string.buoyed_weight(&fluid) + block;
    for load in [LoadCase::trip_out(0.5), LoadCase::trip_in(0.5), LoadCase::rotate_off_bottom(100.0), LoadCase::reaming(80.0, 0.2), LoadCase::static_case()] {
        let r = soft_string::solve(&mesh, &load, &opts).unwrap();
        assert!(rel(r.hookload_n, expect) < 1e-9, "{}: {} vs {}", load.name, r.hookload_n, expect);
        assert!(r.surface_torque_n_m.abs() < 1e-9);
    }
}

/// Closed form of a planar build arc with weight, pipe on the high side
/// (F/R > w sin θ): F(θ) = F_p(θ) + (F_b − F_p(θ₁)) e^{−μ(θ−θ₁)},
/// F_p = A cos θ + B sin θ, A = −2μRw/(1+μ²), B = Rw(μ²−1)/(1+μ²);
/// slackoff is the same with μ → −μ (docs/soft-string.md).
fn build_arc(mu: f64, r: f64, w: f64, theta0: f64, theta1: f64, f_b: f64) -> f64 {
    let a = -2.0 * mu * r * w / (1.0 + mu * mu);
    let b = r * w * (mu * mu - 1.0) / (1.0 + mu * mu);
    let fp = |t: f64| a * t.cos() + b * t.sin();
    fp(theta0) + (f_b - fp(theta1)) * (-mu * (theta0 - theta1)).exp()
}

#[test]
fn build_arc_with_weight() {
    // Vertical to 500 m, build 3°/30 m to 60°, hold 3000 m.
    let (kop, theta1, mu) = (500.0, 60f64.to_radians(), 0.3);
    let r = 30.0 / 3f64.to_radians();
    let arc = r * theta1;
    let hold = 3000.0;
    let td = kop + arc + hold;
    let traj = MinCurve::new(&wellpath::builders::build_hold(kop, 1.0 / r, theta1, 0.0, td, 30.0).unwrap());
    let string = dp_string(td);
    let fluid = Fluid::uniform(1198.0);
    let hole = open_hole(td, mu);
    let w = string.components()[0].buoyed_weight_per_length(1198.0, 1198.0);
    for (load, m) in [(LoadCase::trip_out(0.3), mu), (LoadCase::trip_in(0.3), -mu)] {
        let res = run(&traj, &string, &hole, &fluid, td, 1.0, &load);
        let f_b = w * hold * (theta1.cos() + m * theta1.sin());
        let f_kop = build_arc(m, r, w, 0.0, theta1, f_b);
        assert!(f_b / r > w * theta1.sin(), "test stays in the high-side regime");
        let expect = f_kop + w * kop;
        println!("build arc {}: rel. error {:.2e}", load.name, rel(res.hookload_n, expect));
        assert!(rel(res.hookload_n, expect) < TOL, "{}: {} vs {}", load.name, res.hookload_n, expect);
    }
}

#[test]
fn rotating_and_static_hookloads_are_exact_on_arcs() {
    // Without axial friction the hookload is w × ΔTVD whatever the mesh: the
    // weight term uses each element's exact ΔTVD (nodes on minimum-curvature
    // arcs are exact), so even 30 m elements on a 3°/30 m build and a turn
    // give it to round-off (the trapezoid on w cos θ was off by ≈ h² w / (12 R)).
    let traj = MinCurve::new(&survey(&[(0.0, 0.0, 0.0), (500.0, 0.0, 0.0), (1400.0, 90.0, 0.0), (2000.0, 90.0, 60.0), (3000.0, 90.0, 60.0)]));
    let l = 3000.0;
    let string = dp_string(l);
    let fluid = Fluid::uniform(1198.0);
    let w = string.components()[0].buoyed_weight_per_length(1198.0, 1198.0);
    let tvd = wellpath::Trajectory::point_at(&traj, l, wellpath::trajectory::Side::Below).unwrap().position.tvd;
    for step in [30.0, 7.0] {
        for load in [LoadCase::static_case(), LoadCase::rotate_off_bottom(120.0)] {
            let r = run(&traj, &string, &open_hole(l, 0.3), &fluid, l, step, &load);
            assert!(rel(r.hookload_n, w * tvd) < 1e-12, "step {step} m, {}: {} vs {}", load.name, r.hookload_n, w * tvd);
        }
    }
}

#[test]
fn tool_joint_torque_is_checked_against_api_defaults_and_given_limits() {
    // Rotating off bottom in a 60° hole: the largest torque on jointed pipe is
    // the surface torque, at the top node. Without given limits the torsional
    // yield is 0.8 × the body's (Y/√3) J/(OD/2) and the make-up torque 60 % of
    // it (API RP 7G); given limits are used as they are.
    let l = 3000.0;
    let traj = MinCurve::new(&survey(&[(0.0, 60.0, 0.0), (l, 60.0, 0.0)]));
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT);
    spec.joint_length = Some(9.4);
    spec.tool_joint = Some(ToolJoint::new(0.168, 0.0699, 0.5));
    let fluid = Fluid::uniform(1198.0);
    let solve = |spec: ComponentSpec| {
        let string = DrillString::new(vec![spec]).unwrap();
        let c = string.components()[0].clone();
        let r = run(&traj, &string, &open_hole(l, 0.3), &fluid, l, 1.0, &LoadCase::rotate_off_bottom(120.0));
        (c, r)
    };
    let (c, r) = solve(spec.clone());
    let check = r.connection.as_ref().expect("jointed pipe is checked");
    let body = c.spec.material.yield_strength / 3f64.sqrt() * c.polar_inertia / (0.127 / 2.0);
    assert!(rel(check.torsional_yield, 0.8 * body) < 1e-12 && rel(check.make_up_torque, 0.48 * body) < 1e-12 && check.defaulted);
    assert!(check.md == 0.0 && rel(check.torque, r.surface_torque_n_m) < 1e-12);
    assert!(rel(check.make_up_margin(), check.make_up_torque / r.surface_torque_n_m) < 1e-12);
    spec.tool_joint = Some(ToolJoint { make_up_torque: Some(5_000.0), torsional_yield: Some(9_000.0), ..ToolJoint::new(0.168, 0.0699, 0.5) });
    let (_, r) = solve(spec.clone());
    let check = r.connection.unwrap();
    assert!(check.make_up_torque == 5_000.0 && check.torsional_yield == 9_000.0 && !check.defaulted);
    assert!(r.surface_torque_n_m > 5_000.0 && check.make_up_margin() < 1.0, "this torque makes the joint up downhole");
    // A make-up torque above the torsional yield cannot be right.
    spec.tool_joint = Some(ToolJoint { make_up_torque: Some(10_000.0), torsional_yield: Some(9_000.0), ..ToolJoint::new(0.168, 0.0699, 0.5) });
    assert!(DrillString::new(vec![spec]).is_err());
}
