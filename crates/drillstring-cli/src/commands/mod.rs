//! The commands behind the CLI.

mod broomstick;
mod check;
mod survey;
mod td;

use crate::case::{self, Case, Source};
use crate::cli::{CaseSource, Cli, Command};
use anyhow::Result;
use std::path::Path;

/// Runs the parsed command.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Survey(a) => survey::run(&a),
        Command::Check(a) => check::run(&a),
        Command::Td(a) => td::run(&a),
        Command::Broomstick(a) => broomstick::run(&a),
        Command::Example => {
            print!("{}", case::EXAMPLE_CASE);
            Ok(())
        }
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

/// Creates the output directory.
pub fn out_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| anyhow::anyhow!("{}: cannot create output directory: {e}", dir.display()))
}

/// Writes a file, naming it in the error.
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))
}
