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
//!
//! Files: this one holds the shared inputs and the page (the options, [`ReportArgs`], are
//! declared in `args`); `html` the style
//! sheet and the small HTML pieces (badges, enclosures, tables); `pose` the sections at a
//! pose (robot, configurations, criteria 1 to 3); `path` the section along a path.

mod html;
mod path;
mod pose;

pub use crate::args::ReportArgs;

use html::STYLE;
use path::path_section;
use pose::{
    ccs_section, criterion1_section, criterion2_section, criterion3_section, robot_section,
};

use crate::args::PoseArgs;
use crate::paths::build_path;
use crate::svg::esc;
use crate::Query;
use cablerank::criteria::{
    path_rank, rank, PathRanking, PathReachOptions, Ranking, ReachOptions, SubccOptions,
    UncertainOptions,
};
use cablerank::path::Path;
use cablerank::statics::{pose_geometry, CcTensions};
use cablerank::{configurations, Error, Pose, Robot};
use std::fmt::Write as _;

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
    /// Criterion 1 along the path (with its validity intervals), when a path is given.
    pub path_ranking: Option<PathRanking>,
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
    // The path's analysis before the long ones at the pose (criteria 2 and 3), so that a path
    // the core refuses (outside the frame, no CC valid anywhere) is refused at once.
    let path_ranking = match path {
        Some(p) => Some(path_rank(
            robot,
            p,
            &pose.rotation,
            &PathReachOptions::default(),
        )?),
        None => None,
    };
    let r = Report {
        robot,
        source,
        pose: *pose,
        path,
        subcc: opts.subcc,
        uncertain: opts.uncertain.clone(),
        ccs,
        ranking,
        path_ranking,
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
    crate::check_output_named("--output", file, [".html", ".htm"])?;
    let mut opts = ReportOptions::default();
    opts.subcc.radius = a.radius.unwrap_or(opts.subcc.radius);
    opts.subcc.max_rotation = a.max_rotation.unwrap_or(opts.subcc.max_rotation);
    a.model_errors.apply(&mut opts.uncertain.bounds);
    opts.uncertain.max_boxes = a.max_boxes.unwrap_or(opts.uncertain.max_boxes);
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
        robot: a.file.robot.clone(),
        pose: a.pose.clone(),
        rpy: a.rpy,
        tension: a.file.tension.clone(),
        json: false,
    };
    let q = Query::load(&common)?;
    // The pose first, so that its errors name --pose; what fails later is the path's.
    pose_geometry(&q.robot, &q.pose).map_err(|e| q.at_pose(&common, e))?;
    let path = if has_path {
        Some(build_path(s).map_err(crate::cli_message)?)
    } else {
        None
    };
    let html =
        report_html(&q.robot, Some(&a.file.robot), &q.pose, path.as_ref(), &opts).map_err(|e| {
            match e {
                // Along the path: name the robot file (as `segments` and `rank --path` do).
                Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
                    format!("{}: {}", a.file.robot, crate::flag_names(e))
                }
                _ => q.at_pose(&common, e),
            }
        })?;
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
