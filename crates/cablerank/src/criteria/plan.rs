//! The CC schedule along a path (issue 4, `cablerank plan`): split `[t0, t1]` into
//! portions, each with one CC valid on all of it, so that the smallest index along the way
//! is as large as possible, and, per portion, the lengths to command for the cables outside
//! the CC so that they stay slack.
//!
//! Objective. For a schedule `(S_k, [a_k, b_k])` (consecutive portions share their ends,
//! where the CC is switched), its value is `min_k index(S_k, c([a_k, b_k]))`, the smallest
//! pose index met along the way. The best value is `min_t max_S index(S, c(t))` (follow
//! the CC of largest index); the plan looks for it on a grid:
//! 1. floating-point guidance made of certified pieces: the pose index of every CC valid
//!    somewhere on the path ([`crate::criteria::reach()`], index only, tol 1e-6 m) at `n + 1`
//!    equally spaced parameters `t_j`; a CC may hold the grid step `[t_(j-1), t_j]` only when
//!    the step lies strictly inside one of its certified validity intervals, and its value
//!    on the step is the smaller of its two grid indices;
//! 2. a dynamic programme over the grid finds the largest bottleneck `B`; a second one,
//!    among the schedules whose every step value is at least `B - tie_tol`, takes the fewest
//!    switches (ties: the larger bottleneck, then the CC first in lexicographic order). So
//!    portions are never shorter than one grid step, and no switch is made for a gain below
//!    `tie_tol`;
//! 3. each portion is then certified: [`path_reach`] on the sub-path `[a_k, b_k]` proves that
//!    its CC is valid on all of it and encloses its index there. The schedule's value is the
//!    minimum of these enclosures (certified); only the choice is guided by the grid (it is
//!    optimal to within the grid: the index is 1-Lipschitz in the position).
//!
//! Slack lengths. A cable outside the CC is slack while its length exceeds the distance
//! `|c(t) + R B_j - A_j|`; the plan gives a certified upper bound of the largest distance
//! over the portion (interval enclosures on 64 sub-intervals) and the commanded length
//! `upper bound + margin`.
//!
//! Tension limits (SPEC section 1) are honoured through its three parts: the validity
//! intervals, the pose indices of the grid and the certified index of each portion all
//! measure validity within the limits of the CC's cables (the cables outside the CC are
//! slack, as at a pose).
//!
//! May depend on: `error`, `interval`, `robot`, `statics`, `criteria`, `path`.

use super::path_reach::{grid_node, path_reach, CcPathReach, PathReachOptions};
use super::segments::{segments, CcSegments, ValidInterval};
use super::{reach, Enclosure, ReachOptions};
use crate::error::{check_argument, Error, Result, Source};
use crate::interval::{iv, mat3_vec, pt, pt3, Interval};
use crate::path::Path;
use crate::robot::Robot;
use crate::statics::{Pose, Rotation, Status};

options! {
    /// Options of [`plan`].
    #[derive(Debug, Clone, Copy)]
    pub struct PlanOptions {
        /// Grid steps along the path (default 64).
        pub grid: usize = 64,
        /// Added to the largest length of every cable outside the CC, m (default 0.05).
        pub slack_margin: f64 = 0.05,
        /// Bottlenecks within this much of the best are ties, m (default 1e-6).
        pub tie_tol: f64 = 1e-6,
        /// Options of the certified index of each portion.
        pub reach: PathReachOptions = PathReachOptions::default(),
    }
}

/// The commanded length of a cable outside the CC on a portion.
#[derive(Debug, Clone, PartialEq)]
pub struct SlackLength {
    pub cable: usize,
    /// Certified upper bound of `max_t |c(t) + R B_j - A_j|` over the portion, m.
    pub max_length: f64,
    /// `max_length + slack_margin`, rounded up, m.
    pub command: f64,
}

/// One portion of the schedule.
#[derive(Debug, Clone)]
pub struct Portion {
    /// Parameter range of the portion (grid points).
    pub t: (f64, f64),
    pub cables: Vec<usize>,
    /// Criterion 1 on the portion (certified validity on all of it and the index).
    pub reach: CcPathReach,
    pub slack: Vec<SlackLength>,
}

/// A CC schedule along a path.
#[derive(Debug, Clone)]
pub struct Plan {
    pub range: (f64, f64),
    pub portions: Vec<Portion>,
    /// The smallest index along the way: the minimum of the portions' certified indices.
    pub index: Enclosure,
    /// The grid's estimate of the best possible bottleneck (guidance), m.
    pub grid_bottleneck: f64,
    /// True when every portion is certified (valid on all of it, index to tol).
    pub certified: bool,
    pub options: PlanOptions,
}

fn strictly_inside(intervals: &[ValidInterval], a: f64, b: f64, t0: f64, t1: f64) -> bool {
    intervals.iter().any(|i| {
        let start_ok = (i.start.lo == t0 && i.start.hi == t0 && a >= t0) || i.start.hi < a;
        let end_ok = (i.end.lo == t1 && i.end.hi == t1 && b <= t1) || b < i.end.lo;
        start_ok && end_ok && i.start.certified && i.end.certified
    })
}

/// Certified upper bound of `max_t |c(t) + R B_j - A_j|` over `[a, b]`.
fn max_length(path: &Path, rb: &[Interval; 3], anchor: [f64; 3], a: f64, b: f64, n: usize) -> f64 {
    let mut m = 0.0f64;
    for k in 0..n {
        let (lo, hi) = (grid_node(a, b, k, n), grid_node(a, b, k + 1, n));
        let (c, _) = path.enclose_value(iv(lo.min(hi), hi.max(lo)));
        let d = (0..3).fold(pt(0.0), |s, l| s + (c[l] + rb[l] - pt(anchor[l])).sqr());
        m = m.max(d.sqrt().sup());
    }
    m
}

/// The CC schedule along `path` at constant orientation `rotation`. See the module
/// documentation for the objective, ties and short portions.
///
/// Errors: invalid options; those of [`segments`]; no schedule on the grid (some grid step
/// on which no CC is valid, or where no switch is possible at the grid's resolution: a
/// finer grid may help).
pub fn plan(robot: &Robot, path: &Path, rotation: &Rotation, opt: &PlanOptions) -> Result<Plan> {
    check_argument(
        (1..=100_000).contains(&opt.grid),
        "grid",
        "a number of grid steps in 1..=100000",
        opt.grid,
    )?;
    check_argument(
        opt.slack_margin.is_finite() && opt.slack_margin >= 0.0,
        "slack_margin",
        "a margin >= 0 in metres",
        opt.slack_margin,
    )?;
    check_argument(
        opt.tie_tol.is_finite() && opt.tie_tol >= 0.0,
        "tie_tol",
        "a tolerance >= 0 in metres",
        opt.tie_tol,
    )?;
    let (t0, t1) = path.range();
    let seg = segments(robot, path, rotation, &opt.reach.segments)?;
    let n = opt.grid;
    let grid: Vec<f64> = (0..=n).map(|j| grid_node(t0, t1, j, n)).collect();
    let ccs: Vec<&CcSegments> = seg
        .configurations
        .iter()
        .filter(|c| c.valid_somewhere())
        .collect();
    let ropt = ReachOptions {
        tol: 1e-6,
        max_radius: opt.reach.max_radius,
        max_boxes: 50_000,
        index_only: true,
    };
    // value[s][j]: lower bound of the pose index of CC s at grid point j (None: not valid).
    let mut value: Vec<Vec<Option<f64>>> = vec![vec![None; n + 1]; ccs.len()];
    for (s, c) in ccs.iter().enumerate() {
        for j in 0..=n {
            let near = (j > 0 && strictly_inside(&c.intervals, grid[j - 1], grid[j], t0, t1))
                || (j < n && strictly_inside(&c.intervals, grid[j], grid[j + 1], t0, t1));
            if !near {
                continue;
            }
            let pose = Pose::with_rotation(path.point_f64(grid[j]), *rotation)?;
            let r = reach(robot, &pose, &c.cables, &ropt)?;
            if r.status == Status::Valid {
                value[s][j] = Some(r.index.lo);
            }
        }
    }
    // step[s][j] for step j (from grid j to j + 1): the CC's value on it, if it may hold it.
    let step: Vec<Vec<Option<f64>>> = (0..ccs.len())
        .map(|s| {
            (0..n)
                .map(|j| {
                    if !strictly_inside(&ccs[s].intervals, grid[j], grid[j + 1], t0, t1) {
                        return None;
                    }
                    Some(value[s][j]?.min(value[s][j + 1]?))
                })
                .collect()
        })
        .collect();
    let no_schedule = |j: usize| {
        Error::InvalidConfiguration {
        origin: Source::Argument("path".into()),
        problem: format!("no CC schedule on the grid of {n} steps: no configuration holds the step t in [{}, {}] (try a finer --grid)", grid[j], grid[j + 1]),
    }
    };
    // Pass 1: the best bottleneck. best[s] after step j: the best bottleneck of a schedule of
    // [t0, t_(j+1)] whose last portion has CC s (switches at grid points).
    let ns = ccs.len();
    let mut best: Vec<f64> = (0..ns)
        .map(|s| step[s][0].unwrap_or(f64::NEG_INFINITY))
        .collect();
    for j in 1..n {
        let top = best.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        best = (0..ns)
            .map(|s| match step[s][j] {
                Some(v) => v.min(best[s].max(top)),
                None => f64::NEG_INFINITY,
            })
            .collect();
        if best.iter().all(|b| *b == f64::NEG_INFINITY) {
            return Err(no_schedule(j));
        }
    }
    let bottleneck = best.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if bottleneck == f64::NEG_INFINITY {
        return Err(no_schedule(0));
    }
    // Pass 2: fewest switches among step values >= bottleneck - tie_tol; ties by the larger
    // bottleneck, then the first CC. cost[s] = (switches, -bottleneck), with back pointers.
    let floor = bottleneck - opt.tie_tol;
    let ok = |s: usize, j: usize| step[s][j].filter(|v| *v >= floor);
    type Cost = Option<(usize, f64)>;
    let better = |a: Cost, b: Cost| match (a, b) {
        (Some(x), Some(y)) => x.0 < y.0 || (x.0 == y.0 && x.1 > y.1),
        (Some(_), None) => true,
        _ => false,
    };
    let mut cost: Vec<Cost> = (0..ns).map(|s| ok(s, 0).map(|v| (0, v))).collect();
    let mut back: Vec<Vec<usize>> = vec![(0..ns).collect()];
    for j in 1..n {
        let mut next: Vec<Cost> = vec![None; ns];
        let mut from = vec![0usize; ns];
        for s in 0..ns {
            let Some(v) = ok(s, j) else { continue };
            for p in 0..ns {
                let Some((sw, b)) = cost[p] else { continue };
                let cand = Some((sw + usize::from(p != s), b.min(v)));
                if better(cand, next[s]) {
                    next[s] = cand;
                    from[s] = p;
                }
            }
        }
        if next.iter().all(|c| c.is_none()) {
            return Err(no_schedule(j));
        }
        cost = next;
        back.push(from);
    }
    let mut last = (0..ns).fold(None::<usize>, |acc, s| match acc {
        Some(a) if !better(cost[s], cost[a]) => Some(a),
        _ if cost[s].is_some() => Some(s),
        _ => acc,
    });
    let mut owner = vec![0usize; n];
    for j in (0..n).rev() {
        let s = last.ok_or_else(|| no_schedule(j))?;
        owner[j] = s;
        last = Some(back[j][s]);
    }
    // Portions: maximal runs of one CC; each certified on its sub-path.
    let rb: Vec<[Interval; 3]> = {
        let r = rotation.matrix();
        robot
            .cables()
            .iter()
            .map(|c| mat3_vec(&r, &pt3(c.attachment)))
            .collect()
    };
    let mut portions = Vec::new();
    let mut j = 0;
    while j < n {
        let s = owner[j];
        let mut k = j;
        while k + 1 < n && owner[k + 1] == s {
            k += 1;
        }
        let (a, b) = (grid[j], grid[k + 1]);
        let sub = path.clone().with_range(a, b)?;
        let r = path_reach(robot, &sub, rotation, &ccs[s].cables, &opt.reach)?;
        let slack = (1..=robot.num_cables())
            .filter(|c| !ccs[s].cables.contains(c))
            .map(|c| {
                let m = max_length(&sub, &rb[c - 1], robot.cables()[c - 1].anchor, a, b, 64);
                SlackLength {
                    cable: c,
                    max_length: m,
                    command: (pt(m) + pt(opt.slack_margin)).sup(),
                }
            })
            .collect();
        portions.push(Portion {
            t: (a, b),
            cables: ccs[s].cables.clone(),
            reach: r,
            slack,
        });
        j = k + 1;
    }
    let certified = portions
        .iter()
        .all(|p| p.reach.valid_on_whole_path && p.reach.certified);
    let lo = portions
        .iter()
        .map(|p| p.reach.index.map(|e| e.lo).unwrap_or(0.0))
        .fold(f64::INFINITY, f64::min);
    let hi = portions
        .iter()
        .filter_map(|p| p.reach.index.and_then(|e| e.hi))
        .fold(None::<f64>, |acc, h| Some(acc.map_or(h, |x| x.min(h))));
    Ok(Plan {
        range: (t0, t1),
        portions,
        index: Enclosure { lo, hi },
        grid_bottleneck: bottleneck,
        certified,
        options: *opt,
    })
}
