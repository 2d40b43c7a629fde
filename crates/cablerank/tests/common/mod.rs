//! Shared helpers of the integration tests: where the shared test vectors are, random robots.
#![allow(dead_code)]

use cablerank::{Cable, Robot, Source};
use rand::Rng;
use std::path::PathBuf;

/// `../shared` beside the repository (CI lays it there), or `$CABLERANK_SHARED`.
pub fn shared_dir() -> PathBuf {
    if let Ok(p) = std::env::var("CABLERANK_SHARED") {
        return PathBuf::from(p);
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    root.join("../shared")
}

pub fn repo_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub fn vectors() -> serde_json::Value {
    let p = shared_dir().join("data/merlet2015_8cable.json");
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
    serde_json::from_str(&text).unwrap()
}

pub fn example_robot() -> Robot {
    let p = repo_dir().join("examples/merlet2015-8cable.toml");
    Robot::load(p.to_str().unwrap()).unwrap()
}

/// A random suspended robot: `m` anchors on a rough rectangle at height 4..6 m, attachments
/// on a platform of size ~1 m, centre of mass near the origin of the platform frame.
pub fn random_robot<R: Rng>(rng: &mut R, m: usize) -> Robot {
    let cables = (0..m)
        .map(|i| {
            let ang = 2.0 * std::f64::consts::PI * (i as f64 + rng.gen_range(-0.3..0.3)) / m as f64;
            let anchor = [6.0 * ang.cos() + rng.gen_range(-0.5..0.5), 4.5 * ang.sin() + rng.gen_range(-0.5..0.5), rng.gen_range(4.0..6.0)];
            let attachment = [rng.gen_range(-0.5..0.5), rng.gen_range(-0.5..0.5), rng.gen_range(0.0..1.0)];
            Cable { anchor, attachment, name: None }
        })
        .collect();
    Robot::new("random", rng.gen_range(0.5..50.0), [rng.gen_range(-0.1..0.1), rng.gen_range(-0.1..0.1), rng.gen_range(0.0..0.5)], 9.81, cables, Source::Memory).unwrap()
}

/// A random position inside the robot's frame, below the attachments' reach of the anchors.
pub fn random_position<R: Rng>(rng: &mut R) -> [f64; 3] {
    [rng.gen_range(-3.0..3.0), rng.gen_range(-2.0..2.0), rng.gen_range(0.5..2.5)]
}

/// Floating-point solve of `W_S tau = F` (the baseline a user would write).
pub fn float_tensions(robot: &Robot, pos: [f64; 3], cables: &[usize]) -> Option<Vec<f64>> {
    let mut a = vec![vec![0.0; 7]; 6];
    for (j, &c) in cables.iter().enumerate() {
        let cab = &robot.cables()[c - 1];
        let b = [pos[0] + cab.attachment[0], pos[1] + cab.attachment[1], pos[2] + cab.attachment[2]];
        let d = [b[0] - cab.anchor[0], b[1] - cab.anchor[1], b[2] - cab.anchor[2]];
        let rho = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let u = [d[0] / rho, d[1] / rho, d[2] / rho];
        let rb = cab.attachment;
        let m = [rb[1] * u[2] - rb[2] * u[1], rb[2] * u[0] - rb[0] * u[2], rb[0] * u[1] - rb[1] * u[0]];
        for r in 0..3 {
            a[r][j] = u[r];
            a[r + 3][j] = m[r];
        }
    }
    let w = robot.mass() * robot.gravity();
    let g = robot.center_of_mass();
    let f = [0.0, 0.0, -w, g[1] * -w, -(g[0] * -w), 0.0];
    for r in 0..6 {
        a[r][6] = f[r];
    }
    // Gaussian elimination with partial pivoting
    for k in 0..6 {
        let p = (k..6).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs())).unwrap();
        if a[p][k].abs() < 1e-300 {
            return None;
        }
        a.swap(p, k);
        for r in (k + 1)..6 {
            let f = a[r][k] / a[k][k];
            for c in k..7 {
                a[r][c] -= f * a[k][c];
            }
        }
    }
    let mut x = vec![0.0; 6];
    for k in (0..6).rev() {
        let s: f64 = ((k + 1)..6).map(|c| a[k][c] * x[c]).sum();
        x[k] = (a[k][6] - s) / a[k][k];
    }
    Some(x)
}
