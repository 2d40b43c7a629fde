//! Development aid: float multi-start scan of sub-CC equilibria around the valid CCs of the
//! paper's robot. cargo run --release --example subcc_float_scan -- radius max_rot starts
#[path = "../tests/common/subcc_float.rs"]
mod subcc_float;
use cablerank::{configurations, Pose, Robot, Status};
use subcc_float::FloatProblem;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let radius: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(0.3);
    let max_rot: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.5);
    let starts: usize = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(200);
    let robot = Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap();
    let gz: f64 = args.get(4).map(|s| s.parse().unwrap()).unwrap_or(0.0);
    let an: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.anchor).collect();
    let at: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.attachment).collect();
    let robot =
        Robot::from_arrays(&an, &at, robot.mass(), [0.0, 0.0, gz], robot.gravity()).unwrap();
    let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for p in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let pose = Pose::new(p).unwrap();
        for cc in configurations(&robot, &pose)
            .unwrap()
            .into_iter()
            .filter(|c| c.status == Status::Valid)
        {
            for mask in 1u32..63 {
                let kept: Vec<usize> = (0..6)
                    .filter(|k| mask & (1 << k) != 0)
                    .map(|k| cc.cables[k])
                    .collect();
                let fp = FloatProblem::new(&robot, p, id, &cc.cables, &kept);
                for z in fp.multistart(radius, max_rot, starts, 7 + mask as u64) {
                    let dn = (z[0] * z[0] + z[1] * z[1] + z[2] * z[2]).sqrt();
                    let wn = (z[3] * z[3] + z[4] * z[4] + z[5] * z[5]).sqrt();
                    let (pv, _) = fp.vectors([z[0], z[1], z[2]], [z[3], z[4], z[5]]);
                    let slack: Vec<f64> = (0..6)
                        .filter(|j| !fp.kept.contains(j))
                        .map(|j| {
                            (pv[j][0].powi(2) + pv[j][1].powi(2) + pv[j][2].powi(2)).sqrt()
                                - fp.rho[j]
                        })
                        .collect();
                    let feas = fp.feasible(&z, 10.0, 10.0, 1.0, 0.0);
                    println!(
                        "{p:?} {:?} kept {:?}: |d|={dn:.4} angle={wn:.4} t={:?} slack={:?} {}",
                        cc.cables,
                        kept,
                        &z[6..]
                            .iter()
                            .map(|v| (v * 1000.0).round() / 1000.0)
                            .collect::<Vec<_>>(),
                        slack
                            .iter()
                            .map(|v| (v * 1e4).round() / 1e4)
                            .collect::<Vec<_>>(),
                        if feas { "FEASIBLE" } else { "" }
                    );
                }
            }
        }
    }
}
