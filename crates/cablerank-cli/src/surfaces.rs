//! `cablerank rank` over a surface: criterion 1 for every cable configuration valid on the
//! whole surface. The surface comes from `--surface` (three expressions in `u`, `v`) with
//! `--u` and `--v`, or from a built-in shape (`--disk`, `--rectangle`). Every number is
//! computed by the core ([`cablerank::criteria::surface_rank`]); this file reads the options
//! and lays out the answer (a table, or `--json`).

pub use crate::args::SurfaceArgs;

use crate::paths::{carrier_entry, rank_one_or_all, ranking_row, CarrierReach, Ranking};
use crate::text::shared_digits;
use cablerank::criteria::ReachOptions;
use cablerank::criteria::{
    surface_rank, surface_reach, CcSurfaceReach, Condition, NotValid, SurfaceReachOptions,
    SurfaceWitness,
};
use cablerank::path::{Plane, Surface};
use cablerank::Error;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Digits shown for the parameters.
const UV_DIGITS: usize = 10;

impl SurfaceArgs {
    /// A surface was asked for.
    pub fn given(&self) -> bool {
        self.surface.is_some() || self.disk.is_some() || self.rectangle.is_some()
    }
}

/// The surface of the options, `None` when none was given (then `--u` and `--v` are errors).
pub fn build_surface(a: &SurfaceArgs) -> Result<Option<Surface>, Error> {
    let (u, v) = (a.u, a.v);
    let surface = if let Some(text) = &a.surface {
        let (Some(u), Some(v)) = (u, v) else {
            return Err(Error::argument(
                "--surface",
                "a surface needs the parameter ranges --u a:b and --v a:b",
            ));
        };
        return Surface::parse(text, u, v).map(Some);
    } else if let Some(x) = a.disk {
        Surface::disk([x[0], x[1], x[2]], x[3], Plane::XY)?
    } else if let Some(p) = &a.rectangle {
        let what = "three corners 'P; Q; R' (a corner and its two neighbours, x,y,z in metres)";
        crate::paths::count_points(p, "--rectangle", 3, what, " points")?;
        Surface::rectangle(p[0], p[1], p[2])?
    } else {
        if a.u.is_some() || a.v.is_some() {
            return Err(Error::argument(
                if a.u.is_some() { "--u" } else { "--v" },
                "the surface parameter ranges go with --surface, --disk or --rectangle",
            ));
        }
        return Ok(None);
    };
    let (u0, v0) = surface.ranges();
    Ok(Some(surface.with_ranges(u.unwrap_or(u0), v.unwrap_or(v0))?))
}

fn witness_json(w: &Option<SurfaceWitness>) -> Value {
    match w {
        Some(w) => json!({"u": w.u, "v": w.v, "ends": w.ends, "kind": "sign_change"}),
        None => Value::Null,
    }
}

fn not_valid_json(n: &Option<NotValid>) -> Value {
    match n {
        Some(NotValid::Invalid {
            u,
            v,
            position,
            condition,
            ..
        }) => json!({
            "kind": "invalid", "u": u, "v": v, "position": position,
            "condition": crate::json::condition_json(condition),
        }),
        Some(NotValid::Singular { ends }) => json!({
            "kind": "singular_between", "ends": ends.iter().map(|(u, v)| json!({"u": u, "v": v})).collect::<Vec<_>>(),
        }),
        #[allow(unreachable_patterns)]
        Some(_) => json!({"kind": "unknown"}),
        None => Value::Null,
    }
}

fn range_json(r: (f64, f64)) -> Value {
    json!({"lo": r.0, "hi": r.1})
}

/// One CC over a surface: `cables`, `valid_on_whole_surface`, `validity` (`"valid"`,
/// `"not_valid"` or `"undecided"`), `not_valid` (the certificate: `{"kind": "invalid", "u",
/// "v", "position", "condition"}`, a tension proven negative at that surface point, or
/// `{"kind": "singular_between", "ends": [{"u", "v"}, {"u", "v"}]}`, det W_S with proven
/// opposite signs at the two surface points), and when valid on the whole surface `index`
/// `{lo, hi}` (m), `argmin` `{u: {lo, hi}, v: {lo, hi}, condition, condition_certified}`,
/// `witness` `{u, v, ends, kind}`, `certified`, `reason`, `conditions` (each with `kind`,
/// `cable`, `distance`, `argmin`, `witness`, `certified`, `reason`, `boxes`).
pub fn cc_surface_reach_json(c: &CcSurfaceReach) -> Value {
    let validity = if c.valid_on_whole_surface {
        "valid"
    } else if c.undecided() {
        "undecided"
    } else {
        "not_valid"
    };
    let head = json!({
        "cables": c.cables,
        "valid_on_whole_surface": c.valid_on_whole_surface,
        "validity": validity,
        "not_valid": not_valid_json(&c.not_valid),
        "index": c.index.as_ref().map(crate::json::enclosure_json),
        "argmin": c.argmin.as_ref().map(|a| json!({
            "u": range_json(a.u),
            "v": range_json(a.v),
            "condition": crate::json::condition_json(&a.condition),
            "condition_certified": a.condition_certified,
        })),
    });
    carrier_entry(head, c)
}

impl CarrierReach for CcSurfaceReach {
    crate::paths::carrier_reach_fields!();
    fn conditions_json(&self) -> Vec<Value> {
        let at = |k: &cablerank::criteria::SurfaceConditionReach| {
            json!(k
                .argmin
                .map(|(u, v)| json!({"u": range_json(u), "v": range_json(v)})))
        };
        let entry = |k: &cablerank::criteria::SurfaceConditionReach| {
            let (witness, certified) = (witness_json(&k.witness), k.certified);
            crate::json::reach_condition_json(
                &k.condition,
                &k.distance,
                ("argmin", at(k)),
                witness,
                certified,
                &k.reason,
                k.boxes,
            )
        };
        self.conditions.iter().map(entry).collect()
    }
}

/// The document of `cablerank rank --surface ... --json`: `{"robot", "surface":
/// {"description", "u": [u0, u1], "v": [v0, v1]}, "rpy_deg", "max_radius", "tol",
/// "order_certified", "configurations": [..]}` (see [`cc_surface_reach_json`]).
pub fn surface_ranking_json(r: &Ranking<Surface, CcSurfaceReach>) -> Value {
    let surface = r.carrier;
    let (u, v) = surface.ranges();
    let carrier = json!({"description": surface.description(), "u": [u.0, u.1], "v": [v.0, v.1]});
    r.doc(("surface", carrier), cc_surface_reach_json)
}

/// The table of `cablerank rank --surface ...`.
pub fn surface_ranking_table(r: &Ranking<Surface, CcSurfaceReach>) -> String {
    let (robot, surface, ccs) = (r.robot, r.carrier, r.ccs);
    let ((u0, u1), (v0, v1)) = surface.ranges();
    let whole: Vec<&CcSurfaceReach> = ccs.iter().filter(|c| c.valid_on_whole_surface).collect();
    let what = format!(
        "surface {}, u in [{u0}, {u1}], v in [{v0}, {v1}]",
        surface.description()
    );
    let mut out = r.head(&what, "surface", "over", whole.len());
    let mut table = vec![[
        "rank",
        "CC",
        "index on the surface (m)",
        "limiting",
        "reached at (u, v)",
    ]
    .map(String::from)
    .to_vec()];
    crate::paths::tilt_header(r, &mut table[0]);
    for (k, c) in whole.iter().enumerate() {
        let at = c
            .argmin
            .as_ref()
            .map(|a| {
                format!(
                    "({}, {})",
                    shared_digits(a.u.0, a.u.1, UV_DIGITS),
                    shared_digits(a.v.0, a.v.1, UV_DIGITS)
                )
            })
            .unwrap_or_default();
        table.push(ranking_row(k + 1, *c, r.max_radius, at));
    }
    if whole.is_empty() {
        out.push_str("no configuration is proven valid on the whole surface\n");
    } else {
        out.push_str(&crate::text::columns(&table));
        out.push_str(
            "index = min over the surface of the pose index (certified enclosure, digits shared by both bounds); \
`reached at (u, v)`: enclosures of the parameters where the limiting condition is nearest (`?`: another condition may tie).\n",
        );
    }
    let undecided: Vec<&CcSurfaceReach> = ccs.iter().filter(|c| c.undecided()).collect();
    if !undecided.is_empty() {
        out.push_str("undecided (validity on the whole surface not proven either way):\n");
        for c in undecided {
            let _ = writeln!(
                out,
                "  {}  {}",
                crate::text::cables(&c.cables),
                c.reason.clone().unwrap_or_default()
            );
        }
    }
    let not_valid: Vec<&CcSurfaceReach> = ccs.iter().filter(|c| c.not_valid.is_some()).collect();
    if !not_valid.is_empty() {
        out.push_str("not valid on the whole surface (certified; no index):\n");
        for c in not_valid {
            let why = match c.not_valid.as_ref() {
                Some(NotValid::Invalid {
                    u,
                    v,
                    position,
                    cable,
                    condition,
                }) => {
                    let what = match condition {
                        Condition::TensionMax { .. } => "> max",
                        _ if robot.cables()[cable - 1].tau_min > 0.0 => "< min",
                        _ => "< 0",
                    };
                    format!(
                        "tension {cable} {what} at (u, v) = ({u}, {v}), C = ({}, {}, {})",
                        position[0], position[1], position[2]
                    )
                }
                Some(NotValid::Singular { ends }) => format!(
                    "det W_S changes sign between (u, v) = ({}, {}) and ({}, {})",
                    ends[0].0, ends[0].1, ends[1].0, ends[1].1
                ),
                _ => String::new(),
            };
            let _ = writeln!(out, "  {}  {why}", crate::text::cables(&c.cables));
        }
    }
    out
}

/// Run `cablerank rank` with a surface instead of a pose.
pub fn rank_surface_cmd(a: &crate::args::RankArgs, opt: &ReachOptions) -> Result<String, String> {
    if a.plot.is_some() {
        return Err(Error::argument("--plot", "pictures are drawn along a path: give --path with --t or a path shape instead of a surface").to_string());
    }
    if a.shape.t.is_some() {
        return Err(Error::argument(
            "--t",
            "the path parameter range goes with a path: a surface takes --u and --v",
        )
        .to_string());
    }
    let (robot, rotation) = crate::paths::rank_robot(a)?;
    let surface = build_surface(&a.surface)
        .map_err(crate::cli_message)?
        .ok_or_else(|| {
            Error::argument(
                "--surface",
                "give a surface: --surface with --u and --v, --disk or --rectangle",
            )
            .to_string()
        })?;
    let defaults = SurfaceReachOptions::default();
    let sopt = SurfaceReachOptions {
        tol: opt.tol,
        max_radius: opt.max_radius,
        max_boxes: crate::paths::carrier_boxes(a, opt, defaults.max_boxes),
        tilt: a.tilt,
        tilt_options: crate::tilt_options(a, opt),
        ..defaults
    };
    let all = |r: &_, s: &_, q: &_, o: &_| {
        surface_rank(r, s, q, o).map(|k| (k.configurations, k.order_certified))
    };
    let found = rank_one_or_all(a, (&robot, &surface, &rotation, &sopt), surface_reach, all)?;
    let options = (sopt.max_radius, sopt.tol);
    let mut ranking = Ranking::new(&robot, &surface, &rotation, options, (&found.0, found.1));
    ranking.tilt = sopt.tilt;
    Ok(ranking.print(a.common.json, surface_ranking_json, surface_ranking_table))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::values;

    /// The options as the value parsers give them (their problems, without the flag).
    fn args(
        surface: Option<&str>,
        u: Option<&str>,
        v: Option<&str>,
        disk: Option<&str>,
        rectangle: Option<&str>,
    ) -> Result<SurfaceArgs, String> {
        Ok(SurfaceArgs {
            surface: surface.map(String::from),
            u: u.map(values::closed_range).transpose()?,
            v: v.map(values::closed_range).transpose()?,
            disk: disk
                .map(values::finite_numbers::<4>(values::CENTRE_RADIUS))
                .transpose()?,
            rectangle: rectangle.map(values::points).transpose()?,
        })
    }

    #[test]
    fn shapes_and_their_errors() {
        let s = build_surface(&args(None, None, Some("0:pi"), Some("1,0,2,0.4"), None).unwrap())
            .unwrap()
            .unwrap();
        assert_eq!(s.ranges(), ((0.0, 0.4), (0.0, std::f64::consts::PI)));
        let e = |a: SurfaceArgs| crate::cli_message(build_surface(&a).unwrap_err());
        assert!(args(None, None, None, Some("1,0,2"), None)
            .unwrap_err()
            .starts_with("expected cx,cy,cz,r"));
        assert!(
            e(args(None, Some("0:1"), None, Some("1,0,2,0.4"), None).unwrap())
                .starts_with("--u: the range [0, 1] is not within")
        );
        assert!(
            e(args(None, None, None, None, Some("0,0,2; 1,0,2")).unwrap())
                .starts_with("--rectangle: expected three corners")
        );
        assert!(args(Some("u, v, 2"), Some("1:0"), Some("0:1"), None, None)
            .unwrap_err()
            .starts_with("the range \"1:0\" is reversed"));
        assert!(e(args(None, Some("0:1"), None, None, None).unwrap())
            .starts_with("--u: the surface parameter ranges go with"));
        assert!(build_surface(&args(None, None, None, None, None).unwrap())
            .unwrap()
            .is_none());
    }
}
