//! The section of the report along a path: the validity intervals, criterion 1 along the
//! path (with the picture), and the CC schedule. Every number comes from the core.

use super::html::{bounds, enc, num, rpy_text, table};
use super::{Report, Section};
use crate::paths::{cond_name, interval_cells, reached_at};
use crate::svg::{esc, inline};
use crate::text::{cables, enclosure, sig_directed};
use cablerank::criteria::{plan, PlanOptions};
use cablerank::Error;
use std::fmt::Write as _;

pub(super) fn path_section(r: &Report) -> Result<Option<Section>, Error> {
    let (Some(path), Some(ranking)) = (r.path, &r.path_ranking) else {
        return Ok(None);
    };
    let rotation = r.pose.rotation;
    let (t0, t1) = path.range();
    let mut h = format!(
        "<p>Path {}, t in [{t0}, {t1}], orientation {} (constant). For every CC, the maximal parameter intervals on which it is valid (each end a certified enclosure of where a determinant changes sign); for the CCs valid on the whole path, the index on the path (criterion 1: the minimum over the path of the pose index), where it is reached and by which condition.</p>\n",
        esc(path.description()),
        rpy_text(&rotation)
    );
    match crate::paths::rank_path_svg(
        r.robot,
        path,
        &rotation,
        ranking.max_radius,
        &ranking.configurations,
    ) {
        Ok(svg) => {
            let _ = writeln!(h, "<figure>{}</figure>", inline(&svg));
        }
        Err(e) => {
            let _ = writeln!(
                h,
                "<p><b>The picture could not be drawn:</b> {}</p>",
                esc(&e)
            );
        }
    }
    let whole: Vec<_> = ranking
        .configurations
        .iter()
        .filter(|c| c.valid_on_whole_path)
        .collect();
    h.push_str("<h3>Criterion 1 along the path</h3>\n");
    if whole.is_empty() {
        h.push_str("<p>No configuration is valid on the whole path.</p>\n");
    } else {
        let rows: Vec<Vec<String>> = whole
            .iter()
            .enumerate()
            .map(|(n, c)| {
                let idx = c
                    .index
                    .map(|e| {
                        format!(
                            "{}<br><span class=\"bounds\">{}</span>",
                            esc(&enclosure(&e, ranking.max_radius)),
                            bounds(e.lo, e.hi)
                        )
                    })
                    .unwrap_or_default();
                let (cond, at) = match &c.argmin {
                    Some(a) => (
                        format!(
                            "{}{}",
                            cond_name(&a.condition),
                            if a.condition_certified {
                                ""
                            } else {
                                " (another may tie)"
                            }
                        ),
                        enc(a.t_lo, a.t_hi, 10),
                    ),
                    None => (String::new(), String::new()),
                };
                vec![
                    (n + 1).to_string(),
                    num(cables(&c.cables)),
                    num(idx),
                    cond,
                    num(at),
                    if c.certified {
                        "yes".into()
                    } else {
                        format!("no: {}", esc(c.reason.as_deref().unwrap_or("")))
                    },
                ]
            })
            .collect();
        h.push_str(&table(
            &[
                "rank",
                "CC",
                "index on the path (m)",
                "limiting",
                "reached at t",
                "certified",
            ],
            &rows,
            &[],
        ));
        let _ = writeln!(
            h,
            "<p class=\"note\">Order {}.</p>",
            if whole.len() < 2 || ranking.order_certified {
                "certified"
            } else {
                "not certified (overlapping enclosures)"
            }
        );
    }
    let partial: Vec<_> = ranking
        .configurations
        .iter()
        .filter(|c| !c.valid_on_whole_path && !c.intervals.is_empty())
        .collect();
    if !partial.is_empty() {
        h.push_str("<h3>Valid on part of the path (validity intervals in t)</h3>\n");
        let rows: Vec<Vec<String>> = partial
            .iter()
            .map(|c| {
                let iv = interval_cells(&c.intervals, (t0, t1), ranking.tol);
                vec![num(cables(&c.cables)), num(esc(&iv.join("  ")))]
            })
            .collect();
        h.push_str(&table(&["CC", "valid for t in"], &rows, &[]));
        h.push_str("<p class=\"note\">An end shows the digits shared by both bounds of its enclosure; (i): the tension of cable i changes sign there, (d): det W_S; <code>?</code>: an undecided stretch, <code>*</code>: an enclosure wider than the tolerance.</p>\n");
    }
    let nowhere = ranking
        .configurations
        .iter()
        .filter(|c| c.intervals.is_empty() && !c.undecided)
        .count();
    let _ = writeln!(
        h,
        "<p>{nowhere} configurations are valid nowhere on the path.</p>"
    );
    let open = ranking
        .configurations
        .iter()
        .filter(|c| c.intervals.is_empty() && c.undecided)
        .count();
    if open > 0 {
        let _ = writeln!(
            h,
            "<p>{open} configurations are undecided: no valid stretch is proven, but stretches of the path are left undecided.</p>"
        );
    }
    h.push_str("<h3>CC schedule</h3>\n");
    let popt = PlanOptions::default();
    match plan(r.robot, path, &rotation, &popt) {
        Ok(p) => {
            let _ = writeln!(
                h,
                "<p>{} portions, each with one CC valid on all of it, chosen on a grid of {} steps to maximise the smallest index along the way (ties within {:e} m: fewest switches); each portion is then certified. Smallest index along the way: <b>{}</b> m{}. The cables outside a portion's CC are commanded to their certified largest length on the portion + {} m so that they stay slack.</p>",
                p.portions.len(),
                p.options.grid,
                p.options.tie_tol,
                bounds(p.index.lo, p.index.hi),
                if p.certified { "" } else { " (not certified)" },
                p.options.slack_margin
            );
            let rows: Vec<Vec<String>> = p
                .portions
                .iter()
                .map(|q| {
                    let idx = q
                        .reach
                        .index
                        .map(|e| bounds(e.lo, e.hi))
                        .unwrap_or_else(|| "not valid on the whole portion".into());
                    let at = reached_at(q, |lo, hi| enc(lo, hi, 10)).unwrap_or_default();
                    let slack: Vec<String> = q
                        .slack
                        .iter()
                        .map(|s| format!("{}: {}", s.cable, sig_directed(s.command, 7, false)))
                        .collect();
                    vec![
                        num(format!("[{}, {}]", q.t.0, q.t.1)),
                        num(cables(&q.cables)),
                        num(idx),
                        num(at),
                        num(slack.join("; ")),
                    ]
                })
                .collect();
            h.push_str(&table(
                &[
                    "t",
                    "CC",
                    "index (m)",
                    "reached at",
                    "commanded lengths of the slack cables (m)",
                ],
                &rows,
                &[],
            ));
        }
        Err(e) => {
            let _ = writeln!(
                h,
                "<p><b>No schedule:</b> {}</p>",
                esc(&crate::cli_message(e))
            );
        }
    }
    Ok(Some(Section {
        id: "path",
        title: "Along the path".into(),
        html: h,
    }))
}
