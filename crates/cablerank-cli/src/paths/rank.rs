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
    let head = json!({
        "cables": c.cables,
        "valid_on_whole_path": c.valid_on_whole_path,
        "intervals": c.intervals.iter().map(|i| json!({"start": end_json(&i.start), "end": end_json(&i.end)})).collect::<Vec<_>>(),
        "index": c.index.as_ref().map(crate::json::enclosure_json),
        "argmin": c.argmin.as_ref().map(|a| json!({
            "t": {"lo": a.t_lo, "hi": a.t_hi},
            "condition": condition_json(&a.condition),
            "condition_certified": a.condition_certified,
        })),
    });
    carrier_entry(head, c)
}

/// One CC of a ranking along a path or over a surface, as its table row and the last fields
/// of its document show it, whatever the carrier.
pub(crate) trait CarrierReach {
    fn cables(&self) -> &[usize];
    fn index(&self) -> Option<cablerank::criteria::Enclosure>;
    fn certified(&self) -> bool;
    fn reason(&self) -> &Option<String>;
    /// The limiting condition, and whether no other condition may tie.
    fn limiting(&self) -> Option<(&Condition, bool)>;
    /// The witness of the index's upper bound (`null` when there is none).
    fn witness_json(&self) -> Value;
    /// Every condition, with where it is nearest and its witness.
    fn conditions_json(&self) -> Vec<Value>;
    /// With a tilt: the tilt-tolerant index of the carrier (`null` witness when none).
    fn tilt_json(&self) -> Option<Value>;
    /// With a tilt: the tilt-tolerant index, whether it is certified and why not.
    fn tilt_index(&self) -> Option<(cablerank::criteria::Enclosure, bool, &Option<String>)>;
}

/// The tilt-tolerant index of a carrier: `{"theta", "index", "certified", "reason",
/// "orientation_boxes", "witness"}`, the witness the carrier's (by `witness`) with the
/// orientation added: `q` (Cayley parameters of `R R0^T`), `angle` (rad) and `condition`.
pub(crate) fn carrier_tilt_json<W: Clone>(
    t: &cablerank::criteria::CarrierTilt<W>,
    witness: fn(&Option<W>) -> Value,
) -> Value {
    let w = t.witness.as_ref().map(|w| {
        let mut v = witness(&Some(w.witness.clone()));
        if let Some(o) = v.as_object_mut() {
            o.insert("q".into(), json!(w.q));
            o.insert("angle".into(), json!(w.angle));
            o.insert("condition".into(), condition_json(&w.condition));
        }
        v
    });
    json!({
        "theta": t.theta,
        "index": crate::json::enclosure_json(&t.index),
        "certified": t.certified,
        "reason": t.reason,
        "orientation_boxes": t.orientation_boxes,
        "witness": w,
    })
}

/// The methods of [`CarrierReach`] that read the fields every carrier's CC has (`cables`,
/// `index`, `certified`, `reason`, `argmin`, and `witness` through the module's
/// `witness_json`).
macro_rules! carrier_reach_fields {
    () => {
        fn cables(&self) -> &[usize] {
            &self.cables
        }
        fn index(&self) -> Option<cablerank::criteria::Enclosure> {
            self.index
        }
        fn certified(&self) -> bool {
            self.certified
        }
        fn reason(&self) -> &Option<String> {
            &self.reason
        }
        fn limiting(&self) -> Option<(&Condition, bool)> {
            let a = self.argmin.as_ref()?;
            Some((&a.condition, a.condition_certified))
        }
        fn witness_json(&self) -> Value {
            witness_json(&self.witness)
        }
        fn tilt_json(&self) -> Option<Value> {
            self.tilt
                .as_ref()
                .map(|t| crate::paths::carrier_tilt_json(t, witness_json))
        }
        fn tilt_index(&self) -> Option<(cablerank::criteria::Enclosure, bool, &Option<String>)> {
            self.tilt
                .as_ref()
                .map(|t| (t.index, t.certified, &t.reason))
        }
    };
}
pub(crate) use carrier_reach_fields;

impl CarrierReach for CcPathReach {
    carrier_reach_fields!();
    fn conditions_json(&self) -> Vec<Value> {
        let at = |k: &cablerank::criteria::PathConditionReach| {
            json!(k.argmin.map(|(a, b)| json!({"lo": a, "hi": b})))
        };
        self.conditions
            .iter()
            .map(|k| {
                crate::json::reach_condition_json(
                    &k.condition,
                    &k.distance,
                    ("argmin_t", at(k)),
                    witness_json(&k.witness),
                    k.certified,
                    &k.reason,
                    k.boxes,
                )
            })
            .collect()
    }
}

/// `head` (an object: the CC and where it is valid) followed by what every CC's entry along a
/// path or over a surface ends with: `witness`, `certified`, `reason`, `conditions`.
pub(crate) fn carrier_entry(mut head: Value, c: &impl CarrierReach) -> Value {
    let o = head
        .as_object_mut()
        .expect("the head of an entry is an object");
    o.insert("witness".into(), c.witness_json());
    o.insert("certified".into(), json!(c.certified()));
    o.insert("reason".into(), json!(c.reason()));
    o.insert("conditions".into(), Value::Array(c.conditions_json()));
    if let Some(t) = c.tilt_json() {
        o.insert("tilt".into(), t);
    }
    head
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
    /// The tilt, rad, when the ranking is by the tilt-tolerant index.
    pub tilt: Option<f64>,
}

impl<'a, S, C> Ranking<'a, S, C> {
    /// The ranking of `ccs` along or over `carrier`; `max_radius` `None` for the robot's
    /// default search radius.
    pub(crate) fn new(
        robot: &'a Robot,
        carrier: &'a S,
        rotation: &'a Rotation,
        (max_radius, tol): (Option<f64>, f64),
        (ccs, order_certified): (&'a [C], bool),
    ) -> Self {
        let max_radius = max_radius.unwrap_or_else(|| robot.default_max_radius());
        Ranking {
            robot,
            carrier,
            rotation,
            max_radius,
            tol,
            order_certified,
            ccs,
            tilt: None,
        }
    }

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

    /// The document: the robot, the carrier (under `key`), the orientation, the options and
    /// every CC (by `entry`).
    pub(crate) fn doc(&self, (key, carrier): (&str, Value), entry: fn(&C) -> Value) -> Value {
        let mut doc = serde_json::Map::new();
        doc.insert("robot".into(), crate::json::robot_json(self.robot));
        doc.insert(key.into(), carrier);
        doc.insert("rpy_deg".into(), json!(self.rotation.rpy_deg()));
        doc.insert("max_radius".into(), json!(self.max_radius));
        doc.insert("tol".into(), json!(self.tol));
        if let Some(theta) = self.tilt {
            doc.insert("tilt".into(), json!(theta));
        }
        doc.insert("order_certified".into(), json!(self.order_certified));
        let ccs = self.ccs.iter().map(entry).collect();
        doc.insert("configurations".into(), Value::Array(ccs));
        crate::json::with_limit_names(Value::Object(doc), self.robot)
    }

    /// The table's first lines: the robot, the carrier (`what`: its name, description and
    /// ranges), the options, how many of the CCs are valid on the whole `noun` (`whole`), and
    /// whether their order is certified.
    pub(crate) fn head(&self, what: &str, noun: &str, over: &str, whole: usize) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{}, {what}{}: criterion 1 {over} the {noun}{} with R_max = {} m, tol = {:e} m: {whole} of {} configurations valid on the whole {noun}",
            crate::text::robot_title(self.robot),
            crate::text::rpy_suffix(self.rotation),
            match self.tilt {
                Some(theta) => format!(
                    " for every orientation within theta = {theta} rad ({:.3} deg, ranked by r(theta))",
                    theta.to_degrees()
                ),
                None => String::new(),
            },
            self.max_radius,
            self.tol,
            self.ccs.len(),
        );
        crate::text::order_line(&mut out, whole, self.order_certified);
        out
    }
}

/// The document of `cablerank rank --path ... --json`.
pub fn path_ranking_json(r: &Ranking<Path, CcPathReach>) -> Value {
    let path = r.carrier;
    let carrier = json!({"description": path.description(), "t": [path.range().0, path.range().1]});
    r.doc(("path", carrier), cc_path_reach_json)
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
pub(crate) fn ranking_row(
    rank: usize,
    c: &impl CarrierReach,
    max_radius: f64,
    at: String,
) -> Vec<String> {
    let idx = c
        .index()
        .map(|e| crate::text::enclosure(&e, max_radius))
        .unwrap_or_default();
    let idx = if c.certified() {
        idx
    } else {
        format!(
            "{idx} (not certified: {})",
            c.reason().clone().unwrap_or_default()
        )
    };
    let cond = c
        .limiting()
        .map(|(c, sure)| format!("{}{}", cond_name(c), if sure { "" } else { " ?" }))
        .unwrap_or_default();
    let mut row = vec![
        rank.to_string(),
        crate::text::cables(c.cables()),
        idx,
        cond,
        at,
    ];
    if let Some((e, certified, reason)) = c.tilt_index() {
        let cell = crate::text::enclosure(&e, max_radius);
        row.push(if certified {
            cell
        } else {
            format!(
                "{cell} (not certified: {})",
                reason.clone().unwrap_or_default()
            )
        });
    }
    row
}

/// The header of the tilt-tolerant index's column, when the ranking has one.
pub(crate) fn tilt_header<S, C>(r: &Ranking<S, C>, header: &mut Vec<String>) {
    if let Some(theta) = r.tilt {
        header.push(format!("r(theta = {theta}) (m)"));
    }
}

/// The table of `cablerank rank --path ...`.
pub fn path_ranking_table(r: &Ranking<Path, CcPathReach>) -> String {
    let (path, ccs, tol) = (r.carrier, r.ccs, r.tol);
    let (t0, t1) = path.range();
    let whole: Vec<&CcPathReach> = ccs.iter().filter(|c| c.valid_on_whole_path).collect();
    let what = super::path_title(path, (t0, t1));
    let mut out = r.head(&what, "path", "along", whole.len());
    let mut rows: Vec<Vec<String>> = Vec::new();
    for (k, c) in whole.iter().enumerate() {
        let at = c
            .argmin
            .as_ref()
            .map(|a| shared_digits(a.t_lo, a.t_hi, T_DIGITS))
            .unwrap_or_default();
        rows.push(ranking_row(k + 1, *c, r.max_radius, at));
    }
    let head = [
        "rank",
        "CC",
        "index on the path (m)",
        "limiting",
        "reached at t",
    ];
    if !rows.is_empty() {
        let mut header = head.map(String::from).to_vec();
        tilt_header(r, &mut header);
        let mut table = vec![header];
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
    let rotation = crate::rotation_arg(a.common.rpy).map_err(crate::cli_message)?;
    Ok((robot, rotation))
}

/// The box budget of `rank` along a path or over a surface: `--max-boxes` when given, else
/// the carrier's own default (`default`).
pub(crate) fn carrier_boxes(
    a: &crate::args::RankArgs,
    opt: &ReachOptions,
    default: usize,
) -> usize {
    if a.max_boxes.is_some() {
        opt.max_boxes
    } else {
        default
    }
}

/// Criterion 1 of `rank` along or over `carrier` for the `--cc` only (`one`, a ranking of one)
/// or for every CC (`all`, with whether the order is certified); the errors where the path or
/// surface meets the robot name the robot file.
#[allow(clippy::type_complexity)]
pub(crate) fn rank_one_or_all<S, O, T>(
    a: &crate::args::RankArgs,
    (robot, carrier, rotation, opt): (&Robot, &S, &Rotation, &O),
    one: fn(&Robot, &S, &Rotation, &[usize], &O) -> Result<T, Error>,
    all: fn(&Robot, &S, &Rotation, &O) -> Result<(Vec<T>, bool), Error>,
) -> Result<(Vec<T>, bool), String> {
    let in_robot = |e: Error| match e {
        Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
            format!("{}: {}", a.common.robot, crate::flag_names(e))
        }
        _ => crate::cli_message(e),
    };
    match &a.cc {
        Some(cables) => {
            let cc = one(robot, carrier, rotation, cables, opt).map_err(in_robot)?;
            Ok((vec![cc], true))
        }
        None => all(robot, carrier, rotation, opt).map_err(in_robot),
    }
}

/// Run `cablerank rank` with a path instead of a pose.
pub fn rank_path_cmd(a: &crate::args::RankArgs, opt: &ReachOptions) -> Result<String, String> {
    let (robot, rotation) = rank_robot(a)?;
    let path = build_path(&a.shape).map_err(crate::cli_message)?;
    if let Some(file) = &a.plot {
        check_plot(file)?;
    }
    let defaults = PathReachOptions::default();
    let popt = PathReachOptions {
        tol: opt.tol,
        max_radius: opt.max_radius,
        max_boxes: carrier_boxes(a, opt, defaults.max_boxes),
        tilt: a.tilt,
        tilt_options: crate::tilt_options(a, opt),
        ..defaults
    };
    let found = rank_one_or_all(
        a,
        (&robot, &path, &rotation, &popt),
        path_reach,
        |r, p, q, o| path_rank(r, p, q, o).map(|k| (k.configurations, k.order_certified)),
    )?;
    let options = (popt.max_radius, popt.tol);
    let mut ranking = Ranking::new(&robot, &path, &rotation, options, (&found.0, found.1));
    ranking.tilt = popt.tilt;
    if let Some(file) = &a.plot {
        let svg = rank_path_svg(&robot, &path, &rotation, ranking.max_radius, ranking.ccs)?;
        write_plot(file, &svg)?;
    }
    Ok(ranking.print(a.common.json, path_ranking_json, path_ranking_table))
}
