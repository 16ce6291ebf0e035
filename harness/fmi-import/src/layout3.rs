//! How the scalar view of an FMI 3.0 model description maps back to its variables: built by
//! `model_description3`, used by the FMI 3.0 instance to address whole arrays.

use crate::values::Values;

/// At most this many scalars in the view, and elements in any one array at run time: a
/// hostile model description or structural parameter cannot make the importer allocate more.
pub(crate) const MAX_ELEMENTS: usize = 1 << 20;

/// How the crate maps the scalar view back to FMI 3.0 variables.
#[derive(Debug)]
pub(crate) struct Layout3 {
    /// Every FMI 3.0 variable but Binary and Clock ones, in document order.
    pub vars: Vec<Var3>,
    /// Indexed by synthetic value reference.
    pub scalars: Vec<Scalar3>,
}

#[derive(Debug)]
pub(crate) struct Var3 {
    pub name: String,
    pub vr: u32,
    /// "Float64", ... as in the XML.
    pub type_name: &'static str,
    pub structural: bool,
    pub dims: Vec<Dim3>,
    /// The dimensions the scalar view was expanded with (from start values).
    pub view_dims: Vec<usize>,
    /// As in the XML: none, one or one per element of `view_dims`.
    pub start: Values,
    /// Variables whose dimensions this (structural parameter) gives.
    pub sizes: Vec<usize>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Dim3 {
    Fixed(usize),
    /// The value of the variable at this index of [`Layout3::vars`].
    Param(usize),
}

/// A scalar of the view: element `elem` (row-major in the variable's `view_dims`) of `var`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Scalar3 {
    pub var: usize,
    pub elem: usize,
}

impl Var3 {
    pub(crate) fn is_array(&self) -> bool {
        !self.dims.is_empty()
    }
}

/// `i1,i2,..` (1-based) of element `flat` in `dims`, row-major.
pub(crate) fn element_label(dims: &[usize], flat: usize) -> String {
    let mut idx = vec![0usize; dims.len()];
    let mut r = flat;
    for k in (0..dims.len()).rev() {
        let d = dims[k].max(1);
        idx[k] = r % d + 1;
        r /= d;
    }
    idx.iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(",")
}
