//! `cablerank fk`: the forward kinematics of the whole robot (SPEC section 8), its
//! table and its JSON document ([`fk_json`], [`geometric_json`], also used by the Python
//! bindings); its options are declared in `args` ([`FkArgs`]). Holds no mathematics: every number comes from `cablerank::criteria::fk`.

pub use crate::args::FkArgs;

use crate::json::{interval_json, robot_json};
use crate::{json_text, rotation_arg};
use cablerank::criteria::{
    fk, fk_geometric, lengths_from_pose, Equilibrium, FkOptions, FkResult, FkUndecided,
    GeometricResult, PlanOptions,
};
use cablerank::interval::Interval;
use cablerank::{Error, Pose, Robot};
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::time::Duration;

/// The time budget of the command line (the core has none by default).
pub(crate) const TIME_LIMIT: Duration = Duration::from_secs(60);

/// The extra length of the cables outside `--cc` with `--from-pose`: what `plan` commands.
fn default_slack() -> f64 {
    PlanOptions::default().slack_margin
}

/// The lengths and the options of the command line (shared with the Python bindings).
pub fn options(a: &FkArgs, robot: &Robot) -> Result<(Vec<f64>, FkOptions), String> {
    let lengths = match (&a.lengths, &a.from_pose) {
        (Some(l), None) => {
            // --cc, --slack (and --rpy, unless it centres --max-rotation) only shape the
            // lengths of --from-pose: with --lengths they would be silently dropped.
            crate::refuse_unused(
                &[
                    ("--cc", a.cc.is_some()),
                    ("--slack", a.slack.is_some()),
                    ("--rpy", a.rpy.is_some() && a.max_rotation.is_none()),
                ],
                "applies with --from-pose only (--rpy also as the centre of --max-rotation); with --lengths it would be ignored",
            )?;
            l.clone()
        }
        (None, Some(p)) => {
            let rot = rotation_arg(a.rpy).map_err(crate::cli_message)?;
            let pose = Pose::with_rotation(*p, rot).map_err(crate::cli_message)?;
            let cc = match &a.cc {
                Some(c) => c.clone(),
                None => {
                    return Err(Error::argument(
                        "--cc",
                        "--from-pose needs --cc: the 6 cables at their lengths",
                    )
                    .to_string())
                }
            };
            let slack = a.slack.unwrap_or_else(default_slack);
            lengths_from_pose(robot, &pose, &cc, slack).map_err(crate::cli_message)?
        }
        _ => {
            return Err(Error::argument(
                "--lengths",
                "give either --lengths l1,...,lm or --from-pose x,y,z with --cc",
            )
            .to_string())
        }
    };
    let mut opts = FkOptions {
        time_limit: Some(a.time_limit.unwrap_or(TIME_LIMIT)),
        region: a.region,
        ..Default::default()
    };
    if let Some(th) = a.max_rotation {
        let rot = rotation_arg(a.rpy).map_err(crate::cli_message)?;
        opts.max_rotation = Some((rot, th));
    }
    opts.max_boxes = a.max_boxes.unwrap_or(opts.max_boxes);
    opts.set_width = a.set_width.or(opts.set_width);
    Ok((lengths, opts))
}

pub(crate) fn run(a: &FkArgs) -> Result<String, String> {
    let robot = crate::import::load_robot(&a.robot).map_err(crate::cli_message)?;
    let (lengths, opts) = options(a, &robot)?;
    if let Some(file) = &a.plot {
        if a.geometric {
            return Err(Error::argument(
                "--plot",
                "draws the equilibria of the statics search: not with --geometric (its legs are not cables)",
            )
            .to_string());
        }
        crate::paths::check_plot(file)?;
    }
    if a.geometric {
        let Some(region) = opts.region else {
            return Err(Error::argument(
                "--region",
                "--geometric needs --region xmin:xmax,ymin:ymax,zmin:zmax",
            )
            .to_string());
        };
        let r = fk_geometric(&robot, &lengths, region, &opts).map_err(crate::cli_message)?;
        return Ok(if a.json {
            json_text(&geometric_json(&robot, &r))
        } else {
            geometric_table(&robot, &r)
        });
    }
    let r = fk(&robot, &lengths, &opts).map_err(crate::cli_message)?;
    if let Some(file) = &a.plot {
        match equilibria_svg(&robot, &r)? {
            Some(svg) => crate::paths::write_plot(file, &svg)?,
            None => {
                eprintln!(
                "cablerank: --plot: no equilibrium found (search {}): no picture written to {file}",
                if r.complete { "complete" } else { "not complete" }
            )
            }
        }
    }
    Ok(if a.json {
        json_text(&fk_json(&robot, &r))
    } else {
        table(&robot, &r)
    })
}

/// The picture of `fk --plot`: the robot from above at each equilibrium (at most 6); `None`
/// when there is none.
fn equilibria_svg(robot: &Robot, r: &FkResult) -> Result<Option<String>, String> {
    let mut views = Vec::new();
    for e in r.equilibria.iter().take(6) {
        let pos = e.position.map(|x| x.mid());
        let rpy = e.rpy_deg.map(|x| x.mid());
        let rot = cablerank::Rotation::from_rpy_deg(rpy).map_err(crate::cli_message)?;
        let pose = cablerank::Pose::with_rotation(pos, rot).map_err(crate::cli_message)?;
        let list = |v: [f64; 3]| v.map(crate::svg::short).join(", ");
        let title = format!(
            "taut {}: {} at ({}) m, rpy ({}) deg",
            crate::svg::cc_name(&e.taut),
            e.stability.as_str(),
            list(pos),
            list(rpy)
        );
        views.push((pose, e.taut.clone(), title));
    }
    if views.is_empty() {
        return Ok(None);
    }
    Ok(Some(crate::svg::robot_top_stack(robot, &views)))
}

fn box3(v: &[Interval; 3]) -> Value {
    Value::Array(v.iter().map(interval_json).collect())
}

fn equilibrium_json(e: &Equilibrium) -> Value {
    json!({
        "taut": e.taut,
        "position": box3(&e.position),
        "rpy_deg": box3(&e.rpy_deg),
        "rotation": e.rotation.iter().map(box3).collect::<Vec<_>>(),
        "tensions": e.taut.iter().zip(&e.tensions).map(|(c, t)| json!({"cable": c, "lo": t.inf(), "hi": t.sup()})).collect::<Vec<_>>(),
        "cable_lengths": e.cable_lengths.iter().enumerate().map(|(i, t)| json!({"cable": i + 1, "lo": t.inf(), "hi": t.sup()})).collect::<Vec<_>>(),
        "stability": e.stability.as_str(),
        "stability_reason": e.stability_reason,
        "chart": e.chart,
    })
}

fn undecided_json(u: &FkUndecided) -> Value {
    json!({
        "taut": u.taut,
        "chart": u.chart,
        "position": box3(&u.position),
        "chart_coordinates": box3(&u.chart_coordinates),
        "reason": u.reason,
    })
}

/// The document of `cablerank fk --json`: `{"robot", "lengths", "search_box", "complete",
/// "equilibria": [{"taut", "position", "rpy_deg", "rotation", "tensions", "cable_lengths",
/// "stability", "stability_reason", "chart"}], "undecided": [{"taut", "chart", "position",
/// "chart_coordinates", "reason"}], "boxes", "seconds"}`.
pub fn fk_json(robot: &Robot, r: &FkResult) -> Value {
    json!({
        "robot": robot_json(robot),
        "lengths": r.lengths,
        "search_box": box3(&r.search_box),
        "complete": r.complete,
        "equilibria": r.equilibria.iter().map(equilibrium_json).collect::<Vec<_>>(),
        "undecided": r.undecided.iter().map(undecided_json).collect::<Vec<_>>(),
        "boxes": r.boxes,
        "prune_boxes": r.prune_boxes,
        "leaves": r.leaves,
        "seconds": r.seconds,
    })
}

/// The document of `cablerank fk --geometric --json`: `{"robot", "geometric": true,
/// "lengths", "complete", "count", "solutions": [{"position", "rpy_deg", "rotation",
/// "chart"}], "undecided", "boxes", "seconds"}`.
pub fn geometric_json(robot: &Robot, r: &GeometricResult) -> Value {
    json!({
        "robot": robot_json(robot),
        "geometric": true,
        "lengths": r.lengths,
        "complete": r.complete,
        "count": r.solutions.len(),
        "solutions": r.solutions.iter().map(|s| json!({
            "position": box3(&s.position),
            "rpy_deg": box3(&s.rpy_deg),
            "rotation": s.rotation.iter().map(box3).collect::<Vec<_>>(),
            "chart": s.chart,
        })).collect::<Vec<_>>(),
        "undecided": r.undecided.iter().map(undecided_json).collect::<Vec<_>>(),
        "boxes": r.boxes,
        "seconds": r.seconds,
    })
}

fn mid3(v: &[Interval; 3], digits: usize) -> String {
    v.iter()
        .map(|x| {
            let t = format!("{:.*}", digits, x.mid());
            // a midpoint that rounds to zero prints as 0, whatever its sign
            if t.trim_start_matches('-')
                .chars()
                .all(|c| c == '0' || c == '.')
            {
                t.trim_start_matches('-').to_string()
            } else {
                t
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn summary(u: &[FkUndecided]) -> String {
    let mut by: BTreeMap<String, usize> = BTreeMap::new();
    for x in u {
        *by.entry(x.reason.clone()).or_default() += 1;
    }
    by.iter()
        .map(|(r, n)| format!("  {n} box{}: {r}\n", if *n == 1 { "" } else { "es" }))
        .collect()
}

/// `search complete (N boxes, S s)`: how far the search went, in a table's title.
fn search(complete: bool, boxes: usize, seconds: f64) -> String {
    let done = if complete { "complete" } else { "NOT complete" };
    format!("search {done} ({boxes} boxes, {seconds:.2} s)")
}

fn table(robot: &Robot, r: &FkResult) -> String {
    let mut out = format!(
        "{}, lengths {}: {} equilibri{}, {}\n",
        crate::text::robot_title(robot),
        r.lengths
            .iter()
            .map(|l| format!("{l:.6}"))
            .collect::<Vec<_>>()
            .join(","),
        r.equilibria.len(),
        if r.equilibria.len() == 1 { "um" } else { "a" },
        search(r.complete, r.boxes, r.seconds)
    );
    out += &format!(
        "{:<17} {:<32} {:<23} {:<44} {}\n",
        "taut cables", "position (m)", "rpy (deg)", "tensions (N)", "stability"
    );
    for e in &r.equilibria {
        out += &format!(
            "{:<17} {:<32} {:<23} {:<44} {}\n",
            crate::text::cables(&e.taut),
            format!("({})", mid3(&e.position, 6)),
            format!("({})", mid3(&e.rpy_deg, 3)),
            e.tensions
                .iter()
                .map(|t| format!("{:.4}", t.mid()))
                .collect::<Vec<_>>()
                .join(" "),
            e.stability.as_str()
        );
    }
    if !r.undecided.is_empty() {
        out += &format!(
            "undecided: {} box{} (the search is not complete; --json lists them)\n",
            r.undecided.len(),
            if r.undecided.len() == 1 { "" } else { "es" }
        );
        out += &summary(&r.undecided);
    }
    out += "(midpoints of certified enclosures; --json gives the bounds)\n";
    out
}

fn geometric_table(robot: &Robot, r: &GeometricResult) -> String {
    let mut out = format!(
        "robot {} as a Gough-Stewart platform: {} solution{}, {}\n",
        robot.name(),
        r.solutions.len(),
        if r.solutions.len() == 1 { "" } else { "s" },
        search(r.complete, r.boxes, r.seconds)
    );
    for s in &r.solutions {
        out += &format!(
            "  position ({})  rpy ({}) deg\n",
            mid3(&s.position, 6),
            mid3(&s.rpy_deg, 3)
        );
    }
    if !r.undecided.is_empty() {
        out += &format!("undecided: {} boxes\n", r.undecided.len());
        out += &summary(&r.undecided);
    }
    out
}
