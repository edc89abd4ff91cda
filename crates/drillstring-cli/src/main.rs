//! The `drillstring` command-line tool. Exit codes: 0 success, 2 bad input
//! or failed computation (one line on stderr naming file, row or field).

mod case;
mod cli;
mod commands;
mod display;
mod plot;
mod units;

use clap::Parser;

fn main() {
    let args = cli::Cli::parse();
    if let Err(e) = commands::run(args) {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
