//! Criterion 3 (uncertainty): `cablerank.uncertain` and `Robot.uncertain`, returning the
//! document of `cablerank uncertain --json` as a dictionary (one schema,
//! `cablerank_cli::uncertain`). May depend on: the core's `criteria::uncertain` and
//! `criteria::path_uncertain`, the CLI crate's JSON documents, this crate's `errors`, `robot`,
//! `statics` and `paths`.

use crate::errors::{to_py_err, ToPyResult};
use crate::json_to_py;
use crate::paths::PyPath;
use crate::robot::PyRobot;
use crate::statics::{to_cables, to_pose};
use cablerank::criteria::{
    uncertain as unc, uncertain_rank, uncertain_with_margin, Bounds, UncertainOptions,
};
use cablerank::Error;
use pyo3::prelude::*;

shared_with_module_function! {
    /// Shared by `Robot.uncertain` and `cablerank.uncertain`.
    #[allow(non_snake_case)]
    pub(crate) fn uncertain(
        py: Python<'_>,
        robot: &PyRobot,
        pose: Option<&Bound<'_, PyAny>>,
        cc: Option<Vec<i64>>,
        dA: f64,
        dB: f64,
        drho: f64,
        ball: f64,
        ball_rotation: Option<f64>,
        slack_margin: f64,
        max_scale: bool,
        max_boxes: Option<i64>,
        rpy: Option<&Bound<'_, PyAny>>,
        path: Option<PyRef<'_, PyPath>>,
        surface: Option<PyRef<'_, crate::surfaces::PySurface>>,
        tension_min: Option<f64>,
        tension_max: Option<f64>,
    ) -> PyResult<PyObject> {
        // The core's default budget at a pose or along a carrier.
        let max_boxes = max_boxes.unwrap_or(if path.is_some() || surface.is_some() {
            UncertainOptions::PATH_MAX_BOXES as i64
        } else {
            UncertainOptions::default().max_boxes as i64
        });
        let max_boxes = crate::paths::positive_boxes(max_boxes)?;
        let opt = UncertainOptions {
            bounds: Bounds {
                anchor: dA,
                attachment: dB,
                length: drho,
            },
            ball,
            ball_rotation,
            slack_margin,
            max_boxes,
            ..UncertainOptions::default()
        };
        let cc = cc.map(|c| to_cables(robot, c)).transpose()?;
        if max_scale && (path.is_some() || surface.is_some()) {
            return Err(to_py_err(Error::argument(
                "max_scale",
                "the margin is computed at a pose; along a path or over a surface the verdict is for the given bounds",
            )));
        }
        let r = robot.limited(tension_min, tension_max)?.inner.clone();
        let started = std::time::Instant::now();
        if let Some(s) = surface {
            if pose.is_some() || path.is_some() {
                return Err(to_py_err(Error::argument(
                    "surface",
                    "give exactly one of a pose, a path or a surface",
                )));
            }
            let rotation = crate::paths::rotation(rpy)?;
            let s = s.0.clone();
            let place = cablerank_cli::uncertain::surface_json(&s, &rotation);
            let doc = on_carrier(py, &r, cc, "over a surface", &opt, started, place, |c| {
                cablerank::criteria::surface_uncertain(&r, &s, &rotation, c, &opt)
            })?;
            return json_to_py(py, &doc);
        }
        let doc = match (pose, path) {
            (Some(_), Some(_)) => {
                return Err(to_py_err(Error::argument(
                    "path",
                    "give either a pose or a path, not both",
                )))
            }
            (None, None) => {
                return Err(to_py_err(Error::argument(
                    "pose",
                    "expected a pose (x, y, z) or a path",
                )))
            }
            (None, Some(p)) => {
                let rotation = crate::paths::rotation(rpy)?;
                let p = p.0.clone();
                let place = cablerank_cli::uncertain::path_json(&p, &rotation);
                on_carrier(py, &r, cc, "along a path", &opt, started, place, |c| {
                    cablerank::criteria::path_uncertain(&r, &p, &rotation, c, &opt)
                })?
            }
            (Some(pose), None) => {
                let pose = to_pose(pose, rpy)?;
                let out = py
                    .allow_threads(
                        || -> cablerank::Result<Vec<(cablerank::criteria::CcUncertain, f64)>> {
                            Ok(match &cc {
                                Some(c) => {
                                    let x = if max_scale {
                                        uncertain_with_margin(&r, &pose, c, &opt)?
                                    } else {
                                        unc(&r, &pose, c, &opt)?
                                    };
                                    vec![(x, started.elapsed().as_secs_f64())]
                                }
                                None => {
                                    let all = uncertain_rank(&r, &pose, &opt)?;
                                    let s = started.elapsed().as_secs_f64() / all.len().max(1) as f64;
                                    all.into_iter().map(|x| (x, s)).collect()
                                }
                            })
                        },
                    )
                    .into_py_result()?;
                cablerank_cli::uncertain::uncertain_json(
                    &r,
                    cablerank_cli::json::pose_json(&pose),
                    &opt,
                    &out,
                )
            }
        };
        json_to_py(py, &doc)
    }

    signature (pose = None, cc = None, dA = 0.005, dB = 0.001, drho = 0.005, ball = 0.05, ball_rotation = None, slack_margin = 0.01, max_scale = false, max_boxes = None, rpy = None, path = None, surface = None, tension_min = None, tension_max = None);
    /// Criterion 3 for `robot`: is the CC `cc` (6 cables numbered from 1) still valid when the
    /// anchors are known to `dA`, the attachments to `dB` (m, per coordinate) and the cable
    /// lengths to `drho` (m)? At a `pose` (x, y, z; `rpy` in degrees), along a `path` (a
    /// `Path`) or over a `surface` (a `Surface`; `cc` required on a carrier). Returns the document of `cablerank uncertain --json` as a dict:
    /// `configurations[k]["verdict"]` is "robust", "not_robust" (with a certified `witness`) or
    /// "undecided" (with the `reason`). `cc=None` at a pose: every valid CC with its margin.
    #[pyfunction(name = "uncertain")]
    #[allow(non_snake_case)]
    pyfunction py_uncertain names [("--cc", "cc"), ("cc", "cc")];
    /// Criterion 3 at `pose` (or along `path`, or over `surface`): robustness of the CC `cc` to errors of the
    /// anchors (`dA`), attachments (`dB`) and lengths (`drho`), in metres. Same as
    /// `cablerank.uncertain(robot, ...)`; returns the `cablerank uncertain --json` document.
    #[allow(non_snake_case)]
    method uncertain_method in uncertain names [("--cc", "cc"), ("cc", "cc")];
}

/// Criterion 3 on a carrier (`what`: "along a path", "over a surface"): the CC is required,
/// `run` is the core's analysis, `place` the document's description of the carrier.
#[allow(clippy::too_many_arguments)]
fn on_carrier(
    py: Python<'_>,
    robot: &cablerank::Robot,
    cc: Option<Vec<usize>>,
    what: &str,
    opt: &UncertainOptions,
    started: std::time::Instant,
    place: serde_json::Value,
    run: impl FnOnce(&[usize]) -> cablerank::Result<cablerank::criteria::CcUncertain> + Send,
) -> PyResult<serde_json::Value> {
    let cables = cc.ok_or_else(|| {
        to_py_err(Error::argument(
            "cc",
            format!("{what}, give the CC to analyse (six cables)"),
        ))
    })?;
    let res = py.allow_threads(|| run(&cables)).into_py_result()?;
    Ok(cablerank_cli::uncertain::uncertain_json(
        robot,
        place,
        opt,
        &[(res, started.elapsed().as_secs_f64())],
    ))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(py_uncertain, m)?)
}
