//! Paths: `Path` (newtype over the core's `path::Path`), the validity intervals along a path
//! (`PathSegments`, `ConfigurationSegments`, from `criteria::segments`) and criterion 1 along a
//! path (`PathRanking`, `PathRankedConfiguration`, from `criteria::path_rank` and
//! `criteria::path_reach`). `to_dict()` returns the CLI's `--json` documents. May depend on: the
//! core's `path`, the CLI crate's JSON documents, this crate's `errors`, `robot`, `criteria`.

use crate::criteria::PyEnclosure;
use crate::errors::{to_py_err, ToPyResult};
use crate::robot::PyRobot;
use crate::{array_rows, json_to_py, rows3, vec3};
use cablerank::criteria::{
    CcPathReach, CcSegments, PathReachOptions, Plan, PlanOptions, SegmentOptions, Segments,
    ValidInterval,
};
use cablerank::path::{Path, Plane};
use cablerank::{Error, Rotation};
use numpy::PyArray2;
use pyo3::prelude::*;
use std::sync::Arc;

pub(crate) fn bad(name: &str, problem: String) -> PyErr {
    to_py_err(Error::argument(name, problem))
}

pub(crate) fn point(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<[f64; 3]> {
    vec3(obj).map_err(|found| {
        bad(
            name,
            format!("expected three coordinates (x, y, z) in metres, found {found}"),
        )
    })
}

/// The path through `points` (an array of shape (n, 3), m) that `shape` makes.
fn from_points(
    points: &Bound<'_, PyAny>,
    shape: fn(&[[f64; 3]]) -> cablerank::Result<Path>,
) -> PyResult<PyPath> {
    let pts = rows3(points).map_err(|found| {
        let what = format!("expected an array of shape (n, 3), found {found}");
        bad("points", what)
    })?;
    shape(&pts).into_py_result().map(|p| PyPath(Arc::new(p)))
}

/// A trajectory `c(t)` of the platform reference point, `t in [t0, t1]`, at constant
/// orientation: three expressions in `t`, or a built-in shape.
#[pyclass(module = "cablerank", name = "Path", frozen)]
#[derive(Clone)]
pub struct PyPath(pub(crate) Arc<Path>);

py_methods! {
impl PyPath {
    /// `c(t)` from three comma-separated expressions in `t` (m), e.g. "cos(t), sin(t), 2",
    /// for `t` in `[t0, t1]`.
    #[staticmethod]
    fn parse(text: &str, t0: f64, t1: f64) -> PyResult<PyPath> {
        Path::parse(text, t0, t1)
            .into_py_result()
            .map(|p| PyPath(Arc::new(p)))
    }

    /// The horizontal circle of centre `centre` (m) and radius `radius` (m); `t` is the
    /// angle (rad), by default 0 to 2 pi; with `t0`, `t1` an arc.
    #[staticmethod]
    #[pyo3(signature = (centre, radius, t0 = None, t1 = None))]
    fn circle(
        centre: &Bound<'_, PyAny>,
        radius: f64,
        t0: Option<f64>,
        t1: Option<f64>,
    ) -> PyResult<PyPath> {
        let c = point(centre, "centre")?;
        let p = match (t0, t1) {
            (None, None) => Path::circle(c, radius, Plane::XY),
            (Some(a), Some(b)) => Path::arc(c, radius, Plane::XY, a, b),
            _ => return Err(bad("t0", "give both t0 and t1, or neither".into())),
        };
        p.into_py_result().map(|p| PyPath(Arc::new(p)))
    }

    /// The straight segment from `p` to `q` (m); `t` is the distance from `p` (m).
    #[staticmethod]
    fn segment(p: &Bound<'_, PyAny>, q: &Bound<'_, PyAny>) -> PyResult<PyPath> {
        Path::segment(point(p, "p")?, point(q, "q")?)
            .into_py_result()
            .map(|p| PyPath(Arc::new(p)))
    }

    /// The polyline through `points` (shape (n, 3), m); `t` is the distance along it (m).
    #[staticmethod]
    fn polyline(points: &Bound<'_, PyAny>) -> PyResult<PyPath> {
        from_points(points, Path::polyline)
    }

    /// The Catmull-Rom spline through `points` (shape (n, 3), m); `t` from 0 to n - 1.
    #[staticmethod]
    fn spline(points: &Bound<'_, PyAny>) -> PyResult<PyPath> {
        from_points(points, Path::catmull_rom)
    }

    /// The parameter range `(t0, t1)`.
    get range: (f64, f64) = |s| s.0.range();

    /// The expression or the shape, for people.
    get description: String = |s| s.0.description().to_string();

    /// Floating-point points `c(t)` (m) at the parameters `t`, shape (len(t), 3); for plots.
    fn points<'py>(&self, py: Python<'py>, t: Vec<f64>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> = t.iter().map(|&x| self.0.point_f64(x)).collect();
        array_rows(py, &rows)
    }

    fn __repr__(&self) -> String {
        let (a, b) = self.0.range();
        format!("Path({:?}, t0={a:?}, t1={b:?})", self.0.description())
    }
}
}

type End = (f64, f64);

fn intervals_py(v: &[ValidInterval]) -> Vec<(End, End)> {
    v.iter()
        .map(|i| ((i.start.lo, i.start.hi), (i.end.lo, i.end.hi)))
        .collect()
}

/// The validity of one configuration along the path.
#[pyclass(module = "cablerank", name = "ConfigurationSegments", frozen)]
pub struct PyConfigurationSegments(CcSegments);

py_methods! {
impl PyConfigurationSegments {
    /// The 6 cables, numbered from 1, increasing.
    get cables: Vec<usize> = clone;

    /// The maximal validity intervals, in increasing t, each `((start_lo, start_hi),
    /// (end_lo, end_hi))`: certified enclosures of the parameters where it starts and stops
    /// being valid (`(t0, t0)` and `(t1, t1)` at the path's ends).
    get intervals: Vec<(End, End)> = |s| intervals_py(&s.0.intervals);

    /// Valid on some interval of the path.
    get valid_somewhere: bool = |s| s.0.valid_somewhere();

    /// This configuration as in `cablerank segments --json`.
    to_dict = |s| cablerank_cli::paths::cc_segments_json(&s.0);

    __repr__ = |s| format!(
        "ConfigurationSegments(cables={:?}, intervals={})",
        s.0.cables,
        s.0.intervals.len()
    );
}
}

/// The validity intervals of every 6-cable configuration along a path.
#[pyclass(module = "cablerank", name = "PathSegments", frozen)]
pub struct PyPathSegments {
    robot: Arc<cablerank::Robot>,
    path: Arc<Path>,
    rotation: Rotation,
    segments: Segments,
}

py_methods! {
impl PyPathSegments {
    /// Every configuration, in lexicographic order of the cables.
    #[getter]
    fn configurations(&self) -> Vec<PyConfigurationSegments> {
        self.segments
            .configurations
            .iter()
            .map(|c| PyConfigurationSegments(c.clone()))
            .collect()
    }

    /// The parameter range `(t0, t1)`.
    get range: (f64, f64) = |s| s.segments.range;

    /// Largest width of an end enclosure, in units of t.
    get tol: f64 = |s| s.segments.tol;

    /// The path.
    get path: PyPath = |s| PyPath(s.path.clone());

    /// The document printed by `cablerank segments --json`.
    to_dict = |s| cablerank_cli::paths::segments_json(&s.robot, &s.path, &s.rotation, &s.segments);

    /// The pictures of `cablerank segments --plot`, as an SVG document.
    fn to_svg(&self) -> String {
        cablerank_cli::paths::segments_svg(&self.robot, &self.path, &self.segments)
    }

    /// Write the pictures to `file` (`.svg`, or `.png` rasterised), as `--plot`.
    fn save_plot(&self, file: &str) -> PyResult<()> {
        cablerank_cli::paths::write_plot(file, &self.to_svg())
            .map_err(pyo3::exceptions::PyValueError::new_err)
    }

    fn __len__(&self) -> usize {
        self.segments.configurations.len()
    }

    fn __repr__(&self) -> String {
        let n = self
            .segments
            .configurations
            .iter()
            .filter(|c| c.valid_somewhere())
            .count();
        format!(
            "PathSegments(path={:?}, configurations={}, valid_somewhere={n})",
            self.path.description(),
            self.segments.configurations.len()
        )
    }
}
}

/// Criterion 1 along a path for one configuration.
#[pyclass(module = "cablerank", name = "PathRankedConfiguration", frozen)]
pub struct PyPathRankedConfiguration(CcPathReach);

py_methods! {
impl PyPathRankedConfiguration {
    /// The 6 cables, numbered from 1, increasing.
    get cables: Vec<usize> = clone;

    /// Valid at every point of the path.
    get valid_on_whole_path: bool;

    /// The validity intervals, as in `ConfigurationSegments.intervals`.
    get intervals: Vec<(End, End)> = |s| intervals_py(&s.0.intervals);

    /// Certified enclosure of the index on the path (m): the minimum over the path of the
    /// pose index; None when not valid on the whole path.
    get index: Option<PyEnclosure> = |s| s.0.index.map(PyEnclosure);

    /// Enclosure `(lo, hi)` of the parameter where the limiting condition is nearest.
    get argmin_t: Option<(f64, f64)> = |s| s.0.argmin.as_ref().map(|a| (a.t_lo, a.t_hi));

    /// The limiting condition, `{"kind": "tension", "cable": i}` or `{"kind":
    /// "singularity"}`, with `"condition_certified"`; None when there is none.
    #[getter]
    fn limiting(&self, py: Python<'_>) -> PyResult<Option<PyObject>> {
        match &self.0.argmin {
            Some(a) => {
                let mut v = cablerank_cli::json::condition_json(&a.condition);
                v.as_object_mut()
                    .expect("object")
                    .insert("condition_certified".into(), a.condition_certified.into());
                Ok(Some(json_to_py(py, &v)?))
            }
            None => Ok(None),
        }
    }

    /// The witness of the index's upper bound: `(t, ends)`, the parameter of the path point
    /// and the ends (shape (2, 3), m) of a segment on which the determinant has proven
    /// opposite signs, every point within `index.hi` of `c(t)`.
    #[getter]
    fn witness<'py>(&self, py: Python<'py>) -> Option<(f64, Bound<'py, PyArray2<f64>>)> {
        self.0
            .witness
            .as_ref()
            .map(|w| (w.t, array_rows(py, &w.ends)))
    }

    /// Valid on the whole path and the index enclosure as narrow as asked.
    get certified: bool;

    /// Why not certified (or not valid on the whole path), for people.
    get reason: Option<String> = clone;

    /// This configuration as in `cablerank rank --path ... --json`.
    to_dict = |s| cablerank_cli::paths::cc_path_reach_json(&s.0);

    fn __repr__(&self) -> String {
        match self.0.index {
            Some(i) => format!(
                "PathRankedConfiguration(cables={:?}, index={})",
                self.0.cables,
                crate::criteria::enclosure_repr(&i)
            ),
            None => format!(
                "PathRankedConfiguration(cables={:?}, valid_on_whole_path=False, intervals={})",
                self.0.cables,
                self.0.intervals.len()
            ),
        }
    }
}
}

/// A ranking along a path or over a surface (the `carrier`), owned: what `PathRanking` and
/// `SurfaceRanking` hold.
pub(crate) struct CarrierRanking<S, C> {
    pub(crate) robot: Arc<cablerank::Robot>,
    pub(crate) carrier: Arc<S>,
    pub(crate) rotation: Rotation,
    pub(crate) max_radius: f64,
    pub(crate) tol: f64,
    pub(crate) order_certified: bool,
    pub(crate) configurations: Vec<C>,
    /// The tilt, rad, when ranked by the tilt-tolerant index.
    pub(crate) tilt: Option<f64>,
}

impl<S, C> CarrierRanking<S, C> {
    /// The ranking as the CLI's documents take it.
    pub(crate) fn view(&self) -> cablerank_cli::paths::Ranking<'_, S, C> {
        cablerank_cli::paths::Ranking {
            robot: &self.robot,
            carrier: &self.carrier,
            rotation: &self.rotation,
            max_radius: self.max_radius,
            tol: self.tol,
            order_certified: self.order_certified,
            ccs: &self.configurations,
            tilt: self.tilt,
        }
    }
}

/// Criterion 1 along or over `carrier` for the configuration `cables` only (`one`) or for
/// every configuration (`all`, with whether the order is certified), with the options `opt`
/// made of `tol`, `max_radius` and `max_boxes` (by `options`); the GIL released.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub(crate) fn rank_carrier<S: Sync + Send, O: Sync, C: Send>(
    py: Python<'_>,
    robot: &PyRobot,
    carrier: Arc<S>,
    cables: Option<Vec<i64>>,
    (tol, max_radius, max_boxes): (f64, Option<f64>, i64),
    rpy: Option<&Bound<'_, PyAny>>,
    options: impl FnOnce(f64, Option<f64>, usize) -> O,
    one: fn(&cablerank::Robot, &S, &Rotation, &[usize], &O) -> cablerank::Result<C>,
    all: fn(&cablerank::Robot, &S, &Rotation, &O) -> cablerank::Result<(Vec<C>, bool)>,
) -> PyResult<CarrierRanking<S, C>> {
    let rotation = rotation(rpy)?;
    let opt = options(tol, max_radius, positive_boxes(max_boxes)?);
    let r = robot.inner.clone();
    let (configurations, order_certified) = one_or_all(
        py,
        robot,
        cables,
        |c| one(&r, &carrier, &rotation, c, &opt),
        || all(&r, &carrier, &rotation, &opt),
    )?;
    Ok(CarrierRanking {
        max_radius: max_radius.unwrap_or_else(|| r.default_max_radius()),
        robot: r,
        carrier,
        rotation,
        tol,
        order_certified,
        configurations,
        tilt: None,
    })
}

/// The options of the tilt-tolerant index along or over a carrier: the defaults, with `tol`
/// and `max_boxes` where given (other than `Robot.rank`'s defaults, 1e-9 and 200000).
pub(crate) fn tilt_options(tol: f64, max_boxes: usize) -> cablerank::criteria::TiltOptions {
    let mut t = cablerank::criteria::TiltOptions::default();
    if tol != 1e-9 {
        t.tol = tol;
    }
    if max_boxes != 200_000 {
        t.max_orientation_boxes = max_boxes;
    }
    t
}

/// The `#[pymethods]` of a ranking along a path or over a surface (`$noun`; the newtype
/// `$ty` over a [`CarrierRanking`] of `$cc`s, `$whole` the field of a CC valid on all of
/// it): the members they share, then `$extra`; and `$rank`, `Robot.rank` along or over a
/// `$carrier` (the core's `$one` and `$all` with the options `$opt`).
macro_rules! carrier_ranking_methods {
    (
        $ty:ident, $cc:ident, $whole:ident, $noun:literal,
        $rank:ident($carrier:ident, $opt:ident, $one:path, $all:path),
        { $($extra:tt)* }
    ) => {
        #[allow(clippy::too_many_arguments)]
        pub(crate) fn $rank(
            py: Python<'_>,
            robot: &PyRobot,
            carrier: &$carrier,
            cables: Option<Vec<i64>>,
            tol: f64,
            max_radius: Option<f64>,
            rpy: Option<&Bound<'_, PyAny>>,
            max_boxes: i64,
            tilt: Option<f64>,
        ) -> PyResult<$ty> {
            let options = |tol, max_radius, max_boxes| $opt {
                tol,
                max_radius,
                max_boxes,
                tilt,
                tilt_options: crate::paths::tilt_options(tol, max_boxes),
                ..$opt::default()
            };
            let all = |r: &_, c: &_, q: &_, o: &_| {
                $all(r, c, q, o).map(|k| (k.configurations, k.order_certified))
            };
            let budget = (tol, max_radius, max_boxes);
            let shape = carrier.0.clone();
            crate::paths::rank_carrier(py, robot, shape, cables, budget, rpy, options, $one, all)
                .map(|mut ranking| {
                    ranking.tilt = tilt;
                    $ty(ranking)
                })
        }

        #[pymethods]
        impl $ty {
            /// The configurations, best first.
            #[getter]
            fn configurations(&self) -> Vec<$cc> {
                self.0.configurations.iter().map(|c| $cc(c.clone())).collect()
            }

            #[doc = concat!("True when consecutive configurations valid on the whole ", $noun, " have disjoint index\nenclosures.")]
            #[getter]
            fn order_certified(&self) -> bool {
                self.0.order_certified
            }

            #[doc = concat!("Search radius around the ", $noun, ", m.")]
            #[getter]
            fn max_radius(&self) -> f64 {
                self.0.max_radius
            }

            /// Width asked of the index enclosures, m.
            #[getter]
            fn tol(&self) -> f64 {
                self.0.tol
            }

            fn __len__(&self) -> usize {
                self.0.configurations.len()
            }

            fn __repr__(&self) -> String {
                let n = self.0.configurations.iter().filter(|c| c.$whole).count();
                format!(
                    concat!("{}(", $noun, "={:?}, configurations={}, ", stringify!($whole), "={})"),
                    <$ty as pyo3::PyTypeInfo>::NAME,
                    self.0.carrier.description(),
                    self.0.configurations.len(),
                    n
                )
            }

            $($extra)*
        }
    };
}
pub(crate) use carrier_ranking_methods;

/// Criterion 1 along a path: the configurations valid on the whole path by decreasing
/// index, then those valid on part of it, then those valid nowhere.
#[pyclass(module = "cablerank", name = "PathRanking", frozen)]
pub struct PyPathRanking(CarrierRanking<Path, CcPathReach>);

carrier_ranking_methods!(
    PyPathRanking,
    PyPathRankedConfiguration,
    valid_on_whole_path,
    "path",
    rank_path(
        PyPath,
        PathReachOptions,
        cablerank::criteria::path_reach,
        cablerank::criteria::path_rank
    ),
    {
        /// The path.
        #[getter]
        fn path(&self) -> PyPath {
            PyPath(self.0.carrier.clone())
        }

        /// The index along the path of every configuration valid on the whole path, as drawn by
        /// `to_svg()`: one dict per configuration with `cables`, `t` and `index` (numpy arrays:
        /// the pose index at `samples + 1` equally spaced parameters, computed by criterion 1 at
        /// each point, index only, tolerance 1e-6 m, midpoint of its enclosure; m), `path_index`
        /// (the certified `Enclosure` of the index on the path) and `argmin_t` (midpoint of the
        /// enclosure of where it is reached, or None).
        #[pyo3(signature = (samples = cablerank::criteria::path_reach::INDEX_SAMPLES))]
        fn index_samples(&self, py: Python<'_>, samples: usize) -> PyResult<Vec<PyObject>> {
            let k = &self.0;
            let series = py
                .allow_threads(|| {
                    cablerank::criteria::index_series(
                        &k.robot,
                        &k.carrier,
                        &k.rotation,
                        k.max_radius,
                        &k.configurations,
                        samples,
                    )
                })
                .map_err(to_py_err)?;
            let by_cables = |c: &[usize]| {
                k.configurations
                    .iter()
                    .find(|k| k.cables == c)
                    .and_then(|k| k.index)
            };
            series
                .iter()
                .map(|s| {
                    let d = pyo3::types::PyDict::new(py);
                    d.set_item("cables", s.cables.clone())?;
                    let (t, v): (Vec<f64>, Vec<f64>) = s.samples.iter().copied().unzip();
                    d.set_item("t", crate::array1(py, &t))?;
                    d.set_item("index", crate::array1(py, &v))?;
                    d.set_item("path_index", by_cables(&s.cables).map(PyEnclosure))?;
                    d.set_item("argmin_t", s.argmin_t)?;
                    Ok(d.into_any().unbind())
                })
                .collect()
        }

        /// The document printed by `cablerank rank --path ... --json`.
        fn to_dict(&self, py: Python<'_>) -> PyResult<PyObject> {
            json_to_py(py, &cablerank_cli::paths::path_ranking_json(&self.0.view()))
        }

        /// The pictures of `cablerank rank --path ... --plot`, as an SVG document (the pose
        /// index is computed at sampled points of the path).
        fn to_svg(&self, py: Python<'_>) -> PyResult<String> {
            let k = &self.0;
            py.allow_threads(|| {
                cablerank_cli::paths::rank_path_svg(
                    &k.robot,
                    &k.carrier,
                    &k.rotation,
                    k.max_radius,
                    &k.configurations,
                )
            })
            .map_err(pyo3::exceptions::PyValueError::new_err)
        }

        /// Write the pictures to `file` (`.svg`, or `.png` rasterised), as `--plot`.
        fn save_plot(&self, py: Python<'_>, file: &str) -> PyResult<()> {
            let svg = self.to_svg(py)?;
            cablerank_cli::paths::write_plot(file, &svg)
                .map_err(pyo3::exceptions::PyValueError::new_err)
        }
    }
);

pub(crate) fn rotation(rpy: Option<&Bound<'_, PyAny>>) -> PyResult<Rotation> {
    match rpy {
        None => Ok(Rotation::identity()),
        Some(obj) => {
            let a = vec3(obj).map_err(|found| {
                bad(
                    "rpy",
                    format!("expected three angles (roll, pitch, yaw) in degrees, found {found}"),
                )
            })?;
            Rotation::from_rpy_deg(a).into_py_result()
        }
    }
}

/// A positive budget `name` of `units` (as the CLI's `--max-boxes`: a budget of nothing at all
/// is refused).
pub(crate) fn positive(name: &str, units: &str, n: i64) -> PyResult<usize> {
    usize::try_from(n).ok().filter(|&n| n > 0).ok_or_else(|| {
        bad(
            name,
            format!("expected a positive number of {units}, found {n}"),
        )
    })
}

/// The budget `max_boxes`, positive.
pub(crate) fn positive_boxes(n: i64) -> PyResult<usize> {
    positive("max_boxes", "boxes", n)
}

shared_with_module_function! {
    /// `Robot.segments`.
    pub(crate) fn segments(
        py: Python<'_>,
        robot: &PyRobot,
        path: PyRef<'_, PyPath>,
        rpy: Option<&Bound<'_, PyAny>>,
        tol: f64,
        max_boxes: i64,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<PyPathSegments> {
        let robot = &robot.limited(tension_min, tension_max)?;
        let rotation = rotation(rpy)?;
        let opts = SegmentOptions {
            tol,
            max_boxes: positive_boxes(max_boxes)?,
            ..SegmentOptions::default()
        };
        let (r, p) = (robot.inner.clone(), path.0.clone());
        let segments = py
            .allow_threads(|| cablerank::criteria::segments(&r, &p, &rotation, &opts))
            .into_py_result()?;
        Ok(PyPathSegments {
            robot: r,
            path: p,
            rotation,
            segments,
        })
    }

    signature (path, rpy = None, tol = 1e-10, max_boxes = 2_000_000, tension_min = None, tension_max = None);
    /// The validity intervals of every 6-cable configuration along `path` (a `Path`), at
    /// constant orientation `rpy` (degrees); `tol` is the width of each end enclosure in
    /// units of t.
    method segments_method in paths;
}

/// Criterion 1 for the configuration `cables` only (`one`, a ranking of one) or for every
/// configuration (`all`, with whether the order is certified), with the GIL released.
pub(crate) fn one_or_all<T: Send>(
    py: Python<'_>,
    robot: &PyRobot,
    cables: Option<Vec<i64>>,
    one: impl FnOnce(&[usize]) -> cablerank::Result<T> + Send,
    all: impl FnOnce() -> cablerank::Result<(Vec<T>, bool)> + Send,
) -> PyResult<(Vec<T>, bool)> {
    let cables = cables
        .map(|c| crate::statics::to_cables(robot, c))
        .transpose()?;
    py.allow_threads(|| match &cables {
        Some(c) => Ok((vec![one(c)?], true)),
        None => all(),
    })
    .into_py_result()
}

/// A CC schedule along a path: portions, each with one configuration valid on all of it
/// and the commanded lengths of the other cables.
#[pyclass(module = "cablerank", name = "Plan", frozen)]
pub struct PyPlan {
    robot: Arc<cablerank::Robot>,
    path: Arc<Path>,
    rotation: Rotation,
    plan: Plan,
}

py_methods! {
impl PyPlan {
    /// The smallest index along the way (m): the minimum of the portions' certified indices.
    get index: PyEnclosure = |s| PyEnclosure(s.plan.index);

    /// Every portion valid on all of it with its index certified to tol.
    get certified: bool = |s| s.plan.certified;

    /// The path.
    get path: PyPath = |s| PyPath(s.path.clone());

    /// The portions as dictionaries (as in `cablerank plan --json`): `t` `{lo, hi}`,
    /// `cables`, `index`, `valid_on_whole_portion`, `argmin`, `slack_cables` (each `cable`,
    /// `max_length`, `command`, m).
    #[getter]
    fn portions(&self, py: Python<'_>) -> PyResult<PyObject> {
        let doc =
            cablerank_cli::paths::plan_json(&self.robot, &self.path, &self.rotation, &self.plan);
        json_to_py(py, &doc["portions"])
    }

    /// The document printed by `cablerank plan --json`.
    to_dict = |s| cablerank_cli::paths::plan_json(&s.robot, &s.path, &s.rotation, &s.plan);

    fn __len__(&self) -> usize {
        self.plan.portions.len()
    }

    __repr__ = |s| format!(
        "Plan(path={:?}, portions={}, index={})",
        s.path.description(),
        s.plan.portions.len(),
        crate::criteria::enclosure_repr(&s.plan.index)
    );
}
}

shared_with_module_function! {
    /// `Robot.plan`.
    pub(crate) fn plan(
        py: Python<'_>,
        robot: &PyRobot,
        path: PyRef<'_, PyPath>,
        rpy: Option<&Bound<'_, PyAny>>,
        slack_margin: f64,
        grid: i64,
        tol: f64,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<PyPlan> {
        let robot = &robot.limited(tension_min, tension_max)?;
        let rotation = rotation(rpy)?;
        let grid = usize::try_from(grid).map_err(|_| {
            bad(
                "grid",
                format!("expected a positive number of grid steps, found {grid}"),
            )
        })?;
        let mut opt = PlanOptions {
            slack_margin,
            grid,
            ..PlanOptions::default()
        };
        opt.reach.tol = tol;
        let (r, p) = (robot.inner.clone(), path.0.clone());
        let plan = py
            .allow_threads(|| cablerank::criteria::plan(&r, &p, &rotation, &opt))
            .into_py_result()?;
        Ok(PyPlan {
            robot: r,
            path: p,
            rotation,
            plan,
        })
    }

    signature (path, rpy = None, slack_margin = 0.05, grid = 64, tol = 1e-9, tension_min = None, tension_max = None);
    /// A CC schedule along `path`: portions each with one configuration valid on all of
    /// it, chosen to maximise the smallest index along the way, and the lengths to command
    /// for the other cables (their certified largest length + `slack_margin`, m).
    method plan_method in paths;
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyPath>()?;
    m.add_class::<PyConfigurationSegments>()?;
    m.add_class::<PyPathSegments>()?;
    m.add_class::<PyPathRankedConfiguration>()?;
    m.add_class::<PyPathRanking>()?;
    m.add_class::<PyPlan>()?;
    Ok(())
}
