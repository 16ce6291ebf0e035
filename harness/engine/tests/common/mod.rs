//! Plans of in-process elements shared by the engine's tests and gearkv's (which check the
//! analyses the engine does not do on the same plans).

use cosim_engine::{ComponentPlan, Connection, Kind, Plan};
use gear_drivetrain::{LoadTorque, Shaft, StepRamp};

pub fn comp(name: &str, kind: Kind) -> ComponentPlan {
    ComponentPlan {
        name: name.into(),
        kind,
        start: Default::default(),
    }
}

pub fn shaft_ends(c: &mut Vec<Connection>, s: &str, a: &str, b: &str) {
    for (end, from) in [("a", a), ("b", b)] {
        c.push(Connection::new(
            format!("{from}.phi"),
            format!("{s}.phi_{end}"),
        ));
        c.push(Connection::new(format!("{from}.w"), format!("{s}.w_{end}")));
    }
}

/// motor (fixed speed) → shaft → inertia, with the inertia twisted `twist` rad at the start.
pub fn motor_shaft_inertia(k: f64, c: f64, j: f64, w: f64, twist: f64, h: f64) -> Plan {
    let mut conns = Vec::new();
    shaft_ends(&mut conns, "shaft", "motor", "disc");
    conns.push(Connection::new("shaft.torque", "disc.torque_in"));
    Plan {
        name: "test".into(),
        step_s: h,
        components: vec![
            comp(
                "motor",
                Kind::SpeedSource {
                    speed: StepRamp::constant(w),
                    angle_offset_rad: 0.0,
                },
            ),
            comp(
                "shaft",
                Kind::Shaft {
                    shaft: Shaft {
                        stiffness_nm_per_rad: k,
                        damping_nm_s_per_rad: c,
                    },
                },
            ),
            comp(
                "disc",
                Kind::Inertia {
                    inertia_kg_m2: j,
                    load: LoadTorque::Constant { torque_nm: 0.0 },
                    start: [twist, w],
                },
            ),
        ],
        connections: conns,
    }
}
