//! Tension limits along a path (SPEC sections 1 and 3, issue 15): the validity intervals of
//! `segments` with limits, against an independent floating-point check written here (dense
//! sampling of `t` with a float solve of `W_S tau = F`), on the paper's robot and on random
//! robots; criterion 1 along a path with limits (float ray search from sampled path points,
//! witnesses re-checked, the pose index at sampled points); and limits 0 and none change
//! nothing. Over a surface too (the disk of radius 0.2 around (1, 0, 2)).

mod common;

use common::segments_at_identity as run;

use cablerank::criteria::Condition;
use cablerank::criteria::{
    path_rank, plan, reach, segments, surface_rank, CcPathReach, CcSegments, NotValid,
    PathReachOptions, PlanOptions, ReachOptions, SegmentOptions, SurfaceReachOptions,
};
use cablerank::path::{Path, Plane, Surface};
use cablerank::Pose;
use cablerank::{Robot, Rotation};
use common::reach_checks::check_float_witness;
use common::{
    det6, example_robot, fibonacci_sphere, first_sign_change, float_matrix, float_tensions,
    random_position, random_robot,
};
use rand::{rngs::StdRng, SeedableRng};

const MIN: f64 = 0.5;
const MAX: f64 = 8.0;

fn limited(robot: &Robot, min: f64, max: f64) -> Robot {
    robot
        .with_tension_limits(Some(min), Some(max), "min", "max")
        .unwrap()
}

fn arc() -> Path {
    Path::parse("cos(t), sin(t), 2", 0.0, std::f64::consts::FRAC_PI_2).unwrap()
}

fn circle() -> Path {
    Path::circle([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap()
}

/// How far the float tensions of `cables` at `c(t)` are inside the limits: positive inside,
/// negative outside (NaN where the float solve fails). Scaled by the limits' size.
fn margin(robot: &Robot, path: &Path, t: f64, cables: &[usize]) -> f64 {
    let Some(tau) = float_tensions(robot, path.point_f64(t), cables) else {
        return f64::NAN;
    };
    cables
        .iter()
        .zip(&tau)
        .map(|(&c, &x)| {
            let (lo, hi) = robot.tension_limits()[c - 1];
            (x - lo).min(hi - x)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The float value of the condition `cond` at `c(t)`: `tau_i - limit` (its sign is the
/// side of the limit), or NaN for the singularity.
fn condition_value(robot: &Robot, path: &Path, t: f64, cables: &[usize], cond: Condition) -> f64 {
    condition_value_at(robot, path.point_f64(t), cables, cond)
}

/// `tau_i - limit` of the condition `cond` at the position `p` (NaN for the singularity).
fn condition_value_at(robot: &Robot, p: [f64; 3], cables: &[usize], cond: Condition) -> f64 {
    let tau = float_tensions(robot, p, cables);
    let limits = robot.tension_limits();
    match (cond, tau) {
        (Condition::Tension { cable }, Some(tau)) => {
            tau[cables.iter().position(|&c| c == cable).unwrap()] - limits[cable - 1].0
        }
        (Condition::TensionMax { cable }, Some(tau)) => {
            tau[cables.iter().position(|&c| c == cable).unwrap()] - limits[cable - 1].1
        }
        _ => f64::NAN,
    }
}

/// The independent check of one CC's validity intervals and crossings; returns how many
/// interval ends at a limit other than 0 were checked.
fn check_cc(robot: &Robot, path: &Path, cc: &CcSegments) -> usize {
    let (t0, t1) = path.range();
    let scale = robot.mass() * robot.gravity();
    let mut limit_ends = 0;
    for iv in &cc.intervals {
        let (a, b) = (iv.start.hi, iv.end.lo);
        // Valid on every sample strictly inside (a float solve, with a rounding slack).
        for k in 0..=400 {
            let t = a + (b - a) * (k as f64 / 400.0);
            if (t <= a && a > t0) || (t >= b && b < t1) {
                continue;
            }
            let m = margin(robot, path, t, &cc.cables);
            assert!(
                !(m < -1e-9 * scale),
                "{:?} at t = {t}: a tension is outside its limits by {m} N inside the certified interval [{a}, {b}]",
                cc.cables
            );
        }
        // Just beyond a certified end at a tension condition: that tension is beyond its limit.
        for (end, beyond) in [(&iv.start, iv.start.lo - 1e-7), (&iv.end, iv.end.hi + 1e-7)] {
            if !end.certified || end.lo <= t0 || end.hi >= t1 || end.conditions.len() != 1 {
                continue;
            }
            let cond = end.conditions[0];
            let v = condition_value(robot, path, beyond, &cc.cables, cond);
            match cond {
                Condition::Tension { cable } if robot.tension_limits()[cable - 1].0 > 0.0 => {
                    assert!(v < 0.0, "{:?} beyond {end:?}: {v}", cc.cables);
                    limit_ends += 1;
                }
                Condition::TensionMax { .. } => {
                    assert!(v > 0.0, "{:?} beyond {end:?}: {v}", cc.cables);
                    limit_ends += 1;
                }
                _ => {}
            }
        }
    }
    // Every certified simple crossing of a limit: the float tension crosses the limit on it.
    for x in &cc.crossings {
        if !x.simple || matches!(x.condition, Condition::Singularity) {
            continue;
        }
        let (u, v) = (
            condition_value(robot, path, x.lo - 1e-8, &cc.cables, x.condition),
            condition_value(robot, path, x.hi + 1e-8, &cc.cables, x.condition),
        );
        assert!(
            u * v <= 0.0 || u.is_nan() || v.is_nan(),
            "{:?} {x:?}: float values {u} {v} on both sides",
            cc.cables
        );
    }
    limit_ends
}

/// Limits 0 and none, given explicitly, give exactly today's validity intervals.
#[test]
fn zero_and_no_limits_change_nothing_along_paths() {
    let plain = example_robot();
    let explicit = limited(&plain, 0.0, f64::INFINITY);
    assert!(explicit.unlimited());
    for path in [arc(), circle()] {
        let (a, b) = (run(&plain, &path), run(&explicit, &path));
        assert_eq!(a.configurations, b.configurations);
        assert_eq!(a.boxes, b.boxes);
    }
}

/// The paper's robot with limits [0.5, 8] N on the arc and on the circle of radius 0.4:
/// every certified interval agrees with dense float sampling, and the limits do end some.
#[test]
fn paper_robot_with_limits_agrees_with_float_sampling() {
    let robot = limited(&example_robot(), MIN, MAX);
    let mut limit_ends = 0;
    let mut max_ends = 0;
    for path in [arc(), circle()] {
        let s = run(&robot, &path);
        for cc in &s.configurations {
            limit_ends += check_cc(&robot, &path, cc);
            max_ends += cc
                .intervals
                .iter()
                .flat_map(|i| [&i.start, &i.end])
                .filter(|e| {
                    e.conditions
                        .iter()
                        .any(|c| matches!(c, Condition::TensionMax { .. }))
                })
                .count();
        }
    }
    assert!(limit_ends >= 4 && max_ends >= 3, "{limit_ends} {max_ends}");
}

/// A limit makes the validity intervals shrink: each interval with limits lies inside one
/// without them.
#[test]
fn limits_only_shrink_the_validity_intervals() {
    let plain = example_robot();
    let robot = limited(&plain, MIN, MAX);
    for path in [arc(), circle()] {
        let (a, b) = (run(&plain, &path), run(&robot, &path));
        for (x, y) in a.configurations.iter().zip(&b.configurations) {
            for iv in &y.intervals {
                assert!(
                    x.intervals
                        .iter()
                        .any(|w| w.start.lo <= iv.start.hi && iv.end.lo <= w.end.hi),
                    "{:?} {iv:?} not in {:?}",
                    y.cables,
                    x.intervals
                );
            }
        }
    }
}

/// Random robots and straight segments, with limits around the tensions met: the float
/// check holds on every CC.
#[test]
fn random_robots_with_limits_agree_with_float_sampling() {
    let mut rng = StdRng::seed_from_u64(15);
    let (mut checked, mut limit_ends) = (0, 0);
    let opt = SegmentOptions::default();
    for _ in 0..12 {
        let robot = random_robot(&mut rng, 8);
        let (p, q) = (random_position(&mut rng), random_position(&mut rng));
        let Ok(path) = Path::segment(p, q) else {
            continue;
        };
        let w = robot.mass() * robot.gravity();
        let robot = limited(&robot, 0.05 * w, 0.8 * w);
        let Ok(s) = segments(&robot, &path, &Rotation::identity(), &opt) else {
            continue;
        };
        for cc in &s.configurations {
            limit_ends += check_cc(&robot, &path, cc);
            checked += cc.intervals.len();
        }
    }
    assert!(checked >= 5 && limit_ends >= 3, "{checked} {limit_ends}");
}

/// The float function of a condition at `p`: `det M_S (tau_i - limit)` (the zero set
/// criterion 1 measures), or `det M_S` for the singularity.
fn condition_field(robot: &Robot, p: [f64; 3], cables: &[usize], cond: Condition) -> f64 {
    let d = det6(float_matrix(robot, p, cables, None));
    let limits = robot.tension_limits();
    let (cable, lim) = match cond {
        Condition::Tension { cable } => (cable, limits[cable - 1].0),
        Condition::TensionMax { cable } => (cable, limits[cable - 1].1),
        Condition::Singularity => return d,
    };
    let k = cables.iter().position(|&c| c == cable).unwrap();
    match float_tensions(robot, p, cables) {
        Some(t) => d * (t[k] - lim),
        None => f64::NAN,
    }
}

/// The independent checks of criterion 1 along a path for one CC valid on all of it;
/// returns the number of limit conditions checked.
fn check_path_cc(robot: &Robot, path: &Path, cc: &CcPathReach, dirs: &[[f64; 3]]) -> usize {
    let (t0, t1) = path.range();
    let idx = cc.index.expect("an index on a whole-path CC");
    let mut limits = 0;
    for k in &cc.conditions {
        let f = |p: [f64; 3]| condition_field(robot, p, &cc.cables, k.condition);
        // The lower bound: no float sign change closer to any sampled path point.
        let lo = k.distance.lo;
        for j in 0..=20 {
            let c = path.point_f64(t0 + (t1 - t0) * j as f64 / 20.0);
            for u in dirs {
                let g = |s: f64| f([c[0] + s * u[0], c[1] + s * u[1], c[2] + s * u[2]]);
                if let Some(s) = first_sign_change(g, lo * 0.999_999, 100, 1e-12) {
                    panic!(
                        "{:?} {:?}: float sign change at {s} < lo {lo} from c({})",
                        cc.cables,
                        k.condition,
                        t0 + (t1 - t0) * j as f64 / 20.0
                    );
                }
            }
        }
        // The upper bound: the witness ends straddle the zero set (float) within hi of c(t).
        if let (Some(hi), Some(w)) = (k.distance.hi, &k.witness) {
            let what = format!("{:?} {:?}", cc.cables, k.condition);
            check_float_witness(&f, path.point_f64(w.t), &w.ends, hi, &what);
        }
        if !matches!(k.condition, Condition::Singularity) {
            limits += 1;
        }
    }
    // The path index is at most the pose index (with limits) at every sampled point.
    let opt = ReachOptions {
        index_only: true,
        ..ReachOptions::default()
    };
    for j in 0..=10 {
        let p = path.point_f64(t0 + (t1 - t0) * j as f64 / 10.0);
        let r = reach(robot, &Pose::new(p).unwrap(), &cc.cables, &opt).unwrap();
        assert!(
            idx.lo <= r.index.hi.unwrap() + 1e-12,
            "{:?}: path index {idx:?} above the pose index {:?}",
            cc.cables,
            r.index
        );
    }
    limits
}

/// Criterion 1 along the paper's arc and a short segment with limits [0.5, 8] N: every
/// distance (minimum, maximum, singularity) of every CC valid on the whole path agrees with
/// the float checks, and limits 0 and none give today's ranking.
#[test]
fn path_index_with_limits_agrees_with_float_checks() {
    let plain = example_robot();
    let robot = limited(&plain, MIN, MAX);
    let dirs = fibonacci_sphere(60);
    let opt = PathReachOptions::default();
    let segment = Path::segment([0.0, 1.0, 2.0], [0.3, 0.8, 2.1]).unwrap();
    let mut limits = 0;
    for path in [arc(), segment] {
        let r = path_rank(&robot, &path, &Rotation::identity(), &opt).unwrap();
        for cc in r.configurations.iter().filter(|c| c.valid_on_whole_path) {
            assert!(cc.certified, "{:?} {:?}", cc.cables, cc.reason);
            assert_eq!(cc.conditions.len(), 13);
            limits += check_path_cc(&robot, &path, cc, &dirs);
        }
        let explicit = limited(&plain, 0.0, f64::INFINITY);
        let (a, b) = (
            path_rank(&plain, &path, &Rotation::identity(), &opt).unwrap(),
            path_rank(&explicit, &path, &Rotation::identity(), &opt).unwrap(),
        );
        for (x, y) in a.configurations.iter().zip(&b.configurations) {
            assert_eq!(x.cables, y.cables);
            assert_eq!(x.index, y.index);
            assert_eq!(x.witness, y.witness);
        }
    }
    assert!(limits >= 24, "{limits}");
}

/// The CC schedule on the circle of radius 0.4 with limits [0.5, 8] N (no CC is valid on
/// all of it within the limits): every portion is certified, its CC's float tensions are
/// within the limits all along it, and its index is at most the pose index at its ends.
#[test]
fn plan_with_limits_keeps_every_portion_within_the_limits() {
    let robot = limited(&example_robot(), MIN, MAX);
    let path = circle();
    let p = plan(
        &robot,
        &path,
        &Rotation::identity(),
        &PlanOptions::default(),
    )
    .unwrap();
    assert!(p.certified);
    assert!(p.portions.len() >= 2, "{}", p.portions.len());
    let opt = ReachOptions {
        index_only: true,
        ..ReachOptions::default()
    };
    for q in &p.portions {
        let (a, b) = q.t;
        for k in 0..=200 {
            let t = a + (b - a) * k as f64 / 200.0;
            let m = margin(&robot, &path, t, &q.cables);
            assert!(m > 0.0, "{:?} at t = {t}: margin {m}", q.cables);
        }
        let idx = q.reach.index.unwrap();
        for t in [a, b] {
            let pose = Pose::new(path.point_f64(t)).unwrap();
            let r = reach(&robot, &pose, &q.cables, &opt).unwrap();
            assert!(idx.lo <= r.index.hi.unwrap() + 1e-12);
        }
    }
}

/// Criterion 1 over the disk of radius 0.2 around (1, 0, 2) with limits [0.5, 8] N: a CC
/// valid on the whole disk has float tensions within the limits on a grid of it and its
/// distances pass the float ray search from sampled disk points; a certificate of
/// non-validity names a tension beyond its limit (float) there; limits 0 and none change
/// nothing.
#[test]
fn surface_index_with_limits_agrees_with_float_checks() {
    let plain = example_robot();
    let robot = limited(&plain, MIN, MAX);
    let disk = Surface::disk([1.0, 0.0, 2.0], 0.2, Plane::XY).unwrap();
    let opt = SurfaceReachOptions::default();
    let r = surface_rank(&robot, &disk, &Rotation::identity(), &opt).unwrap();
    let ((u0, u1), (v0, v1)) = disk.ranges();
    let grid: Vec<(f64, f64)> = (0..=6)
        .flat_map(|i| (0..=6).map(move |j| (i as f64 / 6.0, j as f64 / 6.0)))
        .map(|(a, b)| (u0 + a * (u1 - u0), v0 + b * (v1 - v0)))
        .collect();
    let dirs = fibonacci_sphere(40);
    let (mut whole, mut not_valid) = (0, 0);
    for cc in &r.configurations {
        if cc.valid_on_whole_surface {
            whole += 1;
            assert!(cc.certified, "{:?} {:?}", cc.cables, cc.reason);
            for &(u, v) in &grid {
                let p = disk.point_f64(u, v);
                let t = float_tensions(&robot, p, &cc.cables).unwrap();
                assert!(
                    t.iter().all(|&x| x > MIN && x < MAX),
                    "{:?} {t:?}",
                    cc.cables
                );
            }
            for k in &cc.conditions {
                let lo = k.distance.lo;
                for &(u, v) in grid.iter().step_by(4) {
                    let c = disk.point_f64(u, v);
                    for d in &dirs {
                        let g = |s: f64| {
                            let p = [c[0] + s * d[0], c[1] + s * d[1], c[2] + s * d[2]];
                            condition_field(&robot, p, &cc.cables, k.condition)
                        };
                        assert!(
                            first_sign_change(g, lo * 0.999_999, 100, 1e-12).is_none(),
                            "{:?} {:?}: a float zero closer than lo {lo} to c({u}, {v})",
                            cc.cables,
                            k.condition
                        );
                    }
                }
            }
        }
        if let Some(NotValid::Invalid {
            position,
            condition,
            ..
        }) = &cc.not_valid
        {
            not_valid += 1;
            let v = condition_value_at(&robot, *position, &cc.cables, *condition);
            let beyond = match condition {
                Condition::TensionMax { .. } => v > 0.0,
                _ => v < 0.0,
            };
            assert!(
                beyond || v.is_nan(),
                "{:?} {condition:?} at {position:?}: {v}",
                cc.cables
            );
        }
    }
    assert!(whole >= 1 && not_valid >= 10, "{whole} {not_valid}");
    let explicit = limited(&plain, 0.0, f64::INFINITY);
    let (a, b) = (
        surface_rank(&plain, &disk, &Rotation::identity(), &opt).unwrap(),
        surface_rank(&explicit, &disk, &Rotation::identity(), &opt).unwrap(),
    );
    for (x, y) in a.configurations.iter().zip(&b.configurations) {
        assert_eq!(
            (&x.cables, x.index, &x.witness),
            (&y.cables, y.index, &y.witness)
        );
        assert_eq!(x.not_valid, y.not_valid);
    }
}
