//! The variable table of GearMesh.fmu: nonlinear spur gear-mesh dynamics.
//!
//! Sign conventions: both gears rotate positively in the sense in which the pinion drives the
//! gear (φ2 = φ1·rb1/rb2 for rigid teeth, though the gears physically counter-rotate). The
//! relative displacement along the line of action is δ = rb1·φ1 − rb2·φ2; the dynamic
//! transmission error is x = δ − e(ψ), positive when the drive flanks are pressed together.
//! `tau1` drives the pinion (positive accelerates it), `tau2` loads the gear (positive
//! decelerates it). The mesh force F is positive on the drive flank.
//!
//! The parameters are declared by the model (`gearmesh_model::parameters`: name, type, unit,
//! default, limits, description); this table declares the inputs and outputs and places each
//! parameter among them, which fixes its value reference.

use crate::units;
use crate::{Capabilities, DefaultExperiment, ModelInfo, Unit, VarDef, VariableTable};
use gearmesh_model::limits::MAX_PAIRS_IN_CONTACT;
use gearmesh_model::parameters::{self as p, Parameter, Value};

/// The model's limits (defined in `gearmesh_model::limits`), re-exported for the table's users.
pub use gearmesh_model::limits::{
    MAX_HARMONICS, MAX_PAIR_SAMPLES, MAX_PITCH_TEETH, PATH_EXTENSION_MAX,
};

/// A parameter declared by the model (`gearmesh_model::parameters`) as an FMI variable: fixed,
/// its default the exact start value. The table only places it (its value reference).
const fn param(p: Parameter) -> VarDef {
    let def = match p.start {
        Value::Real(x) => VarDef::real(p.name, p.description).start(x),
        Value::Integer(n) => VarDef::integer(p.name, p.description).start_int(n),
        Value::Boolean(b) => VarDef::boolean(p.name, p.description).start_bool(b),
    };
    VarDef {
        unit: p.unit,
        min: p.min,
        max: p.max,
        count: p.count,
        sized_by: p.sized_by,
        ..def.parameter()
    }
}

const UNITS: &[Unit] = &[
    units::RAD,
    units::RAD_PER_S,
    units::S,
    units::M,
    units::M_PER_S,
    units::N,
    units::N_M,
    units::N_PER_M,
    units::N_S_PER_M,
    units::KG,
    units::KG_M2,
    units::N_M_PER_RAD,
    units::N_M_S_PER_RAD,
];

crate::variables! {
    // ---- inputs ----
    /// N·m
    TAU1 = VarDef::real("tau1", "Pinion shaft torque, driving: positive accelerates the pinion")
        .input().unit("N.m").start(0.0);
    /// N·m
    TAU2 = VarDef::real("tau2", "Gear shaft torque, load: positive decelerates the gear")
        .input().unit("N.m").start(0.0);

    // ---- outputs ----
    /// rad
    PHI1 = VarDef::real("phi1", "Pinion rotation angle").output().unit("rad");
    /// rad/s
    W1 = VarDef::real("w1", "Pinion angular speed").output().unit("rad/s");
    /// rad
    PHI2 = VarDef::real("phi2", "Gear rotation angle (positive in the driven sense)").output().unit("rad");
    /// rad/s
    W2 = VarDef::real("w2", "Gear angular speed (positive in the driven sense)").output().unit("rad/s");
    /// N
    MESH_FORCE = VarDef::real("mesh_force", "Mesh force along the line of action, k(psi)*g(x) + c*dx/dt; positive on the drive flank")
        .output().unit("N");
    /// m
    DTE = VarDef::real("dte", "Dynamic transmission error x = rb1*phi1 - rb2*phi2 - e(psi)").output().unit("m");
    /// m/s
    DTE_RATE = VarDef::real("dte_rate", "Rate of the dynamic transmission error dx/dt").output().unit("m/s");
    /// N/m
    MESH_STIFFNESS = VarDef::real("mesh_stiffness", "Mesh stiffness k(psi) at the current mesh phase").output().unit("N/m");
    /// m
    TE = VarDef::real("te", "Static transmission error e(psi) incl. runout and pitch deviations").output().unit("m");
    /// rad
    MESH_PHASE = VarDef::real("mesh_phase", "Mesh phase psi = z1*phi1").output().unit("rad");
    /// N
    MESH_FORCE_MAX = VarDef::real("mesh_force_max", "Maximum mesh force within the last communication step").output().unit("N");
    /// N
    MESH_FORCE_MIN = VarDef::real("mesh_force_min", "Minimum mesh force within the last communication step").output().unit("N");
    /// N
    MESH_FORCE_MEAN = VarDef::real("mesh_force_mean", "Time-averaged mesh force over the last communication step").output().unit("N");
    /// m
    DTE_MAX = VarDef::real("dte_max", "Maximum dynamic transmission error within the last communication step").output().unit("m");
    /// m
    DTE_MIN = VarDef::real("dte_min", "Minimum dynamic transmission error within the last communication step").output().unit("m");
    /// s
    TIME_SEPARATED = VarDef::real("time_separated", "Time spent with the teeth separated (|x| <= b) within the last communication step").output().unit("s");
    /// s
    TIME_BACK_CONTACT = VarDef::real("time_back_contact", "Time spent in back-flank contact (x < -b) within the last communication step").output().unit("s");
    /// 1 drive flank, 0 separated, −1 back flank.
    CONTACT_STATE = VarDef::integer("contact_state", "Contact state at the end of the step: 1 drive flank, 0 separated, -1 back flank")
        .output();
    /// count
    CONTACT_LOSSES = VarDef::integer("contact_losses", "Number of drive-flank separations within the last communication step").output();
    /// count
    BACK_IMPACTS = VarDef::integer("back_impacts", "Number of back-flank impacts within the last communication step").output();
    /// count
    SUBSTEPS = VarDef::integer("substeps", "Number of internal integration steps taken in the last communication step").output();

    // ---- parameters: gears ----
    /// kg·m²
    J1 = param(p::J1);
    /// kg·m²
    J2 = param(p::J2);
    /// m
    RB1 = param(p::RB1);
    /// m
    RB2 = param(p::RB2);
    /// teeth
    Z1 = param(p::Z1);
    /// teeth
    Z2 = param(p::Z2);

    // ---- parameters: mesh stiffness k(psi) = k_mean + sum k_cos[n] cos(n psi) + k_sin[n] sin(n psi) ----
    /// N/m
    K_MEAN = param(p::K_MEAN);
    /// count
    K_HARMONICS = param(p::K_HARMONICS);
    /// N/m
    K_COS = param(p::K_COS);
    /// N/m
    K_SIN = param(p::K_SIN);

    // ---- parameters: static transmission error e(psi) ----
    /// count
    TE_HARMONICS = param(p::TE_HARMONICS);
    /// m
    TE_COS = param(p::TE_COS);
    /// m
    TE_SIN = param(p::TE_SIN);
    /// m
    RUNOUT1_AMPLITUDE = param(p::RUNOUT1_AMPLITUDE);
    /// rad
    RUNOUT1_PHASE = param(p::RUNOUT1_PHASE);
    /// m
    RUNOUT2_AMPLITUDE = param(p::RUNOUT2_AMPLITUDE);
    /// rad
    RUNOUT2_PHASE = param(p::RUNOUT2_PHASE);
    /// teeth
    PITCH_TEETH = param(p::PITCH_TEETH);
    /// m
    PITCH_DEV = param(p::PITCH_DEV);
    /// teeth
    GEAR_PITCH_TEETH = param(p::GEAR_PITCH_TEETH);
    /// m
    GEAR_PITCH_DEV = param(p::GEAR_PITCH_DEV);

    // ---- parameters: the tooth-pair-resolved mesh law (optional) ----
    /// flag
    PAIR_LAW = param(p::PAIR_LAW);
    /// 1
    PAIR_CONTACT_RATIO = param(p::PAIR_CONTACT_RATIO);
    /// count
    PAIR_K_SAMPLES = param(p::PAIR_K_SAMPLES);
    /// N/m
    PAIR_K = param(p::PAIR_K);
    /// count
    RELIEF_SAMPLES = param(p::RELIEF_SAMPLES);
    /// m
    RELIEF = param(p::RELIEF);
    /// 1 (mesh cycles)
    PAIR_ENTRY_EXTENSION = param(p::PAIR_ENTRY_EXTENSION);
    /// 1 (mesh cycles)
    PAIR_EXIT_EXTENSION = param(p::PAIR_EXIT_EXTENSION);
    /// m
    FACE_MISMATCH = param(p::FACE_MISMATCH);
    /// flag
    IMPACT_LAW = param(p::IMPACT_LAW);
    /// N/m^impact_exponent
    IMPACT_STIFFNESS = param(p::IMPACT_STIFFNESS);
    /// 1
    IMPACT_EXPONENT = param(p::IMPACT_EXPONENT);
    /// N·s/m
    IMPACT_DAMPING = param(p::IMPACT_DAMPING);
    /// m
    IMPACT_DEPTH = param(p::IMPACT_DEPTH);
    /// m
    IMPACT_PENETRATION_MAX = param(p::IMPACT_PENETRATION_MAX);

    // ---- parameters: backlash and damping ----
    /// m
    BACKLASH_HALF = param(p::BACKLASH_HALF);
    /// 1
    DAMPING_RATIO = param(p::DAMPING_RATIO);
    /// N·s/m
    MESH_DAMPING = param(p::MESH_DAMPING);
    /// flag
    USE_DAMPING_RATIO = param(p::USE_DAMPING_RATIO);
    /// flag
    DAMPING_IN_BACKLASH = param(p::DAMPING_IN_BACKLASH);

    // ---- parameters: initial state ----
    /// rad
    PHI1_START = param(p::PHI1_START);
    /// rad/s
    W1_START = param(p::W1_START);
    /// rad
    PHI2_START = param(p::PHI2_START);
    /// rad/s
    W2_START = param(p::W2_START);
    /// flag
    START_IN_EQUILIBRIUM = param(p::START_IN_EQUILIBRIUM);

    // ---- parameters: internal integration ----
    /// 1
    STEP_FRACTION_MESH = param(p::STEP_FRACTION_MESH);
    /// 1
    STEP_FRACTION_NATURAL = param(p::STEP_FRACTION_NATURAL);
    /// count
    MAX_SUBSTEPS = param(p::MAX_SUBSTEPS);

    // ---- port shafts (optional), integrated with the pair ----
    /// N·m/rad
    SHAFT1_STIFFNESS = param(p::SHAFT1_STIFFNESS);
    /// N·m·s/rad
    SHAFT1_DAMPING = param(p::SHAFT1_DAMPING);
    /// N·m/rad
    SHAFT2_STIFFNESS = param(p::SHAFT2_STIFFNESS);
    /// N·m·s/rad
    SHAFT2_DAMPING = param(p::SHAFT2_DAMPING);
    /// rad
    PHI1_DRIVE = VarDef::real("phi1_drive", "Angle of the drive end of the pinion's shaft (a motor), positive in the driven sense")
        .input().unit("rad").start(0.0);
    /// rad/s
    W1_DRIVE = VarDef::real("w1_drive", "Speed of the drive end of the pinion's shaft").input().unit("rad/s").start(0.0);
    /// rad
    PHI2_LOAD = VarDef::real("phi2_load", "Angle of the load end of the gear's shaft (a load, the next stage's pinion), positive in the driven sense")
        .input().unit("rad").start(0.0);
    /// rad/s
    W2_LOAD = VarDef::real("w2_load", "Speed of the load end of the gear's shaft").input().unit("rad/s").start(0.0);
    /// N·m
    SHAFT1_TORQUE = VarDef::real("shaft1_torque", "Torque the pinion's shaft delivers to the pinion (its reaction on the drive); 0 without a shaft")
        .output().unit("N.m").depends_on(&["phi1_drive", "w1_drive"]);
    /// N·m
    SHAFT2_TORQUE = VarDef::real("shaft2_torque", "Torque the gear delivers into its shaft (to the load or the next stage); 0 without a shaft")
        .output().unit("N.m").depends_on(&["phi2_load", "w2_load"]);

    // ---- outputs of the tooth-pair law (0 with the lumped law) ----
    /// count
    PAIRS_ON_PATH = VarDef::integer("pairs_on_path", "Tooth pairs on the path of contact at the end of the step (pair law; 0 with the lumped law)").output();
    /// 1 (mesh cycles)
    PAIR_SIGMA = VarDef::real("pair_sigma", "Roll position of each pair on the path, in mesh cycles since it entered contact; element 1 the pair that entered last (pair law; 0 where no pair)")
        .output().array(MAX_PAIRS_IN_CONTACT as u32);
    /// N
    PAIR_FORCE = VarDef::real("pair_force", "Drive-flank force each pair on the path carries, in the order of pair_sigma (pair law; 0 where no pair or unloaded)")
        .output().unit("N").array(MAX_PAIRS_IN_CONTACT as u32);

    // ---- lateral degrees of freedom on bearings, flank friction, helical axial force ----
    /// flag
    LATERAL = param(p::LATERAL);
    /// kg
    M1 = param(p::M1);
    /// kg
    M2 = param(p::M2);
    /// N/m
    BEARING1_KX = param(p::BEARING1_KX);
    /// N/m
    BEARING1_KY = param(p::BEARING1_KY);
    /// N·s/m
    BEARING1_CX = param(p::BEARING1_CX);
    /// N·s/m
    BEARING1_CY = param(p::BEARING1_CY);
    /// N/m
    BEARING2_KX = param(p::BEARING2_KX);
    /// N/m
    BEARING2_KY = param(p::BEARING2_KY);
    /// N·s/m
    BEARING2_CX = param(p::BEARING2_CX);
    /// N·s/m
    BEARING2_CY = param(p::BEARING2_CY);
    /// m
    X1_SUPPORT = VarDef::real("x1_support", "Displacement of the pinion bearing's support (housing or shaft) across the line of action; 0: fixed").input().unit("m").start(0.0);
    /// m
    Y1_SUPPORT = VarDef::real("y1_support", "Displacement of the pinion bearing's support along the line of action").input().unit("m").start(0.0);
    /// m
    X2_SUPPORT = VarDef::real("x2_support", "Displacement of the gear bearing's support across the line of action").input().unit("m").start(0.0);
    /// m
    Y2_SUPPORT = VarDef::real("y2_support", "Displacement of the gear bearing's support along the line of action").input().unit("m").start(0.0);
    /// m
    X1 = VarDef::real("x1", "Pinion centre across the line of action (lateral; 0 with rigid bearings)").output().unit("m");
    /// m
    Y1 = VarDef::real("y1", "Pinion centre along the line of action (the drive-flank force pushes it to -y)").output().unit("m");
    /// m
    X2 = VarDef::real("x2", "Gear centre across the line of action").output().unit("m");
    /// m
    Y2 = VarDef::real("y2", "Gear centre along the line of action (the drive-flank force pushes it to +y)").output().unit("m");
    /// N
    BEARING1_FORCE_X = VarDef::real("bearing1_force_x", "Force the pinion exerts on its bearing across the line of action, kx*(x1 - x1_support) + cx*(dx1/dt - its rate)")
        .output().unit("N").depends_on(&["x1_support"]);
    /// N
    BEARING1_FORCE_Y = VarDef::real("bearing1_force_y", "Force the pinion exerts on its bearing along the line of action")
        .output().unit("N").depends_on(&["y1_support"]);
    /// N
    BEARING2_FORCE_X = VarDef::real("bearing2_force_x", "Force the gear exerts on its bearing across the line of action")
        .output().unit("N").depends_on(&["x2_support"]);
    /// N
    BEARING2_FORCE_Y = VarDef::real("bearing2_force_y", "Force the gear exerts on its bearing along the line of action")
        .output().unit("N").depends_on(&["y2_support"]);
    /// 1
    FRICTION_COEFFICIENT = param(p::FRICTION_COEFFICIENT);
    /// 1 (mesh cycles)
    PITCH_POINT_CYCLES = param(p::PITCH_POINT_CYCLES);
    /// rad
    PRESSURE_ANGLE_OPERATING = param(p::PRESSURE_ANGLE_OPERATING);
    /// N
    FRICTION_FORCE = VarDef::real("friction_force", "Flank friction force on the gear across the line of action (+x; the pinion carries its reaction)").output().unit("N");
    /// rad
    HELIX_ANGLE_BASE = param(p::HELIX_ANGLE_BASE);
    /// N
    AXIAL_FORCE = VarDef::real("axial_force", "Axial mesh force of a helical pair, mesh_force*tan(helix_angle_base); 0 for spur").output().unit("N");

    // ---- per-tooth profile deviations (the pair law) ----
    /// m
    PROFILE_SLOPE_DEV = param(p::PROFILE_SLOPE_DEV);
    /// m
    GEAR_PROFILE_SLOPE_DEV = param(p::GEAR_PROFILE_SLOPE_DEV);
}

/// The complete declaration of GearMesh.fmu.
pub const TABLE: VariableTable = VariableTable {
    info: ModelInfo {
        model_name: "GearMesh",
        model_identifier: "GearMesh",
        description: "Nonlinear spur gear-mesh dynamics: time-varying mesh stiffness, backlash and static transmission error with manufacturing errors",
        author: "GearMesh developers",
        version: env!("CARGO_PKG_VERSION"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 0.01,
            step_size: 1.0e-4,
        },
        capabilities: Capabilities::SLAVE_LAYER,
        log_categories: crate::SLAVE_LOG_CATEGORIES,
        units: UNITS,
    },
    vars: VARIABLES,
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_follow_declaration_order() {
        assert_eq!(TAU1.vr, 0);
        assert_eq!(TAU2.vr, 1);
        assert_eq!(K_SIN.vr, K_COS.vr + MAX_HARMONICS);
        assert_eq!(TABLE.vr_by_name("k_cos[3]"), Some(K_COS.element(2)));
        assert_eq!(
            TABLE.lookup(PITCH_DEV.element(5)).map(|(d, i)| (d.name, i)),
            Some(("pitch_dev", 5))
        );
    }

    /// The descriptions that quote a limit quote the one in `gearmesh_model::limits`.
    #[test]
    fn descriptions_quote_the_limits() {
        for var in [K_HARMONICS, TE_HARMONICS] {
            let d = VARIABLES[var.index].description;
            assert!(d.ends_with(&format!("(0..{MAX_HARMONICS})")), "{d}");
        }
        assert_eq!(K_COS.count, MAX_HARMONICS);
        assert_eq!(PITCH_DEV.count, MAX_PITCH_TEETH);
    }

    /// Every parameter the model declares (whose names its errors carry) is a variable of
    /// this table, and every parameter of the table is one the model declares.
    #[test]
    fn parameter_error_names_are_variables() {
        for name in p::ALL.iter().map(|d| d.name) {
            assert!(VARIABLES.iter().any(|d| d.name == name), "{name}");
        }
        for def in VARIABLES
            .iter()
            .filter(|d| d.causality == crate::Causality::Parameter)
        {
            assert!(p::ALL.iter().any(|d| d.name == def.name), "{}", def.name);
        }
    }

    #[test]
    fn xml_is_written_and_lists_every_output() {
        let xml = crate::write_model_description(&TABLE).unwrap();
        assert!(xml.contains("fmiVersion=\"2.0\""));
        assert!(xml.contains("name=\"k_cos[32]\""));
        let outputs: u32 = VARIABLES
            .iter()
            .filter(|v| v.causality == crate::Causality::Output)
            .map(|v| v.count)
            .sum();
        let section = xml
            .split("<Outputs>")
            .nth(1)
            .unwrap()
            .split("</Outputs>")
            .next()
            .unwrap();
        assert_eq!(section.matches("<Unknown").count(), outputs as usize);
    }

    #[test]
    fn guid_changes_with_the_table() {
        let a = crate::guid_of(&TABLE);
        let mut vars = VARIABLES.to_vec();
        vars[0].description = "changed";
        let changed = VariableTable {
            info: TABLE.info,
            vars: Box::leak(vars.into_boxed_slice()),
        };
        assert_ne!(a, crate::guid_of(&changed));
        assert_eq!(a.len(), 38);
    }
}
