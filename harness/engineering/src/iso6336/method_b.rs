//! ISO 6336-1:2006 clause 6, Method B: internal dynamic factor Kv from the resonance ratio N of
//! the pair's single-degree-of-freedom model, with running-in (clause 8, yα) and tip relief.
//!
//! Units: masses per unit face width in kg/mm, stiffness in N/(mm·µm), deviations in µm, line
//! load KA·Ft/b in N/mm, speeds in min⁻¹, velocities in m/s.

use super::Material;
use crate::error::{check_positive, check_range, Error, Result};
use serde::Serialize;
use std::f64::consts::PI;

/// Reduced mass per unit face width of the pair at the line of action, kg/mm (clause 6):
/// m_red = (π/8)·(dm1/db1)²·dm1² / (1/(ρ1(1−q1⁴)) + 1/(ρ2(1−q2⁴)·u²)).
/// dm, db in mm; ρ in kg/mm³; qi = inner rim diameter / dm (0 for solid blanks).
pub fn reduced_mass(
    dm1_mm: f64,
    db1_mm: f64,
    gear_ratio_u: f64,
    density_kg_per_mm3: [f64; 2],
    rim_ratio_q: [f64; 2],
) -> Result<f64> {
    check_positive("mean diameter dm1 (mm)", dm1_mm)?;
    check_positive("base diameter db1 (mm)", db1_mm)?;
    check_range("gear ratio u", gear_ratio_u, 1.0, 1e4)?;
    let mut r = [0.0; 2];
    for i in 0..2 {
        check_positive("density (kg/mm³)", density_kg_per_mm3[i])?;
        // q → 1 is a rim of no thickness; beyond 0.99 the model is meaningless.
        check_range(
            "rim ratio q = inner/mean diameter",
            rim_ratio_q[i],
            0.0,
            0.99,
        )?;
        r[i] = density_kg_per_mm3[i] * (1.0 - rim_ratio_q[i].powi(4));
    }
    Ok(PI / 8.0 * (dm1_mm / db1_mm).powi(2) * dm1_mm.powi(2)
        / (1.0 / r[0] + 1.0 / (r[1] * gear_ratio_u * gear_ratio_u)))
}

/// Resonance (pinion) speed nE1 = 30000/(π z1)·√(cγα/m_red), min⁻¹ (clause 6).
pub fn resonance_speed_rpm(
    z1: u32,
    c_gamma_alpha: f64,
    reduced_mass_kg_per_mm: f64,
) -> Result<f64> {
    check_positive("cγα (N/(mm·µm))", c_gamma_alpha)?;
    check_positive("reduced mass (kg/mm)", reduced_mass_kg_per_mm)?;
    check_range("z1", z1 as f64, 1.0, 1e4)?;
    Ok(30_000.0 / (PI * z1 as f64) * (c_gamma_alpha / reduced_mass_kg_per_mm).sqrt())
}

/// Lower limit of the main resonance range NS (clause 6): 0.5 + 0.35·√(KA·Ft/b / 100) below
/// 100 N/mm, else 0.85.
pub fn main_resonance_lower_limit_ns(line_load_n_per_mm: f64) -> Result<f64> {
    check_positive("line load KA·Ft/b (N/mm)", line_load_n_per_mm)?;
    Ok(if line_load_n_per_mm < 100.0 {
        0.5 + 0.35 * (line_load_n_per_mm / 100.0).sqrt()
    } else {
        0.85
    })
}

/// Speed range of the resonance ratio N (clause 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedRange {
    /// N ≤ NS.
    Subcritical,
    /// NS < N ≤ 1.15.
    MainResonance,
    /// 1.15 < N < 1.5.
    Intermediate,
    /// N ≥ 1.5.
    Supercritical,
}

/// Range in which N falls for the lower limit NS.
pub fn speed_range(n: f64, ns: f64) -> SpeedRange {
    if n <= ns {
        SpeedRange::Subcritical
    } else if n <= 1.15 {
        SpeedRange::MainResonance
    } else if n < 1.5 {
        SpeedRange::Intermediate
    } else {
        SpeedRange::Supercritical
    }
}

/// Coefficients Cv1…Cv7 (clause 6, table of Cv as functions of εγ).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CvCoefficients {
    /// Cv1 (pitch deviation, subcritical/resonance).
    pub cv1: f64,
    /// Cv2 (profile deviation, subcritical/resonance).
    pub cv2: f64,
    /// Cv3 (mesh stiffness variation, subcritical).
    pub cv3: f64,
    /// Cv4 (mesh stiffness variation, main resonance).
    pub cv4: f64,
    /// Cv5 (pitch deviation, supercritical).
    pub cv5: f64,
    /// Cv6 (profile deviation, supercritical).
    pub cv6: f64,
    /// Cv7 (supercritical constant).
    pub cv7: f64,
}

/// Cv1…Cv7 for total contact ratio εγ > 1 (error otherwise).
pub fn cv_coefficients(eps_gamma: f64) -> Result<CvCoefficients> {
    if eps_gamma.is_nan() || eps_gamma <= 1.0 || eps_gamma.is_infinite() {
        return Err(Error::OutOfRange {
            name: "total contact ratio εγ (ISO 6336-1 Cv)",
            value: eps_gamma,
            range: "(1, ∞)".into(),
        });
    }
    let e = eps_gamma;
    let cv7 = if e <= 1.5 {
        0.75
    } else if e <= 2.5 {
        0.125 * (PI * (e - 2.0)).sin() + 0.875
    } else {
        1.0
    };
    Ok(if e <= 2.0 {
        CvCoefficients {
            cv1: 0.32,
            cv2: 0.34,
            cv3: 0.23,
            cv4: 0.90,
            cv5: 0.47,
            cv6: 0.47,
            cv7,
        }
    } else {
        CvCoefficients {
            cv1: 0.32,
            cv2: 0.57 / (e - 0.3),
            cv3: 0.096 / (e - 1.56),
            cv4: (0.57 - 0.05 * e) / (e - 1.44),
            cv5: 0.47,
            cv6: 0.12 / (e - 1.74),
            cv7,
        }
    })
}

/// Running-in allowance yα, µm, for a deviation f (fpb for yp, ffα for yf) in µm at pitch-line
/// velocity v in m/s (ISO 6336-1:2006 clause 8):
/// - through-hardened: yα = 160/σHlim·f, at most 12800/σHlim for 5 < v ≤ 10 m/s and 6400/σHlim
///   above 10 m/s (no limit up to 5 m/s);
/// - case-hardened or nitrided: yα = 0.075·f, at most 3 µm.
pub fn running_in_allowance_um(
    material: Material,
    deviation_um: f64,
    v_m_per_s: f64,
) -> Result<f64> {
    check_range("deviation for running-in (µm)", deviation_um, 0.0, 1e4)?;
    check_range("pitch-line velocity v (m/s)", v_m_per_s, 0.0, 1e3)?;
    let s = check_range(
        "σHlim (N/mm²)",
        material.sigma_hlim_n_per_mm2(),
        200.0,
        2000.0,
    )?;
    Ok(match material {
        Material::ThroughHardened { .. } => {
            let y = 160.0 / s * deviation_um;
            if v_m_per_s <= 5.0 {
                y
            } else if v_m_per_s <= 10.0 {
                y.min(12_800.0 / s)
            } else {
                y.min(6_400.0 / s)
            }
        }
        Material::CaseHardenedOrNitrided { .. } => (0.075 * deviation_um).min(3.0),
    })
}

/// Tip relief from running-in Cay = (1/18)(σHlim/97 − 18.45)² + 1.5, µm (clause 6).
/// The reference file says "check" whether Cay replaces Ca when there is no tip relief; assumed
/// so (the author's reading of ISO 6336-1:2006 clause 6, Bk), and the factor is 1/18, not 1/8.
pub fn running_in_tip_relief_cay_um(sigma_hlim_n_per_mm2: f64) -> Result<f64> {
    let s = check_range("σHlim (N/mm²)", sigma_hlim_n_per_mm2, 200.0, 2000.0)?;
    Ok((s / 97.0 - 18.45).powi(2) / 18.0 + 1.5)
}

/// Non-dimensional pitch parameter Bp = c′·fpb,eff / (KA·Ft/b) (clause 6).
pub fn b_p(c_prime: f64, fpb_eff_um: f64, line_load_n_per_mm: f64) -> f64 {
    c_prime * fpb_eff_um / line_load_n_per_mm
}

/// Non-dimensional profile parameter Bf = c′·ffα,eff / (KA·Ft/b) (clause 6).
pub fn b_f(c_prime: f64, ffa_eff_um: f64, line_load_n_per_mm: f64) -> f64 {
    c_prime * ffa_eff_um / line_load_n_per_mm
}

/// Non-dimensional tip-relief parameter Bk = |1 − c′·Ca / (KA·Ft/b)| (clause 6).
pub fn b_k(c_prime: f64, ca_um: f64, line_load_n_per_mm: f64) -> f64 {
    (1.0 - c_prime * ca_um / line_load_n_per_mm).abs()
}

/// Kv in the subcritical range: N·(Cv1·Bp + Cv2·Bf + Cv3·Bk) + 1.
pub fn kv_subcritical(n: f64, cv: &CvCoefficients, bp: f64, bf: f64, bk: f64) -> f64 {
    n * (cv.cv1 * bp + cv.cv2 * bf + cv.cv3 * bk) + 1.0
}

/// Kv in the main resonance range: Cv1·Bp + Cv2·Bf + Cv4·Bk + 1.
pub fn kv_main_resonance(cv: &CvCoefficients, bp: f64, bf: f64, bk: f64) -> f64 {
    cv.cv1 * bp + cv.cv2 * bf + cv.cv4 * bk + 1.0
}

/// Kv in the supercritical range: Cv5·Bp + Cv6·Bf + Cv7 (independent of speed). With small
/// Bp, Bf (heavy load, accurate gears) this falls below 1 since Cv7 < 1; returned as computed.
pub fn kv_supercritical(cv: &CvCoefficients, bp: f64, bf: f64) -> f64 {
    cv.cv5 * bp + cv.cv6 * bf + cv.cv7
}

/// Kv in the intermediate range, linear in N between Kv(1.15) (main resonance formula) and
/// Kv(1.5) (supercritical formula).
pub fn kv_intermediate(n: f64, kv_at_1_15: f64, kv_at_1_5: f64) -> f64 {
    kv_at_1_5 + (kv_at_1_15 - kv_at_1_5) * (1.5 - n) / 0.35
}

/// Inputs to Method B for one operating point. Everything is given explicitly so that a
/// stiffness from elsewhere (the seed's, the FMU's) can be used instead of ISO's c′.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MethodBInput {
    /// Pinion teeth z1.
    pub z1: u32,
    /// Pinion speed n1, min⁻¹.
    pub pinion_speed_rpm: f64,
    /// Pitch-line velocity v, m/s (for the running-in limits).
    pub pitch_line_velocity_m_per_s: f64,
    /// Reduced mass per unit face width, kg/mm (see [`reduced_mass`]).
    pub reduced_mass_kg_per_mm: f64,
    /// Single stiffness c′, N/(mm·µm).
    pub single_stiffness_n_per_mm_um: f64,
    /// Mesh stiffness cγα, N/(mm·µm).
    pub mesh_stiffness_n_per_mm_um: f64,
    /// KA·Ft/b, N/mm.
    pub line_load_n_per_mm: f64,
    /// εγ.
    pub total_contact_ratio: f64,
    /// Base pitch deviation fpb (larger of pinion and wheel), µm.
    pub fpb_um: f64,
    /// Profile form deviation ffα (larger of pinion and wheel), µm.
    pub ffa_um: f64,
    /// Material for running-in.
    pub material: Material,
    /// Tip relief Ca, µm; `None` uses Cay from running-in.
    pub tip_relief_um: Option<f64>,
}

/// Method B result with every intermediate value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MethodB {
    /// The inputs used.
    pub input: MethodBInput,
    /// nE1, min⁻¹.
    pub resonance_speed_rpm: f64,
    /// N = n1/nE1.
    pub resonance_ratio: f64,
    /// NS.
    pub main_resonance_lower_limit: f64,
    /// Range N falls in.
    pub range: SpeedRange,
    /// Cv1…Cv7.
    pub cv: CvCoefficients,
    /// yp (running-in of fpb), µm.
    pub running_in_yp_um: f64,
    /// yf (running-in of ffα), µm.
    pub running_in_yf_um: f64,
    /// fpb,eff = fpb − yp, µm.
    pub fpb_eff_um: f64,
    /// ffα,eff = ffα − yf, µm.
    pub ffa_eff_um: f64,
    /// Ca used (given tip relief or Cay), µm.
    pub tip_relief_used_um: f64,
    /// True when `tip_relief_used_um` is Cay (no tip relief given).
    pub tip_relief_from_running_in: bool,
    /// Bp.
    pub bp: f64,
    /// Bf.
    pub bf: f64,
    /// Bk.
    pub bk: f64,
    /// Kv by the main-resonance formula at N = 1.15 (for the intermediate range).
    pub kv_at_n_1_15: f64,
    /// Kv by the supercritical formula (N ≥ 1.5).
    pub kv_at_n_1_5: f64,
    /// Kv at the operating point.
    pub kv: f64,
    /// True in the main resonance range, where ISO advises against operating and Method B's
    /// value is only indicative.
    pub in_main_resonance: bool,
}

/// ISO 6336-1:2006 Method B dynamic factor (clause 6). Errors for non-positive loads or
/// stiffness, εγ ≤ 1, or speed ≤ 0.
pub fn kv(input: &MethodBInput) -> Result<MethodB> {
    let w = check_positive("line load KA·Ft/b (N/mm)", input.line_load_n_per_mm)?;
    let c = check_positive("c′ (N/(mm·µm))", input.single_stiffness_n_per_mm_um)?;
    check_positive("pinion speed (min⁻¹)", input.pinion_speed_rpm)?;
    check_range("fpb (µm)", input.fpb_um, 0.0, 1e4)?;
    check_range("ffα (µm)", input.ffa_um, 0.0, 1e4)?;
    let ne1 = resonance_speed_rpm(
        input.z1,
        input.mesh_stiffness_n_per_mm_um,
        input.reduced_mass_kg_per_mm,
    )?;
    let n = input.pinion_speed_rpm / ne1;
    let ns = main_resonance_lower_limit_ns(w)?;
    let range = speed_range(n, ns);
    let cv = cv_coefficients(input.total_contact_ratio)?;
    let v = input.pitch_line_velocity_m_per_s;
    let yp = running_in_allowance_um(input.material, input.fpb_um, v)?;
    let yf = running_in_allowance_um(input.material, input.ffa_um, v)?;
    let (fpb_eff, ffa_eff) = (input.fpb_um - yp, input.ffa_um - yf);
    let (ca, from_running_in) = match input.tip_relief_um {
        Some(ca) => (check_range("tip relief Ca (µm)", ca, 0.0, 1e3)?, false),
        None => (
            running_in_tip_relief_cay_um(input.material.sigma_hlim_n_per_mm2())?,
            true,
        ),
    };
    let (bp, bf, bk) = (b_p(c, fpb_eff, w), b_f(c, ffa_eff, w), b_k(c, ca, w));
    let kv_115 = kv_main_resonance(&cv, bp, bf, bk);
    let kv_15 = kv_supercritical(&cv, bp, bf);
    let kv = match range {
        SpeedRange::Subcritical => kv_subcritical(n, &cv, bp, bf, bk),
        SpeedRange::MainResonance => kv_115,
        SpeedRange::Intermediate => kv_intermediate(n, kv_115, kv_15),
        SpeedRange::Supercritical => kv_15,
    };
    Ok(MethodB {
        input: *input,
        resonance_speed_rpm: ne1,
        resonance_ratio: n,
        main_resonance_lower_limit: ns,
        range,
        cv,
        running_in_yp_um: yp,
        running_in_yf_um: yf,
        fpb_eff_um: fpb_eff,
        ffa_eff_um: ffa_eff,
        tip_relief_used_um: ca,
        tip_relief_from_running_in: from_running_in,
        bp,
        bf,
        bk,
        kv_at_n_1_15: kv_115,
        kv_at_n_1_5: kv_15,
        kv,
        in_main_resonance: range == SpeedRange::MainResonance,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::close;

    const CASE: Material = Material::CaseHardenedOrNitrided {
        sigma_hlim_n_per_mm2: 1500.0,
    };
    const THROUGH: Material = Material::ThroughHardened {
        sigma_hlim_n_per_mm2: 700.0,
    };

    /// Spur 20/40 m 3 b 30 (geometry/stiffness tests): c′ 12.692575, cγα 18.739184, εγ 1.635186,
    /// grade 6: fpb = 8.5·cos 20° = 7.987387, ffα = 8.5; KA·Ft/b = 200 N/mm; case-hardened.
    fn spur(n1: f64) -> MethodBInput {
        MethodBInput {
            z1: 20,
            pinion_speed_rpm: n1,
            pitch_line_velocity_m_per_s: PI * 60.0 * n1 / 60_000.0,
            reduced_mass_kg_per_mm: 9.5365419e-3,
            single_stiffness_n_per_mm_um: 12.692575,
            mesh_stiffness_n_per_mm_um: 18.739184,
            line_load_n_per_mm: 200.0,
            total_contact_ratio: 1.635186,
            fpb_um: 7.987387,
            ffa_um: 8.5,
            material: CASE,
            tip_relief_um: None,
        }
    }

    #[test]
    fn spur_intermediates() {
        // m_red = (π/8)(59.25/56.381557)²·59.25² / (1/7.83e-6 + 1/(7.83e-6·2²))
        //       = 0.392699·1.104346·3510.5625 / (127713.9 + 31928.5) = 1522.43/159642.4 = 9.53654e-3
        let m = reduced_mass(59.25, 56.381557, 2.0, [7.83e-6; 2], [0.0; 2]).unwrap();
        close(m, 9.53654e-3, 1e-8);
        // nE1 = 30000/(π·20)·√(18.739184/9.5365419e-3) = 477.4648·44.32800 = 21165.15 min⁻¹
        close(
            resonance_speed_rpm(20, 18.739184, 9.5365419e-3).unwrap(),
            21165.15,
            0.05,
        );
        // Cay = (1500/97 − 18.45)²/18 + 1.5 = (15.463918 − 18.45)²/18 + 1.5 = 8.916686/18 + 1.5 = 1.995372
        close(
            running_in_tip_relief_cay_um(1500.0).unwrap(),
            1.995372,
            1e-6,
        );
        let r = kv(&spur(12_000.0)).unwrap();
        // yp = 0.075·7.987387 = 0.599054; yf = 0.075·8.5 = 0.6375
        close(r.running_in_yp_um, 0.599054, 1e-6);
        close(r.running_in_yf_um, 0.6375, 1e-12);
        // Bp = 12.692575·(7.987387 − 0.599054)/200 = 0.468885; Bf = 12.692575·7.8625/200 = 0.498977;
        // Bk = |1 − 12.692575·1.995372/200| = 0.873368
        close(r.bp, 0.468885, 1e-6);
        close(r.bf, 0.498977, 1e-6);
        close(r.bk, 0.873368, 1e-6);
        // εγ ≤ 1.5…2.5: Cv7 = 0.125·sin(π(1.635186 − 2)) + 0.875 = 0.125·(−0.911163) + 0.875 = 0.761105
        close(r.cv.cv7, 0.761105, 1e-6);
        close(r.main_resonance_lower_limit, 0.85, 0.0);
    }

    #[test]
    fn spur_each_range() {
        // Kv(1.15) = 0.32·0.468885 + 0.34·0.498977 + 0.90·0.873368 + 1 = 2.105726
        // Kv(1.5)  = 0.47·0.468885 + 0.47·0.498977 + 0.761105 = 1.216000
        // 12000: N = 12000/21165.15 = 0.566970 → 1 + 0.566970·(0.150043 + 0.169652 + 0.200875)
        //        = 1 + 0.566970·0.520570 = 1.295148
        let r = kv(&spur(12_000.0)).unwrap();
        assert_eq!(r.range, SpeedRange::Subcritical);
        close(r.resonance_ratio, 0.566970, 1e-6);
        close(r.kv, 1.295148, 1e-5);
        // 20000: N = 0.944950 → main resonance, Kv = 2.105726
        let r = kv(&spur(20_000.0)).unwrap();
        assert_eq!(r.range, SpeedRange::MainResonance);
        assert!(r.in_main_resonance);
        close(r.kv, 2.105726, 1e-5);
        // 27000: N = 1.275682 → 1.216000 + (2.105726 − 1.216000)(1.5 − 1.275682)/0.35 = 1.786233
        let r = kv(&spur(27_000.0)).unwrap();
        assert_eq!(r.range, SpeedRange::Intermediate);
        close(r.kv, 1.786233, 1e-5);
        // 35000: N = 1.653662 → supercritical, Kv = 1.216000
        let r = kv(&spur(35_000.0)).unwrap();
        assert_eq!(r.range, SpeedRange::Supercritical);
        close(r.kv, 1.216000, 1e-5);
    }

    /// Helical 19/58 mn 4 β 15° (εγ = 2.360027 > 2): c′ 13.188710, cγα 18.492360, grade 7:
    /// fpb = 13·cos 20.646896° = 12.165026, ffα = 15; through-hardened σHlim 700; Ca = 20 µm;
    /// 300 N/mm; m_red = 2.0237115e-2 kg/mm (dm1 79.280990, db1 73.627407, u = 58/19).
    #[test]
    fn helical_worked_example() {
        let m = reduced_mass(79.280990, 73.627407, 58.0 / 19.0, [7.83e-6; 2], [0.0; 2]);
        close(m.unwrap(), 2.0237115e-2, 1e-8);
        let input = |n1: f64| MethodBInput {
            z1: 19,
            pinion_speed_rpm: n1,
            pitch_line_velocity_m_per_s: PI * 78.680990 * n1 / 60_000.0,
            reduced_mass_kg_per_mm: 2.0237115e-2,
            single_stiffness_n_per_mm_um: 13.188710,
            mesh_stiffness_n_per_mm_um: 18.492360,
            line_load_n_per_mm: 300.0,
            total_contact_ratio: 2.360027,
            fpb_um: 12.165026,
            ffa_um: 15.0,
            material: THROUGH,
            tip_relief_um: Some(20.0),
        };
        let r = kv(&input(3000.0)).unwrap();
        // εγ > 2: Cv2 = 0.57/2.060027 = 0.276695; Cv3 = 0.096/0.800027 = 0.119996;
        // Cv4 = (0.57 − 0.118001)/0.920027 = 0.491288; Cv6 = 0.12/0.620027 = 0.193540;
        // Cv7 = 0.125·sin(0.360027π) + 0.875 = 0.125·0.904864 + 0.875 = 0.988108
        close(r.cv.cv2, 0.276695, 1e-6);
        close(r.cv.cv3, 0.119996, 1e-6);
        close(r.cv.cv4, 0.491288, 1e-6);
        close(r.cv.cv6, 0.193540, 1e-6);
        close(r.cv.cv7, 0.988108, 1e-6);
        // v = 12.36 m/s > 10 → cap 6400/700 = 9.142857, not reached:
        // yp = 160/700·12.165026 = 2.780577; yf = 160/700·15 = 3.428571
        close(r.running_in_yp_um, 2.780577, 1e-6);
        close(r.running_in_yf_um, 3.428571, 1e-6);
        // Bp = 13.18871·9.384449/300 = 0.412563; Bf = 13.18871·11.571429/300 = 0.508707;
        // Bk = |1 − 13.18871·20/300| = 0.120753
        close(r.bp, 0.412563, 1e-6);
        close(r.bf, 0.508707, 1e-6);
        close(r.bk, 0.120753, 1e-6);
        // nE1 = 30000/(19π)·√(18.49236/0.020237115) = 502.5945·30.22868 = 15192.86;
        // N = 3000/15192.86 = 0.197461 → 1 + 0.197461(0.132020 + 0.140756 + 0.014490) = 1.056724
        close(r.resonance_speed_rpm, 15192.86, 0.05);
        assert_eq!(r.range, SpeedRange::Subcritical);
        close(r.kv, 1.056724, 1e-5);
        // 25000: N = 1.645509, Kv = 0.47·0.412563 + 0.193540·0.508707 + 0.988108 = 1.280468
        let r = kv(&input(25_000.0)).unwrap();
        assert_eq!(r.range, SpeedRange::Supercritical);
        close(r.kv, 1.280468, 1e-5);
    }

    #[test]
    fn running_in_limits_and_low_load_ns() {
        // Through-hardened, σHlim 700, f = 50 µm: 160/700·50 = 11.43 µm uncapped at 4 m/s,
        // 12800/700 = 18.29 (not binding) at 8 m/s, 6400/700 = 9.142857 above 10 m/s.
        close(
            running_in_allowance_um(THROUGH, 50.0, 4.0).unwrap(),
            11.428571,
            1e-6,
        );
        close(
            running_in_allowance_um(THROUGH, 50.0, 8.0).unwrap(),
            11.428571,
            1e-6,
        );
        close(
            running_in_allowance_um(THROUGH, 50.0, 20.0).unwrap(),
            9.142857,
            1e-6,
        );
        close(
            running_in_allowance_um(THROUGH, 100.0, 8.0).unwrap(),
            18.285714,
            1e-6,
        );
        // Case-hardened: 0.075·50 = 3.75 → capped at 3 µm.
        close(running_in_allowance_um(CASE, 50.0, 20.0).unwrap(), 3.0, 0.0);
        // NS at 25 N/mm: 0.5 + 0.35·√0.25 = 0.675
        close(main_resonance_lower_limit_ns(25.0).unwrap(), 0.675, 1e-12);
    }

    #[test]
    fn validity() {
        let mut i = spur(12_000.0);
        i.total_contact_ratio = 1.0;
        assert!(kv(&i).is_err());
        let mut i = spur(12_000.0);
        i.line_load_n_per_mm = 0.0;
        assert!(kv(&i).is_err());
        let mut i = spur(12_000.0);
        i.pinion_speed_rpm = -1.0;
        assert!(kv(&i).is_err());
        assert!(reduced_mass(59.25, 56.38, 2.0, [7.83e-6; 2], [1.0, 0.0]).is_err());
    }
}
