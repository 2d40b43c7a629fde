//! Criterion 1 (reach): `Ranking`, `RankedConfiguration`, `ConditionDistance` and
//! `Enclosure`, newtypes over the core's `Ranking`, `CcReach`, `ConditionReach` and
//! `Enclosure`, and the free functions `rank` and `reach` that mirror the core's.
//! `to_dict()` returns the CLI's `--json` documents (`cablerank_cli::json`), so there is
//! one schema. May depend on: the core's `criteria`, the CLI crate's JSON documents, this
//! crate's `errors`, `robot` and `statics`.

use crate::errors::ToPyResult;
use crate::robot::PyRobot;
use crate::statics::{tensions_py, to_cables, to_pose, PyTensions};
use crate::{array1, array_rows, json_to_py};
use cablerank::criteria::{
    CcReach, Condition, ConditionReach, Enclosure, Ranking, ReachOptions, Witness,
};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use std::sync::Arc;

fn options(
    tol: f64,
    max_radius: Option<f64>,
    max_boxes: i64,
    index_only: bool,
) -> PyResult<ReachOptions> {
    // As the CLI's `--max-boxes`: a budget of no box at all is refused.
    let max_boxes = crate::paths::positive_boxes(max_boxes)?;
    Ok(ReachOptions {
        tol,
        max_radius,
        max_boxes,
        index_only,
    })
}

/// A certified enclosure `lo <= r <= hi` of a distance, m; `hi` is None when only
/// `r >= lo` is proven (no zero within the search radius; then `lo` is the radius).
#[pyclass(module = "cablerank", name = "Enclosure", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyEnclosure(pub(crate) Enclosure);

py_methods! {
impl PyEnclosure {
    /// Proven lower bound, m.
    get lo: f64;

    /// Proven upper bound, m, or None when only the lower bound is proven.
    get hi: Option<f64>;

    /// `hi - lo`, m (infinite when `hi` is None).
    get width: f64 = |s| s.0.width();

    /// Whether `lo <= x <= hi` (x in m).
    fn contains(&self, x: f64) -> bool {
        self.0.contains(x)
    }

    fn __repr__(&self) -> String {
        enclosure_repr(&self.0)
    }
}
}

/// `Enclosure(lo=.., hi=..)` as Python shows it (`hi=None` for a one-sided enclosure).
pub(crate) fn enclosure_repr(e: &Enclosure) -> String {
    match e.hi {
        Some(h) => format!("Enclosure(lo={:?}, hi={:?})", e.lo, h),
        None => format!("Enclosure(lo={:?}, hi=None)", e.lo),
    }
}

/// The distance from the pose to the zero set of one determinant: a tension reaching zero
/// (`kind == "tension"`, for cable `cable`) or a singularity (`kind == "singularity"`).
#[pyclass(module = "cablerank", name = "ConditionDistance", frozen)]
#[derive(Clone)]
pub struct PyConditionDistance(pub(crate) ConditionReach);

py_methods! {
impl PyConditionDistance {
    /// `"tension"` or `"singularity"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.0.condition {
            Condition::Tension { .. } | Condition::TensionMax { .. } => "tension",
            Condition::Singularity => "singularity",
        }
    }

    /// For a tension: `"min"` (the tension reaches its minimum, 0 by default) or `"max"`
    /// (its maximum); None for the singularity.
    #[getter]
    fn limit(&self) -> Option<&'static str> {
        match self.0.condition {
            Condition::Tension { .. } => Some("min"),
            Condition::TensionMax { .. } => Some("max"),
            Condition::Singularity => None,
        }
    }

    /// The value of that limit, N; None for the singularity.
    get limit_value: Option<f64> = |s| s.0.limit;

    /// The cable whose tension reaches zero (numbered from 1); None for the singularity.
    #[getter]
    fn cable(&self) -> Option<usize> {
        match self.0.condition {
            Condition::Tension { cable } | Condition::TensionMax { cable } => Some(cable),
            Condition::Singularity => None,
        }
    }

    /// Certified enclosure of the distance, m.
    get distance: PyEnclosure = |s| PyEnclosure(s.0.distance);

    /// Certificate of the upper bound, world frame, m, shape (2, 3): the ends of a segment
    /// on which the determinant has proven opposite signs (`witness_kind == "sign_change"`),
    /// or the corners lo, hi of a box in which Krawczyk proved a zero (`"krawczyk"`); None
    /// when there is no upper bound.
    #[getter]
    fn witness<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        match &self.0.witness {
            Some(Witness::SignChange { ends }) => Some(array_rows(py, ends)),
            Some(Witness::Krawczyk { lo, hi }) => Some(array_rows(py, &[*lo, *hi])),
            None => None,
        }
    }

    /// `"sign_change"`, `"krawczyk"`, or None (see `witness`).
    #[getter]
    fn witness_kind(&self) -> Option<&'static str> {
        match &self.0.witness {
            Some(Witness::SignChange { .. }) => Some("sign_change"),
            Some(Witness::Krawczyk { .. }) => Some("krawczyk"),
            None => None,
        }
    }

    /// True when the enclosure is as narrow as asked (width <= tol), or is the proven
    /// one-sided `r >= max_radius`.
    get certified: bool;

    /// Why not certified, for people; None when certified.
    get reason: Option<String> = clone;

    /// Boxes processed by the branch and bound.
    get boxes: usize;

    /// Highest degree of the determinant whose coefficients provably do not vanish.
    get proven_degree: usize;

    /// Largest magnitude of the determinant's coefficients above degree 3.
    get max_coefficient_above_3: f64;

    /// This condition as in `cablerank rank --json`.
    to_dict = |s| cablerank_cli::json::condition_reach_json(&s.0);

    fn __repr__(&self) -> String {
        let what = match self.0.condition {
            Condition::Tension { cable } => format!("kind='tension', cable={cable}"),
            Condition::TensionMax { cable } => {
                format!("kind='tension', cable={cable}, limit='max'")
            }
            Condition::Singularity => "kind='singularity'".to_string(),
        };
        format!(
            "ConditionDistance({what}, distance={}, certified={})",
            PyEnclosure(self.0.distance).__repr__(),
            py_bool(self.0.certified)
        )
    }
}
}

fn py_bool(b: bool) -> &'static str {
    if b {
        "True"
    } else {
        "False"
    }
}

/// One configuration ranked by criterion 1: its index is the smallest distance from the
/// pose to a zero of a tension or to a singularity, at constant orientation.
#[pyclass(module = "cablerank", name = "RankedConfiguration", frozen)]
#[derive(Clone)]
pub struct PyRankedConfiguration(pub(crate) CcReach);

py_methods! {
impl PyRankedConfiguration {
    /// The 6 cables, numbered from 1, increasing.
    get cables: Vec<usize> = clone;

    /// Status at the pose: `"valid"`, `"invalid"` or `"undecided"` (distances are computed
    /// for valid configurations only).
    get status: &'static str = |s| s.0.status.as_str();

    /// Tension enclosures at the pose, N, in the order of `cables`, or None.
    get tensions: Option<PyTensions> = |s| tensions_py(&s.0.tensions);

    /// Certified enclosure of the index, m: the minimum of the distances.
    get index: PyEnclosure = |s| PyEnclosure(s.0.index);

    /// The condition giving the index's upper bound (the limiting one), or None.
    #[getter]
    fn limiting(&self) -> Option<PyConditionDistance> {
        let l = self.0.limiting?;
        self.0
            .conditions
            .iter()
            .find(|c| c.condition == l)
            .cloned()
            .map(PyConditionDistance)
    }

    /// The distances: tension conditions in the order of `cables`, then the singularity.
    #[getter]
    fn conditions(&self) -> Vec<PyConditionDistance> {
        self.0
            .conditions
            .iter()
            .cloned()
            .map(PyConditionDistance)
            .collect()
    }

    /// True when every condition is certified.
    get certified: bool;

    /// Why not certified (or why undecided), for people; None otherwise.
    get reason: Option<String> = clone;

    /// This configuration as in `cablerank rank --json`.
    to_dict = |s| cablerank_cli::json::cc_reach_json(&s.0);

    __repr__ = |s| format!(
        "RankedConfiguration(cables={:?}, status='{}', index={}, certified={})",
        s.0.cables,
        s.0.status.as_str(),
        PyEnclosure(s.0.index).__repr__(),
        py_bool(s.0.certified)
    );
}
}

/// The configurations at a pose ranked by criterion 1: valid ones by decreasing index,
/// then the undecided ones (with their reason); invalid ones are left out.
#[pyclass(module = "cablerank", name = "Ranking", frozen)]
pub struct PyRanking {
    robot: Arc<cablerank::Robot>,
    ranking: Ranking,
}

py_methods! {
impl PyRanking {
    /// The ranked configurations, best first.
    #[getter]
    fn configurations(&self) -> Vec<PyRankedConfiguration> {
        self.ranking
            .configurations
            .iter()
            .cloned()
            .map(PyRankedConfiguration)
            .collect()
    }

    /// True when consecutive valid configurations have disjoint index enclosures (the
    /// order is proven).
    get order_certified: bool = |s| s.ranking.order_certified;

    /// Search radius used, m.
    get max_radius: f64 = |s| s.ranking.max_radius;

    /// Width asked of every distance enclosure, m.
    get tol: f64 = |s| s.ranking.tol;

    /// Position of the platform, world frame, m, shape (3,).
    #[getter]
    fn pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.ranking.pose.position)
    }

    /// Orientation of the platform: roll, pitch, yaw in degrees, shape (3,).
    #[getter]
    fn rpy<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.ranking.pose.rotation.rpy_deg())
    }

    /// The document printed by `cablerank rank --json`, as `json.loads` gives it.
    to_dict = |s| cablerank_cli::json::ranking_json(&s.robot, &s.ranking);

    fn __len__(&self) -> usize {
        self.ranking.configurations.len()
    }

    __repr__ = |s| format!(
        "Ranking(pose={}, configurations={}, order_certified={})",
        s.ranking.pose,
        s.ranking.configurations.len(),
        py_bool(s.ranking.order_certified)
    );
}
}

shared_with_module_function! {
    pub(crate) fn rank(
        py: Python<'_>,
        robot: &PyRobot,
        pose: &Bound<'_, PyAny>,
        tol: f64,
        max_radius: Option<f64>,
        rpy: Option<&Bound<'_, PyAny>>,
        max_boxes: i64,
        index_only: bool,
    ) -> PyResult<PyRanking> {
        let pose = to_pose(pose, rpy)?;
        let opt = options(tol, max_radius, max_boxes, index_only)?;
        let r = robot.inner.clone();
        let ranking = py
            .allow_threads(|| cablerank::criteria::rank(&r, &pose, &opt))
            .into_py_result()?;
        Ok(PyRanking { robot: r, ranking })
    }

    signature (pose, tol = 1e-9, max_radius = None, rpy = None, max_boxes = 200_000, index_only = false);
    /// Criterion 1 for `robot` at `pose` (x, y, z in m; `rpy` in degrees): every valid
    /// configuration ranked by decreasing index, then the undecided ones. `tol` is the width
    /// asked of every distance enclosure (m), `max_radius` the search radius (m; None for the
    /// diagonal of the anchors' bounding box), `max_boxes` the box budget per condition.
    #[pyfunction(name = "rank")]
    pyfunction py_rank;
}

/// `rank(..., tilt=THETA)` / `rotation_index=True` at a pose: the dictionary of
/// `cablerank rank --tilt THETA --rotation-index --json`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tilt(
    py: Python<'_>,
    robot: &PyRobot,
    pose: &Bound<'_, PyAny>,
    rpy: Option<&Bound<'_, PyAny>>,
    cables: Option<Vec<i64>>,
    tilt: Option<f64>,
    rotation_index: bool,
    max_radius: Option<f64>,
) -> PyResult<PyObject> {
    use cablerank::criteria::{
        rotation_index as rot1, rotation_rank, tilt_rank, tilt_reach, TiltOptions,
    };
    let pose = to_pose(pose, rpy)?;
    let cables = cables.map(|c| to_cables(robot, c)).transpose()?;
    let opt = TiltOptions {
        max_radius,
        ..TiltOptions::default()
    };
    let r = robot.inner.clone();
    let (t, rot) = py
        .allow_threads(|| -> cablerank::Result<_> {
            let t = match tilt {
                Some(th) => Some(match &cables {
                    Some(c) => vec![tilt_reach(&r, &pose, c, th, &opt)?],
                    None => tilt_rank(&r, &pose, th, &opt)?,
                }),
                None => None,
            };
            let rot = if rotation_index {
                Some(match &cables {
                    Some(c) => vec![rot1(&r, &pose, c, None, &opt)?],
                    None => rotation_rank(&r, &pose, &opt)?,
                })
            } else {
                None
            };
            Ok((t, rot))
        })
        .into_py_result()?;
    json_to_py(
        py,
        &cablerank_cli::json::tilt_json(&r, &pose, t.as_deref(), rot.as_deref()),
    )
}

shared_with_module_function! {
    pub(crate) fn reach(
        py: Python<'_>,
        robot: &PyRobot,
        pose: &Bound<'_, PyAny>,
        cables: Vec<i64>,
        tol: f64,
        max_radius: Option<f64>,
        rpy: Option<&Bound<'_, PyAny>>,
        max_boxes: i64,
        index_only: bool,
    ) -> PyResult<PyRankedConfiguration> {
        let pose = to_pose(pose, rpy)?;
        let cables = to_cables(robot, cables)?;
        let opt = options(tol, max_radius, max_boxes, index_only)?;
        let r = robot.inner.clone();
        py.allow_threads(|| cablerank::criteria::reach(&r, &pose, &cables, &opt))
            .into_py_result()
            .map(PyRankedConfiguration)
    }

    signature (pose, cables, tol = 1e-9, max_radius = None, rpy = None, max_boxes = 200_000, index_only = false);
    /// Criterion 1 for one configuration (6 cables numbered from 1).
    method reach_method in criteria;
    /// Criterion 1 for one configuration `cables` (6 cables numbered from 1) of `robot` at
    /// `pose`; options as for `rank`.
    #[pyfunction(name = "reach")]
    pyfunction py_reach;
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyEnclosure>()?;
    m.add_class::<PyConditionDistance>()?;
    m.add_class::<PyRankedConfiguration>()?;
    m.add_class::<PyRanking>()?;
    m.add_function(wrap_pyfunction!(py_rank, m)?)?;
    m.add_function(wrap_pyfunction!(py_reach, m)?)?;
    Ok(())
}
