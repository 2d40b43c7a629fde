#![allow(clippy::needless_range_loop)]
//! Forward kinematics of the whole robot (SPEC section 8): the paper's robot commanded from
//! the pose (0,1,2) with CC [3..8], cross-checked by an independent floating-point
//! multistart over every taut set; the geometric (Gough–Stewart) variant on random
//! platforms against float solves from many starts; stability verdicts of 3- and 4-cable
//! hanging platforms against float eigenvalues of the reduced Hessian; bad input.
//!
//! The float oracle here is written independently of the core: rotation matrices updated
//! by Rodrigues' formula, unit cable vectors and tensions in newtons, finite-difference
//! Jacobians and Hessians. Nothing in it is rigorous; it only looks for what the certified
//! answer might miss.

mod common;

use cablerank::criteria::{
    fk, fk_geometric, lengths_from_pose, FkOptions, FkResult, GeometricResult, Stability,
};
use cablerank::{Pose, Robot, Rotation};
use rand::{Rng, SeedableRng};

type M3 = [[f64; 3]; 3];

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn mat_vec(m: &M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

fn mat_mul(a: &M3, b: &M3) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = (0..3).map(|l| a[i][l] * b[l][j]).sum();
        }
    }
    r
}

/// Rodrigues: the rotation of the rotation vector `w`.
fn exp_so3(w: [f64; 3]) -> M3 {
    let th = norm(w);
    let (a, b) = if th < 1e-8 {
        (1.0, 0.5)
    } else {
        (th.sin() / th, (1.0 - th.cos()) / (th * th))
    };
    let k = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    let kk = mat_mul(&k, &k);
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = if i == j { 1.0 } else { 0.0 } + a * k[i][j] + b * kk[i][j];
        }
    }
    r
}

fn angle_of(r: &M3) -> f64 {
    ((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos()
}

/// A random rotation within `max` rad of the identity (uniform axis, uniform angle).
fn random_rotation(rng: &mut impl Rng, max: f64) -> M3 {
    loop {
        let a = [
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        ];
        let n = norm(a);
        if n > 0.1 && n <= 1.0 {
            let th = rng.gen_range(0.0..max);
            return exp_so3(a.map(|x| x / n * th));
        }
    }
}

/// The robot as floats.
struct Geo {
    a: Vec<[f64; 3]>,
    b: Vec<[f64; 3]>,
    g: [f64; 3],
    w: f64,
}

impl Geo {
    fn of(robot: &Robot) -> Geo {
        Geo {
            a: robot.cables().iter().map(|c| c.anchor).collect(),
            b: robot.cables().iter().map(|c| c.attachment).collect(),
            g: robot.center_of_mass(),
            w: robot.mass() * robot.gravity(),
        }
    }

    fn p(&self, i: usize, c: [f64; 3], r: &M3) -> [f64; 3] {
        let rb = mat_vec(r, self.b[i]);
        [0, 1, 2].map(|k| c[k] + rb[k] - self.a[i][k])
    }

    /// Residuals of taut set `s` (0-based): lengths, then force and moment balance with unit
    /// vectors and tensions `tau` (N): `sum tau_i u_i = (0,0,-w)`,
    /// `sum tau_i (R B_i) x u_i = (R G) x (0,0,-w)`.
    fn residual(&self, s: &[usize], rho: &[f64], c: [f64; 3], r: &M3, tau: &[f64]) -> Vec<f64> {
        let mut out = vec![];
        let mut f = [0.0, 0.0, self.w];
        let rg = mat_vec(r, self.g);
        let mut m = cross(rg, [0.0, 0.0, -self.w]).map(|x| -x);
        for (k, &i) in s.iter().enumerate() {
            let p = self.p(i, c, r);
            let l = norm(p);
            out.push(l - rho[i]);
            let u = p.map(|x| x / l);
            let mu = cross(mat_vec(r, self.b[i]), u);
            for j in 0..3 {
                f[j] += tau[k] * u[j];
                m[j] += tau[k] * mu[j];
            }
        }
        out.extend(f);
        out.extend(m);
        out
    }
}

/// Damped Newton (finite-difference Jacobian) on the residuals of `s` from a start; the
/// rotation is updated multiplicatively. Returns the converged pose and tensions.
fn newton(
    geo: &Geo,
    s: &[usize],
    rho: &[f64],
    mut c: [f64; 3],
    mut r: M3,
    mut tau: Vec<f64>,
) -> Option<([f64; 3], M3, Vec<f64>)> {
    let n = 6 + s.len();
    let eval = |c: [f64; 3], r: &M3, tau: &[f64], x: &[f64]| -> Vec<f64> {
        let c2 = [c[0] + x[0], c[1] + x[1], c[2] + x[2]];
        let r2 = mat_mul(&exp_so3([x[3], x[4], x[5]]), r);
        let t2: Vec<f64> = tau.iter().enumerate().map(|(k, t)| t + x[6 + k]).collect();
        geo.residual(s, rho, c2, &r2, &t2)
    };
    for _ in 0..80 {
        let f0 = eval(c, &r, &tau, &vec![0.0; n]);
        let err: f64 = f0.iter().map(|x| x * x).sum::<f64>().sqrt();
        if err < 1e-11 {
            return Some((c, r, tau));
        }
        let h = 1e-7;
        let mut jac = vec![vec![0.0; n]; n];
        for k in 0..n {
            let mut x = vec![0.0; n];
            x[k] = h;
            let fp = eval(c, &r, &tau, &x);
            x[k] = -h;
            let fm = eval(c, &r, &tau, &x);
            for i in 0..n {
                jac[i][k] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
        let dx = solve(jac, f0.iter().map(|x| -x).collect())?;
        let step = dx.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let damp = if step > 0.3 { 0.3 / step } else { 1.0 };
        let dx: Vec<f64> = dx.iter().map(|x| x * damp).collect();
        c = [c[0] + dx[0], c[1] + dx[1], c[2] + dx[2]];
        r = mat_mul(&exp_so3([dx[3], dx[4], dx[5]]), &r);
        for k in 0..s.len() {
            tau[k] += dx[6 + k];
        }
    }
    None
}

/// The Newton steps' linear solve (nearly singular Jacobians give up the start).
fn solve(a: Vec<Vec<f64>>, b: Vec<f64>) -> Option<Vec<f64>> {
    common::subcc_float::solve_pivoted(a, b, 1e-14)
}

/// Subsets of `0..m` with 1 to 6 elements.
fn taut_sets(m: usize) -> Vec<Vec<usize>> {
    (1u32..(1 << m))
        .filter(|s| s.count_ones() <= 6)
        .map(|s| (0..m).filter(|i| s & (1 << i) != 0).collect())
        .collect()
}

/// The float multistart: every equilibrium found, feasible with a margin, inside the region
/// and the rotation bound (relative to the identity).
fn float_equilibria(
    robot: &Robot,
    rho: &[f64],
    region: [[f64; 2]; 3],
    max_rot: f64,
    starts: usize,
    seed: u64,
) -> Vec<(Vec<usize>, [f64; 3], M3)> {
    let geo = Geo::of(robot);
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut found = vec![];
    for s in taut_sets(robot.num_cables()) {
        for _ in 0..starts {
            let c = [0, 1, 2].map(|k| rng.gen_range(region[k][0]..=region[k][1]));
            let r = random_rotation(&mut rng, max_rot);
            let tau: Vec<f64> = s.iter().map(|_| rng.gen_range(0.0..10.0)).collect();
            let Some((c, r, tau)) = newton(&geo, &s, rho, c, r, tau) else {
                continue;
            };
            let margin = 1e-6;
            let inside = (0..3)
                .all(|k| c[k] > region[k][0] + margin && c[k] < region[k][1] - margin)
                && angle_of(&r) < max_rot - margin;
            let feasible = tau.iter().all(|&t| t > margin)
                && (0..robot.num_cables())
                    .filter(|i| !s.contains(i))
                    .all(|i| norm(geo.p(i, c, &r)) < rho[i] - margin);
            if inside && feasible {
                found.push((s.clone(), c, r));
            }
        }
    }
    found
}

/// The reported equilibrium that holds a float one (taut set equal, position and rotation
/// matrix in the enclosures up to `tol`).
fn covers(res: &FkResult, s: &[usize], c: [f64; 3], r: &M3, tol: f64) -> bool {
    let taut: Vec<usize> = s.iter().map(|i| i + 1).collect();
    res.equilibria.iter().any(|e| {
        e.taut == taut
            && (0..3)
                .all(|k| e.position[k].inf() - tol <= c[k] && c[k] <= e.position[k].sup() + tol)
            && (0..3).all(|i| {
                (0..3).all(|j| {
                    e.rotation[i][j].inf() - tol <= r[i][j]
                        && r[i][j] <= e.rotation[i][j].sup() + tol
                })
            })
    })
}

fn paper() -> Robot {
    Robot::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    ))
    .unwrap()
}

/// The paper's robot commanded from (0,1,2) with CC [3..8] and 5 cm of slack, searched
/// around the pose: positions within 0.1 m per axis, rotations within 0.2 rad (the full
/// SO(3) search does not finish in CI time; see docs/performance/fk.md).
#[test]
fn paper_robot_from_pose_finds_the_nominal_stable_equilibrium_and_nothing_is_missed() {
    let robot = paper();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let rho = lengths_from_pose(&robot, &pose, &[3, 4, 5, 6, 7, 8], 0.05).unwrap();
    let h = 0.1;
    let region = [[-h, h], [1.0 - h, 1.0 + h], [2.0 - h, 2.0 + h]];
    let max_rot = 0.2;
    let opts = FkOptions {
        region: Some(region),
        max_rotation: Some((Rotation::identity(), max_rot)),
        ..Default::default()
    };
    let res = fk(&robot, &rho, &opts).unwrap();
    println!(
        "{} equilibria, complete {}, {} boxes, {:.2} s",
        res.equilibria.len(),
        res.complete,
        res.boxes,
        res.seconds
    );
    assert!(
        res.complete,
        "{:?}",
        &res.undecided[..res.undecided.len().min(5)]
    );
    let nominal: Vec<_> = res
        .equilibria
        .iter()
        .filter(|e| {
            (0..3).all(|k| {
                e.position[k].contains(pose.position[k])
                    || e.position[k].wid() < 1e-6
                        && (e.position[k].mid() - pose.position[k]).abs() < 1e-9
            })
        })
        .collect();
    assert_eq!(nominal.len(), 1, "{:?}", res.equilibria);
    let e = nominal[0];
    assert_eq!(e.taut, vec![3, 4, 5, 6, 7, 8]);
    assert_eq!(e.stability, Stability::Stable);
    assert!(e.tensions.iter().all(|t| t.inf() > 0.0));
    // the tensions agree with the 6-cable statics at the pose (statics::tensions, an
    // independent interval elimination at the nominal pose; the equilibrium is within 1e-9 m)
    let cc = cablerank::configurations(&robot, &pose)
        .unwrap()
        .into_iter()
        .find(|t| t.cables == vec![3, 4, 5, 6, 7, 8])
        .unwrap();
    for (a, b) in e.tensions.iter().zip(cc.tensions.as_ref().unwrap()) {
        assert!((a.mid() - b.mid()).abs() < 1e-6, "{a:?} vs {b:?}");
    }
    // the slack cables are proven shorter than their lengths
    for i in [0, 1] {
        assert!(e.cable_lengths[i].sup() <= rho[i]);
    }
    // independent float multistart over every taut set of 1..6 of the 8 cables
    let found = float_equilibria(&robot, &rho, region, max_rot, 6, 7);
    println!("float multistart: {} solutions", found.len());
    assert!(!found.is_empty(), "the float oracle finds the nominal pose");
    for (s, c, r) in &found {
        assert!(
            covers(&res, s, *c, r, 1e-6),
            "float equilibrium {s:?} at {c:?} missed"
        );
    }
}

/// The 3-cable hanging platform: anchors on a circle of radius 1 at height 3, attachments
/// on a circle of radius 0.3 in the platform's plane z = 0 (4 cables: anchors on a 2 x 1.2
/// rectangle, attachments on a 0.6 square), centre of mass at `(0, 0, zc)`; more long cables
/// make a 6-cable robot whose extra cables never tighten. By symmetry the pose (0, 0, 1),
/// `R = I`, is an equilibrium with the `n` short cables taut.
fn hanging(n: usize, zc: f64) -> (Robot, Vec<f64>) {
    let mut an = vec![];
    let mut at = vec![];
    for k in 0..n {
        if n == 4 {
            // a rectangle of anchors over a square of attachments: the cable lines are not
            // concurrent (a homothetic square would make the 4 wrenches dependent)
            let (sx, sy) = ([1.0, -1.0, -1.0, 1.0][k], [1.0, 1.0, -1.0, -1.0][k]);
            an.push([sx, 0.6 * sy, 3.0]);
            at.push([0.3 * sx, 0.3 * sy, 0.0]);
        } else {
            let t = k as f64 * 2.0 * std::f64::consts::PI / n as f64;
            an.push([t.cos(), t.sin(), 3.0]);
            at.push([0.3 * t.cos(), 0.3 * t.sin(), 0.0]);
        }
    }
    for k in n..6 {
        let t = k as f64 * 1.3 + 0.4;
        an.push([2.5 * t.cos(), 2.5 * t.sin(), 3.5]);
        at.push([0.1 * t.cos(), 0.1 * t.sin(), 0.05]);
    }
    let robot = Robot::from_arrays(&an, &at, 2.0, [0.0, 0.0, zc], 9.81).unwrap();
    let mut rho: Vec<f64> = (0..n)
        .map(|i| norm([at[i][0] - an[i][0], at[i][1] - an[i][1], 1.0 - 3.0]))
        .collect();
    rho.extend(std::iter::repeat(40.0).take(6 - n));
    (robot, rho)
}

/// Float reduced Hessian of `U - sum tau_i h_i` (h_i = rho_i - |p_i|) at an equilibrium, in
/// coordinates `(dc, w)` with `R = exp(w) R*`, by central differences; its eigenvalues on
/// the null space of the taut constraints' gradients.
fn reduced_eigenvalues(
    robot: &Robot,
    rho: &[f64],
    s: &[usize],
    c: [f64; 3],
    r: &M3,
    tau: &[f64],
) -> Vec<f64> {
    let geo = Geo::of(robot);
    let lag = |x: &[f64]| -> f64 {
        let c2 = [c[0] + x[0], c[1] + x[1], c[2] + x[2]];
        let r2 = mat_mul(&exp_so3([x[3], x[4], x[5]]), r);
        let zg = c2[2] + mat_vec(&r2, geo.g)[2];
        let mut l = geo.w * zg;
        for (k, &i) in s.iter().enumerate() {
            l -= tau[k] * (rho[i] - norm(geo.p(i, c2, &r2)));
        }
        l
    };
    let h = 1e-4;
    let mut hess = vec![vec![0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            let f = |di: f64, dj: f64| {
                let mut x = [0.0; 6];
                x[i] += di;
                x[j] += dj;
                lag(&x)
            };
            hess[i][j] = (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4.0 * h * h);
        }
    }
    // gradients of |p_i| for the taut cables
    let mut grads: Vec<Vec<f64>> = vec![];
    for &i in s {
        let g: Vec<f64> = (0..6)
            .map(|k| {
                let mut x = [0.0; 6];
                x[k] = h;
                let cp = [c[0] + x[0], c[1] + x[1], c[2] + x[2]];
                let rp = mat_mul(&exp_so3([x[3], x[4], x[5]]), r);
                x[k] = -h;
                let cm = [c[0] + x[0], c[1] + x[1], c[2] + x[2]];
                let rm = mat_mul(&exp_so3([x[3], x[4], x[5]]), r);
                (norm(geo.p(i, cp, &rp)) - norm(geo.p(i, cm, &rm))) / (2.0 * h)
            })
            .collect();
        grads.push(g);
    }
    // orthonormal basis of the gradients, then of the complement (Gram-Schmidt on e_k)
    let mut basis: Vec<Vec<f64>> = vec![];
    let ortho = |v: &mut Vec<f64>, basis: &[Vec<f64>]| {
        for b in basis {
            let d: f64 = v.iter().zip(b).map(|(x, y)| x * y).sum();
            for (x, y) in v.iter_mut().zip(b) {
                *x -= d * y;
            }
        }
        let n: f64 = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        n
    };
    for g in &grads {
        let mut v = g.clone();
        let n = ortho(&mut v, &basis);
        basis.push(v.iter().map(|x| x / n).collect());
    }
    let mut z: Vec<Vec<f64>> = vec![];
    for k in 0..6 {
        let mut v = vec![0.0; 6];
        v[k] = 1.0;
        let mut all = basis.clone();
        all.extend(z.iter().cloned());
        let n = ortho(&mut v, &all);
        if n > 1e-6 {
            z.push(v.iter().map(|x| x / n).collect());
        }
    }
    let nz = z.len();
    let mut red = vec![vec![0.0; nz]; nz];
    for a in 0..nz {
        for b in 0..nz {
            red[a][b] = (0..6)
                .map(|i| (0..6).map(|j| z[a][i] * hess[i][j] * z[b][j]).sum::<f64>())
                .sum();
        }
    }
    jacobi_eigenvalues(red)
}

fn jacobi_eigenvalues(mut m: Vec<Vec<f64>>) -> Vec<f64> {
    let n = m.len();
    for _ in 0..100 {
        for p in 0..n {
            for q in (p + 1)..n {
                if m[p][q].abs() < 1e-15 {
                    continue;
                }
                let th = 0.5 * (2.0 * m[p][q]).atan2(m[q][q] - m[p][p]);
                let (c, s) = (th.cos(), th.sin());
                // The plane rotation of the pair (a, b) by th.
                let rotate = |a: f64, b: f64| (c * a - s * b, s * a + c * b);
                for k in 0..n {
                    (m[k][p], m[k][q]) = rotate(m[k][p], m[k][q]);
                }
                for k in 0..n {
                    (m[p][k], m[q][k]) = rotate(m[p][k], m[q][k]);
                }
            }
        }
    }
    (0..n).map(|i| m[i][i]).collect()
}

/// The search of the hanging platforms: positions within 7 cm of (0, 0, 1), orientations
/// within 0.15 rad of the identity.
fn near_the_rest_pose() -> FkOptions {
    let h = 0.07;
    FkOptions {
        region: Some([[-h, h], [-h, h], [1.0 - h, 1.0 + h]]),
        max_rotation: Some((Rotation::identity(), 0.15)),
        ..Default::default()
    }
}

/// Hanging platforms, upright (centre of mass below the attachments) and upside down
/// (above): the symmetric pose is found with the `n` short cables taut, and its verdict
/// agrees with the float eigenvalues of the reduced Hessian.
#[test]
fn hanging_platforms_stability_matches_float_eigenvalues() {
    let mut verdicts = vec![];
    for n in [3, 4] {
        for zc in [-0.25, 0.6] {
            let (robot, rho) = hanging(n, zc);
            let opts = near_the_rest_pose();
            let res = fk(&robot, &rho, &opts).unwrap();
            println!("n={n} zc={zc}: {} boxes, {:.2} s", res.boxes, res.seconds);
            assert!(
                res.complete,
                "n={n} zc={zc}: {:?}",
                &res.undecided[..res.undecided.len().min(3)]
            );
            let taut: Vec<usize> = (1..=n).collect();
            let e = res
                .equilibria
                .iter()
                .find(|e| {
                    e.taut == taut
                        && (0..3).all(|k| (e.position[k].mid() - [0.0, 0.0, 1.0][k]).abs() < 1e-6)
                })
                .unwrap_or_else(|| {
                    panic!(
                        "n={n} zc={zc}: symmetric pose not found: {:?}",
                        res.equilibria
                    )
                });
            let r: M3 = std::array::from_fn(|i| std::array::from_fn(|j| e.rotation[i][j].mid()));
            let c = e.position.map(|x| x.mid());
            let tau: Vec<f64> = e.tensions.iter().map(|t| t.mid()).collect();
            let s: Vec<usize> = (0..n).collect();
            let eig = reduced_eigenvalues(&robot, &rho, &s, c, &r, &tau);
            let min = eig.iter().cloned().fold(f64::INFINITY, f64::min);
            println!("n={n} zc={zc}: {:?}, eigenvalues {eig:?}", e.stability);
            match e.stability {
                Stability::Stable => assert!(min > 0.0, "stable but eigenvalue {min}"),
                Stability::Unstable => assert!(min < 0.0, "unstable but eigenvalues {eig:?}"),
                Stability::Undecided => {
                    assert!(min.abs() < 1e-3, "undecided with eigenvalues {eig:?}")
                }
            }
            verdicts.push(e.stability);
        }
    }
    // upright hanging is stable; the test is meaningful only if both verdicts occur
    assert_eq!(verdicts[0], Stability::Stable);
    assert!(verdicts.contains(&Stability::Unstable), "{verdicts:?}");
}

/// A random 6-leg platform: base anchors near a circle of radius 1 (z near 0), platform
/// attachments near a circle of radius 0.5, lengths from a random pose near (0, 0, 1).
fn random_platform(rng: &mut impl Rng) -> (Robot, Vec<f64>) {
    let mut an = vec![];
    let mut at = vec![];
    for k in 0..6 {
        let base = k as f64 * std::f64::consts::PI / 3.0;
        let t = base + if k % 2 == 0 { 0.25 } else { -0.25 } + rng.gen_range(-0.1..0.1);
        an.push([t.cos(), t.sin(), rng.gen_range(-0.05..0.05)]);
        let u = base + if k % 2 == 0 { 0.8 } else { -0.8 } + rng.gen_range(-0.1..0.1);
        at.push([0.5 * u.cos(), 0.5 * u.sin(), rng.gen_range(-0.05..0.05)]);
    }
    let robot = Robot::from_arrays(&an, &at, 1.0, [0.0; 3], 9.81).unwrap();
    let c = [
        rng.gen_range(-0.1..0.1),
        rng.gen_range(-0.1..0.1),
        rng.gen_range(0.8..1.2),
    ];
    let r = random_rotation(rng, 0.2);
    let geo = Geo::of(&robot);
    let rho = (0..6).map(|i| norm(geo.p(i, c, &r))).collect();
    (robot, rho)
}

/// Float solves of the geometric forward kinematics from many starts.
fn float_geometric(
    robot: &Robot,
    rho: &[f64],
    region: [[f64; 2]; 3],
    max_rot: f64,
    starts: usize,
    rng: &mut impl Rng,
) -> Vec<([f64; 3], M3)> {
    let geo = Geo::of(robot);
    let mut out: Vec<([f64; 3], M3)> = vec![];
    for _ in 0..starts {
        let mut c = [0, 1, 2].map(|k| rng.gen_range(region[k][0]..=region[k][1]));
        let mut r = random_rotation(rng, max_rot);
        let mut ok = false;
        for _ in 0..60 {
            let res = |c: [f64; 3], r: &M3| -> Vec<f64> {
                (0..6).map(|i| norm(geo.p(i, c, r)) - rho[i]).collect()
            };
            let f0 = res(c, &r);
            if f0.iter().map(|x| x * x).sum::<f64>().sqrt() < 1e-12 {
                ok = true;
                break;
            }
            let h = 1e-7;
            let mut jac = vec![vec![0.0; 6]; 6];
            for k in 0..6 {
                let mut x = [0.0; 6];
                x[k] = h;
                let fp = res(
                    [c[0] + x[0], c[1] + x[1], c[2] + x[2]],
                    &mat_mul(&exp_so3([x[3], x[4], x[5]]), &r),
                );
                x[k] = -h;
                let fm = res(
                    [c[0] + x[0], c[1] + x[1], c[2] + x[2]],
                    &mat_mul(&exp_so3([x[3], x[4], x[5]]), &r),
                );
                for i in 0..6 {
                    jac[i][k] = (fp[i] - fm[i]) / (2.0 * h);
                }
            }
            let Some(dx) = solve(jac, f0.iter().map(|x| -x).collect()) else {
                break;
            };
            let step = dx.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let d = if step > 0.2 { 0.2 / step } else { 1.0 };
            c = [c[0] + d * dx[0], c[1] + d * dx[1], c[2] + d * dx[2]];
            r = mat_mul(&exp_so3([d * dx[3], d * dx[4], d * dx[5]]), &r);
        }
        let m = 1e-6;
        if ok
            && (0..3).all(|k| c[k] > region[k][0] + m && c[k] < region[k][1] - m)
            && angle_of(&r) < max_rot - m
        {
            let dup = out.iter().any(|(c2, r2)| {
                (0..3).all(|k| (c[k] - c2[k]).abs() < 1e-7)
                    && (0..3).all(|i| (0..3).all(|j| (r[i][j] - r2[i][j]).abs() < 1e-7))
            });
            if !dup {
                out.push((c, r));
            }
        }
    }
    out
}

fn geometric_covers(res: &GeometricResult, c: [f64; 3], r: &M3, tol: f64) -> bool {
    res.solutions.iter().any(|e| {
        (0..3).all(|k| e.position[k].inf() - tol <= c[k] && c[k] <= e.position[k].sup() + tol)
            && (0..3).all(|i| {
                (0..3).all(|j| {
                    e.rotation[i][j].inf() - tol <= r[i][j]
                        && r[i][j] <= e.rotation[i][j].sup() + tol
                })
            })
    })
}

/// Random Gough–Stewart platforms: the certified count is at least the float count, every
/// float solution lies in a certified box, and the count never exceeds 40. Positions in a
/// box around the base (both sides of it: mirror solutions), rotations within 1.2 rad of
/// the identity (the whole of SO(3) takes a minute or more per platform; docs/performance/fk.md).
#[test]
fn geometric_variant_on_random_platforms() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(2024);
    for trial in 0..3 {
        let (robot, rho) = random_platform(&mut rng);
        let region = [[-0.6, 0.6], [-0.6, 0.6], [-1.6, 1.6]];
        let max_rot = 1.2;
        let opts = FkOptions {
            max_rotation: Some((Rotation::identity(), max_rot)),
            ..Default::default()
        };
        let res = fk_geometric(&robot, &rho, region, &opts).unwrap();
        let float = float_geometric(&robot, &rho, region, max_rot, 300, &mut rng);
        println!(
            "trial {trial}: certified {} (complete {}, {} boxes, {:.2} s), float {}",
            res.solutions.len(),
            res.complete,
            res.boxes,
            res.seconds,
            float.len()
        );
        assert!(res.complete);
        assert!(res.solutions.len() <= 40);
        assert!(res.solutions.len() >= float.len());
        assert!(
            float.len() >= 2,
            "the pose and its mirror image are found by the float solver"
        );
        for (c, r) in &float {
            assert!(
                geometric_covers(&res, *c, r, 1e-6),
                "float solution {c:?} missed"
            );
        }
    }
}

#[test]
fn bad_input_names_the_option() {
    let robot = paper();
    let e = fk(&robot, &[1.0; 7], &FkOptions::default()).unwrap_err();
    assert!(
        e.to_string().starts_with("lengths: ") && e.to_string().contains("8"),
        "{e}"
    );
    let e = fk(
        &robot,
        &[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, -1.0],
        &FkOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("cable 8"), "{e}");
    let e = fk(
        &robot,
        &[10.0; 8],
        &FkOptions {
            region: Some([[1.0, 0.0], [0.0, 1.0], [0.0, 1.0]]),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("region: "), "{e}");
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let e = lengths_from_pose(&robot, &pose, &[3, 4, 5, 6, 7, 8], -1.0).unwrap_err();
    assert!(e.to_string().starts_with("slack: "), "{e}");
    let e = fk_geometric(&robot, &[10.0; 8], [[0.0, 1.0]; 3], &FkOptions::default()).unwrap_err();
    assert!(e.to_string().contains("6 legs"), "{e}");
}

/// Lengths no pose can satisfy with every cable taut-or-slack and gravity balanced: the
/// platform falls below every anchor's reach with lengths too short to meet. The search is
/// complete and finds nothing (all cables far shorter than the anchors' spread).
#[test]
fn impossible_lengths_give_a_complete_empty_answer() {
    let robot = paper();
    let res = fk(&robot, &[1.0; 8], &FkOptions::default()).unwrap();
    assert!(res.complete && res.equilibria.is_empty(), "{res:?}");
}

/// An equilibrium with a tension exactly 0: the 3-cable hanging platform with a fourth cable
/// whose length is its distance at the symmetric pose (taut, no tension). The systems of
/// {1,2,3} and {1,2,3,4} both have their zero there, neither sign is decidable: it is
/// reported once, undecided, naming both taut sets, and not as an equilibrium.
#[test]
fn a_zero_tension_equilibrium_is_reported_once() {
    let (robot, mut rho) = hanging(3, -0.25);
    let geo = Geo::of(&robot);
    let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    rho[3] = norm(geo.p(3, [0.0, 0.0, 1.0], &id));
    let opts = near_the_rest_pose();
    let res = fk(&robot, &rho, &opts).unwrap();
    for u in &res.undecided {
        println!("{:?} {:?} {}", u.taut, u.position, u.reason);
    }
    let near = |p: &[cablerank::interval::Interval; 3]| {
        (0..3).all(|k| (p[k].mid() - [0.0, 0.0, 1.0][k]).abs() < 1e-6)
    };
    assert!(
        !res.equilibria.iter().any(|e| near(&e.position)),
        "the zero-tension pose is not a proven equilibrium: {:?}",
        res.equilibria
    );
    let at: Vec<_> = res.undecided.iter().filter(|u| near(&u.position)).collect();
    assert_eq!(at.len(), 1, "reported once: {at:?}");
    assert!(
        at[0].reason.contains("[1, 2, 3]") && at[0].reason.contains("[1, 2, 3, 4]"),
        "{}",
        at[0].reason
    );
    assert!(!res.complete);
}

/// The set test (`FkOptions::set_width`) is a tuning knob: with it, the paper's robot near
/// its nominal pose and the hanging 3-cable platforms give the same equilibria (taut sets,
/// overlapping enclosures, verdicts) as without it.
#[test]
fn the_set_test_changes_no_answer() {
    let robot = paper();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let rho = lengths_from_pose(&robot, &pose, &[3, 4, 5, 6, 7, 8], 0.05).unwrap();
    let h = 0.05;
    let paper_opts = FkOptions {
        region: Some([[-h, h], [1.0 - h, 1.0 + h], [2.0 - h, 2.0 + h]]),
        max_rotation: Some((Rotation::identity(), 0.1)),
        ..Default::default()
    };
    let mut cases = vec![(robot, rho, paper_opts)];
    for zc in [-0.25, 0.6] {
        let (r, l) = hanging(3, zc);
        cases.push((r, l, near_the_rest_pose()));
    }
    for (robot, rho, opts) in cases {
        let plain = fk(&robot, &rho, &opts).unwrap();
        let sets = FkOptions {
            set_width: Some(0.24),
            ..opts
        };
        let with = fk(&robot, &rho, &sets).unwrap();
        println!(
            "{}: {} / {} boxes, {} equilibria",
            robot.name(),
            plain.boxes,
            with.boxes,
            with.equilibria.len()
        );
        assert!(plain.complete && with.complete);
        assert_eq!(plain.equilibria.len(), with.equilibria.len());
        for (a, b) in plain.equilibria.iter().zip(&with.equilibria) {
            assert_eq!(a.taut, b.taut);
            assert_eq!(a.stability, b.stability);
            for k in 0..3 {
                assert!(!a.position[k].intersection(b.position[k]).is_empty());
            }
        }
    }
}
