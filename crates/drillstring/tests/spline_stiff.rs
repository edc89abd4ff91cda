//! The spline stiff-string model (seed 001) against closed forms and the
//! soft string in their common limits.

mod common;
use common::*;
use drillstring::prelude::*;
use drillstring::spline_stiff;
use wellpath::trajectory::{Side, TrajectoryPoint};
use wellpath::{Position, SplineTrajectory, SurveyError, Trajectory, Vec3};

/// A helix about the vertical: constant inclination `inc` and turn rate
/// `rate` (rad/m), so constant curvature κ = rate sin(inc) and torsion
/// τ = rate cos(inc). Exact positions, tangents and curvature vectors.
struct Helix {
    inc: f64,
    rate: f64,
    length: f64,
}

impl Trajectory for Helix {
    fn md_range(&self) -> (f64, f64) {
        (0.0, self.length)
    }
    fn point_at(&self, md: f64, _side: Side) -> Result<TrajectoryPoint, SurveyError> {
        let (si, ci) = self.inc.sin_cos();
        let phi = self.rate * md;
        let (sp, cp) = phi.sin_cos();
        Ok(TrajectoryPoint {
            md,
            position: Position { north: si * sp / self.rate, east: si * (1.0 - cp) / self.rate, tvd: ci * md },
            tangent: Vec3::new(si * cp, si * sp, ci),
            curvature: Vec3::new(-si * sp, si * cp, 0.0) * self.rate,
        })
    }
    fn breakpoints(&self) -> Vec<f64> {
        vec![0.0, self.length]
    }
}

fn plain_string(l: f64, scale_e: f64) -> DrillString {
    let mut spec = ComponentSpec::pipe(ComponentKind::DrillPipe, "DP", 0.127, 0.108_61, l, DP_WEIGHT);
    spec.material.youngs_modulus *= scale_e;
    DrillString::new(vec![spec]).unwrap()
}

#[test]
fn helix_wall_force_is_the_frenet_closed_form() {
    // Static pipe (no friction) with 50 kN WOB and 10 kN·m bit torque in a
    // 40° helix turning 6°/30 m: κ, τ constant, so the wall force per length
    // is N = −(T κ + EI κ τ² − M κ τ) n − w_⊥ (docs/stiff-string.md) with
    // T = −WOB + w cos(inc) (L − s) and M the bit torque. Within 10⁻⁴ of the
    // largest at every interior node (0.5 m mesh; central differences are
    // exact on the helix up to O(h²)).
    let (inc, rate, l) = (40f64.to_radians(), 6f64.to_radians() / 30.0, 1500.0);
    let traj = Helix { inc, rate, length: l };
    let string = plain_string(l, 1.0);
    // Frictionless hole: drilling loads without friction are static.
    let (hole, fluid) = (open_hole(l, 0.0), Fluid::uniform(1198.0));
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions { step: 0.5, ..MeshOptions::default() }).unwrap();
    let (wob, torque) = (50e3, 10e3);
    let load = LoadCase::rotary_drilling(wob, torque, 60.0, 0.005);
    let r = spline_stiff::solve(&traj, &mesh, &load, 0.0).unwrap();
    // Every node's local iteration met its 10⁻¹² tolerance, and said so.
    assert!(r.converged && r.iterations >= 2 && r.residual <= 1e-12 * wob, "{} iterations, residual {} N", r.iterations, r.residual);
    let (w, ei) = (mesh.elements[0].w_buoyed, mesh.elements[0].ei);
    let (kappa, tau) = (rate * inc.sin(), rate * inc.cos());
    let mut largest = 0.0f64;
    let mut worst = 0.0f64;
    for (k, node) in r.nodes.iter().enumerate().skip(1).take(r.nodes.len() - 2) {
        let p = traj.point_at(node.md, Side::Below).unwrap();
        let normal = p.curvature * (1.0 / kappa);
        let tension = -wob + w * inc.cos() * (l - node.md);
        let weight = Vec3::DOWN * w;
        let expected = normal * (-(tension * kappa + ei * kappa * tau * tau - torque * kappa * tau)) - weight.reject(p.tangent);
        let h = 0.5 * (mesh.nodes[k + 1].md - mesh.nodes[k - 1].md);
        let got = node.wall_force * (1.0 / h);
        assert!(rel(node.effective_tension, tension) < 1e-6 || (node.effective_tension - tension).abs() < 1e-3);
        largest = largest.max(expected.norm());
        worst = worst.max((got - expected).norm());
    }
    assert!(worst < 1e-4 * largest, "worst {worst} N/m of {largest}");
}

#[test]
fn without_stiffness_it_is_the_soft_string() {
    // A spline 3-D well (build, turn, drop), EI scaled by 10⁻⁹: hookload and
    // surface torque of pickup, slackoff and rotating within 10⁻⁴ of the soft
    // string on the same mesh (hookloads agree to 10⁻⁷; the torque keeps the
    // torque's own share of the shear, M t × t′, which is no stiffness term:
    // 3·10⁻⁵ here).
    let s = survey(&[(0.0, 0.0, 0.0), (400.0, 0.0, 0.0), (900.0, 40.0, 30.0), (1400.0, 55.0, 80.0), (1800.0, 45.0, 100.0), (2200.0, 45.0, 100.0)]);
    let traj = SplineTrajectory::new(&s);
    let l = 2200.0;
    let string = plain_string(l, 1e-9);
    let (hole, fluid) = (open_hole(l, 0.25), Fluid::uniform(1198.0));
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let opts = SoftStringOptions { buckling: false, ..SoftStringOptions::default() };
    for load in [LoadCase::trip_out(0.3), LoadCase::trip_in(0.3), LoadCase::rotate_off_bottom(100.0)] {
        let soft = soft_string::solve(&mesh, &load, &opts).unwrap();
        let r = spline_stiff::solve(&traj, &mesh, &load, 0.0).unwrap();
        assert!(rel(r.hookload, soft.hookload_n) < 1e-4, "{}: {} vs {}", load.name, r.hookload, soft.hookload_n);
        if soft.surface_torque_n_m > 1.0 {
            assert!(rel(r.surface_torque, soft.surface_torque_n_m) < 1e-4, "{}: {} vs {}", load.name, r.surface_torque, soft.surface_torque_n_m);
        }
    }
}

#[test]
fn stiffness_changes_the_answer_where_curvature_changes() {
    // The same spline well with real 5-in pipe: on the build the curvature
    // varies, so EI κ′ adds wall force; hookload differs from the soft string
    // by less than 5 % (the shear terms are small beside T κ) but not by
    // nothing, and the bending moment is EI κ.
    let s = survey(&[(0.0, 0.0, 0.0), (400.0, 0.0, 0.0), (900.0, 40.0, 30.0), (1400.0, 55.0, 80.0), (1800.0, 45.0, 100.0), (2200.0, 45.0, 100.0)]);
    let traj = SplineTrajectory::new(&s);
    let l = 2200.0;
    let string = plain_string(l, 1.0);
    let (hole, fluid) = (open_hole(l, 0.25), Fluid::uniform(1198.0));
    let mesh = Mesh::build(&traj, &string, &hole, &fluid, l, &MeshOptions::default()).unwrap();
    let opts = SoftStringOptions { buckling: false, ..SoftStringOptions::default() };
    let load = LoadCase::trip_out(0.3);
    let soft = soft_string::solve(&mesh, &load, &opts).unwrap();
    let r = spline_stiff::solve(&traj, &mesh, &load, 0.0).unwrap();
    let d = rel(r.hookload, soft.hookload_n);
    assert!(d < 0.05 && d > 1e-7, "difference {d}");
    let node = &r.nodes[600];
    let p = traj.point_at(node.md, Side::Below).unwrap();
    assert!(rel(node.bending_moment, mesh.elements[600].ei * p.curvature.norm()) < 1e-3);
}

#[test]
fn a_balance_the_surface_would_have_to_push_is_a_lock_up() {
    // Straight hole at 80° from surface: no curvature, so the stiffness
    // terms vanish and tripping in leaves the hookload w L (cos θ − μ sin θ)
    // (w the buoyed weight per length): 0.076 w L for μ = 0.1, within 10⁻⁶;
    // for μ = 0.3 that is −0.121 w L, which the derrick cannot hold — a
    // lock-up, as the soft string reports it.
    let l = 1500.0;
    let traj = SplineTrajectory::new(&survey(&[(0.0, 80.0, 0.0), (l, 80.0, 0.0)]));
    let string = plain_string(l, 1.0);
    let fluid = Fluid::uniform(1198.0);
    let inc = 80f64.to_radians();
    for mu in [0.1, 0.3] {
        let mesh = Mesh::build(&traj, &string, &open_hole(l, mu), &fluid, l, &MeshOptions::default()).unwrap();
        let w = mesh.elements[0].w_buoyed;
        let expected = w * l * (inc.cos() - mu * inc.sin());
        match spline_stiff::solve(&traj, &mesh, &LoadCase::trip_in(0.3), 0.0) {
            Ok(r) => assert!(expected > 0.0 && rel(r.hookload, expected) < 1e-6, "μ {mu}: {} vs {expected}", r.hookload),
            Err(ModelError::Locked { .. }) => assert!(expected < 0.0, "μ {mu}: locked, expected {expected}"),
            Err(e) => panic!("μ {mu}: {e}"),
        }
    }
}
