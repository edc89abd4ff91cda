//! WITSML 1.4.1.1 logs of real rig data: every log of Volve wellbore
//! NO 15/9-F-7 (Equinor Volve release, `tests/data/volve/README.md`).

use rigdata::witsml::read_logs;
use rigdata::{Channel, ChannelMap, Log};
use std::path::{Path, PathBuf};

fn wellbore() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/volve/Norway-Statoil-NO 15_$47$_9-F-7/1/log")
}

fn xml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            xml_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "xml") {
            out.push(p);
        }
    }
}

/// The raw cells of each `<data>` row of `text`, split by hand (an
/// independent reading of the same rows).
fn raw_rows(text: &str) -> Vec<Vec<String>> {
    text.split("<data>").skip(1).map(|r| r.split("</data>").next().unwrap().split(',').map(|c| c.trim().to_string()).collect()).collect()
}

#[test]
fn every_volve_log_of_a_wellbore_ingests() {
    // Each log: as many curves as mnemonicList names, every row read, a
    // value NaN exactly where the file's cell is empty or the null value
    // (−999.25), the time index strictly increasing UTC seconds within the
    // release's dates (July 2016), and every curve that maps to a drilling
    // channel carrying a unit of its quantity (else from_witsml fails), or
    // none, which is warned about.
    let mut files = Vec::new();
    xml_files(&wellbore(), &mut files);
    assert_eq!(files.len(), 3, "{files:?}");
    let map = ChannelMap::new();
    let mut names = Vec::new();
    for path in &files {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).unwrap();
        let logs = read_logs(&text, &name).unwrap();
        assert_eq!(logs.len(), 1);
        let log = &logs[0];
        names.push(log.name.clone());
        let rows = raw_rows(&text);
        assert!(log.time_indexed);
        assert_eq!(log.curves.len(), rows[0].len(), "{}", log.name);
        for (k, curve) in log.curves.iter().enumerate() {
            assert_eq!(curve.values.len(), rows.len(), "{} {}", log.name, curve.mnemonic);
            if k == 0 {
                assert!(curve.values.windows(2).all(|w| w[1] > w[0]), "{}: time not increasing", log.name);
                // 2016-07-01 to 2016-08-01 UTC.
                assert!(curve.values.iter().all(|&t| (1_467_331_200.0..1_470_009_600.0).contains(&t)), "{}", log.name);
                continue;
            }
            for (v, row) in curve.values.iter().zip(&rows) {
                let cell = &row[k];
                let missing = cell.is_empty() || cell.parse::<f64>().ok() == Some(-999.25);
                assert_eq!(v.is_nan(), missing, "{} {}: {v} from '{cell}'", log.name, curve.mnemonic);
                if !missing {
                    assert_eq!(*v, cell.parse::<f64>().unwrap());
                }
            }
        }
        let si = Log::from_witsml(log, &map, &name).unwrap();
        assert_eq!(si.channels.len(), log.curves.len());
        if log.name == "GenTime" {
            // RIGHEAVE is declared 'unitless' in F-7's GenTime (m in F-4's):
            // said, and not used as heave.
            assert!(si.warnings.iter().any(|w| w.contains("RIGHEAVE")), "{:?}", si.warnings);
            assert!(si.get(Channel::Heave).is_none());
        }
        if log.name == "GenTime" {
            // Hookload in N, RPM from c/s (rev/s, SI here), heave in m.
            for c in [Channel::Hookload, Channel::SurfaceTorque, Channel::SurfaceRpm, Channel::BitDepth, Channel::BlockPosition, Channel::RigActivity] {
                assert!(si.get(c).is_some(), "GenTime: no {}", c.name());
            }
            let hookload = si.get(Channel::Hookload).unwrap();
            let typical = hookload.values.iter().filter(|v| v.is_finite()).copied().fold(0.0, f64::max);
            // The block and top drive alone weigh about 650 kN (README).
            assert!(typical > 6e5 && typical < 3e6, "largest hookload {typical} N");
        }
    }
    names.sort();
    assert_eq!(names, ["GenTime", "TripConn", "TripTime"]);
}

#[test]
fn malformed_witsml_says_where() {
    let good = "<logs><log><name>L</name><indexType>date time</indexType><nullValue>-999.25</nullValue>\n<logData><mnemonicList>Time,HKLD</mnemonicList><unitList>unitless,N</unitList>\n<data>2016-07-01T00:00:00Z,1</data>\n<data>2016-07-01T00:00:01Z,-999.25</data></logData></log></logs>";
    let logs = read_logs(good, "g.xml").unwrap();
    assert_eq!(logs[0].curves[1].values[0], 1.0);
    assert!(logs[0].curves[1].values[1].is_nan());
    for (text, what) in [
        (good.replace(",-999.25</data>", ",x</data>"), "'x' is not a number"),
        (good.replace("2016-07-01T00:00:01Z", "yesterday"), "not an ISO-8601 time"),
        (good.replace(",-999.25</data>", ",1,2</data>"), "3 values for 2 mnemonics"),
        (good.replace("</log></logs>", ""), "ends inside a <log>"),
        (good.replace("<unitList>unitless,N</unitList>", "<unitList>N</unitList>"), "1 units for 2 mnemonics"),
        (good.replace("</logData>", "</logDat>"), "not well-formed"),
    ] {
        let e = read_logs(&text, "g.xml").unwrap_err().to_string();
        assert!(e.starts_with("g.xml:") && e.contains(what), "{e} (expected {what})");
    }
}
