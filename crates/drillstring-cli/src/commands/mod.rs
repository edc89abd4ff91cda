//! The commands behind the CLI.

/// `println!` that returns the write error (a full disk, a closed file)
/// from the enclosing function instead of panicking.
macro_rules! outln {
    ($($arg:tt)*) => {
        std::io::Write::write_fmt(&mut std::io::stdout().lock(), format_args!("{}\n", format_args!($($arg)*)))
            .map_err(|e| anyhow::anyhow!("cannot write to standard output: {e}"))?
    };
}

mod broomstick;
mod calibrate;
mod check;
mod drilling;
mod import_witsml;
mod ingest;
mod interpret;
mod series;
mod simulate;
mod simulate_full;
mod simulate_trip;
mod spline_stiff;
mod stiff;
mod survey;
mod sweep;
mod synth;
mod td;

use crate::case::{self, Case, Source};
use crate::cli::{CaseSource, Cli, Command};
use anyhow::Result;
use std::io::Write;
use std::path::Path;

/// Runs the parsed command.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Survey(a) => survey::run(&a),
        Command::Check(a) => check::run(&a),
        Command::Td(a) => td::run(&a),
        Command::Broomstick(a) => broomstick::run(&a),
        Command::Ingest(a) => ingest::run(&a),
        Command::ImportWitsml(a) => import_witsml::run(&a),
        Command::Synth(a) => synth::run(&a),
        Command::Interpret(a) => interpret::run(&a),
        Command::Calibrate(a) => calibrate::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Example => {
            std::io::stdout().lock().write_all(case::EXAMPLE_CASE.as_bytes()).map_err(|e| anyhow::anyhow!("cannot write to standard output: {e}"))?;
            Ok(())
        }
    }?;
    std::io::stdout().flush().map_err(|e| anyhow::anyhow!("cannot write to standard output: {e}"))
}

/// Drops every null (which is what serde_json makes of NaN and infinities)
/// from objects, so that a key is either a number or absent: absent means
/// "does not apply" (an onset where the pipe cannot buckle, the profile above
/// a lock-up, the hookload of a run with no equilibrium).
pub fn without_nulls(v: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match v {
        Value::Object(m) => Value::Object(m.into_iter().filter(|(_, v)| !v.is_null()).map(|(k, v)| (k, without_nulls(v))).collect()),
        Value::Array(a) => Value::Array(a.into_iter().map(without_nulls).collect()),
        v => v,
    }
}

/// Loads the case named by the arguments.
pub fn load_case(src: &CaseSource) -> Result<Case> {
    let source = match (&src.case, src.example) {
        (_, true) => Source::Example,
        (Some(p), false) => Source::File(p),
        (None, false) => anyhow::bail!("give a case file or --example"),
    };
    Ok(case::load(source)?)
}

/// The mesh of the case at its bit depth, every model validation run on it
/// (what `td` solves and `check` verifies).
pub fn case_model_mesh(case: &Case) -> Result<drillstring::mesh::Mesh> {
    let mesh = drillstring::mesh::Mesh::build(case.trajectory.as_dyn(), &case.string, &case.hole, &case.fluid, case.bit_depth, &case.mesh)
        .map_err(|e| anyhow::anyhow!("{}: {e}", case.file))?;
    drillstring::soft_string::SoftStringModel::new(&mesh, &case.soft).map_err(|e| anyhow::anyhow!("{}: settings: {e}", case.file))?;
    Ok(mesh)
}

/// Creates the output directory.
pub fn out_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| anyhow::anyhow!("{}: cannot create output directory: {e}", dir.display()))
}

/// Writes a file through a buffer, naming it in the error.
fn write_streamed(path: &std::path::Path, body: impl FnOnce(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>) -> Result<()> {
    let named = |e: std::io::Error| anyhow::anyhow!("{}: cannot write: {e}", path.display());
    let mut w = std::io::BufWriter::with_capacity(1 << 16, std::fs::File::create(path).map_err(named)?);
    body(&mut w).and_then(|_| w.flush()).map_err(named)
}

/// Writes a file, naming it in the error.
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))
}

/// The JSON body of an operation a model beside the soft string did not
/// solve: `locked` (the wall's friction holds the string) or not, and the
/// solver's message.
fn failed_operation_json(e: &drillstring::error::ModelError) -> serde_json::Value {
    let locked = matches!(e, drillstring::error::ModelError::Locked { .. });
    serde_json::json!({"locked": locked, "solver": {"converged": false, "message": e.to_string()}})
}

/// The table row of an operation a model beside the soft string did not
/// solve: "locked" in its hookload and torque columns with the reason, or
/// "not solved" with the solver's message.
fn print_failed_operation(name: &str, e: &drillstring::error::ModelError) -> anyhow::Result<()> {
    match e {
        drillstring::error::ModelError::Locked { message, .. } => outln!("{:<22} {:>10} {:>10}   {message}", name, "locked", "locked"),
        other => outln!("{:<22} not solved: {other}", name),
    }
    Ok(())
}

/// One operation of a model beside the soft string: its name, kind and
/// model, then `body`'s entries, nulls left out.
fn model_operation_json(load: &drillstring::soft_string::LoadCase, model: &str, body: serde_json::Value) -> serde_json::Value {
    let mut v = serde_json::json!({"name": load.name, "kind": load.kind.name(), "model": model});
    if let (serde_json::Value::Object(head), serde_json::Value::Object(rest)) = (&mut v, body) {
        head.extend(rest);
    }
    without_nulls(v)
}
