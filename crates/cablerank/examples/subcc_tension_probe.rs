//! Probe: min 6-cable tensions over random poses of the region (development aid).
use cablerank::{statics, Pose, Robot, Rotation};
fn main() {
    let robot = Robot::load(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/merlet2015-8cable.toml")).unwrap();
    let cc = [3usize, 4, 5, 6, 7, 8];
    let mut seed = 12345u64;
    let mut rnd = || { seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); ((seed >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0 };
    let mut mins = [f64::INFINITY; 6];
    let t0 = statics::tensions(&robot, &Pose::new([0.0, 1.0, 2.0]).unwrap(), &cc).unwrap();
    println!("nominal {:?}", t0.tensions.unwrap().iter().map(|x| x.mid()).collect::<Vec<_>>());
    for _ in 0..20000 {
        let d = [rnd() * 0.03, rnd() * 0.03, rnd() * 0.03];
        let a = [rnd() * 5.7, rnd() * 5.7, rnd() * 5.7];
        let p = Pose::with_rotation([d[0], 1.0 + d[1], 2.0 + d[2]], Rotation::from_rpy_deg(a).unwrap()).unwrap();
        let t = statics::tensions(&robot, &p, &cc).unwrap();
        if let Some(t) = t.tensions { for k in 0..6 { mins[k] = mins[k].min(t[k].mid()); } }
    }
    println!("min over region {:?}", mins);
}
