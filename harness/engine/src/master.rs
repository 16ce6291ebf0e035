//! The master algorithm.
//!
//! Components step one after another in plan order over each communication step [t, t + h].
//! Each input gets a value at t and a rate: from a component that has already stepped, the
//! value at t and the secant to its value at t + h (Gauss–Seidel); from one that has not, its
//! value at t and, as rate, the output declared as its derivative (φ → ω) or else the backward
//! difference over the last step. A receiver that can interpolate inputs ramps them by those
//! rates (FMI's `fmi2SetRealInputDerivatives`). Components with direct feedthrough (a shaft,
//! a torque law, an FMU's algebraic outputs) are read right after their inputs are set, so
//! that their outputs at t come from the actual inputs at t.

use std::collections::HashMap;

use fmi_import::Fmu;

use crate::component::{Causality, Component};
use crate::elements::InProcess;
use crate::fmu::FmuComponent;
use crate::plan::{split, Kind, Plan};
use crate::Error;

/// A variable read every step, for observers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Handle {
    comp: usize,
    pos: usize,
}

#[derive(Debug, Clone)]
struct Link {
    src: usize,
    src_pos: usize,
    rate_pos: Option<usize>,
}

/// Per component: which outputs are read, their values now and one step ago, its input links.
#[derive(Debug, Default)]
struct Slot {
    read: Vec<usize>,
    at: HashMap<usize, usize>,
    cur: Vec<f64>,
    prev: Vec<f64>,
    links: Vec<Link>,
    in_idx: Vec<usize>,
    in_val: Vec<f64>,
    in_rate: Vec<f64>,
    feedthrough: bool,
}

impl Slot {
    fn read_pos(&mut self, var: usize) -> usize {
        *self.at.entry(var).or_insert_with(|| {
            self.read.push(var);
            self.cur.push(0.0);
            self.prev.push(0.0);
            self.read.len() - 1
        })
    }
}

/// A running system.
pub struct System {
    pub plan: Plan,
    comps: Vec<Box<dyn Component>>,
    slots: Vec<Slot>,
    /// Current time, s.
    t: f64,
    h: f64,
    stepped: bool,
}

/// The FMU of `model` among `fmus` (by model identifier).
fn fmu_for<'a>(fmus: &'a [Fmu], model: &str) -> Option<&'a Fmu> {
    fmus.iter()
        .find(|f| f.model_description().co_simulation.model_identifier == model)
}

fn instantiate(plan: &Plan, fmus: &[Fmu], t0: f64) -> Result<Vec<Box<dyn Component>>, Error> {
    plan.components
        .iter()
        .map(|c| -> Result<Box<dyn Component>, Error> {
            Ok(match &c.kind {
                Kind::Fmu { model, rates } => {
                    let fmu = fmu_for(fmus, model).ok_or_else(|| Error::MissingFmu {
                        component: c.name.clone(),
                        model: model.clone(),
                        supplied: fmus
                            .iter()
                            .map(|f| f.model_description().co_simulation.model_identifier.clone())
                            .collect::<Vec<_>>()
                            .join(", "),
                    })?;
                    Box::new(
                        FmuComponent::new(fmu, &c.name, t0, rates).map_err(|source| {
                            Error::Fmi {
                                component: c.name.clone(),
                                source: Box::new(source),
                            }
                        })?,
                    )
                }
                _ => Box::new(InProcess::new(
                    c.kind
                        .element()
                        .expect("Kind::element builds every kind but an FMU"),
                )),
            })
        })
        .collect()
}

impl System {
    /// Instantiates and initializes `plan` at t = 0 with the FMUs in `fmus` (matched to the
    /// plan's components by model identifier). Every problem of the plan is reported at once.
    pub fn new(plan: Plan, fmus: &[Fmu]) -> Result<Self, Error> {
        Self::with_checks(plan, fmus, |_| Vec::new(), |_| Ok(()))
    }

    /// [`System::new`] with the caller's checks of what the engine does not know (a harness's
    /// observers, the limits of the physics it chose): `problems` are listed with the
    /// engine's own in one [`Error::Plan`]; `accept` then refuses a valid plan that cannot
    /// run, before any component is initialized.
    pub fn with_checks<E: From<Error>>(
        plan: Plan,
        fmus: &[Fmu],
        problems: impl FnOnce(&Plan) -> Vec<String>,
        accept: impl FnOnce(&Plan) -> Result<(), E>,
    ) -> Result<Self, E> {
        let t0 = 0.0;
        let comps = instantiate(&plan, fmus, t0)?;
        let mut errors = plan.check(&comps);
        errors.extend(problems(&plan));
        if !errors.is_empty() {
            return Err(Error::Plan(errors).into());
        }
        accept(&plan)?;
        Ok(Self::connect(plan, comps, t0)?)
    }

    /// Wires the checked `comps` of `plan`, sets their start values and initializes them at
    /// `t0` s.
    fn connect(plan: Plan, mut comps: Vec<Box<dyn Component>>, t0: f64) -> Result<Self, Error> {
        let index = |name: &str| plan.components.iter().position(|c| c.name == name);
        let mut slots: Vec<Slot> = comps
            .iter()
            .map(|c| Slot {
                feedthrough: c.has_direct_feedthrough(),
                ..Slot::default()
            })
            .collect();
        for conn in &plan.connections {
            let (sc, sv) = split(&conn.from).expect("checked");
            let (dc, dv) = split(&conn.to).expect("checked");
            let (si, di) = (index(sc).expect("checked"), index(dc).expect("checked"));
            let src_var = comps[si]
                .variables()
                .iter()
                .position(|v| v.name == sv)
                .expect("checked");
            let dst_var = comps[di]
                .variables()
                .iter()
                .position(|v| v.name == dv)
                .expect("checked");
            let derivative = comps[si].variables()[src_var].derivative;
            let src_pos = slots[si].read_pos(src_var);
            let rate_pos = derivative.map(|d| slots[si].read_pos(d));
            let slot = &mut slots[di];
            slot.links.push(Link {
                src: si,
                src_pos,
                rate_pos,
            });
            slot.in_idx.push(dst_var);
        }
        for s in &mut slots {
            let n = s.in_idx.len();
            s.in_val = vec![0.0; n];
            s.in_rate = vec![0.0; n];
        }
        for (ci, c) in plan.components.iter().enumerate() {
            let vars = comps[ci].variables().to_vec();
            for (name, value) in &c.start {
                let vi = vars.iter().position(|v| &v.name == name).expect("checked");
                comps[ci].set_start(vi, *value).map_err(|e| {
                    Error::in_component(
                        &c.name,
                        Error::Start {
                            variable: name.clone(),
                            source: Box::new(e),
                        },
                    )
                })?;
            }
        }
        let step_s = plan.step_s;
        let mut sys = Self {
            plan,
            comps,
            slots,
            t: t0,
            h: step_s,
            stepped: false,
        };
        // Components without direct feedthrough start from their own start values; the others
        // then follow from those, in plan order.
        let mut initialized = vec![false; sys.comps.len()];
        for pass_feedthrough in [false, true] {
            for ci in 0..sys.comps.len() {
                if sys.slots[ci].feedthrough != pass_feedthrough {
                    continue;
                }
                if pass_feedthrough {
                    // Inputs from components already initialized; the others keep their
                    // start values.
                    let s = &sys.slots[ci];
                    let (idx, val): (Vec<usize>, Vec<f64>) = s
                        .links
                        .iter()
                        .zip(&s.in_idx)
                        .filter(|(l, _)| initialized[l.src])
                        .map(|(l, &i)| (i, sys.slots[l.src].cur[l.src_pos]))
                        .unzip();
                    if !idx.is_empty() {
                        let zeros = vec![0.0; idx.len()];
                        sys.comps[ci]
                            .set_inputs(&idx, &val, &zeros)
                            .map_err(|e| Error::in_component(&sys.plan.components[ci].name, e))?;
                    }
                }
                sys.comps[ci]
                    .initialize(t0)
                    .map_err(|e| Error::in_component(&sys.plan.components[ci].name, e))?;
                sys.read(ci)?;
                initialized[ci] = true;
            }
        }
        for s in &mut sys.slots {
            s.prev.clone_from(&s.cur);
        }
        Ok(sys)
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The communication step, s.
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// A handle to output `path` ("component.variable"), read every step from now on.
    pub fn handle(&mut self, path: &str) -> Result<Handle, Error> {
        let bad = |m: String| Error::Plan(vec![m]);
        let (c, v) = split(path)
            .ok_or_else(|| bad(format!("{path:?} is not of the form component.variable")))?;
        let ci = self
            .plan
            .components
            .iter()
            .position(|x| x.name == c)
            .ok_or_else(|| bad(format!("{path}: no component {c:?}")))?;
        let vi = self.comps[ci]
            .variables()
            .iter()
            .position(|x| x.name == v && x.causality == Causality::Output)
            .ok_or_else(|| bad(format!("{path}: component {c} has no output {v:?}")))?;
        let known = self.slots[ci].at.contains_key(&vi);
        let pos = self.slots[ci].read_pos(vi);
        if !known {
            let mut one = [0.0];
            self.comps[ci]
                .get_outputs(&[vi], &mut one)
                .map_err(|e| Error::in_component(c, e))?;
            self.slots[ci].cur[pos] = one[0];
            self.slots[ci].prev[pos] = one[0];
        }
        Ok(Handle { comp: ci, pos })
    }

    /// Handles of several outputs.
    pub fn handles(&mut self, paths: &[String]) -> Result<Vec<Handle>, Error> {
        paths.iter().map(|p| self.handle(p)).collect()
    }

    /// The value of `h` at the current time.
    pub fn value(&self, h: Handle) -> f64 {
        self.slots[h.comp].cur[h.pos]
    }

    /// The outputs whose value one step ago the next step reads (as the backward-difference
    /// rate of an input fed by a component later in the plan order that declares no
    /// derivative), as "component.variable": with the components' states, the whole state of
    /// the stepped system ([`System::history`]).
    pub fn history_paths(&self) -> Vec<String> {
        self.history_sources()
            .into_iter()
            .map(|(src, pos)| {
                let var = self.slots[src].read[pos];
                format!(
                    "{}.{}",
                    self.plan.components[src].name,
                    self.comps[src].variables()[var].name
                )
            })
            .collect()
    }

    /// (component, read position) of each output of [`System::history_paths`], once each.
    fn history_sources(&self) -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> = Vec::new();
        for (dst, slot) in self.slots.iter().enumerate() {
            for l in &slot.links {
                if l.src >= dst && l.rate_pos.is_none() && !out.contains(&(l.src, l.src_pos)) {
                    out.push((l.src, l.src_pos));
                }
            }
        }
        out
    }

    /// The values of [`System::history_paths`] one communication step ago.
    pub fn history(&self) -> Vec<f64> {
        self.history_sources()
            .into_iter()
            .map(|(c, p)| self.slots[c].prev[p])
            .collect()
    }

    /// Sets the values of [`System::history_paths`] one step ago, as if the system had been
    /// stepped to now: what restarting a periodic orbit from its state needs.
    pub fn set_history(&mut self, values: &[f64]) -> Result<(), Error> {
        let sources = self.history_sources();
        if values.len() != sources.len() {
            return Err(Error::Plan(vec![format!(
                "{} history values given, the system has {}",
                values.len(),
                sources.len()
            )]));
        }
        for ((c, p), &v) in sources.into_iter().zip(values) {
            self.slots[c].prev[p] = v;
        }
        self.stepped = true;
        Ok(())
    }

    /// The component named `name`, for type-specific calls.
    pub fn component_mut(&mut self, name: &str) -> Option<&mut dyn Component> {
        let i = self.plan.components.iter().position(|c| c.name == name)?;
        Some(self.comps[i].as_mut())
    }

    /// Input values and rates of component `ci` for the step from the current time; `stepped`
    /// is how many components have already stepped in this round (None at initialization).
    fn gather_inputs(&mut self, ci: usize, stepped: Option<usize>) {
        let h = self.h;
        let have_prev = self.stepped;
        let n = self.slots[ci].links.len();
        for k in 0..n {
            let link = self.slots[ci].links[k].clone();
            let src = &self.slots[link.src];
            let (v, r) = match stepped {
                None => (src.cur[link.src_pos], 0.0),
                Some(done) if link.src < done => {
                    let v0 = src.prev[link.src_pos];
                    (v0, (src.cur[link.src_pos] - v0) / h)
                }
                Some(_) => {
                    let v = src.cur[link.src_pos];
                    let r = match link.rate_pos {
                        Some(rp) => src.cur[rp],
                        None if have_prev => (v - src.prev[link.src_pos]) / h,
                        None => 0.0,
                    };
                    (v, r)
                }
            };
            let slot = &mut self.slots[ci];
            slot.in_val[k] = v;
            slot.in_rate[k] = r;
        }
    }

    fn push_inputs(&mut self, ci: usize) -> Result<(), Error> {
        if self.slots[ci].in_idx.is_empty() {
            return Ok(());
        }
        let s = &self.slots[ci];
        self.comps[ci]
            .set_inputs(&s.in_idx, &s.in_val, &s.in_rate)
            .map_err(|e| Error::in_component(&self.plan.components[ci].name, e))
    }

    fn read(&mut self, ci: usize) -> Result<(), Error> {
        let s = &mut self.slots[ci];
        if s.read.is_empty() {
            return Ok(());
        }
        self.comps[ci]
            .get_outputs(&s.read, &mut s.cur)
            .map_err(|e| Error::in_component(&self.plan.components[ci].name, e))
    }

    /// One communication step.
    pub fn step(&mut self) -> Result<(), Error> {
        let (t, h) = (self.t, self.h);
        for ci in 0..self.comps.len() {
            self.gather_inputs(ci, Some(ci));
            self.push_inputs(ci)?;
            if self.slots[ci].feedthrough {
                // Outputs at t from the actual inputs at t.
                self.read(ci)?;
            }
            let s = &mut self.slots[ci];
            s.prev.clone_from(&s.cur);
            self.comps[ci]
                .do_step(t, h)
                .map_err(|e| Error::in_component(&self.plan.components[ci].name, e))?;
            self.read(ci)?;
        }
        self.t = t + h;
        self.stepped = true;
        Ok(())
    }

    /// Terminates every component.
    pub fn finish(mut self) -> Result<(), Error> {
        for (ci, c) in self.comps.iter_mut().enumerate() {
            c.terminate()
                .map_err(|e| Error::in_component(&self.plan.components[ci].name, e))?;
        }
        Ok(())
    }
}
