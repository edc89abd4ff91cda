//! The LAS reader against files written by the Python `lasio` package
//! (`scripts/make-lasio-fixtures.py`: unwrapped and wrapped, NULLs, uneven
//! time steps) and the values lasio reads back from them; malformed files;
//! channels and units to SI.

use rigdata::{las, Channel, ChannelMap, Log};

fn fixture(name: &str) -> String {
    std::fs::read_to_string(format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn files_written_by_lasio_read_back_to_lasio_values() {
    // Every value equal to lasio's reading of the same file to 10⁻¹² relative
    // (lasio writes 5 decimals; both read those same digits), NULLs in the
    // same places, units as lasio reads them.
    let reference: serde_json::Value = serde_json::from_str(&fixture("lasio_values.json")).unwrap();
    for name in ["lasio_unwrapped.las", "lasio_wrapped.las"] {
        let file = las::read(&fixture(name), name).unwrap();
        let want = &reference["files"][name];
        assert_eq!(file.wrap, want["_wrap"] == "YES", "{name}");
        assert_eq!(file.null, Some(-999.25));
        assert_eq!(file.curves.len(), want["_units"].as_object().unwrap().len(), "{name}");
        for (curve, values) in file.curves.iter().zip(&file.data) {
            assert_eq!(curve.unit, want["_units"][&curve.mnemonic], "{name} {}", curve.mnemonic);
            let expected = want[&curve.mnemonic].as_array().unwrap();
            assert_eq!(values.len(), expected.len(), "{name} {}", curve.mnemonic);
            for (v, e) in values.iter().zip(expected) {
                match e.as_f64() {
                    None => assert!(v.is_nan(), "{name} {}: {v} where lasio has NULL", curve.mnemonic),
                    Some(e) => assert!((v - e).abs() <= 1e-12 * e.abs().max(1.0), "{name} {}: {v} vs {e}", curve.mnemonic),
                }
            }
        }
    }
}

#[test]
fn curves_map_to_channels_in_si() {
    // HKLD klbf → hookload N (× 4448.22), TORQUE kft.lbf → N·m (× 1355.82),
    // RPM → rev/s (÷ 60), BITDEP/DMEA ft → m, SPPA psi → Pa.
    let name = "lasio_unwrapped.las";
    let file = las::read(&fixture(name), name).unwrap();
    let log = Log::from_las(&file, &ChannelMap::new(), name).unwrap();
    let first = |c: Channel| log.get(c).unwrap().values[0];
    assert!((first(Channel::Hookload) - 180.42096 * 4_448.221_615_260_5).abs() < 1e-6);
    assert!((first(Channel::SurfaceTorque) - 14.87053 * 1_355.817_948_331_400_4).abs() < 1e-6);
    assert!((first(Channel::SurfaceRpm) - 121.49958 / 60.0).abs() < 1e-12);
    assert!((first(Channel::BitDepth) - 9000.02107 * 0.3048).abs() < 1e-9);
    assert!((first(Channel::HoleDepth) - 9010.0 * 0.3048).abs() < 1e-9);
    assert!((first(Channel::StandpipePressure) - 3240.25770 * 6_894.757_293_168).abs() < 1e-6);
    assert_eq!(log.get(Channel::Time).unwrap().mnemonic, "TIME");
    assert!(log.get(Channel::Hookload).unwrap().values[5].is_nan());
}

#[test]
fn overrides_win_and_wrong_units_are_refused() {
    let text = fixture("lasio_unwrapped.las");
    let file = las::read(&text, "f.las").unwrap();
    // DMEA read as bit depth instead; SPPA ignored.
    let map = ChannelMap::with_overrides("[channels]\nDMEA = \"bit_depth\"\nBITDEP = \"ignore\"\nSPPA = \"ignore\"\n", "map.toml").unwrap();
    let log = Log::from_las(&file, &map, "f.las").unwrap();
    assert_eq!(log.get(Channel::BitDepth).unwrap().mnemonic, "DMEA");
    assert!(log.get(Channel::StandpipePressure).is_none());
    let bad = ChannelMap::with_overrides("[channels]\nX = \"hook_load\"\n", "map.toml").unwrap_err();
    assert!(bad.to_string().contains("hook_load") && bad.to_string().contains("hookload"), "{bad}");
    // A hookload in metres, and one in an unknown unit: refused with the curve's line.
    let wrong = text.replace("HKLD  .klbf", "HKLD  .m   ");
    let e = Log::from_las(&las::read(&wrong, "f.las").unwrap(), &ChannelMap::new(), "f.las").unwrap_err().to_string();
    assert!(e.starts_with("f.las:24:") && e.contains("HKLD") && e.contains("Length"), "{e}");
    let unknown = text.replace("HKLD  .klbf", "HKLD  .zorg");
    let e = Log::from_las(&las::read(&unknown, "f.las").unwrap(), &ChannelMap::new(), "f.las").unwrap_err().to_string();
    assert!(e.contains("'zorg' is not known"), "{e}");
}

#[test]
fn malformed_files_give_line_numbered_errors() {
    let good = "~V\nVERS. 2.0 : v\nWRAP. NO : w\n~W\nNULL. -999.25 : n\n~C\nDEPT.m : depth\nHKLD.kN : hookload\n~A\n1 2\n2 3\n";
    assert_eq!(las::read(good, "g").unwrap().data, vec![vec![1.0, 2.0], vec![2.0, 3.0]]);
    let cases: [(&str, &str, &str); 7] = [
        (&good.replace("2 3\n", "2 3 4\n"), "g:11:", "3 values where the ~C section declares 2"),
        (&good.replace("2 3\n", "2 x\n"), "g:11:", "'x' is not a number"),
        (&good.replace("WRAP. NO", "WRAP. MAYBE"), "g:3:", "WRAP must be YES or NO"),
        (&good.replace("NULL. -999.25", "NULL. none"), "g:5:", "NULL value 'none'"),
        (&good.replace("~C\n", "~Q\n"), "g:6:", "unknown section '~Q'"),
        (&good.replace("~A\n1 2\n2 3\n", ""), "g:", "no ~A section"),
        (&good.replace("HKLD.kN : hookload", "HKLD kN hookload"), "g:8:", "no '.'"),
    ];
    for (text, at, what) in cases {
        let e = las::read(text, "g").unwrap_err().to_string();
        assert!(e.starts_with(at) && e.contains(what), "{e} (expected {at} … {what})");
    }
    // Wrapped: a row cut short at the end.
    let wrapped = "~V\nVERS. 2.0 : v\nWRAP. YES : w\n~C\nDEPT.m : d\nA.m : a\nB.m : b\n~A\n1\n2 3\n4\n5\n";
    let e = las::read(wrapped, "w").unwrap_err().to_string();
    assert!(e.starts_with("w:11:") && e.contains("2 of 3"), "{e}");
}

#[test]
fn written_files_read_back() {
    // Our writer's output read by our reader: the same curves and values
    // (NaN stays NaN), the odd spacing kept.
    let name = "lasio_wrapped.las";
    let file = las::read(&fixture(name), name).unwrap();
    let again = las::read(&las::write(&file), "again").unwrap();
    assert_eq!(again.curves.iter().map(|c| &c.mnemonic).collect::<Vec<_>>(), file.curves.iter().map(|c| &c.mnemonic).collect::<Vec<_>>());
    for (a, b) in again.data.iter().zip(&file.data) {
        for (x, y) in a.iter().zip(b) {
            assert!(x == y || (x.is_nan() && y.is_nan()));
        }
    }
}
