//! Python exceptions of cablerank, after polars: one base class, `CablerankError`, and one
//! subclass per family of core errors, chosen by `cablerank::Error::kind()`. The message is
//! the core's `Display` (naming the file, field or argument) and the exception carries the
//! kind as `.kind`. May depend on: the `cablerank` core (its `Error`), pyo3.
//!
//! | class                | kinds                                                  |
//! |----------------------|--------------------------------------------------------|
//! | `RobotFileError`     | io, syntax, field, too_few_cables, duplicate_cable,    |
//! |                      | not_suspended_robot (an imported robot)                |
//! | `PoseError`          | invalid_pose, attachment_at_anchor, not_suspended      |
//! | `ConfigurationError` | invalid_configuration                                  |
//! | `ArgumentError`      | invalid_argument (also a `ValueError`)                 |
//!
//! A kind added to the core later and not listed here raises the base class.

use cablerank::{Error, Source};
use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::GILOnceCell;
use pyo3::types::{PyDict, PyTuple, PyType};

pyo3::create_exception!(
    cablerank,
    CablerankError,
    PyException,
    "Base class of every error raised by cablerank; `.kind` is the core's error kind."
);
pyo3::create_exception!(
    cablerank,
    RobotFileError,
    CablerankError,
    "A robot description could not be read or is not valid (kinds: io, syntax, field, \
     too_few_cables, duplicate_cable, not_suspended_robot). The message names the file (or `<robot given in \
     memory>`) and the field, e.g. `cable[3].anchor[1]`."
);
pyo3::create_exception!(
    cablerank,
    PoseError,
    CablerankError,
    "A pose cannot be used (kinds: invalid_pose, attachment_at_anchor, not_suspended): \
     malformed, not finite, outside the frame, or not a suspended equilibrium pose."
);
pyo3::create_exception!(
    cablerank,
    ConfigurationError,
    CablerankError,
    "A cable configuration given by the caller is not usable (kind: invalid_configuration): \
     not 6 distinct cables numbered from 1 to m."
);

static ARGUMENT_ERROR: GILOnceCell<Py<PyType>> = GILOnceCell::new();

/// `ArgumentError(CablerankError, ValueError)`: two bases, which `create_exception!` cannot
/// express, so the class is made once by calling `type(name, bases, dict)`.
pub fn argument_error(py: Python<'_>) -> PyResult<&Bound<'_, PyType>> {
    ARGUMENT_ERROR
        .get_or_try_init(py, || {
            let bases = PyTuple::new(
                py,
                [
                    py.get_type::<CablerankError>(),
                    py.get_type::<PyValueError>(),
                ],
            )?;
            let dict = PyDict::new(py);
            dict.set_item("__module__", "cablerank")?;
            dict.set_item("__qualname__", "ArgumentError")?;
            dict.set_item(
                "__doc__",
                "An argument is out of its domain (kind: invalid_argument), e.g. a tolerance or a \
                 radius that is not positive. Also a `ValueError`.",
            )?;
            let cls = py
                .get_type::<PyType>()
                .call1(("ArgumentError", bases, dict))?;
            Ok(cls.downcast_into::<PyType>()?.unbind())
        })
        .map(|c| c.bind(py))
}

/// The core names its arguments by the quantity (`tol`, `max_boxes`, `position`), which is
/// the keyword argument unless this table says otherwise; a few messages still name a CLI
/// option (`--max-boxes`, in a hint of the text, or a name the CLI passes to the core).
/// Every such `--flag` in the error's origin and in its message becomes the argument's
/// name: from the overrides of the call being run ([`with_names`]), else from this table,
/// else by the rule `--max-boxes` -> `max_boxes`.
const PYTHON_NAMES: &[(&str, &str)] = &[
    ("--cc", "cables"),
    ("cc", "cables"),
    ("position", "pose"),
    ("--dA", "dA"),
    ("--dB", "dB"),
];

thread_local! {
    /// Per-call names ([`with_names`]): e.g. `subcc(cc=...)` calls its CC `cc`, not `cables`.
    static OVERRIDES: std::cell::RefCell<Vec<(&'static str, &'static str)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Run `f` with the argument names `names` (CLI name, Python name) taking precedence in
/// the errors it converts (the binding of a function whose keyword differs from the
/// common one, e.g. `cc` for `--cc` in `subcc` and `uncertain`).
pub fn with_names<T>(names: &[(&'static str, &'static str)], f: impl FnOnce() -> T) -> T {
    let before = OVERRIDES.with(|o| std::mem::replace(&mut *o.borrow_mut(), names.to_vec()));
    let out = f();
    OVERRIDES.with(|o| *o.borrow_mut() = before);
    out
}

/// The Python name of a CLI option name (`--max-boxes` -> `max_boxes`); other names as
/// they are.
fn python_name(cli: &str) -> String {
    let over = OVERRIDES.with(|o| {
        o.borrow()
            .iter()
            .find(|(c, _)| *c == cli)
            .map(|(_, p)| p.to_string())
    });
    if let Some(p) = over {
        return p;
    }
    if let Some((_, p)) = PYTHON_NAMES.iter().find(|(c, _)| *c == cli) {
        return p.to_string();
    }
    match cli.strip_prefix("--") {
        Some(rest) if !rest.is_empty() => rest.replace('-', "_"),
        _ => cli.to_string(),
    }
}

/// Every `--flag` token of `text` replaced by its Python name.
fn python_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("--") {
        out.push_str(&rest[..i]);
        let tail = &rest[i + 2..];
        let n = tail
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
            .unwrap_or(tail.len());
        let flag = &tail[..n];
        if flag.is_empty() || !flag.starts_with(|c: char| c.is_ascii_alphabetic()) {
            out.push_str("--");
        } else {
            out.push_str(&python_name(&format!("--{flag}")));
        }
        rest = &tail[if flag.is_empty() || !flag.starts_with(|c: char| c.is_ascii_alphabetic()) {
            0
        } else {
            n
        }..];
    }
    out.push_str(rest);
    out
}

fn python_names(mut err: Error) -> Error {
    let origin = match &mut err {
        Error::Syntax { origin, .. }
        | Error::Field { origin, .. }
        | Error::TooFewCables { origin, .. }
        | Error::DuplicateCable { origin, .. }
        | Error::InvalidPose { origin, .. }
        | Error::InvalidConfiguration { origin, .. }
        | Error::InvalidArgument { origin, .. } => Some(origin),
        _ => None,
    };
    if let Some(Source::Argument(name)) = origin {
        *name = python_name(name);
    }
    match &mut err {
        Error::InvalidPose { problem, .. }
        | Error::InvalidConfiguration { problem, .. }
        | Error::InvalidArgument { problem, .. } => *problem = python_text(problem),
        Error::Syntax { reason, .. } => *reason = python_text(reason),
        _ => {}
    }
    err
}

fn class_of<'py>(py: Python<'py>, kind: &str) -> PyResult<Bound<'py, PyType>> {
    Ok(match kind {
        "io"
        | "syntax"
        | "field"
        | "too_few_cables"
        | "duplicate_cable"
        | "not_suspended_robot" => py.get_type::<RobotFileError>(),
        "invalid_pose" | "attachment_at_anchor" | "not_suspended" => py.get_type::<PoseError>(),
        "invalid_configuration" => py.get_type::<ConfigurationError>(),
        "invalid_argument" => argument_error(py)?.clone(),
        _ => py.get_type::<CablerankError>(),
    })
}

/// The Python exception for a core error: its class by kind, its message, `.kind`.
pub fn to_py_err(err: Error) -> PyErr {
    let err = python_names(err);
    Python::with_gil(|py| {
        let build = || -> PyResult<PyErr> {
            let value = class_of(py, err.kind())?.call1((err.to_string(),))?;
            value.setattr("kind", err.kind())?;
            Ok(PyErr::from_value(value))
        };
        build().unwrap_or_else(|e| e)
    })
}

/// `core_result.map_err(to_py_err)`, spelled as a method.
pub trait ToPyResult<T> {
    fn into_py_result(self) -> PyResult<T>;
}

impl<T> ToPyResult<T> for cablerank::Result<T> {
    fn into_py_result(self) -> PyResult<T> {
        self.map_err(to_py_err)
    }
}

/// Add the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("CablerankError", py.get_type::<CablerankError>())?;
    m.add("RobotFileError", py.get_type::<RobotFileError>())?;
    m.add("PoseError", py.get_type::<PoseError>())?;
    m.add("ConfigurationError", py.get_type::<ConfigurationError>())?;
    m.add("ArgumentError", argument_error(py)?)?;
    Ok(())
}
