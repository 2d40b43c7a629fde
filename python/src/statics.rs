//! Statics at a pose: `Configuration` (newtype over the core's `CcTensions`) and
//! `Tensions` (its interval tensions), the conversion of Python poses to the core's
//! `Pose`, and the free functions `configurations` and `tensions` that mirror the core's.
//! May depend on: the core's `statics`, the CLI crate's JSON documents, this crate's
//! `errors` and `robot`.

use crate::errors::{to_py_err, ToPyResult};
use crate::robot::PyRobot;
use crate::{array1, vec3};
use cablerank::interval::Interval;
use cablerank::statics::CcTensions;
use cablerank::{Error, Pose, Rotation, Source};
use numpy::PyArray1;
use pyo3::prelude::*;

/// The core's `Pose` from a Python position (3 numbers, m) and optional roll, pitch, yaw
/// (3 numbers, degrees; `R = Rz(yaw) Ry(pitch) Rx(roll)`).
pub(crate) fn to_pose(pose: &Bound<'_, PyAny>, rpy: Option<&Bound<'_, PyAny>>) -> PyResult<Pose> {
    let bad = |name: &str, problem: String| {
        to_py_err(Error::InvalidPose {
            origin: Source::Argument(name.into()),
            problem,
        })
    };
    let position = vec3(pose).map_err(|found| {
        bad(
            "pose",
            format!("expected three coordinates (x, y, z) in metres, found {found}"),
        )
    })?;
    let rotation = match rpy {
        None => Rotation::identity(),
        Some(obj) => {
            let angles = vec3(obj).map_err(|found| {
                bad(
                    "rpy",
                    format!("expected three angles (roll, pitch, yaw) in degrees, found {found}"),
                )
            })?;
            Rotation::from_rpy_deg(angles).into_py_result()?
        }
    };
    Pose::with_rotation(position, rotation).into_py_result()
}

/// Cable numbers given in Python (from 1) as the core's `usize`; the core checks the rest.
pub(crate) fn to_cables(robot: &PyRobot, cables: Vec<i64>) -> PyResult<Vec<usize>> {
    cables
        .into_iter()
        .map(|c| {
            usize::try_from(c).map_err(|_| {
                to_py_err(Error::InvalidConfiguration {
                    origin: Source::Argument("cables".into()),
                    problem: format!(
                        "cable {c} does not exist: cables are numbered 1 to {}",
                        robot.inner.num_cables()
                    ),
                })
            })
        })
        .collect()
}

/// Interval tensions of a configuration, N, one per cable of the configuration.
///
/// `lo[k] <= t_k <= hi[k]` is proven for the tension `t_k` of the k-th cable.
#[pyclass(module = "cablerank", name = "Tensions", frozen)]
#[derive(Clone)]
pub struct PyTensions(pub(crate) Vec<Interval>);

#[pymethods]
impl PyTensions {
    /// Lower bounds, N, shape (6,).
    #[getter]
    fn lo<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.0.iter().map(|t| t.inf()).collect::<Vec<_>>())
    }

    /// Upper bounds, N, shape (6,).
    #[getter]
    fn hi<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.0.iter().map(|t| t.sup()).collect::<Vec<_>>())
    }

    /// Midpoints of the enclosures, N, shape (6,) (not certified: for display and plots).
    #[getter]
    fn mid<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.0.iter().map(|t| t.mid()).collect::<Vec<_>>())
    }

    fn __len__(&self) -> usize {
        self.0.len()
    }

    fn __repr__(&self) -> String {
        let items: Vec<String> = self
            .0
            .iter()
            .map(|t| format!("[{:?}, {:?}]", t.inf(), t.sup()))
            .collect();
        format!("Tensions([{}])", items.join(", "))
    }
}

pub(crate) fn tensions_py(t: &Option<Vec<Interval>>) -> Option<PyTensions> {
    t.as_ref().map(|v| PyTensions(v.clone()))
}

/// A 6-cable configuration at a pose with its certified status and tensions.
#[pyclass(module = "cablerank", name = "Configuration", frozen)]
#[derive(Clone)]
pub struct PyConfiguration(pub(crate) CcTensions);

py_methods! {
impl PyConfiguration {
    /// The 6 cables, numbered from 1, increasing.
    get cables: Vec<usize> = clone;

    /// `"valid"` (every tension proven positive), `"invalid"` (some tension proven
    /// negative) or `"undecided"` (a sign could not be proven; see `reason`).
    get status: &'static str = |s| s.0.status.as_str();

    /// Tension enclosures in N, in the order of `cables`; None when the wrench matrix is
    /// not proven regular.
    get tensions: Option<PyTensions> = |s| tensions_py(&s.0.tensions);

    /// Sign of the determinant of the wrench matrix when proven (+1 or -1), else None.
    get det_sign: Option<i8>;

    /// Why the status is undecided or invalid, for people; None otherwise.
    get reason: Option<String> = clone;

    /// For an invalid configuration: `(cable, "min" or "max")`, the cable whose tension is
    /// proven outside its limits and which limit; None otherwise.
    get violation: Option<(usize, &'static str)> = |s| s.0.violation.map(|(c, l)| (c, l.as_str()));

    /// The entry of this configuration in `cablerank ccs --json`.
    to_dict = |s| cablerank_cli::json::cc_tensions_json(&s.0);

    __repr__ = |s| format!(
        "Configuration(cables={:?}, status='{}')",
        s.0.cables,
        s.0.status.as_str()
    );
}
}

shared_with_module_function! {
    /// Every 6-cable configuration at the pose, in lexicographic order of the cables.
    pub(crate) fn configurations(
        py: Python<'_>,
        robot: &PyRobot,
        pose: &Bound<'_, PyAny>,
        rpy: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Vec<PyConfiguration>> {
        let pose = to_pose(pose, rpy)?;
        let r = robot.inner.clone();
        let ccs = py
            .allow_threads(|| cablerank::configurations(&r, &pose))
            .into_py_result()?;
        Ok(ccs.into_iter().map(PyConfiguration).collect())
    }

    signature (pose, rpy = None);
    /// Every 6-cable configuration of `robot` at `pose` (x, y, z in m; `rpy` in degrees) with
    /// its certified status and tensions, in lexicographic order of the cables.
    #[pyfunction(name = "configurations")]
    pyfunction py_configurations;
}

shared_with_module_function! {
    /// Certified tensions of one configuration.
    pub(crate) fn tensions(
        py: Python<'_>,
        robot: &PyRobot,
        pose: &Bound<'_, PyAny>,
        cables: Vec<i64>,
        rpy: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyConfiguration> {
        let pose = to_pose(pose, rpy)?;
        let cables = to_cables(robot, cables)?;
        let r = robot.inner.clone();
        py.allow_threads(|| cablerank::statics::tensions(&r, &pose, &cables))
            .into_py_result()
            .map(PyConfiguration)
    }

    signature (pose, cables, rpy = None);
    /// Certified tensions of the configuration `cables` (6 cables numbered from 1) of `robot`
    /// at `pose` (x, y, z in m; `rpy` in degrees).
    #[pyfunction(name = "tensions")]
    pyfunction py_tensions;
    /// Certified tensions of one configuration (6 cables numbered from 1).
    method tensions_method in statics;
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyTensions>()?;
    m.add_class::<PyConfiguration>()?;
    m.add_function(wrap_pyfunction!(py_configurations, m)?)?;
    m.add_function(wrap_pyfunction!(py_tensions, m)?)?;
    Ok(())
}
