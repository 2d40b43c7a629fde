//! The sections of the report at a pose: the robot (with its top view), the cable
//! configurations, criterion 1 (the ranking), criterion 2 (sub-configurations) and
//! criterion 3 (uncertainty). Every number comes from the core.

use super::html::{badge, best_cc, bounds, enc, num, point, rpy_text, table, witness_text};
use super::{Report, Section};
use crate::svg::{esc, inline, robot_top_svg};
use crate::text::{cables, condition_cell, index_cell, sig};
use cablerank::criteria::{subcc_all, uncertain, Condition, SubsetResult};
use cablerank::statics::pose_geometry;
use cablerank::{Error, Status};
use std::fmt::Write as _;

pub(super) fn robot_section(r: &Report) -> Result<Option<Section>, Error> {
    let robot = r.robot;
    let g = pose_geometry(robot, &r.pose)?;
    let mut h = String::new();
    let com = robot.center_of_mass();
    let _ = writeln!(
        h,
        "<dl class=\"summary\"><dt>name</dt><dd>{}</dd><dt>file</dt><dd>{}</dd><dt>cables</dt><dd>{}</dd><dt>platform mass</dt><dd>{} kg</dd><dt>centre of mass G</dt><dd>{} m (platform frame)</dd><dt>gravity</dt><dd>{} m/s<sup>2</sup></dd><dt>pose</dt><dd>C at {} m, {}</dd><dt>search radius R_max</dt><dd>{} m (criterion 1; the diagonal of the anchors' bounding box unless given)</dd></dl>",
        esc(robot.name()),
        esc(r.source.unwrap_or("(given in memory)")),
        robot.num_cables(),
        robot.mass(),
        point(&com),
        robot.gravity(),
        point(&r.pose.position),
        rpy_text(&r.pose.rotation),
        sig(r.ranking.max_radius, 10)
    );
    if !robot.unlimited() {
        let line = crate::text::tension_limits_line(robot);
        let _ = writeln!(
            h,
            "<p><b>{}</b>: a CC is valid only where every tension is proven within them (every criterion below honours them).</p>",
            esc(line.trim_end())
        );
    }
    let rows: Vec<Vec<String>> = robot
        .cables()
        .iter()
        .enumerate()
        .map(|(i, c)| {
            vec![
                (i + 1).to_string(),
                esc(c.name.as_deref().unwrap_or("")),
                num(point(&c.anchor)),
                num(point(&c.attachment)),
                num(enc(g.rho[i].inf(), g.rho[i].sup(), 10)),
            ]
        })
        .collect();
    h.push_str(&table(
        &[
            "cable",
            "name",
            "anchor A_i (world frame, m)",
            "attachment B_i (platform frame, m)",
            "length at the pose (m)",
        ],
        &rows,
        &[],
    ));
    let best = best_cc(r).unwrap_or_default();
    let title = if best.is_empty() {
        format!("top view at {}: no CC proven valid", r.pose)
    } else {
        format!("top view at {}: best CC by criterion 1 taut", r.pose)
    };
    let svg = robot_top_svg(robot, &r.pose, &best, &title);
    let _ = writeln!(h, "<figure>{}</figure>", inline(&svg));
    let _ = writeln!(h, "<p class=\"note\">The lengths are certified enclosures. The picture is drawn in floating point (world attachment points c + R B_i).</p>");
    Ok(Some(Section {
        id: "robot",
        title: "Robot".into(),
        html: h,
    }))
}

pub(super) fn ccs_section(r: &Report) -> Result<Option<Section>, Error> {
    let count = |s: Status| r.ccs.iter().filter(|c| c.status == s).count();
    let mut h = format!(
        "<p>{} cable configurations of 6 cables at {}: <b>{} valid</b>, {} invalid, {} undecided. A CC is valid when its wrench matrix is proven regular and every tension proven positive, invalid when a tension is proven negative, undecided when a sign cannot be proven (the reason is given).</p>\n",
        r.ccs.len(),
        r.pose,
        count(Status::Valid),
        count(Status::Invalid),
        count(Status::Undecided)
    );
    let mut rows = Vec::new();
    let mut class = Vec::new();
    for c in &r.ccs {
        let mut row = vec![num(cables(&c.cables)), badge(c.status.as_str())];
        match &c.tensions {
            Some(t) => row.extend(
                c.cables
                    .iter()
                    .zip(t)
                    .map(|(k, x)| num(format!("{k}: {}", enc(x.inf(), x.sup(), 8)))),
            ),
            None => row.extend((0..6).map(|k| {
                if k == 0 {
                    "not proven regular: no tensions".to_string()
                } else {
                    String::new()
                }
            })),
        }
        row.push(esc(c.reason.as_deref().unwrap_or("")));
        rows.push(row);
        class.push(if c.status == Status::Valid {
            "valid"
        } else {
            ""
        });
    }
    let head = ["CC", "status", "tension (N)", "", "", "", "", "", "reason"];
    h.push_str(&table(&head, &rows, &class));
    Ok(Some(Section {
        id: "ccs",
        title: "Cable configurations at the pose".into(),
        html: h,
    }))
}

pub(super) fn criterion1_section(r: &Report) -> Result<Option<Section>, Error> {
    let k = &r.ranking;
    let valid: Vec<_> = k
        .configurations
        .iter()
        .filter(|c| c.status == Status::Valid)
        .collect();
    let mut h = format!(
        "<p>For each valid CC, r_i is the certified distance (m) from the pose to where the tension of cable i vanishes and r_d to the singularity set, at constant orientation; the index min(r_d, r_i) is the radius of the largest ball in which the CC stays valid. Search radius R_max = {} m, enclosures of width at most {:e} m. CCs by decreasing index; the order is <b>{}</b>.</p>\n",
        sig(k.max_radius, 10),
        k.tol,
        if valid.len() < 2 { "trivially certified" } else if k.order_certified { "certified (consecutive index enclosures are disjoint)" } else { "not certified (some consecutive index enclosures overlap)" }
    );
    if valid.is_empty() {
        h.push_str("<p><b>No configuration is proven valid at this pose.</b></p>\n");
    } else {
        let mut rows = Vec::new();
        for (n, c) in valid.iter().enumerate() {
            let mut row = vec![num(format!("{}. {}", n + 1, cables(&c.cables)))];
            let tens: Vec<String> = c
                .conditions
                .iter()
                .filter(|d| matches!(d.condition, Condition::Tension { .. }))
                .map(|d| num(esc(&condition_cell(d, k.max_radius))))
                .collect();
            row.extend(tens);
            row.push(num(c
                .conditions
                .iter()
                .find(|d| d.condition == Condition::Singularity)
                .map(|d| esc(&condition_cell(d, k.max_radius)))
                .unwrap_or_default()));
            let not_certified = if c.certified {
                String::new()
            } else {
                format!(
                    "<br>not certified: {}",
                    esc(c
                        .reason
                        .as_deref()
                        .unwrap_or("a distance did not reach the tolerance"))
                )
            };
            row.push(num(format!(
                "<b>{}</b><br><span class=\"bounds\">{}</span>{not_certified}",
                esc(&index_cell(c, k.max_radius)),
                bounds(c.index.lo, c.index.hi)
            )));
            rows.push(row);
        }
        h.push_str(&table(
            &[
                "rank. CC",
                "r_i (cable i)",
                "",
                "",
                "",
                "",
                "",
                "r_d",
                "index (limiting)",
            ],
            &rows,
            &[],
        ));
        h.push_str("<p class=\"note\">Digits shown are shared by both ends of the certified enclosure (hover for the exact bounds); the index is also given as bounds rounded outward; (i): cable i, (d): the singularity; <code>&gt;= R_max</code>: no zero within R_max; <code>*</code>: a distance not certified to the tolerance.</p>\n");
        h.push_str("<h3>Witnesses of the upper bounds</h3>\n");
        let mut rows = Vec::new();
        for c in &valid {
            for d in &c.conditions {
                let what = match d.condition {
                    Condition::Tension { cable } => format!("tension {cable}"),
                    Condition::TensionMax { cable } => format!("tension {cable} max"),
                    Condition::Singularity => "det W_S".into(),
                    #[allow(unreachable_patterns)]
                    _ => "other".into(),
                };
                let limiting = c.limiting.as_ref() == Some(&d.condition);
                rows.push(vec![
                    num(cables(&c.cables)),
                    if limiting {
                        format!("<b>{what}</b> (limiting)")
                    } else {
                        what
                    },
                    num(bounds(d.distance.lo, d.distance.hi)),
                    if d.certified {
                        "yes".into()
                    } else {
                        format!("no: {}", esc(d.reason.as_deref().unwrap_or("")))
                    },
                    esc(&witness_text(&d.witness)),
                ]);
            }
        }
        h.push_str(&table(
            &[
                "CC",
                "condition",
                "distance (m)",
                "certified",
                "witness (world frame, m)",
            ],
            &rows,
            &[],
        ));
        h.push_str("<p class=\"note\">A sign-change witness: the determinant has proven opposite signs at the two points, both within the upper bound of the pose; a Krawczyk box: a zero is proven inside.</p>\n");
    }
    let undecided: Vec<_> = k
        .configurations
        .iter()
        .filter(|c| c.status != Status::Valid)
        .collect();
    if !undecided.is_empty() {
        h.push_str("<h3>Undecided configurations</h3>\n<ul>\n");
        for c in undecided {
            let _ = writeln!(
                h,
                "<li>CC {}: {}: {}</li>",
                cables(&c.cables),
                c.status.as_str(),
                esc(c.reason.as_deref().unwrap_or("no reason given"))
            );
        }
        h.push_str("</ul>\n");
    }
    Ok(Some(Section {
        id: "criterion1",
        title: "Criterion 1: distance to losing the CC".into(),
        html: h,
    }))
}

pub(super) fn criterion2_section(r: &Report) -> Result<Option<Section>, Error> {
    let o = &r.subcc;
    let report = subcc_all(r.robot, &r.pose, o)?;
    let mut h = format!(
        "<p>With the 6 cable lengths of each valid CC fixed at the pose, is there a pose within {} m and {} rad where a proper subset of its cables (62 subsets) holds the platform with non-negative tensions (within the cables' tension limits when the robot has some), the other cables slack? Each subset is certified without solution, has a solution proven by the Krawczyk test, or is undecided. A CC is <b>safe</b> when no subset has a solution.</p>\n",
        o.radius, o.max_rotation
    );
    if report.configurations.is_empty() {
        h.push_str(
            "<p><b>No configuration is proven valid at this pose: nothing to analyse.</b></p>\n",
        );
    }
    let mut rows = Vec::new();
    let mut details = String::new();
    for c in &report.configurations {
        let count = |x: SubsetResult| c.subsets.iter().filter(|s| s.result == x).count();
        rows.push(vec![
            num(cables(&c.cables)),
            badge(c.verdict.as_str()),
            count(SubsetResult::NoSolution).to_string(),
            count(SubsetResult::Solution).to_string(),
            count(SubsetResult::Undecided).to_string(),
            format!("{:.2}", c.seconds),
        ]);
        for s in &c.subsets {
            for x in &s.solutions {
                let pos: Vec<String> = x
                    .position
                    .iter()
                    .map(|v| enc(v.inf(), v.sup(), 8))
                    .collect();
                let tens: Vec<String> = s
                    .cables
                    .iter()
                    .zip(&x.tensions)
                    .map(|(k, t)| format!("{k}: {}", enc(t.inf(), t.sup(), 6)))
                    .collect();
                let _ = writeln!(
                    details,
                    "<li>CC {}: cables {} hold the platform at ({}) m, {} m and {} rad from the pose, tensions {} N</li>",
                    cables(&c.cables),
                    cables(&s.cables),
                    pos.join(", "),
                    enc(x.distance.inf(), x.distance.sup(), 6),
                    enc(x.angle.inf(), x.angle.sup(), 6),
                    tens.join(", ")
                );
            }
            if s.result == SubsetResult::Undecided {
                let why = s
                    .undecided
                    .first()
                    .map(|u| u.reason.as_str())
                    .unwrap_or("no reason given");
                let _ = writeln!(
                    details,
                    "<li>CC {}: cables {} undecided ({} boxes left): {}</li>",
                    cables(&c.cables),
                    cables(&s.cables),
                    s.undecided.len(),
                    esc(why)
                );
            }
        }
    }
    if !rows.is_empty() {
        h.push_str(&table(
            &[
                "CC",
                "verdict",
                "subsets without solution",
                "with a solution",
                "undecided",
                "time (s)",
            ],
            &rows,
            &[],
        ));
    }
    if !details.is_empty() {
        let _ = writeln!(
            h,
            "<h3>Solutions and undecided subsets</h3>\n<ul>\n{details}</ul>"
        );
    }
    Ok(Some(Section {
        id: "criterion2",
        title: "Criterion 2: no nearby configuration with fewer cables".into(),
        html: h,
    }))
}

pub(super) fn criterion3_section(r: &Report) -> Result<Option<Section>, Error> {
    let o = &r.uncertain;
    let b = &o.bounds;
    let mut h = format!(
        "<p>With the anchors within {} m, the attachments within {} m (per coordinate) and the cable lengths within {} m of the nominal model, is every tension of the CC positive (within the cables' tension limits when the robot has some) at the real pose (the forward-kinematics solution within {} m of the pose)? <b>robust</b>: proven; <b>not_robust</b>: a certified witness (a model within the bounds whose real pose has a tension proven negative, or outside its limits); <b>undecided</b>: neither, with the reason. As <code>cablerank uncertain</code>.</p>\n",
        b.anchor, b.attachment, b.length, o.ball
    );
    let valid: Vec<&Vec<usize>> = r
        .ranking
        .configurations
        .iter()
        .filter(|c| c.status == Status::Valid)
        .map(|c| &c.cables)
        .collect();
    if valid.is_empty() {
        h.push_str(
            "<p><b>No configuration is proven valid at this pose: nothing to analyse.</b></p>\n",
        );
    }
    let mut rows = Vec::new();
    for cc in valid {
        let started = std::time::Instant::now();
        let c = uncertain(r.robot, &r.pose, cc, o)?;
        let tens = match &c.tensions {
            Some(t) => c
                .cables
                .iter()
                .zip(t)
                .map(|(k, x)| format!("{k}: {}", enc(x.inf(), x.sup(), 4)))
                .collect::<Vec<_>>()
                .join("<br>"),
            None => "-".into(),
        };
        let what = match (&c.witness, &c.reason) {
            (Some(w), _) => {
                let k = c.cables.iter().position(|&x| x == w.cable).unwrap_or(0);
                format!(
                    "cable {}: tension {} N at the real position ({}) m",
                    w.cable,
                    enc(w.tensions[k].inf(), w.tensions[k].sup(), 6),
                    w.position
                        .iter()
                        .map(|x| format!("{:.4}", x.mid()))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
            (None, Some(reason)) => esc(reason),
            (None, None) => String::new(),
        };
        rows.push(vec![
            num(cables(&c.cables)),
            badge(c.verdict.as_str()),
            num(tens),
            if c.unique_in_ball {
                "proven".into()
            } else {
                "not proven".into()
            },
            what,
            format!("{:.2}", started.elapsed().as_secs_f64()),
        ]);
    }
    if !rows.is_empty() {
        h.push_str(&table(
            &[
                "CC",
                "verdict",
                "tensions over the bounds (N)",
                "FK unique in the ball",
                "witness or note",
                "time (s)",
            ],
            &rows,
            &[],
        ));
    }
    Ok(Some(Section {
        id: "criterion3",
        title: "Criterion 3: validity under bounded uncertainty".into(),
        html: h,
    }))
}
