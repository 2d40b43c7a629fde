//! Human-readable output: a line of context, then a table. Numbers are printed with the
//! significant digits that both ends of their certified enclosure share (so every digit
//! shown is proven); nothing is computed here but the layout.

use cablerank::criteria::{CcReach, Condition, ConditionReach, Enclosure, Ranking};
use cablerank::interval::Interval;
use cablerank::statics::CcTensions;
use cablerank::{Pose, Robot, Status};
use std::fmt::Write as _;

/// Significant digits shown for tensions (N).
const TENSION_DIGITS: usize = 8;
/// Significant digits shown for distances (m), as in the paper's table.
const DISTANCE_DIGITS: usize = 10;

/// `x` rounded to `n >= 1` significant digits, in plain notation for moderate exponents
/// and scientific notation otherwise. Trailing zeros are kept: they are significant.
pub fn sig(x: f64, n: usize) -> String {
    let x = if x == 0.0 { 0.0 } else { x }; // print -0 as 0
    if !x.is_finite() {
        return format!("{x}");
    }
    let s = format!("{:.*e}", n.max(1) - 1, x);
    let (mantissa, exp) = s.split_once('e').expect("`{:e}` output has an exponent");
    let exp: i32 = exp.parse().expect("`{:e}` exponent is an integer");
    let (sign, mantissa) = match mantissa.strip_prefix('-') {
        Some(m) => ("-", m),
        None => ("", mantissa),
    };
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let n = digits.len() as i32;
    if (0..n).contains(&exp) {
        let (int, frac) = digits.split_at(exp as usize + 1);
        if frac.is_empty() {
            format!("{sign}{int}")
        } else {
            format!("{sign}{int}.{frac}")
        }
    } else if (-5..0).contains(&exp) {
        format!("{sign}0.{}{digits}", "0".repeat((-exp - 1) as usize))
    } else {
        format!("{sign}{mantissa}e{exp}")
    }
}

/// `x` with at most 6 significant digits, trailing zeros dropped (for option values).
fn short(x: f64) -> String {
    let s = sig(x, 6);
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
        }
        None if s.contains('.') => s.trim_end_matches('0').trim_end_matches('.').to_string(),
        _ => s,
    }
}

/// `x` with at least `n` significant digits, rounded towards `down` or up: the shortest
/// rounding to nearest that lies on the requested side of `x` (at 17 digits the decimal
/// reads back as `x` exactly, so this ends).
pub fn sig_directed(x: f64, n: usize, down: bool) -> String {
    for k in n..=17 {
        let s = sig(x, k);
        match s.parse::<f64>() {
            Ok(v) if (down && v <= x) || (!down && v >= x) => return s,
            _ => {}
        }
    }
    format!("{x:e}")
}

/// The closed interval `[lo, hi]` shown by the longest rounding (at most `max_digits`
/// significant digits) that both ends share: since rounding is monotone, every point of
/// the interval has that rounding too. When not even 2 digits are shared, `[lo, hi]` with
/// about 4 digits, rounded outward.
pub fn shared_digits(lo: f64, hi: f64, max_digits: usize) -> String {
    for n in (2..=max_digits).rev() {
        let a = sig(lo, n);
        if a == sig(hi, n) {
            return a;
        }
    }
    format!(
        "[{}, {}]",
        sig_directed(lo, 4, true),
        sig_directed(hi, 4, false)
    )
}

fn interval(x: &Interval, digits: usize) -> String {
    shared_digits(x.inf(), x.sup(), digits)
}

/// A distance enclosure; `>= R_max` (or `>= lo`, rounded down to 6 digits) when only the
/// lower bound is proven.
pub fn enclosure(e: &Enclosure, max_radius: f64) -> String {
    match e.hi {
        Some(hi) => shared_digits(e.lo, hi, DISTANCE_DIGITS),
        None if e.lo == max_radius => ">= R_max".to_string(),
        None => format!(">= {}", sig_directed(e.lo, 6, true)),
    }
}

/// Rows of cells laid out in columns two spaces apart (the first row is the header), each
/// line without trailing spaces.
pub fn columns(rows: &[Vec<String>]) -> String {
    let n = rows.iter().map(|r| r.len()).max().unwrap_or(0);
    let width: Vec<usize> = (0..n)
        .map(|k| {
            rows.iter()
                .filter_map(|r| r.get(k))
                .map(|c| c.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for r in rows {
        push_row(&mut out, r, &width);
    }
    out
}

/// One line of a table: the cells two spaces apart, each padded to its column's `width`,
/// without trailing spaces.
fn push_row(out: &mut String, cells: &[String], width: &[usize]) {
    let mut line = String::new();
    for (k, c) in cells.iter().enumerate() {
        if k > 0 {
            line.push_str("  ");
        }
        line.push_str(c);
        line.push_str(&" ".repeat(width[k] - c.chars().count()));
    }
    out.push_str(line.trim_end());
    out.push('\n');
}

/// `, rpy (r, p, y) deg` in a table's title, or nothing at the identity rotation.
pub(crate) fn rpy_suffix(rotation: &cablerank::Rotation) -> String {
    if rotation.is_identity() {
        String::new()
    } else {
        let rpy = rotation.rpy_deg();
        format!(", rpy ({}, {}, {}) deg", rpy[0], rpy[1], rpy[2])
    }
}

/// The line on the order of a ranking along a path or over a surface (only when it ranks two
/// configurations or more).
pub(crate) fn order_line(out: &mut String, ranked: usize, order_certified: bool) {
    if ranked > 1 {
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
}

/// Cable numbers separated by spaces.
pub(crate) fn cables(c: &[usize]) -> String {
    c.iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// The start of a table's title: `robot NAME (N cables)`.
pub fn robot_title(robot: &Robot) -> String {
    format!("robot {} ({} cables)", robot.name(), robot.num_cables())
}

/// The context line common to every command.
fn context(robot: &Robot, pose: &Pose) -> String {
    format!(
        "robot {} ({}), pose {}",
        robot.name(),
        plural(robot.num_cables(), "cable", "cables"),
        pose
    )
}

/// A table: left-aligned columns separated by two spaces, without trailing blanks. The
/// column widths come from the body; a header cell followed by empty header cells spans
/// those columns.
fn layout(header: &[String], rows: &[Vec<String>]) -> String {
    let ncol = rows
        .iter()
        .map(|r| r.len())
        .chain([header.len()])
        .max()
        .unwrap_or(0);
    let mut width = vec![0; ncol];
    for r in rows {
        for (k, c) in r.iter().enumerate() {
            width[k] = width[k].max(c.chars().count());
        }
    }
    for (k, c) in header.iter().enumerate() {
        if header.get(k + 1).map_or(true, |n| !n.is_empty()) {
            width[k] = width[k].max(c.chars().count());
        }
    }
    let mut out = String::new();
    let mut line = String::new();
    let mut start = 0;
    for (k, c) in header.iter().enumerate() {
        if !c.is_empty() {
            let at = if line.is_empty() {
                start
            } else {
                start.max(line.chars().count() + 2)
            };
            line.push_str(&" ".repeat(at - line.chars().count()));
            line.push_str(c);
        }
        start += width[k] + 2;
    }
    out.push_str(line.trim_end());
    out.push('\n');
    for r in rows {
        push_row(&mut out, r, &width);
    }
    out
}

/// The table of ranked CCs `v` under `head` (by [`layout`]): the rank, the CC, then the other
/// cells of each (`cells` gives its cables and those cells).
fn ranked_layout<T>(
    head: &[&str],
    v: &[T],
    cells: impl Fn(&T) -> (&[usize], Vec<String>),
) -> String {
    let head: Vec<String> = head.iter().map(|h| h.to_string()).collect();
    let rows: Vec<Vec<String>> = v
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let (cc, rest) = cells(t);
            [vec![(k + 1).to_string(), cables(cc)], rest].concat()
        })
        .collect();
    layout(&head, &rows)
}

/// The table of `cablerank ccs`. `shown` are the configurations to list (all of them, or
/// only the valid ones); `all` is every configuration, for the counts.
pub fn ccs_table(robot: &Robot, pose: &Pose, all: &[CcTensions], shown: &[&CcTensions]) -> String {
    let count = |s: Status| all.iter().filter(|c| c.status == s).count();
    let (nv, ni, nu) = (
        count(Status::Valid),
        count(Status::Invalid),
        count(Status::Undecided),
    );
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} of 6 cables: {} valid, {} invalid, {} undecided{}",
        context(robot, pose),
        plural(all.len(), "cable configuration", "cable configurations"),
        nv,
        ni,
        nu,
        if shown.len() < all.len() {
            format!(" (showing {})", shown.len())
        } else {
            String::new()
        }
    );
    if !robot.unlimited() {
        out.push_str(&tension_limits_line(robot));
    }
    if nv == 0 {
        out.push_str("no configuration is proven valid at this pose\n");
    }
    if shown.is_empty() {
        return out;
    }
    let mut head = vec!["cables".to_string(), "status".to_string()];
    head.extend((1..=6).map(|k| {
        if k == 1 {
            "tensions (N), cable:tension".to_string()
        } else {
            String::new()
        }
    }));
    head.push("reason".into());
    let mut rows = Vec::new();
    for cc in shown {
        let mut row = vec![cables(&cc.cables), cc.status.as_str().to_string()];
        match &cc.tensions {
            Some(t) => row.extend(
                cc.cables
                    .iter()
                    .zip(t)
                    .map(|(c, x)| format!("{c}:{}", interval(x, TENSION_DIGITS))),
            ),
            None => {
                row.push("(not proven regular: no tensions)".into());
                row.extend((1..6).map(|_| String::new()));
            }
        }
        row.push(cc.reason.clone().unwrap_or_default());
        rows.push(row);
    }
    out.push_str(&layout(&head, &rows));
    if nu > 0 {
        out.push_str("undecided: a sign could not be proven at this precision (see the reason); such a CC is neither valid nor invalid\n");
    }
    out
}

/// The table of `rank --tilt THETA` and `rank --rotation-index`.
pub fn tilt_table(
    robot: &Robot,
    pose: &Pose,
    tilt: Option<(f64, &[cablerank::criteria::TiltReach])>,
    rot: Option<&[cablerank::criteria::RotationIndex]>,
    max_radius: f64,
) -> String {
    let mut out = String::new();
    if let Some((theta, v)) = tilt {
        let _ = writeln!(
            out,
            "{}: tilt-tolerant index r(theta), theta = {} rad ({} deg): valid at every position within r and every orientation within theta",
            context(robot, pose),
            short(theta),
            short(theta.to_degrees())
        );
        if !robot.unlimited() {
            out.push_str(&tension_limits_line(robot));
        }
        if v.is_empty() {
            out.push_str("no configuration is proven valid at this pose\n");
        }
        let head = [
            "rank",
            "CC",
            "r(theta) (m)",
            "limiting (at orientation angle)",
            "",
        ];
        out.push_str(&ranked_layout(&head, v, |t| {
            let limiting = t.witness.as_ref().map(|w| {
                let c = crate::paths::cond_name(&w.condition);
                format!("{c} ({} rad)", sig_directed(w.angle, 4, false))
            });
            let why = if t.certified {
                String::new()
            } else {
                format!("not certified: {}", t.reason.as_deref().unwrap_or(""))
            };
            let index = enclosure(&t.index, max_radius);
            (&t.cables, vec![index, limiting.unwrap_or_default(), why])
        }));
    }
    if let Some(v) = rot {
        let _ = writeln!(
            out,
            "{}: rotation index: the largest tilt (rad) for which the CC stays valid at this position",
            context(robot, pose)
        );
        if v.is_empty() {
            out.push_str("no configuration is proven valid at this pose\n");
        }
        let head = ["rank", "CC", "rotation index (rad)", "(deg)", "limited by"];
        out.push_str(&ranked_layout(&head, v, |r| {
            let index = match r.index.hi {
                Some(h) => shared_digits(r.index.lo, h, 7),
                None => format!(">= {}", sig_directed(r.index.lo, 6, true)),
            };
            let by = r.witness.as_ref().map(|w| w.reason.clone());
            let by = by.or_else(|| r.reason.clone()).unwrap_or_default();
            (&r.cables, vec![index, short(r.index.lo.to_degrees()), by])
        }));
    }
    out
}

/// `tension limits (N): ...` for a robot with limits: one range when every cable has the
/// same, else one per cable.
pub fn tension_limits_line(robot: &Robot) -> String {
    let l = robot.tension_limits();
    let one = |(lo, hi): (f64, f64)| {
        if hi == f64::INFINITY {
            format!(">= {}", short(lo))
        } else {
            format!("[{}, {}]", short(lo), short(hi))
        }
    };
    if l.iter().all(|x| *x == l[0]) {
        format!("tension limits (N): {} for every cable\n", one(l[0]))
    } else {
        let per: Vec<String> = l
            .iter()
            .enumerate()
            .map(|(i, x)| format!("{}:{}", i + 1, one(*x)))
            .collect();
        format!("tension limits (N): {}\n", per.join(" "))
    }
}

pub(crate) fn condition_cell(c: &ConditionReach, max_radius: f64) -> String {
    let value = enclosure(&c.distance, max_radius);
    let mark = if c.certified { "" } else { "*" };
    match c.condition {
        Condition::Tension { cable } => format!("{value} ({cable}){mark}"),
        Condition::TensionMax { cable } => format!("{value} ({cable} max){mark}"),
        Condition::Singularity => format!("{value}{mark}"),
    }
}

pub(crate) fn index_cell(cc: &CcReach, max_radius: f64) -> String {
    let value = enclosure(&cc.index, max_radius);
    match cc.limiting {
        Some(Condition::Tension { cable }) => format!("{value} ({cable})"),
        Some(Condition::TensionMax { cable }) => format!("{value} ({cable} max)"),
        Some(Condition::Singularity) => format!("{value} (d)"),
        None => value,
    }
}

/// The table of `cablerank rank`, like the paper's: per valid CC, `r_i (i)` for each
/// cable, `r_d`, and the index with its limiting condition; best first.
pub fn ranking_table(robot: &Robot, ranking: &Ranking) -> String {
    let valid: Vec<&CcReach> = ranking
        .configurations
        .iter()
        .filter(|c| c.status == Status::Valid)
        .collect();
    let undecided: Vec<&CcReach> = ranking
        .configurations
        .iter()
        .filter(|c| c.status != Status::Valid)
        .collect();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: criterion 1 with R_max = {} m, tol = {:e} m: {} ranked by decreasing index (invalid ones left out), {}",
        context(robot, &ranking.pose),
        short(ranking.max_radius),
        ranking.tol,
        plural(valid.len(), "valid configuration", "valid configurations"),
        plural(undecided.len(), "undecided", "undecided"),
    );
    if valid.is_empty() {
        out.push_str("no configuration is proven valid at this pose\n");
    } else {
        let _ = writeln!(
            out,
            "order: {}",
            if ranking.order_certified {
                "certified (consecutive index enclosures are disjoint)"
            } else if valid.len() == 1 {
                "a single valid configuration"
            } else {
                "NOT certified: some consecutive index enclosures overlap (their order is undecided)"
            }
        );
        let ntens = valid
            .iter()
            .map(|c| {
                c.conditions
                    .iter()
                    .filter(|k| {
                        matches!(
                            k.condition,
                            Condition::Tension { .. } | Condition::TensionMax { .. }
                        )
                    })
                    .count()
            })
            .max()
            .unwrap_or(0);
        let mut head = vec!["rank".to_string(), "CC".to_string()];
        head.extend((0..ntens).map(|k| {
            if k == 0 {
                "r_i (cable i)".to_string()
            } else {
                String::new()
            }
        }));
        head.push("r_d".into());
        head.push("index (limiting)".into());
        head.push(String::new());
        let mut rows = Vec::new();
        for (k, cc) in valid.iter().enumerate() {
            let mut row = vec![(k + 1).to_string(), cables(&cc.cables)];
            let tens: Vec<String> = cc
                .conditions
                .iter()
                .filter(|c| {
                    matches!(
                        c.condition,
                        Condition::Tension { .. } | Condition::TensionMax { .. }
                    )
                })
                .map(|c| condition_cell(c, ranking.max_radius))
                .collect();
            let nt = tens.len();
            row.extend(tens);
            row.extend((nt..ntens).map(|_| String::new()));
            row.push(
                cc.conditions
                    .iter()
                    .find(|c| c.condition == Condition::Singularity)
                    .map(|c| condition_cell(c, ranking.max_radius))
                    .unwrap_or_default(),
            );
            row.push(index_cell(cc, ranking.max_radius));
            row.push(if cc.certified {
                String::new()
            } else {
                format!(
                    "not certified: {}",
                    cc.reason
                        .as_deref()
                        .unwrap_or("some distance did not reach the tolerance")
                )
            });
            rows.push(row);
        }
        out.push_str(&layout(&head, &rows));
        if !robot.unlimited() {
            out.push_str(&tension_limits_line(robot));
        }
        out.push_str(if robot.unlimited() {
            "r_i: distance (m) to where the tension of cable i vanishes; "
        } else {
            "r_i: distance (m) to where the tension of cable i reaches its minimum, `(i max)` its maximum; "
        });
        out.push_str(
            "r_d: to the singularity; (d): limited by r_d.\n\
             Digits shown are shared by both ends of the certified enclosure; `>= R_max`: no zero within R_max; \
             `*` marks a distance not certified to the tolerance. --json gives the bounds and witnesses.\n",
        );
    }
    if !undecided.is_empty() {
        out.push_str(
            "undecided configurations (status could not be proven; no distances computed):\n",
        );
        for cc in &undecided {
            let _ = writeln!(
                out,
                "  {}  {}: {}",
                cables(&cc.cables),
                cc.status.as_str(),
                cc.reason.as_deref().unwrap_or("no reason given")
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sig_formats() {
        assert_eq!(sig(0.7595632739123, 10), "0.7595632739");
        assert_eq!(sig(3.0, 4), "3.000");
        assert_eq!(sig(-12.345, 3), "-12.3");
        assert_eq!(sig(0.000123456, 3), "0.000123");
        assert_eq!(sig(1.5e-9, 2), "1.5e-9");
        assert_eq!(sig(123456.0, 3), "1.23e5");
        assert_eq!(sig(-0.0, 3), "0.00");
        assert_eq!(short(1.0), "1");
        assert_eq!(short(18.098812345), "18.0988");
    }

    #[test]
    fn shared_digits_are_common_to_both_ends() {
        assert_eq!(
            shared_digits(0.75956327391, 0.75956327394, 10),
            "0.7595632739"
        );
        assert_eq!(shared_digits(0.7599999999, 0.7600000001, 10), "0.760000000");
        assert_eq!(shared_digits(-1e-12, 1e-12, 8), "[-1.000e-12, 1.000e-12]");
        assert_eq!(shared_digits(2.0, 2.0, 8), "2.0000000");
        // Outward rounding of the ends of a wide enclosure.
        assert_eq!(
            shared_digits(-0.0, 0.7600999423586664, 10),
            "[0.000, 0.7601]"
        );
        assert_eq!(shared_digits(0.75996, 0.9, 10), "[0.75996, 0.9000]");
        assert_eq!(shared_digits(0.1, 0.76004, 10), "[0.1000, 0.76004]");
    }
}
