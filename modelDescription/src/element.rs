//! The variable table of Element.fmu: one torsional drivetrain element of `gear-drivetrain`
//! (a speed-source motor, a PI speed-controlled motor, a shaft, a load inertia or a torque
//! source), chosen by the parameter `element`, so that a system plan's in-process elements
//! can run as FMUs in any tool (the .ssp/OSP files, fmpy) with the same equations.
//!
//! Sign conventions are GearMesh's: angles positive in the driven sense; a shaft carries
//! `torque` from side a to side b.

use crate::units;
use crate::{Capabilities, DefaultExperiment, ModelInfo, Unit, VarDef, VariableTable};

/// `element`: a motor whose speed is the STEP ramp; outputs `phi`, `w`.
pub const SPEED_SOURCE: i32 = 0;
/// `element`: a motor of `inertia` under PI control towards the STEP ramp; input `torque_in`
/// (the torque its shaft takes), outputs `phi`, `w`, `command`.
pub const PI_MOTOR: i32 = 1;
/// `element`: a shaft of `stiffness`, `damping`; inputs `phi_a`, `w_a`, `phi_b`, `w_b`,
/// output `torque` (from a to b).
pub const SHAFT: i32 = 2;
/// `element`: an inertia driven by `torque_in` against its load law; outputs `phi`, `w`,
/// `torque` (the load torque).
pub const INERTIA: i32 = 3;
/// `element`: a torque from the load law of time and of `speed_in`; output `torque`.
pub const TORQUE_SOURCE: i32 = 4;

/// `load_kind`: constant `load_torque`.
pub const LOAD_CONSTANT: i32 = 0;
/// `load_kind`: a STEP ramp from `load_from` to `load_to`.
pub const LOAD_STEP: i32 = 1;
/// `load_kind`: `load_coefficient`·ω.
pub const LOAD_SPEED_PROPORTIONAL: i32 = 2;

const UNITS: &[Unit] = &[
    units::RAD,
    units::RAD_PER_S,
    units::S,
    units::N_M,
    units::N_M_PER_RAD,
    units::N_M_S_PER_RAD,
    units::KG_M2,
];

crate::variables! {
    // ---- inputs ----
    /// N·m
    TORQUE_IN = VarDef::real("torque_in", "Torque on the element: driving an inertia, or taken from a PI motor by its shaft").input().unit("N.m").start(0.0);
    /// rad/s
    SPEED_IN = VarDef::real("speed_in", "Speed a torque source's law reads (speed-proportional load)").input().unit("rad/s").start(0.0);
    /// rad
    PHI_A = VarDef::real("phi_a", "Shaft: angle of side a").input().unit("rad").start(0.0);
    /// rad/s
    W_A = VarDef::real("w_a", "Shaft: speed of side a").input().unit("rad/s").start(0.0);
    /// rad
    PHI_B = VarDef::real("phi_b", "Shaft: angle of side b").input().unit("rad").start(0.0);
    /// rad/s
    W_B = VarDef::real("w_b", "Shaft: speed of side b").input().unit("rad/s").start(0.0);

    // ---- outputs ----
    /// rad
    PHI = VarDef::real("phi", "Angle of a motor or an inertia").output().unit("rad");
    /// rad/s
    W = VarDef::real("w", "Speed of a motor or an inertia").output().unit("rad/s");
    /// N·m
    TORQUE = VarDef::real("torque", "A shaft's torque from a to b, a torque source's torque, an inertia's load torque")
        .output().unit("N.m").depends_on(&["speed_in", "phi_a", "w_a", "phi_b", "w_b"]);
    /// N·m
    COMMAND = VarDef::real("command", "A PI motor's air-gap torque command").output().unit("N.m");

    // ---- parameters ----
    /// code
    ELEMENT = VarDef::integer("element", "0 speed source, 1 PI motor, 2 shaft, 3 inertia, 4 torque source")
        .parameter().min(0.0).max(4.0).start_int(SPEED_SOURCE);
    /// s
    SPEED_RAMP_START = VarDef::real("speed_ramp_start", "Motor speed STEP ramp: start time").parameter().unit("s").start(0.0);
    /// rad/s
    SPEED_FROM = VarDef::real("speed_from", "Motor speed STEP ramp: speed before").parameter().unit("rad/s").start(0.0);
    /// s
    SPEED_RAMP_END = VarDef::real("speed_ramp_end", "Motor speed STEP ramp: end time").parameter().unit("s").start(0.0);
    /// rad/s
    SPEED_TO = VarDef::real("speed_to", "Motor speed STEP ramp: speed after").parameter().unit("rad/s").start(0.0);
    /// rad
    ANGLE_OFFSET = VarDef::real("angle_offset", "Speed source: angle at t = 0 (added to the ramp's integral)").parameter().unit("rad").start(0.0);
    /// kg·m²
    INERTIA_PARAM = VarDef::real("inertia", "PI motor or inertia: polar moment of inertia").parameter().unit("kg.m2").min(0.0).start(1.0);
    /// N·m·s/rad
    KP = VarDef::real("kp", "PI motor: proportional gain").parameter().unit("N.m.s/rad").min(0.0).start(0.0);
    /// N·m/rad
    KI = VarDef::real("ki", "PI motor: integral gain").parameter().unit("N.m/rad").min(0.0).start(0.0);
    /// N·m
    TORQUE_LIMIT = VarDef::real("torque_limit", "PI motor: torque command limit").parameter().unit("N.m").min(0.0).start(1.0);
    /// rad
    PHI_START = VarDef::real("phi_start", "PI motor or inertia: initial angle").parameter().unit("rad").start(0.0);
    /// rad/s
    W_START = VarDef::real("w_start", "PI motor or inertia: initial speed").parameter().unit("rad/s").start(0.0);
    /// rad
    INTEGRAL_START = VarDef::real("integral_start", "PI motor: initial integral of the speed error").parameter().unit("rad").start(0.0);
    /// N·m/rad
    STIFFNESS = VarDef::real("stiffness", "Shaft: torsional stiffness").parameter().unit("N.m/rad").min(0.0).start(1.0);
    /// N·m·s/rad
    DAMPING = VarDef::real("damping", "Shaft: torsional damping").parameter().unit("N.m.s/rad").min(0.0).start(0.0);
    /// code
    LOAD_KIND = VarDef::integer("load_kind", "Inertia or torque source: 0 constant load_torque, 1 STEP ramp load_from to load_to, 2 load_coefficient*w")
        .parameter().min(0.0).max(2.0).start_int(LOAD_CONSTANT);
    /// N·m
    LOAD_TORQUE = VarDef::real("load_torque", "Constant load torque").parameter().unit("N.m").start(0.0);
    /// s
    LOAD_RAMP_START = VarDef::real("load_ramp_start", "Load STEP ramp: start time").parameter().unit("s").start(0.0);
    /// N·m
    LOAD_FROM = VarDef::real("load_from", "Load STEP ramp: torque before").parameter().unit("N.m").start(0.0);
    /// s
    LOAD_RAMP_END = VarDef::real("load_ramp_end", "Load STEP ramp: end time").parameter().unit("s").start(0.0);
    /// N·m
    LOAD_TO = VarDef::real("load_to", "Load STEP ramp: torque after").parameter().unit("N.m").start(0.0);
    /// N·m·s/rad
    LOAD_COEFFICIENT = VarDef::real("load_coefficient", "Speed-proportional load: torque per speed").parameter().unit("N.m.s/rad").min(0.0).start(0.0);
}

/// The complete declaration of Element.fmu.
pub const TABLE: VariableTable = VariableTable {
    info: ModelInfo {
        model_name: "Element",
        model_identifier: "Element",
        description: "One torsional drivetrain element: speed-source or PI speed-controlled motor, shaft, load inertia or torque source",
        author: "GearMesh developers",
        version: env!("CARGO_PKG_VERSION"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 0.05,
            step_size: 1.0e-5,
        },
        capabilities: Capabilities::SLAVE_LAYER,
        log_categories: crate::SLAVE_LOG_CATEGORIES,
        units: UNITS,
    },
    vars: VARIABLES,
};
