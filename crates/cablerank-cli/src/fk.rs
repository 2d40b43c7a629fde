//! `cablerank fk`: the forward kinematics of the whole robot (SPEC section 8), its options,
//! its table and its JSON document ([`fk_json`], [`geometric_json`], also used by the Python
//! bindings). Holds no mathematics: every number comes from `cablerank::criteria::fk`.

use crate::json::{interval_json, robot_json};
use crate::values;
use crate::{json_text, rotation_arg};
use cablerank::criteria::{
    fk, fk_geometric, lengths_from_pose, Equilibrium, FkOptions, FkResult, FkUndecided,
    GeometricResult, PlanOptions,
};
use cablerank::interval::Interval;
use cablerank::{Error, Pose, Robot};
use clap::Args;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::time::Duration;

/// Options of `cablerank fk`.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(value_name = "ROBOT")]
    pub robot: String,

    /// The cable lengths, m: one per cable, comma-separated
    #[arg(
        long,
        value_name = "L1,..,Lm",
        allow_hyphen_values = true,
        value_parser = values::numbers("comma-separated numbers in metres"),
        long_help = "The commanded cable lengths in metres, one per cable in the order of the \
robot file, comma-separated. Each is taken as the exact double written. Either --lengths or \
--from-pose."
    )]
    pub lengths: Option<::std::vec::Vec<f64>>,

    /// Set the lengths from the inverse kinematics at this position, x,y,z in m
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        value_parser = values::xyz,
        long_help = "Set the lengths from the inverse kinematics at this position (with --rpy): \
the cables of --cc at their lengths there (the nearest double), every other cable longer by \
--slack, which is what `cablerank plan` commands."
    )]
    pub from_pose: Option<[f64; 3]>,

    /// Orientation of --from-pose (roll,pitch,yaw, degrees), and centre of --max-rotation
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true, value_parser = values::rpy)]
    pub rpy: Option<[f64; 3]>,

    /// The CC whose cables are at their lengths with --from-pose (6 cables)
    #[arg(long, value_name = "C1,..,C6", value_parser = values::cables("six cable numbers separated by commas"))]
    pub cc: Option<::std::vec::Vec<usize>>,

    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    #[arg(value_parser = values::number("a non-negative length in metres"))]
    #[arg(help = format!("Extra length of the cables outside --cc with --from-pose, m (default {})", default_slack()))]
    pub slack: Option<f64>,

    /// Restrict the positions: xmin:xmax,ymin:ymax,zmin:zmax (m)
    #[arg(
        long,
        value_name = "X0:X1,Y0:Y1,Z0:Z1",
        allow_hyphen_values = true,
        value_parser = values::region,
        long_help = "Restrict the positions of C to this box (metres). Without it the search \
covers every position the lengths allow (the intersection of the balls of radius \
l_i + |B_i| around the anchors). Required with --geometric."
    )]
    pub region: Option<[[f64; 2]; 3]>,

    /// Restrict the orientations to within this angle (rad) of --rpy
    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        value_parser = values::number(values::ANGLE_RAD),
        long_help = "Restrict the orientations to those whose rotation angle from the --rpy \
orientation (identity by default) is at most THETA radians. Without it every orientation \
(all of SO(3)) is searched."
    )]
    pub max_rotation: Option<f64>,

    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::count)]
    #[arg(help = format!("Box budget (default {})", FkOptions::default().max_boxes))]
    pub max_boxes: Option<usize>,

    #[arg(
        long,
        value_name = "S",
        allow_hyphen_values = true,
        value_parser = values::seconds(f64::MAX, "a positive number of seconds"),
        help = format!("Time budget in seconds (default {})", TIME_LIMIT.as_secs()),
        long_help = format!("Wall-clock budget in seconds (default {}). What it leaves open is listed \
as undecided boxes (the reason says time limit) and the search is not complete.", TIME_LIMIT.as_secs())
    )]
    pub time_limit: Option<Duration>,

    /// The geometric forward kinematics of a 6-leg Gough-Stewart platform
    #[arg(
        long,
        long_help = "The geometric variant (SPEC section 8): a 6-cable robot read as a \
Gough-Stewart platform, lengths only (no statics, no slackness, legs in any direction): every \
pose with C in --region (required) and any orientation where each leg has its length. At most \
40 solutions exist."
    )]
    pub geometric: bool,

    /// Print a JSON document instead of the table
    #[arg(long)]
    pub json: bool,
}

/// The time budget of the command line (the core has none by default).
const TIME_LIMIT: Duration = Duration::from_secs(60);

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
    Ok((lengths, opts))
}

pub(crate) fn run(a: &FkArgs) -> Result<String, String> {
    let robot = crate::import::load_robot(&a.robot).map_err(crate::cli_message)?;
    let (lengths, opts) = options(a, &robot)?;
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
    Ok(if a.json {
        json_text(&fk_json(&robot, &r))
    } else {
        table(&robot, &r)
    })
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
        .map(|x| format!("{:.*}", digits, x.mid()))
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

fn table(robot: &Robot, r: &FkResult) -> String {
    let mut out = format!(
        "robot {} ({} cables), lengths {}: {} equilibri{}, search {} ({} boxes, {:.2} s)\n",
        robot.name(),
        robot.num_cables(),
        r.lengths
            .iter()
            .map(|l| format!("{l:.6}"))
            .collect::<Vec<_>>()
            .join(","),
        r.equilibria.len(),
        if r.equilibria.len() == 1 { "um" } else { "a" },
        if r.complete {
            "complete"
        } else {
            "NOT complete"
        },
        r.boxes,
        r.seconds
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
        "robot {} as a Gough-Stewart platform: {} solution{}, search {} ({} boxes, {:.2} s)\n",
        robot.name(),
        r.solutions.len(),
        if r.solutions.len() == 1 { "" } else { "s" },
        if r.complete {
            "complete"
        } else {
            "NOT complete"
        },
        r.boxes,
        r.seconds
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
