//! Integration tests of the robustness map (`criteria::map`), grouped by theme: agreement
//! with `rank --index-only` at grid points (within the tolerance, both certified; bit for bit
//! at a point expanded there); points the core rejects are `outside`,
//! not errors; the CSV round trip; cancellation; bad grids.

mod common;

use cablerank::criteria::map::{from_csv, parse_axis, to_csv};
use cablerank::criteria::{
    map, map_point, map_range, rank, Enclosure, Grid, MapResult, PointStatus, ReachOptions,
};
use cablerank::{Pose, Robot, Rotation, Status};
use std::ops::Range;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

fn no_progress(_: usize) {}

/// The points `range` of the map at the identity rotation, with no progress report and no
/// cancellation.
fn map_part(
    robot: &Robot,
    grid: &Grid,
    opts: &ReachOptions,
    range: Range<usize>,
) -> cablerank::Result<MapResult> {
    let never = AtomicBool::new(false);
    map_range(
        robot,
        grid,
        &Rotation::identity(),
        opts,
        range,
        &no_progress,
        &never,
    )
}

/// The whole map at the identity rotation, with no progress report and no cancellation.
fn map_all(robot: &Robot, grid: &Grid, opts: &ReachOptions) -> cablerank::Result<MapResult> {
    map_part(robot, grid, opts, 0..grid.len())
}

fn opts() -> ReachOptions {
    ReachOptions {
        index_only: true,
        ..ReachOptions::default()
    }
}

#[test]
fn agrees_with_rank_index_only() {
    let robot = common::example_robot();
    // 3 x 2 points around the paper's pose, at z = 2.
    let grid = Grid::new((-1.0, 1.0, 3), (0.0, 1.0, 2), (2.0, 2.0, 1)).unwrap();
    let m = map_all(&robot, &grid, &opts()).unwrap();
    assert_eq!(m.points.len(), 6);
    assert!(!m.cancelled);
    for (k, p) in m.points.iter().enumerate() {
        assert_eq!(p.position, grid.point(k));
        let r = rank(&robot, &Pose::new(p.position).unwrap(), &opts()).unwrap();
        let valid: Vec<_> = common::valid_ccs(&r);
        assert_eq!(p.valid_ccs, valid.len(), "at {:?}", p.position);
        let best = valid[0];
        assert_eq!(p.best.as_ref(), Some(&best.cables), "at {:?}", p.position);
        // The same index: both enclosures are certified, of width <= tol, so they overlap
        // (the map's coefficients come from one shared expansion, `rank`'s from one at the
        // point: the last bits may differ).
        let e = p.index.unwrap();
        let (h, bh) = (e.hi.unwrap(), best.index.hi.unwrap());
        assert!(
            e.lo <= bh && best.index.lo <= h,
            "{e:?} vs {:?}",
            best.index
        );
        assert!(h - e.lo <= 1e-9 && bh - best.index.lo <= 1e-9);
        assert_eq!(
            p.status,
            PointStatus::Ok,
            "at {:?}: {:?}",
            p.position,
            p.reason
        );
    }
    // (0, 1, 2) is in the grid: the paper's best CC there.
    let p = &m.points[4];
    assert_eq!(p.position, [0.0, 1.0, 2.0]);
    assert_eq!(p.best.as_deref(), Some(&[2, 3, 4, 5, 6, 7][..]));
    assert!(p.best_certified);
    assert!((p.index.unwrap().lo - 0.7601).abs() < 1e-4);
}

#[test]
fn map_point_forces_index_only() {
    // Asked without index_only, a map point still uses index-only mode (the same numbers).
    let robot = common::example_robot();
    let full = ReachOptions::default();
    let a = map_point(&robot, [1.0, 0.0, 2.0], &Rotation::identity(), &full).unwrap();
    let b = map_point(&robot, [1.0, 0.0, 2.0], &Rotation::identity(), &opts()).unwrap();
    assert_eq!(a, b);
}

#[test]
fn outside_points_are_marked_not_errors() {
    let robot = common::example_robot();
    // x = 8 is beyond the anchors (|x| <= 7.33); z = 6 is above every anchor.
    let grid = Grid::new((0.0, 8.0, 2), (0.0, 0.0, 1), (2.0, 6.0, 2)).unwrap();
    let m = map_all(&robot, &grid, &opts()).unwrap();
    let st: Vec<_> = m.points.iter().map(|p| p.status).collect();
    assert_eq!(
        st,
        [
            PointStatus::Ok,
            PointStatus::Outside,
            PointStatus::Outside,
            PointStatus::Outside
        ]
    );
    for p in &m.points[1..] {
        assert!(
            p.reason.as_deref().unwrap().contains("outside the frame"),
            "{:?}",
            p.reason
        );
        assert!(p.best.is_none() && p.index.is_none());
    }
}

#[test]
fn csv_round_trip() {
    let robot = common::example_robot();
    let grid = Grid::new((0.0, 8.0, 2), (0.0, 1.0, 2), (2.0, 2.0, 1)).unwrap();
    let m = map_all(&robot, &grid, &opts()).unwrap();
    let text = to_csv(&m.points);
    assert!(text.starts_with("x,y,z,valid_ccs,best_cc,index_lo,index_hi,status\n"));
    let rows = from_csv(&text).unwrap();
    assert_eq!(rows.len(), m.points.len());
    for (r, p) in rows.iter().zip(&m.points) {
        assert_eq!(r.position, p.position);
        assert_eq!(r.valid_ccs, p.valid_ccs);
        assert_eq!(r.best, p.best);
        assert_eq!(r.index, p.index);
        assert_eq!(r.status, p.status);
    }
    assert!(from_csv("nonsense\n").is_err());
}

#[test]
fn cancellation_returns_partial_results() {
    let robot = common::example_robot();
    let grid = Grid::new((-1.0, 1.0, 5), (0.0, 1.0, 4), (2.0, 2.0, 1)).unwrap();
    let cancel = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    // Cancel after 3 points: the points already started finish, the others are skipped.
    let progress = common::cancel_after(3, &done, &cancel);
    let rot = Rotation::identity();
    let m = map(&robot, &grid, &rot, &opts(), &progress, &cancel).unwrap();
    assert_eq!(m.points.len(), 20);
    assert!(m.cancelled);
    let computed = m.computed();
    assert_eq!(computed, done.load(Ordering::SeqCst));
    assert!((3..20).contains(&computed), "computed {computed}");
    // Each point computed is exactly the point function with the map's shared expansion
    // (around the grid's centre).
    let shared = cablerank::criteria::map::SharedExpansions::new(&robot, &rot, [0.0, 0.5, 2.0]);
    for (k, p) in m.points.iter().enumerate() {
        assert_eq!(p.position, grid.point(k));
        if p.status != PointStatus::NotComputed {
            assert_eq!(
                p,
                &cablerank::criteria::map::map_point_shared(
                    &robot,
                    p.position,
                    &rot,
                    &opts(),
                    &shared
                )
                .unwrap()
            );
        }
    }
    // Cancelled before the start: nothing is computed, and that is not an error.
    let cancelled = AtomicBool::new(true);
    let m = map(&robot, &grid, &rot, &opts(), &no_progress, &cancelled).unwrap();
    assert_eq!(m.computed(), 0);
}

#[test]
fn a_range_is_a_slice_of_the_map() {
    let robot = common::example_robot();
    let grid = Grid::new((-1.0, 1.0, 3), (0.0, 1.0, 2), (2.0, 2.0, 1)).unwrap();
    let all = map_all(&robot, &grid, &opts()).unwrap();
    let part = map_part(&robot, &grid, &opts(), 2..5).unwrap();
    assert_eq!(part.start, 2);
    assert_eq!(part.points, all.points[2..5]);
    assert!(map_part(&robot, &grid, &opts(), 2..7).is_err());
}

#[test]
fn grid_values_and_bad_grids() {
    assert_eq!(parse_axis("-6:6:121", "--x").unwrap(), (-6.0, 6.0, 121));
    assert_eq!(parse_axis("2", "--z").unwrap(), (2.0, 2.0, 1));
    let g = Grid::new((-6.0, 6.0, 121), (-4.0, 4.0, 81), (2.0, 2.0, 1)).unwrap();
    assert_eq!(g.len(), 9801);
    assert_eq!(g.shape(), [1, 81, 121]);
    let [xs, ys, _] = g.values();
    assert_eq!((xs[0], xs[60], xs[120]), (-6.0, 0.0, 6.0));
    assert_eq!((ys[0], ys[40], ys[80]), (-4.0, 0.0, 4.0));
    assert_eq!(g.point(121), [-6.0, -4.0 + 8.0 / 80.0, 2.0]);
    for (text, needle) in [
        ("1:0:3", "lo < hi"),
        ("0:1:0", "at least one"),
        ("0:1", "lo:hi:n"),
        ("a:1:3", "lo:hi:n"),
        ("0:1:1", "lo = hi"),
    ] {
        let e = parse_axis(text, "--x").unwrap_err();
        assert!(
            e.to_string().contains("--x") && e.to_string().contains(needle),
            "{text}: {e}"
        );
    }
    let robot = common::example_robot();
    let bad = ReachOptions {
        tol: -1.0,
        ..opts()
    };
    let e = map_all(&robot, &g, &bad).unwrap_err();
    assert!(e.to_string().starts_with("tol:"), "{e}");
}

/// The map's summary of `rank --index-only` at a pose, computed from `rank` itself: the
/// number of valid CCs, the best one (the first of `rank`'s order), its index, and whether
/// it is proven best.
fn summary_of_rank(
    robot: &Robot,
    pose: &Pose,
    opt: &ReachOptions,
) -> (usize, Option<Vec<usize>>, Option<Enclosure>, bool) {
    let r = rank(robot, pose, opt).unwrap();
    let valid: Vec<_> = common::valid_ccs(&r);
    let undecided = r
        .configurations
        .iter()
        .any(|c| c.status == Status::Undecided);
    let Some(best) = valid.first() else {
        return (0, None, None, false);
    };
    let disjoint = valid[1..]
        .iter()
        .all(|c| c.index.hi.map(|h| h < best.index.lo).unwrap_or(false));
    (
        valid.len(),
        Some(best.cables.clone()),
        Some(best.index),
        best.certified && disjoint && !undecided,
    )
}

#[test]
fn a_point_is_ranks_summary_bit_for_bit() {
    // The map searches only the CCs that can be the best, each with one ray search
    // (`criteria::map`): at a point it must still give exactly what `rank` gives there
    // (`map_point` expands the determinants at the point, as `rank` does). Points where
    // CCs tie (two CCs sharing five cables share a tension zero set), near the frame's
    // edge, tilted, with a small box budget.
    let robot = common::example_robot();
    let tilted = Rotation::from_rpy_deg([5.0, 0.0, 10.0]).unwrap();
    let small = ReachOptions {
        max_boxes: 300,
        tol: 1e-12,
        ..opts()
    };
    let cases = [
        ([-6.0, 0.0, 2.0], Rotation::identity(), opts()),
        ([-3.6, -4.0, 2.0], Rotation::identity(), opts()),
        ([0.0, 1.0, 2.0], Rotation::identity(), opts()),
        ([2.4, 3.2, 2.0], Rotation::identity(), opts()),
        ([1.0, -2.0, 3.5], tilted, opts()),
        ([-6.5, 4.5, 1.0], tilted, opts()),
        ([-2.0, -1.0, 2.0], Rotation::identity(), small),
        ([4.0, 2.0, 2.0], Rotation::identity(), small),
    ];
    for (position, rot, opt) in cases {
        let p = map_point(&robot, position, &rot, &opt).unwrap();
        let pose = Pose::with_rotation(position, rot).unwrap();
        if p.status == PointStatus::Outside {
            assert!(rank(&robot, &pose, &opt).is_err(), "at {position:?}");
            continue;
        }
        let (n, best, index, certified) = summary_of_rank(&robot, &pose, &opt);
        assert_eq!(p.valid_ccs, n, "at {position:?}");
        assert_eq!(p.best, best, "at {position:?}");
        assert_eq!(p.index, index, "at {position:?}");
        assert_eq!(p.best_certified, certified, "at {position:?}");
    }
}
