//! Criterion 1 when the platform tilts (SPEC section 7, issue 15): r(0) is the index,
//! r(theta) decreases with theta, and float searches over positions and orientations (an
//! independent float solve with the rotation written here) never contradict the enclosures
//! or the witnesses; the same along a path and over a surface.

mod common;

use cablerank::criteria::{
    path_rank, path_reach, rank, rotation_index, surface_reach, tilt_reach, PathReachOptions,
    ReachOptions, SurfaceReachOptions, TiltOptions, Witness,
};
use cablerank::path::{Plane, Surface};
use cablerank::statics::Condition;
use cablerank::{Pose, Robot, Rotation};
use common::{circle, example_robot};
use rand::{Rng, SeedableRng};

const CC: [usize; 6] = [3, 4, 5, 6, 7, 8];

/// Rotation matrix of the Cayley parameters q (float, written independently of the core:
/// the rotation about the axis q/|q| by the angle 2 atan |q|, by Rodrigues' formula).
fn rotation(q: [f64; 3]) -> [[f64; 3]; 3] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    if n == 0.0 {
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    }
    let k = [q[0] / n, q[1] / n, q[2] / n];
    let th = 2.0 * n.atan();
    let (s, c) = th.sin_cos();
    let mut r = [[0.0; 3]; 3];
    let kx = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
    for i in 0..3 {
        for j in 0..3 {
            let kk: f64 = (0..3).map(|l| kx[i][l] * kx[l][j]).sum();
            r[i][j] = if i == j { 1.0 } else { 0.0 } + s * kx[i][j] + (1.0 - c) * kk;
        }
    }
    r
}

fn mat(r: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Float tensions of `cables` at position `c` and orientation `r` (Gaussian elimination),
/// and the float determinant of the unnormalised matrix.
fn tensions(robot: &Robot, c: [f64; 3], r: &[[f64; 3]; 3], cables: &[usize]) -> ([f64; 6], f64) {
    let mut a = [[0.0; 7]; 6];
    for (j, &k) in cables.iter().enumerate() {
        let cab = &robot.cables()[k - 1];
        let rb = mat(r, cab.attachment);
        let d: [f64; 3] = std::array::from_fn(|l| c[l] + rb[l] - cab.anchor[l]);
        let m = cross(rb, d);
        for l in 0..3 {
            a[l][j] = d[l];
            a[l + 3][j] = m[l];
        }
    }
    let w = robot.mass() * robot.gravity();
    let f = [0.0, 0.0, -w];
    let mm = cross(mat(r, robot.center_of_mass()), f);
    for l in 0..3 {
        a[l][6] = f[l];
        a[l + 3][6] = mm[l];
    }
    let mut det = 1.0;
    for k in 0..6 {
        let p = (k..6)
            .max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))
            .unwrap();
        if p != k {
            a.swap(p, k);
            det = -det;
        }
        det *= a[k][k];
        for i in (k + 1)..6 {
            let f = a[i][k] / a[k][k];
            for j in k..7 {
                a[i][j] -= f * a[k][j];
            }
        }
    }
    let mut t = [0.0; 6];
    for k in (0..6).rev() {
        let s: f64 = ((k + 1)..6).map(|j| a[k][j] * t[j]).sum();
        t[k] = (a[k][6] - s) / a[k][k];
    }
    // tau = rho t
    let mut tau = [0.0; 6];
    for (j, &k) in cables.iter().enumerate() {
        let cab = &robot.cables()[k - 1];
        let rb = mat(r, cab.attachment);
        let d: [f64; 3] = std::array::from_fn(|l| c[l] + rb[l] - cab.anchor[l]);
        tau[j] = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() * t[j];
    }
    (tau, det)
}

fn valid(robot: &Robot, c: [f64; 3], q: [f64; 3], cables: &[usize]) -> bool {
    let (tau, _) = tensions(robot, c, &rotation(q), cables);
    let lim = robot.tension_limits();
    cables
        .iter()
        .zip(tau)
        .all(|(&k, t)| t > lim[k - 1].0 && t < lim[k - 1].1)
}

fn random_ball<R: Rng>(rng: &mut R, r: f64) -> [f64; 3] {
    loop {
        let v: [f64; 3] = std::array::from_fn(|_| rng.gen_range(-1.0..1.0));
        let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if n2 <= 1.0 && n2 > 1e-6 {
            // radius uniform in [0, r], biased to the rim where violations would be
            let s = r * rng.gen_range(0.0f64..1.0).powf(0.25) / n2.sqrt();
            return v.map(|x| x * s);
        }
    }
}

#[test]
fn tilt_zero_is_the_index() {
    let robot = example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    for cc in &r.configurations {
        let t = tilt_reach(&robot, &pose, &cc.cables, 0.0, &TiltOptions::default()).unwrap();
        let (lo, hi) = (cc.index.lo, cc.index.hi.unwrap());
        let th = t.index.hi.unwrap();
        assert!(
            t.index.lo <= hi && lo <= th,
            "{:?}: {:?} vs {lo} {hi}",
            cc.cables,
            t.index
        );
        assert!((th - hi).abs() <= 1e-6, "{:?} {th} {hi}", cc.cables);
    }
}

#[test]
fn tilt_index_decreases_and_float_search_agrees() {
    let robot = example_robot();
    let c0 = [0.0, 1.0, 2.0];
    let pose = Pose::new(c0).unwrap();
    // a smaller budget than the default keeps the test short; the bounds stay certified
    let opt = TiltOptions {
        max_orientation_boxes: 3000,
        ..TiltOptions::default()
    };
    let thetas = [0.0, 0.01, 0.035];
    let rs: Vec<_> = thetas
        .iter()
        .map(|&th| tilt_reach(&robot, &pose, &CC, th, &opt).unwrap())
        .collect();
    for w in rs.windows(2) {
        // the enclosures are consistent with a non-increasing r(theta)...
        assert!(w[1].index.lo <= w[0].index.hi.unwrap());
        assert!(w[1].index.hi.unwrap() <= w[0].index.hi.unwrap());
    }
    // ... and the decrease from 0 to 2 degrees is proven
    assert!(
        rs[2].index.hi.unwrap() < rs[0].index.lo,
        "{:?} {:?}",
        rs[0].index,
        rs[2].index
    );
    let mut rng = rand::rngs::StdRng::seed_from_u64(15);
    for (t, &th) in rs.iter().zip(&thetas) {
        let qmax = (th / 2.0).tan();
        // no violation inside the certified lower bound
        for _ in 0..3000 {
            let d = random_ball(&mut rng, t.index.lo * (1.0 - 1e-9));
            let q = if qmax > 0.0 {
                random_ball(&mut rng, qmax)
            } else {
                [0.0; 3]
            };
            let c = [c0[0] + d[0], c0[1] + d[1], c0[2] + d[2]];
            assert!(
                valid(&robot, c, q, &CC),
                "theta {th}: violation at d {d:?} q {q:?}"
            );
        }
        // the witness: an orientation within theta, ends within hi, opposite float signs
        let w = t.witness.as_ref().expect("an upper bound has a witness");
        let n = (w.q[0] * w.q[0] + w.q[1] * w.q[1] + w.q[2] * w.q[2]).sqrt();
        assert!(2.0 * n.atan() <= th + 1e-15);
        let Witness::SignChange { ends } = &w.witness else {
            panic!("a sign-change witness")
        };
        assert_sign_change(&robot, *ends, w.q, &CC, w.condition);
        assert_within(*ends, c0, t.index.hi.unwrap());
    }
}

/// The witness's segment: opposite float signs of `condition` at its ends at the orientation
/// `q` (or a value too small to tell).
fn assert_sign_change(
    robot: &Robot,
    ends: [[f64; 3]; 2],
    q: [f64; 3],
    cables: &[usize],
    condition: Condition,
) {
    let (a, b) = (
        condition_value(robot, ends[0], q, cables, condition),
        condition_value(robot, ends[1], q, cables, condition),
    );
    assert!(
        a.signum() != b.signum() || a.abs().min(b.abs()) < 1e-9,
        "{a} {b}"
    );
}

/// Both ends within `hi` of `p`.
fn assert_within(ends: [[f64; 3]; 2], p: [f64; 3], hi: f64) {
    for e in ends {
        let dist = ((e[0] - p[0]).powi(2) + (e[1] - p[1]).powi(2) + (e[2] - p[2]).powi(2)).sqrt();
        assert!(dist <= hi + 1e-12, "{e:?} {p:?} {hi}");
    }
}

#[test]
fn rotation_index_agrees_with_float_orientations() {
    let robot = example_robot();
    let c0 = [0.0, 1.0, 2.0];
    let pose = Pose::new(c0).unwrap();
    let r = rotation_index(&robot, &pose, &CC, None, &TiltOptions::default()).unwrap();
    let (lo, hi) = (r.index.lo, r.index.hi.expect("a tilt that breaks the CC"));
    assert!(lo > 0.05 && hi - lo < 0.01, "{lo} {hi}");
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let qlo = (lo / 2.0).tan();
    for _ in 0..5000 {
        let q = random_ball(&mut rng, qlo * (1.0 - 1e-9));
        assert!(valid(&robot, c0, q, &CC), "violation at q {q:?}");
    }
    let w = r.witness.unwrap();
    assert!(valid(&robot, c0, w.q_valid, &CC));
    assert!(!valid(&robot, c0, w.q_invalid, &CC));
    let n = (w.q_invalid.iter().map(|x| x * x).sum::<f64>()).sqrt();
    assert!(2.0 * n.atan() <= hi + 1e-12);
}

#[test]
fn bad_tilt_is_refused() {
    let robot = example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    for th in [-0.1, f64::NAN, 4.0] {
        let e = tilt_reach(&robot, &pose, &CC, th, &TiltOptions::default()).unwrap_err();
        assert!(e.to_string().starts_with("tilt:"), "{e}");
    }
}

/// The certified workspace with a tilt (issues 15 and 16): a point of an inside cell is valid
/// (float, independent rotation) at random orientations within the tilt, with and without
/// tension limits; a point of an outside cell is not valid at some orientation within the tilt
/// (here: the nominal one, or a float witness); the tilted workspace lies within the untilted
/// one; and the index bound of a cell holds at sampled points and orientations.
#[test]
fn workspace_with_a_tilt_agrees_with_float_orientations() {
    use cablerank::criteria::workspace::{workspace, CellStatus, Region, WorkspaceOptions};
    use cablerank::Rotation;
    use std::sync::atomic::AtomicBool;
    let theta = 0.035;
    let qmax = (theta / 2.0f64).tan();
    let never = AtomicBool::new(false);
    let region = Region::new([-1.5, -0.5, 2.0], [1.5, 2.5, 2.0]).unwrap();
    let ccs = vec![CC.to_vec(), vec![1, 2, 3, 4, 5, 6]];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
    for robot in [
        example_robot(),
        example_robot()
            .with_tension_limits(Some(0.5), Some(8.0), "min", "max")
            .unwrap(),
    ] {
        let run = |tilt| {
            let opts = WorkspaceOptions {
                resolution: 0.05,
                tilt,
                ..WorkspaceOptions::default()
            };
            workspace(
                &robot,
                &region,
                &Rotation::identity(),
                Some(&ccs),
                &opts,
                &|_| {},
                &never,
            )
            .unwrap()
        };
        let flat = run(None);
        let r = run(Some(theta));
        assert!(r.complete());
        assert_eq!(r.tilt, theta);
        let (mut inside, mut checked) = (0, 0);
        for (k, cell) in r.cells.iter().enumerate() {
            for (j, cc) in r.ccs.iter().enumerate() {
                let s = r.cell_status(k, j);
                let p: [f64; 3] = std::array::from_fn(|l| {
                    cell.lo[l] + rng.gen::<f64>() * (cell.hi[l] - cell.lo[l])
                });
                match s {
                    CellStatus::Inside => {
                        inside += 1;
                        for _ in 0..3 {
                            let q = random_ball(&mut rng, qmax);
                            assert!(
                                valid(&robot, p, q, cc),
                                "CC {cc:?} invalid at {p:?}, q {q:?}"
                            );
                            checked += 1;
                        }
                        // The index bound: valid within it of the cell, at an orientation
                        // within the tilt.
                        if r.best[k] == Some(j) && r.index_lo[k] > 0.0 {
                            let u = random_ball(&mut rng, r.index_lo[k]);
                            let p2 = std::array::from_fn(|l| p[l] + u[l]);
                            let q = random_ball(&mut rng, qmax);
                            assert!(valid(&robot, p2, q, cc), "CC {cc:?} invalid at {p2:?}");
                        }
                    }
                    CellStatus::Outside => {
                        // Invalid at the nominal orientation (or close to a limit there).
                        let (tau, _) = tensions(&robot, p, &rotation([0.0; 3]), cc);
                        let lim = robot.tension_limits();
                        let clearly_valid = cc
                            .iter()
                            .zip(tau)
                            .all(|(&c, t)| t > lim[c - 1].0 + 1e-6 && t < lim[c - 1].1 - 1e-6);
                        if clearly_valid {
                            // then some orientation within the tilt must be invalid: search
                            let found = (0..2000)
                                .any(|_| !valid(&robot, p, random_ball(&mut rng, qmax), cc));
                            assert!(
                                found,
                                "CC {cc:?} outside at {p:?} but valid at every sampled orientation"
                            );
                        }
                    }
                    _ => {}
                }
            }
        }
        assert!(inside > 100 && checked > 300, "{inside} {checked}");
        // Valid for every orientation implies valid at the nominal one.
        for j in 0..r.ccs.len() {
            assert!(r.measures[j].inside <= flat.measures[j].upper);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Along a path and over a surface (SPEC sections 3 and 7).

const PATH_CC: [usize; 6] = [1, 2, 5, 6, 7, 8];

fn path_options(theta: f64, boxes: usize) -> PathReachOptions {
    PathReachOptions {
        tilt: Some(theta),
        tilt_options: TiltOptions {
            max_orientation_boxes: boxes,
            ..TiltOptions::default()
        },
        ..PathReachOptions::default()
    }
}

/// The float value of `condition` of `cables` at `c` and orientation `q` (its sign is that of
/// the core's function: `det M_S` times the tension, or `det M_S`).
fn condition_value(
    robot: &Robot,
    c: [f64; 3],
    q: [f64; 3],
    cables: &[usize],
    condition: Condition,
) -> f64 {
    let (tau, det) = tensions(robot, c, &rotation(q), cables);
    let at = |cable: usize| tau[cables.iter().position(|&k| k == cable).unwrap()];
    let lim = robot.tension_limits();
    // det (tau_i - limit): the sign of the condition's function on each side of its zero set
    match condition {
        Condition::Tension { cable } => det * (at(cable) - lim[cable - 1].0),
        Condition::TensionMax { cable } => det * (at(cable) - lim[cable - 1].1),
        Condition::Singularity => det,
    }
}

#[test]
fn tilt_zero_along_a_path_is_the_path_index() {
    let robot = example_robot();
    let path = circle();
    let plain = path_rank(
        &robot,
        &path,
        &Rotation::identity(),
        &PathReachOptions::default(),
    )
    .unwrap();
    let zero = path_rank(
        &robot,
        &path,
        &Rotation::identity(),
        &path_options(0.0, 100),
    )
    .unwrap();
    let whole: Vec<_> = plain
        .configurations
        .iter()
        .filter(|c| c.valid_on_whole_path)
        .collect();
    assert!(!whole.is_empty());
    for c in whole {
        let z = zero
            .configurations
            .iter()
            .find(|x| x.cables == c.cables)
            .unwrap();
        let t = z
            .tilt
            .as_ref()
            .expect("a tilt index for a CC valid on the whole path");
        assert_eq!(Some(t.index), c.index, "{:?}", c.cables);
        assert_eq!(t.certified, c.certified);
        let w = t.witness.as_ref().unwrap();
        assert_eq!(w.q, [0.0; 3]);
        assert_eq!(Some(&w.witness), c.witness.as_ref());
    }
    // without a tilt: no tilt index
    assert!(plain.configurations.iter().all(|c| c.tilt.is_none()));
}

#[test]
fn tilt_along_a_path_decreases_and_float_search_agrees() {
    let robot = example_robot();
    let path = circle();
    let rot = Rotation::identity();
    let thetas = [0.0, 0.002, 0.01];
    let rs: Vec<_> = thetas
        .iter()
        .map(|&th| {
            path_reach(&robot, &path, &rot, &PATH_CC, &path_options(th, 2000))
                .unwrap()
                .tilt
                .unwrap()
        })
        .collect();
    for w in rs.windows(2) {
        // consistent with a non-increasing r(theta); every tilt's search starts from q = 0
        assert!(w[1].index.lo <= w[0].index.hi.unwrap());
        assert!(w[1].index.hi.unwrap() <= w[0].index.hi.unwrap());
    }
    assert!(rs[1].index.lo > 0.1, "{:?}", rs[1].index);
    assert!(
        rs[2].index.hi.unwrap() < rs[0].index.lo,
        "{:?}",
        rs[2].index
    );
    let mut rng = rand::rngs::StdRng::seed_from_u64(16);
    let (t0, t1) = path.range();
    for (r, &th) in rs.iter().zip(&thetas) {
        let qmax = (th / 2.0).tan();
        // no violation within the certified lower bound of any path point, any tilt
        for _ in 0..3000 {
            let t = rng.gen_range(t0..t1);
            let d = random_ball(&mut rng, r.index.lo * (1.0 - 1e-9));
            let q = if qmax > 0.0 {
                random_ball(&mut rng, qmax)
            } else {
                [0.0; 3]
            };
            let p = path.point_f64(t);
            let c = [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
            assert!(
                valid(&robot, c, q, &PATH_CC),
                "theta {th}: violation at t {t} d {d:?} q {q:?}"
            );
        }
        // the witness: an orientation within theta, a path point, the segment's ends within
        // hi of it with opposite float signs of the condition
        let w = r.witness.as_ref().expect("an upper bound has a witness");
        let n = (w.q[0] * w.q[0] + w.q[1] * w.q[1] + w.q[2] * w.q[2]).sqrt();
        assert!(2.0 * n.atan() <= th + 1e-15 && w.angle <= th + 1e-15);
        assert_sign_change(&robot, w.witness.ends, w.q, &PATH_CC, w.condition);
        let p = path.point_f64(w.witness.t);
        assert_within(w.witness.ends, p, r.index.hi.unwrap());
    }
}

#[test]
fn tilt_over_a_surface_is_below_the_surface_index_and_float_search_agrees() {
    let robot = example_robot();
    let disk = Surface::disk([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap();
    let rot = Rotation::identity();
    let theta = 0.002;
    let opt = SurfaceReachOptions {
        tilt: Some(theta),
        tilt_options: TiltOptions {
            max_orientation_boxes: 2000,
            ..TiltOptions::default()
        },
        ..SurfaceReachOptions::default()
    };
    let r = surface_reach(&robot, &disk, &rot, &PATH_CC, &opt).unwrap();
    let t = r.tilt.as_ref().expect("valid on the whole disk");
    let nominal = r.index.unwrap();
    let hi = t.index.hi.unwrap();
    assert!(t.index.lo <= hi && hi <= nominal.hi.unwrap(), "{t:?}");
    assert!(t.index.lo > 0.05, "{t:?}");
    let mut rng = rand::rngs::StdRng::seed_from_u64(17);
    let ((u0, u1), (v0, v1)) = disk.ranges();
    let qmax = (theta / 2.0).tan();
    for _ in 0..3000 {
        let p = disk.point_f64(rng.gen_range(u0..=u1), rng.gen_range(v0..=v1));
        let d = random_ball(&mut rng, t.index.lo * (1.0 - 1e-9));
        let q = random_ball(&mut rng, qmax);
        let c = [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
        assert!(valid(&robot, c, q, &PATH_CC), "violation at {c:?} q {q:?}");
    }
    let w = t.witness.as_ref().unwrap();
    assert_sign_change(&robot, w.witness.ends, w.q, &PATH_CC, w.condition);
    let p = disk.point_f64(w.witness.u, w.witness.v);
    assert_within(w.witness.ends, p, hi);
    // the ranking over the surface is by the tilt index, and an invalid tilt is refused
    let bad = SurfaceReachOptions {
        tilt: Some(-1.0),
        ..opt
    };
    assert!(surface_reach(&robot, &disk, &rot, &PATH_CC, &bad).is_err());
}

#[test]
fn rotation_derivatives_match_finite_differences() {
    // D_l = d/dq_l det at q = 0 (exact polynomials) against central differences of the
    // float determinants at the orientations +-h e_l, at a few positions near the pose.
    let robot = example_robot();
    let c0 = [0.0, 1.0, 2.0];
    let r0 = Rotation::identity().matrix();
    let ders = cablerank::statics::cc_rotation_derivatives(&robot, &r0, c0, &CC);
    let h = 1e-6;
    for d in [[0.0, 0.0, 0.0], [0.1, -0.2, 0.05], [-0.3, 0.1, -0.1]] {
        let c = [c0[0] + d[0], c0[1] + d[1], c0[2] + d[2]];
        for l in 0..3 {
            let at = |s: f64| {
                let mut q = [0.0; 3];
                q[l] = s;
                let (tau, det) = tensions(&robot, c, &rotation(q), &CC);
                // det M^(i) = t_i det M with t_i = tau_i / rho_i; the sign is what matters
                // here, so compare the singular determinant and det * tau_i / rho_i.
                let mut v = vec![det];
                for (j, &k) in CC.iter().enumerate() {
                    let cab = &robot.cables()[k - 1];
                    let rb = mat(&rotation(q), cab.attachment);
                    let dd: [f64; 3] = std::array::from_fn(|m| c[m] + rb[m] - cab.anchor[m]);
                    let rho = (dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]).sqrt();
                    v.push(det * tau[j] / rho);
                }
                v
            };
            let (a, b) = (at(h), at(-h));
            let fd: Vec<f64> = a.iter().zip(&b).map(|(x, y)| (x - y) / (2.0 * h)).collect();
            let exact = std::iter::once(&ders.singularity[l])
                .chain(ders.tension.iter().map(|t| &t[l]))
                .map(|p| p.eval_point(d).mid());
            for (k, (e, f)) in exact.zip(&fd).enumerate() {
                assert!(
                    (e - f).abs() <= 1e-5 * (1.0 + f.abs()),
                    "d {d:?} l {l} condition {k}: exact {e} vs difference {f}"
                );
            }
        }
    }
}

#[test]
fn the_second_order_bound_is_close_and_float_search_on_its_sphere_agrees() {
    let robot = example_robot();
    let c0 = [0.0, 1.0, 2.0];
    let pose = Pose::new(c0).unwrap();
    let cc = [2, 3, 4, 5, 6, 7];
    let theta = 0.035;
    let t = tilt_reach(&robot, &pose, &cc, theta, &TiltOptions::default()).unwrap();
    let (lo, hi) = (t.index.lo, t.index.hi.unwrap());
    // the 6-D branch and bound alone gave 0.293 here
    assert!(lo > 0.45 && lo <= hi, "{lo} {hi}");
    let qmax = (theta / 2.0).tan();
    let mut rng = rand::rngs::StdRng::seed_from_u64(35);
    let unit = |rng: &mut rand::rngs::StdRng| {
        let v = random_ball(rng, 1.0);
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / n)
    };
    // the worst case: positions on the sphere of radius lo, tilts on the sphere of qmax
    for _ in 0..20000 {
        let d = unit(&mut rng).map(|x| x * lo * (1.0 - 1e-9));
        let q = unit(&mut rng).map(|x| x * qmax);
        let c = [c0[0] + d[0], c0[1] + d[1], c0[2] + d[2]];
        assert!(valid(&robot, c, q, &cc), "violation at d {d:?} q {q:?}");
    }
}

/// With tension limits, the tilt-tolerant index at a pose comes from the second-order form in
/// the orientation (each limit's remainder over a cover of the tilts): no float violation on
/// the spheres of the certified radius and tilt, every witness a float sign change within
/// its bound, and the bounds close (the 6-D search alone gave 0.57 of the upper bound for
/// [3..8] here).
#[test]
fn tilt_with_tension_limits_is_close_and_float_search_agrees() {
    let robot = example_robot()
        .with_tension_limits(Some(0.5), Some(8.0), "min", "max")
        .unwrap();
    let c0 = [0.0, 1.0, 2.0];
    let pose = Pose::new(c0).unwrap();
    let theta: f64 = 0.035;
    let qmax = (theta / 2.0).tan();
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    let mut rng = rand::rngs::StdRng::seed_from_u64(36);
    let unit = |rng: &mut rand::rngs::StdRng| {
        let v = random_ball(rng, 1.0);
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / n)
    };
    assert!(r.configurations.len() >= 2);
    for cc in &r.configurations {
        let t = tilt_reach(&robot, &pose, &cc.cables, theta, &TiltOptions::default()).unwrap();
        let (lo, hi) = (t.index.lo, t.index.hi.unwrap());
        assert!(
            lo <= hi && hi <= cc.index.hi.unwrap() + 1e-9,
            "{:?}",
            t.index
        );
        for k in 0..6000 {
            let d = if k % 2 == 0 {
                unit(&mut rng).map(|x| x * lo * (1.0 - 1e-9))
            } else {
                random_ball(&mut rng, lo * (1.0 - 1e-9))
            };
            let q = unit(&mut rng).map(|x| x * qmax);
            let c = [c0[0] + d[0], c0[1] + d[1], c0[2] + d[2]];
            assert!(
                valid(&robot, c, q, &cc.cables),
                "{:?}: violation at d {d:?} q {q:?} inside {lo}",
                cc.cables
            );
        }
        let w = t.witness.as_ref().expect("an upper bound has a witness");
        let n = (w.q[0] * w.q[0] + w.q[1] * w.q[1] + w.q[2] * w.q[2]).sqrt();
        assert!(2.0 * n.atan() <= theta + 1e-15);
        let Witness::SignChange { ends } = &w.witness else {
            panic!("a sign-change witness")
        };
        assert_sign_change(&robot, *ends, w.q, &cc.cables, w.condition);
        assert_within(*ends, c0, hi);
        if cc.cables == CC {
            assert!(lo >= 0.8 * hi, "{:?}: {lo} {hi}", cc.cables);
        }
    }
}
