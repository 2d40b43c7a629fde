//! `cablerank rank --path ...`: criterion 1 along a path (the path index of each cable
//! configuration valid on the whole path), its options' parsing (`--cc`) and its layout.

use super::plot::{check_plot, rank_path_svg, write_plot};
use super::validity::{condition_json, end_json, interval_cells};
use super::{build_path, T_DIGITS};
use crate::text::shared_digits;
use cablerank::criteria::Condition;
use cablerank::criteria::ReachOptions;
use cablerank::criteria::{path_rank, path_reach, CcPathReach, PathReachOptions, PathWitness};
use cablerank::path::Path;
use cablerank::{Error, Robot, Rotation};
use serde_json::{json, Value};
use std::fmt::Write as _;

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
        "conditions": c.conditions.iter().map(|k| crate::json::reach_condition_json(
            &k.condition,
            &k.distance,
            ("argmin_t", match k.argmin { Some((a, b)) => json!({"lo": a, "hi": b}), None => Value::Null }),
            witness_json(&k.witness),
            k.certified,
            &k.reason,
            k.boxes,
        )).collect::<Vec<_>>(),
    })
}

/// A ranking along a path or over a surface (the `carrier`) with what its table and its
/// document show: `rank --path` and `rank --surface` print it, Python's `to_dict` returns it.
#[derive(Debug)]
pub struct Ranking<'a, S, C> {
    pub robot: &'a Robot,
    pub carrier: &'a S,
    pub rotation: &'a Rotation,
    pub max_radius: f64,
    pub tol: f64,
    pub order_certified: bool,
    pub ccs: &'a [C],
}

impl<S, C> Ranking<'_, S, C> {
    /// The output of `rank`: the document (`json`, by `doc`) or the table (by `table`).
    pub(crate) fn print(
        &self,
        json: bool,
        doc: fn(&Self) -> Value,
        table: fn(&Self) -> String,
    ) -> String {
        if json {
            crate::json_text(&doc(self))
        } else {
            table(self)
        }
    }
}

/// The document of `cablerank rank --path ... --json`.
pub fn path_ranking_json(r: &Ranking<Path, CcPathReach>) -> Value {
    let (robot, path, rotation, ccs) = (r.robot, r.carrier, r.rotation, r.ccs);
    let (max_radius, tol, order_certified) = (r.max_radius, r.tol, r.order_certified);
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

/// A row of a ranking along a path or over a surface: the rank, the CC, the index cell (digits
/// shared by its bounds, and why it is not certified), the limiting-condition cell (`?` when
/// another condition may tie) and where it is reached (`at`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn ranking_row(
    rank: usize,
    cables: &[usize],
    index: Option<cablerank::criteria::Enclosure>,
    certified: bool,
    reason: &Option<String>,
    max_radius: f64,
    limiting: Option<(&Condition, bool)>,
    at: String,
) -> Vec<String> {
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
    vec![rank.to_string(), crate::text::cables(cables), idx, cond, at]
}

/// The table of `cablerank rank --path ...`.
pub fn path_ranking_table(r: &Ranking<Path, CcPathReach>) -> String {
    let (robot, path, rotation, ccs) = (r.robot, r.carrier, r.rotation, r.ccs);
    let (max_radius, tol, order_certified) = (r.max_radius, r.tol, r.order_certified);
    let (t0, t1) = path.range();
    let whole: Vec<&CcPathReach> = ccs.iter().filter(|c| c.valid_on_whole_path).collect();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "robot {} ({} cables), path {}, t in [{t0}, {t1}]{}: criterion 1 along the path with R_max = {} m, tol = {:e} m: {} of {} configurations valid on the whole path",
        robot.name(),
        robot.num_cables(),
        path.description(),
        crate::text::rpy_suffix(rotation),
        max_radius,
        tol,
        whole.len(),
        ccs.len(),
    );
    crate::text::order_line(&mut out, whole.len(), order_certified);
    let mut rows: Vec<Vec<String>> = Vec::new();
    for (k, c) in whole.iter().enumerate() {
        let at = c
            .argmin
            .as_ref()
            .map(|a| shared_digits(a.t_lo, a.t_hi, T_DIGITS))
            .unwrap_or_default();
        rows.push(ranking_row(
            k + 1,
            &c.cables,
            c.index,
            c.certified,
            &c.reason,
            max_radius,
            c.argmin
                .as_ref()
                .map(|a| (&a.condition, a.condition_certified)),
            at,
        ));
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
        table.extend(rows);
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
            let iv = interval_cells(&c.intervals, (t0, t1), tol);
            let _ = writeln!(
                out,
                "  {}  {}",
                crate::text::cables(&c.cables),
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
        .map(|c| crate::text::cables(&c.cables))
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
    let rotation = crate::rotation_arg(a.common.rpy.as_deref()).map_err(crate::cli_message)?;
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
            format!("{}: {}", a.common.robot, crate::flag_names(e))
        }
        _ => crate::cli_message(e),
    };
    match &a.cc {
        Some(text) => Ok((vec![one(&parse_cc(text)?).map_err(in_robot)?], true)),
        None => all().map_err(in_robot),
    }
}

/// Run `cablerank rank` with a path instead of a pose.
pub fn rank_path_cmd(a: &crate::args::RankArgs, opt: &ReachOptions) -> Result<String, String> {
    let (robot, rotation) = rank_robot(a)?;
    let path = build_path(&a.shape).map_err(crate::cli_message)?;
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
    let ranking = Ranking {
        robot: &robot,
        carrier: &path,
        rotation: &rotation,
        max_radius,
        tol: popt.tol,
        order_certified,
        ccs: &ccs,
    };
    Ok(ranking.print(a.common.json, path_ranking_json, path_ranking_table))
}
