//! Benchmarks of criterion 2 (sub-CC forward kinematics), radius 0.03 m, rotation 0.1 rad:
//! (a) one CC, all 62 subsets: [3,4,5,6,7,8] at (0,1,2) and the hardest CC of the paper's
//!     case, [1,4,5,6,7,8] at (1,0,2) (target: under 1 s on one core);
//! (b) every valid CC at (0,1,2) and at (1,0,2) (target: under 5 s per pose);
//! (c) a CC with a certified sub-CC solution (top-heavy platform, centre of mass 2 m above
//!     C, [3,4,5,6,7,8] at (1,0,2)).
//!
//! Each on the default engine (the forward kinematics' search); (b) and (c) also on the
//! direct engine beside it.
//!
//! `cargo bench -p cablerank-bench --bench subcc`

use cablerank::criteria::{subcc, subcc_all, SubccEngine, SubccOptions};
use cablerank::{Pose, Robot};
use criterion::{black_box, Criterion};
use std::time::Duration;

fn paper() -> Robot {
    Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap()
}

fn main() {
    let robot = paper();
    let an: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.anchor).collect();
    let at: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.attachment).collect();
    let top_heavy =
        Robot::from_arrays(&an, &at, robot.mass(), [0.0, 0.0, 2.0], robot.gravity()).unwrap();
    let opts = SubccOptions::default();
    let p012 = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let p102 = Pose::new([1.0, 0.0, 2.0]).unwrap();
    let mut c = Criterion::default()
        .sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .configure_from_args();
    c.bench_function("subcc one CC [3..8] at (0,1,2)", |b| {
        b.iter(|| subcc(&robot, &p012, black_box(&[3, 4, 5, 6, 7, 8]), &opts).unwrap())
    });
    c.bench_function("subcc one CC [1,4,5,6,7,8] at (1,0,2)", |b| {
        b.iter(|| subcc(&robot, &p102, black_box(&[1, 4, 5, 6, 7, 8]), &opts).unwrap())
    });
    c.bench_function("subcc every valid CC at (0,1,2)", |b| {
        b.iter(|| subcc_all(&robot, black_box(&p012), &opts).unwrap())
    });
    c.bench_function("subcc every valid CC at (1,0,2)", |b| {
        b.iter(|| subcc_all(&robot, black_box(&p102), &opts).unwrap())
    });
    c.bench_function("subcc unsafe CC (top-heavy) [3..8] at (1,0,2)", |b| {
        b.iter(|| subcc(&top_heavy, &p102, black_box(&[3, 4, 5, 6, 7, 8]), &opts).unwrap())
    });
    // The same with the direct engine (the method before criterion 2 moved onto the
    // forward kinematics' search), side by side.
    let direct = SubccOptions {
        engine: SubccEngine::Direct,
        ..opts
    };
    c.bench_function("subcc every valid CC at (0,1,2), direct engine", |b| {
        b.iter(|| subcc_all(&robot, black_box(&p012), &direct).unwrap())
    });
    c.bench_function("subcc every valid CC at (1,0,2), direct engine", |b| {
        b.iter(|| subcc_all(&robot, black_box(&p102), &direct).unwrap())
    });
    c.bench_function(
        "subcc unsafe CC (top-heavy) [3..8] at (1,0,2), direct engine",
        |b| b.iter(|| subcc(&top_heavy, &p102, black_box(&[3, 4, 5, 6, 7, 8]), &direct).unwrap()),
    );
    c.final_summary();
}
