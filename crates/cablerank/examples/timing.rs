use cablerank::criteria::{rank, ReachOptions};
use cablerank::{configurations, Pose, Robot};
use std::time::Instant;
fn main() {
    let robot = Robot::load("examples/merlet2015-8cable.toml").unwrap();
    for pos in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let pose = Pose::new(pos).unwrap();
        let t = Instant::now();
        let n = 2000;
        for _ in 0..n {
            std::hint::black_box(configurations(&robot, &pose).unwrap());
        }
        println!(
            "ccs {:?}: {:.2} us",
            pos,
            t.elapsed().as_secs_f64() / n as f64 * 1e6
        );
        let t = Instant::now();
        let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
        println!("rank {:?}: {:.2} ms", pos, t.elapsed().as_secs_f64() * 1e3);
        for c in &r.configurations {
            print!(
                "{:?} idx [{:.10}, {:?}] boxes:",
                c.cables, c.index.lo, c.index.hi
            );
            for k in &c.conditions {
                print!(
                    " {:?}:{}:{:.3e}:deg{}:{:.1e}",
                    k.condition,
                    k.boxes,
                    k.distance.width(),
                    k.proven_degree,
                    k.max_coefficient_above_3
                );
            }
            println!();
        }
    }
}
