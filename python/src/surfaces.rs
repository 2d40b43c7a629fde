//! Surfaces: `Surface` (newtype over the core's `path::Surface`) and criterion 1 over a
//! surface (`SurfaceRanking`, `SurfaceRankedConfiguration`, from `criteria::surface_rank` and
//! `criteria::surface_reach`). `to_dict()` returns the CLI's `--json` documents. May depend on:
//! the core's `path`, the CLI crate's JSON documents, this crate's `errors`, `robot`,
//! `criteria`, `paths`.

use crate::criteria::PyEnclosure;
use crate::errors::ToPyResult;
use crate::paths::{bad, carrier_ranking_methods, point, CarrierRanking};
use crate::robot::PyRobot;
use crate::{array_rows, json_to_py};
use cablerank::criteria::{CcSurfaceReach, SurfaceReachOptions};
use cablerank::path::{Plane, Surface};
use numpy::PyArray2;
use pyo3::prelude::*;
use std::sync::Arc;

/// A surface `c(u, v)` of the platform reference point over `[u0, u1] x [v0, v1]`, at
/// constant orientation: three expressions in `u` and `v`, or a built-in shape.
#[pyclass(module = "cablerank", name = "Surface", frozen)]
#[derive(Clone)]
pub struct PySurface(pub(crate) Arc<Surface>);

py_methods! {
impl PySurface {
    /// `c(u, v)` from three comma-separated expressions in `u` and `v` (m), e.g.
    /// "1+u*cos(v), u*sin(v), 2", over `[u0, u1] x [v0, v1]` (a range may be one value).
    #[staticmethod]
    fn parse(text: &str, u0: f64, u1: f64, v0: f64, v1: f64) -> PyResult<PySurface> {
        Surface::parse(text, (u0, u1), (v0, v1))
            .into_py_result()
            .map(|s| PySurface(Arc::new(s)))
    }

    /// The horizontal disk of centre `centre` (m) and radius `radius` (m): `u` is the
    /// distance from the centre (0 to `radius`, m), `v` the angle (0 to 2 pi, rad).
    #[staticmethod]
    fn disk(centre: &Bound<'_, PyAny>, radius: f64) -> PyResult<PySurface> {
        Surface::disk(point(centre, "centre")?, radius, Plane::XY)
            .into_py_result()
            .map(|s| PySurface(Arc::new(s)))
    }

    /// The rectangle with corner `p` and neighbouring corners `q` and `r` (m; the edges pq
    /// and pr orthogonal): `u` is the distance from `p` along pq, `v` along pr (m).
    #[staticmethod]
    fn rectangle(
        p: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        r: &Bound<'_, PyAny>,
    ) -> PyResult<PySurface> {
        Surface::rectangle(point(p, "p")?, point(q, "q")?, point(r, "r")?)
            .into_py_result()
            .map(|s| PySurface(Arc::new(s)))
    }

    /// The same surface on other parameter ranges (within a shape's own ranges; any angle
    /// range for a disk).
    fn with_ranges(&self, u0: f64, u1: f64, v0: f64, v1: f64) -> PyResult<PySurface> {
        (*self.0)
            .clone()
            .with_ranges((u0, u1), (v0, v1))
            .into_py_result()
            .map(|s| PySurface(Arc::new(s)))
    }

    /// The range `(u0, u1)` of `u`.
    get u_range: (f64, f64) = |s| s.0.ranges().0;

    /// The range `(v0, v1)` of `v`.
    get v_range: (f64, f64) = |s| s.0.ranges().1;

    /// The expression or the shape, for people.
    get description: String = |s| s.0.description().to_string();

    /// Floating-point points `c(u[k], v[k])` (m), shape (len(u), 3); for plots.
    fn points<'py>(
        &self,
        py: Python<'py>,
        u: Vec<f64>,
        v: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        if u.len() != v.len() {
            return Err(bad(
                "v",
                format!(
                    "expected as many v as u values, found {} and {}",
                    v.len(),
                    u.len()
                ),
            ));
        }
        let rows: Vec<[f64; 3]> = u
            .iter()
            .zip(&v)
            .map(|(&a, &b)| self.0.point_f64(a, b))
            .collect();
        Ok(array_rows(py, &rows))
    }

    fn __repr__(&self) -> String {
        let ((a, b), (c, d)) = self.0.ranges();
        format!(
            "Surface({:?}, u=({a:?}, {b:?}), v=({c:?}, {d:?}))",
            self.0.description()
        )
    }
}
}

/// Criterion 1 over a surface for one configuration.
#[pyclass(module = "cablerank", name = "SurfaceRankedConfiguration", frozen)]
pub struct PySurfaceRankedConfiguration(CcSurfaceReach);

py_methods! {
impl PySurfaceRankedConfiguration {
    /// The 6 cables, numbered from 1, increasing.
    get cables: Vec<usize> = clone;

    /// Proven valid at every point of the surface.
    get valid_on_whole_surface: bool;

    /// Neither proven valid on the whole surface nor proven not valid (see `reason`).
    get undecided: bool = |s| s.0.undecided();

    /// The certificate that it is not valid on the whole surface, as in `--json`:
    /// `{"kind": "invalid", "u", "v", "position", "condition"}` (a tension proven negative
    /// at that surface point) or `{"kind": "singular_between", "ends": [{"u", "v"}, ...]}`;
    /// None when valid on the whole surface or undecided.
    #[getter]
    fn not_valid(&self, py: Python<'_>) -> PyResult<PyObject> {
        json_to_py(py, &self.doc()["not_valid"])
    }

    /// Certified enclosure of the index over the surface (m): the minimum over the surface
    /// of the pose index; None when not valid on the whole surface.
    get index: Option<PyEnclosure> = |s| s.0.index.map(PyEnclosure);

    /// Enclosure `(lo, hi)` of the parameter `u` where the limiting condition is nearest.
    get argmin_u: Option<(f64, f64)> = |s| s.0.argmin.as_ref().map(|a| a.u);

    /// Enclosure `(lo, hi)` of the parameter `v` where the limiting condition is nearest.
    get argmin_v: Option<(f64, f64)> = |s| s.0.argmin.as_ref().map(|a| a.v);

    /// The limiting condition, `{"kind": "tension", "cable": i}` or `{"kind":
    /// "singularity"}`, with `"condition_certified"`; None when there is none.
    #[getter]
    fn limiting(&self, py: Python<'_>) -> PyResult<PyObject> {
        let doc = self.doc();
        let a = &doc["argmin"];
        if a.is_null() {
            return Ok(py.None());
        }
        let mut v = a["condition"].clone();
        v.as_object_mut().expect("object").insert(
            "condition_certified".into(),
            a["condition_certified"].clone(),
        );
        json_to_py(py, &v)
    }

    /// The witness of the index's upper bound: `(u, v, ends)`, the parameters of the surface
    /// point and the ends (shape (2, 3), m) of a segment on which the determinant has proven
    /// opposite signs, every point within `index.hi` of `c(u, v)`.
    #[getter]
    fn witness<'py>(&self, py: Python<'py>) -> Option<(f64, f64, Bound<'py, PyArray2<f64>>)> {
        self.0
            .witness
            .as_ref()
            .map(|w| (w.u, w.v, array_rows(py, &w.ends)))
    }

    /// Valid on the whole surface and the index enclosure as narrow as asked.
    get certified: bool;

    /// Why not certified (or not valid on the whole surface), for people.
    get reason: Option<String> = clone;

    /// This configuration as in `cablerank rank --surface ... --json`.
    to_dict = |s| s.doc();

    fn __repr__(&self) -> String {
        match self.0.index {
            Some(i) => format!(
                "SurfaceRankedConfiguration(cables={:?}, index=Enclosure(lo={:?}, hi={:?}))",
                self.0.cables, i.lo, i.hi
            ),
            None => format!(
                "SurfaceRankedConfiguration(cables={:?}, valid_on_whole_surface=False, undecided={})",
                self.0.cables,
                if self.0.undecided() { "True" } else { "False" }
            ),
        }
    }
}
}

impl PySurfaceRankedConfiguration {
    fn doc(&self) -> serde_json::Value {
        cablerank_cli::surfaces::cc_surface_reach_json(&self.0)
    }
}

/// Criterion 1 over a surface: the configurations valid on the whole surface by decreasing
/// index, then the undecided ones, then those proven not valid on it.
#[pyclass(module = "cablerank", name = "SurfaceRanking", frozen)]
pub struct PySurfaceRanking(CarrierRanking<Surface, CcSurfaceReach>);

carrier_ranking_methods!(
    PySurfaceRanking,
    PySurfaceRankedConfiguration,
    valid_on_whole_surface,
    "surface",
    rank_surface(
        PySurface,
        SurfaceReachOptions,
        cablerank::criteria::surface_reach,
        cablerank::criteria::surface_rank
    ),
    {
        /// The document printed by `cablerank rank --surface ... --json`.
        fn to_dict(&self, py: Python<'_>) -> PyResult<PyObject> {
            let doc = cablerank_cli::surfaces::surface_ranking_json(&self.0.view());
            json_to_py(py, &doc)
        }
    }
);

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySurface>()?;
    m.add_class::<PySurfaceRankedConfiguration>()?;
    m.add_class::<PySurfaceRanking>()?;
    Ok(())
}
