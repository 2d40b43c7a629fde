//! The `cablerank` command-line interface, kept in a library so that the Rust binary and the
//! Python package's console script run the same code ([`run`]), and the Python bindings
//! produce the same dictionaries as `--json` ([`json`]).
//!
//! May depend on: the `cablerank` core, clap, serde_json, resvg (PNG of `--plot`), indicatif and ctrlc (`map`). Holds no mathematics: every number
//! comes from the core; this crate parses the command line (every option typed by clap with
//! the value parsers of [`values`], its defaults and their help from the core), adds context
//! to the core's typed errors, and lays out the answers.

mod args;
mod figure;
pub mod fk;
mod import;
pub mod json;
mod map;
mod npz;
pub mod paths;
pub mod report;
pub mod subcc;
pub mod surfaces;
pub mod svg;
pub mod text;
pub mod uncertain;
pub mod values;
pub mod workspace;

pub use args::EXIT_CODES;

use args::{CcsArgs, Cli, Command, PoseArgs, RankArgs};
use cablerank::criteria::{rank, reach, Ranking, ReachOptions};
use cablerank::{configurations, Error, Pose, Robot, Rotation, Source, Status};
use clap::Parser;
use std::io::Write;

/// Exit code: success (the answers were printed; undecided entries are part of them).
pub const EXIT_SUCCESS: i32 = 0;
/// Exit code: bad input (robot file, pose, option value).
pub const EXIT_BAD_INPUT: i32 = 1;
/// Exit code: usage error reported by the command-line parser.
pub const EXIT_USAGE: i32 = 2;

/// Run the `cablerank` command with `args` (the first item is the program name, as in
/// [`std::env::args_os`]) and return the exit code. Output goes to stdout, errors to stderr
/// as `cablerank: error: <message>`.
///
/// Exit codes:
/// - `0` ([`EXIT_SUCCESS`]): success, including `--help` and `--version`. Undecided
///   configurations or distances are part of the answer (labelled, with their reason).
/// - `1` ([`EXIT_BAD_INPUT`]): bad input: the robot file (unreadable, invalid TOML, a missing
///   or wrong field, fewer than 6 cables, NaN), the pose (malformed `--pose`/`--rpy`, outside
///   the frame, an attachment at its anchor, not suspended), or an option value out of its
///   domain (`--tol -1`).
/// - `2` ([`EXIT_USAGE`]): usage error (unknown option or subcommand, missing argument), as
///   reported by clap.
///
/// Never panics on bad input; an output pipe closed early (`cablerank ... | head`) ends the
/// command quietly with code 0.
pub fn run<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        // A value refused by one of our parsers (crate::values): the message as for the other
        // bad values, naming the flag, with code 1.
        Err(e) if e.kind() == clap::error::ErrorKind::ValueValidation => {
            eprintln!("cablerank: error: {}", value_error(&e));
            return EXIT_BAD_INPUT;
        }
        Err(e) => {
            // Help and version go to stdout with code 0; usage errors to stderr with code 2.
            let _ = e.print();
            return if e.use_stderr() {
                EXIT_USAGE
            } else {
                EXIT_SUCCESS
            };
        }
    };
    let output = match cli.command {
        Command::Import(a) => import::run(&a),
        Command::Ccs(a) => ccs(&a),
        Command::Rank(a) => rank_cmd(&a),
        Command::Segments(a) => paths::segments_cmd(&a),
        Command::Plan(a) => paths::plan_cmd(&a),
        Command::Subcc(a) => subcc::run(&a),
        Command::Fk(a) => fk::run(&a),
        Command::Uncertain(a) => uncertain::run(&a),
        Command::Map(a) => return map::map_cmd(&a),
        Command::Report(a) => report::run(&a),
        Command::Workspace(a) => return workspace::workspace_cmd(&a),
    };
    match output {
        Ok(text) => write_stdout(&text),
        Err(message) => {
            eprintln!("cablerank: error: {message}");
            EXIT_BAD_INPUT
        }
    }
}

/// `--flag: problem` for a value refused by a parser of [`values`]: the flag from clap's
/// context (`--tol <T>`), the problem from the parser.
fn value_error(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue};
    let flag = match e.get(ContextKind::InvalidArg) {
        Some(ContextValue::String(a)) => a.split(' ').next().unwrap_or(a).to_string(),
        _ => String::new(),
    };
    let problem = std::error::Error::source(e)
        .map(|p| p.to_string())
        .unwrap_or_else(|| e.to_string());
    Error::argument(&flag, problem).to_string()
}

fn write_stdout(text: &str) -> i32 {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => EXIT_SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => EXIT_SUCCESS,
        Err(e) => {
            eprintln!("cablerank: error: cannot write the output: {e}");
            EXIT_BAD_INPUT
        }
    }
}

/// The exit code of a command that returns its text and its own exit code, or a message for
/// bad input: prints the text (or the error) and keeps the command's code unless the output
/// itself fails.
fn finish(result: std::result::Result<(String, i32), String>) -> i32 {
    match result {
        Ok((text, code)) => match write_stdout(&text) {
            EXIT_SUCCESS => code,
            c => c,
        },
        Err(message) => {
            eprintln!("cablerank: error: {message}");
            EXIT_BAD_INPUT
        }
    }
}

/// The robot and the pose of a command, loaded and checked.
struct Query {
    robot: Robot,
    pose: Pose,
}

/// The flag of each quantity the core names in its errors (`max_boxes` is `--max-boxes`):
/// the one place where the command line renames the core's names. The core names the
/// quantity (`tol`), each front end its own flag (Python its keyword, in
/// `python/src/errors.rs`); a name not listed here is shown as the core gives it.
const FLAGS: &[(&str, &str)] = &[
    ("tol", "--tol"),
    ("max_boxes", "--max-boxes"),
    ("time_limit", "--time-limit"),
    ("tie_tol", "--tie-tol"),
    ("max_radius", "--max-radius"),
    ("tension limits", "--tension-min/--tension-max"),
    ("radius", "--radius"),
    ("max_rotation", "--max-rotation"),
    ("set_width", "--set-width"),
    ("safe_radius_cap", "--safe-radius-cap"),
    ("safe_radius_tol", "--safe-radius-tol"),
    ("tilt", "--tilt"),
    ("dA", "--dA"),
    ("dB", "--dB"),
    ("drho", "--drho"),
    ("ball", "--ball"),
    ("ball_rotation", "--ball-rotation"),
    ("slack_margin", "--slack-margin"),
    ("scale_tol", "--scale-tol"),
    ("resolution", "--resolution"),
    ("max_cell", "--max-cell"),
    ("max_cells", "--max-cells"),
    ("ccs", "--cc"),
    ("cc", "--cc"),
    ("position", "--pose"),
    ("rpy", "--rpy"),
    ("path", "--path"),
    ("t", "--t"),
    ("circle", "--circle"),
    ("segment", "--segment"),
    ("polyline", "--polyline"),
    ("spline", "--spline"),
    ("normal", "--normal"),
    ("surface", "--surface"),
    ("u", "--u"),
    ("v", "--v"),
    ("disk", "--disk"),
    ("rectangle", "--rectangle"),
    ("grid", "--grid"),
    ("mass", "--mass"),
    ("center_of_mass", "--center-of-mass"),
    ("bodies", "--bodies"),
    ("lengths", "--lengths"),
    ("geometric", "--geometric"),
    ("region", "--region"),
    ("leaf_width", "--leaf-width"),
    ("slack", "--slack"),
];

/// The names that are also the place of an error found along a path or over a surface
/// ("path: the path leaves the robot's frame", "path: no cable configuration is valid
/// anywhere"): renamed to their flag only in an invalid argument (the expression itself).
const PLACES: &[&str] = &["path", "surface"];

/// A core error with the quantity it names replaced by its flag ([`FLAGS`]).
pub(crate) fn flag_names(mut e: Error) -> Error {
    let argument = matches!(e, Error::InvalidArgument { .. });
    if let Error::InvalidArgument {
        origin: Source::Argument(name),
        ..
    }
    | Error::InvalidConfiguration {
        origin: Source::Argument(name),
        ..
    }
    | Error::InvalidPose {
        origin: Source::Argument(name),
        ..
    } = &mut e
    {
        if argument || !PLACES.contains(&name.as_str()) {
            if let Some((_, flag)) = FLAGS.iter().find(|(q, _)| q == name) {
                *name = flag.to_string();
            }
        }
    }
    e
}

/// The message of a core error as the command line shows it (naming the flags).
pub(crate) fn cli_message(e: Error) -> String {
    flag_names(e).to_string()
}

/// The orientation of `--rpy` (identity when absent), with the errors naming `--rpy`.
pub(crate) fn rotation_arg(rpy: Option<[f64; 3]>) -> Result<Rotation, Error> {
    match rpy {
        Some(a) => Rotation::from_rpy_deg(a),
        None => Ok(Rotation::identity()),
    }
}

/// The robot of a command with `--tension-min` / `--tension-max` applied (SPEC section 1).
pub(crate) fn load_robot_with_limits(a: &PoseArgs) -> Result<Robot, String> {
    let robot = import::load_robot(&a.robot).map_err(crate::cli_message)?;
    with_limits(robot, &a.tension)
}

/// `robot` with `--tension-min` / `--tension-max` applied, when given.
pub(crate) fn with_limits(robot: Robot, a: &args::TensionArgs) -> Result<Robot, String> {
    if a.tension_min.is_none() && a.tension_max.is_none() {
        return Ok(robot);
    }
    robot
        .with_tension_limits(
            a.tension_min,
            a.tension_max,
            "--tension-min",
            "--tension-max",
        )
        .map_err(crate::cli_message)
}

impl Query {
    fn load(a: &PoseArgs) -> Result<Query, String> {
        let robot = load_robot_with_limits(a)?;
        let position = a.pose.as_ref().ok_or_else(|| {
            Error::argument("--pose", "expected the position x,y,z of the platform (m)").to_string()
        })?;
        let rotation = rotation_arg(a.rpy).map_err(crate::cli_message)?;
        let pose = Pose::with_rotation(position.xyz, rotation).map_err(crate::cli_message)?;
        Ok(Query { robot, pose })
    }

    /// Context for the errors the core finds at the pose (outside the frame, a zero cable
    /// length, not suspended): the robot file and the `--pose` given.
    fn at_pose(&self, a: &PoseArgs, e: Error) -> String {
        let place = format!(
            "{}: --pose {}",
            a.robot,
            a.pose.as_ref().map_or("", |p| p.text.as_str())
        );
        match &e {
            // The core names its own `pose` argument; on the command line that is `--pose`.
            Error::InvalidPose {
                origin: Source::Argument(o),
                problem,
            } if o == "pose" => format!("{place}: {problem}"),
            Error::AttachmentAtAnchor { .. } | Error::NotSuspended { .. } => {
                format!("{place}: {e}")
            }
            _ => cli_message(e),
        }
    }
}

fn ccs(a: &CcsArgs) -> Result<String, String> {
    let q = Query::load(&a.common)?;
    let all = configurations(&q.robot, &q.pose).map_err(|e| q.at_pose(&a.common, e))?;
    let shown: Vec<_> = all
        .iter()
        .filter(|c| !a.valid_only || c.status == Status::Valid)
        .cloned()
        .collect();
    Ok(if a.common.json {
        json_text(&json::ccs_json(&q.robot, &q.pose, &shown))
    } else {
        text::ccs_table(&q.robot, &q.pose, &all, &shown.iter().collect::<Vec<_>>())
    })
}

/// Check, before any work, that `file` can be written (the output of option `flag`): its
/// directory exists, it is not a directory, and it can be opened for writing (an existing
/// file is not truncated; a new one is created empty and removed again).
/// [`check_output`] of a file whose name must end in one of `ends` (any case), e.g. `.svg` or
/// `.png`.
pub(crate) fn check_output_named(flag: &str, file: &str, ends: [&str; 2]) -> Result<(), String> {
    let lower = file.to_ascii_lowercase();
    if !ends.iter().any(|e| lower.ends_with(e)) {
        let [a, b] = ends;
        let what = format!("expected a file name ending in {a} or {b}, found {file:?}");
        return Err(Error::argument(flag, what).to_string());
    }
    check_output(flag, file)
}

pub(crate) fn check_output(flag: &str, file: &str) -> Result<(), String> {
    output_writable(flag, file).map_err(|e| e.to_string())
}

/// `check_output` with the core's typed error (`option` the flag or keyword named), for the
/// front ends that map errors by kind (Python).
pub fn output_writable(option: &str, file: &str) -> Result<(), Error> {
    let path = std::path::Path::new(file);
    let fail =
        |what: String| Error::argument(option, format!("cannot write the file {file:?}: {what}"));
    if file.is_empty() {
        return Err(fail("the file name is empty".into()));
    }
    if path.is_dir() {
        return Err(fail("it is a directory".into()));
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => std::path::Path::new("."),
    };
    if !dir.is_dir() {
        return Err(fail(format!(
            "the directory {:?} does not exist",
            dir.display().to_string()
        )));
    }
    if path.exists() {
        std::fs::OpenOptions::new()
            .append(true)
            .open(path)
            .map(|_| ())
            .map_err(|e| fail(e.to_string()))
    } else {
        std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(path)
            .map_err(|e| fail(e.to_string()))?;
        let _ = std::fs::remove_file(path);
        Ok(())
    }
}

/// The error naming the first of `options` given (`true`) where it would be ignored, `why` it
/// does not apply: an option accepted but ignored is refused, never silently dropped.
pub(crate) fn refuse_unused(options: &[(&str, bool)], why: &str) -> Result<(), String> {
    match options.iter().find(|&&(_, given)| given) {
        Some(&(option, _)) => Err(Error::argument(option, why).to_string()),
        None => Ok(()),
    }
}

/// `opt` with the criterion-1 options that `rank` and `map` share: `--tol`, `--max-radius` and
/// `--max-boxes`, where given.
pub(crate) fn reach_options(
    mut opt: ReachOptions,
    tol: Option<f64>,
    max_radius: Option<f64>,
    max_boxes: Option<usize>,
) -> ReachOptions {
    opt.tol = tol.unwrap_or(opt.tol);
    opt.max_radius = max_radius.or(opt.max_radius);
    opt.max_boxes = max_boxes.unwrap_or(opt.max_boxes);
    opt
}

fn rank_cmd(a: &RankArgs) -> Result<String, String> {
    let mut opt = reach_options(ReachOptions::default(), a.tol, a.max_radius, a.max_boxes);
    opt.index_only = a.index_only;
    // The rotation index is computed at a pose only: along a path or over a surface it is
    // refused, never silently dropped (the tilt-tolerant index is computed on both).
    if a.surface.given() || a.common.pose.is_none() {
        refuse_unused(
            &[("--rotation-index", a.rotation_index)],
            "the rotation index is computed at a pose (--pose) only; along a path or over a surface give --tilt THETA for the tilt-tolerant index",
        )?;
    }
    if a.surface.given() {
        return surfaces::rank_surface_cmd(a, &opt);
    }
    // --u or --v without a surface: the error names the option.
    surfaces::build_surface(&a.surface).map_err(crate::cli_message)?;
    if a.common.pose.is_none() {
        return paths::rank_path_cmd(a, &opt);
    }
    if a.plot.is_some() {
        return Err(Error::argument(
            "--plot",
            "pictures are drawn along a path: give --path with --t or a shape instead of --pose",
        )
        .to_string());
    }
    let q = Query::load(&a.common)?;
    if a.tilt.is_some() || a.rotation_index {
        // --index-only is criterion 1's; --tol and --max-radius are r(THETA)'s, not the
        // rotation index's (an angle, to its own precision): refused where they would be dropped.
        refuse_unused(
            &[
                ("--index-only", a.index_only),
                ("--tol", a.tilt.is_none() && a.tol.is_some()),
                ("--max-radius", a.tilt.is_none() && a.max_radius.is_some()),
            ],
            "not used here: --index-only is criterion 1's at the nominal orientation, --tol and --max-radius apply with --tilt (the rotation index is an angle with its own precision, 1e-4 rad)",
        )?;
        return tilt_cmd(a, &q, &opt);
    }
    let ranking = match &a.cc {
        // One CC: criterion 1 for it alone, laid out as a ranking of one.
        Some(cables) => {
            let cc = reach(&q.robot, &q.pose, cables, &opt).map_err(|e| q.at_pose(&a.common, e))?;
            let max_radius = opt
                .max_radius
                .unwrap_or_else(|| q.robot.default_max_radius());
            Ranking {
                pose: q.pose,
                max_radius,
                tol: opt.tol,
                configurations: vec![cc],
                order_certified: true,
            }
        }
        None => rank(&q.robot, &q.pose, &opt).map_err(|e| q.at_pose(&a.common, e))?,
    };
    Ok(if a.common.json {
        json_text(&json::ranking_json(&q.robot, &ranking))
    } else {
        text::ranking_table(&q.robot, &ranking)
    })
}

/// The options of the tilt-tolerant index and of the rotation index: their defaults, with
/// `--max-radius`, and `--tol` and `--max-boxes` where given (the box budget of `r(theta)`,
/// positions x orientations, and of the rotation index).
pub(crate) fn tilt_options(a: &RankArgs, opt: &ReachOptions) -> cablerank::criteria::TiltOptions {
    let mut t = cablerank::criteria::TiltOptions {
        max_radius: opt.max_radius,
        ..Default::default()
    };
    if a.tol.is_some() {
        t.tol = opt.tol;
    }
    if a.max_boxes.is_some() {
        t.max_orientation_boxes = opt.max_boxes;
        t.max_rotation_boxes = opt.max_boxes;
    }
    t
}

/// `rank --tilt THETA` and `rank --rotation-index` at a pose.
fn tilt_cmd(a: &RankArgs, q: &Query, opt: &ReachOptions) -> Result<String, String> {
    use cablerank::criteria::{rotation_index, rotation_rank, tilt_rank, tilt_reach};
    let t = tilt_options(a, opt);
    let cc = a.cc.as_ref();
    let at = |e| q.at_pose(&a.common, e);
    let tilt = match a.tilt {
        Some(th) => Some(match &cc {
            Some(c) => vec![tilt_reach(&q.robot, &q.pose, c, th, &t).map_err(at)?],
            None => tilt_rank(&q.robot, &q.pose, th, &t).map_err(at)?,
        }),
        None => None,
    };
    let rot = if a.rotation_index {
        Some(match &cc {
            Some(c) => vec![rotation_index(&q.robot, &q.pose, c, None, &t).map_err(at)?],
            None => rotation_rank(&q.robot, &q.pose, &t).map_err(at)?,
        })
    } else {
        None
    };
    let max_radius = opt
        .max_radius
        .unwrap_or_else(|| q.robot.default_max_radius());
    Ok(if a.common.json {
        json_text(&json::tilt_json(
            &q.robot,
            &q.pose,
            tilt.as_deref(),
            rot.as_deref(),
        ))
    } else {
        text::tilt_table(
            &q.robot,
            &q.pose,
            a.tilt.zip(tilt.as_deref()),
            rot.as_deref(),
            max_radius,
        )
    })
}

fn json_text(v: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(v).expect("a serde_json::Value always serialises");
    s.push('\n');
    s
}
