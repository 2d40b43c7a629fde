//! `cablerank report`: one self-contained HTML page (inline CSS and SVG, no script, no
//! external resource) with the robot, the tables of every criterion available at a pose,
//! and the pictures; with a path, the validity intervals, criterion 1 along the path and a
//! CC schedule.
//!
//! Holds no mathematics: every number comes from the core (`configurations`, `rank`,
//! `subcc_all`, `path_rank`, `plan`, `pose_geometry`) and is only formatted here, with
//! the conventions of the tables ([`crate::text`]): a certified number is shown by the
//! digits both ends of its enclosure share, with the exact bounds in the cell's tooltip,
//! and indices also as explicit outward-rounded bounds `[lo, hi]`.
//!
//! The page is a list of sections ([`SECTIONS`]), each built by one function from the
//! [`Report`] (the inputs and the results shared by several sections). A new criterion is
//! one more function in that list.

use crate::args::PoseArgs;
use crate::paths::{build_path, cond_name, end_cell, PathArgs};
use crate::svg::{esc, inline, robot_top_svg};
use crate::text::{
    cables, condition_cell, enclosure, index_cell, shared_digits, sig, sig_directed,
};
use crate::Query;
use cablerank::criteria::{path_rank, plan, PathReachOptions, PlanOptions};
use cablerank::criteria::{
    rank, subcc_all, uncertain, Condition, Ranking, ReachOptions, SubccOptions, SubsetResult,
    UncertainOptions, Witness,
};
use cablerank::path::Path;
use cablerank::statics::{pose_geometry, CcTensions};
use cablerank::{configurations, Error, Pose, Robot, Rotation, Status};
use clap::Args;
use std::fmt::Write as _;

/// Options of `cablerank report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml; a WireX `.wcrfx` or CASPR `.xml` file is imported on the fly."
    )]
    pub robot: String,

    /// Position of the platform reference point: x,y,z in metres
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        required = true,
        long_help = "Position of the platform reference point C in the world frame, x,y,z in metres (e.g. --pose 0,1,2): the pose of the CC tables (enumeration, criterion 1, criterion 2) and of the top view."
    )]
    pub pose: Option<String>,

    /// Orientation: roll,pitch,yaw in degrees (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        long_help = "Orientation of the platform, roll, pitch and yaw in degrees (R = Rz(yaw) Ry(pitch) Rx(roll)), held constant at the pose and along the path. Default: 0,0,0."
    )]
    pub rpy: Option<String>,

    /// Along a path too (optional): --path with --t, or a shape
    #[command(flatten)]
    pub shape: PathArgs,

    /// Criterion 2: radius of the ball of positions, m (default 0.03)
    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        long_help = "Criterion 2: radius in metres of the ball of positions searched around the pose (default 0.03), as `cablerank subcc --radius`."
    )]
    pub radius: Option<String>,

    /// Criterion 2: largest rotation angle, rad (default 0.1)
    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        long_help = "Criterion 2: largest rotation angle in radians searched around the orientation (default 0.1), as `cablerank subcc --max-rotation`."
    )]
    pub max_rotation: Option<String>,

    /// Criterion 3: bound on the anchor coordinates, m (default 0.005)
    #[arg(
        long = "dA",
        value_name = "M",
        allow_hyphen_values = true,
        long_help = "Criterion 3: bound in metres on each anchor coordinate (default 0.005), as `cablerank uncertain --dA`."
    )]
    pub d_anchor: Option<String>,

    /// Criterion 3: bound on the attachment coordinates, m (default 0.001)
    #[arg(
        long = "dB",
        value_name = "M",
        allow_hyphen_values = true,
        long_help = "Criterion 3: bound in metres on each attachment coordinate (default 0.001), as `cablerank uncertain --dB`."
    )]
    pub d_attachment: Option<String>,

    /// Criterion 3: bound on the cable lengths, m (default 0.005)
    #[arg(
        long = "drho",
        value_name = "M",
        allow_hyphen_values = true,
        long_help = "Criterion 3: bound in metres on each cable length (default 0.005), as `cablerank uncertain --drho`."
    )]
    pub d_length: Option<String>,

    /// The HTML file to write, e.g. report.html
    #[arg(
        short = 'o',
        long = "output",
        value_name = "FILE.html",
        required = true,
        long_help = "The file to write: one self-contained HTML page (inline CSS and SVG, no script, no external resource), a name ending in .html or .htm."
    )]
    pub output: Option<String>,
}

/// What the page is made of: the inputs and the results that several sections share.
/// Criterion 1 at the pose is computed once (the top view draws its best CC).
pub struct Report<'a> {
    pub robot: &'a Robot,
    /// The robot file, when the robot came from one.
    pub source: Option<&'a str>,
    pub pose: Pose,
    pub path: Option<&'a Path>,
    pub subcc: SubccOptions,
    pub uncertain: UncertainOptions,
    pub ccs: Vec<CcTensions>,
    pub ranking: Ranking,
}

/// One section of the page: an `id` for the contents' links, a title, and the HTML body.
pub struct Section {
    pub id: &'static str,
    pub title: String,
    pub html: String,
}

/// A section builder: `Ok(None)` when the section does not apply (no path given).
pub type SectionFn = fn(&Report) -> Result<Option<Section>, Error>;

/// The sections, in page order; a new criterion is one more function here.
pub const SECTIONS: &[SectionFn] = &[
    robot_section,
    ccs_section,
    criterion1_section,
    criterion2_section,
    criterion3_section,
    path_section,
];

const STYLE: &str = "body{font-family:'DejaVu Sans',Verdana,Arial,sans-serif;color:#222;max-width:1160px;margin:24px auto;padding:0 12px;line-height:1.4}
h1{font-size:1.6em;margin-bottom:4px}h2{border-bottom:2px solid #1f77b4;padding-bottom:2px;margin-top:32px}h3{margin-bottom:6px}
table{border-collapse:collapse;margin:8px 0 12px;font-size:13px}th,td{border:1px solid #ccc;padding:3px 5px;text-align:left;vertical-align:top}
th{background:#eef3f8}td.num{font-family:'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:12px;white-space:nowrap}
tr.valid td{background:#f1f9f1}.badge{display:inline-block;padding:0 6px;border-radius:3px;color:#fff;font-size:12px}
.b-valid,.b-safe,.b-ok,.b-robust{background:#2ca02c}.b-invalid{background:#888}.b-undecided{background:#e6550d}.b-unsafe,.b-not_robust{background:#d62728}
.note{color:#555;font-size:13px}.bounds{color:#555;font-size:11px}nav ol{columns:2}figure{margin:12px 0}svg{max-width:100%;height:auto}
dl.summary{display:grid;grid-template-columns:max-content auto;gap:2px 14px}dl.summary dt{font-weight:bold}dl.summary dd{margin:0}";

fn badge(s: &str) -> String {
    format!(r#"<span class="badge b-{0}">{0}</span>"#, esc(s))
}

/// A certified number: the digits both ends share, the exact bounds as the tooltip.
fn enc(lo: f64, hi: f64, digits: usize) -> String {
    format!(
        r#"<span title="[{lo:e}, {hi:e}]">{}</span>"#,
        esc(&shared_digits(lo, hi, digits))
    )
}

/// Explicit bounds, rounded outward to 10 significant digits (every point of the
/// enclosure lies between them).
fn bounds(lo: f64, hi: Option<f64>) -> String {
    match hi {
        Some(h) => format!(
            "[{}, {}]",
            sig_directed(lo, 10, true),
            sig_directed(h, 10, false)
        ),
        None => format!("[{}, +inf)", sig_directed(lo, 10, true)),
    }
}

/// A point given as input or found in floating point (a witness), as Rust prints the f64
/// (the shortest decimal that reads back exactly).
fn point(p: &[f64; 3]) -> String {
    format!(
        "({})",
        p.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// An HTML table; `cells` are HTML already (escape text with [`esc`]). Cells starting with
/// `\u{1}` get the class `num`.
fn table(head: &[&str], rows: &[Vec<String>], row_class: &[&str]) -> String {
    let mut out = String::from("<table>\n<tr>");
    for h in head {
        let _ = write!(out, "<th>{}</th>", esc(h));
    }
    out.push_str("</tr>\n");
    for (k, r) in rows.iter().enumerate() {
        match row_class.get(k).filter(|c| !c.is_empty()) {
            Some(c) => {
                let _ = write!(out, r#"<tr class="{c}">"#);
            }
            None => out.push_str("<tr>"),
        }
        for c in r {
            match c.strip_prefix('\u{1}') {
                Some(c) => {
                    let _ = write!(out, r#"<td class="num">{c}</td>"#);
                }
                None => {
                    let _ = write!(out, "<td>{c}</td>");
                }
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n");
    out
}

/// A numeric cell (monospace).
fn num(s: String) -> String {
    format!("\u{1}{s}")
}

fn rpy_text(rot: &Rotation) -> String {
    let r = rot.rpy_deg();
    format!("roll {}, pitch {}, yaw {} deg", r[0], r[1], r[2])
}

/// The best CC at the pose (criterion 1), when one is proven valid.
fn best_cc(r: &Report) -> Option<Vec<usize>> {
    r.ranking
        .configurations
        .first()
        .filter(|c| c.status == Status::Valid)
        .map(|c| c.cables.clone())
}

fn robot_section(r: &Report) -> Result<Option<Section>, Error> {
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

fn ccs_section(r: &Report) -> Result<Option<Section>, Error> {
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

fn witness_text(w: &Option<Witness>) -> String {
    match w {
        Some(Witness::SignChange { ends }) => format!(
            "sign change between {} and {}",
            point(&ends[0]),
            point(&ends[1])
        ),
        Some(Witness::Krawczyk { lo, hi }) => {
            format!("Krawczyk box {} to {}", point(lo), point(hi))
        }
        #[allow(unreachable_patterns)]
        Some(_) => "a witness of another kind (see --json)".into(),
        None => "none (no upper bound)".into(),
    }
}

fn criterion1_section(r: &Report) -> Result<Option<Section>, Error> {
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

fn criterion2_section(r: &Report) -> Result<Option<Section>, Error> {
    let o = &r.subcc;
    let report = subcc_all(r.robot, &r.pose, o)?;
    let mut h = format!(
        "<p>With the 6 cable lengths of each valid CC fixed at the pose, is there a pose within {} m and {} rad where a proper subset of its cables (62 subsets) holds the platform with non-negative tensions, the other cables slack? Each subset is certified without solution, has a solution proven by the Krawczyk test, or is undecided. A CC is <b>safe</b> when no subset has a solution.</p>\n",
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

fn criterion3_section(r: &Report) -> Result<Option<Section>, Error> {
    let o = &r.uncertain;
    let b = &o.bounds;
    let mut h = format!(
        "<p>With the anchors within {} m, the attachments within {} m (per coordinate) and the cable lengths within {} m of the nominal model, is every tension of the CC positive at the real pose (the forward-kinematics solution within {} m of the pose)? <b>robust</b>: proven; <b>not_robust</b>: a certified witness (a model within the bounds whose real pose has a tension proven negative); <b>undecided</b>: neither, with the reason. As <code>cablerank uncertain</code>.</p>\n",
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

fn path_section(r: &Report) -> Result<Option<Section>, Error> {
    let Some(path) = r.path else { return Ok(None) };
    let rotation = r.pose.rotation;
    let opt = PathReachOptions::default();
    let ranking = path_rank(r.robot, path, &rotation, &opt)?;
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
                let iv: Vec<String> = c
                    .intervals
                    .iter()
                    .map(|i| {
                        format!(
                            "[{}, {}]",
                            end_cell(&i.start, t0, ranking.tol),
                            end_cell(&i.end, t1, ranking.tol)
                        )
                    })
                    .collect();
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
                    let at = q
                        .reach
                        .argmin
                        .as_ref()
                        .map(|a| {
                            format!(
                                "t = {} ({})",
                                enc(a.t_lo, a.t_hi, 10),
                                cond_name(&a.condition)
                            )
                        })
                        .unwrap_or_default();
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
            let _ = writeln!(h, "<p><b>No schedule:</b> {}</p>", esc(&e.to_string()));
        }
    }
    Ok(Some(Section {
        id: "path",
        title: "Along the path".into(),
        html: h,
    }))
}

/// The options of a report beyond the robot, the pose and the path.
#[derive(Debug, Clone, Default)]
pub struct ReportOptions {
    /// Criterion 2's region (radius, rotation, budget).
    pub subcc: SubccOptions,
    /// Criterion 3's bounds, ball and budget.
    pub uncertain: UncertainOptions,
}

/// The page for `robot` at `pose` (and along `path`, if given), as a string. `source` is
/// the robot file's name, shown in the summary. Errors are the core's (a pose or a path the
/// analyses reject); an answer the core cannot decide is part of the page, with its reason.
pub fn report_html(
    robot: &Robot,
    source: Option<&str>,
    pose: &Pose,
    path: Option<&Path>,
    opts: &ReportOptions,
) -> Result<String, Error> {
    let ccs = configurations(robot, pose)?;
    let ranking = rank(robot, pose, &ReachOptions::default())?;
    let r = Report {
        robot,
        source,
        pose: *pose,
        path,
        subcc: opts.subcc,
        uncertain: opts.uncertain.clone(),
        ccs,
        ranking,
    };
    let mut sections = Vec::new();
    for f in SECTIONS {
        if let Some(s) = f(&r)? {
            sections.push(s);
        }
    }
    let title = format!("cablerank report: {} at {}", robot.name(), pose);
    let mut out = String::new();
    let _ = writeln!(out, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>", esc(&title));
    let _ = writeln!(
        out,
        "<h1>{}</h1>\n<p class=\"note\">Made by cablerank {}. Every number computed by cablerank is certified with outward-rounded interval arithmetic: shown by the digits that both ends of its enclosure share (hover for the exact bounds) or as bounds rounded outward; what could not be proven is marked undecided, with the reason. Lengths in m, tensions in N, angles of the orientation in degrees, cables numbered from 1 in file order.</p>",
        esc(&title),
        env!("CARGO_PKG_VERSION")
    );
    out.push_str("<nav><h2>Contents</h2><ol>\n");
    for s in &sections {
        let _ = writeln!(out, "<li><a href=\"#{}\">{}</a></li>", s.id, esc(&s.title));
    }
    out.push_str("</ol></nav>\n");
    for (k, s) in sections.iter().enumerate() {
        let _ = writeln!(
            out,
            "<section id=\"{}\">\n<h2>{}. {}</h2>\n{}</section>",
            s.id,
            k + 1,
            esc(&s.title),
            s.html
        );
    }
    out.push_str("</body>\n</html>\n");
    Ok(out)
}

/// Run `cablerank report`.
pub fn run(a: &ReportArgs) -> Result<String, String> {
    let file = a.output.as_deref().unwrap_or_default();
    let lower = file.to_ascii_lowercase();
    if !(lower.ends_with(".html") || lower.ends_with(".htm")) {
        return Err(Error::argument(
            "--output",
            format!("expected a file name ending in .html or .htm, found {file:?}"),
        )
        .to_string());
    }
    crate::check_output("--output", file)?;
    let mut opts = ReportOptions::default();
    if let Some(x) = &a.radius {
        opts.subcc.radius = crate::parse_number("--radius", x, "a non-negative radius in metres")?;
    }
    if let Some(x) = &a.max_rotation {
        opts.subcc.max_rotation = crate::parse_number("--max-rotation", x, "an angle in radians")?;
    }
    for (name, v, slot) in [
        ("--dA", &a.d_anchor, 0),
        ("--dB", &a.d_attachment, 1),
        ("--drho", &a.d_length, 2),
    ] {
        if let Some(x) = v {
            let d = crate::parse_number(name, x, "a bound in metres")?;
            match slot {
                0 => opts.uncertain.bounds.anchor = d,
                1 => opts.uncertain.bounds.attachment = d,
                _ => opts.uncertain.bounds.length = d,
            }
        }
    }
    let s = &a.shape;
    let has_path = s.path.is_some()
        || s.circle.is_some()
        || s.segment.is_some()
        || s.polyline.is_some()
        || s.spline.is_some();
    if s.t.is_some() && !has_path {
        return Err(Error::argument(
            "--t",
            "restricts a path: give --path (or a shape such as --circle) with it",
        )
        .to_string());
    }
    let common = PoseArgs {
        robot: a.robot.clone(),
        pose: a.pose.clone(),
        rpy: a.rpy.clone(),
        tension: Default::default(),
        json: false,
    };
    let q = Query::load(&common)?;
    // The pose first, so that its errors name --pose; what fails later is the path's.
    pose_geometry(&q.robot, &q.pose).map_err(|e| q.at_pose(&common, e))?;
    let path = if has_path {
        Some(build_path(s).map_err(|e| e.to_string())?)
    } else {
        None
    };
    let html = report_html(&q.robot, Some(&a.robot), &q.pose, path.as_ref(), &opts).map_err(
        |e| match e {
            // Along the path: name the robot file (as `segments` and `rank --path` do).
            Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
                format!("{}: {e}", a.robot)
            }
            _ => q.at_pose(&common, e),
        },
    )?;
    std::fs::write(file, &html).map_err(|e| format!("--output: cannot write {file:?}: {e}"))?;
    Ok(format!(
        "wrote {file} ({} bytes): robot {}, pose {}{}\n",
        html.len(),
        q.robot.name(),
        q.pose,
        path.map(|p| format!(", path {}", p.description()))
            .unwrap_or_default()
    ))
}
