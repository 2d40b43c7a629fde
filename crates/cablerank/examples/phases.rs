use cablerank::criteria::cc_polynomials;
use cablerank::{Pose, Robot, Rotation};
use std::time::Instant;
fn main() {
    let robot = Robot::load("examples/merlet2015-8cable.toml").unwrap();
    let _ = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let ccs = [[1, 2, 3, 4, 5, 6], [1, 3, 4, 5, 6, 8], [2, 3, 4, 5, 6, 7], [3, 4, 5, 6, 7, 8]];
    let n = 200;
    let t = Instant::now();
    for _ in 0..n { for cc in &ccs { std::hint::black_box(cc_polynomials(&robot, &Rotation::identity(), [0.0, 1.0, 2.0], cc)); } }
    println!("cc_polynomials x4: {:.3} ms", t.elapsed().as_secs_f64() / n as f64 * 1e3);
}
