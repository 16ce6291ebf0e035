//! `gearkv kv`: Kv at one operating point.

use clap::Args;

use super::CaseArgs;
use crate::kv::{Steady, DEFAULT_POPULATION, SEED_ADAMS_KV, SEED_FORMULA_KV};
use crate::Error;

#[derive(Args)]
pub struct KvArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Stop after this much wall-clock time, s (as --set simulation.max_wall_s=SECONDS).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub max_wall: Option<f64>,
    /// Pinion speed, r/min [default: the case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
    /// With a case whose teeth are one pair drawn from a tolerance study (te.model =
    /// "tolerance_sample", the built-in case), also run ideal teeth and this many pairs of the
    /// same study (its seed) at the same speed, and place the seed's figures among them
    /// (0: neither; text output only).
    #[arg(long, default_value_t = DEFAULT_POPULATION, value_name = "PAIRS")]
    pub population: u64,
    /// How the steady state is found: `march` time-marches until consecutive windows agree;
    /// `shooting` solves for the periodic orbit (Newton on the period map) and gives its
    /// Floquet multipliers too.
    #[arg(long, value_enum, default_value = "march")]
    pub steady: Steady,
    /// With --steady shooting: look for an orbit of this many periods of the excitation (a
    /// subharmonic response, period k·T).
    #[arg(long, default_value_t = 1, value_name = "K")]
    pub subharmonic: u32,
}

pub fn run(a: KvArgs) -> Result<(), Error> {
    let mut a = a;
    if let Some(w) = a.max_wall {
        a.case.set.push(format!("simulation.max_wall_s={w}"));
    }
    if a.subharmonic != 1 && a.steady == Steady::March {
        return Err(Error::Usage(format!(
            "--subharmonic {} needs --steady shooting (time marching finds whatever orbit the run settles on)",
            a.subharmonic
        )));
    }
    let case = a.case.load()?;
    let rpm = super::speed_of(a.speed, &case)?;
    let fmu = a.case.fmu()?;
    // A point that takes longer than a second shows how far it has got (on a terminal).
    let mut progress = crate::kv::PointProgress::after(
        std::time::Duration::from_secs(1),
        indicatif::ProgressDrawTarget::stderr(),
    );
    let (results, plan, orbit) = match a.steady {
        Steady::March => {
            let (r, p) = crate::kv::kv_case(&fmu, &case, rpm, &mut progress)?;
            (r, p, None)
        }
        Steady::Shooting => {
            let (orbit, p) = crate::kv::kv_shooting(&fmu, &case, rpm, a.subharmonic)?;
            (orbit.kv.clone(), p, Some(orbit))
        }
    };
    let train = crate::analysis::modal::LinearTrain::of(&plan)?;
    let modes = train.natural_frequencies_hz();
    // Each mesh's mode is its fe, printed with the mesh; the other modes on their own line.
    let mesh_modes: Vec<f64> = plan
        .meshes
        .iter()
        .filter_map(|m| train.mesh_mode(&m.component))
        .map(|m| m.frequency_hz)
        .collect();
    if a.json {
        let mut v = if results.len() == 1 {
            serde_json::to_value(&results[0]).expect("serializable")
        } else {
            serde_json::json!({ "meshes": results })
        };
        v["natural_frequencies_hz"] = modes.clone().into();
        if let Some(o) = &orbit {
            let mut o = serde_json::to_value(o).expect("serializable");
            o.as_object_mut().expect("an object").remove("kv");
            v["shooting"] = o;
        }
        super::print_json(&plan.name, v);
    } else {
        println!("case                      {}", plan.name);
        for r in &results {
            if results.len() > 1 {
                println!("-- {}", r.mesh);
            }
            print_result(r);
        }
        if let Some(o) = &orbit {
            print_orbit(o);
        }
        let shown: Vec<String> = modes
            .iter()
            .filter(|f| !mesh_modes.contains(f))
            .map(|f| format!("{f:.1}"))
            .collect();
        println!(
            "other natural frequencies {} (linearised train; {})",
            if shown.is_empty() {
                "none".to_string()
            } else {
                format!("{} Hz", shown.join(", "))
            },
            if results.len() > 1 {
                "each mesh's mode is its fe"
            } else {
                "its mesh mode is fe"
            }
        );
    }
    if !a.json && a.population > 0 && results.len() == 1 && orbit.is_none() {
        if let Some(sample) = case
            .case
            .te
            .sample
            .filter(|_| case.case.te.model == crate::case::TeSource::ToleranceSample)
        {
            print_population(&a, &case, &fmu, rpm, sample.seed)?;
        }
    }
    for r in &results {
        if !r.steady {
            return Err(Error::Usage(format!(
                "{}: no steady state within simulation.max_time_s = {} s: the last window's Kv {:.4} is not reliable (raise max_time_s, or the response is not periodic)",
                r.mesh, case.case.simulation.max_time_s, r.kv
            )));
        }
    }
    Ok(())
}

/// Ideal teeth and `a.population` pairs of the study seed `seed` at `rpm`, beside the drawn
/// pair just printed, with where the seed's ADAMS and formula figures fall among them.
fn print_population(
    a: &KvArgs,
    case: &crate::case::LoadedCase,
    fmu: &fmi_import::Fmu,
    rpm: f64,
    seed: u64,
) -> Result<(), Error> {
    let mut ideal_args = a.case.set.clone();
    ideal_args.push("te.model=none".into());
    let ideal = crate::case::load(a.case.case.as_deref(), &ideal_args)?;
    let ideal = crate::kv::kv_at(fmu, &ideal, rpm)?.0;
    println!(
        "ideal teeth               Kv {:.4}   (te.model = none, the seed's ADAMS setting)",
        ideal.kv
    );
    let design = crate::study::Design::new(seed, a.population, Default::default())?;
    let study = crate::study::Study::new(case, design)?;
    let bar = super::progress(
        study.acceptance.accepted.len() as u64,
        "pairs of the population",
        false,
    );
    let results = study.run_all(fmu, &[rpm], &bar)?;
    bar.finish_and_clear();
    let kv: Vec<f64> = results.iter().map(|r| r.result.kv).collect();
    let band = crate::study::Band::of(kv.iter().copied());
    let share_at_or_below =
        |x: f64| 100.0 * kv.iter().filter(|&&k| k <= x).count() as f64 / kv.len().max(1) as f64;
    let c = &case.case.material;
    println!(
        "{:<26}Kv median {:.4}, 5-95 % {:.4}-{:.4}   ({} inspected pairs of study seed {seed}, {} rejected; more: gearkv montecarlo --seed {seed} --samples N)",
        format!("grade {} population", c.iso1328_grade),
        band.median,
        band.p05,
        band.p95,
        kv.len(),
        study.acceptance.rejected.len(),
    );
    println!(
        "seed's figures            ADAMS {SEED_ADAMS_KV}: ideal teeth {} it, {:.0} % of the pairs at or below it; grade-5 formula {} at {:.0} r/min: {:.0} % of the pairs at or below it",
        if ideal.kv <= SEED_ADAMS_KV { "at or below" } else { "above" },
        share_at_or_below(SEED_ADAMS_KV),
        SEED_FORMULA_KV.1,
        SEED_FORMULA_KV.0,
        share_at_or_below(SEED_FORMULA_KV.1)
    );
    Ok(())
}

fn print_result(r: &crate::kv::KvResult) {
    println!(
        "pinion speed              {:.1} r/min   (N = fm/fe = {:.3})",
        r.speed_rpm, r.speed_ratio_n
    );
    println!("mesh frequency fm         {:.1} Hz", r.mesh_frequency_hz);
    println!(
        "mesh natural frequency fe {:.1} Hz   (the mesh mode of the linearised train)",
        r.natural_frequency_hz
    );
    println!("static mesh force         {:.2} N", r.static_force_n);
    println!(
        "max / min mesh force      {:.2} N / {:.2} N   (mean {:.2} N)",
        r.max_force_n, r.min_force_n, r.mean_force_n
    );
    println!("Kv                        {:.4}", r.kv);
    match r.loaded_flank {
        crate::analysis::kv_meter::Flank::Drive => println!(
            "out of contact            {:.3} % of the time ({:.3} % on the back flank)",
            100.0 * r.contact_loss_fraction,
            100.0 * r.back_contact_fraction
        ),
        crate::analysis::kv_meter::Flank::Back => println!(
            "out of contact            {:.3} % of the time on the loaded back flank (coast)",
            100.0 * r.contact_loss_fraction
        ),
    }
    println!(
        "DTE amplitude             {:.3} µm",
        r.dte_amplitude_m * 1e6
    );
    println!(
        "steady state              {} (window {:.4} s from t = {:.4} s, {:.4} s simulated)",
        if r.steady { "yes" } else { "NOT REACHED" },
        r.window_s,
        r.window_start_s,
        r.simulated_s
    );
}

fn print_orbit(o: &crate::analysis::shooting::Orbit) {
    println!(
        "periodic orbit            T = {:.6e} s ({} steps of {:.4e} s), {} unknowns, {} Newton steps, {} Jacobians, residual {:.1e} of the swing",
        o.period_s,
        o.steps_per_period,
        o.step_s,
        o.unknowns.len(),
        o.iterations,
        o.jacobians,
        o.residual
    );
    println!(
        "Floquet multipliers       largest |mu| {:.5}: the orbit is {} ({} periods run, {:.4} s simulated)",
        o.multiplier_moduli.first().copied().unwrap_or(0.0),
        if o.stable { "stable" } else { "UNSTABLE: time marching would leave it" },
        o.periods_run,
        o.simulated_s
    );
}
