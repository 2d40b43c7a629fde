//! Issue 11: the budget property. For every analysis with a budget, and budgets from 1 up,
//! the certified part of the answer never contradicts the answer with the full budget, and
//! whatever is not certified is reported undecided (never as false):
//! - `segments`: a point proven valid with a small budget lies in a full-budget validity
//!   interval (outer bounds); a point proven valid with the full budget lies, with any
//!   budget, in a validity interval (outer bounds) or an undecided stretch of that CC;
//! - `rank` at a pose, along a path, over a surface: enclosures of the same index overlap;
//!   a CC proven valid on the whole path or surface with a small budget is so with the full
//!   one, and one proven so with the full budget is, with any budget, proven so or
//!   undecided; an index not certified has its reason;
//! - `plan`: every portion's CC is valid (full budget) on the portion;
//! - `subcc` and `uncertain`: a decided verdict is the full-budget verdict;
//! - `map`: at each point the valid and undecided counts do not depend on the budget, the
//!   best CC's index overlaps the full-budget one (when it is the same CC), a best CC proven best with a small budget
//!   is the full-budget best, and a point not `ok` says why.
//!
//! The first budgets are consecutive (1, 2, 3, ...), then they grow geometrically, so
//! that each test runs in seconds.

mod common;
use common::arc;

use cablerank::criteria::{
    map_point, path_rank, plan, rank, segments, subcc, surface_rank, uncertain, CcSegments,
    Enclosure, PathReachOptions, PlanOptions, PointStatus, ReachOptions, SegmentOptions,
    SubccOptions, SurfaceReachOptions, UncertainOptions, UncertainVerdict, Verdict,
};
use cablerank::path::{Path, Plane, Surface};
use cablerank::{Pose, Robot, Rotation};

fn robot() -> Robot {
    common::example_robot()
}

/// Budgets 1..=12, then x1.6 up to `max`.
fn budgets(max: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (1..=12).collect();
    let mut b = 12.0f64;
    while (b as usize) < max {
        b *= 1.6;
        v.push((b as usize).min(max));
    }
    v
}

fn in_outer(c: &CcSegments, t: f64) -> bool {
    c.intervals.iter().any(|i| i.start.lo <= t && t <= i.end.hi)
}

fn in_undecided(c: &CcSegments, t: f64) -> bool {
    c.undecided.iter().any(|u| u.lo <= t && t <= u.hi)
}

/// Sample points of the certified interior of each validity interval.
fn interior_points(c: &CcSegments) -> Vec<f64> {
    let mut out = Vec::new();
    for i in &c.intervals {
        let (a, b) = (i.start.hi, i.end.lo);
        if a <= b {
            for k in 0..=16 {
                out.push(a + (b - a) * k as f64 / 16.0);
            }
        }
    }
    out
}

fn check_segments(robot: &Robot, path: &Path, max: usize) {
    let rot = Rotation::identity();
    let full = segments(robot, path, &rot, &SegmentOptions::default()).unwrap();
    for b in budgets(max) {
        let opts = SegmentOptions {
            max_boxes: b,
            ..SegmentOptions::default()
        };
        let s = match segments(robot, path, &rot, &opts) {
            Ok(s) => s,
            // Only an honest refusal: nothing proven valid and nothing left open is an
            // error, and the full answer has valid CCs, so this must not happen.
            Err(e) => panic!("budget {b}: {e}"),
        };
        for (f, c) in full.configurations.iter().zip(&s.configurations) {
            assert_eq!(f.cables, c.cables);
            let cc = &c.cables;
            for t in interior_points(c) {
                assert!(
                    in_outer(f, t),
                    "budget {b}: CC {cc:?} proven valid at t = {t}, not with the full budget"
                );
            }
            for t in interior_points(f) {
                assert!(
                    in_outer(c, t) || in_undecided(c, t),
                    "budget {b}: CC {cc:?} is valid at t = {t} (full budget) but neither valid nor undecided there"
                );
            }
        }
    }
}

#[test]
fn segments_on_the_arc_for_every_budget() {
    check_segments(&robot(), &arc(), 3_000);
}

#[test]
fn segments_on_a_circle_of_a_random_robot_for_every_budget() {
    use rand::SeedableRng;
    let c = Path::circle([0.0, 0.0, 2.0], 0.3, Plane::XY).unwrap();
    // The first random robot with a CC valid somewhere on the circle.
    let r = (0..50)
        .map(|seed| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
            common::random_robot(&mut rng, 7)
        })
        .find(|r| segments(r, &c, &Rotation::identity(), &SegmentOptions::default()).is_ok())
        .expect("a random robot with a CC valid on the circle");
    check_segments(&r, &c, 2_000);
}

fn overlap(a: (f64, Option<f64>), b: (f64, Option<f64>)) -> bool {
    let (ahi, bhi) = (a.1.unwrap_or(f64::INFINITY), b.1.unwrap_or(f64::INFINITY));
    a.0 <= bhi && b.0 <= ahi
}

/// The full-budget answer of the CC `cables` in `full` (`cables_of` reads a CC's cables).
fn full_of<'a, T>(full: &'a [T], cables_of: impl Fn(&T) -> &Vec<usize>, cables: &[usize]) -> &'a T {
    full.iter()
        .find(|f| cables_of(f) == cables)
        .unwrap_or_else(|| panic!("CC {cables:?} not in the full-budget answer"))
}

/// A CC proven valid on the whole path or surface with the budget `b` (its validity and
/// index first) is so with the full budget (second), and the two indices overlap.
fn check_valid_as_full(
    b: usize,
    cables: &[usize],
    (valid, x): (bool, Option<Enclosure>),
    (full_valid, y): (bool, Option<Enclosure>),
) {
    if valid {
        assert!(full_valid, "budget {b}: {cables:?}");
        let (x, y) = (x.unwrap(), y.unwrap());
        assert!(
            overlap((x.lo, x.hi), (y.lo, y.hi)),
            "budget {b}: {cables:?}"
        );
    }
}

#[test]
fn rank_at_a_pose_for_every_budget() {
    let r = robot();
    let pose = Pose::new([1.0, 0.0, 2.0]).unwrap();
    let full = rank(&r, &pose, &ReachOptions::default()).unwrap();
    for b in budgets(20_000) {
        let opt = ReachOptions {
            max_boxes: b,
            ..ReachOptions::default()
        };
        let got = rank(&r, &pose, &opt).unwrap();
        for c in &got.configurations {
            let cc = &c.cables;
            // The same valid CCs (status does not depend on the budget).
            let f = full_of(&full.configurations, |f| &f.cables, cc);
            assert!(
                overlap((c.index.lo, c.index.hi), (f.index.lo, f.index.hi)),
                "budget {b}: CC {:?} index {:?} vs full {:?}",
                c.cables,
                c.index,
                f.index
            );
            for (x, y) in c.conditions.iter().zip(&f.conditions) {
                assert!(
                    overlap(
                        (x.distance.lo, x.distance.hi),
                        (y.distance.lo, y.distance.hi)
                    ),
                    "budget {b}: CC {cc:?}"
                );
            }
            assert!(c.certified || c.reason.is_some(), "budget {b}: {cc:?}");
        }
        assert_eq!(got.configurations.len(), full.configurations.len());
    }
}

#[test]
fn rank_along_a_path_for_every_budget() {
    let r = robot();
    let path = arc();
    let rot = Rotation::identity();
    let full = path_rank(&r, &path, &rot, &PathReachOptions::default()).unwrap();
    for b in budgets(5_000) {
        let opt = PathReachOptions {
            max_boxes: b,
            segments: SegmentOptions {
                max_boxes: b,
                ..SegmentOptions::default()
            },
            ..PathReachOptions::default()
        };
        let got = match path_rank(&r, &path, &rot, &opt) {
            Ok(g) => g,
            Err(e) => panic!("budget {b}: {e}"),
        };
        for c in &got.configurations {
            let cc = &c.cables;
            let f = full_of(&full.configurations, |f| &f.cables, cc);
            let (valid, full_valid) = (c.valid_on_whole_path, f.valid_on_whole_path);
            check_valid_as_full(b, cc, (valid, c.index), (full_valid, f.index));
            if f.valid_on_whole_path {
                assert!(
                    c.valid_on_whole_path || c.undecided,
                    "budget {b}: CC {cc:?} valid on the whole path, reported neither valid nor undecided"
                );
            }
            if f.valid_on_whole_path || !f.intervals.is_empty() {
                assert!(
                    !c.intervals.is_empty() || c.undecided,
                    "budget {b}: CC {cc:?} valid on part of the path, reported valid nowhere"
                );
            }
            assert!(c.certified || c.reason.is_some(), "budget {b}: {cc:?}");
        }
    }
}

#[test]
fn rank_over_a_surface_for_every_budget() {
    let r = robot();
    let disk = Surface::disk([1.0, 0.0, 2.0], 0.1, Plane::XY).unwrap();
    let rot = Rotation::identity();
    let full = surface_rank(&r, &disk, &rot, &SurfaceReachOptions::default()).unwrap();
    for b in [1, 2, 3, 4, 6, 10, 30, 100, 300, 1000, 3000] {
        let opt = SurfaceReachOptions {
            max_boxes: b,
            validity_boxes: b,
            ..SurfaceReachOptions::default()
        };
        let got = surface_rank(&r, &disk, &rot, &opt).unwrap();
        for c in &got.configurations {
            let cc = &c.cables;
            let f = full_of(&full.configurations, |f| &f.cables, cc);
            let (valid, full_valid) = (c.valid_on_whole_surface, f.valid_on_whole_surface);
            check_valid_as_full(b, cc, (valid, c.index), (full_valid, f.index));
            if c.not_valid.is_some() {
                assert!(!f.valid_on_whole_surface, "budget {b}: {:?}", c.cables);
            }
            if f.valid_on_whole_surface {
                assert!(
                    c.valid_on_whole_surface || c.undecided(),
                    "budget {b}: {cc:?}"
                );
            }
            if c.undecided() {
                assert!(c.reason.is_some(), "budget {b}: {:?}", c.cables);
            }
        }
    }
}

#[test]
fn plan_for_every_budget() {
    let (r, path, rot) = (robot(), arc(), Rotation::identity());
    let full = segments(&r, &path, &rot, &SegmentOptions::default()).unwrap();
    for b in [1, 2, 3, 5, 8, 20, 60, 200, 1000] {
        let mut opt = PlanOptions::default();
        opt.reach.max_boxes = b;
        opt.reach.segments.max_boxes = b;
        // A plan either exists (each portion's CC valid there) or is refused with an error.
        if let Ok(p) = plan(&r, &path, &rot, &opt) {
            for portion in &p.portions {
                let f = full_of(&full.configurations, |c| &c.cables, &portion.cables);
                let (a, z) = portion.t;
                for k in 1..16 {
                    let t = a + (z - a) * k as f64 / 16.0;
                    assert!(
                        in_outer(f, t),
                        "budget {b}: the plan uses CC {:?} at t = {t} where it is not valid",
                        portion.cables
                    );
                }
            }
            assert!(
                p.certified
                    || p.portions
                        .iter()
                        .all(|x| x.reach.reason.is_some() || x.reach.certified)
            );
        }
    }
}

/// The paper's robot, the pose (0, 1, 2) and the CC 3..8.
fn robot_pose_and_cc() -> (Robot, Pose, [usize; 6]) {
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    (robot(), pose, [3, 4, 5, 6, 7, 8])
}

#[test]
fn subcc_for_every_budget() {
    let (r, pose, cc) = robot_pose_and_cc();
    let full = subcc(&r, &pose, &cc, &SubccOptions::default()).unwrap();
    for b in budgets(2_000) {
        let opt = SubccOptions {
            max_boxes: b,
            ..SubccOptions::default()
        };
        let got = subcc(&r, &pose, &cc, &opt).unwrap();
        if got.verdict != Verdict::Undecided && full.verdict != Verdict::Undecided {
            assert_eq!(got.verdict, full.verdict, "budget {b}");
        }
        for (x, y) in got.subsets.iter().zip(&full.subsets) {
            use cablerank::criteria::SubsetResult::*;
            assert!(
                !matches!(
                    (x.result, y.result),
                    (NoSolution, Solution) | (Solution, NoSolution)
                ),
                "budget {b}: subset {:?}: {:?} vs full {:?}",
                x.cables,
                x.result,
                y.result
            );
        }
    }
}

#[test]
fn uncertain_for_every_budget() {
    let (r, pose, cc) = robot_pose_and_cc();
    let full = uncertain(&r, &pose, &cc, &UncertainOptions::default()).unwrap();
    for b in [1, 2, 3, 4, 6, 10, 30, 100, 300, 1000] {
        let opt = UncertainOptions {
            max_boxes: b,
            ..UncertainOptions::default()
        };
        let got = uncertain(&r, &pose, &cc, &opt).unwrap();
        if got.verdict != UncertainVerdict::Undecided && full.verdict != UncertainVerdict::Undecided
        {
            assert_eq!(got.verdict, full.verdict, "budget {b}, CC {cc:?}");
        }
    }
}

#[test]
fn map_points_for_every_budget() {
    let r = robot();
    let rot = Rotation::identity();
    for position in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0], [-2.0, -1.5, 1.0]] {
        let full = map_point(&r, position, &rot, &ReachOptions::default()).unwrap();
        for b in budgets(20_000) {
            let opt = ReachOptions {
                max_boxes: b,
                ..ReachOptions::default()
            };
            let got = map_point(&r, position, &rot, &opt).unwrap();
            assert_eq!(got.valid_ccs, full.valid_ccs, "budget {b} at {position:?}");
            assert_eq!(got.undecided_ccs, full.undecided_ccs, "budget {b}");
            if let (Some(g), Some(f), true) = (got.index, full.index, got.best == full.best) {
                assert!(
                    overlap((g.lo, g.hi), (f.lo, f.hi)),
                    "budget {b} at {position:?}: best index {g:?} vs full {f:?}"
                );
            }
            if got.best_certified {
                assert_eq!(got.best, full.best, "budget {b} at {position:?}");
            }
            if got.status != PointStatus::Ok {
                assert!(got.reason.is_some(), "budget {b} at {position:?}");
            }
            if got.status == PointStatus::NoValidCc {
                assert_eq!(full.status, PointStatus::NoValidCc, "budget {b}");
            }
        }
    }
}
