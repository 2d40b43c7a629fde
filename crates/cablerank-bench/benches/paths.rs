//! Benchmarks of the path analyses (criterion), on the example robot:
//! (a) validity intervals of all 28 CCs on the full circle of radius 0.4 around (1, 0, 2)
//!     in the plane z = 2 (`criteria::segments`, default tol 1e-10 in t);
//! (b) criterion 1 along the paper's arc (cos t, sin t, 2), t in [0, pi/2], for the CC
//!     3 4 5 6 7 8 (`criteria::path_reach`, tol 1e-9 m; includes its validity intervals);
//! (c) the same for every CC (`criteria::path_rank`);
//! (d) criterion 1 along the circle of (a) for every CC.
//!
//! Run: `cargo bench -p cablerank-bench --bench paths`.

#[path = "../../cablerank/tests/common/mod.rs"]
mod common;

use cablerank::criteria::{path_rank, path_reach, segments, PathReachOptions, SegmentOptions};
use cablerank::path::{parse_range, Path};
use cablerank::Rotation;
use criterion::{black_box, Criterion};
use std::time::Duration;

fn arc() -> Path {
    let (t0, t1) = parse_range("0:pi/2", "--t").unwrap();
    Path::parse("cos(t), sin(t), 2", t0, t1).unwrap()
}

fn circle() -> Path {
    let (t0, t1) = parse_range("0:2*pi", "--t").unwrap();
    Path::parse("1+0.4*cos(t), 0.4*sin(t), 2", t0, t1).unwrap()
}

fn main() {
    let robot = common::example_robot();
    let rot = Rotation::identity();
    let (arc, circle) = (arc(), circle());
    let mut c = Criterion::default()
        .configure_from_args()
        .measurement_time(Duration::from_secs(5))
        .sample_size(20);
    c.bench_function("paths/segments_circle_28_ccs", |b| {
        b.iter(|| black_box(segments(&robot, &circle, &rot, &SegmentOptions::default()).unwrap()))
    });
    c.bench_function("paths/index_arc_cc_345678", |b| {
        b.iter(|| {
            black_box(
                path_reach(
                    &robot,
                    &arc,
                    &rot,
                    &[3, 4, 5, 6, 7, 8],
                    &PathReachOptions::default(),
                )
                .unwrap(),
            )
        })
    });
    c.bench_function("paths/rank_arc_all_ccs", |b| {
        b.iter(|| black_box(path_rank(&robot, &arc, &rot, &PathReachOptions::default()).unwrap()))
    });
    c.bench_function("paths/rank_circle_all_ccs", |b| {
        b.iter(|| {
            black_box(path_rank(&robot, &circle, &rot, &PathReachOptions::default()).unwrap())
        })
    });
    c.final_summary();
}
