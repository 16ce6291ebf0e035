//! The variable table of Drivetrain.fmu: the motor, shafts and load around GearMesh.fmu.
//!
//! Drivetrain.fmu is the other half of a two-FMU gear system: it takes the pinion's and the
//! gear's angles and speeds (GearMesh.fmu's outputs `phi1`, `w1`, `phi2`, `w2`) and returns
//! the shaft torques that act on them (GearMesh.fmu's inputs `tau1`, `tau2`).
//!
//! Sign conventions are GearMesh's: both gears turn positively in the driven sense; `tau1`
//! drives the pinion (positive accelerates it), `tau2` loads the gear (positive decelerates
//! it). `tau1 = k_in·(θm − φ1) + c_in·(ωm − ω1)` is the input shaft's torque from the motor
//! to the pinion, `tau2 = k_out·(φ2 − θL) + c_out·(ω2 − ωL)` the output shaft's torque from
//! the gear to the load.

use crate::units;
use crate::{Capabilities, DefaultExperiment, ModelInfo, Unit, VarDef, VariableTable};

/// `drive`: a motor whose speed is prescribed (the STEP ramp), through the input shaft.
pub const DRIVE_SPEED_SOURCE: i32 = 0;
/// `drive`: a motor of inertia `motor_inertia` under PI speed control towards the STEP ramp.
pub const DRIVE_PI_MOTOR: i32 = 1;
/// `drive`: constant torques `pinion_torque` and `gear_torque` on the free pair (no shafts).
pub const DRIVE_CONSTANT_TORQUE: i32 = 2;

/// `load_kind`: constant `load_torque`.
pub const LOAD_CONSTANT: i32 = 0;
/// `load_kind`: a STEP ramp from `load_from` to `load_to`.
pub const LOAD_STEP: i32 = 1;
/// `load_kind`: `load_coefficient`·ωL (fan or generator-like).
pub const LOAD_SPEED_PROPORTIONAL: i32 = 2;

/// 54,600 r/min, the rated pinion speed of the aviation case, rad/s.
const RATED_SPEED: f64 = 54_600.0 * std::f64::consts::PI / 30.0;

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
    // ---- inputs: GearMesh.fmu's outputs ----
    /// rad
    PHI1 = VarDef::real("phi1", "Pinion rotation angle (from GearMesh.fmu)").input().unit("rad").start(0.0);
    /// rad/s
    W1 = VarDef::real("w1", "Pinion angular speed (from GearMesh.fmu)").input().unit("rad/s").start(0.0);
    /// rad
    PHI2 = VarDef::real("phi2", "Gear rotation angle, positive in the driven sense (from GearMesh.fmu)").input().unit("rad").start(0.0);
    /// rad/s
    W2 = VarDef::real("w2", "Gear angular speed, positive in the driven sense (from GearMesh.fmu)").input().unit("rad/s").start(0.0);

    // ---- outputs ----
    /// N·m
    TAU1 = VarDef::real("tau1", "Input shaft torque on the pinion, driving: positive accelerates the pinion (to GearMesh.fmu)")
        .output().unit("N.m").depends_on(&["phi1", "w1"]);
    /// N·m
    TAU2 = VarDef::real("tau2", "Output shaft torque on the gear, load: positive decelerates the gear (to GearMesh.fmu)")
        .output().unit("N.m").depends_on(&["phi2", "w2"]);
    /// rad
    MOTOR_ANGLE = VarDef::real("motor_angle", "Motor rotor angle").output().unit("rad");
    /// rad/s
    MOTOR_SPEED = VarDef::real("motor_speed", "Motor speed").output().unit("rad/s");
    /// rad/s
    SPEED_REFERENCE = VarDef::real("speed_reference", "Motor speed demand: the STEP ramp of speed_from/speed_to").output().unit("rad/s");
    /// N·m
    MOTOR_TORQUE = VarDef::real("motor_torque", "Motor air-gap torque: the PI command (PI motor), the input shaft torque (speed source)")
        .output().unit("N.m").depends_on(&["phi1", "w1"]);
    /// rad
    LOAD_ANGLE = VarDef::real("load_angle", "Load angle, positive in the driven sense").output().unit("rad");
    /// rad/s
    LOAD_SPEED = VarDef::real("load_speed", "Load speed, positive in the driven sense").output().unit("rad/s");
    /// N·m
    LOAD_TORQUE = VarDef::real("load_torque", "Resisting torque of the load on its inertia").output().unit("N.m").depends_on(&["w2"]);
    /// count
    SUBSTEPS = VarDef::integer("substeps", "Number of internal RK4 steps taken in the last communication step").output();

    // ---- parameters: drive ----
    /// 0 speed source, 1 PI motor, 2 constant torque.
    DRIVE = VarDef::integer("drive", "Drive: 0 speed source through the input shaft, 1 PI speed-controlled motor, 2 constant torques on the free pair")
        .parameter().min(0.0).max(2.0).start_int(DRIVE_SPEED_SOURCE);
    /// s
    SPEED_RAMP_START = VarDef::real("speed_ramp_start", "Motor speed STEP ramp: start time").parameter().unit("s").start(0.0);
    /// rad/s
    SPEED_FROM = VarDef::real("speed_from", "Motor speed STEP ramp: speed before speed_ramp_start").parameter()
        .unit("rad/s").start(RATED_SPEED);
    /// s
    SPEED_RAMP_END = VarDef::real("speed_ramp_end", "Motor speed STEP ramp: end time (>= speed_ramp_start)").parameter().unit("s").start(0.0);
    /// rad/s
    SPEED_TO = VarDef::real("speed_to", "Motor speed STEP ramp: speed after speed_ramp_end").parameter()
        .unit("rad/s").start(RATED_SPEED);
    /// kg·m²
    MOTOR_INERTIA = VarDef::real("motor_inertia", "Motor rotor inertia (PI motor)").parameter()
        .unit("kg.m2").min(0.0).start(1.0e-4);
    /// N·m·s/rad
    KP = VarDef::real("kp", "PI speed controller proportional gain (PI motor)").parameter()
        .unit("N.m.s/rad").min(0.0).start(0.05);
    /// N·m/rad
    KI = VarDef::real("ki", "PI speed controller integral gain (PI motor)").parameter()
        .unit("N.m/rad").min(0.0).start(5.0);
    /// N·m
    TORQUE_LIMIT = VarDef::real("torque_limit", "Motor torque limit, |command| <= torque_limit (PI motor)").parameter()
        .unit("N.m").min(0.0).start(100.0);
    /// N·m
    PINION_TORQUE = VarDef::real("pinion_torque", "Constant torque on the pinion (drive = 2)").parameter().unit("N.m").start(9.0);
    /// N·m
    GEAR_TORQUE = VarDef::real("gear_torque", "Constant resisting torque on the gear (drive = 2)").parameter().unit("N.m").start(11.7);

    // ---- parameters: shafts ----
    /// N·m/rad
    INPUT_SHAFT_STIFFNESS = VarDef::real("input_shaft_stiffness", "Torsional stiffness of the input shaft, motor to pinion").parameter()
        .unit("N.m/rad").min(0.0).start(2.0e3);
    /// N·m·s/rad
    INPUT_SHAFT_DAMPING = VarDef::real("input_shaft_damping", "Torsional damping of the input shaft").parameter()
        .unit("N.m.s/rad").min(0.0).start(0.02);
    /// N·m/rad
    OUTPUT_SHAFT_STIFFNESS = VarDef::real("output_shaft_stiffness", "Torsional stiffness of the output shaft, gear to load; 0: no output shaft, the load torque acts on the gear directly (load_inertia must be 0)").parameter()
        .unit("N.m/rad").min(0.0).start(2.0e3);
    /// N·m·s/rad
    OUTPUT_SHAFT_DAMPING = VarDef::real("output_shaft_damping", "Torsional damping of the output shaft").parameter()
        .unit("N.m.s/rad").min(0.0).start(0.02);

    // ---- parameters: load ----
    /// kg·m²
    LOAD_INERTIA = VarDef::real("load_inertia", "Load inertia on the output shaft (0 without an output shaft)").parameter()
        .unit("kg.m2").min(0.0).start(1.0e-3);
    /// 0 constant, 1 STEP ramp, 2 speed-proportional.
    LOAD_KIND = VarDef::integer("load_kind", "Load torque: 0 constant load_torque_constant, 1 STEP ramp load_from..load_to, 2 load_coefficient*load_speed")
        .parameter().min(0.0).max(2.0).start_int(LOAD_CONSTANT);
    /// N·m
    LOAD_TORQUE_CONSTANT = VarDef::real("load_torque_constant", "Constant load torque (load_kind = 0)").parameter().unit("N.m").start(11.7);
    /// s
    LOAD_RAMP_START = VarDef::real("load_ramp_start", "Load torque STEP ramp: start time (load_kind = 1)").parameter().unit("s").start(0.0);
    /// N·m
    LOAD_FROM = VarDef::real("load_from", "Load torque STEP ramp: torque before load_ramp_start").parameter().unit("N.m").start(0.0);
    /// s
    LOAD_RAMP_END = VarDef::real("load_ramp_end", "Load torque STEP ramp: end time (>= load_ramp_start)").parameter().unit("s").start(0.0);
    /// N·m
    LOAD_TO = VarDef::real("load_to", "Load torque STEP ramp: torque after load_ramp_end").parameter().unit("N.m").start(11.7);
    /// N·m·s/rad
    LOAD_COEFFICIENT = VarDef::real("load_coefficient", "Speed-proportional load: torque per load speed (load_kind = 2)").parameter()
        .unit("N.m.s/rad").min(0.0).start(0.0);

    // ---- parameters: initial state ----
    /// flag
    STEADY_START = VarDef::boolean("steady_start", "Start in steady rotation at the speed demand: load speed = speed/gear_ratio, shafts pre-twisted (from the inputs phi1, phi2 at initialization) by the steady torques; else the *_start values")
        .parameter().start_bool(true);
    /// 1
    GEAR_RATIO = VarDef::real("gear_ratio", "z2/z1, for the steady start: load speed and tau1 = tau2/gear_ratio").parameter()
        .min(0.0).start(1.3);
    /// rad
    MOTOR_ANGLE_START = VarDef::real("motor_angle_start", "Initial motor angle (steady_start = false)")
        .parameter().unit("rad").start(0.0);
    /// rad/s
    MOTOR_SPEED_START = VarDef::real("motor_speed_start", "Initial motor speed (PI motor, steady_start = false)").parameter().unit("rad/s").start(0.0);
    /// rad
    PI_INTEGRAL_START = VarDef::real("pi_integral_start", "Initial integral of the speed error, rad (PI motor, steady_start = false)")
        .parameter().unit("rad").start(0.0);
    /// rad
    LOAD_ANGLE_START = VarDef::real("load_angle_start", "Initial load angle (steady_start = false)").parameter().unit("rad").start(0.0);
    /// rad/s
    LOAD_SPEED_START = VarDef::real("load_speed_start", "Initial load speed (steady_start = false)").parameter().unit("rad/s").start(0.0);

    // ---- parameters: internal integration ----
    /// 1
    STEP_FRACTION = VarDef::real("step_fraction", "Largest internal RK4 step as a fraction of the drivetrain's shortest natural period (motor and load on their shafts)")
        .parameter().min(1.0e-4).max(0.25).start(0.02);
    /// count
    MIN_SUBSTEPS = VarDef::integer("min_substeps", "Fewest internal RK4 steps per communication step").parameter()
        .min(1.0).start_int(4);
    /// count
    MAX_SUBSTEPS = VarDef::integer("max_substeps", "Most internal RK4 steps allowed in one communication step (guards against a hang)")
        .parameter().min(1.0).start_int(1_000_000);
}

/// The complete declaration of Drivetrain.fmu.
pub const TABLE: VariableTable = VariableTable {
    info: ModelInfo {
        model_name: "Drivetrain",
        model_identifier: "Drivetrain",
        description: "Drivetrain around GearMesh.fmu: speed-source or PI speed-controlled motor, input and output shafts, load inertia and torque",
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_and_outputs_match_gearmesh_names() {
        use crate::gearmesh as g;
        for name in ["phi1", "w1", "phi2", "w2"] {
            let (d, _) = TABLE.lookup(TABLE.vr_by_name(name).unwrap()).unwrap();
            assert_eq!(d.causality, crate::Causality::Input, "{name}");
            let (gd, _) = g::TABLE.lookup(g::TABLE.vr_by_name(name).unwrap()).unwrap();
            assert_eq!(gd.causality, crate::Causality::Output, "{name}");
            assert_eq!(d.unit, gd.unit, "{name}");
        }
        for name in ["tau1", "tau2"] {
            let (d, _) = TABLE.lookup(TABLE.vr_by_name(name).unwrap()).unwrap();
            assert_eq!(d.causality, crate::Causality::Output, "{name}");
            let (gd, _) = g::TABLE.lookup(g::TABLE.vr_by_name(name).unwrap()).unwrap();
            assert_eq!(gd.causality, crate::Causality::Input, "{name}");
            assert_eq!(d.unit, gd.unit, "{name}");
        }
    }

    #[test]
    fn xml_is_written_with_its_own_guid() {
        let xml = crate::write_model_description(&TABLE).unwrap();
        assert!(xml.contains("modelIdentifier=\"Drivetrain\""));
        assert!(xml.contains("name=\"input_shaft_stiffness\""));
        assert_ne!(
            crate::guid_of(&TABLE),
            crate::guid_of(&crate::gearmesh::TABLE)
        );
    }
}
