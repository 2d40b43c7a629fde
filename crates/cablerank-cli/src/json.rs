//! The JSON documents printed by `--json`, as [`serde_json::Value`]s. The Python bindings
//! call [`ccs_json`] and [`ranking_json`] so that Python users get the same dictionaries as
//! the command prints. Every number is copied from the core's results (enclosure bounds
//! exactly as computed; serde_json prints `f64` with full round-trip precision). Nothing is
//! computed here.
//!
//! Conventions: cables are numbered from 1; lengths in m, tensions in N, angles in degrees;
//! an enclosure is `{"lo": .., "hi": ..}` with `"hi": null` when only `r >= lo` is proven.

use cablerank::criteria::{CcReach, Condition, ConditionReach, Enclosure, Ranking, Witness};
use cablerank::interval::Interval;
use cablerank::statics::CcTensions;
use cablerank::{Pose, Robot};
use serde_json::{json, Value};

/// The robot as identified in a JSON document: `{"name": .., "num_cables": .., "mass": ..,
/// "gravity": ..}` (kg, m/s^2).
pub fn robot_json(robot: &Robot) -> Value {
    json!({
        "name": robot.name(),
        "num_cables": robot.num_cables(),
        "mass": robot.mass(),
        "gravity": robot.gravity(),
        // Tension limits [min, max] per cable, N (max null: none).
        "tension_limits": robot
            .tension_limits()
            .iter()
            .map(|&(lo, hi)| json!([lo, if hi.is_finite() { Some(hi) } else { None }]))
            .collect::<Vec<_>>(),
    })
}

/// A pose: `{"position": [x, y, z] (m, world frame), "rpy_deg": [roll, pitch, yaw]}`.
pub fn pose_json(pose: &Pose) -> Value {
    json!({
        "position": pose.position,
        "rpy_deg": pose.rotation.rpy_deg(),
    })
}

/// An interval `{"lo": inf, "hi": sup}`.
pub fn interval_json(x: &Interval) -> Value {
    json!({ "lo": x.inf(), "hi": x.sup() })
}

/// A distance enclosure `{"lo": .., "hi": .. or null}`.
pub fn enclosure_json(e: &Enclosure) -> Value {
    json!({ "lo": e.lo, "hi": e.hi })
}

fn tensions_json(t: &Option<Vec<Interval>>) -> Value {
    match t {
        Some(v) => Value::Array(v.iter().map(interval_json).collect()),
        None => Value::Null,
    }
}

/// One condition of criterion 1 along a path or over a surface: [`condition_json`] with its
/// `distance`, where it is nearest (under `argmin_key`), its `witness`, `certified`, `reason` and
/// `boxes`.
pub fn reach_condition_json(
    condition: &Condition,
    distance: &Enclosure,
    (argmin_key, argmin): (&str, Value),
    witness: Value,
    certified: bool,
    reason: &Option<String>,
    boxes: usize,
) -> Value {
    let mut v = condition_json(condition);
    let o = v.as_object_mut().expect("condition_json returns an object");
    o.insert("distance".into(), enclosure_json(distance));
    o.insert(argmin_key.into(), argmin);
    o.insert("witness".into(), witness);
    o.insert("certified".into(), json!(certified));
    o.insert("reason".into(), json!(reason));
    o.insert("boxes".into(), json!(boxes));
    v
}

/// A condition: `{"kind": "tension", "cable": 5}` (the tension reaches its minimum, 0 by
/// default), `{"kind": "tension", "cable": 5, "limit": "max"}` (its maximum) or
/// `{"kind": "singularity"}`.
pub fn condition_json(c: &Condition) -> Value {
    match c {
        Condition::Tension { cable } => json!({ "kind": "tension", "cable": cable }),
        Condition::TensionMax { cable } => {
            json!({ "kind": "tension", "cable": cable, "limit": "max" })
        }
        Condition::Singularity => json!({ "kind": "singularity" }),
        #[allow(unreachable_patterns)]
        _ => json!({ "kind": "unknown" }),
    }
}

/// For a robot with tension limits, every tension condition in the document `v` (along a
/// path or over a surface) names its limit as at a pose: `"limit"` (`"min"` or `"max"`) and
/// `"limit_value"` (N). Without limits `v` is returned unchanged.
pub fn with_limit_names(mut v: Value, robot: &Robot) -> Value {
    fn walk(v: &mut Value, limits: &[(f64, f64)]) {
        match v {
            Value::Object(o) => {
                let cable = o.get("cable").and_then(Value::as_u64).map(|c| c as usize);
                if let (Some(c), true) = (cable, o.get("kind") == Some(&json!("tension"))) {
                    if let Some(&(lo, hi)) = c.checked_sub(1).and_then(|i| limits.get(i)) {
                        let max = o.get("limit") == Some(&json!("max"));
                        o.entry("limit").or_insert(json!("min"));
                        o.insert("limit_value".into(), json!(if max { hi } else { lo }));
                    }
                }
                for x in o.values_mut() {
                    walk(x, limits);
                }
            }
            Value::Array(a) => a.iter_mut().for_each(|x| walk(x, limits)),
            _ => {}
        }
    }
    if !robot.unlimited() {
        walk(&mut v, &robot.tension_limits());
    }
    v
}

/// A witness as `(points, kind)`: the two ends of a segment with proven sign change
/// (`"sign_change"`) or the corners of a Krawczyk box (`"krawczyk"`), world frame, m.
fn witness_json(w: &Option<Witness>) -> (Value, Value) {
    match w {
        Some(Witness::SignChange { ends }) => (json!(ends), json!("sign_change")),
        Some(Witness::Krawczyk { lo, hi }) => (json!([lo, hi]), json!("krawczyk")),
        #[allow(unreachable_patterns)]
        Some(_) => (Value::Null, json!("unknown")),
        None => (Value::Null, Value::Null),
    }
}

/// One distance of criterion 1.
pub fn condition_reach_json(c: &ConditionReach) -> Value {
    let mut v = condition_json(&c.condition);
    let (witness, witness_kind) = witness_json(&c.witness);
    let o = v.as_object_mut().expect("condition_json returns an object");
    if let Some(l) = c.limit {
        // The limit the condition concerns: which one, and its value in N.
        o.entry("limit").or_insert(json!("min"));
        o.insert("limit_value".into(), json!(l));
    }
    o.insert("distance".into(), enclosure_json(&c.distance));
    o.insert("witness".into(), witness);
    o.insert("witness_kind".into(), witness_kind);
    o.insert("certified".into(), json!(c.certified));
    o.insert("reason".into(), json!(c.reason));
    o.insert("boxes".into(), json!(c.boxes));
    o.insert("proven_degree".into(), json!(c.proven_degree));
    o.insert(
        "max_coefficient_above_3".into(),
        json!(c.max_coefficient_above_3),
    );
    v
}

/// One CC ranked by criterion 1.
pub fn cc_reach_json(cc: &CcReach) -> Value {
    json!({
        "cables": cc.cables,
        "status": cc.status.as_str(),
        "tensions": tensions_json(&cc.tensions),
        "index": enclosure_json(&cc.index),
        "limiting": cc.limiting.as_ref().map(condition_json),
        "certified": cc.certified,
        "reason": cc.reason,
        "conditions": cc.conditions.iter().map(condition_reach_json).collect::<Vec<_>>(),
    })
}

/// The document of `cablerank rank --tilt THETA` / `--rotation-index`: `{"robot", "pose",
/// "tilt": [{"cables", "theta", "index", "certified", "reason", "orientation_boxes",
/// "witness": {"q", "angle", "condition", "points", "kind"}}], "rotation_index": [{"cables",
/// "index" (rad), "certified", "reason", "boxes", "witness": {"q_valid", "q_invalid",
/// "reason"}}]}`; `q` are the Cayley parameters of `R R0^T` (angle `2 atan |q|`).
pub fn tilt_json(
    robot: &Robot,
    pose: &Pose,
    tilt: Option<&[cablerank::criteria::TiltReach]>,
    rot: Option<&[cablerank::criteria::RotationIndex]>,
) -> Value {
    let tilt = tilt.map(|v| {
        v.iter()
            .map(|t| {
                let w = t.witness.as_ref().map(|w| {
                    let (points, kind) = witness_json(&Some(w.witness.clone()));
                    json!({"q": w.q, "angle": w.angle, "condition": condition_json(&w.condition), "points": points, "kind": kind})
                });
                json!({
                    "cables": t.cables,
                    "status": t.status.as_str(),
                    "theta": t.theta,
                    "index": enclosure_json(&t.index),
                    "certified": t.certified,
                    "reason": t.reason,
                    "orientation_boxes": t.orientation_boxes,
                    "witness": w,
                })
            })
            .collect::<Vec<_>>()
    });
    let rot = rot.map(|v| {
        v.iter()
            .map(|r| {
                json!({
                    "cables": r.cables,
                    "status": r.status.as_str(),
                    "index": enclosure_json(&r.index),
                    "certified": r.certified,
                    "reason": r.reason,
                    "boxes": r.boxes,
                    "witness": r.witness.as_ref().map(|w| json!({"q_valid": w.q_valid, "q_invalid": w.q_invalid, "reason": w.reason})),
                })
            })
            .collect::<Vec<_>>()
    });
    json!({
        "robot": robot_json(robot),
        "pose": pose_json(pose),
        "tilt": tilt,
        "rotation_index": rot,
    })
}

/// One CC with its tensions at a pose.
pub fn cc_tensions_json(cc: &CcTensions) -> Value {
    json!({
        "cables": cc.cables,
        "status": cc.status.as_str(),
        "tensions": tensions_json(&cc.tensions),
        "det_sign": cc.det_sign,
        "reason": cc.reason,
        "violation": cc.violation.map(|(cable, limit)| json!({"cable": cable, "limit": limit.as_str()})),
    })
}

/// The document of `cablerank ccs --json`:
/// `{"robot": {..}, "pose": {..}, "configurations": [{"cables", "status", "tensions",
/// "det_sign", "reason"}, ..]}`, one entry per CC of `ccs`, in the given order. `tensions` is
/// a list of `{"lo", "hi"}` in N in the order of `cables`, or `null` when the wrench matrix
/// is not proven regular.
pub fn ccs_json(robot: &Robot, pose: &Pose, ccs: &[CcTensions]) -> Value {
    json!({
        "robot": robot_json(robot),
        "pose": pose_json(pose),
        "configurations": ccs.iter().map(cc_tensions_json).collect::<Vec<_>>(),
    })
}

/// The document of `cablerank rank --json`: `{"robot", "pose", "max_radius", "tol",
/// "order_certified", "configurations": [..]}`, configurations in the core's order (valid
/// CCs by decreasing index, then undecided ones). Each configuration has `cables`,
/// `status`, `tensions`, `index`, `limiting`, `certified`, `reason` and `conditions`
/// (tension conditions in cable order, then the singularity), each condition with `kind`,
/// `cable` (tension only), `distance`, `witness`, `witness_kind`, `certified`, `reason`,
/// `boxes`, `proven_degree`, `max_coefficient_above_3`.
pub fn ranking_json(robot: &Robot, ranking: &Ranking) -> Value {
    json!({
        "robot": robot_json(robot),
        "pose": pose_json(&ranking.pose),
        "max_radius": ranking.max_radius,
        "tol": ranking.tol,
        "order_certified": ranking.order_certified,
        "configurations": ranking.configurations.iter().map(cc_reach_json).collect::<Vec<_>>(),
    })
}
