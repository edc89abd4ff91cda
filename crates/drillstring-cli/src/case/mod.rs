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
