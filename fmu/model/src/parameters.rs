//! GearMesh's parameters, each declared once: its name (the FMU variable's), type, unit,
//! default (the FMU's start value), limits and description.
//!
//! The physics owns these declarations, not the FMI binding: the model's defaults
//! ([`ParamsInput::default`]) and the names its errors carry are read from them, and the
//! variable table of GearMesh.fmu (the `model-description` crate, one layer up) turns each into
//! an FMI parameter, so the arrow points from the table down to the model. A declarative macro
//! rather than build-time generation: the declarations stay Rust constants that the compiler
//! checks and rustdoc shows, and the table refers to them by name.
//!
//! [`ParamsInput::read`] maps the declarations to the model's fields once, from any
//! [`ParameterSource`]: the defaults here, or an FMU's variables in the binding.

use crate::limits;
use crate::pair::Start;
use crate::params::{PairLawInput, ParamsInput};
use crate::ports::Port;
use crate::supports::{Bearing, FrictionInput, SupportsInput};
use crate::ImpactInput;

/// A parameter's default value, typed like the parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One declared parameter; with `count > 1` an array of `count` elements (the FMU's `name[1]`
/// … `name[count]`), every element defaulting to `start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameter {
    pub name: &'static str,
    pub description: &'static str,
    /// The default, also the FMU's start value.
    pub start: Value,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub count: u32,
    /// The Integer parameter saying how many elements of this array are in use.
    pub sized_by: Option<&'static str>,
}

/// `const fn` setters of the optional attributes: `field(value)` sets `field` to `Some(value)`
/// (`sized_by`: the Integer parameter saying how many elements of an array are in use).
macro_rules! optional_setters {
    ( $( $field:ident: $ty:ty ),* $(,)? ) => {
        $(
            pub const fn $field(mut self, $field: $ty) -> Self {
                self.$field = Some($field);
                self
            }
        )*
    };
}

impl Parameter {
    const fn new(name: &'static str, description: &'static str, start: Value) -> Self {
        Self {
            name,
            description,
            start,
            unit: None,
            min: None,
            max: None,
            count: 1,
            sized_by: None,
        }
    }
    /// A Real parameter (default 0 until [`Parameter::start`]).
    pub const fn real(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Value::Real(0.0))
    }
    /// An Integer parameter (default 0 until [`Parameter::start_int`]).
    pub const fn integer(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Value::Integer(0))
    }
    /// A Boolean parameter (default false until [`Parameter::start_bool`]).
    pub const fn boolean(name: &'static str, description: &'static str) -> Self {
        Self::new(name, description, Value::Boolean(false))
    }
    optional_setters! {
        unit: &'static str,
        min: f64,
        max: f64,
        sized_by: &'static str,
    }
    pub const fn start(mut self, value: f64) -> Self {
        self.start = Value::Real(value);
        self
    }
    pub const fn start_int(mut self, value: i32) -> Self {
        self.start = Value::Integer(value);
        self
    }
    pub const fn start_bool(mut self, value: bool) -> Self {
        self.start = Value::Boolean(value);
        self
    }
    /// An array of `count` elements.
    pub const fn array(mut self, count: u32) -> Self {
        self.count = count;
        self
    }
}

/// Where the parameters' values come from. A value of the wrong type for its declaration is a
/// programming error (the declarations and [`ParamsInput::read`] disagree) and panics.
pub trait ParameterSource {
    fn real(&self, p: &Parameter) -> f64;
    fn integer(&self, p: &Parameter) -> i32;
    fn boolean(&self, p: &Parameter) -> bool;
    /// Every element of an array parameter.
    fn reals(&self, p: &Parameter) -> Vec<f64>;
}

/// The declared defaults as a [`ParameterSource`].
#[derive(Debug, Clone, Copy, Default)]
pub struct Defaults;

fn wrong_type(p: &Parameter) -> ! {
    panic!("parameter {} is declared {:?}", p.name, p.start)
}

impl ParameterSource for Defaults {
    fn real(&self, p: &Parameter) -> f64 {
        match p.start {
            Value::Real(x) => x,
            _ => wrong_type(p),
        }
    }
    fn integer(&self, p: &Parameter) -> i32 {
        match p.start {
            Value::Integer(n) => n,
            _ => wrong_type(p),
        }
    }
    fn boolean(&self, p: &Parameter) -> bool {
        match p.start {
            Value::Boolean(b) => b,
            _ => wrong_type(p),
        }
    }
    fn reals(&self, p: &Parameter) -> Vec<f64> {
        vec![self.real(p); p.count as usize]
    }
}

/// Declares the parameters: one `const` [`Parameter`] per entry and [`ALL`], in declaration
/// order.
macro_rules! parameters {
    ( $( $(#[doc = $doc:expr])* $id:ident = $def:expr ; )* ) => {
        $(
            $(#[doc = $doc])*
            pub const $id: Parameter = $def;
        )*
        /// Every declared parameter, in declaration order.
        pub const ALL: &[Parameter] = &[ $( $id ),* ];
    };
}

#[rustfmt::skip]
parameters! {
    // ---- gears ----
    /// kg·m²
    J1 = Parameter::real("J1", "Pinion polar moment of inertia incl. hub and shaft share")
        .unit("kg.m2").min(0.0).start(2.5e-6);
    /// kg·m²
    J2 = Parameter::real("J2", "Gear polar moment of inertia incl. hub and shaft share")
        .unit("kg.m2").min(0.0).start(5.35e-6);
    /// m
    RB1 = Parameter::real("rb1", "Pinion base-circle radius").unit("m").min(0.0).start(0.0135946);
    /// m
    RB2 = Parameter::real("rb2", "Gear base-circle radius").unit("m").min(0.0).start(0.0176730);
    /// teeth
    Z1 = Parameter::integer("z1", "Pinion number of teeth (mesh phase psi = z1*phi1)").min(limits::MIN_TEETH as f64).start_int(20);
    /// teeth
    Z2 = Parameter::integer("z2", "Gear number of teeth").min(limits::MIN_TEETH as f64).start_int(26);

    // ---- mesh stiffness k(psi) = k_mean + sum k_cos[n] cos(n psi) + k_sin[n] sin(n psi) ----
    /// N/m
    K_MEAN = Parameter::real("k_mean", "Mean mesh stiffness over one mesh cycle").unit("N/m").min(0.0).start(5.0e7);
    /// count
    K_HARMONICS = Parameter::integer("k_harmonics", "Number of stiffness harmonics used (0..32)")
        .min(0.0).max(limits::MAX_HARMONICS as f64).start_int(limits::MAX_HARMONICS as i32);
    /// N/m
    K_COS = Parameter::real("k_cos", "Stiffness Fourier coefficient of cos(n psi)").unit("N/m")
        .start(0.0).array(limits::MAX_HARMONICS).sized_by(K_HARMONICS.name);
    /// N/m
    K_SIN = Parameter::real("k_sin", "Stiffness Fourier coefficient of sin(n psi)").unit("N/m")
        .start(0.0).array(limits::MAX_HARMONICS).sized_by(K_HARMONICS.name);

    // ---- static transmission error e(psi) ----
    /// count
    TE_HARMONICS = Parameter::integer("te_harmonics", "Number of TE harmonics used (0..32)")
        .min(0.0).max(limits::MAX_HARMONICS as f64).start_int(limits::MAX_HARMONICS as i32);
    /// m
    TE_COS = Parameter::real("te_cos", "TE Fourier coefficient of cos(n psi)").unit("m")
        .start(0.0).array(limits::MAX_HARMONICS).sized_by(TE_HARMONICS.name);
    /// m
    TE_SIN = Parameter::real("te_sin", "TE Fourier coefficient of sin(n psi)").unit("m")
        .start(0.0).array(limits::MAX_HARMONICS).sized_by(TE_HARMONICS.name);
    /// m
    RUNOUT1_AMPLITUDE = Parameter::real("runout1_amplitude", "Pinion once-per-revolution TE amplitude (runout along the line of action)")
        .unit("m").min(0.0).start(0.0);
    /// rad
    RUNOUT1_PHASE = Parameter::real("runout1_phase", "Pinion runout phase: e1 = A1*cos(phi1 + phase1)").unit("rad").start(0.0);
    /// m
    RUNOUT2_AMPLITUDE = Parameter::real("runout2_amplitude", "Gear once-per-revolution TE amplitude (runout along the line of action)")
        .unit("m").min(0.0).start(0.0);
    /// rad
    RUNOUT2_PHASE = Parameter::real("runout2_phase", "Gear runout phase: e2 = A2*cos(phi1*z1/z2 + phase2)").unit("rad").start(0.0);
    /// teeth
    PITCH_TEETH = Parameter::integer("pitch_teeth", "Number of pinion teeth whose position deviations pitch_dev gives (0..128); teeth beyond it and beyond z1 have none")
        .min(0.0).max(limits::MAX_PITCH_TEETH as f64).start_int(limits::MAX_PITCH_TEETH as i32);
    /// m
    PITCH_DEV = Parameter::real("pitch_dev", "Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); the first min(pitch_teeth, z1) are used")
        .unit("m").start(0.0).array(limits::MAX_PITCH_TEETH).sized_by(PITCH_TEETH.name);
    /// teeth
    GEAR_PITCH_TEETH = Parameter::integer("gear_pitch_teeth", "Number of gear teeth whose position deviations gear_pitch_dev gives (0..128); teeth beyond it and beyond z2 have none")
        .min(0.0).max(limits::MAX_PITCH_TEETH as f64).start_int(limits::MAX_PITCH_TEETH as i32);
    /// m
    GEAR_PITCH_DEV = Parameter::real("gear_pitch_dev", "Position deviation of gear tooth j along the line of action, counted as a pinion tooth's (a pair's deviation is the sum of its two teeth's); the first min(gear_pitch_teeth, z2) are used")
        .unit("m").start(0.0).array(limits::MAX_PITCH_TEETH).sized_by(GEAR_PITCH_TEETH.name);

    // ---- the tooth-pair-resolved mesh law (optional) ----
    /// flag
    PAIR_LAW = Parameter::boolean("pair_law", "Mesh law resolved per tooth pair (true): F = sum over the pairs in contact of k_pair(sigma)*g(x - e_pair - relief(sigma)), each pair with its own pitch deviations and contact loss; false: the lumped k(psi) law")
        .start_bool(false);
    /// 1
    PAIR_CONTACT_RATIO = Parameter::real("pair_contact_ratio", "Transverse contact ratio epsilon_alpha (1 < epsilon_alpha < 3): a pair is on the path of contact for that many mesh cycles (used by the pair law and by the flank friction)")
        .min(1.0).max(3.0).start(1.6);
    /// count
    PAIR_K_SAMPLES = Parameter::integer("pair_k_samples", "Number of single-pair stiffness samples pair_k given (2..256 with the pair law)")
        .min(0.0).max(limits::MAX_PAIR_SAMPLES as f64).start_int(limits::MAX_PAIR_SAMPLES as i32);
    /// N/m
    PAIR_K = Parameter::real("pair_k", "Single-pair stiffness at sigma_i = epsilon_alpha*i/(n-1) mesh cycles after the pair enters contact (uniform along the path of contact), n = pair_k_samples")
        .unit("N/m").start(0.0).array(limits::MAX_PAIR_SAMPLES).sized_by(PAIR_K_SAMPLES.name);
    /// count
    RELIEF_SAMPLES = Parameter::integer("relief_samples", "Number of relief samples given (0: no relief, else 2..256)")
        .min(0.0).max(limits::MAX_PAIR_SAMPLES as f64).start_int(limits::MAX_PAIR_SAMPLES as i32);
    /// m
    RELIEF = Parameter::real("relief", "Tip relief of both gears as a separation the pair must close before it carries load, at the same uniform positions along the path as pair_k, n = relief_samples")
        .unit("m").start(0.0).array(limits::MAX_PAIR_SAMPLES).sized_by(RELIEF_SAMPLES.name);
    /// 1 (mesh cycles)
    PAIR_ENTRY_EXTENSION = Parameter::real("pair_entry_extension", "Mesh cycles the pair law's path extends before its nominal start A (premature contact at the gear's tip corner); pair_k and relief are then sampled uniformly on [-pair_entry_extension, epsilon_alpha + pair_exit_extension], relief holding the tip corner's separation from the mating flank beyond the nominal path")
        .min(0.0).max(limits::PATH_EXTENSION_MAX).start(0.0);
    /// 1 (mesh cycles)
    PAIR_EXIT_EXTENSION = Parameter::real("pair_exit_extension", "Mesh cycles the pair law's path extends after its nominal end E (prolonged contact at the pinion's tip corner)")
        .min(0.0).max(limits::PATH_EXTENSION_MAX).start(0.0);
    /// m
    FACE_MISMATCH = Parameter::real("face_mismatch", "Pair law: how far the flanks of every tooth pair are apart at one end of the face when they touch at the other (helix slope mismatch plus misalignment across the face); a pair's contact line then grows with its overlap, F_pair = pair_k*(d^2/(2*face_mismatch)) for d < face_mismatch, pair_k*(d - face_mismatch/2) beyond; 0: the whole face touches at once")
        .unit("m").min(0.0).max(limits::FACE_MISMATCH_MAX_M).start(0.0);
    /// flag
    IMPACT_LAW = Parameter::boolean("impact_law", "With pair_law: each tooth pair touches through the impact contact of the seed's ADAMS model (rigid teeth), F_pair = max(0, impact_stiffness*d^impact_exponent + impact_damping*STEP(d, 0, 0, impact_depth, 1)*dd/dt) at penetration d, instead of pair_k*d; pair_k then carries no force")
        .start_bool(false);
    /// N/m^impact_exponent
    IMPACT_STIFFNESS = Parameter::real("impact_stiffness", "Impact law: contact stiffness K, the force at 1 m of penetration, in N/m^impact_exponent (e.g. Hertz 4/3*sqrt(R)*E*)")
        .min(0.0).start(0.0);
    /// 1
    IMPACT_EXPONENT = Parameter::real("impact_exponent", "Impact law: force exponent e (1 to 4)")
        .min(limits::IMPACT_EXPONENT_MIN).max(limits::IMPACT_EXPONENT_MAX).start(1.5);
    /// N·s/m
    IMPACT_DAMPING = Parameter::real("impact_damping", "Impact law: the contact damping reached at the penetration impact_depth, c_max")
        .unit("N.s/m").min(0.0).start(0.0);
    /// m
    IMPACT_DEPTH = Parameter::real("impact_depth", "Impact law: the penetration over which the contact damping ramps from 0 to impact_damping (ADAMS's penetration depth)")
        .unit("m").min(0.0).start(1.0e-4);
    /// m
    IMPACT_PENETRATION_MAX = Parameter::real("impact_penetration_max", "Impact law: the largest penetration of a pair the internal step is sized for; a step ending with a deeper pair fails with an error")
        .unit("m").min(0.0).start(1.0e-4);

    // ---- backlash and damping ----
    /// m
    BACKLASH_HALF = Parameter::real("backlash_half", "Half the backlash along the line of action, b")
        .unit("m").min(0.0).start(2.5e-5);
    /// 1
    DAMPING_RATIO = Parameter::real("damping_ratio", "Mesh damping ratio zeta: c = 2*zeta*sqrt(K*m_e), K = k_mean (lumped law) or the integral of pair_k over the nominal path (pair law)")
        .min(0.0).start(0.07);
    /// N·s/m
    MESH_DAMPING = Parameter::real("mesh_damping", "Mesh damping coefficient c, used when use_damping_ratio is false")
        .unit("N.s/m").min(0.0).start(0.0);
    /// flag
    USE_DAMPING_RATIO = Parameter::boolean("use_damping_ratio", "Derive c from damping_ratio (true) or take mesh_damping (false)")
        .start_bool(true);
    /// flag
    DAMPING_IN_BACKLASH = Parameter::boolean("damping_in_backlash", "Damping acts inside the backlash gap too (true, as in the seed's eq. 9) or only in contact")
        .start_bool(true);

    // ---- initial state ----
    /// rad
    PHI1_START = Parameter::real("phi1_start", "Initial pinion angle").unit("rad").start(0.0);
    /// rad/s
    W1_START = Parameter::real("w1_start", "Initial pinion speed").unit("rad/s").start(0.0);
    /// rad
    PHI2_START = Parameter::real("phi2_start", "Initial gear angle (ignored when start_in_equilibrium)").unit("rad").start(0.0);
    /// rad/s
    W2_START = Parameter::real("w2_start", "Initial gear speed (ignored when start_in_equilibrium)").unit("rad/s").start(0.0);
    /// flag
    START_IN_EQUILIBRIUM = Parameter::boolean("start_in_equilibrium", "Start at the static deflection under tau1 at the start phase, the pair turning rigidly at w1_start (same angular momentum)")
        .start_bool(true);

    // ---- internal integration ----
    /// 1
    STEP_FRACTION_MESH = Parameter::real("step_fraction_mesh", "Largest internal step as a fraction of the mesh period (the step is also limited by the mesh natural period and by the highest harmonic of k or e that matters)")
        .min(limits::STEP_FRACTION_MIN).max(limits::STEP_FRACTION_MAX).start(limits::STEP_FRACTION_MESH_DEFAULT);
    /// 1
    STEP_FRACTION_NATURAL = Parameter::real("step_fraction_natural", "Largest internal step as a fraction of the mesh's natural period")
        .min(limits::STEP_FRACTION_MIN).max(limits::STEP_FRACTION_MAX).start(limits::STEP_FRACTION_NATURAL_DEFAULT);
    /// count
    MAX_SUBSTEPS = Parameter::integer("max_substeps", "Most internal steps allowed in one communication step (guards against a hang)")
        .min(limits::MIN_SUBSTEPS as f64).start_int(limits::MAX_SUBSTEPS_DEFAULT as i32);

    // ---- port shafts (optional), integrated with the pair ----
    /// N·m/rad
    SHAFT1_STIFFNESS = Parameter::real("shaft1_stiffness", "Stiffness of a shaft from the pinion to its drive side (phi1_drive, w1_drive), integrated with the pair: it adds k*(phi1_drive - phi1) + c*(w1_drive - w1) to tau1; 0: no shaft")
        .unit("N.m/rad").min(0.0).start(0.0);
    /// N·m·s/rad
    SHAFT1_DAMPING = Parameter::real("shaft1_damping", "Damping of the pinion's shaft").unit("N.m.s/rad").min(0.0).start(0.0);
    /// N·m/rad
    SHAFT2_STIFFNESS = Parameter::real("shaft2_stiffness", "Stiffness of a shaft from the gear to its load side (phi2_load, w2_load), integrated with the pair: it adds k*(phi2 - phi2_load) + c*(w2 - w2_load) to tau2; 0: no shaft")
        .unit("N.m/rad").min(0.0).start(0.0);
    /// N·m·s/rad
    SHAFT2_DAMPING = Parameter::real("shaft2_damping", "Damping of the gear's shaft").unit("N.m.s/rad").min(0.0).start(0.0);

    // ---- lateral degrees of freedom on bearings, flank friction, helical axial force ----
    /// flag
    LATERAL = Parameter::boolean("lateral", "Lateral degrees of freedom (true): each gear's centre translates along (y) and across (x) the line of action on its bearing, and the mesh deflection includes y1 - y2; false: rigid bearings (the torsional model, exactly)")
        .start_bool(false);
    /// kg
    M1 = Parameter::real("m1", "Pinion mass with its share of shaft and bearing (lateral)").unit("kg").min(0.0).start(0.1);
    /// kg
    M2 = Parameter::real("m2", "Gear mass with its share of shaft and bearing (lateral)").unit("kg").min(0.0).start(0.1);
    /// N/m
    BEARING1_KX = Parameter::real("bearing1_kx", "Pinion bearing stiffness across the line of action (x)").unit("N/m").min(0.0).start(1.0e8);
    /// N/m
    BEARING1_KY = Parameter::real("bearing1_ky", "Pinion bearing stiffness along the line of action (y)").unit("N/m").min(0.0).start(1.0e8);
    /// N·s/m
    BEARING1_CX = Parameter::real("bearing1_cx", "Pinion bearing damping across the line of action (x)").unit("N.s/m").min(0.0).start(0.0);
    /// N·s/m
    BEARING1_CY = Parameter::real("bearing1_cy", "Pinion bearing damping along the line of action (y)").unit("N.s/m").min(0.0).start(0.0);
    /// N/m
    BEARING2_KX = Parameter::real("bearing2_kx", "Gear bearing stiffness across the line of action (x)").unit("N/m").min(0.0).start(1.0e8);
    /// N/m
    BEARING2_KY = Parameter::real("bearing2_ky", "Gear bearing stiffness along the line of action (y)").unit("N/m").min(0.0).start(1.0e8);
    /// N·s/m
    BEARING2_CX = Parameter::real("bearing2_cx", "Gear bearing damping across the line of action (x)").unit("N.s/m").min(0.0).start(0.0);
    /// N·s/m
    BEARING2_CY = Parameter::real("bearing2_cy", "Gear bearing damping along the line of action (y)").unit("N.s/m").min(0.0).start(0.0);
    /// 1
    FRICTION_COEFFICIENT = Parameter::real("friction_coefficient", "Flank friction coefficient mu: F_f = lambda*mu*F per pair across the line of action, the load shared equally by the pairs on the path, lambda changing sign at the pitch point; 0: none")
        .min(0.0).max(limits::FRICTION_COEFFICIENT_MAX).start(0.0);
    /// 1 (mesh cycles)
    PITCH_POINT_CYCLES = Parameter::real("pitch_point_cycles", "Roll position of the pitch point on the path of contact, in mesh cycles after a pair enters at A (where psi = 0): the approach contact ratio, 0 < value < pair_contact_ratio (friction)")
        .min(0.0).max(3.0).start(0.8);
    /// rad
    PRESSURE_ANGLE_OPERATING = Parameter::real("pressure_angle_operating", "Operating transverse pressure angle alpha_w: the friction arms at the pitch point are rb*tan(alpha_w)")
        .unit("rad").min(0.0).max(std::f64::consts::FRAC_PI_2).start(0.4363323129985824);
    /// rad
    HELIX_ANGLE_BASE = Parameter::real("helix_angle_base", "Base helix angle beta_b of a helical pair (0: spur): mesh_force is the transverse component, axial_force = mesh_force*tan(beta_b)")
        .unit("rad").min(0.0).max(limits::HELIX_ANGLE_BASE_MAX).start(0.0);

    // ---- per-tooth profile deviations (the pair law) ----
    /// m
    PROFILE_SLOPE_DEV = Parameter::real("profile_slope_dev", "Profile slope deviation of pinion tooth j (pair law only): how much the tooth's contribution to its pair's separation grows from the start of the path of contact to its end, acting as value*(sigma/epsilon_alpha - 1/2); the first min(pitch_teeth, z1) are used")
        .unit("m").start(0.0).array(limits::MAX_PITCH_TEETH).sized_by(PITCH_TEETH.name);
    /// m
    GEAR_PROFILE_SLOPE_DEV = Parameter::real("gear_profile_slope_dev", "Profile slope deviation of gear tooth j (pair law only), counted along the path as a pinion tooth's; the first min(gear_pitch_teeth, z2) are used")
        .unit("m").start(0.0).array(limits::MAX_PITCH_TEETH).sized_by(GEAR_PITCH_TEETH.name);
}

impl ParamsInput {
    /// The parameters as `src` gives them: the one mapping from the declarations to the
    /// model's fields. An optional group (the pair law, the supports, the friction) is read
    /// only when its switch is on.
    pub fn read(src: &impl ParameterSource) -> Self {
        ParamsInput {
            j1_kg_m2: src.real(&J1),
            j2_kg_m2: src.real(&J2),
            rb1_m: src.real(&RB1),
            rb2_m: src.real(&RB2),
            z1: src.integer(&Z1),
            z2: src.integer(&Z2),
            k_mean_n_per_m: src.real(&K_MEAN),
            k_harmonics: src.integer(&K_HARMONICS),
            k_cos_n_per_m: src.reals(&K_COS),
            k_sin_n_per_m: src.reals(&K_SIN),
            te_harmonics: src.integer(&TE_HARMONICS),
            te_cos_m: src.reals(&TE_COS),
            te_sin_m: src.reals(&TE_SIN),
            runout1_amplitude_m: src.real(&RUNOUT1_AMPLITUDE),
            runout1_phase_rad: src.real(&RUNOUT1_PHASE),
            runout2_amplitude_m: src.real(&RUNOUT2_AMPLITUDE),
            runout2_phase_rad: src.real(&RUNOUT2_PHASE),
            pitch_teeth: src.integer(&PITCH_TEETH),
            pitch_dev_m: src.reals(&PITCH_DEV),
            gear_pitch_teeth: src.integer(&GEAR_PITCH_TEETH),
            gear_pitch_dev_m: src.reals(&GEAR_PITCH_DEV),
            backlash_half_m: src.real(&BACKLASH_HALF),
            damping_ratio: src.real(&DAMPING_RATIO),
            mesh_damping_n_s_per_m: src.real(&MESH_DAMPING),
            use_damping_ratio: src.boolean(&USE_DAMPING_RATIO),
            damping_in_backlash: src.boolean(&DAMPING_IN_BACKLASH),
            step_fraction_mesh: src.real(&STEP_FRACTION_MESH),
            step_fraction_natural: src.real(&STEP_FRACTION_NATURAL),
            max_substeps: src.integer(&MAX_SUBSTEPS),
            shaft1: Port {
                stiffness_nm_per_rad: src.real(&SHAFT1_STIFFNESS),
                damping_nm_s_per_rad: src.real(&SHAFT1_DAMPING),
            },
            shaft2: Port {
                stiffness_nm_per_rad: src.real(&SHAFT2_STIFFNESS),
                damping_nm_s_per_rad: src.real(&SHAFT2_DAMPING),
            },
            pair_law: src.boolean(&PAIR_LAW).then(|| PairLawInput {
                contact_ratio: src.real(&PAIR_CONTACT_RATIO),
                k_pair_samples: src.integer(&PAIR_K_SAMPLES),
                k_pair_n_per_m: src.reals(&PAIR_K),
                relief_samples: src.integer(&RELIEF_SAMPLES),
                relief_m: src.reals(&RELIEF),
                entry_extension: src.real(&PAIR_ENTRY_EXTENSION),
                exit_extension: src.real(&PAIR_EXIT_EXTENSION),
                face_mismatch_m: src.real(&FACE_MISMATCH),
                impact: src.boolean(&IMPACT_LAW).then(|| ImpactInput {
                    stiffness: src.real(&IMPACT_STIFFNESS),
                    exponent: src.real(&IMPACT_EXPONENT),
                    damping_n_s_per_m: src.real(&IMPACT_DAMPING),
                    depth_m: src.real(&IMPACT_DEPTH),
                    penetration_max_m: src.real(&IMPACT_PENETRATION_MAX),
                }),
            }),
            supports: src.boolean(&LATERAL).then(|| SupportsInput {
                mass1_kg: src.real(&M1),
                mass2_kg: src.real(&M2),
                bearing1: Bearing {
                    stiffness_x_n_per_m: src.real(&BEARING1_KX),
                    stiffness_y_n_per_m: src.real(&BEARING1_KY),
                    damping_x_n_s_per_m: src.real(&BEARING1_CX),
                    damping_y_n_s_per_m: src.real(&BEARING1_CY),
                },
                bearing2: Bearing {
                    stiffness_x_n_per_m: src.real(&BEARING2_KX),
                    stiffness_y_n_per_m: src.real(&BEARING2_KY),
                    damping_x_n_s_per_m: src.real(&BEARING2_CX),
                    damping_y_n_s_per_m: src.real(&BEARING2_CY),
                },
            }),
            // μ = 0 (the start value) is no friction, whatever the geometry says.
            friction: (src.real(&FRICTION_COEFFICIENT) != 0.0).then(|| FrictionInput {
                coefficient: src.real(&FRICTION_COEFFICIENT),
                contact_ratio: src.real(&PAIR_CONTACT_RATIO),
                pitch_point_cycles: src.real(&PITCH_POINT_CYCLES),
                pressure_angle_rad: src.real(&PRESSURE_ANGLE_OPERATING),
            }),
            helix_angle_base_rad: src.real(&HELIX_ANGLE_BASE),
            profile_dev_m: src.reals(&PROFILE_SLOPE_DEV),
            gear_profile_dev_m: src.reals(&GEAR_PROFILE_SLOPE_DEV),
        }
    }
}

impl Default for ParamsInput {
    /// The declared defaults: an aviation pair No. 3-like (z 20/26, m 1.5 mm, 25°), no
    /// stiffness variation, no TE, ζ = 0.07.
    fn default() -> Self {
        Self::read(&Defaults)
    }
}

impl Start {
    /// The start conditions as `src` gives them.
    pub fn read(src: &impl ParameterSource) -> Self {
        Start {
            phi1_rad: src.real(&PHI1_START),
            w1_rad_s: src.real(&W1_START),
            phi2_rad: src.real(&PHI2_START),
            w2_rad_s: src.real(&W2_START),
            in_equilibrium: src.boolean(&START_IN_EQUILIBRIUM),
        }
    }
}

/// The names of the tooth-pair-resolved law's parameters ([`PairLawInput`]), the ones its
/// errors carry.
pub const PAIR_LAW_PARAMETER_NAMES: &[&str] = &[
    PAIR_CONTACT_RATIO.name,
    PAIR_K_SAMPLES.name,
    PAIR_K.name,
    RELIEF_SAMPLES.name,
    RELIEF.name,
    PAIR_ENTRY_EXTENSION.name,
    PAIR_EXIT_EXTENSION.name,
    FACE_MISMATCH.name,
    IMPACT_STIFFNESS.name,
    IMPACT_EXPONENT.name,
    IMPACT_DAMPING.name,
    IMPACT_DEPTH.name,
    IMPACT_PENETRATION_MAX.name,
];
