//! Property tests of the core: certified statics against a floating-point solve on random
//! robots, invariances (renumbering, rigid motions, mass), criterion 1 against dense
//! floating-point ray sampling with independent re-checks of every witness, and undecided
//! cases. Every random choice comes from a seeded ChaCha generator.
//!
//! Files: `statics` (certified statics against a float solve; invariances of the statics),
//! `criterion1` (invariances of criterion 1; criterion 1 on random robots against float ray
//! sampling, and the checks themselves caught on corrupted results), `undecided` (undecided
//! cases constructed exactly). This file: the float prediction of pose errors and the
//! doubly proven determinant sign shared by them.

#[path = "../common/mod.rs"]
mod common;
mod criterion1;
mod statics;
mod undecided;

use cablerank::statics::pose_geometry;
use cablerank::{Pose, Robot};

/// The paper's poses (0, 1, 2) and (1, 0, 2) of `robot`, each with its ranking (default
/// options).
fn paper_rankings(robot: &Robot) -> Vec<([f64; 3], cablerank::criteria::Ranking)> {
    let opt = cablerank::criteria::ReachOptions::default();
    [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]]
        .into_iter()
        .map(|pos| {
            (
                pos,
                cablerank::criteria::rank(robot, &Pose::new(pos).unwrap(), &opt).unwrap(),
            )
        })
        .collect()
}

/// What the core must say about a pose, predicted in floating point from the geometry:
/// `Ok(())`, or the error kind.
fn predicted_pose_error(robot: &Robot, pos: [f64; 3]) -> Result<(), &'static str> {
    let (lo, hi) = robot.anchor_bounds();
    if pos[0] < lo[0] || pos[0] > hi[0] || pos[1] < lo[1] || pos[1] > hi[1] || pos[2] >= hi[2] {
        return Err("invalid_pose");
    }
    for c in robot.cables() {
        if pos[2] + c.attachment[2] >= c.anchor[2] {
            return Err("not_suspended");
        }
    }
    Ok(())
}

/// How many sign evaluations could use the core's `pose_geometry` (the others were at
/// points the core rejects as poses: outside the frame or not suspended).
static CORE_GEOMETRY_USED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Sign of the determinant of `cond` of CC `cables` at the world point `p`, proven twice:
/// with the core's pose geometry (when the core accepts the pose) and with columns computed
/// here; both must agree when both are proven.
fn proven_sign(robot: &Robot, p: [f64; 3], cables: &[usize], replace: Option<usize>) -> Option<i8> {
    let (cols, f) = common::interval_geometry(robot, p);
    let mine = common::interval_det_sign(&cols, &f, cables, replace);
    if let Ok(g) = pose_geometry(robot, &Pose::new(p).unwrap()) {
        CORE_GEOMETRY_USED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let core = common::interval_det_sign(&g.col, &g.wrench, cables, replace);
        if let (Some(a), Some(b)) = (mine, core) {
            assert_eq!(a, b, "sign at {p:?}");
        }
        return mine.or(core);
    }
    mine
}
