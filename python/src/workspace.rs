//! The certified workspace: `_workspace_blocks`, `_workspace_chunk` and `_workspace_join`,
//! the native half of `cablerank.workspace` (the pure-Python half, `cablerank/_workspace.py`,
//! splits the blocks into tasks, sends them to an executor and joins the parts). A chunk is
//! a range of blocks computed by the core's `criteria::workspace_range` on all cores with
//! the GIL released; the join is the core's `WorkspaceResult::join`, so the result is the
//! same whatever the executor. The dictionary is the one of `cablerank workspace --json`.
//! May depend on: the core's `criteria::workspace`, the CLI's JSON, this crate's `errors`,
//! `robot`.

use crate::errors::{to_py_err, ToPyResult};
use crate::json_to_py;
use crate::robot::PyRobot;
use cablerank::criteria::workspace::{
    workspace_blocks, workspace_range, Cell, CellStatus, Region, WorkspaceOptions, WorkspaceResult,
};
use cablerank::{Error, Rotation};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

type Range2 = (f64, f64);

fn region(x: Range2, y: Range2, z: Range2) -> PyResult<Region> {
    Region::new([x.0, y.0, z.0], [x.1, y.1, z.1]).into_py_result()
}

/// Number of blocks of the region `x, y, z` (each `(lo, hi)` in m; `z` lo = hi for a slice).
#[pyfunction]
fn _workspace_blocks(x: Range2, y: Range2, z: Range2) -> PyResult<usize> {
    Ok(workspace_blocks(&region(x, y, z)?).len())
}

/// The workspace over the blocks `start..stop`, as a dict of numpy arrays: `lo`, `hi`
/// (float64, (n, 3), m), `status` (uint8, (n, k)), `best` (int64, (n,), -1 for none),
/// `index_lo` (float64, (n,), m), and `ccs`, `examined`, `cancelled`, `incomplete`,
/// `max_cell`, `max_radius`.
#[pyfunction]
#[pyo3(signature = (robot, x, y, z, start, stop, rpy = None, ccs = None, resolution = 0.01, max_cell = None, max_cells = 20_000_000, max_radius = None, tilt = None))]
#[allow(clippy::too_many_arguments)]
fn _workspace_chunk<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    x: Range2,
    y: Range2,
    z: Range2,
    start: usize,
    stop: usize,
    rpy: Option<&Bound<'py, PyAny>>,
    ccs: Option<Vec<Vec<usize>>>,
    resolution: f64,
    max_cell: Option<f64>,
    max_cells: i64,
    max_radius: Option<f64>,
    tilt: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let reg = region(x, y, z)?;
    let rot = crate::paths::rotation(rpy)?;
    let max_cells = crate::paths::positive("max_cells", "cells", max_cells)?;
    let opts = WorkspaceOptions {
        resolution,
        max_cell,
        max_cells,
        max_radius,
        tilt,
    };
    let r = crate::chunk(py, robot, |r, never| {
        let ccs = ccs.as_deref();
        workspace_range(r, &reg, &rot, ccs, &opts, start..stop, &|_| {}, never)
    })?;
    part_dict(py, &r)
}

fn part_dict<'py>(py: Python<'py>, r: &WorkspaceResult) -> PyResult<Bound<'py, PyDict>> {
    let n = r.cells.len();
    let k = r.ccs.len();
    let d = PyDict::new(py);
    let corners = |f: &dyn Fn(&Cell) -> [f64; 3]| {
        Array2::from_shape_vec((n, 3), r.cells.iter().flat_map(f).collect())
            .expect("3 per cell")
            .into_pyarray(py)
    };
    d.set_item("lo", corners(&|c| c.lo))?;
    d.set_item("hi", corners(&|c| c.hi))?;
    d.set_item(
        "status",
        Array2::from_shape_vec((n, k), r.status.iter().map(|s| s.code()).collect())
            .expect("k per cell")
            .into_pyarray(py),
    )?;
    d.set_item(
        "best",
        PyArray1::from_vec(
            py,
            r.best
                .iter()
                .map(|b| b.map(|j| j as i64).unwrap_or(-1))
                .collect(),
        ),
    )?;
    d.set_item("index_lo", PyArray1::from_vec(py, r.index_lo.clone()))?;
    d.set_item("ccs", r.ccs.clone())?;
    d.set_item("examined", r.examined)?;
    d.set_item("cancelled", r.cancelled)?;
    d.set_item("incomplete", r.incomplete.clone())?;
    d.set_item("max_cell", r.max_cell)?;
    d.set_item("max_radius", r.max_radius)?;
    d.set_item("tilt", r.tilt)?;
    d.set_item("resolution", r.resolution)?;
    Ok(d)
}

fn status_of(code: u8) -> PyResult<CellStatus> {
    Ok(match code {
        0 => CellStatus::Inside,
        1 => CellStatus::Outside,
        2 => CellStatus::Boundary,
        3 => CellStatus::NotComputed,
        _ => {
            return Err(to_py_err(Error::argument(
                "parts",
                format!("unknown cell status code {code}"),
            )))
        }
    })
}

fn part_from(part: &Bound<'_, PyDict>, reg: Region, rot: Rotation) -> PyResult<WorkspaceResult> {
    let get = |k: &str| {
        part.get_item(k)?.ok_or_else(|| {
            to_py_err(Error::argument(
                "parts",
                format!("a part lacks the entry {k:?}"),
            ))
        })
    };
    let lo: PyReadonlyArray2<f64> = get("lo")?.extract()?;
    let hi: PyReadonlyArray2<f64> = get("hi")?.extract()?;
    let st: PyReadonlyArray2<u8> = get("status")?.extract()?;
    let best: PyReadonlyArray1<i64> = get("best")?.extract()?;
    let idx: PyReadonlyArray1<f64> = get("index_lo")?.extract()?;
    let (lo, hi, st) = (lo.as_array(), hi.as_array(), st.as_array());
    let cells = (0..lo.nrows())
        .map(|i| Cell {
            lo: [lo[[i, 0]], lo[[i, 1]], lo[[i, 2]]],
            hi: [hi[[i, 0]], hi[[i, 1]], hi[[i, 2]]],
        })
        .collect();
    let status = st.iter().map(|&c| status_of(c)).collect::<PyResult<_>>()?;
    Ok(WorkspaceResult {
        region: reg,
        rotation: rot,
        resolution: get("resolution")?.extract()?,
        max_cell: get("max_cell")?.extract()?,
        max_radius: get("max_radius")?.extract()?,
        tilt: get("tilt")?.extract()?,
        ccs: get("ccs")?.extract()?,
        cells,
        status,
        best: best
            .as_array()
            .iter()
            .map(|&b| usize::try_from(b).ok())
            .collect(),
        index_lo: idx.as_array().to_vec(),
        measures: vec![],
        region_measure: reg.measure().sup(),
        examined: get("examined")?.extract()?,
        cancelled: get("cancelled")?.extract()?,
        incomplete: get("incomplete")?.extract()?,
    })
}

/// Join the parts (dicts of `_workspace_chunk`, in block order) into one result: the dict
/// of `cablerank workspace --json` (`seconds` as given), plus the arrays of the cells
/// (`lo`, `hi`, `status`, `best`, `index_lo`) under `"arrays"`.
#[pyfunction]
#[pyo3(signature = (robot, x, y, z, parts, rpy = None, seconds = 0.0))]
#[allow(clippy::too_many_arguments)]
fn _workspace_join<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    x: Range2,
    y: Range2,
    z: Range2,
    parts: Vec<Bound<'py, PyDict>>,
    rpy: Option<&Bound<'py, PyAny>>,
    seconds: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let reg = region(x, y, z)?;
    let rot = crate::paths::rotation(rpy)?;
    let parts = parts
        .iter()
        .map(|p| part_from(p, reg, rot))
        .collect::<PyResult<Vec<_>>>()?;
    let r = WorkspaceResult::join(parts).into_py_result()?;
    let v = cablerank_cli::workspace::workspace_json(&robot.inner, &r, seconds);
    let out = json_to_py(py, &v)?.into_bound(py);
    out.set_item("arrays", part_dict(py, &r)?)?;
    Ok(out)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_workspace_blocks, m)?)?;
    m.add_function(wrap_pyfunction!(_workspace_chunk, m)?)?;
    m.add_function(wrap_pyfunction!(_workspace_join, m)?)
}
