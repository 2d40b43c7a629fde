//! Criterion 2 (sub-CC forward kinematics, SPEC section 4): the paper's case, constructed
//! cases with genuine sub-CC solutions (each re-checked independently), random cases
//! cross-checked against a floating-point multi-start solver, bad input.
//!
//! Run with `--nocapture` to see the outcomes.

mod common;

use cablerank::criteria::{
    safe_radius, subcc, subcc_all, CcSubcc, SubccEngine, SubccOptions, SubccSolution, SubsetAnswer,
    SubsetResult, Verdict,
};
use cablerank::interval::{iv, pt, Interval};
use cablerank::{configurations, Pose, Robot, Status};
use common::subcc_float::FloatProblem;
use rand::{Rng, SeedableRng};

const ID: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// The paper's robot with its centre of mass moved to `com` (platform frame).
fn with_com(robot: &Robot, com: [f64; 3]) -> Robot {
    let an: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.anchor).collect();
    let at: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.attachment).collect();
    Robot::from_arrays(&an, &at, robot.mass(), com, robot.gravity()).unwrap()
}

/// The paper's robot with its centre of mass 2 m above C.
fn top_heavy() -> Robot {
    with_com(&common::example_robot(), [0.0, 0.0, 2.0])
}

/// [`top_heavy`] at (1, 0, 2) with the CC [3, 4, 5, 6, 7, 8] (unsafe for the default region).
fn top_heavy_at_1_0_2() -> (Robot, Pose, [usize; 6]) {
    let pose = Pose::new([1.0, 0.0, 2.0]).unwrap();
    (top_heavy(), pose, [3, 4, 5, 6, 7, 8])
}

/// The subsets of `S` with a certified solution.
fn with_solutions(c: &CcSubcc) -> Vec<&SubsetAnswer> {
    c.subsets
        .iter()
        .filter(|s| s.result == SubsetResult::Solution)
        .collect()
}

/// Independent interval re-check of a reported solution at its box: the rotation is
/// rebuilt from the rotation vector `2 atan|g| g/|g|` by Rodrigues' formula (sin, cos; not
/// the CGR formula of the core), lengths from the anchors and attachments, equilibrium
/// with unit vectors and the tensions reported. Returns the widest residual.
fn recheck(
    robot: &Robot,
    pose: &Pose,
    cc: &CcSubcc,
    kept: &[usize],
    s: &SubccSolution,
    opts: &SubccOptions,
) -> f64 {
    let (radius, max_rot) = (opts.radius, opts.max_rotation);
    let g = s.cgr;
    let gn = (g[0].sqr() + g[1].sqr() + g[2].sqr()).sqrt();
    let th = pt(2.0) * gn.atan();
    assert!(th.sup() <= max_rot, "angle {th:?} > {max_rot}");
    assert!(
        s.distance.sup() <= radius,
        "distance {:?} > {radius}",
        s.distance
    );
    // axis * sin(th), (1 - cos th): with k = g/|g|, R = I + sin th [k]x + (1 - cos th) [k]x^2
    let r0 = pose.rotation.matrix();
    let rot = |v: [Interval; 3]| -> [Interval; 3] {
        if gn.sup() == 0.0 {
            return v;
        }
        let k = [g[0] / gn, g[1] / gn, g[2] / gn];
        let kv = [
            k[1] * v[2] - k[2] * v[1],
            k[2] * v[0] - k[0] * v[2],
            k[0] * v[1] - k[1] * v[0],
        ];
        let kkv = [
            k[1] * kv[2] - k[2] * kv[1],
            k[2] * kv[0] - k[0] * kv[2],
            k[0] * kv[1] - k[1] * kv[0],
        ];
        [0, 1, 2].map(|i| v[i] + th.sin() * kv[i] + (pt(1.0) - th.cos()) * kkv[i])
    };
    let mut worst: f64 = 0.0;
    let mut force = [pt(0.0), pt(0.0), -(pt(robot.mass()) * pt(robot.gravity()))];
    let weight = force[2];
    let gc = robot.center_of_mass();
    let rg0 = [0, 1, 2].map(|i| r0[i][0] * pt(gc[0]) + r0[i][1] * pt(gc[1]) + r0[i][2] * pt(gc[2]));
    let rg = rot(rg0);
    // moment of gravity about C: rg x (0, 0, -w)
    let mut moment = [rg[1] * weight, -(rg[0] * weight), pt(0.0)];
    let mut ti = 0;
    for (k, &j) in cc.cables.iter().enumerate() {
        let cab = &robot.cables()[j - 1];
        let rb0 = [0, 1, 2].map(|i| {
            r0[i][0] * pt(cab.attachment[0])
                + r0[i][1] * pt(cab.attachment[1])
                + r0[i][2] * pt(cab.attachment[2])
        });
        let q = rot(rb0);
        let p = [0, 1, 2].map(|i| s.position[i] + q[i] - pt(cab.anchor[i]));
        let len = (p[0].sqr() + p[1].sqr() + p[2].sqr()).sqrt();
        let rho = cc.lengths[k];
        if kept.contains(&j) {
            let res = len - rho;
            assert!(
                res.contains(0.0),
                "cable {j}: length {len:?} vs rho {rho:?}"
            );
            worst = worst.max(res.wid());
            let tau = s.tensions[ti];
            ti += 1;
            assert!(tau.inf() >= 0.0, "cable {j}: tension {tau:?}");
            let u = [p[0] / len, p[1] / len, p[2] / len];
            let m = [
                q[1] * u[2] - q[2] * u[1],
                q[2] * u[0] - q[0] * u[2],
                q[0] * u[1] - q[1] * u[0],
            ];
            for i in 0..3 {
                force[i] -= tau * u[i];
                moment[i] -= tau * m[i];
            }
        } else {
            assert!(
                len.sup() <= rho.inf(),
                "cable {j} not proven slack: {len:?} > {rho:?}"
            );
        }
    }
    // force holds -(W tau - F): must contain 0
    for i in 0..3 {
        assert!(
            force[i].contains(0.0) && moment[i].contains(0.0),
            "equilibrium residual {force:?} {moment:?}"
        );
        worst = worst.max(force[i].wid()).max(moment[i].wid());
    }
    worst
}

/// CGR vector of a rotation vector.
fn cgr_of(w: [f64; 3]) -> [f64; 3] {
    let th = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
    if th == 0.0 {
        return [0.0; 3];
    }
    let f = (th / 2.0).tan() / th;
    [w[0] * f, w[1] * f, w[2] * f]
}

/// Every float solution of every subset, feasible with margin well inside the region, lies
/// (to 1e-6) in a reported certified solution box; a `NoSolution` next to one is a bug.
fn cross_check(
    robot: &Robot,
    pose: &Pose,
    cc: &CcSubcc,
    radius: f64,
    max_rot: f64,
    starts: usize,
    seed: u64,
) -> usize {
    let mut found = 0;
    for s in &cc.subsets {
        let fp = FloatProblem::new(
            robot,
            pose.position,
            pose.rotation.matrix_f64(),
            &cc.cables,
            &s.cables,
        );
        for z in fp.multistart(radius, max_rot, starts, seed) {
            if !fp.feasible(&z, radius, max_rot, 0.9, 1e-6) {
                continue;
            }
            found += 1;
            assert_ne!(
                s.result,
                SubsetResult::NoSolution,
                "float solution {z:?} of subset {:?} but NoSolution certified",
                s.cables
            );
            if s.result == SubsetResult::Undecided {
                continue;
            }
            let g = cgr_of([z[3], z[4], z[5]]);
            let pt6 = [z[0], z[1], z[2], g[0], g[1], g[2]];
            let near = s.solutions.iter().any(|sol| {
                (0..6).all(|i| {
                    let x = sol.cell.0[i];
                    pt6[i] >= x.inf() - 1e-6 && pt6[i] <= x.sup() + 1e-6
                })
            });
            assert!(
                near,
                "float solution {z:?} of subset {:?} is in no reported box",
                s.cables
            );
        }
    }
    found
}

fn print_cc(c: &CcSubcc) {
    let cables_with = |result: SubsetResult| -> Vec<Vec<usize>> {
        let with = c.subsets.iter().filter(|s| s.result == result);
        with.map(|s| s.cables.clone()).collect()
    };
    let (undecided, solutions) = (
        cables_with(SubsetResult::Undecided),
        cables_with(SubsetResult::Solution),
    );
    println!(
        "  CC {:?}: {} ({:.3} s; prune {} boxes, {} left; solver {} boxes){}{}",
        c.cables,
        c.verdict.as_str(),
        c.seconds,
        c.prune_boxes,
        c.prune_left,
        c.subsets.iter().map(|s| s.boxes).sum::<usize>(),
        if solutions.is_empty() {
            String::new()
        } else {
            format!("; solutions for {solutions:?}")
        },
        if undecided.is_empty() {
            String::new()
        } else {
            format!("; undecided {undecided:?}")
        },
    );
}

#[test]
fn paper_case_both_poses_every_valid_cc() {
    let robot = common::example_robot();
    let opts = SubccOptions::default();
    for p in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let pose = Pose::new(p).unwrap();
        let r = subcc_all(&robot, &pose, &opts).unwrap();
        println!(
            "paper robot at {pose}, radius {} m, rotation {} rad:",
            r.radius, r.max_rotation
        );
        let valid = configurations(&robot, &pose)
            .unwrap()
            .into_iter()
            .filter(|c| c.status == Status::Valid)
            .count();
        assert_eq!(r.configurations.len(), valid);
        for c in &r.configurations {
            print_cc(c);
            assert_eq!(c.subsets.len(), 62);
            // The computation decides; this records what it decided (every CC safe).
            assert_eq!(c.verdict, Verdict::Safe, "{:?}", c.cables);
            let n = cross_check(&robot, &pose, c, opts.radius, opts.max_rotation, 20, 3);
            assert_eq!(n, 0);
        }
    }
}

#[test]
fn near_a_zero_tension_boundary_the_five_cable_equilibrium_is_not_a_solution() {
    // At (1,0,2) CC [1,4,5,6,7,8] has tension 0.98 N on cable 6; the 5-cable equilibrium
    // without cable 6 lies inside the region (|d| = 0.0156 m, 0.079 rad) but needs cable 6
    // longer than its length: the subset is certified NoSolution.
    let robot = common::example_robot();
    let pose = Pose::new([1.0, 0.0, 2.0]).unwrap();
    let cc = [1, 4, 5, 6, 7, 8];
    let fp = FloatProblem::new(&robot, pose.position, ID, &cc, &[1, 4, 5, 7, 8]);
    let zeros = fp.multistart(0.03, 0.1, 200, 1);
    let inside: Vec<_> = zeros
        .iter()
        .filter(|z| {
            (z[0] * z[0] + z[1] * z[1] + z[2] * z[2]).sqrt() < 0.03
                && (z[3] * z[3] + z[4] * z[4] + z[5] * z[5]).sqrt() < 0.1
        })
        .collect();
    assert!(
        !inside.is_empty(),
        "the float solver should find the 5-cable equilibrium"
    );
    for z in &inside {
        let (p, _) = fp.vectors([z[0], z[1], z[2]], [z[3], z[4], z[5]]);
        let l6 = (p[3][0].powi(2) + p[3][1].powi(2) + p[3][2].powi(2)).sqrt();
        assert!(l6 > fp.rho[3] + 0.01, "cable 6 is longer than rho there");
    }
    let r = subcc(&robot, &pose, &cc, &SubccOptions::default()).unwrap();
    let s = r
        .subsets
        .iter()
        .find(|s| s.cables == vec![1, 4, 5, 7, 8])
        .unwrap();
    assert_eq!(s.result, SubsetResult::NoSolution);
    assert_eq!(r.verdict, Verdict::Safe);
}

#[test]
fn top_heavy_platform_has_a_certified_five_cable_solution_in_the_default_region() {
    // The paper's robot with the centre of mass 2 m above C: at (1,0,2) the 5-cable
    // equilibrium of [3,4,5,7,8] (an unstable one) lies where cable 6 is slack, 0.016 m and
    // 0.073 rad away: CC [3,4,5,6,7,8] is unsafe for the default region.
    let (robot, pose, cc) = top_heavy_at_1_0_2();
    let opts = SubccOptions::default();
    let r = subcc(&robot, &pose, &cc, &opts).unwrap();
    print_cc(&r);
    assert_eq!(r.verdict, Verdict::Unsafe);
    let with_sol: Vec<_> = with_solutions(&r);
    assert_eq!(with_sol.len(), 1);
    assert_eq!(with_sol[0].cables, vec![3, 4, 5, 7, 8]);
    assert_eq!(with_sol[0].solutions.len(), 1);
    for s in &with_sol[0].solutions {
        let w = recheck(&robot, &pose, &r, &with_sol[0].cables, s, &opts);
        println!(
            "    solution at {:?}, angle {:?} rad, tensions {:?} N; residual width {w:e}",
            s.position.map(|x| x.mid()),
            s.angle.mid(),
            s.tensions.iter().map(|x| x.mid()).collect::<Vec<_>>()
        );
        assert!(w < 1e-8);
        assert!((s.distance.mid() - 0.0162).abs() < 1e-3 && (s.angle.mid() - 0.0728).abs() < 1e-3);
        assert!(s.tensions.iter().all(|t| t.inf() > 0.0));
    }
    // every other subset is certified empty, and the float solver agrees
    assert!(r
        .subsets
        .iter()
        .all(|s| s.result != SubsetResult::Undecided));
    assert!(cross_check(&robot, &pose, &r, opts.radius, opts.max_rotation, 30, 5) >= 1);
    // a smaller region excludes it: safe
    let small = subcc(
        &robot,
        &pose,
        &cc,
        &SubccOptions {
            radius: 0.01,
            ..opts
        },
    )
    .unwrap();
    assert_eq!(small.verdict, Verdict::Safe);
}

#[test]
fn top_heavy_platform_four_and_five_cable_solutions_in_a_larger_region() {
    let robot = top_heavy();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let cc = [1, 3, 4, 5, 6, 8];
    let opts = SubccOptions {
        radius: 0.08,
        max_rotation: 0.24,
        ..Default::default()
    };
    let r = subcc(&robot, &pose, &cc, &opts).unwrap();
    print_cc(&r);
    assert_eq!(r.verdict, Verdict::Unsafe);
    let mut n = 0;
    for s in with_solutions(&r) {
        for sol in &s.solutions {
            n += 1;
            let w = recheck(&robot, &pose, &r, &s.cables, sol, &opts);
            assert!(w < 1e-8);
        }
    }
    assert!(r
        .subsets
        .iter()
        .any(|s| s.cables == vec![1, 4, 5, 8] && s.result == SubsetResult::Solution));
    assert!(n >= 3, "{n}");
    cross_check(&robot, &pose, &r, opts.radius, opts.max_rotation, 30, 11);
}

#[test]
fn safe_radius_encloses_the_nearest_solution() {
    let (robot, pose, cc) = top_heavy_at_1_0_2();
    let sr = safe_radius(&robot, &pose, &cc, &SubccOptions::default(), 0.03, 1e-3).unwrap();
    println!(
        "  safe radius of {cc:?}: [{}, {:?}] in {} runs",
        sr.lo, sr.hi, sr.runs
    );
    assert!(sr.certified, "{sr:?}");
    let hi = sr.hi.unwrap();
    assert!(sr.lo <= 0.0162 && 0.0162 <= hi + 1e-6 && hi - sr.lo <= 1e-3);
    // the paper's CC is safe up to the cap
    let paper = common::example_robot();
    let sr = safe_radius(
        &paper,
        &Pose::new([0.0, 1.0, 2.0]).unwrap(),
        &[3, 4, 5, 6, 7, 8],
        &SubccOptions::default(),
        0.05,
        1e-3,
    )
    .unwrap();
    assert!(sr.certified && sr.lo == 0.05 && sr.hi.is_none(), "{sr:?}");
}

/// A random 8-cable robot (half of them top-heavy, to make sub-CC solutions likely), a
/// random pose and the first CC valid there, if any.
fn random_case(rng: &mut rand_chacha::ChaCha8Rng) -> Option<(Robot, Pose, Vec<usize>)> {
    let mut robot = common::random_robot(rng, 8);
    if rng.gen_bool(0.5) {
        robot = with_com(&robot, [0.0, 0.0, rng.gen_range(1.0..2.5)]);
    }
    let pose = Pose::new(common::random_position(rng)).ok()?;
    let all = configurations(&robot, &pose).ok()?;
    let cc = all.into_iter().find(|c| c.status == Status::Valid)?;
    Some((robot, pose, cc.cables))
}

#[test]
fn random_robots_cross_checked_against_float_multistart() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2026);
    let mut cases = 0;
    let mut float_solutions = 0;
    let mut tries = 0;
    while cases < 4 && tries < 200 {
        tries += 1;
        let Some((robot, pose, cc)) = random_case(&mut rng) else {
            continue;
        };
        let opts = SubccOptions {
            radius: 0.05,
            max_rotation: 0.15,
            max_boxes: 5_000,
            ..Default::default()
        };
        let r = subcc(&robot, &pose, &cc, &opts).unwrap();
        print_cc(&r);
        for s in r
            .subsets
            .iter()
            .flat_map(|s| s.solutions.iter().map(move |x| (s, x)))
        {
            recheck(&robot, &pose, &r, &s.0.cables, s.1, &opts);
        }
        float_solutions += cross_check(
            &robot,
            &pose,
            &r,
            opts.radius,
            opts.max_rotation,
            12,
            tries as u64,
        );
        cases += 1;
    }
    println!("  {cases} random cases, {float_solutions} float solutions well inside the regions");
    assert_eq!(cases, 4);
}

#[test]
fn bad_input_gives_clear_errors() {
    let robot = common::example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let e = subcc(&robot, &pose, &[1, 2, 3, 4, 5, 7], &SubccOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "invalid_configuration");
    assert!(e.to_string().contains("valid at the pose"), "{e}");
    let e = subcc(&robot, &pose, &[1, 2, 3], &SubccOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "invalid_configuration");
    let cc = [3, 4, 5, 6, 7, 8];
    let bad_radius = SubccOptions {
        radius: -1.0,
        ..Default::default()
    };
    let bad_rotation = SubccOptions {
        max_rotation: f64::NAN,
        ..Default::default()
    };
    for (opts, name) in [(bad_radius, "radius:"), (bad_rotation, "max_rotation:")] {
        let e = subcc(&robot, &pose, &cc, &opts).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
    let e = safe_radius(
        &robot,
        &pose,
        &[3, 4, 5, 6, 7, 8],
        &SubccOptions::default(),
        0.0,
        1e-3,
    )
    .unwrap_err();
    assert_eq!(e.kind(), "invalid_argument");
    let _ = iv(0.0, 1.0);
}

#[test]
fn a_rotated_nominal_pose_composes_the_rotations_right() {
    // The top-heavy case with the nominal orientation rotated by a few degrees: R' = R(g) R.
    // Every certified solution is re-checked with the nominal rotation, and the float solver
    // (which rotates R B_j by Rodrigues' formula) agrees.
    let robot = top_heavy();
    let pose = Pose::with_rotation(
        [1.0, 0.0, 2.0],
        cablerank::Rotation::from_rpy_deg([1.0, -0.5, 2.0]).unwrap(),
    )
    .unwrap();
    let t = cablerank::statics::tensions(&robot, &pose, &[3, 4, 5, 6, 7, 8]).unwrap();
    assert_eq!(t.status, Status::Valid);
    let opts = SubccOptions::default();
    let r = subcc(&robot, &pose, &[3, 4, 5, 6, 7, 8], &opts).unwrap();
    print_cc(&r);
    for s in &r.subsets {
        for sol in &s.solutions {
            assert!(recheck(&robot, &pose, &r, &s.cables, sol, &opts) < 1e-8);
        }
    }
    cross_check(&robot, &pose, &r, opts.radius, opts.max_rotation, 30, 17);
}

/// Tension limits (SPEC section 1) in criterion 2: the 5-cable equilibrium of the top-heavy
/// platform is a sub-CC only while its tensions are within the limits. Limits loose around
/// it keep it (same subset, the boxes meet); a cable's minimum above its tension there, or a
/// maximum below it (each still admitting the nominal CC's tension of that cable), removes it.
/// The limits come from the unlimited answer and the nominal statics, not from constants.
#[test]
fn tension_limits_keep_or_remove_the_five_cable_solution() {
    let (robot, pose, cc) = top_heavy_at_1_0_2();
    let opts = SubccOptions::default();
    let free = subcc(&robot, &pose, &cc, &opts).unwrap();
    let with_sol = with_solutions(&free);
    assert_eq!(with_sol.len(), 1);
    let (kept, sol) = (&with_sol[0].cables, &with_sol[0].solutions[0]);
    let nominal = cablerank::statics::tensions(&robot, &pose, &cc)
        .unwrap()
        .tensions
        .unwrap();
    // cable j's limits replaced (the others unlimited)
    let limited = |j: usize, min: f64, max: f64| {
        let r = common::with_cable_limits(&robot, &[(j, min, max)]);
        subcc(&r, &pose, &cc, &opts).unwrap()
    };
    let mut removed = 0;
    for (i, &j) in kept.iter().enumerate() {
        let t = sol.tensions[i];
        let n = nominal[cc.iter().position(|&c| c == j).unwrap()];
        println!(
            "cable {j}: {} N in the solution, {} N in the nominal CC",
            t.mid(),
            n.mid()
        );
        // loose limits around both (on the first cable): the same solution
        if i == 0 {
            let loose = limited(j, 0.5 * t.inf().min(n.inf()), 2.0 * t.sup().max(n.sup()));
            let again = with_solutions(&loose);
            assert_eq!(again.len(), 1, "cable {j}: {loose:?}");
            assert_eq!(&again[0].cables, kept);
            let s = &again[0].solutions[0];
            assert!((0..6).all(|k| !s.cell.0[k].intersection(sol.cell.0[k]).is_empty()));
        }
        // a limit between the two tensions removes the solution, keeps the CC valid
        let between = if t.sup() < n.inf() {
            Some(limited(j, 0.5 * (t.sup() + n.inf()), f64::INFINITY))
        } else if t.inf() > n.sup() {
            Some(limited(j, 0.0, 0.5 * (t.inf() + n.sup())))
        } else {
            None
        };
        if let Some(r) = between {
            assert!(with_solutions(&r).is_empty(), "cable {j}: {r:?}");
            assert_ne!(r.verdict, Verdict::Unsafe);
            removed += 1;
            if removed == 2 {
                break;
            }
        }
    }
    assert!(
        removed >= 2,
        "the construction needs cables whose tensions differ"
    );
}

/// The two engines ([`SubccEngine`]) share no search code: the forward kinematics' search
/// and the direct one. On the paper's poses, the top-heavy cases (with sub-CC solutions),
/// a case with tension limits and random robots, no subset is proven to have a solution
/// by one and proven to have none by the other, and where one lists every solution of a
/// subset, each solution of the other lies in one of its boxes (both hold the same unique
/// solution).
#[test]
fn the_fk_and_direct_engines_agree() {
    let paper = common::example_robot();
    let (heavy, heavy_pose, heavy_cc) = top_heavy_at_1_0_2();
    let mut cases: Vec<(Robot, Pose, Vec<usize>, SubccOptions)> = vec![];
    for p in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let pose = Pose::new(p).unwrap();
        for c in configurations(&paper, &pose).unwrap() {
            if c.status == Status::Valid {
                cases.push((paper.clone(), pose, c.cables, SubccOptions::default()));
            }
        }
    }
    cases.push((
        heavy.clone(),
        heavy_pose,
        heavy_cc.to_vec(),
        SubccOptions::default(),
    ));
    let limited = common::with_cable_limits(&heavy, &[(3, 0.01, 1e4), (7, 0.01, 1e4)]);
    cases.push((
        limited,
        heavy_pose,
        heavy_cc.to_vec(),
        SubccOptions::default(),
    ));
    let larger = SubccOptions {
        radius: 0.08,
        max_rotation: 0.24,
        ..Default::default()
    };
    cases.push((
        heavy.clone(),
        Pose::new([0.0, 1.0, 2.0]).unwrap(),
        vec![1, 3, 4, 5, 6, 8],
        larger,
    ));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(77);
    let mut random = 0;
    while random < 3 {
        let Some((robot, pose, cc)) = random_case(&mut rng) else {
            continue;
        };
        let opts = SubccOptions {
            radius: 0.05,
            max_rotation: 0.15,
            max_boxes: 50_000,
            ..Default::default()
        };
        cases.push((robot, pose, cc, opts));
        random += 1;
    }
    let meets = |a: &SubccSolution, b: &SubccSolution| {
        (0..3).all(|k| !a.position[k].intersection(b.position[k]).is_empty())
            && (0..3).all(|k| !a.cgr[k].intersection(b.cgr[k]).is_empty())
    };
    let (mut decided, mut compared) = (0, 0);
    for (robot, pose, cc, opts) in &cases {
        let a = subcc(robot, pose, cc, opts).unwrap();
        // The direct engine's budget is per subset: a smaller one keeps the test short (a
        // subset it leaves undecided is compared with nothing).
        let direct = SubccOptions {
            engine: SubccEngine::Direct,
            max_boxes: opts.max_boxes.min(3_000),
            ..*opts
        };
        let b = subcc(robot, pose, cc, &direct).unwrap();
        println!(
            "  {cc:?} at {:?}: fk {} ({:.3} s), direct {} ({:.3} s)",
            pose.position,
            a.verdict.as_str(),
            a.seconds,
            b.verdict.as_str(),
            b.seconds
        );
        let contradict = |x: Verdict, y: Verdict| {
            matches!(
                (x, y),
                (Verdict::Safe, Verdict::Unsafe) | (Verdict::Unsafe, Verdict::Safe)
            )
        };
        assert!(!contradict(a.verdict, b.verdict), "{cc:?} at {pose:?}");
        for (sa, sb) in a.subsets.iter().zip(&b.subsets) {
            assert_eq!(sa.cables, sb.cables);
            let proven = |x: SubsetResult, y: SubsetResult| {
                matches!(
                    (x, y),
                    (SubsetResult::Solution, SubsetResult::NoSolution)
                        | (SubsetResult::NoSolution, SubsetResult::Solution)
                )
            };
            assert!(
                !proven(sa.result, sb.result),
                "{cc:?}, subset {:?}",
                sa.cables
            );
            if sa.result != SubsetResult::Undecided && sb.result != SubsetResult::Undecided {
                decided += 1;
            }
            for (x, y) in [(sa, sb), (sb, sa)] {
                if y.undecided.is_empty() {
                    for s in &x.solutions {
                        assert!(
                            y.solutions.iter().any(|t| meets(s, t)),
                            "{cc:?}, subset {:?}: a solution of one engine is in no box of the other",
                            sa.cables
                        );
                        compared += 1;
                    }
                }
            }
        }
    }
    println!(
        "  {} cases, {decided} subsets decided by both, {compared} solutions compared",
        cases.len()
    );
    assert!(
        a_default_is_fk() && compared >= 4 && decided >= 62 * 8,
        "{compared} {decided}"
    );
}

fn a_default_is_fk() -> bool {
    SubccOptions::default().engine == SubccEngine::Fk
}
