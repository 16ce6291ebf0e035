use super::*;
use crate::geometry::FaceWidth;

fn aviation_no3() -> StiffnessSpec {
    let pair = GearPair::new(20, 26, 1.5, 25.0, FaceWidth::PerGear([4.0, 3.0])).unwrap();
    StiffnessSpec::steel(pair)
}

fn industrial_30_70() -> StiffnessSpec {
    StiffnessSpec::steel(GearPair::new(30, 70, 3.0, 20.0, FaceWidth::Same(50.0)).unwrap())
}

#[test]
fn explore() {
    for spec in [aviation_no3(), industrial_30_70()] {
        let f = mesh_stiffness_fourier(&spec, 32).unwrap();
        let c = single_pair_curve(&spec, 11).unwrap();
        let b = spec.pair.face_width_mm.effective_mm();
        println!(
            "eps {:.4} mean {:.4e} N/m = {:.3} N/(mm um), p2p {:.3e}, rms {:.3e}",
            c.contact_ratio,
            f.k_mean_n_per_m,
            f.k_mean_n_per_m / b / 1e6,
            f.peak_to_peak_n_per_m,
            f.fit_rms_n_per_m
        );
        for p in &c.points {
            println!(
                "s {:.3} mm k {:.3} N/(mm um) h {:.3e} p[b {:.3e} s {:.3e} a {:.3e} f {:.3e}] g[b {:.3e} s {:.3e} a {:.3e} f {:.3e}]",
                p.s_m * 1e3, p.k_n_per_m / b / 1e6, p.hertz_m_per_n,
                p.pinion.bending_m_per_n, p.pinion.shear_m_per_n, p.pinion.axial_m_per_n, p.pinion.fillet_m_per_n,
                p.gear.bending_m_per_n, p.gear.shear_m_per_n, p.gear.axial_m_per_n, p.gear.fillet_m_per_n
            );
        }
    }
}
