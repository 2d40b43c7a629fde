//! `cablerank segments` (options: [`SegmentsArgs`], in `args`): the command, and its layout (the table and `--json`)
//! of the validity intervals of every cable configuration along a path.

pub use crate::args::SegmentsArgs;

use super::plot::{check_plot, segments_svg, write_plot};
use super::T_DIGITS;
use crate::text::shared_digits;
use cablerank::criteria::Condition;
use cablerank::criteria::{
    segments, CcSegments, IntervalEnd, SegmentOptions, Segments, ValidInterval,
};
use cablerank::path::Path;
use cablerank::{Robot, Rotation};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Run `cablerank segments`.
pub fn segments_cmd(a: &SegmentsArgs) -> Result<String, String> {
    let mut opts = SegmentOptions::default();
    opts.tol = a.tol.unwrap_or(opts.tol);
    opts.max_boxes = a.max_boxes.unwrap_or(opts.max_boxes);
    if a.time_limit.is_some() {
        opts.time_limit = a.time_limit;
    }
    if let Some(file) = &a.plot {
        check_plot(file)?;
    }
    let (robot, path, rotation) = a.query.load()?;
    let s = segments(&robot, &path, &rotation, &opts).map_err(|e| a.query.error(e))?;
    if let Some(file) = &a.plot {
        write_plot(file, &segments_svg(&robot, &path, &s))?;
    }
    Ok(if a.json {
        crate::json_text(&segments_json(&robot, &path, &rotation, &s))
    } else {
        segments_table(&robot, &path, &rotation, &s)
    })
}

pub(super) fn condition_json(c: &Condition) -> Value {
    crate::json::condition_json(c)
}

pub(super) fn end_json(e: &IntervalEnd) -> Value {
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

/// Validity intervals `[start, end]` as text, each end as [`end_cell`] writes it; `range` is
/// the path's parameter range.
pub(crate) fn interval_cells(
    intervals: &[ValidInterval],
    (t0, t1): (f64, f64),
    tol: f64,
) -> Vec<String> {
    intervals
        .iter()
        .map(|i| {
            format!(
                "[{}, {}]",
                end_cell(&i.start, t0, tol),
                end_cell(&i.end, t1, tol)
            )
        })
        .collect()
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
    let _ = writeln!(
        out,
        "{}, {}{}: {} of {} cable configurations valid somewhere, {} valid nowhere{}",
        crate::text::robot_title(robot),
        super::path_title(path, (t0, t1)),
        crate::text::rpy_suffix(rotation),
        shown.len(),
        s.configurations.len(),
        nowhere,
        if open > 0 {
            format!(", {open} undecided (no valid stretch proven, see below)")
        } else {
            String::new()
        },
    );
    let mut rows: Vec<[String; 3]> = Vec::new();
    for c in &shown {
        for (k, i) in c.intervals.iter().enumerate() {
            let cc = if k == 0 {
                crate::text::cables(&c.cables)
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
                    crate::text::cables(&c.cables),
                    u.lo,
                    u.hi,
                    u.reason
                );
            }
        }
    }
    out
}
