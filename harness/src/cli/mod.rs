//! The `gearkv` command line.

mod batch;
mod bench;
mod cases;
mod fdsweep;
mod fmu;
mod kv;
mod loads;
mod modes;
mod montecarlo;
mod params;
mod rate;
mod report;
mod run;
mod sensitivity;
mod stability;
mod stiffness;
mod structure;
mod sweep;
mod system;
mod unbalance;

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use crate::case::{self, LoadedCase};
use crate::Error;

/// gearkv: steps GearMesh.fmu against a drivetrain and extracts the dynamic factor Kv.
#[derive(Parser)]
#[command(version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Options shared by the commands that run a case.
#[derive(Args, Clone, Debug)]
pub struct CaseArgs {
    /// Case file (TOML), or a shipped case by name (`gearkv cases` lists them) [default: the
    /// built-in rated aviation case No.3].
    #[arg(long)]
    pub case: Option<PathBuf>,
    /// Override a case value, e.g. --set mesh.damping_ratio=0.05 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Any FMI 2.0 co-simulation FMU with GearMesh's variable names [default: the GearMesh.fmu
    /// built into gearkv; the GEARMESH_FMU environment variable also names one].
    #[arg(long)]
    pub fmu: Option<PathBuf>,
}

impl CaseArgs {
    pub fn load(&self) -> Result<LoadedCase, Error> {
        Ok(case::load(self.case.as_deref(), &self.set)?)
    }
    pub fn fmu(&self) -> Result<fmi_import::Fmu, Error> {
        fmu::open(self.fmu.as_deref())
    }
}

#[derive(Subcommand)]
pub enum Command {
    /// Kv at one operating point.
    Kv(kv::KvArgs),
    /// Kv against pinion speed.
    Sweep(sweep::SweepArgs),
    /// A time series and the mesh-force spectrum.
    Run(run::RunArgs),
    /// Kv of pairs made to the case's grade: a tolerance study (median, 5 %, 95 % per speed).
    Montecarlo(montecarlo::MonteCarloArgs),
    /// Natural modes of the linearised train: frequencies, shapes, strain energy per mesh and shaft.
    Modes(modes::ModesArgs),
    /// Campbell diagram: natural frequencies against speed with the mesh and shaft orders.
    Campbell(modes::CampbellArgs),
    /// Kv against speed by the frequency-domain method (linearised train), beside a time-domain sweep.
    Fdsweep(fdsweep::FdSweepArgs),
    /// A structure case's static bearing loads and mesh forces under the drive torque.
    Loads(loads::LoadsArgs),
    /// A structure case's response to a rotating unbalance over speed: orbit and bearing forces.
    Unbalance(unbalance::UnbalanceArgs),
    /// Which deviation drives Kv: Sobol indices to each group of a grade's deviations.
    Sensitivity(sensitivity::SensitivityArgs),
    /// Samples of a tolerance study from JSON lines on stdin, results as JSON lines (for Dask).
    Batch(batch::BatchArgs),
    /// Time one rated Kv point and a sweep (benchmark figures).
    Bench(bench::BenchArgs),
    /// Write GearMesh.fmu (or Element.fmu), built with gearkv, to a file.
    Fmu(fmu::FmuArgs),
    /// The FMU start values a case resolves to (for other tools; --json).
    Params(params::ParamsArgs),
    /// Write the case's system plan of FMUs (GearMesh.fmu, Element.fmu) as .ssp and OspSystemStructure.xml.
    System(system::SystemArgs),
    /// Rate the pair by the standards: geometry, ISO 6336-1 stiffness, Kv by Methods B, C, AGMA.
    Rate(rate::RateArgs),
    /// Mesh stiffness k(ψ) over one mesh cycle: pairs in contact, total, Fourier fit.
    Stiffness(stiffness::StiffnessArgs),
    /// The shipped case files, which --case NAME finds from any folder.
    Cases(cases::CasesArgs),
    /// One self-contained HTML page for a case: Kv and the standards, sweep, modes, Campbell,
    /// stiffness, spectrum, and for a tolerance study the histogram and the Sobol indices
    Report(report::ReportArgs),
    /// Floquet stability of the linearised train over speed × mesh damping ratio: the
    /// parametric resonances a sweep can step over
    Stability(stability::StabilityArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Kv(a) => kv::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Run(a) => run::run(a),
        Command::Fmu(a) => fmu::run(a),
        Command::Montecarlo(a) => montecarlo::run(a),
        Command::Batch(a) => batch::run(a),
        Command::Sensitivity(a) => sensitivity::run(a),
        Command::Modes(a) => modes::run_modes(a),
        Command::Fdsweep(a) => fdsweep::run(a),
        Command::Loads(a) => loads::run(a),
        Command::Unbalance(a) => unbalance::run(a),
        Command::Campbell(a) => modes::run_campbell(a),
        Command::Bench(a) => bench::run(a),
        Command::Rate(a) => rate::run(a),
        Command::Stiffness(a) => stiffness::run(a),
        Command::Params(a) => params::run(a),
        Command::System(a) => system::run(a),
        Command::Cases(a) => cases::run(a),
        Command::Report(a) => report::run(a),
        Command::Stability(a) => stability::run(a),
    }
}

/// Refuses a speed range `--from`..`--to` (r/min) that is not 0 <= from < to.
pub(crate) fn check_speed_range(from: f64, to: f64) -> Result<(), Error> {
    match from.is_finite() && to.is_finite() && from >= 0.0 && to > from {
        true => Ok(()),
        false => Err(Error::Usage(format!(
            "--from {from} --to {to}: speeds must be >= 0 r/min with from < to"
        ))),
    }
}

/// Rejects an output path whose folder does not exist, before a long run.
pub(crate) fn check_output(path: &Option<PathBuf>, flag: &str) -> Result<(), Error> {
    if let Some(p) = path {
        let dir = p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(std::path::Path::new("."));
        if !dir.is_dir() {
            return Err(Error::Usage(format!(
                "{flag} {}: the folder {} does not exist",
                p.display(),
                dir.display()
            )));
        }
    }
    Ok(())
}

/// Tells that a file was written, on stderr so that stdout stays the table or the JSON
/// document (`gearkv fmu` and `gearkv system`, whose output is the path, print it on stdout).
pub(crate) fn wrote(what: &str, path: &std::path::Path) {
    eprintln!("gearkv: wrote {}: {what}", path.display());
}

/// Prints a command's JSON document in the shape every command shares: `case` (the case
/// name) first, then the command's own keys in the order of its result structs (serde_json
/// keeps insertion order here, its `preserve_order` feature), so that a key such as
/// `speed_rpm` or `kv` stands in the same place in every command. A list (a sweep) goes
/// under `points`.
pub(crate) fn print_json(case: &str, body: impl serde::Serialize) {
    let mut doc = serde_json::Map::new();
    doc.insert("case".into(), case.into());
    match serde_json::to_value(body).expect("serializable") {
        serde_json::Value::Object(m) => doc.extend(m.into_iter().filter(|(k, _)| k != "case")),
        list => {
            doc.insert("points".into(), list);
        }
    }
    println!(
        "{}",
        serde_json::to_string_pretty(&doc).expect("serializable")
    );
}

/// `--speed`, else the case's operating speed, r/min; refused unless a number > 0.
pub(crate) fn speed_of(speed: Option<f64>, case: &LoadedCase) -> Result<f64, Error> {
    let rpm = speed.unwrap_or(case.case.operating.pinion_speed_rpm);
    if !(rpm.is_finite() && rpm > 0.0) {
        return Err(Error::Usage(format!(
            "--speed {rpm}: the pinion speed must be a number > 0 (r/min)"
        )));
    }
    let operating = case.case.operating.pinion_speed_rpm;
    if speed.is_some() && rpm < LOW_SPEED_WARNING_FRACTION * operating {
        eprintln!(
            "gearkv: warning: --speed {rpm} r/min is {:.2} % of the case's operating {operating} r/min (the unit is r/min; if thousands were meant: --speed {})",
            100.0 * rpm / operating,
            rpm * 1000.0
        );
    }
    Ok(rpm)
}

/// A `--speed` below this fraction of the case's operating speed is warned of (a unit slip,
/// krpm for r/min, gives 1/1000): 1 %, the lowest speed the tests run on purpose.
const LOW_SPEED_WARNING_FRACTION: f64 = 0.01;

/// A progress bar of `n` `things` on stderr (blank when stderr is not a terminal), or none
/// when `quiet` (JSON output).
pub(crate) fn progress(n: u64, things: &str, quiet: bool) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(n);
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{spinner}} [{{elapsed_precise}}] {{bar:40}} {{pos}}/{{len}} {things} (eta {{eta}})"
        ))
        .expect("valid template"),
    );
    bar
}
