//! Integration tests of trajectories (SPEC section 3, "On a trajectory"), grouped by theme:
//! validity intervals of the paper's two paths against floating-point sign changes on fine
//! grids; the start of each path against `configurations` at that pose; stretches far
//! shorter than a millimetre; the built-in shapes; bad input.

mod common;
use common::{arc, circle};

use common::segments_at_identity as run;

use cablerank::criteria::cc_polynomials;
use cablerank::criteria::{segments, CcSegments, SegmentOptions, Segments};
use cablerank::path::{parse_range, Path, Plane};
use cablerank::solve::FloatPoly;
use cablerank::{configurations, Pose, Robot, Rotation, Status};
use std::f64::consts::PI;

fn robot() -> Robot {
    common::example_robot()
}

fn inside_some(c: &CcSegments, t: f64, strict: bool) -> bool {
    c.intervals.iter().any(|i| {
        if strict {
            i.start.hi < t && t < i.end.lo
        } else {
            i.start.lo <= t && t <= i.end.hi
        }
    })
}

fn in_undecided(c: &CcSegments, a: f64, b: f64) -> bool {
    c.undecided.iter().any(|u| u.lo <= b && a <= u.hi)
}

/// Compare `s` with floating-point values of the 7 determinants of every CC at `n + 1`
/// grid points (the polynomials' coefficient midpoints, at the same expansion point):
/// - in each grid cell where every float value at the two ends is clearly nonzero, the
///   parity of the sign changes of each determinant is that of its certified crossings in
///   the cell (no sign change missed, none invented);
/// - at each grid point where the 7 values are clearly nonzero, the floating-point status
///   agrees with the intervals (inside an interval: valid; valid: within an interval's hull);
/// - every change of the floating-point status between two grid points is bracketed by an
///   interval end within that cell.
#[allow(clippy::needless_range_loop)]
fn check_against_grid(robot: &Robot, path: &Path, s: &Segments, n: usize) -> usize {
    let (t0, t1) = s.range;
    // n equal steps, the last grid point exactly t1.
    let mut ts: Vec<f64> = (0..n)
        .map(|k| t0 + (t1 - t0) * k as f64 / n as f64)
        .collect();
    ts.push(t1);
    let pts: Vec<[f64; 3]> = ts.iter().map(|&t| path.point_f64(t)).collect();
    let mut transitions = 0;
    for cc in &s.configurations {
        let p = cc_polynomials(robot, &Rotation::identity(), s.c0, &cc.cables);
        let polys: Vec<FloatPoly> = p
            .tension
            .iter()
            .chain(std::iter::once(&p.singularity))
            .map(FloatPoly::new)
            .collect();
        let vals: Vec<Vec<f64>> = polys
            .iter()
            .map(|f| {
                pts.iter()
                    .map(|c| f.eval([c[0] - s.c0[0], c[1] - s.c0[1], c[2] - s.c0[2]]))
                    .collect()
            })
            .collect();
        let scale: Vec<f64> = vals
            .iter()
            .map(|v| v.iter().fold(0.0f64, |m, x| m.max(x.abs())))
            .collect();
        let clear = |j: usize, k: usize| vals[j][k].abs() > 1e-9 * scale[j];
        let cond = |j: usize| {
            if j == 6 {
                cablerank::criteria::Condition::Singularity
            } else {
                cablerank::criteria::Condition::Tension {
                    cable: cc.cables[j],
                }
            }
        };
        for j in 0..7 {
            for k in 0..n {
                if !(clear(j, k) && clear(j, k + 1)) {
                    continue;
                }
                let (a, b) = (ts[k], ts[k + 1]);
                let found = cc
                    .crossings
                    .iter()
                    .filter(|x| x.condition == cond(j) && x.lo >= a && x.hi <= b)
                    .count();
                let float_change = (vals[j][k] > 0.0) != (vals[j][k + 1] > 0.0);
                let undecided = cc
                    .undecided
                    .iter()
                    .any(|u| u.condition == Some(cond(j)) && u.lo <= b && a <= u.hi);
                if !undecided {
                    assert_eq!(found % 2 == 1, float_change, "CC {:?} {:?}: cell [{a}, {b}]: {found} certified crossings, float sign change {float_change}", cc.cables, cond(j));
                }
            }
        }
        let status = |k: usize| -> Option<bool> {
            if !(0..7).all(|j| clear(j, k)) {
                return None;
            }
            let d = vals[6][k] > 0.0;
            Some((0..6).all(|j| (vals[j][k] > 0.0) == d))
        };
        for k in 0..=n {
            let t = ts[k];
            match status(k) {
                Some(true) => assert!(
                    inside_some(cc, t, false) || in_undecided(cc, t, t),
                    "CC {:?} valid at t = {t} in floating point, outside its intervals {:?}",
                    cc.cables,
                    cc.intervals
                ),
                Some(false) => assert!(
                    !inside_some(cc, t, true),
                    "CC {:?} invalid at t = {t} in floating point, inside an interval",
                    cc.cables
                ),
                None => {}
            }
            if k < n {
                if let (Some(x), Some(y)) = (status(k), status(k + 1)) {
                    if x != y {
                        transitions += 1;
                        let (a, b) = (ts[k], ts[k + 1]);
                        let bracketed = cc.intervals.iter().any(|i| {
                            let s_in = x != y && !x && a <= i.start.lo && i.start.hi <= b;
                            let e_in = x && a <= i.end.lo && i.end.hi <= b;
                            s_in || e_in
                        });
                        assert!(
                            bracketed || in_undecided(cc, a, b),
                            "CC {:?}: status changes in [{a}, {b}] with no interval end there",
                            cc.cables
                        );
                    }
                }
            }
        }
    }
    transitions
}

/// Certified statuses at some grid points (every `step`-th) agree with the intervals.
fn check_against_configurations(robot: &Robot, path: &Path, s: &Segments, n: usize, step: usize) {
    let (t0, t1) = s.range;
    for k in (0..=n).step_by(step) {
        let t = if k == n {
            t1
        } else {
            t0 + (t1 - t0) * k as f64 / n as f64
        };
        let pose = Pose::new(path.point_f64(t)).unwrap();
        for (cc, at) in s
            .configurations
            .iter()
            .zip(configurations(robot, &pose).unwrap())
        {
            assert_eq!(cc.cables, at.cables);
            match at.status {
                Status::Valid => assert!(
                    inside_some(cc, t, false) || in_undecided(cc, t, t),
                    "{:?} valid at t = {t}",
                    cc.cables
                ),
                Status::Invalid => assert!(
                    !inside_some(cc, t, true),
                    "{:?} invalid at t = {t}",
                    cc.cables
                ),
                Status::Undecided => {}
            }
        }
    }
}

fn assert_tight(s: &Segments) {
    for cc in &s.configurations {
        for x in &cc.crossings {
            assert!(
                x.lo <= x.hi && x.hi - x.lo <= s.tol,
                "CC {:?}: crossing {x:?} wider than tol",
                cc.cables
            );
        }
        for i in &cc.intervals {
            assert!(i.start.hi <= i.end.lo, "CC {:?}: {i:?}", cc.cables);
        }
        for w in cc.intervals.windows(2) {
            assert!(w[0].end.hi <= w[1].start.lo);
        }
    }
}

// ---------------------------------------------------------------------------------------
// The paper's two paths.

#[test]
fn arc_validity_ends_agree_with_float_sign_changes_on_a_fine_grid() {
    let r = robot();
    let p = arc();
    let s = run(&r, &p);
    assert_tight(&s);
    let transitions = check_against_grid(&r, &p, &s, 20_000);
    assert!(transitions >= 10, "{transitions}");
    check_against_configurations(&r, &p, &s, 20_000, 50);
    assert_eq!(
        s.configurations
            .iter()
            .filter(|c| c.valid_somewhere())
            .count(),
        10
    );
}

#[test]
fn circle_validity_ends_agree_with_float_sign_changes_on_a_fine_grid() {
    let (r, p) = (robot(), circle());
    let s = run(&r, &p);
    assert_tight(&s);
    check_against_grid(&r, &p, &s, 20_000);
    check_against_configurations(&r, &p, &s, 20_000, 50);
    // The determinants do change sign on the circle; the computation decides what follows.
    assert!(
        s.configurations
            .iter()
            .map(|c| c.crossings.len())
            .sum::<usize>()
            > 10
    );
}

#[test]
fn the_start_of_each_path_has_the_ccs_valid_at_its_first_pose() {
    let r = robot();
    for (p, first) in [(arc(), [1.0, 0.0, 2.0]), (circle(), [1.4, 0.0, 2.0])] {
        let s = run(&r, &p);
        let at = configurations(&r, &Pose::new(first).unwrap()).unwrap();
        for (cc, c) in s.configurations.iter().zip(&at) {
            let from_start = cc
                .intervals
                .first()
                .is_some_and(|i| i.start.lo == 0.0 && i.start.hi == 0.0);
            match c.status {
                Status::Valid => assert!(
                    from_start,
                    "{:?} valid at {first:?} but not from t = 0",
                    cc.cables
                ),
                Status::Invalid => assert!(!from_start, "{:?} invalid at {first:?}", cc.cables),
                Status::Undecided => {}
            }
        }
        assert!(at.iter().any(|c| c.status == Status::Valid));
    }
}

#[test]
fn a_rotated_platform_starts_with_the_ccs_valid_at_its_first_pose() {
    let r = robot();
    let rot = Rotation::from_rpy_deg([0.0, 0.0, 5.0]).unwrap();
    let s = segments(&r, &arc(), &rot, &SegmentOptions::default()).unwrap();
    let at = configurations(&r, &Pose::with_rotation([1.0, 0.0, 2.0], rot).unwrap()).unwrap();
    for (cc, c) in s.configurations.iter().zip(&at) {
        let from_start = cc.intervals.first().is_some_and(|i| i.start.hi == 0.0);
        if c.status != Status::Undecided {
            assert_eq!(from_start, c.status == Status::Valid, "{:?}", cc.cables);
        }
    }
}

/// On the full unit circle `(cos t, sin t, 2)`, `t in [0, 2 pi]`, some CC is valid only on a
/// stretch far shorter than a millimetre: it is found, certified valid inside, and not valid
/// just outside.
#[test]
fn stretches_far_shorter_than_a_millimetre_are_found() {
    let r = robot();
    let p = Path::parse("cos(t), sin(t), 2", 0.0, 2.0 * PI).unwrap();
    let s = run(&r, &p);
    assert_tight(&s);
    let mut short = 0;
    for cc in &s.configurations {
        for i in &cc.intervals {
            let len = i.end.lo - i.start.hi; // radius 1 m: parameter length = arc length, m
            if len < 1e-3 {
                short += 1;
                let status_at = |t: f64| {
                    let pose = Pose::new(p.point_f64(t)).unwrap();
                    cablerank::statics::tensions(&r, &pose, &cc.cables)
                        .unwrap()
                        .status
                };
                for frac in [0.01, 0.5, 0.99] {
                    let t = i.start.hi + frac * len;
                    assert_eq!(status_at(t), Status::Valid, "{:?} at {t}", cc.cables);
                }
                for t in [i.start.lo - 1e-7, i.end.hi + 1e-7] {
                    assert_ne!(status_at(t), Status::Valid, "{:?} at {t}", cc.cables);
                }
            }
        }
    }
    assert!(short >= 1, "no stretch shorter than 1 mm");
    check_against_grid(&r, &p, &s, 20_000);
}

#[test]
fn a_coarser_tolerance_gives_enclosures_that_overlap_the_fine_ones() {
    let r = robot();
    let fine = run(&r, &arc());
    let opts = SegmentOptions {
        tol: 1e-5,
        ..SegmentOptions::default()
    };
    let coarse = segments(&r, &arc(), &Rotation::identity(), &opts).unwrap();
    assert_tight(&coarse);
    for (f, c) in fine.configurations.iter().zip(&coarse.configurations) {
        assert_eq!(f.intervals.len(), c.intervals.len(), "{:?}", f.cables);
        for (a, b) in f.intervals.iter().zip(&c.intervals) {
            assert!(a.start.lo <= b.start.hi && b.start.lo <= a.start.hi);
            assert!(a.end.lo <= b.end.hi && b.end.lo <= a.end.hi);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Shapes.

#[test]
fn the_built_in_circle_agrees_with_the_expression() {
    let r = robot();
    let a = run(&r, &circle());
    let b = run(&r, &Path::circle([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap());
    for (x, y) in a.configurations.iter().zip(&b.configurations) {
        assert_eq!(x.intervals.len(), y.intervals.len(), "{:?}", x.cables);
        assert_eq!(x.crossings.len(), y.crossings.len(), "{:?}", x.cables);
        for (u, v) in x.crossings.iter().zip(&y.crossings) {
            assert_eq!(u.condition, v.condition);
            assert!((u.lo - v.lo).abs() < 1e-9);
        }
    }
}

#[test]
fn polylines_and_splines_agree_with_float_grids() {
    let r = robot();
    let pts = [
        [-2.0, -1.0, 1.0],
        [0.0, 1.0, 2.0],
        [2.0, 0.5, 2.5],
        [1.0, -2.0, 1.5],
    ];
    for p in [
        Path::polyline(&pts).unwrap(),
        Path::catmull_rom(&pts).unwrap(),
        Path::segment(pts[0], pts[2]).unwrap(),
    ] {
        let s = run(&r, &p);
        assert_tight(&s);
        check_against_grid(&r, &p, &s, 4000);
        check_against_configurations(&r, &p, &s, 4000, 40);
    }
}

#[test]
fn a_path_with_an_unbounded_derivative_is_handled() {
    // sqrt(t) has no bounded derivative at t = 0: the mean-value form is useless there and
    // bisection alone must do.
    let r = robot();
    let p = Path::parse("sqrt(t), 0.5, 2", 0.0, 1.0).unwrap();
    let s = run(&r, &p);
    assert_tight(&s);
    check_against_grid(&r, &p, &s, 4000);
}

// ---------------------------------------------------------------------------------------
// Bad input.

#[test]
fn an_unparsable_expression_names_its_column() {
    let e = Path::parse("cos(t), sin(t)*, 2", 0.0, 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "path: column 16: expected an expression after '*', found ','"
    );
    let e = Path::parse("cos(t), sin(t), 2 +", 0.0, 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "path: column 20: expected an expression after '+'");
    let e = parse_range("0:pi/", "--t").unwrap_err().to_string();
    assert_eq!(e, "--t: column 6: expected an expression after '/'");
}

#[test]
fn an_empty_parameter_range_is_an_error() {
    for range in ["pi/2:0", "1:1"] {
        let e = parse_range(range, "--t").unwrap_err().to_string();
        assert!(e.contains("is empty"), "{range}: {e}");
    }
    let e = Path::parse("cos(t), sin(t), 2", 1.0, 0.0).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("t: the parameter range [1, 0] is empty"),
        "{e}"
    );
}

#[test]
fn a_path_leaving_the_frame_is_an_error() {
    let r = robot();
    let check = |text: &str, t1: f64, want: &str| {
        let p = Path::parse(text, 0.0, t1).unwrap();
        let e = segments(&r, &p, &Rotation::identity(), &SegmentOptions::default()).unwrap_err();
        assert!(e.to_string().contains(want), "{text}: {e}");
        e
    };
    let e = check(
        "10*cos(t), 0, 2",
        1.0,
        "the path leaves the robot's frame at t = ",
    );
    assert_eq!(e.kind(), "invalid_pose");
    assert!(e.to_string().contains("has x outside the anchors' range"));
    // Leaves through the side y = 5.37281 at t = 0.767544...: the first proven point.
    let e = check("0, 7*t, 2", 1.0, "has y outside the anchors' range");
    let t: f64 = e
        .to_string()
        .split("at t = ")
        .nth(1)
        .unwrap()
        .split(':')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((t - 5.37281 / 7.0).abs() < 1e-9, "{e}");
    check(
        "0, 0, 4+t",
        1.0,
        "is not below its anchor (the robot is not suspended there)",
    );
    let p = Path::parse("log(t), 0, 2", -1.0, 1.0).unwrap();
    let e = segments(&r, &p, &Rotation::identity(), &SegmentOptions::default()).unwrap_err();
    assert_eq!(e.to_string(), "path: the path expression is undefined for t in [-1, 0] (column 1: the logarithm of a number <= 0)");
    // Undefined at the single point t = 0 only.
    let p = Path::parse("log(t), 0, 2", 0.0, 1.0).unwrap();
    let e = segments(&r, &p, &Rotation::identity(), &SegmentOptions::default()).unwrap_err();
    assert_eq!(e.to_string(), "path: the path expression is undefined at t = 0 (column 1: the logarithm of a number <= 0)");
}

#[test]
fn a_path_on_which_no_cc_is_valid_is_an_error() {
    let r = robot();
    let p = Path::segment([0.0, -5.0, 2.0], [4.0, -5.0, 2.0]).unwrap();
    let e = segments(&r, &p, &Rotation::identity(), &SegmentOptions::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "path: no cable configuration is valid anywhere on this path"
    );
}

#[test]
fn bad_options_are_errors() {
    let r = robot();
    for tol in [0.0, -1.0, f64::NAN] {
        let e = segments(
            &r,
            &arc(),
            &Rotation::identity(),
            &SegmentOptions {
                tol,
                ..SegmentOptions::default()
            },
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("tol:"), "{e}");
    }
}

/// A straight path tangent to the zero set of a tension (through a floating-point point of
/// it, along a direction orthogonal to the gradient): the determinant has a double zero, or
/// two zeros very close together, or none, depending on rounding. It must be reported as an
/// undecided stretch or as an even number of certified crossings there, and never make the
/// CC valid across a crossing it missed.
#[test]
fn a_tangential_zero_is_reported_not_missed() {
    let r = robot();
    let s = run(&r, &arc());
    let cc = s
        .configurations
        .iter()
        .find(|c| c.cables == [1, 2, 3, 5, 6, 7])
        .unwrap();
    let x = cc
        .crossings
        .iter()
        .find(|x| x.condition == cablerank::criteria::Condition::Tension { cable: 1 })
        .unwrap();
    let t = 0.5 * (x.lo + x.hi);
    let c = [t.cos(), t.sin(), 2.0];
    let p = cc_polynomials(&r, &Rotation::identity(), c, &cc.cables);
    let j = cc.cables.iter().position(|&k| k == 1).unwrap();
    let (_, g, _) = FloatPoly::new(&p.tension[j]).eval_all([0.0; 3]);
    let n = (g[0] * g[0] + g[1] * g[1]).sqrt();
    let v = [-g[1] / n, g[0] / n, 0.0];
    let h = 0.1;
    let path = Path::segment(
        [c[0] - h * v[0], c[1] - h * v[1], 2.0],
        [c[0] + h * v[0], c[1] + h * v[1], 2.0],
    )
    .unwrap();
    let seg = run(&r, &path);
    let mid = 0.5 * (seg.range.0 + seg.range.1);
    let cs = seg
        .configurations
        .iter()
        .find(|k| k.cables == cc.cables)
        .unwrap();
    let cond = cablerank::criteria::Condition::Tension { cable: 1 };
    let near = |lo: f64, hi: f64| lo <= mid + 1e-4 && mid - 1e-4 <= hi;
    let crossings = cs
        .crossings
        .iter()
        .filter(|x| x.condition == cond && near(x.lo, x.hi))
        .count();
    let undecided = cs
        .undecided
        .iter()
        .filter(|u| u.condition == Some(cond) && near(u.lo, u.hi))
        .count();
    eprintln!(
        "TANGENT {crossings} {undecided} {:?} {:?}",
        cs.crossings, cs.undecided
    );
    assert!(
        undecided > 0 || crossings % 2 == 0,
        "{crossings} crossings, {undecided} undecided: {:?}",
        cs
    );
    check_against_grid(&r, &path, &seg, 4000);
}
