//! Case files: reading TOML or JSON, and turning them into library objects.

mod build;
pub mod schema;

pub use build::{measured_points, Case};

use std::path::Path;

/// The extended-reach well of seed 001 field case 1, built into the binary.
pub const EXAMPLE_CASE: &str = include_str!("../../../../examples/er-well.toml");

/// A user-facing input error: one line naming file, row or field.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// Where a case's relative file references are resolved.
pub enum Source<'a> {
    /// A file on disk.
    File(&'a Path),
    /// The embedded example.
    Example,
}

/// Reads and validates a case.
pub fn load(source: Source<'_>) -> Result<Case, InputError> {
    match source {
        Source::Example => {
            let file: schema::CaseFile = toml::from_str(EXAMPLE_CASE).map_err(|e| InputError(format!("embedded example: {e}")))?;
            build::build(file, "example", &|name: &str| Err(format!("the embedded example has no file '{name}'")))
        }
        Source::File(path) => {
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| InputError(format!("{name}: cannot read: {e}")))?;
            let is_json = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json"));
            let file: schema::CaseFile = if is_json {
                serde_json::from_str(&text).map_err(|e| InputError(format!("{name}: {e}")))?
            } else {
                toml::from_str(&text).map_err(|e| InputError(format!("{name}: {}", e.to_string().replace('\n', " ").trim())))?
            };
            let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
            build::build(file, &name, &|rel: &str| {
                let p = dir.join(rel);
                std::fs::read_to_string(&p).map_err(|e| format!("cannot read {}: {e}", p.display()))
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn parse_text(text: &str) -> Result<Case, InputError> {
        let file: schema::CaseFile = toml::from_str(text).map_err(|e| InputError(e.to_string()))?;
        build::build(file, "fuzz.toml", &|_| Err("no files".into()))
    }

    /// Extreme values a mutated number may take.
    const EXTREMES: [&str; 11] = ["0", "-1", "1e-9", "1e9", "1e300", "-1e300", "3", "0.001", "100000", "7e3", "12.5"];

    /// The small test case with the number of its `pick`-th quoted value
    /// replaced by `value` (the unit kept): its text, the case and its mesh,
    /// when both build.
    fn mutated_small_case(pick: usize, value: &str) -> Option<(String, Case, drillstring::prelude::Mesh)> {
        let small = include_str!("../../tests/data/small.toml");
        let quoted: Vec<(usize, usize)> =
            small.match_indices('"').map(|(i, _)| i).collect::<Vec<_>>().chunks(2).filter(|c| c.len() == 2).map(|c| (c[0] + 1, c[1])).collect();
        let (a, b) = quoted[pick % quoted.len()];
        let inner = &small[a..b];
        let unit = inner.trim_start_matches(|c: char| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e'));
        let text = format!("{}{value}{unit}{}", &small[..a], &small[b..]);
        let case = parse_text(&text).ok()?;
        let mesh = drillstring::prelude::Mesh::build(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, case.bit_depth, &case.mesh).ok()?;
        Some((text, case, mesh))
    }

    #[test]
    fn example_is_valid() {
        let case = load(Source::Example).unwrap();
        assert_eq!(case.operations.len(), 7);
        assert!((case.bit_depth - 22840.0 * 0.3048).abs() < 1e-9);
    }

    /// Rotating off bottom there is no axial friction, so the hookload of the
    /// example is exactly Σ w_b ΔTVD over the string (10⁻¹⁰: each element's
    /// weight uses its exact ΔTVD), and every operation of the example runs.
    #[test]
    fn example_rotating_hookload_is_the_vertical_weight() {
        use drillstring::prelude::*;
        let case = load(Source::Example).unwrap();
        let mesh = Mesh::build(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, case.bit_depth, &case.mesh).unwrap();
        let expect: f64 = mesh.elements.iter().enumerate().map(|(i, e)| e.w_buoyed * (mesh.nodes[i + 1].position.tvd - mesh.nodes[i].position.tvd)).sum();
        let model = SoftStringModel::new(&mesh, &case.soft).unwrap();
        let rob = case.operations.iter().find(|o| o.kind == OperationKind::RotateOffBottom).unwrap();
        let r = model.solve(rob).unwrap();
        assert!((r.hookload_n - expect).abs() < 1e-10 * expect, "{} vs {expect}", r.hookload_n);
        for op in &case.operations {
            let r = model.solve(op).unwrap();
            assert!(r.lockup.is_some() || r.hookload_n.is_finite(), "{}", op.name);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

        #[test]
        fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
            let _ = parse_text(&String::from_utf8_lossy(&bytes));
        }

        #[test]
        fn random_json_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
            let text = String::from_utf8_lossy(&bytes);
            if let Ok(file) = serde_json::from_str::<schema::CaseFile>(&text) {
                let _ = build::build(file, "fuzz.json", &|_| Err("no files".into()));
            }
        }

        #[test]
        fn measured_csv_never_panics_on_bytes(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
            let text = String::from_utf8_lossy(&bytes);
            let _ = measured_points(&text, "m.csv");
            let _ = measured_points(&format!("depth_ft,hookload_klbf,torque_kft.lbf,operation\n{text}"), "m.csv");
        }

        /// The small test case with one quoted value's number replaced by an
        /// extreme one builds and solves every operation, or fails with a
        /// message; a solved run reports finite hookloads or a lock-up.
        #[test]
        fn mutated_values_run_the_models_without_panic(pick in 0usize..200, value in prop::sample::select(EXTREMES.to_vec())) {
            use drillstring::prelude::*;
            let Some((text, case, mesh)) = mutated_small_case(pick, value) else { return Ok(()) };
            let Ok(model) = SoftStringModel::new(&mesh, &case.soft) else { return Ok(()) };
            for op in &case.operations {
                if let Ok(r) = model.solve(op) {
                    prop_assert!(r.lockup.is_some() || (r.hookload_n.is_finite() && r.surface_torque_n_m.is_finite()), "{}: {text}", op.name);
                }
            }
        }

        #[test]
        fn measured_csv_never_panics(body in "[0-9a-z,._ \n-]{0,300}") {
            let _ = measured_points(&body, "m.csv");
            let _ = measured_points(&format!("depth_ft,hookload_klbf,torque_kft.lbf,operation\n{body}"), "m.csv");
        }

        /// The example with one value-bearing string replaced by noise must
        /// either build or fail with a message naming the file.
        #[test]
        fn mutated_example_never_panics(pick in 0usize..400, noise in "[ -~]{0,12}") {
            let quoted: Vec<(usize, usize)> = EXAMPLE_CASE.match_indices('"').map(|(i, _)| i).collect::<Vec<_>>().chunks(2).filter(|c| c.len() == 2).map(|c| (c[0] + 1, c[1])).collect();
            let (a, b) = quoted[pick % quoted.len()];
            let text = format!("{}{}{}", &EXAMPLE_CASE[..a], noise.replace('"', ""), &EXAMPLE_CASE[b..]);
            if let Err(e) = parse_text(&text) {
                prop_assert!(!e.0.is_empty());
            }
        }
    }

    proptest! {
        // Each case that builds is a few stiff solves of a 2,000 m string;
        // about three in ten cases build (the others fail with a message).
        #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

        /// The same mutations through the stiff string: each operation
        /// solves with finite answers, or reports a lock-up, a solve that
        /// did not converge or an invalid input — no panic.
        #[test]
        fn mutated_values_run_the_stiff_models_without_panic(pick in 0usize..200, value in prop::sample::select(EXTREMES.to_vec())) {
            use drillstring::prelude::*;
            use drillstring::beam::{StiffOptions, StiffStringModel};
            let Some((text, case, mesh)) = mutated_small_case(pick, value) else { return Ok(()) };
            let Ok(model) = StiffStringModel::new(case.trajectory.as_dyn(), &mesh) else { return Ok(()) };
            for op in &case.operations {
                match model.solve(op, &StiffOptions { block_weight: case.soft.block_weight, ..StiffOptions::default() }) {
                    Ok(r) => prop_assert!(r.hookload.is_finite() && r.surface_torque.is_finite() && r.solver.converged, "{}: {text}", op.name),
                    Err(ModelError::Locked { .. } | ModelError::NotConverged { .. } | ModelError::Invalid { .. } | ModelError::NotPositive { .. }) => {}
                    Err(e) => prop_assert!(false, "{}: {e}", op.name),
                }
            }
        }
    }
}
