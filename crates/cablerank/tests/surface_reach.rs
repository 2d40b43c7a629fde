//! Integration tests of criterion 1 over a surface (SPEC section 3, "On a surface"): the
//! paper's circle filled in (the disk of radius 0.4 around (1, 0, 2) in the plane z = 2)
//! against the circle path, the surface index against the pose index at sampled points, a
//! surface of zero extent in v against the path it reduces to, the witnesses and the
//! certificates of non-validity re-checked independently, and bad input.

mod common;
use common::circle;

use cablerank::criteria::{
    path_rank, path_reach, CcSurfaceReach, NotValid, PathReachOptions, SurfaceRanking,
    SurfaceReachOptions,
};
use cablerank::criteria::{surface_rank, surface_reach};
use cablerank::interval::{pt, Interval};
use cablerank::path::{parse_range, Path, Plane, Surface};
use cablerank::{Robot, Rotation};
use common::reach_checks::{
    check_witness_ends, det_sign_at, dist3, pose_index_at_sample, random_robots_around,
};
use std::time::Instant;

fn robot() -> Robot {
    common::example_robot()
}

/// The disk of radius 0.4 around (1, 0, 2), z = 2, as an expression (u the radius, v the
/// angle).
fn disk_expr() -> Surface {
    let (v0, v1) = parse_range("0:2*pi", "--v").unwrap();
    Surface::parse("1+u*cos(v), u*sin(v), 2", (0.0, 0.4), (v0, v1)).unwrap()
}

fn show(c: &CcSurfaceReach) -> String {
    match (&c.index, &c.argmin) {
        (Some(i), Some(a)) => format!(
            "{:?} index [{:.12}, {:.12}] at u in [{:.9}, {:.9}], v in [{:.9}, {:.9}] ({:?}, certain {}) certified {} boxes {:?}",
            c.cables,
            i.lo,
            i.hi.unwrap_or(f64::NAN),
            a.u.0,
            a.u.1,
            a.v.0,
            a.v.1,
            a.condition,
            a.condition_certified,
            c.certified,
            c.conditions.iter().map(|k| k.boxes).collect::<Vec<_>>()
        ),
        (Some(i), None) => format!("{:?} index >= {:.12} certified {}", c.cables, i.lo, c.certified),
        _ => format!("{:?} not valid on the whole surface: {:?} ({:?})", c.cables, c.not_valid, c.reason),
    }
}

/// The CCs of `rk` valid on the whole shape.
fn whole(rk: &SurfaceRanking) -> Vec<&CcSurfaceReach> {
    rk.configurations
        .iter()
        .filter(|c| c.valid_on_whole_surface)
        .collect()
}

fn rank(s: &Surface, what: &str) -> SurfaceRanking {
    let start = Instant::now();
    let rk = surface_rank(
        &robot(),
        s,
        &Rotation::identity(),
        &SurfaceReachOptions::default(),
    )
    .unwrap();
    let el = start.elapsed();
    for c in whole(&rk) {
        println!("{what}: {}", show(c));
    }
    println!(
        "{what}: {} of {} CCs valid on the whole surface, {} undecided, rank in {el:?}",
        whole(&rk).len(),
        rk.configurations.len(),
        rk.configurations.iter().filter(|c| c.undecided()).count()
    );
    rk
}

/// One CC over `s` at the identity orientation, default options.
fn reach_cc(r: &Robot, s: &Surface, cables: &[usize]) -> CcSurfaceReach {
    surface_reach(
        r,
        s,
        &Rotation::identity(),
        cables,
        &SurfaceReachOptions::default(),
    )
    .unwrap()
}

/// Every witness re-checked: proven opposite signs at the ends (independent interval
/// elimination), both ends within the upper bound of `c(u, v)` enclosed with intervals.
fn check_witnesses(
    robot: &Robot,
    c: &CcSurfaceReach,
    point: &dyn Fn(f64, f64) -> [Interval; 3],
) -> usize {
    let mut n = 0;
    for k in &c.conditions {
        let (Some(h), Some(w)) = (k.distance.hi, &k.witness) else {
            continue;
        };
        let at = format!("c({}, {})", w.u, w.v);
        check_witness_ends(
            robot,
            &c.cables,
            k.condition,
            h,
            &w.ends,
            &point(w.u, w.v),
            &at,
        );
        let (u, v) = k.argmin.unwrap();
        assert!(u.0 <= w.u && w.u <= u.1 && v.0 <= w.v && w.v <= v.1);
        n += 1;
    }
    n
}

/// The surface index never exceeds the pose index at sampled points, and is within the
/// sampling resolution (the index is 1-Lipschitz in the position) of the smallest one.
fn check_against_samples(robot: &Robot, s: &Surface, c: &CcSurfaceReach, n: usize) {
    let ((u0, u1), (v0, v1)) = s.ranges();
    let idx = c.index.unwrap();
    let hi = idx.hi.unwrap();
    let mut smallest = f64::INFINITY;
    // Half the largest distance between neighbouring sample points: every surface point is
    // within it of a sample.
    let mut step = 0.0f64;
    let at = |i: usize, j: usize| {
        let u = if n == 1 {
            u0
        } else {
            u0 + (u1 - u0) * i as f64 / (n - 1) as f64
        };
        let v = if n == 1 {
            v0
        } else {
            v0 + (v1 - v0) * j as f64 / (n - 1) as f64
        };
        s.point_f64(u, v)
    };
    for i in 0..n {
        for j in 0..n {
            let p = at(i, j);
            if i + 1 < n && j + 1 < n {
                step = step
                    .max(dist3(p, at(i + 1, j + 1)))
                    .max(dist3(at(i + 1, j), at(i, j + 1)));
            }
            let lo = pose_index_at_sample(robot, p, &c.cables, idx, "surface", &format!("{p:?}"));
            smallest = smallest.min(lo);
        }
    }
    assert!(hi >= smallest - step / 2.0 - 1e-9, "{:?}: surface index {idx:?} more than half a cell diagonal ({step}) below the smallest sampled pose index {smallest}", c.cables);
    println!("{:?}: surface index {:.10}, smallest of {} sampled pose indices {:.10} (cell diagonal {:.4} m)", c.cables, hi, n * n, smallest, step);
}

/// A certificate of non-validity re-checked independently.
fn check_not_valid(robot: &Robot, s: &Surface, c: &CcSurfaceReach) {
    match c.not_valid.as_ref().unwrap() {
        NotValid::Invalid { u, v, cable, .. } => {
            // The float point is within 1e-15 of c(u, v); the signs hold on a neighbourhood
            // unless the point is within rounding of a zero, so check at the float point.
            let p = s.point_f64(*u, *v);
            let j = c.cables.iter().position(|x| x == cable).unwrap();
            let (t, d) = (
                det_sign_at(robot, p, &c.cables, Some(j)),
                det_sign_at(robot, p, &c.cables, None),
            );
            assert!(
                t.is_some() && d.is_some() && t != d,
                "{:?}: tension {cable} not negative at {p:?}",
                c.cables
            );
        }
        NotValid::Singular { ends } => {
            let sg: Vec<Option<i8>> = ends
                .iter()
                .map(|(u, v)| det_sign_at(robot, s.point_f64(*u, *v), &c.cables, None))
                .collect();
            assert!(
                sg[0].is_some() && sg[1].is_some() && sg[0] != sg[1],
                "{:?}: det W_S has no sign change between {ends:?}",
                c.cables
            );
        }
    }
}

#[test]
fn the_papers_circle_filled_in() {
    let r = robot();
    let disk = disk_expr();
    let rk = rank(&disk, "disk");
    let circle_rk = path_rank(
        &r,
        &circle(),
        &Rotation::identity(),
        &PathReachOptions::default(),
    )
    .unwrap();
    let whole = whole(&rk);
    assert!(!whole.is_empty());
    assert_eq!(rk.configurations.len(), 28);
    for c in &whole {
        assert!(c.certified, "{}", show(c));
        let i = c.index.unwrap();
        assert!(i.hi.unwrap() - i.lo <= 1e-9);
        // Valid on the disk, so on its rim: the circle's index is at least the disk's.
        let on_circle = circle_rk
            .configurations
            .iter()
            .find(|x| x.cables == c.cables)
            .unwrap();
        assert!(
            on_circle.valid_on_whole_path,
            "{:?} valid on the disk but not on its rim",
            c.cables
        );
        let ci = on_circle.index.unwrap();
        assert!(
            i.lo <= ci.hi.unwrap(),
            "{:?}: disk index {i:?} above the circle's {ci:?}",
            c.cables
        );
        println!(
            "{:?}: disk {:.9} <= circle {:.9}",
            c.cables,
            i.hi.unwrap(),
            ci.hi.unwrap()
        );
        let point = |u: f64, v: f64| {
            let (u, v) = (pt(u), pt(v));
            [pt(1.0) + u * v.cos(), u * v.sin(), pt(2.0)]
        };
        assert!(check_witnesses(&r, c, &point) >= 1);
        check_against_samples(&r, &disk, c, 13);
    }
    // The others: a certificate, checked, or undecided with a reason; no index.
    for c in rk
        .configurations
        .iter()
        .filter(|c| !c.valid_on_whole_surface)
    {
        assert!(c.index.is_none() && c.conditions.is_empty() && c.reason.is_some());
        if c.not_valid.is_some() {
            check_not_valid(&r, &disk, c);
        }
    }
    // A CC valid on the circle but not on the disk would be reported here too; every CC
    // valid on the whole disk is valid on the whole circle (checked above).
}

#[test]
fn the_built_in_disk_agrees_with_the_expression() {
    let r = robot();
    let d = Surface::disk([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap();
    let start = Instant::now();
    let a = reach_cc(&r, &d, &[3, 4, 5, 6, 7, 8]);
    println!(
        "one CC over the built-in disk: {:?}: {}",
        start.elapsed(),
        show(&a)
    );
    let b = reach_cc(&r, &disk_expr(), &[3, 4, 5, 6, 7, 8]);
    let (x, y) = (a.index.unwrap(), b.index.unwrap());
    assert!(a.certified && b.certified);
    assert!(
        x.lo <= y.hi.unwrap() && y.lo <= x.hi.unwrap(),
        "{x:?} {y:?}"
    );
}

/// A surface of zero extent in v is the curve `c(u, v0)`: the same index as the path.
#[test]
fn a_surface_of_zero_extent_in_v_is_the_path() {
    let r = robot();
    let (t0, t1) = parse_range("0:pi/2", "--t").unwrap();
    let path = Path::parse("cos(t), sin(t), 2", t0, t1).unwrap();
    // u is the path's parameter; v has the single value 0.3 (and enters the expression).
    let s = Surface::parse("cos(u) + 0*v, sin(u) + v - 0.3, 2", (t0, t1), (0.3, 0.3)).unwrap();
    let p = path_reach(
        &r,
        &path,
        &Rotation::identity(),
        &[3, 4, 5, 6, 7, 8],
        &PathReachOptions::default(),
    )
    .unwrap();
    let q = reach_cc(&r, &s, &[3, 4, 5, 6, 7, 8]);
    println!("path: {:?}\nsurface: {}", p.index, show(&q));
    assert!(p.valid_on_whole_path && q.valid_on_whole_surface);
    let (a, b) = (p.index.unwrap(), q.index.unwrap());
    assert!(
        a.lo <= b.hi.unwrap() && b.lo <= a.hi.unwrap(),
        "path {a:?} surface {b:?}"
    );
    let (pa, qa) = (p.argmin.unwrap(), q.argmin.unwrap());
    assert_eq!(pa.condition, qa.condition);
    assert!(qa.v == (0.3, 0.3));
    assert!(
        qa.u.0 <= pa.t_hi + 1e-9 && pa.t_lo <= qa.u.1 + 1e-9,
        "{pa:?} {qa:?}"
    );
    // Not valid on the whole arc: neither on the degenerate surface, with a certificate.
    let q = reach_cc(&r, &s, &[1, 2, 5, 6, 7, 8]);
    assert!(
        !q.valid_on_whole_surface && q.not_valid.is_some(),
        "{}",
        show(&q)
    );
    check_not_valid(&r, &s, &q);
}

/// A rectangle around (1, 0, 2) and a sector of the disk: certified, below every sampled
/// pose index, witnesses checked.
#[test]
fn a_rectangle_and_a_sector() {
    let r = robot();
    let rect = Surface::rectangle([0.8, -0.2, 1.9], [1.2, -0.2, 1.9], [0.8, 0.2, 2.1]).unwrap();
    let rk = rank(&rect, "rectangle");
    let mut n = 0;
    for c in whole(&rk) {
        assert!(c.certified, "{}", show(c));
        let point = |u: f64, v: f64| {
            let e = rect.enclose(pt(u), pt(v));
            e.c
        };
        assert!(check_witnesses(&r, c, &point) >= 1);
        check_against_samples(&r, &rect, c, 9);
        n += 1;
    }
    assert!(n >= 1);
    for c in rk.configurations.iter().filter(|c| c.not_valid.is_some()) {
        check_not_valid(&r, &rect, c);
    }
    let sector = Surface::disk([1.0, 0.0, 2.0], 0.4, Plane::XY)
        .unwrap()
        .with_ranges((0.2, 0.4), (1.0, 2.0))
        .unwrap();
    let c = reach_cc(&r, &sector, &[3, 4, 5, 6, 7, 8]);
    assert!(c.certified, "{}", show(&c));
    check_against_samples(&r, &sector, &c, 9);
}

#[test]
fn bad_input_names_the_option() {
    let r = robot();
    let opt = SurfaceReachOptions::default();
    let rot = Rotation::identity();
    let e =
        |s: &str, u: (f64, f64), v: (f64, f64)| Surface::parse(s, u, v).unwrap_err().to_string();
    assert_eq!(
        e("1+u*cos(v), u*sin(v)*, 2", (0.0, 0.4), (0.0, 1.0)),
        "surface: column 22: expected an expression after '*', found ','"
    );
    assert!(e("1+u*cos(v), u*sin(v)", (0.0, 0.4), (0.0, 1.0))
        .contains("expected 3 comma-separated expressions"));
    assert!(e("u, v, 2", (0.4, 0.0), (0.0, 1.0))
        .starts_with("u: the parameter range [0.4, 0] is reversed"));
    assert!(e("u, v, 2", (0.0, 0.4), (0.0, f64::NAN))
        .starts_with("v: expected a finite parameter range"));
    assert!(cablerank::path::parse_closed_range("1:0", "--v")
        .unwrap_err()
        .to_string()
        .starts_with("--v: the range \"1:0\" is reversed"));
    // Leaving the frame: the anchors span x in [-7.2, 7.2] or so.
    let big = Surface::disk([1.0, 0.0, 2.0], 20.0, Plane::XY).unwrap();
    let reach_err = |s: &Surface| {
        let e = surface_reach(&r, s, &rot, &[3, 4, 5, 6, 7, 8], &opt);
        e.unwrap_err().to_string()
    };
    let msg = reach_err(&big);
    assert!(
        msg.contains("the surface leaves the robot's frame at (u, v) = ("),
        "{msg}"
    );
    // An expression undefined on part of the box.
    let s = Surface::parse("1+log(u)*0.1, v, 2", (-1.0, 1.0), (0.0, 0.5)).unwrap();
    let msg = reach_err(&s);
    assert!(
        msg.starts_with("surface: the surface expression is undefined"),
        "{msg}"
    );
    // Options and cables.
    let d = disk_expr();
    assert!(surface_reach(&r, &d, &rot, &[1, 2, 3], &opt)
        .unwrap_err()
        .to_string()
        .starts_with("cc: "));
    assert!(surface_reach(
        &r,
        &d,
        &rot,
        &[3, 4, 5, 6, 7, 8],
        &SurfaceReachOptions { tol: -1.0, ..opt }
    )
    .unwrap_err()
    .to_string()
    .starts_with("tol:"));
    assert!(surface_rank(
        &r,
        &d,
        &rot,
        &SurfaceReachOptions {
            max_radius: Some(f64::NAN),
            ..opt
        }
    )
    .unwrap_err()
    .to_string()
    .starts_with("max_radius:"));
    assert!(
        Surface::rectangle([0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0])
            .unwrap_err()
            .to_string()
            .starts_with("rectangle: the edges PQ and PR are not orthogonal")
    );
}

/// Random robots, small horizontal disks around random poses: every CC proven valid on the
/// whole disk has a certified index below the pose index at every sampled point and within
/// the sampling resolution of the smallest, its witnesses check out, and every certificate of
/// non-validity checks out.
#[test]
fn random_robots_and_disks() {
    let (rot, opt) = (Rotation::identity(), SurfaceReachOptions::default());
    let mut certificates = 0;
    let (disks, ccs) = random_robots_around(4202, 0.15, 8, |r, centre, radius| {
        let d = Surface::disk(centre, radius, Plane::XY).ok()?;
        let rk = surface_rank(r, &d, &rot, &opt).ok()?;
        let mut ccs = 0;
        for c in whole(&rk).into_iter().take(2) {
            assert!(c.certified, "{}", show(c));
            let point = |u: f64, v: f64| d.enclose(pt(u), pt(v)).c;
            assert!(check_witnesses(r, c, &point) >= 1);
            check_against_samples(r, &d, c, 7);
            ccs += 1;
        }
        for c in rk.configurations.iter().filter(|c| c.not_valid.is_some()) {
            check_not_valid(r, &d, c);
            certificates += 1;
        }
        Some(ccs)
    });
    println!("random robots: {disks} disks analysed, {ccs} CCs valid on the whole disk checked, {certificates} certificates of non-validity checked");
    assert!(ccs >= 4, "only {ccs} CCs checked");
}
