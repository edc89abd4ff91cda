//! The `drillstring` command-line tool. Exit codes: 0 success, 2 bad input
//! or failed computation (one line on stderr naming file, row or field).
#![recursion_limit = "256"]

mod case;
mod cli;
mod commands;
mod display;
mod plot;
mod units;

use clap::Parser;

fn main() {
    // Rust ignores SIGPIPE, so printing into a closed pipe (`| head`) would
    // panic; the default action ends the process quietly, as CLI tools do.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default at start-up, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let args = cli::Cli::parse();
    if let Err(e) = commands::run(args) {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
