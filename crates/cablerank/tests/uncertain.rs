//! Criterion 3 (SPEC section 5): verdicts against an independent floating-point model
//! (forward kinematics by Newton with a finite-difference Jacobian, tensions by Gaussian
//! elimination on the normalised wrench matrix), Monte Carlo over the bounds, witnesses,
//! invariances and bad input.
mod common;

use cablerank::criteria::path_uncertain;
use cablerank::criteria::{
    uncertain, uncertain_with_margin, CcUncertain, UncertainOptions, UncertainVerdict as Verdict,
};
use cablerank::interval::Interval;
use cablerank::path::{Path, Plane};
use cablerank::{Pose, Robot, Rotation};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `Rz(y) Ry(p) Rx(r)`, angles in radians.
fn rot(r: f64, p: f64, y: f64) -> [[f64; 3]; 3] {
    let (sr, cr, sp, cp, sy, cy) = (r.sin(), r.cos(), p.sin(), p.cos(), y.sin(), y.cos());
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

fn mv(m: &[[f64; 3]; 3], v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

use common::subcc_float::solve;

/// A model of the CC's cables: anchors, attachments, lengths.
#[derive(Clone)]
struct Model {
    a: Vec<[f64; 3]>,
    b: Vec<[f64; 3]>,
    rho: Vec<f64>,
}

/// Forward kinematics of the CC by Newton on (position, roll, pitch, yaw), from the nominal
/// pose (identity orientation); `None` if it does not converge.
fn float_fk(m: &Model, c0: [f64; 3]) -> Option<[f64; 6]> {
    let res = |x: &[f64; 6]| -> Vec<f64> {
        let r = rot(x[3], x[4], x[5]);
        (0..6)
            .map(|j| {
                let rb = mv(&r, &m.b[j]);
                let d: [f64; 3] = std::array::from_fn(|k| x[k] + rb[k] - m.a[j][k]);
                (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - m.rho[j]
            })
            .collect()
    };
    let mut x = [c0[0], c0[1], c0[2], 0.0, 0.0, 0.0];
    for _ in 0..50 {
        let f = res(&x);
        let h = 1e-7;
        let mut jac = vec![vec![0.0; 6]; 6];
        for k in 0..6 {
            let mut xp = x;
            let mut xm = x;
            xp[k] += h;
            xm[k] -= h;
            let (fp, fm) = (res(&xp), res(&xm));
            for i in 0..6 {
                jac[i][k] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
        let dx = solve(jac, f.iter().map(|v| -v).collect())?;
        for k in 0..6 {
            x[k] += dx[k];
        }
        if dx.iter().map(|v| v.abs()).fold(0.0, f64::max) < 1e-13 {
            return Some(x);
        }
    }
    None
}

/// Tensions of the CC at pose `x` (float).
fn float_tensions(robot: &Robot, m: &Model, x: &[f64; 6]) -> Option<Vec<f64>> {
    let r = rot(x[3], x[4], x[5]);
    let mut w = vec![vec![0.0; 6]; 6];
    for j in 0..6 {
        let rb = mv(&r, &m.b[j]);
        let d: [f64; 3] = std::array::from_fn(|k| x[k] + rb[k] - m.a[j][k]);
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let u: [f64; 3] = std::array::from_fn(|k| d[k] / n);
        let mo = common::cross(rb, u);
        for k in 0..3 {
            w[k][j] = u[k];
            w[3 + k][j] = mo[k];
        }
    }
    let fz = -robot.mass() * robot.gravity();
    let rg = mv(&r, &robot.center_of_mass());
    let f = vec![0.0, 0.0, fz, rg[1] * fz, -rg[0] * fz, 0.0];
    solve(w, f)
}

fn nominal(robot: &Robot, cc: &[usize], c0: [f64; 3]) -> Model {
    let a: Vec<[f64; 3]> = cc.iter().map(|&c| robot.cables()[c - 1].anchor).collect();
    let b: Vec<[f64; 3]> = cc
        .iter()
        .map(|&c| robot.cables()[c - 1].attachment)
        .collect();
    let rho = (0..6)
        .map(|j| {
            (0..3)
                .map(|k| (c0[k] + b[j][k] - a[j][k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    Model { a, b, rho }
}

/// A random model within the bounds: each coordinate uniform, or (half of the time) at an
/// end of its interval, where the extreme tensions are.
fn sample(rng: &mut ChaCha8Rng, nom: &Model, o: &UncertainOptions) -> Model {
    let mut pick = |d: f64| {
        if rng.gen_bool(0.5) {
            if rng.gen_bool(0.5) {
                d
            } else {
                -d
            }
        } else {
            rng.gen_range(-d..=d)
        }
    };
    let mut m = nom.clone();
    for j in 0..6 {
        for k in 0..3 {
            m.a[j][k] += pick(o.bounds.anchor);
            m.b[j][k] += pick(o.bounds.attachment);
        }
        m.rho[j] += pick(o.bounds.length);
    }
    m
}

/// Monte Carlo: the smallest float tension over sampled models whose FK pose lies in the
/// ball (with the tool's rotation bound), and the samples' tensions.
fn monte_carlo(
    robot: &Robot,
    cc: &[usize],
    c0: [f64; 3],
    o: &UncertainOptions,
    rot_bound: f64,
    n: usize,
    seed: u64,
) -> Vec<Vec<f64>> {
    let nom = nominal(robot, cc, c0);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    for _ in 0..n {
        let m = sample(&mut rng, &nom, o);
        let Some(x) = float_fk(&m, c0) else { continue };
        let in_ball = (0..3).all(|k| (x[k] - c0[k]).abs() <= o.ball)
            && (3..6).all(|k| x[k].abs() <= rot_bound);
        if in_ball {
            if let Some(t) = float_tensions(robot, &m, &x) {
                out.push(t);
            }
        }
    }
    out
}

/// Every sampled model's tensions lie in the enclosures `tau` (cables `cc`).
fn assert_enclosed(tau: &[Interval], samples: &[Vec<f64>], cc: &[usize]) {
    for t in samples {
        for k in 0..6 {
            assert!(
                tau[k].inf() <= t[k] + 1e-9 && t[k] - 1e-9 <= tau[k].sup(),
                "cable {}: sample {} outside {:?}",
                cc[k],
                t[k],
                tau[k]
            );
        }
    }
}

fn paper() -> (Robot, Pose, Vec<usize>) {
    (
        common::example_robot(),
        Pose::new([0.0, 1.0, 2.0]).unwrap(),
        vec![3, 4, 5, 6, 7, 8],
    )
}

/// The paper's case is decided, and its enclosures hold every sampled model.
#[test]
fn paper_case_is_decided_and_encloses_monte_carlo() {
    let (robot, pose, cc) = paper();
    let o = UncertainOptions::default();
    let r = uncertain(&robot, &pose, &cc, &o).unwrap();
    assert_ne!(r.verdict, Verdict::Undecided, "{:?}", r.reason);
    // every model's real pose is proven in the enclosure (exactly one near the parametric
    // centre); uniqueness in the whole enlarged ball is not proven
    assert!(r.every_model_enclosed);
    let samples = monte_carlo(&robot, &cc, pose.position, &o, r.ball_rotation, 400, 1);
    assert!(
        samples.len() > 100,
        "too few samples in the ball: {}",
        samples.len()
    );
    let tau = r.tensions.as_ref().expect("tension enclosures");
    assert_enclosed(tau, &samples, &cc);
    for t in &samples {
        if r.verdict == Verdict::Robust {
            assert!(t.iter().all(|&x| x > 0.0));
        }
    }
}

/// On the paper's circle at (1, -0.4, 2) (float worst tensions 0.043 / 0.023 N) the verdict
/// is robust by the direct method, every model's real pose enclosed, and the enclosures hold
/// every sampled model (the relaxation could not decide this point).
#[test]
fn circle_point_is_proven_robust_and_encloses_monte_carlo() {
    let (robot, _, cc) = paper();
    let pose = Pose::new([1.0, -0.4, 2.0]).unwrap();
    let o = UncertainOptions::default();
    let r = uncertain(&robot, &pose, &cc, &o).unwrap();
    assert_eq!(r.verdict, Verdict::Robust, "{:?}", r.reason);
    assert!(r.every_model_enclosed);
    let wide = UncertainOptions {
        ball: r.ball,
        ..o.clone()
    };
    let samples = monte_carlo(&robot, &cc, pose.position, &wide, r.ball_rotation, 300, 3);
    assert!(samples.len() > 250, "samples: {}", samples.len());
    assert_enclosed(
        r.tensions.as_ref().expect("tension enclosures"),
        &samples,
        &cc,
    );
}

/// Monte Carlo against the verdict at several scales, and at 95% of the proven margin.
#[test]
fn monte_carlo_never_contradicts_the_verdict() {
    let (robot, pose, cc) = paper();
    let base = UncertainOptions::default();
    let r = uncertain_with_margin(&robot, &pose, &cc, &base).unwrap();
    let m = r.max_scale.clone().unwrap();
    assert!(m.lo > 0.0);
    for (k, s) in [0.95 * m.lo, 2.0, 6.0].into_iter().enumerate() {
        let o = UncertainOptions {
            bounds: base.bounds.scaled(s),
            ..base.clone()
        };
        let v = uncertain(&robot, &pose, &cc, &o).unwrap();
        let samples = monte_carlo(
            &robot,
            &cc,
            pose.position,
            &o,
            v.ball_rotation,
            300,
            10 + k as u64,
        );
        let negative = samples.iter().any(|t| t.iter().any(|&x| x < -1e-6));
        if negative {
            assert_ne!(
                v.verdict,
                Verdict::Robust,
                "scale {s}: a sampled model has a negative tension"
            );
        }
        if s < m.lo {
            assert_eq!(
                v.verdict,
                Verdict::Robust,
                "scale {s} below the proven margin {}",
                m.lo
            );
            assert!(!negative);
        }
    }
}

/// Near the zero of a tension the CC is not robust; the witness is within the bounds and an
/// independent float FK of the witness model confirms it.
#[test]
fn witness_is_confirmed_by_an_independent_float_fk() {
    let robot = common::example_robot();
    let cc = [3, 4, 5, 6, 7, 8];
    let pose = Pose::new([-0.43, 0.40, 1.994]).unwrap();
    let o = UncertainOptions::default();
    let r = uncertain(&robot, &pose, &cc, &o).unwrap();
    assert_eq!(r.verdict, Verdict::NotRobust, "{:?}", r.reason);
    let w = r.witness.clone().unwrap();
    let nom = nominal(&robot, &cc, pose.position);
    for j in 0..6 {
        for k in 0..3 {
            assert!((w.anchors[j][k] - nom.a[j][k]).abs() <= o.bounds.anchor * (1.0 + 1e-12));
            assert!(
                (w.attachments[j][k] - nom.b[j][k]).abs() <= o.bounds.attachment * (1.0 + 1e-12)
            );
        }
        assert!((w.lengths[j] - nom.rho[j]).abs() <= o.bounds.length * (1.0 + 1e-9));
    }
    let m = Model {
        a: w.anchors.clone(),
        b: w.attachments.clone(),
        rho: w.lengths.clone(),
    };
    let x = float_fk(&m, pose.position).expect("float FK of the witness");
    for k in 0..3 {
        assert!(
            (x[k] - w.position[k].mid()).abs() < 1e-7,
            "position {k}: float {} vs {:?}",
            x[k],
            w.position[k]
        );
        assert!((x[k] - pose.position[k]).abs() <= o.ball);
        assert!((x[3 + k] - w.rotation_offset[k].mid()).abs() < 1e-7);
    }
    let t = float_tensions(&robot, &m, &x).unwrap();
    let i = cc.iter().position(|&c| c == w.cable).unwrap();
    assert!(t[i] < 0.0, "float tension {}", t[i]);
    assert!(w.tensions[i].sup() < 0.0 && w.tensions[i].contains(t[i]));
}

fn key(r: &CcUncertain) -> Verdict {
    r.verdict
}

/// Renumbering the cables, translating the whole robot, and scaling the mass change nothing
/// but the numbering and the tensions' scale.
#[test]
fn invariances() {
    let (robot, pose, cc) = paper();
    let o = UncertainOptions::default();
    let r = uncertain(&robot, &pose, &cc, &o).unwrap();
    // renumbering: reverse the cables
    let order: Vec<usize> = (0..robot.num_cables()).rev().collect();
    let perm = robot.permuted(&order).unwrap();
    let m = robot.num_cables();
    let cc2: Vec<usize> = cc.iter().map(|&c| m + 1 - c).collect();
    let r2 = uncertain(&perm, &pose, &cc2, &o).unwrap();
    assert_eq!(key(&r), key(&r2));
    // translation by (0.5, -0.25, 0.3)
    let shift = [0.5, -0.25, 0.3];
    let anchors: Vec<[f64; 3]> = robot
        .cables()
        .iter()
        .map(|c| std::array::from_fn(|k| c.anchor[k] + shift[k]))
        .collect();
    let att: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.attachment).collect();
    let moved = Robot::from_arrays(
        &anchors,
        &att,
        robot.mass(),
        robot.center_of_mass(),
        robot.gravity(),
    )
    .unwrap();
    let p3 = Pose::new(std::array::from_fn(|k| pose.position[k] + shift[k])).unwrap();
    let r3 = uncertain(&moved, &p3, &cc, &o).unwrap();
    assert_eq!(key(&r), key(&r3));
    // mass x 7: the FK does not depend on the mass, the tensions scale
    let heavy = robot.with_mass(7.0 * robot.mass()).unwrap();
    let r4 = uncertain(&heavy, &pose, &cc, &o).unwrap();
    assert_eq!(key(&r), key(&r4));
    if let (Some(a), Some(b)) = (&r.tensions, &r4.tensions) {
        for k in 0..6 {
            let (lo, hi) = (7.0 * a[k].inf(), 7.0 * a[k].sup());
            assert!(
                b[k].inf() <= hi + 1e-9 && lo <= b[k].sup() + 1e-9,
                "cable {}: {:?} vs 7 x {:?}",
                cc[k],
                b[k],
                a[k]
            );
        }
    }
}

/// Along a short arc of the paper's circle where the CC is valid, the path verdict agrees
/// with the verdicts at its ends (robust on the path implies robust at every point).
#[test]
fn along_a_path() {
    let robot = common::example_robot();
    let cc = [3, 4, 5, 6, 7, 8];
    let path = Path::arc([0.0, 0.0, 2.0], 1.0, Plane::XY, 1.5, 1.6).unwrap();
    let o = UncertainOptions::default();
    let r = path_uncertain(&robot, &path, &Rotation::identity(), &cc, &o).unwrap();
    assert_ne!(r.verdict, Verdict::Undecided, "{:?}", r.reason);
    for t in [1.5f64, 1.6] {
        let p = Pose::new([t.cos(), t.sin(), 2.0]).unwrap();
        let v = uncertain(&robot, &p, &cc, &o).unwrap();
        if r.verdict == Verdict::Robust {
            assert_ne!(
                v.verdict,
                Verdict::NotRobust,
                "robust on the path but not at t = {t}"
            );
        }
    }
    if let Some(w) = &r.witness {
        let t = w.t.expect("a path witness has its parameter");
        assert!((1.5..=1.6).contains(&t));
    }
}

/// The direct cover of a path (issue 12): the arc t in [0, 0.3] of the paper's circle is
/// proven robust for every model, piece by piece, with where each lowest bound lies, and
/// the proven tension bounds hold at sampled points of the arc (pose verdicts, whose
/// enclosures must meet the path's); a segment through a not-robust pose gets a certified
/// witness on the path.
#[test]
fn direct_cover_of_a_path_and_a_witness_on_a_path() {
    let robot = common::example_robot();
    let cc = [3, 4, 5, 6, 7, 8];
    let path = Path::arc([1.0, 0.0, 2.0], 0.4, Plane::XY, 0.0, 0.3).unwrap();
    let o = UncertainOptions::along_path();
    let r = path_uncertain(&robot, &path, &Rotation::identity(), &cc, &o).unwrap();
    assert_eq!(r.verdict, Verdict::Robust, "{:?}", r.reason);
    assert!(r.every_model_enclosed && r.pieces > 0);
    let low = r.lowest_at.as_ref().expect("where the lowest bounds are");
    for l in low {
        assert!(l.len() == 1 && l[0].inf() >= 0.0 && l[0].sup() <= 0.3);
    }
    let tau = r.tensions.as_ref().unwrap();
    for t in [0.0f64, 0.1, 0.3] {
        let p = Pose::new([1.0 + 0.4 * t.cos(), 0.4 * t.sin(), 2.0]).unwrap();
        let v = uncertain(&robot, &p, &cc, &UncertainOptions::default()).unwrap();
        assert_eq!(v.verdict, Verdict::Robust);
        // every model at that point is covered by both enclosures: they meet
        for (a, b) in tau.iter().zip(v.tensions.as_ref().unwrap()) {
            assert!(!a.disjoint(*b), "path {a:?} and pose {b:?} at t = {t}");
        }
    }
    let seg = Path::segment([-0.43, 0.40, 1.994], [-0.40, 0.40, 1.994]).unwrap();
    let r = path_uncertain(&robot, &seg, &Rotation::identity(), &cc, &o).unwrap();
    assert_eq!(r.verdict, Verdict::NotRobust, "{:?}", r.reason);
    let w = r.witness.as_ref().unwrap();
    let t = w.t.expect("a path witness has its parameter");
    assert!((0.0..=0.03).contains(&t));
    let k = cc.iter().position(|&c| c == w.cable).unwrap();
    assert!(w.tensions[k].sup() < 0.0);
}

#[test]
fn bad_input_is_refused_with_the_quantity_named() {
    let (robot, pose, cc) = paper();
    let base = UncertainOptions::default();
    let cases: Vec<(UncertainOptions, &str)> = vec![
        (
            UncertainOptions {
                bounds: base.bounds.scaled(-1.0),
                ..base.clone()
            },
            "dA: ",
        ),
        (
            UncertainOptions {
                bounds: cablerank::criteria::Bounds {
                    length: f64::NAN,
                    ..base.bounds
                },
                ..base.clone()
            },
            "drho: ",
        ),
        (
            UncertainOptions {
                bounds: cablerank::criteria::Bounds {
                    length: 50.0,
                    ..base.bounds
                },
                ..base.clone()
            },
            "drho: ",
        ),
        (
            UncertainOptions {
                ball: 0.0,
                ..base.clone()
            },
            "ball: ",
        ),
        (
            UncertainOptions {
                ball_rotation: Some(-0.1),
                ..base.clone()
            },
            "ball_rotation: ",
        ),
        (
            UncertainOptions {
                slack_margin: f64::INFINITY,
                ..base.clone()
            },
            "slack_margin: ",
        ),
    ];
    for (o, name) in cases {
        let e = uncertain(&robot, &pose, &cc, &o).unwrap_err().to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
    let e = uncertain(&robot, &pose, &[1, 2, 3], &base)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("cc: "), "{e}");
    let e = uncertain(&robot, &Pose::new([30.0, 0.0, 2.0]).unwrap(), &cc, &base)
        .unwrap_err()
        .to_string();
    assert!(e.contains("outside the frame"), "{e}");
    // a path on which the CC is not valid everywhere
    let circle = Path::circle([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap();
    let e = path_uncertain(
        &robot,
        &circle,
        &Rotation::identity(),
        &[1, 2, 3, 4, 5, 6],
        &base,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not proven valid on the whole path"), "{e}");
}

/// The model with the 42 parameters `p` (7 per cable: anchor offset, attachment offset,
/// length error) applied to the nominal one.
fn perturbed(nom: &Model, p: &[f64]) -> Model {
    let mut m = nom.clone();
    for j in 0..6 {
        for k in 0..3 {
            m.a[j][k] += p[7 * j + k];
            m.b[j][k] += p[7 * j + 3 + k];
        }
        m.rho[j] += p[7 * j + 6];
    }
    m
}

/// An independent float estimate of the worst model for tension `i`: the gradient of the
/// tension in the 42 parameters by central differences (float FK and statics of this file),
/// every parameter at the end that lowers it, re-linearised twice at the corner. Returns the
/// pose and the tensions of the worst model found.
fn float_worst_case(
    robot: &Robot,
    nom: &Model,
    c0: [f64; 3],
    o: &UncertainOptions,
    i: usize,
) -> ([f64; 6], Vec<f64>) {
    let bound = |k: usize| match k % 7 {
        0..=2 => o.bounds.anchor,
        3..=5 => o.bounds.attachment,
        _ => o.bounds.length,
    };
    let eval = |p: &[f64]| -> Option<([f64; 6], Vec<f64>)> {
        let m = perturbed(nom, p);
        let x = float_fk(&m, c0)?;
        Some((x, float_tensions(robot, &m, &x)?))
    };
    let mut p = vec![0.0; 42];
    let mut best = eval(&p).unwrap();
    for _ in 0..3 {
        let h = 1e-6;
        let mut next = p.clone();
        for k in 0..42 {
            let (mut a, mut b) = (p.clone(), p.clone());
            a[k] += h;
            b[k] -= h;
            let g = eval(&a).unwrap().1[i] - eval(&b).unwrap().1[i];
            next[k] = if g > 0.0 { -bound(k) } else { bound(k) };
        }
        p = next;
        let r = eval(&p).unwrap();
        if r.1[i] < best.1[i] {
            best = r;
        }
    }
    best
}

/// The paper's case with tightening (issue 12): the certified enclosures hold every Monte
/// Carlo sample and the independent float worst case of each tension (over every model, its
/// real pose in the proven enclosure), and every lower bound is within 10% of that worst case.
#[test]
fn tightened_enclosures_are_bracketed_by_the_float_worst_case() {
    let (robot, pose, cc) = paper();
    let o = UncertainOptions::default();
    let plain = uncertain(&robot, &pose, &cc, &o).unwrap();
    let tight = uncertain(
        &robot,
        &pose,
        &cc,
        &UncertainOptions {
            tighten_boxes: 1000,
            ..o.clone()
        },
    )
    .unwrap();
    assert_eq!(tight.verdict, Verdict::Robust, "{:?}", tight.reason);
    // the monotonicity test (mono12) reaches the target in 19 enclosures (243 before it)
    assert!(tight.boxes <= 60, "{} boxes", tight.boxes);
    assert!(tight.every_model_enclosed);
    assert!(tight.pose_escape.is_none());
    let (a, b) = (plain.tensions.unwrap(), tight.tensions.clone().unwrap());
    let nom = nominal(&robot, &cc, pose.position);
    let (pos, rot) = (tight.position.unwrap(), tight.rotation_offset.unwrap());
    for k in 0..6 {
        assert!(
            b[k].inf() >= a[k].inf(),
            "cable {}: {:?} vs {:?}",
            cc[k],
            b[k],
            a[k]
        );
        let (x, t) = float_worst_case(&robot, &nom, pose.position, &o, k);
        for j in 0..3 {
            assert!(
                pos[j].inf() - 1e-9 <= x[j] && x[j] <= pos[j].sup() + 1e-9,
                "{x:?} {pos:?}"
            );
            assert!(
                rot[j].inf() - 1e-9 <= x[3 + j] && x[3 + j] <= rot[j].sup() + 1e-9,
                "{x:?} {rot:?}"
            );
        }
        for j in 0..6 {
            assert!(b[j].inf() <= t[j] + 1e-9 && t[j] <= b[j].sup() + 1e-9);
        }
        assert!(
            b[k].inf() >= 0.9 * t[k],
            "cable {}: lower bound {} not within 10% of the float worst case {}",
            cc[k],
            b[k].inf(),
            t[k]
        );
    }
    let samples = monte_carlo(&robot, &cc, pose.position, &o, tight.ball_rotation, 200, 3);
    assert!(samples.len() > 150, "{} samples", samples.len());
    for t in samples {
        for k in 0..6 {
            assert!(b[k].inf() <= t[k] + 1e-9 && t[k] <= b[k].sup() + 1e-9);
        }
    }
}

/// The witness of a limit, re-checked by the independent float FK: within the bounds, and
/// the float tension of its cable on the side `below` (of the limit `limit`).
fn recheck_limit_witness(
    robot: &Robot,
    pose: &Pose,
    cc: &[usize],
    r: &CcUncertain,
    limit: f64,
    below: bool,
    o: &UncertainOptions,
) {
    assert_eq!(r.verdict, Verdict::NotRobust, "{:?}", r.reason);
    let w = r.witness.clone().unwrap();
    let nom = nominal(robot, cc, pose.position);
    for j in 0..6 {
        assert!((w.lengths[j] - nom.rho[j]).abs() <= o.bounds.length * (1.0 + 1e-9));
        for k in 0..3 {
            assert!((w.anchors[j][k] - nom.a[j][k]).abs() <= o.bounds.anchor * (1.0 + 1e-12));
        }
    }
    let m = Model {
        a: w.anchors.clone(),
        b: w.attachments.clone(),
        rho: w.lengths.clone(),
    };
    let x = float_fk(&m, pose.position).expect("float FK of the witness");
    let t = float_tensions(robot, &m, &x).unwrap();
    let i = cc.iter().position(|&c| c == w.cable).unwrap();
    assert!(w.tensions[i].contains(t[i]) || (w.tensions[i].mid() - t[i]).abs() < 1e-9);
    if below {
        assert!(
            t[i] < limit && w.tensions[i].sup() < limit,
            "{} vs {limit}",
            t[i]
        );
    } else {
        assert!(
            t[i] > limit && w.tensions[i].inf() > limit,
            "{} vs {limit}",
            t[i]
        );
    }
}

/// Tension limits in criterion 3 (SPEC section 1: "tension positive" means "within the
/// limits"), with limits built from the unlimited answer and Monte Carlo, not constants:
/// limits just outside every enclosure leave the CC robust with the same enclosures; a
/// minimum above the lowest sampled tension of a cable, or a maximum below the highest, make
/// it not robust with a witness that an independent float FK confirms; a robust verdict never
/// meets a sample outside the limits.
#[test]
fn tension_limits_against_monte_carlo_and_an_independent_fk() {
    let (robot, pose, cc) = paper();
    let o = UncertainOptions::default();
    let free = uncertain(&robot, &pose, &cc, &o).unwrap();
    assert_eq!(free.verdict, Verdict::Robust);
    let tau = free.tensions.clone().unwrap();
    let wide = UncertainOptions {
        ball: free.ball,
        ..o.clone()
    };
    let samples = monte_carlo(
        &robot,
        &cc,
        pose.position,
        &wide,
        free.ball_rotation,
        300,
        21,
    );
    assert!(samples.len() > 200, "samples: {}", samples.len());
    // (a) just outside every enclosure
    let loose: Vec<(usize, f64, f64)> = (0..6)
        .map(|k| (cc[k], 0.99 * tau[k].inf(), 1.01 * tau[k].sup()))
        .collect();
    let r = uncertain(&common::with_cable_limits(&robot, &loose), &pose, &cc, &o).unwrap();
    assert_eq!(r.verdict, Verdict::Robust, "{:?}", r.reason);
    assert_eq!(r.tensions.as_ref().unwrap(), &tau);
    // (b) a minimum above the lowest sampled tension of the weakest cable
    let low = |k: usize| samples.iter().map(|t| t[k]).fold(f64::INFINITY, f64::min);
    let high = |k: usize| samples.iter().map(|t| t[k]).fold(0.0, f64::max);
    let weakest = (0..6).min_by(|&a, &b| low(a).total_cmp(&low(b))).unwrap();
    let min = low(weakest) + 1e-3;
    let r = uncertain(
        &common::with_cable_limits(&robot, &[(cc[weakest], min, f64::INFINITY)]),
        &pose,
        &cc,
        &o,
    )
    .unwrap();
    recheck_limit_witness(&robot, &pose, &cc, &r, min, true, &o);
    // (c) a maximum below the highest sampled tension of the strongest cable
    let strongest = (0..6).max_by(|&a, &b| high(a).total_cmp(&high(b))).unwrap();
    let max = high(strongest) - 1e-3;
    let r = uncertain(
        &common::with_cable_limits(&robot, &[(cc[strongest], 0.0, max)]),
        &pose,
        &cc,
        &o,
    )
    .unwrap();
    recheck_limit_witness(&robot, &pose, &cc, &r, max, false, &o);
    // (d) limits between the enclosure and the samples, on every cable: never robust when a
    // sample breaks them
    for k in 0..6 {
        let min = 0.5 * (tau[k].inf() + low(k));
        let max = 0.5 * (tau[k].sup() + high(k));
        let r = uncertain(
            &common::with_cable_limits(&robot, &[(cc[k], min, max)]),
            &pose,
            &cc,
            &o,
        )
        .unwrap();
        let broken = samples.iter().any(|t| t[k] < min || t[k] > max);
        if broken {
            assert_ne!(r.verdict, Verdict::Robust, "cable {}", cc[k]);
        }
        if r.verdict == Verdict::Robust {
            let t = &r.tensions.as_ref().unwrap()[k];
            assert!(t.inf() >= min && t.sup() <= max);
        }
    }
}

/// Criterion 3 with limits on random robots (8 cables, random poses, the valid CC of the
/// nominal model with the largest lowest tension; bounds 1 mm, 0.3 mm, 1 mm: with 3 mm, 1 mm,
/// 3 mm most of these cases are undecided within 400 boxes, measured): Monte Carlo over the
/// bounds against the verdict. A minimum between the
/// lowest sampled tension and the nominal one makes some sampled model break it, so the CC
/// is never robust; when it is not robust by a limit, the witness's tension is confirmed by
/// the independent float FK; limits just outside the unlimited enclosures keep it robust.
#[test]
fn random_robots_with_limits_against_monte_carlo() {
    use rand::SeedableRng;
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let o = UncertainOptions {
        bounds: cablerank::criteria::Bounds {
            anchor: 0.001,
            attachment: 0.0003,
            length: 0.001,
        },
        max_boxes: 400,
        ..UncertainOptions::default()
    };
    let mut cases = 0;
    for _ in 0..40 {
        if cases == 3 {
            break;
        }
        let robot = common::random_robot(&mut rng, 8);
        let c0 = common::random_position(&mut rng);
        let Ok(pose) = Pose::new(c0) else { continue };
        let Ok(all) = cablerank::configurations(&robot, &pose) else {
            continue;
        };
        // the valid CC whose lowest nominal tension, relative to the weight, is the largest
        let weight = robot.mass() * robot.gravity();
        let lowest = |c: &cablerank::statics::CcTensions| {
            c.tensions.as_ref().map_or(0.0, |t| {
                t.iter().map(|x| x.inf()).fold(f64::INFINITY, f64::min) / weight
            })
        };
        let Some(cc) = all
            .iter()
            .filter(|c| c.status == cablerank::Status::Valid && lowest(c) > 0.05)
            .max_by(|a, b| lowest(a).total_cmp(&lowest(b)))
            .map(|c| c.cables.clone())
        else {
            continue;
        };
        let Ok(free) = uncertain(&robot, &pose, &cc, &o) else {
            continue;
        };
        if free.verdict != Verdict::Robust {
            continue;
        }
        let tau = free.tensions.clone().unwrap();
        let wide = UncertainOptions {
            ball: free.ball,
            ..o.clone()
        };
        let samples = monte_carlo(&robot, &cc, c0, &wide, free.ball_rotation, 150, 5);
        if samples.len() < 100 {
            continue;
        }
        cases += 1;
        assert_enclosed(&tau, &samples, &cc);
        // just outside the enclosures: robust, the same enclosures
        let loose: Vec<(usize, f64, f64)> = (0..6)
            .map(|k| (cc[k], 0.99 * tau[k].inf(), 1.01 * tau[k].sup()))
            .collect();
        let r = uncertain(&common::with_cable_limits(&robot, &loose), &pose, &cc, &o).unwrap();
        assert_eq!(
            r.verdict,
            Verdict::Robust,
            "{cc:?} at {c0:?}: {:?}",
            r.reason
        );
        // the weakest cable's minimum between its lowest sample and its nominal tension
        let nominal = cablerank::statics::tensions(&robot, &pose, &cc)
            .unwrap()
            .tensions
            .unwrap();
        let low = |k: usize| samples.iter().map(|t| t[k]).fold(f64::INFINITY, f64::min);
        let k = (0..6).min_by(|&a, &b| low(a).total_cmp(&low(b))).unwrap();
        let min = 0.5 * (low(k) + nominal[k].inf());
        let r = uncertain(
            &common::with_cable_limits(&robot, &[(cc[k], min, f64::INFINITY)]),
            &pose,
            &cc,
            &o,
        )
        .unwrap();
        assert_ne!(
            r.verdict,
            Verdict::Robust,
            "{cc:?} at {c0:?}: a sample breaks the minimum"
        );
        if r.verdict == Verdict::NotRobust {
            recheck_limit_witness(&robot, &pose, &cc, &r, min, true, &o);
        }
    }
    assert_eq!(cases, 3, "too few random cases decided");
}
