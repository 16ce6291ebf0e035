use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use gearkv::package;

/// gearkv: GearMesh.fmu against a drivetrain, and the dynamic factor Kv.
#[derive(Parser)]
#[command(version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Build the GearMesh cdylib and package GearMesh.fmu.
    Fmu {
        /// Output path of the FMU [default: target/fmu/GearMesh.fmu].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Package this prebuilt shared library instead of building one with cargo.
        #[arg(long)]
        lib: Option<PathBuf>,
    },
}

fn run(cli: Cli) -> Result<(), gearkv::Error> {
    match cli.command {
        Command::Fmu { out, lib } => {
            let spec = &package::GEARMESH;
            let out = out.unwrap_or_else(|| package::default_fmu_path(spec));
            let path = package::package(spec, lib.as_deref(), &out, None)?;
            println!("{}", path.display());
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gearkv: error: {e}");
            ExitCode::FAILURE
        }
    }
}
