//! Criterion 2 (sub-configurations): `SubccReport` and `SubccConfiguration`, newtypes over
//! the core's `SubccReport` and `CcSubcc`, and the free function `subcc` that mirrors the
//! core's `subcc` / `subcc_all`. Subsets, solutions and safe radii are given as the
//! dictionaries of `cablerank subcc --json` (`cablerank_cli::subcc`), so there is one
//! schema. May depend on: the core's `criteria::subcc`, the CLI crate's JSON documents,
//! this crate's `errors`, `robot` and `statics`.

use crate::errors::{to_py_err, ToPyResult};
use crate::robot::PyRobot;
use crate::statics::{to_cables, to_pose};
use crate::{array1, json_to_py};
use cablerank::criteria::{CcSubcc, SafeRadius, SubccEngine, SubccOptions};
use cablerank::{Error, Pose, Robot};
use numpy::PyArray1;
use pyo3::prelude::*;

/// Criterion 2 for one CC: `verdict` is "safe" (every subset certified without solution
/// in the region), "unsafe" (some subset has a certified solution) or "undecided".
#[pyclass(module = "cablerank", name = "SubccConfiguration", frozen)]
#[derive(Clone)]
pub struct PySubccConfiguration {
    cc: CcSubcc,
    safe_radius: Option<SafeRadius>,
}

py_methods! {
impl PySubccConfiguration {
    /// The 6 cables of the CC, numbered from 1.
    get cables: Vec<usize> = |s| s.cc.cables.clone();

    /// "safe", "unsafe" or "undecided".
    get verdict: &'static str = |s| s.cc.verdict.as_str();

    /// Midpoints of the nominal cable lengths rho_j, m (enclosures in `to_dict()`).
    #[getter]
    fn lengths<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(
            py,
            &self.cc.lengths.iter().map(|x| x.mid()).collect::<Vec<_>>(),
        )
    }

    /// The 62 subsets as dictionaries: `cables`, `result` ("no_solution", "solution" or
    /// "undecided"), `status`, `boxes`, `solutions` (pose, CGR vector, angle, tensions,
    /// lengths, each an enclosure) and `undecided` (boxes left, with the reason).
    #[getter]
    fn subsets(&self, py: Python<'_>) -> PyResult<PyObject> {
        let d = cablerank_cli::subcc::cc_subcc_json(&self.cc, self.safe_radius.as_ref());
        json_to_py(py, &d["subsets"])
    }

    /// Enclosure of the largest safe radius as a dictionary (`lo`, `hi`, `cap`, `certified`,
    /// `runs`, `reason`), or None when it was not asked for.
    #[getter]
    fn safe_radius(&self, py: Python<'_>) -> PyResult<Option<PyObject>> {
        self.safe_radius
            .as_ref()
            .map(|r| json_to_py(py, &cablerank_cli::subcc::safe_radius_json(r)))
            .transpose()
    }

    /// Wall-clock time of the analysis, s.
    get seconds: f64 = |s| s.cc.seconds;

    /// This CC as in `cablerank subcc --json`.
    to_dict = |s| cablerank_cli::subcc::cc_subcc_json(&s.cc, s.safe_radius.as_ref());

    __repr__ = |s| format!(
        "SubccConfiguration(cables={:?}, verdict='{}')",
        s.cc.cables,
        s.cc.verdict.as_str()
    );
}
}

/// Criterion 2 at a pose: one `SubccConfiguration` per CC analysed.
#[pyclass(module = "cablerank", name = "SubccReport", frozen)]
pub struct PySubccReport {
    robot: std::sync::Arc<Robot>,
    pose: Pose,
    opts: SubccOptions,
    configurations: Vec<PySubccConfiguration>,
}

py_methods! {
impl PySubccReport {
    /// The CCs analysed, in lexicographic order.
    get configurations: Vec<PySubccConfiguration> = |s| s.configurations.clone();

    /// Radius of the ball of positions, m.
    get radius: f64 = |s| s.opts.radius;

    /// Largest rotation angle, rad.
    get max_rotation: f64 = |s| s.opts.max_rotation;

    /// The document printed by `cablerank subcc --json`.
    fn to_dict(&self, py: Python<'_>) -> PyResult<PyObject> {
        let ccs: Vec<CcSubcc> = self.configurations.iter().map(|c| c.cc.clone()).collect();
        let radii: Vec<Option<SafeRadius>> = self
            .configurations
            .iter()
            .map(|c| c.safe_radius.clone())
            .collect();
        json_to_py(
            py,
            &cablerank_cli::subcc::subcc_json(&self.robot, &self.pose, &self.opts, &ccs, &radii),
        )
    }

    fn __len__(&self) -> usize {
        self.configurations.len()
    }

    __repr__ = |s| format!(
        "SubccReport(pose={}, configurations={})",
        s.pose,
        s.configurations.len()
    );
}
}

shared_with_module_function! {
    /// Shared by `Robot.subcc` and `cablerank.subcc`.
    pub(crate) fn subcc(
        py: Python<'_>,
        robot: &PyRobot,
        pose: &Bound<'_, PyAny>,
        cc: Option<Vec<i64>>,
        radius: f64,
        max_rotation: f64,
        rpy: Option<&Bound<'_, PyAny>>,
        max_boxes: i64,
        safe_radius: bool,
        safe_radius_cap: f64,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
        engine: &str,
    ) -> PyResult<PySubccReport> {
        if !safe_radius && safe_radius_cap != 0.1 {
            return Err(to_py_err(Error::argument(
                "safe_radius_cap",
                "applies with safe_radius=True only; without it no safe radius is computed",
            )));
        }
        let pose = to_pose(pose, rpy)?;
        let cc = cc.map(|c| to_cables(robot, c)).transpose()?;
        let max_boxes = crate::paths::positive_boxes(max_boxes)?;
        let engine = match engine {
            "fk" => SubccEngine::Fk,
            "direct" => SubccEngine::Direct,
            other => {
                return Err(to_py_err(Error::argument(
                    "engine",
                    format!("expected \"fk\" or \"direct\", found {other:?}"),
                )))
            }
        };
        let opts = SubccOptions {
            radius,
            max_rotation,
            max_boxes,
            engine,
            ..Default::default()
        };
        let r = robot.limited(tension_min, tension_max)?.inner.clone();
        let configurations = py
            .allow_threads(|| -> cablerank::Result<Vec<PySubccConfiguration>> {
                let ccs = match &cc {
                    Some(c) => vec![cablerank::criteria::subcc(&r, &pose, c, &opts)?],
                    None => cablerank::criteria::subcc_all(&r, &pose, &opts)?.configurations,
                };
                ccs.into_iter()
                    .map(|c| {
                        let sr = if safe_radius {
                            Some(cablerank::criteria::safe_radius(
                                &r,
                                &pose,
                                &c.cables,
                                &opts,
                                safe_radius_cap,
                                1e-3,
                            )?)
                        } else {
                            None
                        };
                        Ok(PySubccConfiguration {
                            cc: c,
                            safe_radius: sr,
                        })
                    })
                    .collect()
            })
            .into_py_result()?;
        Ok(PySubccReport {
            robot: r,
            pose,
            opts,
            configurations,
        })
    }

    signature (pose, cc = None, radius = 0.03, max_rotation = 0.1, rpy = None, max_boxes = 2_000_000, safe_radius = false, safe_radius_cap = 0.1, tension_min = None, tension_max = None, engine = "fk");
    /// Criterion 2 for `robot` at `pose` (x, y, z in m; `rpy` in degrees): for the CC `cc` (6
    /// cables numbered from 1; None for every CC valid at the pose), is there a pose within
    /// `radius` (m) and `max_rotation` (rad) where fewer cables hold the platform?
    /// `tension_min` / `tension_max` (N) replace every cable's limits: fewer cables hold it
    /// only with tensions within them. `engine`: "fk" (the forward kinematics' search, one
    /// for all subsets; `max_boxes` is its budget) or "direct" (per subset; `max_boxes` per
    /// subset), as `cablerank subcc --engine`.
    #[pyfunction(name = "subcc")]
    pyfunction py_subcc names [("--cc", "cc"), ("cc", "cc")];
    /// Criterion 2 at the pose (sub-configurations within `radius` m and `max_rotation`
    /// rad). Same as `cablerank.subcc(robot, ...)`.
    method subcc_method in subcc names [("--cc", "cc"), ("cc", "cc")];
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySubccConfiguration>()?;
    m.add_class::<PySubccReport>()?;
    m.add_function(wrap_pyfunction!(py_subcc, m)?)
}
