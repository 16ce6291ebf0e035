use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    // A closed stdout (`gearkv params | head`) ends the program quietly, as in any Unix tool:
    // the default action of SIGPIPE, instead of Rust's "failed printing to stdout" panic.
    #[cfg(unix)]
    // SAFETY: called once at start, before any thread exists; SIG_DFL is a valid handler.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // Ctrl-C or SIGTERM: remove the folders the FMUs were unpacked into, an embedded archive
    // being unpacked and a report's scratch folder, then exit as an interrupted Unix tool does
    // (128 + SIGINT).
    let _ = ctrlc::set_handler(|| {
        fmi_import::remove_unpacked();
        gearkv::package::remove_temporary_archives();
        gearkv::report::remove_scratch();
        std::process::exit(130);
    });
    match gearkv::cli::run(gearkv::cli::Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gearkv: error: {e}");
            ExitCode::FAILURE
        }
    }
}
