//! The FMU's variables read into the model's plain inputs (checked by `Params::new`).

use fmi2_slave::Store;
use gearmesh_model::{ParamsInput, Start};
use model_description::gearmesh as v;
use model_description::VarRef;

fn array(store: &Store, var: VarRef) -> Vec<f64> {
    (0..var.count).map(|i| store.real_at(var, i)).collect()
}

/// Every parameter as the importer set it.
pub fn params_input(store: &Store) -> ParamsInput {
    ParamsInput {
        j1_kg_m2: store.real(v::J1),
        j2_kg_m2: store.real(v::J2),
        rb1_m: store.real(v::RB1),
        rb2_m: store.real(v::RB2),
        z1: store.integer(v::Z1),
        z2: store.integer(v::Z2),
        k_mean_n_per_m: store.real(v::K_MEAN),
        k_harmonics: store.integer(v::K_HARMONICS),
        k_cos_n_per_m: array(store, v::K_COS),
        k_sin_n_per_m: array(store, v::K_SIN),
        te_harmonics: store.integer(v::TE_HARMONICS),
        te_cos_m: array(store, v::TE_COS),
        te_sin_m: array(store, v::TE_SIN),
        runout1_amplitude_m: store.real(v::RUNOUT1_AMPLITUDE),
        runout1_phase_rad: store.real(v::RUNOUT1_PHASE),
        runout2_amplitude_m: store.real(v::RUNOUT2_AMPLITUDE),
        runout2_phase_rad: store.real(v::RUNOUT2_PHASE),
        pitch_dev_m: array(store, v::PITCH_DEV),
        backlash_half_m: store.real(v::BACKLASH_HALF),
        damping_ratio: store.real(v::DAMPING_RATIO),
        mesh_damping_n_s_per_m: store.real(v::MESH_DAMPING),
        use_damping_ratio: store.boolean(v::USE_DAMPING_RATIO),
        damping_in_backlash: store.boolean(v::DAMPING_IN_BACKLASH),
        step_fraction_mesh: store.real(v::STEP_FRACTION_MESH),
        step_fraction_natural: store.real(v::STEP_FRACTION_NATURAL),
        max_substeps: store.integer(v::MAX_SUBSTEPS),
    }
}

/// The start conditions.
pub fn start(store: &Store) -> Start {
    Start {
        phi1_rad: store.real(v::PHI1_START),
        w1_rad_s: store.real(v::W1_START),
        phi2_rad: store.real(v::PHI2_START),
        w2_rad_s: store.real(v::W2_START),
        in_equilibrium: store.boolean(v::START_IN_EQUILIBRIUM),
    }
}
