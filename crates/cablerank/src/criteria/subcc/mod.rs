//! Criterion 2 (SPEC section 4): for a CC `S` valid at a nominal pose, with the lengths
//! `rho_j` of its cables fixed at their nominal values, is there a pose near the nominal
//! one where only a proper subset `S'` of the cables holds the platform (each of `S'` at its
//! length, in equilibrium with non-negative tensions, every other cable of `S` slack)?
//!
//! # Formulation
//! Unknowns (`6 + |S'|`): the displacement `d = c' - c` (m), the Cayley–Gibbs–Rodrigues
//! (CGR) vector `g` of the rotation `R' R^T` (dimensionless) and the unnormalised tensions
//! `t_j = tau_j / rho_j` (N/m) of the cables of `S'`. With `q_j = R(g) R B_j` and
//! `p_j = c + d + q_j - a_j` (`= b'_j - a_j`):
//! - lengths: `p_j . p_j - rho_j^2 = 0` for `j` in `S'`;
//! - equilibrium (SPEC: `W_S' tau = F`, `u_j = p_j / rho_j`): `sum t_j p_j = f` and
//!   `sum t_j q_j x (c + d - a_j) = (R(g) R G) x f` (using `q_j x q_j = 0`), `f = m (0,0,-g)`;
//! - `t_j >= 0` (the variable's domain), slack: `p_j . p_j - rho_j^2 <= 0` for `j` in
//!   `S \ S'`; with tension limits (SPEC section 1) the domain is `min_j / rho_j <= t_j <=
//!   max_j / rho_j` (an outer enclosure; a solution counts only when its tensions are proven
//!   within the limits, else it is undecided);
//! - region: `d . d <= R^2` and `g . g <= tan^2(theta_max / 2)`.
//!
//! # Rotation parametrisation
//! `R(g) = ((1 - g.g) I + 2 g g^T + 2 [g]x) / (1 + g.g)` is the rotation of angle `theta` about
//! the unit axis `n` for `g = tan(theta/2) n`: every rotation of angle `< pi` has exactly
//! one CGR vector, the map is rational (no trigonometry, no singularity near the identity)
//! and `|g| = tan(theta/2)` is increasing on `[0, pi)`, so `theta <= theta_max` (for
//! `theta_max < pi`) is exactly `|g| <= tan(theta_max/2)`. The bound is an interval constant
//! (inari's `tan`, outward): a solution is reported only if `g.g <= tan^2` is proven for the
//! lower end, a box excluded only if `g.g > tan^2` is proven for the upper end. The region in
//! the `g` coordinates is a ball of radius `~theta_max/2`, the box `[-T, T]^3` around it.
//!
//! # Engines
//! By default (`Engine::Fk`, file `via_fk`) criterion 2 is the forward kinematics' search
//! (SPEC section 8) restricted to the CC's six cables, their exact lengths and the region:
//! one search answers all 62 subsets. The method below (`Engine::Direct`) is kept as an
//! independent check (`tests/subcc.rs` compares the two).
//!
//! # Method (direct engine)
//! 1. Prune for all subsets at once: over a box of poses in the region, the 6-cable
//!    system `M_S(X') t = F(X')` is solved with interval Gaussian elimination. If every
//!    matrix in the enclosure is regular and every `t_j > 0`, no subset has a solution in
//!    the box: an equilibrium of `S'` padded with zeros would solve the 6-cable system,
//!    whose only solution has no zero. The region is bisected (a bounded number of times);
//!    the boxes left go on to step 2.
//! 2. Per subset, the same enclosure also excludes a box where a dropped cable's 6-cable
//!    tension is proven nonzero, or a kept one's proven negative, and it narrows the
//!    tensions of the kept cables (they are the 6-cable tensions); then the general solver
//!    (`solve::solver`: this contractor, HC4 and Krawczyk, smear bisection) decides the box:
//!    no solution, a zero proven by Krawczyk with every inequality checked on it, or
//!    undecided. The slack inequalities are what rules out the 5-cable equilibrium found
//!    near a zero-tension boundary (it needs the dropped cable longer than `rho_j`).
//!
//! Files: this one holds the options, the results and the entry points (`subcc`,
//! `subcc_all`); `via_fk` the default engine; `system` the geometry of a CC, the CGR rotation and the equations (the
//! 6-cable statics as expressions of the pose, the systems of each subset); `search` the
//! two steps of the method (the shared pruning, then each subset by the general solver);
//! `radius` the largest safe radius by bisection on proven verdicts; `tests` the unit tests.
//!
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`.

mod radius;
mod search;
mod system;
#[cfg(test)]
mod tests;
mod via_fk;

pub use radius::{safe_radius, SafeRadius, SAFE_RADIUS_CAP, SAFE_RADIUS_TOL};
use search::{prune, solve_subset, subsets};
use system::{CcGeometry, Statics};

use crate::error::{check_argument, check_boxes, Error, Result, Source};
use crate::interval::{IBox, Interval};
use crate::robot::Robot;
use crate::solve::solver::SolveStatus;
use crate::statics::{self, check_cc, configurations, Pose, Status};
use std::time::{Duration, Instant};

options! {
    /// Options of criterion 2.
    #[derive(Debug, Clone, Copy)]
    pub struct SubccOptions {
        /// Radius of the ball of positions around the nominal one, m (default 0.03).
        pub radius: f64 = 0.03,
        /// Largest rotation angle of `R' R^T`, rad (default 0.1; less than pi).
        pub max_rotation: f64 = 0.1,
        /// Box budget: of the whole search with [`Engine::Fk`], per subset with
        /// [`Engine::Direct`] (default 2,000,000).
        pub max_boxes: usize = 2_000_000,
        /// Box budget of the direct engine's shared pruning step (default 256).
        pub prune_boxes: usize = 256,
        /// Time limit: of the whole search with [`Engine::Fk`], per subset with
        /// [`Engine::Direct`] (default: none).
        pub time_limit: Option<Duration> = None,
        /// The method (default [`Engine::Fk`]).
        pub engine: Engine = Engine::Fk,
    }
}

/// How criterion 2 is searched. Both are certified and answer the same question; they
/// share no search code, so each checks the other (a test compares them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// The forward kinematics' search restricted to the CC's cables and the region
    /// (SPEC section 8; `via_fk`): one search for every subset at once.
    Fk,
    /// The pruning by the 6-cable statics, then each subset's own system (`search`).
    Direct,
}

impl Engine {
    pub fn as_str(&self) -> &'static str {
        match self {
            Engine::Fk => "fk",
            Engine::Direct => "direct",
        }
    }
}

impl SubccOptions {
    fn check(&self) -> Result<()> {
        check_argument(
            self.radius.is_finite() && self.radius >= 0.0,
            "radius",
            "a non-negative radius in metres",
            self.radius,
        )?;
        check_argument(
            self.max_rotation.is_finite() && self.max_rotation >= 0.0 && self.max_rotation < 3.0,
            "max_rotation",
            "an angle in radians in [0, 3)",
            self.max_rotation,
        )?;
        check_boxes(self.max_boxes)
    }
}

/// The answer for one subset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SubsetResult {
    /// Certified: no pose of the region is a solution.
    NoSolution,
    /// At least one solution is certified (existence and uniqueness in a small box).
    Solution,
    /// Neither: some boxes are left undecided and no solution was proven.
    Undecided,
}

impl SubsetResult {
    /// `Solution` when one is certified, else `NoSolution` when the search is complete,
    /// else `Undecided`.
    fn of(solutions: &[SubccSolution], complete: bool) -> SubsetResult {
        if !solutions.is_empty() {
            SubsetResult::Solution
        } else if complete {
            SubsetResult::NoSolution
        } else {
            SubsetResult::Undecided
        }
    }

    pub fn as_str(&self) -> &'static str {
        match self {
            SubsetResult::NoSolution => "no_solution",
            SubsetResult::Solution => "solution",
            SubsetResult::Undecided => "undecided",
        }
    }
}

/// The verdict for a CC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Every subset certified without solution in the region.
    Safe,
    /// Some subset has a certified solution.
    Unsafe,
    /// No solution proven, but some subset undecided.
    Undecided,
}

impl Verdict {
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::Safe => "safe",
            Verdict::Unsafe => "unsafe",
            Verdict::Undecided => "undecided",
        }
    }
}

/// A certified sub-CC solution: the system has exactly one solution in the solver's
/// uniqueness box, and it lies in the boxes below, which satisfy every inequality.
#[derive(Debug, Clone)]
pub struct SubccSolution {
    /// Position of `C`, world frame, m.
    pub position: [Interval; 3],
    /// CGR vector of `R' R^T`.
    pub cgr: [Interval; 3],
    /// Rotation angle of `R' R^T`, rad (`2 atan |g|`).
    pub angle: Interval,
    /// Distance `|c' - c|`, m.
    pub distance: Interval,
    /// Orientation `R'` (row-major).
    pub rotation: [[Interval; 3]; 3],
    /// Tensions `tau_j`, N, one per cable of the subset (same order).
    pub tensions: Vec<Interval>,
    /// Lengths `|b'_j - a_j|` of every cable of the CC at the solution, m (same order as
    /// the CC's cables): equal to `rho_j` for the subset, at most `rho_j` for the others.
    pub lengths: Vec<Interval>,
    /// The solver's box `(d, g, t)`.
    pub cell: IBox,
}

/// A box of the region left undecided.
#[derive(Debug, Clone)]
pub struct UndecidedRegion {
    /// Positions, world frame, m.
    pub position: [Interval; 3],
    /// CGR vectors.
    pub cgr: [Interval; 3],
    pub reason: String,
}

/// The answer for one subset `S'`.
#[derive(Debug, Clone)]
pub struct SubsetAnswer {
    /// Cables of `S'`, numbered from 1.
    pub cables: Vec<usize>,
    pub result: SubsetResult,
    pub solutions: Vec<SubccSolution>,
    pub undecided: Vec<UndecidedRegion>,
    /// Solver cells processed (0 when the shared pruning decided).
    pub boxes: usize,
    pub status: SolveStatus,
}

/// Criterion 2 for one CC.
#[derive(Debug, Clone)]
pub struct CcSubcc {
    /// Cables of the CC, numbered from 1.
    pub cables: Vec<usize>,
    pub verdict: Verdict,
    /// Nominal lengths `rho_j`, m, in the order of `cables`.
    pub lengths: Vec<Interval>,
    /// The 62 subsets, by size then lexicographically.
    pub subsets: Vec<SubsetAnswer>,
    /// Boxes of the shared pruning step, and how many were left for the solver.
    pub prune_boxes: usize,
    pub prune_left: usize,
    /// Wall-clock time, s.
    pub seconds: f64,
}

/// Criterion 2 for every valid CC at a pose.
#[derive(Debug, Clone)]
pub struct SubccReport {
    pub pose: Pose,
    pub radius: f64,
    pub max_rotation: f64,
    pub configurations: Vec<CcSubcc>,
}

/// Criterion 2 for a CC already known valid at the pose.
fn subcc_valid(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opts: &SubccOptions,
) -> Result<CcSubcc> {
    if opts.engine == Engine::Fk {
        return via_fk::subcc_fk(robot, pose, cables, opts);
    }
    let start = Instant::now();
    let geo = CcGeometry::new(robot, pose, cables, opts)?;
    let statics = Statics::new(&geo);
    let (left, prune_boxes) = prune(&statics, opts.prune_boxes);
    let tmax = geo.tension_bounds();
    let subsets: Vec<SubsetAnswer> = subsets()
        .into_iter()
        .map(|m| solve_subset(&statics, m, &left, &tmax, opts))
        .collect();
    Ok(assemble(
        cables,
        &geo,
        subsets,
        prune_boxes,
        left.len(),
        start,
    ))
}

/// The answer for a CC from its subsets' answers: unsafe when one has a solution, safe when
/// none can have one.
fn assemble(
    cables: &[usize],
    geo: &CcGeometry,
    subsets: Vec<SubsetAnswer>,
    prune_boxes: usize,
    prune_left: usize,
    start: Instant,
) -> CcSubcc {
    let verdict = if subsets.iter().any(|s| s.result == SubsetResult::Solution) {
        Verdict::Unsafe
    } else if subsets.iter().all(|s| s.result == SubsetResult::NoSolution) {
        Verdict::Safe
    } else {
        Verdict::Undecided
    };
    CcSubcc {
        cables: cables.to_vec(),
        verdict,
        lengths: geo.rho.clone(),
        subsets,
        prune_boxes,
        prune_left,
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// Criterion 2 for the CC `cables` (6 cables numbered from 1) at `pose`. The CC must be
/// proven valid at the pose (otherwise an `InvalidConfiguration` error says why).
pub fn subcc(robot: &Robot, pose: &Pose, cables: &[usize], opts: &SubccOptions) -> Result<CcSubcc> {
    opts.check()?;
    let cc = check_cc(robot, cables, "cc")?;
    let t = statics::tensions(robot, pose, &cc)?;
    if t.status != Status::Valid {
        return Err(Error::InvalidConfiguration {
            origin: Source::Argument("cc".into()),
            problem: format!(
                "criterion 2 needs a CC valid at the pose; {:?} is {} at {pose}{}",
                cc,
                t.status.as_str(),
                t.reason.map(|r| format!(" ({r})")).unwrap_or_default()
            ),
        });
    }
    subcc_valid(robot, pose, &cc, opts)
}

/// Criterion 2 for every CC proven valid at `pose`, in lexicographic order.
pub fn subcc_all(robot: &Robot, pose: &Pose, opts: &SubccOptions) -> Result<SubccReport> {
    opts.check()?;
    let all = configurations(robot, pose)?;
    let mut out = vec![];
    for t in all.iter().filter(|t| t.status == Status::Valid) {
        out.push(subcc_valid(robot, pose, &t.cables, opts)?);
    }
    Ok(SubccReport {
        pose: *pose,
        radius: opts.radius,
        max_rotation: opts.max_rotation,
        configurations: out,
    })
}
