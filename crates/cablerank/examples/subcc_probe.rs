//! Probe: tension enclosures of one CC over the region (development aid).
use cablerank::criteria::{subcc, SubccOptions};
use cablerank::{Pose, Robot};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let radius = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(0.03);
    let max_rotation = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.1);
    let max_boxes = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(2000);
    let robot = Robot::load(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/merlet2015-8cable.toml")).unwrap();
    let gz: f64 = args.get(6).map(|s| s.parse().unwrap()).unwrap_or(0.0);
    let an: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.anchor).collect();
    let at: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.attachment).collect();
    let robot = Robot::from_arrays(&an, &at, robot.mass(), [0.0, 0.0, gz], robot.gravity()).unwrap();
    let opts = SubccOptions { radius, max_rotation, max_boxes, ..Default::default() };
    let pos: Vec<f64> = args.get(4).map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(vec![0.0, 1.0, 2.0]);
    let cc: Vec<usize> = args.get(5).map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(vec![3, 4, 5, 6, 7, 8]);
    let pose = Pose::new([pos[0], pos[1], pos[2]]).unwrap();
    let t = std::time::Instant::now();
    let c = subcc(&robot, &pose, &cc, &opts).unwrap();
    println!("{:?} {} prune {} left {} {:.3}s", c.cables, c.verdict.as_str(), c.prune_boxes, c.prune_left, t.elapsed().as_secs_f64());
    for s in &c.subsets {
        if s.boxes > 0 || s.result != cablerank::criteria::SubsetResult::NoSolution {
            println!("  {:?} {} boxes {} status {:?} sols {} und {}", s.cables, s.result.as_str(), s.boxes, s.status, s.solutions.len(), s.undecided.len());
            for x in &s.solutions {
                println!("     solution pos {:?} angle {:?} dist {:?} tensions {:?}", x.position.iter().map(|v| v.mid()).collect::<Vec<_>>(), x.angle, x.distance, x.tensions.iter().map(|v| v.mid()).collect::<Vec<_>>());
            }
            for u in s.undecided.iter().take(4) {
                println!("     {} pos {:?} cgr {:?}", u.reason, u.position.iter().map(|x| (x.mid(), x.wid())).collect::<Vec<_>>(), u.cgr.iter().map(|x| (x.mid(), x.wid())).collect::<Vec<_>>());
            }
        }
    }
}
