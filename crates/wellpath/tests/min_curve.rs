//! Minimum curvature against the ISCWSA test well #1 and exact-arc checks.

use wellpath::builders::ProfileBuilder;
use wellpath::trajectory::Side;
use wellpath::units::{dls_deg_per_30m, rad_per_m_from_deg_per_30m, DEG};
use wellpath::{MinCurve, Station, Survey, Trajectory, Vec3};

/// ISCWSA test well #1 as published (ISCWSA error-model test wells, well 1):
/// vertical to 1,200 m; build 2°/30 m to 60° at 2,100 m, azimuth 75°;
/// hold to 5,100 m; build 3°/30 m to 90° at 5,400 m; hold to 8,000 m; 30 m
/// stations, plus the TD station at 8,000 m.
fn iscwsa_1() -> Survey {
    let azi = 75.0 * DEG;
    let mut st = Vec::new();
    let mut md = 0.0;
    while md <= 8000.0 + 1e-9 {
        let inc = if md <= 1200.0 {
            0.0
        } else if md <= 2100.0 {
            (md - 1200.0) / 30.0 * 2.0
        } else if md <= 5100.0 {
            60.0
        } else if md <= 5400.0 {
            60.0 + (md - 5100.0) / 30.0 * 3.0
        } else {
            90.0
        };
        st.push(Station { md, inc: inc * DEG, azi: if inc > 0.0 { azi } else { 0.0 } });
        md = if md < 7980.0 - 1e-9 {
            md + 30.0
        } else if md < 8000.0 - 1e-9 {
            8000.0
        } else {
            f64::INFINITY
        };
    }
    Survey::new(st).unwrap()
}

fn at(mc: &MinCurve, md: f64) -> wellpath::StationPoint {
    *mc.points().iter().find(|p| (p.md - md).abs() < 1e-9).unwrap()
}

#[test]
fn iscwsa_well_1_positions() {
    let mc = MinCurve::new(&iscwsa_1());
    let td = mc.points().last().unwrap();
    // Published ISCWSA #1 TD coordinates; tolerance 0.01 m (issue 2).
    assert!((td.position.north - 1530.727).abs() < 0.01, "north {}", td.position.north);
    assert!((td.position.east - 5712.749).abs() < 0.01, "east {}", td.position.east);
    assert!((td.position.tvd - 3521.056).abs() < 0.01, "tvd {}", td.position.tvd);
    assert!((at(&mc, 2100.0).position.tvd - 1944.29).abs() < 0.01);
    assert!((at(&mc, 5100.0).position.tvd - 3444.29).abs() < 0.01);
    // DLS of the builds, °/30 m, exact by construction.
    assert!((dls_deg_per_30m(at(&mc, 1500.0).dls) - 2.0).abs() < 1e-9);
    assert!((dls_deg_per_30m(at(&mc, 5250.0).dls) - 3.0).abs() < 1e-9);
}

/// Distance from `p` to the circular arc from station `a` to `b` computed
/// from the circle's centre: the point must be on the circle and in its plane.
fn distance_to_arc(p: Vec3, pa: Vec3, ta: Vec3, tb: Vec3, length: f64) -> f64 {
    let beta = 2.0 * ((tb - ta).norm() / 2.0).asin();
    let radius = length / beta;
    let normal = (tb - ta * beta.cos()).normalized();
    let centre = pa + normal * radius;
    let binormal = ta.cross(normal);
    let d = p - centre;
    let out_of_plane = d.dot(binormal);
    let in_plane = d.reject(binormal).norm() - radius;
    in_plane.hypot(out_of_plane)
}

#[test]
fn interpolation_lies_on_the_arc() {
    let st = vec![
        Station::from_degrees(1000.0, 10.0, 20.0),
        Station::from_degrees(1100.0, 35.0, 80.0),
        Station::from_degrees(1130.0, 36.0, 79.0),
        Station::from_degrees(1400.0, 120.0, 300.0),
    ];
    let survey = Survey::new(st.clone()).unwrap();
    let mc = MinCurve::new(&survey);
    for w in 0..3 {
        let (a, b) = (st[w], st[w + 1]);
        let pa = mc.points()[w].position.vec();
        let pb = mc.points()[w + 1].position.vec();
        let ta = Vec3::from_inc_azi(a.inc, a.azi);
        let tb = Vec3::from_inc_azi(b.inc, b.azi);
        let len = b.md - a.md;
        for k in 0..=50 {
            let md = a.md + len * k as f64 / 50.0;
            let p = mc.point_at(md, Side::Below).unwrap().position.vec();
            let d = distance_to_arc(p, pa, ta, tb, len);
            assert!(d < 1e-9 * len, "interval {w} md {md}: {d} m off the arc");
        }
        // The arc's end lands on the next station computed by the ratio factor.
        let end = mc.point_at(b.md, Side::Above).unwrap().position.vec();
        assert!((end - pb).norm() < 1e-9 * len);
    }
}

#[test]
fn resampling_at_one_foot_reproduces_the_stations() {
    let survey = ProfileBuilder::new(30.0)
        .unwrap()
        .hold(500.0)
        .unwrap()
        .curve_to(50.0 * DEG, 120.0 * DEG, rad_per_m_from_deg_per_30m(4.0))
        .unwrap()
        .build_turn(600.0, rad_per_m_from_deg_per_30m(1.5), rad_per_m_from_deg_per_30m(-2.0))
        .unwrap()
        .hold(3000.0)
        .unwrap()
        .build()
        .unwrap();
    let mc = MinCurve::new(&survey);
    let mds = mc.resample_mds(0.3048, &[]).unwrap();
    let fine = MinCurve::new(&mc.resample(&mds).unwrap());
    for p in mc.points() {
        let q = fine.point_at(p.md, Side::Below).unwrap().position.vec();
        let d = (q - p.position.vec()).norm();
        assert!(d < 1e-3, "station at {} m moved {d} m after resampling", p.md);
    }
}

#[test]
fn resampling_keeps_requested_mds() {
    let survey = iscwsa_1();
    let mc = MinCurve::new(&survey);
    let keep = [1234.5, 2500.25, 7999.9];
    let mds = mc.resample_mds(10.0, &keep).unwrap();
    for k in keep {
        assert!(mds.iter().any(|m| (m - k).abs() < 1e-12), "{k} kept");
    }
    assert!(mds.windows(2).all(|w| w[1] > w[0] && w[1] - w[0] <= 10.0 + 1e-9));
    assert_eq!(*mds.last().unwrap(), 8000.0);
}

#[test]
fn azimuth_wrap_358_to_2() {
    let survey = Survey::new(vec![Station::from_degrees(1000.0, 60.0, 358.0), Station::from_degrees(1030.0, 60.0, 2.0)]).unwrap();
    let mc = MinCurve::new(&survey);
    let dl = mc.points()[1].dogleg;
    // Same inclination i, azimuth change Δa: cos β = cos²i + sin²i cos Δa.
    let i = 60.0 * DEG;
    let expect = (i.cos().powi(2) + i.sin().powi(2) * (4.0 * DEG).cos()).acos();
    assert!((dl - expect).abs() < 1e-12, "{dl} vs {expect}");
    assert!(dl < 4.0 * DEG, "a 4° turn, not 356°");
    let mid = mc.station_at(1015.0).unwrap();
    let a = mid.azi.to_degrees();
    assert!(!(2.0..=358.0).contains(&a), "mid-point azimuth {a} lies on the short side");
}

#[test]
fn ratio_factor_is_stable_near_zero_dogleg() {
    for tiny in [0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1.0001e-4] {
        let survey = Survey::new(vec![Station { md: 0.0, inc: 0.5, azi: 1.0 }, Station { md: 100.0, inc: 0.5 + tiny, azi: 1.0 }]).unwrap();
        let p = MinCurve::new(&survey).points()[1].position;
        assert!(p.tvd.is_finite());
        // Planar arc of inclination change Δ over L: ΔTVD = L cos(ī) sin(Δ/2)/(Δ/2).
        let half = tiny / 2.0;
        let sinc = if half == 0.0 { 1.0 } else { half.sin() / half };
        let expect_tvd = 100.0 * (0.5f64 + half).cos() * sinc;
        assert!((p.tvd - expect_tvd).abs() < 1e-10, "dogleg {tiny}: tvd {} vs {}", p.tvd, expect_tvd);
    }
}

#[test]
fn shallowest_point_includes_the_peak_inside_an_arc() {
    use wellpath::trajectory::Side;
    use wellpath::Trajectory;
    // Down 10 m, round to 170° over 30 m, back to 10° over 200 m: the last
    // arc climbs about 59 m while its inclination is above 90°, so its peak,
    // between its stations, is above the surface.
    let s = Survey::new(vec![
        Station::from_degrees(0.0, 0.0, 0.0),
        Station::from_degrees(10.0, 0.0, 0.0),
        Station::from_degrees(40.0, 170.0, 20.0),
        Station::from_degrees(240.0, 10.0, 20.0),
    ])
    .unwrap();
    let mc = MinCurve::new(&s);
    let (tvd, md) = mc.shallowest();
    let sampled = (0..=24_000).map(|k| mc.point_at(k as f64 * 0.01, Side::Below).unwrap().position.tvd).fold(f64::INFINITY, f64::min);
    assert!((tvd - sampled).abs() < 1e-6, "peak {tvd} m at {md} m vs sampled {sampled} m");
    assert!(md > 40.0 && md < 240.0 && tvd < -40.0, "inside the last arc, above the surface: {tvd} m at {md} m");
    assert!(mc.points().iter().all(|p| p.position.tvd > tvd + 1.0), "a station-only check would miss it");
    assert!(mc.check_below_surface().unwrap_err().to_string().contains("rises above the surface"));
    let down = Survey::new(vec![Station::from_degrees(0.0, 0.0, 0.0), Station::from_degrees(1000.0, 90.0, 0.0)]).unwrap();
    assert!(MinCurve::new(&down).check_below_surface().is_ok());
}
