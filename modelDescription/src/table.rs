//! The variable table: FMI 2.0 scalar variables declared once, as `const` data.

/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A start value, typed like the variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One declared variable; with `count > 1` an array expanded to `name[1]` … `name[count]`
/// (structured naming), with consecutive value references.
#[derive(Debug, Clone, Copy)]
pub struct VarDef {
    pub name: &'static str,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Start,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub count: u32,
    /// The inputs an output depends on directly (its `dependencies` in ModelStructure): empty
    /// for an output computed from the state alone, `None` for "all of them" (undeclared).
    pub depends_on: Option<&'static [&'static str]>,
    /// The Integer parameter whose value is the number of this array's elements in use: in
    /// FMI 3.0 the array's size, given by that parameter as a structural parameter
    /// (`<Dimension valueReference=…/>`); in FMI 2.0 all `count` elements exist and the model
    /// uses the first ones. `None`: a scalar, or an array of fixed size.
    pub sized_by: Option<&'static str>,
}

impl VarDef {
    /// Whether the variable is an initial unknown of ModelStructure: an output whose initial
    /// value the model computes (`approx` or `calculated`), or a calculated parameter.
    pub fn is_initial_unknown(&self) -> bool {
        (self.causality == Causality::Output
            && matches!(
                self.initial,
                Some(Initial::Approx) | Some(Initial::Calculated)
            ))
            || self.causality == Causality::CalculatedParameter
    }

    const fn new(name: &'static str, ty: VarType, description: &'static str) -> Self {
        let variability = match ty {
            VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Self {
            name,
            ty,
            causality: Causality::Local,
            variability,
            initial: None,
            start: Start::None,
            unit: None,
            min: None,
            max: None,
            description,
            count: 1,
            depends_on: None,
            sized_by: None,
        }
    }
    /// A Real variable.
    pub const fn real(name: &'static str, description: &'static str) -> Self {
        Self::new(name, VarType::Real, description)
    }
    /// An Integer variable.
    pub const fn integer(name: &'static str, description: &'static str) -> Self {
        Self::new(name, VarType::Integer, description)
    }
    /// A Boolean variable.
    pub const fn boolean(name: &'static str, description: &'static str) -> Self {
        Self::new(name, VarType::Boolean, description)
    }
    /// A fixed parameter (set before initialization ends), with an exact start value.
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }
    /// An input; its start value is the value used until the importer sets one.
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self
    }
    /// An output computed by the model (`initial="calculated"`, no start value) from its state
    /// alone: no direct dependency on any input (see [`VarDef::depends_on`]).
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.initial = Some(Initial::Calculated);
        self.depends_on = Some(&[]);
        self
    }
    /// The inputs (by name) this output depends on directly (direct feedthrough).
    pub const fn depends_on(mut self, inputs: &'static [&'static str]) -> Self {
        self.depends_on = Some(inputs);
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    pub const fn start(mut self, value: f64) -> Self {
        self.start = Start::Real(value);
        self
    }
    pub const fn start_int(mut self, value: i32) -> Self {
        self.start = Start::Integer(value);
        self
    }
    pub const fn start_bool(mut self, value: bool) -> Self {
        self.start = Start::Boolean(value);
        self
    }
    /// Declares an array of `count` elements (`name[1]` … `name[count]`).
    pub const fn array(mut self, count: u32) -> Self {
        self.count = count;
        self
    }
    /// Declares that the Integer parameter `count_parameter` says how many elements of this
    /// array are in use (see [`VarDef::sized_by`]).
    pub const fn sized_by(mut self, count_parameter: &'static str) -> Self {
        self.sized_by = Some(count_parameter);
        self
    }
    /// The FMI name of element `i` (0-based) of this variable.
    pub fn element_name(&self, i: u32) -> String {
        if self.count == 1 {
            self.name.to_string()
        } else {
            format!("{}[{}]", self.name, i + 1)
        }
    }
    /// True where an importer may set the variable before initialization ends.
    pub fn settable_before_init(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
    /// True where an importer may set the variable during stepping.
    pub fn settable_while_stepping(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// A handle on a declared variable: its first value reference and its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VarRef {
    /// Position of the declaration in the table.
    pub index: usize,
    /// Value reference of the first (or only) element.
    pub vr: u32,
    /// Number of elements (1 for a scalar).
    pub count: u32,
    /// The variable's name (without an array index).
    pub name: &'static str,
    /// Its unit, if it has one.
    pub unit: Option<&'static str>,
}

impl VarRef {
    /// The handle of `vars[index]`: value references are assigned by position, each array
    /// taking `count` consecutive ones.
    pub const fn at(vars: &'static [VarDef], index: usize) -> Self {
        let mut vr = 0u32;
        let mut i = 0;
        while i < index {
            vr += vars[i].count;
            i += 1;
        }
        Self {
            index,
            vr,
            count: vars[index].count,
            name: vars[index].name,
            unit: vars[index].unit,
        }
    }
    /// The value reference of element `i` (0-based); panics (at compile time in const
    /// contexts) when out of range.
    pub const fn element(self, i: u32) -> u32 {
        assert!(i < self.count, "array element out of range");
        self.vr + i
    }
}

/// A unit in `UnitDefinitions`, with its SI base-unit exponents.
#[derive(Debug, Clone, Copy)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

/// The `DefaultExperiment` element.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    /// s
    pub start_time: f64,
    /// s
    pub stop_time: f64,
    /// s
    pub step_size: f64,
}

/// Co-simulation capability flags the FMU declares.
#[derive(Debug, Clone, Copy)]
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

impl Capabilities {
    /// What an FMU built on the `fmi2-slave` layer provides: variable steps, first-order
    /// input interpolation, FMU state get/set and serialization; no output derivatives, no
    /// directional derivatives.
    pub const SLAVE_LAYER: Capabilities = Capabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    };
}

/// The log categories of the `fmi2-slave` layer, (name, description), in the order of its
/// `Category` enum.
pub const SLAVE_LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: invalid parameters, wrong calls, failed steps",
    ),
    ("logStatusWarning", "Warnings"),
    ("logEvents", "Initialization and step summaries"),
];

/// What the XML says about the model besides its variables.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub default_experiment: DefaultExperiment,
    pub capabilities: Capabilities,
    /// (name, description) of each log category.
    pub log_categories: &'static [(&'static str, &'static str)],
    pub units: &'static [Unit],
}

/// A model's complete declaration.
#[derive(Debug, Clone, Copy)]
pub struct VariableTable {
    pub info: ModelInfo,
    pub vars: &'static [VarDef],
}

impl VariableTable {
    /// Total number of scalar variables (value references are `0..len`).
    pub fn scalar_count(&self) -> u32 {
        self.vars.iter().map(|v| v.count).sum()
    }
    /// Every scalar variable in value-reference order: (value reference, declaration, element).
    pub fn scalars(&self) -> impl Iterator<Item = (u32, &'static VarDef, u32)> + '_ {
        self.vars
            .iter()
            .scan(0u32, |vr, def| {
                let first = *vr;
                *vr += def.count;
                Some((first, def))
            })
            .flat_map(|(first, def)| (0..def.count).map(move |i| (first + i, def, i)))
    }
    /// The declaration holding value reference `vr`, with the element index.
    pub fn lookup(&self, vr: u32) -> Option<(&'static VarDef, u32)> {
        let mut first = 0u32;
        for def in self.vars {
            if vr < first + def.count {
                return Some((def, vr - first));
            }
            first += def.count;
        }
        None
    }
    /// True when some array's size is given by `def` (an FMI 3.0 structural parameter).
    pub fn is_structural(&self, def: &VarDef) -> bool {
        self.vars.iter().any(|v| v.sized_by == Some(def.name))
    }
    /// The arrays whose size `def` gives.
    pub fn sized_arrays<'a>(
        &'a self,
        def: &'a VarDef,
    ) -> impl Iterator<Item = (usize, &'static VarDef)> + 'a {
        self.vars
            .iter()
            .enumerate()
            .filter(move |(_, v)| v.sized_by == Some(def.name))
    }
    /// The handle of the variable declared as `name` (an array without its `[i]`).
    pub fn var(&self, name: &str) -> Option<VarRef> {
        let index = self.vars.iter().position(|d| d.name == name)?;
        Some(VarRef::at(self.vars, index))
    }
    /// The value reference of a scalar variable by its FMI name (e.g. `k_cos[3]`).
    pub fn vr_by_name(&self, name: &str) -> Option<u32> {
        self.scalars()
            .find(|(_, def, i)| def.element_name(*i) == name)
            .map(|(vr, _, _)| vr)
    }
}

/// Declares a model's variables: one `const` [`VarRef`] per entry and the `VARIABLES` slice,
/// in declaration order. Value references follow from the order.
#[macro_export]
macro_rules! variables {
    ( $( $(#[doc = $doc:expr])* $id:ident = $def:expr ; )* ) => {
        /// All declared variables, in value-reference order.
        pub const VARIABLES: &[$crate::VarDef] = &[ $( $def ),* ];
        #[allow(non_camel_case_types, clippy::upper_case_acronyms, dead_code)]
        #[repr(usize)]
        enum Position { $( $id ),* }
        $(
            $(#[doc = $doc])*
            pub const $id: $crate::VarRef = $crate::VarRef::at(VARIABLES, Position::$id as usize);
        )*
    };
}
