//! Benchmarks of issue 15: criterion 1 with tension limits and with a tilt, on the paper's
//! robot at (0,1,2):
//! (a) `rank` with limits [0.5, 8] N (every valid CC, every distance to 1e-9 m; target under
//!     20 ms on one core), and the same in index-only mode;
//! (b) `rank --tilt 0.035` (r(theta) of every valid CC with the default budgets; target under
//!     200 ms), and the rotation index of every valid CC.
//!
//! `cargo bench -p cablerank-bench --bench limits` (or `bench/limits.sh` for a table).

use cablerank::criteria::{rank, rotation_rank, tilt_rank, ReachOptions, TiltOptions};
use cablerank::{Pose, Robot};
use criterion::{black_box, Criterion};
use std::time::Duration;

fn main() {
    let robot = Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap();
    let limited = robot
        .with_tension_limits(Some(0.5), Some(8.0), "min", "max")
        .unwrap();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let mut c = Criterion::default()
        .sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .configure_from_args();
    let opt = ReachOptions::default();
    c.bench_function("rank with limits [0.5, 8] at (0,1,2)", |b| {
        b.iter(|| rank(&limited, black_box(&pose), &opt).unwrap())
    });
    let io = ReachOptions {
        index_only: true,
        ..Default::default()
    };
    c.bench_function("rank --index-only with limits [0.5, 8] at (0,1,2)", |b| {
        b.iter(|| rank(&limited, black_box(&pose), &io).unwrap())
    });
    let t = TiltOptions::default();
    c.bench_function("rank --tilt 0.035 at (0,1,2)", |b| {
        b.iter(|| tilt_rank(&robot, black_box(&pose), 0.035, &t).unwrap())
    });
    c.bench_function("rank --rotation-index at (0,1,2)", |b| {
        b.iter(|| rotation_rank(&robot, black_box(&pose), &t).unwrap())
    });
    c.final_summary();
}
