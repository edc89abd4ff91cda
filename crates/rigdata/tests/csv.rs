//! CSV logs with units in the header.

use rigdata::csv_log::{read, split_header};
use rigdata::{Channel, ChannelMap, Log};

#[test]
fn header_units_in_every_spelling() {
    // The Volve "Kaggle" export writes the unit as the last word
    // (drilling-channels.md); others bracket it.
    assert_eq!(split_header("Bit Depth m"), ("Bit Depth".into(), "m".into()));
    assert_eq!(split_header("Total Hookload kkgf"), ("Total Hookload".into(), "kkgf".into()));
    assert_eq!(split_header("Hookload [klbf]"), ("Hookload".into(), "klbf".into()));
    assert_eq!(split_header("TQA (kN.m)"), ("TQA".into(), "kN.m".into()));
    assert_eq!(split_header("Rig Mode unitless"), ("Rig Mode".into(), "unitless".into()));
    assert_eq!(split_header("Weight on Bit"), ("Weight on Bit".into(), String::new()));
}

#[test]
fn a_kaggle_style_export_reads_to_si() {
    // kkgf is a tonne-force: 100 kkgf = 980.665 kN; times to UTC seconds;
    // an empty cell is missing.
    let text = "Time,Bit Depth m,Total Hookload kkgf,Average Surface Torque kN.m,Average Rotary Speed rpm\n\
                2016-07-01T00:00:00Z,1000.5,100,12,120\n\
                2016-07-01T00:00:02.5Z,1000.6,,12.5,121\n";
    let columns = read(text, "k.csv").unwrap();
    let log = Log::from_csv(&columns, &ChannelMap::new(), "k.csv").unwrap();
    assert_eq!(log.get(Channel::Time).unwrap().values, vec![1_467_331_200.0, 1_467_331_202.5]);
    let hookload = &log.get(Channel::Hookload).unwrap().values;
    assert!((hookload[0] - 980_665.0).abs() < 1e-6 && hookload[1].is_nan());
    assert_eq!(log.get(Channel::SurfaceTorque).unwrap().values[1], 12_500.0);
    assert_eq!(log.get(Channel::SurfaceRpm).unwrap().values[0], 2.0);
    assert!((log.get(Channel::BitDepth).unwrap().values[0] - 1000.5).abs() < 1e-12);
}

#[test]
fn malformed_csv_says_where() {
    let head = "Time,Hookload [kN]\n";
    for (body, at, what) in [
        ("2016-07-01T00:00:00Z,1\n2016-07-01T00:00:01Z,x\n", "c.csv:3:", "'x' is not a number"),
        ("2016-07-01T00:00:00Z,1\nlater,2\n", "c.csv:3:", "not an ISO-8601 time"),
        ("2016-07-01T00:00:00Z,1,5\n", "c.csv:2:", "3 cells where the header has 2"),
    ] {
        let e = read(&format!("{head}{body}"), "c.csv").unwrap_err().to_string();
        assert!(e.starts_with(at) && e.contains(what), "{e} (expected {at} … {what})");
    }
    let e = Log::from_csv(&read("Hookload [furlong]\n1\n", "c.csv").unwrap(), &ChannelMap::new(), "c.csv").unwrap_err().to_string();
    assert!(e.contains("'furlong' is not known"), "{e}");
}

#[test]
fn the_store_keeps_samples_and_imports_once() {
    // A CSV log into a fresh database: the hookload comes back in SI over a
    // time range; the same bytes again add nothing.
    let dir = std::env::temp_dir().join(format!("rigdata-store-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let db = dir.join("w.sqlite");
    let _ = std::fs::remove_file(&db);
    let mut text = String::from("Time,Hookload [klbf]\n");
    for i in 0..10_000 {
        text.push_str(&format!("{},{}\n", i, 100.0 + (i % 7) as f64));
    }
    let log = Log::from_csv(&read(&text, "s.csv").unwrap(), &ChannelMap::new(), "s.csv").unwrap();
    let mut store = rigdata::store::Store::open(&db).unwrap();
    assert!(matches!(store.import("W", "s.csv", text.as_bytes(), &log).unwrap(), rigdata::store::Imported::New { samples: 10_000, .. }));
    assert!(matches!(store.import("W", "s.csv", text.as_bytes(), &log).unwrap(), rigdata::store::Imported::AlreadyThere { .. }));
    assert_eq!(store.sources("W").unwrap(), 1);
    // Samples 5000–5100 s (inside one 4096-sample chunk) and 8190–8200 s
    // (across two).
    for (from, to) in [(5000.0, 5100.0), (8190.0, 8200.0)] {
        let s = store.samples("W", "hookload", from, to).unwrap();
        assert_eq!(s.len(), (to - from) as usize + 1);
        for (t, v) in s {
            assert!((v - (100.0 + (t as usize % 7) as f64) * 4_448.221_615_260_5).abs() < 1e-6);
        }
    }
}
