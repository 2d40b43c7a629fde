//! Integration tests of criterion 1 along a path (SPEC section 3, "Index on a path"): the
//! paper's arc and circle on the example robot (which CCs are valid on the whole path, their
//! path index, printed), the path index against criterion 1 at sampled points of the path,
//! the witnesses re-checked independently, and CCs not valid on the whole path.

mod common;
use common::{arc, circle};

use cablerank::criteria::{path_rank, path_reach, CcPathReach, PathRanking, PathReachOptions};
use cablerank::interval::{pt, Interval};
use cablerank::path::Path;
use cablerank::{Robot, Rotation};
use common::reach_checks::{check_witness_ends, dist3, pose_index_at_sample, random_robots_around};
use std::time::Instant;

fn robot() -> Robot {
    common::example_robot()
}

fn show(c: &CcPathReach) -> String {
    let cables = &c.cables;
    match (&c.index, &c.argmin) {
        (Some(i), Some(a)) => format!(
            "{cables:?} index [{:.12}, {:.12}] at t in [{:.10}, {:.10}] ({:?}, certain {}) certified {}",
            i.lo,
            i.hi.unwrap_or(f64::NAN),
            a.t_lo,
            a.t_hi,
            a.condition,
            a.condition_certified,
            c.certified
        ),
        (Some(i), None) => format!(
            "{:?} index >= {:.12} certified {}",
            c.cables, i.lo, c.certified
        ),
        _ => format!(
            "{:?} not valid on the whole path ({} intervals)",
            c.cables,
            c.intervals.len()
        ),
    }
}

fn rank(path: &Path, what: &str) -> PathRanking {
    let start = Instant::now();
    let opt = PathReachOptions::default();
    let rk = path_rank(&robot(), path, &Rotation::identity(), &opt).unwrap();
    let el = start.elapsed();
    for c in whole(&rk) {
        println!(
            "{what}: {}  boxes {:?}",
            show(c),
            c.conditions.iter().map(|k| k.boxes).collect::<Vec<_>>()
        );
    }
    println!(
        "{what}: {} of {} CCs valid on the whole path, rank in {el:?}",
        whole(&rk).len(),
        rk.configurations.len()
    );
    rk
}

/// The CCs of `rk` valid on the whole path.
fn whole(rk: &PathRanking) -> Vec<&CcPathReach> {
    rk.configurations
        .iter()
        .filter(|c| c.valid_on_whole_path)
        .collect()
}

/// `c(t)` of the expression paths above, with intervals (independent of the core's path).
fn point(path_is_arc: bool, t: f64) -> [Interval; 3] {
    let t = pt(t);
    if path_is_arc {
        [t.cos(), t.sin(), pt(2.0)]
    } else {
        [pt(1.0) + pt(0.4) * t.cos(), pt(0.4) * t.sin(), pt(2.0)]
    }
}

/// The witness of every condition with an upper bound, re-checked: the determinant's proven
/// signs at the two ends (core pose geometry, interval elimination) are opposite, and both
/// ends are within the upper bound of `c(t)`.
fn check_witnesses(robot: &Robot, c: &CcPathReach, path_is_arc: bool) -> usize {
    check_witnesses_with(robot, c, &|t| point(path_is_arc, t))
}

fn check_witnesses_with(
    robot: &Robot,
    c: &CcPathReach,
    point: &dyn Fn(f64) -> [Interval; 3],
) -> usize {
    let mut n = 0;
    for k in &c.conditions {
        let (Some(h), Some(w)) = (k.distance.hi, &k.witness) else {
            continue;
        };
        let at = format!("c({})", w.t);
        check_witness_ends(robot, &c.cables, k.condition, h, &w.ends, &point(w.t), &at);
        let (a, b) = k.argmin.unwrap();
        assert!(a <= w.t && w.t <= b);
        n += 1;
    }
    n
}

/// The path index never exceeds the pose index at sampled points, and is within the
/// sampling resolution (the index is 1-Lipschitz in the position) of the smallest one.
fn check_against_samples(robot: &Robot, path: &Path, c: &CcPathReach, samples: usize) {
    let (t0, t1) = path.range();
    let idx = c.index.unwrap();
    let hi = idx.hi.unwrap();
    let mut smallest = f64::INFINITY;
    let mut step = 0.0f64;
    let mut prev: Option<[f64; 3]> = None;
    for k in 0..samples {
        let t = t0 + (t1 - t0) * k as f64 / (samples - 1) as f64;
        let p = path.point_f64(t);
        if let Some(q) = prev {
            step = step.max(dist3(p, q));
        }
        prev = Some(p);
        let lo = pose_index_at_sample(robot, p, &c.cables, idx, "path", &format!("t = {t}"));
        smallest = smallest.min(lo);
    }
    assert!(hi >= smallest - step / 2.0 - 1e-9, "{:?}: path index {idx:?} more than half a step ({step}) below the smallest sampled pose index {smallest}", c.cables);
    println!(
        "{:?}: path index {:.10}, smallest of {samples} sampled pose indices {:.10} (step {:.4} m)",
        c.cables, hi, smallest, step
    );
}

#[test]
fn the_papers_arc() {
    let r = robot();
    let rk = rank(&arc(), "arc");
    let whole = whole(&rk);
    assert!(!whole.is_empty());
    for c in &whole {
        assert!(c.certified, "{}", show(c));
        let i = c.index.unwrap();
        assert!(i.hi.unwrap() - i.lo <= 1e-9);
        assert!(check_witnesses(&r, c, true) >= 1);
        check_against_samples(&r, &arc(), c, 41);
    }
    // The others get their intervals (or none) and no index.
    for c in rk.configurations.iter().filter(|c| !c.valid_on_whole_path) {
        assert!(c.index.is_none() && c.conditions.is_empty() && c.reason.is_some());
    }
}

#[test]
fn the_papers_circle() {
    let r = robot();
    let rk = rank(&circle(), "circle");
    for c in whole(&rk) {
        assert!(c.certified, "{}", show(c));
        check_witnesses(&r, c, false);
        check_against_samples(&r, &circle(), c, 61);
    }
}

#[test]
fn one_cc_on_the_arc_and_one_not_valid_on_it() {
    let r = robot();
    let opt = PathReachOptions::default();
    let start = Instant::now();
    let c = path_reach(&r, &arc(), &Rotation::identity(), &[8, 7, 6, 5, 4, 3], &opt).unwrap();
    println!(
        "one CC on the arc (validity intervals included): {:?}",
        start.elapsed()
    );
    assert_eq!(c.cables, vec![3, 4, 5, 6, 7, 8]);
    if c.valid_on_whole_path {
        assert!(c.certified);
    }
    let rk = path_rank(&r, &arc(), &Rotation::identity(), &opt).unwrap();
    let partial = rk
        .configurations
        .iter()
        .find(|c| !c.valid_on_whole_path && !c.intervals.is_empty())
        .expect("a CC valid on part of the arc");
    let p = path_reach(&r, &arc(), &Rotation::identity(), &partial.cables, &opt).unwrap();
    assert!(!p.valid_on_whole_path && p.index.is_none() && !p.intervals.is_empty());
    assert_eq!(p.intervals, partial.intervals);
    assert!(path_reach(&r, &arc(), &Rotation::identity(), &[1, 2, 3], &opt).is_err());
    assert!(path_reach(
        &r,
        &arc(),
        &Rotation::identity(),
        &[1, 2, 3, 4, 5, 6],
        &PathReachOptions { tol: -1.0, ..opt }
    )
    .is_err());
}

/// The CC schedule: portions cover the path end to end, each certified valid on all of it,
/// the plan's index is the smallest portion index and never below the grid's best
/// bottleneck by more than the grid's resolution; slack lengths exceed every sampled
/// distance.
fn check_plan(path: &Path, what: &str) {
    use cablerank::criteria::{plan, PlanOptions};
    let r = robot();
    let start = Instant::now();
    let p = plan(&r, path, &Rotation::identity(), &PlanOptions::default()).unwrap();
    println!(
        "{what}: plan in {:?}, index {:?}, grid bottleneck {:.9}",
        start.elapsed(),
        p.index,
        p.grid_bottleneck
    );
    let (t0, t1) = path.range();
    assert_eq!(p.portions.first().unwrap().t.0, t0);
    assert_eq!(p.portions.last().unwrap().t.1, t1);
    for w in p.portions.windows(2) {
        assert_eq!(w[0].t.1, w[1].t.0);
        assert_ne!(w[0].cables, w[1].cables);
    }
    assert!(p.certified);
    for q in &p.portions {
        let i = q.reach.index.unwrap();
        println!(
            "  t in [{:.6}, {:.6}]  CC {:?}  index [{:.10}, {:.10}]  slack {:?}",
            q.t.0,
            q.t.1,
            q.cables,
            i.lo,
            i.hi.unwrap(),
            q.slack
                .iter()
                .map(|s| (s.cable, (s.command * 1e4).round() / 1e4))
                .collect::<Vec<_>>()
        );
        assert!(q.reach.valid_on_whole_path);
        assert!(p.index.lo <= i.lo);
        for s in &q.slack {
            for k in 0..=20 {
                let t = q.t.0 + (q.t.1 - q.t.0) * k as f64 / 20.0;
                let c = path.point_f64(t);
                let cab = &r.cables()[s.cable - 1];
                let d = (0..3)
                    .map(|l| (c[l] + cab.attachment[l] - cab.anchor[l]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(d <= s.max_length + 1e-12 && s.command >= s.max_length + 0.05 - 1e-12);
            }
        }
    }
    let step = dist3(path.point_f64(t0), path.point_f64(t0 + (t1 - t0) / 64.0));
    assert!(
        p.index.hi.unwrap() >= p.grid_bottleneck - step - 1e-6,
        "{:?} {}",
        p.index,
        p.grid_bottleneck
    );
}

#[test]
fn plans_on_the_papers_paths() {
    check_plan(&arc(), "arc");
    check_plan(&circle(), "circle");
}

/// Random robots, small horizontal circles around random poses: every CC valid on the whole
/// circle has a certified path index below the pose index at every sampled point and within
/// the sampling resolution of the smallest, and its witnesses check out.
#[test]
fn random_robots_and_circles() {
    use cablerank::path::Plane;
    let (rot, opt) = (Rotation::identity(), PathReachOptions::default());
    let (paths, ccs) = random_robots_around(2024, 0.2, 12, |r, centre, radius| {
        let path = Path::circle(centre, radius, Plane::XY).ok()?;
        let rk = path_rank(r, &path, &rot, &opt).ok()?;
        let checked = whole(&rk).into_iter().take(3).inspect(|c| {
            assert!(c.certified, "{}", show(c));
            let enclose = |t: f64| path.enclose_value(pt(t)).0;
            assert!(check_witnesses_with(r, c, &enclose) >= 1);
            check_against_samples(r, &path, c, 25);
        });
        Some(checked.count())
    });
    println!(
        "random robots: {paths} circles analysed, {ccs} CCs valid on the whole circle checked"
    );
    assert!(ccs >= 5, "only {ccs} CCs checked");
}
