//! Forward kinematics of the whole robot (SPEC section 8): every equilibrium of the
//! platform for given cable lengths `rho_1..rho_m`, with its set of taut cables, its
//! tensions and its stability; and the geometric forward kinematics of a 6-leg
//! Gough–Stewart platform.
//!
//! # Formulation
//! A pose is the position `c` of `C` and a rotation in one of the four quaternion charts of
//! [`crate::solve::so3`] (chart `k`, coordinates `v` in `[-1, 1]^3`; the four cover SO(3)
//! with no orientation left out, proof there). For a taut set `S` (1 to 6 cables) the
//! unknowns are `(c, v, t_S)`, `t_i = tau_i / rho_i` (N/m), and with `p_i = c + R B_i - a_i`:
//! - lengths `p_i . p_i - rho_i^2 = 0` for `i` in `S`;
//! - equilibrium `sum t_i p_i = f`, `sum t_i (R B_i) x (c - a_i) = (R G) x f`,
//!   `f = m (0, 0, -g)` (SPEC `W_S tau = F`; `(R B_i) x p_i = (R B_i) x (c - a_i)`);
//! - `t_i >= 0`, and `p_j . p_j - rho_j^2 <= 0` for every other cable `j`.
//!
//! Every cable is at most its length, so `|c - a_i| <= rho_i + |B_i|`: the positions lie in
//! the bounding box of the intersection of these balls (optionally cut by `--region`).
//!
//! # Method (see `search`)
//! 1. **Shared pruning**, per chart, over pose boxes `(c, v)`: HC4 on the `m` length
//!    inequalities (every cable, taut or not, is at most its length); the cables that may be
//!    at their length on the box form the candidate set `P` (the others are proven slack);
//!    a Farkas certificate ([`crate::solve::cone`]) proves that gravity is not a
//!    non-negative combination of the candidates' wrenches anywhere in the box (the tensions
//!    bounded by the vertical balance). Such boxes hold no equilibrium of any taut set.
//!    The natural interval enclosures are tried first; on the boxes they leave, the
//!    wrenches, the moment of gravity and the length inequalities get mean-value forms
//!    about the box's midpoint (interval Jacobian), a candidate proven slack by its form is
//!    dropped, the box is contracted by the candidates' length inequalities through their
//!    forms (the parts where a cable would be too long are cut off: near the boundary of
//!    the volume where every cable is at most its length, boxes shrink instead of being
//!    bisected), and each Farkas vector `y` is checked on the mean-value form of the scalar
//!    `y . w_i` (the first-order correlations between the components cancel there), over
//!    the part of the box where cable `i` can be at its length (the box contracted by that
//!    equality and the other candidates' inequalities: only taut cables pull, and a taut
//!    cable is at its length). Where that fails on a box narrower than 0.7 (weighted), the
//!    equilibria are split by the set of their positive tensions, two levels down: all the
//!    candidates left (above `max_taut` nothing to find; otherwise all at their lengths
//!    together, the cone test on the tube of their equalities' common zeros, pivots solved
//!    for the free coordinates), or all but one of them (the same test again).
//!    Where exactly six candidates are left and their wrench matrix is proven regular with
//!    the solution of `W t = F` proven positive (preconditioned interval Gauss elimination),
//!    no proper subset of them holds the platform in the box (its tensions padded with
//!    zeros would be a second solution): only the six can be taut there (a leaf keeps only
//!    that set; with `max_taut` below 6, as criterion 2 asks, the box is done).
//!    A box left is split on the coordinate where the forms vary most (largest relative
//!    smear, among the coordinates at least half as wide as the widest, weighted as
//!    `leaf_width`).
//!    Optionally (`FkOptions::set_width`) the small boxes get the set test (`search::sets`):
//!    some taut set must hold gravity (cone and rank tests) *and* meet all its lengths at
//!    once in the box.
//! 2. **Per taut set**: on each leaf box, every `S ⊆ P` (`|S| <= 6`) whose own cone test
//!    fails goes to the general solver (`solve::solver`: HC4, Krawczyk, bisection) on the
//!    system above, with the set's own cone test (natural and mean-value forms) on every
//!    box, and for sets of at most 5 cables the rank condition with the tensions
//!    eliminated (`search::rank`: `[F | W_S]` proven of full column rank on the box, so
//!    no tensions balance gravity; the pose is then split before the tensions); a solution is a Krawczyk box with exactly one zero, every tension proven
//!    `>= 0` and every other cable proven no longer than its length.
//! 3. Solutions found in two overlapping charts are recognised as one (one's enclosure mapped
//!    into the other's chart lies in its uniqueness box) and reported once.
//! 4. **Stability** (`stability`): the Hessian of `U - sum tau_i h_i` reduced to the tangent
//!    space of the taut cables, enclosed with second-order interval jets; interval Cholesky
//!    proves it positive definite (stable), a float eigenvector with a proven negative
//!    quadratic form proves a descent direction (unstable).
//!
//! An equilibrium with a tension exactly 0 solves the systems of `S` and of `S` minus that
//! cable; neither can prove the sign, so the two proven zeros (poses that meet) are merged and
//! reported once, as undecided, naming both taut sets.
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`.

mod search;
mod stability;

use crate::error::{check_argument, check_boxes, Result};
use crate::interval::{IBox, Interval};
use crate::robot::Robot;
use crate::statics::{pose_geometry, Pose, Rotation};
use std::time::Duration;

pub(crate) use search::Lengths;
pub use search::{fk_geometric, GeometricResult, GeometricSolution};

options! {
    /// Options of the whole-robot forward kinematics.
    #[derive(Debug, Clone)]
    pub struct FkOptions {
        /// Restrict the positions of `C` to this box (`[lo, hi]` per axis, m).
        pub region: Option<[[f64; 2]; 3]> = None,
        /// Restrict the orientations to those within this angle (rad) of a reference rotation.
        pub max_rotation: Option<(Rotation, f64)> = None,
        /// Restrict the positions of `C` to the ball of this centre and radius (m), within
        /// `region` (criterion 2's region: give `region` as the box around the ball).
        pub ball: Option<([f64; 3], f64)> = None,
        /// Largest taut set searched, 1 to 6 (default 6; criterion 2 asks for at most 5).
        pub max_taut: usize = 6,
        /// Box budget, over the whole search (default 2,000,000).
        pub max_boxes: usize = 2_000_000,
        /// Wall-clock limit (default none).
        pub time_limit: Option<Duration> = None,
        /// Size (m; rotation coordinates weighted by `2 max |B_i|`) below which the shared
        /// pruning hands a box to the per-taut-set solver (default 0.06). A tuning knob: it
        /// changes the time, never the answer.
        pub leaf_width: f64 = 0.06,
        /// When set: the size (measured as `leaf_width`) below which the shared pruning
        /// applies the set test (a taut set must hold gravity and have all its lengths
        /// met at once in the box) and hands each box it leaves to the per-taut-set solver
        /// with only the sets left, each on its own contracted box. Default none (not
        /// applied: on the small cases it costs more than it saves, docs/performance/fk.md
        /// `fk5`). A tuning knob: it changes the time, never the answer.
        pub set_width: Option<f64> = None,
    }
}

/// Stability verdict (SPEC section 8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stability {
    Stable,
    Unstable,
    Undecided,
}

impl Stability {
    pub fn as_str(&self) -> &'static str {
        match self {
            Stability::Stable => "stable",
            Stability::Unstable => "unstable",
            Stability::Undecided => "undecided",
        }
    }
}

/// One certified equilibrium.
#[derive(Debug, Clone)]
pub struct Equilibrium {
    /// Taut cables, numbered from 1, increasing.
    pub taut: Vec<usize>,
    /// Position of `C`, m.
    pub position: [Interval; 3],
    /// Rotation matrix (row-major).
    pub rotation: [[Interval; 3]; 3],
    /// Roll, pitch, yaw, degrees (`R = Rz(yaw) Ry(pitch) Rx(roll)`, as `--rpy`).
    pub rpy_deg: [Interval; 3],
    /// Tensions `tau_i`, N, in the order of `taut`.
    pub tensions: Vec<Interval>,
    /// Length `|b_i - a_i|` of every cable at the equilibrium, m.
    pub cable_lengths: Vec<Interval>,
    pub stability: Stability,
    /// Why the stability is undecided, if it is.
    pub stability_reason: Option<String>,
    /// The chart (0..3) and the solver's boxes `(c, v, t)`: exactly one zero of the
    /// system of `taut` in `uniqueness`, located in `enclosure`.
    pub chart: usize,
    pub enclosure: IBox,
    pub uniqueness: IBox,
}

/// A box of poses left undecided.
#[derive(Debug, Clone)]
pub struct FkUndecided {
    /// The taut set being solved, or `None` in the shared pruning (any set).
    pub taut: Option<Vec<usize>>,
    /// The other taut sets whose proven zero is this one (an equilibrium with a tension at
    /// 0, reported once: see the reason); empty otherwise.
    pub merged: Vec<Vec<usize>>,
    pub chart: usize,
    /// Positions, m.
    pub position: [Interval; 3],
    /// Chart coordinates of the rotation.
    pub chart_coordinates: [Interval; 3],
    pub reason: String,
}

/// The answer.
#[derive(Debug, Clone)]
pub struct FkResult {
    /// The lengths used, m.
    pub lengths: Vec<f64>,
    /// The box of positions searched (after the length balls), m.
    pub search_box: [Interval; 3],
    pub equilibria: Vec<Equilibrium>,
    pub undecided: Vec<FkUndecided>,
    /// True when no box is undecided: the equilibria listed are all of them.
    pub complete: bool,
    /// Boxes processed (shared pruning and per taut set).
    pub boxes: usize,
    /// Boxes of the shared pruning, and leaves it handed to the per-set solver.
    pub prune_boxes: usize,
    pub leaves: usize,
    /// Taut-set solver runs (one per chart and set with a leaf).
    pub set_runs: usize,
    pub seconds: f64,
}

fn check_lengths(robot: &Robot, lengths: &[f64], option: &str) -> Result<()> {
    check_argument(
        lengths.len() == robot.num_cables(),
        option,
        &format!("{} cable lengths (one per cable)", robot.num_cables()),
        lengths.len(),
    )?;
    for (i, &l) in lengths.iter().enumerate() {
        check_argument(
            l.is_finite() && l > 0.0,
            option,
            &format!("a positive length in metres for cable {}", i + 1),
            l,
        )?;
    }
    Ok(())
}

fn check_options(opts: &FkOptions) -> Result<()> {
    for (k, ax) in opts.region.iter().flatten().enumerate() {
        check_argument(
            ax[0].is_finite() && ax[1].is_finite() && ax[0] <= ax[1],
            "region",
            &format!("lo:hi with lo <= hi for axis {}", ["x", "y", "z"][k]),
            format!("{}:{}", ax[0], ax[1]),
        )?;
    }
    if let Some((_, t)) = &opts.max_rotation {
        check_argument(
            t.is_finite() && *t >= 0.0,
            "max_rotation",
            "a non-negative angle in radians",
            t,
        )?;
    }
    check_argument(
        opts.leaf_width.is_finite() && opts.leaf_width > 0.0,
        "leaf_width",
        "a positive width in metres",
        opts.leaf_width,
    )?;
    if let Some(w) = opts.set_width {
        check_argument(
            w.is_finite() && w > 0.0,
            "set_width",
            "a positive width in metres",
            w,
        )?;
    }
    check_boxes(opts.max_boxes)
}

/// The lengths `plan` commands at `pose` for the CC `cc` (cables numbered from 1): the CC's
/// cables at their inverse-kinematics lengths (the nearest double to each), the others
/// longer by `slack` (m).
pub fn lengths_from_pose(robot: &Robot, pose: &Pose, cc: &[usize], slack: f64) -> Result<Vec<f64>> {
    check_argument(
        slack.is_finite() && slack >= 0.0,
        "slack",
        "a non-negative length in metres",
        slack,
    )?;
    let cc = crate::statics::check_cc(robot, cc, "cc")?;
    let g = pose_geometry(robot, pose)?;
    Ok((0..robot.num_cables())
        .map(|i| {
            let r = g.rho[i].mid();
            if cc.contains(&(i + 1)) {
                r
            } else {
                r + slack
            }
        })
        .collect())
}

/// Every equilibrium of the robot for the cable lengths `lengths` (m, one per cable), over
/// all of SO(3) and every position the lengths allow (optionally restricted by `opts`).
pub fn fk(robot: &Robot, lengths: &[f64], opts: &FkOptions) -> Result<FkResult> {
    crate::criteria::reach::require_unlimited(robot, "the forward kinematics with statics")?;
    check_lengths(robot, lengths, "lengths")?;
    check_options(opts)?;
    Ok(search::search(robot, &Lengths::points(lengths), opts))
}

/// [`fk`] for lengths known as enclosures (criterion 2's exact inverse-kinematics lengths):
/// every equilibrium for every length vector in them. Each equilibrium's box holds exactly
/// one equilibrium for each such vector. The robot's tension limits are ignored: the caller
/// checks the tensions.
pub(crate) fn fk_enclosed(robot: &Robot, lengths: &Lengths, opts: &FkOptions) -> Result<FkResult> {
    check_lengths(robot, &lengths.mids(), "lengths")?;
    check_options(opts)?;
    Ok(search::search(robot, lengths, opts))
}
