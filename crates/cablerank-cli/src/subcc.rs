//! `cablerank subcc`: criterion 2 (no nearby configuration with fewer cables), its table
//! and its JSON document ([`subcc_json`], also used by the Python bindings); its options are
//! declared in `args` ([`SubccArgs`]).
//! Holds no mathematics: every number comes from `cablerank::criteria::subcc`.

pub use crate::args::SubccArgs;

use crate::json::{interval_json, pose_json, robot_json};
use crate::{json_text, Query};
use cablerank::criteria::subcc::{SAFE_RADIUS_CAP, SAFE_RADIUS_TOL};
use cablerank::criteria::{
    safe_radius, subcc, subcc_all, CcSubcc, SafeRadius, SubccEngine, SubccOptions, SubccSolution,
    SubsetResult, UndecidedRegion,
};
use cablerank::{Pose, Robot};
use serde_json::{json, Value};

pub(crate) fn run(a: &SubccArgs) -> Result<String, String> {
    let mut opts = SubccOptions::default();
    opts.radius = a.radius.unwrap_or(opts.radius);
    opts.max_rotation = a.max_rotation.unwrap_or(opts.max_rotation);
    opts.max_boxes = a.max_boxes.unwrap_or(opts.max_boxes);
    if a.engine.as_deref() == Some("direct") {
        opts.engine = SubccEngine::Direct;
    }
    if !a.safe_radius {
        crate::refuse_unused(
            &[
                ("--safe-radius-cap", a.safe_radius_cap.is_some()),
                ("--safe-radius-tol", a.safe_radius_tol.is_some()),
            ],
            "applies with --safe-radius only; without it no safe radius is computed",
        )?;
    }
    let cap = a.safe_radius_cap.unwrap_or(SAFE_RADIUS_CAP);
    let tol = a.safe_radius_tol.unwrap_or(SAFE_RADIUS_TOL);
    let cc = a.cc.clone();
    let q = Query::load(&a.common)?;
    let ccs: Vec<CcSubcc> = match &cc {
        Some(c) => vec![subcc(&q.robot, &q.pose, c, &opts).map_err(|e| q.at_pose(&a.common, e))?],
        None => {
            subcc_all(&q.robot, &q.pose, &opts)
                .map_err(|e| q.at_pose(&a.common, e))?
                .configurations
        }
    };
    let mut radii = vec![];
    if a.safe_radius {
        for c in &ccs {
            radii.push(Some(
                safe_radius(&q.robot, &q.pose, &c.cables, &opts, cap, tol)
                    .map_err(|e| q.at_pose(&a.common, e))?,
            ));
        }
    } else {
        radii.resize(ccs.len(), None);
    }
    Ok(if a.common.json {
        json_text(&subcc_json(&q.robot, &q.pose, &opts, &ccs, &radii))
    } else {
        table(&q.robot, &q.pose, &opts, &ccs, &radii)
    })
}

fn box3(v: &[cablerank::interval::Interval; 3]) -> Value {
    Value::Array(v.iter().map(interval_json).collect())
}

/// One certified solution: `position` (world frame, m), `cgr` (CGR vector of `R' R^T`),
/// `angle` (rad), `distance` (m), `rotation` (`R'`, rows), `tensions` (`{"cable", "lo",
/// "hi"}`, N) and `lengths` (every cable of the CC, m), each an enclosure.
pub fn solution_json(cables: &[usize], all: &[usize], s: &SubccSolution) -> Value {
    json!({
        "position": box3(&s.position),
        "cgr": box3(&s.cgr),
        "angle": interval_json(&s.angle),
        "distance": interval_json(&s.distance),
        "rotation": s.rotation.iter().map(box3).collect::<Vec<_>>(),
        "tensions": cables.iter().zip(&s.tensions).map(|(c, t)| json!({"cable": c, "lo": t.inf(), "hi": t.sup()})).collect::<Vec<_>>(),
        "lengths": all.iter().zip(&s.lengths).map(|(c, t)| json!({"cable": c, "lo": t.inf(), "hi": t.sup()})).collect::<Vec<_>>(),
    })
}

fn undecided_json(u: &UndecidedRegion) -> Value {
    json!({ "position": box3(&u.position), "cgr": box3(&u.cgr), "reason": u.reason })
}

/// The safe radius enclosure: `{"lo", "hi" (or null), "cap", "certified", "runs", "reason"}`.
pub fn safe_radius_json(r: &SafeRadius) -> Value {
    json!({ "lo": r.lo, "hi": r.hi, "cap": r.cap, "certified": r.certified, "runs": r.runs, "reason": r.reason })
}

/// One CC: `{"cables", "verdict", "lengths", "seconds", "prune_boxes", "prune_left",
/// "subsets": [{"cables", "result", "status", "boxes", "solutions", "undecided"}],
/// "safe_radius"}`.
pub fn cc_subcc_json(c: &CcSubcc, radius: Option<&SafeRadius>) -> Value {
    json!({
        "cables": c.cables,
        "verdict": c.verdict.as_str(),
        "lengths": c.lengths.iter().map(interval_json).collect::<Vec<_>>(),
        "seconds": c.seconds,
        "prune_boxes": c.prune_boxes,
        "prune_left": c.prune_left,
        "subsets": c.subsets.iter().map(|s| json!({
            "cables": s.cables,
            "result": s.result.as_str(),
            "status": s.status.as_str(),
            "boxes": s.boxes,
            "solutions": s.solutions.iter().map(|x| solution_json(&s.cables, &c.cables, x)).collect::<Vec<_>>(),
            "undecided": s.undecided.iter().map(undecided_json).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "safe_radius": radius.map(safe_radius_json),
    })
}

/// The document of `cablerank subcc --json`: `{"robot", "pose", "radius", "max_rotation",
/// "configurations": [..]}` (see [`cc_subcc_json`]); `radii[k]` is the safe radius of the
/// k-th CC when it was asked for.
pub fn subcc_json(
    robot: &Robot,
    pose: &Pose,
    opts: &SubccOptions,
    ccs: &[CcSubcc],
    radii: &[Option<SafeRadius>],
) -> Value {
    json!({
        "robot": robot_json(robot),
        "pose": pose_json(pose),
        "radius": opts.radius,
        "max_rotation": opts.max_rotation,
        "configurations": ccs.iter().enumerate().map(|(k, c)| cc_subcc_json(c, radii.get(k).and_then(|r| r.as_ref()))).collect::<Vec<_>>(),
    })
}

fn table(
    robot: &Robot,
    pose: &Pose,
    opts: &SubccOptions,
    ccs: &[CcSubcc],
    radii: &[Option<SafeRadius>],
) -> String {
    let mut out = format!(
        "{}, pose {pose}: criterion 2 within {} m and {} rad, {} CC{}\n",
        crate::text::robot_title(robot),
        opts.radius,
        opts.max_rotation,
        ccs.len(),
        if ccs.len() == 1 { "" } else { "s" }
    );
    if !robot.unlimited() {
        out.push_str(&crate::text::tension_limits_line(robot));
    }
    for (k, c) in ccs.iter().enumerate() {
        let count = |r: SubsetResult| c.subsets.iter().filter(|s| s.result == r).count();
        out += &format!(
            "{:<12} {:<9} subsets: {} no solution, {} solution, {} undecided ({:.3} s)\n",
            crate::text::cables(&c.cables),
            c.verdict.as_str(),
            count(SubsetResult::NoSolution),
            count(SubsetResult::Solution),
            count(SubsetResult::Undecided),
            c.seconds
        );
        for s in &c.subsets {
            for x in &s.solutions {
                let p = x.position.map(|v| format!("{:.6}", v.mid()));
                out += &format!(
                    "    solution with cables {}: position ({}) m, angle {:.6} rad, distance {:.6} m, tensions {} N\n",
                    crate::text::cables(&s.cables),
                    p.join(", "),
                    x.angle.mid(),
                    x.distance.mid(),
                    s.cables.iter().zip(&x.tensions).map(|(c, t)| format!("{c}:{:.6}", t.mid())).collect::<Vec<_>>().join(" ")
                );
            }
            if s.result == SubsetResult::Undecided {
                let why = s
                    .undecided
                    .first()
                    .map(|u| u.reason.clone())
                    .unwrap_or_default();
                out += &format!(
                    "    undecided: cables {} ({} boxes left: {why})\n",
                    crate::text::cables(&s.cables),
                    s.undecided.len()
                );
            }
        }
        if let Some(Some(r)) = radii.get(k) {
            out += &match r.hi {
                Some(h) => format!(
                    "    safe radius in [{:.6}, {:.6}] m{}\n",
                    r.lo,
                    h,
                    if r.certified {
                        ""
                    } else {
                        " (not certified to the tolerance)"
                    }
                ),
                None if r.certified => format!("    safe radius >= {} m (the cap)\n", r.lo),
                None => format!(
                    "    safe radius >= {:.6} m ({})\n",
                    r.lo,
                    r.reason.clone().unwrap_or_default()
                ),
            };
        }
    }
    out
}
