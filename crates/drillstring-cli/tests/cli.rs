//! End-to-end tests of the `drillstring` binary: outputs, JSON keys, and one
//! clear error line with exit code 2 for every kind of bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_drillstring"))
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("drillstring-cli-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn json(out: &Output) -> serde_json::Value {
    assert!(out.status.success(), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn survey_json_has_stations_with_units_in_keys() {
    let out_dir = tmp("survey");
    let out = run(&["survey", data("survey_ft.csv").to_str().unwrap(), "--json", "--out", out_dir.to_str().unwrap()]);
    let v = json(&out);
    let st = v["stations"].as_array().unwrap();
    assert_eq!(st.len(), 5);
    for key in ["md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m", "dls_deg_per_30m"] {
        assert!(st[2][key].is_number(), "{key}");
    }
    assert!((st[1]["md_m"].as_f64().unwrap() - 304.8).abs() < 1e-9);
    // 358° → 2° is a 4° turn: the dogleg from 1300 ft to 1600 ft is small.
    assert!(st[3]["dogleg_deg"].as_f64().unwrap() < 10.0);
    for f in ["survey.csv", "survey.json", "plan.png", "plan.svg", "vertical_section.png", "dls.svg"] {
        assert!(out_dir.join(f).exists(), "{f} written");
    }
}

#[test]
fn td_json_on_the_embedded_example() {
    let out_dir = tmp("td");
    let v = json(&run(&["td", "--example", "--json", "--no-plots", "--out", out_dir.to_str().unwrap()]));
    let ops = v["operations"].as_array().unwrap();
    assert_eq!(ops.len(), 7);
    fn no_nulls(v: &serde_json::Value, path: &str) {
        match v {
            serde_json::Value::Null => panic!("null at {path}"),
            serde_json::Value::Object(m) => m.iter().for_each(|(k, v)| no_nulls(v, &format!("{path}.{k}"))),
            serde_json::Value::Array(a) => a.iter().enumerate().for_each(|(i, v)| no_nulls(v, &format!("{path}[{i}]"))),
            _ => {}
        }
    }
    no_nulls(&v, "td");
    assert!(v["warnings"].as_array().is_some_and(|w| !w.is_empty()), "case warnings in the JSON");
    assert_eq!(v["buckling_clearance"], "pipe_body");
    for op in ops {
        // An operation with no equilibrium (locked) has no hookload to report.
        let keys: &[&str] = if op["valid"] == true { &["name", "kind", "hookload_n", "surface_torque_n_m"] } else { &["name", "kind", "lockup"] };
        for key in keys {
            assert!(!op[key].is_null(), "{key} in {}", op["name"]);
        }
        let p = &op["profile"][100];
        for key in ["md_m", "effective_tension_n", "torque_n_m", "wall_force_n_per_m"] {
            assert!(p[key].is_number(), "{key} in profile");
        }
    }
    let pickup = ops.iter().find(|o| o["kind"] == "trip_out").unwrap();
    let rob = ops.iter().find(|o| o["kind"] == "rotate_off_bottom").unwrap();
    assert!(pickup["hookload_n"].as_f64() > rob["hookload_n"].as_f64());
    assert!(out_dir.join("profile_pickup.csv").exists());
}

#[test]
fn td_table_and_plots_on_a_file_case() {
    let out_dir = tmp("td-file");
    let out = run(&["td", data("small.toml").to_str().unwrap(), "--units", "si", "--out", out_dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("trip_out") && text.contains("HL kN"), "{text}");
    for f in ["tension.png", "torque.svg", "wall_force.png", "wall_force_per_joint.png", "stress.png"] {
        assert!(out_dir.join(f).exists(), "{f}");
    }
}

#[test]
fn json_case_equals_toml_case() {
    let toml_text = std::fs::read_to_string(data("small.toml")).unwrap();
    let value: toml::Value = toml::from_str(&toml_text).unwrap();
    let dir = tmp("json-case");
    let path = dir.join("small.json");
    std::fs::write(&path, serde_json::to_string(&value).unwrap()).unwrap();
    let a = json(&run(&["td", data("small.toml").to_str().unwrap(), "--json", "--no-plots", "--out", dir.to_str().unwrap()]));
    let b = json(&run(&["td", path.to_str().unwrap(), "--json", "--no-plots", "--out", dir.to_str().unwrap()]));
    assert_eq!(a["operations"][0]["hookload_n"], b["operations"][0]["hookload_n"]);
}

#[test]
fn broomstick_with_measured_overlay() {
    let dir = tmp("broom");
    let out = run(&["broomstick", data("small.toml").to_str().unwrap(), "--measured", data("measured.csv").to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("2 measured points"), "{text}");
    assert!(dir.join("broomstick_hookload.png").exists() && dir.join("broomstick.csv").exists());
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("broomstick.json")).unwrap()).unwrap();
    // 20 depths (100 m to 2000 m) × 2 friction pairs × 2 operations.
    assert_eq!(v["points"].as_array().unwrap().len(), 80);
}

#[test]
fn check_prints_a_summary() {
    let out = run(&["check", "--example"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("total length") && text.contains("buoyed") && text.contains("rotary table"), "{text}");
}

#[test]
fn help_on_every_command() {
    for cmd in ["survey", "check", "td", "broomstick", "example"] {
        let out = run(&[cmd, "--help"]);
        assert!(out.status.success() && !out.stdout.is_empty(), "{cmd} --help");
    }
}

/// Runs `td`, `check` and `broomstick` on the small case with `from`
/// replaced by `to`; expects from each exit code 2 and one stderr line
/// containing every `expect` fragment (`check` rejects what the models reject).
fn bad_case(name: &str, from: &str, to: &str, expect: &[&str]) {
    let text = std::fs::read_to_string(data("small.toml")).unwrap();
    assert!(text.contains(from), "{name}: fixture lacks '{from}'");
    let dir = tmp(name);
    let path = dir.join("case.toml");
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    for command in ["td", "check", "broomstick"] {
        let mut args = vec![command, path.to_str().unwrap()];
        if command != "check" {
            args.extend(["--no-plots", "--out", dir.to_str().unwrap()]);
        }
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{name}: {command} exit code; stdout {}", String::from_utf8_lossy(&out.stdout));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim().lines().count(), 1, "{name}: {command}: one line, got {err}");
        for e in expect {
            assert!(err.contains(e), "{name}: {command}: '{e}' missing from: {err}");
        }
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
}

#[test]
fn bad_inputs_give_one_clear_line_and_exit_2() {
    bad_case("malformed", "[fluid]", "[fluid", &["case.toml"]);
    bad_case("missing-unit", r#"od = "6.5 in""#, r#"od = "6.5""#, &["string[1].od", "no unit"]);
    bad_case("unknown-unit", r#"density = "1.2 sg""#, r#"density = "1.2 furlongs""#, &["fluid.density", "unknown unit"]);
    bad_case("zero-size", r#"od = "6.5 in""#, r#"od = "0 in""#, &["outer diameter", "positive"]);
    bad_case("negative-size", r#"length = "90 m""#, r#"length = "-90 m""#, &["length", "positive"]);
    bad_case("id-over-od", r#"id = "2.8125 in""#, r#"id = "7 in""#, &["inner diameter", "not smaller"]);
    bad_case("nan", "[800, 30, 45]", "[800, nan, 45]", &["well.stations", "not a finite"]);
    bad_case("non-increasing", "[800, 30, 45]", "[400, 30, 45]", &["station 3", "not greater"]);
    bad_case(
        "deeper-than-hole",
        r#"block_weight = "40 klbf""#,
        "block_weight = \"40 klbf\"\nbit_depth = \"2500 m\"",
        &["settings.bit_depth", "deeper than the hole"],
    );
    bad_case("unknown-field", "[settings]", "[settings]\nmesh_stp = \"1 m\"", &["unknown field"]);
    bad_case("unknown-kind", r#"kind = "drill_collar""#, r#"kind = "drill_colar""#, &["string[1].kind", "not a component kind"]);
    bad_case("bad-operation", r#"speed = "0.5 m/s""#, r#"speed = "-0.5 m/s""#, &["operations[1]", "positive trip speed"]);
    bad_case("short-string", "count = 220", "count = 20", &["string", "shorter than the bit depth"]);
    // Components that cannot pass the hole: a collar, a stabiliser's blades, a bit.
    bad_case("wide-collar", r#"od = "6.5 in""#, r#"od = "8.7 in""#, &["case.toml", "component 'drill_collar'", "cannot pass hole section 2"]);
    bad_case(
        "wide-blades",
        "[[string]]\nkind = \"drill_collar\"",
        "[[string]]\nkind = \"stabilizer\"\nod = \"6.5 in\"\nlength = \"2 m\"\nblade_od = \"8.8 in\"\n\n[[string]]\nkind = \"drill_collar\"",
        &["component 'stabilizer'", "cannot pass"],
    );
    bad_case(
        "wide-bit",
        "[[string]]\nkind = \"drill_collar\"",
        "[[string]]\nkind = \"bit\"\nod = \"8.75 in\"\nlength = \"0.3 m\"\n\n[[string]]\nkind = \"drill_collar\"",
        &["component 'bit'", "8.750 in", "cannot pass"],
    );
    bad_case("joint-below-body", r#"tool_joint = { od = "6.625 in""#, r#"tool_joint = { od = "4.5 in""#, &["tool-joint OD", "smaller than the body OD"]);
    bad_case("dense-fluid", r#"density = "1.2 sg""#, r#"density = "8 sg""#, &["fluid", "denser than any drilling fluid"]);
    bad_case("floating-pipe", r#"density = "1.2 sg""#, "inside_density = \"0 sg\"\nannulus_density = \"2.6 sg\"", &["floats in this fluid"]);
    bad_case(
        "above-surface",
        "[[0, 0, 0], [500, 0, 0], [800, 30, 45], [2000, 30, 45]]",
        "[[0, 0, 0], [100, 170, 0], [800, 170, 45], [2000, 30, 45]]",
        &["well", "rises above the surface"],
    );
    bad_case(
        "tie-on-ignored",
        "stations = { md_unit",
        "profile = [{ type = \"hold\", length = \"2000 m\" }]\ntie_on = { md = \"0 m\", tvd = \"0 m\", north = \"0 m\", east = \"0 m\" }\n#",
        &["well.tie_on", "profile"],
    );
    bad_case(
        "profile-up",
        "stations = { md_unit",
        "profile = [{ type = \"hold\", length = \"2000 m\" }, { type = \"hold_to\", md = \"1500 m\" }]\n#",
        &["well.profile[2]", "above the end of the profile"],
    );
    bad_case(
        "tortuosity-too-big",
        "stations = { md_unit",
        "tortuosity = [{ type = \"sinusoidal\", top = \"600 m\", bottom = \"1500 m\", amplitude = \"20 deg\", period = \"30 m\" }]\nstations = { md_unit",
        &["well.tortuosity", "dogleg severity"],
    );
    // Found by fuzzing the example's values: a bit at the surface made a mesh
    // with no element and the report indexed it.
    bad_case("bit-at-surface", r#"block_weight = "40 klbf""#, "block_weight = \"40 klbf\"\nbit_depth = \"1e-9 ft\"", &["bit depth", "no string in the hole"]);
    bad_case("tiny-depth-step", r#"depth_step = "100 m""#, r#"depth_step = "0.001 m""#, &["case.toml", "broomstick.depth_step"]);
}

#[test]
fn write_errors_do_not_panic() {
    // A full disk (/dev/full) on stdout: one error line, exit code 2.
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full");
    let Ok(full) = full else { return };
    let dir = tmp("devfull");
    for args in [vec!["example"], vec!["td", "--example", "--no-plots", "--out", dir.to_str().unwrap()], vec!["--help"]] {
        let out = bin().args(&args).stdout(full.try_clone().unwrap()).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn threads_are_bounded() {
    for n in ["0", "100000"] {
        let out = run(&["broomstick", data("small.toml").to_str().unwrap(), "--threads", n, "--no-plots"]);
        assert_eq!(out.status.code(), Some(2), "--threads {n}");
    }
}

#[test]
fn bad_survey_files() {
    let dir = tmp("bad-survey");
    for (name, body, expect) in [
        ("nounit", "md,inc_deg,azi_deg\n0,0,0\n10,1,1\n", "no unit"),
        ("row", "md_m,inc_deg,azi_deg\n0,0,0\n10,abc,1\n", "row 3"),
        ("inc", "md_m,inc_deg,azi_deg\n0,0,0\n10,190,1\n", "outside 0..=180"),
    ] {
        let p = dir.join(format!("{name}.csv"));
        std::fs::write(&p, body).unwrap();
        let out = run(&["survey", p.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(expect) && err.contains(&format!("{name}.csv")), "{name}: {err}");
    }
    let out = run(&["survey", "/nonexistent/survey.csv"]);
    assert_eq!(out.status.code(), Some(2));
}

/// Bug: Rust ignores SIGPIPE, so `drillstring example | head -1` panicked in
/// `println!` ("failed printing to stdout: Broken pipe"). The binary now
/// restores the default action and ends quietly.
#[test]
fn closed_pipe_does_not_panic() {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = bin().arg("example").stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let mut first = [0u8; 16];
    child.stdout.as_mut().unwrap().read_exact(&mut first).unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn td_runs_the_stiff_string_beside_the_soft_one() {
    // `--model all`: a table of the three models side by side; the stiff operations carry their solver report,
    // per-node offsets and buckled intervals; on this smooth J-well in tension the beam's and the
    // spline stiff string's hookloads are within 3 % of the soft string's.
    let dir = tmp("stiff");
    let v = json(&run(&["td", data("small.toml").to_str().unwrap(), "--model", "all", "--json", "--out", dir.to_str().unwrap()]));
    for f in ["stiff_offset.png", "stiff_wall_force.svg", "stiff_side_view.png", "stiff_top_view.svg"] {
        assert!(dir.join(f).exists(), "{f} written");
    }
    // The text run: the three models' hookloads and torques in one table.
    let out = run(&["td", data("small.toml").to_str().unwrap(), "--model", "all", "--no-plots", "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let side_by_side = text.split("models side by side:").nth(1).expect("a side-by-side table");
    assert!(side_by_side.lines().any(|l| l.starts_with("rotary_drilling") && l.split_whitespace().count() == 7), "{side_by_side}");
    // One `operations` array, every entry tagged with its model: the soft
    // string's, then the stiff string's, then the spline stiff string's.
    let of_model = |m: &str| v["operations"].as_array().unwrap().iter().filter(|o| o["model"] == m).cloned().collect::<Vec<_>>();
    let (soft, stiff) = (of_model("soft"), of_model("stiff"));
    assert_eq!(v["operations"].as_array().unwrap().len(), 3 * soft.len());
    assert_eq!(soft.len(), stiff.len());
    for op in v["operations"].as_array().unwrap() {
        assert!(!op["solver"]["converged"].is_null(), "{} ({}): its solver's report", op["name"], op["model"]);
    }
    for (a, b) in soft.iter().zip(&stiff) {
        assert!(b["bit_side_force_n"].as_f64().is_some(), "{}", b["name"]);
        assert_eq!(b["locked"], false);
        assert_eq!(b["solver"]["converged"], true, "{}", b["solver"]);
        let (ha, hb) = (a["hookload_n"].as_f64().unwrap(), b["hookload_n"].as_f64().unwrap());
        assert!((ha - hb).abs() < 0.03 * ha, "{}: soft {ha} N, stiff {hb} N", a["name"]);
        // Per tool joint: the sum of its nodes' wall forces.
        assert!(!b["joints"].as_array().unwrap().is_empty());
        // Where the beam's own shape is buckled, as the soft string's list
        // (this J-well's operations are in tension or lightly compressed:
        // the list is there, and every entry has its MDs and mode).
        for run in b["buckled"].as_array().unwrap() {
            assert!(run["top_md_m"].as_f64().unwrap() <= run["bottom_md_m"].as_f64().unwrap());
            assert!(["sinusoidal", "helical"].contains(&run["mode"].as_str().unwrap()), "{run}");
        }
        let node = &b["profile"][500];
        for key in [
            "md_m",
            "lateral_offset_m",
            "in_contact",
            "clearance_m",
            "wall_force_node_n",
            "wall_force_n_per_m",
            "effective_tension_n",
            "true_tension_n",
            "bending_stress_pa",
            "von_mises_pa",
            "safety_factor",
        ] {
            assert!(!node[key].is_null(), "{key}");
        }
    }
    let spline = of_model("spline-stiff");
    assert_eq!(soft.len(), spline.len());
    for (a, c) in soft.iter().zip(&spline) {
        assert_eq!(c["locked"], false);
        let (ha, hc) = (a["hookload_n"].as_f64().unwrap(), c["hookload_n"].as_f64().unwrap());
        assert!((ha - hc).abs() < 0.03 * ha, "{}: soft {ha} N, spline stiff {hc} N", a["name"]);
    }
}

#[test]
fn a_model_beside_the_soft_string_reports_a_lock_up_as_locked() {
    // The embedded example's sliding cannot move the string down (the soft
    // string locks it, docs/stiff-string.md); the spline stiff string's balance would need the
    // surface to push (−217 kN): locked, with no hookload, as the soft one.
    let dir = tmp("spline-locked");
    let v = json(&run(&["td", "--example", "--model", "spline-stiff", "--json", "--no-plots", "--out", dir.to_str().unwrap()]));
    let by_kind = |model: &str, kind: &str| v["operations"].as_array().unwrap().iter().find(|o| o["model"] == model && o["kind"] == kind).unwrap().clone();
    let sliding = by_kind("spline-stiff", "slide_drilling");
    assert_eq!(sliding["locked"], true, "{sliding}");
    assert!(sliding["hookload_n"].is_null());
    assert_eq!(sliding["solver"]["converged"], false);
    let pickup = by_kind("spline-stiff", "trip_out");
    assert_eq!(pickup["locked"], false);
    assert!(pickup["hookload_n"].as_f64().unwrap() > 0.0);
}

#[test]
fn stiff_broomstick_follows_the_soft_one() {
    // `broomstick --model stiff` on the small J-well every 500 m: each
    // friction pair warm-started from the last at the same depth; where the stiff string solved (or locked),
    // its hookload is within 3 % of the soft string's (smooth well, pipe in
    // tension or lightly compressed), every other point said to be unsolved.
    let dir = tmp("stiff-broomstick");
    let text = std::fs::read_to_string(data("small.toml")).unwrap().replace("depth_step = \"100 m\"", "depth_step = \"500 m\"");
    assert!(text.contains("500 m"));
    let case = dir.join("small.toml");
    std::fs::write(&case, text).unwrap();
    let c = case.to_str().unwrap();
    let soft = json(&run(&["broomstick", c, "--json", "--no-plots", "--out", dir.to_str().unwrap()]));
    let stiff = json(&run(&["broomstick", c, "--model", "stiff", "--json", "--no-plots", "--out", dir.to_str().unwrap()]));
    assert_eq!(stiff["model"], "stiff");
    let (a, b) = (soft["points"].as_array().unwrap(), stiff["points"].as_array().unwrap());
    assert!(b.len() >= a.len() - 1 && !b.is_empty(), "{} soft, {} stiff points", a.len(), b.len());
    let mut compared = 0;
    for p in b {
        let q =
            a.iter().find(|q| q["bit_depth_m"] == p["bit_depth_m"] && q["operation"] == p["operation"] && q["friction_open"] == p["friction_open"]).unwrap();
        if let (Some(hs), Some(hq)) = (p["hookload_n"].as_f64(), q["hookload_n"].as_f64()) {
            assert!((hs - hq).abs() < 0.03 * hq, "{}: stiff {hs} N vs soft {hq} N at {}", p["operation"], p["bit_depth_m"]);
            compared += 1;
        }
    }
    assert!(compared >= 10, "{compared} points compared");
}

#[test]
fn ingest_is_idempotent_and_atomic() {
    // Real WITSML (Volve 15/9-F-7, three logs) and a LAS file written by
    // lasio go into one database; the same files again add nothing. A large
    // LAS import killed midway leaves no trace; run again, it lands whole.
    let dir = tmp("ingest");
    let db = dir.join("well.sqlite");
    let rigdata = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rigdata/tests/data");
    let volve = rigdata.join("volve/Norway-Statoil-NO 15_$47$_9-F-7/1/log/1");
    let files: Vec<String> = ["1/1/00001.xml", "2/1/00001.xml", "4/1/00001.xml"]
        .iter()
        .map(|f| volve.join(f).display().to_string())
        .chain([rigdata.join("lasio_unwrapped.las").display().to_string()])
        .collect();
    let mut args = vec!["ingest", "--db", db.to_str().unwrap(), "--well", "F-7"];
    args.extend(files.iter().map(String::as_str));
    let first = run(&args);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let text = String::from_utf8_lossy(&first.stdout);
    assert_eq!(text.matches("samples ×").count(), 4, "{text}");
    let again = run(&args);
    assert!(again.status.success());
    assert_eq!(String::from_utf8_lossy(&again.stdout).matches("already imported").count(), 4);
    let count = |db: &Path| -> (usize, usize) {
        let store = rigdata::store::Store::open(db).unwrap();
        (store.sources("big").unwrap(), store.samples("big", "hookload", f64::NEG_INFINITY, f64::INFINITY).unwrap().len())
    };
    {
        let store = rigdata::store::Store::open(&db).unwrap();
        assert_eq!(store.sources("F-7").unwrap(), 4);
        // lasio's file: 240 hookload samples, 3 of them NULL.
        let hk = store.samples("F-7", "hookload", 0.0, 300.0).unwrap();
        assert_eq!(hk.len(), 240);
        assert_eq!(hk.iter().filter(|s| s.1.is_nan()).count(), 3);
    }
    // A big LAS file: 400,000 rows of 8 curves.
    let big = dir.join("big.las");
    let mut las = String::from("~V\nVERS. 2.0 : v\nWRAP. NO : w\n~W\nNULL. -999.25 : n\n~C\nTIME.s : t\nHKLD.kN : h\nTQA.kN.m : q\nRPMA.rpm : r\nBITDEP.m : b\nDMEA.m : d\nBPOS.m : p\nSPPA.kPa : s\n~A\n");
    for i in 0..400_000 {
        let t = i as f64;
        las.push_str(&format!("{t} {} 12.5 120 {} 3000 {} 20000\n", 1500.0 + (t * 0.01).sin(), 2000.0 + t * 1e-3, 30.0 - (t % 100.0) * 0.2));
    }
    std::fs::write(&big, las).unwrap();
    let big_db = dir.join("big.sqlite");
    let mut child = bin().args(["ingest", "--db", big_db.to_str().unwrap(), big.to_str().unwrap()]).spawn().unwrap();
    // Kill it while its transaction writes: once the write-ahead log holds
    // more than 4 MB of the 25 MB of samples (pages spilled before commit).
    let wal = dir.join("big.sqlite-wal");
    let start = std::time::Instant::now();
    let mut midway = false;
    while start.elapsed().as_secs() < 60 {
        if std::fs::metadata(&wal).map(|m| m.len() > 4 << 20).unwrap_or(false) {
            midway = child.try_wait().unwrap().is_none();
            break;
        }
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let _ = child.kill();
    let _ = child.wait();
    let (sources, samples) = count(&big_db);
    if midway {
        assert_eq!((sources, samples), (0, 0), "a partial import survived the kill");
    } else {
        // It finished before the log grew that far: whole.
        assert_eq!((sources, samples), (1, 400_000));
    }
    assert!(run(&["ingest", "--db", big_db.to_str().unwrap(), big.to_str().unwrap()]).status.success());
    assert_eq!(count(&big_db), (1, 400_000));
}

#[test]
fn volve_rig_state_against_the_logged_activity_code() {
    // Real data, Volve 15/9-F-7 GenTime (3,016 samples, 2–3 s): our rig
    // state from hookload, bit and hole depth, RPM and flow (block weight
    // 650 kN, README) against Baker's RigActivityCode, a reference label, not
    // the truth: the confusion table is reported (docs/rig-data.md), not
    // tuned. Checked: every sample is classified and counted once.
    use drillstring::interpret::rig_state::{classify, Channels, Thresholds};
    use rigdata::{witsml::read_logs, Channel, ChannelMap, Log};
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rigdata/tests/data/volve/Norway-Statoil-NO 15_$47$_9-F-7/1/log/1/4/1/00001.xml");
    let text = std::fs::read_to_string(&path).unwrap();
    let log = Log::from_witsml(&read_logs(&text, "GenTime").unwrap()[0], &ChannelMap::new(), "GenTime").unwrap();
    let get = |c: Channel| log.get(c).unwrap_or_else(|| panic!("no {}", c.name())).values.clone();
    let (time, bit, hole, hookload, rpm, flow, code) = (
        get(Channel::Time),
        get(Channel::BitDepth),
        get(Channel::HoleDepth),
        get(Channel::Hookload),
        get(Channel::SurfaceRpm),
        get(Channel::FlowIn),
        get(Channel::RigActivity),
    );
    let states = classify(
        &Channels { time: &time, bit_depth: &bit, hole_depth: &hole, hookload: &hookload, rpm: &rpm, flow: &flow },
        &Thresholds::for_block_weight(650e3),
    );
    let mut table: std::collections::BTreeMap<(i64, &str), usize> = Default::default();
    for (s, c) in states.iter().zip(&code) {
        let base = if c.is_finite() { (*c as i64) % 10 } else { -1 };
        *table.entry((base, s.name())).or_default() += 1;
    }
    eprintln!("GenTime: Baker code (mod 10) × our state: {table:?}");
    assert_eq!(table.values().sum::<usize>(), time.len());
    // TripTime (4,674 samples, 17–60 s): `Depth` is the bit's here (the trap
    // of drilling-channels.md: mapped by an override); no hole depth, RPM or
    // flow: the hole is the wellbore's 1,083 m, the rest zero.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rigdata/tests/data/volve/Norway-Statoil-NO 15_$47$_9-F-7/1/log/1/1/1/00001.xml");
    let text = std::fs::read_to_string(&path).unwrap();
    let map = ChannelMap::with_overrides("[channels]\nDepth = \"bit_depth\"\n", "map").unwrap();
    let log = Log::from_witsml(&read_logs(&text, "TripTime").unwrap()[0], &map, "TripTime").unwrap();
    let get = |c: Channel| log.get(c).unwrap_or_else(|| panic!("no {}", c.name())).values.clone();
    let (time, bit, hookload, code) = (get(Channel::Time), get(Channel::BitDepth), get(Channel::Hookload), get(Channel::RigActivity));
    let (hole, zero) = (vec![1083.0; time.len()], vec![0.0; time.len()]);
    let mut thresholds = Thresholds::for_block_weight(650e3);
    // Samples 17–60 s apart: the speed over two samples, no wait.
    (thresholds.velocity_window, thresholds.min_duration) = (120.0, 0.0);
    let states = classify(&Channels { time: &time, bit_depth: &bit, hole_depth: &hole, hookload: &hookload, rpm: &zero, flow: &zero }, &thresholds);
    let mut table: std::collections::BTreeMap<(i64, &str), usize> = Default::default();
    for (s, c) in states.iter().zip(&code) {
        let base = if c.is_finite() { (*c as i64) % 10 } else { -1 };
        *table.entry((base, s.name())).or_default() += 1;
    }
    eprintln!("TripTime: Baker code (mod 10) × our state: {table:?}");
    assert_eq!(table.values().sum::<usize>(), time.len());
}

#[test]
fn import_witsml_builds_a_case_that_check_accepts() {
    // Volve 15/9-F-7: 42 stations to 1,083 m with at most 9.5° (the data's
    // README), its longest tubular as the string, three wbGeometry sections
    // (riser and two casings) as the hole; `check` accepts the case.
    let dir = tmp("import-witsml");
    let case = dir.join("f7.toml");
    let wellbore = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rigdata/tests/data/volve/Norway-Statoil-NO 15_$47$_9-F-7");
    let out = run(&["import-witsml", wellbore.to_str().unwrap(), "--out", case.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("42 stations"));
    let check = run(&["check", case.to_str().unwrap()]);
    assert!(check.status.success(), "{}", String::from_utf8_lossy(&check.stderr));
    let text = String::from_utf8_lossy(&check.stdout).to_string();
    assert!(text.contains("42 stations") && text.ends_with("ok\n"), "{text}");
    let stations = rigdata::witsml::read_trajectory(&std::fs::read_to_string(wellbore.join("1/trajectory/1.xml")).unwrap(), "t").unwrap();
    let max_inc = stations.iter().map(|s| s.inc.to_degrees()).fold(0.0, f64::max);
    assert!((9.0..10.0).contains(&max_inc) && (stations.last().unwrap().md - 1083.0).abs() < 1e-6, "{max_inc}°");
    let bad = run(&["import-witsml", wellbore.to_str().unwrap(), "--out", case.to_str().unwrap(), "--tubular", "nope"]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("no tubular named 'nope'"));
}

#[test]
fn volve_cased_friction_from_real_pickups() {
    // Volve 15/9-F-4 through the CLI: `import-witsml` builds the case from
    // the wellbore's trajectory, the tubular 15/9-F-4_16VIRG33 (7-in tubing
    // under 5.5-in pipe) and the wbGeometry (pulled inside 9⅝-in casing in
    // a 55° well, seawater); the per-stand pickup hookloads (TripConn
    // HKLD_MAX against the bit's Depth) of the trip out — from the first
    // row below 300 m to where the tubing goes back in (2,051 m), rows
    // where both hookloads are logged and the predicted one is above the
    // block's weight — and the service company's predicted hookload
    // (TRIPEXPHKLD) go into a stand table; `calibrate` fits one cased-hole
    // factor (block and top drive 650 kN, the data's README). Expected:
    // a factor inside the search range and the model within 5 % RMS of the
    // measured and of the predicted hookloads, with the table and the
    // broomstick plot (measured and predicted points) written.
    use rigdata::witsml::read_logs;
    use rigdata::{ChannelMap, Log};
    let dir = tmp("volve-f4");
    let wellbore = Path::new(env!("CARGO_MANIFEST_DIR")).join("../rigdata/tests/data/volve/Norway-Statoil-NO 15_$47$_9-F-4");
    let case = dir.join("f4.toml");
    let out = run(&["import-witsml", wellbore.to_str().unwrap(), "--out", case.to_str().unwrap(), "--tubular", "15/9-F-4_16VIRG33"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let map = ChannelMap::with_overrides("[channels]\nDepth = \"bit_depth\"\n", "map").unwrap();
    let log =
        Log::from_witsml(&read_logs(&std::fs::read_to_string(wellbore.join("1/log/1/10/1/00001.xml")).unwrap(), "TripConn").unwrap()[0], &map, "TripConn")
            .unwrap();
    let column = |m: &str| log.channels.iter().find(|c| c.mnemonic == m).unwrap().values.clone();
    let (depth, pickup, predicted) = (column("Depth"), column("HKLD_MAX"), column("TRIPEXPHKLD"));
    let start = (0..depth.len()).find(|&k| depth[k] > 300.0).unwrap();
    let turn = (start + 1..depth.len()).find(|&k| depth[k] > depth[k - 1] + 1.0).unwrap_or(depth.len());
    let rows: Vec<usize> = (start..turn).filter(|&k| pickup[k].is_finite() && predicted[k].is_finite() && predicted[k] > 700e3).collect();
    assert!(rows.len() > 35, "{} stands", rows.len());
    let mut table = String::from("depth_m,hookload_kn,operation\n");
    for &k in &rows {
        table.push_str(&format!("{},{},pickup\n{},{},predicted pickup\n", depth[k], pickup[k] / 1e3, depth[k], predicted[k] / 1e3));
    }
    let points = dir.join("f4-stands.csv");
    std::fs::write(&points, table).unwrap();
    let out_dir = dir.join("out");
    let args =
        ["calibrate", "--case", case.to_str().unwrap(), "--points", points.to_str().unwrap(), "--block-weight", "650 kN", "--interval", "0", "--units", "si"];
    let out = run(&[&args[..], &["--out", out_dir.to_str().unwrap()]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out_dir.join("calibrate.json")).unwrap()).unwrap();
    let cased = json["wellbore"].as_array().unwrap().iter().find(|f| f["scope"] == "cased").unwrap();
    let mu = cased["factor"].as_f64().unwrap();
    let vs_measured = json["model_rms_relative"].as_f64().unwrap();
    let baker = json["references"][0]["rms_relative_to_measured"].as_f64().unwrap();
    let vs_predicted = (json["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| ((p["model"].as_f64().unwrap() - p["references"][0].as_f64().unwrap()) / p["references"][0].as_f64().unwrap()).powi(2))
        .sum::<f64>()
        / rows.len() as f64)
        .sqrt();
    eprintln!(
        "F-4 cased friction {mu:.3}; RMS model vs measured {:.2} %, model vs predicted {:.2} %, predicted vs measured {:.2} %\n{stdout}",
        100.0 * vs_measured,
        100.0 * vs_predicted,
        100.0 * baker
    );
    assert!((0.0..0.8).contains(&mu), "{mu}");
    assert!(vs_measured < 0.05 && vs_predicted < 0.05, "RMS {vs_measured} vs measured, {vs_predicted} vs predicted");
    assert!(stdout.contains("predicted pickup") && out_dir.join("calibrate_broomstick_hookload.png").exists());
}

/// The 60° test well of the generated-data checks: cased to 1,000 m at
/// μ 0.20, open hole μ 0.28, block 300 kN, bit at 2,500 m.
const SIXTY_DEGREE_WELL: &str = "title = \"60-degree well\"\n[well]\nstations = { md_unit = \"m\", angle_unit = \"deg\", rows = [[0, 0, 0], [500, 0, 0], [1300, 60, 0], [2600, 60, 0]] }\n\
     [hole]\nsections = [{ type = \"cased\", bottom = \"1000 m\", diameter = \"0.2205 m\", friction = 0.20 }, { type = \"open\", bottom = \"2600 m\", diameter = \"0.2159 m\", friction = 0.28 }]\n\
     [fluid]\ndensity = \"1200 kg/m3\"\n\
     [[string]]\nkind = \"drill_collar\"\nod = \"0.1651 m\"\nid = \"0.0714 m\"\nlength = \"100 m\"\nweight = \"1400 N/m\"\n\
     [[string]]\nkind = \"drill_pipe\"\nod = \"0.127 m\"\nid = \"0.10861 m\"\nlength = \"2550 m\"\nweight = \"19.5 lb/ft\"\n\
     [settings]\nbit_depth = \"2500 m\"\nblock_weight = \"300 kN\"\n[[operations]]\nkind = \"trip_out\"\nspeed = \"0.3 m/s\"\n";

/// `synth` then `ingest` of the 60° well in `dir`: the case, the database.
fn synthetic_well_db(dir: &Path) -> (PathBuf, PathBuf) {
    let case = dir.join("well.toml");
    std::fs::write(&case, SIXTY_DEGREE_WELL).unwrap();
    let out = run(&["synth", case.to_str().unwrap(), "--out", dir.to_str().unwrap(), "--seed", "5"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let db = dir.join("w.sqlite");
    let _ = std::fs::remove_file(&db);
    let out = run(&["ingest", "--db", db.to_str().unwrap(), dir.join("synthetic.las").to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    (case, db)
}

#[test]
fn generated_rig_data_end_to_end() {
    // The issue's generated-data check, through the CLI: `synth` on the 60°
    // well (its plan: stands tripped in with slips between, circulating,
    // rotating off bottom, reaming, 30 min of rotary drilling with a true
    // WOB of 120 ± 40 kN and 4 minutes of stick-slip at 0.2 Hz from
    // 2,000 s, sliding, back-reaming, stands tripped out; 1 % noise on
    // hookload and torque, 0.5 % gaps), `ingest` of its LAS, `interpret`.
    // Expected: rig state right on ≥ 95 % of samples; the open-hole axial
    // factor fitted to the trips the rig state finds within ±0.02 of 0.28;
    // the downhole WOB of the samples we and the truth call rotary
    // drilling within 5 % RMS of the truth; the stick-slip index above 0.3
    // inside the stretch and below 0.1 elsewhere in drilling (away from
    // its ends by the 10 s window), one stretch reported, its frequency
    // within 10 % of 0.2 Hz; the synthetic downhole sub's reading corrected
    // to the WOB; the results stored back in the database.
    let dir = tmp("end-to-end");
    let (case, db) = synthetic_well_db(&dir);
    let out_dir = dir.join("out");
    let out = run(&["interpret", "--case", case.to_str().unwrap(), "--db", db.to_str().unwrap(), "--out", out_dir.to_str().unwrap(), "--sub-height", "15"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let truth: Vec<(String, f64, bool)> = std::fs::read_to_string(dir.join("truth.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            (c[1].to_string(), c[2].parse().unwrap(), c[3] == "true")
        })
        .collect();
    let csv = std::fs::read_to_string(out_dir.join("interpret.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    let rows: Vec<Vec<String>> = csv.lines().skip(1).map(|l| l.split(',').map(String::from).collect()).collect();
    assert_eq!(rows.len(), truth.len());
    let num = |r: &Vec<String>, c: usize| r[c].parse::<f64>().unwrap_or(f64::NAN);
    let (state, wob, index, time) = (col("state"), col("downhole_wob_n"), col("stick_slip_index"), col("time_s"));
    let right = rows.iter().zip(&truth).filter(|(r, t)| r[state] == t.0).count() as f64 / rows.len() as f64;
    assert!(right >= 0.95, "rig state right on {:.1} %", 100.0 * right);
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out_dir.join("interpret.json")).unwrap()).unwrap();
    let open = json["calibration"]["wellbore"].as_array().unwrap().iter().find(|f| f["scope"] == "open" && f["component"] == "axial").unwrap();
    let mu = open["factor"].as_f64().unwrap();
    assert!((mu - 0.28).abs() <= 0.02, "fitted open-hole μ {mu:.4}");
    let drilling: Vec<(f64, f64)> = rows
        .iter()
        .zip(&truth)
        .filter(|(r, t)| r[state] == "rotary_drilling" && t.0 == "rotary_drilling" && num(r, wob).is_finite())
        .map(|(r, t)| (num(r, wob), t.1))
        .collect();
    assert!(drilling.len() > 1000, "{} drilling samples", drilling.len());
    let rms = (drilling.iter().map(|(e, t)| ((e - t) / t).powi(2)).sum::<f64>() / drilling.len() as f64).sqrt();
    assert!(rms <= 0.05, "WOB {:.1} % RMS", 100.0 * rms);
    // The synthetic sub 15 m above the bit logs the soft string's own true
    // force there; corrected, it gives the true WOB within 0.5 % RMS.
    let sub = col("sub_wob_n");
    let sub_err: Vec<f64> = rows
        .iter()
        .zip(&truth)
        .filter(|(r, t)| t.0 == "rotary_drilling" && r[state] == "rotary_drilling" && num(r, sub).is_finite())
        .map(|(r, t)| ((num(r, sub) - t.1) / t.1).powi(2))
        .collect();
    assert!(sub_err.len() > 1000, "{} sub samples", sub_err.len());
    let sub_rms = (sub_err.iter().sum::<f64>() / sub_err.len() as f64).sqrt();
    assert!(sub_rms <= 0.005, "sub WOB {:.2} % RMS", 100.0 * sub_rms);
    let ends: Vec<f64> = (1..truth.len()).filter(|&k| truth[k].2 != truth[k - 1].2).map(|k| num(&rows[k], time)).collect();
    for (r, t) in rows.iter().zip(&truth).filter(|(r, t)| t.0 == "rotary_drilling" && num(r, index).is_finite()) {
        if ends.iter().any(|e| (num(r, time) - e).abs() < 12.0) {
            continue;
        }
        let v = num(r, index);
        assert!(if t.2 { v > 0.3 } else { v < 0.1 }, "t {}: index {v} (stick-slip {})", num(r, time), t.2);
    }
    let stretches = json["stick_slip"].as_array().unwrap();
    assert_eq!(stretches.len(), 1, "{stretches:?}");
    let f = stretches[0]["frequency_hz"].as_f64().unwrap();
    assert!((f - 0.2).abs() <= 0.02, "{f} Hz");
    assert!(stretches[0]["first_torsional_hz"].as_f64().unwrap() > 0.0);
    // Stored back: the downhole WOB channel has a value per sample.
    let store = rigdata::store::Store::open(&db).unwrap();
    assert_eq!(store.derived("w", "interpret", "downhole_wob").unwrap().len(), rows.len());
    for plot in ["interpret_time", "interpret_friction", "interpret_broomstick_hookload", "interpret_broomstick_torque"] {
        assert!(out_dir.join(format!("{plot}.png")).exists() && out_dir.join(format!("{plot}.svg")).exists(), "{plot}");
    }
    eprintln!(
        "end to end: rig state {:.1} %, μ {mu:.4}, WOB {:.2} % RMS ({} samples), sub WOB {:.3} % RMS, stick-slip {f:.3} Hz\n{stdout}",
        100.0 * right,
        100.0 * rms,
        drilling.len(),
        100.0 * sub_rms
    );
}

#[test]
fn interpret_says_what_is_missing() {
    // No database, no time log, no block weight: one line naming it, exit 2.
    let dir = tmp("interpret-errors");
    let case = dir.join("well.toml");
    std::fs::write(&case, SIXTY_DEGREE_WELL).unwrap();
    let db = dir.join("none.sqlite");
    let out = run(&["interpret", "--case", case.to_str().unwrap(), "--db", db.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no such database"), "{}", String::from_utf8_lossy(&out.stderr));
    let empty = dir.join("empty.sqlite");
    drop(rigdata::store::Store::open(&empty).unwrap());
    let out = run(&["interpret", "--case", case.to_str().unwrap(), "--db", empty.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no time-indexed hookload"), "{}", String::from_utf8_lossy(&out.stderr));
    let no_block = dir.join("noblock.toml");
    std::fs::write(&no_block, SIXTY_DEGREE_WELL.replace("block_weight = \"300 kN\"\n", "")).unwrap();
    let out = run(&["interpret", "--case", no_block.to_str().unwrap(), "--db", empty.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("block_weight"), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn interpret_follows_a_growing_log() {
    // The database holds the synthetic log's first hour; the rest of the
    // LAS is appended to a followed file in two pieces while `interpret
    // --follow` runs. Expected: every appended sample printed once (but
    // the last 5 s, not yet final when the file stops growing), in order,
    // with its state; the command stops after 3 s without new data.
    let dir = tmp("follow");
    let (case, db) = synthetic_well_db(&dir);
    let text = std::fs::read_to_string(dir.join("synthetic.las")).unwrap();
    let (head, data) = text.split_at(text.find("~A").unwrap());
    let mut lines = data.lines();
    let a_line = lines.next().unwrap();
    let rows: Vec<&str> = lines.collect();
    let live = dir.join("live.las");
    let first = 3600;
    std::fs::write(&live, format!("{head}{a_line}\n{}\n", rows[first..first + 100].join("\n"))).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_drillstring"))
        .args(["interpret", "--case", case.to_str().unwrap(), "--db", db.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()])
        .args(["--no-plots", "--follow", live.to_str().unwrap(), "--follow-idle", "3"])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let mut f = std::fs::OpenOptions::new().append(true).open(&live).unwrap();
    std::io::Write::write_all(&mut f, format!("{}\n", rows[first + 100..first + 250].join("\n")).as_bytes()).unwrap();
    drop(f);
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let printed: Vec<f64> =
        stdout.lines().skip_while(|l| !l.starts_with("following")).skip(1).map(|l| l.split_whitespace().next().unwrap().parse().unwrap()).collect();
    let expected: Vec<f64> = (first..first + 245).map(|k| rows[k].split_whitespace().next().unwrap().parse().unwrap()).collect();
    assert_eq!(printed, expected, "{stdout}");
    assert!(stdout.lines().skip_while(|l| !l.starts_with("following")).nth(1).unwrap().contains("tripping_out") || stdout.contains("in_slips"));
}

#[test]
fn synth_writes_las_and_truth_that_ingest_reads() {
    // `synth` on the small J-well: a LAS file every channel of which maps,
    // and a truth row per sample; `ingest` takes the LAS whole.
    let dir = tmp("synth");
    let out = run(&["synth", data("small.toml").to_str().unwrap(), "--out", dir.to_str().unwrap(), "--seed", "3"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let las_text = std::fs::read_to_string(dir.join("synthetic.las")).unwrap();
    let file = rigdata::las::read(&las_text, "synthetic.las").unwrap();
    let truth = std::fs::read_to_string(dir.join("truth.csv")).unwrap();
    assert_eq!(truth.lines().count() - 1, file.data[0].len());
    let log = rigdata::Log::from_las(&file, &rigdata::ChannelMap::new(), "synthetic.las").unwrap();
    assert!(log.channels.iter().all(|c| c.channel.is_some()), "{:?}", log.channels.iter().map(|c| &c.mnemonic).collect::<Vec<_>>());
    let db = dir.join("w.sqlite");
    let ingest = run(&["ingest", "--db", db.to_str().unwrap(), dir.join("synthetic.las").to_str().unwrap()]);
    assert!(ingest.status.success() && String::from_utf8_lossy(&ingest.stdout).contains(&format!("{} samples", file.data[0].len())));
    assert!(!run(&["synth", data("small.toml").to_str().unwrap(), "--out", dir.to_str().unwrap(), "--noise", "2"]).status.success());
}

#[test]
fn interpret_takes_rig_state_thresholds_from_a_file() {
    // A thresholds file (SI, unit in every key): slips below 0 N never
    // happen, so no sample is in slips; an unknown key or a negative value
    // is refused naming it.
    let dir = tmp("thresholds");
    let (case, db) = synthetic_well_db(&dir);
    let file = dir.join("thresholds.toml");
    std::fs::write(&file, "slips_enter_n = 0\nslips_leave_n = 0\nmin_duration_s = 5\n").unwrap();
    let out_dir = dir.join("out");
    let interpret = || {
        let (case, db, out_dir, file) = (case.to_str().unwrap(), db.to_str().unwrap(), out_dir.to_str().unwrap(), file.to_str().unwrap());
        run(&["interpret", "--case", case, "--db", db, "--out", out_dir, "--no-plots", "--json", "--thresholds", file])
    };
    let out = interpret();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(json["states"].get("in_slips").is_none() && json["states"]["idle"].as_u64().unwrap() > 0, "{}", json["states"]);
    for (text, word) in [("slips_entre_n = 1\n", "slips_entre_n"), ("min_duration_s = -1\n", "min_duration_s")] {
        std::fs::write(&file, text).unwrap();
        let out = interpret();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains(word), "{}", String::from_utf8_lossy(&out.stderr));
    }
}

#[test]
fn ingest_aligns_a_second_source_by_cross_correlation() {
    // The synthetic log in the database; a second vendor's CSV of the same
    // hookload on a clock 37 s late (every other sample). `ingest
    // --align-to hookload` finds the offset within 0.5 s and stores the
    // second source on the first's clock; `--time-shift` applies a given one.
    let dir = tmp("align");
    let (_, db) = synthetic_well_db(&dir);
    let las = rigdata::las::read(&std::fs::read_to_string(dir.join("synthetic.las")).unwrap(), "synthetic.las").unwrap();
    let hook = las.curves.iter().position(|c| c.mnemonic == "HKLD").unwrap();
    let mut csv = String::from("Time [s],Hookload [klbf]\n");
    for k in (0..las.data[0].len()).step_by(2) {
        let v = las.data[hook][k];
        csv.push_str(&format!("{},{}\n", las.data[0][k] + 37.0, if v.is_finite() { v.to_string() } else { String::new() }));
    }
    let second = dir.join("vendor2.csv");
    std::fs::write(&second, csv).unwrap();
    let out = run(&["ingest", "--db", db.to_str().unwrap(), "--align-to", "hookload", second.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let offset: f64 = text.split("clock offset ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!((offset - 37.0).abs() < 0.5, "{text}");
    let given = dir.join("vendor3.csv");
    std::fs::write(&given, "Time [s],Hookload [klbf]\n100,500\n101,501\n").unwrap();
    let out = run(&["ingest", "--db", db.to_str().unwrap(), "--well", "other", "--time-shift", "-50", given.to_str().unwrap()]);
    assert!(out.status.success() && String::from_utf8_lossy(&out.stdout).contains("shifted by -50.00 s"));
    let store = rigdata::store::Store::open(&db).unwrap();
    assert_eq!(store.time_samples("other", "hookload", 0.0, 1e9).unwrap().iter().map(|p| p.0).collect::<Vec<_>>(), vec![50.0, 51.0]);
}

#[test]
fn simulate_rotates_the_string_off_bottom() {
    // `simulate` on the small J-well (2,000 m), 5 m elements, the top drive
    // to 30 rpm from rest, 60 s. Static = kinetic friction: the start-up
    // transient dies in the fluid damping (0.2 N·m·s/m), the bit turns at the
    // set speed (stick-slip index < 0.05) and the surface torque settles to
    // the soft string's plus the damping's c Ω L within 2 %. Static friction
    // 1.5× the kinetic up to 35 rpm: the bit sticks and slips (index > 0.5,
    // its speed down to 0). Files: time series, envelope, summary, plots.
    let dir = tmp("simulate");
    let case = data("small.toml");
    let run_sim = |extra: &[&str]| -> serde_json::Value {
        let out_dir = dir.join(extra.len().to_string());
        let base = ["simulate", case.to_str().unwrap(), "--duration", "60", "--rpm", "30", "--json", "--out", out_dir.to_str().unwrap()];
        let out = run(&[&base[..], extra].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        for f in ["simulate.csv", "simulate_envelope.csv", "simulate.json", "simulate_time.png", "simulate_envelope.svg"] {
            assert!(out_dir.join(f).exists(), "{f}");
        }
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let steady = run_sim(&[]);
    let half = &steady["second_half"];
    assert!(half["stick_slip_index"].as_f64().unwrap() < 0.05, "{half}");
    assert!((half["bit_rpm_mean"].as_f64().unwrap() - 30.0).abs() < 0.3, "{half}");
    let omega = 30.0 / 60.0 * std::f64::consts::TAU;
    let expected = steady["soft_string_torque_n_m"].as_f64().unwrap() + 0.2 * omega * 2000.0;
    let surface = 0.5 * (half["surface_torque_max_n_m"].as_f64().unwrap() + half["surface_torque_min_n_m"].as_f64().unwrap());
    assert!((surface / expected - 1.0).abs() < 0.02, "{surface} vs {expected}");
    assert!(steady["real_time_factor"].as_f64().unwrap() > 0.0);
    // The implicit integrators at 5 ms settle to the same torque (0.1 %).
    for integrator in ["generalised-alpha", "wilson-theta"] {
        let implicit = run_sim(&["--integrator", integrator]);
        let h = &implicit["second_half"];
        let torque = 0.5 * (h["surface_torque_max_n_m"].as_f64().unwrap() + h["surface_torque_min_n_m"].as_f64().unwrap());
        assert!((torque / surface - 1.0).abs() < 1e-3 && h["stick_slip_index"].as_f64().unwrap() < 0.05, "{integrator}: {h}");
    }
    // Soft torque (k_p the pipe's impedance, integral rate 0.5 /s) holds
    // the same steady state: the bit at the set speed, the same torque (1 %).
    let soft = run_sim(&["--controller", "soft-torque", "--arrow"]);
    // --arrow: the same series as an Arrow IPC file, the CSV's columns and
    // rows (values to the CSV's rounding, 5 × 10⁻⁴ rpm).
    let out_dir = dir.join("3");
    let csv_text = std::fs::read_to_string(out_dir.join("simulate.csv")).unwrap();
    let header: Vec<&str> = csv_text.lines().next().unwrap().split(',').collect();
    let bit_rpm: Vec<f64> = csv_text.lines().skip(1).map(|l| l.split(',').nth(2).unwrap().parse().unwrap()).collect();
    let reader = arrow_ipc::reader::FileReader::try_new(std::fs::File::open(out_dir.join("simulate.arrow")).unwrap(), None).unwrap();
    let names: Vec<String> = reader.schema().fields().iter().map(|f| f.name().clone()).collect();
    assert_eq!(names, header);
    let batches: Vec<_> = reader.map(|b| b.unwrap()).collect();
    let column: Vec<f64> = batches.iter().flat_map(|b| b.column(2).as_any().downcast_ref::<arrow_array::Float64Array>().unwrap().values().to_vec()).collect();
    assert_eq!(column.len(), bit_rpm.len());
    assert!(column.iter().zip(&bit_rpm).all(|(a, b)| (a - b).abs() <= 5e-4), "arrow and CSV differ");
    let h = &soft["second_half"];
    let torque = 0.5 * (h["surface_torque_max_n_m"].as_f64().unwrap() + h["surface_torque_min_n_m"].as_f64().unwrap());
    assert!(h["stick_slip_index"].as_f64().unwrap() < 0.05 && (h["bit_rpm_mean"].as_f64().unwrap() - 30.0).abs() < 0.3, "soft torque: {h}");
    assert!((torque / surface - 1.0).abs() < 0.01, "soft torque: {torque} vs {surface}");
    let slipping = run_sim(&["--static-ratio", "1.5", "--static-speed", "35"]);
    let half = &slipping["second_half"];
    assert!(half["stick_slip_index"].as_f64().unwrap() > 0.5 && half["bit_rpm_min"].as_f64().unwrap() <= 0.01, "{half}");
    // The same stick-slip under soft torque (measured, not a closed form:
    // index 1.62 → 0.24, the bit no longer stopping) and under soft torque
    // tuned to 0.1 Hz, below the stick-slip's 0.22 Hz (cured: index 0.001;
    // tuned to 0.2 Hz it is 0.60, to the first mode 1.77).
    let slip = ["--static-ratio", "1.5", "--static-speed", "35"];
    let soft_slip = run_sim(&[&slip[..], &["--controller", "soft-torque"]].concat());
    let h = &soft_slip["second_half"];
    assert!(h["stick_slip_index"].as_f64().unwrap() < 0.5 && h["bit_rpm_min"].as_f64().unwrap() > 5.0, "soft torque on stick-slip: {h}");
    let tuned = run_sim(&[&slip[..], &["--controller", "soft-torque-tuned", "--soft-torque-hz", "0.1"]].concat());
    let h = &tuned["second_half"];
    assert!(h["stick_slip_index"].as_f64().unwrap() < 0.05, "tuned soft torque on stick-slip: {h}");
    let bad = run(&["simulate", case.to_str().unwrap(), "--static-ratio", "0.5"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn simulate_drills_on_bottom_and_sweep_maps_stability() {
    // `simulate --on-bottom` on the small J-well (2,000 m, 5 m elements):
    // 10 klbf at 120 rpm with the depth-of-cut law, 30 s from the
    // perturbed steady state. It settles (stick-slip index < 0.05, the bit
    // on bottom throughout); the mean hookload and surface torque within
    // 2 % of the soft string's for rotary drilling with that WOB (plus the
    // fluid damping's c Ω L on the torque); the ROP the law's at the mean
    // WOB within 1 %. `sweep` over 2 speeds × 2 WOBs writes its table,
    // map and windows; malformed set points are refused.
    let dir = tmp("on-bottom");
    let case = data("small.toml");
    let out_dir = dir.join("simulate");
    let out = run(&[
        "simulate",
        case.to_str().unwrap(),
        "--on-bottom",
        "--wob",
        "10 klbf",
        "--rpm",
        "120",
        "--duration",
        "30",
        "--bit-law",
        "depth-of-cut",
        "--json",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["simulate.csv", "simulate_envelope.csv", "simulate.json", "simulate_time.png", "simulate_envelope.svg", "simulate_tension_envelope.png"] {
        assert!(out_dir.join(f).exists(), "{f}");
    }
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let half = &j["second_half"];
    let get = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"));
    assert!(get(half, "stick_slip_index") < 0.05 && get(half, "off_bottom_share") == 0.0, "{half}");
    let soft = &j["soft_string"];
    let omega = 120.0 / 60.0 * std::f64::consts::TAU;
    assert!((get(half, "hookload_mean_n") / get(soft, "hookload_n") - 1.0).abs() < 0.02, "{j}");
    let torque = get(soft, "surface_torque_n_m") + 0.2 * omega * 2000.0;
    assert!((get(half, "surface_torque_mean_n_m") / torque - 1.0).abs() < 0.02, "{j}");
    // Depth-of-cut law defaults: ε 150 MPa, ζ 0.6, W_f 20 kN, a the hole's radius (8.5 in).
    let a = 8.5 * 0.0254 / 2.0;
    let rop = (get(half, "wob_mean_n") - 20e3).max(0.0) / (0.6 * 150e6 * a) * 2.0;
    assert!((get(half, "rop_mean_m_s") / rop - 1.0).abs() < 0.01, "ROP {} vs {rop}", get(half, "rop_mean_m_s"));
    let sweep_dir = dir.join("sweep");
    let out =
        run(&["sweep", case.to_str().unwrap(), "--rpm", "30,120", "--wob", "5,20 klbf", "--duration", "10", "--json", "--out", sweep_dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["sweep.csv", "sweep.json", "stability_map.png", "stability_map.svg"] {
        assert!(sweep_dir.join(f).exists(), "{f}");
    }
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(j["points"].as_array().unwrap().len(), 4, "{j}");
    assert_eq!(j["windows"].as_array().unwrap().len(), 2, "{j}");
    assert!(j["points"].as_array().unwrap().iter().all(|p| ["safe", "warning", "danger"].contains(&p["class"].as_str().unwrap())));
    for bad in [["--rpm", "200:100:10"], ["--wob", "5,20"], ["--rpm", "abc"]] {
        let out = run(&["sweep", case.to_str().unwrap(), bad[0], bad[1], "--out", sweep_dir.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{bad:?}: {}", String::from_utf8_lossy(&out.stderr));
    }
}

#[test]
fn simulate_trips_a_stand_with_the_bottom_hole_pressure() {
    // `simulate --trip` on the small J-well: a 90 ft stand pulled at
    // 60 ft/min, closed end, 30 mPa·s mud. The steady swab is the annulus
    // closed form summed over the string (negative); the run's swab reaches
    // at least that (the elastic string's bit overshoots the block) and the
    // BHP never exceeds the hydrostatic ρ g TVD, which it equals at rest.
    // Running in with the end open, the surge is positive and below the
    // closed end's.
    let dir = tmp("trip");
    let case = data("small.toml");
    let go = |extra: &[&str]| -> serde_json::Value {
        let out_dir = dir.join(extra.len().to_string());
        let base = ["simulate", case.to_str().unwrap(), "--trip", "--duration", "60", "--json", "--out", out_dir.to_str().unwrap()];
        let out = run(&[&base[..], extra].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        for f in ["simulate.csv", "simulate.json", "simulate_time.png"] {
            assert!(out_dir.join(f).exists(), "{f}");
        }
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let get = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"));
    let pull = go(&[]);
    let (steady, hydrostatic) = (get(&pull, "steady_surge_pa"), get(&pull, "hydrostatic_bhp_pa"));
    assert!(steady < 0.0 && get(&pull, "surge_min_pa") <= steady, "{pull}");
    assert!((get(&pull, "bhp_max_pa") - hydrostatic).abs() < 1.0, "{pull}");
    assert!((get(&pull, "bhp_min_pa") - (hydrostatic + get(&pull, "surge_min_pa"))).abs() < 1.0, "{pull}");
    let open = go(&["--trip-speed", "60 ft/min", "--open-end"]);
    let closed = go(&["--trip-speed", "60 ft/min", "--viscosity-mpa-s", "30"]);
    assert!(get(&open, "steady_surge_pa") > 0.0 && get(&open, "steady_surge_pa") < get(&closed, "steady_surge_pa"), "{open} {closed}");
    assert!((0.0..1.0).contains(&get(&open, "steady_annulus_share")), "{open}");
    let bad = run(&["simulate", case.to_str().unwrap(), "--trip", "--trip-speed", "0 ft/min"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn simulate_full_model_settles_to_the_stiff_string() {
    // `simulate --model full` on the small J-well (a rotating-off-bottom
    // operation added), 60 rpm from rest, 20 s: the bit turns steadily
    // (index < 0.05) and the mean surface torque of the second half is the
    // stiff string's for the same operation plus the fluid damping's
    // c Ω L (0.2 N·m·s/m) within 3 %; the files are written.
    let dir = tmp("full-model");
    let text = std::fs::read_to_string(data("small.toml")).unwrap() + "\n[[operations]]\nkind = \"rotate_off_bottom\"\nrpm = \"60 rpm\"\n";
    let case = dir.join("rob.toml");
    std::fs::write(&case, text).unwrap();
    let out = run(&["td", case.to_str().unwrap(), "--model", "stiff", "--json", "--no-plots", "--out", dir.join("td").to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let td: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let stiff = td["operations"].as_array().unwrap().iter().find(|o| o["model"] == "stiff" && o["kind"] == "rotate_off_bottom").unwrap()["surface_torque_n_m"]
        .as_f64()
        .unwrap();
    let out_dir = dir.join("simulate");
    let sn = ["--sn-m", "5", "--sn-c-mpa", "1e16", "--endurance-mpa", "2"];
    let out = run(&[
        &["simulate", case.to_str().unwrap(), "--model", "full", "--rpm", "60", "--duration", "20", "--json", "--out", out_dir.to_str().unwrap()],
        &sn[..],
    ]
    .concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["simulate.csv", "simulate_wall_force.csv", "simulate_fatigue.csv", "simulate.json", "simulate_time.png", "simulate_wall_force.svg"] {
        assert!(out_dir.join(f).exists(), "{f}");
    }
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let half = &j["second_half"];
    let torque = half["surface_torque_mean_n_m"].as_f64().unwrap();
    let expected = stiff + 0.2 * 2.0 * std::f64::consts::PI * 2000.0;
    assert!(half["stick_slip_index"].as_f64().unwrap() < 0.05, "{half}");
    assert!((torque / expected - 1.0).abs() < 0.03, "full {torque} vs stiff {stiff} + fluid: {expected}");
    // The S–N curve of the arguments, in Pa: C = 10¹⁶ MPa⁵ = 10⁴⁶ Pa⁵.
    let curve = &j["fatigue"]["sn_curve"];
    assert!(curve["m"] == 5.0 && (curve["c_pa_m"].as_f64().unwrap() / 1e46 - 1.0).abs() < 1e-12 && curve["endurance_pa"] == 2e6, "{curve}");
    let bad = run(&["simulate", case.to_str().unwrap(), "--model", "full", "--sn-m", "0"]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--sn-m"));
    let hot = j["fatigue"]["hot_spots"].as_array().unwrap();
    assert!(!hot.is_empty() && hot.windows(2).all(|w| w[0]["damage"].as_f64() >= w[1]["damage"].as_f64()), "{hot:?}");
}

#[test]
fn simulate_full_model_trips_a_stand_like_the_soft_string() {
    // `simulate --model full --trip` on the small J-well: a 30 ft stand
    // pulled at 120 ft/min (0.3 m/s² from rest, 1 s in), 20 s, not
    // rotating. Over the second half of the stand's cruise the hookload is
    // the soft string's pick-up at that speed plus the fluid's drag c v L
    // within 2 % (-0.55 % when written: the static models' common limit),
    // the bit moves up at the block's speed within 3 % (the string still
    // stretching as the drag builds: -1.6 %); the series carries the block
    // and bit speeds, the swab and the bottom-hole pressure.
    let dir = tmp("full-trip");
    let case = data("small.toml");
    // The stand pulled for `duration` s by `model`'s `simulate --trip`, its JSON.
    let pull = |model: &str, duration: &str, out: &std::path::Path| -> serde_json::Value {
        let stand = ["--trip", "--stand", "30 ft", "--trip-speed", "-120 ft/min", "--json", "--no-plots"];
        let out =
            run(&[&["simulate", case.to_str().unwrap(), "--model", model, "--duration", duration, "--out", out.to_str().unwrap()][..], &stand[..]].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let j = pull("full", "20", &dir);
    let trip = &j["trip"];
    let get = |k: &str| trip[k].as_f64().unwrap_or_else(|| panic!("{k} in {trip}"));
    assert!(get("cruise_samples") > 50.0, "{trip}");
    assert!((get("cruise_hookload_mean_n") / get("steady_soft_string_hookload_n") - 1.0).abs() < 0.02, "{trip}");
    assert!((get("cruise_bit_speed_mean_m_s") / get("trip_speed_m_s") - 1.0).abs() < 0.03, "{trip}");
    let header = std::fs::read_to_string(dir.join("simulate.csv")).unwrap();
    assert!(header.lines().next().unwrap().ends_with("block_speed_m_s,bit_speed_m_s,surge_pa,bhp_pa"), "{header}");
    // The swab from every chain node's speed at each sample, as the
    // reduced trip computes it: the same steady swab (the same annulus,
    // 10⁻⁹), a swab at least that deep while the elastic string's bit
    // overshoots the block, the BHP its hydrostatic plus the surge (1 Pa)
    // and above the hydrostatic by no more than 1 % of the steady swab
    // (the string's rebound as the stand stops: 286 Pa when written).
    let reduced = pull("reduced", "5", &dir.join("reduced"));
    let steady = get("steady_surge_pa");
    assert!(steady < 0.0 && (steady / reduced["steady_surge_pa"].as_f64().unwrap() - 1.0).abs() < 1e-9, "{trip} {reduced}");
    assert!(get("surge_min_pa") <= steady, "{trip}");
    assert!((get("bhp_max_pa") - get("hydrostatic_bhp_pa") - get("surge_max_pa")).abs() < 1.0, "{trip}");
    assert!((get("bhp_min_pa") - get("hydrostatic_bhp_pa") - get("surge_min_pa")).abs() < 1.0, "{trip}");
    assert!(get("surge_max_pa") < 0.01 * steady.abs(), "{trip}");
}

#[test]
fn simulate_full_model_drills_on_bottom_like_the_reduced_model() {
    // `simulate --model full --on-bottom` on the small J-well: hanging
    // still, slacked off from 2 s over 5 s to 10 klbf at 120 rpm with the
    // depth-of-cut law, 20 s. Over the second half its mean WOB, ROP and
    // hookload (with the hook's weight) are the reduced on-bottom model's
    // within 1 % (both settle to the set WOB less the fluid's drag; the
    // torque differs by the wall forces: the beam's against the soft
    // string's); its time series carries WOB, torque on bit and hole
    // drilled; a negative slack-off time is refused.
    let dir = tmp("full-on-bottom");
    let case = data("small.toml");
    let common = ["--on-bottom", "--wob", "10 klbf", "--rpm", "120", "--duration", "20", "--bit-law", "depth-of-cut", "--json", "--no-plots"];
    let summary = |extra: &[&str], out: &str| -> serde_json::Value {
        let out_dir = dir.join(out);
        let args = [&["simulate", case.to_str().unwrap()][..], &common[..], extra, &["--out", out_dir.to_str().unwrap()][..]].concat();
        let out = run(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let full = summary(&["--model", "full", "--slack-off-from-s", "2", "--slack-off-s", "5"], "full");
    let reduced = summary(&[], "reduced");
    let get = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"));
    let (f, r) = (&full["on_bottom"], &reduced["second_half"]);
    assert!((get(f, "wob_mean_n") / get(r, "wob_mean_n") - 1.0).abs() < 0.01, "{f} vs {r}");
    assert!((get(f, "rop_mean_m_s") / get(r, "rop_mean_m_s") - 1.0).abs() < 0.01, "{f} vs {r}");
    assert!((get(&full["second_half"], "hookload_mean_n") / get(r, "hookload_mean_n") - 1.0).abs() < 0.01, "{full} vs {r}");
    let header = std::fs::read_to_string(dir.join("full").join("simulate.csv")).unwrap();
    let header = header.lines().next().unwrap();
    assert!(header.contains("wob_n") && header.contains("bit_torque_n_m") && header.contains("drilled_m"), "{header}");
    let bad = run(&["simulate", case.to_str().unwrap(), "--model", "full", "--on-bottom", "--slack-off-s=-1"]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--slack-off-s"));
}

#[test]
fn sweep_with_the_full_model_maps_what_the_reduced_model_maps() {
    // `sweep --model full` on the small J-well over 60, 120 rpm × 5, 10
    // klbf, 20 s runs (slacked off onto the bit from 5 s over 5 s, the
    // second half counted): every pair's ROP within 1 % of the reduced
    // model's sweep (both the bit law's at the settled WOB), both maps
    // class every pair safe, and the full model's map says which model ran.
    let dir = tmp("sweep-full");
    let case = data("small.toml");
    let map = |extra: &[&str], out: &str| -> serde_json::Value {
        let out_dir = dir.join(out);
        let args = [
            &["sweep", case.to_str().unwrap(), "--rpm", "60,120", "--wob", "5,10 klbf", "--duration", "20", "--json", "--no-plots"][..],
            extra,
            &["--out", out_dir.to_str().unwrap()][..],
        ]
        .concat();
        let out = run(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let full = map(&["--model", "full"], "full");
    let reduced = map(&[], "reduced");
    assert!(full["model"].as_str().unwrap().starts_with("full"), "{}", full["model"]);
    let (f, r) = (full["points"].as_array().unwrap(), reduced["points"].as_array().unwrap());
    assert_eq!(f.len(), 4);
    for (p, q) in f.iter().zip(r) {
        assert!(p["rpm"] == q["rpm"] && p["wob_n"] == q["wob_n"], "{p} vs {q}");
        let rop = |v: &serde_json::Value| v["rop_mean_m_s"].as_f64().unwrap();
        assert!((rop(p) / rop(q) - 1.0).abs() < 0.01, "{p} vs {q}");
        assert!(p["class"] == "safe" && q["class"] == "safe", "{p} vs {q}");
    }
}

#[test]
fn stiff_broomstick_keeps_the_climb_of_rotating_pipe_off_bottom() {
    // The example (`examples/er-well.toml`), rotating off bottom at 120 rpm
    // with the bit at 14,400 ft (and at TD), its five friction pairs each
    // started from the last. Nothing is buckled off bottom, so every pair
    // has the climb's balance; but at 0.20/0.25 and 0.25/0.30 the lateral
    // solve's non-monotone iterates cycled (period three, two tool-joint
    // nodes stepping on and off the wall) until its stages ran out, from
    // the neighbour's state and cold alike, and those points fell back to
    // no climb at all, 3–4 % above the pairs beside them (2026-12-23). With
    // the cycle broken (`beam::lateral`, CYCLE_MATCH) no point falls back,
    // and the torque rises evenly with the friction: each step between
    // pairs within 20 % of their mean (measured 8.91, 11.88, 14.77, 17.56,
    // 20.24 kN·m: at most 5.4 %; with the fallbacks up to 32 %).
    let dir = tmp("stiff-broomstick-climb");
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/er-well.toml");
    let text = std::fs::read_to_string(example)
        .unwrap()
        .replace("depth_step = \"100 ft\"", "depth_step = \"14400 ft\"")
        .replace("operations = [\"Pickup\", \"Slackoff\", \"Rotating off bottom\", \"Rotary drilling\"]", "operations = [\"Rotating off bottom\"]");
    assert!(text.contains("14400 ft") && text.contains("operations = [\"Rotating off bottom\"]"));
    let case = dir.join("er-well.toml");
    std::fs::write(&case, text).unwrap();
    let out = run(&["broomstick", case.to_str().unwrap(), "--model", "stiff", "--json", "--no-plots", "--out", dir.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let v = json(&out);
    assert!(!stderr.contains("solved with it"), "a point fell back: {stderr}");
    let torques: Vec<f64> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| (p["bit_depth_m"].as_f64().unwrap() - 14_400.0 * 0.3048).abs() < 0.01)
        .map(|p| p["surface_torque_n_m"].as_f64().unwrap())
        .collect();
    assert_eq!(torques.len(), 5, "{v}");
    let steps: Vec<f64> = torques.windows(2).map(|w| w[1] - w[0]).collect();
    let mean = steps.iter().sum::<f64>() / steps.len() as f64;
    for s in &steps {
        assert!((s - mean).abs() < 0.2 * mean, "torques {torques:?} N·m: a step of {s:.0} N·m against the mean {mean:.0}");
    }
}
