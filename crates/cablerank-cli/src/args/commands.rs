//! The options of the commands that have their own module (`segments`, `plan`, `subcc`,
//! `fk`, `uncertain`, `map`, `report`, `workspace`), declared beside the others so that the
//! whole command line reads in one place (the groups they share are in the parent module).
//! Each command's module holds its run and its layout. The defaults the help shows come
//! from the core's `Default`s.

use super::{ModelErrorArgs, PathArgs, PathQueryArgs, PoseArgs, RobotFileArgs, TensionArgs};
use crate::paths::plot_help;
use crate::report::ReportOptions;
use crate::values;
use cablerank::criteria::map::Axis;
use cablerank::criteria::subcc::{SAFE_RADIUS_CAP, SAFE_RADIUS_TOL};
use cablerank::criteria::workspace::{
    DEFAULT_CELLS_PER_SIDE, DEFAULT_CELLS_PER_SIDE_3D, DEFAULT_MAX_CELLS, DEFAULT_RESOLUTION,
};
use cablerank::criteria::{
    FkOptions, PlanOptions, ReachOptions, SegmentOptions, SubccOptions, UncertainOptions,
};
use clap::Args;
use std::time::Duration;

/// Options of `cablerank segments`.
#[derive(Debug, Args)]
pub struct SegmentsArgs {
    #[command(flatten)]
    pub query: PathQueryArgs,

    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = values::number("a positive tolerance on the parameter (e.g. 1e-10)"),
        help = format!("Width of each certified end enclosure, in units of t (default {:e})", SegmentOptions::default().tol),
        long_help = format!("Largest width, in units of the parameter t, of the certified enclosure of each crossing (where a determinant changes sign); a positive number. Default: {:e}.", SegmentOptions::default().tol)
    )]
    pub tol: Option<f64>,

    #[arg(
        long,
        value_name = "N",
        value_parser = values::count,
        help = format!("Budget of parameter boxes (default {})", SegmentOptions::default().max_boxes),
        long_help = format!("Maximum number of parameter boxes processed; when it runs out, what is left is reported undecided. Default: {}.", SegmentOptions::default().max_boxes)
    )]
    pub max_boxes: Option<usize>,

    #[arg(
        long,
        value_name = "SECONDS",
        value_parser = values::seconds(1e9, "a positive number of seconds (at most 1e9)"),
        help = format!("Time budget in seconds (default {})", default_seconds()),
        long_help = format!("Wall-clock budget in seconds; when it runs out, what is left is reported undecided (like the box budget). Default: {}.", default_seconds())
    )]
    pub time_limit: Option<std::time::Duration>,

    /// Print a JSON document instead of the table
    #[arg(
        long,
        long_help = "Print one JSON document on stdout instead of the table: every configuration with its validity intervals (each end an enclosure {lo, hi} with `certified` and the `conditions` that vanish there), its certified crossings and its undecided stretches."
    )]
    pub json: bool,

    /// Write pictures to FILE.svg (or .png): the path with each CC's valid stretches, and a timeline
    #[arg(
        long,
        value_name = "FILE.svg|FILE.png",
        long_help = plot_help()
    )]
    pub plot: Option<String>,
}

/// Options of `cablerank plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    #[command(flatten)]
    pub query: PathQueryArgs,

    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = values::number("a margin >= 0 in metres (e.g. 0.05)"),
        help = format!("Margin added to the length of the cables outside the CC, in metres (default {})", PlanOptions::default().slack_margin),
        long_help = format!("For each portion, the cables outside its CC are commanded to their largest length over the portion (a certified upper bound of |c(t) + R B_j - A_j|) plus this margin in metres, so that they stay slack. Default: {}.", PlanOptions::default().slack_margin)
    )]
    pub slack_margin: Option<f64>,

    #[arg(
        long,
        value_name = "N",
        value_parser = values::integer("a positive integer"),
        help = format!("Grid steps along the path for the choice of the CCs (default {})", PlanOptions::default().grid),
        long_help = format!("The schedule is chosen on a grid of N equal parameter steps (switches at grid points, portions at least one step long); each portion is then certified. Default: {}.", PlanOptions::default().grid)
    )]
    pub grid: Option<usize>,

    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = values::number(values::TOL_M),
        help = format!("Width of each portion's index enclosure, in metres (default {:e})", PlanOptions::default().reach.tol),
        long_help = format!("Absolute width, in metres, of the certified enclosure of each portion's index. Default: {:e}.", PlanOptions::default().reach.tol)
    )]
    pub tol: Option<f64>,

    /// Print a JSON document instead of the table
    #[arg(
        long,
        long_help = "Print one JSON document: the portions with their parameter range, CC, certified index, argmin and the commanded lengths of the other cables."
    )]
    pub json: bool,
}

/// Options of `cablerank subcc`.
#[derive(Debug, Args)]
pub struct SubccArgs {
    #[command(flatten)]
    pub common: PoseArgs,

    /// The CC to analyse: 6 cables, comma-separated (default: every valid CC)
    #[arg(
        long,
        value_name = "C1,..,C6",
        value_parser = values::cables("six cable numbers separated by commas (e.g. 3,4,5,6,7,8)"),
        long_help = "The cable configuration to analyse: six distinct cable numbers (from 1), \
comma-separated, e.g. `--cc 3,4,5,6,7,8`. It must be proven valid at the pose. Default: every \
CC proven valid at the pose."
    )]
    pub cc: Option<::std::vec::Vec<usize>>,

    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        value_parser = values::number(values::RADIUS_M0),
        help = format!("Radius of the ball of positions, m (default {})", SubccOptions::default().radius),
        long_help = format!("Radius in metres of the ball of positions |c' - c| <= R searched around the \
nominal position (default {}).", SubccOptions::default().radius)
    )]
    pub radius: Option<f64>,

    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        value_parser = values::number(values::ANGLE_RAD),
        help = format!("Largest rotation angle, rad (default {})", SubccOptions::default().max_rotation),
        long_help = format!("Largest rotation angle in radians of R' R^T searched around the nominal \
orientation, in [0, 3) (default {}).", SubccOptions::default().max_rotation)
    )]
    pub max_rotation: Option<f64>,

    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::count,
        help = format!("Box budget of the search (default {})", SubccOptions::default().max_boxes),
        long_help = format!("Maximum number of boxes the certified search may process (a positive \
integer, default {}): for each CC with `--engine fk`, for each subset with `--engine direct`. A \
subset not decided within it is `undecided`, with the boxes left.", SubccOptions::default().max_boxes)
    )]
    pub max_boxes: Option<usize>,

    #[arg(
        long,
        value_name = "ENGINE",
        value_parser = ["fk", "direct"],
        help = "Search method: fk (default) or direct",
        long_help = "How criterion 2 is searched; both are certified and answer the same question. \
`fk` (default): the forward kinematics' search (`cablerank fk`) restricted to the CC's six cables, \
their exact lengths at the pose and the region, one search for all 62 subsets at once. `direct`: a \
pruning by the 6-cable statics, then each subset's own system (the method of earlier versions, \
kept as an independent check)."
    )]
    pub engine: Option<String>,

    /// Also compute the largest radius for which each CC is safe
    #[arg(
        long,
        long_help = "Also compute, for each CC, an enclosure [lo, hi] of the largest radius for \
which it is safe (rotation bound unchanged), up to --safe-radius-cap, by bisection on proven \
verdicts: safe at lo is proven, and a certified sub-CC solution lies within hi."
    )]
    pub safe_radius: bool,

    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        value_parser = values::number(values::RADIUS_M),
        help = format!("Cap of the safe radius search, m (default {SAFE_RADIUS_CAP})"),
        long_help = format!("Largest radius, in metres, tried by --safe-radius (default {SAFE_RADIUS_CAP}).")
    )]
    pub safe_radius_cap: Option<f64>,

    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = values::number("a positive tolerance in metres"),
        help = format!("Width of the safe radius enclosure, m (default {SAFE_RADIUS_TOL:e})"),
        long_help = format!("The bisection of --safe-radius stops when hi - lo is at most this, in metres (default {SAFE_RADIUS_TOL:e}).")
    )]
    pub safe_radius_tol: Option<f64>,
}

/// Options of `cablerank fk`.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(value_name = "ROBOT")]
    pub robot: String,

    /// The cable lengths, m: one per cable, comma-separated
    #[arg(
        long,
        value_name = "L1,..,Lm",
        allow_hyphen_values = true,
        value_parser = values::numbers("comma-separated numbers in metres"),
        long_help = "The commanded cable lengths in metres, one per cable in the order of the \
robot file, comma-separated. Each is taken as the exact double written. Either --lengths or \
--from-pose."
    )]
    pub lengths: Option<::std::vec::Vec<f64>>,

    /// Set the lengths from the inverse kinematics at this position, x,y,z in m
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        value_parser = values::xyz,
        long_help = "Set the lengths from the inverse kinematics at this position (with --rpy): \
the cables of --cc at their lengths there (the nearest double), every other cable longer by \
--slack, which is what `cablerank plan` commands."
    )]
    pub from_pose: Option<[f64; 3]>,

    /// Orientation of --from-pose (roll,pitch,yaw, degrees), and centre of --max-rotation
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true, value_parser = values::rpy)]
    pub rpy: Option<[f64; 3]>,

    /// The CC whose cables are at their lengths with --from-pose (6 cables)
    #[arg(long, value_name = "C1,..,C6", value_parser = values::cables("six cable numbers separated by commas"))]
    pub cc: Option<::std::vec::Vec<usize>>,

    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    #[arg(value_parser = values::number("a non-negative length in metres"))]
    #[arg(help = format!("Extra length of the cables outside --cc with --from-pose, m (default {})", PlanOptions::default().slack_margin))]
    pub slack: Option<f64>,

    /// Restrict the positions: xmin:xmax,ymin:ymax,zmin:zmax (m)
    #[arg(
        long,
        value_name = "X0:X1,Y0:Y1,Z0:Z1",
        allow_hyphen_values = true,
        value_parser = values::region,
        long_help = "Restrict the positions of C to this box (metres). Without it the search \
covers every position the lengths allow (the intersection of the balls of radius \
l_i + |B_i| around the anchors). Required with --geometric."
    )]
    pub region: Option<[[f64; 2]; 3]>,

    /// Restrict the orientations to within this angle (rad) of --rpy
    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        value_parser = values::number(values::ANGLE_RAD),
        long_help = "Restrict the orientations to those whose rotation angle from the --rpy \
orientation (identity by default) is at most THETA radians. Without it every orientation \
(all of SO(3)) is searched."
    )]
    pub max_rotation: Option<f64>,

    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = values::count)]
    #[arg(help = format!("Box budget (default {})", FkOptions::default().max_boxes))]
    pub max_boxes: Option<usize>,

    #[arg(
        long,
        value_name = "S",
        allow_hyphen_values = true,
        value_parser = values::seconds(f64::MAX, "a positive number of seconds"),
        help = format!("Time budget in seconds (default {})", crate::fk::TIME_LIMIT.as_secs()),
        long_help = format!("Wall-clock budget in seconds (default {}). What it leaves open is listed \
as undecided boxes (the reason says time limit) and the search is not complete.", crate::fk::TIME_LIMIT.as_secs())
    )]
    pub time_limit: Option<Duration>,

    /// Tuning knob (hidden): the box size below which the shared pruning applies the set test
    #[arg(
        long,
        hide = true,
        value_name = "W",
        allow_hyphen_values = true,
        value_parser = values::number("a positive width in metres")
    )]
    pub set_width: Option<f64>,

    /// The geometric forward kinematics of a 6-leg Gough-Stewart platform
    #[arg(
        long,
        long_help = "The geometric variant (SPEC section 8): a 6-cable robot read as a \
Gough-Stewart platform, lengths only (no statics, no slackness, legs in any direction): every \
pose with C in --region (required) and any orientation where each leg has its length. At most \
40 solutions exist."
    )]
    pub geometric: bool,

    /// Print a JSON document instead of the table
    #[arg(long)]
    pub json: bool,

    /// Also draw the robot at each equilibrium to FILE.svg or .png (taut cables solid)
    #[arg(
        long,
        value_name = "FILE.svg|FILE.png",
        long_help = "Also write a picture to FILE.svg (or FILE.png, rasterised): the robot seen \
from above at each equilibrium found (at most 6, in the order listed; the midpoints of the \
certified enclosures, drawn in floating point), the taut cables solid in their colours, the slack \
ones dashed, each titled with its taut set, position, rpy and stability. Not with --geometric."
    )]
    pub plot: Option<String>,
}

/// Options of `cablerank uncertain`.
#[derive(Debug, Args)]
pub struct UncertainArgs {
    #[command(flatten)]
    pub common: PoseArgs,

    #[command(flatten)]
    pub shape: PathArgs,

    /// Over a surface instead of at a pose or along a path
    #[command(flatten)]
    pub surface: crate::args::SurfaceArgs,

    /// The CC to analyse: 6 cables, comma-separated (default: every valid CC, ranked by margin)
    #[arg(
        long,
        value_name = "C1,..,C6",
        value_parser = values::cables(values::SIX_CABLES),
        long_help = "The cable configuration to analyse: six distinct cable numbers (from 1), \
comma-separated, e.g. `--cc 3,4,5,6,7,8`. Default (at a pose): every CC proven valid at the \
pose, each with its margin (--max-scale implied), best margin first. Required along a path."
    )]
    pub cc: Option<::std::vec::Vec<usize>>,

    #[command(flatten)]
    pub model_errors: ModelErrorArgs,

    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        value_parser = values::number("a radius in metres"),
        help = format!("Radius of the neighbourhood of the real pose, m (default {})", UncertainOptions::default().ball),
        long_help = format!("The real pose is the forward-kinematics solution near the nominal one: each \
coordinate of its position within R metres of the nominal position (default {}), and its \
orientation within --ball-rotation. Real poses beyond it are not considered (SPEC section 5); \
the output says when the enclosure of the real poses reaches its edge.", UncertainOptions::default().ball)
    )]
    pub ball: Option<f64>,

    /// Bound on each angle of the rotation offset, rad (default: ball / largest |B_j| of the CC)
    #[arg(
        long,
        value_name = "RAD",
        allow_hyphen_values = true,
        value_parser = values::number(values::ANGLE_RAD),
        long_help = "Bound in radians on each angle of the rotation offset delta of the real pose, \
R = R0 Rz(delta_3) Ry(delta_2) Rx(delta_1). Default: --ball divided by the largest distance of an \
attachment of the CC from C (the rotation that moves no attachment by more than about --ball)."
    )]
    pub ball_rotation: Option<f64>,

    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = values::number("a length in metres"),
        help = format!("Extra length commanded to the cables outside the CC, m (default {})", UncertainOptions::default().slack_margin),
        long_help = format!("The cables outside the CC are commanded their nominal length plus this margin \
(metres, default {}) so that they stay slack; for a robust CC the output says, per cable, \
whether it is proven slack at every real pose, and a margin that suffices.", UncertainOptions::default().slack_margin)
    )]
    pub slack_margin: Option<f64>,

    /// Also compute the largest uniform scale of (dA, dB, drho) keeping the CC robust
    #[arg(
        long,
        long_help = "Also compute an enclosure [lo, hi] of the largest factor s such that the CC \
stays certified robust with bounds s*(dA, dB, drho): robust at lo is proven; not robust at hi \
is proven by a witness (hi absent: not proven up to the cap, or undecided above lo). Bisection \
on proven verdicts, to the relative precision --scale-tol."
    )]
    pub max_scale: bool,

    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = values::number("a relative precision in (0, 1)"),
        help = format!("Relative precision of --max-scale (default {})", UncertainOptions::default().scale_tol),
        long_help = format!("The --max-scale bisection stops when (hi - lo) <= T lo (default {}).", UncertainOptions::default().scale_tol)
    )]
    pub scale_tol: Option<f64>,

    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::count,
        help = format!("Box budget of one verdict (default {})", UncertainOptions::default().max_boxes),
        long_help = format!("Maximum number of parameter boxes of one verdict (a positive integer, default \
{} at a pose, {} along a path; each step of --max-scale gets a twentieth). A verdict not \
reached within it is `undecided`, with the reason.", UncertainOptions::default().max_boxes, UncertainOptions::PATH_MAX_BOXES)
    )]
    pub max_boxes: Option<usize>,

    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::integer("a non-negative integer"),
        help = format!("Extra boxes to tighten the tension enclosures of a robust CC (default {})", UncertainOptions::default().tighten_boxes),
        long_help = format!("Once the CC is proven robust, spend up to N more parameter boxes (a \
non-negative integer, default {}) bisecting the proven boxes whose tension lower bounds are \
furthest below a floating-point estimate of the worst case, so that the reported tension \
enclosures are tighter (every bound stays proven). At a pose (the direct method) the \
bisection stops once every lower bound is within 10% of the float worst case; about 30 ms of \
CPU per box there (300 boxes bring the paper's case within 10%), about 1.5 ms per box of the \
relaxation along paths.", UncertainOptions::default().tighten_boxes)
    )]
    pub tighten_boxes: Option<usize>,
}

/// Options of `cablerank map`.
#[derive(Debug, Args)]
pub struct MapArgs {
    #[command(flatten)]
    pub file: RobotFileArgs,

    /// x values: lo:hi:n (m), or one value
    #[arg(
        long,
        value_name = "LO:HI:N",
        allow_hyphen_values = true,
        value_parser = values::axis,
        long_help = "The x values of the grid: `lo:hi:n`, n equally spaced values from lo to hi in metres (both included), e.g. `-6:6:121`; or one value, e.g. `0`."
    )]
    pub x: Axis,

    /// y values: lo:hi:n (m), or one value
    #[arg(
        long,
        value_name = "LO:HI:N",
        allow_hyphen_values = true,
        value_parser = values::axis,
        long_help = "The y values of the grid, as --x, e.g. `-4:4:81`."
    )]
    pub y: Axis,

    /// z values: one value (a horizontal slice) or lo:hi:n (a 3D box), m
    #[arg(
        long,
        value_name = "Z|LO:HI:N",
        allow_hyphen_values = true,
        value_parser = values::axis,
        long_help = "The z values of the grid, as --x: one value for a horizontal slice (`--z 2`), or `lo:hi:n` for a 3D box."
    )]
    pub z: Axis,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        value_parser = values::rpy,
        long_help = "Orientation of the platform at every grid point: roll, pitch and yaw in degrees, with R = Rz(yaw) Ry(pitch) Rx(roll). Default: 0,0,0."
    )]
    pub rpy: Option<[f64; 3]>,

    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        value_parser = values::number(values::TOL_M),
        help = format!("Width of every index enclosure, in metres (default {:e})", ReachOptions::default().tol),
        long_help = format!("Absolute width, in metres, that the index enclosure of a CC must reach to be certified (as `cablerank rank --tol`). Default: {:e}.", ReachOptions::default().tol)
    )]
    pub tol: Option<f64>,

    /// Search radius R_max in metres (default: diagonal of the anchors' bounding box)
    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        value_parser = values::number(values::RADIUS_M),
        long_help = "Search radius R_max of criterion 1 in metres (as `cablerank rank --max-radius`)."
    )]
    pub max_radius: Option<f64>,

    #[arg(
        long,
        value_name = "N",
        value_parser = values::count,
        help = format!("Box budget of the branch and bound per distance (default {})", ReachOptions::default().max_boxes),
        long_help = "Maximum number of boxes per distance (as `cablerank rank --max-boxes`)."
    )]
    pub max_boxes: Option<usize>,

    /// Write every point to FILE: .csv or .npz (by the extension)
    #[arg(
        long,
        value_name = "FILE",
        long_help = "Write every grid point to FILE, by its extension:\n\
.csv: one line per point in grid order (x fastest, then y, then z), columns \
x,y,z,valid_ccs,best_cc,index_lo,index_hi,status; best_cc is the cables separated by spaces, \
index_hi is `inf` when only index >= R_max is proven, empty fields where there is no valid CC.\n\
.npz (numpy.load): axes `x`, `y`, `z` (m) and arrays of shape (nz, ny, nx): `valid_ccs` (int64), \
`best_cc` (int64, the best CC's position in the lexicographic order of the 6-cable \
configurations from 0, -1 for none), `best_cables` (int64, shape (nz, ny, nx, 6), 0 for none), \
`index_lo`, `index_hi` (float64, m; NaN for none, hi = inf when only index >= lo is proven), \
`best_certified` (bool) and `status` (uint8: 0 ok, 1 undecided, 2 no_valid_cc, 3 outside, \
4 not_computed)."
    )]
    pub data: Option<String>,

    /// Write a heat map of the best index, best-CC regions outlined, to FILE (.png)
    #[arg(
        long,
        value_name = "FILE",
        long_help = "Write a picture of a horizontal slice (the first z) to FILE (.png): one \
cell per grid point, x to the right and y up, coloured by the certified lower bound of the best \
CC's index (dark blue 0 to yellow at the largest value of the map), black lines between cells \
whose best CC differs; grey: no valid CC, white: outside, red: undecided, black: not computed; \
with axes in metres, a title, a legend of these colours and a colour bar of the index."
    )]
    pub out: Option<String>,

    /// Run a long job (over 1000000 points) without asking
    #[arg(
        long,
        long_help = "Run a map of more than 1000000 points (hours of computation): without --yes such a map is refused with an estimate of its time. A map whose --data .npz, --out or --json would not fit in the available memory is refused whatever --yes says (--data .csv is streamed to the file and needs no memory per point)."
    )]
    pub yes: bool,

    /// Print a JSON document instead of the summary
    #[arg(
        long,
        long_help = "Print one JSON document on stdout instead of the summary: the grid, the counts, and every point with its status, valid CCs, best CC, index enclosure {lo, hi} (exact bounds), best_certified and reason."
    )]
    pub json: bool,
}

/// Options of `cablerank report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    #[command(flatten)]
    pub file: RobotFileArgs,

    /// Position of the platform reference point: x,y,z in metres
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        required = true,
        value_parser = values::position,
        long_help = "Position of the platform reference point C in the world frame, x,y,z in metres (e.g. --pose 0,1,2): the pose of the CC tables (enumeration, criterion 1, criterion 2) and of the top view."
    )]
    pub pose: Option<values::Position>,

    /// Orientation: roll,pitch,yaw in degrees (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        value_parser = values::rpy,
        long_help = "Orientation of the platform, roll, pitch and yaw in degrees (R = Rz(yaw) Ry(pitch) Rx(roll)), held constant at the pose and along the path. Default: 0,0,0."
    )]
    pub rpy: Option<[f64; 3]>,

    /// Along a path too (optional): --path with --t, or a shape
    #[command(flatten)]
    pub shape: PathArgs,

    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        value_parser = values::number(values::RADIUS_M0),
        help = format!("Criterion 2: radius of the ball of positions, m (default {})", ReportOptions::default().subcc.radius),
        long_help = format!("Criterion 2: radius in metres of the ball of positions searched around the pose (default {}), as `cablerank subcc --radius`.", ReportOptions::default().subcc.radius)
    )]
    pub radius: Option<f64>,

    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        value_parser = values::number(values::ANGLE_RAD),
        help = format!("Criterion 2: largest rotation angle, rad (default {})", ReportOptions::default().subcc.max_rotation),
        long_help = format!("Criterion 2: largest rotation angle in radians searched around the orientation (default {}), as `cablerank subcc --max-rotation`.", ReportOptions::default().subcc.max_rotation)
    )]
    pub max_rotation: Option<f64>,

    /// Criterion 3: the bounds on the errors of the model, as `cablerank uncertain`
    #[command(flatten)]
    pub model_errors: ModelErrorArgs,

    #[arg(
        long,
        value_name = "N",
        allow_hyphen_values = true,
        value_parser = values::count,
        help = format!("Criterion 3: box budget of each CC's verdict (default {})", ReportOptions::default().uncertain.max_boxes),
        long_help = format!("Criterion 3: the maximum number of parameter boxes of each valid CC's verdict (a \
positive integer, default {}), as `cablerank uncertain --max-boxes`. A verdict not reached \
within it is shown as undecided, with the reason.", ReportOptions::default().uncertain.max_boxes)
    )]
    pub max_boxes: Option<usize>,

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

/// Options of `cablerank workspace`.
#[derive(Debug, Args)]
pub struct WorkspaceArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(value_name = "ROBOT")]
    pub robot: String,

    /// Height of the horizontal rectangle, m (a slice)
    #[arg(
        long,
        value_name = "Z",
        allow_hyphen_values = true,
        conflicts_with = "zrange",
        required_unless_present = "zrange",
        value_parser = values::finite("a height in metres"),
        long_help = "Height z of the horizontal rectangle, in metres (a 2D slice: areas in m^2)."
    )]
    pub z: Option<f64>,

    /// A box instead of a slice: z from LO to HI, m (volumes)
    #[arg(
        long,
        value_name = "LO:HI",
        allow_hyphen_values = true,
        value_parser = values::interval,
        long_help = "A 3D box instead of a slice: z from LO to HI in metres (volumes in m^3; the picture shows horizontal slices)."
    )]
    pub zrange: Option<(f64, f64)>,

    /// x range LO:HI, m (default: the anchors' range)
    #[arg(long, value_name = "LO:HI", allow_hyphen_values = true, value_parser = values::interval)]
    pub x: Option<(f64, f64)>,

    /// y range LO:HI, m (default: the anchors' range)
    #[arg(long, value_name = "LO:HI", allow_hyphen_values = true, value_parser = values::interval)]
    pub y: Option<(f64, f64)>,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(long, value_name = "R,P,Y", allow_hyphen_values = true, value_parser = values::rpy)]
    pub rpy: Option<[f64; 3]>,

    /// Only these CCs (six cables from 1, e.g. 3,4,5,6,7,8; repeat the option for more)
    #[arg(long, value_name = "CABLES", value_parser = values::cables(values::SIX_CABLES))]
    pub cc: Vec<::std::vec::Vec<usize>>,

    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = values::positive(LENGTH))]
    #[arg(help = format!("Boundary cells are at most this wide, m (default {DEFAULT_RESOLUTION})"))]
    pub resolution: Option<f64>,

    #[arg(long, value_name = "M", allow_hyphen_values = true, value_parser = values::positive(LENGTH))]
    #[arg(help = format!("Cells where a CC is valid are split down to this width for the index, m (default: longest side / {DEFAULT_CELLS_PER_SIDE}, / {DEFAULT_CELLS_PER_SIDE_3D} for a box)"))]
    pub max_cell: Option<f64>,

    #[arg(long, value_name = "N", value_parser = values::count)]
    #[arg(help = format!("Budget: cells examined in all (default {DEFAULT_MAX_CELLS}); the rest is reported not computed"))]
    pub max_cells: Option<usize>,

    /// Cap of the index's lower bound R_max, m (default: the anchors' box diagonal)
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = values::positive(LENGTH))]
    pub max_radius: Option<f64>,

    /// Tilt THETA, rad: inside only where the CC is valid for every orientation within THETA
    #[arg(
        long,
        value_name = "THETA",
        allow_hyphen_values = true,
        value_parser = values::number("a rotation radius in radians in [0, 3)"),
        long_help = "Tilt (SPEC section 7), in radians, in [0, 3): a cell is inside for a CC only \
where it is proven valid at every point of the cell and every orientation within THETA of --rpy \
(the Cayley matrices of |q_k| <= tan(THETA/2), a superset of those orientations), outside where \
it is proven invalid at every point at the nominal orientation; the band between stays boundary \
at --resolution. The index bound of a cell is then the tilt-tolerant one, r(THETA). Example: \
--tilt 0.035 (2 degrees)."
    )]
    pub tilt: Option<f64>,

    /// Write the cells to FILE: .npz, .csv or .geojson (by the extension)
    #[arg(
        long,
        value_name = "FILE",
        long_help = "Write every cell to FILE, by its extension:\n\
.npz (numpy.load): `lo`, `hi` (float64, shape (n, 3), m: the cell's corners), `status` (uint8, \
shape (n, k): per CC, 0 inside, 1 outside, 2 boundary, 3 not_computed), `ccs` (int64, (k, 6), \
cables from 1), `best` (int64, (n,): the best CC's row in `ccs`, -1 for none), `index_lo` \
(float64, (n,), m: its certified lower bound of the index over the cell, NaN for none).\n\
.csv: one line per cell, x_lo,x_hi,y_lo,y_hi,z_lo,z_hi,inside,boundary,best_cc,index_lo; inside \
and boundary list the CCs (cables joined by '-', CCs separated by spaces).\n\
.geojson: a FeatureCollection, one Polygon per cell (x, y in m) with the properties z_lo, z_hi, \
inside, boundary (lists of CCs), best_cc and index_lo."
    )]
    pub data: Option<String>,

    /// Write the picture to FILE (.png): the best CC per cell and its index bound
    #[arg(long, value_name = "FILE")]
    pub out: Option<String>,

    /// Tension limits: a cell is inside for a CC only where every tension is proven within
    /// them, outside where one is proven beyond a limit on the whole cell.
    #[command(flatten)]
    pub tension: TensionArgs,

    /// Print a JSON document instead of the summary
    #[arg(long)]
    pub json: bool,
}

/// The default time budget of `segments` in seconds, as the help shows it.
fn default_seconds() -> String {
    SegmentOptions::default()
        .time_limit
        .map_or_else(|| "none".into(), |d| d.as_secs_f64().to_string())
}

/// The wording of a bad `--resolution`, `--max-cell` or `--max-radius` of `workspace`.
const LENGTH: &str = "a positive length in metres";
