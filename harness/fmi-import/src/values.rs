//! Typed value arrays of FMI 3.0 variables: start values parsed from the model description and
//! the shadow copy an instance keeps of each array it sets (FMI 3.0 sets whole arrays).

use std::ffi::CString;

/// The values of one FMI 3.0 variable, in its own C type (fmi3Boolean as a byte 0/1).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Values {
    F32(Vec<f32>),
    F64(Vec<f64>),
    I8(Vec<i8>),
    U8(Vec<u8>),
    I16(Vec<i16>),
    U16(Vec<u16>),
    I32(Vec<i32>),
    U32(Vec<u32>),
    I64(Vec<i64>),
    U64(Vec<u64>),
    Bool(Vec<u8>),
    Str(Vec<CString>),
}

/// `$e` for the vector of whichever variant `$val` is, the result wrapped in the same variant.
macro_rules! map_values {
    ($val:expr, $v:ident => $e:expr) => {
        match $val {
            Values::F32($v) => Values::F32($e),
            Values::F64($v) => Values::F64($e),
            Values::I8($v) => Values::I8($e),
            Values::U8($v) => Values::U8($e),
            Values::I16($v) => Values::I16($e),
            Values::U16($v) => Values::U16($e),
            Values::I32($v) => Values::I32($e),
            Values::U32($v) => Values::U32($e),
            Values::I64($v) => Values::I64($e),
            Values::U64($v) => Values::U64($e),
            Values::Bool($v) => Values::Bool($e),
            Values::Str($v) => Values::Str($e),
        }
    };
}

/// `$e` for the vector of whichever variant `$val` is (same result type in every arm).
macro_rules! each_values {
    ($val:expr, $v:ident => $e:expr) => {
        match $val {
            Values::F32($v) => $e,
            Values::F64($v) => $e,
            Values::I8($v) => $e,
            Values::U8($v) => $e,
            Values::I16($v) => $e,
            Values::U16($v) => $e,
            Values::I32($v) => $e,
            Values::U32($v) => $e,
            Values::I64($v) => $e,
            Values::U64($v) => $e,
            Values::Bool($v) => $e,
            Values::Str($v) => $e,
        }
    };
}

impl Values {
    /// No values of the FMI 3.0 type `type_name` ("Float64", ..., "Boolean", "String";
    /// "Enumeration" is Int64).
    pub(crate) fn empty(type_name: &str) -> Option<Values> {
        Some(match type_name {
            "Float32" => Values::F32(Vec::new()),
            "Float64" => Values::F64(Vec::new()),
            "Int8" => Values::I8(Vec::new()),
            "UInt8" => Values::U8(Vec::new()),
            "Int16" => Values::I16(Vec::new()),
            "UInt16" => Values::U16(Vec::new()),
            "Int32" => Values::I32(Vec::new()),
            "UInt32" => Values::U32(Vec::new()),
            "Int64" | "Enumeration" => Values::I64(Vec::new()),
            "UInt64" => Values::U64(Vec::new()),
            "Boolean" => Values::Bool(Vec::new()),
            "String" => Values::Str(Vec::new()),
            _ => return None,
        })
    }

    /// Appends the value written `token` in the XML; `Err` with what is wrong.
    pub(crate) fn push_token(&mut self, token: &str) -> Result<(), String> {
        fn num<T: std::str::FromStr>(v: &mut Vec<T>, t: &str, what: &str) -> Result<(), String> {
            let x = t
                .parse::<T>()
                .map_err(|_| format!("\"{t}\" is not a {what} value"))?;
            v.push(x);
            Ok(())
        }
        match self {
            Values::F32(v) => num(v, token, "Float32"),
            Values::F64(v) => num(v, token, "Float64"),
            Values::I8(v) => num(v, token, "Int8"),
            Values::U8(v) => num(v, token, "UInt8"),
            Values::I16(v) => num(v, token, "Int16"),
            Values::U16(v) => num(v, token, "UInt16"),
            Values::I32(v) => num(v, token, "Int32"),
            Values::U32(v) => num(v, token, "UInt32"),
            Values::I64(v) => num(v, token, "Int64"),
            Values::U64(v) => num(v, token, "UInt64"),
            Values::Bool(v) => {
                v.push(match token {
                    "true" | "1" => 1,
                    "false" | "0" => 0,
                    _ => return Err(format!("\"{token}\" is not a Boolean value")),
                });
                Ok(())
            }
            Values::Str(v) => {
                let c = CString::new(token).map_err(|_| "a string contains NUL".to_string())?;
                v.push(c);
                Ok(())
            }
        }
    }

    pub(crate) fn len(&self) -> usize {
        each_values!(self, v => v.len())
    }

    /// Element `i` as f64 (Float32/Float64 only).
    pub(crate) fn real(&self, i: usize) -> Option<f64> {
        match self {
            Values::F64(v) => v.get(i).copied(),
            Values::F32(v) => v.get(i).map(|&x| f64::from(x)),
            _ => None,
        }
    }

    /// Element `i` of an integer variable, widened (Int8 ... UInt64).
    pub(crate) fn int(&self, i: usize) -> Option<i128> {
        match self {
            Values::I8(v) => v.get(i).map(|&x| i128::from(x)),
            Values::U8(v) => v.get(i).map(|&x| i128::from(x)),
            Values::I16(v) => v.get(i).map(|&x| i128::from(x)),
            Values::U16(v) => v.get(i).map(|&x| i128::from(x)),
            Values::I32(v) => v.get(i).map(|&x| i128::from(x)),
            Values::U32(v) => v.get(i).map(|&x| i128::from(x)),
            Values::I64(v) => v.get(i).map(|&x| i128::from(x)),
            Values::U64(v) => v.get(i).map(|&x| i128::from(x)),
            _ => None,
        }
    }

    pub(crate) fn boolean(&self, i: usize) -> Option<bool> {
        match self {
            Values::Bool(v) => v.get(i).map(|&b| b != 0),
            _ => None,
        }
    }

    pub(crate) fn string(&self, i: usize) -> Option<String> {
        match self {
            Values::Str(v) => v.get(i).map(|s| s.to_string_lossy().into_owned()),
            _ => None,
        }
    }

    /// Whether this is an integer type (a valid array size).
    pub(crate) fn is_integer(&self) -> bool {
        !matches!(
            self,
            Values::F32(_) | Values::F64(_) | Values::Bool(_) | Values::Str(_)
        )
    }

    /// Sets element `i` to `x`; `Err` names the type `x` does not fit.
    pub(crate) fn set_real(&mut self, i: usize, x: f64) -> Result<(), &'static str> {
        match self {
            Values::F64(v) => v[i] = x,
            // Rounding to the nearest Float32 is the conversion FMI 2.0 callers expect.
            Values::F32(v) => v[i] = x as f32,
            _ => return Err("a Real"),
        }
        Ok(())
    }

    /// Sets element `i` to `x`; `Err` names the type that `x` does not fit.
    pub(crate) fn set_int(&mut self, i: usize, x: i32) -> Result<(), &'static str> {
        fn put<T: TryFrom<i32>>(
            v: &mut [T],
            i: usize,
            x: i32,
            t: &'static str,
        ) -> Result<(), &'static str> {
            v[i] = T::try_from(x).map_err(|_| t)?;
            Ok(())
        }
        match self {
            Values::I8(v) => put(v, i, x, "Int8"),
            Values::U8(v) => put(v, i, x, "UInt8"),
            Values::I16(v) => put(v, i, x, "Int16"),
            Values::U16(v) => put(v, i, x, "UInt16"),
            Values::I32(v) => put(v, i, x, "Int32"),
            Values::U32(v) => put(v, i, x, "UInt32"),
            Values::I64(v) => put(v, i, x, "Int64"),
            Values::U64(v) => put(v, i, x, "UInt64"),
            _ => Err("an Integer"),
        }
    }

    pub(crate) fn set_bool(&mut self, i: usize, x: bool) -> Result<(), &'static str> {
        match self {
            Values::Bool(v) => v[i] = u8::from(x),
            _ => return Err("a Boolean"),
        }
        Ok(())
    }

    pub(crate) fn set_str(&mut self, i: usize, x: CString) -> Result<(), &'static str> {
        match self {
            Values::Str(v) => v[i] = x,
            _ => return Err("a String"),
        }
        Ok(())
    }

    /// `n` values from start values `start` (none: the type's zero; one: repeated; else the
    /// list itself, which the parser checked has `n` values).
    pub(crate) fn initial(start: &Values, n: usize) -> Values {
        Values::remap(start, start, &[start.len()], &[n])
    }

    /// The array `old` of dimensions `old_dims` resized to `new_dims` (row-major): an element
    /// whose indices fit both keeps its value, a new one gets the single start value, else
    /// the start list's value at its position, else zero.
    pub(crate) fn remap(
        old: &Values,
        start: &Values,
        old_dims: &[usize],
        new_dims: &[usize],
    ) -> Values {
        fn go<T: Clone + Default>(old: &[T], start: &[T], od: &[usize], nd: &[usize]) -> Vec<T> {
            let n: usize = nd.iter().product();
            let mut out = Vec::with_capacity(n);
            let mut idx = vec![0usize; nd.len()];
            for flat in 0..n {
                // Multi-index of `flat` in the new dimensions.
                let mut r = flat;
                for k in (0..nd.len()).rev() {
                    idx[k] = r % nd[k].max(1);
                    r /= nd[k].max(1);
                }
                let kept = if od.len() == nd.len() && idx.iter().zip(od).all(|(i, d)| i < d) {
                    let at = idx.iter().zip(od).fold(0usize, |a, (i, d)| a * d + i);
                    old.get(at).cloned()
                } else {
                    None
                };
                out.push(kept.unwrap_or_else(|| match start.len() {
                    1 => start[0].clone(),
                    _ => start.get(flat).cloned().unwrap_or_default(),
                }));
            }
            out
        }
        match (old, start) {
            (Values::F32(o), Values::F32(s)) => Values::F32(go(o, s, old_dims, new_dims)),
            (Values::F64(o), Values::F64(s)) => Values::F64(go(o, s, old_dims, new_dims)),
            (Values::I8(o), Values::I8(s)) => Values::I8(go(o, s, old_dims, new_dims)),
            (Values::U8(o), Values::U8(s)) => Values::U8(go(o, s, old_dims, new_dims)),
            (Values::I16(o), Values::I16(s)) => Values::I16(go(o, s, old_dims, new_dims)),
            (Values::U16(o), Values::U16(s)) => Values::U16(go(o, s, old_dims, new_dims)),
            (Values::I32(o), Values::I32(s)) => Values::I32(go(o, s, old_dims, new_dims)),
            (Values::U32(o), Values::U32(s)) => Values::U32(go(o, s, old_dims, new_dims)),
            (Values::I64(o), Values::I64(s)) => Values::I64(go(o, s, old_dims, new_dims)),
            (Values::U64(o), Values::U64(s)) => Values::U64(go(o, s, old_dims, new_dims)),
            (Values::Bool(o), Values::Bool(s)) => Values::Bool(go(o, s, old_dims, new_dims)),
            (Values::Str(o), Values::Str(s)) => Values::Str(go(o, s, old_dims, new_dims)),
            // Not reached: a variable's shadow and start have its one type.
            (o, _) => map_values!(o, v => v.clone()),
        }
    }
}

/// The shadow values and array sizes of an FMI 3.0 instance, saved with an FMU state.
#[derive(Debug, Clone)]
pub(crate) struct Snapshot {
    pub(crate) shadow: Vec<Values>,
    pub(crate) dims: Vec<Vec<usize>>,
}
