//! Forward kinematics of the whole robot (SPEC section 8): the free function `fk`, mirrored by
//! `Robot.fk`, returning the dictionary of `cablerank fk --json` (`cablerank_cli::fk`), so
//! there is one schema. May depend on: the core's `criteria::fk`, the CLI crate's JSON
//! documents, this crate's `errors`, `robot` and `statics`.

use crate::errors::{to_py_err, ToPyResult};
use crate::json_to_py;
use crate::robot::PyRobot;
use crate::statics::{to_cables, to_pose};
use cablerank::criteria::{fk as core_fk, fk_geometric, lengths_from_pose, FkOptions};
use cablerank::{Error, Rotation};
use pyo3::prelude::*;
use std::time::Duration;

shared_with_module_function! {
    /// The forward kinematics (see `cablerank.fk`).
    pub(crate) fn fk(
        py: Python<'_>,
        robot: &PyRobot,
        lengths: Option<Vec<f64>>,
        from_pose: Option<&Bound<'_, PyAny>>,
        cc: Option<Vec<i64>>,
        slack: f64,
        rpy: Option<&Bound<'_, PyAny>>,
        region: Option<Vec<(f64, f64)>>,
        max_rotation: Option<f64>,
        max_boxes: i64,
        time_limit: Option<f64>,
        geometric: bool,
    ) -> PyResult<PyObject> {
        let r = robot.inner.clone();
        let lengths = match (lengths, from_pose) {
            (Some(l), None) => {
                // cc, slack (and rpy, unless it centres max_rotation) only shape the lengths
                // of from_pose: with lengths they would be silently dropped.
                let unused = [
                    ("cc", cc.is_some()),
                    ("slack", slack != 0.05),
                    ("rpy", rpy.is_some() && max_rotation.is_none()),
                ]
                .into_iter()
                .find(|&(_, given)| given);
                if let Some((keyword, _)) = unused {
                    // fk's keyword is `cc` (rank's `cables` elsewhere)
                    return Err(crate::errors::with_names(&[("cc", "cc")], || {
                        to_py_err(Error::argument(
                            keyword,
                            "applies with from_pose only (rpy also as the centre of max_rotation); with lengths it would be ignored",
                        ))
                    }));
                }
                l
            }
            (None, Some(p)) => {
                let pose = to_pose(p, rpy)?;
                let Some(cc) = cc else {
                    // fk's keyword is `cc` (rank's `cables` elsewhere)
                    return Err(crate::errors::with_names(&[("cc", "cc")], || {
                        to_py_err(Error::argument(
                            "cc",
                            "from_pose needs cc: the 6 cables at their lengths",
                        ))
                    }));
                };
                let cc = to_cables(robot, cc)?;
                lengths_from_pose(&r, &pose, &cc, slack).into_py_result()?
            }
            _ => {
                return Err(to_py_err(Error::argument(
                    "lengths",
                    "give either lengths=[l1, ..., lm] or from_pose=(x, y, z) with cc",
                )))
            }
        };
        let mut opts = FkOptions::default();
        if let Some(reg) = region {
            if reg.len() != 3 {
                return Err(to_py_err(Error::argument(
                    "region",
                    format!(
                        "expected three (lo, hi) pairs for x, y, z in metres, found {}",
                        reg.len()
                    ),
                )));
            }
            opts.region = Some([0, 1, 2].map(|k| [reg[k].0, reg[k].1]));
        }
        if let Some(t) = max_rotation {
            let rot = match rpy {
                Some(_) => {
                    let origin = pyo3::types::PyTuple::new(py, [0.0, 0.0, 0.0])?.into_any();
                    to_pose(&origin, rpy)?.rotation
                }
                None => Rotation::identity(),
            };
            opts.max_rotation = Some((rot, t));
        }
        opts.max_boxes = usize::try_from(max_boxes).map_err(|_| {
            to_py_err(Error::argument(
                "max_boxes",
                format!("expected a positive number of boxes, found {max_boxes}"),
            ))
        })?;
        if let Some(t) = time_limit {
            if !(t.is_finite() && t > 0.0) {
                return Err(to_py_err(Error::argument(
                    "time_limit",
                    format!("expected a positive number of seconds, found {t}"),
                )));
            }
            opts.time_limit = Some(Duration::from_secs_f64(t));
        }
        if geometric {
            let Some(region) = opts.region else {
                return Err(to_py_err(Error::argument(
                    "region",
                    "geometric=True needs region=[(xmin, xmax), (ymin, ymax), (zmin, zmax)]",
                )));
            };
            let res = py
                .allow_threads(|| fk_geometric(&r, &lengths, region, &opts))
                .into_py_result()?;
            return json_to_py(py, &cablerank_cli::fk::geometric_json(&r, &res));
        }
        let res = py
            .allow_threads(|| core_fk(&r, &lengths, &opts))
            .into_py_result()?;
        json_to_py(py, &cablerank_cli::fk::fk_json(&r, &res))
    }

    signature (lengths = None, from_pose = None, cc = None, slack = 0.05, rpy = None, region = None, max_rotation = None, max_boxes = 2_000_000, time_limit = Some(60.0), geometric = false);
    /// Every equilibrium of `robot` for the cable lengths `lengths` (m, one per cable), or for
    /// the lengths at `from_pose` (x, y, z in m, `rpy` in degrees) with the CC `cc` at its
    /// lengths and the other cables `slack` m longer. Returns the dictionary of
    /// `cablerank fk --json`: `complete`, `equilibria` (taut cables, position, rpy_deg,
    /// tensions, stability, each an enclosure), `undecided`. `region` restricts the positions
    /// (three (lo, hi) pairs), `max_rotation` (rad) the orientations around `rpy`;
    /// `time_limit` (s, default 60) and `max_boxes` are the budgets. `geometric=True` solves the
    /// Gough-Stewart forward kinematics of a 6-cable robot over `region` instead.
    #[pyfunction(name = "fk")]
    pyfunction py_fk;
    /// Forward kinematics: every equilibrium for the cable lengths (or the lengths at
    /// `from_pose` with `cc` taut and the others `slack` m longer), as the dictionary of
    /// `cablerank fk --json`. Same as `cablerank.fk(robot, ...)`.
    method fk_method in fk;
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(py_fk, m)?)
}
