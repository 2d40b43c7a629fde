//! `cablerank uncertain`: criterion 3 (validity of a CC under bounded errors of the anchors,
//! the attachments and the cable lengths), its table and its JSON document
//! ([`uncertain_json`], also used by the Python bindings); its options are declared in `args`
//! ([`UncertainArgs`]). Holds no mathematics: every number
//! comes from `cablerank::criteria::uncertain`.

pub use crate::args::UncertainArgs;

use crate::json::{interval_json, robot_json};
use crate::paths::build_path;
use crate::{json_text, Query};
use cablerank::criteria::path_uncertain;
use cablerank::criteria::{
    uncertain, uncertain_rank, uncertain_with_margin, CcUncertain, ScaleMargin, UncertainOptions,
    UncertainWitness,
};
use cablerank::interval::Interval;
use cablerank::{Error, Robot};
use serde_json::{json, Value};

/// The options of the command (values checked by the core): the core's defaults at a pose
/// or along a path, with the options given.
fn options(a: &UncertainArgs) -> UncertainOptions {
    let mut o = if a.common.pose.is_some() {
        UncertainOptions::default()
    } else {
        UncertainOptions::along_path()
    };
    a.model_errors.apply(&mut o.bounds);
    o.ball = a.ball.unwrap_or(o.ball);
    o.ball_rotation = a.ball_rotation.or(o.ball_rotation);
    o.slack_margin = a.slack_margin.unwrap_or(o.slack_margin);
    o.scale_tol = a.scale_tol.unwrap_or(o.scale_tol);
    o.max_boxes = a.max_boxes.unwrap_or(o.max_boxes);
    o.tighten_boxes = a.tighten_boxes.unwrap_or(o.tighten_boxes);
    o
}

pub(crate) fn run(a: &UncertainArgs) -> Result<String, String> {
    let opt = options(a);
    let cc = a.cc.clone();
    // The margins are computed at a pose for every valid CC (without --cc) or with
    // --max-scale: elsewhere their precision would be silently dropped.
    if a.scale_tol.is_some() && (a.common.pose.is_none() || (cc.is_some() && !a.max_scale)) {
        return Err(Error::argument(
            "--scale-tol",
            "the precision of the margin (--max-scale), computed at a pose for every valid CC or with --max-scale for the one of --cc",
        )
        .to_string());
    }
    let started = std::time::Instant::now();
    if a.surface.given() || a.surface.u.is_some() || a.surface.v.is_some() {
        return run_surface(a, &opt, started);
    }
    if a.common.pose.is_none() {
        // along a path
        let robot = crate::load_robot_with_limits(&a.common)?;
        let rotation = crate::rotation_arg(a.common.rpy).map_err(crate::cli_message)?;
        let path = build_path(&a.shape).map_err(crate::cli_message)?;
        let cables = cc.ok_or_else(|| {
            Error::argument(
                "--cc",
                "along a path, give the CC to analyse (six cables, e.g. --cc 3,4,5,6,7,8)",
            )
            .to_string()
        })?;
        if a.max_scale {
            return Err(Error::argument("--max-scale", "the margin is computed at a pose; along a path the verdict is for the given bounds").to_string());
        }
        let r = path_uncertain(&robot, &path, &rotation, &cables, &opt)
            .map_err(|e| format!("{}: {}", a.common.robot, crate::flag_names(e)))?;
        let secs = started.elapsed().as_secs_f64();
        let place = path_json(&path, &rotation);
        return Ok(if a.common.json {
            json_text(&uncertain_json(&robot, place, &opt, &[(r, secs)]))
        } else {
            table(
                &robot,
                &format!(
                    "path {} for t in [{}, {}]",
                    path.description(),
                    path.range().0,
                    path.range().1
                ),
                &opt,
                &[(r, secs)],
            )
        });
    }
    let q = Query::load(&a.common)?;
    let mut out: Vec<(CcUncertain, f64)> = Vec::new();
    match &cc {
        Some(c) => {
            let r = if a.max_scale {
                uncertain_with_margin(&q.robot, &q.pose, c, &opt)
            } else {
                uncertain(&q.robot, &q.pose, c, &opt)
            };
            out.push((
                r.map_err(|e| q.at_pose(&a.common, e))?,
                started.elapsed().as_secs_f64(),
            ));
        }
        None => {
            let all =
                uncertain_rank(&q.robot, &q.pose, &opt).map_err(|e| q.at_pose(&a.common, e))?;
            let secs = started.elapsed().as_secs_f64() / all.len().max(1) as f64;
            out.extend(all.into_iter().map(|r| (r, secs)));
        }
    }
    Ok(if a.common.json {
        json_text(&uncertain_json(
            &q.robot,
            crate::json::pose_json(&q.pose),
            &opt,
            &out,
        ))
    } else {
        table(&q.robot, &format!("pose {}", q.pose), &opt, &out)
    })
}

/// Over a surface (`--surface`/`--disk`/`--rectangle`, with `--u`, `--v`).
fn run_surface(
    a: &UncertainArgs,
    opt: &UncertainOptions,
    started: std::time::Instant,
) -> Result<String, String> {
    let surface = crate::surfaces::build_surface(&a.surface)
        .map_err(crate::cli_message)?
        .ok_or_else(|| {
            Error::argument(
                "--u",
                "the surface parameter ranges go with --surface, --disk or --rectangle",
            )
            .to_string()
        })?;
    if a.common.pose.is_some() {
        return Err(Error::argument("--pose", "give a pose or a surface, not both").to_string());
    }
    let robot = crate::load_robot_with_limits(&a.common)?;
    let rotation = crate::rotation_arg(a.common.rpy).map_err(crate::cli_message)?;
    let cables = a.cc.clone().ok_or_else(|| {
        Error::argument(
            "--cc",
            "over a surface, give the CC to analyse (six cables, e.g. --cc 3,4,5,6,7,8)",
        )
        .to_string()
    })?;
    if a.max_scale {
        return Err(Error::argument(
            "--max-scale",
            "the margin is computed at a pose; over a surface the verdict is for the given bounds",
        )
        .to_string());
    }
    let r = cablerank::criteria::surface_uncertain(&robot, &surface, &rotation, &cables, opt)
        .map_err(|e| format!("{}: {}", a.common.robot, crate::flag_names(e)))?;
    let secs = started.elapsed().as_secs_f64();
    let ((u0, u1), (v0, v1)) = surface.ranges();
    Ok(if a.common.json {
        json_text(&uncertain_json(
            &robot,
            surface_json(&surface, &rotation),
            opt,
            &[(r, secs)],
        ))
    } else {
        table(
            &robot,
            &format!(
                "surface {} for u in [{u0}, {u1}], v in [{v0}, {v1}]",
                surface.description()
            ),
            opt,
            &[(r, secs)],
        )
    })
}

fn box3(v: &[Interval; 3]) -> Value {
    Value::Array(v.iter().map(interval_json).collect())
}

/// Where a path analysis was done: `{"path", "range": [t0, t1], "rpy_deg"}`.
/// Where a verdict over a surface was computed (the `place` of [`uncertain_json`]).
pub fn surface_json(surface: &cablerank::path::Surface, rotation: &cablerank::Rotation) -> Value {
    let ((u0, u1), (v0, v1)) = surface.ranges();
    json!({ "surface": surface.description(), "u": [u0, u1], "v": [v0, v1], "rpy_deg": rotation.rpy_deg() })
}

pub fn path_json(path: &cablerank::path::Path, rotation: &cablerank::Rotation) -> Value {
    json!({ "path": path.description(), "range": [path.range().0, path.range().1], "rpy_deg": rotation.rpy_deg() })
}

/// The witness: `{"cable", "anchors", "attachments", "lengths" (exact doubles within the
/// bounds, CC order), "t" (on a surface "t" is u, and "v" is added), "nominal_position",
/// "position", "rotation_offset" (enclosures), "tensions": [{"cable", "lo", "hi"}]}`.
pub fn witness_json(cables: &[usize], w: &UncertainWitness) -> Value {
    let mut v = json!({
        "cable": w.cable,
        "anchors": w.anchors,
        "attachments": w.attachments,
        "lengths": w.lengths,
        "t": w.t,
        "nominal_position": w.nominal_position,
        "position": box3(&w.position),
        "rotation_offset": box3(&w.rotation_offset),
        "tensions": cables.iter().zip(&w.tensions).map(|(c, t)| json!({"cable": c, "lo": t.inf(), "hi": t.sup()})).collect::<Vec<_>>(),
    });
    if let Some(s) = w.v {
        v["v"] = json!(s);
    }
    v
}

/// The margin: `{"lo", "hi" (or null), "undecided_at" (or null), "hi_ball": {"position",
/// "rotation"} (or null: the ball of the witness's real pose at `hi`), "evaluations"}`.
pub fn margin_json(m: &ScaleMargin) -> Value {
    let ball = m
        .hi_ball
        .map(|(b, r)| json!({ "position": b, "rotation": r }));
    json!({ "lo": m.lo, "hi": m.hi, "undecided_at": m.undecided_at, "hi_ball": ball, "evaluations": m.evaluations })
}

/// One CC: `{"cables", "verdict", "nominal_status", "tensions": [{"cable", "lo", "hi"}] or
/// null, "position", "rotation_offset", "unique_in_ball", "every_model_enclosed" (every
/// model's real pose proven in the enclosure), "ball", "ball_rotation",
/// "witness", "pose_escape" (a model whose FK pose is certified outside the ball: "anchors",
/// "attachments", "lengths", "position", "rotation_offset", "coordinate", "no_pose_in_ball"),
/// "reason", "boxes", "seconds", "slack": [{"cable", "commanded_length",
/// "max_distance", "sufficient_margin", "slack"}], "max_scale"}`; on a path or a surface
/// proven by the direct method also "pieces" (of its cover) and "lowest_at" (per tension,
/// CC order: the carrier parameters' intervals `[[lo, hi]]`, `t` or `u, v`, of the piece
/// holding its lowest bound).
pub fn cc_uncertain_json(c: &CcUncertain, seconds: f64) -> Value {
    let mut v = json!({
        "cables": c.cables,
        "verdict": c.verdict.as_str(),
        "nominal_status": c.nominal_status.as_str(),
        "tensions": c.tensions.as_ref().map(|t| c.cables.iter().zip(t).map(|(k, x)| json!({"cable": k, "lo": x.inf(), "hi": x.sup()})).collect::<Vec<_>>()),
        "position": c.position.as_ref().map(box3),
        "rotation_offset": c.rotation_offset.as_ref().map(box3),
        "unique_in_ball": c.unique_in_ball,
        "every_model_enclosed": c.every_model_enclosed,
        "ball": c.ball,
        "ball_rotation": c.ball_rotation,
        "witness": c.witness.as_ref().map(|w| witness_json(&c.cables, w)),
        "pose_escape": c.pose_escape.as_ref().map(|e| json!({
            "anchors": e.anchors,
            "attachments": e.attachments,
            "lengths": e.lengths,
            "position": box3(&e.position),
            "rotation_offset": box3(&e.rotation_offset),
            "coordinate": e.coordinate,
            "no_pose_in_ball": e.no_pose_in_ball,
        })),
        "reason": c.reason,
        "boxes": c.boxes,
        "seconds": seconds,
        "slack": c.slack.iter().map(|s| json!({
            "cable": s.cable,
            "commanded_length": s.commanded_length,
            "max_distance": s.max_distance,
            "sufficient_margin": s.sufficient_margin,
            "slack": s.slack,
        })).collect::<Vec<_>>(),
        "max_scale": c.max_scale.as_ref().map(margin_json),
    });
    if c.pieces > 0 {
        v["pieces"] = json!(c.pieces);
        v["lowest_at"] = json!(c.lowest_at.as_ref().map(|l| l
            .iter()
            .map(|p| p.iter().map(|x| [x.inf(), x.sup()]).collect::<Vec<_>>())
            .collect::<Vec<_>>()));
    }
    v
}

/// The document of `cablerank uncertain --json`: `{"robot", "pose" (or "path"), "bounds":
/// {"dA", "dB", "drho"}, "slack_margin", "configurations": [..]}`.
pub fn uncertain_json(
    robot: &Robot,
    place: Value,
    opt: &UncertainOptions,
    ccs: &[(CcUncertain, f64)],
) -> Value {
    let key = if place.get("path").is_some() {
        "path"
    } else if place.get("surface").is_some() {
        "surface"
    } else {
        "pose"
    };
    json!({
        "robot": robot_json(robot),
        key: place,
        "bounds": { "dA": opt.bounds.anchor, "dB": opt.bounds.attachment, "drho": opt.bounds.length },
        "slack_margin": opt.slack_margin,
        "configurations": ccs.iter().map(|(c, s)| cc_uncertain_json(c, *s)).collect::<Vec<_>>(),
    })
}

fn iv(x: &Interval) -> String {
    format!("[{:.6}, {:.6}]", x.inf(), x.sup())
}

fn table(robot: &Robot, place: &str, opt: &UncertainOptions, ccs: &[(CcUncertain, f64)]) -> String {
    let b = &opt.bounds;
    let mut out = format!(
        "{}, {place}: criterion 3 with dA {} m, dB {} m, drho {} m, ball {} m, {} CC{}\n",
        crate::text::robot_title(robot),
        b.anchor,
        b.attachment,
        b.length,
        opt.ball,
        ccs.len(),
        if ccs.len() == 1 { "" } else { "s" }
    );
    for (c, secs) in ccs {
        out += &format!(
            "{:<12} {:<10} ({} boxes, {:.3} s; rotation bound {:.4} rad)\n",
            crate::text::cables(&c.cables),
            c.verdict.as_str(),
            c.boxes,
            secs,
            c.ball_rotation
        );
        if let Some(t) = &c.tensions {
            out += &format!(
                "    tensions over the bounds (N): {}\n",
                c.cables
                    .iter()
                    .zip(t)
                    .map(|(k, x)| format!("{k}:{}", iv(x)))
                    .collect::<Vec<_>>()
                    .join(" ")
            );
        }
        if let Some(p) = &c.position {
            out += &format!(
                "    real position (m): x {} y {} z {}\n",
                iv(&p[0]),
                iv(&p[1]),
                iv(&p[2])
            );
        }
        if let (true, Some(d)) = (c.every_model_enclosed, &c.rotation_offset) {
            out += &format!(
                "    every model in the bounds: real pose proven in this enclosure (rotation offset delta {} {} {} rad; ball {:.4} m)\n",
                iv(&d[0]),
                iv(&d[1]),
                iv(&d[2]),
                c.ball
            );
        }
        if let Some(l) = &c.lowest_at {
            let names = ["t", "v"];
            let names: &[&str] = if l.first().is_some_and(|p| p.len() == 2) {
                &["u", "v"]
            } else {
                &names[..1]
            };
            out += &format!(
                "    direct cover: {} pieces; each tension's lowest bound on: {}\n",
                c.pieces,
                c.cables
                    .iter()
                    .zip(l)
                    .map(|(k, p)| format!(
                        "{k}:{}",
                        names
                            .iter()
                            .zip(p)
                            .map(|(n, x)| format!("{n} {}", iv(x)))
                            .collect::<Vec<_>>()
                            .join(" ")
                    ))
                    .collect::<Vec<_>>()
                    .join(" ")
            );
        }
        out += &format!(
            "    forward kinematics solution unique in the ball: {}\n",
            if c.unique_in_ball {
                "proven"
            } else {
                "not proven"
            }
        );
        if let Some(w) = &c.witness {
            let k = c.cables.iter().position(|&x| x == w.cable).unwrap_or(0);
            out += &format!(
                "    witness: cable {} tension {} N at real position ({}){}\n",
                w.cable,
                iv(&w.tensions[k]),
                w.position
                    .iter()
                    .map(|x| format!("{:.6}", x.mid()))
                    .collect::<Vec<_>>()
                    .join(", "),
                match (w.t, w.v) {
                    (Some(u), Some(v)) => format!(", (u, v) = ({u}, {v})"),
                    (Some(t), None) => format!(", t = {t}"),
                    _ => String::new(),
                }
            );
            out += &format!(
                "    witness lengths (m): {}\n",
                w.lengths
                    .iter()
                    .map(|x| format!("{x:.6}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            );
        }
        if let Some(r) = &c.reason {
            out += &format!("    {r}\n");
        }
        for s in &c.slack {
            out +=
                &format!(
                "    cable {} outside the CC: {} with margin {} m (sufficient margin {:.4} m)\n",
                s.cable,
                if s.slack { "proven slack" } else { "not proven slack" },
                opt.slack_margin,
                s.sufficient_margin
            );
        }
        if let Some(m) = &c.max_scale {
            out += &format!(
                "    margin: robust up to scale {:.4} (proven){}{}\n",
                m.lo,
                m.undecided_at
                    .map(|u| format!(", undecided at {u:.4}"))
                    .unwrap_or_default(),
                match (m.hi, m.hi_ball) {
                    (Some(h), Some((b, r))) => format!(", not robust at {h:.4} (witness, real pose within {b:.4} m and {r:.4} rad of the nominal one)"),
                    (Some(h), None) => format!(", not robust at {h:.4} (witness)"),
                    _ => String::new(),
                }
            );
        }
    }
    out
}
