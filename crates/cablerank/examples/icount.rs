//! Profiling harness: `icount ccs N` or `icount rank N` (run under perf or callgrind).
use cablerank::criteria::{rank, ReachOptions};
use cablerank::{configurations, Pose, Robot};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let robot = Robot::load("examples/merlet2015-8cable.toml").unwrap();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    match args.get(1).map(|s| s.as_str()) {
        Some("ccs") => {
            for _ in 0..n {
                std::hint::black_box(configurations(&robot, &pose).unwrap());
            }
        }
        _ => {
            for _ in 0..n {
                std::hint::black_box(rank(&robot, &pose, &ReachOptions::default()).unwrap());
            }
        }
    }
}
