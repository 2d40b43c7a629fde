//! `cablerank segments`: the validity intervals of every cable configuration along a path.
//! The path comes from `--path` (three expressions in `t`) with `--t`, or from a built-in
//! shape (`--circle`, `--segment`, `--polyline`, `--spline`). Every number is computed by
//! the core ([`cablerank::criteria::segments`]); this file parses the options and lays out the
//! answer (a table, or `--json`).

use crate::text::shared_digits;
use cablerank::criteria::Condition;
use cablerank::criteria::ReachOptions;
use cablerank::criteria::{
    path_rank, path_reach, plan, segments, CcPathReach, CcSegments, IntervalEnd, PathReachOptions,
    PathWitness, Plan, PlanOptions, SegmentOptions, Segments,
};
use cablerank::path::{parse_points, parse_range, Path, Plane};
use cablerank::{Error, Robot, Rotation};
use clap::{ArgGroup, Args};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Digits shown for the parameter.
const T_DIGITS: usize = 10;

/// The path options, shared by `segments`, `rank` and `plan`: `--path` with `--t`, or a
/// built-in shape (exactly one; the command declares the group).
#[derive(Debug, Args)]
pub struct PathArgs {
    /// The path: three expressions x(t), y(t), z(t) in metres, e.g. 'cos(t), sin(t), 2'
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        requires = "t",
        long_help = "The path of the platform reference point C: three comma-separated expressions \
in the parameter t giving x, y and z in metres, e.g. 'cos(t), sin(t), 2'. The language has \
numbers (2, 0.5, 1e-3), pi, t, + - * / ^ (integer and real powers), unary minus, parentheses \
and the functions sin cos tan exp log sqrt. Needs --t. A syntax error names its column."
    )]
    pub path: Option<String>,

    /// Parameter range a:b, e.g. 0:pi/2 (each end an expression)
    #[arg(
        long = "t",
        value_name = "A:B",
        allow_hyphen_values = true,
        long_help = "The parameter range a:b, each end an expression without variables, e.g. \
0:pi/2 or -1:2*pi; a < b. Required with --path; with a shape it restricts the shape's own \
range (the angle in radians for --circle, the distance in metres along --segment and \
--polyline, 0 to n-1 through the n waypoints of --spline). The ends are the doubles nearest \
to their values."
    )]
    pub t: Option<String>,

    /// A horizontal circle: cx,cy,cz,r in metres (t is the angle, default 0:2*pi)
    #[arg(
        long,
        value_name = "CX,CY,CZ,R",
        allow_hyphen_values = true,
        long_help = "A horizontal circle of centre (cx, cy, cz) and radius r, in metres: \
c(t) = (cx + r cos t, cy + r sin t, cz), t the angle in radians, by default 0:2*pi (the full \
circle); with --t, an arc."
    )]
    pub circle: Option<String>,

    /// A segment: 'x1,y1,z1; x2,y2,z2' in metres (t is the distance from the first point)
    #[arg(
        long,
        value_name = "P;Q",
        allow_hyphen_values = true,
        long_help = "A straight segment between two points 'x1,y1,z1; x2,y2,z2' (metres); t is the distance from the first point, in metres."
    )]
    pub segment: Option<String>,

    /// A polyline: 'x,y,z; x,y,z; ...' in metres (t is the distance along it)
    #[arg(
        long,
        value_name = "POINTS",
        allow_hyphen_values = true,
        long_help = "A polyline through points 'x,y,z; x,y,z; ...' (metres, at least two); t is the distance along it from the first point, in metres."
    )]
    pub polyline: Option<String>,

    /// A Catmull-Rom spline through waypoints 'x,y,z; x,y,z; ...' (t from 0 to n-1)
    #[arg(
        long,
        value_name = "POINTS",
        allow_hyphen_values = true,
        long_help = "A uniform Catmull-Rom cubic spline through the waypoints 'x,y,z; x,y,z; ...' \
(metres, at least two): C1, through every waypoint, tangent (P[k+1] - P[k-1]) / 2 at inner \
waypoints and one-sided differences at the ends; waypoint k at t = k."
    )]
    pub spline: Option<String>,
}

/// Options of `cablerank segments`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("shape").required(true).args(["path", "circle", "segment", "polyline", "spline"])))]
pub struct SegmentsArgs {
    /// Robot file (TOML)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml."
    )]
    pub robot: String,

    #[command(flatten)]
    pub shape: PathArgs,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        long_help = "Orientation of the platform, held constant along the path: roll, pitch and yaw in degrees, with R = Rz(yaw) Ry(pitch) Rx(roll). Default: 0,0,0."
    )]
    pub rpy: Option<String>,

    #[command(flatten)]
    pub tension: crate::args::TensionArgs,

    /// Width of each certified end enclosure, in units of t (default 1e-10)
    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        long_help = "Largest width, in units of the parameter t, of the certified enclosure of each crossing (where a determinant changes sign); a positive number. Default: 1e-10."
    )]
    pub tol: Option<String>,

    /// Budget of parameter boxes (default 2000000)
    #[arg(
        long,
        value_name = "N",
        long_help = "Maximum number of parameter boxes processed; when it runs out, what is left is reported undecided. Default: 2000000."
    )]
    pub max_boxes: Option<String>,

    /// Time budget in seconds (default 60)
    #[arg(
        long,
        value_name = "SECONDS",
        long_help = "Wall-clock budget in seconds; when it runs out, what is left is reported undecided (like the box budget). Default: 60."
    )]
    pub time_limit: Option<String>,

    /// Print a JSON document instead of the table
    #[arg(
        long,
        long_help = "Print one JSON document on stdout instead of the table: every configuration with its validity intervals (each end an enclosure {lo, hi} with `certified` and the `conditions` that vanish there), its certified crossings and its undecided stretches."
    )]
    pub json: bool,

    /// Write pictures to FILE.svg (or .png): the path with each CC's valid stretches, and a timeline
    #[arg(
        long,
        value_name = "FILE.svg|FILE.png",
        long_help = PLOT_HELP
    )]
    pub plot: Option<String>,
}

/// `--help` of `--plot` (segments and rank).
pub const PLOT_HELP: &str =
    "Also write the pictures to FILE.svg (the table or JSON is still printed): one SVG with \
stacked panels. (1) The path in the plane of its first two coordinates x, y (or of the two \
coordinates of largest extent when z varies more than x or y), with each CC valid somewhere \
drawn along its valid stretches, offset outwards by one lane per CC along the path's in-plane \
normal (concentric arcs for a circle), one colour per CC, as in Figure 2 of the paper; \
stretches shorter than 3 pixels are drawn as a ringed dot. (2) A timeline: the parameter t on \
the x axis, one row per CC valid somewhere, a bar per validity interval (at least 3 pixels \
wide). (3) With `rank --path`: for each CC valid on the whole path, its pose index at 121 \
sampled points of the path (criterion 1 at each point, computed by the core with the index \
only, tolerance 1e-6 m) as a curve against t, and its certified path index as a dashed line \
with the argmin marked. A name ending in .png writes the picture rasterised at twice the SVG's \
size (resvg, text in the system's fonts, e.g. DejaVu Sans in /usr/share/fonts; an error says \
so when none is found).";

/// Check the `--plot` file before any work: a name ending in .svg or .png that can be
/// written.
pub fn check_plot(file: &str) -> Result<(), String> {
    let lower = file.to_ascii_lowercase();
    if !(lower.ends_with(".svg") || lower.ends_with(".png")) {
        return Err(Error::argument(
            "--plot",
            format!("expected a file name ending in .svg or .png, found {file:?}"),
        )
        .to_string());
    }
    crate::check_output("--plot", file)
}

/// Write `svg` to `file`: as it is for `.svg`, rasterised for `.png`.
pub fn write_plot(file: &str, svg: &str) -> Result<(), String> {
    let lower = file.to_ascii_lowercase();
    if lower.ends_with(".svg") {
        std::fs::write(file, svg).map_err(|e| format!("--plot: cannot write {file:?}: {e}"))
    } else if lower.ends_with(".png") {
        let png = crate::svg::rasterise(svg, 2.0).map_err(|e| format!("--plot {file:?}: {e}"))?;
        std::fs::write(file, png).map_err(|e| format!("--plot: cannot write {file:?}: {e}"))
    } else {
        Err(Error::argument(
            "--plot",
            format!("expected a file name ending in .svg or .png, found {file:?}"),
        )
        .to_string())
    }
}

/// The pictures of `segments --plot` (the path with the valid stretches, the timeline).
pub fn segments_svg(robot: &Robot, path: &Path, s: &Segments) -> String {
    let fig = crate::svg::Figure {
        title: plot_title(robot, path),
        path,
        ccs: s
            .configurations
            .iter()
            .filter(|c| c.valid_somewhere())
            .map(|c| stretches(&c.cables, &c.intervals))
            .collect(),
        index: Vec::new(),
        index_panel: false,
    };
    crate::svg::figure_svg(&fig)
}

fn stretches(
    cables: &[usize],
    intervals: &[cablerank::criteria::ValidInterval],
) -> crate::svg::CcStretches {
    crate::svg::CcStretches {
        cables: cables.to_vec(),
        intervals: intervals.iter().map(|i| (i.start.lo, i.end.hi)).collect(),
    }
}

fn plot_title(robot: &Robot, path: &Path) -> String {
    let (t0, t1) = path.range();
    format!(
        "{}: path {}, t in [{}, {}]",
        robot.name(),
        path.description(),
        short_t(t0),
        short_t(t1)
    )
}

fn short_t(t: f64) -> String {
    let s = format!("{t:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn numbers(text: &str, option: &str, n: usize, what: &str) -> Result<Vec<f64>, Error> {
    let v: Vec<Option<f64>> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect();
    if v.len() != n || v.iter().any(|x| x.is_none()) {
        return Err(Error::argument(
            option,
            format!("expected {what}, found {text:?}"),
        ));
    }
    Ok(v.into_iter().flatten().collect())
}

/// The path of the options.
pub fn build_path(a: &PathArgs) -> Result<Path, Error> {
    let range = a.t.as_deref().map(|t| parse_range(t, "--t")).transpose()?;
    let path = if let Some(text) = &a.path {
        let (t0, t1) = range
            .ok_or_else(|| Error::argument("--t", "--path needs the parameter range --t a:b"))?;
        return Path::parse(text, t0, t1);
    } else if let Some(c) = &a.circle {
        let v = numbers(
            c,
            "--circle",
            4,
            "cx,cy,cz,r: the centre and the radius in metres (e.g. 1,0,2,0.4)",
        )?;
        match range {
            Some((t0, t1)) => return Path::arc([v[0], v[1], v[2]], v[3], Plane::XY, t0, t1),
            None => Path::circle([v[0], v[1], v[2]], v[3], Plane::XY)?,
        }
    } else if let Some(s) = &a.segment {
        let p = parse_points(s, "--segment")?;
        if p.len() != 2 {
            return Err(Error::argument(
                "--segment",
                format!(
                    "expected two points 'x1,y1,z1; x2,y2,z2', found {}",
                    p.len()
                ),
            ));
        }
        Path::segment(p[0], p[1])?
    } else if let Some(s) = &a.polyline {
        Path::polyline(&parse_points(s, "--polyline")?)?
    } else if let Some(s) = &a.spline {
        Path::catmull_rom(&parse_points(s, "--spline")?)?
    } else {
        return Err(Error::argument(
            "--path",
            "give a path: --path with --t, --circle, --segment, --polyline or --spline",
        ));
    };
    match range {
        Some((t0, t1)) => path.with_range(t0, t1),
        None => Ok(path),
    }
}

/// Run `cablerank segments`.
pub fn segments_cmd(a: &SegmentsArgs) -> Result<String, String> {
    let mut opts = SegmentOptions::default();
    if let Some(t) = &a.tol {
        opts.tol = crate::parse_number(
            "--tol",
            t,
            "a positive tolerance on the parameter (e.g. 1e-10)",
        )?;
    }
    if let Some(n) = &a.max_boxes {
        opts.max_boxes = match n.trim().parse::<usize>() {
            Ok(n) if n > 0 => n,
            _ => {
                return Err(Error::argument(
                    "--max-boxes",
                    format!("expected a positive integer, found {n:?}"),
                )
                .to_string())
            }
        };
    }
    if let Some(t) = &a.time_limit {
        let secs = crate::parse_number("--time-limit", t, "a positive number of seconds")?;
        if !(secs > 0.0 && secs <= 1e9) {
            return Err(Error::argument(
                "--time-limit",
                format!("expected a positive number of seconds (at most 1e9), found {t:?}"),
            )
            .to_string());
        }
        opts.time_limit = Some(std::time::Duration::from_secs_f64(secs));
    }
    if let Some(file) = &a.plot {
        check_plot(file)?;
    }
    let robot = Robot::load(&a.robot).map_err(|e| e.to_string())?;
    let robot = crate::with_limits(robot, &a.tension)?;
    let rotation = crate::rotation_arg(a.rpy.as_deref()).map_err(|e| e.to_string())?;
    let path = build_path(&a.shape).map_err(|e| e.to_string())?;
    let s = segments(&robot, &path, &rotation, &opts).map_err(|e| match e {
        // Where the path meets the robot: name the robot file.
        Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
            format!("{}: {e}", a.robot)
        }
        _ => e.to_string(),
    })?;
    if let Some(file) = &a.plot {
        write_plot(file, &segments_svg(&robot, &path, &s))?;
    }
    Ok(if a.json {
        crate::json_text(&segments_json(&robot, &path, &rotation, &s))
    } else {
        segments_table(&robot, &path, &rotation, &s)
    })
}

fn condition_json(c: &Condition) -> Value {
    crate::json::condition_json(c)
}

fn end_json(e: &IntervalEnd) -> Value {
    json!({
        "lo": e.lo,
        "hi": e.hi,
        "certified": e.certified,
        "conditions": e.conditions.iter().map(condition_json).collect::<Vec<_>>(),
    })
}

/// One configuration: cables, intervals, crossings, undecided stretches.
pub fn cc_segments_json(c: &CcSegments) -> Value {
    json!({
        "cables": c.cables,
        "valid_somewhere": c.valid_somewhere(),
        "intervals": c.intervals.iter().map(|i| json!({"start": end_json(&i.start), "end": end_json(&i.end)})).collect::<Vec<_>>(),
        "crossings": c.crossings.iter().map(|x| json!({"lo": x.lo, "hi": x.hi, "condition": condition_json(&x.condition), "simple": x.simple})).collect::<Vec<_>>(),
        "undecided": c.undecided.iter().map(|u| json!({"lo": u.lo, "hi": u.hi, "condition": u.condition.as_ref().map(condition_json), "reason": u.reason})).collect::<Vec<_>>(),
    })
}

/// The JSON document of `cablerank segments --json`.
pub fn segments_json(robot: &Robot, path: &Path, rotation: &Rotation, s: &Segments) -> Value {
    let doc = json!({
        "robot": crate::json::robot_json(robot),
        "path": {"description": path.description(), "t": [s.range.0, s.range.1]},
        "rpy_deg": rotation.rpy_deg(),
        "tol": s.tol,
        "boxes": s.boxes,
        "configurations": s.configurations.iter().map(cc_segments_json).collect::<Vec<_>>(),
    });
    crate::json::with_limit_names(doc, robot)
}

pub(crate) fn cond_mark(c: &[Condition]) -> String {
    if c.is_empty() {
        return String::new();
    }
    let names: Vec<String> = c
        .iter()
        .map(|k| match k {
            Condition::Tension { cable } => cable.to_string(),
            Condition::TensionMax { cable } => format!("{cable} max"),
            Condition::Singularity => "d".to_string(),
        })
        .collect();
    format!(" ({})", names.join(","))
}

pub(crate) fn end_cell(e: &IntervalEnd, path_end: f64, tol: f64) -> String {
    if e.lo == path_end && e.hi == path_end {
        return format!("{path_end}");
    }
    let mark = if !e.certified {
        " ?"
    } else if e.hi - e.lo > tol {
        " *"
    } else {
        ""
    };
    format!(
        "{}{}{mark}",
        shared_digits(e.lo, e.hi, T_DIGITS),
        cond_mark(&e.conditions)
    )
}

/// The table of `cablerank segments`: each CC valid somewhere with its intervals.
pub fn segments_table(robot: &Robot, path: &Path, rotation: &Rotation, s: &Segments) -> String {
    let (t0, t1) = s.range;
    let shown: Vec<&CcSegments> = s
        .configurations
        .iter()
        .filter(|c| c.valid_somewhere())
        .collect();
    let nowhere = s
        .configurations
        .iter()
        .filter(|c| !c.valid_somewhere() && c.undecided.is_empty())
        .count();
    let open = s.configurations.len() - shown.len() - nowhere;
    let mut out = String::new();
    let rpy = rotation.rpy_deg();
    let _ = writeln!(
        out,
        "robot {} ({} cables), path {}, t in [{t0}, {t1}]{}: {} of {} cable configurations valid somewhere, {} valid nowhere{}",
        robot.name(),
        robot.num_cables(),
        path.description(),
        if rotation.is_identity() { String::new() } else { format!(", rpy ({}, {}, {}) deg", rpy[0], rpy[1], rpy[2]) },
        shown.len(),
        s.configurations.len(),
        nowhere,
        if open > 0 { format!(", {open} undecided (no valid stretch proven, see below)") } else { String::new() },
    );
    let mut rows: Vec<[String; 3]> = Vec::new();
    for c in &shown {
        for (k, i) in c.intervals.iter().enumerate() {
            let cc = if k == 0 {
                c.cables
                    .iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            } else {
                String::new()
            };
            rows.push([
                cc,
                end_cell(&i.start, t0, s.tol),
                end_cell(&i.end, t1, s.tol),
            ]);
        }
    }
    let head = ["CC", "valid from t", "to t"];
    let mut width = head.map(|h| h.chars().count());
    for r in &rows {
        for k in 0..3 {
            width[k] = width[k].max(r[k].chars().count());
        }
    }
    let line = |cells: [&str; 3]| -> String {
        let mut l = String::new();
        for (k, c) in cells.iter().enumerate() {
            if k > 0 {
                l.push_str("  ");
            }
            l.push_str(c);
            if k < 2 {
                l.push_str(&" ".repeat(width[k] - c.chars().count()));
            }
        }
        l.trim_end().to_string() + "\n"
    };
    out.push_str(&line(head));
    for r in &rows {
        out.push_str(&line([&r[0], &r[1], &r[2]]));
    }
    let _ = writeln!(
        out,
        "An end shows the digits shared by both bounds of its certified enclosure (width <= {:e} in t).\n\
(i): the tension of cable i changes sign there; (d): det W_S does; `*`: an enclosure wider than the\n\
tolerance (rounding limit); `?`: an undecided stretch with the CC valid on both sides (the interval\n\
may continue through it). --json gives the bounds and lists every configuration.",
        s.tol
    );
    if !robot.unlimited() {
        out.push_str(
            "With tension limits: (i) is where the tension of cable i reaches its minimum, (i max) its maximum.\n",
        );
    }
    let undecided: Vec<(&CcSegments, usize)> = s
        .configurations
        .iter()
        .filter(|c| !c.undecided.is_empty())
        .map(|c| (c, c.undecided.len()))
        .collect();
    if !undecided.is_empty() {
        out.push_str("undecided stretches:\n");
        for (c, _) in undecided {
            for u in &c.undecided {
                let what = match u.condition {
                    Some(Condition::Tension { cable }) => format!("tension of cable {cable}"),
                    Some(Condition::TensionMax { cable }) => {
                        format!("tension of cable {cable} (maximum)")
                    }
                    Some(Condition::Singularity) => "det W_S".to_string(),
                    None => "status".to_string(),
                };
                let _ = writeln!(
                    out,
                    "  {}  t in [{}, {}]  {what}: {}",
                    c.cables
                        .iter()
                        .map(|x| x.to_string())
                        .collect::<Vec<_>>()
                        .join(" "),
                    u.lo,
                    u.hi,
                    u.reason
                );
            }
        }
    }
    out
}

// ---------------------------------------------------------------------------------------
// `cablerank rank --path ...`: criterion 1 along a path.

/// Six cable numbers `3,4,5,6,7,8` for `--cc` (the core checks them against the robot).
pub fn parse_cc(text: &str) -> Result<Vec<usize>, String> {
    text.split(',')
        .map(|s| {
            s.trim().parse::<usize>().map_err(|_| {
                Error::argument(
                    "--cc",
                    format!("expected six cable numbers from 1, comma-separated (e.g. 3,4,5,6,7,8), found {text:?}"),
                )
                .to_string()
            })
        })
        .collect()
}

fn witness_json(w: &Option<PathWitness>) -> Value {
    match w {
        Some(w) => json!({"t": w.t, "ends": w.ends, "kind": "sign_change"}),
        None => Value::Null,
    }
}

/// One CC along a path: `cables`, `valid_on_whole_path`, `intervals` (as in `segments`),
/// and when valid on the whole path `index` `{lo, hi}` (m), `argmin` `{t: {lo, hi},
/// condition, condition_certified}`, `witness` `{t, ends, kind}`, `certified`, `reason`,
/// `conditions` (each with `kind`, `cable`, `distance`, `argmin_t`, `witness`, `certified`,
/// `reason`, `boxes`).
pub fn cc_path_reach_json(c: &CcPathReach) -> Value {
    json!({
        "cables": c.cables,
        "valid_on_whole_path": c.valid_on_whole_path,
        "intervals": c.intervals.iter().map(|i| json!({"start": end_json(&i.start), "end": end_json(&i.end)})).collect::<Vec<_>>(),
        "index": c.index.as_ref().map(crate::json::enclosure_json),
        "argmin": c.argmin.as_ref().map(|a| json!({
            "t": {"lo": a.t_lo, "hi": a.t_hi},
            "condition": condition_json(&a.condition),
            "condition_certified": a.condition_certified,
        })),
        "witness": witness_json(&c.witness),
        "certified": c.certified,
        "reason": c.reason,
        "conditions": c.conditions.iter().map(|k| {
            let mut v = condition_json(&k.condition);
            let o = v.as_object_mut().expect("condition_json returns an object");
            o.insert("distance".into(), crate::json::enclosure_json(&k.distance));
            o.insert("argmin_t".into(), match k.argmin_t { Some((a, b)) => json!({"lo": a, "hi": b}), None => Value::Null });
            o.insert("witness".into(), witness_json(&k.witness));
            o.insert("certified".into(), json!(k.certified));
            o.insert("reason".into(), json!(k.reason));
            o.insert("boxes".into(), json!(k.boxes));
            v
        }).collect::<Vec<_>>(),
    })
}

/// The document of `cablerank rank --path ... --json`.
pub fn path_ranking_json(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    max_radius: f64,
    tol: f64,
    order_certified: bool,
    ccs: &[CcPathReach],
) -> Value {
    let doc = json!({
        "robot": crate::json::robot_json(robot),
        "path": {"description": path.description(), "t": [path.range().0, path.range().1]},
        "rpy_deg": rotation.rpy_deg(),
        "max_radius": max_radius,
        "tol": tol,
        "order_certified": order_certified,
        "configurations": ccs.iter().map(cc_path_reach_json).collect::<Vec<_>>(),
    });
    crate::json::with_limit_names(doc, robot)
}

pub(crate) fn cond_name(c: &Condition) -> String {
    match c {
        Condition::Tension { cable } => format!("tension {cable}"),
        Condition::TensionMax { cable } => format!("tension {cable} max"),
        Condition::Singularity => "det W_S".to_string(),
    }
}

/// The index cell (digits shared by its bounds, and why it is not certified) and the
/// limiting-condition cell (`?` when another condition may tie) of a ranking row, along a
/// path or over a surface.
pub(crate) fn index_cells(
    index: Option<cablerank::criteria::Enclosure>,
    certified: bool,
    reason: &Option<String>,
    max_radius: f64,
    limiting: Option<(&Condition, bool)>,
) -> (String, String) {
    let idx = index
        .map(|e| crate::text::enclosure(&e, max_radius))
        .unwrap_or_default();
    let idx = if certified {
        idx
    } else {
        format!(
            "{idx} (not certified: {})",
            reason.clone().unwrap_or_default()
        )
    };
    let cond = limiting
        .map(|(c, sure)| format!("{}{}", cond_name(c), if sure { "" } else { " ?" }))
        .unwrap_or_default();
    (idx, cond)
}

/// The table of `cablerank rank --path ...`.
pub fn path_ranking_table(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    max_radius: f64,
    tol: f64,
    order_certified: bool,
    ccs: &[CcPathReach],
) -> String {
    let (t0, t1) = path.range();
    let whole: Vec<&CcPathReach> = ccs.iter().filter(|c| c.valid_on_whole_path).collect();
    let mut out = String::new();
    let rpy = rotation.rpy_deg();
    let _ = writeln!(
        out,
        "robot {} ({} cables), path {}, t in [{t0}, {t1}]{}: criterion 1 along the path with R_max = {} m, tol = {:e} m: {} of {} configurations valid on the whole path",
        robot.name(),
        robot.num_cables(),
        path.description(),
        if rotation.is_identity() { String::new() } else { format!(", rpy ({}, {}, {}) deg", rpy[0], rpy[1], rpy[2]) },
        max_radius,
        tol,
        whole.len(),
        ccs.len(),
    );
    if whole.len() > 1 {
        let _ = writeln!(
            out,
            "order: {}",
            if order_certified {
                "certified (consecutive index enclosures are disjoint)"
            } else {
                "NOT certified: some consecutive index enclosures overlap"
            }
        );
    }
    let mut rows: Vec<[String; 5]> = Vec::new();
    for (k, c) in whole.iter().enumerate() {
        let (idx, cond) = index_cells(
            c.index,
            c.certified,
            &c.reason,
            max_radius,
            c.argmin
                .as_ref()
                .map(|a| (&a.condition, a.condition_certified)),
        );
        let at = c
            .argmin
            .as_ref()
            .map(|a| shared_digits(a.t_lo, a.t_hi, T_DIGITS))
            .unwrap_or_default();
        rows.push([
            (k + 1).to_string(),
            c.cables
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" "),
            idx,
            cond,
            at,
        ]);
    }
    let head = [
        "rank",
        "CC",
        "index on the path (m)",
        "limiting",
        "reached at t",
    ];
    if !rows.is_empty() {
        let mut table = vec![head.map(String::from).to_vec()];
        table.extend(rows.iter().map(|r| r.to_vec()));
        out.push_str(&crate::text::columns(&table));
        out.push_str("index = min over the path of the pose index (certified enclosure, digits shared by both bounds); \
`reached at t`: enclosure of the parameter where the limiting condition is nearest (`?`: another condition may tie).\n");
    } else {
        out.push_str("no configuration is valid on the whole path\n");
    }
    let partial: Vec<&CcPathReach> = ccs
        .iter()
        .filter(|c| !c.valid_on_whole_path && !c.intervals.is_empty())
        .collect();
    if !partial.is_empty() {
        out.push_str("valid on part of the path only (no index; validity intervals in t):\n");
        for c in partial {
            let iv: Vec<String> = c
                .intervals
                .iter()
                .map(|i| {
                    format!(
                        "[{}, {}]",
                        end_cell(&i.start, t0, tol),
                        end_cell(&i.end, t1, tol)
                    )
                })
                .collect();
            let _ = writeln!(
                out,
                "  {}  {}",
                c.cables
                    .iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
                iv.join(" ")
            );
        }
    }
    let nowhere = ccs
        .iter()
        .filter(|c| !c.valid_on_whole_path && c.intervals.is_empty() && !c.undecided)
        .count();
    if nowhere > 0 {
        let _ = writeln!(
            out,
            "{nowhere} configurations are valid nowhere on the path."
        );
    }
    let open: Vec<String> = ccs
        .iter()
        .filter(|c| !c.valid_on_whole_path && c.intervals.is_empty() && c.undecided)
        .map(|c| {
            c.cables
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    if !open.is_empty() {
        let _ = writeln!(
            out,
            "{} configurations are undecided (no valid stretch proven, stretches left undecided; `cablerank segments` lists them): {}",
            open.len(),
            open.join(", ")
        );
    }
    out
}

/// The robot and the orientation of `rank` along a path or over a surface.
pub(crate) fn rank_robot(a: &crate::args::RankArgs) -> Result<(Robot, Rotation), String> {
    let robot = crate::load_robot_with_limits(&a.common)?;
    let rotation = crate::rotation_arg(a.common.rpy.as_deref()).map_err(|e| e.to_string())?;
    Ok((robot, rotation))
}

/// Criterion 1 of `rank` along a path or over a surface for the `--cc` only (`one`, a
/// ranking of one) or for every CC (`all`, with whether the order is certified); the errors
/// where the path or surface meets the robot name the robot file.
pub(crate) fn rank_one_or_all<T>(
    a: &crate::args::RankArgs,
    one: impl FnOnce(&[usize]) -> Result<T, Error>,
    all: impl FnOnce() -> Result<(Vec<T>, bool), Error>,
) -> Result<(Vec<T>, bool), String> {
    let in_robot = |e: Error| match e {
        Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
            format!("{}: {e}", a.common.robot)
        }
        _ => e.to_string(),
    };
    match &a.cc {
        Some(text) => Ok((vec![one(&parse_cc(text)?).map_err(in_robot)?], true)),
        None => all().map_err(in_robot),
    }
}

/// Run `cablerank rank` with a path instead of a pose.
pub fn rank_path_cmd(a: &crate::args::RankArgs, opt: &ReachOptions) -> Result<String, String> {
    let (robot, rotation) = rank_robot(a)?;
    let path = build_path(&a.shape).map_err(|e| e.to_string())?;
    if let Some(file) = &a.plot {
        check_plot(file)?;
    }
    let mut popt = PathReachOptions {
        tol: opt.tol,
        max_radius: opt.max_radius,
        ..PathReachOptions::default()
    };
    if a.max_boxes.is_some() {
        popt.max_boxes = opt.max_boxes;
    }
    let max_radius = popt
        .max_radius
        .unwrap_or_else(|| robot.default_max_radius());
    let (ccs, order_certified) = rank_one_or_all(
        a,
        |cables| path_reach(&robot, &path, &rotation, cables, &popt),
        || {
            let r = path_rank(&robot, &path, &rotation, &popt)?;
            Ok((r.configurations, r.order_certified))
        },
    )?;
    if let Some(file) = &a.plot {
        write_plot(
            file,
            &rank_path_svg(&robot, &path, &rotation, max_radius, &ccs)?,
        )?;
    }
    Ok(if a.common.json {
        crate::json_text(&path_ranking_json(
            &robot,
            &path,
            &rotation,
            max_radius,
            popt.tol,
            order_certified,
            &ccs,
        ))
    } else {
        path_ranking_table(
            &robot,
            &path,
            &rotation,
            max_radius,
            popt.tol,
            order_certified,
            &ccs,
        )
    })
}

/// Points of the index curve of `rank --path --plot`.
pub const INDEX_SAMPLES: usize = 120;

/// The pictures of `rank --path --plot`: the stretches, the timeline, and the index along
/// the path (the pose index at sampled points computed by the core's `criteria::reach`).
pub fn rank_path_svg(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    max_radius: f64,
    ccs: &[CcPathReach],
) -> Result<String, String> {
    let index = index_series(robot, path, rotation, max_radius, ccs, INDEX_SAMPLES)?;
    let fig = crate::svg::Figure {
        title: plot_title(robot, path),
        path,
        ccs: ccs
            .iter()
            .filter(|c| !c.intervals.is_empty())
            .map(|c| stretches(&c.cables, &c.intervals))
            .collect(),
        index,
        index_panel: true,
    };
    Ok(crate::svg::figure_svg(&fig))
}

/// The index along the path of every CC valid on the whole path, for the pictures: the pose
/// index (criterion 1 by the core's `criteria::reach`, index only, tolerance 1e-6 m; the
/// midpoint of its enclosure) at `samples + 1` equally spaced parameters, with the CC's
/// certified path index and the midpoint of its argmin enclosure.
pub fn index_series(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    max_radius: f64,
    ccs: &[CcPathReach],
    samples: usize,
) -> Result<Vec<crate::svg::IndexSeries>, String> {
    let (t0, t1) = path.range();
    let samples = samples.max(1);
    let ropt = ReachOptions {
        tol: 1e-6,
        max_radius: Some(max_radius),
        index_only: true,
        ..ReachOptions::default()
    };
    let mut index = Vec::new();
    for c in ccs.iter().filter(|c| c.valid_on_whole_path) {
        let mut pts = Vec::new();
        for k in 0..=samples {
            let t = t0 + (t1 - t0) * k as f64 / samples as f64;
            let pose = cablerank::Pose::with_rotation(path.point_f64(t), *rotation)
                .map_err(|e| e.to_string())?;
            let r = cablerank::criteria::reach(robot, &pose, &c.cables, &ropt)
                .map_err(|e| e.to_string())?;
            if r.status == cablerank::Status::Valid {
                pts.push((
                    t,
                    r.index
                        .hi
                        .map(|h| 0.5 * (r.index.lo + h))
                        .unwrap_or(r.index.lo),
                ));
            }
        }
        index.push(crate::svg::IndexSeries {
            cables: c.cables.clone(),
            samples: pts,
            index: c.index.map(|e| (e.lo, e.hi)).unwrap_or((f64::NAN, None)),
            argmin_t: c.argmin.as_ref().map(|a| 0.5 * (a.t_lo + a.t_hi)),
        });
    }
    Ok(index)
}

// ---------------------------------------------------------------------------------------
// `cablerank plan`: the CC schedule along a path.

/// Options of `cablerank plan`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("shape").required(true).args(["path", "circle", "segment", "polyline", "spline"])))]
pub struct PlanArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml."
    )]
    pub robot: String,

    #[command(flatten)]
    pub shape: PathArgs,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        long_help = "Orientation of the platform, held constant along the path: roll, pitch and yaw in degrees. Default: 0,0,0."
    )]
    pub rpy: Option<String>,

    #[command(flatten)]
    pub tension: crate::args::TensionArgs,

    /// Margin added to the length of the cables outside the CC, in metres (default 0.05)
    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        long_help = "For each portion, the cables outside its CC are commanded to their largest length over the portion (a certified upper bound of |c(t) + R B_j - A_j|) plus this margin in metres, so that they stay slack. Default: 0.05."
    )]
    pub slack_margin: Option<String>,

    /// Grid steps along the path for the choice of the CCs (default 64)
    #[arg(
        long,
        value_name = "N",
        long_help = "The schedule is chosen on a grid of N equal parameter steps (switches at grid points, portions at least one step long); each portion is then certified. Default: 64."
    )]
    pub grid: Option<String>,

    /// Width of each portion's index enclosure, in metres (default 1e-9)
    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        long_help = "Absolute width, in metres, of the certified enclosure of each portion's index. Default: 1e-9."
    )]
    pub tol: Option<String>,

    /// Print a JSON document instead of the table
    #[arg(
        long,
        long_help = "Print one JSON document: the portions with their parameter range, CC, certified index, argmin and the commanded lengths of the other cables."
    )]
    pub json: bool,
}

/// The document of `cablerank plan --json`.
pub fn plan_json(robot: &Robot, path: &Path, rotation: &Rotation, p: &Plan) -> Value {
    let doc = json!({
        "robot": crate::json::robot_json(robot),
        "path": {"description": path.description(), "t": [p.range.0, p.range.1]},
        "rpy_deg": rotation.rpy_deg(),
        "objective": "maximise the smallest index along the way (certified per portion); ties within tie_tol: fewest switches",
        "grid": p.options.grid,
        "slack_margin": p.options.slack_margin,
        "tie_tol": p.options.tie_tol,
        "index": crate::json::enclosure_json(&p.index),
        "grid_bottleneck": p.grid_bottleneck,
        "certified": p.certified,
        "portions": p.portions.iter().map(|q| json!({
            "t": {"lo": q.t.0, "hi": q.t.1},
            "cables": q.cables,
            "index": q.reach.index.as_ref().map(crate::json::enclosure_json),
            "valid_on_whole_portion": q.reach.valid_on_whole_path,
            "argmin": q.reach.argmin.as_ref().map(|a| json!({"t": {"lo": a.t_lo, "hi": a.t_hi}, "condition": condition_json(&a.condition)})),
            "slack_cables": q.slack.iter().map(|s| json!({"cable": s.cable, "max_length": s.max_length, "command": s.command})).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });
    crate::json::with_limit_names(doc, robot)
}

/// The table of `cablerank plan`.
pub fn plan_table(robot: &Robot, path: &Path, p: &Plan) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "robot {} ({} cables), path {}, t in [{}, {}]: CC schedule of {} portions, smallest index along the way {} m{}",
        robot.name(),
        robot.num_cables(),
        path.description(),
        p.range.0,
        p.range.1,
        p.portions.len(),
        crate::text::enclosure(&p.index, f64::INFINITY),
        if p.certified { "" } else { " (NOT certified)" }
    );
    for q in &p.portions {
        let idx = q
            .reach
            .index
            .map(|e| crate::text::enclosure(&e, f64::INFINITY))
            .unwrap_or_else(|| "?".into());
        let at = q
            .reach
            .argmin
            .as_ref()
            .map(|a| {
                format!(
                    " at t = {} ({})",
                    shared_digits(a.t_lo, a.t_hi, T_DIGITS),
                    cond_name(&a.condition)
                )
            })
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "t in [{}, {}]  CC {}  index {idx} m{at}",
            q.t.0,
            q.t.1,
            q.cables
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        );
        let cmds: Vec<String> = q
            .slack
            .iter()
            .map(|s| {
                format!(
                    "cable {} <= {:.6} m -> command {:.6} m",
                    s.cable, s.max_length, s.command
                )
            })
            .collect();
        let _ = writeln!(out, "    slack cables: {}", cmds.join("; "));
    }
    let _ = writeln!(
        out,
        "Objective: maximise the smallest index along the way, chosen on a grid of {} steps (switches at grid points), ties within {:e} m broken by fewer switches; each portion's CC and index are certified on the whole portion. Commanded length = certified upper bound of the cable's largest length on the portion + {} m.",
        p.options.grid, p.options.tie_tol, p.options.slack_margin
    );
    out
}

/// Run `cablerank plan`.
pub fn plan_cmd(a: &PlanArgs) -> Result<String, String> {
    let mut opt = PlanOptions::default();
    if let Some(m) = &a.slack_margin {
        opt.slack_margin =
            crate::parse_number("--slack-margin", m, "a margin >= 0 in metres (e.g. 0.05)")?;
    }
    if let Some(g) = &a.grid {
        opt.grid = g.trim().parse::<usize>().map_err(|_| {
            Error::argument(
                "--grid",
                format!("expected a positive integer, found {g:?}"),
            )
            .to_string()
        })?;
    }
    if let Some(t) = &a.tol {
        opt.reach.tol =
            crate::parse_number("--tol", t, "a positive tolerance in metres (e.g. 1e-9)")?;
    }
    let robot = crate::import::load_robot(&a.robot).map_err(|e| e.to_string())?;
    let robot = crate::with_limits(robot, &a.tension)?;
    let rotation = crate::rotation_arg(a.rpy.as_deref()).map_err(|e| e.to_string())?;
    let path = build_path(&a.shape).map_err(|e| e.to_string())?;
    let p = plan(&robot, &path, &rotation, &opt).map_err(|e| match e {
        Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
            format!("{}: {e}", a.robot)
        }
        _ => e.to_string(),
    })?;
    Ok(if a.json {
        crate::json_text(&plan_json(&robot, &path, &rotation, &p))
    } else {
        plan_table(&robot, &path, &p)
    })
}
