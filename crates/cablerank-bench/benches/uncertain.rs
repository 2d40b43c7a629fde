//! Benchmarks of criterion 3 (robustness under bounded uncertainty), one core:
//! (a) the paper's case: CC [3,4,5,6,7,8] at (0,1,2), dA 5 mm, dB 1 mm, drho 5 mm, ball 5 cm
//!     (target: under 1 s; the paper took 598 s);
//! (b) a not-robust case (witness): the same CC at (-0.43, 0.40, 1.994), near a zero of
//!     cable 5's tension;
//! (c) the margin (max scale) of every valid CC at (0,1,2) (target: under 10 s);
//! (d) the paper's case with 1000 tightening boxes (`--tighten-boxes 1000`).
//!
//! `cargo bench -p cablerank-bench --bench uncertain` (or `bench/uncertain.sh` for a table)

use cablerank::criteria::{uncertain, uncertain_rank, UncertainOptions};
use cablerank::{Pose, Robot};
use criterion::{black_box, Criterion};
use std::time::Duration;

fn main() {
    let robot = Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap();
    let opt = UncertainOptions::default();
    let p012 = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let near = Pose::new([-0.43, 0.40, 1.994]).unwrap();
    let cc = [3, 4, 5, 6, 7, 8];
    let mut c = Criterion::default()
        .sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .configure_from_args();
    c.bench_function("uncertain paper case [3..8] at (0,1,2)", |b| {
        b.iter(|| uncertain(&robot, &p012, black_box(&cc), &opt).unwrap())
    });
    c.bench_function("uncertain not robust [3..8] at (-0.43,0.40,1.994)", |b| {
        b.iter(|| uncertain(&robot, &near, black_box(&cc), &opt).unwrap())
    });
    let tight = UncertainOptions {
        tighten_boxes: 1000,
        ..opt.clone()
    };
    c.bench_function("uncertain paper case tightened 1000 boxes", |b| {
        b.iter(|| uncertain(&robot, &p012, black_box(&cc), &tight).unwrap())
    });
    let mut slow = Criterion::default()
        .sample_size(10)
        .measurement_time(Duration::from_secs(30))
        .configure_from_args();
    slow.bench_function("uncertain margins of every valid CC at (0,1,2)", |b| {
        b.iter(|| uncertain_rank(&robot, black_box(&p012), &opt).unwrap())
    });
    c.final_summary();
}
