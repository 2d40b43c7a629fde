//! The robustness map: `_map_chunk`, the native half of `cablerank.map` (the pure-Python
//! half, `cablerank/_map.py`, splits the grid into chunks, sends them to an executor and
//! assembles the arrays). One chunk is a range of flat point indices of the grid, computed
//! by the core's `criteria::map_range` on all cores with the GIL released, so a chunk's
//! points are exactly those of a local run. May depend on: the core's `criteria::map`,
//! this crate's `errors`, `robot` and `statics`.

use crate::errors::ToPyResult;
use crate::robot::PyRobot;
use cablerank::criteria::{map_range, Grid, ReachOptions};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

type Axis = (f64, f64, usize);

/// Compute the points `start..stop` (flat indices, x fastest, then y, then z) of the grid
/// `(x, y, z)`, each axis `(lo, hi, n)` in m, at orientation `rpy` (degrees), by criterion 1
/// in index-only mode. Returns a dict of flat numpy arrays of length `stop - start`:
/// `valid_ccs`, `undecided_ccs` (int64), `best_cables` (int64, shape (k, 6), 0 for none),
/// `index_lo`, `index_hi` (float64, m; NaN for none, inf when only `index >= lo` is proven),
/// `best_certified` (bool), `status` (uint8: 0 ok, 1 undecided, 2 no_valid_cc, 3 outside,
/// 4 not_computed), and `reason` (a list of str or None); plus `max_radius` (m).
#[pyfunction]
#[pyo3(signature = (robot, x, y, z, start, stop, rpy = None, tol = 1e-9, max_radius = None, max_boxes = 200_000))]
#[allow(clippy::too_many_arguments)]
fn _map_chunk<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    x: Axis,
    y: Axis,
    z: Axis,
    start: usize,
    stop: usize,
    rpy: Option<&Bound<'py, PyAny>>,
    tol: f64,
    max_radius: Option<f64>,
    max_boxes: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let grid = Grid::new(x, y, z).into_py_result()?;
    let rotation = crate::paths::rotation(rpy)?;
    let max_boxes = crate::paths::positive_boxes(max_boxes)?;
    let opts = ReachOptions {
        tol,
        max_radius,
        max_boxes,
        index_only: true,
    };
    let result = crate::chunk(py, robot, |r, never| {
        map_range(r, &grid, &rotation, &opts, start..stop, &|_| {}, never)
    })?;
    let pts = &result.points;
    let d = PyDict::new(py);
    let ints = |f: &dyn Fn(&cablerank::criteria::MapPoint) -> i64| {
        PyArray1::from_vec(py, pts.iter().map(f).collect())
    };
    d.set_item("valid_ccs", ints(&|p| p.valid_ccs as i64))?;
    d.set_item("undecided_ccs", ints(&|p| p.undecided_ccs as i64))?;
    let cables: Vec<i64> = pts
        .iter()
        .flat_map(|p| {
            p.best
                .clone()
                .unwrap_or_else(|| vec![0; 6])
                .into_iter()
                .map(|c| c as i64)
        })
        .collect();
    d.set_item(
        "best_cables",
        Array2::from_shape_vec((pts.len(), 6), cables)
            .expect("6 per point")
            .into_pyarray(py),
    )?;
    d.set_item(
        "index_lo",
        PyArray1::from_vec(
            py,
            pts.iter()
                .map(|p| p.index.map(|e| e.lo).unwrap_or(f64::NAN))
                .collect(),
        ),
    )?;
    d.set_item(
        "index_hi",
        PyArray1::from_vec(
            py,
            pts.iter()
                .map(|p| {
                    p.index
                        .map(|e| e.hi.unwrap_or(f64::INFINITY))
                        .unwrap_or(f64::NAN)
                })
                .collect(),
        ),
    )?;
    d.set_item(
        "best_certified",
        PyArray1::from_vec(py, pts.iter().map(|p| p.best_certified).collect()),
    )?;
    d.set_item(
        "status",
        PyArray1::from_vec(py, pts.iter().map(|p| p.status.code()).collect()),
    )?;
    d.set_item(
        "reason",
        pts.iter().map(|p| p.reason.clone()).collect::<Vec<_>>(),
    )?;
    d.set_item("max_radius", result.max_radius)?;
    Ok(d)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_map_chunk, m)?)
}
