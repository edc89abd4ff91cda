//! The spline trajectory against constant-curvature arcs and a helix.

use wellpath::builders::ProfileBuilder;
use wellpath::units::DEG;
use wellpath::{SplineTrajectory, Station, Survey, Vec3};

/// Stations of a planar build of constant curvature κ = 3°/30 m (30 m apart,
/// from 5° to 85° at azimuth 45°).
fn arc_survey() -> (Survey, f64) {
    let kappa = 3.0 * DEG / 30.0;
    let st = (0..=26).map(|k| Station::from_degrees(300.0 + 30.0 * k as f64, 5.0 + 3.0 * k as f64, 45.0)).collect();
    (Survey::new(st).unwrap(), kappa)
}

#[test]
fn constant_curvature_planar_arc() {
    let (survey, kappa) = arc_survey();
    let sp = SplineTrajectory::new(&survey);
    let mut md = 300.0;
    while md <= 300.0 + 26.0 * 30.0 {
        let s = sp.sample(md).unwrap();
        assert!((s.curvature - kappa).abs() < 0.01 * kappa, "md {md}: κ {} vs {kappa}", s.curvature);
        assert!(s.torsion.abs() < 1e-6, "planar well: τ {} at {md}", s.torsion);
        md += 1.7;
    }
}

/// Helix of radius a and pitch parameter c (x = a cos(s/ρ), y = a sin(s/ρ),
/// z = c s/ρ with ρ = √(a²+c²)): κ = a/ρ², τ = c/ρ² (standard result).
#[test]
fn helix_curvature_and_torsion() {
    let (a, c) = (200.0_f64, 150.0_f64);
    let rho = (a * a + c * c).sqrt();
    let (kappa, tau) = (a / (rho * rho), c / (rho * rho));
    // Tangent of the helix laid with its axis horizontal (north) so the well
    // stays within 0..180° of inclination: north = c s/ρ, east = a sin, down = −a cos.
    let tangent = |s: f64| Vec3::new(c / rho, a / rho * (s / rho).cos(), a / rho * (s / rho).sin());
    let stations: Vec<Station> = (0..=80)
        .map(|k| {
            let s = 1000.0 + k as f64 * 10.0;
            let (inc, azi) = tangent(s).inc_azi();
            Station { md: s, inc, azi }
        })
        .collect();
    let sp = SplineTrajectory::new(&Survey::new(stations).unwrap());
    let mut md = 1050.0;
    while md < 1750.0 {
        let s = sp.sample(md).unwrap();
        assert!((s.curvature - kappa).abs() < 0.01 * kappa, "md {md}: κ {} vs {kappa}", s.curvature);
        assert!((s.torsion - tau).abs() < 0.01 * tau, "md {md}: τ {} vs {tau}", s.torsion);
        assert!(s.dkappa_ds.abs() < 0.01 * kappa / 10.0, "constant κ: dκ/ds {}", s.dkappa_ds);
        md += 3.3;
    }
}

#[test]
fn curvature_is_continuous_across_stations() {
    let survey = ProfileBuilder::new(30.0)
        .unwrap()
        .hold(200.0)
        .unwrap()
        .curve_to(40.0 * DEG, 10.0 * DEG, 4.0 * DEG / 30.0)
        .unwrap()
        .hold(100.0)
        .unwrap()
        .curve_to(85.0 * DEG, 90.0 * DEG, 6.0 * DEG / 30.0)
        .unwrap()
        .hold(300.0)
        .unwrap()
        .build()
        .unwrap();
    let sp = SplineTrajectory::new(&survey);
    for &m in &sp.mds()[1..sp.mds().len() - 1] {
        let below = sp.sample(m - 1e-7).unwrap();
        let above = sp.sample(m + 1e-7).unwrap();
        assert!((below.curvature - above.curvature).abs() < 1e-8, "κ jumps at {m}: {} vs {}", below.curvature, above.curvature);
        assert!((below.curvature_vector - above.curvature_vector).norm() < 1e-8);
    }
}

#[test]
fn frames_are_orthonormal_and_rmf_does_not_twist() {
    let survey = ProfileBuilder::new(30.0)
        .unwrap()
        .hold(100.0)
        .unwrap()
        .curve_to(60.0 * DEG, 30.0 * DEG, 3.0 * DEG / 30.0)
        .unwrap()
        .hold(200.0)
        .unwrap()
        .build()
        .unwrap();
    let sp = SplineTrajectory::new(&survey);
    let mut prev = sp.rmf(0.0).unwrap();
    let mut md = 0.5;
    while md < 900.0 {
        let s = sp.sample(md).unwrap();
        let f = sp.rmf(md).unwrap();
        assert!((f.t.norm() - 1.0).abs() < 1e-9 && (f.r1.norm() - 1.0).abs() < 1e-9);
        assert!(f.t.dot(f.r1).abs() < 1e-9 && f.t.dot(f.r2).abs() < 1e-9 && f.r1.dot(f.r2).abs() < 1e-9);
        // Rotation minimising: dr1/ds has no component along r2.
        let twist = (f.r1 - prev.r1).dot(f.r2) / 0.5;
        assert!(twist.abs() < 1e-6, "twist rate {twist} at {md}");
        if let Some((n, b)) = s.frenet {
            assert!(n.dot(s.tangent).abs() < 1e-9 && (b - s.tangent.cross(n)).norm() < 1e-12);
        }
        prev = f;
        md += 0.5;
    }
}

/// On a circular arc minimum curvature is exact, so the integrated spline
/// positions must agree with it (1 mm over 780 m of arc).
#[test]
fn spline_positions_agree_with_minimum_curvature_on_an_arc() {
    let (survey, _) = arc_survey();
    let sp = SplineTrajectory::new(&survey);
    let mc = wellpath::MinCurve::new(&survey);
    for (p, q) in mc.points().iter().zip(sp.station_positions()) {
        assert!((p.position.vec() - *q).norm() < 1e-3, "station {} differs by {} m", p.md, (p.position.vec() - *q).norm());
    }
}
