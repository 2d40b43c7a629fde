//! Criterion 2 on the paper's robot at (0,1,2) and (1,0,2): every valid CC.
//! cargo run --release --example subcc_paper [radius] [max_rotation]
use cablerank::criteria::{subcc_all, SubccOptions};
use cablerank::{Pose, Robot};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let radius = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(0.03);
    let max_rotation = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.1);
    let robot = Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap();
    let prune_boxes = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(4096);
    let opts = SubccOptions {
        radius,
        max_rotation,
        prune_boxes,
        ..Default::default()
    };
    for p in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let pose = Pose::new(p).unwrap();
        let t = std::time::Instant::now();
        let r = subcc_all(&robot, &pose, &opts).unwrap();
        println!(
            "pose {pose}: {} valid CCs, {:.3} s",
            r.configurations.len(),
            t.elapsed().as_secs_f64()
        );
        for c in &r.configurations {
            let und: Vec<_> = c
                .subsets
                .iter()
                .filter(|s| s.result != cablerank::criteria::SubsetResult::NoSolution)
                .map(|s| (s.cables.clone(), s.result.as_str(), s.boxes))
                .collect();
            let boxes: usize = c.subsets.iter().map(|s| s.boxes).sum();
            println!(
                "  {:?}: {} (prune {} boxes, {} left; solver {} boxes; {:.4} s) {:?}",
                c.cables,
                c.verdict.as_str(),
                c.prune_boxes,
                c.prune_left,
                boxes,
                c.seconds,
                und
            );
        }
    }
}
