#![doc = include_str!("../README.md")]

use fmi2_slave::{Model, ModelError, Store};
use gear_drivetrain::elements::{
    AnyElement, Element, Inertia, PiMotor, ShaftElement, SpeedSource, TorqueSource,
};
use gear_drivetrain::{LoadTorque, Shaft, StepRamp};
use model_description::element as v;
use model_description::{VarRef, VariableTable};
use serde::{Deserialize, Serialize};

/// Inputs in the order of `gear_drivetrain::elements::INPUTS`.
const INPUTS: [VarRef; 6] = [
    v::TORQUE_IN,
    v::SPEED_IN,
    v::PHI_A,
    v::W_A,
    v::PHI_B,
    v::W_B,
];
/// Outputs in the order of `gear_drivetrain::elements::OUTPUTS`.
const OUTPUTS: [VarRef; 4] = [v::PHI, v::W, v::TORQUE, v::COMMAND];

/// The model: the element, once initialized.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ElementModel {
    element: Option<AnyElement>,
}

fn invalid(name: &str, value: f64, unit: &str, allowed: &str) -> ModelError {
    ModelError::Invalid(format!("{name} = {value} {unit}: {allowed}"))
}

fn positive(store: &Store, var: VarRef) -> Result<f64, ModelError> {
    let x = store.real(var);
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(invalid(
            var.name,
            x,
            var.unit.unwrap_or(""),
            "must be a finite number > 0",
        ))
    }
}

fn finite(store: &Store, var: VarRef) -> Result<f64, ModelError> {
    let x = store.real(var);
    if x.is_finite() {
        Ok(x)
    } else {
        Err(invalid(
            var.name,
            x,
            var.unit.unwrap_or(""),
            "must be a finite number",
        ))
    }
}

fn speed_ramp(store: &Store) -> Result<StepRamp, ModelError> {
    let ramp = StepRamp {
        start_s: finite(store, v::SPEED_RAMP_START)?,
        from: finite(store, v::SPEED_FROM)?,
        end_s: finite(store, v::SPEED_RAMP_END)?,
        to: finite(store, v::SPEED_TO)?,
    };
    if ramp.end_s < ramp.start_s {
        return Err(invalid(
            v::SPEED_RAMP_END.name,
            ramp.end_s,
            "s",
            &format!("must not be before {}", v::SPEED_RAMP_START.name),
        ));
    }
    Ok(ramp)
}

fn load_law(store: &Store) -> Result<LoadTorque, ModelError> {
    Ok(match store.integer(v::LOAD_KIND) {
        v::LOAD_CONSTANT => LoadTorque::Constant {
            torque_nm: finite(store, v::LOAD_TORQUE)?,
        },
        v::LOAD_STEP => {
            let torque = StepRamp {
                start_s: finite(store, v::LOAD_RAMP_START)?,
                from: finite(store, v::LOAD_FROM)?,
                end_s: finite(store, v::LOAD_RAMP_END)?,
                to: finite(store, v::LOAD_TO)?,
            };
            if torque.end_s < torque.start_s {
                return Err(invalid(
                    v::LOAD_RAMP_END.name,
                    torque.end_s,
                    "s",
                    &format!("must not be before {}", v::LOAD_RAMP_START.name),
                ));
            }
            LoadTorque::Step { torque }
        }
        v::LOAD_SPEED_PROPORTIONAL => LoadTorque::SpeedProportional {
            coefficient_nm_s_per_rad: finite(store, v::LOAD_COEFFICIENT)?,
        },
        k => {
            return Err(invalid(
                v::LOAD_KIND.name,
                f64::from(k),
                "",
                "must be 0 (constant), 1 (STEP ramp) or 2 (speed-proportional)",
            ))
        }
    })
}

/// The element the parameters describe, checked.
fn element(store: &Store) -> Result<AnyElement, ModelError> {
    Ok(match store.integer(v::ELEMENT) {
        v::SPEED_SOURCE => AnyElement::SpeedSource(SpeedSource::new(
            speed_ramp(store)?,
            finite(store, v::ANGLE_OFFSET)?,
        )),
        v::PI_MOTOR => AnyElement::PiMotor(PiMotor::new(
            speed_ramp(store)?,
            positive(store, v::INERTIA_PARAM)?,
            finite(store, v::KP)?,
            finite(store, v::KI)?,
            positive(store, v::TORQUE_LIMIT)?,
            [
                finite(store, v::PHI_START)?,
                finite(store, v::W_START)?,
                finite(store, v::INTEGRAL_START)?,
            ],
        )),
        v::SHAFT => AnyElement::Shaft(ShaftElement::new(Shaft {
            stiffness_nm_per_rad: positive(store, v::STIFFNESS)?,
            damping_nm_s_per_rad: finite(store, v::DAMPING)?,
        })),
        v::INERTIA => AnyElement::Inertia(Inertia::new(
            positive(store, v::INERTIA_PARAM)?,
            load_law(store)?,
            [finite(store, v::PHI_START)?, finite(store, v::W_START)?],
        )),
        v::TORQUE_SOURCE => AnyElement::Torque(TorqueSource::new(load_law(store)?)),
        k => return Err(invalid(
            v::ELEMENT.name,
            f64::from(k),
            "",
            "must be 0 (speed source), 1 (PI motor), 2 (shaft), 3 (inertia) or 4 (torque source)",
        )),
    })
}

/// The inputs at `t` and their rates: the derivatives the importer set, else an angle follows
/// its speed input and the others are held.
fn inputs(store: &Store, t: f64) -> ([f64; 6], [f64; 6]) {
    let value = INPUTS.map(|var| store.input(var, t));
    let mut rate = INPUTS.map(|var| store.input_derivative(var).unwrap_or(0.0));
    for (phi, w) in [(2, 3), (4, 5)] {
        if store.input_derivative(INPUTS[phi]).is_none() {
            rate[phi] = value[w];
        }
    }
    (value, rate)
}

fn write(store: &mut Store, e: &AnyElement) -> Result<(), ModelError> {
    let out = e.outputs();
    if let Some(bad) = out.iter().position(|x| !x.is_finite()) {
        return Err(ModelError::StepFailed(format!(
            "output {} = {} is not finite",
            model_description::element::TABLE.vars[OUTPUTS[bad].index].name,
            out[bad]
        )));
    }
    for (var, x) in OUTPUTS.iter().zip(out) {
        store.set_real(*var, x);
    }
    Ok(())
}

impl Model for ElementModel {
    const TABLE: VariableTable = v::TABLE;

    fn new() -> Self {
        Self { element: None }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let mut e = element(store)?;
        e.initialize(start_time);
        let (value, rate) = inputs(store, start_time);
        e.set_inputs(&value, &rate);
        write(store, &e)?;
        self.element = Some(e);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let e = self
            .element
            .as_mut()
            .ok_or_else(|| ModelError::StepFailed("the model is not initialized".into()))?;
        let (value, rate) = inputs(store, t);
        e.set_inputs(&value, &rate);
        e.step(t, h);
        write(store, e)
    }

    /// The restored parameters pass initialization's checks and describe the restored element;
    /// its outputs are finite.
    fn validate_restored(&mut self, store: &mut Store) -> Result<(), ModelError> {
        if let Some(e) = &self.element {
            // The parameters come from the checked store, only the state from the snapshot:
            // a state whose element internals were edited cannot bring them back.
            let rebuilt = e.rebuilt_on(&element(store)?).ok_or_else(|| {
                ModelError::Invalid(
                    "the restored element is not the kind its parameters describe".into(),
                )
            })?;
            if rebuilt.outputs().iter().any(|x| !x.is_finite()) {
                return Err(ModelError::Invalid(
                    "the restored element's outputs are not finite".into(),
                ));
            }
            self.element = Some(rebuilt);
        }
        Ok(())
    }

    /// A shaft's and a torque source's outputs follow their inputs directly.
    fn update_outputs(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        if let Some(e) = self.element.as_mut() {
            if e.is_algebraic() {
                let (value, rate) = inputs(store, t);
                e.set_inputs(&value, &rate);
                write(store, e)?;
            }
        }
        Ok(())
    }
}

fmi2_slave::export_fmi2!(crate::ElementModel);

#[cfg(test)]
mod tests {
    use super::*;

    /// An inertia element under a 2 N·m input torque, initialized and stepped once.
    fn stepped() -> (ElementModel, Store) {
        let mut store = Store::from_table(&v::TABLE);
        store.set_integer(v::ELEMENT, v::INERTIA);
        store.set_real(v::INERTIA_PARAM, 0.5);
        store.set_real(v::TORQUE_IN, 2.0);
        let mut m = ElementModel::new();
        m.initialize(&mut store, 0.0).unwrap();
        m.do_step(&mut store, 0.0, 1e-3).unwrap();
        (m, store)
    }

    /// A restored element takes its parameters from the store, only its state from the
    /// snapshot: an edited inertia inside the snapshot changes nothing.
    #[test]
    fn a_restored_element_is_rebuilt_on_its_checked_parameters() {
        let (honest, store) = stepped();
        let mut forged = honest.clone();
        if let Some(AnyElement::Inertia(i)) = forged.element.as_mut() {
            i.inertia_kg_m2 = 50.0;
        }
        let step = |mut m: ElementModel, mut store: Store| {
            m.validate_restored(&mut store).unwrap();
            m.do_step(&mut store, 1e-3, 1e-3).unwrap();
            store.real(v::W)
        };
        let (a, b) = (step(honest, store.clone()), step(forged, store.clone()));
        assert_eq!(a, b, "the forged inertia changed the result");
        assert!(
            (a - 2.0 / 0.5 * 2e-3).abs() < 1e-12,
            "w = {a} rad/s after 2 ms at 4 rad/s²"
        );
        // Parameters that describe another kind are refused.
        let (mut m, mut other) = stepped();
        other.set_integer(v::ELEMENT, v::SHAFT);
        other.set_real(v::STIFFNESS, 1e3);
        assert!(m.validate_restored(&mut other).is_err());
    }

    /// The element's inputs and outputs are the drivetrain's, in its order: the variable table
    /// names them, `gear_drivetrain` indexes them.
    #[test]
    fn variables_follow_the_drivetrain_order() {
        use gear_drivetrain::elements;
        assert_eq!(INPUTS.map(|var| var.name), elements::INPUTS);
        assert_eq!(OUTPUTS.map(|var| var.name), elements::OUTPUTS);
    }
}
