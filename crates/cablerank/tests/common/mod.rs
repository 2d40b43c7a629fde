//! Shared helpers of the integration tests: where the shared test vectors are, random robots.
#![allow(dead_code)]

pub mod reach_checks;
pub mod subcc_float;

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
    let text =
        std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
    serde_json::from_str(&text).unwrap()
}

/// Assert that `text` contains every needle.
#[track_caller]
pub fn assert_has_all(text: &str, needles: &[&str]) {
    for n in needles {
        assert!(text.contains(n), "no {n:?} in:\n{text}");
    }
}

/// The paper's arc: `(cos t, sin t, 2)`, `t in [0, pi/2]`.
pub fn arc() -> cablerank::path::Path {
    let (t0, t1) = cablerank::path::parse_range("0:pi/2", "--t").unwrap();
    cablerank::path::Path::parse("cos(t), sin(t), 2", t0, t1).unwrap()
}

/// The paper's circle: radius 0.4 centred at (1, 0, 2) in the plane z = 2.
pub fn circle() -> cablerank::path::Path {
    let (t0, t1) = cablerank::path::parse_range("0:2*pi", "--t").unwrap();
    cablerank::path::Path::parse("1+0.4*cos(t), 0.4*sin(t), 2", t0, t1).unwrap()
}

/// `robot` with the tension limits of some cables replaced: `(cable, min, max)`, cables
/// numbered from 1 (the others keep theirs).
pub fn with_cable_limits(robot: &Robot, limits: &[(usize, f64, f64)]) -> Robot {
    let mut cables = robot.cables().to_vec();
    for &(c, min, max) in limits {
        cables[c - 1].tau_min = min;
        cables[c - 1].tau_max = max;
    }
    with_cables(robot, "limited", cables)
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
            let anchor = [
                6.0 * ang.cos() + rng.gen_range(-0.5..0.5),
                4.5 * ang.sin() + rng.gen_range(-0.5..0.5),
                rng.gen_range(4.0..6.0),
            ];
            let attachment = [
                rng.gen_range(-0.5..0.5),
                rng.gen_range(-0.5..0.5),
                rng.gen_range(0.0..1.0),
            ];
            Cable::new(anchor, attachment, None)
        })
        .collect();
    Robot::new(
        "random",
        rng.gen_range(0.5..50.0),
        [
            rng.gen_range(-0.1..0.1),
            rng.gen_range(-0.1..0.1),
            rng.gen_range(0.0..0.5),
        ],
        9.81,
        cables,
        Source::Memory,
    )
    .unwrap()
}

/// A random position inside the robot's frame, below the attachments' reach of the anchors.
pub fn random_position<R: Rng>(rng: &mut R) -> [f64; 3] {
    [
        rng.gen_range(-3.0..3.0),
        rng.gen_range(-2.0..2.0),
        rng.gen_range(0.5..2.5),
    ]
}

/// The cross product `a x b` in floating point.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Floating-point solve of `W_S tau = F` (the baseline a user would write).
pub fn float_tensions(robot: &Robot, pos: [f64; 3], cables: &[usize]) -> Option<Vec<f64>> {
    let mut a = vec![vec![0.0; 7]; 6];
    for (j, &c) in cables.iter().enumerate() {
        let cab = &robot.cables()[c - 1];
        let b = [
            pos[0] + cab.attachment[0],
            pos[1] + cab.attachment[1],
            pos[2] + cab.attachment[2],
        ];
        let d = [
            b[0] - cab.anchor[0],
            b[1] - cab.anchor[1],
            b[2] - cab.anchor[2],
        ];
        let rho = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let u = [d[0] / rho, d[1] / rho, d[2] / rho];
        let m = cross(cab.attachment, u);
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
        let p = (k..6)
            .max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))
            .unwrap();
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

// ---------------------------------------------------------------------------------------
// Helpers of properties/ / bad_input.rs / the benchmarks (independent of the core's
// polynomials: everything here is built from the geometry).

use cablerank::interval::{pt, Interval};

/// Build a robot from `(anchor, attachment)` pairs (platform frame attachments).
pub fn robot_from(
    pairs: &[([f64; 3], [f64; 3])],
    mass: f64,
    com: [f64; 3],
) -> cablerank::Result<Robot> {
    let cables = pairs
        .iter()
        .map(|&(anchor, attachment)| Cable::new(anchor, attachment, None))
        .collect();
    Robot::new("test", mass, com, 9.81, cables, Source::Memory)
}

/// The robot with every anchor translated by `v` (attachments and centre of mass are in the
/// platform frame and do not move).
pub fn translated(robot: &Robot, v: [f64; 3]) -> Robot {
    let cables = robot
        .cables()
        .iter()
        .map(|c| Cable {
            anchor: [c.anchor[0] + v[0], c.anchor[1] + v[1], c.anchor[2] + v[2]],
            ..c.clone()
        })
        .collect();
    with_cables(robot, robot.name(), cables)
}

/// `base` (mass, centre of mass, gravity) with other cables, named `name`.
pub fn with_cables(base: &Robot, name: &str, cables: Vec<Cable>) -> Robot {
    Robot::new(
        name,
        base.mass(),
        base.center_of_mass(),
        base.gravity(),
        cables,
        Source::Memory,
    )
    .unwrap()
}

/// `p` rotated about the vertical axis by the angle whose cosine and sine are `(c, s)`.
pub fn rot_z(p: [f64; 3], c: f64, s: f64) -> [f64; 3] {
    [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]
}

/// The robot rotated about the vertical axis: anchors, attachments and centre of mass.
/// (A pose of the original robot at `c` corresponds to the pose `rot_z(c)` of the result.)
pub fn rotated_z(robot: &Robot, c: f64, s: f64) -> Robot {
    let cables = robot
        .cables()
        .iter()
        .map(|k| Cable {
            anchor: rot_z(k.anchor, c, s),
            attachment: rot_z(k.attachment, c, s),
            ..k.clone()
        })
        .collect();
    Robot::new(
        robot.name(),
        robot.mass(),
        rot_z(robot.center_of_mass(), c, s),
        robot.gravity(),
        cables,
        Source::Memory,
    )
    .unwrap()
}

/// True when `a + b` is exact in floating point (TwoSum error term is zero).
pub fn exact_sum(a: f64, b: f64) -> bool {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    err == 0.0
}

/// Do the enclosures `a` and `b` intersect once each is widened by `slack`?
pub fn overlap(a: Interval, b: Interval, slack: f64) -> bool {
    a.inf() - slack <= b.sup() && b.inf() - slack <= a.sup()
}

/// Unnormalised wrench column `(d ; B x d)` of cable `c` (1-based), `d = c0 + B - A`,
/// identity orientation, in floating point.
pub fn float_column(robot: &Robot, pos: [f64; 3], c: usize) -> [f64; 6] {
    let cab = &robot.cables()[c - 1];
    column(pos, cab.attachment, cab.anchor)
}

/// The column `(d ; B x d)`, `d = pos + B - A`, in the arithmetic of `T` (floating point, or
/// outward-rounded intervals).
fn column<T>(pos: [T; 3], b: [T; 3], a: [T; 3]) -> [T; 6]
where
    T: Copy + std::ops::Add<Output = T> + std::ops::Sub<Output = T> + std::ops::Mul<Output = T>,
{
    let d = [
        pos[0] + b[0] - a[0],
        pos[1] + b[1] - a[1],
        pos[2] + b[2] - a[2],
    ];
    [
        d[0],
        d[1],
        d[2],
        b[1] * d[2] - b[2] * d[1],
        b[2] * d[0] - b[0] * d[2],
        b[0] * d[1] - b[1] * d[0],
    ]
}

/// The gravity wrench `F = (0, 0, -w ; G x (0, 0, -w))`, `w = m g`, in floating point.
pub fn float_wrench(robot: &Robot) -> [f64; 6] {
    let w = robot.mass() * robot.gravity();
    let g = robot.center_of_mass();
    [0.0, 0.0, -w, -w * g[1], w * g[0], 0.0]
}

/// `M_S` (row-major) of the CC `cables` at `pos`, or `M_S^(k)` (column `k`, 0-based in
/// `cables`, replaced by `F`) when `replace = Some(k)`.
pub fn float_matrix(
    robot: &Robot,
    pos: [f64; 3],
    cables: &[usize],
    replace: Option<usize>,
) -> [[f64; 6]; 6] {
    let f = float_wrench(robot);
    let mut a = [[0.0; 6]; 6];
    for (j, &c) in cables.iter().enumerate() {
        let col = if replace == Some(j) {
            f
        } else {
            float_column(robot, pos, c)
        };
        for r in 0..6 {
            a[r][j] = col[r];
        }
    }
    a
}

/// Floating-point determinant (Gaussian elimination with partial pivoting).
#[allow(clippy::needless_range_loop)]
pub fn det6(mut a: [[f64; 6]; 6]) -> f64 {
    let mut det = 1.0;
    for k in 0..6 {
        let mut p = k;
        for r in (k + 1)..6 {
            if a[r][k].abs() > a[p][k].abs() {
                p = r;
            }
        }
        if a[p][k] == 0.0 {
            return 0.0;
        }
        if p != k {
            a.swap(p, k);
            det = -det;
        }
        let piv = a[k][k];
        det *= piv;
        for r in (k + 1)..6 {
            let f = a[r][k] / piv;
            for c in (k + 1)..6 {
                a[r][c] -= f * a[k][c];
            }
        }
    }
    det
}

/// `n` unit vectors on a Fibonacci sphere.
pub fn fibonacci_sphere(n: usize) -> Vec<[f64; 3]> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    // Point k: height z, on the circle of radius r at the angle k times the golden angle.
    let point = |k: usize| {
        let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
        let (r, th) = ((1.0 - z * z).sqrt(), golden * k as f64);
        [r * th.cos(), r * th.sin(), z]
    };
    (0..n).map(point).collect()
}

/// First sign change of `f` on `(0, tmax]` sampled with `steps` equal steps, then bisected
/// to `tol`; returns the upper end of the final bracket (a point past the zero).
pub fn first_sign_change(f: impl Fn(f64) -> f64, tmax: f64, steps: usize, tol: f64) -> Option<f64> {
    let f0 = f(0.0);
    if f0 == 0.0 || !f0.is_finite() {
        return Some(0.0);
    }
    let mut t0 = 0.0;
    for j in 1..=steps {
        let t1 = tmax * j as f64 / steps as f64;
        let f1 = f(t1);
        if f1 == 0.0 {
            return Some(t1);
        }
        if f1.signum() != f0.signum() {
            let (mut lo, mut hi) = (t0, t1);
            while hi - lo > tol {
                let mid = 0.5 * (lo + hi);
                let fm = f(mid);
                if fm == 0.0 {
                    return Some(mid);
                }
                if fm.signum() == f0.signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(hi);
        }
        t0 = t1;
    }
    None
}

/// The float determinant of a condition of a CC along the ray `c0 + t u`.
pub fn det_along(
    robot: &Robot,
    c0: [f64; 3],
    cables: &[usize],
    replace: Option<usize>,
    u: [f64; 3],
    t: f64,
) -> f64 {
    let p = [c0[0] + t * u[0], c0[1] + t * u[1], c0[2] + t * u[2]];
    det6(float_matrix(robot, p, cables, replace))
}

/// Result of a floating-point search of the distance to a determinant's zero set.
#[derive(Debug, Clone, Copy)]
pub struct RaySearch {
    /// Smallest first-sign-change distance over the sampled directions.
    pub coarse: Option<f64>,
    /// The same after a local refinement of the best directions (pattern search on the
    /// sphere); `<= coarse`.
    pub refined: Option<f64>,
}

fn normalise(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

/// Dense floating-point ray sampling of the determinant of a condition of a CC from `c0`
/// (the baseline a user would write instead of criterion 1): `ndir` directions on a
/// Fibonacci sphere, `steps` samples along each ray up to `tmax`, bisection of the first
/// sign change to `tol`; then `refine` best directions are polished by a pattern search on
/// the direction (every distance found is that of a float sign change, so a float zero).
#[allow(clippy::too_many_arguments)]
pub fn ray_search(
    robot: &Robot,
    c0: [f64; 3],
    cables: &[usize],
    replace: Option<usize>,
    ndir: usize,
    steps: usize,
    tmax: f64,
    tol: f64,
    refine: usize,
) -> RaySearch {
    let dist = |u: [f64; 3], tmax: f64, steps: usize| {
        first_sign_change(
            |t| det_along(robot, c0, cables, replace, u, t),
            tmax,
            steps,
            tol,
        )
    };
    let mut found: Vec<(f64, [f64; 3])> = fibonacci_sphere(ndir)
        .into_iter()
        .filter_map(|u| dist(u, tmax, steps).map(|t| (t, u)))
        .collect();
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    let coarse = found.first().map(|x| x.0);
    let mut refined = coarse;
    for &(t0, u0) in found.iter().take(refine) {
        // tangent basis at u0
        let a = if u0[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let mut e1 = normalise(cross(u0, a));
        let mut e2 = cross(u0, e1);
        let (mut u, mut t) = (u0, t0);
        let mut h = 0.05;
        while h > 1e-8 {
            let mut improved = false;
            for (s1, s2) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                let v = normalise([
                    u[0] + h * (s1 * e1[0] + s2 * e2[0]),
                    u[1] + h * (s1 * e1[1] + s2 * e2[1]),
                    u[2] + h * (s1 * e1[2] + s2 * e2[2]),
                ]);
                if let Some(tv) = dist(v, (1.25 * t).min(tmax), 400) {
                    if tv < t {
                        t = tv;
                        // re-orthonormalise the tangent basis at the new direction
                        e1 = normalise({
                            let d = e1[0] * v[0] + e1[1] * v[1] + e1[2] * v[2];
                            [e1[0] - d * v[0], e1[1] - d * v[1], e1[2] - d * v[2]]
                        });
                        e2 = cross(v, e1);
                        u = v;
                        improved = true;
                        break;
                    }
                }
            }
            if !improved {
                h *= 0.5;
            }
        }
        if refined.map(|r| t < r).unwrap_or(true) {
            refined = Some(t);
        }
    }
    RaySearch { coarse, refined }
}

/// Interval columns `(d ; B x d)` and wrench `F`, computed here (not by the core) with
/// outward-rounded arithmetic: every entry encloses the exact value for the given floats.
pub fn interval_geometry(robot: &Robot, pos: [f64; 3]) -> (Vec<[Interval; 6]>, [Interval; 6]) {
    let cols = robot
        .cables()
        .iter()
        .map(|cab| column(pos.map(pt), cab.attachment.map(pt), cab.anchor.map(pt)))
        .collect();
    let w = pt(robot.mass()) * pt(robot.gravity());
    let g = robot.center_of_mass().map(pt);
    let zero = pt(0.0);
    let f = [zero, zero, -w, -(w * g[1]), w * g[0], zero];
    (cols, f)
}

/// Proven sign of `det M_S` (`replace = None`) or `det M_S^(k)` from interval columns, by
/// interval Gaussian elimination (`None` when not proven).
pub fn interval_det_sign(
    cols: &[[Interval; 6]],
    wrench: &[Interval; 6],
    cables: &[usize],
    replace: Option<usize>,
) -> Option<i8> {
    let mut a = [[pt(0.0); 6]; 6];
    for (j, &c) in cables.iter().enumerate() {
        let col = if replace == Some(j) {
            *wrench
        } else {
            cols[c - 1]
        };
        for r in 0..6 {
            a[r][j] = col[r];
        }
    }
    cablerank::interval::gauss_solve(a, [pt(0.0); 6])
        .ok()
        .map(|(_, s)| s)
}

/// A rough floating-point condition number (1-norm) of `M_S`, to tell where a float solve
/// can be trusted.
pub fn float_condition(robot: &Robot, pos: [f64; 3], cables: &[usize]) -> f64 {
    let a = float_matrix(robot, pos, cables, None);
    let m: Vec<Vec<f64>> = a.iter().map(|r| r.to_vec()).collect();
    let inv = match cablerank::interval::float_inverse(&m) {
        Some(i) => i,
        None => return f64::INFINITY,
    };
    let n1 = |x: &Vec<Vec<f64>>| {
        (0..6)
            .map(|j| (0..6).map(|i| x[i][j].abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    n1(&m) * n1(&inv)
}

/// A progress callback that adds the points done to `done` and sets `cancel` once `n` are
/// done.
pub fn cancel_after<'a>(
    n: usize,
    done: &'a std::sync::atomic::AtomicUsize,
    cancel: &'a std::sync::atomic::AtomicBool,
) -> impl Fn(usize) + Sync + 'a {
    use std::sync::atomic::Ordering::SeqCst;
    move |k| {
        if done.fetch_add(k, SeqCst) + k >= n {
            cancel.store(true, SeqCst);
        }
    }
}

/// The CCs of a ranking at a pose that are valid there.
pub fn valid_ccs(r: &cablerank::criteria::Ranking) -> Vec<&cablerank::criteria::CcReach> {
    r.configurations
        .iter()
        .filter(|c| c.status == cablerank::Status::Valid)
        .collect()
}

/// The validity intervals along `path` at the identity orientation, default options.
pub fn segments_at_identity(
    robot: &Robot,
    path: &cablerank::path::Path,
) -> cablerank::criteria::Segments {
    cablerank::criteria::segments(
        robot,
        path,
        &cablerank::Rotation::identity(),
        &cablerank::criteria::SegmentOptions::default(),
    )
    .unwrap()
}
