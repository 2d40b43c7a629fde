//! Benchmarks of the forward kinematics of the whole robot (SPEC section 8):
//! (a) the paper's robot commanded from (0,1,2) with CC [3..8] and 5 cm of slack, searched
//!     within 0.1 m per axis and 0.2 rad of the pose (complete);
//! (b) the same within 0.05 m and 0.1 rad;
//! (c) the geometric forward kinematics of a 6-leg platform, positions in
//!     [-0.6,0.6]x[-0.6,0.6]x[-1.6,1.6], rotations within 0.6 rad.
//! The whole-SO(3) search and the long runs are timed by `bench/fk.sh` (one run each).
//!
//! `cargo bench -p cablerank-bench --bench fk`

use cablerank::criteria::{fk, fk_geometric, lengths_from_pose, FkOptions};
use cablerank::{Pose, Robot, Rotation};
use criterion::{black_box, Criterion};
use std::time::Duration;

fn main() {
    let robot = Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let rho = lengths_from_pose(&robot, &pose, &[3, 4, 5, 6, 7, 8], 0.05).unwrap();
    let around = |h: f64, t: f64| FkOptions {
        region: Some([[-h, h], [1.0 - h, 1.0 + h], [2.0 - h, 2.0 + h]]),
        max_rotation: Some((Rotation::identity(), t)),
        ..Default::default()
    };
    let mut c = Criterion::default()
        .sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .configure_from_args();
    let small = around(0.05, 0.1);
    c.bench_function("fk paper case within 0.05 m and 0.1 rad", |b| {
        b.iter(|| {
            let r = fk(&robot, black_box(&rho), &small).unwrap();
            assert!(r.complete);
        })
    });
    let mid = around(0.1, 0.2);
    c.bench_function("fk paper case within 0.1 m and 0.2 rad", |b| {
        b.iter(|| {
            let r = fk(&robot, black_box(&rho), &mid).unwrap();
            assert!(r.complete);
        })
    });
    // a hexapod: base radius 1, platform radius 0.5, legs from the pose (0.05, -0.03, 1)
    let mut an = vec![];
    let mut at = vec![];
    for k in 0..6 {
        let base = k as f64 * std::f64::consts::PI / 3.0;
        let t = base + if k % 2 == 0 { 0.25 } else { -0.25 };
        an.push([t.cos(), t.sin(), 0.0]);
        let u = base + if k % 2 == 0 { 0.8 } else { -0.8 };
        at.push([0.5 * u.cos(), 0.5 * u.sin(), 0.0]);
    }
    let hexapod = Robot::from_arrays(&an, &at, 1.0, [0.0; 3], 9.81).unwrap();
    let cpos = [0.05, -0.03, 1.0];
    let legs: Vec<f64> = (0..6)
        .map(|i| {
            let d: Vec<f64> = (0..3).map(|k| cpos[k] + at[i][k] - an[i][k]).collect();
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
        })
        .collect();
    let geo = FkOptions {
        max_rotation: Some((Rotation::identity(), 0.6)),
        ..Default::default()
    };
    let region = [[-0.6, 0.6], [-0.6, 0.6], [-1.6, 1.6]];
    c.bench_function("fk geometric hexapod within 0.6 rad", |b| {
        b.iter(|| {
            let r = fk_geometric(&hexapod, black_box(&legs), region, &geo).unwrap();
            assert!(r.complete);
        })
    });
    c.final_summary();
}
