//! `cablerank.Robot`: newtype over the core's immutable [`cablerank::Robot`] (shared by
//! `Arc`, so results can refer to their robot without copying it). Constructors check the
//! robot as the core does; accessors copy into numpy arrays. The analyses are methods that
//! call the free functions of `statics` and `criteria`. May depend on: the core's `robot`,
//! and this crate's `errors`, `statics`, `criteria`.

use crate::criteria::{self, PyRankedConfiguration};
use crate::errors::{to_py_err, ToPyResult};
use crate::paths::{self, PyPath, PyPathSegments, PyPlan};
use crate::statics::{self, PyConfiguration};
use crate::subcc::PySubccReport;
use crate::{array1, array_rows, rows3, vec3};
use cablerank::{Error, Robot, Source};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;

/// A suspended cable-driven parallel robot with m >= 6 cables (immutable).
///
/// Anchors `A_i` are in the world frame, attachments `B_i` in the platform frame, in m;
/// the platform mass is in kg, gravity in m/s^2; cables are numbered from 1.
#[pyclass(module = "cablerank", name = "Robot", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyRobot {
    pub(crate) inner: Arc<Robot>,
}

impl PyRobot {
    pub(crate) fn new(robot: Robot) -> PyRobot {
        PyRobot {
            inner: Arc::new(robot),
        }
    }

    /// The robot with `tension_min` / `tension_max` (N) applied to every cable, or itself.
    pub(crate) fn limited(
        &self,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<PyRobot> {
        if tension_min.is_none() && tension_max.is_none() {
            return Ok(self.clone());
        }
        self.inner
            .with_tension_limits(tension_min, tension_max, "tension_min", "tension_max")
            .into_py_result()
            .map(PyRobot::new)
    }
}

fn memory_field(field: &str, expected: &str, found: String) -> PyErr {
    to_py_err(Error::Field {
        origin: Source::Memory,
        field: field.into(),
        expected: expected.into(),
        found,
    })
}

py_methods! {
impl PyRobot {
    /// Load a robot file: TOML, or imported by extension, `.wcrfx` (WireX) and `.xml` (a CASPR
    /// cables file, with `X_bodies.xml` beside `X_cables.xml`). Raises `RobotFileError` naming
    /// the file and the field (kind `not_suspended_robot` for an imported robot that is not
    /// suspended).
    #[staticmethod]
    #[pyo3(signature = (path, tension_min = None, tension_max = None))]
    fn load(
        py: Python<'_>,
        path: PathBuf,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<PyRobot> {
        let path = path
            .to_str()
            .ok_or_else(|| {
                to_py_err(Error::argument(
                    "path",
                    format!("the path {path:?} is not valid UTF-8"),
                ))
            })?
            .to_string();
        py.allow_threads(|| Robot::load(&path))
            .into_py_result()
            .map(PyRobot::new)?
            .limited(tension_min, tension_max)
    }

    /// The same robot with every cable's tension limits replaced where given: `min` and
    /// `max` in N (`float("inf")` for no maximum). Raises `ArgumentError` naming the limit.
    #[pyo3(signature = (min = None, max = None))]
    fn with_tension_limits(&self, min: Option<f64>, max: Option<f64>) -> PyResult<PyRobot> {
        self.limited(min, max)
    }

    /// Tension limits `(min, max)` of every cable, N (`max` is `inf` when there is none).
    get tension_limits: Vec<(f64, f64)> = |s| s.inner.tension_limits();

    /// Build a robot from arrays of shape (m, 3): `anchors` (world frame, m) and
    /// `attachments` (platform frame, m), one row per cable; `mass` in kg (required: no
    /// default mass is assumed),
    /// `center_of_mass` in the platform frame (m), `gravity` in m/s^2.
    #[staticmethod]
    #[pyo3(
        signature = (anchors, attachments, mass = None, center_of_mass = None, gravity = 9.81, tension_min = None, tension_max = None),
        text_signature = "(anchors, attachments, mass, center_of_mass=(0.0, 0.0, 0.0), gravity=9.81, tension_min=None, tension_max=None)"
    )]
    fn from_arrays(
        anchors: &Bound<'_, PyAny>,
        attachments: &Bound<'_, PyAny>,
        mass: Option<f64>,
        center_of_mass: Option<&Bound<'_, PyAny>>,
        gravity: f64,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<PyRobot> {
        const ROWS: &str = "an array of shape (m, 3), one row [x, y, z] per cable, in metres";
        let a = rows3(anchors).map_err(|found| memory_field("anchors", ROWS, found))?;
        let b = rows3(attachments).map_err(|found| memory_field("attachments", ROWS, found))?;
        let g = match center_of_mass {
            None => [0.0; 3],
            Some(obj) => vec3(obj).map_err(|found| {
                memory_field(
                    "platform.center_of_mass",
                    "three coordinates [x, y, z] in metres",
                    found,
                )
            })?,
        };
        // No default mass: a silent 1 kg would scale every tension (issue 11).
        let mass = mass.ok_or_else(|| {
            memory_field(
                "platform.mass",
                "the platform mass in kg (the argument `mass` is required)",
                "nothing (mass was not given)".into(),
            )
        })?;
        Robot::from_arrays(&a, &b, mass, g, gravity)
            .into_py_result()
            .map(PyRobot::new)?
            .limited(tension_min, tension_max)
    }

    /// The robot's name (from its file; `"robot"` for `from_arrays`).
    get name: &str = |s| s.inner.name();

    /// Number of cables m.
    get num_cables: usize = |s| s.inner.num_cables();

    /// Anchors `A_i`, shape (m, 3), world frame, m (a copy).
    #[getter]
    fn anchors<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> = self.inner.cables().iter().map(|c| c.anchor).collect();
        array_rows(py, &rows)
    }

    /// Attachments `B_i`, shape (m, 3), platform frame, m (a copy).
    #[getter]
    fn attachments<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> = self.inner.cables().iter().map(|c| c.attachment).collect();
        array_rows(py, &rows)
    }

    /// Optional cable names, in cable order (None where the file gives none).
    get cable_names: Vec<Option<String>> = |s| s.inner.cables().iter().map(|c| c.name.clone()).collect();

    /// Platform mass, kg.
    get mass: f64 = |s| s.inner.mass();

    /// Gravitational acceleration, m/s^2.
    get gravity: f64 = |s| s.inner.gravity();

    /// Centre of mass `G`, platform frame, m, shape (3,).
    #[getter]
    fn center_of_mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.inner.center_of_mass())
    }

    /// Default search radius of criterion 1 (m): the diagonal of the anchors' bounding box.
    get default_max_radius: f64 = |s| s.inner.default_max_radius();

    /// Axis-aligned bounding box of the anchors, `(lo, hi)`, each of shape (3,), m.
    fn anchor_bounds<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let (lo, hi) = self.inner.anchor_bounds();
        (array1(py, &lo), array1(py, &hi))
    }

    /// The same robot with another platform mass (kg).
    fn with_mass(&self, mass: f64) -> PyResult<PyRobot> {
        self.inner
            .with_mass(mass)
            .into_py_result()
            .map(PyRobot::new)
    }

    /// The robot in the TOML schema of robot files (reads back exactly).
    fn to_toml(&self) -> String {
        cablerank::robot::to_toml_string(&self.inner)
    }

    /// A robot from TOML text in the schema of robot files (the inverse of `to_toml`).
    /// Raises `RobotFileError` naming the field.
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<PyRobot> {
        cablerank::robot::from_toml_str(text, Source::Memory)
            .into_py_result()
            .map(PyRobot::new)
    }

    /// Pickling (for `concurrent.futures` and dask workers): the robot travels as its TOML
    /// text, which reads back to an equal robot.
    fn __reduce__(&self, py: Python<'_>) -> PyResult<(PyObject, (String,))> {
        let from_toml = py.get_type::<PyRobot>().getattr("from_toml")?.unbind();
        Ok((from_toml, (self.to_toml(),)))
    }

    /// Every 6-cable configuration at the pose with its certified status and tensions, in
    /// lexicographic order of the cables. Same as `cablerank.configurations(robot, ...)`.
    #[pyo3(signature = (pose, rpy = None, tension_min = None, tension_max = None))]
    fn ccs(
        &self,
        py: Python<'_>,
        pose: &Bound<'_, PyAny>,
        rpy: Option<&Bound<'_, PyAny>>,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<Vec<PyConfiguration>> {
        let me = self.limited(tension_min, tension_max)?;
        statics::configurations(py, &me, pose, rpy)
    }

    use crate::statics::tensions_method;

    /// Criterion 1 at the pose: the valid configurations ranked by decreasing index, then
    /// the undecided ones. Same as `cablerank.rank(robot, ...)`. With `path` (a `Path`)
    /// instead of `pose`: criterion 1 along the path (a `PathRanking`); with `surface` (a
    /// `Surface`): criterion 1 over the surface (a `SurfaceRanking`); for every
    /// configuration or only `cables`. With `tilt=THETA` (rad): at a pose the dictionary of
    /// `cablerank rank --tilt`; along a path or over a surface each configuration valid on
    /// all of it also gets its tilt-tolerant index (`to_dict()["tilt"]`: valid within `r`
    /// of every carrier point for every orientation within THETA) and the ranking is by it.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (pose = None, tol = 1e-9, max_radius = None, rpy = None, max_boxes = 200_000, index_only = false, path = None, cables = None, surface = None, tension_min = None, tension_max = None, tilt = None, rotation_index = false))]
    fn rank(
        &self,
        py: Python<'_>,
        pose: Option<&Bound<'_, PyAny>>,
        tol: f64,
        max_radius: Option<f64>,
        rpy: Option<&Bound<'_, PyAny>>,
        max_boxes: i64,
        index_only: bool,
        path: Option<PyRef<'_, PyPath>>,
        cables: Option<Vec<i64>>,
        surface: Option<PyRef<'_, crate::surfaces::PySurface>>,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
        tilt: Option<f64>,
        rotation_index: bool,
    ) -> PyResult<PyObject> {
        let me = self.limited(tension_min, tension_max)?;
        let this = &me;
        let carrier = path.is_some() || surface.is_some();
        if rotation_index && carrier {
            return Err(to_py_err(Error::argument(
                "rotation_index",
                "the rotation index is computed at a pose only; along a path or over a surface give tilt=THETA for the tilt-tolerant index",
            )));
        }
        if (tilt.is_some() || rotation_index) && !carrier {
            // tol, max_boxes and index_only are criterion 1's: tilt= and rotation_index= use
            // their own defaults, so a value given here would be silently dropped.
            let unused = [
                ("index_only", index_only),
                ("tol", tol != 1e-9),
                ("max_boxes", max_boxes != 200_000),
                ("max_radius", tilt.is_none() && max_radius.is_some()),
            ]
            .into_iter()
            .find(|&(_, given)| given);
            if let Some((keyword, _)) = unused {
                return Err(to_py_err(Error::argument(
                    keyword,
                    "not used by tilt= and rotation_index=, which have their own precision and budget",
                )));
            }
            let pose = pose.ok_or_else(|| {
                to_py_err(Error::argument(
                    "pose",
                    "tilt= and rotation_index= are at a pose",
                ))
            })?;
            return criteria::tilt(
                py,
                this,
                pose,
                rpy,
                cables,
                tilt,
                rotation_index,
                max_radius,
            );
        }
        match (pose, path, surface) {
            (Some(pose), None, None) => {
                if cables.is_some() {
                    return Err(to_py_err(Error::argument(
                        "cables",
                        "at a pose use Robot.reach(pose, cables) for one configuration",
                    )));
                }
                let r =
                    criteria::rank(py, this, pose, tol, max_radius, rpy, max_boxes, index_only)?;
                Ok(Bound::new(py, r)?.into_any().unbind())
            }
            (None, Some(path), None) => {
                let r = paths::rank_path(
                    py, this, &path, cables, tol, max_radius, rpy, max_boxes, tilt,
                )?;
                Ok(Bound::new(py, r)?.into_any().unbind())
            }
            (None, None, Some(surface)) => {
                let r = crate::surfaces::rank_surface(
                    py, this, &surface, cables, tol, max_radius, rpy, max_boxes, tilt,
                )?;
                Ok(Bound::new(py, r)?.into_any().unbind())
            }
            _ => Err(to_py_err(Error::argument(
                "pose",
                "give exactly one of a pose, a path (path=...) or a surface (surface=...)",
            ))),
        }
    }

    use crate::paths::plan_method;

    use crate::paths::segments_method;

    use crate::criteria::reach_method;

    use crate::fk::fk_method;

    use crate::subcc::subcc_method;

    use crate::uncertain::uncertain_method;

    /// World coordinates `b_i = c + R B_i` (m) of the attachments at `pose` (`rpy` in
    /// degrees), shape (m, 3): floating point, for plots (not certified).
    #[pyo3(signature = (pose, rpy = None))]
    fn attachment_points<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        rpy: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let pose = statics::to_pose(pose, rpy)?;
        Ok(array_rows(py, &pose.attachment_points_f64(&self.inner)))
    }

    /// The page of `cablerank report` as a string: one self-contained HTML document (inline
    /// CSS and SVG, no script) with the robot, the CC tables of every criterion at `pose`
    /// (enumeration, criterion 1, criterion 2 within `radius` m and `max_rotation` rad), a
    /// top view, and with `path` the validity intervals, criterion 1 along the path and a
    /// CC schedule. Criterion 3 with the bounds `dA`, `dB`, `drho` (m) and `max_boxes` boxes
    /// per CC (default 10000), as `cablerank report --dA --dB --drho --max-boxes`;
    /// `tension_min` / `tension_max` (N) replace every cable's limits. With
    /// `file`, also written there (checked before the analyses). Raises `PoseError`,
    /// `ConfigurationError`, `ArgumentError` as the analyses do.
    #[pyo3(signature = (pose, path = None, rpy = None, radius = 0.03, max_rotation = 0.1, file = None, dA = 0.005, dB = 0.001, drho = 0.005, max_boxes = None, tension_min = None, tension_max = None))]
    #[allow(non_snake_case)]
    #[allow(clippy::too_many_arguments)]
    fn report(
        &self,
        py: Python<'_>,
        pose: &Bound<'_, PyAny>,
        path: Option<PyRef<'_, PyPath>>,
        rpy: Option<&Bound<'_, PyAny>>,
        radius: f64,
        max_rotation: f64,
        file: Option<PathBuf>,
        dA: f64,
        dB: f64,
        drho: f64,
        max_boxes: Option<i64>,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<String> {
        let pose = statics::to_pose(pose, rpy)?;
        // Refuse an unwritable file before the analyses, not after (the command's check).
        if let Some(f) = &file {
            cablerank_cli::output_writable("file", &f.to_string_lossy()).map_err(to_py_err)?;
        }
        let mut opts = cablerank_cli::report::ReportOptions::default();
        opts.subcc.radius = radius;
        opts.subcc.max_rotation = max_rotation;
        // The core checks the bounds' values (and names dA, dB, drho in its errors).
        opts.uncertain.bounds.anchor = dA;
        opts.uncertain.bounds.attachment = dB;
        opts.uncertain.bounds.length = drho;
        if let Some(n) = max_boxes {
            opts.uncertain.max_boxes = paths::positive_boxes(n)?;
        }
        let robot = self.limited(tension_min, tension_max)?.inner;
        let path = path.map(|p| p.0.clone());
        let html = py
            .allow_threads(|| {
                cablerank_cli::report::report_html(&robot, None, &pose, path.as_deref(), &opts)
            })
            .into_py_result()?;
        if let Some(f) = file {
            std::fs::write(&f, &html).map_err(|e| {
                to_py_err(Error::argument(
                    "file",
                    format!("cannot write {}: {e}", f.display()),
                ))
            })?;
        }
        Ok(html)
    }

    fn __repr__(&self) -> String {
        let r = &self.inner;
        format!(
            "Robot(name={}, num_cables={}, mass={:?}, gravity={:?})",
            py_repr_str(r.name()),
            r.num_cables(),
            r.mass(),
            r.gravity()
        )
    }
}
}

/// A string as Python's `repr` writes it (single quotes).
fn py_repr_str(s: &str) -> String {
    format!("'{}'", s.replace('\\', "\\\\").replace('\'', "\\'"))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobot>()
}
