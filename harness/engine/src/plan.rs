//! A system as data: components, their start values, connections by name, the step.
//! Serializable (JSON, TOML), so that every consumer runs the same plan.

use std::collections::{BTreeMap, HashSet};

pub use gear_drivetrain::Kind;
use gear_drivetrain::{LoadTorque, Shaft, StepRamp};
use serde::{Deserialize, Serialize};

use crate::component::{Causality, Component, VarKind};

/// A start value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Value {
    Boolean(bool),
    Integer(i64),
    Real(f64),
}

/// One component of the plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentPlan {
    pub name: String,
    pub kind: Kind,
    /// Parameters and input start values by variable name (FMU components).
    #[serde(default)]
    pub start: BTreeMap<String, Value>,
}

/// `from` (an output, "component.variable") feeds `to` (an input).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    pub from: String,
    pub to: String,
}

impl Connection {
    pub fn new(from: impl Into<String>, to: impl Into<String>) -> Self {
        Self {
            from: from.into(),
            to: to.into(),
        }
    }
}

/// A complete system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    pub name: String,
    /// Communication step, s.
    pub step_s: f64,
    /// Components in stepping order.
    pub components: Vec<ComponentPlan>,
    pub connections: Vec<Connection>,
}

/// The model identifier of the FMU that exports the in-process elements.
pub const ELEMENT_FMU: &str = "Element";

fn ramp_start(m: &mut BTreeMap<String, Value>, r: &StepRamp, names: [&str; 4]) {
    for (n, x) in names.iter().zip([r.start_s, r.from, r.end_s, r.to]) {
        m.insert((*n).into(), Value::Real(x));
    }
}

fn load_start(m: &mut BTreeMap<String, Value>, law: &LoadTorque) {
    use model_description::element as e;
    let kind = match law {
        LoadTorque::Constant { torque_nm } => {
            m.insert(e::LOAD_TORQUE.name.into(), Value::Real(*torque_nm));
            e::LOAD_CONSTANT
        }
        LoadTorque::Step { torque } => {
            ramp_start(
                m,
                torque,
                [
                    e::LOAD_RAMP_START.name,
                    e::LOAD_FROM.name,
                    e::LOAD_RAMP_END.name,
                    e::LOAD_TO.name,
                ],
            );
            e::LOAD_STEP
        }
        LoadTorque::SpeedProportional {
            coefficient_nm_s_per_rad,
        } => {
            m.insert(
                e::LOAD_COEFFICIENT.name.into(),
                Value::Real(*coefficient_nm_s_per_rad),
            );
            e::LOAD_SPEED_PROPORTIONAL
        }
    };
    m.insert(e::LOAD_KIND.name.into(), Value::Integer(kind.into()));
}

/// The in-process element an Element.fmu component with these start values is (the inverse
/// of [`element_fmu_start`]); None if they do not describe one.
pub fn kind_from_element_fmu_start(m: &BTreeMap<String, Value>) -> Option<Kind> {
    use model_description::element as e;
    let real = |n: &str| match m.get(n) {
        Some(Value::Real(x)) => Some(*x),
        Some(Value::Integer(x)) => Some(*x as f64),
        _ => None,
    };
    let r = |n: &str| real(n).unwrap_or(0.0);
    let int = |n: &str| match m.get(n) {
        Some(Value::Integer(x)) => i32::try_from(*x).ok(),
        _ => None,
    };
    let speed = || StepRamp {
        start_s: r(e::SPEED_RAMP_START.name),
        from: r(e::SPEED_FROM.name),
        end_s: r(e::SPEED_RAMP_END.name),
        to: r(e::SPEED_TO.name),
    };
    let load = || match int(e::LOAD_KIND.name).unwrap_or(e::LOAD_CONSTANT) {
        e::LOAD_STEP => LoadTorque::Step {
            torque: StepRamp {
                start_s: r(e::LOAD_RAMP_START.name),
                from: r(e::LOAD_FROM.name),
                end_s: r(e::LOAD_RAMP_END.name),
                to: r(e::LOAD_TO.name),
            },
        },
        e::LOAD_SPEED_PROPORTIONAL => LoadTorque::SpeedProportional {
            coefficient_nm_s_per_rad: r(e::LOAD_COEFFICIENT.name),
        },
        _ => LoadTorque::Constant {
            torque_nm: r(e::LOAD_TORQUE.name),
        },
    };
    Some(match int(e::ELEMENT.name)? {
        e::SPEED_SOURCE => Kind::SpeedSource {
            speed: speed(),
            angle_offset_rad: r(e::ANGLE_OFFSET.name),
        },
        e::PI_MOTOR => Kind::PiMotor {
            speed: speed(),
            inertia_kg_m2: real(e::INERTIA_PARAM.name)?,
            kp_nm_s_per_rad: r(e::KP.name),
            ki_nm_per_rad: r(e::KI.name),
            torque_limit_nm: r(e::TORQUE_LIMIT.name),
            start: [
                r(e::PHI_START.name),
                r(e::W_START.name),
                r(e::INTEGRAL_START.name),
            ],
        },
        e::SHAFT => Kind::Shaft {
            shaft: Shaft {
                stiffness_nm_per_rad: real(e::STIFFNESS.name)?,
                damping_nm_s_per_rad: r(e::DAMPING.name),
            },
        },
        e::INERTIA => Kind::Inertia {
            inertia_kg_m2: real(e::INERTIA_PARAM.name)?,
            load: load(),
            start: [r(e::PHI_START.name), r(e::W_START.name)],
        },
        e::TORQUE_SOURCE => Kind::Torque { law: load() },
        _ => return None,
    })
}

/// The start values of Element.fmu that make it the in-process element `kind` (None for an
/// FMU).
pub fn element_fmu_start(kind: &Kind) -> Option<BTreeMap<String, Value>> {
    use model_description::element as e;
    let mut m = BTreeMap::new();
    let speed = [
        e::SPEED_RAMP_START.name,
        e::SPEED_FROM.name,
        e::SPEED_RAMP_END.name,
        e::SPEED_TO.name,
    ];
    let code = match kind {
        Kind::Fmu { .. } => return None,
        Kind::SpeedSource {
            speed: r,
            angle_offset_rad,
        } => {
            ramp_start(&mut m, r, speed);
            m.insert(e::ANGLE_OFFSET.name.into(), Value::Real(*angle_offset_rad));
            e::SPEED_SOURCE
        }
        Kind::PiMotor {
            speed: r,
            inertia_kg_m2,
            kp_nm_s_per_rad,
            ki_nm_per_rad,
            torque_limit_nm,
            start,
        } => {
            ramp_start(&mut m, r, speed);
            for (n, x) in [
                (e::INERTIA_PARAM.name, *inertia_kg_m2),
                (e::KP.name, *kp_nm_s_per_rad),
                (e::KI.name, *ki_nm_per_rad),
                (e::TORQUE_LIMIT.name, *torque_limit_nm),
                (e::PHI_START.name, start[0]),
                (e::W_START.name, start[1]),
                (e::INTEGRAL_START.name, start[2]),
            ] {
                m.insert(n.into(), Value::Real(x));
            }
            e::PI_MOTOR
        }
        Kind::Shaft { shaft } => {
            m.insert(
                e::STIFFNESS.name.into(),
                Value::Real(shaft.stiffness_nm_per_rad),
            );
            m.insert(
                e::DAMPING.name.into(),
                Value::Real(shaft.damping_nm_s_per_rad),
            );
            e::SHAFT
        }
        Kind::Inertia {
            inertia_kg_m2,
            load,
            start,
        } => {
            m.insert(e::INERTIA_PARAM.name.into(), Value::Real(*inertia_kg_m2));
            m.insert(e::PHI_START.name.into(), Value::Real(start[0]));
            m.insert(e::W_START.name.into(), Value::Real(start[1]));
            load_start(&mut m, load);
            e::INERTIA
        }
        Kind::Torque { law } => {
            load_start(&mut m, law);
            e::TORQUE_SOURCE
        }
    };
    m.insert(e::ELEMENT.name.into(), Value::Integer(code.into()));
    Some(m)
}

/// `"component.variable"` split at the first dot.
pub fn split(path: &str) -> Option<(&str, &str)> {
    path.split_once('.')
        .filter(|(c, v)| !c.is_empty() && !v.is_empty())
}

impl Plan {
    /// The component named `name`.
    pub fn component(&self, name: &str) -> Option<&ComponentPlan> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Checks the plan against its instantiated components (same order) and returns every
    /// problem: unknown components or variables, wrong causality or type, inputs fed twice,
    /// inputs neither connected nor given a start value, bad start values.
    pub fn check(&self, comps: &[Box<dyn Component>]) -> Vec<String> {
        let mut errors = Vec::new();
        let mut names = HashSet::new();
        for c in &self.components {
            if !names.insert(c.name.as_str()) {
                errors.push(format!("component {:?} is declared twice", c.name));
            }
        }
        if !(self.step_s.is_finite() && self.step_s > 0.0) {
            errors.push(format!(
                "step_s = {}: must be a finite number > 0 (s)",
                self.step_s
            ));
        }
        let index = |name: &str| self.components.iter().position(|c| c.name == name);
        let mut fed: HashSet<(usize, usize)> = HashSet::new();
        let endpoint = |path: &str, want: Causality, errors: &mut Vec<String>| {
            let Some((c, v)) = split(path) else {
                errors.push(format!("{path:?} is not of the form component.variable"));
                return None;
            };
            let Some(ci) = index(c) else {
                errors.push(format!(
                    "{path}: no component {c:?} (components: {})",
                    self.names()
                ));
                return None;
            };
            let vars = comps[ci].variables();
            let Some(vi) = vars.iter().position(|x| x.name == v) else {
                errors.push(format!(
                    "{path}: component {c} has no variable {v:?} ({}s: {})",
                    if want == Causality::Input {
                        "input"
                    } else {
                        "output"
                    },
                    vars.iter()
                        .filter(|x| x.causality == want)
                        .map(|x| x.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
                return None;
            };
            if vars[vi].causality != want {
                errors.push(format!(
                    "{path} is an {:?}, not an {want:?}",
                    vars[vi].causality
                ));
                return None;
            }
            if vars[vi].kind != VarKind::Real && want == Causality::Input {
                errors.push(format!(
                    "{path} is {:?}: only Real inputs can be connected",
                    vars[vi].kind
                ));
                return None;
            }
            Some((ci, vi))
        };
        for conn in &self.connections {
            endpoint(&conn.from, Causality::Output, &mut errors);
            if let Some(to) = endpoint(&conn.to, Causality::Input, &mut errors) {
                if !fed.insert(to) {
                    errors.push(format!("{} is fed by more than one connection", conn.to));
                }
            }
        }
        for (ci, (c, comp)) in self.components.iter().zip(comps).enumerate() {
            let vars = comp.variables();
            for name in c.start.keys() {
                match vars.iter().find(|v| &v.name == name) {
                    None => errors.push(format!(
                        "{}.{name}: no such variable for a start value",
                        c.name
                    )),
                    Some(v) if v.causality == Causality::Output => errors.push(format!(
                        "{}.{name} is an output: it cannot take a start value",
                        c.name
                    )),
                    _ => {}
                }
            }
            for (vi, v) in vars.iter().enumerate() {
                if v.causality == Causality::Input
                    && !fed.contains(&(ci, vi))
                    && !c.start.contains_key(&v.name)
                    && !v.has_start
                {
                    errors.push(format!(
                        "{}.{} is an input with no connection and no start value",
                        c.name, v.name
                    ));
                }
            }
        }
        errors
    }

    /// The same system with every in-process element replaced by an Element.fmu instance
    /// carrying its parameters as start values: a plan of FMUs only, for other tools (the
    /// .ssp/OSP files, fmpy). It runs the same equations.
    pub fn with_element_fmus(&self) -> Plan {
        let mut p = self.clone();
        for c in &mut p.components {
            if let Some(start) = element_fmu_start(&c.kind) {
                c.kind = Kind::Fmu {
                    model: ELEMENT_FMU.into(),
                    rates: vec![("phi".into(), "w".into())],
                };
                c.start = start;
            }
        }
        p
    }

    fn names(&self) -> String {
        self.components
            .iter()
            .map(|c| c.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }
}
