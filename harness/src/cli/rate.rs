//! `gearkv rate`: the case's pair rated by the standards at one operating point — geometry,
//! contact ratios, ISO 1328-1 tolerances, ISO 6336-1 stiffness, and Kv by ISO 6336-1 Methods
//! B and C and AGMA 2001 with the range (or validity) each falls in. Assumptions: see
//! [`crate::standards`].

use std::path::PathBuf;

use clap::Args;
use gear_engineering::iso6336::method_b::SpeedRange;
use gear_engineering::rating::{Outcome, RatingReport};
use gear_engineering::stiffness::TipRelief;

use crate::case::{self, LoadedCase, StiffnessModel};
use crate::standards::{iso_resonance_speed_rpm, rate_case, StiffnessSource};
use crate::Error;

/// The case options of the commands that run no FMU (`rate`, `stiffness`).
#[derive(Args, Clone, Debug)]
pub struct CaseFileArgs {
    /// Case file (TOML), or a shipped case by name (`gearkv cases` lists them) [default: the
    /// built-in rated aviation case No.3].
    #[arg(long)]
    pub case: Option<PathBuf>,
    /// Override a case value, e.g. --set operating.pinion_torque_nm=12 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl CaseFileArgs {
    pub fn load(&self) -> Result<LoadedCase, Error> {
        Ok(case::load(self.case.as_deref(), &self.set)?)
    }
}

#[derive(Args)]
pub struct RateArgs {
    #[command(flatten)]
    pub case: CaseFileArgs,
    /// Pinion speed, r/min [default: the case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Stiffness for Method B: ISO 6336-1's c′/cγα, or the case's mean mesh stiffness
    /// (potential-energy, what GearMesh.fmu gets) as cγα = k_mean/b.
    #[arg(long, value_enum, default_value = "iso")]
    pub stiffness: StiffnessSource,
    /// Print the rating report as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: RateArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let rpm = super::speed_of(a.speed, &case)?;
    let (report, relief) = rate_case(&case, rpm, a.stiffness)?;
    // The simulated law's own resonance, to explain ISO's nE1 beside it (the standards rate
    // the pair without it, so a case whose train has no mesh mode is still rated).
    let fe = case
        .resolve_at(rpm)
        .ok()
        .map(|r| (r.nominal.natural_frequency_hz, r.nominal.z1));
    if a.json {
        let mut v = serde_json::to_value(&report).expect("serializable");
        v["stiffness_source"] = serde_json::to_value(a.stiffness).expect("serializable");
        v["tip_relief"] = serde_json::to_value(relief).expect("serializable");
        v["iso_resonance_speed_rpm"] = iso_resonance_speed_rpm(&report).ok().into();
        super::print_json(&case.case.case.name, v);
    } else {
        print!("{}", text(&case, &report, relief.as_ref(), a.stiffness, fe));
    }
    Ok(())
}

fn not_valid(reason: &str) -> String {
    if reason.contains("not valid") {
        reason.to_string()
    } else {
        format!("not valid: {reason}")
    }
}

fn range_text(range: SpeedRange, ns: f64) -> String {
    match range {
        SpeedRange::Subcritical => format!("subcritical (N ≤ NS = {ns:.3})"),
        SpeedRange::MainResonance => format!("MAIN RESONANCE (NS = {ns:.3} < N ≤ 1.15; ISO advises against running here, Kv indicative)"),
        SpeedRange::Intermediate => "intermediate (1.15 < N < 1.5, linear between the resonance and supercritical values)".into(),
        SpeedRange::Supercritical => "supercritical (N ≥ 1.5)".into(),
    }
}

fn relief_text(case: &LoadedCase, relief: Option<&TipRelief>) -> String {
    let Some(r) = relief else {
        return "none in the case: Method B uses Cay from running-in".into();
    };
    let how = match &case.case.stiffness {
        StiffnessModel::PotentialEnergy {
            tip_relief_design: Some(d),
            ..
        } => format!(
            "designed to the load ({}: Ca = Fn/(c′·b))",
            format!("{d:?}").to_lowercase()
        ),
        _ => "given in the case".into(),
    };
    format!(
        "Ca = {:.3} µm over {:.3} mm of the path, {:?}, both gears, {how}",
        r.amount_um, r.length_mm, r.shape
    )
    .replace("Parabolic", "parabolic")
    .replace("Linear", "linear")
}

/// The text report.
fn text(
    case: &LoadedCase,
    r: &RatingReport,
    relief: Option<&TipRelief>,
    source: StiffnessSource,
    fe: Option<(f64, u32)>,
) -> String {
    let report = Report {
        case,
        r,
        relief,
        source,
        fe,
    };
    let mut o = String::new();
    report.header(&mut o);
    report.tolerances(&mut o);
    report.stiffness(&mut o);
    report.method_b(&mut o);
    report.method_c(&mut o);
    report.agma(&mut o);
    o
}

/// What the text report is written from.
struct Report<'a> {
    case: &'a LoadedCase,
    r: &'a RatingReport,
    relief: Option<&'a TipRelief>,
    source: StiffnessSource,
    fe: Option<(f64, u32)>,
}

impl Report<'_> {
    /// The section on the case, the operating point and the geometry.
    fn header(&self, o: &mut String) {
        use std::fmt::Write;
        let case = self.case;
        let r = self.r;
        let g = &r.geometry;
        let p = &r.pair;
        let op = &r.operating_point;
        let (w1, w2) = (&g.pinion, &g.wheel);
        let [b1, b2] = p.face_width_mm.widths_mm();
        let _ = writeln!(o, "case                      {}", case.case.case.name);
        let _ = writeln!(
            o,
            "pinion speed n1           {:.1} r/min   (pitch-line velocity v = {:.3} m/s)",
            op.pinion_speed_rpm, r.pitch_line_velocity_m_per_s
        );
        let t1 = match op.load {
            gear_engineering::rating::Load::PinionTorqueNm(t) => format!("T1 = {t:.3} N·m, "),
            gear_engineering::rating::Load::TangentialForceN(_) => String::new(),
        };
        let _ = writeln!(
            o,
            "load                      {t1}Ft = {:.2} N, KA·Ft/b = {:.2} N/mm (KA = {}, b = {:.3} mm)",
            r.tangential_force_n,
            r.line_load_n_per_mm,
            op.application_factor_ka,
            g.effective_face_width_mm
        );
        let _ = writeln!(o, "\ngeometry                  pinion / wheel");
        let _ = writeln!(
            o,
            "  z                       {} / {}   (u = {:.4})",
            p.z1, p.z2, g.gear_ratio
        );
        let _ = writeln!(
            o,
            "  mn, αn, β               {} mm, {}°, {}°   (αt = {:.4}°, αwt = {:.4}°)",
            p.module_mm,
            p.pressure_angle_deg,
            p.helix_angle_deg,
            g.transverse_pressure_angle_deg,
            g.working_pressure_angle_deg
        );
        let _ = writeln!(
            o,
            "  x                       {} / {}   (ha* = {}, hf* = {})",
            p.profile_shift[0], p.profile_shift[1], p.addendum_coeff, p.dedendum_coeff
        );
        let _ = writeln!(
            o,
            "  b                       {b1} / {b2} mm   (effective {:.3} mm)",
            g.effective_face_width_mm
        );
        for (name, a, b) in [
            ("d", w1.reference_diameter_mm, w2.reference_diameter_mm),
            ("db", w1.base_diameter_mm, w2.base_diameter_mm),
            ("da", w1.tip_diameter_mm, w2.tip_diameter_mm),
            ("df", w1.root_diameter_mm, w2.root_diameter_mm),
            ("dm", w1.mean_diameter_mm, w2.mean_diameter_mm),
            (
                "tip thickness san",
                w1.tip_thickness_transverse_mm,
                w2.tip_thickness_transverse_mm,
            ),
        ] {
            let _ = writeln!(o, "  {name:<24}{a:.4} / {b:.4} mm");
        }
        let _ = writeln!(
            o,
            "  a, aw                   {:.4} mm, {:.4} mm",
            g.reference_centre_distance_mm, g.working_centre_distance_mm
        );
        let _ = writeln!(
            o,
            "  pbt                     {:.4} mm",
            g.transverse_base_pitch_mm
        );
        let _ = writeln!(
            o,
            "contact ratios            εα = {:.4}, εβ = {:.4}, εγ = {:.4}",
            g.contact_ratio_transverse, g.contact_ratio_overlap, g.contact_ratio_total
        );
    }

    /// The section on the ISO 1328 tolerances of the grade.
    fn tolerances(&self, o: &mut String) {
        use std::fmt::Write;
        let r = self.r;
        let op = &r.operating_point;
        let _ = writeln!(
            o,
            "\nISO 1328-1:1995 tolerances, grade {} (µm, pinion / wheel)",
            op.iso1328_grade
        );
        match &r.tolerances {
            Outcome::Valid { result: [t1, t2] } => {
                let opt =
                    |v: Option<f64>| v.map(|v| format!("{v:.1}")).unwrap_or_else(|| "—".into());
                for (name, a, b) in [
                    (
                        "fpt (single pitch, ±)",
                        t1.single_pitch_fpt_um,
                        t2.single_pitch_fpt_um,
                    ),
                    (
                        "fpb = fpt·cos αt",
                        t1.base_pitch_fpb_um,
                        t2.base_pitch_fpb_um,
                    ),
                    (
                        "Fp (cumulative pitch)",
                        t1.total_cumulative_pitch_fp_um,
                        t2.total_cumulative_pitch_fp_um,
                    ),
                    (
                        "Fα (total profile)",
                        t1.total_profile_f_alpha_um,
                        t2.total_profile_f_alpha_um,
                    ),
                    (
                        "ffα (profile form)",
                        t1.profile_form_ff_alpha_um,
                        t2.profile_form_ff_alpha_um,
                    ),
                    (
                        "fHα (profile slope, ±)",
                        t1.profile_slope_fh_alpha_um,
                        t2.profile_slope_fh_alpha_um,
                    ),
                    ("Fr (runout)", t1.runout_fr_um, t2.runout_fr_um),
                ] {
                    let _ = writeln!(o, "  {name:<24}{a:.1} / {b:.1}");
                }
                let _ = writeln!(
                    o,
                    "  {:<24}{} / {}",
                    "Fβ (total helix)",
                    opt(t1.total_helix_f_beta_um),
                    opt(t2.total_helix_f_beta_um)
                );
                let _ = writeln!(
                    o,
                    "  used by Method B        fpb = {:.1}, ffα = {:.1} (larger of the two)",
                    t1.base_pitch_fpb_um.max(t2.base_pitch_fpb_um),
                    t1.profile_form_ff_alpha_um.max(t2.profile_form_ff_alpha_um)
                );
                for n in t1.notes.iter().chain(t2.notes.iter().skip(1)) {
                    let _ = writeln!(o, "  note: {n}");
                }
            }
            Outcome::NotValid { reason } => {
                let _ = writeln!(o, "  not available: {reason}");
            }
        }
    }

    /// The section on the mesh stiffness and the tip relief.
    fn stiffness(&self, o: &mut String) {
        use std::fmt::Write;
        let case = self.case;
        let r = self.r;
        let relief = self.relief;
        let source = self.source;
        let g = &r.geometry;
        let _ = writeln!(
            o,
            "\nstiffness ({})",
            if source == StiffnessSource::Iso {
                "ISO 6336-1"
            } else {
                "derived: the case's mean mesh stiffness k_mean/b"
            }
        );
        match &r.stiffness {
            Outcome::Valid { result: s } => {
                if let Some(i) = &s.iso6336 {
                    let _ = writeln!(
                        o,
                        "  q′ = {:.5} mm·µm/N, c′th = {:.4}, CM = {}, CR = {}, CB = {:.4}, cos β = {:.4}, low-load factor = {:.4}",
                        i.q_prime_mm_um_per_n, i.c_th_n_per_mm_um, i.c_m, i.c_r, i.c_b, i.cos_beta, i.low_load_factor
                    );
                }
                let b = g.effective_face_width_mm;
                let _ = writeln!(
                    o,
                    "  c′                      {:.4} N/(mm·µm)",
                    s.single_n_per_mm_um
                );
                let _ = writeln!(
                    o,
                    "  cγα = c′(0.75εα + 0.25) {:.4} N/(mm·µm)   (cγα·b = {:.4e} N/m)",
                    s.mesh_gamma_alpha_n_per_mm_um,
                    s.mesh_gamma_alpha_n_per_mm_um * b * 1e6
                );
                let _ = writeln!(
                    o,
                    "  cγβ = 0.85 cγα          {:.4} N/(mm·µm)",
                    s.mesh_gamma_beta_n_per_mm_um
                );
            }
            Outcome::NotValid { reason } => {
                let _ = writeln!(o, "  {}", not_valid(reason));
            }
        }
        let _ = writeln!(o, "tip relief                {}", relief_text(case, relief));
    }

    /// The section on ISO 6336-1 Method B.
    fn method_b(&self, o: &mut String) {
        use std::fmt::Write;
        let r = self.r;
        let fe = self.fe;
        let _ = writeln!(o, "\nISO 6336-1:2006 Method B");
        match &r.method_b {
            Outcome::Valid { result: b } => {
                let _ = writeln!(
                    o,
                    "  reduced mass m_red      {:.5e} kg/mm",
                    b.input.reduced_mass_kg_per_mm
                );
                let _ = writeln!(
                    o,
                    "  resonance speed nE1     {:.1} r/min",
                    b.resonance_speed_rpm
                );
                if let Some((fe, z1)) = fe {
                    // Where the two differ, say why: they are different models of one resonance.
                    let _ = writeln!(
                        o,
                        "                          (ISO's: the reduced mass of solid blanks with cγα from the standard; the simulated law's mesh mode fe = {fe:.1} Hz, the linearised train's, puts fm = fe at {:.0} r/min)",
                        60.0 * fe / f64::from(z1)
                    );
                }
                let _ = writeln!(
                    o,
                    "  N = n1/nE1              {:.4}   → {}",
                    b.resonance_ratio,
                    range_text(b.range, b.main_resonance_lower_limit)
                );
                let _ = writeln!(
                    o,
                    "  running-in yp, yf       {:.3}, {:.3} µm   (fpb,eff = {:.3}, ffα,eff = {:.3} µm)",
                    b.running_in_yp_um, b.running_in_yf_um, b.fpb_eff_um, b.ffa_eff_um
                );
                let _ = writeln!(
                    o,
                    "  Ca used                 {:.3} µm{}",
                    b.tip_relief_used_um,
                    if b.tip_relief_from_running_in {
                        " (Cay from running-in)"
                    } else {
                        ""
                    }
                );
                let _ = writeln!(
                    o,
                    "  Bp, Bf, Bk              {:.4}, {:.4}, {:.4}",
                    b.bp, b.bf, b.bk
                );
                let cv = &b.cv;
                let _ = writeln!(
                    o,
                    "  Cv1…Cv7                 {:.3} {:.3} {:.3} {:.3} {:.3} {:.3} {:.3}",
                    cv.cv1, cv.cv2, cv.cv3, cv.cv4, cv.cv5, cv.cv6, cv.cv7
                );
                let _ = writeln!(
                    o,
                    "  Kv at N = 1.15 / ≥ 1.5  {:.4} / {:.4}",
                    b.kv_at_n_1_15, b.kv_at_n_1_5
                );
                let _ = writeln!(
                    o,
                    "  Kv (Method B)           {:.4}   [{}]",
                    b.kv,
                    range_text(b.range, b.main_resonance_lower_limit)
                        .split(" (")
                        .next()
                        .unwrap_or_default()
                );
            }
            Outcome::NotValid { reason } => {
                let _ = writeln!(o, "  {}", not_valid(reason));
            }
        }
    }

    /// The section on ISO 6336-1 Method C.
    fn method_c(&self, o: &mut String) {
        use std::fmt::Write;
        let r = self.r;
        let _ = writeln!(o, "\nISO 6336-1 Method C (DIN 3990-11)");
        match &r.method_c {
            Outcome::Valid { result: c } => {
                let _ = writeln!(
                    o,
                    "  speed parameter         (z1·v/100)·√(u²/(1+u²)) = {:.3} m/s < 10 m/s: valid",
                    c.speed_parameter_m_per_s
                );
                // The constants Method C used: spur (εβ = 0), helical (εβ ≥ 1), or between them.
                let constants = if c.overlap_ratio == 0.0 {
                    format!("spur K1 = {}, K2 = {}", c.k1_spur, c.k2_spur)
                } else if c.overlap_ratio >= 1.0 {
                    format!(
                        "helical K1 = {}, K2 = {} (εβ = {:.3} ≥ 1)",
                        c.k1_helical, c.k2_helical, c.overlap_ratio
                    )
                } else {
                    format!(
                        "interpolated by εβ = {:.3} between spur K1 = {}, K2 = {} and helical K1 = {}, K2 = {}",
                        c.overlap_ratio, c.k1_spur, c.k2_spur, c.k1_helical, c.k2_helical
                    )
                };
                let _ = writeln!(
                    o,
                    "  Kv (Method C)           {:.4}   ({constants}, line load used {:.1} N/mm)",
                    c.kv, c.line_load_used_n_per_mm
                );
            }
            Outcome::NotValid { reason } => {
                let _ = writeln!(o, "  {}", not_valid(reason));
            }
        }
    }

    /// The section on AGMA 2001.
    fn agma(&self, o: &mut String) {
        use std::fmt::Write;
        let r = self.r;
        let op = &r.operating_point;
        let _ = writeln!(o, "\nAGMA 2001-D04");
        match &r.agma {
            Outcome::Valid { result: a } => {
                let _ = writeln!(
                    o,
                    "  Av = {}, B = {:.4}, A = {:.3}; vt = {:.3} m/s ≤ vt,max = {:.3} m/s: valid",
                    a.accuracy_av,
                    a.b,
                    a.a,
                    a.pitch_line_velocity_m_per_s,
                    a.max_pitch_line_velocity_m_per_s
                );
                let _ = writeln!(o, "  Kv (AGMA)               {:.4}", a.kv);
            }
            Outcome::NotValid { reason } => {
                let av = op
                    .agma_accuracy_av
                    .map(|v| format!("{v}"))
                    .unwrap_or_else(|| format!("{} (the ISO grade)", op.iso1328_grade));
                let _ = writeln!(o, "  not valid (Av = {av}): {reason}");
            }
        }
    }
}
