//! The pose index sampled along a path: for every CC valid on the whole path, criterion 1
//! at equally spaced parameters (floats guide: each value is the midpoint of a certified
//! enclosure, for a picture of the index along the path, next to the certified path index).
//! Used by the pictures of `cablerank rank --path --plot` and by Python's `index_samples`.

use super::CcPathReach;
use crate::criteria::{reach, ReachOptions};
use crate::error::Result;
use crate::path::Path;
use crate::{Pose, Robot, Rotation, Status};

/// The default number of parameter steps of [`index_series`] (`samples + 1` points).
pub const INDEX_SAMPLES: usize = 120;

/// The tolerance (m) of the pose index at each sampled point (index only).
pub const INDEX_SAMPLE_TOL: f64 = 1e-6;

/// The index along the path of one CC valid on the whole path.
#[derive(Debug, Clone, PartialEq)]
pub struct IndexSeries {
    pub cables: Vec<usize>,
    /// `(t, pose index)` at the sampled points where the CC is proven valid (the midpoint of
    /// the index enclosure of [`reach()`], or its lower bound when only that is proven), m.
    pub samples: Vec<(f64, f64)>,
    /// Certified path index: lower bound and upper bound (if any), metres (`NaN` when the
    /// CC has none).
    pub index: (f64, Option<f64>),
    /// Midpoint of the enclosure of the argmin parameter.
    pub argmin_t: Option<f64>,
}

/// The index along the path of every CC of `ccs` valid on the whole path: the pose index
/// (criterion 1 by [`reach()`], index only, tolerance [`INDEX_SAMPLE_TOL`], search radius
/// `max_radius`) at `samples + 1` equally spaced parameters (at least 2), with the CC's
/// certified path index and the midpoint of its argmin enclosure.
pub fn index_series(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    max_radius: f64,
    ccs: &[CcPathReach],
    samples: usize,
) -> Result<Vec<IndexSeries>> {
    let (t0, t1) = path.range();
    let samples = samples.max(1);
    let ropt = ReachOptions {
        tol: INDEX_SAMPLE_TOL,
        max_radius: Some(max_radius),
        index_only: true,
        ..ReachOptions::default()
    };
    let mut index = Vec::new();
    for c in ccs.iter().filter(|c| c.valid_on_whole_path) {
        let mut pts = Vec::new();
        for k in 0..=samples {
            let t = t0 + (t1 - t0) * k as f64 / samples as f64;
            let pose = Pose::with_rotation(path.point_f64(t), *rotation)?;
            let r = reach(robot, &pose, &c.cables, &ropt)?;
            if r.status == Status::Valid {
                pts.push((
                    t,
                    r.index
                        .hi
                        .map(|h| 0.5 * (r.index.lo + h))
                        .unwrap_or(r.index.lo),
                ));
            }
        }
        index.push(IndexSeries {
            cables: c.cables.clone(),
            samples: pts,
            index: c.index.map(|e| (e.lo, e.hi)).unwrap_or((f64::NAN, None)),
            argmin_t: c.argmin.as_ref().map(|a| 0.5 * (a.t_lo + a.t_hi)),
        });
    }
    Ok(index)
}
