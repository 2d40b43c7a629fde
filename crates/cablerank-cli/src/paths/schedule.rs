//! `cablerank plan` (options: [`PlanArgs`], in `args`): the command, and the layout of the CC
//! schedule along a path.

pub use crate::args::PlanArgs;

use super::rank::cond_name;
use super::validity::condition_json;
use super::T_DIGITS;
use crate::text::shared_digits;
use cablerank::criteria::{plan, Plan, PlanOptions, Portion};
use cablerank::path::Path;
use cablerank::{Robot, Rotation};
use serde_json::{json, Value};
use std::fmt::Write as _;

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

/// Where the index of the portion `q` is reached: `t = T (condition)`, the enclosure of t
/// written by `t`; `None` when the portion has no index.
pub(crate) fn reached_at(q: &Portion, t: impl Fn(f64, f64) -> String) -> Option<String> {
    let a = q.reach.argmin.as_ref()?;
    Some(format!(
        "t = {} ({})",
        t(a.t_lo, a.t_hi),
        cond_name(&a.condition)
    ))
}

/// The table of `cablerank plan`.
pub fn plan_table(robot: &Robot, path: &Path, p: &Plan) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}, {}: CC schedule of {} portions, smallest index along the way {} m{}",
        crate::text::robot_title(robot),
        super::path_title(path, p.range),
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
        let at = reached_at(q, |lo, hi| shared_digits(lo, hi, T_DIGITS));
        let at = at.map(|a| format!(" at {a}")).unwrap_or_default();
        let _ = writeln!(
            out,
            "t in [{}, {}]  CC {}  index {idx} m{at}",
            q.t.0,
            q.t.1,
            crate::text::cables(&q.cables)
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
    opt.slack_margin = a.slack_margin.unwrap_or(opt.slack_margin);
    opt.grid = a.grid.unwrap_or(opt.grid);
    opt.reach.tol = a.tol.unwrap_or(opt.reach.tol);
    let (robot, path, rotation) = a.query.load()?;
    let p = plan(&robot, &path, &rotation, &opt).map_err(|e| a.query.error(e))?;
    Ok(if a.json {
        crate::json_text(&plan_json(&robot, &path, &rotation, &p))
    } else {
        plan_table(&robot, &path, &p)
    })
}
