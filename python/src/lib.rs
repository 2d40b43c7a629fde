//! `cablerank._native`: the Python bindings of cablerank, private to the `cablerank`
//! package, which re-exports them. `Py*` newtypes over the core's types only: every number
//! is computed by the core crate (`cablerank`), and the command line is the CLI crate's
//! (`cablerank_cli::run`). One file per core module: `robot`, `statics`, `criteria`, `paths`,
//! `surfaces` (the surfaces of the core's `path` module),
//! `subcc`, and
//! `errors` for the exception classes. May depend on: `cablerank`, `cablerank_cli` (its
//! `run` and its JSON documents), pyo3, numpy.
//!
//! Conventions (as in the core): lengths in m, forces in N, angles of `rpy` in degrees,
//! cables numbered from 1. Core computations run with the GIL released.

/// A function shared by the module-level function and the `Robot` method of the same name,
/// written once: the shared function itself (its doc comment and attributes first; its
/// parameters after `py` and `robot` are the Python keywords), then `signature (...);` (the
/// method's; the module function's adds `robot` in front), then any of: `pyfunction NAME;`
/// after the module function's docstring and `#[pyfunction(name = ...)]`, which defines that
/// `#[pyfunction]`; `method MACRO in MODULE;` after the method's docstring, which
/// defines `MACRO`: `use crate::MODULE::MACRO;` in the [`py_methods!`] block of `PyRobot` is
/// then the method. Either may end with `names [(CLI, PYTHON), ...]` before its `;`: the
/// argument names of `errors::with_names` for the call (both front doors of one function
/// name their arguments alike).
macro_rules! shared_with_module_function {
    (
        $(#[$attr:meta])*
        $vis:vis fn $name:ident(
            $py:ident: Python<'_>,
            $robot:ident: &PyRobot,
            $($arg:ident: $ty:ty),* $(,)?
        ) -> $ret:ty $body:block
        signature ($($sig:tt)*);
        $($rest:tt)*
    ) => {
        $(#[$attr])*
        #[allow(clippy::too_many_arguments)]
        $vis fn $name($py: Python<'_>, $robot: &PyRobot, $($arg: $ty),*) -> $ret $body

        shared_with_module_function!(@ ($) [$name $py $robot [$($arg: $ty),*] $ret] [$($sig)*] $($rest)*);
    };
    (
        @ ($d:tt) [$name:ident $py:ident $robot:ident [$($arg:ident: $ty:ty),*] $ret:ty] [$($sig:tt)*]
        $(#[$py_attr:meta])* pyfunction $py_name:ident $(names [$($names:tt)*])?; $($rest:tt)*
    ) => {
        $(#[$py_attr])*
        #[pyo3(signature = ($robot, $($sig)*))]
        #[allow(clippy::too_many_arguments)]
        fn $py_name($py: Python<'_>, $robot: &PyRobot, $($arg: $ty),*) -> $ret {
            let names = &[$($($names)*)?];
            crate::errors::with_names(names, || $name($py, $robot, $($arg),*))
        }

        shared_with_module_function!(@ ($d) [$name $py $robot [$($arg: $ty),*] $ret] [$($sig)*] $($rest)*);
    };
    (
        @ ($d:tt) [$name:ident $py:ident $robot:ident [$($arg:ident: $ty:ty),*] $ret:ty] [$($sig:tt)*]
        $(#[$m_attr:meta])* method $mac:ident in $module:ident $(names [$($names:tt)*])?; $($rest:tt)*
    ) => {
        macro_rules! $mac {
            (@ $d ty:ident [$d($d done:tt)*] $d($d rest:tt)*) => {
                py_methods!(@ $d ty [$d($d done)*
                    $(#[$m_attr])*
                    #[pyo3(signature = ($($sig)*))]
                    #[allow(clippy::too_many_arguments)]
                    fn $name(&self, $py: Python<'_>, $($arg: $ty),*) -> $ret {
                        let names = &[$($($names)*)?];
                        crate::errors::with_names(names, || crate::$module::$name($py, self, $($arg),*))
                    }
                ] $d($d rest)*);
            };
        }
        pub(crate) use $mac;

        shared_with_module_function!(@ ($d) [$name $py $robot [$($arg: $ty),*] $ret] [$($sig)*] $($rest)*);
    };
    (@ $d:tt $f:tt $sig:tt) => {};
}

/// A `#[pymethods]` block in which a getter is one line: `get NAME: TYPE;` returns the field
/// `NAME` of the core's value `self.0` (a `Copy` field), `get NAME: TYPE = clone;` a clone of
/// it, and `get NAME: TYPE = |s| EXPR;` the value of `EXPR` with `s` bound to `self`; its doc
/// comment before it. Likewise `to_dict = |s| EXPR;` is the method `to_dict` returning the
/// JSON value `EXPR` as a Python object ([`json_to_py`]), `__repr__ = |s| EXPR;` the
/// `__repr__` returning the string `EXPR`, and `use crate::MODULE::MACRO;` a method defined
/// beside its module function (see [`shared_with_module_function!`]). Every other item is
/// written as in `#[pymethods]`.
macro_rules! py_methods {
    (impl $ty:ident { $($items:tt)* }) => {
        py_methods!(@ $ty [] $($items)*);
    };
    (@ $ty:ident [$($done:tt)*] $(#[$m:meta])* get $name:ident: $t:ty = clone; $($rest:tt)*) => {
        py_methods!(@ $ty [$($done)* $(#[$m])* #[getter] fn $name(&self) -> $t { self.0.$name.clone() }] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*] $(#[$m:meta])* get $name:ident: $t:ty = |$s:ident| $e:expr; $($rest:tt)*) => {
        py_methods!(@ $ty [$($done)* $(#[$m])* #[getter] fn $name(&self) -> $t { let $s = self; $e }] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*] $(#[$m:meta])* get $name:ident: $t:ty; $($rest:tt)*) => {
        py_methods!(@ $ty [$($done)* $(#[$m])* #[getter] fn $name(&self) -> $t { self.0.$name }] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*] $(#[$m:meta])* to_dict = |$s:ident| $e:expr; $($rest:tt)*) => {
        py_methods!(@ $ty [$($done)* $(#[$m])* fn to_dict(&self, py: Python<'_>) -> PyResult<PyObject> { let $s = self; crate::json_to_py(py, &$e) }] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*] __repr__ = |$s:ident| $e:expr; $($rest:tt)*) => {
        py_methods!(@ $ty [$($done)* fn __repr__(&self) -> String { let $s = self; $e }] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*] use crate::$module:ident::$mac:ident; $($rest:tt)*) => {
        crate::$module::$mac!(@ $ty [$($done)*] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*] $(#[$m:meta])* fn $name:ident $(<$($g:lifetime),*>)? ($($args:tt)*) $(-> $ret:ty)? $body:block $($rest:tt)*) => {
        py_methods!(@ $ty [$($done)* $(#[$m])* fn $name $(<$($g),*>)? ($($args)*) $(-> $ret)? $body] $($rest)*);
    };
    (@ $ty:ident [$($done:tt)*]) => {
        #[pymethods]
        impl $ty { $($done)* }
    };
}

mod criteria;
mod errors;
mod fk;
mod map;
mod paths;
mod robot;
mod statics;
mod subcc;
mod surfaces;
mod uncertain;
mod workspace;

use numpy::ndarray::Array2;
use numpy::prelude::*;
use numpy::{PyArray1, PyArray2, PyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::io::Write;

/// `numpy.asarray(obj, dtype=numpy.float64)`, or, when numpy cannot, a description of the
/// value for an error message.
pub(crate) fn float_array<'py>(
    obj: &Bound<'py, PyAny>,
) -> Result<Bound<'py, PyArrayDyn<f64>>, String> {
    let py = obj.py();
    let convert = || -> PyResult<Bound<'py, PyAny>> {
        let np = py.import("numpy")?;
        let kwargs = PyDict::new(py);
        kwargs.set_item("dtype", np.getattr("float64")?)?;
        np.getattr("asarray")?.call((obj,), Some(&kwargs))
    };
    let array = convert().map_err(|e| {
        let ty = obj
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_else(|_| "?".into());
        format!("a {ty} that is not an array of numbers ({})", e.value(py))
    })?;
    array
        .downcast_into::<PyArrayDyn<f64>>()
        .map_err(|e| format!("{e}"))
}

/// Python's way of writing a shape: `(3,)`, `(8, 3)`.
pub(crate) fn shape_str(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// An array-like of shape `(m, 3)` as rows; `Err` describes what was found instead.
pub(crate) fn rows3(obj: &Bound<'_, PyAny>) -> Result<Vec<[f64; 3]>, String> {
    let a = float_array(obj)?;
    let shape = a.shape().to_vec();
    if shape.len() != 2 || shape[1] != 3 {
        return Err(format!("an array of shape {}", shape_str(&shape)));
    }
    let ro = a.readonly();
    let view = ro.as_array();
    Ok((0..shape[0])
        .map(|i| [view[[i, 0]], view[[i, 1]], view[[i, 2]]])
        .collect())
}

/// An array-like of 3 numbers; `Err` describes what was found instead.
pub(crate) fn vec3(obj: &Bound<'_, PyAny>) -> Result<[f64; 3], String> {
    let a = float_array(obj)?;
    let shape = a.shape().to_vec();
    if shape != [3] {
        return Err(if shape.len() == 1 {
            format!("{} values", shape[0])
        } else {
            format!("an array of shape {}", shape_str(&shape))
        });
    }
    let ro = a.readonly();
    let view = ro.as_array();
    Ok([view[[0]], view[[1]], view[[2]]])
}

/// Rows as a new numpy array of shape `(rows.len(), 3)`.
pub(crate) fn array_rows<'py>(py: Python<'py>, rows: &[[f64; 3]]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Array2::from_shape_vec((rows.len(), 3), flat)
        .expect("rows of 3")
        .into_pyarray(py)
}

/// A new 1-D numpy array.
pub(crate) fn array1<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// A JSON document of the CLI crate as the Python object `json.loads` gives, so that
/// `to_dict()` and `cablerank ... --json` share one schema.
pub(crate) fn json_to_py(py: Python<'_>, value: &serde_json::Value) -> PyResult<PyObject> {
    let text = value.to_string();
    Ok(py
        .import("json")?
        .getattr("loads")?
        .call1((text,))?
        .unbind())
}

/// One chunk of a run that Python spreads over an executor (`cablerank.map`,
/// `cablerank.workspace`): `run(robot, cancel)` with the GIL released, never cancelled here
/// (the executor cancels whole chunks) and with no progress reported.
pub(crate) fn chunk<T: Send>(
    py: Python<'_>,
    robot: &robot::PyRobot,
    run: impl FnOnce(&cablerank::Robot, &std::sync::atomic::AtomicBool) -> cablerank::Result<T> + Send,
) -> PyResult<T> {
    let inner = robot.inner.clone();
    let never = std::sync::atomic::AtomicBool::new(false);
    py.allow_threads(|| run(&inner, &never))
        .map_err(errors::to_py_err)
}

/// Run the `cablerank` command line with `argv` (`argv[0]` is the program name) and
/// return its exit code. Behind the package's console script `cablerank` and
/// `python -m cablerank`; the same code as the Rust binary (`cablerank_cli::run`).
#[pyfunction]
fn main(py: Python<'_>, argv: Vec<std::ffi::OsString>) -> i32 {
    py.allow_threads(|| {
        let code = cablerank_cli::run(argv);
        // In a shared library nothing flushes Rust's stdout at exit: do it here.
        let _ = std::io::stdout().flush();
        let _ = std::io::stderr().flush();
        code
    })
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    robot::register(m)?;
    statics::register(m)?;
    criteria::register(m)?;
    paths::register(m)?;
    surfaces::register(m)?;
    subcc::register(m)?;
    fk::register(m)?;
    uncertain::register(m)?;
    map::register(m)?;
    workspace::register(m)?;
    m.add_function(wrap_pyfunction!(main, m)?)?;
    Ok(())
}
