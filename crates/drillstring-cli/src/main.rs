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
use std::io::Write;

fn main() {
    // Rust ignores SIGPIPE, so printing into a closed pipe (`| head`) would
    // panic; the default action ends the process quietly, as CLI tools do.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default at start-up, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        Err(e) => {
            // Help and version go to stdout with exit 0, usage errors to stderr
            // with exit 2; a failed write is a failure either way.
            let code = if e.print().is_err() { 2 } else { e.exit_code() };
            std::process::exit(code);
        }
    };
    if let Err(e) = commands::run(args) {
        // Nothing more can be done if stderr itself cannot be written.
        let _ = writeln!(std::io::stderr(), "error: {e}");
        std::process::exit(2);
    }
}
