use crate::geometry::{FaceWidth, GearPair};
use crate::iso1328::ToleranceSet;
use crate::iso6336::method_b::{self, MethodBInput};
use crate::iso6336::{stiffness, Material, STEEL_DENSITY_KG_PER_MM3};

#[test]
fn explore() {
    for (z1, z2, n1, b) in [
        (13u32, 16u32, 14788.0, [4.0, 3.0]),
        (26, 32, 42000.0, [6.0, 3.0]),
        (20, 26, 54600.0, [4.0, 3.0]),
    ] {
        let p = GearPair::new(z1, z2, 1.5, 25.0, FaceWidth::PerGear(b)).unwrap();
        let g = p.geometry().unwrap();
        let s = stiffness::single_stiffness(&p, &g, 1000.0).unwrap();
        let cg = stiffness::mesh_stiffness_gamma_alpha(
            s.c_prime_n_per_mm_um,
            g.contact_ratio_transverse,
        )
        .unwrap();
        let m = method_b::reduced_mass(
            g.pinion.mean_diameter_mm,
            g.pinion.base_diameter_mm,
            g.gear_ratio,
            [STEEL_DENSITY_KG_PER_MM3; 2],
            [0.0; 2],
        )
        .unwrap();
        let ne = method_b::resonance_speed_rpm(z1, cg, m).unwrap();
        let t1 = ToleranceSet::new(
            5,
            1.5,
            g.pinion.reference_diameter_mm,
            b[0],
            g.transverse_pressure_angle_deg,
        )
        .unwrap();
        let t2 = ToleranceSet::new(
            5,
            1.5,
            g.wheel.reference_diameter_mm,
            b[1],
            g.transverse_pressure_angle_deg,
        )
        .unwrap();
        println!(
            "z {z1}/{z2}: ea {:.4} c' {:.3} cga {:.3} mred {:.4e} nE1 {:.0} N {:.4} v {:.2}",
            g.contact_ratio_transverse,
            s.c_prime_n_per_mm_um,
            cg,
            m,
            ne,
            n1 / ne,
            g.pitch_line_velocity_m_per_s(n1)
        );
        println!("  tol1 {:?}\n  tol2 {:?}", t1, t2);
        for w in [10.0, 15.0, 20.0, 22.0, 25.0, 30.0, 50.0, 100.0, 200.0] {
            for mat in [
                Material::CaseHardenedOrNitrided {
                    sigma_hlim_n_per_mm2: 1500.0,
                },
                Material::ThroughHardened {
                    sigma_hlim_n_per_mm2: 700.0,
                },
            ] {
                let r = method_b::kv(&MethodBInput {
                    z1,
                    pinion_speed_rpm: n1,
                    pitch_line_velocity_m_per_s: g.pitch_line_velocity_m_per_s(n1),
                    reduced_mass_kg_per_mm: m,
                    single_stiffness_n_per_mm_um: s.c_prime_n_per_mm_um,
                    mesh_stiffness_n_per_mm_um: cg,
                    line_load_n_per_mm: w,
                    total_contact_ratio: g.contact_ratio_total,
                    fpb_um: t1.base_pitch_fpb_um.max(t2.base_pitch_fpb_um),
                    ffa_um: t1.profile_form_ff_alpha_um.max(t2.profile_form_ff_alpha_um),
                    material: mat,
                    tip_relief_um: None,
                })
                .unwrap();
                println!(
                    "  w {w} {:?}: N {:.3} {:?} Kv {:.4} bp {:.3} bf {:.3} bk {:.3}",
                    mat, r.resonance_ratio, r.range, r.kv, r.bp, r.bf, r.bk
                );
            }
        }
    }
}
