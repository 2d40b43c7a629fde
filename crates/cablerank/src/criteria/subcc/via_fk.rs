//! Criterion 2 on the forward kinematics' search (SPEC section 8: "criterion 2 is this
//! problem restricted to the cables of a CC and a region around the nominal pose").
//!
//! The robot is restricted to the CC's six cables, their lengths are the enclosures of the
//! exact inverse-kinematics lengths at the nominal pose (so every answer holds for the
//! exact lengths, as with the direct engine), and the search region is the box around the
//! ball of positions, with the orientations within `theta_max` of the nominal one. The
//! search is [`crate::criteria::fk`]'s (shared pruning over pose boxes for every taut set at
//! once, then each set's system), without tension limits; its answer is then read per
//! proper subset `S'` of the CC:
//! - an equilibrium whose taut set is `S'`, proven inside the ball and the rotation bound,
//!   with its tensions proven within the limits, is a certified solution; proven outside
//!   the ball, the bound or the limits, it is none; otherwise the subset is undecided there;
//! - a box the search left undecided for `S'` (or for every set, in the shared pruning)
//!   leaves `S'` undecided, unless the box is proven outside the ball;
//! - when the search is complete and neither applies, `S'` has no solution.
//!
//! Equilibria of all six cables (the nominal one among them) are not sub-CCs.
//!
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`, `criteria`.

use super::search::subsets;
use super::system::CcGeometry;
use super::{CcSubcc, SubccOptions, SubccSolution, SubsetAnswer, SubsetResult, UndecidedRegion};
use crate::criteria::fk::{fk_enclosed, FkOptions, FkResult, Lengths};
use crate::error::{Result, Source};
use crate::interval::{iv, pt, IBox, Interval};
use crate::robot::{Cable, Robot};
use crate::solve::so3::chart_rotation;
use crate::solve::solver::SolveStatus;
use crate::statics::Pose;
use std::time::Instant;

/// The CC's six cables as a robot of its own, without tension limits (the limits are
/// checked on the equilibria found).
fn cc_robot(robot: &Robot, cables: &[usize]) -> Result<Robot> {
    let sub: Vec<Cable> = cables
        .iter()
        .map(|&j| {
            let c = &robot.cables()[j - 1];
            Cable::new(c.anchor, c.attachment, c.name.clone())
        })
        .collect();
    Robot::new(
        robot.name(),
        robot.mass(),
        robot.center_of_mass(),
        robot.gravity(),
        sub,
        Source::Argument("cc".into()),
    )
}

/// `R1 R0^T` for row-major enclosures.
fn relative(r1: &[[Interval; 3]; 3], r0: &[[Interval; 3]; 3]) -> [[Interval; 3]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|k| (0..3).fold(pt(0.0), |s, l| s + r1[i][l] * r0[k][l]))
    })
}

/// The Cayley–Gibbs–Rodrigues vector `g = tan(theta/2) n` of a rotation `Q`:
/// `Q - Q^T = 2 sin(theta) [n]x` and `1 + tr Q = 2 (1 + cos theta)`, so
/// `g = axial(Q - Q^T) / (1 + tr Q)`; the whole line when `1 + tr Q` is not proven positive.
fn cgr_of(q: &[[Interval; 3]; 3]) -> [Interval; 3] {
    let s = pt(1.0) + q[0][0] + q[1][1] + q[2][2];
    if !(s.inf() > 0.0) {
        return [Interval::ENTIRE; 3];
    }
    [
        (q[2][1] - q[1][2]) / s,
        (q[0][2] - q[2][0]) / s,
        (q[1][0] - q[0][1]) / s,
    ]
}

/// An interval `[c - h, c + h]` of doubles that contains `[c - r, c + r]` (proven with
/// intervals) and whose midpoint is exactly `c`: `h >= r` is `r` rounded up to a multiple of
/// `u`, the spacing of the doubles near `|c| + 2r`, so that `c - h` and `c + h` are doubles.
/// (The search splits at midpoints: centred on the nominal pose, it needs about half the
/// boxes that a box off by one rounding needs.) Falls back to the outward-rounded interval.
fn ball_box(c: f64, r: f64) -> [f64; 2] {
    let outward = pt(c) + pt(r) * iv(-1.0, 1.0);
    let m = (pt(c.abs()) + pt(2.0 * r)).sup();
    let u = f64::from_bits(m.to_bits() + 1) - m;
    let h = (r / u).ceil() * u;
    let (lo, hi) = (c - h, c + h);
    if lo <= outward.inf() && hi >= outward.sup() && 0.5 * (lo + hi) == c {
        [lo, hi]
    } else {
        [outward.inf(), outward.sup()]
    }
}

/// What the search says of the subset whose cables (indices in the CC) are `kept`.
struct Reader<'a> {
    geo: &'a CcGeometry,
}

impl Reader<'_> {
    /// `d = c' - c`, the CGR vector of `R' R0^T`, and the box `(d, g)`.
    fn pose_cell(&self, position: &[Interval; 3], rot: &[[Interval; 3]; 3]) -> Vec<Interval> {
        let g = cgr_of(&relative(rot, &self.geo.rot));
        let mut x: Vec<Interval> = (0..3).map(|k| position[k] - pt(self.geo.c[k])).collect();
        x.extend(g);
        x
    }

    fn region(&self, x: &[Interval], reason: String) -> UndecidedRegion {
        UndecidedRegion {
            position: [0, 1, 2].map(|k| pt(self.geo.c[k]) + x[k]),
            cgr: [x[3], x[4], x[5]],
            reason,
        }
    }

    fn answer(&self, res: &FkResult, kept: &[usize], status: SolveStatus) -> SubsetAnswer {
        let taut: Vec<usize> = kept.iter().map(|k| k + 1).collect();
        let mut solutions = vec![];
        let mut undecided = vec![];
        for e in res.equilibria.iter().filter(|e| e.taut == taut) {
            let x = self.pose_cell(&e.position, &e.rotation);
            let inside = self.geo.region_status(&x);
            if inside == Some(false) {
                continue;
            }
            let limits = self.geo.within_limits(kept, &e.tensions);
            if limits == Some(false) {
                continue;
            }
            if inside.is_none() || limits.is_none() {
                let why = if inside.is_none() {
                    "an equilibrium on the boundary of the region (ball or rotation bound)"
                } else {
                    "an equilibrium whose tension is within rounding of its limit"
                };
                undecided.push(self.region(&x, why.into()));
                continue;
            }
            let mut cell = x.clone();
            cell.extend_from_slice(&e.enclosure.0[6..]);
            let rot = e.rotation;
            solutions.push(SubccSolution {
                position: e.position,
                cgr: [x[3], x[4], x[5]],
                angle: pt(2.0) * (x[3].sqr() + x[4].sqr() + x[5].sqr()).sqrt().atan(),
                distance: (x[0].sqr() + x[1].sqr() + x[2].sqr()).sqrt(),
                rotation: rot,
                tensions: e.tensions.clone(),
                lengths: e.cable_lengths.clone(),
                cell: IBox(cell),
            });
        }
        for u in &res.undecided {
            let concerns = match &u.taut {
                None => true,
                Some(t) => *t == taut || u.merged.contains(&taut),
            };
            if !concerns {
                continue;
            }
            let rot = chart_rotation(u.chart, u.chart_coordinates);
            let x = self.pose_cell(&u.position, &rot);
            if self.geo.outside_region(&x) {
                continue;
            }
            undecided.push(self.region(&x, u.reason.clone()));
        }
        let complete = undecided.is_empty();
        let result = SubsetResult::of(&solutions, complete);
        SubsetAnswer {
            cables: kept.iter().map(|&k| self.geo.cables[k]).collect(),
            result,
            solutions,
            undecided,
            boxes: 0,
            // Complete: every solution of the subset is listed.
            status: match (complete, status) {
                (true, _) => SolveStatus::Complete,
                (false, SolveStatus::Complete) => SolveStatus::Unresolved,
                (false, s) => s,
            },
        }
    }
}

/// Criterion 2 for a CC already known valid at the pose, on the forward kinematics' search.
pub(super) fn subcc_fk(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opts: &SubccOptions,
) -> Result<CcSubcc> {
    let start = Instant::now();
    let geo = CcGeometry::new(robot, pose, cables, opts)?;
    let sub = cc_robot(robot, cables)?;
    let lengths = Lengths {
        rho: geo.rho.clone(),
        rho2: geo.rho2.clone(),
    };
    let c = pose.position;
    let fo = FkOptions {
        region: Some(std::array::from_fn(|k| ball_box(c[k], opts.radius))),
        max_rotation: Some((pose.rotation, opts.max_rotation)),
        ball: Some((c, opts.radius)),
        max_taut: 5,
        max_boxes: opts.max_boxes,
        time_limit: opts.time_limit,
        ..FkOptions::default()
    };
    let res = fk_enclosed(&sub, &lengths, &fo)?;
    let status = if res.complete {
        SolveStatus::Complete
    } else if res.boxes >= opts.max_boxes {
        SolveStatus::BoxLimit
    } else if opts.time_limit.is_some_and(|t| start.elapsed() >= t) {
        SolveStatus::TimeLimit
    } else {
        SolveStatus::Unresolved
    };
    let reader = Reader { geo: &geo };
    let subsets: Vec<SubsetAnswer> = subsets()
        .into_iter()
        .map(|m| {
            let kept: Vec<usize> = (0..6).filter(|k| m & (1 << k) != 0).collect();
            reader.answer(&res, &kept, status)
        })
        .collect();
    Ok(super::assemble(
        cables,
        &geo,
        subsets,
        res.prune_boxes,
        res.leaves,
        start,
    ))
}
