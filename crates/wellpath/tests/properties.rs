//! Property tests: random bytes and random surveys never panic the parsers or
//! the geometry, and geometric invariants hold on random wells.

use proptest::prelude::*;
use wellpath::csv_survey::parse_survey_csv;
use wellpath::trajectory::Side;
use wellpath::{MinCurve, SplineTrajectory, Station, Survey, Trajectory};

fn random_stations() -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
    prop::collection::vec((0.01f64..200.0, 0.0f64..180.0, -720.0f64..720.0), 2..40)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn csv_parser_never_panics_on_bytes(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = parse_survey_csv(&text, "fuzz.csv", None);
        let with_header = format!("md_m,inc_deg,azi_deg\n{text}");
        let _ = parse_survey_csv(&with_header, "fuzz.csv", None);
    }

    #[test]
    fn geometry_of_random_surveys_is_finite_and_consistent(rows in random_stations(), q in 0.0f64..1.0) {
        let mut md = 0.0;
        let st: Vec<Station> = rows.iter().map(|&(dmd, inc, azi)| { md += dmd; Station::from_degrees(md, inc, azi) }).collect();
        let survey = Survey::new(st).unwrap();
        let mc = MinCurve::new(&survey);
        let (a, b) = mc.md_range();
        let m = a + q * (b - a);
        let p = mc.point_at(m, Side::Below).unwrap();
        prop_assert!(p.position.vec().is_finite());
        prop_assert!((p.tangent.norm() - 1.0).abs() < 1e-9);
        // A path is never shorter than its chord.
        let first = mc.points()[0].position.vec();
        prop_assert!((p.position.vec() - first).norm() <= (m - a) * (1.0 + 1e-9) + 1e-9);
        for pt in mc.points() {
            prop_assert!(pt.dogleg >= 0.0 && pt.dogleg <= std::f64::consts::PI + 1e-12);
        }
        let sp = SplineTrajectory::new(&survey);
        let s = sp.sample(m).unwrap();
        prop_assert!(s.position.vec().is_finite() && s.curvature.is_finite() && s.torsion.is_finite());
        prop_assert!(mc.point_at(b + 1.0, Side::Below).is_err());
    }

    #[test]
    fn survey_validation_rejects_or_accepts_without_panic(rows in prop::collection::vec((any::<f64>(), any::<f64>(), any::<f64>()), 0..10)) {
        let st = rows.iter().map(|&(m, i, a)| Station { md: m, inc: i, azi: a }).collect();
        if let Ok(s) = Survey::new(st) {
            let _ = MinCurve::new(&s);
        }
    }
}
