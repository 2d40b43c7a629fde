use cablerank::criteria::{fk, fk_geometric, lengths_from_pose, FkOptions, FkResult};
use cablerank::{Pose, Robot};
use std::time::Duration;
fn show(r: &FkResult) {
    println!("complete {} boxes {} prune {} leaves {} runs {} secs {:.2} undecided {}", r.complete, r.boxes, r.prune_boxes, r.leaves, r.set_runs, r.seconds, r.undecided.len());
    for e in &r.equilibria {
        println!("{:?} chart {} pos {:?} rpy {:?} t {:?} {:?} {:?}", e.taut, e.chart, e.position.map(|x| x.mid()), e.rpy_deg.map(|x| x.mid()), e.tensions.iter().map(|x| x.mid()).collect::<Vec<_>>(), e.stability, e.stability_reason);
    }
    let mut reasons = std::collections::BTreeMap::new();
    for u in &r.undecided { *reasons.entry((u.chart, u.taut.clone().map(|t| t.len()), u.reason.clone())).or_insert(0) += 1; }
    for (k, v) in reasons { println!("{k:?}: {v}"); }
}
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args[1].as_str();
    let secs: u64 = args[2].parse().unwrap();
    let lw: f64 = args[3].parse().unwrap();
    let mut opts = FkOptions { time_limit: Some(Duration::from_secs(secs)), leaf_width: lw, ..Default::default() };
    if let Some(t) = args.get(4) { opts.max_rotation = Some((Default::default(), t.parse().unwrap())); }
    if let Some(t) = args.get(5) { let r: f64 = t.parse().unwrap(); opts.region = Some([[-r, r], [1.0 - r, 1.0 + r], [2.0 - r, 2.0 + r]]); }
    match mode {
        "paper" => {
            let robot = Robot::load("examples/merlet2015-8cable.toml").unwrap();
            let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
            let l = lengths_from_pose(&robot, &pose, &[3, 4, 5, 6, 7, 8], 0.05).unwrap();
            show(&fk(&robot, &l, &opts).unwrap());
        }
        "three" => {
            let zc: f64 = args.get(6).map(|s| s.parse().unwrap()).unwrap_or(-0.2);
            let mut an = vec![]; let mut at = vec![];
            for k in 0..3 { let t = k as f64 * 2.0944; an.push([t.cos(), t.sin(), 3.0]); at.push([0.3 * t.cos(), 0.3 * t.sin(), 0.0]); }
            for k in 0..3 { let t = k as f64 * 2.0944 + 1.0; an.push([2.0 * t.cos(), 2.0 * t.sin(), 3.0]); at.push([0.1 * t.cos(), 0.1 * t.sin(), 0.05]); }
            let robot = Robot::from_arrays(&an, &at, 1.0, [0.0, 0.0, zc], 9.81).unwrap();
            let mut l: Vec<f64> = (0..3).map(|i| { let d = [at[i][0] - an[i][0], at[i][1] - an[i][1], 1.0 - 3.0]; (d[0]*d[0]+d[1]*d[1]+d[2]*d[2]).sqrt() }).collect();
            l.extend([50.0, 50.0, 50.0]);
            opts.region = None;
            show(&fk(&robot, &l, &opts).unwrap());
        }
        _ => {
            let mut an = vec![]; let mut at = vec![];
            for k in 0..6 { let t = k as f64 * 1.0472 + if k % 2 == 0 { 0.2 } else { -0.2 }; an.push([t.cos(), t.sin(), 0.0]); let u = k as f64 * 1.0472 + if k % 2 == 0 { 0.7 } else { -0.7 } ; at.push([0.5 * u.cos(), 0.5 * u.sin(), 0.0]); }
            let robot = Robot::from_arrays(&an, &at, 1.0, [0.0; 3], 9.81).unwrap();
            let c = [0.05, -0.03, 1.0];
            let l: Vec<f64> = (0..6).map(|i| { let d = [c[0] + at[i][0] - an[i][0], c[1] + at[i][1] - an[i][1], c[2] + at[i][2] - an[i][2]]; (d[0]*d[0]+d[1]*d[1]+d[2]*d[2]).sqrt() }).collect();
            let r = fk_geometric(&robot, &l, [[-2.0, 2.0], [-2.0, 2.0], [-2.0, 2.0]], &opts).unwrap();
            println!("geo complete {} n {} boxes {} secs {:.2} undecided {}", r.complete, r.solutions.len(), r.boxes, r.seconds, r.undecided.len());
            for s in &r.solutions { println!("chart {} pos {:?} rpy {:?}", s.chart, s.position.map(|x| x.mid()), s.rpy_deg.map(|x| x.mid())); }
        }
    }
}
