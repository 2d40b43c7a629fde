//! The command line, declared with clap derive. Every flag has a one-line `help` (shown by
//! `-h`) and a `long_help` (shown by `--help`); every subcommand ends its long help with an
//! example. Every value is parsed by a parser of [`crate::values`] (its errors name the
//! option and exit with code 1); its domain (a tolerance > 0, a pose inside the frame) is
//! checked by the core. The defaults the help shows come from the core's `Default`s.
//!
//! Every option of every command is declared in this module: this file, the top level, the
//! subcommands and their texts, the groups several commands flatten (robot and pose, robot
//! file, tension limits, model errors, path and surface shapes) and the options of `ccs` and
//! `rank`; `commands`, the options of the commands that have a module of their own (each
//! module re-exports its own, e.g. `subcc::SubccArgs`, and reads them).

mod commands;

pub use commands::*;

use crate::values;
use cablerank::criteria::{ReachOptions, TiltOptions, UncertainOptions};
use clap::{ArgGroup, Args, Parser, Subcommand};

/// The text of the exit codes, a literal so that `concat!` can use it.
macro_rules! exit_codes_text {
    () => {
        "\
EXIT STATUS:
    0  success: the answers were printed. Undecided configurations or distances are part
       of the answer: they are labelled `undecided` with the reason, and do not change
       the code.
    1  bad input: the robot file (unreadable, invalid TOML, a missing or wrong field,
       fewer than 6 cables, NaN), the pose (malformed, outside the frame, an attachment
       at its anchor, not suspended) or an option value (e.g. a negative --tol).
    2  usage error: unknown subcommand or option, missing argument (reported by the
       command-line parser).

Errors are printed to stderr as `cablerank: error: <message>`; the message names the
file and field, or the option, and what was expected."
    };
}

/// The exit codes, as documented in `cablerank --help` (and in [`crate::run`]).
pub const EXIT_CODES: &str = exit_codes_text!();

const TOP_LONG_AFTER: &str = concat!(
    "\
EXAMPLES:
    cablerank ccs examples/merlet2015-8cable.toml --pose 0,1,2
    cablerank rank examples/merlet2015-8cable.toml --pose 0,1,2 --json
    cablerank report examples/merlet2015-8cable.toml --pose 0,1,2 -o report.html

Run `cablerank <COMMAND> --help` for the options of a command.

",
    exit_codes_text!()
);

/// Certified analysis of the cable configurations of suspended cable-driven parallel robots.
#[derive(Debug, Parser)]
#[command(
    name = "cablerank",
    version,
    about = "Certified analysis of the cable configurations of suspended cable-driven parallel robots",
    long_about = "Certified analysis of the cable configurations (CCs) of suspended cable-driven \
parallel robots, with outward-rounded interval arithmetic.\n\n\
A CC is a set of 6 cables under tension, the others slack. `cablerank ccs` tells which CCs \
hold the platform at a pose (proven valid, proven invalid, or undecided) with enclosures of \
their tensions; `cablerank rank` ranks the valid ones by how far the platform can move before \
the CC stops being valid (criterion 1), with certified distance enclosures and witnesses; \
`cablerank subcc` asks whether fewer cables can hold the platform nearby (criterion 2) and \
`cablerank fk` where given cable lengths take the platform (every equilibrium, its taut \
cables and its stability); `cablerank uncertain` whether the CC survives bounded errors of the geometry and the lengths \
(criterion 3). Along paths and over surfaces: `segments`, `rank --path/--surface`, `plan`; over \
the workspace: `map` (points) and `workspace` (cells proven inside or outside for each CC); all \
of it on one page: `report`.\n\n\
Units: lengths in metres, tensions in newtons, angles in degrees. Cables are numbered from 1 \
in the order of the robot file.",
    after_help = "Run `cablerank <COMMAND> --help` for the options of a command.",
    after_long_help = TOP_LONG_AFTER,
    propagate_version = true,
    subcommand_required = true,
    arg_required_else_help = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    // Help texts in src/import.rs; listed after the analyses.
    #[command(display_order = 90)]
    Import(crate::import::ImportArgs),
    /// Status and tensions of every 6-cable configuration at a pose
    #[command(
        long_about = "Status and certified tensions of every 6-cable configuration (CC) at a pose.\n\n\
For each CC (in lexicographic order of its cables) the wrench matrix W_S is solved with \
interval arithmetic: the CC is `valid` when W_S is proven regular and every tension proven \
positive, `invalid` when some tension is proven negative, and `undecided` when a sign cannot \
be proven (the reason is printed). Tensions are shown in N with the digits that both ends of \
the certified enclosure share; `--json` gives the exact bounds.",
        after_help = "Example: cablerank ccs examples/merlet2015-8cable.toml --pose 0,1,2",
        after_long_help = "EXAMPLES:\n    \
cablerank ccs examples/merlet2015-8cable.toml --pose 0,1,2\n    \
cablerank ccs examples/merlet2015-8cable.toml --pose 0,1,2 --rpy 0,0,5 --valid-only\n    \
cablerank ccs examples/merlet2015-8cable.toml --pose=-1,0.5,2 --json"
    )]
    Ccs(CcsArgs),
    /// Rank the valid configurations at a pose by criterion 1 (distance to losing the CC)
    #[command(
        long_about = "Rank the valid cable configurations at a pose by criterion 1.\n\n\
Orientation held constant, for each valid CC S: r_i is the distance from the pose to the set \
where the tension of cable i vanishes, r_d the distance to the singularity set det W_S = 0, \
and index = min(r_d, min r_i) is the radius of the largest ball in which S stays valid. \
Every distance is a certified enclosure [lo, hi] of width at most --tol, with a witness point \
(a segment with a proven sign change, or a Krawczyk box) for every upper bound; where there is \
no zero within --max-radius only `r >= R_max` is proven and `>= R_max` is printed. CCs are \
sorted by decreasing index; the order is certified when consecutive index enclosures are \
disjoint. Undecided CCs follow with their reason; invalid CCs are left out.\n\n\
In the table, a distance is printed with the digits that both ends of its enclosure share; \
the number in parentheses is the cable, `d` the singularity. `--json` gives the exact \
bounds and the witnesses.\n\n\
Along a path (--path with --t, or a shape, instead of --pose): for each CC valid on the whole \
path, the index on the path = min over t of the pose index = the distance from the path to the \
nearest zero set, certified to --tol, with an enclosure of the parameter where it is reached, the \
limiting condition and a witness; CCs valid on part of the path get their validity intervals.\n\n\
Over a surface (--surface with --u and --v, --disk or --rectangle): for each CC proven valid at \
every point of the surface, the index over the surface = min over (u, v) of the pose index = the \
distance from the surface to the nearest zero set, certified to --tol, with enclosures of the \
parameters (u, v) where it is reached, the limiting condition and a witness. A CC not valid on \
the whole surface gets a certificate instead: a surface point where a tension is proven negative, \
or two surface points between which det W_S changes sign; one whose validity cannot be proven \
either way is reported undecided with the reason.",
        after_help = "Example: cablerank rank examples/merlet2015-8cable.toml --pose 0,1,2",
        after_long_help = "EXAMPLES:\n    \
cablerank rank examples/merlet2015-8cable.toml --pose 0,1,2\n    \
cablerank rank examples/merlet2015-8cable.toml --pose 0,1,2 --tol 1e-6 --max-radius 2\n    \
cablerank rank examples/merlet2015-8cable.toml --pose 0,1,2 --json\n    \
cablerank rank examples/merlet2015-8cable.toml --path 'cos(t), sin(t), 2' --t 0:pi/2\n    \
cablerank rank examples/merlet2015-8cable.toml --circle 1,0,2,0.4 --cc 3,4,5,6,7,8 --json\n    \
cablerank rank examples/merlet2015-8cable.toml --surface '1+u*cos(v), u*sin(v), 2' --u 0:0.4 --v 0:2*pi\n    \
cablerank rank examples/merlet2015-8cable.toml --disk 1,0,2,0.4 --cc 3,4,5,6,7,8 --json\n    \
cablerank rank examples/merlet2015-8cable.toml --rectangle '0.6,-0.4,2; 1.4,-0.4,2; 0.6,0.4,2'"
    )]
    Rank(RankArgs),
    /// Validity intervals of every configuration along a path
    #[command(
        long_about = "Validity intervals of every 6-cable configuration (CC) along a path of the \
platform reference point, at constant orientation.\n\n\
For each CC, the maximal parameter intervals on which it is valid; each end is a certified \
enclosure (width at most --tol in t) of the parameter where a determinant changes sign: the \
tension of a cable (shown as its number) or det W_S (shown as d). No stretch of validity is \
missed, however short: the parameter range is only discarded where no determinant can vanish. \
Where a sign cannot be proven (a tangential zero) the stretch is reported undecided. The \
table lists the CCs valid somewhere; --json lists every CC.",
        after_help = "Example: cablerank segments examples/merlet2015-8cable.toml --path 'cos(t), sin(t), 2' --t 0:pi/2",
        after_long_help = "EXAMPLES:\n    \
cablerank segments examples/merlet2015-8cable.toml --path 'cos(t), sin(t), 2' --t 0:pi/2\n    \
cablerank segments examples/merlet2015-8cable.toml --circle 1,0,2,0.4 --json\n    \
cablerank segments examples/merlet2015-8cable.toml --polyline '0,0,1.5; 1,0,2; 1,1,2'"
    )]
    Segments(SegmentsArgs),
    /// A CC schedule along a path, with the lengths of the slack cables
    #[command(
        long_about = "Split a path into portions, each with one cable configuration valid on all of it, \
choosing the CCs to maximise the smallest index (criterion 1) along the way; for each portion, the \
certified index and the lengths to command for the cables outside the CC so that they stay slack \
(their certified largest length on the portion plus --slack-margin).",
        after_help = "Example: cablerank plan examples/merlet2015-8cable.toml --circle 1,0,2,0.4"
    )]
    Plan(PlanArgs),
    /// Criterion 2: is a configuration with fewer cables reachable near the pose?
    #[command(
        long_about = "Criterion 2: for each CC valid at the pose, with its 6 cable lengths fixed at their values there, and for each of its 62 proper subsets S' of 1 to 5 cables, is there a pose within --radius (m) and --max-rotation (rad) of the nominal one where the cables of S' have their lengths and hold the platform in equilibrium with non-negative tensions, the other cables of the CC being slack? Each subset is answered `no_solution` (certified), `solution` (existence proven by the Krawczyk test in a small box, printed with its pose and tensions) or `undecided` (with the boxes left). A CC is `safe` when every subset has no solution, `unsafe` when one has a certified solution, `undecided` otherwise.",
        after_help = "Example: cablerank subcc examples/merlet2015-8cable.toml --pose 0,1,2",
        after_long_help = "EXAMPLES:\n    \
cablerank subcc examples/merlet2015-8cable.toml --pose 0,1,2\n    \
cablerank subcc examples/merlet2015-8cable.toml --pose 1,0,2 --cc 3,4,5,6,7,8 --safe-radius\n    \
cablerank subcc examples/merlet2015-8cable.toml --pose 0,1,2 --radius 0.05 --max-rotation 0.2 --json"
    )]
    Subcc(SubccArgs),
    /// Forward kinematics: every equilibrium for given cable lengths, with its stability
    #[command(
        long_about = "Forward kinematics of the whole robot (SPEC section 8): for the given cable lengths (--lengths, or --from-pose with --cc and --slack), every equilibrium of the platform: a pose (any orientation) with a set of 1 to 6 taut cables at their lengths holding it with tensions >= 0, every other cable no longer than its length. Each is a certified box (exactly one solution of its taut set's system in it, the inequalities proven) with its taut cables, tension enclosures, position, roll-pitch-yaw and stability (stable / unstable / undecided, from the reduced Hessian of the potential on the taut cables' tangent space). Boxes the solver could not decide within the budgets are listed with their reason; the search is complete only when there are none. Orientations are searched over all of SO(3) in four quaternion charts. With --geometric: the forward kinematics of a 6-leg Gough-Stewart platform (lengths only) over --region.",
        after_help = "Example: cablerank fk examples/merlet2015-8cable.toml --from-pose 0,1,2 --cc 3,4,5,6,7,8 --region -0.2:0.2,0.8:1.2,1.8:2.2 --max-rotation 0.3",
        after_long_help = "EXAMPLES:\n    \
cablerank fk examples/merlet2015-8cable.toml --from-pose 0,1,2 --cc 3,4,5,6,7,8 --slack 0.05\n    \
cablerank fk examples/merlet2015-8cable.toml --from-pose 0,1,2 --cc 3,4,5,6,7,8 --region -0.2:0.2,0.8:1.2,1.8:2.2 --max-rotation 0.3 --json\n    \
cablerank fk ROBOT6.toml --lengths 1,1,1,1,1,1 --geometric --region -2:2,-2:2,0:2"
    )]
    Fk(FkArgs),
    /// Criterion 3: is a CC still valid under bounded errors of the geometry and the lengths?
    #[command(
        long_about = "Criterion 3 (SPEC section 5): the controller commands the nominal cable lengths of a CC; the real robot has anchors within --dA, attachments within --dB (per coordinate) and lengths within --drho of the nominal model. It reaches the forward-kinematics pose near the nominal one (within --ball and --ball-rotation). The CC is `robust` when every tension of the CC is proven positive at every such real pose for every model in the bounds; `not_robust` when a witness is certified: exact model values within the bounds whose real pose (enclosed, proven to exist in the ball) has a tension proven negative; `undecided` otherwise, with the reason. Also: whether the FK solution is proven unique in the ball, enclosures of the tensions and of the real position, whether the cables outside the CC stay slack with --slack-margin, with --max-scale the largest uniform factor on the bounds that keeps the CC robust, and with --tighten-boxes tighter tension enclosures. At a pose the real pose of every model is enclosed first (no ball needed: `every_model_enclosed` in --json, the ball reported then enlarged to hold the enclosure); when that does not prove the CC robust, a relaxation over the ball decides, and when its enclosure of the real poses reaches the edge of the ball, a model within the bounds whose forward-kinematics pose is certified outside the ball is reported (`pose_escape` in --json): that verdict then covers only the models whose real pose is in the ball. Along a path (--path/--t or a shape instead of --pose), the path parameter is one more uncertain variable, and over a surface (--surface/--u/--v, --disk, --rectangle, as for `rank`) both surface parameters: a floating-point scan of the carrier first looks for a witness (certified as at a pose, with the carrier parameters where it lies), then the direct method covers the carrier by pieces (bisected in the carrier parameters, each proven for every model and every carrier point in it; `pieces` and `lowest_at`, where each tension's lowest bound lies, in --json), the relaxation deciding when it does not. The CC must be proven valid on the whole carrier in the nominal model.",
        after_help = "Example: cablerank uncertain examples/merlet2015-8cable.toml --pose 0,1,2 --cc 3,4,5,6,7,8 --dA 0.005 --dB 0.001 --drho 0.005",
        after_long_help = "EXAMPLES:\n    \
cablerank uncertain examples/merlet2015-8cable.toml --pose 0,1,2 --cc 3,4,5,6,7,8 --dA 0.005 --dB 0.001 --drho 0.005\n    \
cablerank uncertain examples/merlet2015-8cable.toml --pose 0,1,2 --cc 3,4,5,6,7,8 --max-scale --json\n    \
cablerank uncertain examples/merlet2015-8cable.toml --pose 0,1,2\n    \
cablerank uncertain examples/merlet2015-8cable.toml --circle 1,0,2,0.4 --t 0:0.3 --cc 3,4,5,6,7,8\n    \
cablerank uncertain examples/merlet2015-8cable.toml --disk 1,0,2,0.4 --u 0.35:0.4 --v 0:0.2 --cc 3,4,5,6,7,8"
    )]
    Uncertain(UncertainArgs),
    /// Robustness map: the best CC and its certified index over a grid of positions
    #[command(
        long_about = "Robustness map: criterion 1 over a grid of positions of the platform \
reference point, at constant orientation (a horizontal slice with one --z value, or a 3D box).\n\n\
At every point, what `cablerank rank --index-only` computes there (the enclosures agree with it to \
--tol: the CCs' determinants are expanded once and shifted to each point): the CCs proven valid, \
the best one (the largest proven lower bound of the index) and its index enclosure [lo, hi]. \
Each point has a status: `ok` (index certified, every CC decided), `undecided` (an undecided CC \
or an index not certified, with the reason in --json), `no_valid_cc`, or `outside` (a pose the \
analyses reject: outside the frame, a cable not suspended). When the best CC's enclosure overlaps \
another's, `best_certified` is false. All cores are used (set RAYON_NUM_THREADS to limit them); \
a progress bar is shown when stderr is a terminal. Ctrl-C stops the run: the points done are \
written, the others marked `not_computed`, and the exit code is 130 (a second Ctrl-C quits at \
once).",
        after_help = "Example: cablerank map examples/merlet2015-8cable.toml --z 2 --x -6:6:121 --y -4:4:81 --data map.csv",
        after_long_help = "EXAMPLES:\n    \
cablerank map examples/merlet2015-8cable.toml --z 2 --x -6:6:121 --y -4:4:81 --data map.npz --out map.png\n    \
cablerank map examples/merlet2015-8cable.toml --z 1.5:2.5:3 --x -2:2:9 --y -2:2:9 --json\n\n\
EXIT STATUS: as the other commands (0, 1, 2), and 130 when interrupted with Ctrl-C (what was \
computed is written)."
    )]
    Map(MapArgs),
    /// One self-contained HTML page: the robot, the tables of every criterion at a pose, the pictures
    #[command(
        long_about = "Write one self-contained HTML page (inline CSS and SVG; no script, no external \
resource: it opens offline and can be mailed) about the robot at a pose: the robot (cables, anchors, \
attachments, mass, centre of mass, cable lengths at the pose) with a top view of the best CC's cables \
taut and the others slack; every 6-cable configuration with its status and tension enclosures \
(as `ccs`); criterion 1 (as `rank`: every distance, the index and its limiting condition, the \
witnesses); criterion 2 (as `subcc`, every valid CC). With a path (--path with --t, or a shape): \
the validity intervals of every CC, the pictures of `rank --path --plot` (stretches, timeline, \
index along the path), criterion 1 along the path, and a CC schedule (as `plan`). Certified \
numbers are shown by the digits both ends of their enclosure share (the exact bounds in the \
tooltip) or as bounds rounded outward; undecided answers are stated with their reason. A short \
summary line is printed on stdout.",
        after_help = "Example: cablerank report examples/merlet2015-8cable.toml --pose 0,1,2 -o report.html",
        after_long_help = "EXAMPLES:\n    \
cablerank report examples/merlet2015-8cable.toml --pose 0,1,2 -o report.html\n    \
cablerank report examples/merlet2015-8cable.toml --pose 1,0,2 --circle 1,0,2,0.4 -o circle.html\n    \
cablerank report examples/merlet2015-8cable.toml --pose 1,0,2 --path 'cos(t), sin(t), 2' --t 0:pi/2 -o arc.html"
    )]
    Report(ReportArgs),
    /// The certified workspace of each CC: cells proven inside, outside or boundary
    #[command(
        long_about = "Pave a horizontal rectangle at height --z (or a box, --zrange) at a fixed \
orientation (--rpy) into cells, each certified for each CC as inside (the CC is valid at every \
point of the cell: W_S regular and every tension positive, or within --tension-min/--tension-max \
and the robot file's limits, proven with intervals), outside \
(invalid at every point) or boundary (neither proven; such cells are no larger than \
--resolution). A position outside the frame or where a cable is not suspended is outside for \
every CC. Reported for each CC: the enclosure of its valid area (volume with --zrange): inside \
<= area <= inside + boundary; per cell (in --data) the CCs valid on the whole cell and the best \
one, the CC with the largest certified lower bound of the index over the cell (criterion 1, \
the minimum over the cell of the distance to the nearest zero set). All cores are used \
(RAYON_NUM_THREADS limits them); a progress bar is shown when stderr is a terminal. Ctrl-C \
stops the run: the cells not examined are reported not_computed (counted in the upper bounds, \
so the enclosures stay true), the run is marked incomplete and the exit code is 130. The cell \
budget --max-cells bounds the time and the memory (about 100 bytes per cell with 28 CCs).",
        after_help = "Example: cablerank workspace examples/merlet2015-8cable.toml --z 2 --x=-6:6 --y=-4:4 --out ws.png",
        after_long_help = "EXAMPLES:\n    \
cablerank workspace examples/merlet2015-8cable.toml --z 2 --x=-6:6 --y=-4:4 --out ws.png --data ws.npz\n    \
cablerank workspace examples/merlet2015-8cable.toml --z 2 --cc 3,4,5,6,7,8 --json\n    \
cablerank workspace examples/merlet2015-8cable.toml --zrange 0.5:5 --resolution 0.05\n\n\
EXIT STATUS: as the other commands (0, 1, 2), and 130 when interrupted with Ctrl-C (what was \
computed is written)."
    )]
    Workspace(WorkspaceArgs),
}

/// The robot and the pose, shared by every subcommand.
#[derive(Debug, Args)]
pub struct PoseArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML): `name`, optional `gravity` (m/s^2), a `[platform]` \
table with `mass` (kg) and optional `center_of_mass` (platform frame, m), and at least six \
`[[cable]]` tables with `anchor` (world frame, m) and `attachment` (platform frame, m). See \
examples/merlet2015-8cable.toml. A WireX `.wcrfx` or CASPR `.xml` file is imported on the fly \
with the file's mass and centre of mass (see `cablerank import --help`)."
    )]
    pub robot: String,

    /// Position of the platform reference point: x,y,z in metres
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        value_parser = values::position,
        long_help = "Position of the platform reference point C in the world frame: three \
comma-separated numbers x,y,z in metres, e.g. `--pose 0,1,2`. Negative coordinates need no \
quoting: `--pose -1,0.5,2`. The pose must lie within the frame (horizontally \
within the anchors' bounding box, below the highest anchor). `rank` takes a path instead \
(--path with --t, or a shape) or a surface (--surface with --u and --v, --disk, --rectangle)."
    )]
    pub pose: Option<values::Position>,

    /// Orientation: roll,pitch,yaw in degrees (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        value_parser = values::rpy,
        long_help = "Orientation of the platform, held constant: roll, pitch and yaw in degrees, \
comma-separated, with R = Rz(yaw) Ry(pitch) Rx(roll). Default: 0,0,0 (the platform frame is \
parallel to the world frame)."
    )]
    pub rpy: Option<[f64; 3]>,

    #[command(flatten)]
    pub tension: TensionArgs,

    /// Print a JSON document instead of a table
    #[arg(
        long,
        long_help = "Print one JSON document on stdout instead of the table: the exact bounds \
of every enclosure (f64, full precision), statuses and reasons. Errors still go to stderr."
    )]
    pub json: bool,
}

/// The robot file of `map` and `report`.
#[derive(Debug, Args)]
pub struct RobotFileArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml; a WireX `.wcrfx` or CASPR `.xml` file is imported on the fly."
    )]
    pub robot: String,

    #[command(flatten)]
    pub tension: TensionArgs,
}

/// `--tension-min` and `--tension-max` (SPEC section 1), on every command that honours them.
#[derive(Args, Debug, Clone, Default)]
pub struct TensionArgs {
    /// Minimum tension of every cable, N (overrides the robot file)
    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::number("a tension >= 0 in N"),
        long_help = "Minimum tension of every cable, in newtons (a number >= 0), replacing the \
robot file's limits (`[tension] min` and the cables' `tension = [min, max]`; default 0). A CC is \
then valid where every tension is proven within its limits, and criterion 1 measures the distance \
to where a tension reaches its minimum or its maximum (SPEC section 1)."
    )]
    pub tension_min: Option<f64>,

    /// Maximum tension of every cable, N (overrides the robot file; `inf` for none)
    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::number("a tension in N, or inf for none"),
        long_help = "Maximum tension of every cable, in newtons (a number >= the minimum, or \
`inf` for no maximum), replacing the robot file's limits (default: none). With a maximum, \
criterion 1 has one more condition per cable: the tension reaching its maximum, shown `(i max)`."
    )]
    pub tension_max: Option<f64>,
}

/// `--dA`, `--dB` and `--drho`: the bounds on the errors of the model (criterion 3), shared by
/// `uncertain` and `report`.
#[derive(Args, Debug, Clone, Default)]
pub struct ModelErrorArgs {
    #[arg(
        long = "dA",
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = values::number(BOUND),
        help = format!("Bound on the anchor coordinates, m (default {})", bounds().anchor),
        long_help = format!("Bound dA in metres on the error of each coordinate of each anchor (world frame): the real anchor lies in A +- dA. Default {}.", bounds().anchor)
    )]
    pub d_anchor: Option<f64>,

    #[arg(
        long = "dB",
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = values::number(BOUND),
        help = format!("Bound on the attachment coordinates, m (default {})", bounds().attachment),
        long_help = format!("Bound dB in metres on the error of each coordinate of each attachment point (platform frame): the real attachment lies in B +- dB. Default {}.", bounds().attachment)
    )]
    pub d_attachment: Option<f64>,

    #[arg(
        long = "drho",
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = values::number(BOUND),
        help = format!("Bound on the cable lengths, m (default {})", bounds().length),
        long_help = format!("Bound drho in metres on the error of each cable length: the real length lies in rho +- drho, rho the nominal length of the nominal model at the nominal pose. Default {}.", bounds().length)
    )]
    pub d_length: Option<f64>,
}

/// The wording of a bad `--dA`, `--dB` or `--drho`.
const BOUND: &str = "a bound in metres";

/// The core's default bounds of criterion 3 (shown in the help).
fn bounds() -> cablerank::criteria::Bounds {
    UncertainOptions::default().bounds
}

impl ModelErrorArgs {
    /// Replace the bounds given on the command line (the core checks their values).
    pub fn apply(&self, b: &mut cablerank::criteria::Bounds) {
        for (v, slot) in [
            (self.d_anchor, &mut b.anchor),
            (self.d_attachment, &mut b.attachment),
            (self.d_length, &mut b.length),
        ] {
            if let Some(x) = v {
                *slot = x;
            }
        }
    }
}

/// Options of `cablerank ccs`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("at").required(true).args(["pose"])))]
pub struct CcsArgs {
    #[command(flatten)]
    pub common: PoseArgs,

    /// Show only the valid configurations
    #[arg(
        long,
        long_help = "Show only the configurations proven valid (in the table and in the JSON). \
Without it, every 6-cable configuration is listed, invalid and undecided ones with their reason."
    )]
    pub valid_only: bool,
}

/// Options of `cablerank rank`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("where").required(true).args(["pose", "path", "circle", "segment", "polyline", "spline", "surface", "disk", "rectangle"])))]
pub struct RankArgs {
    #[command(flatten)]
    pub common: PoseArgs,

    /// Along a path instead of at a pose (see src/paths/)
    #[command(flatten)]
    pub shape: PathArgs,

    /// Over a surface instead of at a pose (see src/surfaces.rs)
    #[command(flatten)]
    pub surface: SurfaceArgs,

    /// One configuration only: six cables, e.g. 3,4,5,6,7,8
    #[arg(
        long,
        value_name = "CABLES",
        value_parser = values::cables(values::SIX_CABLES),
        long_help = "Compute criterion 1 for this cable configuration only: six distinct cable \
numbers (from 1), comma-separated, e.g. --cc 3,4,5,6,7,8. At a pose it must be valid there; \
along a path, a CC not valid on the whole path gets its validity intervals instead of an index; \
over a surface, a certificate that it is not valid on the whole surface."
    )]
    pub cc: Option<::std::vec::Vec<usize>>,

    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = values::number(values::TOL_M),
        help = format!("Width of every distance enclosure, in metres (default {:e})", ReachOptions::default().tol),
        long_help = format!("Absolute width, in metres, that every distance enclosure [lo, hi] must reach \
to be certified; a positive number. Default: {:e}. A distance that cannot reach it within the \
box budget is reported as undecided (not certified), with its current enclosure.", ReachOptions::default().tol)
    )]
    pub tol: Option<f64>,

    /// Search radius R_max in metres (default: diagonal of the anchors' bounding box)
    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        value_parser = values::number(values::RADIUS_M),
        long_help = "Search radius R_max in metres, a positive number. A zero set with no point \
within R_max of the pose is reported as the one-sided `r >= R_max`. Default: the length of the \
diagonal of the anchors' bounding box."
    )]
    pub max_radius: Option<f64>,

    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::count,
        help = format!("Box budget of the branch and bound per distance (default {})", ReachOptions::default().max_boxes),
        long_help = format!("Maximum number of boxes the branch and bound may process for each distance \
(a positive integer). Default: {}. When the budget is exhausted before the tolerance is \
reached, the distance is reported as not certified with the enclosure reached so far.", ReachOptions::default().max_boxes)
    )]
    pub max_boxes: Option<usize>,

    /// Certify only the index: conditions farther than it get a lower bound only
    #[arg(
        long,
        long_help = "Certify the index of each CC (and which condition limits it) but not every \
distance: the conditions are searched nearest first, and each search stops at the best certified \
upper bound of the index found so far, so a condition farther than the index gets the one-sided \
`r >= lo` (printed `>= lo`) instead of a tight enclosure. Faster; the ranking is the same. Along a \
path or over a surface this is always the case."
    )]
    pub index_only: bool,

    /// Tilt-tolerant index r(THETA): valid for every orientation within THETA rad
    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        value_parser = values::number("a rotation radius in radians (e.g. 0.035)"),
        long_help = format!("Criterion 1 when the platform tilts (SPEC section 7): for each valid CC, the \
tilt-tolerant index r(THETA), the radius of the largest ball of positions around the pose in \
which the CC stays valid for every orientation within THETA radians of the nominal one (the \
angle of R R0^T). A certified enclosure (width --tol, default here {:e} m) with a witness: an \
orientation within THETA and a segment of positions on which a condition has a proven sign \
change. r(0) is the index. The lower bound comes, without tension limits, from a branch and bound \
over boxes of positions on a second-order form of the determinants in the orientation (a twelfth \
of the --max-boxes budget per condition), and else \
(or when that bound is below half the upper one) from a branch and bound over boxes of positions \
and orientations (budget --max-boxes, default here {}); it is usually not tight: the output says \
when the enclosure is not certified to --tol. Along a path or over a surface (--path, --circle, --disk, --surface, ...): for each CC valid on the whole carrier, the tilt-tolerant index of the carrier, the largest r such that the CC is valid within r of every carrier point for every orientation within THETA (the witness: an orientation and a segment near a carrier point), and the ranking is by it; --tol and --max-boxes then apply to the carrier's index and to the tilt's. Example: --tilt 0.035 (2 degrees).", TiltOptions::default().tol, TiltOptions::default().max_orientation_boxes)
    )]
    pub tilt: Option<f64>,

    /// Rotation index: the largest tilt (rad) for which each valid CC holds at the pose
    #[arg(
        long,
        long_help = format!("For each valid CC, the rotation index (SPEC section 7): the largest angle \
theta (rad) such that the CC is valid at the pose's position for every orientation within theta \
of the nominal one, as a certified enclosure (width {:e} rad) with a witness: two orientations \
on one ray, one proven valid and one proven not valid. Searched up to 1 rad, budget --max-boxes \
(default here {}) orientation boxes.", TiltOptions::default().rotation_tol, TiltOptions::default().max_rotation_boxes)
    )]
    pub rotation_index: bool,

    /// Along a path: write pictures to FILE.svg or .png (stretches, timeline, index along the path)
    #[arg(long, value_name = "FILE.svg|FILE.png", long_help = crate::paths::plot_help())]
    pub plot: Option<String>,
}

/// The path options, shared by `segments`, `rank` and `plan`: `--path` with `--t`, or a
/// built-in shape (exactly one; the command declares the group).
#[derive(Debug, Args)]
pub struct PathArgs {
    /// The path: three expressions x(t), y(t), z(t) in metres, e.g. 'cos(t), sin(t), 2'
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        requires = "t",
        long_help = "The path of the platform reference point C: three comma-separated expressions \
in the parameter t giving x, y and z in metres, e.g. 'cos(t), sin(t), 2'. The language has \
numbers (2, 0.5, 1e-3), pi, t, + - * / ^ (integer and real powers), unary minus, parentheses \
and the functions sin cos tan exp log sqrt. Needs --t. A syntax error names its column."
    )]
    pub path: Option<String>,

    /// Parameter range a:b, e.g. 0:pi/2 (each end an expression)
    #[arg(
        long = "t",
        value_name = "A:B",
        allow_hyphen_values = true,
        value_parser = values::range,
        long_help = "The parameter range a:b, each end an expression without variables, e.g. \
0:pi/2 or -1:2*pi; a < b. Required with --path; with a shape it restricts the shape's own \
range (the angle in radians for --circle, the distance in metres along --segment and \
--polyline, 0 to n-1 through the n waypoints of --spline). The ends are the doubles nearest \
to their values."
    )]
    pub t: Option<(f64, f64)>,

    /// A horizontal circle: cx,cy,cz,r in metres (t is the angle, default 0:2*pi)
    #[arg(
        long,
        value_name = "CX,CY,CZ,R",
        allow_hyphen_values = true,
        value_parser = values::finite_numbers::<4>(values::CENTRE_RADIUS),
        long_help = "A horizontal circle of centre (cx, cy, cz) and radius r, in metres: \
c(t) = (cx + r cos t, cy + r sin t, cz), t the angle in radians, by default 0:2*pi (the full \
circle); with --t, an arc."
    )]
    pub circle: Option<[f64; 4]>,

    /// A segment: 'x1,y1,z1; x2,y2,z2' in metres (t is the distance from the first point)
    #[arg(
        long,
        value_name = "P;Q",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "A straight segment between two points 'x1,y1,z1; x2,y2,z2' (metres); t is the distance from the first point, in metres."
    )]
    pub segment: Option<::std::vec::Vec<[f64; 3]>>,

    /// A polyline: 'x,y,z; x,y,z; ...' in metres (t is the distance along it)
    #[arg(
        long,
        value_name = "POINTS",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "A polyline through points 'x,y,z; x,y,z; ...' (metres, at least two); t is the distance along it from the first point, in metres."
    )]
    pub polyline: Option<::std::vec::Vec<[f64; 3]>>,

    /// A Catmull-Rom spline through waypoints 'x,y,z; x,y,z; ...' (t from 0 to n-1)
    #[arg(
        long,
        value_name = "POINTS",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "A uniform Catmull-Rom cubic spline through the waypoints 'x,y,z; x,y,z; ...' \
(metres, at least two): C1, through every waypoint, tangent (P[k+1] - P[k-1]) / 2 at inner \
waypoints and one-sided differences at the ends; waypoint k at t = k."
    )]
    pub spline: Option<::std::vec::Vec<[f64; 3]>>,
}

/// The robot, the path and the orientation held along it, shared by `segments` and `plan`
/// (exactly one path option: the group `shape`).
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("shape").required(true).args(["path", "circle", "segment", "polyline", "spline"])))]
pub struct PathQueryArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml."
    )]
    pub robot: String,

    #[command(flatten)]
    pub shape: PathArgs,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        value_parser = values::rpy,
        long_help = "Orientation of the platform, held constant along the path: roll, pitch and yaw in degrees, with R = Rz(yaw) Ry(pitch) Rx(roll). Default: 0,0,0."
    )]
    pub rpy: Option<[f64; 3]>,

    #[command(flatten)]
    pub tension: TensionArgs,
}

/// The surface options of `rank`: `--surface` with `--u` and `--v`, or a built-in shape.
#[derive(Debug, Args)]
pub struct SurfaceArgs {
    /// Over a surface: three expressions x(u,v), y(u,v), z(u,v) in metres, e.g. '1+u*cos(v), u*sin(v), 2'
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        requires_all = ["u", "v"],
        long_help = "A surface swept by the platform reference point C: three comma-separated \
expressions in the parameters u and v giving x, y and z in metres, e.g. '1+u*cos(v), u*sin(v), 2' \
(the disk of radius 0.4 around (1, 0, 2) with --u 0:0.4 --v 0:2*pi). Same language as --path \
(numbers, pi, + - * / ^, sin cos tan exp log sqrt). Needs --u and --v. A syntax error names its \
column."
    )]
    pub surface: Option<String>,

    /// Range of the surface parameter u: a:b (each end an expression), e.g. 0:0.4
    #[arg(
        long = "u",
        value_name = "A:B",
        allow_hyphen_values = true,
        value_parser = values::closed_range,
        long_help = "The range a:b of the surface parameter u, each end an expression without \
variables, a <= b (a single value a:a makes the surface a curve). Required with --surface; with \
--disk or --rectangle it restricts the shape's own range (the distance from the centre in \
metres for --disk, 0 to the radius; the distance from P along PQ for --rectangle)."
    )]
    pub u: Option<(f64, f64)>,

    /// Range of the surface parameter v: a:b, e.g. 0:2*pi
    #[arg(
        long = "v",
        value_name = "A:B",
        allow_hyphen_values = true,
        value_parser = values::closed_range,
        long_help = "The range a:b of the surface parameter v, as --u. Required with --surface; \
with --disk it restricts the angle (radians, default 0:2*pi; a sector), with --rectangle the \
distance from P along PR."
    )]
    pub v: Option<(f64, f64)>,

    /// A horizontal disk: cx,cy,cz,r in metres (u the distance from the centre, v the angle)
    #[arg(
        long,
        value_name = "CX,CY,CZ,R",
        allow_hyphen_values = true,
        value_parser = values::finite_numbers::<4>(values::CENTRE_RADIUS),
        long_help = "The horizontal disk of centre (cx, cy, cz) and radius r, in metres: \
c(u, v) = (cx + u cos v, cy + u sin v, cz), u in [0, r] (m), v in [0, 2*pi] (rad); its rim \
u = r is the circle --circle cx,cy,cz,r with t = v. --u and --v restrict it (an annulus, a \
sector)."
    )]
    pub disk: Option<[f64; 4]>,

    /// A rectangle: 'P; Q; R', a corner and its two neighbours, x,y,z each in metres
    #[arg(
        long,
        value_name = "P;Q;R",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "The rectangle with corner P and the two neighbouring corners Q and R, \
'x,y,z; x,y,z; x,y,z' in metres (the edges PQ and PR must be orthogonal; any orientation): \
c(u, v) = P + u (Q - P)/|PQ| + v (R - P)/|PR|, u in [0, |PQ|] and v in [0, |PR|] in metres. \
E.g. the horizontal square of side 0.8 around (1, 0, 2): --rectangle '0.6,-0.4,2; 1.4,-0.4,2; 0.6,0.4,2'."
    )]
    pub rectangle: Option<::std::vec::Vec<[f64; 3]>>,
}
