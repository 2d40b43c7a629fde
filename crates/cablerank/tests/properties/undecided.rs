//! Undecided cases constructed exactly (a zero tension, a singular wrench matrix, poses on
//! a zero set): the core must answer undecided with a reason, never a wrong decision.

use crate::{common, predicted_pose_error, proven_sign};
use cablerank::criteria::{rank, reach, ReachOptions, Witness};
use cablerank::interval::pt;
use cablerank::statics::tensions;
use cablerank::{configurations, Pose, Robot, Status};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A 6-cable robot with integer geometry at the pose (0,0,0): cables 1-3 alone hold the
/// platform (tensions proportional to 2:1:1, the forces and moments of the three cables
/// cancel but for the vertical force), so in the only CC the exact tensions of cables 4, 5
/// and 6 are 0, while the wrench matrix is regular (condition number ~5).
fn zero_tension_robot() -> Robot {
    let pairs = [
        ([3.0, 0.0, 4.0], [1.0, 0.0, 0.0]),
        ([-3.0, 3.0, 4.0], [-1.0, 1.0, 0.0]),
        ([-3.0, -3.0, 4.0], [-1.0, -1.0, 0.0]),
        ([0.0, 5.0, 5.0], [1.0, 0.0, 1.0]),
        ([4.0, -1.0, 3.0], [0.0, -1.0, 1.0]),
        ([2.0, 4.0, 6.0], [0.0, 1.0, 1.0]),
    ];
    common::robot_from(&pairs, 2.0, [0.0; 3]).unwrap()
}

#[test]
fn exact_zero_tension_is_undecided_with_a_reason() {
    let robot = zero_tension_robot();
    let pos = [0.0, 0.0, 0.0];
    // the construction: the wrench matrix is regular and, in floating point, cables 4-6
    // carry no tension while 1-3 carry 2:1:1
    let kappa = common::float_condition(&robot, pos, &[1, 2, 3, 4, 5, 6]);
    assert!(kappa < 1e3, "{kappa}");
    let f = common::float_tensions(&robot, pos, &[1, 2, 3, 4, 5, 6]).unwrap();
    assert!(
        f[3..].iter().all(|x| x.abs() < 1e-12) && f[0] > 1.0 && (f[1] - f[2]).abs() < 1e-9,
        "{f:?}"
    );
    let pose = Pose::new(pos).unwrap();
    let ccs = configurations(&robot, &pose).unwrap();
    assert_eq!(ccs.len(), 1);
    let cc = &ccs[0];
    assert_eq!(cc.status, Status::Undecided, "{cc:?}");
    let reason = cc.reason.as_deref().expect("a reason");
    assert!(
        ["cable 4", "cable 5", "cable 6"]
            .iter()
            .any(|c| reason.contains(c)),
        "{reason}"
    );
    let t = cc
        .tensions
        .as_ref()
        .expect("regular matrix: tensions are enclosed");
    assert!(t[3..].iter().all(|x| x.contains(0.0)), "{t:?}");
    // tau = rho * t with t = (2, 1, 1) * w / 16: tau_1 / tau_2 = 2 sqrt(20) / sqrt(24)
    let ratio = pt(2.0) * (pt(20.0) / pt(24.0)).sqrt();
    assert!(
        t[0].inf() > 0.0
            && common::overlap(t[1], t[2], 0.0)
            && common::overlap(t[0], t[1] * ratio, 0.0),
        "{t:?}"
    );
    assert!(cc.det_sign.is_some());
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    assert_eq!(r.configurations.len(), 1);
    let c = &r.configurations[0];
    assert_eq!(c.status, Status::Undecided);
    assert!(c.reason.is_some() && c.conditions.is_empty() && c.index.hi.is_none());
    let one = reach(&robot, &pose, &[6, 5, 4, 3, 2, 1], &ReachOptions::default()).unwrap();
    assert_eq!(one.status, Status::Undecided);
    assert!(one.reason.is_some());
}

#[test]
fn singular_wrench_matrix_is_undecided_with_a_reason() {
    // all attachments at the platform origin: every cable line passes through C, the moment
    // rows of W_S vanish and W_S is singular at every pose
    let anchors = [
        [5.0, 0.0, 4.0],
        [2.5, 4.0, 4.5],
        [-2.5, 4.0, 4.0],
        [-5.0, 0.0, 4.5],
        [-2.5, -4.0, 4.0],
        [2.5, -4.0, 4.5],
        [0.0, 0.0, 6.0],
    ];
    let pairs: Vec<([f64; 3], [f64; 3])> = anchors.iter().map(|&a| (a, [0.0; 3])).collect();
    let robot = common::robot_from(&pairs, 3.0, [0.0; 3]).unwrap();
    let pose = Pose::new([0.2, -0.3, 1.0]).unwrap();
    let ccs = configurations(&robot, &pose).unwrap();
    assert_eq!(ccs.len(), 7);
    for cc in &ccs {
        assert_eq!(cc.status, Status::Undecided, "{cc:?}");
        assert!(cc.tensions.is_none() && cc.det_sign.is_none());
        assert!(
            cc.reason.as_deref().unwrap().contains("singular"),
            "{:?}",
            cc.reason
        );
    }
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    assert_eq!(r.configurations.len(), 7);
    for c in &r.configurations {
        assert_eq!(c.status, Status::Undecided);
        assert!(c.reason.is_some() && c.conditions.is_empty());
    }
    // the same 6 cables with the attachments of a real platform are decided
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let pairs: Vec<([f64; 3], [f64; 3])> = anchors[..6]
        .iter()
        .map(|&a| {
            (
                a,
                [
                    rng.gen_range(-0.5..0.5),
                    rng.gen_range(-0.5..0.5),
                    rng.gen_range(0.0..0.5),
                ],
            )
        })
        .collect();
    let ok = common::robot_from(&pairs, 3.0, [0.0; 3]).unwrap();
    assert_ne!(
        configurations(&ok, &pose).unwrap()[0].status,
        Status::Undecided
    );
}

/// The proven sign of the quantity a condition is about at `p`: `det M_S` for the
/// singularity, the tension `tau_k` (sign of `det M_S^(k) / det M_S`) for cable `k`, computed
/// by this file (not by the core).
fn my_condition_sign(
    robot: &Robot,
    p: [f64; 3],
    cables: &[usize],
    replace: Option<usize>,
) -> Option<i8> {
    let d = proven_sign(robot, p, cables, None)?;
    match replace {
        None => Some(d),
        Some(_) => proven_sign(robot, p, cables, replace).map(|s| s * d),
    }
}

#[test]
fn poses_on_a_zero_set_found_by_criterion1_are_never_decided_wrongly() {
    // Criterion 1 gives, for the example robot at (0,1,2) and (1,0,2), a sign-change witness
    // of every condition: the tension (or det M_S) changes sign between its ends. Bisect down to the
    // floating-point numbers next to the zero: wherever the core decides a sign it agrees with
    // an independent interval evaluation, the CC is never valid where a tension is proven
    // negative, and on the zero itself (no sign provable) it is undecided with a reason.
    let robot = common::example_robot();
    let (mut checked, mut undecided) = (0, 0);
    for (_, r) in super::paper_rankings(&robot) {
        for cc in common::valid_ccs(&r) {
            for (k, cond) in cc.conditions.iter().enumerate() {
                let replace = if k < 6 { Some(k) } else { None };
                let Some(Witness::SignChange { ends }) = &cond.witness else {
                    continue;
                };
                let (mut a, mut b) = (ends[0], ends[1]);
                if predicted_pose_error(&robot, a).is_err()
                    || predicted_pose_error(&robot, b).is_err()
                {
                    continue;
                }
                let core_sign = |t: &cablerank::statics::CcTensions| -> Option<i8> {
                    match replace {
                        None => t.det_sign,
                        Some(k) => t
                            .tensions
                            .as_ref()
                            .and_then(|v| cablerank::interval::sign(v[k])),
                    }
                };
                let sa = my_condition_sign(&robot, a, &cc.cables, replace)
                    .expect("proven sign at a witness end");
                let sb = my_condition_sign(&robot, b, &cc.cables, replace)
                    .expect("proven sign at a witness end");
                assert_ne!(sa, sb, "{:?} {:?}", cc.cables, cond.condition);
                for _ in 0..100 {
                    let mid = [
                        0.5 * (a[0] + b[0]),
                        0.5 * (a[1] + b[1]),
                        0.5 * (a[2] + b[2]),
                    ];
                    if mid == a || mid == b {
                        break;
                    }
                    let t = tensions(&robot, &Pose::new(mid).unwrap(), &cc.cables).unwrap();
                    let (core, mine) = (
                        core_sign(&t),
                        my_condition_sign(&robot, mid, &cc.cables, replace),
                    );
                    let ctx = format!(
                        "CC {:?} {:?} at {mid:?}: core {t:?}, independent sign {mine:?}",
                        cc.cables, cond.condition
                    );
                    if let (Some(x), Some(y)) = (core, mine) {
                        assert_eq!(x, y, "{ctx}");
                    }
                    if replace.is_some() && (core == Some(-1) || mine == Some(-1)) {
                        assert_ne!(t.status, Status::Valid, "{ctx}");
                    }
                    match core.or(mine) {
                        Some(s) if s == sa => a = mid,
                        Some(_) => b = mid,
                        None => {
                            // (on a singularity the core may still prove the matrix regular by
                            // its preconditioned solve; a tension it cannot sign forbids Valid)
                            if replace.is_some() {
                                assert_ne!(t.status, Status::Valid, "{ctx}");
                            }
                            if t.tensions.is_none() {
                                assert_eq!(t.status, Status::Undecided, "{ctx}");
                            }
                            if t.status == Status::Undecided {
                                assert!(t.reason.is_some(), "{ctx}");
                                undecided += 1;
                            }
                            break;
                        }
                    }
                }
                checked += 1;
            }
        }
    }
    eprintln!("zero-set bisection: {checked} conditions, {undecided} ended on a numerically zero tension or singular pose (undecided)");
    assert!(checked >= 20, "{checked}");
    // at the floating-point numbers next to a zero the tension is ~1e-15 of its scale, below
    // what any enclosure of width ~1e-14 can sign
    assert!(undecided >= 1);
}
