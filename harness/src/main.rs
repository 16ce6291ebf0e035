use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    match gearkv::cli::run(gearkv::cli::Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gearkv: error: {e}");
            ExitCode::FAILURE
        }
    }
}
